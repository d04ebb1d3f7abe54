"""Foreground model: the background estimate, the foreground mask and the ground contact of obstacles."""
from __future__ import annotations

import warnings

import numpy as np
from mpc_planner.foreground import (
    BackgroundModel,
    MovingBackground,
    blob_bottom_centre,
    drop_low,
    foreground_mask,
    ground_contacts,
)
from mpc_planner.optimizer import relative_pose
from prom_common.floor_warp import warp
from prom_testing.boxes import Box, camera_64, render


def test_median_background_drops_a_moving_obstacle():
    camera = camera_64()
    background = BackgroundModel(9)
    for i in range(9):
        background.update(render(camera, [Box(1.2, -0.8 + 0.2 * i)]))
    empty = render(camera, [])
    estimate = background.estimate()
    assert estimate is not None
    assert np.abs(estimate - empty).max() == 0


def test_background_is_exactly_the_median_of_the_last_frames_as_they_come_and_go():
    rng = np.random.default_rng(0)
    for capacity in (1, 2, 9, 30):
        background, seen = BackgroundModel(capacity), []
        for i in range(70):   # random frames, flat ones (every value tied) and the extremes 0 and 255
            frame = rng.integers(0, 256, (12, 9), dtype=np.uint8) if i % 5 else \
                np.full((12, 9), [0, 255, 7][i % 3], np.uint8)
            background.update(frame)
            seen.append(frame)
            assert np.array_equal(background.estimate(), np.median(seen[-capacity:], axis=0).astype(np.float32))
    background.update(np.zeros((4, 4), np.uint8))   # a new size starts afresh
    assert len(background) == 1 and background.estimate().shape == (4, 4)


def test_ground_contact_of_a_box_projects_back_to_where_it_stands():
    camera = camera_64()
    frame = render(camera, [Box(1.5, 0.2, width=0.4)])
    mask = foreground_mask(frame, render(camera, []).astype(np.float32), threshold=30, min_blob_pixels=3)
    floor = camera.pixel_to_floor(ground_contacts(mask))
    assert np.isfinite(floor).all()
    # within one 64-pixel row of range and the box's width sideways
    assert np.abs(floor[:, 0] - 1.5).max() < 0.15
    assert floor[:, 1].min() > 0.2 - 0.25 and floor[:, 1].max() < 0.2 + 0.25
    centre = camera.pixel_to_floor(blob_bottom_centre(mask))[0]
    np.testing.assert_allclose(centre, [1.5, 0.2], atol=0.15)


def test_specks_smaller_than_min_blob_pixels_are_not_foreground():
    background = np.full((64, 64), 110.0, dtype=np.float32)
    frame = np.full((64, 64), 110, dtype=np.uint8)
    frame[40, 10] = 0               # one-pixel speck
    frame[50:54, 30:34] = 0         # a 16-pixel blob
    mask = foreground_mask(frame, background, threshold=30, min_blob_pixels=3)
    assert not mask[40, 10] and mask[50:54, 30:34].all() and mask.sum() == 16


def test_what_is_lower_than_min_obstacle_height_is_dropped_and_a_robot_is_kept():
    """A 0.4 m box, a flat 2 cm patch on the floor (debris) and a painted stripe running across the view (a marking
    whose blob is as tall as the box's, column by column only two pixels): only the box is an obstacle."""
    camera = camera_64(pitch=0.14)
    box, patch = Box(1.5, 0.4, height=0.4), Box(1.2, -0.3, width=0.3, height=0.02)
    empty = render(camera, []).astype(np.float32)
    frame = render(camera, [box, patch])
    for u in range(30):                                         # from 1.06 m ahead (row 40) to 0.55 m (row 55)
        frame[40 + u // 2:42 + u // 2, u] = 230
    both = foreground_mask(frame, empty, threshold=30, min_blob_pixels=3)
    only_box = foreground_mask(render(camera, [box]), empty, threshold=30, min_blob_pixels=3)
    assert both.sum() > only_box.sum() > 0                       # the patch is foreground by itself
    np.testing.assert_array_equal(drop_low(both, camera, 0.1), only_box)
    np.testing.assert_array_equal(drop_low(both, camera, 0.0), both)   # 0: every blob
    assert not drop_low(both, camera, 0.5).any()          # taller than the box: nothing is left


def test_the_moving_background_is_the_median_of_what_each_pixel_saw():
    """Each pixel's background is the median of the remembered views that saw it (even and odd counts alike), and
    unknown (NaN) where fewer than MIN_VIEWS did: the views turn, so pixels near the edges are seen by fewer."""
    camera = camera_64()
    rng = np.random.default_rng(1)
    for n in (1, 2, 4, 5):
        background = MovingBackground(capacity=n)
        poses = [np.array([0.05 * i, 0.0, 0.15 * (i - n // 2)]) for i in range(n)]
        for pose in poses:
            background.update(rng.integers(0, 256, (64, 64), dtype=np.uint8), pose)
        here = np.array([0.1, 0.0, 0.05])
        views = np.stack([warp(frame.astype(np.float32), camera, tuple(relative_pose(here, pose)), outside=np.nan)
                          for frame, pose in background.frames])
        seen_by = np.count_nonzero(~np.isnan(views), axis=0)
        assert len(set(seen_by.ravel())) > 1 or n == 1, 'the turns leave some pixels to fewer views'
        with np.errstate(all='ignore'), warnings.catch_warnings():
            warnings.simplefilter('ignore', RuntimeWarning)
            expected = np.where(seen_by >= min(MovingBackground.MIN_VIEWS, n), np.nanmedian(views, axis=0), np.nan)
        np.testing.assert_array_equal(background.estimate(here, camera), expected.astype(np.float32))
