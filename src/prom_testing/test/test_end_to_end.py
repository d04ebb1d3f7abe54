"""The end-to-end benchmark's accounting (prom_testing.end_to_end.account) on a hand-made record: every loss it
reports is one that happened, at the hop where it happened, and the latencies are the ones the stamps say."""
from __future__ import annotations

import pytest
from prom_testing.end_to_end import EndToEndError, Record, Setup, account

T0 = 1_800_000_000 * 10**9
PERIOD = 100_000_000   # the model's 10 Hz


def camera(n: int) -> list[int]:
    return [T0 + round(i * 1e9 / 30) for i in range(n)]   # camera_replay's stamps at 30 Hz


def stream(frames: int = 90, held: tuple[int, ...] = (), skipped: tuple[int, ...] = (),
           unused: tuple[int, ...] = ()) -> Record:
    """A perfect run of `frames` frames, except the ticks in `held` repeat the previous frame, the windows ending at
    the ticks in `skipped` are not predicted and the predictions at the ticks in `unused` get no command. Each
    prediction arrives 20 ms after its newest frame's stamp, its first command 5 ms later; each camera_info 1 ms
    after its stamp."""
    record = Record(frames={stamp: stamp * 1e-9 + 0.001 for stamp in camera(frames)})
    ticks = []
    for k in range((frames + 2) // 3):   # a model tick every third camera frame
        ticks.append(ticks[-1] if k in held else T0 + k * PERIOD)
    for k in range(9, len(ticks)):
        if k in skipped or k in held:   # a window ending on a held tick is never made
            continue
        stamp = ticks[k]
        received = stamp * 1e-9 + 0.020
        record.predictions.append((received, stamp, tuple(ticks[k - 9:k + 1]), PERIOD))
        if k not in unused:
            cycle = stamp + 24_000_000
            record.plans[cycle] = stamp   # VelocityPlan.prediction_stamp
            record.commands += [(received + 0.005, cycle), (received + 0.055, cycle + 50_000_000)]
            record.plans[cycle + 50_000_000] = stamp
        record.commands.append((received + 0.003, stamp + 1))   # a stop cycle: planned on no prediction
    return record


def test_a_perfect_run_loses_nothing_and_times_each_hop():
    result = account(stream())
    assert result['frames'] == 90 and result['frame_period_s'] == 0.1 and result['n_in'] == 10
    assert {hop: r['lost'] for hop, r in result['losses'].items()} == {
        'ticks_not_filled': 0, 'windows_not_predicted': 0, 'predictions_not_used': 0}
    assert result['losses']['windows_not_predicted']['expected'] == 30 - 9
    latency = result['latency_ms']
    assert latency['camera']['p50'] == pytest.approx(1.0, abs=0.01) and latency['camera']['n'] == 90
    assert latency['image_to_prediction']['p50'] == pytest.approx(20.0, abs=0.01)
    assert latency['prediction_to_command']['p99'] == pytest.approx(5.0, abs=0.01)   # the first command, not later
    assert latency['image_to_command']['n'] == 21
    assert latency['image_to_command']['max'] == pytest.approx(25.0, abs=0.01)


def test_each_loss_is_counted_at_its_hop():
    result = account(stream(held=(12,), skipped=(20, 21), unused=(25,)))
    losses = result['losses']
    assert losses['ticks_not_filled']['lost'] == 1
    assert losses['windows_not_predicted']['lost'] == 3            # the held tick's window and the two skipped
    assert losses['predictions_not_used'] == {'predicted': 18, 'used': 17, 'warm_up': 0, 'lost': 1}


def test_the_predictions_before_the_planner_first_plans_on_one_are_its_warm_up_not_losses():
    result = account(stream(unused=(9, 10, 11, 25)))   # the first three: the planner's background filling
    assert result['losses']['predictions_not_used'] == {'predicted': 21, 'used': 17, 'warm_up': 3, 'lost': 1}
    # no more than the planner's background takes: a planner that started late lost the rest
    result = account(stream(unused=tuple(range(9, 19))))
    assert result['losses']['predictions_not_used'] == {'predicted': 21, 'used': 11, 'warm_up': 4, 'lost': 6}
    # and one that never plans loses them all
    result = account(stream(unused=tuple(range(9, 30))))
    assert result['losses']['predictions_not_used'] == {'predicted': 21, 'used': 0, 'warm_up': 0, 'lost': 21}


def test_frames_lost_at_an_edge_of_the_stream_say_which_edge():
    ticks = account(stream())['losses']['ticks_not_filled']
    assert (ticks['frames_before_first_input'], ticks['frames_after_last_input']) == (0, 2)   # 90 frames, 30 ticks
    record = stream()   # the stream's first frame never reached the predictor: its grid starts a tick later
    record.predictions = [(r, stamp, (inputs[1], *inputs[1:]) if inputs[0] == T0 else inputs, p)
                          for r, stamp, inputs, p in record.predictions]
    ticks = account(record)['losses']['ticks_not_filled']
    assert ticks['frames_before_first_input'] == 3 and ticks['lost'] == 1


def test_frames_the_probe_missed_at_the_start_are_still_counted_as_sent():
    record = stream()
    # the probe matched the camera late; the predictor had the first frames
    record.frames = dict(list(record.frames.items())[20:])
    result = account(record)
    assert result['frames'] == 90 and result['frames_seen_by_probe'] == 70 and result['camera_rate_hz'] == 30.0
    assert result['probe_missed_at_s'] == [round(k / 30, 2) for k in range(20)]   # when they were due
    assert {hop: r['lost'] for hop, r in result['losses'].items()} == {
        'ticks_not_filled': 0, 'windows_not_predicted': 0, 'predictions_not_used': 0}


def test_a_frame_the_probe_missed_in_the_stream_says_when_it_was_due():
    record = stream()
    del record.frames[sorted(record.frames)[45]]   # 1.5 s into the stream
    assert account(record)['probe_missed_at_s'] == [1.5]
    assert account(stream())['probe_missed_at_s'] == []


def test_nothing_to_measure_is_an_error_not_a_table_of_zeros():
    with pytest.raises(EndToEndError, match='nothing to measure'):
        account(Record(frames=dict.fromkeys(camera(30), 0.0)))


@pytest.mark.parametrize('size, encoding', [('320', 'mono8'), ('0x240', 'mono8'), ('320x240', 'rgb16')])
def test_a_bad_configuration_is_one_clear_error(size, encoding):
    with pytest.raises(EndToEndError):
        Setup.parse(size, encoding)
