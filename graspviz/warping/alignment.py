"""Step 1 of seed 001 B: rigid alignment of two shapes from surflet pairs, refined by ICP.

The paper: "The alignment step involves sampling and aligning many surflet pairs, i.e.
pairs of surface points and their local normals, from source and target shapes. The
estimation of relative clusters of the pose parameters is obtained from the surflet-pair
alignments" (Hillenbrand's pose clustering, its refs. [11], [12]). The paper gives no
numbers; graspviz's choices are these.

1. **Pairs.** ``n_pairs`` ordered pairs of surflets ``(p_i, n_i), (p_j, n_j)`` are drawn
   at random (seeded) from each shape, keeping pairs at least ``MIN_PAIR_FRACTION`` of the
   shape's size apart (short pairs have unstable directions).
2. **Pose-invariant feature.** Each pair has a frame: origin the midpoint, ``e1`` along
   the connecting line ``d = p_j - p_i``, ``e2`` the part of ``n_i`` normal to ``e1``,
   ``e3 = e1 x e2``. The feature is ``log |d|`` and both normals in that frame
   (``n_i`` has components ``(cos a_i, sin a_i, 0)``, with ``a_i`` the angle between the
   normal and the connecting line; ``n_j`` has ``cos a_j`` along ``e1`` and the twist
   about it). It is unchanged by any rigid motion and, up to a mirror image the normals
   rule out, determines the pair. Distances are compared relatively (``log``, tolerance
   ``DISTANCE_TOLERANCE``, so that a scaled mug still matches) and normals by their
   chord (about the angle, tolerance ``ANGLE_TOLERANCE`` radians).
3. **Votes.** Every source pair is matched to the target pairs with a feature within
   tolerance (at most ``MATCHES_PER_PAIR`` nearest), and each match votes for the rigid
   transform taking the source pair's frame onto the target pair's:
   ``R = F_t F_s^T``, ``t = o_t - R o_s``.
4. **Densest clusters.** A vote is the point ``(vec(R) / s_R, R c + t / s_t)`` in 12
   dimensions, ``c`` the source's centroid (so rotation and translation are compared
   without coupling); ``s_R`` corresponds to ``ANGLE_TOLERANCE`` of rotation and ``s_t`` to
   ``TRANSLATION_FRACTION`` of the size. Votes are ranked by their number of neighbours
   within unit distance; from each of the ``N_HYPOTHESES`` best separated peaks a few
   mean-shift steps move to the mean of its neighbourhood (rotations averaged by
   projecting the mean matrix onto SO(3)).
5. **Choosing a cluster.** The paper takes the densest. On a mug the body, symmetric
   about its axis, casts votes at every rotation about the axis, and the handle's votes
   do not always make the right peak the densest: on two independent samplings of one
   mug (1000 points each) under 20 random rotations, the densest cluster refined by ICP
   (``densest_only=True``) was within 2 degrees and 2 mm of the truth in 4 trials
   (median error 117 degrees), graspviz's check in all 20, and between mugs of different
   proportions the right rotation was often not among the peaks at all
   (``benchmarks/bench_warping.py`` measures both recipes). So graspviz (its choice)
   checks hypotheses: the ``N_HYPOTHESES`` peaks and then, in a second round, the best
   of them turned in ``SYMMETRY_STEPS`` steps about the axis of a near symmetry: the
   target's most distinct principal axis, and the axis the peaks' rotations relative to
   the best share, if they share one. Each is refined by a few ICP steps on
   ``CHECK_POINTS`` surflets, the ``CHECK_KEEP`` best by more (``CHECK_STEPS``), and the
   one with the smallest two-sided truncated chamfer distance wins (mean distance of
   each shape's points to the other shape, each capped at ``CHAMFER_CAP`` of the size,
   so a misplaced handle counts fully while a wider body costs every pose alike).
6. **Refinement.** Symmetric point-to-plane ICP from the chosen pose: at most
   ``ICP_POINTS`` surflets of each shape (a seeded subset) pair with the nearest point
   of the other shape; pairs whose normals differ by more than 60 degrees, or more than
   ``GATE_SPACINGS`` sample spacings apart, are ignored; the linearised least-squares
   step over both directions (Rodrigues' formula for its rotation) is applied until it
   is below ``ICP_TOLERANCE`` (radians and metres), at most ``icp_iterations`` times.
   Symmetric, so that a part only the target has (a bigger handle) pulls too. The
   hypotheses of a round are refined at once, as one batch.

A shape with an exact symmetry (a cylinder about its axis, an ellipsoid's half turns)
fits equally well at each symmetric pose, and any of them may win. The mug's handle
breaks its symmetry. Metres and radians throughout; ``T_source_to_target (4, 4)`` maps
source points into the target's frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from .._checks import check_int
from ..errors import WarpError

__all__ = ["ANGLE_TOLERANCE", "DISTANCE_TOLERANCE", "Alignment", "align", "pair_features"]

#: Relative tolerance on pair distances (on ``log |d|``).
DISTANCE_TOLERANCE = 0.08
#: Tolerance on normal directions in the pair frame, and on rotations of votes, radians.
ANGLE_TOLERANCE = 0.2
#: Tolerance on the translation of votes, as a fraction of the shapes' size.
TRANSLATION_FRACTION = 0.05
#: Pairs shorter than this fraction of the shape's size are not sampled.
MIN_PAIR_FRACTION = 0.15
#: Matched target pairs per source pair, at most.
MATCHES_PER_PAIR = 6
#: Votes tried as cluster centres (a seeded subset when there are more).
CLUSTER_CANDIDATES = 600
#: Vote clusters checked by a short ICP and a fit score (the densest need not be right
#: when a symmetric part, a mug's body, outvotes the part that breaks the symmetry).
N_HYPOTHESES = 10
#: Turns of the densest cluster about the target's principal axis added as hypotheses.
SYMMETRY_STEPS = 6
#: The chamfer score caps each distance at this fraction of the size.
CHAMFER_CAP = 0.2
#: Surflets per shape and ICP steps with which each hypothesis is refined before scoring:
#: ``CHECK_STEPS[0]`` steps for all, then ``CHECK_STEPS[1]`` more for the ``CHECK_KEEP``
#: best.
CHECK_POINTS, CHECK_STEPS, CHECK_KEEP = 150, (4, 11), 3
#: Surflets per shape (a seeded subset when there are more) of the final ICP, and of the
#: hypotheses' scores.
ICP_POINTS, SCORE_POINTS = 500, 300
#: ICP stops when its step is below this (radians and metres).
ICP_TOLERANCE = 1e-7
#: The final ICP ignores pairs farther apart than this many sample spacings.
GATE_SPACINGS = 3.0


@dataclass(frozen=True)
class Alignment:
    """Result of :func:`align`.

    Attributes
    ----------
    T_source_to_target : ndarray, shape (4, 4)
        The refined rigid transform.
    T_voted : ndarray, shape (4, 4)
        The chosen cluster's mean transform, before any ICP.
    n_votes : int
        Votes cast (matched pairs of pairs).
    cluster_votes : int
        Votes in the chosen cluster's neighbourhood.
    chosen : int
        Index of the chosen hypothesis: below the number of peaks the rank of its cluster
        by density (0: the densest, the paper's choice), beyond it a turn of the first
        round's best about the axis of the near symmetry.
    scores : tuple of float
        Truncated chamfer distance of each hypothesis after its short ICP, metres.
    residual : float
        Truncated chamfer distance at the final pose, metres (0 for identical point sets
        in any order; about the sampling spacing for two samplings of one shape).
    icp_iterations : int
        Steps of the final ICP.
    icp_rms : float
        Point-to-plane RMS residual of its pairs at the end, metres.
    """

    T_source_to_target: np.ndarray
    T_voted: np.ndarray
    n_votes: int
    cluster_votes: int
    chosen: int
    scores: tuple[float, ...]
    residual: float
    icp_iterations: int
    icp_rms: float


def _size(points: np.ndarray) -> float:
    return float(np.linalg.norm(np.ptp(points, axis=0)))


def _pairs(points: np.ndarray, n_pairs: int, rng: np.random.Generator
           ) -> tuple[np.ndarray, np.ndarray]:
    """Seeded random ordered pairs ``(i, j)`` at least ``MIN_PAIR_FRACTION`` apart."""
    n = len(points)
    min_d = MIN_PAIR_FRACTION * _size(points)
    out_i, out_j, have = [], [], 0
    for _ in range(16):
        i = rng.integers(0, n, 4 * n_pairs)
        j = rng.integers(0, n, 4 * n_pairs)
        d = np.linalg.norm(points[j] - points[i], axis=1)
        keep = d >= min_d
        out_i.append(i[keep])
        out_j.append(j[keep])
        have += int(keep.sum())
        if have >= n_pairs:
            break
    return np.concatenate(out_i)[:n_pairs], np.concatenate(out_j)[:n_pairs]


def _frames(points, normals, i, j):
    """Pair frames: rotations ``(P, 3, 3)`` (columns e1, e2, e3), origins ``(P, 3)``, and
    a mask of pairs whose frame is well defined (``n_i`` not along the line)."""
    d = points[j] - points[i]
    e1 = d / np.linalg.norm(d, axis=1, keepdims=True)
    ni = normals[i]
    e2 = ni - np.sum(ni * e1, axis=1, keepdims=True) * e1
    s = np.linalg.norm(e2, axis=1)
    ok = s > 0.1  # n_i within ~6 degrees of the line: the frame's e2 is unstable
    e2 = e2 / np.where(s > 0, s, 1.0)[:, None]
    e3 = np.cross(e1, e2)
    return np.stack([e1, e2, e3], axis=2), (points[i] + points[j]) / 2, ok


def pair_features(points: np.ndarray, normals: np.ndarray, i: np.ndarray, j: np.ndarray
                  ) -> np.ndarray:
    """Pose-invariant features ``(P, 6)`` of surflet pairs ``(i[k], j[k])``.

    ``[log|d| / DISTANCE_TOLERANCE, (n_i . e1, n_i . e2, n_j . e1, n_j . e2, n_j . e3) /
    ANGLE_TOLERANCE]`` (see the module docstring); a Euclidean distance of 1 between two
    features is "at the tolerance".
    """
    F, _o, _ok = _frames(points, normals, i, j)
    ni = np.einsum("pk,pkl->pl", normals[i], F)[:, :2]
    nj = np.einsum("pk,pkl->pl", normals[j], F)
    dist = np.linalg.norm(points[j] - points[i], axis=1)
    return np.column_stack([np.log(dist) / DISTANCE_TOLERANCE,
                            ni / ANGLE_TOLERANCE, nj / ANGLE_TOLERANCE])


def _project_rotation(M: np.ndarray) -> np.ndarray:
    U, _s, Vt = np.linalg.svd(M)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    return U @ D @ Vt


def _votes(src, tgt, n_pairs, rng):
    """Rotations ``(V, 3, 3)`` and source-centroid images ``(V, 3)`` of all votes."""
    (ps, ns), (pt, nt) = src, tgt
    si, sj = _pairs(ps, n_pairs, rng)
    ti, tj = _pairs(pt, n_pairs, rng)
    Fs, os_, oks = _frames(ps, ns, si, sj)
    Ft, ot, okt = _frames(pt, nt, ti, tj)
    fs = pair_features(ps, ns, si, sj)[oks]
    ft = pair_features(pt, nt, ti, tj)[okt]
    Fs, os_, Ft, ot = Fs[oks], os_[oks], Ft[okt], ot[okt]
    if len(fs) == 0 or len(ft) == 0:
        return np.empty((0, 3, 3)), np.empty((0, 3))
    k = min(MATCHES_PER_PAIR, len(ft))
    dist, idx = cKDTree(ft).query(fs, k=k, distance_upper_bound=1.0)
    dist, idx = dist.reshape(len(fs), k), idx.reshape(len(fs), k)
    a, b = np.nonzero(np.isfinite(dist))
    t_idx = idx[a, b]
    R = Ft[t_idx] @ np.transpose(Fs[a], (0, 2, 1))
    centre = ps.mean(axis=0)
    c = np.einsum("vkl,vl->vk", R, centre - os_[a]) + ot[t_idx]
    return R, c


def _clusters(R: np.ndarray, c: np.ndarray, size: float, rng: np.random.Generator
              ) -> list[tuple[np.ndarray, np.ndarray, int]]:
    """The ``N_HYPOTHESES`` densest vote clusters, densest first: mean rotation ``(3, 3)``,
    mean centroid image ``(3,)`` and number of votes of each."""
    s_R = 2.0 * np.sqrt(2.0) * np.sin(ANGLE_TOLERANCE / 2)
    s_t = TRANSLATION_FRACTION * size
    emb = np.column_stack([R.reshape(len(R), 9) / s_R, c / s_t])
    tree = cKDTree(emb)
    cand = np.arange(len(emb))
    if len(cand) > CLUSTER_CANDIDATES:
        cand = rng.choice(len(emb), CLUSTER_CANDIDATES, replace=False)
    counts = np.asarray(tree.query_ball_point(emb[cand], r=1.0, return_length=True))
    out: list[tuple[np.ndarray, np.ndarray, int]] = []
    centres: list[np.ndarray] = []
    for k in np.argsort(-counts, kind="stable"):
        start = emb[cand[k]]
        if any(np.linalg.norm(start - e) < 2.0 for e in centres):
            continue  # non-maximum suppression: a peak already taken is near
        centre, members = start, [int(cand[k])]
        for _ in range(10):  # mean shift on the neighbourhood
            members = tree.query_ball_point(centre, r=1.0)
            Rm = _project_rotation(R[members].mean(axis=0))
            new = np.concatenate([Rm.ravel() / s_R, c[members].mean(axis=0) / s_t])
            done = np.linalg.norm(new - centre) < 1e-6
            centre = new
            if done:
                break
        centres.append(centre)
        out.append((_project_rotation(R[members].mean(axis=0)), c[members].mean(axis=0),
                    len(members)))
        if len(out) == N_HYPOTHESES:
            break
    return out


def _rotations(w: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(H, 3, 3)`` of rotation vectors ``w (H, 3)`` (Rodrigues)."""
    angle = np.linalg.norm(w, axis=1)
    k = w / np.where(angle > 0, angle, 1.0)[:, None]
    K = np.zeros((len(w), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K = K - np.transpose(K, (0, 2, 1))
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * K @ K


def _nearest_compatible(p, n, tree, points, normals, gate):
    """For query surflets ``(p, n)`` of shape ``(H, P, 3)``: the nearest of ``points``
    (in ``tree``), as ``(index (H, P), ok (H, P))``; ``ok`` is false where its normal is
    more than 60 degrees off or it is beyond ``gate`` metres."""
    H, P = p.shape[:2]
    d, j = tree.query(p.reshape(-1, 3))
    d, j = d.reshape(H, P), j.reshape(H, P)
    ok = (np.einsum("hpk,hpk->hp", n, normals[j]) > 0.5) & (d <= gate)
    return j, ok


def _icp(source, target, src_sub, tgt_sub, src_tree, tgt_tree, Ts, steps, gate=np.inf):
    """Symmetric point-to-plane ICP of ``H`` poses ``Ts (H, 4, 4)`` at once (module
    docstring, 6): the surflets ``src_sub`` pair with the whole target and ``tgt_sub``
    with the whole source (trees ``tgt_tree``, ``src_tree`` of the full sets). Returns the
    poses, the steps taken and the RMS point-to-plane residual per pose (m)."""
    Ts = np.array(Ts, dtype=float)
    H = len(Ts)
    rms = np.full(H, np.nan)
    it = 0
    for it in range(1, steps + 1):  # noqa: B007 - the count is reported
        R, t = Ts[:, :3, :3], Ts[:, :3, 3]
        # source surflets onto the target: residual (q - p) . m at the target's plane
        p = np.einsum("hkl,pl->hpk", R, src_sub[0]) + t[:, None]
        n = np.einsum("hkl,pl->hpk", R, src_sub[1])
        j, ok_f = _nearest_compatible(p, n, tgt_tree, *target, gate)
        q, m = target[0][j], target[1][j]
        # target surflets onto the source, found in the source's own frame
        y = np.broadcast_to(tgt_sub[0], (H, *tgt_sub[0].shape))
        y_src = np.einsum("hlk,hpl->hpk", R, y - t[:, None])
        ny_src = np.einsum("hlk,pl->hpk", R, tgt_sub[1])
        i, ok_b = _nearest_compatible(y_src, ny_src, src_tree, *source, gate)
        x = np.einsum("hkl,hpl->hpk", R, source[0][i]) + t[:, None]
        nx = np.einsum("hkl,hpl->hpk", R, source[1][i])
        P_all = np.concatenate([p, x], axis=1)          # moving points
        M_all = np.concatenate([m, nx], axis=1)         # plane normals
        Q_all = np.concatenate([q, y], axis=1)          # fixed points
        ok = np.concatenate([ok_f, ok_b], axis=1)
        r = np.where(ok, np.sum((Q_all - P_all) * M_all, axis=2), 0.0)
        A = np.concatenate([np.cross(P_all, M_all), M_all], axis=2) * ok[..., None]
        AtA = np.einsum("hpi,hpj->hij", A, A) + 1e-12 * np.eye(6)
        sol = np.linalg.solve(AtA, np.einsum("hpi,hp->hi", A, r)[..., None])[..., 0]
        count = np.maximum(ok.sum(axis=1), 1)
        rms = np.sqrt(np.sum((r - np.einsum("hpi,hi->hp", A, sol)) ** 2, axis=1) / count)
        step = np.tile(np.eye(4), (H, 1, 1))
        step[:, :3, :3] = _rotations(sol[:, :3])
        step[:, :3, 3] = sol[:, 3:]
        Ts = step @ Ts
        if np.max(np.linalg.norm(sol, axis=1)) < ICP_TOLERANCE:
            break
    return Ts, it, rms


def _subset(surflets, n, rng):
    """At most ``n`` of the surflets ``(points, normals)``, a seeded random subset."""
    if len(surflets[0]) <= n:
        return surflets
    keep = rng.choice(len(surflets[0]), n, replace=False)
    return surflets[0][keep], surflets[1][keep]


def _chamfer(src, tgt, src_tree, tgt_tree, T, cap):
    """Two-sided truncated chamfer distance at pose ``T`` (m): the mean, over the points
    ``src`` moved by ``T`` and the points ``tgt``, of the distance to the nearest point of
    the other whole shape (``tgt_tree``, ``src_tree``), each distance capped at ``cap``."""
    R, t = T[:3, :3], T[:3, 3]
    forward, _ = tgt_tree.query(src[0] @ R.T + t)
    backward, _ = src_tree.query((tgt[0] - t) @ R)
    return 0.5 * float(np.minimum(forward, cap).mean() + np.minimum(backward, cap).mean())


def _rotation_vector(R: np.ndarray) -> np.ndarray:
    """Axis times angle ``(3,)`` of a rotation matrix (angle in ``[0, pi]``)."""
    angle = float(np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)))
    if angle < 1e-9:
        return np.zeros(3)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    norm = np.linalg.norm(w)
    if norm < 1e-9:  # a half turn: the axis is the eigenvector of R + I
        values, vectors = np.linalg.eigh(R + np.eye(3))
        return angle * vectors[:, int(np.argmax(values))]
    return angle * w / norm


def _symmetry_axes(rotations: list[np.ndarray], target_points: np.ndarray
                   ) -> list[np.ndarray]:
    """Candidate axes of the near symmetry that spreads the votes, in the target's frame.

    The target's most distinct principal axis, and the axis that the rotations of the
    other peaks relative to the first share (within 15 degrees, among those turning by
    15 to 165 degrees: half turns, such as an upside-down mug, have no common axis),
    when there is one and it differs from the first.
    """
    centre = target_points.mean(axis=0)
    values, vectors = np.linalg.eigh(np.cov((target_points - centre).T))
    gaps = [min(abs(values[i] - values[j]) for j in range(3) if j != i) for i in range(3)]
    out = [vectors[:, int(np.argmax(gaps))]]
    axes = []
    for R in rotations[1:]:
        w = _rotation_vector(R @ rotations[0].T)
        if np.radians(15.0) < np.linalg.norm(w) < np.radians(165.0):
            axes.append(w / np.linalg.norm(w))
    if len(axes) >= 2:
        U = np.array(axes)
        close = np.abs(U @ U.T) > np.cos(np.radians(15.0))
        k = int(np.argmax(close.sum(axis=1)))
        if close[k].sum() >= 2:
            group = U[close[k]]
            total = (group * np.sign(group @ U[k])[:, None]).sum(axis=0)
            axis = total / np.linalg.norm(total)
            if abs(axis @ out[0]) < np.cos(np.radians(15.0)):
                out.append(axis)
    return out


def _symmetry_turns(T: np.ndarray, axis: np.ndarray, target_points: np.ndarray
                    ) -> list[np.ndarray]:
    """``T`` turned about ``axis`` through the target's centroid by
    ``k * 360 / SYMMETRY_STEPS`` degrees, ``k = 1 .. SYMMETRY_STEPS - 1``."""
    centre = target_points.mean(axis=0)
    angles = 2 * np.pi * np.arange(1, SYMMETRY_STEPS) / SYMMETRY_STEPS
    out = []
    for R in _rotations(angles[:, None] * axis):
        turn = np.eye(4)
        turn[:3, :3], turn[:3, 3] = R, centre - R @ centre
        out.append(turn @ T)
    return out


def align(source: tuple[np.ndarray, np.ndarray], target: tuple[np.ndarray, np.ndarray],
          seed: int = 0, n_pairs: int = 2000, icp_iterations: int = 20,
          densest_only: bool = False) -> Alignment:
    """Rigid transform taking the ``source`` surflets onto the ``target`` surflets.

    Parameters
    ----------
    source, target : (points (N, 3), normals (N, 3))
        Checked surflet sets (see :func:`graspviz.warping.surflets.as_surflets`), metres.
    seed : int
        Seed of the pair sampling.
    n_pairs : int
        Surflet pairs sampled per shape (the votes grow with it; 2000 suffices for mugs).
    icp_iterations : int
        Most ICP steps of the final refinement (0: the chosen hypothesis as it is).
    densest_only : bool
        The paper's recipe: refine the densest cluster, check no other hypothesis (to
        show what graspviz's check changes).
    """
    n_pairs = check_int("n_pairs", n_pairs, 50, 1_000_000)
    icp_iterations = check_int("icp_iterations", icp_iterations, 0, 1000)
    rng = np.random.default_rng(seed)
    R, c = _votes(source, target, n_pairs, rng)
    if len(R) == 0:
        raise WarpError("no surflet pair of the source matches one of the target: the shapes "
                        "have nothing in common at this tolerance", "source", None,
                        "shapes of one category")
    size = max(_size(source[0]), _size(target[0]))
    hypotheses = _clusters(R, c, size, rng)
    centroid = source[0].mean(axis=0)
    T0 = np.tile(np.eye(4), (len(hypotheses), 1, 1))
    for h, (Rm, cm, _members) in enumerate(hypotheses):
        T0[h, :3, :3] = Rm
        T0[h, :3, 3] = cm - Rm @ centroid
    tgt_tree, src_tree = cKDTree(target[0]), cKDTree(source[0])
    spacing = float(np.median(tgt_tree.query(target[0], k=2)[0][:, 1]))
    src_sub = _subset(source, ICP_POINTS, rng)
    tgt_sub = _subset(target, ICP_POINTS, rng)
    check_s, check_t = _subset(src_sub, CHECK_POINTS, rng), _subset(tgt_sub, CHECK_POINTS, rng)
    score_s, score_t = _subset(src_sub, SCORE_POINTS, rng), _subset(tgt_sub, SCORE_POINTS, rng)
    cap = CHAMFER_CAP * size

    def check(Ts: np.ndarray) -> tuple[np.ndarray, list[float]]:
        # a few ICP steps for all, then the rest for the ``CHECK_KEEP`` best so far
        refined, _it, _rms = _icp(source, target, check_s, check_t, src_tree, tgt_tree, Ts,
                                  CHECK_STEPS[0])
        scores = [_chamfer(score_s, score_t, src_tree, tgt_tree, T, cap) for T in refined]
        keep = np.argsort(scores, kind="stable")[:CHECK_KEEP]
        more, _it, _rms = _icp(source, target, check_s, check_t, src_tree, tgt_tree,
                               refined[keep], CHECK_STEPS[1])
        for k, T in zip(keep, more, strict=True):
            refined[k] = T
            scores[k] = _chamfer(score_s, score_t, src_tree, tgt_tree, T, cap)
        return refined, scores

    if densest_only:
        T0 = T0[:1]
    T1, scores = check(T0)
    best = int(np.argmin(scores))
    if densest_only:
        T, it, rms = _icp(source, target, src_sub, tgt_sub, src_tree, tgt_tree, T1[:1],
                          icp_iterations, gate=GATE_SPACINGS * spacing)
        T = T[0]
        T[:3, :3] = _project_rotation(T[:3, :3])
        return Alignment(T, T0[0], len(R), hypotheses[0][2], 0, tuple(scores),
                         _chamfer(src_sub, tgt_sub, src_tree, tgt_tree, T, cap),
                         it if icp_iterations else 0,
                         float(rms[0]) if icp_iterations else float("nan"))
    # second round: the best turned about the axis of the near symmetry
    axes = _symmetry_axes([T1[best, :3, :3]] + [T[:3, :3] for T in T1], target[0])
    turns = np.array([T for axis in axes for T in _symmetry_turns(T1[best], axis, target[0])])
    T2, scores2 = check(turns)
    T0, T1 = np.concatenate([T0, turns]), np.concatenate([T1, T2])
    scores = np.array(scores + scores2)
    best = int(np.argmin(scores))
    T, it, rms = _icp(source, target, src_sub, tgt_sub, src_tree, tgt_tree,
                      T1[best:best + 1], icp_iterations, gate=GATE_SPACINGS * spacing)
    T = T[0]
    T[:3, :3] = _project_rotation(T[:3, :3])
    residual = _chamfer(src_sub, tgt_sub, src_tree, tgt_tree, T, cap)
    votes = hypotheses[best][2] if best < len(hypotheses) else 0
    return Alignment(T, T0[best], len(R), votes, best, tuple(scores.tolist()), residual,
                     it if icp_iterations else 0, float(rms[0]) if icp_iterations else
                     float("nan"))
