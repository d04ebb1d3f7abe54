"""The moving-camera preset: the ego drives as its driver says, and the manifest says where everything was."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from prom_common.footage import load_dataset, mover_pixels, read_frames, read_manifest
from prom_sim.ego_motion import DRIVERS, EGO_COLUMNS, EGO_ENVIRONMENTS, Driver, ego_preset
from prom_sim.generate import generate
from prom_sim.presets import preset_specs


@pytest.fixture(scope='module')
def tiny_ego(tmp_path_factory):
    """Four short videos: every driver in sim_lab, with 0, 1, 2 and 0 crossers."""
    out = tmp_path_factory.mktemp('ego')
    specs = preset_specs('ego', seed=0, size=(80, 60), limit=4, max_duration=3.0)
    generate(specs, out, 'ego', 0, progress=False)
    return out


def test_the_preset_covers_every_environment_and_driver_with_0_to_2_crossers():
    specs = ego_preset(0, 10.0, 320, 240)
    assert {(s.environment, s.trajectory_type) for s in specs[:20]} == {(e, d) for e in EGO_ENVIRONMENTS
                                                                       for d in DRIVERS}
    assert {s.crossers for s in specs} == {0, 1, 2} and len({s.seed for s in specs}) == len(specs)
    assert preset_specs('ego', seed=0)[0].fps == 10.0   # one frame per model frame period by default


def test_each_frame_has_the_ego_pose_odometry_command_and_every_crosser(tiny_ego):
    manifest = json.loads((tiny_ego / 'manifest.json').read_text())
    assert manifest['format'] == 'prom-arm-manifest/2'
    varied = 0
    for entry in manifest['videos']:
        frames, fps, _ = read_frames(tiny_ego / entry['path'], (80, 60), grey=True)
        ego = np.array(entry['ego']['frames'])
        assert entry['ego']['columns'] == list(EGO_COLUMNS) and ego.shape == (len(frames), len(EGO_COLUMNS))
        assert len(frames) == entry['frames'] and fps == entry['fps'] == 10.0
        np.testing.assert_allclose(np.diff(ego[:, 0]), 0.1, atol=1e-6)                 # a frame every 0.1 s
        assert entry['camera']['extrinsics']['frame'] == 'ego base_link'
        assert [c['name'] for c in entry['crossers']] == [f'crosser{i}' for i in range(len(entry['crossers']))]
        for crosser in entry['crossers']:
            assert len(crosser['poses']) == len(frames)
        # the ego drives (its true pose moves), its odometry follows it, and its commands change in most clips
        assert np.hypot(*(ego[-1, 1:3] - ego[0, 1:3])) > 0.05 or np.ptp(ego[:, 3]) > 0.3
        assert np.abs(ego[:, 4:6] - ego[:, 1:3]).max() < 0.2
        varied += np.ptp(ego[:, 9]) + np.ptp(ego[:, 10]) > 0.05
    assert varied >= 3   # (a 3 s clip of `turns` may be one straight stretch)


def test_the_same_seed_gives_the_same_video(tiny_ego, tmp_path):
    spec = preset_specs('ego', seed=0, size=(80, 60), limit=1, max_duration=3.0)
    generate(spec, tmp_path, 'ego', 0, progress=False)
    a, _, _ = read_frames(tmp_path / spec[0].path, (80, 60), grey=False)
    b, _, _ = read_frames(tiny_ego / spec[0].path, (80, 60), grey=False)
    assert np.array_equal(a, b)
    assert read_manifest(tmp_path)[spec[0].path] == read_manifest(tiny_ego)[spec[0].path]


def test_training_reads_the_moving_camera_videos_and_projects_the_crosser_from_where_the_ego_was(tiny_ego):
    videos = load_dataset(tiny_ego, (64, 64), grey=True)
    assert len(videos) == 4
    entry = read_manifest(tiny_ego)['sim_lab/stop_go/stop_go_0.avi']
    assert len(entry['crossers']) == 1
    px = mover_pixels(entry, entry['frames'], (64, 64))
    seen = np.isfinite(px).all(axis=1)
    # the crosser projected from the ego's pose at each frame: where it is in view, it is inside the image
    assert ((px[seen] >= 0) & (px[seen] < 64)).all()
    # and a crosser straight ahead of the ego is in the middle column of the image
    ahead = dict(entry, crossers=[{'name': 'c', 'poses': [[r[0], r[1] + 1.5 * math.cos(r[3]),
                                                            r[2] + 1.5 * math.sin(r[3]), 0.0]
                                                           for r in entry['ego']['frames']]}])
    centre = mover_pixels(ahead, entry['frames'], (64, 64))
    np.testing.assert_allclose(centre[:, 0], 32.0, atol=0.5)


@pytest.mark.parametrize('kind', DRIVERS)
def test_every_driver_keeps_to_the_robot_limits_and_varies_its_commands(kind):
    driver = Driver(kind, np.random.default_rng(1), 0.1)
    info = {'ego_pose': np.zeros(3), 'crosser_poses': np.zeros((0, 3))}
    commands = np.array([driver.command(0.1 * i, info) for i in range(300)])
    assert (commands[:, 0] <= 0.3 + 1e-9).all() and (np.abs(commands[:, 1]) <= 2.0 + 1e-9).all()
    if kind != 'avoid':                                  # (avoid answers the pose, which stands still here)
        assert np.ptp(commands[:, 0]) > 0.05 or np.ptp(commands[:, 1]) > 0.3
    if kind == 'stop_go':
        assert (np.abs(commands).sum(axis=1) == 0).sum() >= 10                        # it stops, for a while


def test_the_avoiding_driver_slows_and_turns_away_from_a_crosser_ahead():
    driver = Driver('avoid', np.random.default_rng(0), 0.1)
    driver.goal = np.array([3.0, 0.0])
    free = driver.command(0.0, {'ego_pose': np.zeros(3), 'crosser_poses': np.zeros((0, 3))})
    near = driver.command(0.0, {'ego_pose': np.zeros(3), 'crosser_poses': np.array([[0.6, 0.2, 0.0]])})
    assert near[0] < 0.6 * free[0] and near[1] < free[1] - 0.5                   # slower, turning right (away)
