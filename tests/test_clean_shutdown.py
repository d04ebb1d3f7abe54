"""Every node exits 0, with no traceback, on SIGINT and on SIGTERM at a random moment of its start-up or its work
(5 stops per node and signal; scripts/bench/stop_stress.py runs 50 for docs/reliability.md)."""
from __future__ import annotations

import random

import pytest
from prom_testing.stop_stress import NODES, RUNNER, stress

STOPS = 5
# s after the start: imports, construction (the predictor loads its model) and running. Before ~0.15 s the Python
# interpreter has not run any of the node's code yet and a signal has its default effect (docs/reliability.md).
MIN_DELAY, MAX_DELAY = 0.3, 3.0


@pytest.mark.parametrize('name', NODES)
def test_node_stops_cleanly_on_sigint_and_sigterm_at_any_moment(name, tmp_path):
    series = stress(name, STOPS, MAX_DELAY, random.Random(), tmp_path, min_delay=MIN_DELAY)
    unclean = [s for run in series for s in run.stops if not s.clean]
    assert not unclean, '\n\n'.join(f'{s.signal} {s.delay:.2f} s after the start: exit code {s.code}'
                                    f'{" (still running)" if s.code is None else ""}\n{s.log_tail}' for s in unclean)


def test_the_stack_runner_stops_cleanly_on_sigint_and_sigterm(tmp_path):
    """Through `ros2 run prom_bringup stack` (exit 0 only when every node exited 0). From 1 s: its nodes start
    after the runner's own imports, and each node's first ~0.1 s is the interpreter's (docs/reliability.md)."""
    series = stress(RUNNER, 3, 4.0, random.Random(), tmp_path, min_delay=1.0)
    unclean = [s for run in series for s in run.stops if not s.clean]
    assert not unclean, '\n\n'.join(f'{s.signal} {s.delay:.2f} s after the start: exit code {s.code}\n{s.log_tail}'
                                    for s in unclean)
