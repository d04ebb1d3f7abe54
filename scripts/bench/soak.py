#!/usr/bin/env python3
"""Soak: camera_replay (looping 30 Hz video) → prom_predictor (shipped model) → mpc_planner for --minutes, watched
over DDS: loss per hop, latency p99 per minute, RSS of each process every 10 s and its slope, crashes.

The work is prom_testing/soak.py; tests/test_soak.py runs a short version. Writes docs/results/soak.json.

    source scripts/env.sh && python scripts/bench/soak.py --minutes 30
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import tempfile
from pathlib import Path

from prom_testing.harness import Probe
from prom_testing.soak import soak

REPO = Path(__file__).resolve().parents[2]


def main() -> int:
    # a DDS domain of our own and discovery on this machine (make sets these for the tests), before rclpy starts
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(101, 200)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--minutes', type=float, default=30.0)
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'soak.json')
    args = parser.parse_args()
    probe = Probe('soak_probe')
    try:
        with tempfile.TemporaryDirectory() as tmp:
            result = soak(probe, Path(tmp), args.minutes * 60)
    finally:
        probe.close()
    result = {'command': f'python scripts/bench/soak.py --minutes {args.minutes:g}', 'host': platform.node(),
              'load_average_after': os.getloadavg(), **result}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + '\n')
    print(json.dumps({k: v for k, v in result.items() if k != 'rss_mb'}, indent=1))
    print({name: {k: v for k, v in r.items() if k != 'samples'} for name, r in result['rss_mb'].items()})
    clean = not result['crashed'] and not result['tracebacks'] and set(result['exit_codes'].values()) == {0}
    return 0 if clean else 1


if __name__ == '__main__':
    raise SystemExit(main())
