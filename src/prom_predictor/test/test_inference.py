"""Both backends serve the card's contract; a card the node cannot serve is refused at start-up."""
from __future__ import annotations

import json
import sys

import numpy as np
import onnx
import pytest
from prom_predictor.errors import ModelCardError
from prom_predictor.inference import BACKENDS, load_backend, window_shape
from prom_predictor.model_card import load_card
from prom_testing.fixture_model import write_fixture_model


@pytest.fixture(scope='module')
def card(tmp_path_factory):
    return load_card(write_fixture_model(tmp_path_factory.mktemp('fixture'), height=32, width=48,
                                         latent_shape=(4, 8, 8)))


def _window(card, seed=0):
    return np.random.default_rng(seed).random(window_shape(card), dtype=np.float32)


@pytest.mark.parametrize('name', sorted(BACKENDS))
@pytest.mark.parametrize('threads', [1, 2])
def test_backend_returns_the_cards_shapes(card, name, threads):
    backend = load_backend(name, card, threads)
    frames = _window(card)
    predicted, latent = backend.predict(frames)
    assert predicted.shape == (1, 10, 1, 32, 48) and predicted.dtype == np.float32
    assert latent.shape == (1, 4, 8, 8) and latent.dtype == np.float32
    np.testing.assert_allclose(predicted[0, 3], frames[0, -1], atol=1e-6)  # the fixture copies the newest frame


def test_onnx_runtime_and_torch_agree(card):
    frames = _window(card, seed=1)
    ort_out = load_backend('onnxruntime', card, 2).predict(frames)
    torch_out = load_backend('torch', card, 2).predict(frames)
    for a, b in zip(ort_out, torch_out, strict=True):
        np.testing.assert_allclose(a, b, atol=1e-5)


def test_the_onnx_path_does_not_import_torch(card):
    import subprocess
    code = ('import sys; from prom_predictor.model_card import load_card; from prom_predictor.inference import '
            f'load_backend; load_backend("onnxruntime", load_card({str(card.root)!r}), 1); '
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
    bare = _copy(card, tmp_path, onnx='', files={card.weights: card.files[card.weights]})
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
    with pytest.raises(ModelCardError, match="needs input 'frames'"):
        load_backend('onnxruntime', load_card(tmp_path), 1)


def test_unknown_backend_is_named(card):
    with pytest.raises(ModelCardError, match="unknown backend 'tensorrt'; choose one of onnxruntime, torch"):
        load_backend('tensorrt', card, 1)
