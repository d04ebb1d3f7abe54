#!/usr/bin/env python3
"""Where one PROM-Net prediction spends its time in ONNX Runtime, and what int8 quantisation would buy.

    source scripts/env.sh && python scripts/bench/predictor_profile.py      # about 1 min

ONNX Runtime's own profile of `--runs` predictions at 1 thread, summed per operator type (convolutions per input
shape), for the card's float32 ONNX and its int8 model (`onnxruntime_int8`, written by `export --data`), and the two
timed against each other, interleaved, at 1 and 2 threads. Their accuracy on held-out data is in the card. Writes
docs/results/predictor_profile.json."""
from __future__ import annotations

import argparse
import collections
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import onnxruntime as ort
from prom_common.cli import run_cli
from prom_predictor.config import resolve_model_path
from prom_predictor.errors import ModelCardError
from prom_predictor.inference import blank_conditions, model_inputs
from prom_predictor.model_card import load_card

REPO = Path(__file__).resolve().parents[2]
OUT = REPO / 'docs' / 'results' / 'predictor_profile.json'


def session(path: Path, threads: int, profile: bool = False) -> ort.InferenceSession:
    options = ort.SessionOptions()  # as prom_predictor.inference sets it up
    options.intra_op_num_threads, options.inter_op_num_threads = threads, 1
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    options.add_session_config_entry('session.intra_op.allow_spinning', '0')
    options.enable_profiling = profile
    return ort.InferenceSession(str(path), options, providers=['CPUExecutionProvider'])


def op_profile(path: Path, feed: dict[str, np.ndarray], runs: int) -> dict[str, Any]:
    s = session(path, 1, profile=True)
    for _ in range(runs):
        s.run(None, feed)
    trace = Path(s.end_profiling())  # ONNX Runtime writes it into the working directory
    events = json.loads(trace.read_text())
    trace.unlink()
    by_op: dict[str, list[float]] = collections.defaultdict(list)
    by_conv: dict[str, list[float]] = collections.defaultdict(list)
    for e in events:
        if e.get('cat') != 'Node' or not e['name'].endswith('_kernel_time'):
            continue
        op = e['args']['op_name']
        by_op[op].append(e['dur'] / 1000)
        if op in ('Conv', 'ConvTranspose', 'QLinearConv'):
            shapes = [list(t.values())[0] for t in e['args'].get('input_type_shape', [])[:2]]
            by_conv[f'{op} {shapes}'].append(e['dur'] / 1000)
    total = sum(map(sum, by_op.values())) / runs
    ops = {op: {'ms_per_prediction': round(sum(v) / runs, 3), 'nodes': len(v) // runs,
                'share': round(sum(v) / runs / total, 3)}
           for op, v in sorted(by_op.items(), key=lambda kv: -sum(kv[1]))}
    convs = {k: {'ms_per_prediction': round(sum(v) / runs, 3), 'calls': len(v) // runs}
             for k, v in sorted(by_conv.items(), key=lambda kv: -sum(kv[1]))}
    return {'kernel_ms_per_prediction': round(total, 3), 'by_operator': ops, 'convolutions_by_input_shape': convs}


def timed(paths: dict[str, Path], feed: dict[str, np.ndarray], threads: int, rounds: int) -> dict[str, float]:
    sessions = {k: session(p, threads) for k, p in paths.items()}
    times: dict[str, list[float]] = {k: [] for k in paths}
    for _ in range(rounds):  # interleaved, so the machine's load falls on every case alike
        for k, s in sessions.items():
            for _ in range(3):
                start = time.perf_counter()
                s.run(None, feed)
                times[k].append(time.perf_counter() - start)
    return {k: round(float(np.median(v)) * 1000, 2) for k, v in times.items()}


def main(argv: list[str] | None = None) -> int:
    return run_cli(_main, argv)


def _main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--model', default='', help='model card (default: the shipped one)')
    p.add_argument('--runs', type=int, default=50, help='predictions profiled')
    p.add_argument('--rounds', type=int, default=60, help='interleaved timing rounds (3 predictions per case each)')
    p.add_argument('--out', default=str(OUT))
    args = p.parse_args(argv)
    card = load_card(resolve_model_path(args.model))
    frames = np.random.default_rng(0).random((1, card.n_in, card.channels, card.height, card.width), np.float32)
    one = model_inputs(card, frames, **blank_conditions(card))   # and a flow base from the frames, as the node's
    int8_files = card.backend_files('onnxruntime_int8')
    if not int8_files:
        raise ModelCardError(f'{card.root / "card.json"} has no int8 model: export it with --data first')
    q8 = card.path(int8_files[0])
    result: dict[str, Any] = {'command': ' '.join(['python', 'scripts/bench/predictor_profile.py', *argv]),
                              'model': card.id, 'load_average_at_start': os.getloadavg(),
                              'float32_profile_1_thread': op_profile(card.onnx_path, one, args.runs),
                              'int8_profile_1_thread': op_profile(q8, one, args.runs)}
    paths = {'float32': card.onnx_path, 'int8': q8}
    result['p50_ms'] = {f'{t}_threads': timed(paths, one, t, args.rounds) for t in (1, 2)}
    result['int8_accuracy_on_held_out_data'] = card.backends['onnxruntime_int8'].get('accuracy')
    result['load_average_at_end'] = os.getloadavg()
    Path(args.out).write_text(json.dumps(result, indent=1) + '\n')
    f32, i8 = result['float32_profile_1_thread'], result['int8_profile_1_thread']
    print(f"model {card.id}; float32 kernels {f32['kernel_ms_per_prediction']} ms per prediction at 1 thread:")
    for op, v in list(f32['by_operator'].items())[:6]:
        print(f"  {op:20s} {v['ms_per_prediction']:7.2f} ms  {v['nodes']:4d} nodes  {100 * v['share']:4.1f} %")
    for k, v in list(f32['convolutions_by_input_shape'].items())[:4]:
        print(f"  {k}: {v['ms_per_prediction']:.2f} ms over {v['calls']} calls")
    qconv = i8['by_operator'].get('QLinearConv', {}).get('ms_per_prediction')
    print(f"int8: kernels {i8['kernel_ms_per_prediction']} ms, of which QLinearConv {qconv} ms")
    print(f"p50 float32 / int8: {result['p50_ms']}; load {result['load_average_at_start']}")
    print(f'wrote {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
