"""onnxruntime_ahead: the graph cut after the encoder's first n_in - 1 steps predicts what the whole graph predicts,
runs only its second part on a window whose first frames (and motion rows) it encoded ahead, and both parts on any
other; the node's core encodes ahead after each prediction; `auto` times the second part alone."""
from __future__ import annotations

import numpy as np
import pytest
from prom_predictor.conditioning import Conditions
from prom_predictor.config import PredictorConfig
from prom_predictor.inference import REFERENCE, OnnxRuntimeAheadBackend, choose_backend, load_backend
from prom_predictor.model_card import load_card
from prom_predictor.predictor import OnlinePredictor
from prom_predictor.stream import Window
from prom_testing.fixture_model import write_ego_fixture_model

AHEAD = OnnxRuntimeAheadBackend.name


@pytest.fixture(scope='module', params=['flow_base', 'ego_warp'])
def card(request, tmp_path_factory):
    flow = request.param == 'flow_base'
    return load_card(write_ego_fixture_model(tmp_path_factory.mktemp(request.param), n_in=4, n_out=5, size=32,
                                             backends=True, flow_base=flow))


def _stream(card, length, seed=0):
    """`length` consecutive windows of one moving stream: (frames, conditions) each, motion rows shifting along."""
    rng = np.random.default_rng(seed)
    frames = rng.random((1, length + card.n_in - 1, card.channels, card.height, card.width), np.float32)
    motion = (rng.random((1, length + card.n_in - 1 + card.n_out, 2), np.float32) - 0.5)
    windows = []
    for i in range(length):
        given = {}
        if 'motion' in card.input_names:
            given['motion'] = motion[:, i:i + card.n_in + card.n_out]
        if card.ego_warped:
            given['base'] = rng.random((1, card.n_out, card.channels, card.height, card.width), np.float32)
        windows.append((frames[:, i:i + card.n_in], given))
    return windows


def test_the_cut_graph_predicts_what_the_whole_one_does_ahead_or_not(card):
    reference, ahead = load_backend(REFERENCE, card, 1), load_backend(AHEAD, card, 1)
    assert isinstance(ahead, OnnxRuntimeAheadBackend)
    windows = _stream(card, 4)
    for i, (frames, given) in enumerate(windows):
        for want, got in zip(reference.predict(frames, **given), ahead.predict(frames, **given), strict=True):
            np.testing.assert_allclose(got, want, atol=1e-5)
        ahead.encode_ahead(frames, given.get('motion'))
        assert ahead.hits == i   # every window after the first found its first part done
    # a cold window (nothing encoded for it) runs both parts, and still predicts the same
    cold = load_backend(AHEAD, card, 1)
    frames, given = windows[2]
    for want, got in zip(reference.predict(frames, **given), cold.predict(frames, **given), strict=True):
        np.testing.assert_allclose(got, want, atol=1e-5)
    assert cold.hits == 0


def test_a_window_that_does_not_follow_the_one_encoded_ahead_runs_whole(card):
    ahead = load_backend(AHEAD, card, 1)
    (frames, given), _ = _stream(card, 2)
    ahead.encode_ahead(frames, given.get('motion'))
    other, other_given = _stream(card, 1, seed=5)[0]   # a reset, a skipped window: other first frames
    want = load_backend(REFERENCE, card, 1).predict(other, **other_given)
    np.testing.assert_allclose(ahead.predict(other, **other_given)[0], want[0], atol=1e-5)
    assert ahead.hits == 0
    if 'motion' in card.input_names:   # the same frames, but odometry that changed for them
        follower, follower_given = _stream(card, 2)[1]
        ahead.encode_ahead(frames, given['motion'])
        changed = dict(follower_given, motion=follower_given['motion'].copy())
        changed['motion'][:, 0] += 0.1
        want = load_backend(REFERENCE, card, 1).predict(follower, **changed)
        np.testing.assert_allclose(ahead.predict(follower, **changed)[0], want[0], atol=1e-5)
        assert ahead.hits == 0


def test_the_core_encodes_ahead_after_each_prediction(card):
    if card.ego_warped:
        pytest.skip('the core needs camera_info for an ego-warp model: covered by the backend tests above')
    backend = load_backend(AHEAD, card, 1)
    core = OnlinePredictor(PredictorConfig(self_evaluation=False), card, backend)
    frames = np.random.default_rng(3).random((card.n_in + 3, card.height, card.width), np.float32)
    predictions = 0
    for i, frame in enumerate(frames):
        pixels = (frame * 255).astype(np.uint8)
        core.on_image('mono8', card.height, card.width, card.width, pixels.tobytes(), False,
                      int(i * card.frame_period * 1e9), 'camera', i * card.frame_period)
        window = core.mailbox.take(timeout=0)
        if window is None:
            continue
        result = core.infer(window)
        assert not hasattr(result, 'kind'), result
        assert core.encode_ahead(window, result[2]) is None
        predictions += 1
    assert predictions == 4 and backend.hits == 3
    assert dict(core.health(10.0)[2])['windows_encoded_ahead'] == '3'   # in /diagnostics


def test_on_a_prediction_timer_the_core_does_not_encode_ahead(card):
    """With predict_rate > 0 the next window predicted is the newest at the timer's tick, not the next one: the
    first part would be wasted work."""
    if card.ego_warped:
        pytest.skip('the core needs camera_info for an ego-warp model')
    backend = load_backend(AHEAD, card, 1)
    core = OnlinePredictor(PredictorConfig(self_evaluation=False, predict_rate=5.0), card, backend)
    (frames, _), (following, _) = _stream(card, 2)
    assert core.encode_ahead(Window(frames, list(range(card.n_in)), 0, card.n_in - 1), Conditions()) is None
    backend.predict(following)   # the window after it: its first part was not run ahead, so both parts run now
    assert backend.hits == 0


def test_auto_times_the_second_part_when_the_card_vouches_for_it(card, tmp_path):
    import json
    import shutil

    copy = tmp_path / 'card'
    shutil.copytree(card.root, copy)
    data = json.loads((copy / 'card.json').read_text())
    data['backends'][AHEAD]['accuracy'] = {'passed': True, 'worst_ssim_delta': 0.0, 'worst_psnr_delta_db': 0.0}
    (copy / 'card.json').write_text(json.dumps(data))
    gated = load_card(copy)
    assert AHEAD in choose_backend(gated, 1, rounds=3).timings_ms   # a candidate beside the reference
    alone = choose_backend(gated, 1, rounds=3, warmup=2, candidates=(AHEAD,)).backend
    assert isinstance(alone, OnnxRuntimeAheadBackend)
    assert alone.hits == 2 + 3   # every prediction it timed found its first part done, as in the node
