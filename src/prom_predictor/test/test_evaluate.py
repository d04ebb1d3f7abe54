"""Evaluation finds the mover where it is, and scores every horizon of every predictor."""
from __future__ import annotations

import json

import numpy as np
from prom_predictor.evaluate import foreground_position, main, position_error


def _frame_with_square(u0, v0, size=32, side=4):
    bg = np.full((1, size, size), 0.2, np.float32)
    frame = bg.copy()
    frame[0, v0:v0 + side, u0:u0 + side] = 0.9
    return frame, bg


def test_foreground_centroid_is_the_square_centre():
    frame, bg = _frame_with_square(10, 5)
    np.testing.assert_allclose(foreground_position(frame, bg), [11.5, 6.5])
    assert np.isnan(foreground_position(bg, bg)).all()  # nothing moved: no position, not (0, 0)


def test_position_error_is_the_displacement():
    a, bg = _frame_with_square(10, 5)
    b, _ = _frame_with_square(13, 9)
    dist, found = position_error(b[None], a[None], bg)
    np.testing.assert_allclose(dist, [5.0])
    assert found.all()


def test_evaluate_writes_tables_plots_and_json(tmp_path):
    out = tmp_path / 'res' / 'syn'
    assert main(['--synthetic', '8', '--test-step', '3', '--threads', '1', '--out', str(out)]) == 0
    result = json.loads(out.with_suffix('.json').read_text())
    copy_last = result['models']['copy_last']
    assert len(copy_last['ssim']) == len(copy_last['psnr']) == len(copy_last['position_error_px']) == 10
    # The square keeps moving: copying the last frame gets worse with the horizon.
    assert copy_last['mse'][-1] > copy_last['mse'][0] and copy_last['position_error_px'][-1] > 2.0
    assert result['estimator_vs_manifest_px']['median'] < 1.0  # the estimator finds the drawn square
    assert '| copy_last |' in out.with_suffix('.md').read_text()
    for suffix in ('ssim', 'psnr', 'position', 'filmstrip'):
        assert (tmp_path / 'res' / f'syn_{suffix}.png').stat().st_size > 1000
