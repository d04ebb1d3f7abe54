"""The model's frame period becomes a frame stride, the train, validation and test parts never share a window (by
video, by goal or by time blocks, with or without metadata), windows never straddle two videos, and data is named
by content, not by path."""
from __future__ import annotations

import re

import cv2
import numpy as np
import pytest
from prom_common.errors import DatasetLayoutError
from prom_common.footage import Video, load_dataset
from prom_predictor.data import (
    DataSpec,
    WindowSampler,
    batch_of,
    data_source,
    frame_stride,
    load_splits,
    make_splits,
    make_windows,
    split_by_video,
    split_held_out_goal,
    to_unit,
)
from prom_predictor.errors import ConfigError


def test_frame_period_to_stride():
    assert frame_stride(0.1, 30.0) == 3  # 10 Hz model frames from 30 fps video
    assert frame_stride(0.1, 10.0) == 1
    with pytest.raises(ConfigError, match='not a whole number of frames'):
        frame_stride(0.1, 25.0 / 2)  # 1.25 frames


@pytest.mark.parametrize('split, held_out', [('trajectory', (0.5, -0.5)), ('goal', (1.0, 0.0))])
def test_splits_are_disjoint_by_video(split, held_out):
    spec = DataSpec(root='synthetic', split=split, held_out_goal=held_out, n_in=3, n_out=2)
    parts = load_splits(spec, synthetic=8)
    train, test = parts.train, parts.test
    assert train and test and parts.val and parts.split == split
    assert not {_base(v) for v in train + parts.val} & {_base(v) for v in test}
    if split == 'goal':
        assert {tuple(v.meta['goal']) for v in test} == {held_out}
        assert held_out not in {tuple(v.meta['goal']) for v in train}


def test_windows_are_frame_period_apart_and_scaled_to_unit_range():
    spec = DataSpec(root='synthetic', n_in=3, n_out=2, val_fraction=0.0)
    train = load_splits(spec, synthetic=4).train
    source = make_windows(train, spec, step=5)
    batch = batch_of(source, [0, 1])  # (B, n_in + n_out, C, H, W) uint8
    assert batch.shape == (2, 5, 1, 64, 64)
    first = train[0].frames
    np.testing.assert_array_equal(batch[0].numpy(), first[0:15:3])  # stride 3 at 30 fps = 0.1 s
    np.testing.assert_array_equal(batch[1].numpy(), first[5:20:3])
    x = to_unit(batch)
    assert x.dtype.is_floating_point and 0 <= float(x.min()) and float(x.max()) <= 1


def test_missing_folder_and_unknown_split_are_clear():
    with pytest.raises(ConfigError, match='does not exist'):
        load_splits(DataSpec(root='/nonexistent/data'))
    with pytest.raises(ConfigError, match='val_fraction must be in'):
        load_splits(DataSpec(root='x', val_fraction=1.0), synthetic=4)
    with pytest.raises(ConfigError, match='unknown split'):
        load_splits(DataSpec(root='x', split='random'), synthetic=4)


# ---- splits -------------------------------------------------------------------------------------------------------

GOALS = ((2.0, 0.0), (1.5, 1.0), (1.5, -1.0), (0.5, -0.5))   # like the paper's four


def _fake(n_per_goal: int = 8) -> list[Video]:
    out = []
    for g, goal in enumerate(GOALS):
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


def test_held_out_goal_split():
    train, test = split_held_out_goal(_fake(), (0.5, -0.5))
    assert {v.trajectory_type for v in test} == {'goal3'}
    assert {v.trajectory_type for v in train} == {'goal0', 'goal1', 'goal2'}


def test_held_out_goal_needs_goals(tmp_path):
    videos = _fake()
    videos[0].meta = {}
    with pytest.raises(DatasetLayoutError, match='no goal'):
        split_held_out_goal(videos, GOALS[0])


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


def test_windows_from_a_user_folder(tmp_path):
    (tmp_path / 'lab' / 'walk').mkdir(parents=True)
    w = cv2.VideoWriter(str(tmp_path / 'lab' / 'walk' / 'a.avi'), cv2.VideoWriter.fourcc(*'FFV1'), 10, (80, 60))
    for k in range(16):
        w.write(np.full((60, 80, 3), 10 * k, np.uint8))
    w.release()
    sampler = WindowSampler(load_dataset(tmp_path, cache_dir=tmp_path / 'c'), n_in=4, n_out=4)
    assert len(sampler) == 16 - 7
    assert sampler[0].shape == (8, 1, 64, 64) and np.isnan(sampler.positions(0)).all()


def test_motion_is_the_odometry_over_the_inputs_then_the_commands_to_each_predicted_frame():
    video = _counting_video('moving', 40)
    columns = ['t', 'x', 'y', 'yaw', 'odom_x', 'odom_y', 'odom_yaw', 'odom_v', 'odom_w', 'cmd_v', 'cmd_w']
    # frame j: odometry (v, w) = (j, -j), and the command driven from frame j to j + 1 = (100 + j, -100 - j)
    video.meta = {'ego': {'columns': columns, 'frames': [[j / 30, 0, 0, 0, 0, 0, 0, j, -j, 100 + j, -100 - j]
                                                         for j in range(40)]}}
    sampler = WindowSampler([video, _counting_video('still', 40)], n_in=3, n_out=2, frame_stride=2, step=1)
    motion = sampler.motion(1)                                     # frames 1, 3, 5 in; 7, 9 predicted
    assert motion.shape == (5, 2) and motion.dtype == np.float32
    np.testing.assert_allclose(motion[:3], [[1, -1], [3, -3], [5, -5]])
    np.testing.assert_allclose(motion[3:], [[105.5, -105.5], [107.5, -107.5]])   # commands of frames 5–6, 7–8
    still = sampler.motion(len(sampler) - 1)                       # a still camera's window: no motion
    assert np.array_equal(still, np.zeros((5, 2), np.float32))


# ---- train, validation and test parts never share a window -------------------------------------------------------

def _base(video: Video) -> str:
    return video.name.split('[')[0]


def _frames_used(videos: list[Video], spec: DataSpec) -> dict[str, set[int]]:
    """Source video -> every frame index some window of `videos` takes (segments named name[a:b], nested)."""
    sampler = make_windows(videos, spec, step=1)
    used: dict[str, set[int]] = {}
    for i in range(len(sampler)):
        k, first = sampler.locate(i)
        name = videos[k].name
        offset = sum(int(a) for a, _ in re.findall(r'\[(\d+):(\d+)\]', name))
        frames = offset + first + sampler.frame_stride * np.arange(spec.n_in + spec.n_out)
        used.setdefault(_base(videos[k]), set()).update(frames.tolist())
    return used


def _closest(a: dict[str, set[int]], b: dict[str, set[int]]) -> float:
    """The fewest source frames between a frame of `a`'s windows and one of `b`'s in the same video (inf: none)."""
    gaps = [min(abs(x - y) for x in a[name] for y in b[name]) for name in a.keys() & b.keys()]
    return min(gaps, default=float('inf'))


def _plain(name: str, n: int, fps: float = 30.0) -> Video:
    """Footage with no metadata: no environment, no trajectory type, no manifest entry."""
    frames = (np.arange(n) % 251).astype(np.uint8).reshape(n, 1, 1, 1) * np.ones((1, 1, 4, 4), np.uint8)
    return Video(name=name, environment='', trajectory_type='', frames=frames, fps=fps)


@pytest.mark.parametrize('split, videos', [
    ('trajectory', [_plain(f'clips/walk_{k}.mp4', 300) for k in range(12)]),   # by video, validation by video
    ('trajectory', [_plain(f'clips/walk_{k}.mp4', 900) for k in range(4)]),    # validation by time blocks
    ('time', [_plain('street.mp4', 6000)]),                                    # one long clip
    ('time', [_plain(f'cam{k}.mp4', 2000) for k in range(3)]),
])
def test_no_window_is_shared_and_parts_lie_a_window_apart(split, videos):
    spec = DataSpec(root='footage', split=split, n_in=10, n_out=10, frame_period=0.1)
    parts = make_splits(videos, spec)
    gap = (spec.n_in + spec.n_out) * 3                 # n_in + n_out model frames, 3 source frames each
    used = {name: _frames_used(part, spec) for name, part in
            (('train', parts.train), ('val', parts.val), ('test', parts.test))}
    assert all(used.values())
    for a, b in (('train', 'val'), ('train', 'test'), ('val', 'test')):
        assert _closest(used[a], used[b]) >= gap, (a, b)
    assert parts.val_by == ('video' if len(videos) * spec.val_fraction >= 1 else 'time')


def test_one_long_clip_is_split_in_time_test_last_validation_in_blocks():
    clip = _plain('people/street.mp4', 6000)   # 200 s at 30 fps
    parts = make_splits([clip], DataSpec(root='footage'))   # split auto: one video cannot be split by video
    assert parts.split == 'time' and parts.val_by == 'time'
    assert [v.name for v in parts.test] == ['people/street.mp4[4500:6000]']   # the last quarter
    spans = [tuple(map(int, re.findall(r'\d+', v.name.split('[')[1]))) for v in parts.train + parts.val]
    assert max(b for _, b in spans) <= 4500 - 60   # a gap of n_in + n_out model frames before the test part
    val_frames = sum(len(v) for v in parts.val)
    assert 0.10 <= val_frames / 4440 <= 0.20 and len(parts.val) >= 2   # 15 %, in blocks spread over the clip
    again = make_splits([clip], DataSpec(root='footage'))
    assert [v.name for v in again.val] == [v.name for v in parts.val]          # seeded
    other = make_splits([clip], DataSpec(root='footage', seed=1))
    assert [v.name for v in other.val] != [v.name for v in parts.val]
    np.testing.assert_array_equal(parts.test[0].frames, clip.frames[4500:])    # a view of the clip's frames


def test_footage_without_metadata_splits_by_video_and_refuses_the_goal_split():
    videos = [_plain(f'v{k}.mp4', 200) for k in range(8)]
    parts = make_splits(videos, DataSpec(root='footage', split='trajectory'))
    assert len(parts.test) == 2 and len({_base(v) for v in parts.train + parts.val}) == 6
    assert not {_base(v) for v in parts.train + parts.val} & {v.name for v in parts.test}
    with pytest.raises(ConfigError, match='no goal.*--split trajectory'):
        make_splits(videos, DataSpec(root='footage', split='goal'))
    with pytest.raises(ConfigError, match='use --split time'):
        make_splits(videos[:1], DataSpec(root='footage', split='trajectory'))


def test_validation_by_video_is_drawn_apart_from_the_test_split():
    videos = _fake()   # 32 videos, 8 per goal
    parts = make_splits(videos, DataSpec(root='sim', split='trajectory'))
    assert parts.val_by == 'video' and len(parts.test) == 8 and len(parts.val) == 4   # 15 % of 24, by goal cell
    names = [{v.name for v in p} for p in (parts.train, parts.val, parts.test)]
    assert sum(map(len, names)) == 32 and not (names[0] & names[1] or names[0] & names[2] or names[1] & names[2])
    unchanged = split_by_video(videos, test_fraction=0.25, seed=0)[1]   # the test split of a run before validation
    assert [v.name for v in parts.test] == [v.name for v in unchanged]


# ---- provenance ---------------------------------------------------------------------------------------------------

def test_footage_is_named_by_its_listing_and_a_prom_sim_dataset_by_preset_seed_and_manifest(tmp_path):
    folder = tmp_path / 'my_clips'
    (folder / 'day').mkdir(parents=True)
    (folder / 'day' / 'a.mp4').write_bytes(b'x' * 100)
    (folder / 'b.avi').write_bytes(b'y' * 10)
    (folder / '.cache').mkdir()
    (folder / '.cache' / 'frames.npz').write_bytes(b'cache')   # not footage
    source = data_source(DataSpec(root=str(folder)))
    assert source['kind'] == 'footage' and source['files'] == 2 and source['bytes'] == 110
    assert str(tmp_path) not in str(source)
    moved = tmp_path / 'elsewhere'
    folder.rename(moved)
    assert data_source(DataSpec(root=str(moved))) == source   # the content, wherever it lies
    (moved / 'b.avi').write_bytes(b'y' * 11)
    assert data_source(DataSpec(root=str(moved)))['listing_sha256'] != source['listing_sha256']
    (moved / 'manifest.json').write_text('{"format": "prom-arm-manifest/2", "preset": "arm", "seed": 99, '
                                          '"videos": []}')
    sim = data_source(DataSpec(root=str(moved)))
    assert sim['kind'] == 'prom_sim' and sim['preset'] == 'arm' and sim['seed'] == 99
    assert len(sim['manifest_sha256']) == 64


def test_a_video_too_short_for_a_validation_block_trains_whole():
    """120 frames at 30 fps with 10+10 frames of 0.1 s: a validation block and its 60-frame gap would leave no
    training frames, so the video trains whole and there is no validation part (not an empty training part)."""
    spec = DataSpec(root='synthetic:8')
    splits = load_splits(spec, 8)
    assert len(splits.train) == 4 and all(len(v) == 120 for v in splits.train)
    assert splits.val == [] and splits.val_by == ''
    make_windows(splits.train, spec, spec.train_step)   # trainable
