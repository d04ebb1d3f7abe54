"""Copy-last is the floor: it repeats the last frame for every horizon."""
from __future__ import annotations

import numpy as np
import pytest
from prom_predictor.baselines import BASELINES, OpticalFlow
from prom_predictor.errors import ConfigError


def test_copy_last_repeats_the_newest_frame():
    frames = np.random.default_rng(0).random((2, 4, 1, 8, 8)).astype(np.float32)
    predicted = BASELINES['copy_last'](3).predict(frames)
    assert predicted.shape == (2, 3, 1, 8, 8)
    for k in range(3):
        np.testing.assert_array_equal(predicted[:, k], frames[:, -1])


@pytest.mark.parametrize('pairs', [1, 3])
def test_optical_flow_carries_a_moving_texture_on_where_copy_last_leaves_it(pairs):
    rng = np.random.default_rng(1)
    texture = np.kron(rng.random((16, 24)), np.ones((4, 4))).astype(np.float32)   # (64, 96) blocky texture
    shift = 1   # pixels per frame, to the right
    frames = np.stack([texture[:, 16 - shift * t: 80 - shift * t] for t in range(10)])[None, :, None]
    truth = np.stack([texture[:, 16 - shift * (10 + k): 80 - shift * (10 + k)] for k in range(5)])
    flow = OpticalFlow(5, pairs=pairs).predict(frames)[0, :, 0]
    copy = BASELINES['copy_last'](5).predict(frames)[0, :, 0]
    inner = (slice(8, -8), slice(8, -8))   # away from the borders the warp replicates
    for k in range(5):
        flow_error = np.abs(flow[k][inner] - truth[k][inner]).mean()
        copy_error = np.abs(copy[k][inner] - truth[k][inner]).mean()
        assert flow_error < 0.5 * copy_error, f'step {k + 1}: flow {flow_error:.3f}, copy-last {copy_error:.3f}'


def test_optical_flow_refuses_settings_it_does_not_have():
    with pytest.raises(ConfigError, match='pairs'):
        OpticalFlow(5, pairs=0)
    with pytest.raises(ConfigError, match='preset'):
        OpticalFlow(5, preset='slowest')
