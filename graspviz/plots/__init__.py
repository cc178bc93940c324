"""Matplotlib figures and printed tables for the lessons (headless-safe; each figure function
returns its Figure, each ``*_report`` function its text), so that lesson cells stay short."""
