"""Reading footage: video files, image folders and the ARM layout, for the replay and for training alike.

    root/<environment>/<trajectory_type>/<video>.(avi|mp4|…)    a video file, or
    root/<environment>/<trajectory_type>/<video>/*.(png|jpg|…)  a folder of frames (sorted by name)
    root/manifest.json                                          optional (prom_sim's datasets): fps, camera, poses

`load_dataset` decodes each video once to (T, C, H, W) uint8 at the model's size and caches it as .npz, keyed by
the file's path, size and mtime and the options. Sizes are (width, height), as OpenCV writes them.
"""
from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from prom_common.camera import CameraModel, rescale_pixels
from prom_common.errors import DatasetLayoutError, VideoDecodeError

VIDEO_SUFFIXES = ('.avi', '.mp4', '.mkv', '.mov', '.webm', '.m4v', '.mpg', '.mpeg', '.wmv', '.flv', '.ogv')
IMAGE_SUFFIXES = ('.png', '.jpg', '.jpeg', '.bmp', '.tif', '.tiff', '.pgm', '.ppm', '.webp')
BAG_SUFFIXES = ('.mcap', '.db3')
MANIFEST_NAME = 'manifest.json'
MANIFEST_FORMAT = 'prom-arm-manifest/2'   # what prom_sim writes: 1, plus moving-camera videos (`ego`, `crossers`)
MANIFEST_FORMATS = ('prom-arm-manifest/1', MANIFEST_FORMAT)   # what the readers accept
IMAGE_FOLDER_FPS = 30.0  # image folders carry no frame rate
CACHE_VERSION = 1  # bump when preprocessing changes, so old caches are not reused


def quiet_cv2() -> None:
    import cv2

    try:
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)
    except AttributeError:  # pragma: no cover - an OpenCV build without the logging module
        pass


# ---- files --------------------------------------------------------------------------------------------------------

def image_files(folder: Path) -> list[Path]:
    """The images of a folder, in name order."""
    return sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())


def is_frame_folder(path: Path) -> bool:
    return path.is_dir() and any(p.suffix.lower() in IMAGE_SUFFIXES for p in path.iterdir())


def read_image(path: Path) -> tuple[np.ndarray, str]:
    """An image file as it is stored: 8-bit grey → mono8, 16-bit grey → mono16, colour → bgr8 / bgra8."""
    import cv2

    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise VideoDecodeError(f'cannot decode image {path}: remove it from the folder or re-save it as PNG')
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[:, :, 0]
    if image.ndim == 2:
        encoding = {np.dtype('uint8'): 'mono8', np.dtype('uint16'): 'mono16'}.get(image.dtype)
    else:
        encoding = {3: 'bgr8', 4: 'bgra8'}.get(image.shape[2]) if image.dtype == np.uint8 else None
    if encoding is None:
        raise VideoDecodeError(f'image {path} has an unsupported pixel format ({image.dtype}, shape {image.shape})')
    return image, encoding


def probe_video(path: Path) -> tuple[np.ndarray, float]:
    """(first frame, container fps or 0) of a video file; VideoDecodeError when OpenCV cannot read a frame of it."""
    import cv2

    quiet_cv2()
    if not path.is_file():
        raise VideoDecodeError(f'video {path} does not exist: check the path')
    capture = cv2.VideoCapture(str(path))
    try:
        if not capture.isOpened():
            raise VideoDecodeError(f'OpenCV cannot open video {path} (unknown container or codec): convert it to '
                                   'FFV1 .avi or MJPG, or use an image folder')
        ok, first = capture.read()
        if not ok or first is None:
            raise VideoDecodeError(f'video {path} has no frames (empty or undecodable): remove or replace it')
        return first, float(capture.get(cv2.CAP_PROP_FPS) or 0.0)
    finally:
        capture.release()


def video_frames(path: Path) -> Iterator[np.ndarray]:
    """Every frame of a video file, (H, W, 3) BGR as OpenCV decodes it."""
    import cv2

    capture = cv2.VideoCapture(str(path))
    try:
        while True:
            ok, image = capture.read()
            if not ok or image is None:
                return
            yield image
    finally:
        capture.release()


# ---- the ARM layout -----------------------------------------------------------------------------------------------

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
                if (item.is_file() and item.suffix.lower() in VIDEO_SUFFIXES) or is_frame_folder(item):
                    found.append(item)
    if not found:
        raise DatasetLayoutError(
            f'no videos found in {root}: expected root/<environment>/<trajectory_type>/<video> with video files '
            f'({", ".join(VIDEO_SUFFIXES)}) or folders of images')
    return found


def read_manifest(root: Path) -> dict[str, dict[str, Any]]:
    """Manifest entries by relative path; {} when there is no manifest.json."""
    path = root / MANIFEST_NAME
    if not path.is_file():
        return {}
    try:
        manifest = json.loads(path.read_text())
        if manifest.get('format') not in MANIFEST_FORMATS:
            raise ValueError(f'format is {manifest.get("format")!r}, expected one of {", ".join(MANIFEST_FORMATS)}')
        return {str(v['path']): v for v in manifest['videos']}
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
        raise DatasetLayoutError(f'{path} is not a valid ARM manifest ({e}): fix or remove it') from None


def camera_to_manifest(camera: CameraModel, frame: str = 'observer base_link') -> dict[str, Any]:
    """A manifest's `camera` entry: CameraInfo's fields plus the mounting on the observer's (or ego's) base_link."""
    return {
        'width': camera.width,
        'height': camera.height,
        'K': [float(v) for v in camera.K],
        'D': [float(v) for v in camera.D],
        'distortion_model': camera.distortion_model,
        'frame_id': camera.frame_id,
        'hfov_deg': round(camera.hfov_deg, 9),
        'extrinsics': {
            'position': [float(v) for v in camera.position],
            'rpy': [0.0, camera.pitch, 0.0],
            'frame': frame,
        },
    }


def camera_from_manifest(camera: dict[str, Any]) -> CameraModel:
    """The camera of a manifest entry; ValueError (or KeyError, TypeError) when it is malformed."""
    k = tuple(float(v) for v in camera['K'])
    if len(k) != 9:
        raise ValueError('K must have 9 numbers')
    ext = camera.get('extrinsics', {})
    position = tuple(float(v) for v in ext.get('position', (0.0, 0.0, 0.0)))
    return CameraModel(int(camera['width']), int(camera['height']), k, tuple(float(v) for v in camera.get('D', ())),
                       str(camera.get('distortion_model', 'plumb_bob')), str(camera.get('frame_id', '')),
                       position, float(ext.get('rpy', (0.0, 0.0, 0.0))[1]))  # type: ignore[arg-type]


# ---- decoding for training ----------------------------------------------------------------------------------------

def _preprocess(bgr: np.ndarray, size: tuple[int, int], grey: bool) -> np.ndarray:
    """One BGR (or grey) frame -> (C, H, W) uint8 at `size` (width, height)."""
    import cv2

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
    import cv2

    frames: list[np.ndarray] = []
    original = (0, 0)
    fps = 0.0
    if path.is_dir():
        for image in image_files(path):
            bgr = cv2.imread(str(image), cv2.IMREAD_COLOR)
            if bgr is None:
                raise VideoDecodeError(f'OpenCV cannot read image {image}: replace or remove it')
            original = (bgr.shape[1], bgr.shape[0])
            frames.append(_preprocess(bgr, size, grey))
    else:
        _, fps = probe_video(path)
        for bgr in video_frames(path):
            original = (bgr.shape[1], bgr.shape[0])
            frames.append(_preprocess(bgr, size, grey))
    if not frames:
        raise VideoDecodeError(f'{path} has no frames OpenCV can decode (empty or corrupt): remove or replace it')
    return np.stack(frames), fps, original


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


def mover_pixels(meta: dict[str, Any], n_frames: int, size: tuple[int, int]) -> np.ndarray:
    """(T, 2) pixel of the mover's centre (ground point raised to half its height) in a frame resized to `size`,
    projected from the manifest's ground-truth poses through its camera; NaN when unknown or out of view. A moving
    camera's video (format 2, `ego` and `crossers`): the first crosser, seen from where the ego was at each frame."""
    out = np.full((n_frames, 2), np.nan)
    poses = meta.get('poses')
    camera = meta.get('camera')
    if 'ego' in meta and meta.get('crossers'):
        poses = ego_relative(meta['ego']['frames'], meta['crossers'][0]['poses'])
    if not poses or not camera:
        return out
    model = camera_from_manifest(camera)
    height = float(meta.get('mover', {}).get('height', 0.32))
    xy = np.asarray(poses, dtype=float)[:n_frames, 1:3]
    points = np.concatenate([xy, np.full((len(xy), 1), height / 2)], axis=1)
    px = model.project(points)
    out[:len(px)] = rescale_pixels(px, (model.width, model.height), size)
    return out


def ego_relative(ego_frames: list[list[float]], poses: list[list[float]]) -> list[list[float]]:
    """[t, x, y, yaw] world poses → the same in the ego's base_link at each frame (its true pose, columns 1–3)."""
    ego = np.asarray(ego_frames, dtype=float)[:, 1:4]
    world = np.asarray(poses, dtype=float)
    n = min(len(ego), len(world))
    c, s = np.cos(ego[:n, 2]), np.sin(ego[:n, 2])
    dx, dy = world[:n, 1] - ego[:n, 0], world[:n, 2] - ego[:n, 1]
    return np.column_stack([world[:n, 0], c * dx + s * dy, c * dy - s * dx, world[:n, 3] - ego[:n, 2]]).tolist()


def _cache_key(path: Path, size: tuple[int, int], grey: bool) -> str:
    files = image_files(path) if path.is_dir() else [path]
    stamp = [(p.name, p.stat().st_size, p.stat().st_mtime_ns) for p in files]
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
        fps = float(meta.get('fps') or fps or IMAGE_FOLDER_FPS)
        env, kind = rel.split('/')[:2]
        videos.append(Video(name=rel, environment=env, trajectory_type=kind, frames=frames, fps=fps, meta=meta,
                            mover_px=mover_pixels(meta, len(frames), size)))
    return videos


