"""Two readings of seed 000's Eqs. 2-5: the exact geometry (``"exact"``) and the paper's terms
(``"paper"``).

Both readings place the same hand (:class:`~graspviz.preshape.params.HandParams`) with its
palm on a cylinder of radius ``r`` at ``(x, alpha)`` and wrap every finger joint by joint with
the same closed-form contact (:mod:`graspviz.preshape.contact`). They differ in how the
garbled Eqs. 2-5 are read. :func:`placement` gives, per reading, what the wrap needs for each
finger: its MCP's offset ``w_i`` from the axis in the plane perpendicular to it, the palm's
height ``h0`` under the axis, the projection factor ``c_i`` of Eqs. 6-7 and the contact radius
of each link. Lengths are metres, angles radians, frames the paper's CMC frame
(:mod:`graspviz.preshape.params`: ``x`` distal, ``y`` ulnar, ``z`` palmar).

Inclinations (both readings)
    The paper inclines "the MCP joints ... with respect to the wrist CMC joint, and the
    fingers ... with respect to the corresponding MCP joints" (Section 2). Both are kept:
    ``mcp_inclination`` ``beta_i`` turns finger ``i``'s CMC-MCP link (the metacarpal) about
    the CMC in the palm plane, carrying the MCP and the finger with it; ``inclination``
    ``gamma_i`` turns the finger alone about its MCP. Positive turns towards the thumb
    (``-y``). The finger then points along ``phi_i = beta_i + gamma_i`` from the palm's
    ``x`` axis: ``(cos phi_i, -sin phi_i, 0)``.

``"exact"``: the geometry, link by link (graspviz's model)
    * MCPs where the hand file puts them (``HandParams.mcp_positions``: all at ``x = a0``,
      as the 3-D human-like hand), turned by ``beta_i`` about the CMC.
    * Eq. 2 (MCP): the palm's centre plane is ``h0 = r + t0/2`` from the axis (the palmar
      surface on the cylinder); the MCP's distance is ``sqrt(w_i² + h0²)``.
    * Eqs. 3-4 (PIP, DIP): each link is a capsule of diameter ``t_j``; it touches when its
      centre line comes within ``r + t_j/2`` of the axis.
    * Eq. 5 (per-finger offset): where finger ``i``'s MCP lies relative to the axis, from the
      geometry: ``w_i = (x + X_i - x_obj) cos(alpha) - Y_i sin(alpha)`` (the in-palm
      distance perpendicular to the axis; ``(X_i, Y_i)`` the MCP relative to the CMC, whose
      ``y`` is the object's centre of mass height, Section 2). The differences ``w_i - w_4``
      are Eq. 5's ``(X_i - X_4) + (Y_4 - Y_i) tan(alpha)`` times ``cos(alpha)``, with the
      sign of the ``X`` term the geometry gives.
    * Eqs. 6-7: every finger plane crosses the axis obliquely unless ``phi_i = alpha``; it is
      projected with ``c_i = n_p · n_o = cos(alpha - phi_i)``. Eq. 1 sums the true 3-D
      distances of the joint centres to the axis.

``"paper"``: the printed terms, as far as they can be read
    * MCPs placed so that every CMC-MCP link has Table 1's length ``a0``: ``X_i =
      sqrt(a0² - Y_i²)`` at the hand file's lateral positions ``Y_i`` (the hand file puts
      them all at ``x = a0``, which makes the CMC-MCP distances 79.1, 75, 77.6 and 84.1 mm
      and Eq. 5's ``x`` term vanish), then turned by ``beta_i``.
    * Eq. 2 (MCP), as printed ``sqrt((...)² + (r_ogg + t_0)²)``: the palm's centre plane is
      ``h0 = r + t0`` from the axis.
    * Eqs. 3-4 (PIP, DIP): every term is built from ``r_ogg + t_j``, as printed: a link
      touches when its centre line comes within ``r + t_j`` of the axis (not ``r + t_j/2``).
      The rest of Eqs. 3-4 cannot be read term by term from the extracted text; the joint
      by joint wrap is the same as in the exact reading.
    * Eq. 5, as printed: ``x_i = (X_4 - X_i) + (Y_4 - Y_i) tan(alpha)``, "the distance
      between the MCP joint of the i-th finger and a contact point", relative to the
      little finger. The little finger's MCP lies ``u_4 = x + X_4 - x_obj - Y_4 tan(alpha)``
      past the axis along ``x``, finger ``i``'s at ``u_i = u_4 + x_i``. Its
      ``tan(alpha)`` term agrees with the geometry; its ``X`` term has the opposite sign
      (a finger whose MCP is further forward is shifted back): we keep it as printed.
    * Section 2 says Eqs. 1-4 "are still valid if they are used in the plane perpendicular
      to the cylindrical object rotation axis", and the paper obtains its Figure 3 from
      Eqs. 2-5 alone, adding Eqs. 6-7 only for the inclined fingers of Figure 4. So each
      finger wraps in the plane perpendicular to the axis with its MCP at ``w_i = u_i``
      (``alpha`` enters only through Eq. 5's ``tan(alpha)``), and Eqs. 6-7 project only the
      fingers inclined in the palm: ``c_i = cos(phi_i)``. Eq. 1 sums these planar distances,
      which are not the 3-D distances of a hand drawn from the angles they give.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from graspviz._jit import njit
from graspviz.errors import InputError

from .params import HandParams

__all__ = [
    "MODELS",
    "Placement",
    "check_model",
    "contact_radii",
    "finger_offsets",
    "joint_bounds",
    "mcp_layout",
    "palm_height",
    "placement",
]

#: The readings of Eqs. 2-5: graspviz's exact geometry and the paper's printed terms.
MODELS: tuple[str, ...] = ("exact", "paper")


def check_model(model: str) -> str:
    """``model`` if it is one of :data:`MODELS`, else an :class:`~graspviz.errors.InputError`."""
    if not isinstance(model, str) or model not in MODELS:
        raise InputError(f"model must be one of {', '.join(map(repr, MODELS))}, got {model!r}",
                         "model", model)
    return model


def palm_height(radius: float, params: HandParams, model: str) -> float:
    """Distance ``h0`` of the palm's centre plane (CMC, MCPs) from the axis, m: ``r + t0/2``
    (exact) or ``r + t0`` (paper, as printed in Eq. 2)."""
    t0 = params.palm_thickness
    return radius + (0.5 * t0 if model == "exact" else t0)


def contact_radii(radius: float, params: HandParams, model: str) -> list[float]:
    """Axis distance at which each link's centre line touches, shape (3,), m: ``r + t_j/2``
    (exact, a capsule of diameter ``t_j``) or ``r + t_j`` (paper, as printed)."""
    k = 0.5 if model == "exact" else 1.0
    return [radius + k * t for t in params.link_thickness.tolist()]


def joint_bounds(radius: float, params: HandParams, model: str) -> np.ndarray:
    """Smallest allowed axis distance of the MCP, PIP, DIP, TIP centres, shape (4,), m.

    The MCP sits in the palm (:func:`palm_height`); PIP and DIP end one link and start the
    next (the larger of the two contact radii); the TIP ends the distal link.
    """
    rr = contact_radii(radius, params, model)
    return np.array([palm_height(radius, params, model), max(rr[0], rr[1]), max(rr[1], rr[2]),
                     rr[2]])


def mcp_layout(params: HandParams, model: str, betas: np.ndarray) -> np.ndarray:
    """MCP positions ``(X_i, Y_i)`` relative to the CMC, shape (4, 2), m, paper's CMC frame.

    ``"exact"``: ``params.mcp_positions``; ``"paper"``: ``(sqrt(a0² - Y_i²), Y_i)``, every
    CMC-MCP link of length ``a0``. Then each is turned by ``betas[i]`` (rad, towards the
    thumb, ``-y``) about the CMC.
    """
    mcp = np.array(params.mcp_positions, dtype=float)
    if model == "paper":
        a0 = params.palm_length
        y = mcp[:, 1]
        if np.any(np.abs(y) >= a0):
            raise InputError(f"the paper reading needs every MCP within a0 = {a0} m of the "
                             f"CMC laterally, got y = {y.tolist()} m", "params", params)
        mcp = np.column_stack([np.sqrt(a0 * a0 - y * y), y])
    cb, sb = np.cos(betas), np.sin(betas)
    # a turn by beta towards -y: (x, y) -> (x cos b + y sin b, -x sin b + y cos b)
    return np.column_stack([mcp[:, 0] * cb + mcp[:, 1] * sb, -mcp[:, 0] * sb + mcp[:, 1] * cb])


@dataclass(frozen=True)
class Placement:
    """What the wrap of each finger needs at one ``(x, alpha)`` (see the module notes).

    Attributes
    ----------
    h0 : float
        Palm centre plane's distance from the axis, m.
    w : list of float, length 4
        MCP offset from the axis in the plane perpendicular to it, along the palm, m.
    c : list of float, length 4
        Projection factor of Eqs. 6-7 (``n_p · n_o``), in ``(0, 1]`` where the finger can
        wrap (``<= 0``: the finger lies along the axis).
    radii : list of float, length 3
        Contact radius of the proximal, medial and distal links, m.
    mcp : ndarray, shape (4, 2)
        MCP ``(X, Y)`` relative to the CMC, m.
    directions : ndarray, shape (4,)
        Finger directions ``phi_i = beta_i + gamma_i`` in the palm, rad.
    """

    h0: float
    w: list[float]
    c: list[float]
    radii: list[float]
    mcp: np.ndarray
    directions: np.ndarray


@njit(cache=True)
def finger_offsets(x: float, alpha: float, exact: bool, xs: np.ndarray, ys: np.ndarray,
                   ox: float, phis: np.ndarray, w: np.ndarray, c: np.ndarray) -> None:
    """Each finger's MCP offset ``w_i`` (m) and projection factor ``c_i`` at ``(x [m],
    alpha [rad])``, written into ``w`` and ``c`` (shape (F,) like ``xs``, ``ys`` (the MCPs
    relative to the CMC, m) and ``phis`` (finger directions, rad)); ``ox``: the object's
    ``x``, m. ``exact``: the geometry, ``w_i = (x + X_i - x_obj) cos(alpha) - Y_i
    sin(alpha)``, ``c_i = cos(alpha - phi_i)``; else the paper's Eq. 5 relative to the last
    finger, ``c_i = cos(phi_i)`` (see the module notes)."""
    n = xs.size
    if exact:
        ca, sa = math.cos(alpha), math.sin(alpha)
        for i in range(n):
            w[i] = (x + xs[i] - ox) * ca - ys[i] * sa
            c[i] = math.cos(alpha - phis[i])
    else:
        ta = math.tan(alpha)
        u4 = x + xs[n - 1] - ox - ys[n - 1] * ta
        for i in range(n):
            w[i] = u4 + (xs[n - 1] - xs[i]) + (ys[n - 1] - ys[i]) * ta  # Eq. 5
            c[i] = math.cos(phis[i])


def placement(
    x: float, alpha: float, radius: float, params: HandParams, gammas: np.ndarray,
    betas: np.ndarray, object_position: Sequence[float], model: str,
    mcp: np.ndarray | None = None,
) -> Placement:
    """The :class:`Placement` of reading ``model`` at ``(x [m], alpha [rad])`` (no input
    checks: ``radius`` > 0 m, ``gammas`` and ``betas`` shape (4,) rad, ``model`` one of
    :data:`MODELS`; ``mcp`` the :func:`mcp_layout`, computed if not given)."""
    mcp = mcp_layout(params, model, betas) if mcp is None else mcp
    phis = betas + gammas
    ox = float(object_position[0])  # the CMC's y is the object's: only x matters
    h0 = palm_height(radius, params, model)
    radii = contact_radii(radius, params, model)
    w, c = np.empty(4), np.empty(4)
    finger_offsets(float(x), float(alpha), model == "exact",
                   np.ascontiguousarray(mcp[:, 0], dtype=float),
                   np.ascontiguousarray(mcp[:, 1], dtype=float), ox,
                   np.asarray(phis, dtype=float), w, c)
    return Placement(h0=h0, w=w.tolist(), c=c.tolist(), radii=radii, mcp=mcp,
                     directions=phis)
