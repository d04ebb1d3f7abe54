"""The fixtures are what the tests built on them assume: distinct frames, footage the stack's reader reads back
byte-exact, and a harness that says clearly when an executable is not built."""
from __future__ import annotations

import numpy as np
import pytest
from prom_common.footage import find_videos, read_manifest
from prom_testing.harness import executable

from prom_testing import footage


def test_every_frame_differs_from_every_other():
    frames = footage.frames(300, 8, 4, 1)
    assert len({f.tobytes() for f in frames}) == 300


def test_an_arm_folder_reads_back_through_the_footage_reader(tmp_path):
    clips = {'lab/linear/a.avi': footage.frames(3), 'lab/random/b.avi': footage.frames(2, seed=1)}
    root = footage.write_arm_folder(tmp_path / 'arm', clips, fps=20.0, camera_k=[50.0, 0, 15.5, 0, 50.0, 11.5, 0, 0, 1])
    assert [p.relative_to(root).as_posix() for p in find_videos(root)] == sorted(clips)
    assert {path: entry['fps'] for path, entry in read_manifest(root).items()} == {name: 20.0 for name in clips}


def test_a_lossless_video_keeps_its_pixels(tmp_path):
    import cv2

    frames = footage.frames(4, 16, 8, 3)
    path = footage.write_video(tmp_path / 'clip.avi', frames, fps=10.0)
    capture = cv2.VideoCapture(str(path))
    decoded = [capture.read()[1] for _ in frames]
    capture.release()
    assert all(np.array_equal(a, b) for a, b in zip(frames, decoded, strict=True))


def test_an_unbuilt_package_is_a_clear_error():
    with pytest.raises(FileNotFoundError, match='not built'):
        executable('no_such_package')
