"""Bad input to goal estimation: InputError naming the value and the allowed range."""

import numpy as np
import pytest

from graspviz.errors import InputError
from graspviz.goal import contacts_for_hand, estimate_goal, match_fingers

C4 = np.array([[0.0, 0.0, 0.0], [0.05, 0.0, 0.0], [0.05, 0.03, 0.0], [0.05, 0.06, 0.0]])


@pytest.mark.parametrize("kwargs, name, words", [
    ({"contacts": np.zeros((4, 2))}, "contacts", "(N, 3)"),
    ({"contacts": np.zeros((3, 3))}, "contacts", "4 fingers"),
    ({"contacts": np.full((4, 3), np.nan)}, "contacts", "non-finite"),
    ({"precisions": -1.0}, "precisions", "(0, 1e+12]"),
    ({"precisions": np.ones(5)}, "precisions", "(4,) or (12,)"),
    ({"weights": -1.0}, "weights", ">= 0"),
    ({"weights": np.ones(3)}, "weights", "(11,)"),
    ({"weights": {"wrist": 1.0}}, "weights", "translation"),
    ({"space": "spiral"}, "space", "grasp types are"),
    ({"max_iter": 0}, "max_iter", "[1, 100000]"),
    ({"tol": -1.0}, "tol", "[0, inf)"),
    ({"fingers": ("thumb", "index", "middle", "little")}, "fingers", "not fingers"),
    ({"restarts": 9}, "restarts", "[0, 3]"),
])
def test_bad_values_name_themselves_and_their_range(allegro, kwargs, name, words):
    args = {"space": "multi", "contacts": C4, **kwargs}
    with pytest.raises(InputError) as info:
        estimate_goal(allegro, **args)
    assert info.value.name == name
    assert words in str(info.value)


def test_a_space_of_another_hand_is_refused(allegro):
    from graspviz.synergies import grasp_space
    with pytest.raises(InputError, match="not the joints of hand 'allegro'"):
        estimate_goal(allegro, grasp_space("multi", "humanlike"), C4)


def test_fingers_are_matched_by_name_and_the_little_finger_is_dropped(allegro):
    names = ("thumb", "index", "middle", "ring", "little")
    pts = np.arange(15, dtype=float).reshape(5, 3)
    got, fingers = contacts_for_hand(allegro, pts, names)
    assert fingers == ("thumb", "index", "middle", "ring")
    assert np.array_equal(got, pts[:4])
    rows, tips = match_fingers(allegro.finger_names, ("ring", "little", "thumb"))
    assert rows == [0, 2] and tips == [3, 0]
    with pytest.raises(InputError, match="no contact belongs"):
        match_fingers(allegro.finger_names, ("little",))
    with pytest.raises(InputError, match="which finger"):
        contacts_for_hand(allegro, pts)
