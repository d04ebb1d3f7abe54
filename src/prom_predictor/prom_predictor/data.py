"""Training and evaluation data: windows of n_in + n_out frames cut from videos read by prom_common.footage.

This module does not read video itself; it splits the videos into train, validation and test parts (by whole
videos, by goal, or by time blocks within each video, never sharing a window), turns the model's frame period into a
frame stride, cuts the windows (`WindowSampler`), hands out batches as tensors, and names the data a model was
trained on without a machine path (`data_source`).
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch
from prom_common.camera import CameraModel
from prom_common.errors import DatasetLayoutError
from prom_common.footage import MANIFEST_NAME, Video, camera_from_manifest, load_dataset

from prom_predictor.errors import ConfigError, PromError

# auto: `trajectory` when the test fraction of the videos is at least one video, else `time`
SPLITS = ('auto', 'trajectory', 'time', 'goal')
MAX_VAL_BLOCKS = 20   # a video's validation by time: at most this many equal blocks, of which val_fraction are val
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
    # 'trajectory' (by video, stratified), 'time' (the last test_fraction of every video), 'goal' (train on three
    # goals, test on the fourth) or 'auto' (trajectory when there are enough videos, else time)
    split: str = 'auto'
    held_out_goal: tuple[float, float] = DEFAULT_HELD_OUT_GOAL
    seed: int = 0  # of the by-video splits and the validation blocks
    test_fraction: float = 0.25  # of the videos (trajectory) or of every video's frames (time)
    val_fraction: float = 0.15  # of the training part, held out for validation (0: none)
    height: int = 64
    width: int = 64
    grey: bool = True
    n_in: int = 10
    n_out: int = 10
    frame_period: float = 0.1  # seconds between model frames: frame_stride = round(frame_period * fps)
    train_step: int = 1  # source frames between the starts of consecutive training windows
    test_step: int = 15  # ... of test windows (fewer, less correlated)
    cache_dir: str = ''
    topic: str = ''  # the bags' image topic, raw or its /compressed ('' = each bag's only one)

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
    if not rates:
        raise ConfigError('no videos in this part of the data: add footage or change the split')
    if len(rates) != 1:
        raise ConfigError(f'the videos have different frame rates {sorted(rates)}; resample them to one rate first')
    return rates.pop()


@dataclass
class Splits:
    """The three parts of a dataset; no window of one shares a frame with a window of another."""

    split: str  # the split made: trajectory, time or goal ('auto' resolved)
    train: list[Video]
    val: list[Video]
    test: list[Video]
    val_by: str = ''  # 'video', 'time', or '' (no validation part)
    counts: dict[str, int] = field(default_factory=dict)  # videos per part

    def part(self, name: str) -> list[Video]:
        if name not in ('train', 'val', 'test'):
            raise ConfigError(f'unknown part {name!r}; choose train, val or test')
        videos: list[Video] = getattr(self, name)
        if not videos:
            raise ConfigError(f'the {name} part is empty' + (
                ' (no validation split: the model was trained with --val-fraction 0, or before there was one)'
                if name == 'val' else ''))
        return videos


def read_videos(spec: DataSpec, synthetic: int | None = None) -> list[Video]:
    """Every video of `spec.root` through the footage reader, or `synthetic` moving-squares clips."""
    if synthetic is not None:
        from prom_predictor.synthetic import moving_squares

        return moving_squares(synthetic, n_frames=120, size=spec.height, channels=1 if spec.grey else 3,
                              seed=spec.seed)
    if not Path(spec.root).exists():
        raise ConfigError(f'footage {spec.root} does not exist: pass a folder of videos, image folders or bags, or '
                          'make a dataset with `ros2 run prom_sim generate`')
    return load_dataset(spec.root, size=(spec.width, spec.height), grey=spec.grey, cache_dir=spec.cache_dir or None,
                        topic=spec.topic)


def load_splits(spec: DataSpec, synthetic: int | None = None) -> Splits:
    """The train, validation and test parts of `spec.root` (or of `synthetic` moving-squares clips, whose goal index
    is `held_out_goal[0]` for the goal split). Validation comes out of the training part only: by whole videos when
    val_fraction of them is at least one video, else by time blocks within each training video."""
    check_split(spec)   # before reading any footage
    return make_splits(read_videos(spec, synthetic), spec)


def check_split(spec: DataSpec) -> None:
    if spec.split not in SPLITS:
        raise ConfigError(f'unknown split {spec.split!r}; choose one of {", ".join(SPLITS)}')
    for name in ('test_fraction', 'val_fraction'):
        if not 0.0 <= getattr(spec, name) < 1.0:
            raise ConfigError(f'{name} must be in [0, 1), got {getattr(spec, name)}')


def make_splits(videos: Sequence[Video], spec: DataSpec) -> Splits:
    """load_splits on videos already read."""
    check_split(spec)
    split = spec.split
    if split == 'auto':
        split = 'trajectory' if len(videos) * spec.test_fraction >= 1.0 else 'time'
    try:
        if split == 'trajectory':
            train, test = split_by_video(videos, test_fraction=spec.test_fraction, seed=spec.seed)
            if not test:
                raise ConfigError(f'{len(videos)} video(s) leave none for a test split by video; use --split time '
                                  '(the last part of every video) or add videos')
        elif split == 'time':
            train, test = split_by_time(videos, spec.test_fraction, lambda v: window_gap(v, spec))
        else:
            train, test = split_held_out_goal(videos, (spec.held_out_goal[0], spec.held_out_goal[1]))
        train, val, val_by = validation_split(train, spec)
    except (PromError, ValueError) as e:
        raise ConfigError(f'cannot make the {split} split of {spec.root}: {e}') from None
    return Splits(split, train, val, test, val_by, {'train': len(train), 'val': len(val), 'test': len(test)})


def window_gap(video: Video, spec: DataSpec) -> int:
    """Source frames left out between blocks of different parts of one video: n_in + n_out model frames, more than
    one window spans, so no window of one part comes within a window's length of the other's."""
    return (spec.n_in + spec.n_out) * frame_stride(spec.frame_period, float(video.fps))


def validation_split(train: Sequence[Video], spec: DataSpec) -> tuple[list[Video], list[Video], str]:
    """(training videos, validation videos, 'video' | 'time' | '') out of the training part."""
    if spec.val_fraction <= 0 or not train:
        return list(train), [], ''
    if len(train) * spec.val_fraction >= 1.0:
        fit, val = split_by_video(train, test_fraction=spec.val_fraction, seed=spec.seed, salt='val')
        return fit, val, 'video'
    fit, held = [], []
    for v in train:
        fit_ranges, val_ranges = time_blocks(len(v), spec.val_fraction, window_gap(v, spec), [spec.seed, v.name])
        if not fit_ranges:   # too short to give up a block and the gaps: it trains whole, validates nothing
            fit.append(v)
            continue
        fit += [segment(v, a, b) for a, b in fit_ranges]
        held += [segment(v, a, b) for a, b in val_ranges]
    return fit, held, 'time' if held else ''


# ---- splits -------------------------------------------------------------------------------------------------------

def split_by_video(videos: Sequence[Video], test_fraction: float = 0.25, seed: int = 0, salt: str = '',
                   ) -> tuple[list[Video], list[Video]]:
    """Deterministic train/test split by whole videos, stratified by (environment, trajectory_type) so every cell
    is on both sides when it has enough videos (footage without that metadata is one cell). No video is on both
    sides. `salt` draws an independent split (the validation one) from the same seed."""
    if not 0.0 <= test_fraction < 1.0:
        raise ValueError(f'test_fraction must be in [0, 1) (got {test_fraction})')
    groups: dict[tuple[str, str], list[Video]] = {}
    for v in sorted(videos, key=lambda v: v.name):
        groups.setdefault((getattr(v, 'environment', ''), getattr(v, 'trajectory_type', '')), []).append(v)
    train: list[Video] = []
    test: list[Video] = []
    for key in sorted(groups):
        members = groups[key]
        order = _rng([seed, *key] if not salt else [seed, salt, *key]).permutation(len(members))
        n_test = int(math.floor(len(members) * test_fraction + 0.5)) if len(members) > 1 else 0
        test += [members[i] for i in order[:n_test]]
        train += [members[i] for i in order[n_test:]]
    if not test and test_fraction > 0 and len(train) > 1:  # many single-video cells: split globally
        order = (np.random.default_rng(seed) if not salt else _rng([seed, salt])).permutation(len(train))
        n_test = max(1, int(math.floor(len(train) * test_fraction + 0.5)))
        test = [train[i] for i in sorted(order[:n_test])]
        train = [train[i] for i in sorted(order[n_test:])]
    key_fn = (lambda v: v.name)  # noqa: E731
    return sorted(train, key=key_fn), sorted(test, key=key_fn)


def _rng(key: list[Any]) -> np.random.Generator:
    digest = hashlib.sha256(json.dumps(key).encode()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], 'little'))


def split_by_time(videos: Sequence[Video], test_fraction: float, gap: Any) -> tuple[list[Video], list[Video]]:
    """Train on the start of every video, test on its last `test_fraction` of frames; `gap(video)` frames before
    the test part belong to neither (real footage is often one long clip)."""
    train: list[Video] = []
    test: list[Video] = []
    for v in videos:
        n_test = int(round(len(v) * test_fraction))
        if n_test == 0:
            train.append(v)
            continue
        test.append(segment(v, len(v) - n_test, len(v)))
        end = len(v) - n_test - int(gap(v))
        if end > 0:
            train.append(segment(v, 0, end))
    if test_fraction > 0 and not test:
        raise ConfigError(f'the videos are too short to keep the last {test_fraction:.0%} of each for testing')
    return train, test


def time_blocks(n_frames: int, fraction: float, gap: int, key: list[Any],
                ) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """(train ranges, validation ranges) of one video of `n_frames`: up to MAX_VAL_BLOCKS equal blocks (each at
    least 4 gaps long, at least 2), `fraction` of them (at least one) drawn as validation by `key`. Where a training
    block meets a validation block it gives up `gap` frames, so no window can take frames from both."""
    n_blocks = max(2, min(MAX_VAL_BLOCKS, n_frames // max(1, 4 * gap)))
    n_val = min(n_blocks - 1, max(1, int(round(fraction * n_blocks))))
    held = set(_rng(key).choice(n_blocks, n_val, replace=False).tolist())
    edges = np.linspace(0, n_frames, n_blocks + 1).round().astype(int)
    runs: list[list[Any]] = []   # [is validation, start, stop], neighbouring blocks of one part merged
    for b in range(n_blocks):
        if runs and runs[-1][0] == (b in held):
            runs[-1][2] = int(edges[b + 1])
        else:
            runs.append([b in held, int(edges[b]), int(edges[b + 1])])
    fit: list[tuple[int, int]] = []
    val: list[tuple[int, int]] = []
    for i, (is_val, start, stop) in enumerate(runs):
        if is_val:
            val.append((start, stop))
            continue
        start += gap if i > 0 else 0
        stop -= gap if i < len(runs) - 1 else 0
        if stop > start:
            fit.append((start, stop))
    return fit, val


def segment(video: Video, start: int, stop: int) -> Video:
    """Frames [start, stop) of `video` as a video of their own (a view: nothing is copied), named `name[start:stop]`;
    its per-frame records (mover pixels, the ego's odometry) cut alike."""
    meta = dict(video.meta)
    if isinstance(meta.get('ego'), dict) and 'frames' in meta['ego']:
        meta['ego'] = dict(meta['ego'], frames=meta['ego']['frames'][start:stop])
    mover_px = video.mover_px[start:stop] if len(video.mover_px) >= len(video) else video.mover_px
    return dataclasses.replace(video, name=f'{video.name}[{start}:{stop}]', frames=video.frames[start:stop],
                               meta=meta, mover_px=mover_px)


def split_held_out_goal(videos: Sequence[Video], goal: tuple[float, float], tolerance: float = 0.05,
                        ) -> tuple[list[Video], list[Video]]:
    """Train on the videos whose goal (manifest, x, y in metres) is not `goal`, test on those whose goal is (paper:
    three goals against the fourth)."""
    target = (float(goal[0]), float(goal[1]))
    missing = [v.name for v in videos if 'goal' not in v.meta]
    if missing:
        raise DatasetLayoutError(f'{len(missing)} of {len(videos)} videos have no goal in a manifest.json (e.g. '
                                 f'{missing[0]}): the held-out-goal split needs a prom_sim dataset; use --split '
                                 'trajectory (by video) or --split time')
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


# ---- provenance ---------------------------------------------------------------------------------------------------

def data_source(spec: DataSpec, synthetic: int | None = None) -> dict[str, Any]:
    """What the data is, without a machine path: a prom_sim dataset by preset, seed and manifest sha256; other
    footage by the sha256 of its listing (every file's relative name and size); synthetic clips by count and seed."""
    if synthetic is not None:
        return {'kind': 'synthetic', 'videos': synthetic, 'seed': spec.seed}
    root = Path(spec.root)
    manifest = root / MANIFEST_NAME
    if manifest.is_file():
        digest = hashlib.sha256(manifest.read_bytes()).hexdigest()
        try:
            head = json.loads(manifest.read_text())
        except (OSError, ValueError):
            head = {}
        head = head if isinstance(head, dict) else {}
        out: dict[str, Any] = {'kind': 'prom_sim' if 'preset' in head else 'manifest', 'manifest_sha256': digest}
        out |= {k: head[k] for k in ('preset', 'seed', 'format') if k in head}
        return out
    listing = footage_listing(root)
    return {'kind': 'footage', 'listing_sha256': hashlib.sha256(json.dumps(listing).encode()).hexdigest(),
            'files': len(listing), 'bytes': sum(size for _, size in listing)}


def footage_listing(root: Path) -> list[tuple[str, int]]:
    """(relative name, size in bytes) of every file under `root` (or of `root` itself, a file), sorted, leaving out
    hidden files and folders (the frame cache) and partial downloads."""
    if root.is_file():
        return [(root.name, root.stat().st_size)]
    out = []
    for p in sorted(root.rglob('*')):
        rel = p.relative_to(root)
        if any(part.startswith('.') or '.partial' in part for part in rel.parts) or not p.is_file():
            continue
        out.append((rel.as_posix(), p.stat().st_size))
    return out
