"""The planar contact geometry of seed 000: one finger wrapping a cylinder, in closed form.

Seen along the object's axis, a finger is a chain of straight links in the plane
perpendicular to the axis and the cylinder a circle (seed 000, Eqs. 2-7). This module
holds that 2-D geometry, with no hand and no optimiser in it: the projection of a link
into that plane and back (Eqs. 6-7, :func:`project_link`, :func:`unproject_angle`), the
closed-form first contact of a link with the circle, and the wrap of one chain joint by
joint (:func:`wrap_chain`; :func:`wrap_finger` for a finger of the paper's hand). Lengths in
metres, angles in radians. The planar model (:mod:`graspviz.preshape.planar`) wraps the
paper's four fingers with it, and the 3-D hands (:mod:`graspviz.preshape.closing`) every
finger that is a planar chain.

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

The kernels (the contacts, one joint's flexion, Eq. 1's sums) are written once and
compiled through :func:`graspviz._jit.njit`; "no contact" is ``nan`` in them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from .._jit import njit

__all__ = [
    "CONTACT",
    "LIMIT",
    "PENETRATING",
    "chain_distance_sum",
    "fingers_distance_sum",
    "project_link",
    "unproject_angle",
    "wrap_chain",
    "wrap_finger",
]

#: Contact codes of one link (see :attr:`graspviz.preshape.Wrap.contact`): stopped at its
#: joint limit, touches the cylinder, penetrates it (never expected; a flag for bad geometry).
LIMIT, CONTACT, PENETRATING = 0, 1, 2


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


@njit(cache=True)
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


@njit(cache=True)
def _segment_distance(w: float, z: float, dw: float, dz: float) -> float:
    """Distance from the origin to the segment from (w, z) to (w + dw, z + dz)."""
    t = -(w * dw + z * dz) / (dw * dw + dz * dz)
    t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
    return math.hypot(w + t * dw, z + t * dz)


@njit(cache=True)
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


@njit(cache=True)
def _point_contact(w: float, z: float, rho: float, p: float, length: float, c: float,
                   rad: float, p_max: float) -> float:
    """First finger-plane angle in [p, p_max] at which the point ``length`` along the link
    (projected direction ``(c cos, sin)``) reaches the circle ``rad``: closed form (law of
    cosines) for ``c = 1``, a bracketed Newton root otherwise; ``nan`` if none.
    """
    cl = c * length
    if (w + cl * math.cos(p)) ** 2 + (z + length * math.sin(p)) ** 2 <= rad * rad:
        return p
    if c == 1.0:
        # law of cosines: inside while the angle to -P is below beta
        cos_beta = (rho * rho + length * length - rad * rad) / (2.0 * length * rho)
        if cos_beta > 1.0 or cos_beta < -1.0:
            return math.nan
        beta = math.acos(cos_beta)
        lo_d = math.pi + beta - _TWO_PI
        d = (p - math.atan2(z, w) - lo_d) % _TWO_PI + lo_d
        p_e = p + max(0.0, math.pi - beta - d)
        return p_e if p_e <= p_max else math.nan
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
    return math.nan


@njit(cache=True)
def _piece_contact(w: float, z: float, rho: float, delta_base: float, p0: float, phi0: float,
                   c: float, near: float, far: float, rad: float, p_max: float,
                   check_near: bool) -> float:
    """First angle in [p0, p_max] at which the piece [near, far] of the straight probe
    (finger-plane distances from the pivot ``(w, z)``) comes within ``rad`` of the axis.

    Closed form for the tangent contact: the projected line through the pivot touches the
    circle when its angle to the pivot's position vector is ``pi - asin(rad / rho)``; the
    touch counts if the tangent point ``sqrt(rho² - rad²)`` lies on the piece. Otherwise the
    piece's far end touches later (:func:`_point_contact`). A near-end touch is only possible
    first when the piece is thicker than the one before it (``check_near``). ``nan``: no
    contact.
    """
    if rho <= rad:  # the pivot is inside this piece's circle: only its near end can touch
        if not check_near:
            return math.nan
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
            return math.nan
        lam = math.hypot(c * math.cos(p_t), math.sin(p_t))  # projected / true length
        s2 = rho * rho - rad * rad
        if s2 < (lam * near) ** 2:
            if not check_near:
                return math.nan  # an earlier, thicker piece touches first
            return _point_contact(w, z, rho, p0, near, c, rad, p_max)
        if s2 <= (lam * far) ** 2:
            return p_t
        return _point_contact(w, z, rho, p_t, far, c, rad, p_max)
    # the line already reaches the circle: the piece lies before it (its far end touches
    # next) or, if thicker than the piece before, beyond it (its near end may touch)
    p_far = _point_contact(w, z, rho, p0, far, c, rad, p_max)
    if check_near:
        p_near = _point_contact(w, z, rho, p0, near, c, rad, p_max)
        if not math.isnan(p_near) and (math.isnan(p_far) or p_near < p_far):
            return p_near
    return p_far


@njit(cache=True)
def _joint_flexion(w: float, z: float, phi_prev: float, c: float, lengths: np.ndarray,
                   radii: np.ndarray, j0: int, upper: float) -> tuple[float, int, int]:
    """Flexion of joint ``j0``, the finger distal to it held straight (our reading of Eqs. 2-4).

    The joint at ``(w, z)`` (perpendicular plane, axis at the origin, m) turns the rest of
    the finger, straight, towards the object until a piece of it touches: the smallest
    flexion in ``[0, upper]`` over the pieces ``k = j0 ..`` of lengths ``lengths[k]`` and
    bounds ``radii[k]`` (its own link first; arrays of shape (n,), m). ``phi_prev``:
    absolute finger-plane angle of the link before, rad. Returns the flexion, rad, LIMIT /
    CONTACT / PENETRATING, and the piece that touches (-1 at the limit).
    """
    n = lengths.size
    rho = math.hypot(w, z)
    p0 = phi_prev
    cp, sp = math.cos(p0), math.sin(p0)
    dw, dz = c * cp, sp
    # the straight finger must not touch already (then the joint is blocked)
    near = 0.0
    for k in range(j0, n):
        d = _segment_distance(w + near * dw, z + near * dz, lengths[k] * dw, lengths[k] * dz)
        if d <= radii[k] + 1e-12:
            return 0.0, (CONTACT if d >= radii[k] - 1e-9 else PENETRATING), k - j0
        near += lengths[k]
    p_max = phi_prev + upper
    phi0 = math.atan2(sp, dw)  # Eq. 7, projected direction
    delta_base = phi0 - math.atan2(z, w)
    best, piece = p_max, -1
    near = 0.0
    for k in range(j0, n):
        far = near + lengths[k]
        check_near = k > j0 and radii[k] > radii[k - 1]
        p_k = _piece_contact(w, z, rho, delta_base, p0, phi0, c, near, far, radii[k], best,
                             check_near)
        if p_k <= best:  # False for nan: no contact
            best, piece = p_k, k - j0
        near = far
    if piece < 0:
        return upper, LIMIT, -1
    return best - phi_prev, CONTACT, piece


def wrap_chain(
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
    ``upper[j]`` rad (:func:`_joint_flexion`). Also used by
    :mod:`graspviz.preshape.closing` for every planar finger of a Pinocchio hand.

    Returns, for the joints after the first and the tip: the finger-plane displacements
    ``xi`` (in-palm direction) and ``zeta`` (closing direction) from the first joint, m; the
    flexions, rad; their contact codes; and the distances of every joint and the tip to the
    axis, m (``len(lengths) + 1`` values).
    """
    lengths = np.asarray(lengths, dtype=float)
    radii = np.asarray(radii, dtype=float)
    xi = zeta = 0.0
    xis: list[float] = []
    zetas: list[float] = []
    angles: list[float] = []
    codes: list[int] = []
    dists = [math.hypot(w, z)]
    for j in range(lengths.size):
        theta, code, _ = _joint_flexion(w, z, phi, c, lengths, radii, j, float(upper[j]))
        phi += theta
        a = float(lengths[j])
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


@njit(cache=True)
def chain_distance_sum(w: float, z: float, c: float, lengths: np.ndarray, radii: np.ndarray,
                       upper: np.ndarray) -> float:
    """Sum of the axis distances of a straight chain's joints once wrapped, m: Eq. 1's terms
    of one finger (MCP, PIP, DIP), the number :func:`wrap_chain` gives as
    ``sum(dists[:-1])``, without flexing the last joint (it moves only the tip).

    The chain starts at ``(w, z)`` along the palm (``phi = 0``); ``lengths``, ``radii`` and
    ``upper`` are arrays of shape (n,) (m, m, rad), other arguments as in :func:`wrap_chain`.
    """
    phi = 0.0
    total = math.hypot(w, z)
    for j in range(lengths.size - 1):
        theta = _joint_flexion(w, z, phi, c, lengths, radii, j, upper[j])[0]
        phi += theta
        a = lengths[j]
        dxi = a * math.cos(phi)
        w += c * dxi
        z += a * math.sin(phi)
        total += math.hypot(w, z)
    return total


@njit(cache=True)
def fingers_distance_sum(w: np.ndarray, z: float, c: np.ndarray, lengths: np.ndarray,
                         radii: np.ndarray, upper: np.ndarray) -> float:
    """Seed 000's Eq. 1 for fingers whose MCPs are at ``w (F,)`` along the palm and ``z``
    from the axis with projection factors ``c (F,)``, m: ``sum_i chain_distance_sum(w[i],
    z, c[i], lengths, radii, upper)``."""
    total = 0.0
    for i in range(w.size):
        total += chain_distance_sum(w[i], z, c[i], lengths, radii, upper)
    return total


def wrap_finger(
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
    return wrap_chain(w_mcp, -h0, 0.0, c, lengths, radii, upper)

