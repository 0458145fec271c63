"""Test lanes: the fast lane (-m "not slow") leaves out the full-biped physics, NLP and render tests.

A test is slow when it is marked slow, when it runs the full biped (marked physics), or when its module
is one whose every test runs long physics, NLP solves or rendering (SLOW_MODULES).
"""

from __future__ import annotations

import pytest

SLOW_MODULES = {
    "test_walk_run",  # 23 s composites
    "test_robustness",  # scenarios of 10-20 s
    "test_feasibility_nlp",  # transition NLPs
    "test_dm_walker",  # another package's biped, 20 s runs
    "test_walker2d",
}


def pytest_collection_modifyitems(items) -> None:
    for item in items:
        module = item.module.__name__.rsplit(".", 1)[-1] if item.module else ""
        if item.get_closest_marker("physics") or module in SLOW_MODULES:
            item.add_marker(pytest.mark.slow)
