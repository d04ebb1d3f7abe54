"""Every node exits 0, with no traceback, on SIGINT and on SIGTERM at a random moment of its start-up or its work
(5 stops per node and signal; scripts/bench/stop_stress.py runs 50 for docs/reliability.md)."""
from __future__ import annotations

import random

import pytest
from prom_testing.harness import executable
from prom_testing.stop_stress import NODES, RUNNER, stress

STOPS = 5
# s after the start: the interpreter's start-up, imports, construction (the predictor loads its model) and running.
# Only in about the first millisecond (5 ms loaded; the interpreter's ~10 ms where env cannot block signals) a signal
# has its default effect (docs/reliability.md): 0.1 s keeps a loaded CI machine well clear of it.
MIN_DELAY, MAX_DELAY = 0.1, 3.0


@pytest.mark.parametrize('package, name', [*((n, 'node') for n in NODES), ('prom_bringup', RUNNER)])
def test_every_node_executable_starts_in_prom_common_entry(package, name):
    """Not setuptools' wrapper, which runs ~80 ms (0.3 s loaded) of imports before any code of the package."""
    script = executable(package, name).read_text()
    assert script.splitlines()[0].endswith(' -S') and 'import prom_common.entry' in script, \
        f'{package}/{name} is not an entry script of prom_common.entry_scripts: rebuild it with `make build`'


@pytest.mark.parametrize('name', NODES)
def test_node_stops_cleanly_on_sigint_and_sigterm_at_any_moment(name, tmp_path):
    series = stress(name, STOPS, MAX_DELAY, random.Random(), tmp_path, min_delay=MIN_DELAY)
    unclean = [s for run in series for s in run.stops if not s.clean]
    assert not unclean, '\n\n'.join(f'{s.signal} {s.delay:.2f} s after the start: exit code {s.code}'
                                    f'{" (still running)" if s.code is None else ""}\n{s.log_tail}' for s in unclean)


def test_the_stack_runner_stops_cleanly_on_sigint_and_sigterm(tmp_path):
    """Through `ros2 run prom_bringup stack` (exit 0 only when every node exited 0); the runner starts its nodes
    with the signals held, so a node it stops in its interpreter's start-up exits 0 too."""
    series = stress(RUNNER, STOPS, 4.0, random.Random(), tmp_path, min_delay=MIN_DELAY)
    unclean = [s for run in series for s in run.stops if not s.clean]
    assert not unclean, '\n\n'.join(f'{s.signal} {s.delay:.2f} s after the start: exit code {s.code}\n{s.log_tail}'
                                    for s in unclean)
