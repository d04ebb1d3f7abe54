from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest
from camera_replay.errors import SourceError
from camera_replay.frames import Frame
from camera_replay.playback import Player, Timing

START = 1_700_000_000_000_000_000


@dataclass
class ListSource:
    """Frames at given media times; `recorded` stamps make it look like a bag."""

    times: list[float]
    fps: float = 10.0
    recorded: list[int] | None = None
    t0: int = 5_000_000_000
    camera: None = None
    description: str = 'list'
    passes: int = field(default=0)

    def frames(self):
        self.passes += 1
        for i, t in enumerate(self.times):
            stamp = None if self.recorded is None else self.recorded[i]
            yield Frame(np.zeros((2, 2), np.uint8), 'mono8', t, 'list', i, stamp)


def play(source, timing, clock, limit=100, work=0.0):
    out = []
    for scheduled in Player(source, timing, lambda: START, clock=clock, stop=clock):
        out.append(scheduled)
        clock.now += work          # publishing takes time; the schedule must not slip
        if len(out) == limit:
            break
    return out


def test_frames_are_due_on_an_absolute_schedule_that_does_not_drift(fake_time):
    out = play(ListSource([i / 10 for i in range(50)]), Timing(), fake_time, work=0.07)
    start = out[0].due
    assert [s.due - start for s in out] == pytest.approx([i / 10 for i in range(50)])
    assert max(s.lateness for s in out) == pytest.approx(0.0, abs=1e-9)


def test_stamps_start_when_the_first_frame_is_due_not_before_the_source_opened(fake_time):
    class SlowToOpen(ListSource):
        def frames(self):
            fake_time.now += 0.5   # opening a video, decoding its first frame
            yield from super().frames()

    node_clock = lambda: round(fake_time.now * 1e9)   # noqa: E731 - the node's clock, on the same time here
    out = list(Player(SlowToOpen([i / 10 for i in range(5)]), Timing(), node_clock, clock=fake_time, stop=fake_time))
    # each frame is stamped when it is handed out to be published, as a camera stamps a frame when it takes it
    assert [s.stamp_ns for s in out] == [round(s.due * 1e9) for s in out]


@pytest.mark.parametrize('prefetch', [0, 2])
def test_each_frame_is_made_ready_to_publish_before_it_is_due(fake_time, prefetch):
    prepared_at = {}

    def prepare(frame):   # replay.output: the conversion and resize to what is published
        prepared_at[frame.index] = fake_time.now
        return f'published {frame.index}'

    out = list(Player(ListSource([i / 10 for i in range(6)]), Timing(), lambda: START, clock=fake_time,
                      stop=fake_time, prefetch=prefetch, prepare=prepare))
    assert [s.output for s in out] == [f'published {i}' for i in range(6)]
    assert all(prepared_at[s.frame.index] <= s.due for s in out)
    prepared_at.clear()   # frames before start_offset are never published, so never converted
    out = list(Player(ListSource([i / 10 for i in range(6)]), Timing(start_offset=0.25), lambda: START,
                      clock=fake_time, stop=fake_time, prefetch=prefetch, prepare=prepare))
    assert sorted(prepared_at) == [s.frame.index for s in out] == [3, 4, 5]


def test_rate_scales_wall_time_but_not_stamps(fake_time):
    out = play(ListSource([i / 10 for i in range(5)]), Timing(rate=2.0), fake_time)
    assert [s.due - out[0].due for s in out] == pytest.approx([i / 20 for i in range(5)])
    assert [s.stamp_ns - START for s in out] == [i * 100_000_000 for i in range(5)]


def test_video_stamps_are_start_plus_index_over_fps(fake_time):
    out = play(ListSource([i / 10 for i in range(4)]), Timing(fps=4.0), fake_time)
    assert [s.stamp_ns - START for s in out] == [0, 250_000_000, 500_000_000, 750_000_000]
    assert [s.clock_ns for s in out] == [s.stamp_ns for s in out]


def test_start_offset_skips_media_time_and_stamps_start_at_the_start_time(fake_time):
    out = play(ListSource([i / 10 for i in range(10)]), Timing(start_offset=0.5), fake_time)
    assert [s.frame.index for s in out] == [5, 6, 7, 8, 9]
    assert out[0].stamp_ns == START


def test_start_offset_past_the_end_is_an_error(fake_time):
    with pytest.raises(SourceError, match='past the end'):
        play(ListSource([0.0, 0.1]), Timing(start_offset=3.0), fake_time)


def test_a_non_looped_replay_ends_after_one_pass(fake_time):
    source = ListSource([0.0, 0.1, 0.2])
    assert len(play(source, Timing(), fake_time)) == 3 and source.passes == 1


def test_looped_stamps_keep_increasing_by_one_period_across_the_loop(fake_time):
    out = play(ListSource([0.0, 0.1, 0.2]), Timing(loop=True), fake_time, limit=9)
    stamps = [s.stamp_ns - START for s in out]
    assert stamps == [i * 100_000_000 for i in range(9)]
    assert [s.loop for s in out] == [0, 0, 0, 1, 1, 1, 2, 2, 2]
    assert [s.due - out[0].due for s in out] == pytest.approx([i / 10 for i in range(9)])


def test_bag_frames_keep_recorded_stamps_shifted_on_later_loops(fake_time):
    recorded = [9_000_000_000, 9_100_000_000, 9_300_000_000]     # header stamps
    source = ListSource([0.0, 0.1, 0.3], fps=10.0, recorded=recorded, t0=5_000_000_000)
    out = play(source, Timing(loop=True), fake_time, limit=6)
    assert [s.stamp_ns for s in out[:3]] == recorded
    assert [s.stamp_ns for s in out[3:]] == [r + 400_000_000 for r in recorded]
    assert [s.clock_ns for s in out] == [5_000_000_000, 5_100_000_000, 5_300_000_000,
                                         5_400_000_000, 5_500_000_000, 5_700_000_000]
    assert [s.due - out[0].due for s in out] == pytest.approx([0.0, 0.1, 0.3, 0.4, 0.5, 0.7])


def test_clock_never_goes_backwards_even_if_the_source_does(fake_time):
    source = ListSource([0.0, 0.2, 0.1, 0.3], recorded=[1, 2, 3, 4])
    clocks = [s.clock_ns for s in play(source, Timing(), fake_time)]
    assert clocks == sorted(clocks)


def test_stop_ends_a_looped_replay(fake_time):
    player = Player(ListSource([0.0, 0.1]), Timing(loop=True), lambda: START, clock=fake_time, stop=fake_time)
    seen = 0
    for _ in player:
        seen += 1
        if seen == 5:
            fake_time.set()
    assert seen == 5 and player.sent == 5


def test_prefetching_gives_the_same_frames_in_order_and_passes_errors_on(fake_time):
    source = ListSource([i / 10 for i in range(20)])
    out = [s.frame.index for s in Player(source, Timing(), lambda: START, clock=fake_time, stop=fake_time,
                                         prefetch=3)]
    assert out == list(range(20))

    class Broken(ListSource):
        def frames(self):
            yield from super().frames()
            raise SourceError('frame 3 cannot be decoded')

    with pytest.raises(SourceError, match='frame 3'):
        list(Player(Broken([0.0, 0.1, 0.2]), Timing(), lambda: START, clock=fake_time, stop=fake_time, prefetch=2))


def test_stop_while_prefetching_ends_quietly(fake_time):
    player = Player(ListSource([0.0, 0.1, 0.2]), Timing(loop=True), lambda: START, clock=fake_time, stop=fake_time,
                    prefetch=2)
    seen = 0
    for _ in player:
        seen += 1
        if seen == 3:        # the last frame of a pass: the next pass is being decoded when stop comes
            fake_time.set()
    assert seen == 3
