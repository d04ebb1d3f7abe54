"""`generate`: render a dataset preset to the ARM folder layout plus manifest.json.

    generate --preset paper --out DIR --seed 0 [--fps 30] [--size 320x240] [--workers 1]

Each video is an FFV1 .avi (lossless), `DIR/<environment>/<trajectory_type>/<name>.avi`; `DIR/manifest.json`
(format `prom-arm-manifest/2`) holds per video its goal, start, PID gains, seed, fps, frame count, camera and the
mover's ground-truth pose at every frame; the `ego` preset's videos (a moving camera) hold instead the ego's pose,
odometry and commands and every crosser's pose at every frame (prom_sim/ego_motion.py). The same seed gives the
same frames bit for bit: all randomness comes from per-video seeds derived from `--seed`, and MuJoCo and the
renderer are deterministic.
"""
from __future__ import annotations

import argparse
import fnmatch
import json
import math
import multiprocessing
import os
import sys
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from prom_common.footage import MANIFEST_FORMAT, camera_to_manifest

from .camera import sim_camera
from .ego_motion import EgoVideoSpec, simulate_ego
from .environments import environment
from .errors import OutputError, PresetError
from .presets import PRESETS, VideoSpec, preset_specs
from .robot import BODY_HEIGHT, PIDController
from .scene import PHYSICS_TIMESTEP, RobotSpec, Scene, SceneSpec

MANIFEST_NAME = 'manifest.json'
CONTROL_PERIOD = 0.02  # s: the mover's PID runs at 50 Hz
FOURCC = 'FFV1'
MOVER = 'mover'


def simulate(spec: VideoSpec, render: bool = True) -> tuple[list[np.ndarray], list[list[float]], bool]:
    """Run one video: frames (H, W, 3) RGB, poses [t, x, y, yaw] per frame, and whether the goal was reached."""
    style = environment(spec.environment)
    camera = sim_camera(spec.width, spec.height)
    rng = np.random.default_rng(spec.seed)
    frames: list[np.ndarray] = []
    poses: list[list[float]] = []
    controller = PIDController(spec.gains, list(spec.waypoints))
    control_steps = int(round(CONTROL_PERIOD / PHYSICS_TIMESTEP))
    with Scene(SceneSpec(style=style, robots=(RobotSpec(MOVER, spec.start),), camera=camera,
                         seed=spec.seed)) as scene:
        step = 0
        reached_at: float | None = None
        n_max = int(math.floor(spec.max_duration * spec.fps)) + 1
        for k in range(n_max):
            t = k / spec.fps
            x, y, yaw = scene.pose(MOVER)
            poses.append([round(t, 6), x, y, yaw])
            if render:
                frames.append(scene.render())
            if reached_at is not None and t - reached_at >= spec.hold - 1e-9:
                break
            # Advance to the next frame time, updating the PID every control period.
            target = int(round((k + 1) / spec.fps / PHYSICS_TIMESTEP))
            while step < target:
                if step % control_steps == 0:
                    v, omega = controller.command(scene.pose(MOVER), CONTROL_PERIOD)
                    if style.motion_jitter and not controller.done:
                        v *= 1.0 + style.motion_jitter * float(rng.normal())
                        omega += style.motion_jitter * 2.0 * float(rng.normal())
                    scene.drive(MOVER, v, omega)
                n = min(control_steps - step % control_steps, target - step)
                scene.step(n * PHYSICS_TIMESTEP)
                step += n
            if style.clutter:
                scene.drift_clutter(1.0 / spec.fps)
            if reached_at is None and controller.done:
                reached_at = (k + 1) / spec.fps
    return frames, poses, reached_at is not None


def write_video(path: Path, frames: list[np.ndarray], fps: float) -> None:
    """Lossless FFV1 in AVI; written to a temporary name first so a half-written file never looks finished."""
    h, w = frames[0].shape[:2]
    tmp = path.with_name(path.stem + '.partial' + path.suffix)
    writer = cv2.VideoWriter(str(tmp), cv2.VideoWriter.fourcc(*FOURCC), fps, (w, h), True)
    if not writer.isOpened():
        raise OutputError(f'OpenCV cannot write {FOURCC} video to {tmp}: check the folder is writable')
    try:
        for frame in frames:
            writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))
    finally:
        writer.release()
    os.replace(tmp, path)


def render_ego_video(spec: EgoVideoSpec, out: Path) -> dict[str, Any]:
    """Render and write one moving-camera video; its manifest entry."""
    frames, fields = simulate_ego(spec)
    path = out / spec.path
    path.parent.mkdir(parents=True, exist_ok=True)
    write_video(path, frames, spec.fps)
    return {'path': spec.path, 'environment': spec.environment, 'trajectory_type': spec.trajectory_type,
            'seed': spec.seed, 'fps': spec.fps, 'frames': len(frames), 'width': spec.width, 'height': spec.height,
            'mover': {'radius': 0.17, 'height': BODY_HEIGHT,
                      'colour_rgba': list(environment(spec.environment).mover_rgba)},
            'camera': camera_to_manifest(sim_camera(spec.width, spec.height), frame='ego base_link'), **fields}


def render_video(spec: VideoSpec | EgoVideoSpec, out: Path) -> dict[str, Any]:
    """Render and write one video; its manifest entry."""
    if isinstance(spec, EgoVideoSpec):
        return render_ego_video(spec, out)
    frames, poses, reached = simulate(spec)
    path = out / spec.path
    path.parent.mkdir(parents=True, exist_ok=True)
    write_video(path, frames, spec.fps)
    camera = sim_camera(spec.width, spec.height)
    entry: dict[str, Any] = {
        'path': spec.path,
        'environment': spec.environment,
        'trajectory_type': spec.trajectory_type,
        'goal': [float(v) for v in spec.goal],
        'start': [float(v) for v in spec.start],
        'waypoints': [[float(a), float(b)] for a, b in spec.waypoints],
        'pid_gains': spec.gains.to_dict(),
        'seed': spec.seed,
        'fps': spec.fps,
        'frames': len(frames),
        'width': spec.width,
        'height': spec.height,
        'goal_reached': reached,
        'mover': {'radius': 0.17, 'height': BODY_HEIGHT, 'colour_rgba': list(environment(spec.environment).mover_rgba)},
        'camera': camera_to_manifest(camera),
        'poses': [[round(v, 6) for v in p] for p in poses],
    }
    if spec.depth is not None:
        entry['depth'] = spec.depth
    return entry


def _render_job(job: tuple[VideoSpec | EgoVideoSpec, str]) -> dict[str, Any]:
    spec, out = job
    return render_video(spec, Path(out))


def _prepare_output(out: Path) -> None:
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / '.write_test'
        probe.write_bytes(b'')
        probe.unlink()
    except OSError as e:
        raise OutputError(f'cannot write to output folder {out}: {e.strerror or e}; choose another --out') from None


def generate(specs: list[VideoSpec | EgoVideoSpec], out: Path, preset: str, seed: int, workers: int = 1,
             progress: bool = True) -> dict[str, Any]:
    """Render every video of `specs` into `out` and write the manifest; returns the manifest."""
    if not specs:
        raise PresetError('nothing to generate (the preset selection is empty)')
    _prepare_output(out)
    jobs = [(s, str(out)) for s in specs]
    entries: list[dict[str, Any]] = []
    bar = _progress(len(jobs), progress)
    if workers <= 1:
        results: Iterable[dict[str, Any]] = map(_render_job, jobs)
        for entry in results:
            entries.append(entry)
            bar.update(1)
    else:
        # spawn: each worker makes its own GL context; forking a process that holds one is unsafe.
        with multiprocessing.get_context('spawn').Pool(workers) as pool:
            for entry in pool.imap_unordered(_render_job, jobs):
                entries.append(entry)
                bar.update(1)
    bar.close()
    entries.sort(key=lambda e: e['path'])
    manifest = {'format': MANIFEST_FORMAT, 'preset': preset, 'seed': seed, 'videos': entries}
    tmp = out / (MANIFEST_NAME + '.partial')
    tmp.write_text(json.dumps(manifest, indent=1))
    os.replace(tmp, out / MANIFEST_NAME)
    return manifest


def _progress(total: int, enabled: bool) -> Any:
    from tqdm import tqdm
    return tqdm(total=total, unit='video', desc='generate', disable=not enabled, mininterval=1.0, file=sys.stderr)


def _parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split('x'))
    except ValueError:
        raise argparse.ArgumentTypeError(f'size must be WIDTHxHEIGHT, e.g. 320x240 (got {text!r})') from None
    return w, h


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog='generate', description='Render a prom_sim dataset preset (ARM layout).')
    p.add_argument('--preset', required=True, help=f'one of: {", ".join(sorted(PRESETS))}; several joined by + '
                   '(arm+paper) render the videos of each into one dataset')
    p.add_argument('--out', required=True, type=Path, help='output folder (created if missing)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--fps', type=float, default=None, help='frames per second (default: the preset\'s, 30; ego 10)')
    p.add_argument('--size', type=_parse_size, default=(320, 240), help='WIDTHxHEIGHT (default 320x240)')
    p.add_argument('--workers', type=int, default=1, help='processes rendering in parallel')
    p.add_argument('--limit', type=int, default=None, help='only the first N videos (they cover every cell first)')
    p.add_argument('--only', default=None, metavar='GLOB',
                   help="only videos whose path matches, e.g. '*/straight/straight_mid_0.avi'")
    p.add_argument('--max-seconds', type=float, default=None, help='cut every video at this length')
    p.add_argument('--quiet', action='store_true', help='no progress bar')
    return p


def main_cli(argv: list[str]) -> int:
    args = build_parser().parse_args(argv)
    specs = preset_specs(args.preset, args.seed, args.fps, args.size, None, args.max_seconds)
    if args.only:
        specs = [s for s in specs if fnmatch.fnmatchcase(s.path, args.only)]
        if not specs:
            raise PresetError(f'no video of preset {args.preset!r} matches --only {args.only!r} '
                              '(paths look like <environment>/<trajectory_type>/<name>.avi)')
    if args.limit is not None:
        specs = specs[:max(args.limit, 0)]
    t0 = time.monotonic()
    manifest = generate(specs, args.out, args.preset, args.seed, max(1, args.workers), progress=not args.quiet)
    frames = sum(v['frames'] for v in manifest['videos'])
    reached = sum(bool(v.get('goal_reached')) for v in manifest['videos'])
    print(f'wrote {len(manifest["videos"])} videos ({frames} frames, goal reached in {reached}) to {args.out} '
          f'in {time.monotonic() - t0:.1f} s')
    return 0


def main() -> int:
    from prom_common.cli import run_cli
    return run_cli(main_cli)


if __name__ == '__main__':
    sys.exit(main())
