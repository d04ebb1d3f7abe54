"""camera_replay node: plays a source (video, image folder, ARM folder, rosbag2) as a camera driver would.

Publishes sensor_msgs/Image on camera/image_raw and CameraInfo on camera/camera_info (REP-2003: reliable, depth
`qos_depth`), and /clock when `publish_clock` is set; a bag of CompressedImage is decoded for camera/image_raw and,
with `republish_compressed`, also published as recorded on camera/image_raw/compressed. A playback thread keeps the
absolute schedule of `camera_replay.playback`; the executor only waits for the end. At the end of a non-looped source
the node logs how many frames it sent and exits 0 (1 if the source broke during playback).
"""
from __future__ import annotations

import threading
import time
from collections import deque

import numpy as np
from builtin_interfaces.msg import Time
from prom_common.diagnostics import OK, WARN, Diagnostics, RateMeter, Report
from prom_common.errors import PromError
from prom_common.image_encoding import message_data
from prom_common.node import run_node
from prom_common.params import bind_parameters
from prom_common.stamps import to_time
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.task import Future
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, CompressedImage, Image

from camera_replay.config import ReplayConfig
from camera_replay.playback import ScheduledFrame
from camera_replay.replay import OutputFrame, Replay

MATCH_OTHERS_S = 2.0   # longest wait for camera_info and /clock subscribers once the image subscribers are there


def image_msg(out: OutputFrame, stamp: Time) -> Image:
    msg = Image(check_fields=True)   # checked, rclpy keeps the array.array as given (unchecked it copies it again)
    msg.header.stamp, msg.header.frame_id = stamp, out.frame_id
    msg.height, msg.width = int(out.image.shape[0]), int(out.image.shape[1])
    msg.encoding, msg.is_bigendian = out.encoding, 0
    msg.data, msg.step = message_data(out.image)
    return msg


def compressed_msg(out: OutputFrame, stamp: Time) -> CompressedImage:
    assert out.compressed is not None
    msg = CompressedImage(check_fields=True)
    msg.header.stamp, msg.header.frame_id = stamp, out.frame_id
    msg.format = out.compressed[0]
    msg.data = message_data(np.frombuffer(out.compressed[1], np.uint8))[0]
    return msg


def camera_info_msg(out: OutputFrame, stamp: Time) -> CameraInfo:
    cam = out.camera
    msg = CameraInfo()
    msg.header.stamp, msg.header.frame_id = stamp, out.frame_id
    msg.width, msg.height, msg.distortion_model = cam.width, cam.height, cam.distortion_model
    msg.k, msg.d, msg.p = list(cam.K), list(cam.D), list(cam.projection())
    msg.r = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    return msg


class ReplayNode(Node):
    def __init__(self) -> None:
        super().__init__('camera_replay')
        self.params = bind_parameters(self, ReplayConfig)
        cfg = self.params.config
        self.replay = Replay(cfg)
        reliability = ReliabilityPolicy.RELIABLE if cfg.qos_reliability == 'reliable' else \
            ReliabilityPolicy.BEST_EFFORT
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=cfg.qos_depth, reliability=reliability,
                         durability=DurabilityPolicy.VOLATILE)
        self.image_pub = self.create_publisher(Image, 'camera/image_raw', qos)
        self.info_pub = self.create_publisher(CameraInfo, 'camera/camera_info', qos)
        self.compressed_pub = None
        if cfg.republish_compressed:
            if getattr(self.replay.source, 'compressed', False):
                self.compressed_pub = self.create_publisher(CompressedImage, 'camera/image_raw/compressed', qos)
            else:
                self.get_logger().warning('republish_compressed is set, but the source holds no CompressedImage: '
                                          'nothing goes to camera/image_raw/compressed')
        # reliable: matches the best-effort subscription of rclpy's TimeSource as well as reliable ones
        self.clock_pub = self.create_publisher(Clock, '/clock', QoSProfile(depth=cfg.qos_depth)) \
            if cfg.publish_clock else None
        self.done = Future()
        self._result = 0
        self._finished = self.create_guard_condition(lambda: self.done.set_result(self._result))
        self._stop = threading.Event()
        self._late = 0
        self._sent = 0
        self._lateness: deque[float] = deque(maxlen=10_000)    # seconds after its due time each frame was handed out
        self._state, self._late_reported, self._rate = 'starting', 0, RateMeter()
        self.diagnostics = Diagnostics(self, 'replay', self.replay.source.description, self._report)
        self.get_logger().info(f'playing {self.replay.source.description} at rate {cfg.rate:g}'
                               + (' (looped)' if cfg.loop else ''))
        if warning := getattr(self.replay.source, 'warning', ''):   # e.g. a bag cut off mid-write
            self.get_logger().warning(warning)
        self._thread = threading.Thread(target=self._play, name='camera_replay', daemon=True)
        self._thread.start()

    def _play(self) -> None:
        try:
            self._wait_for_subscribers()
            player = self.replay.player(lambda: self.get_clock().now().nanoseconds, self._stop)
            self._state = 'playing'
            for scheduled in player:
                self._publish(scheduled)
            self._state = 'end of source'
            self._wait_for_acks(timeout=5.0)
            self.get_logger().info(f"{'stopped' if self._stop.is_set() else 'end of source'}: {self._summary()}")
        except PromError as e:
            self.get_logger().error(f'{e}')
            self._result = 1
        except Exception as e:  # noqa: BLE001 - reported as one line; Ctrl-C shuts the context under the thread
            if not self._stop.is_set() and self.context.ok():
                self.get_logger().error(f'playback stopped: {type(e).__name__}: {e}')
                self._result = 1
        if not self._stop.is_set() and self.context.ok():
            self._finished.trigger()

    def _wait_for_subscribers(self) -> None:
        """`wait_for_subscribers` image subscribers, then every camera_info, /clock and compressed subscriber the
        graph shows matched as well, so that none misses the first frames (bounded: an incompatible QoS never
        matches)."""
        wanted = self.params.config.wait_for_subscribers
        if not wanted:
            return
        self._state = f'waiting for {wanted} subscriber(s)'
        if self.image_pub.get_subscription_count() < wanted:
            self.get_logger().info(f'waiting for {wanted} subscriber(s) on {self.image_pub.topic_name}')
        while self.image_pub.get_subscription_count() < wanted and not self._stop.wait(0.02):
            pass
        others = [(pub, wanted) for pub in (self.info_pub, self.clock_pub) if pub is not None]
        if self.compressed_pub is not None:   # optional: only those the graph shows
            others.append((self.compressed_pub, 0))
        deadline = time.monotonic() + MATCH_OTHERS_S
        while any(pub.get_subscription_count() < max(least, self.count_subscribers(pub.topic_name))
                  for pub, least in others) and time.monotonic() < deadline and not self._stop.wait(0.02):
            pass
        time.sleep(0.1)   # matched on our side; give the subscriber's side a moment to match us too

    def _wait_for_acks(self, timeout: float) -> None:
        """Reliable subscribers get the last frames before the process exits (Fast DDS acknowledges on its
        heartbeat, up to ~3 s); Ctrl-C ends the wait at once."""
        deadline = time.monotonic() + timeout
        for pub in (self.image_pub, self.info_pub, self.compressed_pub):
            while pub is not None and not self._stop.is_set() and time.monotonic() < deadline:
                if pub.wait_for_all_acked(Duration(seconds=0.05)):
                    break

    def _publish(self, scheduled: ScheduledFrame) -> None:
        out = scheduled.output   # converted and resized as it was decoded, ahead of its time
        stamp = to_time(scheduled.stamp_ns)
        if self.clock_pub is not None:
            self.clock_pub.publish(Clock(clock=to_time(scheduled.clock_ns)))
        self.info_pub.publish(camera_info_msg(out, stamp))
        self.image_pub.publish(image_msg(out, stamp))
        if self.compressed_pub is not None and out.compressed is not None:
            self.compressed_pub.publish(compressed_msg(out, stamp))
        self._sent += 1
        self._rate.tick(time.monotonic())
        self._lateness.append(scheduled.lateness)
        if scheduled.lateness > self.replay.wall_period:
            self._late += 1
            self.get_logger().warning(f'{self._late} frame(s) published more than a frame period late: the source '
                                      'decodes slower than the rate asks', throttle_duration_sec=5.0)

    def _report(self) -> Report:
        """/diagnostics: state, rates and pacing; WARN while frames go out more than a period late."""
        late_recently, self._late_reported = self._late - self._late_reported, self._late
        ordered = sorted(self._lateness)
        values = {
            'state': self._state, 'frames_sent': self._sent, 'publish_rate_hz': self._rate.rate(time.monotonic()),
            'target_rate_hz': 1.0 / self.replay.wall_period, 'late_frames': self._late,
            'pacing_lateness_p99_ms': ordered[int(0.99 * (len(ordered) - 1))] * 1e3 if ordered else 0.0,
            'image_subscribers': self.image_pub.get_subscription_count(),
            'camera_info_subscribers': self.info_pub.get_subscription_count(),
            'parameters_rejected': self.params.rejected}
        if self.clock_pub is not None:
            values['clock_subscribers'] = self.clock_pub.get_subscription_count()
        if late_recently:
            return Report(WARN, f'{late_recently} frame(s) more than a frame period late', values)
        return Report(OK, self._state, values)

    def _summary(self) -> str:
        text = f'sent {self._sent} frames'
        if self._lateness:
            ordered = sorted(self._lateness)
            p50, p99 = (ordered[min(len(ordered) - 1, int(q * len(ordered)))] * 1e3 for q in (0.5, 0.99))
            text += f'; pacing lateness p50 {p50:.3f} ms, p99 {p99:.3f} ms'
        return text + (f'; {self._late} more than a frame period late' if self._late else '')

    def destroy_node(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5.0)
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(ReplayNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
