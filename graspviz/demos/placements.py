"""Where each synthetic grasp type puts its object, and the hand's start (its *setup*).

For every type of :mod:`graspviz.demos.postures` a setup places the object in the palm
frame of the human-like hand (+x distal, +y radial, the palm facing -z) from the subject's
and the trial's parameters (:func:`graspviz.demos.synthetic.trial_parameters`), and says
how the hand gets onto it (:data:`SETUPS`):

* power types (:class:`~graspviz.demos.power.PowerSetup`): the object against the palm
  (surrounding: a cylinder across it, tilted towards the index's base; sphere: a ball
  under the middle of the palm) or below the fingers (hook; a mug's handle: the index and
  middle through it, the palm on the body, :func:`_through_handle`), the preshape, the
  fingers' closing rates and the thumb's candidate ways of closing;
* precision types (:class:`~graspviz.demos.precision.PrecisionSetup`): the subject's
  preferred posture (:data:`REFERENCE`, :data:`THUMB_REFERENCE`), whose opposing tips
  meet the thumb's; the grip axis ``n`` bisects the thumb's and the opposing fingers'
  distal links (tip to tip); the object's centre lies on it and moves towards the thumb
  by :data:`SHARE` of its size as it grows; the pads' targets lie ``size`` either side of
  it (tripod: the index and middle pads side by side, the subject's gap apart);
* lateral: the object's face against the radial side of the index finger's proximal
  phalanx near the PIP, the thumb's pad on its other face straight across (an opposing
  pair).

Objects that stick out of the hand (pencils, keys, cards) point away from the palm and are
held :data:`HOLD_MARGIN` inside their near end. Metres, radians (angles in the tables in
degrees).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..contact.chains import chain_state, finger_chains, signed_distances
from ..geometry import rotation_matrix
from ..humanlike import FINGERS, load_params
from .feasible import palm_points
from .postures import CONTACT_FINGERS_ON, OPPOSING, finger_links, object_pose, unit
from .power import PowerSetup
from .precision import PrecisionSetup
from .props import PROPS

__all__ = ["HOLD_MARGIN", "LOOP_ABD_DEG", "LOOP_ALONG", "LOOP_FINGERS", "LOOP_GAP",
           "OPENING_DEG_PER_MM", "PALM_CENTRE", "REFERENCE", "SETUPS",
           "SHARE", "THUMB_REFERENCE"]


# -- power types ---------------------------------------------------------------------------
def _power_preshape(hand, N: int, abd_deg: np.ndarray) -> np.ndarray:
    """Abductions ``abd_deg (N, 4)`` degrees; straight, slightly flexed fingers; thumb out."""
    q, ix = (np.zeros((N, hand.nq)), hand.q_index)
    for k, f in enumerate(FINGERS):
        q[:, ix(f"{f}_mcp_abd")] = np.radians(abd_deg[:, k])
        q[:, ix(f"{f}_mcp")] = np.radians(5.0)
        q[:, ix(f"{f}_pip")] = np.radians(5.0)
        q[:, ix(f"{f}_dip")] = np.radians(3.0)
    q[:, ix("thumb_cmc_flex")] = np.radians(-5.0)
    q[:, ix("thumb_mcp")] = np.radians(-5.0)
    return q


def _finger_rates(P: dict[str, np.ndarray], rng: np.random.Generator, mcp: float = 1.0
                  ) -> np.ndarray:
    """Closing rates ``(N, 4, 3)``: MCP ``mcp``, PIP the subject's, DIP ``dip_ratio`` of it."""
    N = len(P["pip_rate"])
    pip = P["pip_rate"][:, None] * np.exp(rng.normal(0.0, 0.05, (N, 4)))
    dip = pip * P["dip_ratio"][:, None]
    return np.stack([np.full((N, 4), mcp), pip, dip], axis=-1)


def _thumb_candidates(P: dict[str, np.ndarray], base_deg: float
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The thumb's candidates of a power grasp, in the order tried: CMC abductions
    ``(N, C)`` rad (the subject's preference first, then 12 and 24 degrees either side,
    within 12-67 degrees), closing rates of CMC flexion, MCP and IP ``(N, C, 3)`` (a
    sweep, a curl, a curl led by the IP) and start postures ``(N, C, 3)`` rad (slightly
    or fully extended)."""
    pref = base_deg + P["thumb_abd"]
    N = len(pref)
    ways = [((-5.0, -5.0, 0.0), (1.0, 1.0, 1.2)), ((-5.0, -5.0, 0.0), (0.3, 1.0, 1.2)),
            ((-5.0, -5.0, 0.0), (0.3, 1.0, 2.0)), ((-4.0, -8.0, -10.0), (0.3, 1.0, 1.2))]
    abd, rates, start = [], [], []
    for off in (0.0, -12.0, 12.0, -24.0, 24.0):
        for st, rt in ways:
            abd.append(np.clip(pref + off, 12.0, 67.0))
            rates.append(np.tile(rt, (N, 1)))
            start.append(np.tile(st, (N, 1)))
    return (np.radians(np.stack(abd, 1)), np.stack(rates, 1), np.radians(np.stack(start, 1)))


def _surrounding(hand, sizes, names, objs, P, rng) -> PowerSetup:
    N = len(sizes)
    s = 0.080 + P["reach"] + rng.normal(0.0, 0.002, N)
    tilt = np.radians(15.0 + P["tilt"] + rng.normal(0.0, 3.0, N))
    centre = np.column_stack([s, np.zeros(N), -(sizes + 0.5 * hand.palm_thickness)])
    axis = np.column_stack([np.sin(tilt), np.cos(tilt), np.zeros(N)])
    T = np.concatenate([object_pose(nm, centre[i:i + 1], [[0.0, 0.0, -1.0]], axis[i:i + 1])
                        for i, nm in enumerate(names)])
    abd = np.array([2.0, 0.0, -2.0, -4.0]) * P["spread"][:, None] + rng.normal(0, 1.0, (N, 4))
    return PowerSetup(objs, T, _power_preshape(hand, N, abd), _finger_rates(P, rng),
                      *_thumb_candidates(P, 45.0))


def _sphere(hand, sizes, names, objs, P, rng) -> PowerSetup:
    N = len(sizes)
    s = 0.072 + P["reach"] + rng.normal(0.0, 0.002, N)
    y = -0.0065 + rng.normal(0.0, 0.0015, N)  # between the index (25 mm) and little (-38 mm)
    centre = np.column_stack([s, y, -(sizes + 0.5 * hand.palm_thickness)])
    T = np.concatenate([object_pose(nm, centre[i:i + 1], [[0.0, 0.0, -1.0]], [[0.0, 1.0, 0.0]])
                        for i, nm in enumerate(names)])
    lateral = np.array([load_params()["fingers"][f]["mcp"][1] for f in FINGERS])[None] - y[:, None]
    converge = -0.2 * np.degrees(np.arctan(lateral / 0.07))   # the fingers lean onto the ball
    abd = converge * P["spread"][:, None] + rng.normal(0.0, 1.0, (N, 4))
    return PowerSetup(objs, T, _power_preshape(hand, N, abd), _finger_rates(P, rng),
                      *_thumb_candidates(P, 50.0))


def _hook(hand, sizes, names, objs, P, rng) -> PowerSetup:
    N = len(sizes)
    s = 0.092 + P["reach"] + rng.normal(0.0, 0.002, N)
    tilt = np.radians(0.5 * P["tilt"] + rng.normal(0.0, 2.0, N))
    below = 0.018 + rng.normal(0.0, 0.002, N)     # the handle's top below the finger line
    centre = np.column_stack([s, np.zeros(N), -(sizes + below)])
    axis = np.column_stack([np.sin(tilt), np.cos(tilt), np.zeros(N)])
    T = np.concatenate([object_pose(nm, centre[i:i + 1], [[0.0, 0.0, -1.0]], axis[i:i + 1])
                        for i, nm in enumerate(names)])
    abd = np.array([1.0, 0.0, -1.0, -2.0]) * P["spread"][:, None] + rng.normal(0, 1.0, (N, 4))
    q = _power_preshape(hand, N, abd)
    ix = hand.q_index
    for f in FINGERS:                             # a hook preshape: the fingers half curled
        q[:, ix(f"{f}_pip")] = np.radians(30.0)
        q[:, ix(f"{f}_dip")] = np.radians(18.0)
    # the thumb stays out of the grasp, lying along the side of the palm
    q[:, ix("thumb_cmc_abd")] = np.radians(np.clip(3.0 + 0.3 * P["thumb_abd"]
                                                   + rng.normal(0, 1.0, N), 1.5, 10.0))
    q[:, ix("thumb_cmc_flex")] = np.radians(np.clip(-2.0 + 0.3 * P["thumb_flex"]
                                                    + rng.normal(0, 1.0, N), -4.0, 4.0))
    q[:, ix("thumb_mcp")] = np.radians(5.0 + rng.normal(0.0, 1.5, N))
    q[:, ix("thumb_ip")] = np.radians(8.0 + rng.normal(0.0, 1.5, N))
    rates = _finger_rates(P, rng, mcp=0.35)
    loop = np.array([nm == "mug handle" for nm in names])
    if loop.any():
        T[loop], q[loop], rates[loop] = _through_handle(
            hand, [o for o, lp in zip(objs, loop, strict=True) if lp], q[loop], rates[loop],
            {k: v[loop] for k, v in P.items()}, rng)
    return PowerSetup(objs, T, q, rates, whole=loop)


#: The hook through a mug's handle (:func:`_through_handle`). The fingers that pass
#: through the handle's opening: its height at the fingers' backs (the tube's inner side,
#: 24 mm from its centre line's centre, less a finger's 5 mm half thickness, about 15 mm
#: from the body) is 2 x 14-19 mm on the source mug, which holds the index and middle
#: (25 mm apart at the MCPs, drawn together by :data:`LOOP_ABD_DEG`), not the ring as
#: well (20 mm further). The gap (m, mean and standard deviation, clipped to 0.05-0.6 mm)
#: between their backs and the tube, and between the palm's face and the body; the range
#: of the share of the proximal phalanx (from the MCP) searched for where the tube lies;
#: abductions and MCP flexions (degrees) of index to little; the turn (degrees) of the
#: hand about the handle's axis that moves the ring finger out from under the handle's
#: lower bend. Choices of this synthetic model.
LOOP_FINGERS: tuple[str, ...] = CONTACT_FINGERS_ON[("hook", "mug handle")]
LOOP_GAP = (0.3e-3, 0.1e-3)
LOOP_ALONG = (0.15, 0.85)
LOOP_ABD_DEG = (-6.0, 4.0, -13.0, -16.0)
LOOP_MCP_DEG = (5.0, 5.0, 2.5, 5.0)
LOOP_ROLL_DEG = 25.0


def _through_handle(hand, mugs: list, q: np.ndarray, rates: np.ndarray,
                    P: dict[str, np.ndarray], rng: np.random.Generator
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A hook through the handle of each of ``mugs`` (``N``, :class:`graspviz.objects.Mug`
    in their own frames), as people carry a mug by its handle.

    The index and middle (:data:`LOOP_FINGERS`) pass through the handle's opening, the
    inner side of its tube :data:`LOOP_GAP` from the backs of their proximal phalanges
    (the fingers' midpoint on a circle about the tube's centre line's centre, turned by
    :data:`LOOP_ROLL_DEG` about the handle's axis). Where along the phalanges the tube
    lies is found by bisection so that the palm's face rests on the body
    (:data:`LOOP_GAP` from it, beside the handle). They keep their MCP and close PIP and
    DIP until their middle and distal phalanges rest on the body: the tube pushed out, the
    body in, an opposing pair on one rigid object, and the palm pushing the mug away from
    the wrist. The ring, which does not fit, keeps its MCP nearly straight under the
    handle and curls onto the body below it; the little finger, below the mug, keeps its
    preshape; the thumb (out of the grasp) lies along the palm.

    Returns the whole mugs' poses in the palm frame ``(N, 4, 4)``, the preshapes
    ``q (N, nq)`` and the closing rates ``(N, 4, 3)`` (index, middle, ring, little)."""
    N = len(mugs)
    q, rates = q.copy(), rates.copy()
    ix = hand.q_index
    margin = np.radians(1.2)            # clear of the limits (LIMIT_MARGIN is 1 degree)
    for f, abd in zip(FINGERS, LOOP_ABD_DEG, strict=True):
        j = ix(f"{f}_mcp_abd")
        q[:, j] = np.clip(np.radians(abd + rng.normal(0.0, 1.0, N)), hand.lower[j] + margin,
                          hand.upper[j] - margin)
    for f, mcp in zip(FINGERS, LOOP_MCP_DEG, strict=True):
        q[:, ix(f"{f}_mcp")] = np.radians(np.clip(mcp + rng.normal(0.0, 1.0, N), 2.0, 9.0))
    rates[:, :3, 0] = 0.0       # index, middle and ring keep their MCP, close PIP and DIP
    rates[:, 3] = 0.0           # the little finger, below the mug, keeps its preshape
    ch = finger_chains(hand, list(LOOP_FINGERS))
    c, _ = chain_state(ch, q[:, ch.q_index])         # (N, 2, J + 1, 3): abd, MCP, PIP ...
    mcp, pip = c[:, :, 1], c[:, :, 2]
    t_p = 0.5 * finger_links()[1][0]
    gap = np.clip(rng.normal(*LOOP_GAP, N), 0.05e-3, 0.6e-3)
    palm_gap = np.clip(rng.normal(*LOOP_GAP, N), 0.05e-3, 0.6e-3)
    tilt = np.radians(0.5 * P["tilt"] + rng.normal(0.0, 1.5, N))
    roll = np.radians(LOOP_ROLL_DEG + rng.normal(0.0, 2.0, N))

    def pose(along: np.ndarray) -> np.ndarray:
        pts = mcp + along[:, None, None] * (pip - mcp)                     # (N, 2, 3)
        e = unit(pts[:, 0] - pts[:, 1])              # across the fingers, towards the index
        d = unit(np.mean(pip - mcp, axis=1))
        d = unit(d - np.sum(d * e, -1, keepdims=True) * e)
        n = np.cross(d, e)                           # the back of the fingers
        half = 0.5 * np.linalg.norm(pts[:, 0] - pts[:, 1], axis=-1)
        T = np.zeros((N, 4, 4))
        for i, mug in enumerate(mugs):
            R = rotation_matrix(n[i], tilt[i]) @ np.column_stack([n[i], d[i], e[i]])
            rho = mug.handle_radius - 0.5 * mug.handle_thickness - t_p - gap[i]
            centre = mug.body_centre + np.array([mug.radius - 0.5 * mug.wall, 0.0, 0.0])
            M = centre + np.array([np.sqrt(max(rho**2 - half[i] ** 2, 0.0)), 0.0, 0.0])
            # turned about the handle's axis through its centre: the fingers' backs stay on
            # the tube, the ring finger moves out under the handle's lower bend
            Ry = rotation_matrix(np.array([0.0, 1.0, 0.0]), roll[i])
            R = R @ Ry
            T[i, :3, :3], T[i, :3, 3], T[i, 3, 3] = R, np.mean(pts[i], 0) - R @ (
                centre + Ry.T @ (M - centre)), 1.0
        return T

    def palm_clearance(along: np.ndarray) -> np.ndarray:
        Tw = np.linalg.inv(pose(along))
        return signed_distances(mugs, palm_points(hand, Tw)).min(-1) - palm_gap

    # where along the phalanges the tube lies: the palm's face then rests on the body
    # (bisection: the farther out the tube, the farther the palm from the body)
    lo, hi = np.full(N, LOOP_ALONG[0]), np.full(N, LOOP_ALONG[1])
    for _ in range(24):
        mid = 0.5 * (lo + hi)
        inside = palm_clearance(mid) < 0.0
        lo, hi = np.where(inside, mid, lo), np.where(inside, hi, mid)
    return pose(hi), q, rates


# -- precision and lateral types -------------------------------------------------------------
#: Fingers off the object open with the grip (finger enslaving: Zatsiorsky et al. 2000,
#: Lang and Schieber 2004): their MCP and PIP extend this much per millimetre of the
#: grip's width, degrees (a choice of this synthetic model).
OPENING_DEG_PER_MM = 0.6


def _curl(hand, q: np.ndarray, P: dict[str, np.ndarray], rng: np.random.Generator,
          fingers: dict[str, tuple[float, float, float]], fixed: tuple[str, ...] = (),
          width: np.ndarray | None = None) -> None:
    """Set ``fingers`` ``{name: (abduction, MCP, PIP)}`` degrees. The ``fixed`` ones (the
    fingers that hold the object) keep them up to trial noise; the others curl by the
    subject's gain with the ulnar bias and open by :data:`OPENING_DEG_PER_MM` per mm of
    the grip's ``width (N,)`` (m). DIP by the subject's ratio. In place."""
    N = len(q)
    opening = 0.0 if width is None else OPENING_DEG_PER_MM * 1e3 * np.asarray(width)
    for f, (abd, mcp, pip) in fingers.items():
        free = f not in fixed
        gain = P["gain"] if free else 1.0
        ul = P["ulnar"] * FINGERS.index(f) / 3.0 if free else 0.0
        m = gain * mcp + ul - free * opening + rng.normal(0.0, 1.0, N)
        p = gain * pip + ul - free * opening + rng.normal(0.0, 1.0, N)
        q[:, hand.q_index(f"{f}_mcp_abd")] = np.radians(abd * P["spread"]
                                                        + rng.normal(0.0, 1.0, N))
        q[:, hand.q_index(f"{f}_mcp")] = np.radians(np.clip(m, 2.0, 85.0))
        q[:, hand.q_index(f"{f}_pip")] = np.radians(np.clip(p, 2.0, 85.0))
        q[:, hand.q_index(f"{f}_dip")] = np.radians(np.clip(P["dip_ratio"] * p, 2.0, 85.0))


def _thumb_rest(hand, q: np.ndarray, P: dict[str, np.ndarray], deg: tuple[float, ...]) -> None:
    ix = hand.q_index
    q[:, ix("thumb_cmc_abd")] = np.radians(deg[0] + P["thumb_abd"])
    q[:, ix("thumb_cmc_flex")] = np.radians(deg[1] + P["thumb_flex"])
    q[:, ix("thumb_mcp")] = np.radians(deg[2])
    q[:, ix("thumb_ip")] = np.radians(deg[3])


def _distal_pad(hand, q: np.ndarray, finger: str
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Tips ``(N, 3)``, pad normals ``(N, 3)`` (the distal link's closing direction) and
    distal link directions ``(N, 3)`` (towards the tip)."""
    ch = finger_chains(hand, [finger])
    c, a = chain_state(ch, q[:, ch.q_index])
    c, a = c[:, 0], a[:, 0]
    d = unit(c[:, -1] - c[:, -2])
    return c[:, -1], unit(np.cross(a[:, -1], d)), d


def _jitter_direction(n: np.ndarray, sigma_deg: float, rng: np.random.Generator
                      ) -> np.ndarray:
    axis = unit(rng.normal(size=n.shape))
    return unit(np.einsum("nij,nj->ni", rotation_matrix(unit(axis), np.radians(rng.normal(
        0.0, sigma_deg, len(n)))), n))


def _precision_frame(hand, q_ref: np.ndarray, opposing: tuple[str, ...], P, rng
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Grip centre at zero size ``(N, 3)``, grip axis ``n`` (from the thumb to the opposing
    pads) and the direction ``v`` from the ulnar to the radial opposing pad, from the
    reference posture ``q_ref`` (the subject's preferred one, its thumb tip meeting the
    opposing tips). ``n`` bisects the thumb's and the opposing fingers' distal links
    (tip to tip: both links meet the object equally steeply, so that their pads, not the
    links behind them, rest on it); the centre is the opposing pads' contact point (where
    an object of zero size would sit). Both are jittered by the subject and the trial."""
    pads = [_distal_pad(hand, q_ref, f) for f in opposing]
    tip = np.mean([p[0] for p in pads], axis=0)
    link = unit(np.mean([p[2] for p in pads], axis=0))
    _, _, thumb_link = _distal_pad(hand, q_ref, "thumb")
    n = unit(thumb_link - link)
    t_f = finger_links()[1][2]
    centre = tip - 0.5 * t_f * n + P["grip"] + rng.normal(0.0, 0.0008, tip.shape)
    n = _jitter_direction(n, 2.0, rng)
    v = (pads[0][0] - pads[-1][0]) if len(pads) > 1 else np.tile([0.0, 1.0, 0.0], (len(n), 1))
    return centre, n, unit(v - np.sum(v * n, -1, keepdims=True) * n)


#: Precision types: how far the grip centre moves towards the thumb as the object grows,
#: as a share of its size (0: the opposing pads open by the whole size, the thumb by
#: none of it; 1: the other way round).
SHARE: dict[str, float] = {"pinch": 0.5, "tripod": 0.2}


def _thumb_half_thickness(hand) -> float:
    return 0.5 * float(hand.link_thickness["thumb"][-1])


#: The subjects' preferred postures of the precision and lateral types, degrees: per
#: finger (abduction, MCP, PIP) (DIP by the subject's coupling; the fingers that do not
#: hold the object curl by the subject's gain), and the thumb's (CMC abduction, CMC
#: flexion, MCP, IP) (plus the subject's offsets). The opposing fingers' tips meet the
#: thumb's; the object sits between them and they open around it. The tripod's index and
#: middle flex 8 degrees more at the MCP than model 2 had them: their pads then meet the
#: thumb inside its workspace rather than at its edge, where a millimetre of grip noise
#: swung the thumb's MCP and IP by about 9 degrees (their variance was 77-83 deg^2, now
#: 19-22) and object size explained only 16 % of the tripod's variance (32 % in model 3).
REFERENCE: dict[str, dict[str, tuple[float, float, float]]] = {
    "pinch": {"index": (0.0, 45.0, 45.0), "middle": (-2.0, 55.0, 65.0),
              "ring": (-4.0, 62.0, 70.0), "little": (-6.0, 65.0, 72.0)},
    "tripod": {"index": (-5.0, 53.0, 30.0), "middle": (4.0, 56.0, 32.0),
               "ring": (-2.0, 55.0, 65.0), "little": (-4.0, 60.0, 70.0)},
    "lateral": {"index": (0.0, 50.0, 62.0), "middle": (-2.0, 58.0, 68.0),
                "ring": (-4.0, 62.0, 70.0), "little": (-6.0, 64.0, 72.0)},
}
THUMB_REFERENCE: dict[str, tuple[float, float, float, float]] = {
    "pinch": (52.0, 12.0, 28.0, 28.0), "tripod": (55.0, 28.0, 12.0, 12.0),
    "lateral": (20.0, 15.0, 15.0, 10.0),
}
#: Roughly the middle of the palm, palm frame (m): objects stick out away from it.
PALM_CENTRE = np.array([0.040, 0.0, 0.0])
#: How far (m) inside its end an object that sticks out of the hand is held.
HOLD_MARGIN = 0.010


def _sticking_out(names: list[str], objs: list, contact: np.ndarray, n: np.ndarray
                  ) -> np.ndarray:
    """Poses ``(N, 4, 4)`` of objects gripped across ``n`` at ``contact`` (the point on the
    grip axis between the pads), each turned so that its long axis (a box's or cylinder's
    local z) points away from the palm and shifted along it so that the pads hold it
    :data:`HOLD_MARGIN` inside its near end."""
    away = contact - PALM_CENTRE
    away = unit(away - np.sum(away * n, -1, keepdims=True) * n)
    out = []
    for i, (name, obj) in enumerate(zip(names, objs, strict=True)):
        grip = PROPS[name].grip
        half = float(obj.bounds()[1][2]) if grip in ("x", "radial") \
            and PROPS[name].parts is None else 0.0
        v = away[i] if grip == "radial" else np.cross(away[i], n[i])
        centre = contact[i] + max(0.0, half - HOLD_MARGIN) * away[i]
        out.append(object_pose(name, centre[None], n[i:i + 1], v[None]))
    return np.concatenate(out)


def _pinch(hand, sizes, names, objs, P, rng) -> PrecisionSetup:
    N = len(sizes)
    q = np.zeros((N, hand.nq))
    _curl(hand, q, P, rng, REFERENCE["pinch"], fixed=OPPOSING["pinch"], width=2 * sizes)
    _thumb_rest(hand, q, P, THUMB_REFERENCE["pinch"])
    centre, n, _ = _precision_frame(hand, q, ("index",), P, rng)
    centre = centre - (SHARE["pinch"] * sizes)[:, None] * n
    t_f, t_t = 0.5 * finger_links()[1][2], _thumb_half_thickness(hand)
    targets = {"index": centre + (sizes + t_f)[:, None] * n,
               "thumb": centre - (sizes + t_t)[:, None] * n}
    return PrecisionSetup(objs, _sticking_out(names, objs, centre, n), q, targets,
                          P["dip_ratio"])


def _tripod(hand, sizes, names, objs, P, rng) -> PrecisionSetup:
    N = len(sizes)
    q = np.zeros((N, hand.nq))
    _curl(hand, q, P, rng, REFERENCE["tripod"], fixed=OPPOSING["tripod"], width=2 * sizes)
    _thumb_rest(hand, q, P, THUMB_REFERENCE["tripod"])
    centre, n, v = _precision_frame(hand, q, ("index", "middle"), P, rng)
    centre = centre - (SHARE["tripod"] * sizes)[:, None] * n
    t_f, t_t = 0.5 * finger_links()[1][2], _thumb_half_thickness(hand)
    sphere = np.array([PROPS[nm].kind == "sphere" for nm in names])[:, None]
    rho = (sizes + t_f)[:, None]
    # alternatives: the subject's pad gap, then 4 mm wider (the index and middle finger's
    # MCPs are 25 mm apart and their abductions are limited)
    half_gap = 0.5 * (P["pad_gap"][:, None] + np.array([0.0, 0.004]))          # (N, A)
    beta = np.arcsin(np.clip(half_gap / rho, 0.0, 0.9))
    # spheres: both pads on the sphere, either side of the grip axis; cylinders (their axis
    # along v): both pads on one line of the side, half_gap either side of the middle
    along = np.where(sphere, rho * np.cos(beta), rho)[..., None]
    side = np.where(sphere, rho * np.sin(beta), half_gap)[..., None]
    base = centre[:, None] + along * n[:, None]
    targets = {"index": base + side * v[:, None], "middle": base - side * v[:, None],
               "thumb": centre - (sizes + t_t)[:, None] * n}
    T = np.concatenate([object_pose(nm, centre[i:i + 1], n[i:i + 1], v[i:i + 1])
                        for i, nm in enumerate(names)])
    return PrecisionSetup(objs, T, q, targets, P["dip_ratio"])


def _lateral(hand, sizes, names, objs, P, rng) -> PrecisionSetup:
    N = len(sizes)
    q = np.zeros((N, hand.nq))
    _curl(hand, q, P, rng, REFERENCE["lateral"], fixed=("index",), width=2 * sizes)
    _thumb_rest(hand, q, P, THUMB_REFERENCE["lateral"])
    ch = finger_chains(hand, ["index"])
    c, a = chain_state(ch, q[:, ch.q_index])
    c, a = c[:, 0], a[:, 0]                       # joint centres (abd, MCP, PIP, DIP, tip)
    side = unit(a[:, 1])                         # the flexion axis points radially
    frac = np.clip(0.92 + rng.normal(0.0, 0.03, N), 0.85, 0.98)[:, None]
    # the object's face rests on the side of the index's proximal phalanx near the PIP
    # (its thickest link: a face along the finger touches it first; the middle phalanx,
    # 1.25 mm thinner, lies along it) and the thumb's pad presses it straight against
    # that point: an opposing pair across the object
    surface = c[:, 1] + frac * (c[:, 2] - c[:, 1]) + 0.5 * max(finger_links()[1]) * side
    t_t = _thumb_half_thickness(hand)
    T = _sticking_out(names, objs, surface + sizes[:, None] * side, side)
    targets = {"thumb": surface + (2.0 * sizes + t_t)[:, None] * side}
    return PrecisionSetup(objs, T, q, targets, P["dip_ratio"], holding=("index",))


#: Per synthetic type, its setup: ``(hand, sizes (N,), names, objects, subject and trial
#: parameters, rng) -> PowerSetup | PrecisionSetup``.
SETUPS: dict[str, Callable] = {
    "tripod": _tripod, "surrounding": _surrounding, "lateral": _lateral, "pinch": _pinch,
    "sphere": _sphere, "hook": _hook,
}
