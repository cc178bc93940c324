"""Lesson 03 (*synergies*, seed 001 A): record your own grasp type and fit its space."""

from __future__ import annotations

import numpy as np

from ..demos import rest_posture
from ..synergies import DEFAULT_COMPONENTS, GRASP_TYPES, GraspLibrary, map_to_robot
from .result import ExerciseResult

#: The worked solution of the record-your-own exercise, headless (what the buttons call);
#: shown only when the student asks (the lesson does not run it).
RECORD_SOLUTION = """\
import numpy as np
from graspviz.controller import Controller
ctrl = Controller(hand="humanlike", object="box")
hand = ctrl.hand
rng = np.random.default_rng(1)
for k in range(4):                          # four hook-like postures, a little different
    q = hand.q_open.copy()
    for f in ("index", "middle", "ring", "little"):
        q[hand.q_index(f + "_mcp")] = 0.3 + rng.normal(0, 0.05)
        q[hand.q_index(f + "_pip")] = 1.3 + rng.normal(0, 0.05)
        q[hand.q_index(f + "_dip")] = 0.9 + rng.normal(0, 0.05)
    ctrl.set(q=hand.clip(q)[0])             # what the joint sliders do
    ctrl.record("my_hook")                  # what the Record button does
print(check_record_exercise(ctrl, "my_hook", hand="allegro"))"""


def check_record_exercise(library: GraspLibrary, grasp_type: str, hand="allegro",
                          min_recorded: int = 3, min_spread_deg: float = 5.0,
                          max_error_deg: float = 5.0, errors=None) -> ExerciseResult:
    """Grade the record-your-own exercise: does ``grasp_type`` make a valid grasp space?

    ``library`` is the :class:`GraspLibrary`, or the controller or app holding it (an app
    also brings the errors its Record button raised: pass the app). Nothing recorded yet
    (and no failed recording) gives a "not answered yet" result that says what to do.
    ``errors``: messages of failed recordings (default: the app's ``record_errors``); any
    of them fails the exercise, since a posture the app failed to record is not in the library.

    Checks, each with a line in ``details``: the type is a custom one (not a built-in
    name); at least ``min_recorded`` postures were recorded; they differ from one another
    (some joint varies by ``min_spread_deg`` or more) and from the relaxed rest posture; a
    space with five components fits for ``hand``; it reproduces every recorded final
    posture within ``max_error_deg`` (RMS over joints); the mapping to the hand does not
    clip. ``value`` is the fitted space (or ``None``).
    """
    msgs: list[str] = []
    ok = True

    def check(cond: bool, good: str, bad: str) -> bool:
        nonlocal ok
        msgs.append(("ok: " if cond else "fix: ") + (good if cond else bad))
        ok = ok and cond
        return cond

    def result(space=None) -> ExerciseResult:
        return ExerciseResult(ok, "PASSED" if ok else "NOT YET", tuple(msgs), value=space)

    if errors is None and hasattr(library, "record_errors"):
        errors = list(library.record_errors)
    library = getattr(library, "controller", library)
    library = getattr(library, "grasp_library", library)
    if errors is not None:
        check(not errors, "the app recorded every posture without an error",
              f"the app failed to record {len(errors)} time(s), last: "
              f"{errors[-1] if errors else ''}")

    if not library.custom_types() and not errors:
        return ExerciseResult(False, "Not answered yet: nothing is recorded. Pose the hand "
                                     "with the joint sliders, type a name, press Record, and "
                                     "repeat three times or more; then check again.",
                              answered=False)
    if not check(grasp_type in library.custom_types(),
                 f"{grasp_type!r} is a new grasp type",
                 f"{grasp_type!r} is not a recorded custom type (custom types: "
                 f"{library.custom_types()}; built-in names {GRASP_TYPES} do not count)"):
        return result()
    rec = library.recorded(grasp_type)
    n = rec.n_demos
    check(n >= min_recorded, f"{n} postures recorded",
          f"only {n} posture(s) recorded; record at least {min_recorded}")
    finals = np.degrees(rec.final_postures())
    spread = float(np.max(finals.max(axis=0) - finals.min(axis=0))) if n > 1 else 0.0
    check(spread >= min_spread_deg, f"the postures vary (largest joint range {spread:.1f} deg)",
          f"the postures are (almost) identical (largest joint range {spread:.1f} deg); vary "
          f"the grasp a little between recordings, e.g. for objects of different sizes")
    rest = np.degrees(rest_posture())
    far = float(np.min(np.max(np.abs(finals - rest), axis=1)))
    check(far >= min_spread_deg, "every posture differs from the relaxed hand",
          "a recorded posture is the relaxed rest posture; pose the hand into a grasp first")
    try:
        space = library.space(grasp_type, hand)
    except ValueError as exc:
        check(False, "", f"no grasp space could be fitted: {exc}")
        return result()
    check(space.n_components == DEFAULT_COMPONENTS,
          f"a {space.n_components}-component space was fitted for {space.hand}",
          f"only {space.n_components} component(s) could be fitted ({'; '.join(space.notes)})")
    target = map_to_robot(rec.final_postures(), space.hand)
    err = np.degrees(np.sqrt(np.mean((space.reconstruct(target) - target) ** 2, axis=1)))
    check(float(err.max()) <= max_error_deg,
          f"the space reproduces every recorded posture (worst RMS error {err.max():.2f} deg)",
          f"recorded posture {int(err.argmax())} is {err.max():.1f} deg RMS away from the "
          "space; record fewer, more consistent postures")
    _, clipped = map_to_robot(rec.final_postures(), space.hand, return_clipped=True)
    check(not clipped, f"the mapping to {space.hand} stays within its joint limits",
          f"the mapping to {space.hand} clips joints {clipped}; avoid extreme postures there")
    return result(space)
