"""Contact wrenches of point contacts with linearised Coulomb friction cones.

Conventions (published epsilon values depend on every one of them, so they are fixed here
and stated in every docstring that uses them):

* ``normals`` are the object's **outward** unit surface normals at the contacts (as
  :meth:`graspviz.objects.Shape.sample_surface` returns them); a finger pushes along
  ``n_in = -normal``.
* **Friction cone edges** have normal component 1, as in GraspIt! and Dex-Net:
  ``f_k = n_in + mu (cos(theta_k) t1 + sin(theta_k) t2)``, ``theta_k = 2 pi k / n_edges``,
  with ``(t1, t2)`` a right-handed tangent basis. The default is ``n_edges = 8``. In the
  plane (2-D points) the cone has its two edges ``n_in +- mu t``.
* **Wrench** of an edge force: ``w = [f, (p - c) x f / rho]``, where ``c`` is the torque
  reference point (default: the centroid of the contacts; pass the object's centre of
  mass) and ``rho`` the **torque scale** in metres (default: the largest ``|p - c|`` over
  the contacts, so torques are as large as forces at the farthest contact; GraspIt! uses
  the object's largest radius about its centre of mass). In 3-D a wrench has 6
  components, in the plane 3 (``fx, fy, tau / rho``).
* **Soft fingers** (``torsion > 0``, 3-D only) add, per contact, the two wrenches
  ``[n_in, ((p - c) x n_in +- torsion n_in) / rho]``: a torsional moment of up to
  ``torsion`` metres times the normal force about the normal (the linearised soft-finger
  model).

Everything is vectorised over grasps: arrays ``(G, K, D)`` give ``(G, K * E, 2 D)`` or
``(G, K * E, 3)`` wrenches. Contacts can be switched off with ``valid (G, K)``; their
wrenches are zero, which changes neither force closure nor epsilon (the origin, added to
a set whose hull holds it inside, changes nothing; added to a set whose hull does not
hold it, it stays on the boundary).
"""

from __future__ import annotations

import numpy as np

from .._checks import check_array, check_int, check_real
from ..errors import InputError
from ..geometry import cross

__all__ = ["DEFAULT_EDGES", "MAX_MU", "check_mu", "contact_wrenches", "friction_cone_edges",
           "tangent_basis"]

#: Default number of friction-cone edges in 3-D.
DEFAULT_EDGES = 8
#: Largest friction coefficient accepted (graspviz's bound). Cone edges grow with ``mu``:
#: at 1e160 a grasp in closure came out "not in closure" (overflow), and Qhull's epsilon
#: was 0 at 1e100. 1e6 is orders of magnitude beyond the friction of real materials (of
#: order 1); there both methods agree (tests/quality/test_bad_input.py).
MAX_MU = 1e6


def check_mu(mu: float) -> float:
    """``mu`` as a float in ``[0, MAX_MU]``, else an :class:`InputError` naming it."""
    return check_real("mu", mu, 0.0, MAX_MU)


def _unit(v: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(norm > 0.0, norm, 1.0)


def tangent_basis(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangents ``(t1, t2)``, each ``(..., 3)``, with ``(t1, t2, n)`` right-handed.

    ``t1`` is ``n x e`` for the world axis ``e`` least aligned with ``n`` (``x`` unless
    ``|n_x| >= 0.9``), so the basis is the same for the same normal.
    """
    n = np.asarray(n, dtype=float)
    pick_y = np.abs(n[..., 0:1]) >= 0.9
    e = np.where(pick_y, np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0]))
    t1 = _unit(cross(n, e))
    t2 = cross(n, t1)
    return t1, t2


def _check_grasps(points, normals) -> tuple[np.ndarray, np.ndarray, bool]:
    p = check_array("points", points, finite=False)
    n = check_array("normals", normals, finite=False)
    single = p.ndim == 2
    if single:
        p, n = p[None], n[None]
    if p.ndim != 3 or p.shape[-1] not in (2, 3):
        raise InputError(f"points must have shape (K, 3), (K, 2), (G, K, 3) or (G, K, 2), "
                         f"got {np.shape(points)}", "points", points)
    if n.shape != p.shape:
        raise InputError(f"normals must have the shape of points {np.shape(points)}, got "
                         f"{np.shape(normals)}", "normals", normals)
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(n))):
        raise InputError("points and normals must be finite (no NaN or inf)", "points")
    if p.shape[0] == 0:
        raise InputError(f"points hold 0 grasps (shape {np.shape(points)}): give at least one "
                         f"grasp, G >= 1", "points", points)
    if p.shape[1] == 0:
        raise InputError(f"points hold 0 contacts (shape {np.shape(points)}): a grasp needs "
                         f"at least one contact, K >= 1", "points", points)
    norm = np.linalg.norm(n, axis=-1)
    if np.any(norm < 1e-9):
        raise InputError("normals must be non-zero vectors (outward surface normals)",
                         "normals", normals)
    return p, n / norm[..., None], single


def _check_valid(valid, G: int, K: int, single: bool) -> np.ndarray:
    """``valid`` as a bool mask ``(G, K)``: of shape ``(K,)`` or ``(G, K)``, booleans only."""
    v = np.asarray(valid)
    allowed = f"({K},)" if single else f"({K},) or ({G}, {K})"
    if v.dtype != bool:
        raise InputError(f"valid must be booleans of shape {allowed} (one per contact), got "
                         f"dtype {v.dtype}", "valid", valid)
    if v.shape not in ((K,), (G, K)) or (single and v.shape != (K,)):
        raise InputError(f"valid must have shape {allowed} (one flag per contact), got "
                         f"{v.shape}", "valid", valid)
    return np.broadcast_to(v, (G, K))


def friction_cone_edges(normals: np.ndarray, mu: float,
                        n_edges: int = DEFAULT_EDGES) -> np.ndarray:
    """Edge forces of the linearised cones at contacts with outward ``normals (..., D)``.

    Returns ``(..., E, D)``: ``E = n_edges`` in 3-D, 2 in the plane; each edge has
    component 1 along ``n_in = -normal`` (see the module docstring).
    """
    mu = check_mu(mu)
    n_in = -_unit(np.asarray(normals, dtype=float))
    if n_in.shape[-1] == 2:
        t = np.stack([-n_in[..., 1], n_in[..., 0]], axis=-1)
        return n_in[..., None, :] + mu * np.array([1.0, -1.0])[:, None] * t[..., None, :]
    n_edges = check_int("n_edges", n_edges, 3, 256)
    t1, t2 = tangent_basis(n_in)
    theta = 2.0 * np.pi * np.arange(n_edges) / n_edges
    tang = (np.cos(theta)[:, None] * t1[..., None, :] + np.sin(theta)[:, None] * t2[..., None, :])
    return n_in[..., None, :] + mu * tang


def _cone_wrenches(r: np.ndarray, n: np.ndarray, mu: float, n_edges: int,
                   rho: np.ndarray) -> np.ndarray:
    """``[f, r x f / rho]`` for the cone edges ``f = n_in + mu (cos t t1 + sin t t2)`` of
    the contacts at ``r (G, K, 3)`` with outward normals ``n``: ``(G, K, E, 6)``. The
    torques are combined from three cross products per contact (``r x n_in``, ``r x t1``,
    ``r x t2``), not one per edge (the same values as ``friction_cone_edges``' edges)."""
    mu = check_mu(mu)
    n_edges = check_int("n_edges", n_edges, 3, 256)
    n_in = -n
    t1, t2 = tangent_basis(n_in)
    theta = 2.0 * np.pi * np.arange(n_edges) / n_edges
    C = np.stack([np.ones(n_edges), mu * np.cos(theta), mu * np.sin(theta)], axis=1)
    inv = 1.0 / rho[:, None, None]
    G, K, _ = r.shape
    V = np.empty((G, K, 6, 3))      # per contact: the wrenches of n_in, t1 and t2
    for k, v in enumerate((n_in, t1, t2)):
        V[..., :3, k] = v
        V[..., 3:, k] = cross(r, v) * inv
    w = V.reshape(-1, 3) @ C.T      # one product for all edges: (G K 6, E)
    return np.ascontiguousarray(w.reshape(G, K, 6, n_edges).transpose(0, 1, 3, 2))


def contact_wrenches(points: np.ndarray, normals: np.ndarray, mu: float,
                     n_edges: int = DEFAULT_EDGES, centre: np.ndarray | None = None,
                     torque_scale: float | np.ndarray | None = None, torsion: float = 0.0,
                     valid: np.ndarray | None = None) -> np.ndarray:
    """All edge wrenches of each grasp (see the module docstring for the conventions).

    Parameters
    ----------
    points, normals : ndarray, shape (K, D) or (G, K, D), D = 3 or 2
        Contact points (m) and outward unit surface normals.
    mu : float
        Coulomb friction coefficient, >= 0.
    n_edges : int
        Cone edges in 3-D (the plane always has 2).
    centre : ndarray, shape (D,) or (G, D), optional
        Torque reference point, m (default: each grasp's contact centroid).
    torque_scale : float or ndarray (G,), optional
        ``rho``, m (default: each grasp's largest ``|p - c|``).
    torsion : float
        Soft-finger torsional friction, m (3-D only; 0: hard fingers).
    valid : ndarray of bool, shape (K,) or (G, K), optional
        Contacts to use (default: all); the others contribute zero wrenches.

    Returns
    -------
    ndarray, shape (G, K * E', W) or (K * E', W)
        ``W = 6`` in 3-D, 3 in the plane; ``E' = E`` plus 2 with torsion.
    """
    p, n, single = _check_grasps(points, normals)
    G, K, D = p.shape
    torsion = check_real("torsion", torsion, 0.0, None, unit="m")
    if torsion > 0.0 and D == 2:
        raise InputError("torsion (soft fingers) needs 3-D contacts", "torsion", torsion)
    mask = np.ones((G, K), dtype=bool) if valid is None else _check_valid(valid, G, K, single)
    if centre is None:
        count = np.maximum(mask.sum(axis=1, keepdims=True), 1)
        c = (p * mask[..., None]).sum(axis=1) / count
    else:
        c = np.broadcast_to(np.asarray(centre, dtype=float), (G, D))
        if not np.all(np.isfinite(c)):
            raise InputError("centre must be finite", "centre", centre)
    r = p - c[:, None, :]
    if torque_scale is None:
        rho = np.max(np.linalg.norm(r, axis=-1) * mask, axis=1, initial=0.0)
        rho = np.where(rho > 1e-12, rho, 1.0)
    else:
        rho = np.broadcast_to(np.asarray(torque_scale, dtype=float), (G,))
        if not np.all(np.isfinite(rho)) or np.any(rho <= 0.0):
            raise InputError(f"torque_scale must be a positive length in metres, got "
                             f"{torque_scale!r}", "torque_scale", torque_scale)
    if D == 2:
        f = friction_cone_edges(n, mu, n_edges)                 # (G, K, E, D)
        tau = r[..., None, 0] * f[..., 1] - r[..., None, 1] * f[..., 0]
        w = np.concatenate([f, tau[..., None] / rho[:, None, None, None]], axis=-1)
    else:
        w = _cone_wrenches(r, n, mu, n_edges, rho)
        if torsion > 0.0:
            n_in = -n
            base = cross(r, n_in)
            spin = np.stack([base + torsion * n_in, base - torsion * n_in], axis=2)
            soft = np.concatenate([np.repeat(n_in[:, :, None], 2, axis=2),
                                   spin / rho[:, None, None, None]], axis=-1)
            w = np.concatenate([w, soft], axis=2)
    if valid is not None:
        w = w * mask[..., None, None]
    w = w.reshape(G, -1, w.shape[-1])
    return w[0] if single else w
