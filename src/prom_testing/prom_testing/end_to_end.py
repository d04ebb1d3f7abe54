"""The stack end to end, timed and counted hop by hop: camera_replay loops a video at 30 Hz into prom_predictor (the
shipped model, its default backend) and mpc_planner, each the installed executable in its own process over DDS, as
prom_bringup's stack starts them (its parameter files), watched by a probe. Used by scripts/bench/end_to_end.py.

Everything is taken from the stamps the messages carry, as a subscriber on the robot sees them: camera_info gives
the stamp of every frame sent (it goes out with each image, same stamp), a Prediction names its newest frame
(header.stamp) and every input frame (input_stamps), and mpc/velocity_plan names the prediction each cycle's command
was planned on (prediction_stamp; cmd_vel, a TwistStamped here, shares the cycle's stamp). The nodes' own
/diagnostics counters are recorded beside, to say where a loss happened.
"""
from __future__ import annotations

import math
import os
import re
import time
from collections.abc import Sequence
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, TwistStamped
from mpc_planner.obstacles import MIN_BACKGROUND_FRAMES
from prom_common.errors import PromError
from prom_common.stamps import ns_of
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import CameraInfo

from prom_msgs.msg import Prediction, VelocityPlan
from prom_testing.harness import NodeProcess, Probe, last_status
from prom_testing.soak import STATUS

VIDEO_SIZE = (320, 240)   # the looped video; camera_replay resizes it to the configuration's size
K = [200.0, 0.0, 159.5, 0.0, 200.0, 119.5, 0.0, 0.0, 1.0]   # at VIDEO_SIZE; camera_replay scales it with the frames
FAR_GOAL = 100.0          # m ahead (the parameter's limit), sent again every GOAL_EVERY s: never reached
GOAL_EVERY = 60.0
STARTUP_S = 240.0         # for the predictor to load the model and time its backends (backend auto) on a busy CPU
STALL_S = 10.0            # no new camera frame, prediction or command for this long while streaming: a failure


class EndToEndError(PromError):
    """The run could not be measured: a node died, stalled or never came up."""


@dataclass(frozen=True)
class Setup:
    """One camera configuration."""
    width: int
    height: int
    encoding: str   # what camera_replay publishes: mono8 or bgr8

    @property
    def name(self) -> str:
        return f'{self.width}x{self.height} {self.encoding}'

    @classmethod
    def parse(cls, size: str, encoding: str) -> Setup:
        """'WIDTHxHEIGHT' and an encoding → a Setup; EndToEndError when either is not one."""
        match = re.fullmatch(r'(\d+)x(\d+)', size)
        if not match or min(int(match[1]), int(match[2])) < 1:
            raise EndToEndError(f"size '{size}' is not WIDTHxHEIGHT in pixels (e.g. 320x240)")
        if encoding not in ('mono8', 'bgr8'):
            raise EndToEndError(f"encoding '{encoding}' is not mono8 or bgr8")
        return cls(int(match[1]), int(match[2]), encoding)


@dataclass
class Record:
    """What the probe saw: receive times in seconds since the epoch (the nodes' clock), stamps in ns."""
    frames: dict[int, float] = field(default_factory=dict)                           # camera_info stamp → receive time
    predictions: list[tuple[float, int, tuple[int, ...], int]] = field(default_factory=list)
    # ^ (received, header.stamp, input_stamps, frame_period)
    commands: list[tuple[float, int]] = field(default_factory=list)                  # (received, header.stamp)
    plans: dict[int, int] = field(default_factory=dict)                              # cycle stamp → prediction_stamp
    diagnostics: list[Any] = field(default_factory=list)
    subscriptions: list[Any] = field(default_factory=list)


def percentiles(values: Sequence[float]) -> dict[str, Any]:
    if not values:
        return {'n': 0, 'p50': None, 'p99': None, 'max': None}
    a = np.asarray(values)
    return {'n': len(a), 'p50': round(float(np.percentile(a, 50)), 2), 'p99': round(float(np.percentile(a, 99)), 2),
            'max': round(float(a.max()), 2)}


def account(record: Record) -> dict[str, Any]:
    """Per-hop latency and losses from what the probe recorded.

    - camera: a camera_info's arrival minus its stamp (the camera publishes it just before the image with the
      same stamp): how late the camera itself publishes, and how long DDS takes to deliver a small message;
    - image → prediction: a Prediction's arrival at the probe minus its newest input frame's stamp;
    - prediction → command: the first cmd_vel planned on that prediction, its arrival minus the prediction's;
    - ticks not filled: of the model's frame grid over the frames sent (one tick per frame period from the first
      frame), the ticks whose frame is in no prediction's input_stamps (a frame lost or dropped, a tick held on the
      previous frame, a buffer reset), counted as distinct input stamps;
    - windows not predicted: every tick from the n_in-th on completes a window the model should predict;
    - predictions not used: predictions no command was planned on, but for those before the first one used (the
      planner's warm-up: its background needs a few predictions before it plans on any).

    The frames sent are those on the camera's stamp grid from its first frame to its last: the first and last that
    the probe saw or a prediction was made from (the probe may match the camera's publisher a little after the
    predictor does, on a busy machine, and miss the first few camera_info messages).
    """
    if len(record.frames) < 2 or not record.predictions:
        raise EndToEndError(f'{len(record.frames)} camera frames and {len(record.predictions)} predictions seen: '
                            'nothing to measure')
    inputs = {s for _, _, stamps, _ in record.predictions for s in stamps}
    first, last = min(min(record.frames), min(inputs)), max(max(record.frames), max(inputs))
    interval = float(np.median(np.diff(sorted(record.frames))))   # the camera's frame interval
    sent = round((last - first) / interval) + 1
    period = record.predictions[0][3]
    n_in = len(record.predictions[0][2])
    ticks = (last - first) // period + 1
    filled = len(inputs)
    windows = max(0, ticks - (n_in - 1))
    by_stamp = sorted({stamp: received for received, stamp, _, _ in record.predictions}.items())
    stamps = [s for s, _ in by_stamp]
    first_command: dict[int, float] = {}
    for received, cycle in record.commands:
        planned_on = record.plans.get(cycle, 0)   # 0: a stop, or a cycle whose plan did not arrive
        if planned_on:
            first_command[planned_on] = min(received, first_command.get(planned_on, math.inf))
    to_prediction = [(received - stamp * 1e-9) * 1e3 for stamp, received in by_stamp]
    to_command = [(first_command[s] - received) * 1e3 for s, received in by_stamp if s in first_command]
    total = [(first_command[s] - s * 1e-9) * 1e3 for s in stamps if s in first_command]
    camera = [(received - stamp * 1e-9) * 1e3 for stamp, received in record.frames.items()]
    used = len(total)
    # the planner plans on nothing until its background has MIN_BACKGROUND_FRAMES predictions: those before the
    # first one used went into it and are not lost, up to that many (a planner that never plans loses them all)
    first_used = next((i for i, s in enumerate(stamps) if s in first_command), 0)
    warm_up = min(first_used, MIN_BACKGROUND_FRAMES - 1)
    return {
        'frames': sent, 'frames_seen_by_probe': len(record.frames),
        # when the frames the probe missed were due (s after the first): a start-up loss, or one in the stream
        'probe_missed_at_s': [round(k * interval / 1e9, 2) for k in sorted(
            set(range(sent)) - {round((s - first) / interval) for s in record.frames})][:20],
        'camera_rate_hz': round(1e9 / interval, 2),
        'duration_s': round((last - first) / 1e9, 2),
        'latency_ms': {'camera': percentiles(camera),
                       'image_to_prediction': percentiles(to_prediction),
                       'prediction_to_command': percentiles(to_command),
                       'image_to_command': percentiles(total)},
        # where the stream's edges are: frames sent before the predictor's first input frame, and after its last (the
        # latter is up to a frame period's worth of frames when nothing is lost); a loss at an edge shows here
        'losses': {'ticks_not_filled': {'expected': ticks, 'filled': filled, 'lost': ticks - filled,
                                        'frames_before_first_input': round((min(inputs) - first) / interval),
                                        'frames_after_last_input': round((last - max(inputs)) / interval)},
                   'windows_not_predicted': {'expected': windows, 'predicted': len(stamps),
                                             'lost': windows - len(stamps)},
                   'predictions_not_used': {'predicted': len(stamps), 'used': used, 'warm_up': warm_up,
                                            'lost': len(stamps) - used - warm_up}},
        'frame_period_s': period / 1e9, 'n_in': n_in,
    }


def listen(probe: Probe) -> Record:
    """Subscribe the probe to what `account` needs (`Record.subscriptions`, to destroy when done)."""
    record = Record()
    node = probe.node
    reliable = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)

    def on_prediction(msg: Any) -> None:
        received = time.time()
        record.predictions.append((received, ns_of(msg.header.stamp), tuple(ns_of(s) for s in msg.input_stamps),
                                   ns_of(msg.frame_period)))

    def on_command(msg: Any) -> None:
        record.commands.append((time.time(), ns_of(msg.header.stamp)))

    def on_plan(msg: Any) -> None:
        record.plans[ns_of(msg.header.stamp)] = ns_of(msg.prediction_stamp)

    def on_frame(msg: Any) -> None:
        record.frames[ns_of(msg.header.stamp)] = time.time()

    record.subscriptions = [
        node.create_subscription(CameraInfo, '/camera/camera_info', on_frame, reliable),
        node.create_subscription(Prediction, '/prom/prediction', on_prediction, reliable),
        node.create_subscription(TwistStamped, '/cmd_vel', on_command, reliable),
        node.create_subscription(VelocityPlan, '/mpc/velocity_plan', on_plan, reliable),
        node.create_subscription(DiagnosticArray, '/diagnostics', record.diagnostics.append, 50)]
    return record


def check_alive(procs: dict[str, NodeProcess]) -> None:
    for name, proc in procs.items():
        if not proc.running():
            tail = [line for line in proc.output().splitlines() if line.strip()][-1:] or ['(no output)']
            raise EndToEndError(f'{name} exited with code {proc.proc.returncode} after '
                                f'{time.monotonic() - proc.started:.1f} s: {tail[0]}')


def stop(procs: dict[str, NodeProcess], timeout: float = 10.0) -> dict[str, int | None]:
    """Ctrl-C to each node still running; their exit codes (None: it ignored SIGINT and was killed)."""
    codes: dict[str, int | None] = {}
    for name, proc in procs.items():
        try:
            codes[name] = proc.interrupt(timeout)
        except AssertionError:
            codes[name] = None
    return codes


class Watch:
    """Fails the run, with one line, when a stream the probe follows stops growing for `STALL_S` (`grace` s for
    its first message)."""

    def __init__(self, record: Record, started: float) -> None:
        self.streams = {'camera frames': lambda: len(record.frames), 'predictions': lambda: len(record.predictions),
                        'commands': lambda: len(record.commands)}
        self.counts = {name: count() for name, count in self.streams.items()}
        self.changed = dict.fromkeys(self.streams, started)

    def check(self, now: float, grace: float) -> None:
        for name, count in self.streams.items():
            n = count()
            if n != self.counts[name]:
                self.counts[name], self.changed[name] = n, now
            elif now - self.changed[name] > (STALL_S if n else grace):
                raise EndToEndError(f'no new {name} for {now - self.changed[name]:.0f} s ({n} so far)')


def stalled_at(record: Record) -> str:
    """The prom_predictor's and mpc_planner's last diagnostic counters, as one line."""
    parts = []
    for name in ('prom_predictor', 'mpc_planner'):
        status = last_status(record.diagnostics, STATUS[name]) or {}
        keys = ('images_received', 'images_accepted', 'images_dropped', 'buffer_resets', 'held_ticks', 'predictions',
                'skipped_windows', 'inference_p99_ms') if name == 'prom_predictor' else (
                'predictions_accepted', 'predictions_rejected')
        parts.append(f"{name} last said {status.get('message', 'nothing')!r} "
                     + ' '.join(f'{k}={status[k]}' for k in keys if k in status))
    return '; '.join(parts)


def video(folder: Path) -> Path:
    """The footage camera_replay loops: 3 s of `footage.scene` at VIDEO_SIZE, lossless."""
    from prom_testing import footage

    path = folder / 'end_to_end.avi'
    return path if path.exists() else footage.write_video(path, footage.scene(90, *VIDEO_SIZE), fps=30.0)


def run(probe: Probe, specs: Sequence[Any], setup: Setup, frames: int, planner_params: dict[str, Any] | None = None,
        predictor_params: dict[str, Any] | None = None, logs: Path | None = None,
        cpus: dict[str, str] | None = None) -> dict[str, Any]:
    """Stream `frames` camera frames through the stack in `setup` and account for them (see `account`).

    `specs`: the nodes as prom_bringup's stack starts them (`prom_bringup.stack.nodes`: package, executable, name,
    parameter file, overrides) with camera_replay playing `video()`; the measurement's own overrides go on top.
    `logs`: a folder for each node's output (`<configuration>-<node>.log`), written however the run ends; an
    EndToEndError then also names the predictor's last counters, so that a stall says where it stopped. `cpus`: node
    name → the CPU list it is pinned to (taskset), as a deployment pins a node to a core."""
    goals = probe.publisher(PoseStamped, '/goal_pose')
    by_name = {spec.name: spec for spec in specs}
    overrides = {
        'mpc_planner': {'goal_x': FAR_GOAL, 'enable_stamped_cmd_vel': True, **(planner_params or {})},
        'prom_predictor': dict(predictor_params or {}),
        'camera_replay': {'loop': True, 'fps': 30.0, 'camera_k': K, 'width': setup.width, 'height': setup.height,
                          'encoding': setup.encoding}}

    def start(name: str) -> NodeProcess:
        spec = by_name[name]
        return stack.enter_context(NodeProcess(spec.package, spec.executable,
                                               args=['--ros-args', '--params-file', str(spec.params_file)],
                                               params={**spec.overrides, **overrides[name]},
                                               env=spec.env, cpus=(cpus or {}).get(name, '')))

    record = listen(probe)
    with ExitStack() as stack:   # each NodeProcess kills its process on the way out if it still runs
        stack.callback(lambda: [probe.node.destroy_subscription(sub) for sub in record.subscriptions])
        procs = {name: start(name) for name in ('mpc_planner', 'prom_predictor')}
        codes: dict[str, int | None] = {}
        try:
            deadline = time.monotonic() + STARTUP_S
            while not all(last_status(record.diagnostics, STATUS[n]) for n in procs):   # constructed, spinning
                check_alive(procs)
                if time.monotonic() > deadline:
                    raise EndToEndError(f'prom_predictor and mpc_planner did not report on /diagnostics within '
                                        f'{STARTUP_S:g} s')
                time.sleep(0.1)
            load_start = [round(x, 2) for x in os.getloadavg()]
            procs['camera_replay'] = start('camera_replay')
            watch = Watch(record, time.monotonic())
            while not record.frames:
                check_alive(procs)
                watch.check(time.monotonic(), grace=STARTUP_S)
                time.sleep(0.01)
            cpu_start = {name: p.cpu_seconds() for name, p in procs.items()} | {'probe': time.process_time()}
            streaming = last_goal = time.monotonic()
            goals.publish(PoseStamped(pose=_ahead(FAR_GOAL)))   # in the robot frame (frame_id '')
            while len(record.frames) < frames:
                check_alive(procs)
                now = time.monotonic()
                watch.check(now, grace=2 * STALL_S)
                if now - last_goal >= GOAL_EVERY:
                    goals.publish(PoseStamped(pose=_ahead(FAR_GOAL)))
                    last_goal = now
                time.sleep(0.05)
            elapsed = time.monotonic() - streaming
            cpu = {name: (p.cpu_seconds() - cpu_start[name]) / elapsed * 100 for name, p in procs.items()}
            cpu['probe'] = (time.process_time() - cpu_start['probe']) / elapsed * 100
            load_end = [round(x, 2) for x in os.getloadavg()]
            codes = stop({'camera_replay': procs['camera_replay']})   # the camera first, then a drain
            sent = re.search(r'sent (\d+) frames', procs['camera_replay'].output())
            time.sleep(2.5)   # the last predictions and commands, and a diagnostics period with the final counters
            check_alive({n: p for n, p in procs.items() if n != 'camera_replay'})
            final = {name: last_status(record.diagnostics, status) or {} for name, status in STATUS.items()}
        except EndToEndError as e:
            raise EndToEndError(f'{e}; {stalled_at(record)}') from None
        finally:   # whichever way out (an error, Ctrl-C): every node asked to stop, killed if it does not
            codes = stop(procs) | codes
            if logs is not None:
                logs.mkdir(parents=True, exist_ok=True)
                for name, proc in procs.items():
                    (logs / f'{setup.name}-{name}.log').write_text(proc.output())
        tracebacks = [name for name, proc in procs.items() if 'Traceback' in proc.output()]
    result = account(record)
    predictor, planner_status = final['prom_predictor'], final['mpc_planner']
    counters = {
        'camera_replay': {'frames_sent': int(sent[1]) if sent else None,
                          'late_frames': final['camera_replay'].get('late_frames')},
        'prom_predictor': {k: predictor.get(k) for k in (
            'images_received', 'images_lost_in_transport', 'images_accepted', 'images_dropped', 'buffer_resets',
            'held_ticks', 'predictions',
            'skipped_windows', 'inference_p50_ms', 'inference_p99_ms', 'end_to_end_p50_ms', 'end_to_end_p99_ms')},
        'mpc_planner': {k: planner_status.get(k) for k in (
            'predictions_accepted', 'predictions_rejected', 'prediction_p50_ms', 'prediction_p99_ms', 'cycle_p50_ms',
            'cycle_p99_ms')},
    }
    if sent and 'images_received' in predictor:   # before the ring buffer: on the way (DDS) or never delivered
        received = int(predictor['images_received'])
        # sent after the last frame the probe saw: the camera stopping (Ctrl-C) may have cut their delivery
        result['losses'] = {'images_not_received': {
            'sent': int(sent[1]), 'received': received, 'lost': int(sent[1]) - received,
            # of those, the ones DDS knows it never delivered (the rest: overwritten in the subscription's queue,
            # or sent before the predictor's side of discovery matched the camera)
            'lost_in_transport': _count(predictor.get('images_lost_in_transport', '0')),
            'sent_while_stopping': int(sent[1]) - result['frames']}, **result['losses']}
    return {'configuration': setup.name, 'width': setup.width, 'height': setup.height, 'encoding': setup.encoding,
            **result, 'cpu_percent': {k: round(v, 1) for k, v in cpu.items()},
            'load_average_start': load_start, 'load_average_end': load_end,
            'backend': predictor.get('backend'), 'backend_choice': predictor.get('backend_choice'),
            'overrides': overrides, 'node_counters': counters, 'exit_codes': codes, 'tracebacks': tracebacks}


def _count(value: str) -> int | str:
    """A counter from /diagnostics: its number, or the word it says instead ('unknown': the RMW cannot count it)."""
    return int(value) if value.isdigit() else value


def _ahead(distance: float) -> Any:
    goal = PoseStamped().pose
    goal.position.x = distance
    return goal


def markdown(results: Sequence[dict[str, Any]]) -> str:
    """The table the script prints: one row per configuration."""
    def hop(r: dict[str, Any], name: str) -> str:
        h = r['latency_ms'][name]
        return f"{h['p50']} / {h['p99']}"

    rows = ['| configuration | frames | camera p50 / p99 ms | image → prediction | prediction → command | '
            'image → command | images not received | ticks not filled | windows not predicted | predictions not used | '
            'CPU % replay / predictor / planner | load start → end |', '|' + '---|' * 12]
    for r in results:
        losses, cpu = r['losses'], r['cpu_percent']
        images = losses.get('images_not_received', {'lost': '?', 'sent': '?'})
        unused = losses['predictions_not_used']
        rows.append(
            f"| {r['configuration']} | {r['frames']} | {hop(r, 'camera')} | {hop(r, 'image_to_prediction')} | "
            f"{hop(r, 'prediction_to_command')} | {hop(r, 'image_to_command')} | "
            f"{images['lost']} of {images['sent']} | "
            f"{losses['ticks_not_filled']['lost']} of {losses['ticks_not_filled']['expected']} | "
            f"{losses['windows_not_predicted']['lost']} of {losses['windows_not_predicted']['expected']} | "
            f"{unused['lost']} of {unused['predicted']} (+{unused.get('warm_up', 0)} warm-up) | "
            f"{cpu['camera_replay']} / {cpu['prom_predictor']} / {cpu['mpc_planner']} | "
            f"{r['load_average_start'][0]} → {r['load_average_end'][0]} |")
    return '\n'.join(rows)
