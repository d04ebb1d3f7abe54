#!/usr/bin/env python3
"""End to end: camera_replay at 30 Hz → prom_predictor (shipped model, default backend) → mpc_planner, the installed
nodes in their own processes over DDS, for --frames camera frames per configuration: latency per hop (image stamp →
Prediction → the first command planned on it), p50 and p99; the losses at each hop (ticks of the model's frame grid
not filled, windows not predicted, predictions no command was planned on); CPU % per process; the load average.

The work is prom_testing/end_to_end.py. Writes docs/results/end_to_end.json and prints a markdown table.

    source scripts/env.sh && python scripts/bench/end_to_end.py                 # 320x240 mono8, 1280x720 bgr8
    python scripts/bench/end_to_end.py --frames 600 --size 320x240 --encoding mono8 --out /tmp/e2e.json
    python scripts/bench/end_to_end.py --planner plan_on_prediction:=false   # a node parameter over the stack YAML
    python scripts/bench/end_to_end.py --busy-cores 1 --out docs/results/end_to_end_busy.json   # one core held busy
    python scripts/bench/end_to_end.py --cpus prom_predictor=1 --cpus camera_replay=0 --cpus mpc_planner=0   # pinned
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import random
import shlex
import signal
import sys
import tempfile
from pathlib import Path
from typing import Any

from prom_bringup.stack import nodes
from prom_common.cli import run_cli
from prom_common.machine import busy_cores, cpu_model, vector_extensions
from prom_testing.end_to_end import EndToEndError, Setup, markdown, run, video
from prom_testing.harness import Probe

REPO = Path(__file__).resolve().parents[2]
LOGS = REPO / 'runs' / 'end_to_end'   # each node's output of the last run, per configuration
SETUPS = (('320x240', 'mono8'), ('1280x720', 'bgr8'))


def parameters(items: list[str]) -> dict[str, Any]:
    """NAME:=VALUE items → parameters, the value read as YAML reads it (true, 2.5, 10, text)."""
    import yaml

    out = {}
    for item in items:
        name, sep, value = item.partition(':=')
        if not sep or not name:
            raise EndToEndError(f"'{item}' is not NAME:=VALUE")
        out[name] = yaml.safe_load(value)
    return out


def main(argv: list[str]) -> int:
    # a DDS domain of our own and discovery on this machine (make sets these for the tests), before rclpy starts
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.randint(101, 200)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    signal.signal(signal.SIGTERM, signal.default_int_handler)   # `kill`, a CI timeout: stop the nodes as Ctrl-C does
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--frames', type=int, default=10_000, help='camera frames per configuration (default 10000)')
    parser.add_argument('--size', help='WIDTHxHEIGHT of the camera images (with --encoding: that one configuration; '
                                       'default: 320x240 mono8, then 1280x720 bgr8)')
    parser.add_argument('--encoding', choices=('mono8', 'bgr8'))
    parser.add_argument('--planner', action='append', default=[], metavar='NAME:=VALUE',
                        help='an mpc_planner parameter (repeatable)')
    parser.add_argument('--predictor', action='append', default=[], metavar='NAME:=VALUE',
                        help='a prom_predictor parameter (repeatable), e.g. backend:=onnxruntime')
    parser.add_argument('--busy-cores', type=int, default=0, metavar='N',
                        help='hold N cores with busy loops (other processes) while measuring: the issue\'s "one core '
                             'busy" run')
    parser.add_argument('--cpus', action='append', default=[], metavar='NODE=LIST',
                        help='pin a node (camera_replay, prom_predictor, mpc_planner) to CPUs, taskset -c syntax '
                             '(repeatable), as a deployment pins one node to its own core')
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'end_to_end.json')
    args = parser.parse_args(argv)
    cpus = dict(item.partition('=')[::2] for item in args.cpus)
    unknown = sorted(set(cpus) - {'camera_replay', 'prom_predictor', 'mpc_planner'})
    if unknown or not all(cpus.values()):
        parser.error(f'--cpus takes NODE=LIST for camera_replay, prom_predictor or mpc_planner, got {args.cpus}')
    if (args.size is None) != (args.encoding is None):
        parser.error('give --size and --encoding together (or neither, for both default configurations)')
    if args.frames < 100:
        parser.error('--frames: at least 100 (the model needs 10 ticks of 3 frames before its first prediction)')
    setups = [Setup.parse(args.size, args.encoding)] if args.size else [Setup.parse(*s) for s in SETUPS]
    planner, predictor = parameters(args.planner), parameters(args.predictor)
    command = 'python scripts/bench/end_to_end.py ' + shlex.join(argv)
    results: list[dict[str, Any]] = []
    failed: list[dict[str, str]] = []
    probe = Probe('end_to_end_probe')
    try:
        with busy_cores(args.busy_cores), tempfile.TemporaryDirectory() as tmp:
            stack = nodes({'source': str(video(Path(tmp))), 'wait_for_subscribers': '1'})   # as the stack runs them
            for setup in setups:   # a configuration that fails is recorded with its error; the next still runs
                print(f'{setup.name}: {args.frames} frames at 30 Hz (~{args.frames / 30 / 60:.1f} min) ...',
                      file=sys.stderr, flush=True)
                try:
                    results.append(run(probe, stack, setup, args.frames, planner, predictor, logs=LOGS, cpus=cpus))
                except EndToEndError as e:
                    print(f'end_to_end: {setup.name} failed: {e} (node logs: {LOGS})', file=sys.stderr, flush=True)
                    failed.append({'configuration': setup.name, 'error': str(e)})
    finally:
        probe.close()
    out = {'command': command.strip(), 'date': datetime.datetime.now().astimezone().isoformat(timespec='seconds'),
           'host': platform.node(), 'cpu_model': cpu_model(), 'vector_extensions': vector_extensions(),
           'cpus': os.cpu_count(), 'busy_cores': args.busy_cores,
           'pinned': cpus,
           'configurations': results, 'failed': failed}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1) + '\n')
    if results:
        print(markdown(results))
    print(f'written: {args.out}', file=sys.stderr)
    bad = [f"{r['configuration']}: {name} exited {code}" for r in results for name, code in r['exit_codes'].items()
           if code != 0] + [f"{r['configuration']}: traceback in {name}" for r in results for name in r['tracebacks']]
    bad += [f"{f['configuration']}: {f['error']}" for f in failed]
    if bad:
        print(f'end_to_end: error: a configuration failed or a node did not stop cleanly ({"; ".join(bad)})',
              file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    raise SystemExit(run_cli(main))
