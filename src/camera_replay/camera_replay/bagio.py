"""rosbag2 as a frame source and as what `convert` writes: the replay's frames over prom_common.bags, the stack's one
rosbag2 reader and writer (Jazzy type definitions, raw or compressed images, CameraInfo beside them)."""
from __future__ import annotations

from collections.abc import Iterable, Iterator
from pathlib import Path

from prom_common.bags import STORAGES, BagImages, typestore
from prom_common.bags import write_bag as _write_bag
from prom_common.camera import CameraModel
from prom_common.errors import FootageError

from camera_replay.errors import BagError, ConvertError
from camera_replay.frames import Frame

__all__ = ['STORAGES', 'BagSource', 'typestore', 'write_bag']


class BagSource:
    """The images of one topic of a rosbag2 (Image, or CompressedImage decoded, the compressed bytes kept with each
    frame), timed by their receive times, with the recorded header stamps and frame_id."""

    def __init__(self, path: Path, topic: str = '', fps: float | None = None) -> None:
        try:
            self.bag = BagImages(path, topic)
        except FootageError as e:
            raise BagError(str(e)) from None
        self.path, self.topic, self.camera, self.warning = path, self.bag.topic, self.bag.camera, self.bag.warning
        self.timestamps, self.t0 = self.bag.timestamps, self.bag.t0
        self.compressed = self.bag.compressed   # frames carry the recorded CompressedImage bytes
        self.fps = fps or self.bag.fps
        self.description = f"bag {path} ('{self.topic}', {len(self.timestamps)} frames, ~{self.fps:.3g} fps)"

    def frames(self) -> Iterator[Frame]:
        try:
            for index, item in enumerate(self.bag.images()):
                yield Frame(item.image, item.encoding, (item.log_time_ns - self.t0) / 1e9, self.topic, index,
                            item.stamp_ns, item.frame_id, item.compressed)
        except FootageError as e:
            raise BagError(str(e)) from None


def write_bag(frames: Iterable[Frame], out: Path, *, storage: str = 'mcap', topic: str = '/camera/image_raw',
              start_ns: int = 0, frame_id: str = 'camera_optical_frame', camera: CameraModel | None = None,
              compression: str = '') -> int:
    """Write frames as a rosbag2 at `out` (which must not exist); frame i is stamped start_ns + its media time.
    `compression` ('jpeg', 'png'): CompressedImage on `topic`/compressed. Returns the frames written."""
    images = ((f.image, f.encoding, start_ns + round(f.media_time * 1e9)) for f in frames)
    try:
        return _write_bag(images, out, storage=storage, topic=topic, frame_id=frame_id, camera=camera,
                          compression=compression)
    except FootageError as e:
        raise ConvertError(str(e)) from None
