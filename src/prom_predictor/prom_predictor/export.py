"""`export`: turn a training checkpoint into a shipped model folder — safetensors weights, ONNX, what the other
inference backends run (OpenVINO IR, the graph cut in two for `onnxruntime_ahead`; with --data an int8 ONNX), and
the model card.

    export --checkpoint /work/runs/prom_net_traj --out models/prom_net_paper \
           --evaluation docs/results/prom_net_trajectory.json --data /work/data/paper
    export --checkpoint models/prom_net_paper --out models/prom_net_paper --data /work/data/paper   # from a card

A run folder means its best.pt (the lowest validation loss) when it has one, else its checkpoint.pt (the latest);
name a file to take that one.

The ONNX graph takes `frames` float32 (batch, n_in, C, H, W) in [0, 1] and returns `predicted` float32 (batch, n_out,
C, H, W) in [0, 1] and `latent` float32 (batch, *latent_shape), the encoder state after the last input frame; the
batch axis is dynamic. A model conditioned on the robot's motion also takes `motion` float32 (batch, n_in + n_out, 2),
its (v m/s, w rad/s) by odometry at each input frame, then planned to each predicted frame, and an ego-warp model
`base` float32 (batch, n_out, C, H, W), the last frame warped to each predicted frame's planned pose; the card's
`conditioning` says so, in those terms (`conditioning`), and the backends are gated on the model's own (moving-camera)
data with them. With --data (the dataset the model was trained on, checked against the card's manifest hash) the int8
model is calibrated on training windows, and every backend is scored on the held-out split against float32 ONNX
Runtime (evaluate.accuracy_gate); `backend:=auto` only picks one that passed. The card records shapes, dtypes, value
ranges, the sha256 of every file, the parameter and FLOP counts, how the model was trained, (with --evaluation) its
evaluation table, and each backend's files and accuracy. The card names its training data by content (data.source: a
prom_sim preset, seed and manifest sha256, or the sha256 of a footage listing), and no absolute path of the training
machine is left in it.
"""
from __future__ import annotations

import argparse
import json
import shlex
import shutil
import sys
import tempfile
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch
from prom_common.cli import run_cli
from safetensors.torch import save_file

from prom_predictor.errors import ConfigError
from prom_predictor.inference import AHEAD_ONNX, STATES
from prom_predictor.inference_graph import EncodeAhead, Finish, PromNetInference, inference_graph
from prom_predictor.model import (
    MOTION_SCALE,
    PromNetConfig,
    build_model,
    config_from_dict,
    count_flops,
    count_params,
    load_model,
)
from prom_predictor.model_card import CONDITIONS, FLOW_BASE, ModelCard, TensorSpec, load_card, without_machine_paths
from prom_predictor.train import BEST, load_checkpoint, run_checkpoint

WEIGHTS = 'weights.safetensors'
ONNX = 'model.onnx'
INT8_ONNX = 'model_int8.onnx'
OPENVINO_IR = ('model.xml', 'model.bin')
OPSET = 17
CALIBRATION_WINDOWS = 128  # training windows the int8 ranges are taken from, evenly spaced over the training split
# Static QDQ quantisation of the convolutions only (the gate arithmetic stays float32): activations uint8, weights
# int8 per output channel with 7-bit range. reduce_range because on AVX2 without VNNI the u8×s8 products are summed in
# 16-bit pairs (vpmaddubsw) that saturate on full-range weights (ONNX Runtime's quantization docs).
INT8_SETTINGS: dict[str, Any] = {
    'format': 'QDQ', 'activation_type': 'QUInt8', 'weight_type': 'QInt8', 'per_channel': True, 'reduce_range': True,
    'op_types': ['Conv'], 'calibration': 'MinMax', 'calibration_windows': CALIBRATION_WINDOWS}


def input_names(cfg: Any) -> list[str]:
    """The model's inputs in order: 'frames', then what a PROM-Net config conditions it on ('motion', 'base')."""
    return ['frames', *(['motion'] if getattr(cfg, 'motion', False) else []),
            *(['base'] if getattr(cfg, 'uses_base', False) else [])]


def export_onnx(model: torch.nn.Module, path: Path, n_in: int, channels: int, height: int, width: int,
                rearranged: bool = True) -> None:
    """`model` as ONNX; PROM-Net as inference_graph rearranges it (same function, fewer FLOPs) unless told not to.
    A conditioned model takes its `motion` (and `base`) inputs after the frames, in input_names' order."""
    model = inference_graph(model.eval()) if rearranged else model.eval()
    cfg = getattr(model, 'cfg', None)
    names = input_names(cfg)
    n_out = int(getattr(cfg, 'n_out', 0))
    examples = {'frames': torch.rand(1, n_in, channels, height, width),
                'motion': torch.rand(1, n_in + n_out, 2) - 0.5, 'base': torch.rand(1, n_out, channels, height, width)}
    # The TorchScript-based exporter: the recurrences unroll into a static graph (n_in + n_out steps), which ONNX
    # Runtime runs without loops; only the batch axis stays symbolic. torch calls this exporter legacy; it is used
    # because its graph is checked against torch here (test_export, and the shipped model's test), not for speed.
    # The conditions go by name (a dict as the last argument), in input_names' order.
    args = (examples['frames'], {n: examples[n] for n in names[1:]}) if names[1:] else (examples['frames'],)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', DeprecationWarning)
        warnings.simplefilter('ignore', torch.jit.TracerWarning)   # the shape checks of forward, true when traced
        torch.onnx.export(model, args, str(path), input_names=names,
                          output_names=['predicted', 'latent'],
                          dynamic_axes={**{n: {0: 'batch'} for n in names}, 'predicted': {0: 'batch'},
                                        'latent': {0: 'batch'}},
                          opset_version=OPSET, dynamo=False)


def export_ahead(model: torch.nn.Module, folder: Path, cfg: Any) -> bool:
    """The rearranged graph cut in two (PromNetInference.encode_ahead, .finish), as AHEAD_ONNX in `folder`: the
    encoder over a window's first n_in − 1 frames (`frames`, and `motion`'s rows for them) → STATES, and from
    STATES, the last frame (`frames` (batch, 1, C, H, W)), `motion`'s other rows and `base` → `predicted`, `latent`.
    False (nothing written) for a model that has no such graph."""
    graph = inference_graph(model.eval())
    if not isinstance(graph, PromNetInference) or cfg.n_in < 2:
        return False
    names = input_names(cfg)
    n_in, n_out, c, h, w = cfg.n_in, cfg.n_out, cfg.channels, cfg.height, cfg.width
    frames, motion = torch.rand(1, n_in, c, h, w), torch.rand(1, n_in + n_out, 2) - 0.5
    first = {'frames': frames[:, :-1], 'motion': motion[:, :n_in - 1]}
    second = {'frames': frames[:, -1:], 'motion': motion[:, n_in - 1:], 'base': torch.rand(1, n_out, c, h, w)}
    ahead_names = [n for n in names if n != 'base']
    with torch.no_grad():
        states = graph.encode_ahead(*(first[n] for n in ahead_names))
    batch = {0: 'batch'}
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', DeprecationWarning)
        warnings.simplefilter('ignore', torch.jit.TracerWarning)
        torch.onnx.export(EncodeAhead(graph), tuple(first[n] for n in ahead_names), str(folder / AHEAD_ONNX[0]),
                          input_names=ahead_names, output_names=list(STATES),
                          dynamic_axes={n: batch for n in [*ahead_names, *STATES]}, opset_version=OPSET, dynamo=False)
        torch.onnx.export(Finish(graph), (*states, second['frames'], {n: second[n] for n in names[1:]}),
                          str(folder / AHEAD_ONNX[1]), input_names=[*STATES, *names],
                          output_names=['predicted', 'latent'],
                          dynamic_axes={n: batch for n in [*STATES, *names, 'predicted', 'latent']},
                          opset_version=OPSET, dynamo=False)
    return True


def export_openvino(onnx_path: Path, xml_path: Path) -> None:
    """The float32 ONNX converted to OpenVINO IR (xml_path and its .bin beside it), weights kept float32."""
    try:
        import openvino as ov
    except ImportError as e:
        raise ConfigError(f'export writes the OpenVINO IR and needs openvino ({e}): pip install openvino, pinned in '
                          'requirements.txt') from None

    ov.save_model(ov.convert_model(str(onnx_path)), str(xml_path), compress_to_fp16=False)


def export_int8(onnx_path: Path, out: Path, calibration: dict[str, np.ndarray]) -> None:
    """Static int8 quantisation of `onnx_path` (INT8_SETTINGS), its activation ranges taken from `calibration`:
    per input name, N windows of training data (frames (N, n_in, C, H, W) float32, and what the model is
    conditioned on)."""
    from onnxruntime.quantization import CalibrationDataReader, QuantFormat, QuantType, quantize_static
    from onnxruntime.quantization.shape_inference import quant_pre_process

    class Windows(CalibrationDataReader):
        def __init__(self) -> None:
            self._windows = iter(range(len(calibration['frames'])))

        def get_next(self) -> dict[str, np.ndarray] | None:
            i = next(self._windows, None)
            return None if i is None else {name: values[i:i + 1] for name, values in calibration.items()}

    with tempfile.TemporaryDirectory() as scratch:
        prepared = Path(scratch) / 'prepared.onnx'
        quant_pre_process(str(onnx_path), str(prepared))  # shape inference and graph clean-up before quantising
        quantize_static(str(prepared), str(out), Windows(), quant_format=QuantFormat.QDQ,
                        activation_type=getattr(QuantType, INT8_SETTINGS['activation_type']),
                        weight_type=getattr(QuantType, INT8_SETTINGS['weight_type']),
                        op_types_to_quantize=INT8_SETTINGS['op_types'], per_channel=INT8_SETTINGS['per_channel'],
                        reduce_range=INT8_SETTINGS['reduce_range'])


def data_spec(training: dict[str, Any], root: Path) -> Any:
    """The DataSpec a model was trained with, on the footage `root`, which must be the same data (the card's
    data.source: manifest sha256, listing sha256, or synthetic clip count) so that calibration and the accuracy gate
    see the model's own training and test split."""
    from prom_predictor.data import DataSpec, data_source

    data = dict(training['data'])
    source = dict(data.pop('source', None) or {})
    if 'manifest_sha256' in data:   # a card from before data.source
        source.setdefault('manifest_sha256', data.pop('manifest_sha256'))
    synthetic = int(str(root).partition(':')[2]) if str(root).startswith('synthetic:') else None
    trained_on = f'synthetic:{source["videos"]}' if source.get('kind') == 'synthetic' else str(data.get('root', ''))
    if (synthetic is not None or trained_on.startswith('synthetic:')) and str(root) != trained_on:
        raise ConfigError(f'--data {root}: this model was trained on {trained_on or "footage, not synthetic clips"}')
    data['root'], data['held_out_goal'] = str(root), tuple(data['held_out_goal'])
    data.setdefault('val_fraction', 0.0)   # trained before there was a validation split: its training part whole
    spec = DataSpec(**{k: v for k, v in data.items() if k in DataSpec.__dataclass_fields__})
    if synthetic is None:
        found = data_source(spec)
        for key in ('manifest_sha256', 'listing_sha256'):
            if source.get(key) and found.get(key) != source[key]:
                raise ConfigError(f'--data {root}: its {key.partition("_")[0]} is not that of the data this model '
                                  f'was trained on (sha256 {source[key][:12]}…); use that data (the card\'s '
                                  'training.data.source says which)')
    return spec


def splits(spec: Any) -> Any:
    """The train, validation and test parts of `spec`; a root 'synthetic:N' is train's moving-squares clips
    (tests)."""
    from prom_predictor.data import load_splits

    synthetic = int(spec.root.partition(':')[2]) if spec.root.startswith('synthetic:') else None
    return load_splits(spec, synthetic)


def calibration_windows(spec: Any, cfg: Any = None, count: int = CALIBRATION_WINDOWS) -> dict[str, np.ndarray]:
    """`count` input windows evenly spaced over the training split, per input of the model `cfg` describes: frames
    (N, n_in, C, H, W) float32 in [0, 1], and for a conditioned model their motion and warped last frames, made as
    training makes them."""
    from prom_predictor.baselines import flow_base
    from prom_predictor.data import bases_of, make_windows, motion_of

    source = make_windows(splits(spec).train, spec, spec.train_step)
    picks = [int(i) for i in np.linspace(0, len(source) - 1, min(count, len(source))).round().astype(int)]
    frames = np.stack([source[i][:spec.n_in] for i in picks]).astype(np.float32) / 255.0
    names = input_names(cfg)
    out = {'frames': frames}
    if 'motion' in names:
        motion = motion_of(source, picks)
        out['motion'] = motion.numpy()
        if 'base' in names:
            out['base'] = bases_of(source, picks, torch.from_numpy(frames), motion).numpy().astype(np.float32)
    elif 'base' in names:   # a flow base: made from the frames
        out['base'] = flow_base(cfg, frames)
    return out


def gate_backends(card: ModelCard, spec: Any, threads: int = 2) -> dict[str, Any]:
    """Every backend of `card` scored on the held-out split of `spec` against float32 ONNX Runtime; the verdicts are
    written into card.backends[name]['accuracy'] and the whole evaluation (evaluate's result) is returned."""
    from prom_predictor.evaluate import add_ego_warp, backend_predictors, backend_report, score
    from prom_predictor.inference import REFERENCE

    test_videos = splits(spec).test
    predictors = backend_predictors('model', card, [REFERENCE, *card.backends], threads)
    add_ego_warp(predictors, spec, test_videos)   # moving-camera footage: an ego-warp model's base frames
    result = {'split': spec.split, **score(predictors, spec, test_videos)}
    report = backend_report(result, 'model')
    for name, verdict in report.items():
        if name in card.backends:
            card.backends[name]['accuracy'] = verdict
    return {'data': spec.to_json(), 'test_videos': [v.name for v in test_videos], 'backends': report, **result}


def training_record(state: dict[str, Any], checkpoint: str = '') -> dict[str, Any]:
    """The card's `training` section from a train checkpoint (`checkpoint`: which file of the run it was)."""
    data = portable_data(state['data'])
    record = {'data': data, 'seed': state['seed'], 'epochs': state['epoch'], 'steps': state['step'],
              'batch': state['batch'], 'lr': state['lr'], 'optimizer': 'RMSprop', 'loss': 'mse',
              'train_windows': state.get('train_windows'), 'world_size': state.get('world_size', 1),
              'wall_time_s': round(state['wall_s'], 1), 'commands': state.get('commands', [])}
    if state.get('val_windows'):
        record |= {'checkpoint': checkpoint, 'val_windows': state['val_windows'],
                   'best_val_loss': state.get('best_val_loss'), 'best_step': state.get('best_step')}
    if state.get('fine_tuned_from'):
        record['fine_tuned_from'] = state['fine_tuned_from']
    return record


def portable_data(data: dict[str, Any]) -> dict[str, Any]:
    """A training data record without the paths of the machine that trained on it: its `source` (what the data
    is) kept or, for a checkpoint from before data.source, worked out from the folder if it is still there."""
    from prom_predictor.data import DataSpec, data_source

    data = dict(data)
    root, _ = str(data.pop('root', '')), data.pop('cache_dir', None)
    legacy = data.pop('manifest_sha256', None)
    source = dict(data.get('source') or {})
    if not source:
        if root.startswith('synthetic:'):
            source = {'kind': 'synthetic', 'videos': int(root.partition(':')[2]), 'seed': data.get('seed', 0)}
        elif root and Path(root).exists():
            found = data_source(DataSpec(root=root))
            if legacy in (None, found.get('manifest_sha256')):
                source = found
    if legacy:
        source.setdefault('manifest_sha256', legacy)
    data['source'] = source
    return data


def conditioning(cfg: Any, frame_period: float, camera: dict[str, Any] | None = None) -> dict[str, dict[str, Any]]:
    """The card's `conditioning`: per input besides the frames, what it holds, in which units, frames and time step
    ({} for a model of frames alone). `camera`: the training footage's camera (manifest form), recorded for the
    ego warp."""
    if not isinstance(cfg, PromNetConfig) or not (cfg.motion or cfg.flow_base):
        return {}
    n_in, n_out = cfg.n_in, cfg.n_out
    if cfg.flow_base:
        return {'base': {
            'summary': 'the last input frame extrapolated by dense optical flow to each predicted frame',
            'shape': [n_out, cfg.channels, cfg.height, cfg.width], 'units': 'frame values in [0, 1]',
            'source': FLOW_BASE,
            'what': f'prom_predictor.baselines.flow_extrapolation(frames, n_out, {cfg.flow_pairs}): OpenCV DIS flow '
                    '(ultrafast preset) from the last frame back to '
                    + ('the one before' if cfg.flow_pairs == 1 else
                       f'each of the {cfg.flow_pairs} before it, per frame and averaged')
                    + ', the last frame remapped along k times that flow for predicted frame k',
            'needs': 'nothing beyond the frames: every backend makes it from them'}}
    out: dict[str, dict[str, Any]] = {'motion': {
        'summary': "the robot's (v, w): odometry at each input frame, then planned to each predicted frame",
        'shape': [n_in + n_out, 2], 'columns': ['v', 'w'], 'units': ['m/s', 'rad/s'],
        'frame': 'base_link (REP-103: v forward, w counter-clockwise positive)', 'frame_period': frame_period,
        'past': {'rows': [0, n_in], 'what': "odometry (the twist of nav_msgs/Odometry) at each input frame's stamp"},
        'future': {'rows': [n_in, n_in + n_out],
                   'what': 'planned: the nominal plan (prom_msgs/VelocityPlan on mpc/velocity_plan) on the way to '
                           'predicted frame k, the control in force at the middle of (t + k·frame_period, '
                           't + (k + 1)·frame_period], t the newest input frame '
                           '(prom_common.floor_warp.plan_velocities)'},
        'scale': list(MOTION_SCALE)}}   # the model divides (v, w) by these
    if cfg.ego_warp:
        out['base'] = {
            'summary': "the last input frame warped to each predicted frame's planned pose through the ground plane",
            'shape': [n_out, cfg.channels, cfg.height, cfg.width], 'units': 'frame values in [0, 1]',
            'what': 'prom_predictor.ego_warp.EgoWarp(camera at the model size, frame_period).predict(frames, motion): '
                    'the poses the future rows of motion reach (prom_common.floor_warp.future_poses), the floor '
                    'homography below the horizon and the rotation homography above it',
            'needs': 'the camera intrinsics (sensor_msgs/CameraInfo) and its mounting on the robot: height, pitch '
                     'and x offset (the parameters camera_height, camera_pitch, camera_x_offset)',
            **({'trained_camera': camera} if camera else {})}
    assert set(out) <= set(CONDITIONS)
    return out


def build_card(name: str, arch: dict[str, Any], training: dict[str, Any], model: torch.nn.Module,
               evaluation: dict[str, Any], camera: dict[str, Any] | None = None) -> ModelCard:
    training = without_machine_paths(dict(training, data=portable_data(training['data'])))
    evaluation = without_machine_paths(evaluation)
    latent_shape = _latent_shape(model, arch)
    n_in, n_out, c, h, w = arch['n_in'], arch['n_out'], arch['channels'], arch['height'], arch['width']
    frame_period = float(training['data']['frame_period'])
    conditions = conditioning(config_from_dict(arch), frame_period, camera)
    # the motion's range: what the model saw in training, about ±MOTION_SCALE (prom_sim's ego: 0.3 m/s, 2 rad/s)
    specs = {'motion': TensorSpec('motion', ['batch', n_in + n_out, 2], 'float32', [-2.0, 2.0]),
             'base': TensorSpec('base', ['batch', n_out, c, h, w], 'float32', [0.0, 1.0])}
    return ModelCard(
        id=name, name=name, arch=arch, n_in=n_in, n_out=n_out, height=h, width=w, channels=c,
        frame_period=frame_period, latent_shape=latent_shape, weights=WEIGHTS, onnx=ONNX,
        inputs=[TensorSpec('frames', ['batch', n_in, c, h, w], 'float32', [0.0, 1.0]),
                *(specs[k] for k in CONDITIONS if k in conditions)],
        outputs=[TensorSpec('predicted', ['batch', n_out, c, h, w], 'float32', [0.0, 1.0]),
                 TensorSpec('latent', ['batch', *latent_shape], 'float32', [-1.0, 1.0])],
        training=training, params=count_params(model), flops=count_flops(model, n_in, c, h, w), evaluation=evaluation,
        conditioning=conditions)


def _latent_shape(model: torch.nn.Module, arch: dict[str, Any]) -> list[int]:
    n_in, n_out, c, h, w = arch['n_in'], arch['n_out'], arch['channels'], arch['height'], arch['width']
    conditions = {'motion': torch.zeros(1, n_in + n_out, 2), 'base': torch.zeros(1, n_out, c, h, w)}
    with torch.no_grad():
        _, latent = model(torch.zeros(1, n_in, c, h, w),
                          **{k: conditions[k] for k in input_names(getattr(model, 'cfg', None))[1:]})
    return list(latent.shape[1:])


def load_source(source: Path) -> tuple[torch.nn.Module, dict[str, Any], dict[str, Any], dict[str, Any]]:
    """(model in eval mode, arch, training record, evaluation so far) from a train checkpoint, a run folder (its
    best.pt, else its checkpoint.pt) or a model card."""
    if (source.is_dir() and (source / 'card.json').is_file()) or source.suffix == '.json':
        card = load_card(source)   # re-export a shipped model from its own (hash-checked) weights
        return load_model(card), dict(card.arch), dict(card.training), dict(card.evaluation)
    source = run_checkpoint(source)
    state = load_checkpoint(source)
    try:
        cfg = config_from_dict(state['arch'])
    except (KeyError, ValueError) as e:
        raise ConfigError(f'{source} is not a prom_predictor training checkpoint: {e}') from None
    model = build_model(cfg)
    model.load_state_dict(state['model'])
    return model.eval(), state['arch'], training_record(state, 'best' if source.name == BEST else 'latest'), {}


def trained_camera(spec: Any) -> dict[str, Any] | None:
    """The camera of the training footage (its manifest's, when all its videos share one); None without --data."""
    if spec is None or spec.root.startswith('synthetic:'):
        return None
    from prom_common.footage import read_manifest

    cameras = {json.dumps(v['camera'], sort_keys=True) for v in read_manifest(Path(spec.root)).values()
               if v.get('camera')}
    return json.loads(cameras.pop()) if len(cameras) == 1 else None


def export(checkpoint: Path, out: Path, name: str, evaluation: dict[str, Any], data: Path | None = None,
           threads: int = 2) -> tuple[ModelCard, dict[str, Any] | None]:
    """Write the model folder `out`; with `data`, also the int8 model and every backend's accuracy. Returns the
    card as loaded back from `out` and (with `data`) the backends' evaluation on the held-out split."""
    model, arch, training, previous = load_source(checkpoint)
    cfg = config_from_dict(arch)
    spec = data_spec(training, data) if data is not None else None
    if spec is not None and not str(data).startswith('synthetic:'):   # checked to be the data: say what it is
        from prom_predictor.data import data_source

        training = dict(training, data=dict(training['data'], source=data_source(spec)))
    # Build the whole model folder beside its destination and swap it in at the end, so a crash mid-export never
    # leaves weights and a card that disagree (the node would refuse them).
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f'.{out.name}.', dir=out.parent))
    gate = None
    try:
        save_file({k: v.contiguous() for k, v in model.state_dict().items()}, str(staging / WEIGHTS),
                  metadata={'arch': json.dumps(arch)})
        export_onnx(model, staging / ONNX, cfg.n_in, cfg.channels, cfg.height, cfg.width)
        card = build_card(name, arch, training, model, previous | evaluation, trained_camera(spec))
        export_openvino(staging / ONNX, staging / OPENVINO_IR[0])
        card.backends['openvino'] = {'files': list(OPENVINO_IR), 'precision': 'f32'}
        card.backends['torch'] = {'files': [WEIGHTS]}  # eager PromNet: its accuracy is recorded with the others
        if export_ahead(model, staging, cfg):
            card.backends['onnxruntime_ahead'] = {'files': list(AHEAD_ONNX)}
        if spec is not None:
            export_int8(staging / ONNX, staging / INT8_ONNX, calibration_windows(spec, cfg))
            card.backends['onnxruntime_int8'] = {'files': [INT8_ONNX], 'quantisation': INT8_SETTINGS}
        card.root = staging
        card.record_files()
        if spec is not None:
            gate = gate_backends(card, spec, threads)
        card.save(staging / 'card.json')
        load_card(staging)  # read back: the card on disk is valid and its hashes match
        for f in staging.iterdir():
            f.chmod(0o644)
        staging.chmod(0o755)  # mkdtemp makes it 0700; a model folder is readable by every user, like an install
        if out.exists():
            retired = Path(tempfile.mkdtemp(prefix=f'.{out.name}.old.', dir=out.parent))
            out.rename(retired / out.name)
            staging.rename(out)
            shutil.rmtree(retired)
        else:
            staging.rename(out)
    finally:
        if staging.exists():
            shutil.rmtree(staging)
    return load_card(out), gate


def main(argv: list[str] | None = None) -> int:
    return run_cli(_main, argv)


def _main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog='export', description=__doc__.split('\n')[0])
    p.add_argument('--checkpoint', required=True,
                   help="a train run's folder (its best.pt, else its checkpoint.pt), a checkpoint file, or a model "
                   'card (folder) to re-export from its weights')
    p.add_argument('--out', required=True, help='model folder to write (card.json, weights, ONNX, backend files)')
    p.add_argument('--data', type=Path, help='the dataset the model was trained on: calibrate int8 on its training '
                   'windows and score every backend on its held-out split')
    p.add_argument('--backend-report', type=Path, metavar='PREFIX',
                   help='with --data: write the backends\' evaluation to PREFIX.json and PREFIX.md')
    p.add_argument('--threads', type=int, default=2, help='inference threads while scoring the backends')
    p.add_argument('--name', default='', help='model name (default: the folder name)')
    p.add_argument('--evaluation', action='append', default=[], metavar='JSON',
                   help='evaluate output to record in the card (repeat for several splits)')
    args = p.parse_args(argv)
    evaluation: dict[str, Any] = {}
    for path in args.evaluation:
        try:
            result = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise ConfigError(f'cannot read evaluation {path}: {e}') from None
        key = result.get('split', Path(path).stem)
        evaluation[key if result.get('part', 'test') == 'test' else f'{key}_{result["part"]}'] = result
    if args.backend_report and not args.data:
        raise ConfigError('--backend-report needs --data (the backends are scored on its held-out split)')
    out = Path(args.out)
    card, gate = export(Path(args.checkpoint), out, args.name or out.name, evaluation, args.data, args.threads)
    taken = card.training.get('checkpoint')
    print(f'{card.id}: {card.params:,} parameters, {card.flops / 1e9:.2f} GFLOP per prediction → {out}' + (
        f' (from the {taken} checkpoint, step {card.training["steps"]})' if taken else ''))
    if gate is not None:
        from prom_predictor.evaluate import backend_markdown

        gate['command'] = shlex.join(['export', *argv])
        print(backend_markdown(gate))
        if args.backend_report:
            args.backend_report.parent.mkdir(parents=True, exist_ok=True)
            args.backend_report.with_suffix('.json').write_text(json.dumps(gate, indent=2) + '\n')
            args.backend_report.with_suffix('.md').write_text(backend_markdown(gate))
    return 0


if __name__ == '__main__':
    sys.exit(main())
