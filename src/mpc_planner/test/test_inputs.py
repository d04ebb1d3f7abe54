"""Prediction messages: good ones decoded, each kind of bad one rejected with the reason."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from mpc_planner.config import PlannerConfig
from mpc_planner.errors import PredictionRejected
from mpc_planner.inputs import decode_prediction, grey_image

CONFIG = PlannerConfig()


def image(encoding='mono8', size=64, value=100):
    channels = {'mono8': 1, 'rgb8': 3}.get(encoding, 1)
    return SimpleNamespace(encoding=encoding, height=size, width=size, step=size * channels,
                           data=bytes([value]) * (size * size * channels))


def message(frames=10, latent_shape=(32, 8, 8), encoding='mono8', **fields):
    msg = SimpleNamespace(header=SimpleNamespace(stamp=SimpleNamespace(sec=12, nanosec=500_000_000)),
                          frame_period=SimpleNamespace(sec=0, nanosec=100_000_000),
                          frames=[image(encoding) for _ in range(frames)],
                          latent=[0.0] * int(np.prod(latent_shape)), latent_shape=list(latent_shape),
                          model_id='prom_net-test')
    for key, value in fields.items():
        setattr(msg, key, value)
    return msg


def test_a_good_prediction_is_decoded():
    p = decode_prediction(message(), CONFIG)
    assert p.frames.shape == (10, 64, 64) and p.frames.dtype == np.uint8 and p.stamp == 12.5
    assert p.frame_period == pytest.approx(0.1) and p.latent.shape == (32, 8, 8)


def test_a_prediction_without_a_latent_is_taken_whatever_latent_shape_is_set_to():
    # what the predictor's model-free backend (optical_flow) publishes: latent [] with latent_shape []
    for config in (CONFIG, PlannerConfig(latent_shape=[])):
        p = decode_prediction(message(latent_shape=(), latent=[]), config)
        assert p.latent.shape == (0,) and p.latent.dtype == np.float32 and p.frames.shape == (10, 64, 64)


@pytest.mark.parametrize('bad, reason', [
    (message(frames=5), '5 frames, expected 10'),
    (message(encoding='rgb8'), "encoding 'rgb8'"),
    (message(latent=[0.0] * 3), 'do not fill'),
    (message(latent_shape=(), latent=[0.0]), 'do not fill'),   # the empty shape holds no value, not one
    (message(frame_period=SimpleNamespace(sec=0, nanosec=0)), 'not positive'),
])
def test_bad_predictions_are_rejected_with_the_reason(bad, reason):
    with pytest.raises(PredictionRejected, match=reason):
        decode_prediction(bad, CONFIG)


def test_a_frame_too_wide_for_the_floor_warp_is_rejected():
    wide = SimpleNamespace(encoding='mono8', height=1, width=40000, step=40000, data=bytes(40000))
    msg = message()
    msg.frames = [wide] * 10
    with pytest.raises(PredictionRejected, match='under 32767 pixels a side'):   # cv2's warps address 16 bits
        decode_prediction(msg, CONFIG)


def test_any_latent_shape_is_taken_unless_latent_shape_pins_one():
    # the default takes a half-width model's 16×8×8 as it takes 32×8×8; a pinned shape rejects the other
    for shape in ((32, 8, 8), (16, 8, 8)):
        assert decode_prediction(message(latent_shape=shape), CONFIG).latent.shape == shape
    with pytest.raises(PredictionRejected, match='latent shape'):
        decode_prediction(message(latent_shape=(16, 8, 8)), PlannerConfig(latent_shape=[32, 8, 8]))


def test_the_planned_motion_a_prediction_was_conditioned_on_is_decoded_with_it():
    assert decode_prediction(message(), CONFIG).planned is None                   # no motion field: not conditioned
    assert decode_prediction(message(motion=[]), CONFIG).planned is None          # empty: not conditioned
    rows = np.column_stack([np.arange(14) / 10, -np.arange(14) / 20])              # 4 input frames + 10 planned
    p = decode_prediction(message(motion=rows.ravel().tolist()), CONFIG)
    assert p.planned is not None and p.planned.shape == (10, 2)
    np.testing.assert_allclose(p.planned, rows[4:])


@pytest.mark.parametrize('motion', [[0.1] * 21, [0.1] * 20, [0.1] * 13 + [float('nan')] * 15])
def test_motion_that_is_not_input_plus_planned_rows_of_v_w_is_rejected(motion):
    with pytest.raises(PredictionRejected, match='not \\(input frames \\+ 10\\) finite rows') as e:
        decode_prediction(message(motion=motion), CONFIG)
    assert e.value.kind == 'motion'


def test_the_frames_the_predictors_fallback_held_are_decoded_with_it():
    assert decode_prediction(message(), CONFIG).held is None                      # no held_last: none held
    assert decode_prediction(message(held_last=[False] * 10), CONFIG).held is None
    held = [False] * 4 + [True] * 6
    np.testing.assert_array_equal(decode_prediction(message(held_last=held), CONFIG).held, held)
    with pytest.raises(PredictionRejected, match='held_last has 9 values for 10 frames') as e:
        decode_prediction(message(held_last=held[:9]), CONFIG)
    assert e.value.kind == 'held'


def test_truncated_image_data_is_rejected():
    msg = message()
    msg.frames[3].data = msg.frames[3].data[:100]
    with pytest.raises(PredictionRejected, match='frame 3'):
        decode_prediction(msg, CONFIG)


def test_rgb_frames_become_grey_when_the_model_is_rgb():
    config = PlannerConfig(frame_encoding='rgb8')
    assert decode_prediction(message(encoding='rgb8'), config).frames.max() == 100
    assert grey_image(image('rgb8', value=50)).shape == (64, 64)
