#!/usr/bin/env python3
"""How fast prom_sim is on this machine: rendering per environment, one paper video end to end, the loader (first
decode vs cached), and closed-loop env steps. Writes docs/results/prom_sim_timing.json.

    source scripts/env.sh && python scripts/bench/prom_sim_timing.py        # about a minute on one core

Timings on a shared machine are noisy; the load average at the start is recorded with the numbers.
"""
from __future__ import annotations

import json
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
from prom_common.footage import load_dataset
from prom_sim.camera import sim_camera
from prom_sim.env import SimEnv, SimEnvConfig
from prom_sim.environments import ENVIRONMENTS
from prom_sim.generate import generate, simulate
from prom_sim.presets import preset_specs
from prom_sim.scene import RobotSpec, Scene, SceneSpec

REPO = Path(__file__).resolve().parents[2]


def render_ms(style: str, n: int = 40) -> float:
    with Scene(SceneSpec(style=ENVIRONMENTS[style], robots=(RobotSpec('mover', (1.5, 0.3, 0.5)),),
                         camera=sim_camera(320, 240))) as scene:
        scene.render()  # GL context and textures
        times = []
        for _ in range(n):
            t = time.perf_counter()
            scene.render()
            times.append(time.perf_counter() - t)
    return 1000 * statistics.median(times)


def main() -> None:
    load = os.getloadavg()[0]
    result: dict = {'machine': platform.processor() or platform.machine(), 'cpus': os.cpu_count(),
                    'load_average_1min_at_start': round(load, 2)}
    result['render_ms_per_320x240_frame'] = {name: round(render_ms(name), 2) for name in ENVIRONMENTS}

    spec = preset_specs('paper', seed=0)[0]
    t = time.perf_counter()
    _, poses, _ = simulate(spec, render=False)
    physics_s = time.perf_counter() - t
    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        manifest = generate([spec], Path(tmp), 'paper', 0, progress=False)
        video_s = time.perf_counter() - t
        frames = manifest['videos'][0]['frames']
        t = time.perf_counter()
        load_dataset(tmp, size=(64, 64))
        first_load_s = time.perf_counter() - t
        t = time.perf_counter()
        load_dataset(tmp, size=(64, 64))
        cached_load_s = time.perf_counter() - t
    result['paper_video'] = {'frames': frames, 'physics_only_s': round(physics_s, 3),
                             'render_encode_write_s': round(video_s, 3),
                             'estimated_paper_preset_min_one_core': round(80 * video_s * 225 / frames / 60, 1),
                             'loader_first_load_s': round(first_load_s, 3),
                             'loader_cached_load_s': round(cached_load_s, 4)}

    steps = {}
    for w, h in ((64, 48), (320, 240)):
        env = SimEnv(SimEnvConfig(width=w, height=h, crossers=2))
        env.reset(seed=0)
        t = time.perf_counter()
        n = 0
        for _ in range(50):
            _, _, term, trunc, _ = env.step(np.array([0.2, 0.0]))
            n += 1
            if term or trunc:
                env.reset()
        steps[f'{w}x{h}'] = round(1000 * (time.perf_counter() - t) / n, 2)
        t = time.perf_counter()
        env.future_poses(10)
        steps[f'future_poses_10_steps_ms_{w}x{h}'] = round(1000 * (time.perf_counter() - t), 2)
        env.close()
    result['env_step_ms_0.1s_sim'] = steps
    out = REPO / 'docs' / 'results' / 'prom_sim_timing.json'
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=1) + '\n')
    print(json.dumps(result, indent=1))


if __name__ == '__main__':
    main()
