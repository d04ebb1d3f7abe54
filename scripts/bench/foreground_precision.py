#!/usr/bin/env python3
"""How many of the floor obstacles that the planner's foreground model finds on a moving camera are real: a scripted
drive in each prom_sim environment (0.3 m/s; seed 2 weaving), one crosser, the camera frames the network sees
(64×64 grey), the robot's true poses. Per variant of the foreground model, the floor points within 3 m per frame,
their precision (the share within 0.25 m of the crosser's outline) and the frames in which some point is that near
the crosser. The variants: the plain median of the last 30 frames, the median of those frames warped to the newest
view through the ground plane (`background_compensation`), and that with `min_obstacle_height` 0.1 m.

    source scripts/env.sh && python scripts/bench/foreground_precision.py            # ~1 min per environment
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np
from mpc_planner.config import PlannerConfig
from mpc_planner.foreground import (
    BackgroundModel,
    MovingBackground,
    drop_low,
    foreground_mask,
    ground_contacts,
)
from prom_predictor.stream import decode_image, to_model_input
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.environments import ENVIRONMENTS
from prom_sim.robot import BASE_RADIUS

NEAR = BASE_RADIUS + 0.25   # m from the crosser's centre: within 0.25 m of its outline
RANGE = 3.0                 # m: what the planner's cost map holds
VARIANTS = ('plain', 'compensated', 'compensated + min_obstacle_height 0.1')


def drive(environment: str, seeds: int, steps: int) -> dict[str, list[int]]:
    config = PlannerConfig()
    env = SimEnv(SimEnvConfig(environment=environment, crossers=1))
    camera = env.camera.scaled_to(64, 64)
    counts = {name: [0, 0, 0, 0] for name in VARIANTS}   # points, points near, frames with a near point, frames
    for seed in range(seeds):
        obs, info = env.reset(seed=seed)
        plain, moving = BackgroundModel(config.background_frames), MovingBackground(config.background_frames)
        for step in range(steps):
            image = decode_image('rgb8', obs.shape[0], obs.shape[1], obs.shape[1] * 3, obs.tobytes())
            frame = (to_model_input(image, 1, 64, 64)[0] * 255 + 0.5).astype(np.uint8)
            pose = np.asarray(info['ego_pose'], dtype=np.float64)
            plain.update(frame)
            moving.update(frame, pose)
            if step >= 5:
                c, s = np.cos(pose[2]), np.sin(pose[2])
                crosser = (info['crosser_poses'][:, :2] - pose[:2]) @ np.array([[c, -s], [s, c]])   # robot frame
                compensated = foreground_mask(frame, moving.estimate(pose, camera), config.foreground_threshold,
                                              config.min_blob_pixels)
                masks = {'plain': foreground_mask(frame, plain.estimate(), config.foreground_threshold,
                                                  config.min_blob_pixels),
                         'compensated': compensated,
                         VARIANTS[2]: drop_low(compensated, camera, 0.1)}
                for name, mask in masks.items():
                    points = camera.pixel_to_floor(ground_contacts(mask))
                    points = points[np.isfinite(points).all(axis=1)]
                    points = points[np.hypot(*points.T) <= RANGE]
                    gap = np.hypot(*(points[:, None, :] - crosser[None]).transpose(2, 0, 1)).min(axis=1) \
                        if len(points) else np.zeros(0)
                    row = counts[name]
                    row[0] += len(points)
                    row[1] += int((gap <= NEAR).sum())
                    row[2] += int((gap <= NEAR).any())
                    row[3] += 1
            weave = 0.4 * np.sin(0.5 * 0.1 * step) if seed == 2 else 0.0
            obs, _, terminated, truncated, info = env.step(np.array([0.3, weave]))
            if terminated or truncated:
                break
    env.close()
    return counts


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--environments', default='sim_lab,airstrip,pavement,atrium_day,atrium_night')
    parser.add_argument('--seeds', type=int, default=3)
    parser.add_argument('--steps', type=int, default=60, help='0.1 s steps per drive')
    args = parser.parse_args(argv)
    environments = [e for e in args.environments.split(',') if e]
    unknown = [e for e in environments if e not in ENVIRONMENTS]
    if unknown:
        print(f"foreground_precision: unknown environment {', '.join(unknown)}", file=sys.stderr)
        return 2
    print(f'load average {os.getloadavg()[0]:.2f}; {args.seeds} drives of {args.steps} steps per environment')
    print('| environment | foreground | points per frame | precision | frames near the crosser |')
    print('|---|---|---:|---:|---:|')
    for environment in environments:
        for name, (points, near, hit, frames) in drive(environment, args.seeds, args.steps).items():
            print(f'| {environment} | {name} | {points / max(frames, 1):.1f} | {near / max(points, 1):.0%} | '
                  f'{hit} of {frames} |', flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
