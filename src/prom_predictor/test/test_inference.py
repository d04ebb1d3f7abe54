"""Every backend serves the card's contract; a card the node cannot serve is refused at start-up; `auto` times only
the backends whose accuracy the card vouches for and keeps the fastest."""
from __future__ import annotations

import json
import sys

import numpy as np
import onnx
import pytest
from prom_predictor.baselines import OpticalFlow
from prom_predictor.errors import ModelCardError
from prom_predictor.inference import (
    AUTO_CANDIDATES,
    BACKENDS,
    MODEL_FREE,
    REFERENCE,
    accuracy_verdict,
    choose_backend,
    load_backend,
    model_free_card,
    open_backend,
    window_shape,
)
from prom_predictor.model_card import load_card
from prom_testing.fixture_model import write_fixture_model


@pytest.fixture(scope='module')
def card(tmp_path_factory):
    return load_card(write_fixture_model(tmp_path_factory.mktemp('fixture'), height=32, width=48,
                                         latent_shape=(4, 8, 8), backends=True))


def _window(card, seed=0):
    return np.random.default_rng(seed).random(window_shape(card), dtype=np.float32)


@pytest.mark.parametrize('name', sorted(set(BACKENDS) - set(MODEL_FREE) - {'onnxruntime_ahead'}))  # test_ahead.py
@pytest.mark.parametrize('threads', [1, 2])
def test_backend_returns_the_cards_shapes(card, name, threads):
    backend = load_backend(name, card, threads)
    frames = _window(card)
    predicted, latent = backend.predict(frames)
    assert predicted.shape == (1, 10, 1, 32, 48) and predicted.dtype == np.float32
    assert latent.shape == (1, 4, 8, 8) and latent.dtype == np.float32
    # the fixture copies the newest frame; int8 holds it as uint8 (the latent's convolution reads the same tensor)
    np.testing.assert_allclose(predicted[0, 3], frames[0, -1], atol=1 / 255 if name == 'onnxruntime_int8' else 1e-6)


@pytest.mark.parametrize('name', ['torch', 'openvino'])
def test_float32_backends_agree_with_onnx_runtime(card, name):
    frames = _window(card, seed=1)
    ort_out = load_backend('onnxruntime', card, 2).predict(frames)
    other = load_backend(name, card, 2).predict(frames)
    for a, b in zip(ort_out, other, strict=True):
        np.testing.assert_allclose(a, b, atol=1e-5)


def test_int8_runs_in_int8_and_stays_near_float32(card):
    frames = _window(card, seed=2)
    (f_predicted, f_latent), (q_predicted, q_latent) = (load_backend(n, card, 1).predict(frames)
                                                        for n in ('onnxruntime', 'onnxruntime_int8'))
    assert 0 < np.abs(q_predicted - f_predicted).max() <= 0.5 / 255 + 1e-6  # rounded to the uint8 grid
    assert 0 < np.abs(q_latent - f_latent).max() < 0.05  # the latent's convolution ran in int8


def test_openvino_predictions_survive_the_next_call(card):
    """The request reuses its output buffers; a prediction kept for self-evaluation must not change under it."""
    backend = load_backend('openvino', card, 1)
    first = backend.predict(_window(card, seed=3))[0]
    kept = first.copy()
    backend.predict(_window(card, seed=4))
    np.testing.assert_array_equal(first, kept)


def test_the_onnx_path_does_not_import_torch(card):
    import subprocess
    code = ('import sys; from prom_predictor.model_card import load_card; from prom_predictor.inference import '
            f'load_backend; load_backend("onnxruntime", load_card({str(card.root)!r}), 1); '
            'print("torch" in sys.modules)')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == 'False'


def test_optical_flow_needs_no_model_file_runs_the_baseline_itself_and_has_no_latent():
    card = model_free_card('optical_flow', n_in=3, n_out=4, frame_period=0.1, width=48, height=32, channels=1)
    assert (card.id, card.latent_shape, card.weights, card.onnx, card.files) == ('optical_flow', [], '', '', {})
    backend = load_backend('optical_flow', card, 1)
    texture = np.kron(np.random.default_rng(5).random((8, 16)), np.ones((4, 4))).astype(np.float32)   # (32, 64)
    frames = np.stack([texture[:, 8 - t:56 - t] for t in range(3)])[None, :, None]   # moving right 1 px a frame
    predicted, latent = backend.predict(frames)
    assert predicted.shape == (1, 4, 1, 32, 48) and predicted.dtype == np.float32
    assert latent.shape == (1, 0) and latent.dtype == np.float32
    np.testing.assert_array_equal(predicted, OpticalFlow(4).predict(frames))   # one implementation, not a copy


def test_the_optical_flow_backend_does_not_import_torch():
    import subprocess
    code = ('import sys; from prom_predictor.inference import load_backend, model_free_card; '
            'load_backend("optical_flow", model_free_card("optical_flow", 10, 10, 0.1, 64, 64, 1), 1); '
            'print("torch" in sys.modules)')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == 'False'


def _copy(card, tmp_path, **changes):
    """The fixture's files under tmp_path with card.json fields changed."""
    for rel in card.files:
        (tmp_path / rel).write_bytes(card.path(rel).read_bytes())
    data = json.loads((card.root / 'card.json').read_text()) | changes
    (tmp_path / 'card.json').write_text(json.dumps(data))
    return load_card(tmp_path)


@pytest.mark.parametrize('name, changes, match', [
    ('onnxruntime', {'height': 64}, 'cannot run a window of shape'),  # the ONNX graph has a fixed frame size
    ('onnxruntime', {'n_out': 12}, 'predicts shape'),
    ('torch', {'n_out': 12}, 'predicts shape'),  # torch rebuilds from arch, whose horizon stays 10
    ('onnxruntime', {'latent_shape': [32, 8, 8]}, 'latent has shape'),
    ('torch', {'channels': 3}, 'cannot run a window of shape'),
])
def test_a_card_that_disagrees_with_its_model_is_refused(card, tmp_path, name, changes, match):
    with pytest.raises(ModelCardError, match=match):
        load_backend(name, _copy(card, tmp_path, **changes), 1)


def test_a_card_without_onnx_needs_the_torch_backend(card, tmp_path):
    bare = _copy(card, tmp_path, onnx='', files={card.weights: card.files[card.weights]}, backends={})
    with pytest.raises(ModelCardError, match='no ONNX file.*backend:=torch'):
        load_backend('onnxruntime', bare, 1)
    assert load_backend('torch', bare, 1).predict(_window(bare))[0].shape == (1, 10, 1, 32, 48)


def test_an_onnx_file_with_other_tensor_names_is_refused(card, tmp_path):
    model = onnx.load(str(card.onnx_path))
    model.graph.input[0].name = 'images'
    for node in model.graph.node:
        node.input[:] = ['images' if i == 'frames' else i for i in node.input]
    onnx.save(model, str(card.onnx_path.with_name('renamed.onnx')))
    other = _copy(card, tmp_path)
    (tmp_path / 'model.onnx').write_bytes(card.onnx_path.with_name('renamed.onnx').read_bytes())
    other.record_files()
    other.save(tmp_path / 'card.json')
    with pytest.raises(ModelCardError, match=r"needs inputs \['frames'\]"):
        load_backend('onnxruntime', load_card(tmp_path), 1)


def test_unknown_backend_is_named(card):
    with pytest.raises(ModelCardError, match="unknown backend 'tensorrt'; choose one of onnxruntime, "
                       r'onnxruntime_int8, onnxruntime_ahead, openvino, torch, optical_flow \(or auto\)'):
        load_backend('tensorrt', card, 1)


def test_a_backend_file_that_does_not_match_its_hash_is_refused_in_one_line(card, tmp_path):
    _copy(card, tmp_path)
    (tmp_path / 'model_int8.onnx').write_bytes((tmp_path / 'model.onnx').read_bytes())  # swapped for another model
    with pytest.raises(ModelCardError) as refused:
        load_card(tmp_path)
    assert 'model_int8.onnx does not match the sha256 in its model card' in str(refused.value)
    assert '\n' not in str(refused.value)


def test_a_card_missing_a_backends_file_names_the_backend(card, tmp_path):
    no_int8 = _copy(card, tmp_path, backends={})
    with pytest.raises(ModelCardError, match='no .onnx file for backend onnxruntime_int8.*export.*--data'):
        load_backend('onnxruntime_int8', no_int8, 1)


def _gated(card, tmp_path, **passed):
    """The fixture with an accuracy verdict per backend (True: within the gate, False: outside it)."""
    backends = {name: dict(entry) for name, entry in card.backends.items()}
    for name, ok in passed.items():
        backends[name]['accuracy'] = {'passed': ok, 'worst_ssim_delta': 0.0 if ok else -0.01,
                                      'worst_psnr_delta_db': 0.0 if ok else -1.2}
    return _copy(card, tmp_path, backends=backends)


def test_auto_times_only_the_backends_the_card_vouches_for(card, tmp_path):
    selection = choose_backend(_gated(card, tmp_path, openvino=False), 1, rounds=2)
    assert set(selection.timings_ms) == {REFERENCE}  # int8 unmeasured, openvino failed the gate
    assert selection.backend.name == REFERENCE
    assert 'no accuracy measured' in selection.skipped['onnxruntime_int8']
    assert 'outside the accuracy gate' in selection.skipped['openvino']
    assert 'torch' not in selection.timings_ms and 'torch' not in selection.skipped  # never a candidate


def test_auto_keeps_the_fastest_of_the_checked_backends(card, tmp_path):
    selection = choose_backend(_gated(card, tmp_path, openvino=True, onnxruntime_int8=True), 1, rounds=3)
    assert set(selection.timings_ms) == set(AUTO_CANDIDATES) - {'onnxruntime_ahead'}   # a PROM-Net's: test_ahead
    assert selection.backend.name == min(selection.timings_ms, key=selection.timings_ms.__getitem__)
    assert selection.summary().startswith(f'auto chose {selection.backend.name} (p50 ')


def test_a_backend_named_outright_loads_with_a_warning_when_unchecked(card, tmp_path):
    unchecked = _gated(card, tmp_path, openvino=False)
    backend, warning = open_backend('openvino', unchecked, 1)
    assert backend.name == 'openvino' and warning.startswith('openvino is not accuracy-checked for this model')
    assert open_backend(REFERENCE, unchecked, 1)[1] == ''
    assert open_backend('torch', unchecked, 1)[1] == ''  # the model as trained
    assert accuracy_verdict(unchecked, REFERENCE) == ''
    backend, line = open_backend('auto', unchecked, 1)
    assert backend.name == REFERENCE and line.startswith('auto chose onnxruntime')
