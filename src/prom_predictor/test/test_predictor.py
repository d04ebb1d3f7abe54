"""The node's core without ROS: images become windows, windows predictions, and the counters, errors and health
follow what happened."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
from prom_common.camera import CameraModel
from prom_predictor.baselines import OpticalFlow
from prom_predictor.conditioning import Conditions
from prom_predictor.config import PredictorConfig
from prom_predictor.errors import ConfigError
from prom_predictor.inference import load_backend, model_free_card
from prom_predictor.model_card import load_card
from prom_predictor.predictor import OnlinePredictor, Problem, switch_problem
from prom_predictor.self_eval import ERROR, OK, WARN
from prom_testing.fixture_model import write_ego_fixture_model, write_fixture_model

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
    predicted, latent, _ = core.infer(window)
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


def test_self_evaluation_that_fails_is_a_problem_of_its_own_kind_not_an_exception(card):
    core = _core(card)
    _feed(core, 4)
    window = core.mailbox.take(timeout=0)
    predicted, _, conditions = core.infer(window)
    core.published(window, predicted, now=0.35)

    def broken() -> None:
        raise ValueError('frame of another size')

    core.evaluator.score = broken   # type: ignore[method-assign]
    problem = core.self_evaluate()
    assert problem is not None and problem.kind == 'self_evaluation' and 'frame of another size' in problem.text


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


def _run(core: OnlinePredictor, count: int) -> tuple[dict[str, str], tuple[np.ndarray, np.ndarray, Conditions]]:
    """`count` frames of a bright bar moving right 2 px a tick, each window predicted and published as the node's
    inference thread does; the diagnostic values after, and the last (predicted, latent)."""
    for i in range(count):
        image = np.full((16, 16), 20, np.uint8)
        image[4:12, (2 * i) % 12:(2 * i) % 12 + 4] = 230
        core.on_image('mono8', 16, 16, 16, image.tobytes(), False, i * PERIOD_NS, 'cam', i * 0.1)
        if (window := core.mailbox.take(timeout=0)) is not None:
            result = core.infer(window)
            assert not isinstance(result, Problem), result
            core.published(window, result[0], now=i * 0.1)
            assert core.self_evaluate() is None   # as the node, while it waits for the next window
    return dict(core.health(now=count * 0.1)[2]), result


def test_self_evaluation_scores_copy_last_on_the_same_frames_and_says_whether_the_model_beats_it(card):
    values, _ = _run(_core(card), 12)   # the fixture model is copy-last itself: it never beats copy-last
    for k in (1, 2):
        assert values[f'ssim_h{k}'] == values[f'copy_last_ssim_h{k}'] != 'nan'
        assert values[f'psnr_h{k}_db'] == values[f'copy_last_psnr_h{k}_db']
        assert values[f'beats_copy_last_h{k}'] == 'no'
    assert values['horizons_beating_copy_last'] == '0/2'


def test_the_optical_flow_backend_runs_the_core_with_no_model_and_no_latent():
    card = model_free_card('optical_flow', n_in=3, n_out=2, frame_period=0.1, width=16, height=16, channels=1)
    core = OnlinePredictor(PredictorConfig(backend='optical_flow'), card, load_backend('optical_flow', card, 1))
    values, (predicted, latent, _) = _run(core, 12)
    assert predicted.shape == (1, 2, 1, 16, 16) and latent.shape == (1, 0)
    assert values['model_id'] == 'optical_flow' and values['backend'] == 'optical_flow'
    assert values['copy_last_ssim_h2'] != 'nan' and values['beats_copy_last_h2'] in ('yes', 'no')


@pytest.mark.parametrize('running, new, allowed', [
    ('auto', 'onnxruntime', True), ('optical_flow', 'optical_flow', True),
    ('auto', 'optical_flow', False), ('optical_flow', 'torch', False),
])
def test_the_backend_switches_at_run_time_only_on_the_same_side_of_model_or_no_model(running, new, allowed):
    why = switch_problem(running, new)
    assert (why == '') is allowed
    assert allowed or f'restart the node with backend:={new}' in why


@pytest.fixture(scope='module')
def ego_card(tmp_path_factory):
    return load_card(write_ego_fixture_model(tmp_path_factory.mktemp('ego'), n_in=3, n_out=2, size=16))


def test_a_flow_base_model_predicts_from_the_frames_alone_about_what_optical_flow_does(tmp_path):
    card = load_card(write_ego_fixture_model(tmp_path, n_in=3, n_out=2, size=32, flow_base=True))
    assert card.input_names == ['frames', 'base'] and card.base_from_frames and not card.ego_warped
    core = _core(card)   # no odometry, plan or camera_info: its base is made from the frames
    texture = cv2.GaussianBlur(np.random.default_rng(0).uniform(0, 255, (32, 32)), (0, 0), 2.0)
    for i in range(3):   # a texture moving right a pixel per frame
        image = np.ascontiguousarray(np.roll(texture, i, axis=1).astype(np.uint8))
        assert core.on_image('mono8', 32, 32, 32, image.tobytes(), False, i * PERIOD_NS, 'cam', i * 0.1) is None
    window = core.mailbox.take(timeout=0)
    predicted, _, conditions = core.infer(window)
    assert conditions.motion is None and conditions.base is None   # nothing from the robot; the backend made it
    flow = OpticalFlow(2).predict(window.frames)
    last = np.repeat(window.frames[:, -1:], 2, axis=1)
    # the untrained mask keeps ≈ 0.98 of its base: the flow's frames, not the last one
    assert np.abs(predicted - flow).mean() < 0.2 * np.abs(last - flow).mean()
    sent, held = core.fallback(window, predicted, conditions)
    assert not held.any() and np.array_equal(sent, predicted)
    assert dict(core.health(now=0.3)[2])['conditioning'] == 'base: the frames extrapolated by optical flow'


def test_a_conditioned_model_predicts_on_the_odometry_and_plan_it_heard_and_says_so(ego_card):
    core = _core(ego_card)
    camera = CameraModel.from_fov(16, 16, 100.0)
    for i in range(30):   # odometry at 100 Hz, driving at 0.2 m/s
        assert core.conditioning.on_odometry(i * PERIOD_NS // 10, 0.2, 0.1) == ''
    assert core.conditioning.on_plan(2 * PERIOD_NS, 0.1, [0.25] * 10, [-0.5] * 10) == ''
    _feed(core, 3)
    window = core.mailbox.take(timeout=0)
    result = core.infer(window)
    assert isinstance(result, Problem) and result.kind == 'camera_info'   # an ego-warp model waits for it
    assert core.health(now=0.3)[:2] == (WARN, 'waiting for camera_info: the ego-warp model cannot predict without it')
    assert core.conditioning.on_camera_info(list(camera.K), 16, 16) == ''
    predicted, latent, conditions = core.infer(window)
    assert predicted.shape == (1, 2, 1, 16, 16)
    assert conditions.motion is not None and conditions.base is not None
    np.testing.assert_allclose(conditions.motion[0], [[0.2, 0.1]] * 3 + [[0.25, -0.5]] * 2)
    assert conditions.plan_stamp_ns == 2 * PERIOD_NS and conditions.missing == ()
    core.published(window, predicted, now=0.25)
    level, message, values = core.health(now=0.3)
    values = dict(values)
    assert (level, message) == (OK, 'predicting')
    assert values['conditioning'] == 'motion, base' and values['motion_source'] == 'odometry and plan'
    assert values['odometry_received'] == '30' and values['plan_received'] == '1'


def test_a_conditioned_model_without_odometry_or_plan_predicts_standing_still_with_a_warning(ego_card):
    core = _core(ego_card, motion_timeout=0.2)
    assert core.conditioning.on_camera_info(list(CameraModel.from_fov(16, 16, 100.0).K), 16, 16) == ''
    _feed(core, 3)
    window = core.mailbox.take(timeout=0)
    predicted, _, conditions = core.infer(window)
    core.published(window, predicted, now=0.25)
    assert conditions.motion is not None and not conditions.motion.any() and conditions.missing == ('odometry', 'plan')
    level, message, values = core.health(now=0.3)
    assert level == WARN and message.startswith('no fresh odometry and no plan: predicting as if the robot stood still')
    assert dict(values)['predictions_without_odometry'] == '1'


class _Blank:
    """A backend whose every prediction is a black frame: far worse than copy-last on a lit scene."""
    name = 'blank'

    def predict(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros((1, 2, *frames.shape[2:]), np.float32), np.zeros((1, 1), np.float32)


def _published(core: OnlinePredictor, count: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """As the node's inference thread: each window predicted, passed through the fallback, published; per window
    (the newest input, what went out, the horizons held)."""
    out = []
    for i in range(count):   # a bright bar creeping right, half a pixel a tick
        image = np.full((16, 16), 20, np.uint8)
        image[4:12, i // 2:i // 2 + 4] = 230
        core.on_image('mono8', 16, 16, 16, image.tobytes(), False, i * PERIOD_NS, 'cam', i * 0.1)
        if (window := core.mailbox.take(timeout=0)) is not None:
            predicted, _, conditions = core.infer(window)
            sent, held = core.fallback(window, predicted, conditions)
            core.published(window, predicted, now=i * 0.1)
            assert core.self_evaluate() is None
            out.append((window.frames[0, -1], sent, held))
    return out


def test_a_model_worse_than_copy_last_is_replaced_by_the_last_frame_once_scored_and_still_scored(card):
    core = OnlinePredictor(PredictorConfig(fallback_min_scores=5), card, _Blank())
    runs = _published(core, 20)
    newest, sent, held = runs[0]
    assert not held.any() and sent.max() == 0.0                       # nothing scored yet: the model's frames
    newest, sent, held = runs[-1]
    assert held.all() and np.array_equal(sent[0], np.stack([newest] * 2))   # the last frame, held
    values = dict(core.health(now=2.0)[2])
    assert values['fallback_horizons'] == 'h1 h2'
    assert float(values['ssim_h1']) < float(values['copy_last_ssim_h1'])     # the model's own frames were scored
    off = OnlinePredictor(PredictorConfig(fallback_to_copy_last=False, fallback_min_scores=5), card, _Blank())
    assert not any(held.any() for _, _, held in _published(off, 20))
    assert 'fallback_horizons' not in dict(off.health(now=2.0)[2])
