#!/usr/bin/env python3
"""Latency of one full PROM-Net prediction (n_in → n_out frames) with every backend on this machine, and of the node.

    source scripts/env.sh && python scripts/bench/predictor_latency.py --write-docs       # about 2 min

For a model card (default: the shipped one, prom_predictor.config.DEFAULT_MODEL): every inference backend the card has
files for, at 1 and 2 threads, interleaved in one run, plus ONNX Runtime with spinning idle threads and the PROM-Net
graph before export's rearrangement (and, for a card whose base is made from the frames, that optical flow alone):
p50/p99 of one prediction, the achieved GFLOP/s beside an fp32 GEMM peak measured in the same run, CPU time per
prediction, the CPU a backend burns while the node waits for frames (idle, and at 10 Hz), each backend's accuracy
against float32 as its card records it, what `backend:=auto` chooses, the load average, and the node's time from image
receipt to Prediction published. Writes docs/results/predictor_latency.json (with --write-docs also the table in
docs/prom_predictor.md and the README rows). Timings on a shared machine are noisy: compare the ratios within one
run."""
from __future__ import annotations

import argparse
import json
import os
import platform
import random
import shlex
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[2]
os.environ.setdefault('ROS_DOMAIN_ID', str(random.Random(os.getpid()).randint(101, 200)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from prom_common.cli import run_cli  # noqa: E402
from prom_common.machine import busy_cores, cpu_model, vector_extensions  # noqa: E402
from prom_predictor.config import resolve_model_path  # noqa: E402
from prom_predictor.errors import ModelCardError  # noqa: E402
from prom_predictor.inference import (  # noqa: E402
    BACKENDS,
    REFERENCE,
    OnnxRuntimeBackend,
    OpticalFlowBackend,
    choose_backend,
    load_backend,
    window_before,
    window_shape,
)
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


@dataclass
class Case:
    """One way of running the model: a backend at a thread count (and, for ONNX Runtime, spinning or not)."""
    backend: Any
    name: str  # the backend's registry name
    threads: int
    note: str = ''
    paces: bool = True  # the run lasts until every pacing case had its seconds; a part timed alone (fast) does not


def make_cases(card: ModelCard, scratch: Path, threads: tuple[int, ...], torch_compile: bool) -> dict[str, Case]:
    """Every backend the card has files for at each thread count, plus the trade-offs the defaults were chosen on:
    ONNX Runtime with spinning idle threads, and the PROM-Net graph before inference_graph's rearrangement."""
    cases: dict[str, Case] = {}
    for name in BACKENDS:
        for t in threads:
            try:
                note = 'its second part timed, the first run ahead (CPU: both)' if name == 'onnxruntime_ahead' else ''
                cases[f'{name} {t}t'] = Case(load_backend(name, card, t), name, t, note)
            except ModelCardError as e:
                print(f'{name}: not timed ({e})', file=sys.stderr)
    top = max(threads)
    if card.base_from_frames:   # what each backend above spends making the flow base, on the backends' cv2 threads
        cases[f'flow base alone {top}t'] = Case(OpticalFlowBackend(card, top), OpticalFlowBackend.name, top,
                                                'OpenCV DIS and the remaps, in every row above', paces=False)
    cases[f'onnxruntime {top}t spinning'] = Case(OnnxRuntimeBackend(card, top, spinning=True), 'onnxruntime', top,
                                                 'idle threads spin (allow_spinning=1)')
    if card.arch.get('arch') == 'prom_net':
        from prom_predictor.export import export_onnx
        from prom_predictor.model import load_model

        plain = scratch / 'plain.onnx'
        export_onnx(load_model(card), plain, card.n_in, card.channels, card.height, card.width, rearranged=False)
        cases[f'onnxruntime {top}t plain graph'] = Case(OnnxRuntimeBackend(card, top, path=plain), 'onnxruntime', top,
                                                        'PromNet as trained, before inference_graph')
        if torch_compile:
            cases[f'torch.compile {top}t'] = Case(CompiledTorch(card, top), 'torch', top, 'inductor, default mode')
    return cases


class CompiledTorch:
    """torch.compile (inductor) of the inference graph: measured, not a node backend (see docs/prom_predictor.md)."""
    name = 'torch'

    def __init__(self, card: ModelCard, threads: int) -> None:
        import torch
        from prom_predictor.inference_graph import inference_graph
        from prom_predictor.model import load_model

        torch.set_num_threads(threads)
        self._torch = torch
        self._model = torch.compile(inference_graph(load_model(card)))
        start = time.perf_counter()
        self.predict(np.zeros(window_shape(card), np.float32))
        self.compile_s = time.perf_counter() - start

    def predict(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        with self._torch.inference_mode():
            predicted, latent = self._model(self._torch.from_numpy(frames))
        return predicted.numpy(), latent.numpy()


def time_cases(cases: dict[str, Case], frames: np.ndarray, seconds: float,
               block: int = 5) -> tuple[dict[str, list[float]], dict[str, float]]:
    """Seconds per prediction of each case, measured in interleaved blocks of `block` runs for about `seconds` per
    case, so that the load of a shared machine falls on every case alike; and the process CPU seconds per prediction
    (every thread, so a spinning pool shows)."""
    import torch

    times: dict[str, list[float]] = {name: [] for name in cases}
    cpu = dict.fromkeys(cases, 0.0)
    spent = dict.fromkeys(cases, 0.0)
    for case in cases.values():
        torch.set_num_threads(case.threads)
        for _ in range(3):
            case.backend.predict(frames)  # warm-up: first runs allocate and pick kernels
    while min(spent[name] for name, case in cases.items() if case.paces) < seconds:
        for name, case in cases.items():
            torch.set_num_threads(case.threads)  # torch's pool is global; the other engines have their own
            start_block, start_cpu = time.perf_counter(), time.process_time()
            for _ in range(block):
                encode_ahead(case.backend, frames)
                start = time.perf_counter()
                case.backend.predict(frames)
                times[name].append(time.perf_counter() - start)
            cpu[name] += time.process_time() - start_cpu
            spent[name] += time.perf_counter() - start_block
    return times, {name: cpu[name] / len(times[name]) for name in cases}


def encode_ahead(backend: Any, frames: np.ndarray) -> None:
    """For onnxruntime_ahead, what the node does after the prediction before `frames`: encode its first frames
    (the window one tick before, whose newest n_in - 1 frames they are), so that `predict(frames)` runs the rest."""
    ahead = getattr(backend, 'encode_ahead', None)
    if ahead is not None:
        ahead(window_before(frames))


def waiting_cpu(cases: dict[str, Case], frames: np.ndarray, idle_s: float = 1.0,
                rate: float = 10.0, duty_s: float = 5.0) -> dict[str, dict[str, Any]]:
    """Each case as the node runs it, waiting for frames: the process's CPU % in the `idle_s` after one prediction
    (idle pools that spin show here); and at the node's pace, one prediction every 1/rate s for `duty_s`, its CPU %
    and the latency of those predictions (the CPU idles between them, as in the node; back to back it does not)."""
    import torch

    out: dict[str, dict[str, Any]] = {}
    for name, case in cases.items():
        torch.set_num_threads(case.threads)
        case.backend.predict(frames)
        start_wall, start_cpu = time.perf_counter(), time.process_time()
        time.sleep(idle_s)
        idle = (time.process_time() - start_cpu) / (time.perf_counter() - start_wall)
        start_wall, start_cpu = time.perf_counter(), time.process_time()
        paced = []
        encode_ahead(case.backend, frames)
        for k in range(round(duty_s * rate)):
            start = time.perf_counter()
            case.backend.predict(frames)
            paced.append(time.perf_counter() - start)
            encode_ahead(case.backend, frames)   # after each prediction, as the node does
            time.sleep(max(0.0, start_wall + (k + 1) / rate - time.perf_counter()))
        duty = (time.process_time() - start_cpu) / (time.perf_counter() - start_wall)
        out[name] = {'idle_cpu_percent': round(100 * idle, 1), f'cpu_percent_at_{rate:g}_hz': round(100 * duty, 1),
                     f'at_{rate:g}_hz': summary(paced)}
    return out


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
        'backend': last.get('backend'), 'backend_choice': last.get('backend_choice'),
        'predictions': int(last.get('predictions', 0)), 'skipped_windows': int(last.get('skipped_windows', 0)),
        'images_dropped': int(last.get('images_dropped', 0)),
    }


def summary(times: list[float]) -> dict[str, Any]:
    ms = np.array(times) * 1000
    return {'p50_ms': round(float(np.percentile(ms, 50)), 3), 'p99_ms': round(float(np.percentile(ms, 99)), 3),
            'runs': len(times)}


def accuracy(card: ModelCard, backend: str) -> dict[str, Any] | None:
    """The backend's accuracy against float32 ONNX Runtime on held-out data, as `export --data` recorded it."""
    if backend == REFERENCE:
        return {'worst_ssim_delta': 0.0, 'worst_psnr_delta_db': 0.0, 'passed': True, 'reference': True}
    gate = card.backends.get(backend, {}).get('accuracy')
    return None if gate is None else {k: gate[k] for k in ('worst_ssim_delta', 'worst_psnr_delta_db', 'passed')}


def graph_flops(card: ModelCard, rearranged: bool) -> int:
    """FLOPs of the graph a case runs: the card's (the model as trained) or inference_graph's rearrangement."""
    if not rearranged or card.arch.get('arch') != 'prom_net':
        return card.flops
    from prom_predictor.inference_graph import inference_graph
    from prom_predictor.model import count_flops, load_model

    return count_flops(inference_graph(load_model(card)), card.n_in, card.channels, card.height, card.width)


def _main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--model', help='model card (default: the shipped one, else a stand-in)')
    parser.add_argument('--stand-in', choices=('paper', 'fixture'), default='paper',
                        help='what to time while no model is shipped (default: untrained paper architecture)')
    parser.add_argument('--seconds', type=float, default=3.0, help='timing budget per case')
    parser.add_argument('--threads', default='1,2', help='thread counts to time every backend at')
    parser.add_argument('--torch-compile', action='store_true',
                        help='also time torch.compile (inductor) of the inference graph; compiling takes minutes')
    parser.add_argument('--node-seconds', type=float, default=5.0, help='length of the camera stream for the node')
    parser.add_argument('--no-node', action='store_true', help='skip the node end-to-end measurement')
    parser.add_argument('--omp-wait-policy', choices=('PASSIVE', 'ACTIVE'), default='PASSIVE',
                        help="torch's OpenMP idle threads: PASSIVE (sleep) as the node's torch backend sets it")
    parser.add_argument('--busy-cores', type=int, default=0, metavar='N',
                        help='hold N cores with busy loops (other processes) while measuring: the issue\'s "one core '
                             'busy" run')
    parser.add_argument('--out', type=Path, default=REPO / 'docs' / 'results' / 'predictor_latency.json')
    parser.add_argument('--write-docs', action='store_true',
                        help='put the figures into README.md and docs/prom_predictor.md (default results file only)')
    parser.add_argument('--docs-from', type=Path, metavar='JSON',
                        help='measure nothing: write the docs from an earlier run\'s results file')
    args = parser.parse_args(argv)
    if args.docs_from:
        result = json.loads(args.docs_from.read_text())
        write_docs(result, markdown(result))
        return 0
    os.environ['OMP_WAIT_POLICY'] = args.omp_wait_policy  # before torch is first imported (by the stand-in or backend)
    load_at_start = os.getloadavg()
    threads = tuple(int(t) for t in args.threads.split(','))
    with busy_cores(args.busy_cores):
        return _measure(args, argv, threads, load_at_start)


def _measure(args: argparse.Namespace, argv: list[str], threads: tuple[int, ...],
             load_at_start: tuple[float, float, float]) -> int:
    with tempfile.TemporaryDirectory() as scratch:
        card, origin = choose_card(args, Path(scratch))
        frames = np.random.default_rng(0).random(window_shape(card), dtype=np.float32)
        flops = {True: graph_flops(card, True), False: card.flops}
        print(f'model {card.id} ({origin}): {card.params} parameters, {card.flops / 1e6:.1f} MFLOP per prediction '
              f'({flops[True] / 1e6:.1f} in the exported graph)')
        cases = make_cases(card, Path(scratch), threads, args.torch_compile)
        times, cpu = time_cases(cases, frames, args.seconds)
        waiting = waiting_cpu(cases, frames)
        results: dict[str, Any] = {}
        for name, case in cases.items():
            r = summary(times[name])
            # no figure for the flow alone, nor for onnxruntime_ahead, whose timed part is a share of the work
            case_flops = 0 if case.name in (OpticalFlowBackend.name, 'onnxruntime_ahead') \
                else flops['plain graph' not in name]
            results[name] = {'backend': case.name, 'threads': case.threads, 'note': case.note, **r,
                             'gflops_at_p50': round(case_flops / (r['p50_ms'] / 1000) / 1e9, 1) or None,
                             'cpu_ms_per_prediction': round(cpu[name] * 1000, 2), **waiting[name],
                             # torch.compile's output was not scored on held-out data: no verdict to show
                             'accuracy': None if isinstance(case.backend, CompiledTorch) else accuracy(card, case.name)}
            if isinstance(case.backend, CompiledTorch):
                results[name]['compile_s'] = round(case.backend.compile_s, 1)
            print(f"{name:30s}: p50 {r['p50_ms']:7.2f} ms  p99 {r['p99_ms']:7.2f} ms  CPU "
                  f"{results[name]['cpu_ms_per_prediction']:6.2f} ms/prediction, idle "
                  f"{results[name]['idle_cpu_percent']} %  ({r['runs']} runs); at 10 Hz p50 "
                  f"{results[name]['at_10_hz']['p50_ms']:7.2f} ms")
        del cases
        selection = choose_backend(card, max(threads))
        auto = {'threads': max(threads), 'chose': selection.backend.name, 'timings_ms': selection.timings_ms,
                'skipped': selection.skipped}
        print(selection.summary())
        del selection
        peak = {f'{t}_threads': round(gemm_peak(t), 1) for t in (1, 2)}
        print(f'fp32 GEMM 1024³ peak: {peak["1_threads"]} GFLOP/s (1 thread), {peak["2_threads"]} (2 threads)')
        node = None if args.no_node else node_end_to_end(card, args.node_seconds, threads=2)
        if node:
            e2e = node['end_to_end_ms_in_node']
            print(f'node end to end (image received → Prediction published): p50 {e2e["p50"]:.2f} ms, '
                  f'p99 {e2e["p99"]:.2f} ms; {node["predictions"]} predictions, {node["skipped_windows"]} skipped')
    result = {
        'command': shlex.join(['python', 'scripts/bench/predictor_latency.py', *argv]),
        'machine': {'cpu': cpu_model(), 'cores': os.cpu_count(), 'vector_extensions': vector_extensions(),
                    'load_average_at_start': load_at_start, 'load_average_at_end': os.getloadavg(),
                    'python': platform.python_version()},
        'model': {'id': card.id, 'origin': origin, 'params': card.params, 'flops_per_prediction': card.flops,
                  'flops_in_exported_graph': flops[True], 'input_shape': list(window_shape(card)),
                  'n_out': card.n_out},
        'prediction_latency': results,
        'auto': auto,
        'gemm_fp32_peak_gflops': peak,
        'settings': {'omp_wait_policy': args.omp_wait_policy, 'onnxruntime_spinning': 'off unless the case says so',
                     'busy_cores': args.busy_cores,
                     'seconds_per_case': args.seconds, 'timing': 'cases interleaved in blocks of 5 runs',
                     'idle_cpu': 'process CPU % in the 1 s after a prediction',
                     'cpu_at_10_hz': 'process CPU % predicting every 0.1 s for 5 s, and those predictions\' '
                                     'latency (at_10_hz)'},
        'node': node,
        'goal': 'p50 ≤ 10 ms and p99 ≤ 15 ms for one prediction with the default backend (auto) on 2 threads',
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + '\n')
    table = markdown(result)
    print(f'wrote {args.out}\n\n{table}')
    if args.write_docs:
        write_docs(result, table)
    return 0


DOC_BEGIN, DOC_END = '<!-- predictor_latency -->', '<!-- /predictor_latency -->'
README_ROWS = ('| PROM-Net prediction (10→10, 64×64)', '| prom_predictor node, image received → Prediction published')


def markdown(result: dict[str, Any]) -> str:
    """The figures as the Markdown table docs/prom_predictor.md shows."""
    model, peak, machine, auto = result['model'], result['gemm_fp32_peak_gflops'], result['machine'], result['auto']
    load = machine['load_average_at_start']
    rows = [f"Model `{model['id']}` ({model['origin']}), {model['params']:,} parameters, "
            f"{model['flops_per_prediction'] / 1e9:.2f} GFLOP per prediction as trained, "
            f"{model['flops_in_exported_graph'] / 1e9:.2f} in the exported graph; {machine['cpu']}, "
            f"{machine['cores']} cores, {', '.join(machine['vector_extensions'])}; fp32 GEMM peak "
            f"{peak['1_threads']} GFLOP/s (1 thread), {peak['2_threads']} (2 threads); load average {load[0]:.2f} / "
            f"{load[1]:.2f} / {load[2]:.2f} at the start, {machine['load_average_at_end'][0]:.2f} at the end. "
            f"`auto` at {auto['threads']} threads chose **{auto['chose']}** (start-up p50: "
            + ', '.join(f'{n} {t:.1f} ms' for n, t in auto['timings_ms'].items()) + ').', '',
            '| one prediction | p50 ms | p99 ms | at 10 Hz: p50 / p99 ms | GFLOP/s at p50 | CPU ms per prediction | '
            'idle CPU % | CPU % at 10 Hz | worst ΔSSIM / ΔPSNR dB vs f32 (held out) |',
            '|---|---|---|---|---|---|---|---|---|']
    for name, case in result['prediction_latency'].items():
        acc = case['accuracy']
        gate = '—' if acc is None else ('reference' if acc.get('reference') else
                                        f"{acc['worst_ssim_delta']:+.4f} / {acc['worst_psnr_delta_db']:+.2f} "
                                        f"({'passed' if acc['passed'] else 'failed'})")
        label = name + (f" ({case['note']})" if case['note'] else '')
        paced = case.get('at_10_hz')   # results before it was measured lack it
        at_pace = '—' if paced is None else f"{paced['p50_ms']:.1f} / {paced['p99_ms']:.1f}"
        rows.append(f"| {label} | {case['p50_ms']:.1f} | {case['p99_ms']:.1f} | {at_pace} | "
                    f"{case['gflops_at_p50'] or '—'} | {case['cpu_ms_per_prediction']:.1f} | "
                    f"{case['idle_cpu_percent']:.1f} | {case['cpu_percent_at_10_hz']:.1f} | {gate} |")
    node = result['node']
    if node:
        e2e, dds = node['end_to_end_ms_in_node'], node['publish_to_receive_ms_over_dds']
        rows.append(f"| node (auto: {node.get('backend') or '?'}): image received → Prediction published "
                    f"({node['camera']}) | {e2e['p50']:.1f} | "
                    f"{e2e['p99']:.1f} | | | | | | |")
        if dds['p50'] is not None:
            rows.append(f"| node over DDS: image published → Prediction received | {dds['p50']:.1f} | "
                        f"{dds['p99']:.1f} | | | | | | |")
    return '\n'.join(rows)


def write_docs(result: dict[str, Any], table: str) -> None:
    """The table into docs/prom_predictor.md (between its markers) and the two README rows, from `result`."""
    doc = REPO / 'docs' / 'prom_predictor.md'
    text = doc.read_text()
    head, _, rest = text.partition(DOC_BEGIN)
    _, _, tail = rest.partition(DOC_END)
    doc.write_text(f'{head}{DOC_BEGIN}\n{table}\n{DOC_END}{tail}')
    cases, auto, load = result['prediction_latency'], result['auto'], result['machine']['load_average_at_start'][0]
    chosen = cases[f"{auto['chose']} {auto['threads']}t"]
    reference = cases.get(f"onnxruntime {auto['threads']}t plain graph")
    before = f"; the model's graph as trained on float32 ONNX Runtime: p50 {reference['p50_ms']:.1f} ms" \
        if reference else ''
    whole = cases.get(f"onnxruntime {auto['threads']}t")
    if auto['chose'] == 'onnxruntime_ahead' and whole:   # its figure is the second part: say what the whole costs
        before = (f" (its second part: the first ran while the node waited for the frame); the whole graph on "
                  f"onnxruntime: p50 {whole['p50_ms']:.1f}, p99 {whole['p99_ms']:.1f} ms{before}")
    met = chosen['p50_ms'] <= 10 and chosen['p99_ms'] <= 15
    paced = chosen.get('at_10_hz')   # results before it was measured lack it
    at_pace = '' if paced is None else (f"; at the node's 10 Hz pace, the CPU idle between predictions: p50 "
                                        f"{paced['p50_ms']:.1f}, p99 {paced['p99_ms']:.1f} ms")
    rows = (f"{README_ROWS[0]}, shipped model, default backend (`auto` chose {auto['chose']}, {auto['threads']} "
            f"threads) | p50 {chosen['p50_ms']:.1f} ms, p99 {chosen['p99_ms']:.1f} ms (load {load:.2f}, fp32 GEMM "
            f"peak {result['gemm_fp32_peak_gflops']['2_threads']:.0f} GFLOP/s at 2 threads; `auto`'s own "
            f"start-up timing of it, later in the run: {auto['timings_ms'][auto['chose']]:.1f} ms){before}{at_pace}. "
            f"Goal p50 ≤ 10 ms, p99 ≤ 15 ms {'met' if met else 'not met'}; every backend with its accuracy and CPU "
            'use, and the profile, in [docs/prom_predictor.md](docs/prom_predictor.md#speed) '
            '| `python scripts/bench/predictor_latency.py --write-docs` |')
    node = result['node']
    node_row = None if not node else (
        f"{README_ROWS[1]} | p50 {node['end_to_end_ms_in_node']['p50']:.1f} ms, p99 "
        f"{node['end_to_end_ms_in_node']['p99']:.1f} ms (30 Hz camera, 10 Hz predictions, "
        f"{node['skipped_windows']} skipped) | same |")
    readme = REPO / 'README.md'
    lines = readme.read_text().splitlines()
    for i, line in enumerate(lines):
        if line.startswith(README_ROWS[0]):
            lines[i] = rows
        elif line.startswith(README_ROWS[1]) and node_row:
            lines[i] = node_row
    readme.write_text('\n'.join(lines) + '\n')


if __name__ == '__main__':
    sys.exit(run_cli(_main))
