"""camera_replay over real Fast DDS: the installed node and converter in their own processes, watched by a probe."""
from __future__ import annotations

import re
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from prom_testing.harness import NodeProcess, executable
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image

from prom_testing import footage

RELIABLE = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
K = [40.0, 0.0, 16.0, 0.0, 40.0, 12.0, 0.0, 0.0, 1.0]


class Received(list):
    """(message, monotonic receive time) pairs."""

    def messages(self):
        return [m for m, _ in self]


def listen(probe, msg_type, topic):
    received = Received()
    probe.node.create_subscription(msg_type, topic, lambda m: received.append((m, time.monotonic())), RELIABLE)
    return received


def pixels(msg: Image) -> np.ndarray:
    channels = {'mono8': 1, 'bgr8': 3}[msg.encoding]
    shape = (msg.height, msg.width) if channels == 1 else (msg.height, msg.width, channels)
    assert msg.step == msg.width * channels
    return np.frombuffer(bytes(msg.data), np.uint8).reshape(shape)


def stamp_ns(msg) -> int:
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def run_to_end(params, timeout=60.0):
    """Run the node until it exits by itself (end of source); its exit code and output."""
    with NodeProcess('camera_replay', params={'wait_for_subscribers': 1, 'qos_depth': 200, **params}) as node:
        try:
            code = node.wait(timeout)
        except subprocess.TimeoutExpired:
            raise AssertionError(f'camera_replay did not finish in {timeout} s:\n{node.output()}') from None
        return code, node.output()


def run_until_received(probe, received, count, params, timeout=60.0):
    """Run the node until `count` frames arrived, then Ctrl-C it unless it has ended by itself; its exit code, log."""
    with NodeProcess('camera_replay', params={'wait_for_subscribers': 1, 'qos_depth': 200, **params}) as node:
        probe.wait_until(lambda: len(received) >= count or not node.running(), timeout)
        settle(probe, received, count, timeout=5.0)
        return node.interrupt(), node.output()


def settle(probe, received, count, timeout=10.0):
    probe.wait_until(lambda: len(received) >= count, timeout)


@pytest.fixture
def clip(tmp_path):
    frames = footage.frames(30, 32, 24, 3, seed=7)
    return footage.write_video(tmp_path / 'clip.avi', frames, fps=30.0), frames


def test_every_frame_of_a_lossless_video_arrives_byte_exact_in_order_with_stamps_at_its_rate(probe, clip):
    path, frames = clip
    images = listen(probe, Image, '/camera/image_raw')
    infos = listen(probe, CameraInfo, '/camera/camera_info')
    code, log = run_to_end({'source': path})
    settle(probe, images, len(frames))
    assert code == 0, log
    assert 'sent 30 frames' in log
    got = images.messages()
    assert len(got) == len(frames), log
    assert all(msg.encoding == 'bgr8' and np.array_equal(pixels(msg), f) for msg, f in zip(got, frames, strict=True))
    stamps = [stamp_ns(m) for m in got]
    assert [s - stamps[0] for s in stamps] == [round(i * 1e9 / 30) for i in range(30)]
    assert abs(stamps[0] - time.time_ns()) < 30e9      # start time is now, not 1970
    assert {m.header.frame_id for m in got} == {'camera_optical_frame'}
    # paced, not dumped: test_replay_keeps_30_hz_within_3_percent holds the rate to a few percent
    # wait_for_subscribers counts camera_info subscribers too: not even the first one is lost
    settle(probe, infos, len(frames))
    assert [stamp_ns(m) for m in infos.messages()] == stamps
    assert all(m.width == 32 and m.height == 24 for m in infos.messages())


RATE_TOLERANCE = 0.03   # of the 30 Hz a user asks for, as a subscriber in another process measures it
MAX_LATE = 2            # of 90 frames published more than a period late (scheduling on a loaded machine)


def test_replay_keeps_30_hz_within_3_percent(probe, tmp_path):
    """3 s of a 30 fps video: the rate fitted to the arrival times (least squares over all 90, so one late
    delivery on a loaded machine moves it little) is 30 Hz within RATE_TOLERANCE, and the node's own pacing is
    at most a frame period late for at most MAX_LATE frames (a process on a loaded 2-core machine can be left
    without the CPU for longer than 33 ms; the node says how many, and does not drift for it)."""
    path = footage.write_video(tmp_path / 'clip.avi', footage.frames(90, 32, 24, 3, seed=3), fps=30.0)
    images = listen(probe, Image, '/camera/image_raw')
    code, log = run_to_end({'source': path})
    settle(probe, images, 90)
    assert code == 0 and len(images) == 90, log
    arrivals = np.array([t for _, t in images])
    period = np.polyfit(np.arange(90), arrivals - arrivals[0], 1)[0]
    print(f'replay rate {1.0 / period:.3f} Hz as a subscriber sees it (30 Hz asked)')
    assert abs(1.0 / period - 30.0) <= 30.0 * RATE_TOLERANCE, f'{1.0 / period:.2f} Hz'
    late = re.search(r'(\d+) more than a frame period late', log)
    assert late is None or int(late.group(1)) <= MAX_LATE, log


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_bag_round_trip_convert_then_replay_gives_the_original_frames_and_recorded_stamps(probe, clip, tmp_path,
                                                                                          storage):
    path, frames = clip
    bag = tmp_path / 'bag'
    done = subprocess.run([str(executable('camera_replay', 'convert')), str(path), str(bag), '--storage', storage,
                           '--start-time', '1700000000.5'], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert 'wrote 30 frames' in done.stdout
    images = listen(probe, Image, '/camera/image_raw')
    code, log = run_until_received(probe, images, len(frames), {'source': bag, 'rate': 5.0})
    assert code == 0, log
    got = images.messages()
    assert len(got) == len(frames)
    assert all(np.array_equal(pixels(m), f) for m, f in zip(got, frames, strict=True))
    assert [stamp_ns(m) for m in got] == [1_700_000_000_500_000_000 + round(i * 1e9 / 30) for i in range(30)]


def test_looped_replay_publishes_monotonic_clock_and_stamps_across_loops(probe, tmp_path):
    folder = footage.write_image_folder(tmp_path / 'pngs', footage.frames(4, 8, 8, 1))
    clock = listen(probe, Clock, '/clock')
    images = listen(probe, Image, '/camera/image_raw')
    params = {'source': folder, 'loop': True, 'publish_clock': True, 'fps': 100.0, 'wait_for_subscribers': 1,
              'qos_depth': 200}
    with NodeProcess('camera_replay', params=params) as node:
        settle(probe, images, 14)
        assert node.interrupt() == 0, node.output()
    ticks = [m.clock.sec * 1_000_000_000 + m.clock.nanosec for m in clock.messages()]
    stamps = [stamp_ns(m) for m in images.messages()]
    assert len(stamps) >= 14 and len(ticks) >= 14
    assert ticks[0] <= stamps[0], 'the first /clock was lost: wait_for_subscribers counts /clock subscribers too'
    assert all(b > a for a, b in zip(ticks, ticks[1:], strict=False)), 'clock went backwards or stood still'
    assert [s - stamps[0] for s in stamps] == [i * 10_000_000 for i in range(len(stamps))]   # 3 loops, no jump
    assert set(stamps) <= set(ticks) | {stamps[-1]}


def test_arm_folder_with_manifest_gives_intrinsics_grayscale_and_resize(probe, tmp_path):
    root = footage.write_arm_folder(tmp_path / 'arm', {'lab/linear/a.avi': footage.frames(3),
                                                         'lab/random/b.avi': footage.frames(4, seed=3)},
                                      fps=50.0, camera_k=K)
    images = listen(probe, Image, '/camera/image_raw')
    infos = listen(probe, CameraInfo, '/camera/camera_info')
    code, log = run_until_received(probe, images, 4, {'source': root, 'select': 'lab/random/*', 'encoding': 'mono8',
                                                      'width': 16})
    assert code == 0, log
    got = images.messages()
    assert [(m.encoding, m.width, m.height) for m in got] == [('mono8', 16, 12)] * 4
    # halved: focal lengths halve, the principal point maps pixel centre to pixel centre ((c + 0.5) / 2 - 0.5)
    assert infos and list(infos.messages()[-1].k) == [20.0, 0.0, 7.75, 0.0, 20.0, 5.75, 0.0, 0.0, 1.0]


def _bad_inputs(tmp: Path) -> dict[str, tuple[dict, str]]:
    """case -> (parameters, what the error line must say)"""
    import cv2

    noise = tmp / 'noise.mkv'
    noise.write_bytes(np.random.default_rng(0).integers(0, 256, 4096, dtype=np.uint8).tobytes())
    empty = tmp / 'empty.avi'
    cv2.VideoWriter(str(empty), cv2.VideoWriter.fourcc(*'FFV1'), 30, (8, 8)).release()
    (tmp / 'no_images').mkdir()
    (tmp / 'no_images' / 'readme.txt').write_text('nothing')
    bag = tmp / 'bag'
    subprocess.run([str(executable('camera_replay', 'convert')), str(footage.write_image_folder(
        tmp / 'pngs', footage.frames(10, 8, 8, 1))), str(bag)], check=True, capture_output=True, timeout=60)
    truncated = tmp / 'truncated'
    truncated.mkdir()
    (truncated / 'metadata.yaml').write_bytes((bag / 'metadata.yaml').read_bytes())
    (truncated / 'bag.mcap').write_bytes((bag / 'bag.mcap').read_bytes()[:60])   # not one message left
    mixed = footage.write_image_folder(tmp / 'mixed', footage.frames(3, 8, 8, 1))
    footage.write_image_folder(tmp / 'odd', footage.frames(1, 4, 4, 1))
    (tmp / 'odd' / 'frame_00000.png').rename(mixed / 'frame_00001b.png')
    return {
        'image of another size mid-replay': ({'source': mixed, 'rate': 10.0}, 'unlike the first image'),
        'missing file': ({'source': tmp / 'missing.avi'}, 'does not exist'),
        'codec OpenCV cannot open': ({'source': noise}, 'OpenCV cannot open'),
        'empty video': ({'source': empty}, 'has no frames'),
        'folder without images': ({'source': tmp / 'no_images'}, 'nothing to play'),
        'bag without the topic': ({'source': bag, 'topic': '/other/image'}, "no sensor_msgs/Image topic '/other"),
        'truncated bag': ({'source': truncated}, 'truncated or corrupt'),
        'negative rate': ({'source': bag, 'rate': -1.0}, "parameter 'rate'"),
        'fps 0': ({'source': bag, 'fps': 0.0}, "'fps': 0 is not a frame rate"),
    }


def test_each_bad_input_is_one_clear_error_line_and_a_non_zero_exit(tmp_path):
    for case, (params, message) in _bad_inputs(tmp_path).items():
        with NodeProcess('camera_replay', params=params) as node:
            code = node.wait(30)
            log = node.output()
        errors = [line for line in log.splitlines() if 'FATAL' in line or 'ERROR' in line]
        assert code != 0, f'{case}: exit code {code}\n{log}'
        assert 'Traceback' not in log, f'{case}:\n{log}'
        assert len(errors) == 1 and message in errors[0], f'{case}: expected one line with {message!r}:\n{log}'


def _cut_bag(tmp_path: Path, keep: float) -> Path:
    """A 10-frame mcap bag cut off after a fraction `keep` of its bytes, as a recorder killed mid-write leaves it."""
    bag = tmp_path / 'bag'
    folder = footage.write_image_folder(tmp_path / 'pngs', footage.frames(10, 8, 8, 1))
    subprocess.run([str(executable('camera_replay', 'convert')), str(folder), str(bag)], check=True,
                   capture_output=True, timeout=60)
    data = bag / 'bag.mcap'
    data.write_bytes(data.read_bytes()[:int(keep * data.stat().st_size)])
    return bag


# Changed on purpose (issue 12): a bag cut off mid-write was refused; it is now read up to the damage, with a warning.
def test_converter_reads_a_bag_cut_off_mid_write_up_to_the_damage_with_a_one_line_warning(tmp_path):
    bag = _cut_bag(tmp_path, 0.35)
    done = subprocess.run([str(executable('camera_replay', 'convert')), str(bag), str(tmp_path / 'out.avi')],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stderr.count('\n') == 1 and 'warning' in done.stderr and 'truncated' in done.stderr, done.stderr
    frames = int(re.search(r'wrote (\d+) frames', done.stdout).group(1))
    assert 0 < frames < 10 and f'the {frames} frame(s)' in done.stderr


def test_replay_of_a_bag_cut_off_mid_write_plays_the_frames_before_the_damage(probe, tmp_path):
    bag = _cut_bag(tmp_path, 0.35)
    images = listen(probe, Image, '/camera/image_raw')
    code, log = run_to_end({'source': bag})
    assert code == 0, log
    warned = [line for line in log.splitlines() if 'WARN' in line and 'truncated' in line]
    assert len(warned) == 1, log
    sent = int(re.search(r'sent (\d+) frames', log).group(1))
    settle(probe, images, sent)
    assert 0 < sent < 10 and len(images) == sent


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_converted_bag_messages_are_the_cdr_rclpy_reads(tmp_path, clip, storage):
    """`ros2 bag play` hands the stored CDR to the middleware as it is: rclpy must decode every field from it."""
    from rclpy.serialization import deserialize_message
    from rosbags.rosbag2 import Reader

    path, frames = clip
    bag = tmp_path / 'bag'
    subprocess.run([str(executable('camera_replay', 'convert')), str(path), str(bag), '--storage', storage],
                   check=True, capture_output=True, timeout=60)
    types = {'sensor_msgs/msg/Image': Image, 'sensor_msgs/msg/CameraInfo': CameraInfo}
    seen = {name: 0 for name in types}
    with Reader(bag) as reader:
        for connection, timestamp, raw in reader.messages():
            msg = deserialize_message(bytes(raw), types[connection.msgtype])
            assert msg.header.frame_id == 'camera_optical_frame' and (msg.width, msg.height) == (32, 24)
            assert stamp_ns(msg) == timestamp
            if connection.msgtype == 'sensor_msgs/msg/Image':
                assert np.array_equal(pixels(msg), frames[seen[connection.msgtype]])
            seen[connection.msgtype] += 1
    assert seen == {'sensor_msgs/msg/Image': 30, 'sensor_msgs/msg/CameraInfo': 30}


@pytest.mark.parametrize('compression', ['jpeg', 'png'])
def test_a_compressed_bag_plays_raw_images_with_the_recorded_stamps_and_republishes_the_compressed_ones(
        probe, tmp_path, compression):
    """A robot's bag: CompressedImage on /camera/image_raw/compressed. Subscribers of camera/image_raw get every
    frame decoded (png: the pixels exactly), with the recorded stamps and frame_id; with republish_compressed the
    compressed messages go out too, as recorded, with the same stamps."""
    from prom_common.bags import BagImages
    from sensor_msgs.msg import CompressedImage

    frames = footage.scene(12, 64, 48, seed=4)
    bag = footage.write_bag(tmp_path / 'bag', frames, 15.0, compression=compression,
                            start_ns=1_700_000_000_250_000_000)
    recorded = list(BagImages(bag).images())
    images = listen(probe, Image, '/camera/image_raw')
    compressed = listen(probe, CompressedImage, '/camera/image_raw/compressed')
    params = {'source': bag, 'rate': 3.0, 'republish_compressed': True}
    with NodeProcess('camera_replay', params={'wait_for_subscribers': 1, 'qos_depth': 200, **params}) as node:
        probe.wait_until(lambda: (len(images) >= 12 and len(compressed) >= 12) or not node.running(), 60)
        settle(probe, compressed, 12, timeout=10.0)
        code, log = node.interrupt(), node.output()
    assert code == 0, log
    got = images.messages()
    assert [stamp_ns(m) for m in got] == [r.stamp_ns for r in recorded] == \
        [1_700_000_000_250_000_000 + round(i * 1e9 / 15) for i in range(12)]
    assert {(m.encoding, m.width, m.height, m.header.frame_id) for m in got} == {('bgr8', 64, 48,
                                                                                  'camera_optical_frame')}
    for msg, frame, original in zip(got, recorded, frames, strict=True):
        assert np.array_equal(pixels(msg), frame.image)             # the bag's frames as OpenCV decodes them
        if compression == 'png':
            assert np.array_equal(pixels(msg), original)
    republished = compressed.messages()
    assert [stamp_ns(m) for m in republished] == [stamp_ns(m) for m in got]
    assert all(m.format == r.compressed[0] and bytes(m.data) == r.compressed[1]
               for m, r in zip(republished, recorded, strict=True))
