"""From camera images to model windows, in plain Python (no rclpy): decoding and checking each image, converting it
to the model's input, resampling the stream to the model's frame period by header stamps, the ring buffer of the
n_in newest frames, and the single-slot mailbox that hands the newest window to the inference thread.

Stamps are integer nanoseconds, so 30 Hz stamps land on 10 Hz ticks without float error.
"""
from __future__ import annotations

import functools
import threading
from collections import Counter, deque
from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np
from prom_common.image_encoding import ENCODINGS, ImageDecodeError, decode, decode_compressed

ACCEPTED = ('mono8', 'mono16', '32FC1', 'rgb8', 'bgr8', 'rgba8', 'bgra8')
SCALE = {'uint8': 255.0, 'uint16': 65535.0}  # integer encodings: full scale → 1.0, as the training frames


class BadFrame(ValueError):
    """An input image the node cannot use; `kind` is the drop counter it goes to."""

    def __init__(self, kind: str, message: str) -> None:
        super().__init__(message)
        self.kind = kind


def decode_image(encoding: str, height: int, width: int, step: int, data: bytes | bytearray | memoryview,
                 is_bigendian: bool = False, float_max: float = 1.0) -> np.ndarray:
    """A sensor_msgs/Image's fields → float32 (H, W, C) in [0, 1], C = 1 (grey) or 3 (RGB order); BadFrame if the
    encoding is not accepted, the step or data length does not match, or a 32FC1 pixel is NaN/inf."""
    return rgb(decode_pixels(encoding, height, width, step, data, is_bigendian, float_max))


@dataclass(frozen=True)
class Pixels:
    """A decoded, checked image before it becomes a model frame: `raw` (H, W, C) as the encoding holds it (uint8 or
    uint16, or float32 already in [0, 1]; BGR, alpha and all), `scale` its full scale (1.0 for float32), and `order`,
    the channels that make it grey or RGB. `to_model_input` then scales it, shrinks it and only then reorders it,
    copying a 64×64 image, not a 720p one, with the numbers it gave before (resizing treats each channel alone)."""
    raw: np.ndarray
    scale: float
    order: tuple[int, ...]

    def unit(self) -> np.ndarray:
        """float32 (H, W, C) in [0, 1], channels as they came."""
        if self.raw.dtype == np.float32:
            return self.raw
        image = self.raw.astype(np.float32)
        np.divide(image, np.float32(self.scale), out=image)
        return image


def decode_pixels(encoding: str, height: int, width: int, step: int, data: bytes | bytearray | memoryview,
                  is_bigendian: bool = False, float_max: float = 1.0) -> Pixels:
    """As `decode_image`, before the channels are reordered."""
    if encoding not in ACCEPTED:
        raise BadFrame('encoding', f"encoding '{encoding}' is not accepted (use one of {', '.join(ACCEPTED)})")
    try:
        pixels = decode(data, width, height, step, encoding, is_bigendian, exact=True)
    except ImageDecodeError as e:
        raise BadFrame(e.kind, str(e)) from None
    return _unit_range(pixels, encoding, float_max)


def decode_compressed_pixels(format: str, data: bytes | bytearray | memoryview, float_max: float = 1.0) -> Pixels:
    """As `decode_compressed_image`, before the channels are reordered."""
    try:
        pixels, encoding = decode_compressed(format, data)
    except ImageDecodeError as e:
        raise BadFrame(e.kind, str(e)) from None
    return _unit_range(pixels, encoding, float_max)


def _unit_range(pixels: np.ndarray, encoding: str, float_max: float) -> Pixels:
    """Decoded pixels → Pixels; BadFrame('nonfinite') for a NaN/inf 32FC1 pixel."""
    height, width = pixels.shape[:2]
    spec = ENCODINGS[encoding]
    pixels = pixels.reshape(height, width, spec.channels)
    if spec.dtype == 'float32':
        if not np.isfinite(pixels).all():
            raise BadFrame('nonfinite', f'{int((~np.isfinite(pixels)).sum())} NaN/inf pixels in a 32FC1 image')
        pixels, scale = np.clip(pixels.astype(np.float32) / np.float32(float_max), 0.0, 1.0), 1.0
    else:
        scale = SCALE[spec.dtype]
    order = (0,) if spec.channels == 1 else (2, 1, 0) if spec.colour == 'bgr' else (0, 1, 2)
    return Pixels(pixels, scale, order)


def rgb(pixels: Pixels) -> np.ndarray:
    """float32 (H, W, 1 or 3) in [0, 1], RGB order."""
    return _reordered(pixels.unit(), pixels.order)


def _reordered(image: np.ndarray, order: tuple[int, ...]) -> np.ndarray:
    return image if order == tuple(range(image.shape[2])) else image[..., list(order)]


def to_model_input(image: np.ndarray | Pixels, channels: int, height: int, width: int) -> np.ndarray:
    """float32 (H, W, 1 or 3) in [0, 1], or decoded Pixels → the model's frame float32 (channels, height, width),
    prepared as the training frames are (prom_common.footage): resized first (area averaging when shrinking, bilinear
    when enlarging), then grey by ITU-R 601 luma (OpenCV's RGB2GRAY weights) or kept RGB."""
    pixels = image if isinstance(image, Pixels) else Pixels(image, 1.0, tuple(range(image.shape[2])))
    image, order = pixels.unit(), pixels.order
    h, w = image.shape[:2]
    if (h, w) != (height, width):
        interpolation = cv2.INTER_AREA if (width < w or height < h) else cv2.INTER_LINEAR
        image = cv2.resize(np.ascontiguousarray(image), (width, height), interpolation=interpolation)
        image = image.reshape(height, width, -1)  # cv2 drops a single channel axis
    image = _reordered(image, order)
    if channels == 1 and image.shape[2] == 3:
        image = (image @ np.array([0.299, 0.587, 0.114], np.float32))[:, :, None]
    elif channels == 3 and image.shape[2] == 1:
        image = np.repeat(image, 3, axis=2)
    return np.ascontiguousarray(image.transpose(2, 0, 1), dtype=np.float32)  # (C, H, W)


@dataclass(frozen=True)
class Tick:
    """One slot of the model's frame grid: its index since the last reset and the frame chosen for it."""
    epoch: int  # increments at every buffer reset; ticks of different epochs are unrelated
    index: int
    stamp_ns: int  # stamp of the frame that fills it
    frame: np.ndarray  # (C, H, W)
    held: bool  # no new frame was near this tick: the previous one was repeated


@dataclass(frozen=True)
class Window:
    """The n_in newest ticks, ready for the model."""
    frames: np.ndarray  # (1, n_in, C, H, W)
    stamps_ns: list[int]  # the input frames' stamps, oldest first
    epoch: int
    index: int  # tick index of the newest frame
    received: float = 0.0  # time.monotonic() when the image completing it was received (for end-to-end latency)

    @property
    def stamp_ns(self) -> int:
        return self.stamps_ns[-1]


@dataclass
class PushResult:
    ticks: list[Tick] = field(default_factory=list)  # appended to the ring buffer by this image, oldest first
    reset: str = ''  # why the buffer was reset before this image, '' if it was not
    window: Window | None = None  # a new window to predict from (the buffer is full and the newest tick is new)


class FrameStream:
    """Resample frames to the model's frame period by stamp and keep the ring buffer of the n_in newest ticks.

    The grid starts at the first frame after a reset: ticks at t0 + k·frame_period. Each tick takes the nearer of the
    last frame before it and the first frame at or after it; a frame also settles the tick when it is within half
    the camera's current frame interval of it (the next frame would be farther), so an on-time frame is used without
    waiting for its successor. A tick with no new frame repeats the last one (held, counted); a stamp gap longer
    than `max_gap`, or a stamp going backwards by more than `max_gap`, resets the buffer. A frame older than the
    newest one by `max_gap` or less came late (out of order): it is dropped, the buffer stays.
    """

    def __init__(self, n_in: int, frame_period: float, max_gap: float) -> None:
        self.n_in = n_in
        self.period_ns = round(frame_period * 1e9)
        self.max_gap = max_gap
        self.ring_buffer: deque[Tick] = deque(maxlen=n_in)
        self.epoch = 0
        self._next_tick = 0
        self._next_index = 0
        self._last: tuple[int, Callable[[], np.ndarray]] | None = None   # the newest frame
        self._last_used = False

    @property
    def max_gap(self) -> float:
        return self._max_gap_ns / 1e9

    @max_gap.setter
    def max_gap(self, seconds: float) -> None:
        self._max_gap_ns = round(seconds * 1e9)

    def reset(self) -> None:
        self.ring_buffer.clear()
        self._last = None
        self.epoch += 1

    def push(self, stamp_ns: int, frame: np.ndarray | Callable[[], np.ndarray]) -> PushResult:
        """Offer one frame (C, H, W), or a function that converts it: called once, only if the frame fills a tick
        (a 30 Hz camera on a 10 Hz model: one image in three). BadFrame('duplicate') for a repeated stamp,
        BadFrame('out_of_order') for a frame at most max_gap older than the newest one (the buffer is kept)."""
        frame = _once(frame)
        result = PushResult()
        if self._last is not None:
            gap = stamp_ns - self._last[0]
            if gap == 0:
                raise BadFrame('duplicate', f'stamp {stamp_ns / 1e9:.9f} s repeats the previous frame')
            if -self._max_gap_ns <= gap < 0:
                raise BadFrame('out_of_order', f'stamp {stamp_ns / 1e9:.9f} s is {-gap / 1e9:.3f} s older than the '
                                               'newest frame (arrived late)')
            if gap < 0:
                result.reset = (f'stamps went backwards by {-gap / 1e9:.3f} s, more than max_gap {self.max_gap:g} s '
                                '(looped bag or clock reset)')
            elif gap > self._max_gap_ns:
                result.reset = f'gap of {gap / 1e9:.3f} s between frames exceeds max_gap {self.max_gap:g} s'
            if result.reset:
                self.reset()
        if self._last is None:
            self._next_tick, self._next_index = stamp_ns, 0
            self._last_used = False
        last_stamp, last_frame = self._last or (stamp_ns, frame)
        half_interval = (stamp_ns - last_stamp) // 2
        new_used = False
        while not new_used and stamp_ns >= self._next_tick - half_interval:
            tick = self._next_tick
            if abs(stamp_ns - tick) < abs(tick - last_stamp) or stamp_ns == last_stamp:
                result.ticks.append(self._append(stamp_ns, frame, held=False))
                new_used = True
            else:
                result.ticks.append(self._append(last_stamp, last_frame, held=self._last_used))
                self._last_used = True
        self._last, self._last_used = (stamp_ns, frame), new_used
        if new_used and len(self.ring_buffer) == self.n_in:
            ticks = list(self.ring_buffer)
            result.window = Window(np.stack([t.frame for t in ticks])[None], [t.stamp_ns for t in ticks],
                                   self.epoch, ticks[-1].index)
        return result

    def _append(self, stamp_ns: int, frame: Callable[[], np.ndarray], held: bool) -> Tick:
        tick = Tick(self.epoch, self._next_index, stamp_ns, frame(), held)
        self.ring_buffer.append(tick)
        self._next_tick += self.period_ns
        self._next_index += 1
        return tick


def _once(frame: np.ndarray | Callable[[], np.ndarray]) -> Callable[[], np.ndarray]:
    """The frame, from a function called at most once."""
    return (lambda: frame) if isinstance(frame, np.ndarray) else functools.cache(frame)


class LatestWindowMailbox:
    """A single slot between the subscription and the inference thread: the newest window wins. Putting a window
    while the previous one is still waiting replaces it and counts it as skipped, so work never queues up."""

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._window: Window | None = None
        self._closed = False
        self.skipped = 0

    def put(self, window: Window) -> None:
        with self._cond:
            if self._window is not None:
                self.skipped += 1
            self._window = window
            self._cond.notify()

    def take(self, timeout: float | None = None) -> Window | None:
        """The waiting window (emptying the slot), or None after `timeout` s or once closed."""
        with self._cond:
            self._cond.wait_for(lambda: self._window is not None or self._closed, timeout)
            window, self._window = self._window, None
            return window

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    @property
    def closed(self) -> bool:
        return self._closed


class PredictionScheduler:
    """When windows go to the mailbox: each new window at once (rate 0), or the newest one at each tick of a
    `predict_rate` timer (a window already predicted is not predicted again)."""

    def __init__(self, mailbox: LatestWindowMailbox, rate: float) -> None:
        self.mailbox = mailbox
        self.rate = rate
        self._latest: Window | None = None

    def offer(self, window: Window) -> None:
        if self.rate > 0:
            self._latest = window
        else:
            self.mailbox.put(window)

    def on_timer(self) -> None:
        window, self._latest = self._latest, None
        if window is not None:
            self.mailbox.put(window)


@dataclass
class InputCounters:
    """What happened to the images received, for /diagnostics."""
    received: int = 0
    lost_in_transport: int | None = 0   # sent, never delivered (DDS sample lost); None: the RMW does not report it
    accepted: int = 0
    dropped: Counter[str] = field(default_factory=Counter)  # kind → count (encoding, step, size, nonfinite, ...)
    resets: int = 0
    held: int = 0
