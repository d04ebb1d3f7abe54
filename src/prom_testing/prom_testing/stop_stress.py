"""Stop a node with SIGINT or SIGTERM at a random moment after its start, many times, and say how each stop went.

Used by tests/test_clean_shutdown.py (a few stops per node and signal) and scripts/bench/stop_stress.py (many). Each
node runs as it would in the stack: camera_replay loops a video, prom_predictor is fed by a camera_replay and runs the
shipped model, mpc_planner is fed by both, prom_sim steps its world. A stop is clean when the process exits 0 within
`exit_timeout` with no traceback in its output.
"""
from __future__ import annotations

import random
import signal
import statistics
import subprocess
import time
from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from prom_testing.harness import NodeProcess

NODES = ('camera_replay', 'prom_predictor', 'mpc_planner', 'prom_sim')
RUNNER = 'stack'   # prom_bringup's runner (`ros2 run prom_bringup stack`): the three nodes of the stack on a replay
SIGNALS = {'SIGINT': signal.SIGINT, 'SIGTERM': signal.SIGTERM}
SIM = {'width': 64, 'height': 48, 'step_rate': 20.0, 'real_time_factor': 2.0, 'crossers': 1}


@dataclass
class Stop:
    node: str
    signal: str
    delay: float            # seconds between the start of the process and the signal
    code: int | None        # exit code; None if it was still running after exit_timeout (then killed)
    exit_time: float        # seconds between the signal and the exit
    traceback: bool
    log_tail: str = ''

    @property
    def clean(self) -> bool:
        return self.code == 0 and not self.traceback


@dataclass
class Series:
    node: str
    signal: str
    stops: list[Stop] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        times = sorted(s.exit_time for s in self.stops if s.code is not None)
        return {'node': self.node, 'signal': self.signal, 'stops': len(self.stops),
                'clean': sum(s.clean for s in self.stops),
                'exit_codes': sorted({str(s.code) for s in self.stops}),
                'tracebacks': sum(s.traceback for s in self.stops),
                'hung': sum(s.code is None for s in self.stops),
                'exit_time_p50_s': round(statistics.median(times), 3) if times else None,
                'exit_time_max_s': round(times[-1], 3) if times else None}


def video(folder: Path) -> Path:
    from prom_testing import footage

    return footage.write_video(folder / 'loop.avi', footage.frames(60, 160, 120, 3, seed=1), fps=30.0)


def node_params(name: str, folder: Path) -> dict[str, Any]:
    """Parameters of the node under test: each one busy the way it is in the stack."""
    if name == 'camera_replay':
        return {'source': str(video(folder)), 'loop': True, 'publish_clock': True}
    if name == 'prom_predictor':
        return {'predict_rate': 10.0}
    if name == 'mpc_planner':
        return {'goal_x': 3.0, 'samples': 500}
    if name == RUNNER:
        return {'source': str(video(folder))}
    return dict(SIM)


@contextmanager
def feeders(name: str, folder: Path) -> Iterator[list[NodeProcess]]:
    """The upstream nodes `name` needs to be busy: none for the replay and the sim; a camera for the predictor; a
    camera and a predictor for the planner. They run for the whole series and are not stopped by it."""
    with ExitStack() as stack:
        procs = []
        if name in ('prom_predictor', 'mpc_planner'):
            procs.append(stack.enter_context(NodeProcess('camera_replay', params={
                'source': str(video(folder)), 'loop': True})))
        if name == 'mpc_planner':
            procs.append(stack.enter_context(NodeProcess('prom_predictor')))
        yield procs


def launch(name: str, params: dict[str, Any]) -> NodeProcess:
    if name == RUNNER:   # it takes the launch file's name:=value arguments, not --ros-args
        return NodeProcess('prom_bringup', 'stack', args=[f'{k}:={v}' for k, v in params.items()])
    return NodeProcess(name, params=params)


def stop_once(name: str, sig: str, delay: float, params: dict[str, Any], exit_timeout: float = 15.0) -> Stop:
    """The runner gives its nodes 10 s after its SIGINT before it terminates one: `exit_timeout` is longer."""
    with launch(name, params) as proc:
        time.sleep(max(0.0, delay - (time.monotonic() - proc.started)))
        sent = time.monotonic()
        if proc.running():
            proc.proc.send_signal(SIGNALS[sig])
        try:
            code: int | None = proc.proc.wait(timeout=exit_timeout)
        except subprocess.TimeoutExpired:
            code = None
        exit_time = time.monotonic() - sent
        out = proc.output()
        return Stop(name, sig, delay, code, exit_time, 'Traceback' in out, '\n'.join(out.splitlines()[-15:]))


def stress(name: str, count: int, max_delay: float, rng: random.Random, folder: Path,
           on_stop: Callable[[Stop], None] = lambda s: None, min_delay: float = 0.0) -> list[Series]:
    """`count` stops per signal of node `name`, each at a uniform random moment in [min_delay, max_delay] s after
    its start, the two signals interleaved."""
    series = {sig: Series(name, sig) for sig in SIGNALS}
    params = node_params(name, folder)
    with feeders(name, folder) as upstream:
        time.sleep(2.0 if upstream else 0.0)   # the feeders up and publishing before the first stop
        for _ in range(count):
            for sig in SIGNALS:
                stop = stop_once(name, sig, rng.uniform(min_delay, max_delay), params)
                series[sig].stops.append(stop)
                on_stop(stop)
        for proc in upstream:
            if not proc.running():
                raise RuntimeError(f'a feeder of {name} died during the series:\n{proc.output()}')
    return list(series.values())
