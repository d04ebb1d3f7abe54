"""Obstacle predictors behind one interface, and the cost map built from their forecasts."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from mpc_planner.config import PlannerConfig
from mpc_planner.data import CameraFrame, EgoMotion, ObstacleForecast, PredictedFrames
from mpc_planner.errors import UnknownComponentError
from mpc_planner.obstacles import PREDICTORS, build_cost_map, make_predictor
from prom_testing.boxes import Box, camera_64, prediction, render, render_textured

CAMERA = camera_64()
CONFIG = PlannerConfig()
EMPTY = [[] for _ in range(10)]


def test_predictors_are_chosen_by_name():
    assert set(PREDICTORS) == {'prom_net', 'constant_velocity', 'reactive', 'oracle'}
    with pytest.raises(UnknownComponentError, match='prom_net'):
        make_predictor('kalman', CONFIG)


def test_prom_net_finds_each_predicted_frames_obstacle_on_the_floor_and_its_growth():
    predictor = make_predictor('prom_net', CONFIG)
    for i in range(4):   # the background comes from the stream itself: not ready for the first few
        assert predictor.forecast(prediction(CAMERA, EMPTY, stamp=0.1 * i), CAMERA) is None
    approaching = [[Box(2.0 - 0.1 * (k + 1), 0.3)] for k in range(10)]       # coming toward the robot
    forecast = predictor.forecast(prediction(CAMERA, approaching, stamp=0.5), CAMERA)
    assert forecast is not None and forecast.horizon == 10
    for k, points in enumerate(forecast.points):
        assert len(points) > 0
        assert abs(np.median(points[:, 0]) - (2.0 - 0.1 * (k + 1))) < 0.2
        assert abs(np.median(points[:, 1]) - 0.3) < 0.15
    assert forecast.area_growth[-1] > forecast.area_growth[0] >= 0.0
    assert forecast.bearing[-1] > 0.0                                        # to the left


def test_constant_velocity_extrapolates_the_tracked_blob_from_the_camera_frames():
    predictor = make_predictor('constant_velocity', CONFIG)
    camera_320 = CAMERA.scaled_to(320, 240)
    for i in range(-10, 0):   # the empty scene first: the background
        predictor.observe(CameraFrame(0.1 * i, render(camera_320, [])), CAMERA)
    for i in range(12):   # then a box crossing right to left at 0.5 m/s, 1.5 m ahead
        predictor.observe(CameraFrame(0.1 * i, render(camera_320, [Box(1.5, -0.6 + 0.05 * i)])), CAMERA)
    forecast = predictor.forecast(prediction(CAMERA, EMPTY, stamp=1.1), CAMERA)
    assert forecast is not None
    last_seen_y = -0.6 + 0.05 * 11
    for k in (0, 9):
        centre = np.median(forecast.points[k], axis=0)
        assert abs(centre[0] - 1.5) < 0.2
        assert abs(centre[1] - (last_seen_y + 0.5 * 0.1 * (k + 1))) < 0.1


def test_constant_velocity_keeps_a_static_obstacle_still_in_the_world_while_the_camera_moves():
    predictor = make_predictor('constant_velocity', CONFIG)
    camera_320 = CAMERA.scaled_to(320, 240)
    for i in range(-20, 0):   # the empty floor first (the same wherever the robot is): the background
        predictor.observe(CameraFrame(0.1 * i, render(camera_320, [])), CAMERA)
    box = np.array([2.0, 0.3])                                      # still, in the start frame
    for i in range(8):        # the robot drives forward at 0.3 m/s, turning slightly left, toward the box
        pose = np.array([0.03 * i, 0.002 * i, 0.01 * i])
        c, s = np.cos(pose[2]), np.sin(pose[2])
        x, y = np.array([[c, s], [-s, c]]) @ (box - pose[:2])       # the box as the moving camera sees it
        predictor.observe(CameraFrame(0.1 * i, render(camera_320, [Box(x, y)]), pose), CAMERA)
    forecast = predictor.forecast(prediction(CAMERA, EMPTY, stamp=0.75), CAMERA)
    assert forecast is not None and forecast.pose is not None
    np.testing.assert_allclose(forecast.pose, pose)                 # in the robot frame of the newest camera frame
    c, s = np.cos(pose[2]), np.sin(pose[2])
    for k in (0, 9):
        centre = np.median(forecast.points[k], axis=0)
        world = pose[:2] + np.array([[c, -s], [s, c]]) @ centre
        assert np.hypot(*(world - box)) < 0.05, f'step {k}: predicted at {world}, the box stands at {box}'


@pytest.mark.parametrize('name', ['constant_velocity', 'reactive'])
def test_the_camera_frame_predictors_compensate_the_background_for_a_moving_camera(name):
    """The robot drives at 0.3 m/s over a textured floor; a box stands 2.5 m ahead. Without compensation the
    floor's texture sliding under the camera is foreground; with it, only the box is."""
    camera = camera_64(pitch=0.14)
    box = np.array([2.5, 0.0])
    latest = {}
    for compensation in (False, True):
        predictor = make_predictor(name, replace(CONFIG, background_compensation=compensation))
        for i in range(20):
            pose = np.array([0.03 * i, 0.0, 0.0])
            boxes = [Box(*box)] if i >= 12 else []   # the floor alone first, then the box (world frame)
            predictor.observe(CameraFrame(0.1 * i, render_textured(camera, pose, boxes), pose), camera)
        forecast = predictor.forecast(prediction(camera, EMPTY, stamp=1.95), camera)
        assert forecast is not None
        latest[compensation] = forecast.points[0]
    beyond_box = lambda points: points[np.hypot(*(points - (box - [0.57, 0])).T) > 0.3]   # noqa: E731
    assert len(beyond_box(latest[False])) > 10, 'without compensation the texture looks like obstacles'
    assert len(latest[True]) > 0 and len(beyond_box(latest[True])) == 0


def test_oracle_puts_given_future_positions_into_the_forecast():
    predictor = make_predictor('oracle', CONFIG)
    centres = np.array([[[1.0 + 0.1 * k, 0.0]] for k in range(10)])         # (K, M=1, 2)
    predictor.set_future(centres, np.array([0.1]))  # type: ignore[attr-defined]
    forecast = predictor.forecast(prediction(CAMERA, EMPTY, stamp=0.0), CAMERA)
    assert forecast is not None
    np.testing.assert_allclose(forecast.points[3].mean(axis=0), [1.3, 0.0], atol=1e-9)


def test_cost_map_is_lethal_within_the_robot_radius_and_fades_across_the_inflation():
    point = np.array([[1.0, 0.0]])
    forecast = ObstacleForecast(0.0, 0.1, [point, np.zeros((0, 2))], np.zeros(2), np.zeros(2))
    cost_map = build_cost_map(forecast.points, forecast.stamp, forecast.frame_period, CONFIG)
    r, band = CONFIG.robot_radius, CONFIG.inflation_radius
    xs = np.array([[1.0, 1.0 - r + 0.06, 1.0 - r - band / 2, 1.0 - r - band - 0.1]])
    cost = cost_map.lookup(xs, np.zeros_like(xs), np.zeros(1, dtype=np.intp))[0]
    assert cost[0] == 1.0 and cost[1] == 1.0 and 0.0 < cost[2] < 1.0 and cost[3] == 0.0
    assert cost_map.lookup(xs, np.zeros_like(xs), np.ones(1, dtype=np.intp)).max() == 0.0   # empty step
    far = np.array([[100.0]])
    assert cost_map.lookup(far, far, np.zeros(1, dtype=np.intp))[0, 0] == 0.0              # off the grid


def test_cost_map_is_the_inflation_of_the_distance_to_the_nearest_point_in_every_cell():
    """Each layer's distance transform covers only the box round its points: the cost everywhere on the grid must
    still be that of the true distance to the nearest point (clusters apart, at the grid's edge, a lone point)."""
    rng = np.random.default_rng(0)
    layers = [np.concatenate([rng.normal((1.0, -0.5), 0.1, (20, 2)), rng.normal((-2.0, 2.0), 0.2, (15, 2))]),
              np.array([[2.98, -2.99], [-2.99, 2.97]]), np.array([[0.0, 0.0]])]
    cost_map = build_cost_map(layers, 0.0, 0.1, CONFIG)
    res, G = CONFIG.costmap_resolution, cost_map.cost.shape[1]
    for k, layer in enumerate(layers):
        cells = np.floor((layer - cost_map.origin) / res).astype(int)                  # (M, 2) their cells (j, i)
        j, i = np.arange(G)[None, :, None] - cells[:, 0], np.arange(G)[:, None, None] - cells[:, 1]  # (i, j, point)
        distance = np.hypot(j, i).min(axis=-1) * res                           # between cell centres, whole cells
        beyond = (distance - CONFIG.robot_radius) / CONFIG.inflation_radius
        expected = np.where(distance <= CONFIG.robot_radius, 1.0, 0.8 * np.clip(1.0 - beyond, 0.0, 1.0) ** 2)
        np.testing.assert_allclose(cost_map.cost[k], expected, atol=1e-5)


def driving_predictions(config: PlannerConfig, boxes: list[Box], n: int = 12, v: float = 0.3
                        ) -> list[tuple[PredictedFrames, EgoMotion]]:
    """An ideal ego-aware predictor on a robot driving straight at `v` over a textured floor: prediction i (stamp
    0.1·i) renders each frame from the pose the plan reaches then; `boxes` stand still (world frame)."""
    camera = camera_64(pitch=0.14)
    out = []
    future = np.array([[v * 0.1 * (k + 1), 0.0, 0.0] for k in range(10)])
    for i in range(n):
        pose = np.array([v * 0.1 * i, 0.0, 0.0])
        frames = np.stack([render_textured(camera, pose + f, boxes) for f in future])
        out.append((PredictedFrames(0.1 * i, 0.1, frames, np.zeros((32, 8, 8), np.float32), 'synthetic'),
                    EgoMotion(pose, future)))
    return out


def test_a_moving_camera_needs_the_compensated_background_or_the_floor_texture_becomes_obstacles():
    camera = camera_64(pitch=0.14)
    phantoms = {}
    for compensation in (False, True):
        predictor = make_predictor('prom_net', replace(CONFIG, background_compensation=compensation))
        forecasts = [predictor.forecast(p, camera, ego) for p, ego in driving_predictions(CONFIG, [])]
        phantoms[compensation] = sum(len(points) for f in forecasts if f is not None for points in f.points)
    assert phantoms[False] > 50, 'without compensation the texture moving under the camera looks like obstacles'
    assert phantoms[True] <= 0.05 * phantoms[False]


def test_a_prediction_conditioned_on_the_plan_is_compensated_with_no_setting():
    camera = camera_64(pitch=0.14)
    predictor = make_predictor('prom_net', CONFIG)   # background_compensation: false, the default
    assert not CONFIG.background_compensation
    planned = np.tile([0.3, 0.0], (10, 1))          # what the frames were predicted for: Prediction.motion's rows
    setting = make_predictor('prom_net', replace(CONFIG, background_compensation=True))
    for p, ego in driving_predictions(CONFIG, [Box(2.5, 0.0)]):
        conditioned, compensated = predictor.forecast(replace(p, planned=planned), camera, ego), \
            setting.forecast(p, camera, ego)
        assert (conditioned is None) == (compensated is None)
        if conditioned is not None and compensated is not None:   # as if the setting were on: the same obstacles
            for a, b in zip(conditioned.points, compensated.points, strict=True):
                np.testing.assert_array_equal(a, b)


def test_the_compensated_background_keeps_a_standing_box_where_it_is():
    camera = camera_64(pitch=0.14)
    predictor = make_predictor('prom_net', replace(CONFIG, background_compensation=True))
    box = Box(2.5, 0.0)
    for p, ego in driving_predictions(CONFIG, []):   # the background first, then the box appears
        predictor.forecast(p, camera, ego)
    p, ego = driving_predictions(CONFIG, [box], n=13)[-1]
    forecast = predictor.forecast(p, camera, ego)
    assert forecast is not None
    for k, points in enumerate(forecast.points):   # in the robot frame at the stamp: the box's face, 2.5 - 0.36 m on
        assert len(points), f'frame {k}: the box is found'
        near = np.hypot(points[:, 0] - (box.x - ego.pose[0]), points[:, 1] - box.y)
        assert np.median(near) < 0.15, f'frame {k}: at the box, not where the camera will be'
