"""Training and evaluation data: windows of n_in + n_out frames cut from videos read by prom_common.footage.

This module does not read video itself; it splits the videos, turns the model's frame period into a frame stride,
cuts the windows (`WindowSampler`) and hands out batches as tensors.
"""
from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch
from prom_common.camera import CameraModel
from prom_common.errors import DatasetLayoutError
from prom_common.footage import Video, camera_from_manifest, load_dataset

from prom_predictor.errors import ConfigError, PromError

SPLITS = ('trajectory', 'goal')
# The paper's fourth goal point (observer frame, metres): held out by the `goal` split unless told otherwise.
DEFAULT_HELD_OUT_GOAL = (0.5, -0.5)


class WindowSource(Protocol):
    def __len__(self) -> int: ...

    def __getitem__(self, i: int) -> np.ndarray: ...  # (n_in + n_out, C, H, W) uint8

    def positions(self, i: int) -> np.ndarray: ...  # (n_in + n_out, 2) pixels (u, v), NaN where unknown

    def motion(self, i: int) -> np.ndarray: ...  # (n_in + n_out, 2) the camera's robot (v, w): measured, then planned


@dataclass(frozen=True)
class DataSpec:
    """What the model sees: frame size, colour, and how windows are cut (all in frames of the source video)."""

    root: str
    split: str = 'trajectory'  # 'trajectory' (3:1 by video) or 'goal' (train on three goals, test on the fourth)
    held_out_goal: tuple[float, float] = DEFAULT_HELD_OUT_GOAL
    seed: int = 0  # of the by-video split
    height: int = 64
    width: int = 64
    grey: bool = True
    n_in: int = 10
    n_out: int = 10
    frame_period: float = 0.1  # seconds between model frames: frame_stride = round(frame_period * fps)
    train_step: int = 1  # source frames between the starts of consecutive training windows
    test_step: int = 15  # ... of test windows (fewer, less correlated)
    cache_dir: str = ''

    def to_json(self) -> dict[str, Any]:
        d = dict(self.__dict__)
        d['held_out_goal'] = list(self.held_out_goal)
        return d


def frame_stride(frame_period: float, fps: float) -> int:
    stride = round(frame_period * fps)
    if stride < 1 or not math.isclose(stride / fps, frame_period, rel_tol=0.05):
        raise ConfigError(f'a frame period of {frame_period} s is not a whole number of frames at {fps} fps; '
                          'choose a frame period that is a multiple of 1/fps')
    return stride


def _video_fps(videos: Sequence[Video]) -> float:
    rates = {float(v.fps) for v in videos}
    if len(rates) != 1:
        raise ConfigError(f'the videos have different frame rates {sorted(rates)}; resample them to one rate first')
    return rates.pop()


def load_splits(spec: DataSpec, synthetic: int | None = None) -> tuple[list[Video], list[Video]]:
    """(train videos, test videos): the folder `spec.root` through the footage reader, or `synthetic` moving-squares
    clips (a quarter of them held out; for the goal split, the clips of goal index `held_out_goal[0]`)."""
    if spec.split not in SPLITS:
        raise ConfigError(f'unknown split {spec.split!r}; choose one of {", ".join(SPLITS)}')
    if synthetic is not None:
        from prom_predictor.synthetic import moving_squares

        videos = moving_squares(synthetic, n_frames=60, size=spec.height, channels=1 if spec.grey else 3,
                                seed=spec.seed)
    else:
        if not Path(spec.root).is_dir():
            raise ConfigError(f'dataset folder {spec.root} does not exist; make one with `ros2 run prom_sim generate`')
        videos = load_dataset(spec.root, size=(spec.width, spec.height), grey=spec.grey,
                                      cache_dir=spec.cache_dir or None)
    try:
        if spec.split == 'trajectory':
            return split_by_video(videos, test_fraction=0.25, seed=spec.seed)
        return split_held_out_goal(videos, (spec.held_out_goal[0], spec.held_out_goal[1]))
    except (PromError, ValueError) as e:
        raise ConfigError(f'cannot make the {spec.split} split of {spec.root}: {e}') from None


# ---- splits -------------------------------------------------------------------------------------------------------

def split_by_video(videos: Sequence[Video], test_fraction: float = 0.25, seed: int = 0,
                   ) -> tuple[list[Video], list[Video]]:
    """Deterministic train/test split by whole videos, stratified by (environment, trajectory_type) so every cell
    is on both sides when it has enough videos. No video is on both sides."""
    if not 0.0 <= test_fraction < 1.0:
        raise ValueError(f'test_fraction must be in [0, 1) (got {test_fraction})')
    groups: dict[tuple[str, str], list[Video]] = {}
    for v in sorted(videos, key=lambda v: v.name):
        groups.setdefault((v.environment, v.trajectory_type), []).append(v)
    train: list[Video] = []
    test: list[Video] = []
    for key in sorted(groups):
        members = groups[key]
        digest = hashlib.sha256(json.dumps([seed, *key]).encode()).digest()
        order = np.random.default_rng(int.from_bytes(digest[:8], 'little')).permutation(len(members))
        n_test = int(math.floor(len(members) * test_fraction + 0.5)) if len(members) > 1 else 0
        test += [members[i] for i in order[:n_test]]
        train += [members[i] for i in order[n_test:]]
    if not test and test_fraction > 0 and len(train) > 1:  # many single-video cells: split globally
        order = np.random.default_rng(seed).permutation(len(train))
        n_test = max(1, int(math.floor(len(train) * test_fraction + 0.5)))
        test = [train[i] for i in sorted(order[:n_test])]
        train = [train[i] for i in sorted(order[n_test:])]
    key_fn = (lambda v: v.name)  # noqa: E731
    return sorted(train, key=key_fn), sorted(test, key=key_fn)


def split_held_out_goal(videos: Sequence[Video], goal: tuple[float, float], tolerance: float = 0.05,
                        ) -> tuple[list[Video], list[Video]]:
    """Train on the videos whose goal (manifest, x, y in metres) is not `goal`, test on those whose goal is (paper:
    three goals against the fourth)."""
    target = (float(goal[0]), float(goal[1]))
    missing = [v.name for v in videos if 'goal' not in v.meta]
    if missing:
        raise DatasetLayoutError(f'{len(missing)} videos have no goal in manifest.json (e.g. {missing[0]}): the '
                                 'held-out-goal split needs a prom_sim manifest; use split_by_video instead')
    train: list[Video] = []
    test: list[Video] = []
    for v in videos:
        gx, gy = (float(c) for c in v.meta['goal'])
        (test if math.hypot(gx - target[0], gy - target[1]) <= tolerance else train).append(v)
    if not test:
        raise DatasetLayoutError(f'no video has goal {target}: the goals present are '
                                 f'{sorted({tuple(v.meta["goal"]) for v in videos})}')
    return train, test


# ---- windows ------------------------------------------------------------------------------------------------------

class WindowSampler:
    """Every window of n_in + n_out frames, `frame_stride` frames apart (the model's frame period is
    frame_stride / fps), starting every `step` frames, over a list of videos.

    sampler[i] -> (n_in + n_out, C, H, W) uint8; sampler.positions(i) -> (n_in + n_out, 2) mover pixels.
    """

    def __init__(self, videos: Sequence[Video], n_in: int = 10, n_out: int = 10, frame_stride: int = 1,
                 step: int = 1) -> None:
        if n_in < 1 or n_out < 0 or frame_stride < 1 or step < 1:
            raise ValueError('n_in >= 1, n_out >= 0, frame_stride >= 1 and step >= 1 are required')
        self.videos = list(videos)
        self.n_in, self.n_out, self.frame_stride, self.step = n_in, n_out, frame_stride, step
        span = (n_in + n_out - 1) * frame_stride + 1  # frames one window covers
        counts = [max(0, (len(v) - span) // step + 1) for v in self.videos]
        self._offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        self._ego: dict[int, np.ndarray] = {}   # per video: its ego_velocities, read from the manifest once

    def __len__(self) -> int:
        return int(self._offsets[-1])

    def locate(self, i: int) -> tuple[int, int]:
        """(video index, first frame) of window i."""
        if not -len(self) <= i < len(self):
            raise IndexError(f'window {i} out of range (0..{len(self) - 1})')
        i = i % len(self)
        k = int(np.searchsorted(self._offsets, i, side='right') - 1)
        return k, int(i - self._offsets[k]) * self.step

    def _indices(self, i: int) -> tuple[Video, np.ndarray]:
        k, first = self.locate(i)
        return self.videos[k], first + self.frame_stride * np.arange(self.n_in + self.n_out)

    def __getitem__(self, i: int) -> np.ndarray:  # (n_in + n_out, C, H, W) uint8
        video, idx = self._indices(i)
        return video.frames[idx]

    def positions(self, i: int) -> np.ndarray:  # (n_in + n_out, 2) float, NaN when unknown
        video, idx = self._indices(i)
        if len(video.mover_px) < len(video):
            return np.full((len(idx), 2), np.nan)
        return video.mover_px[idx]

    def motion(self, i: int) -> np.ndarray:  # (n_in + n_out, 2) float32, m/s and rad/s
        """The camera's robot's (v, w): its odometry at each input frame, then the command it drove on the way to
        each predicted frame (averaged over the frames between two model frames), as the planner's nominal plan
        would give them. A still camera (no `ego` in the manifest): zeros, which is the truth."""
        k, _ = self.locate(i)
        video, idx = self._indices(i)
        if k not in self._ego:
            self._ego[k] = ego_velocities(video)                         # (T, 4) odom v, w, command v, w
        ego = self._ego[k]
        future = [ego[idx[k - 1]:idx[k], 2:4].mean(axis=0) for k in range(self.n_in, len(idx))]
        return np.concatenate([ego[idx[:self.n_in], 0:2], np.reshape(future, (-1, 2))]).astype(np.float32)

    def frame_period(self, i: int) -> float:
        """Seconds between the frames of window i."""
        video, _ = self._indices(i)
        return self.frame_stride / video.fps

    def camera(self, i: int) -> CameraModel | None:
        """The camera model of window i's video (its manifest's `camera`), at the frames' size; None without one."""
        video, _ = self._indices(i)
        camera = video.meta.get('camera')
        if not camera:
            return None
        H, W = video.frames.shape[-2:]
        return camera_from_manifest(camera).scaled_to(int(W), int(H))


def ego_velocities(video: Video) -> np.ndarray:
    """(T, 4) per frame: odometry v, w and commanded v, w of the robot carrying the camera (a moving-camera video's
    manifest `ego.frames`); zeros for a still camera."""
    ego = video.meta.get('ego')
    out = np.zeros((len(video), 4), np.float32)
    if ego:
        rows, columns = np.asarray(ego['frames'], dtype=np.float32), list(ego['columns'])
        n = min(len(rows), len(video))
        out[:n] = rows[:n, [columns.index(c) for c in ('odom_v', 'odom_w', 'cmd_v', 'cmd_w')]]
    return out


# ---- batches ------------------------------------------------------------------------------------------------------

def make_windows(videos: Sequence[Video], spec: DataSpec, step: int) -> WindowSampler:
    stride = frame_stride(spec.frame_period, _video_fps(videos))
    source = WindowSampler(list(videos), spec.n_in, spec.n_out, stride, step)
    if len(source) == 0:
        raise ConfigError(f'the videos are too short for {spec.n_in}+{spec.n_out} frames at stride {stride}')
    return source


def batch_of(source: WindowSource, indices: Sequence[int]) -> torch.Tensor:
    """Windows `indices` stacked into a (B, n_in + n_out, C, H, W) uint8 tensor."""
    return torch.from_numpy(np.stack([source[int(i)] for i in indices]))


def motion_of(source: WindowSource, indices: Sequence[int]) -> torch.Tensor:
    """The windows' motion stacked into a (B, n_in + n_out, 2) float32 tensor (m/s, rad/s)."""
    return torch.from_numpy(np.stack([source.motion(int(i)) for i in indices]))


def bases_of(source: WindowSource, indices: Sequence[int], inputs: torch.Tensor, motion: torch.Tensor
             ) -> torch.Tensor:
    """(B, n_out, C, H, W) float: each window's last input frame (inputs (B, n_in, C, H, W) in [0, 1]) warped to
    the poses its planned motion (B, n_in + n_out, 2) reaches (prom_predictor.ego_warp); the last frame itself where
    the video has no camera model (or the source no cameras, like the synthetic clips)."""
    from prom_predictor.ego_warp import EgoWarp

    frames, moves = inputs.detach().cpu().numpy(), motion.detach().cpu().numpy()
    n_out = moves.shape[1] - frames.shape[1]
    out = []
    for b, i in enumerate(indices):
        camera = source.camera(int(i)) if isinstance(source, WindowSampler) else None
        out.append(EgoWarp(camera, source.frame_period(int(i)), n_out).predict(frames[b:b + 1], moves[b:b + 1])[0]
                   if isinstance(source, WindowSampler) and camera is not None
                   else np.repeat(frames[b, -1:], n_out, axis=0))
    return torch.from_numpy(np.stack(out)).to(inputs.device)


def to_unit(frames: torch.Tensor) -> torch.Tensor:
    """uint8 frames → float32 in [0, 1]."""
    return frames.float().div_(255.0)
