"""A replay as the node runs it, without ROS: a ReplayConfig → the source, its pacing, and each frame as it goes out
(converted, resized) with the camera model that matches it."""
from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from prom_common.camera import CameraModel

from camera_replay.config import ReplayConfig
from camera_replay.errors import SourceError
from camera_replay.frames import Frame, convert_encoding, resize
from camera_replay.playback import Player, Timing
from camera_replay.sources import FrameSource, SourceOptions, open_source

DEFAULT_FRAME_ID = 'camera_optical_frame'


@dataclass(frozen=True)
class OutputFrame:
    image: np.ndarray        # (H, W) or (H, W, C), as published
    encoding: str
    frame_id: str
    camera: CameraModel      # at the output size
    compressed: tuple[str, bytes] | None = None    # (format, data) as recorded (CompressedImage bags), unconverted


class Replay:
    def __init__(self, config: ReplayConfig) -> None:
        self.config = config
        self.source: FrameSource = open_source(config.source, config.source_kind,
                                               SourceOptions(topic=config.topic, select=config.select),
                                               config.fps_override)
        self._cameras: dict[tuple[int, int, str], CameraModel] = {}

    def player(self, stamp_clock: Callable[[], int], stop: threading.Event | None = None) -> Player:
        c = self.config
        timing = Timing(rate=c.rate, fps=c.fps_override, loop=c.loop, start_offset=c.start_offset)
        return Player(self.source, timing, stamp_clock, stop=stop, prefetch=c.decode_ahead, prepare=self.output)

    @property
    def wall_period(self) -> float:
        """Seconds between two frames on the wall clock."""
        return 1.0 / ((self.config.fps_override or self.source.fps) * self.config.rate)

    def output(self, frame: Frame) -> OutputFrame:
        """The frame as it is published: encoding converted, resized, with its frame_id and camera model."""
        try:
            image, encoding = convert_encoding(frame.image, frame.encoding, self.config.encoding)
        except ValueError as e:
            raise SourceError(f'{frame.clip}: {e}: set encoding to passthrough') from None
        size = self._output_size(frame.width, frame.height)
        image = resize(image, *size)
        camera = self._camera(frame.width, frame.height, size, frame.clip)
        frame_id = self.config.frame_id or frame.frame_id or camera.frame_id or DEFAULT_FRAME_ID
        return OutputFrame(image, encoding, frame_id, camera, frame.compressed)

    def _output_size(self, width: int, height: int) -> tuple[int, int]:
        c = self.config
        if not c.width:
            return width, height
        return c.width, c.height or max(1, round(height * c.width / width))

    def _camera(self, width: int, height: int, size: tuple[int, int], clip: str) -> CameraModel:
        key = (width, height, clip)
        if key not in self._cameras:
            c = self.config
            if c.camera_k:
                model = CameraModel(width, height, tuple(c.camera_k), tuple(c.camera_d), c.distortion_model)
            elif self.source.camera is not None:
                model = self._source_camera(clip)
            else:
                model = CameraModel(width, height)
            if (model.width, model.height) != (width, height):
                model = model.scaled_to(width, height)   # intrinsics given for another size than the frames have
            self._cameras[key] = model.scaled_to(*size)
        return self._cameras[key]

    def _source_camera(self, clip: str) -> CameraModel:
        """The camera of the video a frame comes from (ARM folders: each video its own manifest entry)."""
        for video in getattr(self.source, 'videos', ()):
            if video.clip == clip and video.camera is not None:
                return video.camera
        assert self.source.camera is not None
        return self.source.camera
