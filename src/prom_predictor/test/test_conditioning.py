"""What a conditioned model is given, from odometry, the planner's velocity plan and camera_info, without ROS."""
from __future__ import annotations

import numpy as np
import pytest
from prom_common.camera import CameraModel
from prom_common.floor_warp import plan_velocities
from prom_predictor.conditioning import EgoConditioning
from prom_predictor.ego_warp import EgoWarp
from prom_predictor.errors import ConditioningError
from prom_predictor.model_card import ModelCard

MS = 1_000_000
PERIOD = 0.1
MOUNTING = (0.3, 0.1396, 0.0)   # camera_height, camera_pitch, camera_x_offset: prom_sim's camera
CAMERA = CameraModel.from_fov(64, 48, 100.0)   # what camera_info says: intrinsics only


def _card(*conditions: str) -> ModelCard:
    return ModelCard(id='ego-test', name='ego-test', arch={}, n_in=3, n_out=4, height=16, width=16, channels=1,
                     frame_period=PERIOD, latent_shape=[4, 2, 2], weights='', onnx='',
                     conditioning={c: {'summary': c} for c in conditions})


def _frames(seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).random((1, 3, 1, 16, 16), dtype=np.float32)


STAMPS = [1000 * MS, 1100 * MS, 1200 * MS]   # the window's input frames, oldest first


def _odometry(ego: EgoConditioning, start_ms: int = 900, stop_ms: int = 1250, every_ms: int = 20) -> None:
    """Odometry at 50 Hz speeding up: v = t (s) / 10, w = −t / 5."""
    for t in range(start_ms, stop_ms, every_ms):
        assert ego.on_odometry(t * MS, t / 10_000, -t / 5_000) == ''


def test_the_motion_pairs_each_input_frame_with_its_odometry_then_resamples_the_newest_plan():
    ego = EgoConditioning(_card('motion'), 0.5, MOUNTING)
    _odometry(ego)
    controls = np.column_stack([np.linspace(0.0, 0.3, 20), np.linspace(0.5, -0.5, 20)])   # (20, 2), 0.05 s each
    assert ego.on_plan(1150 * MS, 0.05, controls[:, 0].tolist(), controls[:, 1].tolist()) == ''
    c = ego.conditions(_frames(), STAMPS)
    assert c.motion is not None and c.motion.shape == (1, 7, 2) and c.motion.dtype == np.float32
    np.testing.assert_allclose(c.motion[0, :3], [[0.1, -0.2], [0.11, -0.22], [0.12, -0.24]], atol=1e-6)
    # the predicted frames are 0.1 .. 0.4 s after the newest frame, which is 0.05 s after the plan's start
    np.testing.assert_allclose(c.motion[0, 3:], plan_velocities(controls, 0.05, 0.05, PERIOD, 4))
    assert c.plan_stamp_ns == 1150 * MS and c.missing == () and c.base is None
    warning, values = ego.health()
    assert warning == '' and dict(values)['motion_source'] == 'odometry and plan'


def test_before_odometry_and_plan_the_robot_is_taken_as_standing_and_diagnostics_say_so():
    ego = EgoConditioning(_card('motion'), 0.5, MOUNTING)
    c = ego.conditions(_frames(), STAMPS)
    assert c.motion is not None and not c.motion.any()
    assert c.missing == ('odometry', 'plan') and c.plan_stamp_ns == 0
    warning, values = ego.health()
    assert 'no fresh odometry and no plan: predicting as if the robot stood still' in warning
    values = dict(values)
    assert values['predictions_without_odometry'] == values['predictions_without_plan'] == '1'
    assert values['motion_source'] == 'standing in for odometry and plan'


def test_odometry_or_a_plan_too_far_from_the_frames_is_not_used():
    ego = EgoConditioning(_card('motion'), 0.15, MOUNTING)
    _odometry(ego, start_ms=1100, stop_ms=1101)   # one sample, at the second frame
    assert ego.on_plan(1000 * MS, 0.1, [0.2] * 10, [0.1] * 10) == ''   # 0.2 s before the newest frame
    c = ego.conditions(_frames(), STAMPS)
    assert c.motion is not None
    np.testing.assert_allclose(c.motion[0, :3], [[0.11, -0.22]] * 3, atol=1e-6)   # within 0.1 s of all three
    assert not c.motion[0, 3:].any() and c.missing == ('plan',)
    ego.motion_timeout = 0.05   # as `ros2 param set motion_timeout` reconfigures it
    c = ego.conditions(_frames(), STAMPS)
    assert c.motion is not None and not c.motion[0, [0, 2]].any() and c.motion[0, 1].any()
    assert c.missing == ('odometry', 'plan')


def test_odometry_stamps_that_go_back_start_the_history_afresh():
    ego = EgoConditioning(_card('motion'), 0.5, MOUNTING)
    _odometry(ego, start_ms=5000, stop_ms=5100)   # an earlier run of a simulator, later on its clock
    _odometry(ego)
    c = ego.conditions(_frames(), STAMPS)
    assert c.motion is not None and c.missing == ('plan',)
    np.testing.assert_allclose(c.motion[0, 2], [0.12, -0.24], atol=1e-6)


@pytest.mark.parametrize('feed, match', [
    (lambda e: e.on_odometry(0, float('nan'), 0.0), 'non-finite twist'),
    (lambda e: e.on_plan(0, 0.1, [0.1, 0.2], [0.0]), '2 linear_x and 1 angular_z'),
    (lambda e: e.on_plan(0, 0.1, [], []), 'at least one step'),
    (lambda e: e.on_plan(0, 0.0, [0.1], [0.0]), 'step 0.0 s'),
    (lambda e: e.on_camera_info([0.0] * 9, 64, 48), 'is the camera calibrated'),
])
def test_bad_input_is_dropped_with_a_reason_and_counted(feed, match):
    ego = EgoConditioning(_card('motion', 'base'), 0.5, MOUNTING)
    why = feed(ego)
    assert match in why
    kind = 'odometry' if 'twist' in why else 'camera_info' if 'camera' in why else 'plan'
    assert dict(ego.health()[1])[f'{kind}_rejected'] == '1'


def test_an_ego_warp_model_waits_for_camera_info_then_gets_the_last_frame_warped_along_the_plan():
    ego = EgoConditioning(_card('motion', 'base'), 0.5, MOUNTING)
    _odometry(ego)
    assert ego.on_plan(1200 * MS, 0.1, [0.3] * 10, [0.8] * 10) == ''
    with pytest.raises(ConditioningError, match='waiting for camera_info'):
        ego.conditions(_frames(), STAMPS)
    assert 'waiting for camera_info' in ego.health()[0]
    assert ego.on_camera_info(list(CAMERA.K), CAMERA.width, CAMERA.height) == ''
    frames = _frames()
    c = ego.conditions(frames, STAMPS)
    assert c.motion is not None and c.base is not None and c.base.shape == (1, 4, 1, 16, 16)
    mounted = CameraModel.from_camera_info(CAMERA.K, 64, 48, position=(0.0, 0.0, 0.3), pitch=0.1396)
    want = EgoWarp(mounted.scaled_to(16, 16), PERIOD, 4).predict(frames, c.motion)
    np.testing.assert_allclose(c.base, want, atol=1e-6)
    assert np.abs(c.base[0, -1] - frames[0, -1]).mean() > 0.01, 'the plan moves the camera'
    ego.set_mounting((0.6, 0.1396, 0.0))   # the camera mounted higher: the floor moves less in the image
    higher = ego.conditions(frames, STAMPS).base
    assert higher is not None and np.abs(higher - c.base).max() > 0.01
    values = dict(ego.health()[1])
    assert values['camera_info'] == '64×48' and values['windows_waiting_for_camera_info'] == '1'


def test_a_model_without_conditioning_is_given_nothing_and_reads_no_inputs():
    ego = EgoConditioning(_card(), 0.5, MOUNTING)
    c = ego.conditions(_frames(), STAMPS)
    assert c.motion is None and c.base is None and c.plan_stamp_ns == 0 and c.missing == ()
    assert ego.health() == ('', [('conditioning', 'none')])
