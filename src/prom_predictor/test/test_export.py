"""An exported model folder runs with ONNX Runtime alone and gives what torch gives."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest
import torch
from prom_predictor.errors import ConditioningError, ConfigError, ModelCardError
from prom_predictor.evaluate import main as evaluate_main
from prom_predictor.export import data_spec, export
from prom_predictor.export import main as export_main
from prom_predictor.inference import BACKENDS, load_backend
from prom_predictor.model import load_model
from prom_predictor.model_card import load_card
from prom_predictor.train import main as train_main
from prom_testing.footage import write_ego_folder


@pytest.fixture(scope='module')
def exported(tmp_path_factory):
    root = tmp_path_factory.mktemp('export')
    assert train_main(['--synthetic', '8', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25', '--batch', '4',
                       '--steps', '2', '--threads', '1', '--out', str(root / 'run')]) == 0
    (root / 'eval.json').write_text(json.dumps({'split': 'trajectory', 'models': {'prom_net': {'ssim': [0.9]}}}))
    assert export_main(['--checkpoint', str(root / 'run' / 'checkpoint.pt'), '--out', str(root / 'model'),
                        '--evaluation', str(root / 'eval.json'), '--data', 'synthetic:8', '--threads', '1',
                        '--backend-report', str(root / 'backends')]) == 0
    return root / 'model'


def test_card_describes_the_files(exported):
    card = load_card(exported)  # checks every sha256
    assert card.id.startswith('model-') and card.n_in == 3 and card.n_out == 2 and card.frame_period == 0.1
    assert [t.name for t in card.inputs] == ['frames'] and [t.name for t in card.outputs] == ['predicted', 'latent']
    assert card.outputs[1].shape == ['batch', *card.latent_shape] and card.latent_shape == [8, 8, 8]
    assert card.params > 0 and card.flops > 0 and card.training['steps'] == 2
    assert card.evaluation['trajectory']['models']['prom_net']['ssim'] == [0.9]


def test_every_backend_file_is_hashed_and_scored_on_the_held_out_split(exported):
    card = load_card(exported)
    assert set(card.backends) == {'onnxruntime_int8', 'onnxruntime_ahead', 'openvino', 'torch'}
    for name, entry in card.backends.items():
        assert entry['files'] and all(card.files[rel] for rel in entry['files'])  # every file has its sha256
        verdict = entry['accuracy']
        assert len(verdict['ssim_delta']) == len(verdict['psnr_delta_db']) == card.n_out, name
        assert isinstance(verdict['passed'], bool) and verdict['split'] == 'trajectory'
    for name in ('openvino', 'torch', 'onnxruntime_ahead'):  # float32, the same function: equal to rounding
        assert card.backends[name]['accuracy']['passed'], name
        assert abs(card.backends[name]['accuracy']['worst_ssim_delta']) <= 1e-4
    report = json.loads((exported.parent / 'backends.json').read_text())
    assert report['backends'] == {name: entry['accuracy'] for name, entry in card.backends.items()}
    assert report['command'].startswith('export --checkpoint')
    assert '| onnxruntime_int8 |' in (exported.parent / 'backends.md').read_text()


def test_evaluate_scores_every_backend_of_a_card(exported, tmp_path):
    out = tmp_path / 'backends'
    assert evaluate_main(['--synthetic', '8', '--model', f'prom_net={exported}', '--backend', 'all', '--threads', '1',
                          '--out', str(out)]) == 0
    result = json.loads(out.with_suffix('.json').read_text())
    assert set(result['models']) == {'prom_net@onnxruntime', 'prom_net@onnxruntime_int8', 'prom_net@onnxruntime_ahead',
                                     'prom_net@openvino', 'prom_net@torch', 'copy_last', 'optical_flow'}
    assert set(result['backends']['prom_net']) == {'onnxruntime_int8', 'onnxruntime_ahead', 'openvino', 'torch'}
    assert result['backends']['prom_net']['openvino']['passed']


def test_data_other_than_the_training_data_is_refused(exported, tmp_path):
    with pytest.raises(ConfigError, match='trained on synthetic:8'):
        export(exported, tmp_path / 'again', 'again', {}, Path('synthetic:9'))


@pytest.mark.parametrize('batch', [1, 3])
def test_onnx_runtime_matches_torch(exported, batch):
    card = load_card(exported)
    session = ort.InferenceSession(str(card.onnx_path), providers=['CPUExecutionProvider'])
    frames = np.random.default_rng(batch).random((batch, card.n_in, card.channels, card.height, card.width),
                                                 dtype=np.float32)
    predicted, latent = session.run(['predicted', 'latent'], {'frames': frames})
    with torch.no_grad():
        t_predicted, t_latent = load_model(card)(torch.from_numpy(frames))
    assert predicted.shape == (batch, card.n_out, card.channels, card.height, card.width)
    assert np.abs(predicted - t_predicted.numpy()).max() < 1e-4
    assert np.abs(latent - t_latent.numpy()).max() < 1e-4


def test_weights_of_another_architecture_are_refused(exported, tmp_path):
    card = load_card(exported)
    card.arch = dict(card.arch, width_mult=0.5)
    with pytest.raises(ModelCardError, match='cannot load weights'):
        load_model(card)


def test_exporting_again_replaces_the_folder_whole_and_leaves_nothing_behind(exported):
    root = exported.parent
    (exported / 'stale.txt').write_text('from an older export')
    assert export_main(['--checkpoint', str(root / 'run' / 'checkpoint.pt'), '--out', str(exported)]) == 0
    # without --data: the OpenVINO IR and the cut graph (no data needed) but no int8 model, and no accuracy verdicts
    assert sorted(p.name for p in exported.iterdir()) == ['card.json', 'encode_ahead.onnx', 'finish.onnx', 'model.bin',
                                                          'model.onnx', 'model.xml', 'weights.safetensors']
    assert load_card(exported).evaluation == {}  # the new card, not the old one
    assert not [p for p in root.iterdir() if p.name.startswith('.model.')], 'staging folders left behind'


def _strings(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for v in value.values():
            yield from _strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from _strings(v)


def _absolute_paths(card_json: Path) -> list[str]:
    import re

    return [s for s in _strings(json.loads(card_json.read_text())) if re.search(r'(^|[\s=\'"])/\w', s)]


def test_the_card_names_its_data_by_content_and_holds_no_machine_path(exported):
    card = load_card(exported)
    assert card.training['data']['source'] == {'kind': 'synthetic', 'videos': 8, 'seed': 0}
    assert 'root' not in card.training['data'] and 'cache_dir' not in card.training['data']
    assert _absolute_paths(exported / 'card.json') == []
    assert card.training['commands'][0].endswith('--out run')   # was --out /tmp/.../run


def test_one_clip_of_footage_trains_and_exports_with_its_listing_as_provenance(tmp_path):
    """One video file, no manifest, no goals: split in time, validated in time blocks, named by its listing."""
    import cv2

    clip = tmp_path / 'footage' / 'street' / 'day' / 'walkers.avi'
    clip.parent.mkdir(parents=True)
    writer = cv2.VideoWriter(str(clip), cv2.VideoWriter.fourcc(*'FFV1'), 10, (48, 48))
    for t in range(240):
        frame = np.full((48, 48, 3), 60, np.uint8)
        cv2.rectangle(frame, (t % 40, 20), (t % 40 + 6, 26), (220, 220, 220), -1)
        writer.write(frame)
    writer.release()
    run = tmp_path / 'run'
    assert train_main(['--data', str(tmp_path / 'footage'), '--size', '32', '--n-in', '3', '--n-out', '2',
                       '--width-mult', '0.25', '--batch', '4', '--threads', '1', '--steps', '2',
                       '--cache-dir', str(tmp_path / 'cache'), '--out', str(run)]) == 0
    state = torch.load(run / 'checkpoint.pt', weights_only=True)
    assert state['data']['split'] == 'time' and state['data']['val_by'] == 'time' and state['val_windows'] > 0
    card, _ = export(run, tmp_path / 'model', 'walkers', {})
    source = card.training['data']['source']
    assert source['kind'] == 'footage' and source['files'] == 1 and len(source['listing_sha256']) == 64
    assert card.training['checkpoint'] == 'best' and _absolute_paths(tmp_path / 'model' / 'card.json') == []
    (tmp_path / 'footage').rename(tmp_path / 'moved')   # the same footage elsewhere is still the same data
    assert data_spec(card.training, tmp_path / 'moved').split == 'time'
    (tmp_path / 'moved' / 'street' / 'day' / 'extra.avi').write_bytes(b'another clip')
    with pytest.raises(ConfigError, match='listing is not that of the data'):
        export(run, tmp_path / 'model3', 'walkers', {}, tmp_path / 'moved')


# ---- a model conditioned on the robot's motion and the ego-warped frame, on moving-camera footage ------------------

@pytest.fixture(scope='module')
def ego_exported(tmp_path_factory):
    root = tmp_path_factory.mktemp('ego_export')
    footage = write_ego_folder(root / 'footage')   # a textured floor seen from a robot driving arcs, with odometry
    assert train_main(['--data', str(footage), '--ego-warp', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25',
                       '--batch', '4', '--steps', '2', '--threads', '1', '--out', str(root / 'run')]) == 0
    assert export_main(['--checkpoint', str(root / 'run'), '--out', str(root / 'model'), '--data', str(footage),
                        '--threads', '1', '--backend-report', str(root / 'backends')]) == 0
    return root / 'model'


def _conditioned_window(card, batch, seed=0):
    rng = np.random.default_rng(seed)
    frames = rng.random((batch, card.n_in, card.channels, card.height, card.width), dtype=np.float32)
    motion = (rng.random((batch, card.n_in + card.n_out, 2), dtype=np.float32) - 0.5) * np.float32([0.6, 3.0])
    base = rng.random((batch, card.n_out, card.channels, card.height, card.width), dtype=np.float32)
    return frames, motion, base


def test_the_card_of_a_conditioned_model_says_what_it_takes_in_which_units_and_time_step(ego_exported):
    card = load_card(ego_exported)
    assert card.input_names == ['frames', 'motion', 'base']
    assert [(t.name, t.shape) for t in card.inputs] == [
        ('frames', ['batch', 3, 1, 64, 64]), ('motion', ['batch', 5, 2]), ('base', ['batch', 2, 1, 64, 64])]
    motion = card.conditioning['motion']
    assert motion['units'] == ['m/s', 'rad/s'] and motion['frame_period'] == card.frame_period == 0.1
    assert motion['past']['rows'] == [0, 3] and motion['future']['rows'] == [3, 5]
    assert 'odometry' in motion['past']['what'] and 'velocity_plan' in motion['future']['what']
    base = card.conditioning['base']
    assert base['shape'] == [2, 1, 64, 64] and 'camera_height' in base['needs']
    assert base['trained_camera']['extrinsics']['position'] == [0.0, 0.0, 0.3]   # the footage's mounting
    session = ort.InferenceSession(str(card.onnx_path), providers=['CPUExecutionProvider'])
    assert [i.name for i in session.get_inputs()] == ['frames', 'motion', 'base']


@pytest.mark.parametrize('batch', [1, 3])
def test_onnx_runtime_matches_torch_with_motion_and_base(ego_exported, batch):
    card = load_card(ego_exported)
    frames, motion, base = _conditioned_window(card, batch, seed=batch)
    session = ort.InferenceSession(str(card.onnx_path), providers=['CPUExecutionProvider'])
    predicted, latent = session.run(['predicted', 'latent'], {'frames': frames, 'motion': motion, 'base': base})
    with torch.no_grad():
        want = load_model(card)(*(torch.from_numpy(x) for x in (frames, motion, base)))
    assert predicted.shape == (batch, card.n_out, card.channels, card.height, card.width)
    assert np.abs(predicted - want[0].numpy()).max() < 1e-5
    assert np.abs(latent - want[1].numpy()).max() < 1e-5
    moved = session.run(['latent'], {'frames': frames, 'motion': motion[:, ::-1].copy(), 'base': base})[0]
    assert np.abs(moved - latent).max() > 1e-3, 'the exported graph reads the motion (the encoder state does)'
    other = session.run(['predicted'], {'frames': frames, 'motion': motion, 'base': 1.0 - base})[0]
    assert np.abs(other - predicted).max() > 0.1, 'and composites against the base it is given'


def test_the_backends_of_a_conditioned_model_are_gated_on_moving_camera_windows(ego_exported):
    card = load_card(ego_exported)
    assert set(card.backends) == {'onnxruntime_int8', 'onnxruntime_ahead', 'openvino', 'torch'}
    for name in ('openvino', 'torch'):
        assert card.backends[name]['accuracy']['passed'], name
    report = json.loads((ego_exported.parent / 'backends.json').read_text())
    assert report['n_windows'] >= 1 and report['backends'] == {n: e['accuracy'] for n, e in card.backends.items()}
    assert 'ego_warp' in report['models']   # scored with the footage's camera: the windows moved


@pytest.mark.parametrize('name', [b for b in BACKENDS if b != 'optical_flow'])
def test_every_backend_runs_a_conditioned_model_and_refuses_it_without_motion_or_base(ego_exported, name):
    card = load_card(ego_exported)
    backend = load_backend(name, card, 1)
    frames, motion, base = _conditioned_window(card, 1)
    predicted, _ = backend.predict(frames, motion, base)
    assert predicted.shape == (1, card.n_out, card.channels, card.height, card.width)
    with pytest.raises(ConditioningError, match=r'on motion .* needs motion of shape \(1, 5, 2\), got none'):
        backend.predict(frames)
    with pytest.raises(ConditioningError, match=r'needs base of shape \(1, 2, 1, 64, 64\), got none'):
        backend.predict(frames, motion)
    with pytest.raises(ConditioningError, match=r'got shape \(1, 4, 2\)'):
        backend.predict(frames, motion[:, :4], base)


# ---- a flow-base model: composited against the frames extrapolated by optical flow, made from the frames -----------

@pytest.mark.parametrize('pairs', [1, 2])
def test_a_flow_base_model_trains_exports_and_runs_on_every_backend_from_the_frames_alone(tmp_path, pairs):
    from prom_predictor.baselines import flow_extrapolation

    assert train_main(['--synthetic', '8', '--flow-base', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25',
                       '--flow-pairs', str(pairs), '--batch', '4', '--steps', '2', '--threads', '1',
                       '--out', str(tmp_path / 'run')]) == 0
    assert export_main(['--checkpoint', str(tmp_path / 'run'), '--out', str(tmp_path / 'model'),
                        '--data', 'synthetic:8', '--threads', '1']) == 0
    card = load_card(tmp_path / 'model')
    assert card.input_names == ['frames', 'base'] and card.base_from_frames and card.arch['flow_base']
    assert card.conditioning['base']['source'] == 'optical_flow' and 'motion' not in card.conditioning
    assert card.flow_pairs == pairs
    assert f'flow_extrapolation(frames, n_out, {pairs})' in card.conditioning['base']['what']
    assert all(entry['accuracy']['passed'] for entry in card.backends.values()), card.backends
    frames = np.random.default_rng(0).random((1, 3, 1, 64, 64), dtype=np.float32)
    with torch.no_grad():   # the base over the card's frame pairs
        base = torch.from_numpy(flow_extrapolation(frames, 2, pairs))
        want, _ = load_model(card)(torch.from_numpy(frames), base=base)
    for name in ('onnxruntime', *card.backends):   # each makes the base itself: the frames are all it needs
        predicted, _ = load_backend(name, card, 1).predict(frames)
        assert np.abs(predicted - want.numpy()).max() < (0.05 if name == 'onnxruntime_int8' else 1e-4), name
    session = ort.InferenceSession(str(card.onnx_path), providers=['CPUExecutionProvider'])
    assert [i.name for i in session.get_inputs()] == ['frames', 'base']
    out = tmp_path / 'eval'
    assert evaluate_main(['--model', f'flow_base={tmp_path / "model"}', '--synthetic', '8', '--out', str(out),
                          '--threads', '1']) == 0
    assert 'flow_base' in json.loads(out.with_suffix('.json').read_text())['models']
