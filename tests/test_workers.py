"""run/workers.py: results in task order from forked workers; a worker's exception, or a worker that
dies, is an error here, never a hang."""

from __future__ import annotations

import os
from concurrent.futures.process import BrokenProcessPool

import pytest

from starcraft_rl.run.workers import map_ordered


def square(x: int) -> int:
    return x * x


def fail_on_three(x: int) -> int:
    if x == 3:
        raise ValueError("three")
    return x


def die_on_three(x: int) -> int:
    if x == 3:
        os._exit(9)  # the worker dies without a word
    return x


def test_results_come_in_task_order_and_on_result_sees_each():
    seen = []
    assert map_ordered(square, range(20), workers=2, on_result=seen.append) == [x * x for x in range(20)]
    assert seen == [x * x for x in range(20)]
    assert map_ordered(square, range(5), workers=1) == [0, 1, 4, 9, 16]


def test_a_workers_exception_is_raised_here():
    with pytest.raises(ValueError, match="three"):
        map_ordered(fail_on_three, range(6), workers=2)


def test_a_worker_that_dies_is_an_error_not_a_hang():
    with pytest.raises(BrokenProcessPool):
        map_ordered(die_on_three, range(6), workers=2)
