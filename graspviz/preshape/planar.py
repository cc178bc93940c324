"""The paper's planar model at one placement ``(x, alpha)``: Eq. 1 and the wrapped hand.

Seed 000, Section 2 and Eqs. 1-5: the palm of Table 1's hand rests on a cylinder of radius
``r``, the hand slid to ``x`` along its length and the object's axis inclined by ``alpha``
in the palm; each finger wraps the cylinder joint by joint (:mod:`graspviz.preshape.contact`).
:func:`objective` is Eq. 1 there (metres), :func:`objective_grid` the same on a grid, and
:func:`wrap_hand` the whole hand (:class:`Wrap`). Everything is in the paper's CMC frame
(:mod:`graspviz.preshape.params`); ``x`` in metres, angles in radians. The optimiser over
``(x, alpha)`` is :func:`graspviz.preshape.optimize_power_grasp`.

How ``x`` enters
    ``x`` is the CMC's x-coordinate after the reach, as in the paper. The palm rests on the
    cylinder: the palm's centre plane is ``h0 = r + t0/2`` below the axis, so the CMC ends at
    ``(x, 0, z_obj - h0)``. Only ``x - x_obj`` matters for the shape of the grasp.

How ``alpha`` enters
    The object's axis lies in a plane parallel to the palm and is inclined by ``alpha`` from
    the hand's ``y`` axis, turning towards ``+x``: direction ``e = (sin a, cos a, 0)``. At the
    lateral position ``y_i`` of finger ``i``'s MCP the axis crosses the finger's line at
    ``x_obj + y_i tan(alpha)``, so the MCP overshoots the axis by
    ``u_i = x + x_MCP,i - x_obj - y_i tan(alpha)`` (seed 000, Eq. 5: the per-finger offsets
    differ by ``(x_MCP,i - x_MCP,4) + (y_MCP,4 - y_MCP,i) tan(alpha)``). With ``alpha != 0``
    the finger planes also cross the cylinder obliquely, which the projection of Eqs. 6-7
    handles exactly (:mod:`graspviz.preshape.contact`).

The objective (seed 000, Eq. 1)
    ``f(x, alpha) = sum_i sum_j dist_j^i``: the 3-D distances of the MCP, PIP and DIP joint
    centres of the four fingers to the axis (metres). The optimiser keeps ``|alpha|`` within
    ``ALPHA_MAX`` by a linear penalty (:func:`bounded_objective`; see the range of ``alpha``
    in :mod:`graspviz.preshape.params`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .contact import PENETRATING, project_link, wrap_finger
from .params import (
    ALPHA_PENALTY,
    PAPER_OBJECT_POSITION,
    HandParams,
    check_radius,
    finger_inclinations,
)

__all__ = [
    "Wrap",
    "bounded_objective",
    "objective",
    "objective_grid",
    "objective_unchecked",
    "wrap_hand",
]


def _joint_bounds(radius: float, params: HandParams) -> np.ndarray:
    """Smallest allowed axis distance of MCP, PIP, DIP, TIP centres, shape (4,), m.

    The MCP sits in the palm: ``r + t0/2``. The others are the end of link ``j`` and the
    start of link ``j + 1``: ``r + max(t_j, t_{j+1})/2`` (TIP: ``r + t3/2``).
    """
    t = params.link_thickness
    return np.array([
        radius + 0.5 * params.palm_thickness,
        radius + 0.5 * max(t[0], t[1]),
        radius + 0.5 * max(t[1], t[2]),
        radius + 0.5 * t[2],
    ])


def _hand_setup(
    x: float, alpha: float, radius: float, params: HandParams, gammas: np.ndarray,
    object_position: Sequence[float],
) -> tuple[float, list[float], list[float]]:
    """Palm height h0, per-finger ``c_i`` and MCP offsets ``w_i`` along the perpendicular."""
    h0 = radius + 0.5 * params.palm_thickness
    ca, sa = math.cos(alpha), math.sin(alpha)
    s = object_position[0] - x  # the axis crosses the middle line at CMC-relative x = s
    cs: list[float] = []
    ws: list[float] = []
    for i in range(4):
        mx, my = params.mcp_positions[i]
        # Eq. 5: w_i = u_i cos(alpha), u_i = x_MCP,i - s - y_i tan(alpha)
        ws.append((mx - s) * ca - (my - object_position[1]) * sa)
        cs.append(math.cos(alpha - gammas[i]))
    return h0, cs, ws


def objective_unchecked(
    x: float, alpha: float, radius: float, params: HandParams, gammas: np.ndarray,
    object_position: Sequence[float],
) -> float:
    """Eq. 1 as :func:`objective`, without its input checks: the optimiser's inner loop.

    ``radius`` (m) must already be checked, ``gammas`` (shape (4,), rad) expanded by
    :func:`graspviz.preshape.params.finger_inclinations`. Returns ``inf`` if a finger lies
    along the axis.
    """
    h0, cs, ws = _hand_setup(x, alpha, radius, params, gammas, object_position)
    lengths = params.link_lengths.tolist()
    radii = (radius + 0.5 * params.link_thickness).tolist()
    upper = params.flexion_upper.tolist()
    total = 0.0
    for i in range(4):
        if cs[i] <= 1e-9:
            return math.inf  # the finger lies along the axis: no wrap
        dists = wrap_finger(ws[i], h0, cs[i], lengths, radii, upper)[4]
        total += dists[0] + dists[1] + dists[2]  # Eq. 1: MCP + PIP + DIP
    return total


def bounded_objective(
    x: float, alpha: float, radius: float, params: HandParams, gammas: np.ndarray,
    object_position: Sequence[float], alpha_max: float,
) -> float:
    """Eq. 1 with ``alpha`` clipped to ``[-alpha_max, alpha_max]`` plus a linear penalty of
    :data:`~graspviz.preshape.params.ALPHA_PENALTY` m/rad outside (no input checks, as
    :func:`objective_unchecked`), m."""
    excess = abs(alpha) - alpha_max
    if excess > 0.0:
        alpha = math.copysign(alpha_max, alpha)
        return objective_unchecked(x, alpha, radius, params, gammas, object_position) + (
            ALPHA_PENALTY * excess
        )
    return objective_unchecked(x, alpha, radius, params, gammas, object_position)


def objective(
    x: float,
    alpha: float,
    radius: float,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
) -> float:
    """Seed 000, Eq. 1: sum of the MCP, PIP, DIP distances to the axis of the four fingers.

    Parameters
    ----------
    x : float
        CMC x-coordinate in the paper's CMC frame, m.
    alpha : float
        Inclination of the object's axis from the hand's y axis, rad.
    radius : float
        Cylinder radius ``r``, m, > 0.
    params : HandParams, optional
        Hand geometry; default :meth:`HandParams.table1`.
    inclination : float or array_like, shape (4,)
        Finger inclinations, rad (a float inclines the index only), see
        :func:`finger_inclinations`.
    object_position : sequence of 3 floats
        Object centre of rotation in the paper's CMC frame, m.

    Returns
    -------
    float
        ``f(x, alpha)``, m. ``inf`` if a finger lies along the axis (``|alpha - gamma| = 90°``).
    """
    params = HandParams.table1() if params is None else params
    radius = check_radius(radius)
    x, alpha = float(x), float(alpha)
    if not (math.isfinite(x) and math.isfinite(alpha)):
        raise ValueError(f"x and alpha must be finite, got x={x} m, alpha={alpha} rad")
    gammas = finger_inclinations(inclination)
    return objective_unchecked(x, alpha, radius, params, gammas, object_position)


def objective_grid(
    radius: float,
    params: HandParams | None,
    xs: np.ndarray,
    alphas: np.ndarray,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
) -> np.ndarray:
    """Eq. 1 on a grid, for contour plots and as the independent reference of the optimum.

    Parameters
    ----------
    radius : float
        Cylinder radius, m.
    params : HandParams or None
        Hand geometry (None: Table 1).
    xs : ndarray, shape (nx,)
        CMC x-coordinates, m.
    alphas : ndarray, shape (na,)
        Axis inclinations, rad.
    inclination, object_position
        As in :func:`objective`.

    Returns
    -------
    ndarray, shape (na, nx)
        ``F[k, j] = f(xs[j], alphas[k])``, m (rows: alpha, columns: x, as ``plt.contour``
        expects with ``X, A = np.meshgrid(xs, alphas)``).
    """
    params = HandParams.table1() if params is None else params
    radius = check_radius(radius)
    xs = np.asarray(xs, dtype=float).ravel()
    alphas = np.asarray(alphas, dtype=float).ravel()
    if not (np.all(np.isfinite(xs)) and np.all(np.isfinite(alphas))):
        raise ValueError("xs and alphas must be finite")
    gammas = finger_inclinations(inclination)
    out = np.empty((alphas.size, xs.size))
    for k, a in enumerate(alphas.tolist()):
        for j, xv in enumerate(xs.tolist()):
            out[k, j] = objective_unchecked(xv, a, radius, params, gammas, object_position)
    return out


@dataclass
class Wrap:
    """Hand wrapped around the cylinder at one ``(x, alpha)``, in the paper's CMC frame.

    Attributes
    ----------
    cmc : ndarray, shape (3,)
        CMC joint position, m.
    joints : ndarray, shape (4, 4, 3)
        Finger (index, middle, ring, little) × [MCP, PIP, DIP, TIP] × xyz, m.
    joint_angles : ndarray, shape (4, 3)
        MCP, PIP, DIP flexion in each finger's own plane (Eq. 7 "original plane"), rad.
    projected_angles : ndarray, shape (4, 3)
        Absolute link angles (proximal, medial, distal) in the plane perpendicular to the
        axis, measured from the palm, rad (Eq. 7's ``phi``).
    link_projections : ndarray, shape (4, 3)
        Projected link lengths ``l`` in that plane, m (Eq. 6).
    contact : ndarray, shape (4, 3), int
        Per link: 1 touches the cylinder, 0 stopped at its joint limit, 2 penetrates
        (never expected; a flag for bad geometry).
    distances : ndarray, shape (4, 4)
        Distances of MCP, PIP, DIP, TIP to the axis, m.
    bounds : ndarray, shape (4, 4)
        Smallest allowed distance of each joint centre to the axis, m: ``r + t0/2`` for the
        MCP (palm), ``r + max(t_j, t_{j+1})/2`` for PIP and DIP (they end one link and start
        the next), ``r + t3/2`` for the TIP.
    sweep : ndarray, shape (4,)
        Angle around the axis from the palm's contact line to the fingertip, rad (> pi/2:
        the fingertip is past the cylinder's side).
    axis_point : ndarray, shape (3,)
        The object's centre of rotation, m.
    axis_direction : ndarray, shape (3,)
        Unit direction of the axis.
    """

    cmc: np.ndarray
    joints: np.ndarray
    joint_angles: np.ndarray
    projected_angles: np.ndarray
    link_projections: np.ndarray
    contact: np.ndarray
    distances: np.ndarray
    bounds: np.ndarray
    sweep: np.ndarray
    axis_point: np.ndarray
    axis_direction: np.ndarray

    @property
    def wrapped(self) -> bool:
        """Every fingertip is past the cylinder's side (sweep > 90 degrees), none penetrates."""
        return bool(np.all(self.sweep > math.pi / 2) and not np.any(self.contact == PENETRATING))


def wrap_hand(
    x: float,
    alpha: float,
    radius: float,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
) -> Wrap:
    """Place the palm on the cylinder at ``(x, alpha)`` and wrap the fingers (Eqs. 2-7).

    Parameters are those of :func:`objective`. Returns a :class:`Wrap`.
    """
    params = HandParams.table1() if params is None else params
    radius = check_radius(radius)
    gammas = finger_inclinations(inclination)
    h0, cs, ws = _hand_setup(float(x), float(alpha), radius, params, gammas, object_position)
    if min(cs) <= 1e-9:
        raise ValueError(
            f"alpha - inclination must be within (-90, 90) deg, got alpha={alpha} rad, "
            f"inclination={gammas} rad"
        )
    lengths = params.link_lengths.tolist()
    radii = (radius + 0.5 * params.link_thickness).tolist()
    ox, oy, oz = (float(v) for v in object_position)
    cmc = np.array([float(x), oy, oz - h0])
    ca, sa = math.cos(alpha), math.sin(alpha)
    joints = np.empty((4, 4, 3))
    angles = np.empty((4, 3))
    proj_angles = np.empty((4, 3))
    proj_lengths = np.empty((4, 3))
    contact = np.empty((4, 3), dtype=int)
    dists = np.empty((4, 4))
    sweep = np.empty(4)
    for i in range(4):
        xis, zetas, th, codes, d = wrap_finger(
            ws[i], h0, cs[i], lengths, radii,
            params.flexion_upper.tolist(),
        )
        g = gammas[i]
        u = np.array([math.cos(g), -math.sin(g), 0.0])
        mcp = cmc + np.array([params.mcp_positions[i, 0], params.mcp_positions[i, 1], 0.0])
        joints[i, 0] = mcp
        for k in range(3):
            joints[i, k + 1] = mcp + xis[k] * u + np.array([0.0, 0.0, zetas[k]])
        angles[i] = th
        phi_abs = np.cumsum(th)
        for k in range(3):
            proj_lengths[i, k], proj_angles[i, k] = project_link(lengths[k], phi_abs[k], cs[i])
        contact[i] = codes
        dists[i] = d
        # angle swept around the axis (perpendicular plane) from the palm contact line,
        # polar angle -pi/2, to the fingertip, accumulated link by link (each < pi)
        pw = [ws[i]] + [ws[i] + cs[i] * v for v in xis]
        pz = [-h0] + [-h0 + v for v in zetas]
        total = math.atan2(pw[0], h0)  # from the foot (0, -h0) to the MCP
        for k in range(3):
            cross = pw[k] * pz[k + 1] - pz[k] * pw[k + 1]
            dot = pw[k] * pw[k + 1] + pz[k] * pz[k + 1]
            total += math.atan2(cross, dot)
        sweep[i] = total
    bounds = np.tile(_joint_bounds(radius, params), (4, 1))
    return Wrap(
        cmc=cmc,
        joints=joints,
        joint_angles=angles,
        projected_angles=proj_angles,
        link_projections=proj_lengths,
        contact=contact,
        distances=dists,
        bounds=bounds,
        sweep=sweep,
        axis_point=np.array([ox, oy, oz]),
        axis_direction=np.array([sa, ca, 0.0]),
    )
