"""Seed 000: bio-inspired preshaping of a cylindrical power grasp (the paper's planar model).

The paper minimises the sum of the distances from the finger joints (MCP, PIP, DIP of the
four fingers) to the axis of a cylinder the palm rests on (Eq. 1), over the longitudinal
position ``x`` of the hand and the inclination ``alpha`` of the object's axis, with MATLAB's
``fminsearch``. Its Eqs. 2-7 came out of the PDF garbled, so this module builds a clean
geometric model with the same ingredients. What we chose, and why:

Frames and the scene (seed 000, Section 2 and Figure 2)
    Everything is expressed in the *paper's CMC frame*: origin at the initial position of the
    CMC joint, ``+x`` distal along the palm, ``+z`` palmar (towards the object), ``+y = z × x``
    (for a right hand that is the ulnar side: index at ``y < 0``, little at ``y > 0``). This is
    the hand frame of :mod:`graspviz.robots` rotated by 180 degrees about ``x``
    (:data:`T_PAPER_TO_HAND`). The object's centre of rotation is fixed at
    ``object_position = (0.095, 0, 0.10)`` m (Section 2: 9.5 cm along ``x``, 10 cm along
    ``z``; its ``y`` is the object's centre-of-mass height, which the CMC ``y`` matches).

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
    the finger planes also cross the cylinder obliquely, which is handled exactly as below.

Inclined fingers (seed 000, Eqs. 6-7)
    Finger ``i`` may be turned in the palm plane by its inclination ``gamma_i`` (positive
    towards the thumb; the paper's Figure 4 uses 20 degrees for the index): its links lie in
    the plane spanned by ``u_i = (cos g, -sin g, 0)`` and ``z``. Distances to the axis are 2-D
    distances after projecting along the axis onto the plane perpendicular to it (Eq. 6:
    "Eqs. 1-4 are still valid in the perpendicular plane"). That projection keeps the palmar
    component of a link and scales its component along ``u_i`` by
    ``c_i = cos(alpha - gamma_i) = n_p · n_o`` (``n_p = e`` the normal of the perpendicular
    plane, ``n_o`` the normal of the finger's plane). A link of length ``a`` at the absolute
    flexion angle ``phi_o`` (in its own plane, measured from the palm) projects to length
    ``l = a sqrt(c² cos² phi_o + sin² phi_o)`` at the angle ``phi`` with
    ``tan(phi_o) = c tan(phi)`` (Eq. 7; for a link lying flat, ``l = a c``, the paper's
    projection, and the mapping is the design note's ``tan phi_o = tan phi * l / a``). The
    mapping is exact, so a wrap found in the projected plane is a valid wrap in 3-D.

The wrap (our reading of Eqs. 2-4)
    Each link is a capsule of diameter ``t_j`` around its centre line; the cylinder and the
    capsule touch exactly when the centre-line segment comes within ``R_j = r + t_j/2`` of the
    axis. Joints are flexed in order MCP, PIP, DIP; each joint's flexion is the *smallest*
    angle in its range at which its distal link touches, computed in closed form rather than
    by stepping: the projected link first becomes tangent to the circle of radius ``R_j``
    when the angle between the link and the direction to the axis is ``asin(R_j / rho)``
    (``rho`` = the joint's distance to the axis); if the tangent point lies within the link,
    that is the contact. Otherwise the link is too short and its end touches later: with
    ``c = 1`` that angle follows from the law of cosines, with ``c != 1`` from a bracketed
    Newton root of ``|P + a (c cos phi_o, sin phi_o)| = R_j``. If no contact occurs within
    the joint's range, the joint stops at its limit. Flexion is positive towards the object,
    the limits are 0 to 90 degrees.

The objective (seed 000, Eq. 1)
    ``f(x, alpha) = sum_i sum_j dist_j^i``: the 3-D distances of the MCP, PIP and DIP joint
    centres of the four fingers to the axis (metres). Minimised with Nelder-Mead exactly as
    MATLAB's ``fminsearch`` (see :func:`graspviz.optim.nelder_mead`).

"Can the hand wrap it?"
    A cylinder counts as wrapped when every fingertip has passed the side of the cylinder,
    i.e. it is beyond the plane through the axis parallel to the palm (its angular sweep
    around the axis from the palm contact exceeds 90 degrees), so the fingers can press the
    object back into the palm. :func:`can_wrap` judges it for fingers perpendicular to the
    axis (they reach furthest round) at the best ``x``; :func:`largest_wrappable_radius`
    finds the largest such radius by bisection; larger cylinders raise
    :class:`CannotWrapError`. Every result also carries ``wrap.wrapped`` at its optimum.

The range of ``alpha``
    Eq. 1 alone is ill-posed in ``alpha``: it keeps decreasing as the fingers turn towards
    the axis (at 90 degrees they lie along the cylinder, every joint near the surface, and
    nothing wraps). The optimiser therefore keeps ``|alpha| <= 45`` degrees (a diagonal
    grasp, the axis running at most half-way from across the fingers to along them) with a
    linear penalty outside, so Nelder-Mead stays unconstrained as ``fminsearch``. On the
    paper's case the minimum is interior (about -33 degrees: the axis runs from the
    hypothenar towards the index base, the human diagonal volar grasp).

Distal thickness. Table 1 prints ``t3 = 25 mm`` for the distal phalanx, the same as the palm
and more than three times the medial 7.5 mm: almost surely a typo. We default to 7 mm (as the
project's human-like hand, ``robots/humanlike_hand.json``); ``HandParams.table1(printed=True)``
selects the printed value.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from .errors import CannotWrapError
from .optim import NelderMeadHistory, NelderMeadResult, nelder_mead

__all__ = [
    "ALPHA_MAX",
    "CannotWrapError",
    "FIGURE4_INCLINATION",
    "FINGER_NAMES",
    "HandParams",
    "NelderMeadHistory",
    "NelderMeadResult",
    "OptimumFields",
    "PAPER_OBJECT_POSITION",
    "PreshapeConvergenceWarning",
    "PreshapeResult",
    "T_PAPER_TO_HAND",
    "Wrap",
    "can_wrap",
    "finger_inclinations",
    "largest_wrappable_radius",
    "nelder_mead",
    "objective",
    "objective_grid",
    "optimize_power_grasp",
    "project_link",
    "unproject_angle",
    "wrap_hand",
]

#: Finger order of the paper's index ``i = 1..4``.
FINGER_NAMES: tuple[str, ...] = ("index", "middle", "ring", "little")

#: Object centre of rotation in the paper's CMC frame, metres (seed 000, Section 2).
PAPER_OBJECT_POSITION: tuple[float, float, float] = (0.095, 0.0, 0.10)

#: The index finger's inclination of the paper's Figure 4, radians (20 degrees).
FIGURE4_INCLINATION: float = math.radians(20.0)

#: Homogeneous transform from the paper's CMC frame (x distal, y ulnar, z palmar) to the
#: hand frame of :mod:`graspviz.robots` (x distal, y radial, z dorsal): a half turn about x.
T_PAPER_TO_HAND: np.ndarray = np.diag([1.0, -1.0, -1.0, 1.0])

#: Distal link thickness printed in Table 1 (almost surely a typo), metres.
TABLE1_PRINTED_DISTAL_THICKNESS = 0.025
#: Distal link thickness we use by default, metres.
DEFAULT_DISTAL_THICKNESS = 0.007

# Contact codes of one link (see PreshapeResult.contact).
LIMIT, CONTACT, PENETRATING = 0, 1, 2


class PreshapeConvergenceWarning(RuntimeWarning):
    """Nelder-Mead stopped at its iteration or evaluation limit before converging."""


# --------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class HandParams:
    """Geometry of the paper's four-finger hand (seed 000, Table 1), in metres and radians.

    Parameters
    ----------
    palm_length : float
        ``a0``, CMC-MCP link (palm) length, m. Table 1: 0.075.
    link_lengths : ndarray, shape (3,)
        ``a1, a2, a3``: proximal, medial, distal link lengths, m. Table 1: 0.045, 0.025, 0.023.
    palm_thickness : float
        ``t0``, palm thickness, m. Table 1: 0.025. Joint centres lie on the palm's centre
        plane, so the palmar surface is ``t0/2`` from them.
    link_thickness : ndarray, shape (3,)
        ``t1, t2, t3``: proximal, medial, distal link thickness (diameter of the link's
        capsule), m. Table 1: 0.010, 0.0075 and 0.025 as printed (we default to 0.007).
    mcp_positions : ndarray, shape (4, 2)
        ``(x, y)`` of the index, middle, ring, little MCP joints in the paper's CMC frame
        (x distal, y ulnar), m. Table 1 gives no lateral spacing: we take the project's
        human-like hand (``robots/humanlike_hand.json``): all at ``x = a0``,
        ``y = -0.025, 0, 0.020, 0.038``.
    flexion_upper : ndarray, shape (3,)
        Upper flexion limits of MCP, PIP, DIP, rad (pi/2 for a human-like hand). The lower
        limits are 0: fingers start straight, in the palm's plane.
    """

    palm_length: float = 0.075
    link_lengths: np.ndarray = field(default_factory=lambda: np.array([0.045, 0.025, 0.023]))
    palm_thickness: float = 0.025
    link_thickness: np.ndarray = field(
        default_factory=lambda: np.array([0.010, 0.0075, DEFAULT_DISTAL_THICKNESS])
    )
    mcp_positions: np.ndarray = field(
        default_factory=lambda: np.array(
            [[0.075, -0.025], [0.075, 0.0], [0.075, 0.020], [0.075, 0.038]]
        )
    )
    flexion_upper: np.ndarray = field(default_factory=lambda: np.full(3, math.pi / 2))

    def __post_init__(self) -> None:
        for name, shape in (
            ("link_lengths", (3,)),
            ("link_thickness", (3,)),
            ("mcp_positions", (4, 2)),
            ("flexion_upper", (3,)),
        ):
            value = np.array(getattr(self, name), dtype=float)
            if value.shape != shape:
                raise ValueError(f"HandParams.{name} must have shape {shape}, got {value.shape}")
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        for name in ("palm_length", "palm_thickness"):
            value = float(getattr(self, name))
            object.__setattr__(self, name, value)
        for name in (
            "palm_length", "palm_thickness", "link_lengths", "link_thickness", "mcp_positions",
            "flexion_upper",
        ):
            value = np.asarray(getattr(self, name))
            if not np.all(np.isfinite(value)):
                raise ValueError(f"HandParams.{name} must be finite, got {value}")
        for name in ("palm_length", "palm_thickness", "link_lengths", "link_thickness"):
            value = np.asarray(getattr(self, name))
            if np.any(value <= 0):
                raise ValueError(
                    f"HandParams.{name} must be > 0 m, got {value}; allowed range (0, inf)"
                )
        if np.any(self.flexion_upper < 0) or np.any(self.flexion_upper > math.pi):
            raise ValueError(
                f"HandParams.flexion_upper must be in [0, pi] rad, got {self.flexion_upper}"
            )

    @classmethod
    def table1(cls, printed: bool = False) -> HandParams:
        """Table 1 of seed 000.

        Parameters
        ----------
        printed : bool
            ``False`` (default): distal thickness ``t3 = 7 mm`` (our correction of the typo).
            ``True``: ``t3 = 25 mm`` exactly as printed.
        """
        t3 = TABLE1_PRINTED_DISTAL_THICKNESS if printed else DEFAULT_DISTAL_THICKNESS
        return cls(link_thickness=np.array([0.010, 0.0075, t3]))

    def with_distal_thickness(self, thickness: float) -> HandParams:
        """A copy with another distal link thickness ``t3``, m."""
        t = np.array(self.link_thickness)
        t[2] = thickness
        return replace(self, link_thickness=t)


def finger_inclinations(inclination: float | Sequence[float] | np.ndarray) -> np.ndarray:
    """Per-finger inclinations, shape (4,), rad.

    A scalar inclines the index finger only (the paper's Figure 4); a sequence of four gives
    index, middle, ring, little. Positive turns a finger in the palm plane towards the thumb.
    """
    value = np.asarray(inclination, dtype=float)
    if value.ndim == 0:
        out = np.zeros(4)
        out[0] = value
    elif value.shape == (4,):
        out = value.copy()
    else:
        raise ValueError(
            f"inclination must be a float (index finger) or have shape (4,), got {value.shape}"
        )
    if not np.all(np.isfinite(out)) or np.any(np.abs(out) >= math.radians(80)):
        raise ValueError(
            f"inclination must be finite with |inclination| < 80 deg (1.396 rad), got {out} rad"
        )
    return out


def _check_radius(radius: float) -> float:
    radius = float(radius)
    if not math.isfinite(radius) or radius <= 0.0:
        raise ValueError(f"radius must be a finite value > 0 m, got {radius}; allowed (0, inf)")
    return radius


# --------------------------------------------------------------------------------------
# Eqs. 6-7: projection into the plane perpendicular to the axis
# --------------------------------------------------------------------------------------


def project_link(length: float, phi_o: float, c: float) -> tuple[float, float]:
    """Project a finger link into the plane perpendicular to the object axis (Eq. 6).

    Parameters
    ----------
    length : float
        Link length ``a``, m.
    phi_o : float
        Absolute flexion angle of the link in its finger's own plane (0 = along the palm), rad.
    c : float
        ``n_p · n_o = cos(alpha - gamma)``, the cosine between the finger's plane and the
        plane perpendicular to the axis, in ``(0, 1]``.

    Returns
    -------
    l : float
        Projected length, m: ``a sqrt(c² cos² phi_o + sin² phi_o)`` (``a c`` when flat).
    phi : float
        Projected angle, rad: ``atan2(sin phi_o, c cos phi_o)``.
    """
    cx, sz = c * math.cos(phi_o), math.sin(phi_o)
    return length * math.hypot(cx, sz), math.atan2(sz, cx)


def unproject_angle(phi: float, c: float) -> float:
    """Map a projected angle back to the finger's own plane (Eq. 7): ``tan phi_o = c tan phi``.

    Parameters
    ----------
    phi : float
        Absolute link angle in the perpendicular plane, rad.
    c : float
        ``cos(alpha - gamma)`` in ``(0, 1]``.

    Returns
    -------
    float
        ``phi_o`` in the same quadrant as ``phi``, rad.
    """
    return math.atan2(c * math.sin(phi), math.cos(phi))


# --------------------------------------------------------------------------------------
# The wrap: closed-form circle/segment contact per link
# --------------------------------------------------------------------------------------

_TWO_PI = 2.0 * math.pi


def _segment_distance(w: float, z: float, dw: float, dz: float) -> float:
    """Distance from the origin to the segment from (w, z) to (w + dw, z + dz)."""
    t = -(w * dw + z * dz) / (dw * dw + dz * dz)
    t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
    return math.hypot(w + t * dw, z + t * dz)


def _bracket_root(w: float, z: float, length: float, c: float, rr: float, lo: float,
                  hi: float) -> float:
    """Root of g(p) = |(w + c L cos p, z + L sin p)|² - R² with g(lo) > 0 >= g(hi).

    Safeguarded Newton (bisection whenever a step leaves the bracket); returns the outside
    end of the final bracket (``g > 0``: no penetration), within about 1e-12 rad of the root.
    Newton usually converges from one side, so the bracket alone need not shrink: once a
    step is below 1e-13 rad the point 1e-12 rad before the root estimate is tried as the
    outside end (a few evaluations instead of the full 60 iterations).
    """
    cl = c * length
    p = 0.5 * (lo + hi)
    for _ in range(60):
        cp, sp = math.cos(p), math.sin(p)
        ew, ez = w + cl * cp, z + length * sp
        gp = ew * ew + ez * ez - rr
        if gp > 0.0:
            lo = p
        else:
            hi = p
        if hi - lo < 1e-12:
            break
        dg = 2.0 * (ez * length * cp - ew * cl * sp)
        step = p - gp / dg if dg != 0.0 else 0.5 * (lo + hi)
        if lo < step < hi:
            if abs(step - p) < 1e-13:  # converged: close the bracket from outside
                q = step - 1e-12
                if q <= lo:
                    break
                gq = (w + cl * math.cos(q)) ** 2 + (z + length * math.sin(q)) ** 2 - rr
                if gq > 0.0:
                    lo = q
                    break
            p = step
        else:
            p = 0.5 * (lo + hi)
    return lo


def _point_contact(w: float, z: float, rho: float, p: float, length: float, c: float,
                   rad: float, p_max: float) -> float | None:
    """First finger-plane angle in [p, p_max] at which the point ``length`` along the link
    (projected direction ``(c cos, sin)``) reaches the circle ``rad``: closed form (law of
    cosines) for ``c = 1``, a bracketed Newton root otherwise.
    """
    cl = c * length
    if (w + cl * math.cos(p)) ** 2 + (z + length * math.sin(p)) ** 2 <= rad * rad:
        return p
    if c == 1.0:
        # law of cosines: inside while the angle to -P is below beta
        cos_beta = (rho * rho + length * length - rad * rad) / (2.0 * length * rho)
        if cos_beta > 1.0 or cos_beta < -1.0:
            return None
        beta = math.acos(cos_beta)
        lo_d = math.pi + beta - _TWO_PI
        d = (p - math.atan2(z, w) - lo_d) % _TWO_PI + lo_d
        p_e = p + max(0.0, math.pi - beta - d)
        return p_e if p_e <= p_max else None
    g_hi = (w + cl * math.cos(p_max)) ** 2 + (z + length * math.sin(p_max)) ** 2 - rad * rad
    if g_hi <= 0.0:
        return _bracket_root(w, z, length, c, rad * rad, p, p_max)
    # outside at both ends: look for a dip in between (the point's path is an ellipse)
    n = 12
    prev = p
    for k in range(1, n + 1):
        q = p + (p_max - p) * k / n
        if (w + cl * math.cos(q)) ** 2 + (z + length * math.sin(q)) ** 2 <= rad * rad:
            return _bracket_root(w, z, length, c, rad * rad, prev, q)
        prev = q
    return None


def _piece_contact(w: float, z: float, rho: float, delta_base: float, p0: float, phi0: float,
                   c: float, near: float, far: float, rad: float, p_max: float,
                   check_near: bool) -> float | None:
    """First angle in [p0, p_max] at which the piece [near, far] of the straight probe
    (finger-plane distances from the pivot ``(w, z)``) comes within ``rad`` of the axis.

    Closed form for the tangent contact: the projected line through the pivot touches the
    circle when its angle to the pivot's position vector is ``pi - asin(rad / rho)``; the
    touch counts if the tangent point ``sqrt(rho² - rad²)`` lies on the piece. Otherwise the
    piece's far end touches later (:func:`_point_contact`). A near-end touch is only possible
    first when the piece is thicker than the one before it (``check_near``).
    """
    if rho <= rad:  # the pivot is inside this piece's circle: only its near end can touch
        if not check_near:
            return None
        return _point_contact(w, z, rho, p0, near, c, rad, p_max)
    asr = math.asin(rad / rho)
    d_t = math.pi - asr
    lo_d = d_t + 2.0 * asr - _TWO_PI
    d0 = (delta_base - lo_d) % _TWO_PI + lo_d
    if d0 <= d_t:
        phi_t = phi0 + (d_t - d0)
        turn = (unproject_angle(phi_t, c) - p0) % _TWO_PI  # Eq. 7 back to the finger
        p_t = p0 + (0.0 if turn > _TWO_PI - 1e-9 else turn)  # (rounding below 0)
        if p_t > p_max:
            return None
        lam = math.hypot(c * math.cos(p_t), math.sin(p_t))  # projected / true length
        s2 = rho * rho - rad * rad
        if s2 < (lam * near) ** 2:
            if not check_near:
                return None  # an earlier, thicker piece touches first
            return _point_contact(w, z, rho, p0, near, c, rad, p_max)
        if s2 <= (lam * far) ** 2:
            return p_t
        return _point_contact(w, z, rho, p_t, far, c, rad, p_max)
    # the line already reaches the circle: the piece lies before it (its far end touches
    # next) or, if thicker than the piece before, beyond it (its near end may touch)
    p_far = _point_contact(w, z, rho, p0, far, c, rad, p_max)
    if check_near:
        p_near = _point_contact(w, z, rho, p0, near, c, rad, p_max)
        if p_near is not None and (p_far is None or p_near < p_far):
            return p_near
    return p_far


def _joint_flexion(w: float, z: float, phi_prev: float, c: float, lengths: Sequence[float],
                   radii: Sequence[float], upper: float) -> tuple[float, int, int]:
    """Flexion of one joint, the finger distal to it held straight (our reading of Eqs. 2-4).

    The joint at ``(w, z)`` (perpendicular plane, axis at the origin, m) turns the rest of
    the finger, straight, towards the object until a piece of it touches: the smallest
    flexion in ``[0, upper]`` over the pieces ``k`` of lengths ``lengths[k]`` and bounds
    ``radii[k]`` (its own link first). ``phi_prev``: absolute finger-plane angle of the link
    before, rad. Returns the flexion, rad, LIMIT / CONTACT / PENETRATING, and the piece
    that touches (-1 at the limit).
    """
    rho = math.hypot(w, z)
    p0 = phi_prev
    cp, sp = math.cos(p0), math.sin(p0)
    dw, dz = c * cp, sp
    # the straight finger must not touch already (then the joint is blocked)
    near = 0.0
    for k in range(len(lengths)):
        far = near + lengths[k]
        d = _segment_distance(w + near * dw, z + near * dz, lengths[k] * dw, lengths[k] * dz)
        if d <= radii[k] + 1e-12:
            return 0.0, (CONTACT if d >= radii[k] - 1e-9 else PENETRATING), k
        near = far
    p_max = phi_prev + upper
    phi0 = math.atan2(sp, dw)  # Eq. 7, projected direction
    delta_base = phi0 - math.atan2(z, w)
    best, piece = p_max, -1
    near = 0.0
    for k in range(len(lengths)):
        far = near + lengths[k]
        check_near = k > 0 and radii[k] > radii[k - 1]
        p_k = _piece_contact(w, z, rho, delta_base, p0, phi0, c, near, far, radii[k], best,
                             check_near)
        if p_k is not None and p_k <= best:
            best, piece = p_k, k
        near = far
    if piece < 0:
        return upper, LIMIT, -1
    return best - phi_prev, CONTACT, piece


def _wrap_chain(
    w: float,
    z: float,
    phi: float,
    c: float,
    lengths: Sequence[float],
    radii: Sequence[float],
    upper: Sequence[float],
) -> tuple[list[float], list[float], list[float], list[int], list[float]]:
    """Wrap one planar finger chain joint by joint, proximal to distal.

    The chain's first joint sits at ``(w, z)`` in the plane perpendicular to the axis (axis
    at the origin, m), its links are straight in a row at the finger-plane angle ``phi``
    (rad, measured from the plane's in-palm direction towards the closing direction, whose
    projections are ``(c, 0)`` and ``(0, 1)``). Each joint ``j`` flexes by at most
    ``upper[j]`` rad (:func:`_joint_flexion`). Also used by :mod:`graspviz.preshape3d` for
    every planar finger of a Pinocchio hand.

    Returns, for the joints after the first and the tip: the finger-plane displacements
    ``xi`` (in-palm direction) and ``zeta`` (closing direction) from the first joint, m; the
    flexions, rad; their contact codes; and the distances of every joint and the tip to the
    axis, m (``len(lengths) + 1`` values).
    """
    xi = zeta = 0.0
    xis: list[float] = []
    zetas: list[float] = []
    angles: list[float] = []
    codes: list[int] = []
    dists = [math.hypot(w, z)]
    for j in range(len(lengths)):
        theta, code, _ = _joint_flexion(w, z, phi, c, lengths[j:], radii[j:], upper[j])
        phi += theta
        a = lengths[j]
        dxi, dzeta = a * math.cos(phi), a * math.sin(phi)
        xi += dxi
        zeta += dzeta
        w += c * dxi
        z += dzeta
        xis.append(xi)
        zetas.append(zeta)
        angles.append(theta)
        codes.append(code)
        dists.append(math.hypot(w, z))
    return xis, zetas, angles, codes, dists


def _wrap_finger(
    w_mcp: float,
    h0: float,
    c: float,
    lengths: Sequence[float],
    radii: Sequence[float],
    upper: Sequence[float],
) -> tuple[list[float], list[float], list[float], list[int], list[float]]:
    """Wrap one finger of the paper's hand joint by joint, MCP, PIP, DIP.

    The MCP at ``w_mcp`` along the perpendicular and ``h0`` below the axis, the finger
    straight along the palm. Returns, for PIP, DIP, TIP: the finger-plane coordinates ``xi``
    (along the finger's palm direction from the MCP) and ``zeta`` (palmar), m; the MCP, PIP,
    DIP flexions, rad; their contact codes; and the distances of MCP, PIP, DIP, TIP to the
    axis, m.
    """
    return _wrap_chain(w_mcp, -h0, 0.0, c, lengths, radii, upper)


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


def _objective(
    x: float, alpha: float, radius: float, params: HandParams, gammas: np.ndarray,
    object_position: Sequence[float],
) -> float:
    h0, cs, ws = _hand_setup(x, alpha, radius, params, gammas, object_position)
    lengths = params.link_lengths.tolist()
    radii = (radius + 0.5 * params.link_thickness).tolist()
    upper = params.flexion_upper.tolist()
    total = 0.0
    for i in range(4):
        if cs[i] <= 1e-9:
            return math.inf  # the finger lies along the axis: no wrap
        dists = _wrap_finger(ws[i], h0, cs[i], lengths, radii, upper)[4]
        total += dists[0] + dists[1] + dists[2]  # Eq. 1: MCP + PIP + DIP
    return total


#: Largest axis inclination the optimiser explores, rad (45 degrees), see the module notes.
ALPHA_MAX: float = math.radians(45.0)

#: Default starting inclination of the optimiser, rad (-22.5 degrees).
DEFAULT_ALPHA0: float = -ALPHA_MAX / 2

#: Slope of the penalty outside ``|alpha| <= alpha_max``, m/rad.
_ALPHA_PENALTY = 1.0


def _objective_bounded(
    x: float, alpha: float, radius: float, params: HandParams, gammas: np.ndarray,
    object_position: Sequence[float], alpha_max: float,
) -> float:
    """Eq. 1 with ``alpha`` clipped to ``[-alpha_max, alpha_max]`` plus a linear penalty."""
    excess = abs(alpha) - alpha_max
    if excess > 0.0:
        alpha = math.copysign(alpha_max, alpha)
        return _objective(x, alpha, radius, params, gammas, object_position) + (
            _ALPHA_PENALTY * excess
        )
    return _objective(x, alpha, radius, params, gammas, object_position)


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
    radius = _check_radius(radius)
    x, alpha = float(x), float(alpha)
    if not (math.isfinite(x) and math.isfinite(alpha)):
        raise ValueError(f"x and alpha must be finite, got x={x} m, alpha={alpha} rad")
    return _objective(x, alpha, radius, params, finger_inclinations(inclination), object_position)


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
    radius = _check_radius(radius)
    xs = np.asarray(xs, dtype=float).ravel()
    alphas = np.asarray(alphas, dtype=float).ravel()
    if not (np.all(np.isfinite(xs)) and np.all(np.isfinite(alphas))):
        raise ValueError("xs and alphas must be finite")
    gammas = finger_inclinations(inclination)
    out = np.empty((alphas.size, xs.size))
    for k, a in enumerate(alphas.tolist()):
        for j, xv in enumerate(xs.tolist()):
            out[k, j] = _objective(xv, a, radius, params, gammas, object_position)
    return out


# --------------------------------------------------------------------------------------
# Hand configuration at (x, alpha)
# --------------------------------------------------------------------------------------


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
    radius = _check_radius(radius)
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
        xis, zetas, th, codes, d = _wrap_finger(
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


# --------------------------------------------------------------------------------------
# The optimisation of the paper
# --------------------------------------------------------------------------------------


@dataclass
class OptimumFields:
    """What every preshape optimum reports (planar :class:`PreshapeResult` and the 3-D
    :class:`graspviz.preshape3d.PreshapeResult3D`): the optimum ``x`` (m) and ``alpha``
    (rad), Eq. 1 there (m), the joints, the Nelder-Mead history and its counts."""

    x: float
    alpha: float
    objective: float
    joints: np.ndarray
    joint_angles: np.ndarray
    history: NelderMeadHistory
    n_evaluations: int
    n_iterations: int
    converged: bool
    message: str


@dataclass
class PreshapeResult(OptimumFields):
    """Optimal power-grasp preshape (seed 000, Figures 3 and 4), paper's CMC frame.

    Attributes
    ----------
    x : float
        Optimal CMC x-coordinate, m.
    alpha : float
        Optimal inclination of the object's axis from the hand's y axis, rad.
    objective : float
        Eq. 1 at the optimum, m.
    joints : ndarray, shape (4, 4, 3)
        Finger (index, middle, ring, little) × [MCP, PIP, DIP, TIP] × xyz, m.
    joint_angles : ndarray, shape (4, 3)
        MCP, PIP, DIP flexion of each finger in its own plane, rad.
    history : NelderMeadHistory
        Every iteration's simplex (vertices ``(x, alpha)``) and values.
    n_evaluations : int
        Objective evaluations.
    n_iterations : int
        Nelder-Mead iterations (scipy's ``nit``).
    converged : bool
        Whether the tolerances were met before the iteration/evaluation limits.
    message : str
        The optimiser's message.
    radius : float
        Cylinder radius, m.
    inclination : ndarray, shape (4,)
        Finger inclinations, rad.
    wrap : Wrap
        The full hand configuration at the optimum (CMC, contacts, projections, sweep).
    params : HandParams
        The hand used.
    """

    radius: float
    inclination: np.ndarray
    wrap: Wrap
    params: HandParams

    @property
    def cmc(self) -> np.ndarray:
        """CMC position at the optimum, shape (3,), m."""
        return self.wrap.cmc

    def wraps_at(self, k: int) -> Wrap:
        """The hand at the best vertex of iteration ``k`` (for animations)."""
        x, alpha = self.history.simplices[k, 0]
        return wrap_hand(x, alpha, self.radius, self.params, self.inclination)


def optimize_power_grasp(
    radius: float = 0.0255,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    x0: Sequence[float] | np.ndarray | None = None,
    *,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
    alpha_max: float = ALPHA_MAX,
    fix_alpha: float | None = None,
    check_wrap: bool = True,
    maxiter: int | None = None,
) -> PreshapeResult:
    """Minimise Eq. 1 over ``(x, alpha)`` with Nelder-Mead as ``fminsearch`` (seed 000).

    The paper's planar model only; a Pinocchio hand in 3-D is
    :func:`graspviz.preshape3d.optimize_power_grasp_3d`.

    Parameters
    ----------
    radius : float
        Cylinder radius, m (Table 1: 0.0255).
    params : HandParams, optional
        Hand geometry; default :meth:`HandParams.table1`.
    inclination : float or array_like, shape (4,)
        Finger inclinations, rad (a float inclines the index; Figure 4: 20 degrees).
    x0 : array_like, shape (2,), optional
        Starting ``(x [m], alpha [rad])``; default ``(0, -pi/8)``: the hand's initial position
        and a diagonal grasp half-way to ``-alpha_max`` (the axis from the hypothenar towards
        the index). ``alpha = 0`` is a saddle of Eq. 1 (symmetric fingers), on which
        Nelder-Mead from ``(0, 0)`` can stall.
    object_position : sequence of 3 floats
        Object centre of rotation, paper's CMC frame, m.
    alpha_max : float
        ``|alpha|`` is kept within ``alpha_max``, rad (default 45 degrees), by a linear penalty
        of 1 m/rad outside it (Eq. 1 keeps falling as the fingers turn along the axis, which
        is no power grasp; see the module notes).
    fix_alpha : float, optional
        Keep ``alpha`` at this value, rad, and optimise ``x`` only (a 1-D Nelder-Mead); e.g.
        ``0`` for fingers perpendicular to the axis (Figure 1a).
    check_wrap : bool
        Raise :class:`CannotWrapError` if the hand cannot wrap this radius.
    maxiter : int, optional
        Nelder-Mead iteration limit (default ``200 n`` as fminsearch).

    Returns
    -------
    PreshapeResult
        ``converged`` is ``False`` (and a :class:`PreshapeConvergenceWarning` is issued) when
        the optimiser hit its limits.

    Raises
    ------
    ValueError
        Non-positive or non-finite radius, non-finite ``x0``, bad inclination.
    CannotWrapError
        The cylinder is larger than :func:`largest_wrappable_radius`.
    """
    params = HandParams.table1() if params is None else params
    radius = _check_radius(radius)
    gammas = finger_inclinations(inclination)
    n_var = 2 if fix_alpha is None else 1
    if x0 is None:
        start = np.array([0.0, DEFAULT_ALPHA0][:n_var])
    else:
        start = np.asarray(x0, dtype=float).ravel()
    if start.shape != (n_var,) or not np.all(np.isfinite(start)):
        what = "2 finite values (x [m], alpha [rad])" if n_var == 2 else "1 finite x [m]"
        raise ValueError(f"x0 must be {what}, got {x0}")
    alpha_max = float(alpha_max)
    if not 0.0 <= alpha_max < math.pi / 2:
        raise ValueError(f"alpha_max must be in [0, pi/2) rad, got {alpha_max}")
    if fix_alpha is not None:
        fix_alpha = float(fix_alpha)
        if not abs(fix_alpha) < math.pi / 2:
            raise ValueError(f"fix_alpha must be finite in (-pi/2, pi/2) rad, got {fix_alpha}")
    if check_wrap:
        largest = largest_wrappable_radius(params)
        if radius > largest:
            raise CannotWrapError(radius, largest)

    if fix_alpha is None:

        def f(v: np.ndarray) -> float:
            return _objective_bounded(
                v[0], v[1], radius, params, gammas, object_position, alpha_max
            )

    else:
        a_fixed = fix_alpha

        def f(v: np.ndarray) -> float:
            return _objective(v[0], a_fixed, radius, params, gammas, object_position)

    res = nelder_mead(f, start, maxiter=maxiter)
    if fix_alpha is not None:  # report the history as (x, alpha) pairs all the same
        h = res.history
        sims = np.concatenate([h.simplices, np.full(h.simplices.shape, fix_alpha)], axis=2)
        res.history = NelderMeadHistory(sims, h.values, h.steps)
        res.x = np.array([res.x[0], fix_alpha])
    if not res.success:
        warnings.warn(
            f"optimize_power_grasp did not converge: {res.message}",
            PreshapeConvergenceWarning,
            stacklevel=2,
        )
    x_opt, a_opt = float(res.x[0]), float(np.clip(res.x[1], -alpha_max, alpha_max))
    if fix_alpha is not None:
        a_opt = fix_alpha
    wrap = wrap_hand(x_opt, a_opt, radius, params, gammas, object_position)
    return PreshapeResult(
        x=x_opt, alpha=a_opt,
        objective=_objective(x_opt, a_opt, radius, params, gammas, object_position),
        joints=wrap.joints, joint_angles=wrap.joint_angles, history=res.history,
        n_evaluations=res.nfev,
        n_iterations=res.nit, converged=res.success, message=res.message, radius=radius,
        inclination=gammas, wrap=wrap, params=params,
    )


def can_wrap(radius: float, params: HandParams | None = None) -> bool:
    """Whether the hand wraps a cylinder of this radius.

    Judged for the grasp that reaches furthest round, fingers perpendicular to the axis
    (``alpha = 0``, no inclination; inclining a finger shortens its projection) at the ``x``
    that minimises Eq. 1: wrapped when every fingertip is past the cylinder's side (its
    sweep from the palm contact exceeds 90 degrees), so the fingers can press the object
    back into the palm, and no link penetrates.
    """
    params = HandParams.table1() if params is None else params
    res = optimize_power_grasp(radius, params, fix_alpha=0.0, check_wrap=False)
    return res.wrap.wrapped


def largest_wrappable_radius(
    params: HandParams | None = None, lo: float = 0.01, hi: float = 0.2, tol: float = 1e-5
) -> float:
    """Largest cylinder radius the hand wraps (see :func:`can_wrap`), m, by bisection.

    Parameters
    ----------
    params : HandParams, optional
        Hand geometry; default Table 1.
    lo, hi : float
        Bracket, m: the hand must wrap ``lo`` and not ``hi``.
    tol : float
        Bracket width at which to stop, m.

    The result is cached per process, keyed by every geometric parameter *and* the
    bracket and tolerance (a result found with another bracket is another answer), so it
    does not depend on which calls came first.
    """
    params = HandParams.table1() if params is None else params
    lo, hi, tol = float(lo), float(hi), float(tol)
    key = (*_params_key(params), lo, hi, tol)
    if key in _LARGEST_CACHE:
        return _LARGEST_CACHE[key]
    if not can_wrap(lo, params):
        raise ValueError(f"the hand does not wrap even radius lo = {lo} m")
    if can_wrap(hi, params):
        _LARGEST_CACHE[key] = hi
        return hi
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if can_wrap(mid, params):
            lo = mid
        else:
            hi = mid
    _LARGEST_CACHE[key] = lo
    return lo


_LARGEST_CACHE: dict[tuple, float] = {}


def _params_key(params: HandParams) -> tuple:
    return (
        params.palm_length, params.palm_thickness, *params.link_lengths.tolist(),
        *params.link_thickness.tolist(), *params.mcp_positions.ravel().tolist(),
        *params.flexion_upper.tolist(),
    )
