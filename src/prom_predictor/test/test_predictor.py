"""The node's core without ROS: images become windows, windows predictions, and the counters, errors and health
follow what happened."""
from __future__ import annotations

import numpy as np
import pytest
from prom_predictor.config import PredictorConfig
from prom_predictor.errors import ConfigError
from prom_predictor.inference import load_backend
from prom_predictor.model_card import load_card
from prom_predictor.predictor import OnlinePredictor, Problem
from prom_predictor.self_eval import ERROR, OK, WARN
from prom_testing.fixture_model import write_fixture_model

PERIOD_NS = 100_000_000


@pytest.fixture(scope='module')
def card(tmp_path_factory):
    return load_card(write_fixture_model(tmp_path_factory.mktemp('fixture'), n_in=3, n_out=2, height=16, width=16))


def _core(card, **changes) -> OnlinePredictor:
    config = PredictorConfig(**changes)
    return OnlinePredictor(config, card, load_backend('onnxruntime', card, 1))


def _feed(core: OnlinePredictor, count: int, start: int = 0) -> list[Problem | None]:
    out = []
    for i in range(start, start + count):
        image = np.full((16, 16), 10 * i, np.uint8)
        out.append(core.on_image('mono8', 16, 16, 16, image.tobytes(), False, i * PERIOD_NS, 'cam', i * 0.1))
    return out


def test_a_full_buffer_is_predicted_published_and_counted(card):
    core = _core(card)
    assert _feed(core, 3) == [None] * 3
    window = core.mailbox.take(timeout=0)
    assert window is not None and window.stamp_ns == 2 * PERIOD_NS
    predicted, latent = core.infer(window)
    np.testing.assert_allclose(predicted[0, 0], window.frames[0, -1], atol=1e-6)   # the fixture copies the newest
    core.published(window, predicted, now=0.25)
    assert core.publish_failed(None) is None
    level, message, values = core.health(now=0.3)
    values = dict(values)
    assert (level, message) == (OK, 'predicting') and core.frame_id == 'cam'
    assert values['predictions'] == '1' and values['images_accepted'] == '3' and values['images_dropped'] == '0'


def test_a_bad_image_is_dropped_by_kind_and_warned_about_once_per_status(card):
    core = _core(card)
    problem = core.on_image('yuv422', 16, 16, 32, b'', False, 0, 'cam', 0.0)
    assert problem is not None and problem.kind == 'encoding'
    level, message, values = core.health(now=0.1)
    assert level == WARN and 'dropped' in message and dict(values)['dropped_encoding'] == '1'
    assert core.health(now=0.2)[:2] == (OK, 'filling the buffer (0/3 frames)')   # no new drops since


def test_a_failing_model_and_a_failing_publication_are_errors_in_health(card):
    core = _core(card)
    _feed(core, 3)
    window = core.mailbox.take(timeout=0)

    class Broken:
        name = 'broken'

        def predict(self, frames):
            raise RuntimeError('out of memory')

    core.backend = Broken()
    problem = core.infer(window)
    assert isinstance(problem, Problem) and problem.kind == 'inference'
    assert core.health(now=0.3)[:2] == (ERROR, 'inference failing: RuntimeError: out of memory')
    core.backend_error = ''
    assert core.publish_failed(ValueError('bad frame_id')).kind == 'publish'
    assert core.health(now=0.3)[1] == 'publishing failing: ValueError: bad frame_id'


def test_a_gap_shorter_than_the_models_frame_period_is_refused(card):
    with pytest.raises(ConfigError, match='max_gap'):
        _core(card, max_gap=0.05)


def test_reconfigure_applies_gap_rate_and_a_new_stats_window(card):
    core = _core(card)
    evaluator = core.evaluator
    core.reconfigure(PredictorConfig(max_gap=1.0, predict_rate=5.0), {'max_gap', 'predict_rate'})
    assert core.stream.max_gap == 1.0 and core.scheduler.rate == 5.0 and core.evaluator is evaluator
    core.reconfigure(PredictorConfig(stats_window=50), {'stats_window'})
    assert core.evaluator is not evaluator


def test_an_image_stamped_in_the_future_is_dropped_and_the_stream_goes_on(card):
    core = _core(card)
    image = np.zeros((16, 16), np.uint8).tobytes()
    problem = core.on_image('mono8', 16, 16, 16, image, False, 50 * 10**9, 'cam', 0.0)   # 50 s ahead
    assert problem is not None and problem.kind == 'future' and 'use_sim_time' in problem.text
    assert _feed(core, 3) == [None] * 3, 'later images on the real clock are not taken for the past'
    assert dict(core.health(now=0.3)[2])['dropped_future'] == '1'


def test_compressed_images_are_decoded_like_raw_ones_and_a_corrupt_one_is_dropped(card):
    from prom_common.image_encoding import encode_compressed

    raw, compressed = _core(card), _core(card)
    _feed(raw, 3)
    for i in range(3):
        fmt, data = encode_compressed(np.full((16, 16), 10 * i, np.uint8), 'mono8', 'png')
        assert compressed.on_compressed(fmt, data, i * PERIOD_NS, 'cam', i * 0.1) is None
    assert np.array_equal(compressed.mailbox.take(timeout=0).frames, raw.mailbox.take(timeout=0).frames)
    problem = compressed.on_compressed('jpeg', b'\xff\xd8\xff not a jpeg', 3 * PERIOD_NS, 'cam', 0.3)
    assert problem is not None and problem.kind == 'compressed' and 'OpenCV cannot decode' in problem.text
    values = dict(compressed.health(now=0.35)[2])
    assert values['dropped_compressed'] == '1' and values['images_accepted'] == '3'
