"""Training and evaluation data: windows of n_in + n_out frames cut from videos read by prom_sim's ARM-layout loader.

This module does not read video itself (that is `prom_sim.dataset`); it chooses the split, turns the model's frame
period into a frame stride, and hands out batches as tensors. A window source is anything with `len()`,
`[i] -> (n_in + n_out, C, H, W) uint8` and `positions(i) -> (n_in + n_out, 2)` pixel positions of the mover (NaN where
unknown): prom_sim's `WindowSampler`.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch
from prom_sim.dataset import Video, WindowSampler

from prom_predictor.errors import ConfigError, PromError
from prom_sim import dataset

SPLITS = ('trajectory', 'goal')
# The paper's fourth goal point (observer frame, metres): held out by the `goal` split unless told otherwise.
DEFAULT_HELD_OUT_GOAL = (0.5, -0.5)


class WindowSource(Protocol):
    def __len__(self) -> int: ...

    def __getitem__(self, i: int) -> np.ndarray: ...  # (n_in + n_out, C, H, W) uint8

    def positions(self, i: int) -> np.ndarray: ...  # (n_in + n_out, 2) pixels (u, v), NaN where unknown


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
    """(train videos, test videos): the folder `spec.root` through prom_sim's loader, or `synthetic` moving-squares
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
        videos = dataset.load_dataset(spec.root, size=(spec.width, spec.height), grey=spec.grey,
                                      cache_dir=spec.cache_dir or None)
    try:
        if spec.split == 'trajectory':
            return dataset.split_by_video(videos, test_fraction=0.25, seed=spec.seed)
        return dataset.split_held_out_goal(videos, (spec.held_out_goal[0], spec.held_out_goal[1]))
    except (PromError, ValueError) as e:
        raise ConfigError(f'cannot make the {spec.split} split of {spec.root}: {e}') from None


def make_windows(videos: Sequence[Video], spec: DataSpec, step: int) -> WindowSampler:
    stride = frame_stride(spec.frame_period, _video_fps(videos))
    source = WindowSampler(list(videos), spec.n_in, spec.n_out, stride, step)
    if len(source) == 0:
        raise ConfigError(f'the videos are too short for {spec.n_in}+{spec.n_out} frames at stride {stride}')
    return source


def batch_of(source: WindowSource, indices: Sequence[int]) -> torch.Tensor:
    """Windows `indices` stacked into a (B, n_in + n_out, C, H, W) uint8 tensor."""
    return torch.from_numpy(np.stack([source[int(i)] for i in indices]))


def to_unit(frames: torch.Tensor) -> torch.Tensor:
    """uint8 frames → float32 in [0, 1]."""
    return frames.float().div_(255.0)
