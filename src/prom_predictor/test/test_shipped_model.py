"""The shipped models (the node's default models/prom_net_small_arm; models/prom_net_paper, models/prom_net_arm,
models/prom_net_arm_flow, models/prom_net_flow, models/prom_net_small, models/prom_net_ego) are what their cards say,
and ONNX Runtime gives what torch gives."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import onnxruntime as ort
import pytest
import torch
from prom_predictor.config import DEFAULT_MODEL
from prom_predictor.model import load_model
from prom_predictor.model_card import load_card

REPO = Path(__file__).resolve().parents[3]
SHIPPED = (REPO / DEFAULT_MODEL).parent   # the node's default
PAPER = REPO / 'models' / 'prom_net_paper'
ARM = PAPER.parent / 'prom_net_arm'
FLOW = PAPER.parent / 'prom_net_flow'
ARM_FLOW = PAPER.parent / 'prom_net_arm_flow'
SMALL = PAPER.parent / 'prom_net_small'
ENVIRONMENTS = {'airstrip', 'atrium_day', 'atrium_night', 'pavement', 'sim_lab'}


def test_the_paper_models_card_matches_the_node_contract():
    card = load_card(PAPER)  # every file's sha256 checked
    assert (card.n_in, card.n_out, card.channels, card.height, card.width) == (10, 10, 1, 64, 64)
    assert card.frame_period == 0.1 and card.latent_shape == [32, 8, 8]
    assert card.params == 418_610 and card.training['data']['split'] == 'trajectory'
    assert {'trajectory', 'goal'} <= set(card.evaluation)


def test_the_default_model_is_trained_on_every_arm_environment_and_beats_copy_last_in_each_and_optical_flow():
    card = load_card(SHIPPED)  # every file's sha256 checked
    assert SHIPPED.name == 'prom_net_small_arm' and card.name == 'prom_net_small_arm'
    assert (card.n_in, card.n_out, card.channels, card.height, card.width, card.frame_period) == \
        (10, 10, 1, 64, 64, 0.1)
    assert card.training['data']['source']['preset'] == 'arm+paper' and card.base_from_frames
    assert card.flops < 0.3 * load_card(PAPER).flops   # the 10 ms budget's model (docs/prom_predictor.md)
    environments = card.evaluation['trajectory']['by_environment']
    assert set(environments) == ENVIRONMENTS
    for name, scores in environments.items():   # on the held-out videos, at every horizon, 0.1 s included
        model, copy_last = scores['models']['prom_net_small_arm'], scores['models']['copy_last']
        assert all(m > c for m, c in zip(model['ssim'], copy_last['ssim'], strict=True)), name
    overall = card.evaluation['trajectory']['models']   # and optical flow, over every held-out window
    for metric in ('ssim', 'psnr'):
        model, flow = overall['prom_net_small_arm'][metric], overall['optical_flow'][metric]
        assert all(m > f for m, f in zip(model, flow, strict=True)), metric
    assert card.flow_pairs == 3 and card.arch['mask_calibration']


def test_the_arm_model_names_its_data_by_preset_and_is_the_shipped_one_fine_tuned():
    card = load_card(ARM)  # every file's sha256 checked
    assert (card.n_in, card.n_out, card.channels, card.height, card.width, card.frame_period) == \
        (10, 10, 1, 64, 64, 0.1)
    assert card.params == load_card(PAPER).params and not card.input_names[1:]   # frames alone
    data = card.training['data']
    assert data['source']['preset'] == 'arm+paper' and data['source']['seed'] == 0 and 'root' not in data
    assert len(data['source']['manifest_sha256']) == 64 and data['split'] == 'trajectory'
    assert card.training['fine_tuned_from']['name'] in ('prom_net_paper', 'prom_net_arm')
    assert '/work/' not in json.dumps(card.training)   # no path of the machine that trained it
    environments = card.evaluation['trajectory']['by_environment']
    assert set(environments) == ENVIRONMENTS


@pytest.mark.parametrize('folder', [PAPER, ARM], ids=lambda f: f.name)
def test_onnx_runtime_matches_torch_on_the_models_of_frames_alone(folder):
    card = load_card(folder)
    session = ort.InferenceSession(str(card.onnx_path), providers=['CPUExecutionProvider'])
    # Frames like the camera's: a smooth background and a dark blob, moving; plus noise so every pixel varies.
    rng = np.random.default_rng(0)
    frames = np.full((2, 10, 1, 64, 64), 0.7, np.float32)
    for t in range(10):
        frames[:, t, 0, 25:45, 20 + t:34 + t] = 0.1
    frames = np.clip(frames + rng.normal(0, 0.02, frames.shape), 0, 1).astype(np.float32)
    predicted, latent = session.run(['predicted', 'latent'], {'frames': frames})
    with torch.no_grad():
        t_predicted, t_latent = load_model(card)(torch.from_numpy(frames))
    assert predicted.shape == (2, 10, 1, 64, 64) and latent.shape == (2, 32, 8, 8)
    assert np.abs(predicted - t_predicted.numpy()).max() < 1e-4
    assert np.abs(latent - t_latent.numpy()).max() < 1e-4
    assert 0.0 <= predicted.min() and predicted.max() <= 1.0


@pytest.mark.parametrize('folder, preset, fine_tuned_from', [(FLOW, 'paper', 'prom_net_paper'),
                                                               (ARM_FLOW, 'arm+paper', 'prom_net_arm'),
                                                               (SMALL, 'paper', None),
                                                               (SHIPPED, 'arm+paper', 'prom_net_small_arm')],
                         ids=['flow', 'arm_flow', 'small', 'shipped'])
def test_the_flow_base_models_name_their_data_and_make_their_base_from_the_frames(folder, preset, fine_tuned_from):
    from prom_predictor.baselines import flow_extrapolation
    from prom_predictor.inference import load_backend, window_before

    card = load_card(folder)  # every file's sha256 checked
    assert card.input_names == ['frames', 'base'] and card.base_from_frames and card.arch['flow_base']
    assert (card.n_in, card.n_out, card.channels, card.height, card.width, card.frame_period) == \
        (10, 10, 1, 64, 64, 0.1) and card.latent_shape[1:] == [8, 8]
    if card.arch.get('width_mult', 1.0) == 0.5:   # half width: a quarter of the paper model's work
        assert card.flops < 0.3 * load_card(PAPER).flops
    else:
        assert card.params == load_card(PAPER).params
    if fine_tuned_from is None:
        assert 'fine_tuned_from' not in card.training
    else:
        assert card.training['fine_tuned_from']['name'] == fine_tuned_from
    data = card.training['data']
    assert data['source']['preset'] == preset and data['source']['seed'] == 0 and 'root' not in data
    assert '/work/' not in json.dumps(card.training)
    rng = np.random.default_rng(0)
    frames = np.full((1, 10, 1, 64, 64), 0.7, np.float32)
    for t in range(10):
        frames[:, t, 0, 25:45, 20 + t:34 + t] = 0.1
    frames = np.clip(frames + rng.normal(0, 0.02, frames.shape), 0, 1).astype(np.float32)
    predicted, _ = load_backend('onnxruntime', card, 1).predict(frames)   # the backend makes the base itself
    with torch.no_grad():
        base = torch.from_numpy(flow_extrapolation(frames, 10, card.flow_pairs))
        want, _ = load_model(card)(torch.from_numpy(frames), base=base)
    assert np.abs(predicted - want.numpy()).max() < 1e-4
    if 'onnxruntime_ahead' in card.backends:   # the shipped card (checked below); its first part run ahead
        ahead = load_backend('onnxruntime_ahead', card, 1)
        ahead.encode_ahead(window_before(frames))
        assert np.abs(ahead.predict(frames)[0] - predicted).max() < 1e-5 and ahead.hits == 1


@pytest.mark.parametrize('folder', [SHIPPED, PAPER, ARM, ARM_FLOW, FLOW, SMALL], ids=lambda f: f.name)
def test_every_shipped_backend_passed_the_accuracy_gate_on_the_held_out_split(folder):
    card = load_card(folder)
    # the cut graph since 2026-12-24: the shipped card was exported again for it, the others predate it
    assert set(card.backends) == {'onnxruntime_int8', 'openvino', 'torch'} | (
        {'onnxruntime_ahead'} if folder == SHIPPED else set())
    for name, entry in card.backends.items():
        verdict = entry['accuracy']
        assert verdict['passed'] and verdict['split'] == 'trajectory', name
        assert all(abs(d) <= 0.002 for d in verdict['ssim_delta']), name
        assert all(abs(d) <= 0.3 for d in verdict['psnr_delta_db']), name


EGO = PAPER.parent / 'prom_net_ego'


def test_the_ego_motion_aware_model_says_what_it_is_conditioned_on_and_runs_as_torch_does():
    card = load_card(EGO)  # every file's sha256 checked
    assert (card.n_in, card.n_out, card.channels, card.height, card.width, card.frame_period) == \
        (10, 10, 1, 64, 64, 0.1)
    assert card.input_names == ['frames', 'motion', 'base']
    motion = card.conditioning['motion']
    assert motion['units'] == ['m/s', 'rad/s'] and motion['frame_period'] == 0.1
    assert motion['past']['rows'] == [0, 10] and motion['future']['rows'] == [10, 20]
    assert card.training['data']['split'] == 'trajectory' and card.training['data']['source']['preset'] == 'ego'
    rng = np.random.default_rng(0)
    frames = np.full((2, 10, 1, 64, 64), 0.6, np.float32)
    for t in range(10):
        frames[:, t, 0, 30:44, 10 + 2 * t:20 + 2 * t] = 0.15
    frames = np.clip(frames + rng.normal(0, 0.02, frames.shape), 0, 1).astype(np.float32)
    moving = np.tile(np.float32([0.25, 0.1]), (2, 20, 1))
    base = np.repeat(frames[:, -1:], 10, axis=1)
    session = ort.InferenceSession(str(card.onnx_path), providers=['CPUExecutionProvider'])
    predicted, latent = session.run(['predicted', 'latent'], {'frames': frames, 'motion': moving, 'base': base})
    with torch.no_grad():
        t_predicted, t_latent = load_model(card)(torch.from_numpy(frames), torch.from_numpy(moving),
                                                 torch.from_numpy(base))
    assert predicted.shape == (2, 10, 1, 64, 64) and latent.shape == (2, 32, 8, 8)
    assert np.abs(predicted - t_predicted.numpy()).max() < 1e-4
    assert 0.0 <= predicted.min() and predicted.max() <= 1.0
