#!/usr/bin/env python3
"""Stop every node of the stack N times per signal (SIGINT, SIGTERM) at random moments 0–max_delay s after its start
(start-up, mid-callback, mid-inference), and count the clean stops (exit 0, no traceback, within 10 s).

The work is prom_testing/stop_stress.py; tests/test_clean_shutdown.py runs 5 stops per node and signal. Writes
docs/results/stop_stress.json.

    source scripts/env.sh && python scripts/bench/stop_stress.py --count 50      # about 20 min
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import statistics
import tempfile
import time
from pathlib import Path

from prom_testing.stop_stress import NODES, RUNNER, Stop, stress

REPO = Path(__file__).resolve().parents[2]


def main() -> int:
    # a DDS domain of our own and discovery on this machine (make sets these for the tests), before rclpy starts
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(101, 200)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--count', type=int, default=50, help='stops per node and signal')
    parser.add_argument('--min-delay', type=float, default=0.0, help='earliest moment of a stop after the start, s')
    parser.add_argument('--max-delay', type=float, default=4.0, help='latest moment of a stop after the start, s')
    parser.add_argument('--nodes', nargs='+', default=list(NODES), choices=(*NODES, RUNNER),
                        help=f'{RUNNER}: through prom_bringup\'s runner')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'stop_stress.json')
    args = parser.parse_args()
    rng = random.Random(args.seed)
    started, results, unclean, load = time.time(), [], [], []

    def report(stop: Stop) -> None:
        load.append(os.getloadavg()[0])   # the machine is shared: the 1-min load average at each stop
        if not stop.clean:
            unclean.append(stop)
            print(f'UNCLEAN {stop.node} {stop.signal} at {stop.delay:.2f} s: code {stop.code}\n{stop.log_tail}',
                  flush=True)

    with tempfile.TemporaryDirectory() as tmp:
        for name in args.nodes:
            for series in stress(name, args.count, args.max_delay, rng, Path(tmp), report, args.min_delay):
                results.append(series.summary())
                print(json.dumps(results[-1]), flush=True)
    nodes = '' if args.nodes == list(NODES) else f" --nodes {' '.join(args.nodes)}"
    out = {'command': f'python scripts/bench/stop_stress.py{nodes} --count {args.count} --min-delay {args.min_delay} '
                      f'--max-delay {args.max_delay} --seed {args.seed}',
           'load_average_1min_during': {'min': min(load), 'median': statistics.median(load), 'max': max(load)},
           'load_average_after': os.getloadavg(), 'host': platform.node(),
           'minutes': round((time.time() - started) / 60, 1), 'series': results,
           'unclean': [{'node': s.node, 'signal': s.signal, 'delay_s': round(s.delay, 3), 'code': s.code,
                        'traceback': s.traceback,
                        'log_tail': s.log_tail} for s in unclean]}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1) + '\n')
    print(f'{sum(r["clean"] for r in results)} of {sum(r["stops"] for r in results)} stops clean; {args.out}')
    return 0 if not unclean else 1


if __name__ == '__main__':
    raise SystemExit(main())
