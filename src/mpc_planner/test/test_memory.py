"""Obstacles past the forecast and out of view: split into obstacles with their velocities, remembered in the world
while the camera cannot see them, forgotten when it sees they are gone or after the timeout."""
from __future__ import annotations

import numpy as np
import pytest
from mpc_planner.data import ObstacleForecast
from mpc_planner.memory import Obstacle, ObstacleMemory, ObstacleTracks, clusters, first_frame_centres, obstacles_of


def ring(centre: tuple[float, float], radius: float = 0.17) -> np.ndarray:
    angles = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    return np.asarray(centre) + radius * np.column_stack([np.cos(angles), np.sin(angles)])


def test_points_split_into_obstacles():
    points = np.concatenate([ring((1.0, 0.0)), ring((1.0, 1.5)), [[3.0, -1.0]]])
    assert sorted(len(c) for c in clusters(points)) == [1, 12, 12]
    assert clusters(np.zeros((0, 2))) == []


def test_each_obstacle_gets_the_velocity_it_has_over_the_forecast():
    # one robot crossing right to left at 0.2 m/s, one standing still; 10 frames of 0.1 s
    points = [np.concatenate([ring((1.5, -0.5 + 0.02 * (k + 1))), ring((2.5, 1.0))]) for k in range(10)]
    forecast = ObstacleForecast(5.0, 0.1, points, np.zeros(10), np.zeros(10))
    obstacles = sorted(obstacles_of(forecast), key=lambda o: o.points[:, 0].mean())
    assert len(obstacles) == 2
    assert obstacles[0].velocity == pytest.approx([0.0, 0.2], abs=1e-6)
    assert obstacles[1].velocity == pytest.approx([0.0, 0.0], abs=1e-6)
    assert obstacles[0].time == pytest.approx(6.0)
    later = obstacles[0].at(7.0)
    assert later.mean(axis=0) == pytest.approx([1.5, -0.3 + 0.2], abs=1e-6)
    assert np.array_equal(obstacles[0].at(7.0, extrapolate=False), obstacles[0].points)


def test_an_obstacle_the_predicted_frames_lose_before_their_last_is_still_an_obstacle():
    # a crosser beside the robot that the predicted frames lose after the fourth (it leaves the view, or the
    # network blurs it away), and a standing one that they keep: both are obstacles, the lost one where the first
    # frame had it, at the first frame's time
    beside, ahead = ring((0.4, -0.5)), ring((2.5, 1.0))
    points = [np.concatenate([beside, ahead]) if k < 4 else ahead for k in range(10)]
    forecast = ObstacleForecast(5.0, 0.1, points, np.zeros(10), np.zeros(10), from_frames=True)
    obstacles = sorted(obstacles_of(forecast), key=lambda o: o.points[:, 0].mean())
    assert len(obstacles) == 2
    lost = obstacles[0]
    assert lost.points.mean(axis=0) == pytest.approx([0.4, -0.5]) and lost.time == pytest.approx(5.1)
    assert lost.origin == pytest.approx([0.4, -0.5]) and lost.velocity == pytest.approx([0.0, 0.0])
    assert obstacles[1].time == pytest.approx(6.0)
    # an extrapolation (constant velocity) whose track jumped: its last frame is its velocity, nothing was lost
    jump = [ring((0.4 + 3.0 * 0.1 * (k + 1), -0.5)) for k in range(10)]
    (moved,) = obstacles_of(ObstacleForecast(5.0, 0.1, jump, np.zeros(10), np.zeros(10)))
    assert moved.time == pytest.approx(6.0)


def test_out_of_view_obstacles_are_kept_moving_and_forgotten_after_the_timeout():
    memory = ObstacleMemory(timeout=2.0)
    beside = Obstacle(ring((0.0, 1.0)), np.array([0.1, 0.0]), time=1.0, seen=0.0)
    sees_ahead = lambda p: p[:, 0] > 0.5   # noqa: E731 - the camera sees x > 0.5 only
    assert memory.update([beside], 0.0, sees_ahead) == []   # nothing remembered yet; now it is
    kept = memory.update([], 1.0, sees_ahead)
    assert len(kept) == 1 and kept[0].at(2.0).mean(axis=0) == pytest.approx([0.1, 1.0])
    assert memory.update([], 1.9, sees_ahead) != []
    assert memory.update([], 2.5, sees_ahead) == [], 'forgotten 2 s after it was last forecast'


def test_an_obstacle_the_camera_sees_is_not_remembered_and_a_re_seen_one_is_not_doubled():
    memory = ObstacleMemory(timeout=5.0)
    ahead = Obstacle(ring((2.0, 0.0)), np.zeros(2), time=0.0, seen=0.0)
    memory.update([ahead], 0.0, lambda p: p[:, 0] > 0.5)
    assert memory.update([], 0.5, lambda p: p[:, 0] > 0.5) == [], 'in view and not forecast: it is gone'
    memory.update([ahead], 1.0, lambda p: p[:, 0] > 0.5)
    assert memory.update([ahead], 1.5, lambda p: p[:, 0] > 5.0) == [], 'forecast again: no second copy'


def test_rebase_moves_every_obstacle_into_the_new_frame():
    memory = ObstacleMemory(timeout=5.0)
    memory.update([Obstacle(np.array([[1.0, 0.0]]), np.array([1.0, 0.0]), 0.0, 0.0)], 0.0, lambda p: p[:, 0] > 9)
    memory.rebase(np.array([2.0, 0.0, np.pi / 2]))   # the old frame sits at (2, 0), turned 90° left
    moved = memory.obstacles[0]
    assert moved.points[0] == pytest.approx([2.0, 1.0]) and moved.velocity == pytest.approx([0.0, 1.0])


def test_a_track_over_the_forecasts_first_frames_gives_an_obstacle_the_velocity_its_frames_do_not_show():
    # predictions that hold a crosser still in their frames while it really moves at (0, 0.25) m/s, every 0.1 s:
    # the forecast's own velocity is zero, its track through the first frames says how it moves
    tracks = ObstacleTracks(5)
    for i in range(5):
        where = (2.0, -0.5 + 0.025 * i)
        forecast = ObstacleForecast(0.1 * i, 0.1, [ring(where)] * 10, np.zeros(10), np.zeros(10))
        (obstacle,) = obstacles_of(forecast)
        assert obstacle.velocity == pytest.approx([0.0, 0.0]) and obstacle.origin == pytest.approx(where)
        velocity = tracks.velocity(obstacle.origin, 0.1 * i + 0.1)
        assert (velocity is None) == (i < ObstacleTracks.MIN_POINTS - 1)
        tracks.add(0.1 * i + 0.1, first_frame_centres(forecast))
    assert velocity == pytest.approx([0.0, 0.25], abs=1e-9)
    # a centre farther than an obstacle could have moved is a new track; time going back clears them
    assert tracks.velocity(np.array([4.0, 2.0]), 0.6) is None
    tracks.add(0.0, np.zeros((0, 2)))
    assert len(tracks.history) == 1


def test_tracks_rebase_with_the_world_frame():
    tracks = ObstacleTracks(5)
    for i in range(3):
        tracks.add(0.1 * i, np.array([[1.0 + 0.03 * i, 0.0]]))
    tracks.rebase(np.array([0.0, 0.0, np.pi / 2]))   # the old frame turned a quarter to the left in the new one
    assert tracks.velocity(np.array([0.0, 1.09]), 0.3) == pytest.approx([0.0, 0.3], abs=1e-9)
