"""Where frames come from: each kind of footage is a `FrameSource`, chosen by name from `SOURCES`.

A source yields its frames from the start each time `frames()` is called (a looped replay calls it again), each with
its media time: index / fps for videos and image folders, recorded time - first recorded time for bags. Opening a
source checks what can be checked up front (exists, decodes, has a first frame) so a bad source fails at start-up with
one clear `SourceError`, not half-way through a replay.
"""
from __future__ import annotations

import fnmatch
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
from prom_common.camera import CameraModel
from prom_common.errors import FootageError
from prom_common.footage import IMAGE_SUFFIXES, MANIFEST_NAME

from camera_replay.errors import SourceError
from camera_replay.frames import Frame
from prom_common import footage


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


class VideoSource:
    """A video file OpenCV can decode. OpenCV hands out 3-channel BGR, so frames are `bgr8`."""

    def __init__(self, path: Path, fps: float | None = None, camera: CameraModel | None = None,
                 clip: str = '') -> None:
        try:
            first, container_fps = footage.probe_video(path)
        except FootageError as e:
            raise SourceError(str(e)) from None
        self.path = path
        self.clip = clip or path.name
        self.fps = fps or container_fps
        if not self.fps > 0:
            raise SourceError(f'video {path} does not say its frame rate: set the fps parameter')
        self.camera = camera
        self.description = f'video {path} ({first.shape[1]}×{first.shape[0]} at {self.fps:g} fps)'

    def frames(self) -> Iterator[Frame]:
        for index, image in enumerate(footage.video_frames(self.path)):   # (H, W, 3) BGR
            yield Frame(image, 'bgr8', index / self.fps, self.clip, index=index)


def _read_image(path: Path) -> tuple[np.ndarray, str]:
    try:
        return footage.read_image(path)
    except FootageError as e:
        raise SourceError(str(e)) from None


class ImageFolderSource:
    """A folder of images played in name order; every image must have the size and encoding of the first."""

    def __init__(self, path: Path, fps: float | None = None, clip: str = '') -> None:
        if not path.is_dir():
            raise SourceError(f'image folder {path} does not exist: check the source path')
        self.files = footage.image_files(path)
        if not self.files:
            raise SourceError(f'folder {path} has no images ({", ".join(IMAGE_SUFFIXES)}): check the source path')
        first, encoding = _read_image(self.files[0])
        self.shape, self.encoding = first.shape, encoding
        self.path = path
        self.fps = fps or footage.IMAGE_FOLDER_FPS
        self.camera: CameraModel | None = None
        self.clip = clip
        self.description = (f'image folder {path} ({len(self.files)} {encoding} images, '
                            f'{first.shape[1]}×{first.shape[0]} at {self.fps:g} fps)')

    def frames(self) -> Iterator[Frame]:
        for index, file in enumerate(self.files):
            image, encoding = _read_image(file)
            if image.shape != self.shape or encoding != self.encoding:
                raise SourceError(f'image {file} is {encoding} {image.shape}, unlike the first image of the folder '
                                  f'({self.encoding} {self.shape}): a camera stream has one size and encoding')
            yield Frame(image, encoding, index / self.fps, self.clip or file.name, index=index)


@dataclass(frozen=True)
class ArmVideo:
    """One video of a folder of footage (the ARM layout, or any folder of videos and image folders)."""

    path: Path
    relative: str                      # its path in the folder ('<environment>/<trajectory_type>/<video>')
    fps: float | None = None
    camera: CameraModel | None = None


def arm_videos(root: Path, select: str = '') -> list[ArmVideo]:
    """The videos of a folder (files or frame folders, at any depth) in play order (sorted by relative path), those
    matching `select` only, with the fps and camera of their manifest entries."""
    try:
        paths = footage.find_videos(root)
        manifest = footage.read_manifest(root)
        videos = []
        for path in paths:
            relative = path.relative_to(root).as_posix()
            if footage.is_bag(path):
                raise SourceError(f'folder {root} holds the rosbag2 {relative}: play bags one at a time '
                                  f'(source:={path})')
            entry = manifest.get(relative, {})
            camera = entry.get('camera')
            try:
                model = footage.camera_from_manifest(camera) if isinstance(camera, dict) else None
            except (KeyError, TypeError, ValueError) as e:
                raise SourceError(f'manifest camera of {relative!r} is malformed ({e}): fix or remove '
                                  f'{MANIFEST_NAME}') from None
            videos.append(ArmVideo(path, relative, float(entry['fps']) if entry.get('fps') else None, model))
    except FootageError as e:
        raise SourceError(str(e)) from None
    chosen = [v for v in videos if not select or fnmatch.fnmatchcase(v.relative, select)]
    if not chosen:
        raise SourceError(f"ARM folder {root} has no videos matching select='{select}'")
    return chosen


class ArmFolderSource:
    """A folder of footage, the ARM layout or any other: its videos and image folders (all, or those `select`
    matches) played one after the other."""

    def __init__(self, path: Path, select: str = '', fps: float | None = None) -> None:
        if not path.is_dir():
            raise SourceError(f'ARM folder {path} does not exist: check the source path')
        self.videos = [_arm_video_source(v, fps) for v in arm_videos(path, select)]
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


def _arm_video_source(video: ArmVideo, fps: float | None) -> VideoSource | ImageFolderSource:
    if video.path.is_dir():
        source = ImageFolderSource(video.path, fps or video.fps, video.relative)
        source.camera = video.camera
        return source
    return VideoSource(video.path, fps or video.fps, video.camera, video.relative)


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
    """Which kind of source a path is: a bag (folder with metadata.yaml, .mcap, .db3), an ARM folder (manifest, or
    any folder holding videos or image folders at some depth), an image folder, or else a video file."""
    if not path.exists():
        raise SourceError(f'source {path} does not exist: check the source path')
    if footage.is_bag(path):
        return 'bag'
    if not path.is_dir():
        return 'video'
    if (path / MANIFEST_NAME).is_file():
        return 'arm'
    if footage.is_frame_folder(path):
        return 'images'
    try:
        footage.find_videos(path)
    except FootageError:
        raise SourceError(f'folder {path} has no images, no videos or image folders at any depth (such as the ARM '
                          'layout <environment>/<trajectory_type>/<video>) and no rosbag2 metadata.yaml: nothing to '
                          'play') from None
    return 'arm'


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
