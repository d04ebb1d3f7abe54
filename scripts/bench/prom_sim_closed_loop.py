#!/usr/bin/env python3
"""Two reference policies in the closed-loop environment, so a planner has numbers to beat: how often each reaches
the goal, collides or times out over the same seeded episodes. Writes docs/results/prom_sim_closed_loop.json.

- `straight`: drive at 0.25 m/s steering to the goal, ignoring the crossing robots.
- `oracle_stop`: the same, but stop while the ground-truth future (SimEnv.future_poses, 1.5 s ahead) says a crossing
  robot will come within `margin` of where the ego would be.

    source scripts/env.sh && python scripts/bench/prom_sim_closed_loop.py [--episodes 20]     # ~1–2 min
"""
from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np
from prom_sim.env import SimEnv, SimEnvConfig

REPO = Path(__file__).resolve().parents[2]
SPEED = 0.25
HORIZON = 15  # steps of 0.1 s
MARGIN = 0.5  # m between centres (two base radii are 0.34 m)


def steer(info: dict) -> float:
    x, y, yaw = info['ego_pose']
    gx, gy = info['goal']
    error = math.atan2(gy - y, gx - x) - yaw
    return float(np.clip(2.0 * math.atan2(math.sin(error), math.cos(error)), -1.5, 1.5))


def oracle_blocked(env: SimEnv, info: dict) -> bool:
    future = env.future_poses(HORIZON)  # (crossers, HORIZON, 3)
    x, y, yaw = info['ego_pose']
    k = np.arange(1, HORIZON + 1) * env.config.control_period
    ego = np.stack([x + SPEED * k * math.cos(yaw), y + SPEED * k * math.sin(yaw)], axis=1)  # (HORIZON, 2)
    gaps = np.linalg.norm(future[:, :, :2] - ego[None], axis=2)
    return bool((gaps < MARGIN).any())


def run(policy: str, episodes: int) -> dict:
    env = SimEnv(SimEnvConfig(width=64, height=48, crossers=1))
    outcomes = {'goal': 0, 'collision': 0, 'timeout': 0}
    times = []
    for seed in range(episodes):
        _, info = env.reset(seed=seed)
        while True:
            v = SPEED
            if policy == 'oracle_stop' and oracle_blocked(env, info):
                v = 0.0
            _, _, terminated, truncated, info = env.step(np.array([v, steer(info)]))
            if terminated or truncated:
                break
        outcome = 'collision' if info['collision'] else 'goal' if info.get('reached_goal') else 'timeout'
        outcomes[outcome] += 1
        if outcome == 'goal':
            times.append(info['time'])
    env.close()
    return {'episodes': episodes, **outcomes,
            'mean_time_to_goal_s': round(float(np.mean(times)), 2) if times else None}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--episodes', type=int, default=20)
    args = parser.parse_args()
    t = time.perf_counter()
    result = {'config': {'environment': 'sim_lab', 'crossers': 1, 'control_period_s': 0.1,
                         'seeds': f'0..{args.episodes - 1}', 'speed': SPEED, 'oracle_horizon_steps': HORIZON,
                         'oracle_margin_m': MARGIN},
              'straight': run('straight', args.episodes), 'oracle_stop': run('oracle_stop', args.episodes)}
    result['wall_s'] = round(time.perf_counter() - t, 1)
    out = REPO / 'docs' / 'results' / 'prom_sim_closed_loop.json'
    out.write_text(json.dumps(result, indent=1) + '\n')
    print(json.dumps(result, indent=1))


if __name__ == '__main__':
    main()
