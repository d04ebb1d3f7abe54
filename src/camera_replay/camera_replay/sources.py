"""Where frames come from: each kind of footage is a `FrameSource`, chosen by name from `SOURCES`.

A source yields its frames from the start each time `frames()` is called (a looped replay calls it again), each with
its media time: index / fps for videos and image folders, recorded time - first recorded time for bags. Opening a
source checks what can be checked up front (exists, decodes, has a first frame) so a bad source fails at start-up with
one clear `SourceError`, not half-way through a replay.
"""
from __future__ import annotations

import fnmatch
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from camera_replay.errors import SourceError
from camera_replay.frames import CameraModel, Frame

VIDEO_SUFFIXES = ('.avi', '.mp4', '.mkv', '.mov', '.webm', '.m4v', '.mpg', '.mpeg', '.wmv', '.flv', '.ogv')
IMAGE_SUFFIXES = ('.png', '.jpg', '.jpeg', '.bmp', '.tif', '.tiff', '.pgm', '.ppm', '.webp')
BAG_SUFFIXES = ('.mcap', '.db3')
MANIFEST_NAME = 'manifest.json'
MANIFEST_FORMAT = 'prom-arm-manifest/1'
IMAGE_FOLDER_FPS = 30.0   # image folders carry no frame rate; `fps` overrides it


@dataclass(frozen=True)
class SourceOptions:
    """What a source needs besides its path."""

    topic: str = ''        # bags: the sensor_msgs/Image topic to play ('' = the only one)
    select: str = ''       # ARM folders: fnmatch pattern on '<environment>/<trajectory_type>/<video>' ('' = all)


class FrameSource(Protocol):
    """A finite, replayable sequence of frames."""

    description: str
    fps: float                   # nominal frames per second (bags: from the median recorded period)
    camera: CameraModel | None   # intrinsics when the source knows them (ARM manifest, bag CameraInfo)

    def frames(self) -> Iterator[Frame]:
        """All frames, from the first, in order."""
        ...


def _quiet_cv2() -> None:
    import cv2

    try:
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)
    except AttributeError:  # pragma: no cover - an OpenCV build without the logging module
        pass


class VideoSource:
    """A video file OpenCV can decode. OpenCV hands out 3-channel BGR, so frames are `bgr8`."""

    def __init__(self, path: Path, fps: float | None = None, camera: CameraModel | None = None,
                 clip: str = '') -> None:
        import cv2

        _quiet_cv2()
        if not path.is_file():
            raise SourceError(f'video {path} does not exist: check the source path')
        capture = cv2.VideoCapture(str(path))
        try:
            if not capture.isOpened():
                raise SourceError(f'OpenCV cannot open video {path} (unknown container or codec): '
                                  'convert it to FFV1 .avi or MJPG, or use an image folder')
            ok, first = capture.read()
            if not ok or first is None:
                raise SourceError(f'video {path} has no frames (empty or undecodable)')
            container_fps = float(capture.get(cv2.CAP_PROP_FPS) or 0.0)
        finally:
            capture.release()
        self.path = path
        self.clip = clip or path.name
        self.fps = fps or container_fps
        if not self.fps > 0:
            raise SourceError(f'video {path} does not say its frame rate: set the fps parameter')
        self.camera = camera
        self.description = f'video {path} ({first.shape[1]}×{first.shape[0]} at {self.fps:g} fps)'

    def frames(self) -> Iterator[Frame]:
        import cv2

        capture = cv2.VideoCapture(str(self.path))
        try:
            index = 0
            while True:
                ok, image = capture.read()   # (H, W, 3) BGR
                if not ok or image is None:
                    return
                yield Frame(image, 'bgr8', index / self.fps, self.clip, index=index)
                index += 1
        finally:
            capture.release()


def _read_image(path: Path) -> tuple[np.ndarray, str]:
    """An image file as it is stored: 8-bit grey → mono8, 16-bit grey → mono16, colour → bgr8 / bgra8."""
    import cv2

    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise SourceError(f'cannot decode image {path}: remove it from the folder or re-save it as PNG')
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[:, :, 0]
    if image.ndim == 2:
        encoding = {np.dtype('uint8'): 'mono8', np.dtype('uint16'): 'mono16'}.get(image.dtype)
    else:
        encoding = {3: 'bgr8', 4: 'bgra8'}.get(image.shape[2]) if image.dtype == np.uint8 else None
    if encoding is None:
        raise SourceError(f'image {path} has an unsupported pixel format ({image.dtype}, shape {image.shape})')
    return image, encoding


class ImageFolderSource:
    """A folder of images played in name order; every image must have the size and encoding of the first."""

    def __init__(self, path: Path, fps: float | None = None) -> None:
        if not path.is_dir():
            raise SourceError(f'image folder {path} does not exist: check the source path')
        self.files = sorted(p for p in path.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())
        if not self.files:
            raise SourceError(f'folder {path} has no images ({", ".join(IMAGE_SUFFIXES)}): check the source path')
        first, encoding = _read_image(self.files[0])
        self.shape, self.encoding = first.shape, encoding
        self.path = path
        self.fps = fps or IMAGE_FOLDER_FPS
        self.camera: CameraModel | None = None
        self.description = (f'image folder {path} ({len(self.files)} {encoding} images, '
                            f'{first.shape[1]}×{first.shape[0]} at {self.fps:g} fps)')

    def frames(self) -> Iterator[Frame]:
        for index, file in enumerate(self.files):
            image, encoding = _read_image(file)
            if image.shape != self.shape or encoding != self.encoding:
                raise SourceError(f'image {file} is {encoding} {image.shape}, unlike the first image of the folder '
                                  f'({self.encoding} {self.shape}): a camera stream has one size and encoding')
            yield Frame(image, encoding, index / self.fps, file.name, index=index)


@dataclass(frozen=True)
class ArmVideo:
    """One video of an ARM-layout folder."""

    path: Path
    relative: str                      # '<environment>/<trajectory_type>/<video>'
    fps: float | None = None
    camera: CameraModel | None = None


def _camera_from_manifest(entry: dict) -> CameraModel | None:
    camera = entry.get('camera')
    if not isinstance(camera, dict):
        return None
    try:
        k = tuple(float(v) for v in camera['K'])
        if len(k) != 9:
            raise ValueError('K must have 9 numbers')
        return CameraModel(int(camera['width']), int(camera['height']), k,
                           tuple(float(v) for v in camera.get('D', ())),
                           str(camera.get('distortion_model', 'plumb_bob')), str(camera.get('frame_id', '')))
    except (KeyError, TypeError, ValueError) as e:
        raise SourceError(f"manifest camera of {entry.get('path')!r} is malformed ({e}): fix or remove "
                          f'{MANIFEST_NAME}') from None


def arm_videos(root: Path, select: str = '') -> list[ArmVideo]:
    """The videos of an ARM folder in play order (sorted by relative path), those matching `select` only."""
    manifest = root / MANIFEST_NAME
    videos: list[ArmVideo] = []
    if manifest.is_file():
        try:
            doc = json.loads(manifest.read_text())
            if doc.get('format') != MANIFEST_FORMAT:
                raise ValueError(f"format is {doc.get('format')!r}, expected {MANIFEST_FORMAT!r}")
            for entry in doc['videos']:
                fps = float(entry['fps']) if entry.get('fps') else None
                videos.append(ArmVideo(root / entry['path'], entry['path'], fps, _camera_from_manifest(entry)))
        except (OSError, ValueError, KeyError, TypeError, AttributeError) as e:
            raise SourceError(f'cannot read ARM manifest {manifest} ({e}): fix or remove it') from None
    else:
        videos = [ArmVideo(p, p.relative_to(root).as_posix()) for p in root.glob('*/*/*')
                  if p.suffix.lower() in VIDEO_SUFFIXES and p.is_file()]
    videos.sort(key=lambda v: v.relative)
    chosen = [v for v in videos if not select or fnmatch.fnmatchcase(v.relative, select)]
    if not chosen:
        what = f"matching select='{select}'" if select else 'in the <environment>/<trajectory_type>/<video> layout'
        raise SourceError(f'ARM folder {root} has no videos {what}')
    return chosen


class ArmFolderSource:
    """An ARM-layout folder: its videos (all, or those `select` matches) played one after the other."""

    def __init__(self, path: Path, select: str = '', fps: float | None = None) -> None:
        if not path.is_dir():
            raise SourceError(f'ARM folder {path} does not exist: check the source path')
        self.videos = [VideoSource(v.path, fps or v.fps, v.camera, v.relative) for v in arm_videos(path, select)]
        self.fps = self.videos[0].fps
        self.camera = self.videos[0].camera
        self.description = f'ARM folder {path} ({len(self.videos)} videos from {self.videos[0].clip})'

    def frames(self) -> Iterator[Frame]:
        """The videos back to back: media time runs on through them, one frame period between two videos."""
        offset, index = 0.0, 0
        for video in self.videos:
            last = -1.0 / video.fps
            for frame in video.frames():
                frame.media_time += offset
                frame.index = index
                last = frame.media_time
                index += 1
                yield frame
            offset = last + 1.0 / video.fps


def _bag_source(path: Path, options: SourceOptions, fps: float | None) -> FrameSource:
    from camera_replay.bagio import BagSource  # rosbags is imported only when a bag is played

    return BagSource(path, options.topic, fps)


SourceFactory = Callable[[Path, SourceOptions, 'float | None'], FrameSource]

SOURCES: dict[str, SourceFactory] = {
    'video': lambda path, options, fps: VideoSource(path, fps),
    'images': lambda path, options, fps: ImageFolderSource(path, fps),
    'arm': lambda path, options, fps: ArmFolderSource(path, options.select, fps),
    'bag': _bag_source,
}


def detect_kind(path: Path) -> str:
    """Which kind of source a path is: a bag (folder with metadata.yaml, .mcap, .db3), an ARM folder (manifest or
    <env>/<type>/<video>), an image folder, or else a video file."""
    if not path.exists():
        raise SourceError(f'source {path} does not exist: check the source path')
    if path.is_dir():
        if (path / 'metadata.yaml').is_file():
            return 'bag'
        if (path / MANIFEST_NAME).is_file():
            return 'arm'
        if any(p.suffix.lower() in IMAGE_SUFFIXES for p in path.iterdir()):
            return 'images'
        if any(p.suffix.lower() in VIDEO_SUFFIXES for p in path.glob('*/*/*')):
            return 'arm'
        raise SourceError(f'folder {path} has no images, no ARM videos (<environment>/<trajectory_type>/<video>) '
                          'and no rosbag2 metadata.yaml: nothing to play')
    if path.suffix.lower() in BAG_SUFFIXES:
        return 'bag'
    return 'video'


def open_source(path: str | Path, kind: str = 'auto', options: SourceOptions | None = None,
                fps: float | None = None) -> FrameSource:
    """The source at `path`, of the given kind ('auto' detects it); `fps` overrides its own frame rate."""
    if not str(path):
        raise SourceError('no source given: set the source parameter to a video, image folder, ARM folder or bag')
    path = Path(path).expanduser()
    kind = detect_kind(path) if kind == 'auto' else kind
    if kind not in SOURCES:
        raise SourceError(f"unknown source kind '{kind}' (known: auto, {', '.join(SOURCES)})")
    return SOURCES[kind](path, options or SourceOptions(), fps)
