"""The model's frame period becomes a frame stride, and splits never put one video on both sides."""
from __future__ import annotations

import numpy as np
import pytest
from prom_predictor.data import DataSpec, batch_of, frame_stride, load_splits, make_windows, to_unit
from prom_predictor.errors import ConfigError


def test_frame_period_to_stride():
    assert frame_stride(0.1, 30.0) == 3  # 10 Hz model frames from 30 fps video
    assert frame_stride(0.1, 10.0) == 1
    with pytest.raises(ConfigError, match='not a whole number of frames'):
        frame_stride(0.1, 25.0 / 2)  # 1.25 frames


@pytest.mark.parametrize('split, held_out', [('trajectory', (0.5, -0.5)), ('goal', (1.0, 0.0))])
def test_splits_are_disjoint_by_video(split, held_out):
    spec = DataSpec(root='synthetic', split=split, held_out_goal=held_out)
    train, test = load_splits(spec, synthetic=8)
    assert train and test
    assert not {v.name for v in train} & {v.name for v in test}
    if split == 'goal':
        assert {tuple(v.meta['goal']) for v in test} == {held_out}
        assert held_out not in {tuple(v.meta['goal']) for v in train}


def test_windows_are_frame_period_apart_and_scaled_to_unit_range():
    spec = DataSpec(root='synthetic', n_in=3, n_out=2)
    train, _ = load_splits(spec, synthetic=4)
    source = make_windows(train, spec, step=5)
    batch = batch_of(source, [0, 1])  # (B, n_in + n_out, C, H, W) uint8
    assert batch.shape == (2, 5, 1, 64, 64)
    first = train[0].frames
    np.testing.assert_array_equal(batch[0].numpy(), first[0:15:3])  # stride 3 at 30 fps = 0.1 s
    np.testing.assert_array_equal(batch[1].numpy(), first[5:20:3])
    x = to_unit(batch)
    assert x.dtype.is_floating_point and 0 <= float(x.min()) and float(x.max()) <= 1


def test_missing_folder_and_unknown_split_are_clear():
    with pytest.raises(ConfigError, match='does not exist'):
        load_splits(DataSpec(root='/nonexistent/data'))
    with pytest.raises(ConfigError, match='unknown split'):
        load_splits(DataSpec(root='x', split='random'), synthetic=4)
