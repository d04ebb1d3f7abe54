"""The stack left running: camera_replay loops a video at 30 Hz into prom_predictor (the shipped model) and
mpc_planner, for `duration` seconds, watched by a probe. Used by scripts/bench/soak.py (30 min) and
tests/test_soak.py (a short run).

Reported: frames and predictions lost per hop (from the nodes' own /diagnostics counters), the latency from a camera
frame's stamp to its prediction's arrival at the probe (p50/p99 per minute), each process's RSS every `rss_every`
seconds with a least-squares slope after the first minute, and whether every process ran to the end and stopped
cleanly.
"""
from __future__ import annotations

import re
import time
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist

from prom_msgs.msg import Prediction
from prom_testing.harness import NodeProcess, Probe, last_status
from prom_testing.stop_stress import video

K = [120.0, 0.0, 79.5, 0.0, 120.0, 59.5, 0.0, 0.0, 1.0]
STATUS = {'camera_replay': 'camera_replay: replay', 'prom_predictor': 'prom_predictor: prediction',
          'mpc_planner': 'mpc_planner: planning'}


def rss_mb(pid: int) -> float:
    for line in Path(f'/proc/{pid}/status').read_text().splitlines():
        if line.startswith('VmRSS:'):
            return int(line.split()[1]) / 1024
    return float('nan')


def percentile(values: list[float], q: float) -> float | None:
    return round(float(np.percentile(values, q)), 2) if values else None


def soak(probe: Probe, folder: Path, duration: float, rss_every: float = 10.0) -> dict[str, Any]:
    latencies: list[tuple[float, float]] = []   # (seconds since start, ms from frame stamp to arrival)
    commands: list[float] = []
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', 50)
    started = time.monotonic()

    def on_prediction(msg: Prediction) -> None:
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        latencies.append((time.monotonic() - started, (time.time() - stamp) * 1e3))

    probe.node.create_subscription(Prediction, '/prom/prediction', on_prediction, 10)
    probe.node.create_subscription(Twist, '/cmd_vel', lambda m: commands.append(time.monotonic()), 10)
    rss: dict[str, list[tuple[float, float]]] = {name: [] for name in STATUS}
    with ExitStack() as stack:
        procs = {
            'mpc_planner': stack.enter_context(NodeProcess('mpc_planner', params={'goal_x': 3.0, 'samples': 500})),
            'prom_predictor': stack.enter_context(NodeProcess('prom_predictor')),
        }
        time.sleep(3.0)   # model loaded, subscriptions matched: the replay starts into a listening stack
        procs['camera_replay'] = stack.enter_context(NodeProcess('camera_replay', params={
            'source': str(video(folder)), 'loop': True, 'fps': 30.0, 'camera_k': K}))
        started = time.monotonic()
        crashed: list[str] = []
        while time.monotonic() - started < duration and not crashed:
            for name, proc in procs.items():
                if proc.running():
                    rss[name].append((time.monotonic() - started, rss_mb(proc.proc.pid)))
                else:
                    crashed.append(name)
            time.sleep(min(rss_every, max(0.0, duration - (time.monotonic() - started))))
        elapsed = time.monotonic() - started
        # the camera first, then a drain: the counters the others report next are final
        exit_codes = {'camera_replay': procs['camera_replay'].interrupt() if not crashed else None}
        sent = re.search(r'sent (\d+) frames', procs['camera_replay'].output())
        time.sleep(2.5)
        final = {name: last_status(diagnostics, status) or {} for name, status in STATUS.items()}
        final['camera_replay'] = {'frames_sent': sent.group(1)} if sent else {}
        exit_codes |= {name: (proc.interrupt() if proc.running() else proc.proc.returncode)
                       for name, proc in procs.items() if name != 'camera_replay'}
        tracebacks = [name for name, proc in procs.items() if 'Traceback' in proc.output()]
    return {
        'duration_s': round(elapsed, 1),
        'crashed': crashed, 'exit_codes': exit_codes, 'tracebacks': tracebacks,
        'hops': hops(final), 'latency_ms_per_minute': per_minute(latencies, elapsed),
        'commands_hz': round(len(commands) / elapsed, 2),
        'rss_mb': {name: {'first': round(s[0][1], 1) if s else None, 'last': round(s[-1][1], 1) if s else None,
                          'slope_mb_per_min_after_1_min': slope(s), 'samples': [[round(t), round(m, 1)] for t, m in s]}
                   for name, s in rss.items()},
    }


def hops(final: dict[str, dict[str, str]]) -> dict[str, Any]:
    def count(name: str, key: str) -> int:   # -1: the node never reported it
        return int(final[name].get(key, -1))

    sent, received = count('camera_replay', 'frames_sent'), count('prom_predictor', 'images_received')
    published = count('prom_predictor', 'predictions')
    taken = count('mpc_planner', 'predictions_accepted')
    refused = count('mpc_planner', 'predictions_rejected')
    return {
        'camera_to_predictor': {'sent': sent, 'received': received,
                                'lost': sent - received if min(sent, received) >= 0 else None},
        'predictor_to_planner': {'published': published, 'accepted': taken, 'rejected': refused,
                                 'lost': published - taken - refused if min(published, taken, refused) >= 0
                                 else None},
        'predictor_skipped_windows': count('prom_predictor', 'skipped_windows'),
        'predictor_status': final['prom_predictor'].get('_message'),
        'planner_status': final['mpc_planner'].get('status'),
    }


def per_minute(latencies: list[tuple[float, float]], elapsed: float) -> list[dict[str, Any]]:
    out, minutes = [], max(1, round(elapsed / 60))
    for minute in range(minutes):   # the last one runs to the end (a few seconds more or less than a minute)
        end = (minute + 1) * 60 if minute < minutes - 1 else elapsed
        values = [ms for t, ms in latencies if minute * 60 <= t < end]
        out.append({'minute': minute, 'predictions': len(values), 'p50': percentile(values, 50),
                    'p99': percentile(values, 99)})
    return out


def slope(samples: list[tuple[float, float]]) -> float | None:
    later = [(t, m) for t, m in samples if t >= 60]
    if len(later) < 3:
        later = samples[len(samples) // 2:]
    if len(later) < 3:
        return None
    t, m = np.array(later).T
    return round(float(np.polyfit(t / 60, m, 1)[0]), 3)
