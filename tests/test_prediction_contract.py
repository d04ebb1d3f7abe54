"""The message contract between the nodes: a prom_msgs/Prediction made by the predictor's message code crosses two
processes over Fast DDS intact, and the planner's decoder reads back exactly what the model produced."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
from mpc_planner.config import PlannerConfig
from mpc_planner.inputs import decode_prediction
from prom_testing.sample_prediction import (
    FRAME_PERIOD_NS,
    HORIZON,
    LATENT_SHAPE,
    N_IN,
    SIZE,
    newest_stamp_ns,
    sample,
    sample_arrays,
)

from prom_msgs.msg import Prediction


def _ns(t) -> int:
    return t.sec * 10**9 + t.nanosec


def test_prediction_crosses_processes_intact_and_decodes_to_the_model_output(probe):
    received = probe.collect(Prediction, '/prom/prediction')
    publisher = subprocess.Popen([sys.executable, '-m', 'prom_testing.sample_prediction'],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=os.environ.copy())
    try:
        assert probe.wait_until(lambda: len(received) >= 5, timeout=20), \
            'no Prediction arrived from the publisher process'
    finally:
        publisher.terminate()
        publisher.wait(timeout=10)

    for msg in received[:5]:
        i = msg.header.stamp.sec - 1000
        # every field as sent (the generated __eq__ compares each one; the serialised bytes as a whole cannot be
        # compared because CDR alignment padding is not initialised)
        assert msg == sample(i)
        assert _ns(msg.header.stamp) == newest_stamp_ns(i) and msg.header.frame_id == 'camera_optical_frame'
        assert [_ns(f.header.stamp) - _ns(msg.header.stamp) for f in msg.frames] == \
            [(k + 1) * FRAME_PERIOD_NS for k in range(HORIZON)]
        assert len(msg.input_stamps) == N_IN and _ns(msg.input_stamps[-1]) == _ns(msg.header.stamp)
        assert all((f.height, f.width, f.encoding) == (SIZE, SIZE, 'mono8') for f in msg.frames)

        # what the planner gets out of it is exactly what the model produced
        decoded = decode_prediction(msg, PlannerConfig())
        predicted, latent = sample_arrays(i)
        assert decoded.frame_period == FRAME_PERIOD_NS / 1e9 and decoded.model_id == f'prom_net-test-{i:04d}'
        assert np.array_equal(decoded.frames, np.rint(predicted[0, :, 0] * 255).astype(np.uint8))
        assert decoded.latent.shape == LATENT_SHAPE and np.array_equal(decoded.latent, latent[0])
    stamps = [m.header.stamp.sec for m in received]
    assert stamps == sorted(stamps), 'reliable KEEP_LAST delivery must keep publication order'
