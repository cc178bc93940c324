"""Variants of a grasp space that explain Table I (graspviz's own comparison).

Where graspviz's Table I is above the paper's, the lesson shows why by estimating the same
goals in spaces that constrain the hand less:

* ``"grasp"``: the grasp space itself, latent coordinates within its range (the fitted
  data's range widened by 10 %): the Table I setting;
* ``"unbounded"``: the same ``q = m + K g`` without the latent range (joint limits still
  clip);
* ``"joints"``: every joint free within its limits (``K = I``, ``m`` the middle of the
  limits, the range the limits): the hand's own reach, no grasp type at all.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..errors import InputError

__all__ = ["SPACE_VARIANTS", "space_variant"]

#: The variants :func:`space_variant` makes.
SPACE_VARIANTS = ("grasp", "unbounded", "joints")


def space_variant(space, variant: str = "grasp"):
    """The grasp space ``space`` as ``variant`` (see the module docstring)."""
    if variant not in SPACE_VARIANTS:
        raise InputError(f"space variant must be one of {list(SPACE_VARIANTS)}, got "
                         f"{variant!r}", "variant", variant)
    if variant == "grasp":
        return space
    if variant == "unbounded":
        k = space.n_components
        return dataclasses.replace(space, latent_lower=np.full(k, -np.inf),
                                   latent_upper=np.full(k, np.inf),
                                   notes=(*space.notes, "latent range removed"))
    lo, hi = np.asarray(space.lower), np.asarray(space.upper)
    n = len(lo)
    mid = (lo + hi) / 2
    return dataclasses.replace(
        space, mean=mid, basis=np.eye(n), explained_variance=np.ones(n),
        explained_variance_ratio=np.full(n, 1.0 / n), latent_lower=lo - mid,
        latent_upper=hi - mid, grasp_type=f"{space.grasp_type} (all joints)",
        notes=(*space.notes, "every joint free within its limits"))
