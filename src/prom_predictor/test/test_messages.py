"""Core results become the messages of the contract in src/prom_msgs/msg/Prediction.msg."""
from __future__ import annotations

import numpy as np
from prom_common.stamps import ns_of as stamp_ns
from prom_predictor.conditioning import Conditions
from prom_predictor.filmstrip import GAP, filmstrip
from prom_predictor.messages import diagnostic_status, prediction_message
from prom_predictor.stream import Window


def test_prediction_message_stamps_frames_from_the_newest_input():
    stamps = [10**9 + k * 100_000_000 for k in range(10)]
    window = Window(np.zeros((1, 10, 1, 8, 6), np.float32), stamps, epoch=1, index=12)
    predicted = np.linspace(0, 1, 10 * 48, dtype=np.float32).reshape(1, 10, 1, 8, 6)
    latent = np.arange(32 * 2 * 2, dtype=np.float32).reshape(1, 32, 2, 2)
    msg = prediction_message(window, predicted, latent, 100_000_000, 'net-abc', 'camera_optical')
    assert stamp_ns(msg.header.stamp) == stamps[-1] and msg.header.frame_id == 'camera_optical'
    assert (msg.frame_period.sec, msg.frame_period.nanosec) == (0, 100_000_000)
    assert [stamp_ns(f.header.stamp) for f in msg.frames] == [stamps[-1] + (k + 1) * 100_000_000 for k in range(10)]
    first = msg.frames[0]
    assert (first.encoding, first.height, first.width, first.step, len(first.data)) == ('mono8', 8, 6, 6, 48)
    assert np.frombuffer(bytes(msg.frames[-1].data), np.uint8)[-1] == 255
    assert list(msg.latent_shape) == [32, 2, 2] and list(msg.latent) == list(range(128))
    assert [stamp_ns(t) for t in msg.input_stamps] == stamps and msg.model_id == 'net-abc'
    assert list(msg.motion) == [] and stamp_ns(msg.plan_stamp) == 0   # a model without conditioning


def test_the_motion_a_prediction_was_conditioned_on_goes_out_row_major_with_its_plans_stamp():
    window = Window(np.zeros((1, 2, 1, 4, 4), np.float32), [10**9, 11 * 10**8], 0, 1)
    motion = np.array([[[0.1, -0.2], [0.15, -0.25], [0.3, 0.5], [0.3, 0.25], [0.25, 0.0]]], np.float32)  # 2 + 3
    conditions = Conditions(motion, np.zeros((1, 3, 1, 4, 4), np.float32), plan_stamp_ns=1_050_000_000)
    msg = prediction_message(window, np.zeros((1, 3, 1, 4, 4), np.float32), np.zeros((1, 1), np.float32),
                             10**8, 'ego', 'cam', conditions)
    np.testing.assert_array_equal(np.asarray(msg.motion, np.float32).reshape(-1, 2), motion[0])
    assert len(msg.motion) == 2 * (len(msg.input_stamps) + len(msg.frames))
    assert stamp_ns(msg.plan_stamp) == 1_050_000_000


def test_no_latent_goes_out_as_an_empty_latent_with_an_empty_shape():
    window = Window(np.zeros((1, 2, 1, 4, 4), np.float32), [1, 2], 0, 1)
    msg = prediction_message(window, np.zeros((1, 3, 1, 4, 4), np.float32), np.zeros((1, 0), np.float32), 10,
                             'optical_flow', 'cam')
    assert list(msg.latent_shape) == [] and list(msg.latent) == [] and len(msg.frames) == 3


def test_rgb_predictions_are_rgb8():
    window = Window(np.zeros((1, 2, 3, 4, 4), np.float32), [1, 2], 0, 1)
    predicted = np.zeros((1, 2, 3, 4, 4), np.float32)
    predicted[:, :, 0] = 1.0  # red
    msg = prediction_message(window, predicted, np.zeros((1, 1, 1, 1), np.float32), 10**8, 'rgb', '')
    pixels = np.frombuffer(bytes(msg.frames[0].data), np.uint8).reshape(4, 4, 3)
    assert msg.frames[0].encoding == 'rgb8' and msg.frames[0].step == 12 and (pixels[..., 0] == 255).all()
    assert (pixels[..., 1:] == 0).all()


def test_filmstrip_puts_inputs_above_predictions():
    inputs = np.zeros((10, 1, 8, 6), np.float32)
    predicted = np.ones((10, 1, 8, 6), np.float32)
    strip = filmstrip(inputs, predicted)
    assert strip.shape == (2 * 8 + GAP, 10 * (6 + GAP) - GAP) and strip.dtype == np.uint8
    assert (strip[:8, :6] == 0).all() and (strip[8 + GAP:, -6:] == 255).all()


def test_diagnostic_status_is_as_diagnostic_updater_writes_it():
    status = diagnostic_status('prom_predictor: prediction', 'net-abc', 1, 'no image', [('input_rate_hz', '0.00')])
    assert status.level == b'\x01' and status.name == 'prom_predictor: prediction' and status.hardware_id == 'net-abc'
    assert [(kv.key, kv.value) for kv in status.values] == [('input_rate_hz', '0.00')]


def test_the_frames_the_fallback_held_are_flagged():
    window = Window(np.zeros((1, 2, 1, 4, 4), np.float32), [0, 10], 0, 1)
    msg = prediction_message(window, np.zeros((1, 3, 1, 4, 4), np.float32), np.zeros((1, 1), np.float32), 10, 'm',
                             '', held_last=np.array([False, True, True]))
    assert list(msg.held_last) == [False, True, True]
    assert list(prediction_message(window, np.zeros((1, 3, 1, 4, 4), np.float32), np.zeros((1, 1), np.float32), 10,
                                   'm', '').held_last) == [False] * 3
