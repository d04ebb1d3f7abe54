from __future__ import annotations

import shutil

import numpy as np
import pytest
from camera_replay.bagio import BagSource, typestore, write_bag
from camera_replay.errors import BagError, ConvertError
from camera_replay.frames import Frame
from camera_replay.sources import open_source
from prom_common.camera import CameraModel
from rosbags.rosbag2 import Reader, StoragePlugin, Writer

from prom_testing import footage

START = 1_750_000_000_000_000_000
K = (200.0, 0.0, 16.0, 0.0, 200.0, 12.0, 0.0, 0.0, 1.0)


def mono_frames(count=6, fps=20.0):
    return [Frame(image, 'mono8', i / fps) for i, image in enumerate(footage.frames(count, 32, 24, 1))]


@pytest.mark.parametrize(('storage', 'suffix'), [('mcap', '.mcap'), ('sqlite3', '.db3')])
def test_bag_round_trip_keeps_pixels_stamps_and_camera(tmp_path, storage, suffix):
    frames = mono_frames()
    camera = CameraModel(32, 24, K, (0.1, 0.0, 0.0, 0.0, 0.0))
    assert write_bag(frames, tmp_path / 'bag', storage=storage, start_ns=START, camera=camera) == 6
    assert (tmp_path / 'bag' / f'bag{suffix}').is_file()
    source = open_source(tmp_path / 'bag')
    played = list(source.frames())
    assert all(np.array_equal(p.image, f.image) for p, f in zip(played, frames, strict=True))
    assert [p.recorded_stamp_ns for p in played] == [START + i * 50_000_000 for i in range(6)]
    assert source.fps == pytest.approx(20.0) and source.camera is not None and source.camera.K == K
    assert {p.frame_id for p in played} == {'camera_optical_frame'}


def test_bag_uses_jazzy_definitions_and_pairs_camera_info_with_each_image(tmp_path):
    write_bag(mono_frames(3), tmp_path / 'bag', start_ns=START)
    with Reader(tmp_path / 'bag') as reader:
        topics = {c.topic: c for c in reader.connections}
        assert topics['/camera/image_raw'].digest == typestore().hash_rihs01('sensor_msgs/msg/Image')
        assert topics['/camera/camera_info'].msgtype == 'sensor_msgs/msg/CameraInfo'
        stamps = {}
        for connection, timestamp, raw in reader.messages():
            msg = typestore().deserialize_cdr(raw, connection.msgtype)
            stamps.setdefault(connection.topic, []).append(
                (timestamp, msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec))
    assert stamps['/camera/image_raw'] == stamps['/camera/camera_info']
    assert all(t == s for t, s in stamps['/camera/image_raw'])
    text = (tmp_path / 'bag' / 'metadata.yaml').read_text()
    assert 'version: 9' in text and 'storage_identifier: mcap' in text


def test_bag_from_a_colour_video_plays_back_identical(tmp_path, video, colour_frames):
    write_bag(open_source(video).frames(), tmp_path / 'bag', start_ns=START)
    assert all(np.array_equal(f.image, c) for f, c in
               zip(open_source(tmp_path / 'bag').frames(), colour_frames, strict=True))


def _bag_with_topics(path, topics):
    store = typestore()
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for topic, msgtype in topics:
            connection = writer.add_connection(topic, msgtype, typestore=store)
            if msgtype == 'std_msgs/msg/String':
                writer.write(connection, 1, store.serialize_cdr(store.types[msgtype](data='x'), msgtype))


def test_bag_without_the_topic_is_an_error(tmp_path):
    write_bag(mono_frames(2), tmp_path / 'bag')
    with pytest.raises(BagError, match="no sensor_msgs/Image topic '/front/image'.*/camera/image_raw"):
        BagSource(tmp_path / 'bag', '/front/image')


def test_bag_without_any_image_topic_is_an_error(tmp_path):
    _bag_with_topics(tmp_path / 'bag', [('/chatter', 'std_msgs/msg/String')])
    with pytest.raises(BagError, match='no sensor_msgs/Image topic'):
        open_source(tmp_path / 'bag')


def test_bag_with_two_image_topics_needs_the_topic_parameter(tmp_path):
    _bag_with_topics(tmp_path / 'bag', [('/a/image', 'sensor_msgs/msg/Image'), ('/b/image', 'sensor_msgs/msg/Image')])
    with pytest.raises(BagError, match='2 image topics.*set the topic parameter'):
        open_source(tmp_path / 'bag')


def _cut(bag, keep):
    data_file = next(p for p in bag.iterdir() if p.name != 'metadata.yaml')
    data_file.write_bytes(data_file.read_bytes()[:int(data_file.stat().st_size * keep)])


# Changed on purpose (issue 12): an MCAP bag cut off mid-write used to be refused; it is now read up to the damage.
@pytest.mark.parametrize('keep', [0.3, 0.6])
def test_an_mcap_bag_cut_off_mid_write_is_read_up_to_the_damage_with_a_warning(tmp_path, keep):
    frames = mono_frames(10)
    camera = CameraModel(32, 24, K, (0.0,) * 5)
    write_bag(frames, tmp_path / 'bag', start_ns=START, camera=camera)
    _cut(tmp_path / 'bag', keep)
    source = open_source(tmp_path / 'bag')
    played = list(source.frames())
    assert 0 < len(played) < len(frames)
    assert all(np.array_equal(p.image, f.image) for p, f in zip(played, frames, strict=False))
    assert [p.recorded_stamp_ns for p in played] == [START + i * 50_000_000 for i in range(len(played))]
    assert source.camera is not None and source.camera.K == K
    assert 'truncated' in source.warning and f'the {len(played)} frame(s)' in source.warning


@pytest.mark.parametrize(('storage', 'keep'), [('mcap', 0.05), ('sqlite3', 0.1), ('sqlite3', 0.6)])
def test_a_truncated_bag_with_nothing_readable_is_an_error(tmp_path, storage, keep):
    write_bag(mono_frames(10), tmp_path / 'bag', storage=storage)
    _cut(tmp_path / 'bag', keep)
    with pytest.raises(BagError, match='truncated or corrupt'):
        open_source(tmp_path / 'bag')


def test_bag_with_a_zeroed_chunk_is_an_error(tmp_path):
    write_bag(mono_frames(20), tmp_path / 'bag')
    data_file = tmp_path / 'bag' / 'bag.mcap'
    data = bytearray(data_file.read_bytes())
    data[len(data) // 5:len(data) // 5 + 500] = bytes(500)
    data_file.write_bytes(bytes(data))
    with pytest.raises(BagError, match='truncated or corrupt'):
        open_source(tmp_path / 'bag')


def test_bag_with_garbage_metadata_is_an_error(tmp_path):
    write_bag(mono_frames(2), tmp_path / 'bag')
    (tmp_path / 'bag' / 'metadata.yaml').write_text('rosbag2_bagfile_information: [not, a, mapping')
    with pytest.raises(BagError, match='truncated or corrupt'):
        open_source(tmp_path / 'bag')


def test_writing_over_an_existing_path_is_refused_and_a_failed_write_leaves_nothing(tmp_path):
    write_bag(mono_frames(2), tmp_path / 'bag')
    with pytest.raises(ConvertError, match='exists already'):
        write_bag(mono_frames(2), tmp_path / 'bag')

    def broken():
        yield from mono_frames(2)
        raise ConvertError('source broke')

    with pytest.raises(ConvertError, match='source broke'):
        write_bag(broken(), tmp_path / 'other')
    assert not (tmp_path / 'other').exists()
    shutil.rmtree(tmp_path / 'bag')


@pytest.mark.parametrize(('compression', 'exact'), [('png', True), ('jpeg', False)])
def test_a_compressed_bag_plays_decoded_frames_with_the_recorded_stamps_and_bytes(tmp_path, compression, exact):
    images = footage.scene(5, 64, 48)
    footage.write_bag(tmp_path / 'bag', images, 20.0, compression=compression, start_ns=START)
    source = open_source(tmp_path / 'bag')
    played = list(source.frames())
    assert source.topic == '/camera/image_raw/compressed' and source.compressed and source.fps == pytest.approx(20.0)
    assert [p.recorded_stamp_ns for p in played] == [START + i * 50_000_000 for i in range(5)]
    assert {p.encoding for p in played} == {'bgr8'} and {p.frame_id for p in played} == {'camera_optical_frame'}
    for p, image in zip(played, images, strict=True):
        error = np.abs(p.image.astype(int) - image).mean()
        assert error == 0 if exact else error < 6   # jpeg at quality 95: a few levels
        assert p.compressed is not None and p.compressed[0] == f'bgr8; {compression} compressed bgr8'
    assert source.camera is not None and (source.camera.width, source.camera.height) == (64, 48)


def test_the_raw_topic_name_finds_its_compressed_topic(tmp_path):
    footage.write_bag(tmp_path / 'bag', footage.scene(2, 16, 12), compression='jpeg', topic='/front/image_raw')
    assert BagSource(tmp_path / 'bag', '/front/image_raw').topic == '/front/image_raw/compressed'
