"""The paper's planar model at one placement ``(x, alpha)``: Eq. 1 and the wrapped hand.

Seed 000, Section 2 and Eqs. 1-5: the palm of Table 1's hand rests on a cylinder of radius
``r``, the hand slid to ``x`` along its length and the object's axis inclined by ``alpha``
in the palm; each finger wraps the cylinder joint by joint (:mod:`graspviz.preshape.contact`).
:func:`objective` is Eq. 1 there (metres), :func:`objective_grid` the same on a grid, and
:func:`wrap_hand` the whole hand (:class:`Wrap`). Everything is in the paper's CMC frame
(:mod:`graspviz.preshape.params`); ``x`` in metres, angles in radians. Every function takes
``model="exact"`` (graspviz's geometry) or ``model="paper"`` (the paper's printed terms):
the two readings of Eqs. 2-5 are :mod:`graspviz.preshape.models`. The optimiser over
``(x, alpha)`` is :func:`graspviz.preshape.optimize_power_grasp`.

How ``x`` and ``alpha`` enter
    ``x`` is the CMC's x-coordinate after the reach, as in the paper. The palm rests on the
    cylinder, its centre plane ``h0`` below the axis (:func:`~graspviz.preshape.models.
    palm_height`), so the CMC ends at ``(x, y_obj, z_obj - h0)``. Only ``x - x_obj`` matters
    for the shape of the grasp. The object's axis lies in a plane parallel to the palm,
    inclined by ``alpha`` from the hand's ``y`` axis, turning towards ``+x``: direction
    ``e = (sin a, cos a, 0)``. Where each finger meets it is Eq. 5
    (:func:`~graspviz.preshape.models.placement`).

The objective (seed 000, Eq. 1)
    ``f(x, alpha) = sum_i sum_j dist_j^i``: the distances of the MCP, PIP and DIP joint
    centres of the four fingers to the axis (metres; in the paper reading, its planar terms).
    ``inf`` where a finger lies along the axis (``c_i <= 0``), so no wrap exists.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from graspviz._checks import check_real
from graspviz._jit import njit

from .contact import PENETRATING, fingers_distance_sum, project_link, wrap_finger
from .models import check_model, finger_offsets, joint_bounds, mcp_layout, placement
from .params import (
    PAPER_OBJECT_POSITION,
    HandParams,
    check_object_position,
    check_radius,
    finger_inclinations,
)

__all__ = [
    "PlanarProblem",
    "Wrap",
    "objective",
    "objective_grid",
    "wrap_hand",
]

#: Smallest projection factor ``c_i`` at which a finger still wraps (below: along the axis).
_C_MIN = 1e-9


@njit(cache=True)
def _objective(x: float, alpha: float, exact: bool, xs: np.ndarray, ys: np.ndarray,
               ox: float, phis: np.ndarray, h0: float, lengths: np.ndarray,
               radii: np.ndarray, upper: np.ndarray, c_min: float) -> float:
    """Eq. 1 at ``(x [m], alpha [rad])``, m: the fingers' offsets and projection factors
    (:func:`~graspviz.preshape.models.finger_offsets`), then their wrapped distance sums
    (:func:`~graspviz.preshape.contact.fingers_distance_sum`); ``inf`` where a finger lies
    along the axis (``c_i <= c_min``)."""
    w = np.empty(xs.size)
    c = np.empty(xs.size)
    finger_offsets(x, alpha, exact, xs, ys, ox, phis, w, c)
    if c.min() <= c_min:
        return math.inf
    return fingers_distance_sum(w, -h0, c, lengths, radii, upper)


@dataclass
class Wrap:
    """Hand wrapped around the cylinder at one ``(x, alpha)``, in the paper's CMC frame.

    Attributes
    ----------
    cmc : ndarray, shape (3,)
        CMC joint position, m.
    joints : ndarray, shape (4, 4, 3)
        Finger (index, middle, ring, little) × [MCP, PIP, DIP, TIP] × xyz, m: the hand drawn
        from its MCPs, finger directions and flexions. In the exact reading these are the
        3-D joint centres; in the paper reading the paper's planar distances are not those
        of these points (see :mod:`graspviz.preshape.models`).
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
        Distances of MCP, PIP, DIP, TIP to the axis, m: Eq. 1's terms (and the TIP's).
    bounds : ndarray, shape (4, 4)
        Smallest allowed distance of each joint centre to the axis, m
        (:func:`graspviz.preshape.models.joint_bounds`).
    sweep : ndarray, shape (4,)
        Angle around the axis from the palm's contact line to the fingertip, rad (> pi/2:
        the fingertip is past the cylinder's side).
    axis_point : ndarray, shape (3,)
        The object's centre of rotation, m.
    axis_direction : ndarray, shape (3,)
        Unit direction of the axis.
    section : ndarray, shape (4, 4, 2)
        MCP, PIP, DIP, TIP of each finger in the plane perpendicular to the axis in which the
        reading wraps it, m: the axis at the origin, first coordinate along the palm (the
        perpendicular in the palm plane), second palmar; the palm at ``-h0``.
    model : str
        ``"exact"`` or ``"paper"``.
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
    section: np.ndarray | None = None
    model: str = "exact"

    @property
    def finger_wrapped(self) -> np.ndarray:
        """Per finger, shape (4,), bool: its fingertip is past the cylinder's side (sweep >
        90 degrees) and none of its links penetrates."""
        return (self.sweep > math.pi / 2) & ~np.any(self.contact == PENETRATING, axis=1)

    @property
    def wrapped(self) -> bool:
        """Every finger wraps (:attr:`finger_wrapped`)."""
        return bool(np.all(self.finger_wrapped))


@dataclass(frozen=True, eq=False)
class PlanarProblem:
    """The planar model with its inputs checked and fixed: Eq. 1 and the wrap at any
    ``(x [m], alpha [rad])``, fast (the optimiser's inner loop).

    Parameters
    ----------
    radius : float
        Cylinder radius, m.
    params : HandParams
        Hand geometry.
    gammas, betas : ndarray, shape (4,)
        Finger inclinations at the MCP and CMC-MCP link inclinations at the CMC, rad.
    object_position : tuple of 3 floats
        Object centre of rotation, m.
    model : str
        ``"exact"`` or ``"paper"``.
    """

    radius: float
    params: HandParams
    gammas: np.ndarray
    betas: np.ndarray
    object_position: tuple[float, float, float]
    model: str

    def __post_init__(self) -> None:
        cache = {
            "mcp": mcp_layout(self.params, self.model, self.betas),
            "lengths": self.params.link_lengths.tolist(),
            "upper": self.params.flexion_upper.tolist(),
            "lengths_array": np.asarray(self.params.link_lengths, dtype=float),
            "upper_array": np.asarray(self.params.flexion_upper, dtype=float),
        }
        object.__setattr__(self, "_cache", cache)

    @classmethod
    def checked(
        cls, radius: float, params: HandParams | None = None,
        inclination: float | Sequence[float] | np.ndarray = 0.0,
        object_position: Sequence[float] = PAPER_OBJECT_POSITION,
        mcp_inclination: float | Sequence[float] | np.ndarray = 0.0, model: str = "exact",
    ) -> PlanarProblem:
        """The problem from user inputs, each checked (a ``ValueError`` naming it)."""
        params = HandParams.table1() if params is None else params
        if not isinstance(params, HandParams):
            raise TypeError(f"params must be a HandParams, got {type(params).__name__}")
        gammas = finger_inclinations(inclination)
        betas = finger_inclinations(mcp_inclination, "mcp_inclination")
        finger_inclinations(gammas + betas, "mcp_inclination + inclination")
        return cls(check_radius(radius), params, gammas, betas,
                   check_object_position(object_position), check_model(model))

    @property
    def mcp(self) -> np.ndarray:
        """MCP positions relative to the CMC, shape (4, 2), m (:func:`mcp_layout`)."""
        return self._cache["mcp"]

    def alpha_domain(self) -> tuple[float, float]:
        """The open interval of ``alpha`` (rad) in which every finger can wrap: exact,
        ``|alpha - phi_i| < 90°`` for every finger direction ``phi_i``; paper, ``|alpha| <
        90°`` (``tan(alpha)`` finite)."""
        if self.model == "exact":
            phis = self.betas + self.gammas
            return float(phis.max()) - math.pi / 2, float(phis.min()) + math.pi / 2
        return -math.pi / 2, math.pi / 2

    def objective(self, x: float, alpha: float) -> float:
        """Eq. 1 at ``(x, alpha)``, m (``inf`` where a finger lies along the axis)."""
        return _objective(float(x), float(alpha), *self._objective_args())

    def _objective_args(self) -> tuple:
        """The problem's constants for :func:`_objective` (computed once)."""
        cache = self._cache
        if "objective" not in cache:
            mcp = cache["mcp"]
            pl = placement(0.0, 0.0, self.radius, self.params, self.gammas, self.betas,
                           self.object_position, self.model, mcp)
            cache["objective"] = (
                self.model == "exact", np.ascontiguousarray(mcp[:, 0], dtype=float),
                np.ascontiguousarray(mcp[:, 1], dtype=float), float(self.object_position[0]),
                np.asarray(pl.directions, dtype=float), float(pl.h0),
                cache["lengths_array"], np.asarray(pl.radii, dtype=float),
                cache["upper_array"], _C_MIN)
        return cache["objective"]

    def wrap(self, x: float, alpha: float) -> Wrap:
        """The hand wrapped at ``(x, alpha)`` (:class:`Wrap`)."""
        x, alpha = float(x), float(alpha)
        cache = self._cache
        pl = placement(x, alpha, self.radius, self.params, self.gammas, self.betas,
                       self.object_position, self.model, cache["mcp"])
        if min(pl.c) <= _C_MIN:
            raise ValueError(
                f"every finger must cross the axis to wrap it: alpha = {alpha} rad puts a "
                f"finger along the axis (finger directions {pl.directions.tolist()} rad); "
                f"allowed alpha in {self.alpha_domain()} rad"
            )
        lengths = cache["lengths"]
        ox, oy, oz = self.object_position
        h0 = pl.h0
        cmc = np.array([x, oy, oz - h0])
        joints = np.empty((4, 4, 3))
        angles = np.empty((4, 3))
        proj_angles = np.empty((4, 3))
        proj_lengths = np.empty((4, 3))
        contact = np.empty((4, 3), dtype=int)
        dists = np.empty((4, 4))
        sweep = np.empty(4)
        section = np.empty((4, 4, 2))
        for i in range(4):
            w, c = pl.w[i], pl.c[i]
            xis, zetas, th, codes, d = wrap_finger(w, h0, c, lengths, pl.radii, cache["upper"])
            g = float(pl.directions[i])
            u = np.array([math.cos(g), -math.sin(g), 0.0])
            mcp = cmc + np.array([pl.mcp[i, 0], pl.mcp[i, 1], 0.0])
            joints[i, 0] = mcp
            for k in range(3):
                joints[i, k + 1] = mcp + xis[k] * u + np.array([0.0, 0.0, zetas[k]])
            angles[i] = th
            phi_abs = np.cumsum(th)
            for k in range(3):
                proj_lengths[i, k], proj_angles[i, k] = project_link(lengths[k], phi_abs[k], c)
            contact[i] = codes
            dists[i] = d
            pw = [w] + [w + c * v for v in xis]
            pz = [-h0] + [-h0 + v for v in zetas]
            section[i] = np.column_stack([pw, pz])
            # angle swept around the axis from the palm contact line, polar angle -pi/2,
            # to the fingertip, accumulated link by link (each < pi)
            total = math.atan2(pw[0], h0)  # from the foot (0, -h0) to the MCP
            for k in range(3):
                cross = pw[k] * pz[k + 1] - pz[k] * pw[k + 1]
                dot = pw[k] * pw[k + 1] + pz[k] * pz[k + 1]
                total += math.atan2(cross, dot)
            sweep[i] = total
        bounds = np.tile(joint_bounds(self.radius, self.params, self.model), (4, 1))
        return Wrap(
            cmc=cmc, joints=joints, joint_angles=angles, projected_angles=proj_angles,
            link_projections=proj_lengths, contact=contact, distances=dists, bounds=bounds,
            sweep=sweep, axis_point=np.array([ox, oy, oz]),
            axis_direction=np.array([math.sin(alpha), math.cos(alpha), 0.0]),
            section=section, model=self.model,
        )


def _check_xa(x: float, alpha: float) -> tuple[float, float]:
    return check_real("x", x, unit="m"), check_real("alpha", alpha, unit="rad")


def objective(
    x: float,
    alpha: float,
    radius: float,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
    *,
    mcp_inclination: float | Sequence[float] | np.ndarray = 0.0,
    model: str = "exact",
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
        Finger inclinations at the MCP, rad (a float inclines the index only), see
        :func:`finger_inclinations`.
    object_position : sequence of 3 floats
        Object centre of rotation in the paper's CMC frame, m.
    mcp_inclination : float or array_like, shape (4,)
        Inclinations of the CMC-MCP links at the CMC, rad (a float: the index only).
    model : str
        ``"exact"`` (default) or ``"paper"`` (:mod:`graspviz.preshape.models`).

    Returns
    -------
    float
        ``f(x, alpha)``, m. ``inf`` if a finger lies along the axis.
    """
    x, alpha = _check_xa(x, alpha)
    problem = PlanarProblem.checked(radius, params, inclination, object_position,
                                    mcp_inclination, model)
    return problem.objective(x, alpha)


def objective_grid(
    radius: float,
    params: HandParams | None,
    xs: np.ndarray,
    alphas: np.ndarray,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
    *,
    mcp_inclination: float | Sequence[float] | np.ndarray = 0.0,
    model: str = "exact",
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
    inclination, object_position, mcp_inclination, model
        As in :func:`objective`.

    Returns
    -------
    ndarray, shape (na, nx)
        ``F[k, j] = f(xs[j], alphas[k])``, m (rows: alpha, columns: x, as ``plt.contour``
        expects with ``X, A = np.meshgrid(xs, alphas)``).
    """
    problem = PlanarProblem.checked(radius, params, inclination, object_position,
                                    mcp_inclination, model)
    xs = np.asarray(xs, dtype=float).ravel()
    alphas = np.asarray(alphas, dtype=float).ravel()
    if not (np.all(np.isfinite(xs)) and np.all(np.isfinite(alphas))):
        raise ValueError("xs and alphas must be finite")
    out = np.empty((alphas.size, xs.size))
    for k, a in enumerate(alphas.tolist()):
        for j, xv in enumerate(xs.tolist()):
            out[k, j] = problem.objective(xv, a)
    return out


def wrap_hand(
    x: float,
    alpha: float,
    radius: float,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
    *,
    mcp_inclination: float | Sequence[float] | np.ndarray = 0.0,
    model: str = "exact",
) -> Wrap:
    """Place the palm on the cylinder at ``(x, alpha)`` and wrap the fingers (Eqs. 2-7).

    Parameters are those of :func:`objective`. Returns a :class:`Wrap`.
    """
    x, alpha = _check_xa(x, alpha)
    problem = PlanarProblem.checked(radius, params, inclination, object_position,
                                    mcp_inclination, model)
    return problem.wrap(x, alpha)
