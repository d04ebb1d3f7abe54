"""The message contract between the nodes: prom_msgs/Prediction crosses two processes over Fast DDS intact."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from prom_msgs.msg import Prediction

sys.path.insert(0, str(Path(__file__).parent / 'tools'))
from sample_prediction import HORIZON, LATENT_SHAPE, SIZE, sample  # noqa: E402


def test_prediction_crosses_processes_byte_for_byte(probe):
    received = probe.collect(Prediction, '/prom/prediction')
    publisher = subprocess.Popen([sys.executable, str(Path(__file__).parent / 'tools' / 'sample_prediction.py')],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=os.environ.copy())
    try:
        assert probe.wait_until(lambda: len(received) >= 5, timeout=20), \
            'no Prediction arrived from the publisher process'
    finally:
        publisher.terminate()
        publisher.wait(timeout=10)

    for msg in received[:5]:
        i = msg.header.stamp.sec - 1000
        want = sample(i)
        assert len(msg.frames) == HORIZON
        for got_frame, want_frame in zip(msg.frames, want.frames, strict=True):
            assert (got_frame.height, got_frame.width, got_frame.encoding) == (SIZE, SIZE, 'mono8')
            assert got_frame.header.stamp == want_frame.header.stamp
            assert bytes(got_frame.data) == bytes(want_frame.data)
        assert tuple(msg.latent_shape) == LATENT_SHAPE
        assert np.array_equal(np.asarray(msg.latent, np.float32), np.asarray(want.latent, np.float32))
        assert msg.frame_period == want.frame_period
        assert msg.model_id == want.model_id
        assert list(msg.input_stamps) == list(want.input_stamps)
        # and the whole message, every field (the generated __eq__ compares each one; serialised bytes cannot be
        # compared as a whole because CDR alignment padding is not initialised)
        assert msg == want
    stamps = [m.header.stamp.sec for m in received]
    assert stamps == sorted(stamps), 'reliable KEEP_LAST delivery must keep publication order'
