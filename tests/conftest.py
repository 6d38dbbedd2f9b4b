"""Fixtures; the factories and reference computations live in tests/helpers.py."""

from __future__ import annotations

import pytest

from searchopt.problem import HorizonProblem

from .helpers import make_problem


@pytest.fixture
def tiny() -> HorizonProblem:
    return make_problem(0, n_agents=1)
