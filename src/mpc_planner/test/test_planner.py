"""The planner in closed loop on the synthetic camera: what a user of the robot would watch for."""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import pytest
from mpc_planner.config import PlannerConfig
from mpc_planner.data import CameraFrame, ObstacleForecast
from mpc_planner.obstacles import OraclePredictor
from mpc_planner.optimizer import relative_pose
from mpc_planner.planner import MpcPlanner
from prom_common.floor_warp import future_poses
from prom_testing.boxes import Box, camera_64, drive, prediction, render

CAMERA = camera_64()


def planner(**overrides) -> MpcPlanner:
    p = MpcPlanner(PlannerConfig(**{'goal_x': 3.0, 'goal_y': 0.0, 'samples': 1000, **overrides}))
    p.set_camera(CAMERA.K, CAMERA.width, CAMERA.height)
    return p


def centre(p: MpcPlanner, layer: int) -> float:
    """Mean y (m) of the cost map's cells inside an obstacle in that layer."""
    assert p.cost_map is not None
    rows = np.nonzero(p.cost_map.cost[layer] >= 1.0)[0]
    return float(p.cost_map.origin + (rows.mean() + 0.5) * p.cost_map.resolution)


def crossing_box(t: float) -> list[Box]:
    """A box 1.2 m ahead crossing the robot's path from the left at 0.5 m/s; it is on the path around t = 2 s."""
    return [Box(1.2, 1.0 - 0.5 * t)]


def test_empty_scene_drives_straight_to_the_goal():
    run = drive(planner(), CAMERA, lambda t: [], cycles=80)
    moving = [s == 'ok' for s in run.statuses]
    assert moving[-1] is False and run.statuses[-1] == 'goal_reached'
    assert np.hypot(*(run.poses[-1, :2] - [3.0, 0.0])) <= 0.1 + 0.05
    assert np.abs(run.poses[:, 1]).max() < 0.1                        # straight: no detour sideways
    assert run.commands[:, 0].max() > 0.4                             # at close to the speed limit


def test_an_obstacle_crossing_in_front_makes_the_robot_yield_and_not_collide():
    free = drive(planner(), CAMERA, lambda t: [], cycles=55)
    crossing = drive(planner(), CAMERA, crossing_box, cycles=55)
    assert crossing.clearance.min() > PlannerConfig().robot_radius
    # it yields: slower than in the empty scene while the box is on its path, or steers off the straight line
    box_on_path = (crossing.times > 1.5) & (crossing.times < 2.5)
    slower = crossing.commands[box_on_path, 0].mean() < 0.7 * free.commands[box_on_path, 0].mean()
    steered = np.abs(crossing.poses[:, 1]).max() > 0.2
    assert slower or steered
    # and then carries on to the goal once it has passed
    assert crossing.poses[-1, 0] > 1.2


def test_obstacle_critics_switched_off_at_run_time_stop_the_robot_keeping_its_distance():
    seeing = drive(planner(), CAMERA, crossing_box, cycles=55)
    p = planner()
    c = p.config
    p.reconfigure(replace(c, obstacles=replace(c.obstacles, enabled=False),
                          area_growth=replace(c.area_growth, enabled=False)))   # as `ros2 param set` does
    assert list(p.critics) == ['goal', 'path_align', 'goal_angle', 'smoothness', 'prefer_forward']
    blind = drive(p, CAMERA, crossing_box, cycles=55)
    assert blind.clearance.min() < 0.5 * seeing.clearance.min()


def test_goal_to_the_left_turns_left():
    p = planner(goal_x=1.0, goal_y=1.5)
    run = drive(p, CAMERA, lambda t: [], cycles=20)
    assert run.poses[-1, 2] > 0.3 and run.poses[-1, 1] > 0.1


def test_a_new_goal_is_kept_in_the_world_as_the_robot_moves():
    p = planner()
    drive(p, CAMERA, lambda t: [], cycles=20)
    travelled = p.pose[0]
    p.set_goal(1.0, 0.0)
    np.testing.assert_allclose(p.goal_in_robot_frame(), [1.0, 0.0], atol=1e-9)
    assert travelled > 0.3 and abs(p.goal[0] - (travelled + 1.0)) < 0.05


def test_constant_velocity_forecast_of_a_static_box_stays_put_in_the_world_while_the_robot_drives():
    p = planner(obstacle_predictor='constant_velocity', camera_pitch=0.0)   # pitch as the synthetic camera's
    camera_320, empty = CAMERA.scaled_to(320, 240), [[] for _ in range(10)]
    box = np.array([2.5, 0.6])                 # start frame, beside the path
    for i in range(28):                        # the empty floor for 2 s (the background), then the box
        t = 0.1 * i
        x, y, _ = relative_pose(np.array([*box, 0.0]), p.pose_at(t))
        p.observe(CameraFrame(t, render(camera_320, [Box(x, y)] if i >= 20 else [])))
        p.on_prediction(prediction(CAMERA, empty, stamp=t), t)
        p.step(t)
        if i == 20:
            seen_from = p.pose.copy()
    assert p.pose[0] - seen_from[0] > 0.2      # the robot drove while it watched the box
    assert p.forecast is not None
    for k in (0, 9):                           # where the planner puts the forecast: the box, not nearer
        x, y = np.median(p.forecast.points[k], axis=0)
        c, s = np.cos(p.forecast_pose[2]), np.sin(p.forecast_pose[2])
        world = p.forecast_pose[:2] + [c * x - s * y, s * x + c * y]
        assert np.hypot(*(world - box)) < 0.1, f'step {k}: predicted at {world}, the box stands at {box}'


def test_no_fresh_prediction_stops_the_robot_and_fresh_ones_resume():
    p = planner()
    run = drive(p, CAMERA, lambda t: [], cycles=15)
    assert run.statuses[-1] == 'ok' and run.commands[-1, 0] > 0.1
    last = run.times[-1]
    assert p.step(last + 0.3).status == 'ok'                         # within prediction_timeout: keeps planning
    stopped = p.step(last + 0.6)
    assert stopped.status == 'stale' and stopped.command == (0.0, 0.0)
    assert stopped.prediction_stamp is None                          # a stop is planned on no prediction
    p.on_prediction(prediction(CAMERA, [[] for _ in range(10)], stamp=last + 0.7), last + 0.7)
    resumed = p.step(last + 0.7)
    assert resumed.status == 'ok' and resumed.command[0] > 0.0
    assert resumed.prediction_stamp == last + 0.7                    # the plan says which prediction it came from


def feed(p: MpcPlanner, times: Sequence[float], stamps: Sequence[float] | None = None) -> list[str]:
    """An empty scene: one prediction (stamped `stamps`, default the node time) and one cycle per node time."""
    statuses = []
    for now, stamp in zip(times, times if stamps is None else stamps, strict=True):
        p.on_prediction(prediction(CAMERA, [[] for _ in range(10)], stamp=float(stamp)), float(now))
        statuses.append(p.step(float(now)).status)
    return statuses


def test_after_the_clock_goes_back_the_new_stream_is_taken_and_the_watchdog_still_stops_the_robot():
    p = planner()
    assert feed(p, 100.0 + 0.1 * np.arange(15))[-1] == 'ok'    # a replay at t = 100 s, then restarted at 0
    assert p.restarts == 0
    statuses = feed(p, 0.1 * np.arange(10))
    assert p.restarts == 1 and 'clock went back' in p.restart_reason
    assert statuses[-1] == 'ok' and p.forecast is not None and p.forecast.stamp == 0.9   # the new stream's
    assert p.step(1.2).status == 'ok'
    assert p.step(1.5).status == 'stale'                          # its newest prediction is 0.6 s old
    assert p.step(1.6).command == (0.0, 0.0)
    assert feed(p, [1.7, 1.8])[-1] == 'ok' and p.restarts == 1   # and resumes on fresh ones


def test_predictions_stamped_well_before_the_newest_are_a_new_stream():
    p = planner()
    feed(p, 0.1 * np.arange(10))                                  # newest prediction stamped 0.9
    feed(p, [1.0], stamps=[0.6])                                  # 0.3 s older: reordered delivery, ignored
    assert p.restarts == 0 and p.prediction_stamp == 0.9
    feed(p, [1.0], stamps=[0.3])                                  # 0.6 s older (> prediction_timeout): restarted
    assert p.restarts == 1 and p.prediction_stamp == 0.3          # taken, not ignored until 0.9 comes round
    assert p.step(1.0).status == 'stale'                          # though 0.7 s old: the watchdog still stops


def test_without_camera_info_or_before_the_background_is_known_the_robot_waits():
    p = MpcPlanner(PlannerConfig())
    p.on_prediction(prediction(CAMERA, [[] for _ in range(10)], stamp=0.0), 0.0)
    assert p.step(0.0).status == 'no_camera_info'
    p.set_camera(CAMERA.K, CAMERA.width, CAMERA.height)
    p.on_prediction(prediction(CAMERA, [[] for _ in range(10)], stamp=0.1), 0.1)
    plan = p.step(0.1)
    assert plan.status == 'warming_up' and plan.command == (0.0, 0.0)


def test_same_seed_same_plan():
    a = drive(planner(seed=7), CAMERA, crossing_box, cycles=12)
    b = drive(planner(seed=7), CAMERA, crossing_box, cycles=12)
    assert np.array_equal(a.commands, b.commands)


def ready(p: MpcPlanner, t: float = 0.0) -> float:
    """Warm the planner's background up on an empty floor; the time after."""
    for i in range(6):
        t = 0.1 * i
        p.on_prediction(prediction(CAMERA, [[] for _ in range(10)], stamp=t), t)
    return t


def test_odometry_is_the_pose_and_the_goal_moves_into_its_frame_when_it_first_comes():
    p = planner(goal_x=2.0)
    t = ready(p)
    p.on_odometry(t, (5.0, 1.0, np.pi / 2), 0.0, 0.0)       # the robot stands at (5, 1) in odom, facing +y
    p.step(t)
    assert p.pose_source(t) == 'odometry'
    np.testing.assert_allclose(p.pose, [5.0, 1.0, np.pi / 2], atol=1e-9)
    np.testing.assert_allclose(p.goal, [5.0, 3.0], atol=1e-9)   # 2 m ahead, as given at start-up
    np.testing.assert_allclose(p.goal_in_robot_frame(), [2.0, 0.0], atol=1e-9)
    p.on_odometry(t + 0.1, (5.0, 2.0, np.pi / 2), 0.5, 0.0)    # odometry says it moved 1 m: so it did
    p.step(t + 0.1)
    np.testing.assert_allclose(p.goal_in_robot_frame(), [1.0, 0.0], atol=1e-9)
    p.set_goal_in_odometry_frame(6.0, 2.0)                     # 1 m along +x in odom: to the robot's right
    np.testing.assert_allclose(p.goal_in_robot_frame(), [0.0, -1.0], atol=1e-9)


def test_a_goal_in_the_odometry_frame_waits_for_the_first_odometry():
    p = planner()
    p.set_goal_in_odometry_frame(1.0, 1.0)
    assert p.pending_odom_goal is not None
    p.on_odometry(0.0, (1.0, 0.0, 0.0), 0.0, 0.0)
    np.testing.assert_allclose(p.goal_in_robot_frame(), [0.0, 1.0], atol=1e-9)


def test_without_fresh_odometry_the_planner_dead_reckons_from_the_last_pose():
    p = planner(odom_timeout=0.3)
    t = ready(p)
    p.on_odometry(t, (1.0, 0.0, 0.0), 0.0, 0.0)
    p.step(t)
    for i in range(1, 10):   # odometry stops; fresh predictions keep the robot driving
        now = t + 0.1 * i
        p.on_prediction(prediction(CAMERA, [[] for _ in range(10)], stamp=now), now)
        p.step(now)
    assert p.pose_source(t + 0.9) == 'dead_reckoning'
    assert p.pose[0] > 1.1, 'dead reckoning of its commands moved it on from the last odometry'
    with_nan = planner()
    try:
        with_nan.on_odometry(0.0, (np.nan, 0.0, 0.0), 0.0, 0.0)
        raise AssertionError('NaN odometry accepted')
    except ValueError:
        pass


def test_the_plan_reaches_past_the_forecast_and_obstacles_move_on_in_it():
    p = planner(time_steps=30, model_dt=0.1, camera_pitch=0.0)   # pitch as the synthetic camera's
    frames = [[Box(1.5, 0.6 - 0.03 * (k + 1))] for k in range(10)]   # a box crossing at 0.3 m/s
    t = ready(p)
    t += 0.1
    p.on_prediction(prediction(CAMERA, frames, stamp=t), t)
    plan = p.step(t)
    assert plan.controls.shape == (30, 2)
    assert p.cost_map is not None and p.cost_map.cost.shape[0] >= 35, '3 s of plan + the watchdog grace'
    assert centre(p, 9) - centre(p, 29) == pytest.approx(0.3 * 2.0, abs=0.1), \
        'moved on at its velocity past the forecast'



def test_an_obstacle_the_predicted_frames_lose_stays_in_their_own_layers():
    # predicted frames that have a standing box for their first four frames and then lose it (the network blurs
    # it away as it comes alongside): the layers of the frames that lost it still have it where the first frame
    # did, as do those past the forecast
    p = planner(time_steps=30, model_dt=0.1, camera_pitch=0.0)
    t = ready(p) + 0.1
    p.on_prediction(prediction(CAMERA, [[Box(1.5, 0.3)] if k < 4 else [] for k in range(10)], stamp=t), t)
    assert p.cost_map is not None
    cells = [np.argwhere(p.cost_map.cost[layer] >= 1.0).mean(axis=0) for layer in (0, 6, 9, 20)]
    for layer_cells in cells[1:]:
        assert layer_cells == pytest.approx(cells[0], abs=1.0), 'held where the first frame had it'


@pytest.mark.parametrize('extrapolation, moved', [('constant_velocity', 0.0), ('tracked', 0.3 * 2.9)])
def test_tracked_extrapolation_moves_on_an_obstacle_that_each_prediction_holds_still(extrapolation, moved):
    # predictions that keep a crossing box where it is now in all their frames (a predictor that under-moves it),
    # while from one prediction to the next it really moves at 0.3 m/s: the forecast's own velocity is zero, its
    # track over the predictions' first frames is not, and past the forecast the box goes on from where the track
    # has it (2.9 s after the first frame at layer 29), not from where the last frame left it
    p = planner(time_steps=30, model_dt=0.1, camera_pitch=0.0, obstacle_extrapolation=extrapolation)
    t = ready(p)
    for i in range(6):
        t += 0.1
        p.on_prediction(prediction(CAMERA, [[Box(1.5, 0.6 - 0.03 * i)] for _ in range(10)], stamp=t), t)
    assert centre(p, 9) - centre(p, 29) == pytest.approx(moved, abs=0.1)


@pytest.mark.parametrize('first_held', [4, 0])
def test_frames_the_predictors_fallback_held_are_no_forecast_the_crosser_moves_on_through_them(first_held):
    # a box crossing at 0.3 m/s; the predictor's fallback held the newest camera frame from frame `first_held` on
    # (there the box stands where it is now). Those frames are not the model's: the forecast ends before them and
    # the cost map moves the box on through their layers, from the model's frames (4) or along its track over the
    # predictions' first frames (0: even the first frame was held), not back to where it is now
    p = planner(time_steps=30, model_dt=0.1, camera_pitch=0.0)
    t = ready(p)
    held = np.arange(10) >= first_held
    for i in range(6):
        t += 0.1
        now = 0.6 - 0.03 * i
        frames = [[Box(1.5, now if held[k] else now - 0.03 * (k + 1))] for k in range(10)]
        p.on_prediction(replace(prediction(CAMERA, frames, stamp=t), held=held), t)
    assert p.forecast is not None and p.forecast.horizon == max(1, first_held)
    assert p.believed is not None and p.believed.horizon == 10
    assert centre(p, 0) - centre(p, 9) == pytest.approx(0.3 * 0.9, abs=0.08), 'moving on through the held layers'
    assert np.median(p.believed.points[9][:, 1]) == pytest.approx(0.6 - 0.03 * 5 - 0.3, abs=0.08), \
        'the forecast as the planner has it, at its tenth frame'


def drive_with_oracle(config: PlannerConfig, obstacle_at, radius=0.2, cycles=160, forecast_at=None
                      ) -> tuple[np.ndarray, float, str]:
    """The planner with a perfect forecast of one round obstacle at obstacle_at(t) (world frame), or the forecast
    forecast_at(t, dt) made at t of where it is dt later; the robot executes its commands exactly. → the poses, the
    smallest centre distance to the obstacle, the last status."""
    forecast_at = forecast_at or (lambda t, dt: obstacle_at(t + dt))
    oracle = OraclePredictor(config)
    p = MpcPlanner(config, oracle)
    p.set_camera(CAMERA.K, CAMERA.width, CAMERA.height)
    poses, gaps, status = [], [], ''
    for i in range(cycles):
        t = 0.1 * i
        future = [relative_pose(np.array([*forecast_at(t, 0.1 * (k + 1)), 0.0]), p.pose_at(t))[:2]
                  for k in range(config.horizon)]
        oracle.set_future(np.array(future)[:, None, :], np.array([radius]))
        p.on_prediction(prediction(CAMERA, [[] for _ in range(config.horizon)], stamp=t), t)
        status = p.step(t).status
        poses.append(p.pose.copy())
        gaps.append(np.hypot(*(p.pose[:2] - obstacle_at(t + 0.1))))
    return np.array(poses), float(min(gaps)), status


def test_an_obstacle_parked_on_the_path_is_driven_round_and_the_goal_reached():
    config = PlannerConfig(goal_x=3.0, goal_y=0.0, samples=1000)
    parked = lambda t: (1.5, 0.0)   # noqa: E731
    poses, closest, status = drive_with_oracle(config, parked)
    assert closest > config.robot_radius + 0.2 and status == 'goal_reached'
    # without the route round (the path never counts as blocked) it waits behind the obstacle: a local minimum
    poses, closest, status = drive_with_oracle(replace(config, path_max_occupancy=1.0), parked)
    assert poses[:, 0].max() < 1.5 and status == 'ok'


def test_an_obstacle_that_stays_where_every_forecast_has_it_leave_is_driven_round_after_detour_patience():
    """A crosser stopped on the path, each forecast sending it off again: the path is blocked now but clear by the
    plan's end, so without patience the route round is not taken and the robot waits for it; with the default
    detour_patience it goes round. (The forecast's velocity believed past it: a track over the forecasts' first
    frames, the default obstacle_extrapolation, sees that it does not move and goes round without patience.)"""
    config = PlannerConfig(goal_x=3.0, goal_y=0.0, samples=1000, obstacle_extrapolation='constant_velocity')
    parked = lambda t: (1.5, 0.0)   # noqa: E731
    leaving = lambda t, dt: (1.5, min(0.5 * dt, 0.5))   # noqa: E731 - off the path within a second, every time anew
    poses, _, status = drive_with_oracle(replace(config, detour_patience=0.0), parked, forecast_at=leaving)
    assert poses[:, 0].max() < 1.5 and status == 'ok'
    assert config.detour_patience > 0.0
    poses, closest, status = drive_with_oracle(config, parked, forecast_at=leaving)
    assert closest > config.robot_radius + 0.2 and status == 'goal_reached'


def test_a_goal_beside_an_obstacle_is_reached():
    """The goal 0.45 m from a parked obstacle's centre, inside its inflation: only collisions count there."""
    config = PlannerConfig(goal_x=2.0, goal_y=0.0, samples=1000)
    beside = lambda t: (2.3, 0.33)   # noqa: E731
    _, closest, status = drive_with_oracle(config, beside)
    assert status == 'goal_reached' and closest > config.robot_radius + 0.2
    inflation_everywhere = replace(config, obstacles=replace(config.obstacles, near_goal_distance=0.0))
    _, _, status = drive_with_oracle(inflation_everywhere, beside)
    assert status == 'ok'


def test_an_obstacle_driving_at_the_robot_is_escaped_by_turning_away():
    """Head on at 0.25 m/s from 1.2 m, faster than the robot can reverse: only turning away and driving off saves it,
    and noise around the last plan does not find that; the turn primitives do."""
    config = PlannerConfig(goal_x=3.0, goal_y=0.0, samples=1000)
    oncoming = lambda t: (max(1.2 - 0.25 * t, -2.0), 0.0)   # noqa: E731
    _, closest, _ = drive_with_oracle(config, oncoming, cycles=100)
    assert closest > config.robot_radius + 0.2
    _, closest, _ = drive_with_oracle(replace(config, turn_primitives=False), oncoming, cycles=100)
    assert closest <= config.robot_radius + 0.2                      # without them: it is run into


@pytest.mark.parametrize('x, y', [(np.nan, 0.0), (0.0, np.inf), (1e39, 0.0), (2e6, -2e6)])
def test_a_goal_with_nan_or_beyond_any_robots_reach_is_refused_and_the_old_one_kept(x, y):
    p = planner()
    with pytest.raises(ValueError, match='goal'):
        p.set_goal(x, y)
    with pytest.raises(ValueError, match='goal'):
        p.set_goal_in_odometry_frame(x, y)
    assert np.allclose(p.goal_in_robot_frame(), [3.0, 0.0])


@pytest.mark.parametrize('pose, v, w', [((1e39, 0.0, 0.0), 0.0, 0.0), ((0.0, -2e6, 0.0), 0.0, 0.0),
                                        ((0.0, 0.0, 0.0), 1e300, 0.0), ((0.0, 0.0, 0.0), 0.0, -1e3)])
def test_odometry_beyond_any_robots_reach_or_speed_is_refused(pose, v, w):
    p = planner()
    with pytest.raises(ValueError, match='odometry'):
        p.on_odometry(0.0, pose, v, w)
    assert p.odometry is None


def test_a_plan_that_comes_out_nan_is_zero_velocity_never_a_nan_command():
    p = planner()
    drive(p, CAMERA, lambda t: [], cycles=10)   # planning by now
    assert p.optimizer is not None
    optimize = p.optimizer.optimize

    def broken(*args):
        plan = optimize(*args)
        plan.controls[:] = np.nan
        return plan
    p.optimizer.optimize = broken   # type: ignore[method-assign]
    run = drive(p, CAMERA, lambda t: [], cycles=3)
    assert run.statuses == ['non_finite'] * 3 and not run.commands.any()


class Recording:
    """An obstacle predictor that sees nothing and records where the planner says the camera is for each frame."""
    name = 'recording'

    def __init__(self) -> None:
        self.egos: list = []

    def observe(self, frame, camera) -> None:
        pass

    def forecast(self, prediction, camera, ego=None):
        self.egos.append(ego)
        return ObstacleForecast.empty(prediction.stamp, prediction.frame_period, len(prediction.frames))


def test_a_prediction_conditioned_on_a_plan_is_placed_where_that_plan_goes_not_where_the_planner_would():
    recording = Recording()
    p = MpcPlanner(PlannerConfig(goal_x=3.0, samples=200), recording)
    p.set_camera(CAMERA.K, CAMERA.width, CAMERA.height)
    p.on_odometry(0.0, (0.0, 0.0, 0.0), 0.0, 0.0)
    frames = prediction(CAMERA, [[]] * 10, 0.0)
    p.on_prediction(frames, now=0.0)                                     # not conditioned: the planner's own plan
    p.step(0.05)
    planned = np.tile([0.2, 0.5], (len(frames.frames), 1))              # what the predictor was told the robot does
    p.on_prediction(replace(prediction(CAMERA, [[]] * 10, 0.1), planned=planned), now=0.1)
    assert recording.egos[0].future.shape == recording.egos[1].future.shape == (10, 3)
    assert not recording.egos[0].future.any()                           # before its first plan the robot stands
    np.testing.assert_allclose(recording.egos[1].future, future_poses(planned, frames.frame_period))
    assert (p.accepted, p.conditioned) == (2, 1)


@pytest.mark.parametrize('extrapolation', ['tracked', 'constant_velocity'])
def test_a_crosser_that_leaves_the_view_is_remembered_moving_on_along_its_track(extrapolation):
    """Predicted frames lose a crosser as it leaves the view (their last frames no longer have it); the memory keeps
    it out of view. Tracked, it is remembered moving on along its track over the forecasts' first frames, not
    standing at the edge of the view where the frames lost it (the memory took it before the track until
    2026-12-24); with the forecast's own velocity (none, for a lost obstacle) it stays where it was last seen."""
    p = planner(obstacle_extrapolation=extrapolation)
    velocities = []   # of the remembered obstacles, cycle by cycle, as the robot drives past the crossing box
    for i in range(45):
        t = 0.1 * i
        here = p.pose_at(t)
        seen = [[Box(*(float(v) for v in relative_pose(np.array([b.x, b.y, 0.0]), here)[:2]))
                 for b in crossing_box(t + 0.1 * (k + 1))] for k in range(p.config.horizon)]
        p.on_prediction(prediction(CAMERA, seen, stamp=t), t)
        p.step(t)
        velocities += [o.velocity for o in p.remembered]
    assert velocities, 'the crosser left the view and is remembered'
    vy = np.array(velocities)[:, 1]   # it crosses to the right (−y) at 0.5 m/s
    assert (vy < -0.1).all() if extrapolation == 'tracked' else (vy == 0.0).all()


@pytest.mark.parametrize('first_held', [0, 3])
def test_a_crosser_in_forecasts_cut_short_by_held_frames_is_remembered_moving_on_along_its_track(first_held):
    """The predictor's fallback held every frame (0: a forecast of one frame, the camera's, with no motion of its
    own) or all from the fourth (3: three frames of the model's, which under-move the crosser) while a crosser
    leaves the view: the memory moves it on along its track over the forecasts' first frames, as it does one the
    frames lost, not standing where it was last seen."""
    p = planner()
    held, velocities = np.arange(p.config.horizon) >= first_held, []
    for i in range(45):
        t = 0.1 * i
        here = p.pose_at(t)
        now = [Box(*(float(v) for v in relative_pose(np.array([b.x, b.y, 0.0]), here)[:2])) for b in crossing_box(t)]
        p.on_prediction(replace(prediction(CAMERA, [now] * p.config.horizon, stamp=t), held=held), t)
        p.step(t)
        velocities += [o.velocity for o in p.remembered]
    assert velocities, 'the crosser left the view and is remembered'
    assert (np.array(velocities)[:, 1] < -0.1).all(), 'moving on to the right (−y) at 0.5 m/s'


def test_an_obstacle_the_forecast_has_throughout_is_remembered_as_the_forecast_moves_it_not_along_its_track():
    """From one prediction to the next a box has come on at 0.3 m/s, and the newest predictions have it stop where it
    is (all their frames hold it): past the forecast `tracked` moves it on along its track, but what the memory
    takes of it (to keep once it is out of view) is what the forecast says of an obstacle it has to its last frame:
    standing there; only one the frames lost gets its track (test above). A truth-fed planner does best so
    (docs/closed_loop.md: the in-view oracle on `maneuver`, 83 of 100 against 69 with the track)."""
    p = planner(time_steps=30, model_dt=0.1, camera_pitch=0.0)
    assert p.config.obstacle_extrapolation == 'tracked'
    t = ready(p)
    for i in range(6):
        t += 0.1
        p.on_prediction(prediction(CAMERA, [[Box(1.5, 0.6 - 0.03 * i)] for _ in range(10)], stamp=t), t)
    remembered, = p.memory.obstacles   # in the odometry frame, the robot standing at its origin
    assert remembered.velocity == pytest.approx([0.0, 0.0], abs=1e-9)
    assert remembered.points.mean(axis=0) == pytest.approx([1.5, 0.6 - 0.03 * 5], abs=0.1)
    # while the cost map moves it on along its track past the forecast
    assert centre(p, 9) - centre(p, 29) == pytest.approx(0.3 * 2.9, abs=0.1)
