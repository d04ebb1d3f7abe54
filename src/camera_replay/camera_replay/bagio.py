"""rosbag2 in and out with `rosbags` and the ROS 2 Jazzy type definitions, so stock `ros2 bag play` reads what is
written here (metadata.yaml version 9 as rosbags' Writer writes it; mcap by default as in Jazzy, sqlite3 on request).

Bags are written the way a camera driver records: sensor_msgs/Image on `<ns>/image_raw` and a CameraInfo with the same
stamp on `<ns>/camera_info` for every frame; the bag's receive time is the header stamp.
"""
from __future__ import annotations

import shutil
import sqlite3
import struct
from collections.abc import Iterable, Iterator
from functools import cache
from pathlib import Path
from typing import Any

from prom_common.camera import CameraModel
from prom_common.image_encoding import decode, encode
from prom_common.stamps import ns_of, to_time

from camera_replay.errors import BagError, ConvertError
from camera_replay.frames import Frame

IMAGE_TYPE = 'sensor_msgs/msg/Image'
CAMERA_INFO_TYPE = 'sensor_msgs/msg/CameraInfo'
STORAGES = ('mcap', 'sqlite3')
# What a truncated or corrupt storage file raises inside rosbags, besides its own ReaderError.
_CORRUPT = (ValueError, KeyError, IndexError, EOFError, OSError, struct.error, sqlite3.Error, AssertionError)
_INFINITE = (9223372036, 854775807)   # how Jazzy writes an infinite QoS duration


@cache
def typestore() -> Any:
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def camera_info_topic(image_topic: str) -> str:
    """`/camera/image_raw` → `/camera/camera_info`, as image_transport pairs them."""
    namespace = image_topic.rsplit('/', 1)[0]
    return f'{namespace}/camera_info'


def _camera_from_info(msg: Any) -> CameraModel:
    return CameraModel(int(msg.width), int(msg.height), tuple(float(v) for v in msg.k),
                       tuple(float(v) for v in msg.d), str(msg.distortion_model), str(msg.header.frame_id))


class BagSource:
    """The sensor_msgs/Image messages of one topic of a rosbag2 (a bag folder, or a single .mcap / .db3 file).

    The whole bag is read once on opening, so a corrupt bag fails at start-up, not mid-replay. An MCAP bag cut off
    mid-write (no summary: rosbags cannot open it) is read up to the damage instead, and `warning` says so.
    """

    def __init__(self, path: Path, topic: str = '', fps: float | None = None) -> None:
        from rosbags.rosbag2 import Reader

        self.path = path
        self.warning = ''
        self._salvaged: list[tuple[str, str, int, bytes]] | None = None
        try:
            with Reader(path) as reader:
                images = [c for c in reader.connections if c.msgtype == IMAGE_TYPE]
                self.topic = _pick_topic(path, sorted({c.topic for c in images}), topic)
                self._connections = [c for c in images if c.topic == self.topic]
                info = [c for c in reader.connections
                        if c.msgtype == CAMERA_INFO_TYPE and c.topic == camera_info_topic(self.topic)]
                self.timestamps = [t for _, t, _ in reader.messages(connections=self._connections)]
                expected = sum(c.msgcount for c in self._connections)
                if expected and len(self.timestamps) != expected:
                    raise BagError(f"bag {path} is truncated or corrupt: {len(self.timestamps)} of the {expected} "
                                   f"messages on '{self.topic}' its index lists can be read: re-record or "
                                   're-convert it')
                self.camera: CameraModel | None = None
                for connection, _, raw in reader.messages(connections=info):
                    self.camera = _camera_from_info(typestore().deserialize_cdr(raw, connection.msgtype))
                    break
        except BagError:
            raise
        except FileNotFoundError:
            raise BagError(f'bag {path} does not exist (or lacks metadata.yaml): check the source path') from None
        except Exception as e:  # noqa: BLE001 - rosbags and its storage libraries raise many kinds on a broken bag
            if not self._salvage(topic):
                raise BagError(f'bag {path} is truncated or corrupt ({type(e).__name__}: {e}): '
                               're-record or re-convert it') from None
        if not self.timestamps:
            raise BagError(f"bag {path} has no messages on '{self.topic}': nothing to play")
        self.t0 = self.timestamps[0]
        periods = sorted(b - a for a, b in zip(self.timestamps, self.timestamps[1:], strict=False) if b > a)
        median = periods[len(periods) // 2] / 1e9 if periods else 0.0
        self.fps = fps or (1.0 / median if median > 0 else 30.0)
        self.description = f"bag {path} ('{self.topic}', {len(self.timestamps)} frames, ~{self.fps:.3g} fps)"

    def _salvage(self, topic: str) -> bool:
        """Read an MCAP cut off mid-write up to the damage; False if nothing of the topic can be read that way."""
        from camera_replay.mcap_salvage import salvage

        files = sorted(self.path.glob('*.mcap')) if self.path.is_dir() else [self.path]
        salvaged = [salvage(f) for f in files if f.suffix == '.mcap']
        if all(s.complete for s in salvaged):   # the data is whole: what is broken is something else
            return False
        messages = [m for s in salvaged for m in s.messages]
        names = sorted({t for t, kind, _, _ in messages if kind == IMAGE_TYPE})
        if not names:
            return False
        self.topic = _pick_topic(self.path, names, topic)
        self._salvaged = [m for m in messages if m[0] == self.topic and m[1] == IMAGE_TYPE]
        self.timestamps = [t for _, _, t, _ in self._salvaged]
        info = [m for m in messages if m[0] == camera_info_topic(self.topic) and m[1] == CAMERA_INFO_TYPE]
        self.camera = _camera_from_info(typestore().deserialize_cdr(info[0][3], CAMERA_INFO_TYPE)) if info else None
        self.warning = (f'bag {self.path} is truncated (cut off mid-write?): playing the {len(self.timestamps)} '
                        f"frame(s) on '{self.topic}' before the damage")
        return True

    def _messages(self) -> Iterator[tuple[str, int, bytes]]:
        """(message type, log time, CDR) of the topic's images, in order."""
        if self._salvaged is not None:
            yield from ((kind, t, raw) for _, kind, t, raw in self._salvaged)
            return
        from rosbags.rosbag2 import Reader

        with Reader(self.path) as reader:
            for connection, timestamp, raw in reader.messages(connections=self._connections):
                yield connection.msgtype, timestamp, raw

    def frames(self) -> Iterator[Frame]:
        store = typestore()
        try:
            for index, (msgtype, timestamp, raw) in enumerate(self._messages()):
                msg = store.deserialize_cdr(raw, msgtype)
                image = decode(msg.data, msg.width, msg.height, msg.step, msg.encoding, bool(msg.is_bigendian))
                stamp = ns_of(msg.header.stamp)
                yield Frame(image, msg.encoding, (timestamp - self.t0) / 1e9, self.topic, index, stamp,
                            msg.header.frame_id)
        except ValueError as e:
            raise BagError(f"bag {self.path}: a message on '{self.topic}' is not a valid image ({e})") from None
        except _CORRUPT as e:
            raise BagError(f'bag {self.path} became unreadable while playing ({type(e).__name__}: {e})') from None


def _pick_topic(path: Path, names: list[str], topic: str) -> str:
    """The image topic to play: `topic` if the bag has it, else the bag's only one; BagError otherwise."""
    if topic:
        if topic not in names:
            raise BagError(f"bag {path} has no sensor_msgs/Image topic '{topic}' "
                           f"(its image topics: {', '.join(names) or 'none'}): set the topic parameter")
        return topic
    if len(names) != 1:
        raise BagError(f"bag {path} has {len(names)} image topics ({', '.join(names) or 'none'}): "
                       'set the topic parameter to one of them' if names else
                       f'bag {path} has no sensor_msgs/Image topic: nothing to play')
    return names[0]


def _qos() -> Any:
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime

    infinite = QosTime(*_INFINITE)
    return Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.VOLATILE, infinite, infinite,
               QosLiveliness.AUTOMATIC, infinite, False)


def image_message(frame: Frame, stamp_ns: int, frame_id: str) -> Any:
    """A rosbags sensor_msgs/Image for a frame."""
    import numpy as np

    types = typestore().types
    data, step = encode(frame.image)
    header = types['std_msgs/msg/Header'](stamp=_time(stamp_ns), frame_id=frame_id)
    return types[IMAGE_TYPE](header=header, height=frame.height, width=frame.width, encoding=frame.encoding,
                             is_bigendian=0, step=step, data=np.frombuffer(data, dtype=np.uint8))


def camera_info_message(camera: CameraModel, stamp_ns: int, frame_id: str) -> Any:
    import numpy as np

    types = typestore().types
    header = types['std_msgs/msg/Header'](stamp=_time(stamp_ns), frame_id=frame_id)
    identity = np.eye(3).reshape(9)
    roi = types['sensor_msgs/msg/RegionOfInterest'](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False)
    return types[CAMERA_INFO_TYPE](header=header, height=camera.height, width=camera.width,
                                   distortion_model=camera.distortion_model, d=np.array(camera.D, dtype=np.float64),
                                   k=np.array(camera.K, dtype=np.float64), r=identity,
                                   p=np.array(camera.projection(), dtype=np.float64), binning_x=0, binning_y=0,
                                   roi=roi)


def _time(stamp_ns: int) -> Any:
    return to_time(stamp_ns, typestore().types['builtin_interfaces/msg/Time'])


def write_bag(frames: Iterable[Frame], out: Path, *, storage: str = 'mcap', topic: str = '/camera/image_raw',
              start_ns: int = 0, frame_id: str = 'camera_optical_frame', camera: CameraModel | None = None) -> int:
    """Write frames as a rosbag2 at `out` (which must not exist); frame i is stamped start_ns + its media time.
    CameraInfo goes with every frame (uncalibrated, K = 0, when `camera` is None). Returns the frames written."""
    from rosbags.rosbag2 import StoragePlugin, Writer, WriterError

    if storage not in STORAGES:
        raise ConvertError(f"unknown bag storage '{storage}' (use one of {', '.join(STORAGES)})")
    if out.exists():
        raise ConvertError(f'{out} exists already: choose a new output path or remove it')
    store = typestore()
    count = 0
    writer = Writer(out, version=9, storage_plugin=StoragePlugin[storage.upper()])
    try:
        writer.open()
        images = writer.add_connection(topic, IMAGE_TYPE, typestore=store, offered_qos_profiles=[_qos()])
        infos = writer.add_connection(camera_info_topic(topic), CAMERA_INFO_TYPE, typestore=store,
                                      offered_qos_profiles=[_qos()])
        for frame in frames:
            stamp = start_ns + round(frame.media_time * 1e9)
            model = camera or CameraModel(frame.width, frame.height)
            writer.write(images, stamp, store.serialize_cdr(image_message(frame, stamp, frame_id), IMAGE_TYPE))
            writer.write(infos, stamp, store.serialize_cdr(camera_info_message(model, stamp, frame_id),
                                                           CAMERA_INFO_TYPE))
            count += 1
        writer.close()
    except WriterError as e:
        writer.abort()
        shutil.rmtree(out, ignore_errors=True)
        raise ConvertError(f'cannot write bag {out}: {e}') from None
    except BaseException:
        writer.abort()
        shutil.rmtree(out, ignore_errors=True)   # no half-written bag left behind
        raise
    return count
