"""Shared, expensive fixtures: the Alex robot and hypotheses on the paper's two objects."""

import pytest

from graspviz import robots
from graspviz.human import paper_object
from graspviz.hypotheses import generate


@pytest.fixture(scope="session")
def alex():
    return robots.load_robot("alex_psyonic")


@pytest.fixture(scope="session")
def psyonic(alex):
    return alex.hand


@pytest.fixture(scope="session")
def cylinder_hypotheses(psyonic):
    obj = paper_object("cylinder")
    return obj, generate(obj, psyonic)


@pytest.fixture(scope="session")
def box_hypotheses(psyonic):
    obj = paper_object("box")
    return obj, generate(obj, psyonic)
