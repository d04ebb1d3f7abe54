"""Time one MPPI cycle of mpc_planner (all critics, crossing-obstacle forecast) and its scaling with samples.

    python scripts/bench/mpc_cycle.py            # writes docs/results/mpc_cycle.json

A cycle is `MpcPlanner.step`: shift the warm start, sample, clip, roll out, score with every critic, weight,
average. Forecast handling (foreground, projection, cost maps), done once per prediction, is timed separately, on
the defaults and with background_compensation.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np
from mpc_planner.config import ALL_CRITICS, PlannerConfig
from mpc_planner.obstacles import build_cost_map
from mpc_planner.planner import MpcPlanner
from mpc_planner.route import RoutePlanner
from prom_common.cli import run_cli
from prom_common.machine import cpu_model, vector_extensions
from prom_testing.boxes import camera_64, crossing, prediction

REPO = Path(__file__).resolve().parents[2]


def ready_planner(samples: int, **overrides: Any) -> tuple[MpcPlanner, float]:
    camera = camera_64()
    planner = MpcPlanner(PlannerConfig(samples=samples, critics=list(ALL_CRITICS), goal_x=3.0, **overrides))
    planner.set_camera(camera.K, camera.width, camera.height)
    t = 0.0
    for i in range(6):   # warm the background up, then a box crossing 1.2 m ahead
        t = 0.1 * i
        planner.on_prediction(prediction(camera, crossing(1.2, 0.6 - 0.5 * t, -0.5, 10, 0.1), stamp=t), t)
    return planner, t


def time_cycles(samples: int, repeats: int) -> dict[str, float]:
    planner, t = ready_planner(samples)
    for _ in range(20):
        planner.step(t + 0.01)
    times = []
    for i in range(repeats):
        now = t + 0.01 + 1e-4 * i
        start = time.perf_counter()
        plan = planner.step(now)
        times.append(time.perf_counter() - start)
        assert plan.status == 'ok', plan.status
    ms = np.array(times) * 1e3
    return {'samples': samples, 'time_steps': planner.config.time_steps,
            'p50_ms': round(float(np.percentile(ms, 50)), 3),
            'p99_ms': round(float(np.percentile(ms, 99)), 3), 'mean_ms': round(float(ms.mean()), 3),
            'repeats': repeats}


def time_forecast(repeats: int, **overrides: Any) -> dict[str, float]:
    """One prediction turned into obstacles and cost maps, on the defaults or on `overrides` of PlannerConfig."""
    camera = camera_64()
    planner, t = ready_planner(2000, **overrides)
    messages = [prediction(camera, crossing(1.2, 0.3 - 0.05 * i, -0.5, 10, 0.1), stamp=t + 0.1 * (i + 1))
                for i in range(repeats)]
    times, cpu = [], []
    for msg in messages:
        start, start_cpu = time.perf_counter(), time.process_time()
        planner.on_prediction(msg, msg.stamp)
        times.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    ms, cpu_ms = np.array(times) * 1e3, np.array(cpu) * 1e3
    return {'p50_ms': round(float(np.percentile(ms, 50)), 3), 'p99_ms': round(float(np.percentile(ms, 99)), 3),
            'cpu_p50_ms': round(float(np.percentile(cpu_ms, 50)), 3), 'repeats': repeats}   # CPU: every thread's


def time_route(repeats: int) -> dict[str, float]:
    """The route round an obstacle parked on the path: planned once per prediction while the path is blocked."""
    config = PlannerConfig()
    points = [np.array([[1.5 + 0.2 * np.cos(a), 0.2 * np.sin(a)] for a in np.linspace(0, 2 * np.pi, 16)])] * 36
    cost_map = build_cost_map(points, 0.0, 0.1, config)
    route = RoutePlanner(config.path_max_occupancy, config.detour_lookahead, config.robot_radius)
    goal, frame, layers = np.array([3.0, 0.0]), np.zeros(3), (0, 29)
    assert route.blocked(cost_map, frame, np.zeros(2), goal, layers)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        route.carrot(cost_map, frame, goal, layers)
        times.append(time.perf_counter() - start)
    ms = np.array(times) * 1e3
    return {'p50_ms': round(float(np.percentile(ms, 50)), 3), 'p99_ms': round(float(np.percentile(ms, 99)), 3),
            'repeats': repeats}


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--samples', type=int, nargs='+', default=[250, 500, 1000, 2000, 4000])
    parser.add_argument('--repeats', type=int, default=300)
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'mpc_cycle.json')
    args = parser.parse_args(argv)
    scaling = [time_cycles(n, args.repeats) for n in args.samples]
    for row in scaling:
        print(f"{row['samples']:>6} samples x {row['time_steps']} steps: p50 {row['p50_ms']:.2f} ms, "
              f"p99 {row['p99_ms']:.2f} ms")
    forecast = time_forecast(100)
    print(f"forecast (10 frames 64x64 → cost maps over the plan), once per prediction: p50 {forecast['p50_ms']:.2f} ms"
          f" (CPU {forecast['cpu_p50_ms']:.2f} ms)")
    compensated = time_forecast(100, background_compensation=True)
    print(f"the same, background_compensation on (30 frames warped): p50 {compensated['p50_ms']:.2f} ms"
          f" (CPU {compensated['cpu_p50_ms']:.2f} ms)")
    route = time_route(50)
    print(f"route round a parked obstacle, once per prediction while the path is blocked: p50 {route['p50_ms']:.2f} ms")
    result = {
        'what': 'one MPPI cycle of mpc_planner (MpcPlanner.step), all critics, crossing-obstacle forecast',
        'command': 'python scripts/bench/mpc_cycle.py',
        'critics': list(ALL_CRITICS),
        'goal_p50_ms_at_defaults': 5.0,
        'defaults': {'samples': PlannerConfig().samples, 'time_steps': PlannerConfig().time_steps},
        'load_average_1min': round(os.getloadavg()[0], 2),
        'scaling': scaling,
        'forecast_per_prediction': forecast,
        'forecast_per_prediction_compensated': compensated,
        'route_per_prediction_while_blocked': route,
        'machine': {'cpu': cpu_model(), 'vector_extensions': vector_extensions(), 'cpu_count': os.cpu_count(),
                    'python': platform.python_version(), 'numpy': np.__version__},
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + '\n')
    print(f'wrote {args.out}')
    return 0


if __name__ == '__main__':
    raise SystemExit(run_cli(main))
