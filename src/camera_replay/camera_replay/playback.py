"""Pacing: when each frame goes out and what time it carries.

The schedule is absolute: frame k is due at `wall_start + play_time_k / rate` on the monotonic clock, however long
decoding and publishing took, so a long replay does not drift; `play_time` runs on across loops, so stamps and /clock
never go backwards. Videos and image folders are stamped `start_stamp + play_time`; bags keep their recorded stamps,
shifted by the loop offset on later passes. docs/camera_replay.md ("Time") has the details."""
from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, TypeVar

from camera_replay.errors import SourceError
from camera_replay.frames import Frame
from camera_replay.sources import FrameSource


@dataclass(frozen=True)
class Timing:
    rate: float = 1.0            # playback speed multiplier (media seconds per wall second)
    fps: float | None = None     # re-time the source at index / fps instead of its own times
    loop: bool = False
    start_offset: float = 0.0    # media seconds skipped at the start of every pass


@dataclass(frozen=True)
class ScheduledFrame:
    frame: Frame
    stamp_ns: int       # header.stamp to publish
    clock_ns: int       # /clock to publish with it (never decreases)
    play_time: float    # media seconds since the first frame of the replay, across loops
    loop: int           # which pass over the source, from 0
    due: float          # monotonic time it was due at
    lateness: float     # seconds after `due` it was handed out (jitter)
    output: Any = None  # what the player's `prepare` made of the frame, ahead of its time (None: no `prepare`)


_END = object()
T = TypeVar('T')


def prefetched(frames: Iterator[T], depth: int, stop: threading.Event) -> Iterator[T]:
    """The same frames, decoded up to `depth` ahead in a thread of their own: OpenCV decodes without the GIL, so
    decoding overlaps waiting and publishing and a frame is ready when it is due. Errors arrive in order."""
    if depth <= 0:
        yield from frames
        return
    ready: queue.Queue[object] = queue.Queue(maxsize=depth)
    closed = threading.Event()      # the consumer stopped early

    def put(item: object) -> bool:
        while not (stop.is_set() or closed.is_set()):
            try:
                ready.put(item, timeout=0.05)
                return True
            except queue.Full:
                continue
        return False

    def decode() -> None:
        try:
            for frame in frames:
                if not put(frame):
                    return
            put(_END)
        except BaseException as e:  # noqa: BLE001 - handed to the consumer, raised there
            put(e)
        finally:
            getattr(frames, 'close', lambda: None)()

    threading.Thread(target=decode, name='camera_replay_decode', daemon=True).start()
    try:
        while not stop.is_set():
            try:
                item = ready.get(timeout=0.05)
            except queue.Empty:
                continue
            if item is _END:
                return
            if isinstance(item, BaseException):
                raise item
            yield item  # type: ignore[misc]
    finally:
        closed.set()


class Player:
    """Iterate to get each frame at its due time; `stop` (an Event) ends the replay early from another thread.
    `prepare(frame)` (the conversion to what is published) runs as the frame is decoded, in the decode thread when
    `prefetch` > 0, so it is done before the frame is due, as a camera's frame is ready when it is stamped; its
    result is the ScheduledFrame's `output`."""

    def __init__(self, source: FrameSource, timing: Timing, stamp_clock: Callable[[], int],
                 clock: Callable[[], float] = time.monotonic, stop: threading.Event | None = None,
                 prefetch: int = 0, prepare: Callable[[Frame], Any] | None = None) -> None:
        """`stamp_clock`: the node's clock (ns), read when the first frame is due: that frame's stamp, from which
        the others follow. Read then, not when the player is made, so that the time the source takes to open and
        decode its first frame does not put every stamp in the past (a camera stamps a frame when it takes it)."""
        self.source, self.timing, self.stamp_clock = source, timing, stamp_clock
        self.start_stamp_ns = 0
        self.prefetch, self.prepare = prefetch, prepare
        self.clock = clock
        self.stop = stop or threading.Event()
        self.period = 1.0 / (timing.fps or source.fps)
        self.sent = 0

    def _wait_until(self, due: float) -> None:
        while not self.stop.is_set():
            remaining = due - self.clock()
            if remaining <= 0:
                return
            self.stop.wait(remaining)

    def __iter__(self) -> Iterator[ScheduledFrame]:
        timing = self.timing
        wall_start: float | None = None
        loop, loop_offset, last_clock = 0, 0.0, -1
        while not self.stop.is_set():
            first_media: float | None = None
            play_time = loop_offset
            frames = prefetched(self._prepared(self.source.frames()), self.prefetch, self.stop)
            for index, (frame, output) in enumerate(frames):
                media = self._media(index, frame)
                if media < timing.start_offset - 1e-9:
                    continue
                if first_media is None:
                    first_media = media
                play_time = loop_offset + (media - first_media)
                if wall_start is None:
                    wall_start, self.start_stamp_ns = self.clock(), self.stamp_clock()
                due = wall_start + play_time / timing.rate
                self._wait_until(due)
                if self.stop.is_set():
                    return
                stamp, clock = self._times(frame, play_time, loop_offset, media)
                clock = max(clock, last_clock)
                last_clock = clock
                self.sent += 1
                yield ScheduledFrame(frame, stamp, clock, play_time, loop, due, self.clock() - due, output)
            if self.stop.is_set():
                return
            if first_media is None:
                raise SourceError(f'start_offset {timing.start_offset:g} s is past the end of the source '
                                  f'({self.source.description}): lower it')
            if not timing.loop:
                return
            loop, loop_offset = loop + 1, play_time + self.period

    def _media(self, index: int, frame: Frame) -> float:
        return index / self.timing.fps if self.timing.fps else frame.media_time

    def _prepared(self, frames: Iterator[Frame]) -> Iterator[tuple[Frame, Any]]:
        """Each frame with what `prepare` makes of it; the frames before `start_offset`, never published, not."""
        try:
            for index, frame in enumerate(frames):
                played = self._media(index, frame) >= self.timing.start_offset - 1e-9
                yield frame, self.prepare(frame) if played and self.prepare is not None else None
        finally:
            getattr(frames, 'close', lambda: None)()   # the source's file or bag, closed when playback stops early

    def _times(self, frame: Frame, play_time: float, loop_offset: float, media: float) -> tuple[int, int]:
        if frame.recorded_stamp_ns is None or self.timing.fps:
            stamp = self.start_stamp_ns + round(play_time * 1e9)
            return stamp, stamp
        # a bag: the recorded stamp and receive time, moved on by the loop offset on later passes
        shift = round(loop_offset * 1e9)
        t0 = getattr(self.source, 't0', self.start_stamp_ns)
        return frame.recorded_stamp_ns + shift, int(t0) + round(media * 1e9) + shift
