#!/usr/bin/env python3
"""The closed loop through the real nodes over DDS, against the in-process benchmark on the same episodes.

Per seed: prom_sim (the family's scenario, /clock, odom, camera_info) → prom_predictor (the shipped model or
`--model CARD`, sim time) → mpc_planner (sim time, prom_sim's goal remapped onto goal_pose; its velocity plan back to
a predictor conditioned on it) → cmd_vel back, three processes; the end comes from prom_sim/episode. The same seeds
run in process (mpc_prom_net, or mpc_prom_net_ego for an ego-motion-aware card; from the committed log when it has
them).

    source scripts/env.sh && python scripts/bench/closed_loop_ros.py --family ahead --seeds 5   # ~3 min
    python scripts/bench/closed_loop_ros.py --model models/prom_net_ego --seeds 3 \
        --out docs/results/closed_loop_ros_ego.json

Writes docs/results/closed_loop_ros.json; the nodes' logs of the last run go to runs/closed_loop_ros/.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from prom_bench.episodes import EXTRAPOLATIONS, BenchConfig, run
from prom_bench.policies import planner_config
from prom_common.cli import run_cli
from prom_common.errors import ConfigError
from prom_predictor.config import DEFAULT_MODEL
from prom_predictor.model_card import load_card
from prom_sim.env import SimEnvConfig
from prom_sim.scenarios import FAMILIES
from prom_testing.harness import Probe
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

REPO = Path(__file__).resolve().parents[2]
INSTALL = REPO / 'ros2_ws' / 'install'
SHIPPED_MODEL = REPO / DEFAULT_MODEL   # the node's default model
DEFAULT_OUT = REPO / 'docs' / 'results' / 'closed_loop_ros.json'   # the planner's defaults only


def start(package: str, params: dict, remaps: dict[str, str], log: Path) -> subprocess.Popen:
    """The installed executable `ros2 run <package> node` would start, with parameters and remappings."""
    args = [str(INSTALL / package / 'lib' / package / 'node'), '--ros-args']
    for key, value in params.items():
        args += ['-p', f'{key}:={json.dumps(value) if isinstance(value, bool) else value}']
    for old, new in remaps.items():
        args += ['-r', f'{old}:={new}']
    return subprocess.Popen(args, stdout=log.open('w'), stderr=subprocess.STDOUT, start_new_session=True)


def stop(process: subprocess.Popen) -> int:
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            return process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
    return process.wait()


def ros_episode(family: str, seed: int, card_path: Path, real_time_factor: float, max_steps: int,
                timeout: float, logs: Path, settings: dict | None = None, backend: str = 'auto') -> dict:
    """One episode through the three nodes (the planner node with `settings`, BenchConfig.planner's fields, on top
    of its defaults; the predictor on `backend`); prom_sim's episode report (outcome, time), or a timeout."""
    card = load_card(card_path)
    planner = planner_config(card, SimEnvConfig())
    probe = Probe('closed_loop_ros_bench')   # spun in its own thread, joined by close()
    reports: list[dict] = []
    probe.node.create_subscription(String, '/prom_sim/episode', lambda m: reports.append(json.loads(m.data)),
                                   QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
    # the listener first, so the episode report cannot be missed; the planner and predictor before the world moves
    processes = [
        start('mpc_planner', {'use_sim_time': True, 'vx_max': planner.vx_max, 'wz_max': planner.wz_max,
                              'goal_x': 0.0, 'goal_y': 0.0, 'goal_tolerance': planner.goal_tolerance,
                              **(settings or {})},
              {'goal_pose': '/prom_sim/goal'}, logs / f'{seed}-mpc_planner.log'),
        start('prom_predictor', {'use_sim_time': True, 'model': str(card_path), 'threads': 1, 'backend': backend,
                                 'publish_filmstrip': False}, {}, logs / f'{seed}-prom_predictor.log'),
    ]
    time.sleep(3.0)   # both up and subscribed before the episode's clock starts
    processes.append(start('prom_sim', {'family': family, 'seed': seed, 'auto_reset': False,
                                        'real_time_factor': real_time_factor, 'max_steps': max_steps},
                           {}, logs / f'{seed}-prom_sim.log'))
    deadline = time.monotonic() + timeout
    while not reports and time.monotonic() < deadline and all(p.poll() is None for p in processes):
        time.sleep(0.1)
    codes = [stop(p) for p in reversed(processes)]
    probe.close()   # before exit: a spin thread still in rcl when the interpreter ends aborts it (std::terminate)
    if not reports:
        return {'seed': seed, 'outcome': 'no_report', 'exit_codes': codes}
    return {**reports[0], 'seed': seed, 'exit_codes': codes}


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--family', default='ahead', choices=sorted(FAMILIES))
    parser.add_argument('--seeds', type=int, default=5, help='seeds 0 .. N-1')
    parser.add_argument('--model', default=str(SHIPPED_MODEL))
    parser.add_argument('--real-time-factor', type=float, default=0.5,
                        help='simulated seconds per wall second (below 1 leaves the nodes headroom on a busy CPU)')
    parser.add_argument('--max-steps', type=int, default=BenchConfig.max_steps)
    parser.add_argument('--obstacle-extrapolation', default=BenchConfig.extrapolation,
                        choices=EXTRAPOLATIONS,
                        help="the planner node's obstacle_extrapolation, and the in-process episodes' (their log is "
                        "then the benchmark's for that ablation)")
    parser.add_argument('--detour-patience', type=float, default=BenchConfig.detour_patience,
                        help="the planner node's detour_patience (s), and the in-process episodes'")
    parser.add_argument('--log', default=None, help='in-process episode log (default: the benchmark\'s, '
                        'docs/results/closed_loop/<environment>-<family>.jsonl)')
    parser.add_argument('--backend', default='auto', help="the predictor node's backend (auto, as on a robot; the "
                        'in-process episodes run on onnxruntime)')
    parser.add_argument('--out', default=str(DEFAULT_OUT))
    args = parser.parse_args(argv)
    if args.seeds < 1:
        raise ConfigError('--seeds must be at least 1')
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    card = load_card(args.model)
    ego = 'motion' in card.conditioning   # ego-motion-aware (not a flow base): in process mpc_prom_net_ego's model
    policy = 'mpc_prom_net_ego' if ego else 'mpc_prom_net'
    config = BenchConfig(family=args.family, episodes=args.seeds, max_steps=args.max_steps,
                         ego_model=args.model if ego else '', extrapolation=args.obstacle_extrapolation,
                         detour_patience=args.detour_patience)
    config.check_out(args.out, DEFAULT_OUT)
    log = Path(args.log or REPO / 'docs' / 'results' / 'closed_loop' / config.log_name)
    log.parent.mkdir(parents=True, exist_ok=True)
    in_process = run(config, load_card(SHIPPED_MODEL) if ego else card, [policy], log=log)[policy]
    rows = []
    logs = REPO / 'runs' / 'closed_loop_ros'   # the nodes' logs of the last run, for a look when they disagree
    logs.mkdir(parents=True, exist_ok=True)
    for seed in range(args.seeds):
        timeout = args.max_steps * 0.1 / args.real_time_factor + 60.0
        ros = ros_episode(args.family, seed, Path(args.model), args.real_time_factor, args.max_steps, timeout,
                          logs, config.planner, args.backend)
        local = in_process[seed]
        rows.append({'seed': seed, 'ros': ros, 'in_process': {'outcome': local.outcome, 'time': local.time_s},
                     'same_end': ros['outcome'] == local.outcome})
        print(f"seed {seed}: over DDS {ros['outcome']} ({ros.get('time', '–')} s), in process {local.outcome} "
              f'({local.time_s} s)', flush=True)
    same = sum(r['same_end'] for r in rows)
    result = {'benchmark': 'closed_loop_ros', 'family': args.family, 'model': card.id, 'in_process_policy': policy,
              'planner': config.planner, 'predictor_backend': args.backend,
              'command': ' '.join(['python', 'scripts/bench/closed_loop_ros.py', *argv]),
              'date': datetime.datetime.now(datetime.UTC).strftime('%Y-%m-%d %H:%M UTC'),
              'real_time_factor': args.real_time_factor, 'load_average_1min': round(os.getloadavg()[0], 2),
              'same_end': same, 'episodes': rows}
    Path(args.out).write_text(json.dumps(result, indent=1) + '\n')
    print(f'{same} of {len(rows)} episodes ended the same way over DDS and in process')
    return 0


if __name__ == '__main__':
    sys.exit(run_cli(main))
