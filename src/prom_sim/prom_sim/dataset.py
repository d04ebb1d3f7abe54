"""Load any folder in the ARM layout for training and evaluation (numpy + OpenCV; no ROS, no torch).

    root/<environment>/<trajectory_type>/<video>.(avi|mp4|mkv|mov)      a video file, or
    root/<environment>/<trajectory_type>/<video>/*.(png|jpg|jpeg)       a folder of frames (sorted by name)
    root/manifest.json                                                  optional (prom_sim's own datasets)

`load_dataset` decodes each video once, converts to grey (or keeps RGB), resizes to the model's frame size and
caches the result as .npz under `cache_dir` (default `root/.cache`), keyed by a hash of the file's path, size and
mtime and the options, so the next load (every epoch, every run) reads arrays instead of decoding video.

Sizes are (width, height) as OpenCV and `--size 320x240` write them; arrays are (T, C, H, W) uint8.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from .camera import CameraModel, rescale_pixels
from .errors import DatasetLayoutError, VideoDecodeError
from .presets import PAPER_GOALS

VIDEO_EXTENSIONS = ('.avi', '.mp4', '.mkv', '.mov')
IMAGE_EXTENSIONS = ('.png', '.jpg', '.jpeg')
DEFAULT_FPS = 30.0  # for frame folders without a manifest entry
CACHE_VERSION = 1  # bump when preprocessing changes, so old caches are not reused
MANIFEST_FORMAT = 'prom-arm-manifest/1'


@dataclass
class Video:
    name: str  # path relative to the root, e.g. 'sim_lab/goal0/goal0_00.avi'
    environment: str
    trajectory_type: str
    frames: np.ndarray  # (T, C, H, W) uint8; C = 1 (grey) or 3 (RGB)
    fps: float
    meta: dict[str, Any] = field(default_factory=dict)  # its manifest entry, or {}
    mover_px: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (T, 2) (u, v) in the resized frame

    def __len__(self) -> int:
        return int(self.frames.shape[0])


# ---- discovery ----------------------------------------------------------------------------------------------------

def _is_frame_folder(path: Path) -> bool:
    return path.is_dir() and any(p.suffix.lower() in IMAGE_EXTENSIONS for p in path.iterdir())


def find_videos(root: Path) -> list[Path]:
    """Every video (file or frame folder) at root/<environment>/<trajectory_type>/<video>, sorted."""
    if not root.is_dir():
        raise DatasetLayoutError(f'{root} is not a folder: point at the root of an ARM-layout dataset '
                                 '(root/<environment>/<trajectory_type>/<video>)')
    found = []
    for env in sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith('.')):
        for kind in sorted(p for p in env.iterdir() if p.is_dir() and not p.name.startswith('.')):
            for item in sorted(kind.iterdir()):
                if item.name.startswith('.') or '.partial' in item.name:
                    continue
                if (item.is_file() and item.suffix.lower() in VIDEO_EXTENSIONS) or _is_frame_folder(item):
                    found.append(item)
    if not found:
        raise DatasetLayoutError(
            f'no videos found in {root}: expected root/<environment>/<trajectory_type>/<video> with video files '
            f'({", ".join(VIDEO_EXTENSIONS)}) or folders of {"/".join(IMAGE_EXTENSIONS)} frames')
    return found


def read_manifest(root: Path) -> dict[str, dict[str, Any]]:
    """Manifest entries by relative path; {} when there is no manifest.json."""
    path = root / 'manifest.json'
    if not path.is_file():
        return {}
    try:
        manifest = json.loads(path.read_text())
        if manifest.get('format') != MANIFEST_FORMAT:
            raise ValueError(f'format is {manifest.get("format")!r}, expected {MANIFEST_FORMAT!r}')
        return {str(v['path']): v for v in manifest['videos']}
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise DatasetLayoutError(f'{path} is not a valid prom_sim manifest ({e}); fix or remove it') from None


# ---- decoding -----------------------------------------------------------------------------------------------------

def _preprocess(bgr: np.ndarray, size: tuple[int, int], grey: bool) -> np.ndarray:
    """One BGR (or grey) frame -> (C, H, W) uint8 at `size` (width, height)."""
    if bgr.ndim == 2:
        bgr = cv2.cvtColor(bgr, cv2.COLOR_GRAY2BGR)
    h, w = bgr.shape[:2]
    interp = cv2.INTER_AREA if (size[0] < w or size[1] < h) else cv2.INTER_LINEAR
    small = cv2.resize(bgr, size, interpolation=interp) if (w, h) != tuple(size) else bgr
    if grey:
        return cv2.cvtColor(small, cv2.COLOR_BGR2GRAY)[None]
    return np.ascontiguousarray(cv2.cvtColor(small, cv2.COLOR_BGR2RGB).transpose(2, 0, 1))


def read_frames(path: Path, size: tuple[int, int], grey: bool) -> tuple[np.ndarray, float, tuple[int, int]]:
    """Decode a video file or frame folder: frames (T, C, H, W) uint8, fps (0 if unknown), original (width, height)."""
    frames: list[np.ndarray] = []
    original = (0, 0)
    fps = 0.0
    if path.is_dir():
        for image in sorted(p for p in path.iterdir() if p.suffix.lower() in IMAGE_EXTENSIONS):
            bgr = cv2.imread(str(image), cv2.IMREAD_COLOR)
            if bgr is None:
                raise VideoDecodeError(f'OpenCV cannot read image {image}: replace or remove it')
            original = (bgr.shape[1], bgr.shape[0])
            frames.append(_preprocess(bgr, size, grey))
    else:
        capture = cv2.VideoCapture(str(path))
        try:
            if not capture.isOpened():
                raise VideoDecodeError(f'OpenCV cannot open video {path}: is it a video file its FFmpeg build '
                                       'decodes (FFV1/MJPG .avi, mp4v .mp4)? Re-encode or remove it')
            fps = float(capture.get(cv2.CAP_PROP_FPS) or 0.0)
            while True:
                ok, bgr = capture.read()
                if not ok:
                    break
                original = (bgr.shape[1], bgr.shape[0])
                frames.append(_preprocess(bgr, size, grey))
        finally:
            capture.release()
    if not frames:
        raise VideoDecodeError(f'{path} has no frames OpenCV can decode (empty or corrupt): remove or replace it')
    return np.stack(frames), fps, original


# ---- ground truth -------------------------------------------------------------------------------------------------

def mover_pixels(meta: dict[str, Any], n_frames: int, size: tuple[int, int]) -> np.ndarray:
    """(T, 2) pixel of the mover's centre (ground point raised to half its height) in a frame resized to `size`,
    projected from the manifest's ground-truth poses through its camera; NaN when unknown or out of view."""
    out = np.full((n_frames, 2), np.nan)
    poses = meta.get('poses')
    camera = meta.get('camera')
    if not poses or not camera:
        return out
    model = CameraModel.from_manifest(camera)
    height = float(meta.get('mover', {}).get('height', 0.32))
    xy = np.asarray(poses, dtype=float)[:n_frames, 1:3]
    points = np.concatenate([xy, np.full((len(xy), 1), height / 2)], axis=1)
    px = model.project(points, K=np.asarray(camera['K'], dtype=float).reshape(3, 3))
    out[:len(px)] = rescale_pixels(px, (model.width, model.height), size)
    return out


# ---- the loader ---------------------------------------------------------------------------------------------------

def _cache_key(path: Path, size: tuple[int, int], grey: bool) -> str:
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix.lower() in IMAGE_EXTENSIONS)
        stamp = [(p.name, p.stat().st_size, p.stat().st_mtime_ns) for p in files]
    else:
        st = path.stat()
        stamp = [(path.name, st.st_size, st.st_mtime_ns)]
    text = json.dumps([CACHE_VERSION, str(path.resolve()), stamp, list(size), grey])
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _load_cached(path: Path, size: tuple[int, int], grey: bool, cache_dir: Path | None,
                 ) -> tuple[np.ndarray, float, tuple[int, int]]:
    cache_file = cache_dir / f'{_cache_key(path, size, grey)}.npz' if cache_dir is not None else None
    if cache_file is not None and cache_file.is_file():
        try:
            with np.load(cache_file) as z:
                return z['frames'], float(z['fps']), (int(z['original'][0]), int(z['original'][1]))
        except (OSError, ValueError, KeyError):
            pass  # a broken cache entry is rebuilt below
    frames, fps, original = read_frames(path, size, grey)
    if cache_file is not None:
        try:
            cache_file.parent.mkdir(parents=True, exist_ok=True)
            tmp = cache_file.with_name(cache_file.stem + f'.{os.getpid()}.tmp.npz')
            np.savez(tmp, frames=frames, fps=np.float64(fps), original=np.array(original))
            os.replace(tmp, cache_file)
        except OSError:
            pass  # a read-only dataset still loads, just without a cache
    return frames, fps, original


def load_dataset(root: str | os.PathLike[str], size: tuple[int, int] = (64, 64), grey: bool = True,
                 cache_dir: str | os.PathLike[str] | None = None, use_cache: bool = True) -> list[Video]:
    """Every video under an ARM-layout `root`, preprocessed to `size` (width, height), grey or RGB."""
    root = Path(root)
    paths = find_videos(root)
    manifest = read_manifest(root)
    cache = (Path(cache_dir) if cache_dir is not None else root / '.cache') if use_cache else None
    size = (int(size[0]), int(size[1]))
    videos = []
    for path in paths:
        rel = path.relative_to(root).as_posix()
        meta = manifest.get(rel, {})
        frames, fps, _ = _load_cached(path, size, grey, cache)
        fps = float(meta.get('fps') or fps or DEFAULT_FPS)
        env, kind = rel.split('/')[:2]
        videos.append(Video(name=rel, environment=env, trajectory_type=kind, frames=frames, fps=fps, meta=meta,
                            mover_px=mover_pixels(meta, len(frames), size)))
    return videos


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


def split_held_out_goal(videos: Sequence[Video], goal: int | tuple[float, float], tolerance: float = 0.05,
                        ) -> tuple[list[Video], list[Video]]:
    """Train on the videos whose goal is not `goal`, test on those whose goal is (paper: three goals vs the fourth).
    `goal`: an index 0..3 into the paper's goals, or an (x, y) point in metres."""
    if isinstance(goal, int):
        if not 0 <= goal < len(PAPER_GOALS):
            raise ValueError(f'goal index must be 0..{len(PAPER_GOALS) - 1} (got {goal})')
        target = PAPER_GOALS[goal]
    else:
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

    def frame_period(self, i: int) -> float:
        """Seconds between the frames of window i."""
        video, _ = self._indices(i)
        return self.frame_stride / video.fps
