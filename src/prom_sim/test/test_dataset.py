"""The footage reader on prom_sim's datasets and on user folders: ARM layout with or without a manifest, video files
or frame folders, the cache."""
from __future__ import annotations

import shutil

import cv2
import numpy as np
import pytest
from prom_common.errors import DatasetLayoutError, VideoDecodeError
from prom_common.footage import load_dataset
from prom_sim.presets import PAPER_GOALS

from prom_common import footage


def test_loads_every_video_grey_resized_with_its_manifest_entry(tiny_paper, tmp_path):
    videos = load_dataset(tiny_paper, size=(64, 64), cache_dir=tmp_path / 'cache')
    assert [v.name for v in videos] == sorted(p.relative_to(tiny_paper).as_posix() for p in tiny_paper.rglob('*.avi'))
    for v in videos:
        assert v.frames.dtype == np.uint8 and v.frames.shape == (v.meta['frames'], 1, 64, 64)
        assert v.environment == 'sim_lab' and v.trajectory_type == v.name.split('/')[1]
        assert v.fps == 10.0 and tuple(v.meta['goal']) in PAPER_GOALS
        assert v.mover_px.shape == (len(v), 2)
        assert np.isfinite(v.mover_px).any()


def test_rgb_keeps_three_channels(tiny_paper, tmp_path):
    v = load_dataset(tiny_paper, size=(32, 24), grey=False, cache_dir=tmp_path)[0]
    assert v.frames.shape[1:] == (3, 24, 32)


def test_second_load_reads_the_cache_instead_of_decoding(tiny_paper, tmp_path, monkeypatch):
    first = load_dataset(tiny_paper, cache_dir=tmp_path)

    def no_decoding(*args, **kwargs):
        raise AssertionError('decoded video although the cache was warm')

    monkeypatch.setattr(footage, 'read_frames', no_decoding)
    second = load_dataset(tiny_paper, cache_dir=tmp_path)
    assert all(np.array_equal(a.frames, b.frames) for a, b in zip(first, second, strict=True))
    # Other options are another cache entry, so they decode again.
    with pytest.raises(AssertionError, match='decoded video'):
        load_dataset(tiny_paper, size=(32, 32), cache_dir=tmp_path)


def test_a_changed_video_is_decoded_again(tiny_paper, tmp_path):
    root = tmp_path / 'copy'
    shutil.copytree(tiny_paper, root)
    before = load_dataset(root)[0]
    path = root / before.name
    frames = [np.full((60, 80, 3), 255, np.uint8)] * 3
    w = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*'FFV1'), 10, (80, 60))
    for f in frames:
        w.write(f)
    w.release()
    after = load_dataset(root)[0]
    assert len(after) == 3 and after.frames.min() == 255


def test_a_user_folder_without_manifest_mp4_and_frame_folders(tmp_path):
    root = tmp_path / 'mine'
    (root / 'lab' / 'straight').mkdir(parents=True)
    w = cv2.VideoWriter(str(root / 'lab' / 'straight' / 'a.mp4'), cv2.VideoWriter.fourcc(*'mp4v'), 25, (320, 240))
    for k in range(12):
        w.write(np.full((240, 320, 3), 20 * k, np.uint8))
    w.release()
    frames_dir = root / 'lab' / 'arc' / 'b'
    frames_dir.mkdir(parents=True)
    for k in range(7):
        cv2.imwrite(str(frames_dir / f'{k:04d}.png'), np.full((120, 160, 3), 30 * k, np.uint8))
    videos = load_dataset(root, size=(64, 64), cache_dir=tmp_path / 'c')
    by_name = {v.name: v for v in videos}
    assert set(by_name) == {'lab/straight/a.mp4', 'lab/arc/b'}
    assert len(by_name['lab/straight/a.mp4']) == 12 and by_name['lab/straight/a.mp4'].fps == 25.0
    b = by_name['lab/arc/b']
    assert len(b) == 7 and b.fps == footage.IMAGE_FOLDER_FPS and b.meta == {}
    assert np.isnan(b.mover_px).all()
    assert abs(int(b.frames[3].mean()) - 90) <= 1


def test_not_a_folder_is_a_layout_error(tmp_path):
    with pytest.raises(DatasetLayoutError, match='not a folder'):
        load_dataset(tmp_path / 'missing')


# Changed on purpose (issue 15): a flat folder of videos used to be refused; any folder of footage is read now
# (prom_common/test/test_footage.py), and a folder holding none is the layout error.
def test_a_folder_without_footage_is_a_layout_error(tmp_path):
    (tmp_path / 'env' / 'kind').mkdir(parents=True)
    (tmp_path / 'env' / 'kind' / 'notes.txt').write_text('not a video')
    with pytest.raises(DatasetLayoutError, match='no videos found.*<environment>/<trajectory_type>/<video>'):
        load_dataset(tmp_path)


def test_a_video_opencv_cannot_decode_is_named(tmp_path):
    (tmp_path / 'env' / 'kind').mkdir(parents=True)
    (tmp_path / 'env' / 'kind' / 'broken.avi').write_bytes(b'RIFF' + bytes(range(256)) * 8)
    with pytest.raises(VideoDecodeError, match='broken.avi'):
        load_dataset(tmp_path)


def test_an_empty_video_is_named(tmp_path):
    (tmp_path / 'env' / 'kind').mkdir(parents=True)
    path = tmp_path / 'env' / 'kind' / 'empty.avi'
    w = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*'FFV1'), 10, (32, 32))
    w.release()
    with pytest.raises(VideoDecodeError, match='empty.avi'):
        load_dataset(tmp_path)


def test_a_broken_manifest_is_a_layout_error(tiny_paper, tmp_path):
    root = tmp_path / 'copy'
    shutil.copytree(tiny_paper, root)
    (root / 'manifest.json').write_text('{"format": "something else"}')
    with pytest.raises(DatasetLayoutError, match='manifest'):
        load_dataset(root)
