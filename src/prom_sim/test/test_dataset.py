"""The loader: ARM layout with or without a manifest, video files or frame folders, the cache, splits, windows."""
from __future__ import annotations

import shutil

import cv2
import numpy as np
import pytest
from prom_sim.dataset import Video, WindowSampler, load_dataset, split_by_video, split_held_out_goal
from prom_sim.errors import DatasetLayoutError, VideoDecodeError
from prom_sim.presets import PAPER_GOALS

from prom_sim import dataset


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

    monkeypatch.setattr(dataset, 'read_frames', no_decoding)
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
    assert len(b) == 7 and b.fps == dataset.DEFAULT_FPS and b.meta == {}
    assert np.isnan(b.mover_px).all()
    assert abs(int(b.frames[3].mean()) - 90) <= 1


def test_not_a_folder_is_a_layout_error(tmp_path):
    with pytest.raises(DatasetLayoutError, match='not a folder'):
        load_dataset(tmp_path / 'missing')


def test_a_flat_folder_of_videos_is_a_layout_error(tmp_path):
    cv2.imwrite(str(tmp_path / 'frame.png'), np.zeros((8, 8, 3), np.uint8))
    (tmp_path / 'video.avi').write_bytes(b'')
    with pytest.raises(DatasetLayoutError, match='<environment>/<trajectory_type>/<video>'):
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


# ---- splits -------------------------------------------------------------------------------------------------------

def _fake(n_per_goal: int = 8) -> list[Video]:
    out = []
    for g, goal in enumerate(PAPER_GOALS):
        for k in range(n_per_goal):
            out.append(Video(name=f'sim_lab/goal{g}/goal{g}_{k:02d}.avi', environment='sim_lab',
                             trajectory_type=f'goal{g}', frames=np.zeros((30, 1, 4, 4), np.uint8), fps=30.0,
                             meta={'goal': list(goal)}, mover_px=np.zeros((30, 2))))
    return out


def test_split_by_video_is_three_to_one_deterministic_and_disjoint():
    videos = _fake()
    train, test = split_by_video(videos, test_fraction=0.25, seed=0)
    names_train, names_test = {v.name for v in train}, {v.name for v in test}
    assert not names_train & names_test
    assert names_train | names_test == {v.name for v in videos}
    assert len(test) == 8 and len(train) == 24
    assert {v.trajectory_type for v in test} == {f'goal{g}' for g in range(4)}  # every goal on both sides
    again = split_by_video(list(reversed(videos)), test_fraction=0.25, seed=0)
    assert [v.name for v in again[1]] == [v.name for v in test]
    other = split_by_video(videos, test_fraction=0.25, seed=1)
    assert [v.name for v in other[1]] != [v.name for v in test]


def test_split_of_single_video_cells_still_has_a_test_side():
    videos = _fake(1)
    train, test = split_by_video(videos)
    assert len(test) == 1 and len(train) == 3


@pytest.mark.parametrize('goal', [3, (0.5, -0.5)])
def test_held_out_goal_split(goal):
    train, test = split_held_out_goal(_fake(), goal)
    assert {v.trajectory_type for v in test} == {'goal3'}
    assert {v.trajectory_type for v in train} == {'goal0', 'goal1', 'goal2'}


def test_held_out_goal_needs_goals(tmp_path):
    videos = _fake()
    videos[0].meta = {}
    with pytest.raises(DatasetLayoutError, match='no goal'):
        split_held_out_goal(videos, 0)


# ---- windows ------------------------------------------------------------------------------------------------------

def _counting_video(name: str, n: int) -> Video:
    frames = np.arange(n, dtype=np.uint8).reshape(n, 1, 1, 1) * np.ones((1, 1, 2, 2), np.uint8)
    px = np.stack([np.arange(n, dtype=float), -np.arange(n, dtype=float)], axis=1)
    return Video(name=name, environment='e', trajectory_type='t', frames=frames, fps=30.0, mover_px=px)


def test_windows_cover_every_start_at_the_stride():
    videos = [_counting_video('a', 50), _counting_video('b', 23)]
    sampler = WindowSampler(videos, n_in=10, n_out=10, frame_stride=2, step=3)
    span = 19 * 2 + 1  # 39 frames per window
    assert len(sampler) == (50 - span) // 3 + 1  # b (23 frames) is too short for a window
    w = sampler[1]
    assert w.shape == (20, 1, 2, 2)
    assert list(w[:, 0, 0, 0]) == list(range(3, 3 + 40, 2))
    assert list(sampler.positions(1)[:, 0]) == list(range(3, 3 + 40, 2))
    assert sampler.frame_period(0) == pytest.approx(2 / 30)
    assert np.array_equal(sampler[-1], sampler[len(sampler) - 1])
    with pytest.raises(IndexError):
        sampler[len(sampler)]


def test_windows_never_straddle_two_videos():
    videos = [_counting_video('a', 25), _counting_video('b', 25)]
    sampler = WindowSampler(videos, n_in=10, n_out=10)
    assert len(sampler) == 12
    for i in range(len(sampler)):
        seq = sampler[i][:, 0, 0, 0].astype(int)
        assert np.all(np.diff(seq) == 1)


def test_windows_from_a_generated_dataset(tiny_paper, tmp_path):
    videos = load_dataset(tiny_paper, cache_dir=tmp_path)
    sampler = WindowSampler(videos, n_in=4, n_out=4)
    assert len(sampler) == sum(len(v) - 7 for v in videos)
    assert sampler[0].shape == (8, 1, 64, 64) and sampler.positions(0).shape == (8, 2)
