#!/usr/bin/env python3
"""How steadily camera_replay publishes: rate achieved and jitter p50/p99 at 30 Hz and at the highest rate it
sustains, for 320×240 mono8 and bgr8, as a Python subscriber in another process sees them over Fast DDS.

    source scripts/env.sh && python scripts/bench/camera_replay_bench.py      # about 50 s, takes the CPU

The installed node plays a lossless FFV1 video (`prom_testing.footage.scene`) to its end while this process records
receive times. What jitter, schedule_error and pacing_lateness measure: docs/camera_replay.md ("Benchmark").
Writes docs/results/camera_replay_bench.json."""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]

os.environ.setdefault('ROS_DOMAIN_ID', '32')
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from prom_testing.harness import NodeProcess, Probe  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from sensor_msgs.msg import Image  # noqa: E402

from prom_testing import footage  # noqa: E402

LATENESS = re.compile(r'pacing lateness p50 ([\d.]+) ms, p99 ([\d.]+) ms')


def measure(probe: Probe, video: Path, encoding: str, fps: float, frames: int, decode_ahead: int = 0,
            warmup: int = 10) -> dict:
    arrivals: list[float] = []
    qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
    sub = probe.node.create_subscription(Image, '/camera/image_raw', lambda m: arrivals.append(time.monotonic()), qos)
    params = {'source': video, 'fps': fps, 'encoding': encoding, 'decode_ahead': decode_ahead,
              'wait_for_subscribers': 1, 'qos_depth': 50}
    with NodeProcess('camera_replay', params=params) as node:
        code = node.wait(timeout=frames / 20 + 60)
        log = node.output()
    probe.wait_until(lambda: len(arrivals) >= warmup + frames, timeout=5)
    probe.node.destroy_subscription(sub)
    lateness = LATENESS.search(log)
    if code != 0 or lateness is None:
        raise RuntimeError(f'camera_replay exited {code}:\n{log}')
    t = np.array(arrivals[warmup:warmup + frames])
    if len(t) < frames:
        raise RuntimeError(f'only {len(t)} of {frames} frames arrived:\n{log}')
    intervals = np.diff(t)
    achieved = (len(t) - 1) / (t[-1] - t[0])
    result = {'encoding': encoding, 'width': 320, 'height': 240, 'asked_fps': fps, 'decode_ahead': decode_ahead,
              'frames': int(len(t)),
              'achieved_hz': round(float(achieved), 2)}
    period = 1.0 / fps if fps <= 1000 else 1.0 / achieved
    jitter = np.abs(intervals - period) * 1e3
    schedule = ((t - t[0]) - np.arange(len(t)) * period) * 1e3
    schedule -= np.median(schedule)
    result.update({'jitter_ms_p50': round(float(np.percentile(jitter, 50)), 3),
                   'jitter_ms_p99': round(float(np.percentile(jitter, 99)), 3),
                   'jitter_ms_max': round(float(jitter.max()), 3),
                   'pacing_lateness_ms_p50': float(lateness[1]), 'pacing_lateness_ms_p99': float(lateness[2])})
    if fps <= 1000:
        result['schedule_error_ms_p99'] = round(float(np.percentile(np.abs(schedule), 99)), 3)
    return result


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--frames', type=int, default=300, help='frames measured (default 300 = 10 s at 30 Hz)')
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'camera_replay_bench.json')
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        video = footage.write_video(Path(tmp) / 'bench.avi', footage.scene(args.frames + 10), 30.0)
        probe = Probe('camera_replay_bench')
        try:
            runs = []
            for encoding in ('mono8', 'bgr8'):
                for fps, decode_ahead in ((30.0, 0), (2000.0, 0), (2000.0, 4)):
                    runs.append(measure(probe, video, encoding, fps, args.frames, decode_ahead))
                    print(json.dumps(runs[-1]), flush=True)
        finally:
            probe.close()
    report = {'command': 'python scripts/bench/camera_replay_bench.py',
              'source': 'FFV1 .avi of footage.scene (camera-like)',
              'transport': 'Fast DDS, reliable, node and subscriber in two processes', 'cpu_count': os.cpu_count(),
              'machine': platform.processor() or platform.machine(), 'python': platform.python_version(),
              'load_average_1min': {'before': round(load_before, 2), 'after': round(os.getloadavg()[0], 2)},
              'runs': runs}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + '\n')
    print(f'wrote {args.out}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
