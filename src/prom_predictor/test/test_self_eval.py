"""Predictions are scored once the frames they were about arrive; health turns the figures into one status."""
from __future__ import annotations

import math

import numpy as np
import pytest
from prom_common.diagnostics import LatencyStats
from prom_predictor.metrics import psnr, ssim
from prom_predictor.self_eval import ERROR, OK, WARN, HealthInputs, RateMeter, SelfEvaluator, health


def _scene(t: int) -> np.ndarray:
    """(1, 32, 32): a bright square moving right one pixel per tick."""
    frame = np.zeros((1, 32, 32), np.float32)
    frame[0, 10:18, 4 + t:12 + t] = 1.0
    return frame


def test_each_horizon_is_scored_against_the_frame_that_filled_its_tick():
    evaluator = SelfEvaluator(n_out=3, window=50)
    predicted = np.stack([_scene(5)] * 3)  # copy-last made at tick 5: right at h0, wrong by h pixels after
    evaluator.add_prediction(epoch=1, base_index=5, predicted=predicted, newest=_scene(5))
    for index in range(6, 9):
        evaluator.observe(1, index, _scene(index))
    evaluator.score()
    ssims, psnrs = evaluator.means()
    for h in range(3):
        assert ssims[h] == pytest.approx(float(ssim(_scene(5)[0], _scene(6 + h)[0])))
        assert psnrs[h] == pytest.approx(float(psnr(_scene(5)[0], _scene(6 + h)[0])))
    assert ssims[0] > ssims[1] > ssims[2] and evaluator.scored == 3


def test_frames_from_another_epoch_or_before_the_prediction_score_nothing():
    evaluator = SelfEvaluator(n_out=2, window=50)
    evaluator.add_prediction(1, 5, np.stack([_scene(5)] * 2), _scene(5))
    evaluator.observe(1, 5, _scene(5))  # the prediction's own newest input
    evaluator.observe(2, 6, _scene(6))  # after a reset: unrelated, and the pending prediction is forgotten
    evaluator.observe(1, 6, _scene(6))
    evaluator.score()
    assert evaluator.scored == 0 and all(math.isnan(v) for v in evaluator.means()[0])


def test_perfect_prediction_has_capped_psnr_and_ssim_one():
    evaluator = SelfEvaluator(n_out=1, window=5)
    evaluator.add_prediction(0, 0, _scene(1)[None], _scene(0))
    evaluator.observe(0, 1, _scene(1))
    evaluator.score()
    ssims, psnrs = evaluator.means()
    assert ssims == [pytest.approx(1.0)] and psnrs == [99.0]


def _evaluate(predict, scene, n_out=3, bases=range(5, 12)):
    """The evaluator fed like the node feeds it: at each base tick a prediction (`predict(base)`, (n_out, C, H, W))
    from a window whose newest frame is scene(base), then the frames of the following ticks."""
    evaluator = SelfEvaluator(n_out=n_out, window=50)
    for base in bases:
        evaluator.add_prediction(0, base, predict(base), scene(base))
        evaluator.observe(0, base + 1, scene(base + 1))
        evaluator.score()
    for index in range(bases[-1] + 2, bases[-1] + n_out + 1):
        evaluator.observe(0, index, scene(index))
        evaluator.score()
    return evaluator


def test_copy_last_scores_perfectly_on_a_static_scene_and_a_model_that_changes_it_does_not_beat_it():
    still = lambda t: _scene(0)   # noqa: E731 - nothing moves
    blurred = lambda base: np.stack([0.9 * _scene(0) + 0.05] * 3)   # noqa: E731 - a model that dims the picture
    evaluator = _evaluate(blurred, still)
    copy_ssim, copy_psnr = evaluator.means('copy_last')
    assert copy_ssim == pytest.approx([1.0] * 3) and copy_psnr == [99.0] * 3
    model_ssim, _ = evaluator.means()
    assert all(m < 1.0 for m in model_ssim)
    values = dict(health(_inputs(ssim=model_ssim, copy_last_ssim=copy_ssim, psnr=[], copy_last_psnr=copy_psnr))[2])
    assert [values[f'beats_copy_last_h{k}'] for k in (1, 2, 3)] == ['no'] * 3
    assert values['horizons_beating_copy_last'] == '0/3' and values['copy_last_psnr_h3_db'] == '99.00'


def test_on_a_moving_scene_copy_last_falls_with_the_horizon_and_a_perfect_model_beats_it():
    evaluator = _evaluate(lambda base: np.stack([_scene(base + h) for h in (1, 2, 3)]), _scene)
    model_ssim, model_psnr = evaluator.means()
    copy_ssim, copy_psnr = evaluator.means('copy_last')
    assert model_ssim == pytest.approx([1.0] * 3) and model_psnr == [99.0] * 3
    # copy-last at horizon h: the newest input against the frame h ticks later, on the same frames as the model
    for h in range(3):
        pairs = [(_scene(base)[0], _scene(base + 1 + h)[0]) for base in range(5, 12)]
        assert copy_ssim[h] == pytest.approx(np.mean([ssim(*pair) for pair in pairs]))
        assert copy_psnr[h] == pytest.approx(np.mean([psnr(*pair) for pair in pairs]))
    assert copy_ssim[0] > copy_ssim[1] > copy_ssim[2]
    assert evaluator.all_means() == {'model': (model_ssim, model_psnr), 'copy_last': (copy_ssim, copy_psnr)}
    values = dict(health(_inputs(ssim=model_ssim, psnr=model_psnr, copy_last_ssim=copy_ssim,
                                 copy_last_psnr=copy_psnr))[2])
    assert [values[f'beats_copy_last_h{k}'] for k in (1, 2, 3)] == ['yes'] * 3
    assert values['horizons_beating_copy_last'] == '3/3'
    assert values['copy_last_ssim_h1'] == f'{copy_ssim[0]:.4f}'


def test_before_anything_is_scored_whether_the_model_beats_copy_last_is_unknown():
    nan = float('nan')
    values = dict(health(_inputs(ssim=[nan, 0.9], copy_last_ssim=[nan, 0.95]))[2])
    assert (values['beats_copy_last_h1'], values['beats_copy_last_h2']) == ('unknown', 'no')
    assert values['horizons_beating_copy_last'] == '0/1'


def test_latency_percentiles_over_the_last_window():
    stats = LatencyStats(window=100)
    assert math.isnan(stats.percentile(50))
    for ms in range(1000):
        stats.add(ms / 1000)
    # only the last 100 count: 0.900 … 0.999
    assert stats.percentile(50) == pytest.approx(0.9495) and stats.percentile(99) == pytest.approx(0.99801)


def test_rate_follows_the_supplied_clock_and_forgets_a_clock_that_jumped_back():
    meter = RateMeter(span=5.0)
    for i in range(31):
        meter.tick(100.0 + i / 10)
    assert meter.rate(103.0) == pytest.approx(10.0)
    assert meter.rate(1.0) == 0.0  # sim time restarted: old events do not count


def _inputs(**changes) -> HealthInputs:
    base = dict(model_id='m-1', backend='onnxruntime', input_rate=30.0, prediction_rate=10.0, since_last_image=0.01,
                input_timeout=2.0, buffered=10, n_in=10, received=100, accepted=98, dropped={'encoding': 2},
                resets=1, held=0, skipped=3, predictions=80, inference_p50=0.004, inference_p99=0.009,
                end_to_end_p50=0.006, end_to_end_p99=0.012, ssim=[0.9, 0.8], psnr=[30.0, 25.0])
    return HealthInputs(**(base | changes))


@pytest.mark.parametrize('changes, level, message', [
    ({}, OK, 'predicting'),
    ({'buffered': 4}, OK, 'filling the buffer (4/10 frames)'),
    ({'since_last_image': 3.5}, WARN, 'no image for 3.5 s'),
    ({'since_last_image': float('inf')}, WARN, 'no image received yet'),
    ({'dropped_recently': 2}, WARN, '2 bad image(s) dropped'),
    ({'held_recently': 3}, WARN, '3 tick(s) had no new frame'),
    ({'lost_in_transport': 9, 'lost_recently': 4}, WARN, '4 image(s) lost in transport in the last period'),
    ({'lost_in_transport': 9}, OK, 'predicting'),   # lost before the last period: counted, no longer a warning
    ({'backend_error': 'RuntimeError: boom'}, ERROR, 'inference failing: RuntimeError: boom'),
    ({'publish_error': 'ValueError: no strip', 'publish_errors': 4}, ERROR, 'publishing failing: ValueError: no strip'),
])
def test_health_level_and_message(changes, level, message):
    got_level, got_message, _ = health(_inputs(**changes))
    assert got_level == level and message in got_message


def test_health_values_carry_counts_latencies_and_per_horizon_scores():
    values = dict(health(_inputs())[2])
    assert values['images_dropped'] == '2' and values['dropped_encoding'] == '2'
    assert values['inference_p50_ms'] == '4.00' and values['end_to_end_p99_ms'] == '12.00'
    assert values['ssim_h2'] == '0.8000' and values['psnr_h1_db'] == '30.00' and values['skipped_windows'] == '3'
    assert values['publish_errors'] == '0' and dict(health(_inputs(publish_errors=4))[2])['publish_errors'] == '4'
    assert values['images_lost_in_transport'] == '0'
    assert dict(health(_inputs(lost_in_transport=7))[2])['images_lost_in_transport'] == '7'
    assert dict(health(_inputs(lost_in_transport=None))[2])['images_lost_in_transport'] == 'unknown'   # not reported


def test_copy_last_takes_over_the_horizons_where_it_has_scored_better_once_enough_are_scored():
    still = lambda t: _scene(0)   # noqa: E731 - nothing moves: copy-last is perfect
    dimmed = lambda base: np.stack([0.9 * _scene(0) + 0.05] * 3)   # noqa: E731
    evaluator = _evaluate(dimmed, still, bases=range(5, 9))       # 4 scores per horizon
    assert evaluator.fallback_horizons(min_scores=4).tolist() == [True] * 3
    assert evaluator.fallback_horizons(min_scores=5).tolist() == [False] * 3   # too few to judge
    perfect = _evaluate(lambda base: np.stack([_scene(base + h) for h in (1, 2, 3)]), _scene)
    assert perfect.fallback_horizons(min_scores=1).tolist() == [False] * 3
    values = dict(health(_inputs(fallback=[True, False, True]))[2])
    assert values['fallback_horizons'] == 'h1 h3' and values['horizons_falling_back'] == '2/3'
    assert 'fallback_horizons' not in dict(health(_inputs())[2])
