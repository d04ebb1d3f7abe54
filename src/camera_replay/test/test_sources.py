from __future__ import annotations

import json

import numpy as np
import pytest
from camera_replay.errors import SourceError
from camera_replay.sources import SourceOptions, detect_kind, open_source

from prom_testing import footage

K = [100.0, 0.0, 16.0, 0.0, 100.0, 12.0, 0.0, 0.0, 1.0]


def test_lossless_video_plays_every_frame_byte_exact_in_order_at_its_fps(video, colour_frames):
    source = open_source(video)
    frames = list(source.frames())
    assert source.fps == 25.0
    assert [f.encoding for f in frames] == ['bgr8'] * len(colour_frames)
    assert all(np.array_equal(f.image, c) for f, c in zip(frames, colour_frames, strict=True))
    assert [f.media_time for f in frames] == pytest.approx([i / 25.0 for i in range(len(colour_frames))])


def test_video_plays_again_from_the_start_on_each_pass(video):
    source = open_source(video)
    first, second = list(source.frames()), list(source.frames())
    assert len(first) == len(second) and np.array_equal(first[0].image, second[0].image)


def test_image_folder_plays_in_name_order_as_stored(mono_folder):
    folder, images = mono_folder
    source = open_source(folder)
    frames = list(source.frames())
    assert [f.encoding for f in frames] == ['mono8'] * 5
    assert all(np.array_equal(f.image, i) for f, i in zip(frames, images, strict=True))
    assert source.fps == 30.0 and frames[1].media_time == pytest.approx(1 / 30)


def test_fps_override_retimes_the_source(mono_folder):
    source = open_source(mono_folder[0], fps=10.0)
    assert [f.media_time for f in source.frames()][:3] == pytest.approx([0.0, 0.1, 0.2])


def test_arm_folder_plays_all_videos_in_order_or_the_selected_ones(tmp_path):
    clips = {'office/linear/b.avi': footage.frames(3, seed=3), 'office/linear/a.avi': footage.frames(2, seed=4),
             'street/circular/c.avi': footage.frames(4, seed=5)}
    root = footage.write_arm_folder(tmp_path / 'arm', clips, fps=20.0)
    assert detect_kind(root) == 'arm'
    frames = list(open_source(root).frames())
    assert [f.clip for f in frames] == ['office/linear/a.avi'] * 2 + ['office/linear/b.avi'] * 3 + \
        ['street/circular/c.avi'] * 4
    assert np.array_equal(frames[2].image, clips['office/linear/b.avi'][0])
    times = [f.media_time for f in frames]
    assert times == pytest.approx([i / 20.0 for i in range(9)])     # one frame period between two videos
    chosen = list(open_source(root, options=SourceOptions(select='street/*')).frames())
    assert {f.clip for f in chosen} == {'street/circular/c.avi'} and len(chosen) == 4


def test_any_folder_of_videos_and_image_folders_plays_them_all_in_name_order(tmp_path):
    footage.write_video(tmp_path / 'mine' / 'b.avi', footage.frames(2, seed=1), fps=10.0)
    footage.write_image_folder(tmp_path / 'mine' / 'day' / 'a', footage.frames(3, seed=2))
    assert detect_kind(tmp_path / 'mine') == 'arm'
    assert [f.clip for f in open_source(tmp_path / 'mine').frames()] == ['b.avi'] * 2 + ['day/a'] * 3


def test_a_folder_holding_a_bag_asks_for_the_bag_itself(tmp_path):
    footage.write_video(tmp_path / 'mine' / 'a.avi', footage.frames(2), fps=10.0)
    footage.write_bag(tmp_path / 'mine' / 'rec', footage.frames(2))
    with pytest.raises(SourceError, match='holds the rosbag2 rec: play bags one at a time'):
        open_source(tmp_path / 'mine')


def test_arm_manifest_gives_fps_and_intrinsics(tmp_path):
    root = footage.write_arm_folder(tmp_path / 'arm', {'lab/random/x.avi': footage.frames(2)}, fps=15.0,
                                      camera_k=K)
    source = open_source(root)
    assert source.fps == 15.0
    assert source.camera is not None and list(source.camera.K) == K and source.camera.frame_id == \
        'camera_optical_frame'


@pytest.mark.parametrize('select', ['nothing/*', 'lab/random/y.avi'])
def test_arm_filter_matching_no_video_is_an_error(tmp_path, select):
    root = footage.write_arm_folder(tmp_path / 'arm', {'lab/random/x.avi': footage.frames(2)})
    with pytest.raises(SourceError, match='no videos matching'):
        open_source(root, options=SourceOptions(select=select))


def test_malformed_manifest_is_an_error(tmp_path):
    root = footage.write_arm_folder(tmp_path / 'arm', {'lab/random/x.avi': footage.frames(2)}, camera_k=K)
    (root / 'manifest.json').write_text(json.dumps({'format': 'something-else', 'videos': []}))
    with pytest.raises(SourceError, match='manifest'):
        open_source(root)


def test_missing_source_is_an_error(tmp_path):
    with pytest.raises(SourceError, match='does not exist'):
        open_source(tmp_path / 'missing.avi')


def test_file_opencv_cannot_decode_is_an_error(tmp_path):
    path = tmp_path / 'noise.mp4'
    path.write_bytes(np.random.default_rng(0).integers(0, 256, 4096, dtype=np.uint8).tobytes())
    with pytest.raises(SourceError, match='cannot open|no frames'):
        open_source(path)


def test_empty_video_is_an_error(tmp_path):
    import cv2

    path = tmp_path / 'empty.avi'
    cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*'FFV1'), 30, (32, 24)).release()
    with pytest.raises(SourceError, match='cannot open|no frames'):
        open_source(path)


def test_folder_without_images_is_an_error(tmp_path):
    (tmp_path / 'notes.txt').write_text('no images here')
    with pytest.raises(SourceError, match='nothing to play'):
        open_source(tmp_path)
    with pytest.raises(SourceError, match='has no images'):
        open_source(tmp_path, kind='images')


def test_image_of_another_size_in_a_folder_is_an_error(mono_folder):
    folder, _ = mono_folder
    footage.write_image_folder(folder / 'x', [np.zeros((4, 4), np.uint8)])
    (folder / 'x' / 'frame_00000.png').rename(folder / 'zz.png')
    with pytest.raises(SourceError, match='unlike the first image'):
        list(open_source(folder).frames())


def test_empty_source_parameter_and_unknown_kind_are_errors(video):
    with pytest.raises(SourceError, match='no source given'):
        open_source('')
    with pytest.raises(SourceError, match='unknown source kind'):
        open_source(video, kind='camera')
