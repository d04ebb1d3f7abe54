#!/usr/bin/env python3
"""Why one prediction is slower at the node's 10 Hz pace than back to back: the shipped card on ONNX Runtime, one
thread, with different things between two predictions, interleaved in rounds so that the machine's drift falls on
every case alike. Prints a Markdown table (docs/prom_predictor.md, "At the node's pace").

    python scripts/bench/pace_probe.py [--rounds 4] [--runs 30] [--lead-in 1]
"""
from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np

REPO = Path(__file__).resolve().parents[2]


def busy(seconds: float) -> None:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


def main(argv: list[str] | None = None) -> int:
    from prom_predictor.config import DEFAULT_MODEL
    from prom_predictor.inference import OnnxRuntimeBackend
    from prom_predictor.model_card import load_card

    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--model', default=str(REPO / DEFAULT_MODEL))
    parser.add_argument('--rounds', type=int, default=4)
    parser.add_argument('--runs', type=int, default=30, help='predictions per case and round')
    parser.add_argument('--lead-in', type=float, default=1.0, help='seconds of each case untimed before its runs')
    args = parser.parse_args(argv)
    cv2.setNumThreads(1)   # the flow base's DIS on this thread too, as the node's backend at threads:=1 sets it
    card = load_card(args.model)
    backend = OnnxRuntimeBackend(card, 1)
    frames = np.random.default_rng(0).random((1, card.n_in, card.channels, card.height, card.width), np.float32)
    flush = np.ones(64 * 2**20 // 8)   # 64 MB: more than the caches

    def read_flush() -> None:
        flush.sum()

    def sleep_then_busy() -> None:
        time.sleep(0.08)
        busy(0.01)

    cases: dict[str, Callable[[], None]] = {
        'nothing (back to back)': lambda: None,
        "90 ms of `time.sleep` (the node's case)": lambda: time.sleep(0.09),
        '10 ms of sleep': lambda: time.sleep(0.01),
        '30 ms of sleep': lambda: time.sleep(0.03),
        '90 ms of busy-waiting in Python': lambda: busy(0.09),
        'reading 64 MB (the caches flushed), no sleep': read_flush,
        '80 ms of sleep, then 10 ms of busy-waiting': sleep_then_busy,
    }
    times: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(args.rounds):
        for name, between in cases.items():
            lead_in = time.perf_counter() + args.lead_in   # the same pattern untimed first: the CPU settles into it
            while time.perf_counter() < lead_in:
                between()
                backend.predict(frames)
            for _ in range(args.runs):
                between()
                start = time.perf_counter()
                backend.predict(frames)
                times[name].append(time.perf_counter() - start)
    print(f'{card.id}, ONNX Runtime, 1 thread, {args.rounds} × {args.runs} predictions per case\n')
    print('| between two predictions | p50 ms | p99 ms |\n|---|---|---|')
    for name, t in times.items():
        ms = np.array(t) * 1e3
        print(f'| {name} | {np.percentile(ms, 50):.1f} | {np.percentile(ms, 99):.1f} |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
