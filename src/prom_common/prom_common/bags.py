"""rosbag2 of camera images, read and written with `rosbags` and the ROS 2 Jazzy type definitions, so stock `ros2 bag`
reads what is written here (metadata.yaml version 9 as rosbags' Writer writes it; mcap by default as in Jazzy, sqlite3
on request). The one bag reader of the stack: the replay plays it, training reads it (prom_common.footage).

A camera topic is sensor_msgs/Image (`<ns>/image_raw`) or sensor_msgs/CompressedImage as image_transport names it
(`<ns>/image_raw/compressed`, decoded by OpenCV: prom_common.image_encoding), with CameraInfo on `<ns>/camera_info`.
rosbags is imported only when a bag is opened.
"""
from __future__ import annotations

import shutil
import sqlite3
import struct
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from prom_common.camera import CameraModel
from prom_common.errors import FootageError, VideoDecodeError
from prom_common.image_encoding import decode, decode_compressed, encode, encode_compressed
from prom_common.stamps import ns_of, to_time

IMAGE_TYPE = 'sensor_msgs/msg/Image'
COMPRESSED_TYPE = 'sensor_msgs/msg/CompressedImage'
IMAGE_TYPES = (IMAGE_TYPE, COMPRESSED_TYPE)
CAMERA_INFO_TYPE = 'sensor_msgs/msg/CameraInfo'
STORAGES = ('mcap', 'sqlite3')
DEFAULT_FPS = 30.0   # a bag with a single frame has no period
# What a truncated or corrupt storage file raises inside rosbags, besides its own ReaderError.
_CORRUPT = (ValueError, KeyError, IndexError, EOFError, OSError, struct.error, sqlite3.Error, AssertionError)
_INFINITE = (9223372036, 854775807)   # how Jazzy writes an infinite QoS duration


@cache
def typestore() -> Any:
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_JAZZY)


def compressed_topic(image_topic: str) -> str:
    """`/camera/image_raw` → `/camera/image_raw/compressed`, as image_transport names its compressed transport."""
    return f'{image_topic}/compressed'


def camera_info_topic(image_topic: str) -> str:
    """`/camera/image_raw` (or its `/compressed`) → `/camera/camera_info`, as image_transport pairs them."""
    base = image_topic.removesuffix('/compressed')
    return f'{base.rsplit("/", 1)[0]}/camera_info'


def _camera_from_info(msg: Any) -> CameraModel:
    return CameraModel(int(msg.width), int(msg.height), tuple(float(v) for v in msg.k),
                       tuple(float(v) for v in msg.d), str(msg.distortion_model), str(msg.header.frame_id))


@dataclass(frozen=True)
class BagImage:
    """One image message of a bag, decoded."""

    image: np.ndarray               # (H, W) or (H, W, C) in the encoding's dtype
    encoding: str
    log_time_ns: int                # when the recorder received it (what `ros2 bag play` paces by)
    stamp_ns: int                   # header.stamp
    frame_id: str
    compressed: tuple[str, bytes] | None = None    # (format, data) as recorded, for CompressedImage topics


class BagImages:
    """The images of one topic of a rosbag2 (a bag folder, or a single .mcap / .db3 file), raw or compressed.

    The bag's index is read once on opening, so a corrupt bag fails then, not half-way through. An MCAP bag cut off
    mid-write (no summary: rosbags cannot open it) is read up to the damage instead, and `warning` says so. `fps` is
    1 / the median period of the receive times.
    """

    def __init__(self, path: Path, topic: str = '') -> None:
        from rosbags.rosbag2 import Reader

        self.path = path
        self.warning = ''
        self._salvaged: list[tuple[str, str, int, bytes]] | None = None
        try:
            with Reader(path) as reader:
                images = [c for c in reader.connections if c.msgtype in IMAGE_TYPES]
                self.topic = _pick_topic(path, sorted({c.topic for c in images}), topic)
                self._connections = [c for c in images if c.topic == self.topic]
                info = [c for c in reader.connections
                        if c.msgtype == CAMERA_INFO_TYPE and c.topic == camera_info_topic(self.topic)]
                self.compressed = any(c.msgtype == COMPRESSED_TYPE for c in self._connections)
                self.timestamps = [t for _, t, _ in reader.messages(connections=self._connections)]
                expected = sum(c.msgcount for c in self._connections)
                if expected and len(self.timestamps) != expected:
                    raise VideoDecodeError(f"bag {path} is truncated or corrupt: {len(self.timestamps)} of the "
                                           f"{expected} messages on '{self.topic}' its index lists can be read: "
                                           're-record or re-convert it')
                self.camera: CameraModel | None = None
                for connection, _, raw in reader.messages(connections=info) if info else ():   # () would be all
                    self.camera = _camera_from_info(typestore().deserialize_cdr(raw, connection.msgtype))
                    break
        except FootageError:
            raise
        except FileNotFoundError:
            raise FootageError(f'bag {path} does not exist (or lacks metadata.yaml): check the path') from None
        except Exception as e:  # noqa: BLE001 - rosbags and its storage libraries raise many kinds on a broken bag
            if not self._salvage(topic):
                raise VideoDecodeError(f'bag {path} is truncated or corrupt ({type(e).__name__}: {e}): '
                                       're-record or re-convert it') from None
        if not self.timestamps:
            raise FootageError(f"bag {path} has no messages on '{self.topic}': nothing to read")
        self.t0 = self.timestamps[0]
        periods = sorted(b - a for a, b in zip(self.timestamps, self.timestamps[1:], strict=False) if b > a)
        median = periods[len(periods) // 2] / 1e9 if periods else 0.0
        self.fps = 1.0 / median if median > 0 else DEFAULT_FPS

    def __len__(self) -> int:
        return len(self.timestamps)

    def _salvage(self, topic: str) -> bool:
        """Read an MCAP cut off mid-write up to the damage; False if nothing of the topic can be read that way."""
        from prom_common.mcap_salvage import salvage

        files = sorted(self.path.glob('*.mcap')) if self.path.is_dir() else [self.path]
        salvaged = [salvage(f) for f in files if f.suffix == '.mcap']
        if all(s.complete for s in salvaged):   # the data is whole: what is broken is something else
            return False
        messages = [m for s in salvaged for m in s.messages]
        names = sorted({t for t, kind, _, _ in messages if kind in IMAGE_TYPES})
        if not names:
            return False
        self.topic = _pick_topic(self.path, names, topic)
        self._salvaged = [m for m in messages if m[0] == self.topic and m[1] in IMAGE_TYPES]
        self.compressed = any(m[1] == COMPRESSED_TYPE for m in self._salvaged)
        self.timestamps = [t for _, _, t, _ in self._salvaged]
        info = [m for m in messages if m[0] == camera_info_topic(self.topic) and m[1] == CAMERA_INFO_TYPE]
        self.camera = _camera_from_info(typestore().deserialize_cdr(info[0][3], CAMERA_INFO_TYPE)) if info else None
        self.warning = (f'bag {self.path} is truncated (cut off mid-write?): reading the {len(self.timestamps)} '
                        f"frame(s) on '{self.topic}' before the damage")
        return True

    def _messages(self) -> Iterator[tuple[str, int, bytes]]:
        """(message type, receive time, CDR) of the topic's images, in order."""
        if self._salvaged is not None:
            yield from ((kind, t, raw) for _, kind, t, raw in self._salvaged)
            return
        from rosbags.rosbag2 import Reader

        with Reader(self.path) as reader:
            for connection, timestamp, raw in reader.messages(connections=self._connections):
                yield connection.msgtype, timestamp, raw

    def images(self) -> Iterator[BagImage]:
        """Every image of the topic, in order, decoded (compressed ones by OpenCV); VideoDecodeError on a message
        that is not an image."""
        store = typestore()
        try:
            for msgtype, timestamp, raw in self._messages():
                msg = store.deserialize_cdr(raw, msgtype)
                compressed = None
                if msgtype == COMPRESSED_TYPE:
                    data = bytes(msg.data)
                    image, encoding = decode_compressed(msg.format, data)
                    compressed = (str(msg.format), data)
                else:
                    image = decode(msg.data, msg.width, msg.height, msg.step, msg.encoding, bool(msg.is_bigendian))
                    encoding = msg.encoding
                yield BagImage(image, encoding, timestamp, ns_of(msg.header.stamp), str(msg.header.frame_id),
                               compressed)
        except ValueError as e:
            raise VideoDecodeError(f"bag {self.path}: a message on '{self.topic}' is not a valid image ({e})") from None
        except _CORRUPT as e:
            raise VideoDecodeError(f'bag {self.path} became unreadable while reading it ({type(e).__name__}: '
                                   f'{e})') from None


def _pick_topic(path: Path, names: list[str], topic: str) -> str:
    """The image topic to read: `topic` (or, as image_transport would, `topic`/compressed) if the bag has it, else
    the bag's only one; FootageError otherwise."""
    if topic:
        for name in (topic, compressed_topic(topic)):
            if name in names:
                return name
        raise FootageError(f"bag {path} has no sensor_msgs/Image topic '{topic}' (nor a CompressedImage one; its "
                           f"image topics: {', '.join(names) or 'none'}): set the topic parameter (--topic on the "
                           'command line)')
    if len(names) != 1:
        raise FootageError(f"bag {path} has {len(names)} image topics ({', '.join(names)}): set the topic "
                           'parameter (--topic on the command line) to one of them' if names else
                           f'bag {path} has no sensor_msgs/Image topic (raw or compressed): nothing to read')
    return names[0]


# ---- writing ------------------------------------------------------------------------------------------------------

def _qos() -> Any:
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime

    infinite = QosTime(*_INFINITE)
    return Qos(QosHistory.KEEP_LAST, 10, QosReliability.RELIABLE, QosDurability.VOLATILE, infinite, infinite,
               QosLiveliness.AUTOMATIC, infinite, False)


def _header(stamp_ns: int, frame_id: str) -> Any:
    types = typestore().types
    return types['std_msgs/msg/Header'](stamp=to_time(stamp_ns, types['builtin_interfaces/msg/Time']),
                                        frame_id=frame_id)


def image_message(image: np.ndarray, encoding: str, stamp_ns: int, frame_id: str) -> Any:
    """A rosbags sensor_msgs/Image."""
    data, step = encode(image)
    return typestore().types[IMAGE_TYPE](
        header=_header(stamp_ns, frame_id), height=int(image.shape[0]), width=int(image.shape[1]), encoding=encoding,
        is_bigendian=0, step=step, data=np.frombuffer(data, dtype=np.uint8))


def compressed_message(image: np.ndarray, encoding: str, stamp_ns: int, frame_id: str, compression: str) -> Any:
    """A rosbags sensor_msgs/CompressedImage, compressed as image_transport's compressed publisher does."""
    try:
        format, data = encode_compressed(image, encoding, compression)
    except ValueError as e:
        raise FootageError(f'cannot write a compressed image: {e}') from None
    return typestore().types[COMPRESSED_TYPE](header=_header(stamp_ns, frame_id), format=format,
                                              data=np.frombuffer(data, dtype=np.uint8))


def camera_info_message(camera: CameraModel, stamp_ns: int, frame_id: str) -> Any:
    types = typestore().types
    identity = np.eye(3).reshape(9)
    roi = types['sensor_msgs/msg/RegionOfInterest'](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False)
    return types[CAMERA_INFO_TYPE](header=_header(stamp_ns, frame_id), height=camera.height, width=camera.width,
                                   distortion_model=camera.distortion_model, d=np.array(camera.D, dtype=np.float64),
                                   k=np.array(camera.K, dtype=np.float64), r=identity,
                                   p=np.array(camera.projection(), dtype=np.float64), binning_x=0, binning_y=0,
                                   roi=roi)


def write_bag(images: Iterable[tuple[np.ndarray, str, int]], out: Path, *, storage: str = 'mcap',
              topic: str = '/camera/image_raw', frame_id: str = 'camera_optical_frame',
              camera: CameraModel | None = None, compression: str = '') -> int:
    """Write (image, encoding, stamp_ns) as a rosbag2 at `out` (which must not exist), each received at its stamp,
    the way a camera driver records: an Image on `topic` — or with `compression` ('jpeg', 'png') a CompressedImage
    on `topic`/compressed — and a CameraInfo with the same stamp on `<ns>/camera_info` (uncalibrated, K = 0, when
    `camera` is None). Returns the images written; a failed write leaves nothing behind."""
    from rosbags.rosbag2 import StoragePlugin, Writer, WriterError

    if storage not in STORAGES:
        raise FootageError(f"unknown bag storage '{storage}' (use one of {', '.join(STORAGES)})")
    if out.exists():
        raise FootageError(f'{out} exists already: choose a new output path or remove it')
    store = typestore()
    kind, image_topic = (COMPRESSED_TYPE, compressed_topic(topic)) if compression else (IMAGE_TYPE, topic)
    count = 0
    writer = Writer(out, version=9, storage_plugin=StoragePlugin[storage.upper()])
    try:
        writer.open()
        connection = writer.add_connection(image_topic, kind, typestore=store, offered_qos_profiles=[_qos()])
        infos = writer.add_connection(camera_info_topic(topic), CAMERA_INFO_TYPE, typestore=store,
                                      offered_qos_profiles=[_qos()])
        for image, encoding, stamp in images:
            msg = compressed_message(image, encoding, stamp, frame_id, compression) if compression else \
                image_message(image, encoding, stamp, frame_id)
            model = camera or CameraModel(int(image.shape[1]), int(image.shape[0]))
            writer.write(connection, stamp, store.serialize_cdr(msg, kind))
            writer.write(infos, stamp, store.serialize_cdr(camera_info_message(model, stamp, frame_id),
                                                           CAMERA_INFO_TYPE))
            count += 1
        writer.close()
    except WriterError as e:
        writer.abort()
        shutil.rmtree(out, ignore_errors=True)
        raise FootageError(f'cannot write bag {out}: {e}') from None
    except BaseException:
        writer.abort()
        shutil.rmtree(out, ignore_errors=True)   # no half-written bag left behind
        raise
    return count
