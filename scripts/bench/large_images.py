#!/usr/bin/env python3
"""Large camera images over Fast DDS: camera_replay at 30 Hz → a best-effort (sensor-data QoS, REP-2003) subscriber
that does nothing else, once with Fast DDS's default transports (a 512 KB shared-memory segment per process) and
once with src/prom_bringup/config/fastdds_camera.xml (64 MB, the stack's camera profile): how many of the frames
sent arrive. Frames sent are counted by a reliable subscription to camera/camera_info, which camera_replay
publishes with every image.

    source scripts/env.sh && python scripts/bench/large_images.py             # 1280x720 bgr8, 300 frames each
    python scripts/bench/large_images.py --size 640x480 --encoding rgb8 --frames 600 --out /tmp/large.json
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import random
import shlex
import tempfile
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
PROFILE = REPO / 'src' / 'prom_bringup' / 'config' / 'fastdds_camera.xml'
# a default participant profile that changes nothing: Fast DDS's own transports, whatever the shell exports
DEFAULTS = ('<?xml version="1.0" encoding="UTF-8" ?><dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">'
            '<profiles><participant profile_name="fast_dds_defaults" is_default_profile="true"><rtps/></participant>'
            '</profiles></dds>')


def stream(probe: Any, video: Path, size: tuple[int, int], encoding: str, frames: int, profile: Path) -> dict[str, Any]:
    """Play `frames` frames with the camera process on `profile`; what was sent and what arrived."""
    from prom_common.errors import PromError
    from prom_testing.harness import NodeProcess
    from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
    from sensor_msgs.msg import CameraInfo, Image

    counts = {'sent': 0, 'received': 0}

    def count(key: str) -> Any:
        return lambda _msg: counts.__setitem__(key, counts[key] + 1)

    subs = [probe.node.create_subscription(Image, '/camera/image_raw', count('received'), qos_profile_sensor_data),
            probe.node.create_subscription(CameraInfo, '/camera/camera_info', count('sent'),
                                           QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))]
    params = {'source': str(video), 'loop': True, 'fps': 30.0, 'width': size[0], 'height': size[1],
              'encoding': encoding, 'wait_for_subscribers': 1}
    env = {'FASTRTPS_DEFAULT_PROFILES_FILE': str(profile), 'FASTDDS_DEFAULT_PROFILES_FILE': str(profile)}
    try:
        with NodeProcess('camera_replay', params=params, env=env) as camera:
            if not probe.wait_until(lambda: counts['sent'] >= frames, timeout=frames / 30.0 + 60.0):
                raise PromError(f'camera_replay sent {counts["sent"]} of {frames} frames:\n{camera.output()}')
            sent, received = counts['sent'], counts['received']   # images in flight now arrive after `sent`
            camera.interrupt()
    finally:
        for sub in subs:
            probe.node.destroy_subscription(sub)
    return {'sent': sent, 'received': received, 'lost': max(sent - received, 0)}


def main(argv: list[str]) -> int:
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(101, 200)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--size', default='1280x720', help='WIDTHxHEIGHT (default 1280x720)')
    parser.add_argument('--encoding', default='bgr8', choices=('mono8', 'bgr8', 'rgb8'))
    parser.add_argument('--frames', type=int, default=300, help='frames per setting (default 300: 10 s)')
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'large_images.json')
    args = parser.parse_args(argv)
    width, _, height = args.size.partition('x')
    if not (width.isdigit() and height.isdigit()):
        parser.error(f"--size: '{args.size}' is not WIDTHxHEIGHT")
    size = (int(width), int(height))
    from prom_testing.end_to_end import video
    from prom_testing.harness import Probe

    results: dict[str, Any] = {}
    probe = Probe('large_images_probe')
    try:
        with tempfile.TemporaryDirectory() as tmp:
            defaults = Path(tmp) / 'fast_dds_defaults.xml'
            defaults.write_text(DEFAULTS)
            clip = video(Path(tmp))
            for name, profile in (('fast_dds_defaults', defaults), ('prom_bringup/config/fastdds_camera.xml', PROFILE)):
                results[name] = stream(probe, clip, size, args.encoding, args.frames, profile)
                print(f'{name}: {results[name]["received"]} of {results[name]["sent"]} frames arrived', flush=True)
    finally:
        probe.close()
    bytes_per_frame = size[0] * size[1] * (1 if args.encoding == 'mono8' else 3)
    report = {'command': 'python scripts/bench/large_images.py ' + shlex.join(argv),
              'date': datetime.datetime.now(datetime.UTC).isoformat(timespec='seconds'),
              'size': args.size, 'encoding': args.encoding, 'bytes_per_frame': bytes_per_frame, 'rate_hz': 30.0,
              'subscriber': 'best effort, depth 5 (sensor data QoS), counts and does nothing else',
              'load_average': list(os.getloadavg()), 'results': results}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1) + '\n')
    print(f'written: {args.out}')
    return 0


if __name__ == '__main__':
    from prom_common.cli import run_cli

    raise SystemExit(run_cli(main))
