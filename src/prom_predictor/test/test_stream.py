"""Images become model frames, the stream is resampled by stamp, and the newest window wins."""
from __future__ import annotations

import threading

import numpy as np
import pytest
from prom_predictor.stream import (
    BadFrame,
    FrameStream,
    LatestWindowMailbox,
    PredictionScheduler,
    Window,
    decode_image,
    decode_pixels,
    to_model_input,
)

MS = 1_000_000  # ns


def _grey_scene(h=48, w=64):
    """A horizontal ramp: every pixel's grey level is known."""
    return np.tile(np.linspace(0, 1, w, dtype=np.float32), (h, 1))


@pytest.mark.parametrize('encoding', ['mono8', 'mono16', 'rgb8', 'bgr8', 'rgba8', 'bgra8', '32FC1'])
def test_every_accepted_encoding_decodes_to_the_same_grey_frame(encoding):
    grey = _grey_scene()
    if encoding == 'mono8':
        data = (grey * 255).round().astype(np.uint8)
    elif encoding == 'mono16':
        data = (grey * 65535).round().astype('<u2')
    elif encoding == '32FC1':
        data = grey.astype('<f4')
    else:
        rgb = (np.stack([grey] * 3, axis=2) * 255).round().astype(np.uint8)
        rgb[..., 0 if encoding.startswith('rgb') else 2] = 255  # a red tint, in the encoding's channel order
        data = np.concatenate([rgb, np.zeros_like(rgb[..., :1])], axis=2) if encoding.endswith('a8') else rgb
    raw = data.tobytes()
    image = decode_image(encoding, 48, 64, len(raw) // 48, raw)
    frame = to_model_input(image, channels=1, height=24, width=32)
    assert frame.shape == (1, 24, 32) and frame.dtype == np.float32
    expected = to_model_input(grey[:, :, None], 1, 24, 32)
    if encoding in ('mono8', 'mono16', '32FC1'):
        np.testing.assert_allclose(frame, expected, atol=2 / 255)
    else:  # red raised to full scale in the right channel: luma rises by 0.299·(1 − grey)
        np.testing.assert_allclose(frame, expected + 0.299 * (1 - expected), atol=2 / 255)


def test_rgb_model_gets_rgb_order_from_bgr_and_row_padding_is_skipped():
    pixels = np.zeros((4, 3, 3), np.uint8)
    pixels[..., 0] = 200  # blue in bgr8
    padded = np.concatenate([pixels.reshape(4, 9), np.full((4, 3), 77, np.uint8)], axis=1)  # step 12, not 9
    frame = to_model_input(decode_image('bgr8', 4, 3, 12, padded.tobytes()), channels=3, height=4, width=3)
    np.testing.assert_allclose(frame[2], 200 / 255)
    np.testing.assert_allclose(frame[:2], 0)


@pytest.mark.parametrize('encoding', ['bgr8', 'bgra8', 'rgba8', 'mono16'])
@pytest.mark.parametrize('channels', [1, 3])
def test_a_large_image_is_shrunk_before_its_channels_are_reordered_with_the_same_numbers(encoding, channels):
    """The node converts Pixels (resize first, 720p copies avoided); the frame must be the one the RGB image gives."""
    rng = np.random.default_rng(0)
    dtype, depth = ('<u2', 1) if encoding == 'mono16' else (np.uint8, len(encoding) - 1)
    raw = rng.integers(0, 255, (72, 128, depth)).astype(dtype).tobytes()
    args = (encoding, 72, 128, len(raw) // 72, raw)
    np.testing.assert_array_equal(to_model_input(decode_pixels(*args), channels, 24, 32),
                                  to_model_input(decode_image(*args), channels, 24, 32))


def test_big_endian_mono16():
    data = np.full((2, 2), 65535 // 2, '>u2').tobytes()
    assert decode_image('mono16', 2, 2, 4, data, is_bigendian=True) == pytest.approx(0.5, abs=1e-4)


@pytest.mark.parametrize('kind, args', [
    ('encoding', ('yuv422', 4, 4, 8, bytes(32))),
    ('step', ('mono8', 4, 4, 3, bytes(12))),
    ('size', ('mono8', 4, 4, 4, bytes(15))),
    ('size', ('rgb8', 4, 4, 12, bytes(40))),
])
def test_each_bad_input_class_is_refused_with_its_kind(kind, args):
    with pytest.raises(BadFrame) as e:
        decode_image(*args)
    assert e.value.kind == kind


@pytest.mark.parametrize('bad', [np.nan, np.inf, -np.inf])
def test_non_finite_float_pixels_are_refused(bad):
    pixels = np.zeros((4, 4), '<f4')
    pixels[1, 2] = bad
    with pytest.raises(BadFrame, match='NaN/inf') as e:
        decode_image('32FC1', 4, 4, 16, pixels.tobytes())
    assert e.value.kind == 'nonfinite'


def test_32fc1_is_scaled_by_float_max_and_clipped():
    pixels = np.array([[0.0, 2.0], [4.0, 9.0]], '<f4')
    image = decode_image('32FC1', 2, 2, 8, pixels.tobytes(), float_max=4.0)
    np.testing.assert_allclose(image[..., 0], [[0, 0.5], [1, 1]])


def _frame(value: float) -> np.ndarray:
    return np.full((1, 2, 2), value, np.float32)


def _push_all(stream: FrameStream, stamps_ns):
    results = [stream.push(s, _frame(i)) for i, s in enumerate(stamps_ns)]
    return results, [t for r in results for t in r.ticks]


def test_30hz_camera_into_10hz_model_keeps_the_frame_nearest_each_tick():
    stream = FrameStream(n_in=4, frame_period=0.1, max_gap=0.5)
    stamps = [1_000 * MS + round(i * 1e9 / 30) for i in range(31)]  # 1 s of a 30 Hz camera
    results, ticks = _push_all(stream, stamps)
    assert [t.stamp_ns for t in ticks] == stamps[::3]  # every third frame: the ones on the 0.1 s ticks
    assert not any(t.held for t in ticks) and not any(r.reset for r in results)
    windows = [r.window for r in results if r.window is not None]
    assert len(windows) == len(stamps[::3]) - 3  # one per new tick once the 4-frame buffer is full
    assert windows[-1].stamps_ns == stamps[::3][-4:] and windows[-1].frames.shape == (1, 4, 1, 2, 2)


def test_only_the_frames_that_fill_ticks_are_converted():
    stream = FrameStream(n_in=4, frame_period=0.1, max_gap=0.5)
    stamps = [1_000 * MS + round(i * 1e9 / 30) for i in range(31)]
    converted: list[int] = []

    def conversion(i):
        return lambda: converted.append(i) or _frame(i)

    ticks = [t for i, s in enumerate(stamps) for t in stream.push(s, conversion(i)).ticks]
    assert converted == list(range(0, 31, 3))   # one image in three, each once
    assert [float(t.frame[0, 0, 0]) for t in ticks] == [float(_frame(i)[0, 0, 0]) for i in range(0, 31, 3)]


def test_jittered_camera_uses_the_nearer_frame_even_if_it_came_before_the_tick():
    stream = FrameStream(n_in=2, frame_period=0.1, max_gap=0.5)
    #           tick 0   near tick 1 (early)  farther   near tick 2 (late)
    stamps = [0, 40 * MS, 96 * MS, 140 * MS, 160 * MS, 205 * MS]
    _, ticks = _push_all(stream, [s + 10**9 for s in stamps])
    assert [t.stamp_ns - 10**9 for t in ticks] == [0, 96 * MS, 205 * MS]


def test_a_late_frame_loses_to_the_nearer_one_before_the_tick():
    stream = FrameStream(n_in=2, frame_period=0.1, max_gap=0.5)
    _, ticks = _push_all(stream, [0, 96 * MS, 130 * MS, 170 * MS, 240 * MS])
    assert [t.stamp_ns for t in ticks] == [0, 96 * MS, 170 * MS]  # 170 is 30 ms from the 0.2 s tick, 240 is 40


def test_a_lost_frame_is_bridged_by_holding_the_last_one():
    stream = FrameStream(n_in=3, frame_period=0.1, max_gap=0.25)
    results, ticks = _push_all(stream, [0, 100 * MS, 300 * MS])  # the 0.2 s frame never came
    assert [(t.index, t.stamp_ns, t.held) for t in ticks] == [(0, 0, False), (1, 100 * MS, False),
                                                              (2, 100 * MS, True), (3, 300 * MS, False)]
    assert results[-1].window is not None and results[-1].window.stamps_ns == [100 * MS, 100 * MS, 300 * MS]


@pytest.mark.parametrize('last, reason', [(1900 * MS, 'exceeds max_gap'), (500 * MS, 'went backwards by 0.700 s')])
def test_a_long_gap_or_a_jump_back_beyond_max_gap_resets_the_buffer(last, reason):
    stream = FrameStream(n_in=3, frame_period=0.1, max_gap=0.25)
    results, _ = _push_all(stream, [1000 * MS, 1100 * MS, 1200 * MS, last])
    assert reason in results[-1].reset
    assert [t.stamp_ns for t in stream.ring_buffer] == [last] and results[-1].window is None
    assert results[-1].ticks[0].epoch == results[0].ticks[0].epoch + 1 and results[-1].ticks[0].index == 0


def test_a_single_late_frame_is_dropped_as_out_of_order_and_the_stream_goes_on():
    stream = FrameStream(n_in=3, frame_period=0.1, max_gap=0.25)
    _push_all(stream, [0, 100 * MS, 200 * MS])
    with pytest.raises(BadFrame) as e:
        stream.push(150 * MS, _frame(9))  # delivered after the 0.2 s frame
    assert e.value.kind == 'out_of_order'
    result = stream.push(300 * MS, _frame(3))
    assert not result.reset and result.window is not None
    assert result.window.stamps_ns == [100 * MS, 200 * MS, 300 * MS] and result.window.epoch == 0


def test_a_repeated_stamp_is_dropped_as_duplicate():
    stream = FrameStream(n_in=3, frame_period=0.1, max_gap=0.25)
    stream.push(0, _frame(0))
    with pytest.raises(BadFrame) as e:
        stream.push(0, _frame(1))
    assert e.value.kind == 'duplicate' and len(stream.ring_buffer) == 1


def _window(i: int) -> Window:
    return Window(np.zeros((1, 1, 1, 1, 1), np.float32), [i], 0, i)


def test_the_newest_window_wins_and_skipped_ones_are_counted():
    mailbox = LatestWindowMailbox()
    for i in range(5):
        mailbox.put(_window(i))
    taken = mailbox.take(timeout=0.0)
    assert taken is not None and taken.index == 4 and mailbox.skipped == 4
    assert mailbox.take(timeout=0.0) is None


def test_closing_the_mailbox_releases_a_waiting_worker():
    mailbox = LatestWindowMailbox()
    got = []
    worker = threading.Thread(target=lambda: got.append(mailbox.take()))
    worker.start()
    mailbox.close()
    worker.join(timeout=5)
    assert not worker.is_alive() and got == [None]


def test_predict_rate_posts_only_the_newest_window_per_timer_tick():
    mailbox = LatestWindowMailbox()
    scheduler = PredictionScheduler(mailbox, rate=2.0)
    scheduler.offer(_window(1))
    scheduler.offer(_window(2))
    assert mailbox.take(timeout=0.0) is None
    scheduler.on_timer()
    scheduler.on_timer()  # nothing new: nothing predicted twice
    taken = mailbox.take(timeout=0.0)
    assert taken is not None and taken.index == 2 and mailbox.skipped == 0 and mailbox.take(timeout=0.0) is None
