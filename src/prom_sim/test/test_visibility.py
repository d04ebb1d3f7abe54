"""The camera model agrees with what MuJoCo renders: the mover is in the frames where its projected pose says."""
from __future__ import annotations

import math

import cv2
import numpy as np
import pytest
from prom_common.camera import CameraModel, rescale_pixels
from prom_common.footage import camera_from_manifest, camera_to_manifest, load_dataset
from prom_sim.camera import sim_camera
from prom_sim.environments import ENVIRONMENTS
from prom_sim.robot import BODY_HEIGHT
from prom_sim.scene import RobotSpec, Scene, SceneSpec


def _grey(rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.int16)


def _render(style: str, camera: CameraModel, pose: tuple[float, float, float]) -> np.ndarray:
    with Scene(SceneSpec(style=ENVIRONMENTS[style], robots=(RobotSpec('mover', pose),), camera=camera)) as scene:
        return scene.render()


def test_optical_axis_projects_to_the_principal_point():
    cam = sim_camera(320, 240, pitch_deg=0.0)
    u, v = cam.project(np.array([[3.0, 0.0, cam.position[2]]]))[0]
    assert (u, v) == pytest.approx((cam.cx, cam.cy))
    left = cam.project(np.array([[3.0, 1.0, 0.3]]))[0]
    assert left[0] < cam.cx  # +y (left of the robot) is on the image's left
    assert np.isnan(cam.project(np.array([[-1.0, 0.0, 0.3]]))).all()  # behind the camera


def test_manifest_round_trip_keeps_the_camera():
    cam = sim_camera(160, 120, pitch_deg=5.0)
    again = camera_from_manifest(camera_to_manifest(cam))
    pts = np.array([[1.0, 0.5, 0.1], [2.5, -0.7, 0.0]])
    assert np.allclose(again.project(pts), cam.project(pts))


POSES = [(1.0, 0.8, 0.3), (1.5, -0.8, 2.0), (2.0, 0.0, -1.0), (0.6, -0.45, 1.2)]


@pytest.mark.parametrize('style', ['sim_lab', 'atrium_day', 'atrium_night', 'pavement', 'airstrip'])
def test_mover_pixels_are_where_the_projected_pose_says(style):
    cam = sim_camera(160, 120)
    with Scene(SceneSpec(style=ENVIRONMENTS[style], robots=(RobotSpec('mover', POSES[0]),), camera=cam)) as scene:
        scene.set_pose('mover', (-20.0, 0.0, 0.0))  # far behind the camera
        background = _grey(scene.render())
        for pose in POSES:
            scene.set_pose('mover', pose)
            foreground = np.abs(_grey(scene.render()) - background) > 25
            u, v = cam.project(np.array([[pose[0], pose[1], BODY_HEIGHT / 2]]))[0]
            ui, vi = int(round(u)), int(round(v))
            assert foreground[vi - 1:vi + 2, max(ui - 1, 0):ui + 2].all(), f'no mover at its projection {pose}'
            # The robot's apparent body is around that point: a box of half its apparent radius is all but full.
            r = max(1, int(0.5 * cam.fx * 0.17 / math.hypot(pose[0], pose[1])))
            box = foreground[max(vi - r, 0):vi + r + 1, max(ui - r, 0):ui + r + 1]
            assert box.mean() > 0.8, pose


def test_loaded_dataset_positions_point_at_the_mover(tiny_paper, tmp_path):
    """Through the whole pipeline: generator -> FFV1 -> loader (grey, 64×64) -> mover_px."""
    videos = load_dataset(tiny_paper, size=(64, 64), cache_dir=tmp_path)
    cam = camera_from_manifest(videos[0].meta['camera'])
    bg_rgb = _render('sim_lab', cam, (-20.0, 0.0, 0.0))
    background = cv2.cvtColor(cv2.resize(cv2.cvtColor(bg_rgb, cv2.COLOR_RGB2BGR), (64, 64),
                                         interpolation=cv2.INTER_AREA), cv2.COLOR_BGR2GRAY).astype(np.int16)
    checked = 0
    for video in videos:
        for k in range(len(video)):
            u, v = video.mover_px[k]
            if not np.isfinite(u):
                continue
            ui, vi = int(round(u)), int(round(v))
            diff = np.abs(video.frames[k, 0].astype(np.int16) - background)
            assert diff[vi, ui] > 25, f'{video.name} frame {k}: no mover at ({u:.1f}, {v:.1f})'
            checked += 1
    assert checked > 0.9 * sum(len(v) for v in videos)


def test_rescaled_pixels_follow_opencv_resize():
    assert rescale_pixels(np.array([[-0.5, -0.5], [319.5, 239.5]]), (320, 240), (64, 64)) == pytest.approx(
        np.array([[-0.5, -0.5], [63.5, 63.5]]))
