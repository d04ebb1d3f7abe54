#!/usr/bin/env python3
"""Latency of one full PROM-Net prediction (n_in → n_out frames) on this machine, and of the running node.

    source scripts/env.sh && python scripts/bench/predictor_latency.py            # about 40 s

For a model card (default: the shipped models/prom_net_paper): p50/p99 of one prediction with ONNX Runtime and torch
eager at 1 and 2 threads, the achieved GFLOP/s beside an fp32 GEMM peak measured in the same run, and the node's time
from image receipt to Prediction published. Writes docs/results/predictor_latency.json. Timings on a shared machine
are noisy: compare the ratios within one run."""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[2]
os.environ.setdefault('ROS_DOMAIN_ID', str(random.Random(os.getpid()).randint(101, 200)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from prom_common.cli import run_cli  # noqa: E402
from prom_predictor.config import resolve_model_path  # noqa: E402
from prom_predictor.errors import ModelCardError  # noqa: E402
from prom_predictor.inference import load_backend, window_shape  # noqa: E402
from prom_predictor.model_card import ModelCard, TensorSpec, load_card  # noqa: E402


def stand_in_paper(folder: Path) -> Path:
    """The paper's architecture (prom_predictor.model defaults) with untrained weights, exported as a model card."""
    import torch
    from prom_predictor.export import export_onnx
    from prom_predictor.model import PromNetConfig, build_model, config_to_dict, count_flops, count_params
    from safetensors.torch import save_file

    torch.manual_seed(0)
    cfg = PromNetConfig()
    model = build_model(cfg).eval()
    save_file({k: v.contiguous() for k, v in model.state_dict().items()}, str(folder / 'weights.safetensors'))
    export_onnx(model, folder / 'model.onnx', cfg.n_in, cfg.channels, cfg.height, cfg.width)
    shape: list[int | str] = [1, cfg.n_in, cfg.channels, cfg.height, cfg.width]
    card = ModelCard(id='', name='prom_net_paper_untrained', arch=config_to_dict(cfg), n_in=cfg.n_in, n_out=cfg.n_out,
                     height=cfg.height, width=cfg.width, channels=cfg.channels, frame_period=0.1,
                     latent_shape=cfg.latent_shape, weights='weights.safetensors', onnx='model.onnx',
                     inputs=[TensorSpec('frames', shape, 'float32', [0.0, 1.0])],
                     params=count_params(model), root=folder,
                     flops=count_flops(model, cfg.n_in, cfg.channels, cfg.height, cfg.width),
                     training={'note': 'untrained stand-in for latency only'})
    card.record_files()
    card.save(folder / 'card.json')
    return folder / 'card.json'


def choose_card(args: argparse.Namespace, scratch: Path) -> tuple[ModelCard, str]:
    if args.model:
        return load_card(args.model), 'given'
    try:
        return load_card(resolve_model_path('')), 'shipped'
    except ModelCardError:
        pass
    if args.stand_in == 'paper':
        try:
            return load_card(stand_in_paper(scratch)), 'untrained paper architecture (no shipped model yet)'
        except ImportError as e:
            print(f'paper architecture not available ({e}); using the copy-last fixture', file=sys.stderr)
    from prom_testing.fixture_model import write_fixture_model
    return load_card(write_fixture_model(scratch)), 'copy-last fixture (no shipped model yet)'


def time_backends(backends: dict[str, tuple[Any, int]], frames: np.ndarray, seconds: float,
                  block: int = 5) -> dict[str, list[float]]:
    """Seconds per prediction of each backend, measured in interleaved blocks of `block` runs for about `seconds`
    per backend, so that the load of a shared machine falls on every case alike."""
    import torch

    times: dict[str, list[float]] = {name: [] for name in backends}
    spent = dict.fromkeys(backends, 0.0)
    for backend, threads in backends.values():
        torch.set_num_threads(threads)
        for _ in range(3):
            backend.predict(frames)  # warm-up: first runs allocate and pick kernels
    while min(spent.values()) < seconds:
        for name, (backend, threads) in backends.items():
            torch.set_num_threads(threads)  # torch's pool is global; ONNX Runtime sessions have their own
            start_block = time.perf_counter()
            for _ in range(block):
                start = time.perf_counter()
                backend.predict(frames)
                times[name].append(time.perf_counter() - start)
            spent[name] += time.perf_counter() - start_block
    return times


def gemm_peak(threads: int, n: int = 1024, seconds: float = 1.0) -> float:
    """Best fp32 GFLOP/s of an n×n×n matrix product with torch at `threads` threads."""
    import torch

    torch.set_num_threads(threads)
    a, b = torch.rand(n, n), torch.rand(n, n)
    best, end = float('inf'), time.perf_counter() + seconds
    for _ in range(3):
        torch.mm(a, b)
    while time.perf_counter() < end:
        start = time.perf_counter()
        torch.mm(a, b)
        best = min(best, time.perf_counter() - start)
    return 2 * n**3 / best / 1e9


def node_end_to_end(card: ModelCard, seconds: float, threads: int) -> dict[str, Any]:
    """Run the installed node on a 30 Hz generated camera stream; its own latency figures and publish → receive."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import Image

    from prom_msgs.msg import Prediction

    exe = REPO / 'ros2_ws' / 'install' / 'prom_predictor' / 'lib' / 'prom_predictor' / 'node'
    log = tempfile.NamedTemporaryFile(prefix='predictor-bench-', suffix='.log', delete=False)
    proc = subprocess.Popen([str(exe), '--ros-args', '-p', f'model:={card.root / "card.json"}', '-p',
                             f'threads:={threads}', '-p', 'reliability:=reliable', '-p', 'depth:=10'],
                            stdout=log, stderr=subprocess.STDOUT)
    rclpy.init()
    node = rclpy.create_node('predictor_latency_bench')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    sent: dict[int, float] = {}
    over_dds: list[float] = []
    statuses: list[dict[str, str]] = []

    def on_prediction(msg: Prediction) -> None:
        key = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
        if key in sent:
            over_dds.append(time.perf_counter() - sent[key])

    def on_diagnostics(msg: DiagnosticArray) -> None:
        statuses.extend({kv.key: kv.value for kv in s.values} for s in msg.status if s.name.endswith(': prediction'))

    node.create_subscription(Prediction, '/prom/prediction', on_prediction, 10)
    node.create_subscription(DiagnosticArray, '/diagnostics', on_diagnostics, 10)
    publisher = node.create_publisher(Image, '/camera/image_raw', 10)
    try:
        deadline = time.monotonic() + 30
        while publisher.get_subscription_count() == 0 and time.monotonic() < deadline and proc.poll() is None:
            executor.spin_once(timeout_sec=0.05)
        if publisher.get_subscription_count() == 0:
            raise ModelCardError(f'the node did not subscribe: {Path(log.name).read_text()[-2000:]}')
        h, w, base = 240, 320, 1_000 * 10**9
        background = np.tile(np.linspace(20, 80, w).astype(np.uint8), (h, 1))
        start, i = time.monotonic(), 0
        while time.monotonic() - start < seconds:
            frame = background.copy()
            frame[80:160, (4 * i) % 240:(4 * i) % 240 + 80] = 230
            msg = Image(height=h, width=w, encoding='mono8', step=w, data=frame.tobytes())
            stamp = base + round(i * 1e9 / 30)
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, 10**9)
            sent[stamp] = time.perf_counter()
            publisher.publish(msg)
            i += 1
            next_frame = start + i / 30
            while time.monotonic() < next_frame:
                executor.spin_once(timeout_sec=max(0.0, next_frame - time.monotonic()))
        settle = time.monotonic() + 1.5  # one more diagnostics message after the last prediction
        while time.monotonic() < settle:
            executor.spin_once(timeout_sec=0.05)
    finally:
        proc.send_signal(2)
        proc.wait(timeout=10)
        node.destroy_node()
        rclpy.try_shutdown()
        os.unlink(log.name)
    last = statuses[-1] if statuses else {}
    ms = [t * 1000 for t in over_dds]
    return {
        'camera': f'{w}×{h} mono8 at 30 Hz for {seconds:g} s ({i} images); node threads {threads}',
        'end_to_end_ms_in_node': {'p50': float(last.get('end_to_end_p50_ms', 'nan')),
                                  'p99': float(last.get('end_to_end_p99_ms', 'nan')),
                                  'what': 'image callback entry → Prediction published (the node\'s diagnostics)'},
        'inference_ms_in_node': {'p50': float(last.get('inference_p50_ms', 'nan')),
                                 'p99': float(last.get('inference_p99_ms', 'nan'))},
        'publish_to_receive_ms_over_dds': {'p50': float(np.percentile(ms, 50)) if ms else None,
                                           'p99': float(np.percentile(ms, 99)) if ms else None, 'n': len(ms),
                                           'what': 'camera image published → its Prediction received, same process'},
        'predictions': int(last.get('predictions', 0)), 'skipped_windows': int(last.get('skipped_windows', 0)),
        'images_dropped': int(last.get('images_dropped', 0)),
    }


def summary(times: list[float], flops: int) -> dict[str, Any]:
    ms = np.array(times) * 1000
    p50 = float(np.percentile(ms, 50))
    return {'p50_ms': round(p50, 3), 'p99_ms': round(float(np.percentile(ms, 99)), 3), 'runs': len(times),
            'gflops_at_p50': round(flops / (p50 / 1000) / 1e9, 2) if flops else None}


def _main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--model', help='model card (default: the shipped one, else a stand-in)')
    parser.add_argument('--stand-in', choices=('paper', 'fixture'), default='paper',
                        help='what to time while no model is shipped (default: untrained paper architecture)')
    parser.add_argument('--seconds', type=float, default=3.0, help='timing budget per backend case')
    parser.add_argument('--node-seconds', type=float, default=5.0, help='length of the camera stream for the node')
    parser.add_argument('--no-node', action='store_true', help='skip the node end-to-end measurement')
    parser.add_argument('--omp-wait-policy', choices=('PASSIVE', 'ACTIVE'), default='PASSIVE',
                        help="torch's OpenMP idle threads: PASSIVE (sleep) as the node's torch backend sets it")
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'predictor_latency.json')
    args = parser.parse_args(argv)
    os.environ['OMP_WAIT_POLICY'] = args.omp_wait_policy  # before torch is first imported (by the stand-in or backend)
    with tempfile.TemporaryDirectory() as scratch:
        card, origin = choose_card(args, Path(scratch))
        frames = np.random.default_rng(0).random(window_shape(card), dtype=np.float32)
        print(f'model {card.id} ({origin}): {card.params} parameters, {card.flops / 1e6:.1f} MFLOP per prediction')
        backends = {f'{name}_{threads}_threads': (load_backend(name, card, threads), threads)
                    for name in ('onnxruntime', 'torch') for threads in (1, 2)}
        cases = {name: summary(t, card.flops) for name, t in time_backends(backends, frames, args.seconds).items()}
        for name, result in cases.items():
            print(f'{name:22s}: p50 {result["p50_ms"]:7.2f} ms  p99 {result["p99_ms"]:7.2f} ms  '
                  f'{result["gflops_at_p50"]} GFLOP/s  ({result["runs"]} runs)')
        del backends
        peak = {f'{t}_threads': round(gemm_peak(t), 1) for t in (1, 2)}
        print(f'fp32 GEMM 1024³ peak: {peak["1_threads"]} GFLOP/s (1 thread), {peak["2_threads"]} (2 threads)')
        node = None if args.no_node else node_end_to_end(card, args.node_seconds, threads=2)
        if node:
            e2e = node['end_to_end_ms_in_node']
            print(f'node end to end (image received → Prediction published): p50 {e2e["p50"]:.2f} ms, '
                  f'p99 {e2e["p99"]:.2f} ms; {node["predictions"]} predictions, {node["skipped_windows"]} skipped')
    result = {
        'command': 'python scripts/bench/predictor_latency.py ' + ' '.join(argv),
        'machine': {'cpu': _cpu(), 'cores': os.cpu_count(), 'load_average_at_start': os.getloadavg(),
                    'python': platform.python_version()},
        'model': {'id': card.id, 'origin': origin, 'params': card.params, 'flops_per_prediction': card.flops,
                  'input_shape': list(window_shape(card)), 'n_out': card.n_out},
        'prediction_latency': cases,
        'gemm_fp32_peak_gflops': peak,
        'settings': {'omp_wait_policy': args.omp_wait_policy, 'onnxruntime_spinning': False,
                     'seconds_per_case': args.seconds, 'timing': 'cases interleaved in blocks of 5 runs'},
        'node': node,
        'goal': 'p50 ≤ 10 ms for one prediction on 2 threads',
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + '\n')
    print(f'wrote {args.out}\n\n{markdown(result)}')
    return 0


def markdown(result: dict[str, Any]) -> str:
    """The figures as the Markdown table docs/prom_predictor.md shows."""
    model, peak = result['model'], result['gemm_fp32_peak_gflops']
    rows = [f"Model `{model['id']}` ({model['origin']}), {model['params']:,} parameters, "
            f"{model['flops_per_prediction'] / 1e9:.2f} GFLOP per prediction, input {tuple(model['input_shape'])}; "
            f"fp32 GEMM peak {peak['1_threads']} GFLOP/s (1 thread), {peak['2_threads']} (2 threads); load average "
            f"{result['machine']['load_average_at_start'][0]:.1f} on {result['machine']['cores']} cores.", '',
            '| one prediction | p50 ms | p99 ms | GFLOP/s at p50 |', '|---|---|---|---|']
    for name, case in result['prediction_latency'].items():
        rows.append(f"| {name.replace('_', ' ').replace('1 threads', '1 thread')} | {case['p50_ms']:.1f} | "
                    f"{case['p99_ms']:.1f} | {case['gflops_at_p50']} |")
    node = result['node']
    if node:
        e2e, dds = node['end_to_end_ms_in_node'], node['publish_to_receive_ms_over_dds']
        rows.append(f"| node: image received → Prediction published ({node['camera']}) | {e2e['p50']:.1f} | "
                    f"{e2e['p99']:.1f} | |")
        if dds['p50'] is not None:
            rows.append(f"| node over DDS: image published → Prediction received | {dds['p50']:.1f} | "
                        f"{dds['p99']:.1f} | |")
    return '\n'.join(rows)


def _cpu() -> str:
    try:
        for line in Path('/proc/cpuinfo').read_text().splitlines():
            if line.startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


if __name__ == '__main__':
    sys.exit(run_cli(_main))
