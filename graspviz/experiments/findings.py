"""What a Table I run shows, in sentences built from its figures (lesson 06 prints them).

:func:`table1_findings` reads the JSON form of :func:`graspviz.experiments.fingertip_error_table`
(:func:`graspviz.experiments.shipped_table1`) and says, row by row, whether the mean error
is at or below the paper's and, for a row above it, what its two controls measure: the fit
to the source mug's own contacts (``"no warp"``: the error the warp does not make) and the
fit with every joint free (``"all joints"``: the error the grasp space, not the hand's
reach, leaves). Millimetres in the sentences, metres in the data.
"""

from __future__ import annotations

from ..errors import InputError

__all__ = ["table1_findings"]

_NAMES = {"multi": "Multi", "tripod": "Tripod", "surrounding": "Surrounding",
          "lateral": "Lateral"}


def table1_findings(data: dict) -> list[str]:
    """One sentence per finding of a Table I run ``data`` (the dict of
    :func:`graspviz.experiments.shipped_table1`): first the rows at or below the paper's
    value and the deepest penetration of any row, then one per row above the paper's.

    Raises :class:`~graspviz.errors.InputError` if ``data`` has no ``rows`` or lacks the
    ``"no warp"`` and ``"all joints"`` controls.
    """
    if not isinstance(data, dict) or not data.get("rows"):
        raise InputError("data must be a Table I run (graspviz.experiments.shipped_table1()) "
                         "with rows", "data", type(data).__name__)
    controls = data.get("controls") or {}
    missing = [c for c in ("no warp", "all joints") if c not in controls]
    if missing:
        raise InputError(f"data lacks the controls {missing}; it has {sorted(controls)}",
                         "data", sorted(controls))
    by = {c: {r["grasp_type"]: r for r in controls[c]} for c in ("no warp", "all joints")}
    rows = data["rows"]
    below = [_NAMES.get(r["grasp_type"], r["grasp_type"]) for r in rows
             if r["at_or_below_paper"]]
    deepest = 1000 * max(r["max_penetration_m"] for r in rows)
    out = [(f"At or below the paper's value: {', '.join(below)}" if below
            else "No row is at or below the paper's value")
           + f"; the deepest penetration of any row is {deepest:.2f} mm."]
    for r in rows:
        if r["at_or_below_paper"]:
            continue
        t = r["grasp_type"]
        mean, paper = 1000 * r["mean_m"], 1000 * r["paper_m"]
        no_warp = 1000 * by["no warp"][t]["mean_m"]
        free = by["all joints"][t]
        free_mean, free_pen = 1000 * free["mean_m"], 1000 * free["max_penetration_m"]
        warp = ("the error is not made by the warp" if no_warp >= 0.75 * mean else
                f"the warp adds {mean - no_warp:.1f} mm")
        space = ("the hand's size is not the limit, the grasp space is (the next cell "
                 "measures whether its latent range or its synergies)" if free_mean < paper
                 else "even with every joint free the hand stays above the paper's value")
        out.append(f"{_NAMES.get(t, t)} stays above the paper's ({mean:.1f} mm against "
                   f"{paper:.1f}). Without any warp, on the source mug's own contacts, its "
                   f"grasp space already leaves {no_warp:.1f} mm: {warp}. With every joint "
                   f"free the hand gets to {free_mean:.1f} mm of the same contacts (its "
                   f"deepest penetration there {free_pen:.1f} mm): {space}.")
    return out
