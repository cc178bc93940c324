"""The parallel pass's scheduling hint (``tests/file_order.py``'s ``LONGEST_FIRST``) names
test files that exist, once each, and collection puts their tests first, in that order."""

from __future__ import annotations

from pathlib import Path

import file_order

TESTS = Path(__file__).parent


def test_every_listed_file_exists_once():
    listed = file_order.LONGEST_FIRST
    assert len(set(listed)) == len(listed)
    missing = [name for name in listed if not (TESTS / name).is_file()]
    assert not missing, f"LONGEST_FIRST names files that are gone: {missing}"


def test_listed_files_come_first_in_order_and_a_files_tests_keep_theirs():
    class Item:
        def __init__(self, nodeid: str) -> None:
            self.nodeid = nodeid

    names = ["tests/a_test.py::one", f"tests/{file_order.LONGEST_FIRST[1]}::x",
             "tests/b_test.py::two", f"tests/{file_order.LONGEST_FIRST[0]}::y",
             f"tests/{file_order.LONGEST_FIRST[1]}::z", "tests/a_test.py::three"]
    items = [Item(n) for n in names]
    file_order.longest_first(items)
    assert [i.nodeid for i in items] == [names[3], names[1], names[4], names[0], names[2],
                                         names[5]]
