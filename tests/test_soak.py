"""A short soak of the stack (scripts/bench/soak.py runs 30 minutes): nothing crashes, every process stops cleanly,
at most 5 % of the camera frames is lost on the way to prom_predictor (its subscription is best effort, the REP-2003
default; a loaded 2-core machine lost 1.2 % in a one-minute bench run), and predictions keep reaching the planner
and the probe for the whole run."""
from __future__ import annotations

from prom_testing.soak import soak

SECONDS = 120.0   # the CI length


def test_the_stack_runs_for_two_minutes_without_crash_loss_or_stall(probe, tmp_path):
    result = soak(probe, tmp_path, SECONDS, rss_every=5.0)
    assert not result['crashed'] and not result['tracebacks'], result
    assert set(result['exit_codes'].values()) == {0}, result
    camera = result['hops']['camera_to_predictor']
    assert camera['sent'] and 0 <= camera['lost'] <= 0.05 * camera['sent'], result['hops']
    planner = result['hops']['predictor_to_planner']
    assert planner['published'] and planner['accepted'] > 0.9 * planner['published'], result['hops']
    assert all(m['predictions'] > 0 for m in result['latency_ms_per_minute']), result['latency_ms_per_minute']
