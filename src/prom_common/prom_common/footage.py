"""Reading footage, for the replay and for training alike: video files, image folders (a folder of images is one
video, in name order), rosbag2 (an image topic, raw or compressed: prom_common.bags), and folders holding any of
these at any depth. Among such folders, the ARM layout:

    root/<environment>/<trajectory_type>/<video>    a video file, a folder of frames, or a bag
    root/manifest.json                              optional (prom_sim's datasets): fps, camera, poses

A folder is read as the ARM layout when it has a manifest.json or all its footage is three levels down; a video's
environment and trajectory type then come from its path. Other footage has environment = the folder it is in and
trajectory type 'footage'.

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
from prom_common.image_encoding import as_bgr8

VIDEO_SUFFIXES = ('.avi', '.mp4', '.mkv', '.mov', '.webm', '.m4v', '.mpg', '.mpeg', '.wmv', '.flv', '.ogv')
IMAGE_SUFFIXES = ('.png', '.jpg', '.jpeg', '.bmp', '.tif', '.tiff', '.pgm', '.ppm', '.webp')
BAG_SUFFIXES = ('.mcap', '.db3')
MANIFEST_NAME = 'manifest.json'
MANIFEST_FORMAT = 'prom-arm-manifest/2'   # what prom_sim writes: 1, plus moving-camera videos (`ego`, `crossers`)
MANIFEST_FORMATS = ('prom-arm-manifest/1', MANIFEST_FORMAT)   # what the readers accept
IMAGE_FOLDER_FPS = 30.0  # image folders carry no frame rate
FOOTAGE_TYPE = 'footage'   # trajectory_type of footage outside the ARM layout
CACHE_VERSION = 2  # bump when preprocessing changes, so old caches are not reused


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


def is_bag(path: Path) -> bool:
    """A rosbag2: a folder with metadata.yaml, or a single .mcap / .db3 file."""
    return (path / 'metadata.yaml').is_file() if path.is_dir() else path.suffix.lower() in BAG_SUFFIXES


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


# ---- finding footage ----------------------------------------------------------------------------------------------

def _skipped(path: Path) -> bool:
    return path.name.startswith('.') or '.partial' in path.name


def find_videos(root: Path) -> list[Path]:
    """Every video under `root`, sorted: video files, bags (folders or files) and folders of images, at any depth
    (a bag or an image folder is one video: nothing inside it is looked at); `root` itself when it is one."""
    if not root.exists():
        raise DatasetLayoutError(f'{root} is not a folder, video or bag (it does not exist): check the path')
    found = [root] if root.is_file() else _walk(root)
    if not found:
        raise DatasetLayoutError(
            f'no videos found in {root}: expected video files ({", ".join(VIDEO_SUFFIXES)}), folders of images, '
            f'or rosbag2 bags ({", ".join(BAG_SUFFIXES)}, or folders with metadata.yaml) at any depth, such as the '
            'ARM layout root/<environment>/<trajectory_type>/<video>')
    return found


def _walk(path: Path) -> list[Path]:
    if path.is_file():
        return [path] if path.suffix.lower() in VIDEO_SUFFIXES + BAG_SUFFIXES else []
    if is_bag(path) or is_frame_folder(path):
        return [path]
    return [video for item in sorted(path.iterdir()) if not _skipped(item) for video in _walk(item)]


def is_arm_layout(root: Path, videos: list[Path]) -> bool:
    """Whether footage found under `root` is in the ARM layout: a manifest.json, or every video three levels down."""
    if not root.is_dir():
        return False
    return (root / MANIFEST_NAME).is_file() or bool(videos) and all(
        len(v.relative_to(root).parts) == 3 for v in videos)


def video_labels(root: Path, path: Path, arm: bool) -> tuple[str, str, str]:
    """(name, environment, trajectory_type) of a video found under `root`: its path relative to the root (its own
    name when it is the root); the ARM layout's <environment>/<trajectory_type>, else its folder's name and
    'footage'."""
    name = path.relative_to(root).as_posix() if path != root else path.name
    parts = name.split('/')
    if arm and len(parts) >= 3:
        return name, parts[0], parts[1]
    return name, path.resolve().parent.name, FOOTAGE_TYPE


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


def read_frames(path: Path, size: tuple[int, int], grey: bool, topic: str = '',
                ) -> tuple[np.ndarray, float, tuple[int, int]]:
    """Decode a video file, frame folder or bag (its image topic `topic`, '' = its only one): frames (T, C, H, W)
    uint8, fps (0 if unknown), original (width, height). A bag's frames are put on a steady grid at its fps (the
    median period of its receive times): each tick takes the nearest frame, so a dropped frame is filled by a
    neighbour and the frames keep their times."""
    if is_bag(path):
        return _read_bag(path, size, grey, topic)
    frames: list[np.ndarray] = []
    original = (0, 0)
    fps = 0.0
    if path.is_dir():
        for file in image_files(path):
            image, encoding = read_image(file)
            original = (image.shape[1], image.shape[0])
            frames.append(_preprocess(_bgr8(image, encoding, file), size, grey))
    else:
        _, fps = probe_video(path)
        for bgr in video_frames(path):
            original = (bgr.shape[1], bgr.shape[0])
            frames.append(_preprocess(bgr, size, grey))
    if not frames:
        raise VideoDecodeError(f'{path} has no frames OpenCV can decode (empty or corrupt): remove or replace it')
    return np.stack(frames), fps, original


def _bgr8(image: np.ndarray, encoding: str, where: Path) -> np.ndarray:
    try:
        return as_bgr8(image, encoding)
    except ValueError as e:
        raise VideoDecodeError(f'{where}: {e}') from None


def _read_bag(path: Path, size: tuple[int, int], grey: bool, topic: str,
              ) -> tuple[np.ndarray, float, tuple[int, int]]:
    from prom_common.bags import BagImages

    bag = BagImages(path, topic)
    frames, times, original = [], [], (0, 0)
    for item in bag.images():
        frames.append(_preprocess(_bgr8(item.image, item.encoding, path), size, grey))
        times.append(item.log_time_ns)
        original = (int(item.image.shape[1]), int(item.image.shape[0]))
    return np.stack(frames)[nearest_on_grid(times, bag.fps)], bag.fps, original


def nearest_on_grid(times_ns: list[int], fps: float) -> np.ndarray:
    """For each tick t0 + k / fps up to the last time, the index of the nearest of `times_ns` (sorted)."""
    t = (np.asarray(times_ns, dtype=np.int64) - times_ns[0]) / 1e9
    if len(t) < 2:
        return np.zeros(len(t), dtype=np.int64)
    ticks = np.arange(int(round(t[-1] * fps)) + 1) / fps
    right = np.clip(np.searchsorted(t, ticks), 1, len(t) - 1)
    left = right - 1
    return np.where(ticks - t[left] <= t[right] - ticks, left, right)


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


def _cache_key(path: Path, size: tuple[int, int], grey: bool, topic: str) -> str:
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.is_file()) if is_bag(path) else image_files(path)
    else:
        files = [path]
    stamp = [(p.name, p.stat().st_size, p.stat().st_mtime_ns) for p in files]
    text = json.dumps([CACHE_VERSION, str(path.resolve()), stamp, list(size), grey, topic])
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _load_cached(path: Path, size: tuple[int, int], grey: bool, cache_dir: Path | None, topic: str = '',
                 ) -> tuple[np.ndarray, float, tuple[int, int]]:
    cache_file = cache_dir / f'{_cache_key(path, size, grey, topic)}.npz' if cache_dir is not None else None
    if cache_file is not None and cache_file.is_file():
        try:
            with np.load(cache_file) as z:
                return z['frames'], float(z['fps']), (int(z['original'][0]), int(z['original'][1]))
        except (OSError, ValueError, KeyError):
            pass  # a broken cache entry is rebuilt below
    frames, fps, original = read_frames(path, size, grey, topic=topic)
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
                 cache_dir: str | os.PathLike[str] | None = None, use_cache: bool = True, topic: str = '',
                 ) -> list[Video]:
    """Every video at `root` — a folder of footage at any depth (the ARM layout among them), or one video file,
    image folder or bag — preprocessed to `size` (width, height), grey or RGB. `topic`: the image topic of the bags
    ('' = each bag's only one). The cache goes to `cache_dir`, by default `.cache` in the folder (beside a single
    video)."""
    root = Path(root)
    paths = find_videos(root)
    arm = is_arm_layout(root, paths)
    manifest = read_manifest(root) if arm else {}
    folder = root.parent if paths == [root] else root
    cache = (Path(cache_dir) if cache_dir is not None else folder / '.cache') if use_cache else None
    size = (int(size[0]), int(size[1]))
    videos = []
    for path in paths:
        name, env, kind = video_labels(root, path, arm)
        meta = manifest.get(name, {})
        frames, fps, _ = _load_cached(path, size, grey, cache, topic if is_bag(path) else '')
        fps = float(meta.get('fps') or fps or IMAGE_FOLDER_FPS)
        videos.append(Video(name=name, environment=env, trajectory_type=kind, frames=frames, fps=fps, meta=meta,
                            mover_px=mover_pixels(meta, len(frames), size)))
    return videos
