"""Copy-last is the floor: it repeats the last frame for every horizon."""
from __future__ import annotations

import numpy as np
from prom_predictor.baselines import BASELINES


def test_copy_last_repeats_the_newest_frame():
    frames = np.random.default_rng(0).random((2, 4, 1, 8, 8)).astype(np.float32)
    predicted = BASELINES['copy_last'](3).predict(frames)
    assert predicted.shape == (2, 3, 1, 8, 8)
    for k in range(3):
        np.testing.assert_array_equal(predicted[:, k], frames[:, -1])
