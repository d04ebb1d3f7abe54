"""The footage reader: the manifest contract (both versions are read, anything else is one clear error), and any
footage (videos at any depth, image folders, single files, rosbag2 raw or compressed) read for training, with its
cache and its errors. The ARM layout with prom_sim's manifests: prom_sim/test/test_dataset.py."""
from __future__ import annotations

import json

import numpy as np
import pytest
from prom_common.bags import COMPRESSED_TYPE, compressed_message, typestore, write_bag
from prom_common.errors import DatasetLayoutError, FootageError, VideoDecodeError
from prom_common.footage import (
    FOOTAGE_TYPE,
    IMAGE_FOLDER_FPS,
    MANIFEST_FORMATS,
    ego_relative,
    load_dataset,
    read_manifest,
)

from prom_common import footage


@pytest.mark.parametrize('version', MANIFEST_FORMATS)
def test_both_manifest_versions_are_read(tmp_path, version):
    (tmp_path / 'manifest.json').write_text(json.dumps({'format': version, 'videos': [{'path': 'a/b/c.avi'}]}))
    assert list(read_manifest(tmp_path)) == ['a/b/c.avi']


def test_an_unknown_manifest_version_is_refused_naming_the_ones_read(tmp_path):
    (tmp_path / 'manifest.json').write_text(json.dumps({'format': 'prom-arm-manifest/3', 'videos': []}))
    with pytest.raises(DatasetLayoutError, match='prom-arm-manifest/3.*prom-arm-manifest/1, prom-arm-manifest/2'):
        read_manifest(tmp_path)


def test_a_crosser_is_seen_from_where_the_ego_was():
    ego = [[0.0, 1.0, 2.0, 1.5707963, 0, 0, 0, 0, 0, 0, 0]]                 # at (1, 2), facing +y
    (t, x, y, yaw), = ego_relative(ego, [[0.0, 1.0, 3.0, 0.0]])              # 1 m further along +y
    assert (t, round(x, 6), round(y, 6), round(yaw, 6)) == (0.0, 1.0, 0.0, round(-1.5707963, 6))


# ---- any footage: videos at any depth, image folders, single files, bags (raw and compressed) ---------------------

def frames(count, width=32, height=24, channels=3, seed=0):
    """Smooth frames (jpeg keeps them within a few levels), each distinct: frame i is brighter by 4 i."""
    yy, xx = np.mgrid[0:height, 0:width]
    base = (20 + 2 * xx + yy + seed * 9) % 160
    out = []
    for i in range(count):
        grey = (base + 4 * i).astype(np.uint8)
        out.append(grey if channels == 1 else np.stack([grey, grey // 2, 255 - grey], axis=-1))
    return out


def write_video(path, images, fps):
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*'FFV1'), fps, images[0].shape[1::-1])
    for image in images:
        writer.write(image)
    writer.release()
    return path


def write_images(folder, images):
    import cv2

    folder.mkdir(parents=True, exist_ok=True)
    for i, image in enumerate(images):
        cv2.imwrite(str(folder / f'{i:04d}.png'), image)
    return folder


START = 1_700_000_000_000_000_000


def write_camera_bag(path, images, stamps_ns, encoding='bgr8', compression='', storage='mcap',
                     topic='/camera/image_raw'):
    return write_bag(((image, encoding, s) for image, s in zip(images, stamps_ns, strict=True)), path,
                     storage=storage, topic=topic, compression=compression)


def steady(count, fps):
    return [START + round(i * 1e9 / fps) for i in range(count)]


def test_videos_and_image_folders_at_any_depth_are_read_with_their_folder_as_environment(tmp_path):
    root = tmp_path / 'mine'
    write_video(root / 'walk.avi', frames(5), 25.0)
    write_video(root / 'day1' / 'morning' / 'cam' / 'front.avi', frames(6, seed=1), 15.0)
    write_images(root / 'day2' / 'shots', frames(4, seed=2))
    (root / 'day2' / 'notes.txt').write_text('not footage')
    videos = {v.name: v for v in load_dataset(root, size=(16, 16), cache_dir=tmp_path / 'c')}
    assert sorted(videos) == ['day1/morning/cam/front.avi', 'day2/shots', 'walk.avi']
    assert [(v.environment, v.trajectory_type, len(v), v.fps) for v in videos.values()] == [
        ('cam', FOOTAGE_TYPE, 6, 15.0), ('day2', FOOTAGE_TYPE, 4, IMAGE_FOLDER_FPS), ('mine', FOOTAGE_TYPE, 5, 25.0)]
    assert videos['walk.avi'].frames.shape == (5, 1, 16, 16)


def test_a_single_video_an_image_folder_and_a_bag_are_each_one_video(tmp_path):
    clip = write_video(tmp_path / 'clips' / 'clip.avi', frames(5), 25.0)
    folder = write_images(tmp_path / 'seq', frames(3, channels=1))
    bag = tmp_path / 'rec'
    write_camera_bag(bag, frames(4), steady(4, 20.0))
    for path, count, fps in [(clip, 5, 25.0), (folder, 3, IMAGE_FOLDER_FPS), (bag, 4, 20.0)]:
        (video,) = load_dataset(path, size=(8, 8), cache_dir=tmp_path / 'c')
        assert (video.name, video.environment, len(video)) == (path.name, path.parent.name, count)
        assert video.fps == pytest.approx(fps)


def test_a_raw_bag_reads_every_frame_at_the_fps_of_its_stamps(tmp_path):
    images = frames(8, channels=3)
    write_camera_bag(tmp_path / 'bag', images, steady(8, 12.5))
    (video,) = load_dataset(tmp_path / 'bag', size=(32, 24), grey=False, cache_dir=tmp_path / 'c')
    assert video.fps == pytest.approx(12.5) and len(video) == 8
    rgb = [image[:, :, ::-1].transpose(2, 0, 1) for image in images]
    assert all(np.array_equal(got, want) for got, want in zip(video.frames, rgb, strict=True))


@pytest.mark.parametrize(('compression', 'storage', 'tolerance'), [('png', 'mcap', 0), ('jpeg', 'mcap', 3),
                                                                   ('jpeg', 'sqlite3', 3)])
def test_a_compressed_bag_reads_like_the_raw_one(tmp_path, compression, storage, tolerance):
    images = frames(6, channels=3)
    write_camera_bag(tmp_path / 'bag', images, steady(6, 10.0), compression=compression, storage=storage)
    (video,) = load_dataset(tmp_path / 'bag', size=(32, 24), grey=True, cache_dir=tmp_path / 'c')
    want = np.stack([load_dataset_frame(image) for image in images])
    assert video.fps == pytest.approx(10.0) and video.frames.shape == (6, 1, 24, 32)
    assert np.abs(video.frames.astype(int) - want).mean() <= tolerance


def load_dataset_frame(bgr):
    import cv2

    return cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY)[None]


def test_bag_fps_is_the_median_period_of_its_stamps_and_a_dropped_frame_is_filled(tmp_path):
    jitter = [0, 3, -2, 4, -3, 1, 0, -4, 2]                             # ms around a 100 ms period
    stamps = [START + i * 100_000_000 + j * 1_000_000 for i, j in enumerate(jitter)]
    del stamps[5]                                                       # frame 5 was dropped
    images = [f for i, f in enumerate(frames(9, channels=1)) if i != 5]
    write_camera_bag(tmp_path / 'bag', images, stamps, encoding='mono8')
    (video,) = load_dataset(tmp_path / 'bag', size=(32, 24), cache_dir=tmp_path / 'c')
    assert video.fps == pytest.approx(10.0, rel=0.05)
    assert len(video) == 9                                              # 0.8 s at 10 fps: nine ticks, as recorded
    brightness = [int(f.mean()) for f in video.frames]
    assert brightness[5] in (brightness[4], brightness[6]) and brightness[6] - brightness[4] == 8


def test_the_topic_picks_one_of_several_and_a_raw_name_finds_its_compressed_topic(tmp_path):
    store = typestore()
    bag = tmp_path / 'bag'
    write_camera_bag(tmp_path / 'front', frames(3), steady(3, 10.0), compression='jpeg', topic='/front/image_raw')
    write_camera_bag(tmp_path / 'rear', frames(5), steady(5, 10.0), topic='/rear/image_raw')
    # one bag with both cameras: /front/image_raw/compressed and /rear/image_raw
    from rosbags.rosbag2 import Reader, StoragePlugin, Writer

    with Writer(bag, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for part in ('front', 'rear'):
            with Reader(tmp_path / part) as reader:
                out = {c.id: writer.add_connection(c.topic, c.msgtype, typestore=store) for c in reader.connections}
                for connection, t, raw in reader.messages():
                    writer.write(out[connection.id], t, raw)
    with pytest.raises(FootageError, match=r'2 image topics \(/front/image_raw/compressed, /rear/image_raw\).*topic'):
        load_dataset(bag, cache_dir=tmp_path / 'c')
    assert len(load_dataset(bag, cache_dir=tmp_path / 'c', topic='/rear/image_raw')[0]) == 5
    assert len(load_dataset(bag, cache_dir=tmp_path / 'c', topic='/front/image_raw')[0]) == 3
    with pytest.raises(FootageError, match="no sensor_msgs/Image topic '/side/image_raw'.*/rear/image_raw"):
        load_dataset(bag, cache_dir=tmp_path / 'c', topic='/side/image_raw')


def test_a_bag_is_decoded_once_then_read_from_the_cache_per_topic_and_size(tmp_path, monkeypatch):
    write_camera_bag(tmp_path / 'bag', frames(4), steady(4, 10.0), compression='png')
    first = load_dataset(tmp_path / 'bag', size=(16, 16))
    assert list((tmp_path / '.cache').glob('*.npz'))                   # beside the bag, not inside it

    def no_decoding(*args, **kwargs):
        raise AssertionError('decoded the bag although the cache was warm')

    monkeypatch.setattr(footage, 'read_frames', no_decoding)
    again = load_dataset(tmp_path / 'bag', size=(16, 16))
    assert np.array_equal(first[0].frames, again[0].frames) and again[0].fps == pytest.approx(10.0)
    for options in ({'size': (8, 8)}, {'size': (16, 16), 'topic': '/camera/image_raw/compressed'}):
        with pytest.raises(AssertionError, match='decoded the bag'):
            load_dataset(tmp_path / 'bag', **options)


def test_the_arm_layout_keeps_its_meaning_without_a_manifest(tmp_path):
    write_video(tmp_path / 'arm' / 'office' / 'linear' / 'a.avi', frames(3), 10.0)
    write_camera_bag(tmp_path / 'arm' / 'street' / 'random' / 'b', frames(4), steady(4, 10.0), compression='jpeg')
    videos = load_dataset(tmp_path / 'arm', size=(8, 8))
    assert [(v.name, v.environment, v.trajectory_type) for v in videos] == [
        ('office/linear/a.avi', 'office', 'linear'), ('street/random/b', 'street', 'random')]


def test_a_folder_without_footage_is_one_clear_error(tmp_path):
    (tmp_path / 'empty' / 'deeper').mkdir(parents=True)
    (tmp_path / 'empty' / 'deeper' / 'notes.txt').write_text('no video here')
    with pytest.raises(DatasetLayoutError, match='no videos found in .*empty'):
        load_dataset(tmp_path / 'empty')


def test_an_undecodable_video_and_a_corrupt_compressed_frame_are_named(tmp_path):
    (tmp_path / 'broken.mp4').write_bytes(b'RIFF' + bytes(range(256)) * 8)
    with pytest.raises(VideoDecodeError, match='broken.mp4'):
        load_dataset(tmp_path / 'broken.mp4')
    store = typestore()
    from rosbags.rosbag2 import StoragePlugin, Writer

    with Writer(tmp_path / 'bag', version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connection = writer.add_connection('/camera/image_raw/compressed', COMPRESSED_TYPE, typestore=store)
        msg = compressed_message(frames(1)[0], 'bgr8', START, 'cam', 'jpeg')
        msg.data = msg.data[:40]                                        # cut short: no longer a jpeg
        writer.write(connection, START, store.serialize_cdr(msg, COMPRESSED_TYPE))
    with pytest.raises(VideoDecodeError, match=r"bag .*bag: a message on '/camera/image_raw/compressed' is not a valid "
                                               r'image \(OpenCV cannot decode'):
        load_dataset(tmp_path / 'bag')


def test_a_single_db3_file_is_read_as_a_bag(tmp_path):
    write_camera_bag(tmp_path / 'bag', frames(3), steady(3, 10.0), storage='sqlite3')
    (video,) = load_dataset(tmp_path / 'bag' / 'bag.db3', size=(8, 8), cache_dir=tmp_path / 'c')
    assert len(video) == 3 and video.name == 'bag.db3'
