"""Eq. 1's finger sums (:func:`graspviz.preshape.contact.chain_distance_sum` for the four
fingers of one placement) compiled by numba.

The same closed-form contacts, line for line, as the Python functions of
:mod:`graspviz.preshape.contact` (``_segment_distance``, ``_bracket_root``,
``_point_contact``, ``_piece_contact``, ``_joint_flexion``); "no contact" is ``nan`` here
instead of ``None``. Lesson 02's explorer evaluates Eq. 1 some 280 times per slider move,
so this is most of its time: about 10 ms in Python, under 1 ms compiled. The values agree
with the Python code to round-off (``tests/preshape/test_contact_compiled.py``).
Compiled on first use and cached beside this file (``cache=True``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_TWO_PI = 2.0 * math.pi


@njit(cache=True)
def _segment_distance(w: float, z: float, dw: float, dz: float) -> float:
    t = -(w * dw + z * dz) / (dw * dw + dz * dz)
    t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
    return math.hypot(w + t * dw, z + t * dz)


@njit(cache=True)
def _bracket_root(w, z, length, c, rr, lo, hi) -> float:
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
            if abs(step - p) < 1e-13:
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
def _point_contact(w, z, rho, p, length, c, rad, p_max) -> float:
    cl = c * length
    if (w + cl * math.cos(p)) ** 2 + (z + length * math.sin(p)) ** 2 <= rad * rad:
        return p
    if c == 1.0:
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
    n = 12
    prev = p
    for k in range(1, n + 1):
        q = p + (p_max - p) * k / n
        if (w + cl * math.cos(q)) ** 2 + (z + length * math.sin(q)) ** 2 <= rad * rad:
            return _bracket_root(w, z, length, c, rad * rad, prev, q)
        prev = q
    return math.nan


@njit(cache=True)
def _piece_contact(w, z, rho, delta_base, p0, phi0, c, near, far, rad, p_max,
                   check_near) -> float:
    if rho <= rad:
        if not check_near:
            return math.nan
        return _point_contact(w, z, rho, p0, near, c, rad, p_max)
    asr = math.asin(rad / rho)
    d_t = math.pi - asr
    lo_d = d_t + 2.0 * asr - _TWO_PI
    d0 = (delta_base - lo_d) % _TWO_PI + lo_d
    if d0 <= d_t:
        phi_t = phi0 + (d_t - d0)
        turn = (math.atan2(c * math.sin(phi_t), math.cos(phi_t)) - p0) % _TWO_PI
        p_t = p0 + (0.0 if turn > _TWO_PI - 1e-9 else turn)
        if p_t > p_max:
            return math.nan
        lam = math.hypot(c * math.cos(p_t), math.sin(p_t))
        s2 = rho * rho - rad * rad
        if s2 < (lam * near) ** 2:
            if not check_near:
                return math.nan
            return _point_contact(w, z, rho, p0, near, c, rad, p_max)
        if s2 <= (lam * far) ** 2:
            return p_t
        return _point_contact(w, z, rho, p_t, far, c, rad, p_max)
    p_far = _point_contact(w, z, rho, p0, far, c, rad, p_max)
    if check_near:
        p_near = _point_contact(w, z, rho, p0, near, c, rad, p_max)
        if not math.isnan(p_near) and (math.isnan(p_far) or p_near < p_far):
            return p_near
    return p_far


@njit(cache=True)
def _flexion(w, z, phi_prev, c, lengths, radii, j0, upper) -> float:
    """``_joint_flexion``'s flexion (rad) for the pieces ``j0 ..`` of the chain."""
    n = lengths.size
    rho = math.hypot(w, z)
    p0 = phi_prev
    cp, sp = math.cos(p0), math.sin(p0)
    dw, dz = c * cp, sp
    near = 0.0
    for k in range(j0, n):
        d = _segment_distance(w + near * dw, z + near * dz, lengths[k] * dw, lengths[k] * dz)
        if d <= radii[k] + 1e-12:
            return 0.0
        near += lengths[k]
    p_max = phi_prev + upper
    phi0 = math.atan2(sp, dw)
    delta_base = phi0 - math.atan2(z, w)
    best, piece = p_max, -1
    near = 0.0
    for k in range(j0, n):
        far = near + lengths[k]
        check_near = k > j0 and radii[k] > radii[k - 1]
        p_k = _piece_contact(w, z, rho, delta_base, p0, phi0, c, near, far, radii[k], best,
                             check_near)
        if p_k <= best:                 # False for nan: no contact
            best, piece = p_k, k
        near = far
    if piece < 0:
        return upper
    return best - phi_prev


@njit(cache=True)
def fingers_distance_sum(w: np.ndarray, z: float, c: np.ndarray, lengths: np.ndarray,
                         radii: np.ndarray, upper: np.ndarray) -> float:
    """``sum_i chain_distance_sum(w[i], z, c[i], lengths, radii, upper)``, m."""
    total = 0.0
    n = lengths.size
    for i in range(w.size):
        wi, zi, ci = w[i], z, c[i]
        phi = 0.0
        s = math.hypot(wi, zi)
        for j in range(n - 1):
            theta = _flexion(wi, zi, phi, ci, lengths, radii, j, upper[j])
            phi += theta
            a = lengths[j]
            dxi = a * math.cos(phi)
            wi += ci * dxi
            zi += a * math.sin(phi)
            s += math.hypot(wi, zi)
        total += s
    return total


@njit(cache=True)
def objective(x: float, alpha: float, exact: bool, xs: np.ndarray, ys: np.ndarray,
              ox: float, phis: np.ndarray, h0: float, lengths: np.ndarray,
              radii: np.ndarray, upper: np.ndarray, c_min: float) -> float:
    """Eq. 1 at ``(x, alpha)``, m: :func:`graspviz.preshape.models.placement`'s ``w`` and
    ``c`` for reading ``exact`` (else the paper's Eq. 5), then
    :func:`fingers_distance_sum` (``inf`` where a finger lies along the axis)."""
    w = np.empty(4)
    c = np.empty(4)
    if exact:
        ca, sa = math.cos(alpha), math.sin(alpha)
        for i in range(4):
            w[i] = (x + xs[i] - ox) * ca - ys[i] * sa
            c[i] = math.cos(alpha - phis[i])
    else:
        ta = math.tan(alpha)
        u4 = x + xs[3] - ox - ys[3] * ta
        for i in range(4):
            w[i] = u4 + (xs[3] - xs[i]) + (ys[3] - ys[i]) * ta
            c[i] = math.cos(phis[i])
    if c.min() <= c_min:
        return math.inf
    return fingers_distance_sum(w, -h0, c, lengths, radii, upper)
