from __future__ import annotations

import numpy as np
import pytest
from camera_replay.convert import main
from camera_replay.sources import open_source
from prom_common.cli import run_cli

from prom_testing import footage

K = [100.0, 0.0, 16.0, 0.0, 100.0, 12.0, 0.0, 0.0, 1.0]


def convert(*argv):
    return run_cli(main, [str(a) for a in argv])


def test_video_to_bag_to_video_is_lossless(tmp_path, video, colour_frames):
    assert convert(video, tmp_path / 'bag', '--start-time', '100') == 0
    assert convert(tmp_path / 'bag', tmp_path / 'back.avi') == 0
    back = open_source(tmp_path / 'back.avi')
    assert back.fps == pytest.approx(25.0)
    assert all(np.array_equal(f.image, c) for f, c in zip(back.frames(), colour_frames, strict=True))


def test_arm_folder_to_sqlite3_bag_in_grayscale_with_manifest_intrinsics(tmp_path):
    root = footage.write_arm_folder(tmp_path / 'arm', {'lab/linear/a.avi': footage.frames(3),
                                                         'lab/random/b.avi': footage.frames(2, seed=9)},
                                      fps=10.0, camera_k=K)
    assert convert(root, tmp_path / 'bag', '--storage', 'sqlite3', '--encoding', 'mono8', '--select',
                   'lab/random/*', '--topic', '/front/image_raw') == 0
    bag = open_source(tmp_path / 'bag')
    frames = list(bag.frames())
    assert len(frames) == 2 and frames[0].encoding == 'mono8' and frames[0].image.shape == (24, 32)
    assert bag.camera is not None and list(bag.camera.K) == K and (tmp_path / 'bag' / 'bag.db3').is_file()


def test_footage_to_a_compressed_bag_as_robots_record_it(tmp_path, video, colour_frames):
    assert convert(video, tmp_path / 'bag', '--compression', 'png', '--topic', '/front/image_raw') == 0
    bag = open_source(tmp_path / 'bag')
    assert bag.topic == '/front/image_raw/compressed'
    assert all(np.array_equal(f.image, c) for f, c in zip(bag.frames(), colour_frames, strict=True))


@pytest.mark.parametrize('case', ['missing', 'exists', 'video_to_video', 'bad_fps', 'mono16_to_video'])
def test_bad_conversions_are_one_line_and_exit_1(tmp_path, video, capsys, case):
    out = tmp_path / 'out'
    if case == 'missing':
        argv = [tmp_path / 'nope.avi', out]
    elif case == 'exists':
        out.mkdir()
        argv = [video, out]
    elif case == 'video_to_video':
        argv = [video, tmp_path / 'copy.avi']
    elif case == 'bad_fps':
        argv = [video, out, '--fps', '0']
    else:
        folder = footage.write_image_folder(tmp_path / 'deep', [np.full((4, 4), 1000, np.uint16)] * 2)
        convert(folder, tmp_path / 'bag16')
        argv = [tmp_path / 'bag16', tmp_path / 'deep.avi']
    capsys.readouterr()
    assert convert(*argv) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith('convert: error: ') or 'error: ' in err
    assert len(err.splitlines()) == 1, err
