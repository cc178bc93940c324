"""Fingertips onto given points: damped least-squares inverse kinematics of one finger, batched.

:func:`reach` moves one finger of ``N`` hands so that its tip (the tip frame, on the
distal link's centre line) reaches ``N`` target points. The solved joints are ``free``
(default: all of the finger's joints); a ``coupled`` joint follows a free one,
``q_c = ratio * q_src`` (the DIP following the PIP, for instance); the other joints keep
``q_start``. Each iteration takes the damped least-squares step (Levenberg-Marquardt with
a fixed damping ``damping``, metres)

    dx = J^T (J J^T + damping^2 I)^-1 e + (I - J^+ J) gain (x_rest - x),

``e`` the tip error and ``J = dtip/dx`` the analytic Jacobian of the revolute chain
(``axis_j × (tip - centre_j)``, from :func:`graspviz.contact.chains.chain_state`), plus a
pull towards ``q_rest`` in the null space when the finger has more free joints than the
three the point fixes. The joints are clipped into their limits after every step.
Metres, radians; the targets are in the palm frame (or in the world frame of
``T_hand_to_world``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .._checks import check_int
from ..errors import InputError
from ..geometry import cross
from .chains import chain_state, finger_chains

__all__ = ["Reached", "reach"]


@dataclass(frozen=True)
class Reached:
    """The result of :func:`reach` for ``N`` hands.

    Attributes
    ----------
    q : ndarray, shape (N, nq)
        Configurations, rad (inside the joint limits).
    tips : ndarray, shape (N, 3)
        The finger's tip, in the targets' frame, m.
    error : ndarray, shape (N,)
        ``|tip - target|``, m.
    converged : ndarray, shape (N,), bool
        ``error <= tol``.
    """

    q: np.ndarray
    tips: np.ndarray
    error: np.ndarray
    converged: np.ndarray


def reach(hand, finger: str, targets: np.ndarray, q_start: np.ndarray,
          free: Sequence[str] | None = None,
          coupled: Mapping[str, tuple[str, float | np.ndarray]] | None = None,
          q_rest: np.ndarray | None = None, T_hand_to_world: np.ndarray | None = None,
          iterations: int = 30, damping: float = 1e-3, gain: float = 0.5,
          tol: float = 1e-5) -> Reached:
    """Move ``finger``'s tip onto ``targets`` (see the module docstring).

    Parameters
    ----------
    hand : graspviz.robots.Hand
    finger : str
        One of ``hand.finger_names``.
    targets : ndarray, shape (N, 3)
        Metres, palm frame (or world frame of ``T_hand_to_world``).
    q_start : ndarray, shape (N, nq) or (nq,)
        Start configurations, rad; joints neither free nor coupled keep them.
    free : sequence of str, optional
        Joint names of the finger to solve (default: all of its joints but coupled ones).
    coupled : mapping, optional
        ``{joint: (free joint, ratio)}``: ``q_joint = ratio * q_free``; ``ratio`` a float or
        ``(N,)``.
    q_rest : ndarray, shape (N, nq) or (nq,), optional
        Preferred configuration for the null-space pull (default ``q_start``).
    T_hand_to_world : ndarray, shape (N, 4, 4) or (4, 4), optional
    iterations : int
        Steps at most (1 to 1000); they stop once every tip is within ``tol / 100`` of its
        target (after the null-space pull has settled).
    damping, gain, tol : float
        Damping (m), null-space gain (per step) and the error counted as converged (m).
    """
    if finger not in hand.finger_names:
        raise InputError(f"unknown finger {finger!r}; the hand's fingers are "
                         f"{hand.finger_names}", "finger", finger)
    iterations = check_int("iterations", iterations, 1, 1000)
    chains = finger_chains(hand, [finger])
    joints = list(hand.finger_joints[finger])
    coupled = dict(coupled or {})
    free = [j for j in joints if j not in coupled] if free is None else list(free)
    bad = [j for j in [*free, *coupled, *(s for s, _ in coupled.values())] if j not in joints]
    if bad or any(src not in free for src, _ in coupled.values()):
        raise InputError(f"free and coupled joints must be joints of {finger} "
                         f"({joints}), coupled ones following free ones; got free={free}, "
                         f"coupled={coupled}", "free", free)
    q0 = np.atleast_2d(np.asarray(q_start, dtype=float))
    P = np.atleast_2d(np.asarray(targets, dtype=float))
    N = max(len(q0), len(P))
    q0 = np.broadcast_to(q0, (N, hand.nq)).copy()
    P = np.broadcast_to(P, (N, 3))
    if not (np.all(np.isfinite(q0)) and np.all(np.isfinite(P))):
        raise InputError("q_start and targets must be finite", "targets", targets)
    rest = q0 if q_rest is None else np.broadcast_to(np.asarray(q_rest, dtype=float), q0.shape)
    T = None if T_hand_to_world is None else np.broadcast_to(
        np.asarray(T_hand_to_world, dtype=float), (N, 4, 4))
    u = len(free)
    B = np.zeros((N, len(joints), u))                    # q_finger = B x (+ fixed)
    for k, j in enumerate(free):
        B[:, joints.index(j), k] = 1.0
    for j, (src, ratio) in coupled.items():
        B[:, joints.index(j), free.index(src)] = np.broadcast_to(np.asarray(ratio, float), (N,))
    moved = B.any(-1)                                    # (N, J) joints set by x
    fi = [hand.q_index(j) for j in joints]
    lo, hi = hand.lower[fi], hand.upper[fi]
    x_lo = np.tile([lo[joints.index(j)] for j in free], (N, 1))
    x_hi = np.tile([hi[joints.index(j)] for j in free], (N, 1))
    for j, (src, ratio) in coupled.items():  # the coupled joint's limits bound its source
        r = np.broadcast_to(np.asarray(ratio, dtype=float), (N,))
        k, jj = free.index(src), joints.index(j)
        pos, neg = r > 0, r < 0
        x_hi[pos, k] = np.minimum(x_hi[pos, k], hi[jj] / r[pos])
        x_lo[pos, k] = np.maximum(x_lo[pos, k], lo[jj] / r[pos])
        x_hi[neg, k] = np.minimum(x_hi[neg, k], lo[jj] / r[neg])
        x_lo[neg, k] = np.maximum(x_lo[neg, k], hi[jj] / r[neg])
    x = q0[:, [hand.q_index(j) for j in free]]
    x_rest = rest[:, [hand.q_index(j) for j in free]]
    fixed = q0[:, fi] * ~moved

    def tip_and_jac(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        qf = fixed + (B @ x[..., None])[..., 0]
        centres, axes = chain_state(chains, qf[:, None, :], None if T is None else T[:, None])
        c, a = centres[:, 0], axes[:, 0]                 # (N, J + 1, 3), (N, J, 3)
        tip = c[:, -1]
        Jq = cross(a, tip[:, None, :] - c[:, :-1])       # (N, J, 3): dtip / dq_j
        return qf, tip, np.swapaxes(Jq, 1, 2) @ B          # (N, 3, u)

    eye3 = np.eye(3)
    null_phase = (2 * iterations) // 3 if u > 3 else 0
    for it in range(iterations):
        _, tip, Jx = tip_and_jac(x)
        e = P - tip
        JJt = Jx @ np.swapaxes(Jx, 1, 2) + damping**2 * eye3
        step = (np.swapaxes(Jx, 1, 2) @ np.linalg.solve(JJt, e[..., None]))[..., 0]
        if it < null_phase:  # then the last third: the task alone
            pinv = np.swapaxes(Jx, 1, 2) @ np.linalg.inv(JJt)       # (N, u, 3)
            null = np.eye(u) - pinv @ Jx
            step += gain * (null @ (x_rest - x)[..., None])[..., 0]
            if it >= 5 and np.max(np.abs(step)) < 1e-7:   # settled
                null_phase = it
        elif np.max(np.linalg.norm(e, axis=1)) < 0.01 * tol:
            break
        x = np.clip(x + step, x_lo, x_hi)
    qf, tip, _ = tip_and_jac(x)
    q = q0.copy()
    q[:, fi] = np.clip(qf, lo, hi)
    err = np.linalg.norm(P - tip, axis=1)
    return Reached(q=q, tips=tip, error=err, converged=err <= tol)
