"""Matplotlib figures for the lessons (headless-safe; each function returns its Figure)."""
