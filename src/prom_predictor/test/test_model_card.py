"""A model card refuses to describe files it does not match."""
from __future__ import annotations

import json

import pytest
from prom_predictor.errors import ModelCardError
from prom_predictor.model_card import ModelCard, TensorSpec, load_card


def _card(tmp_path):
    (tmp_path / 'weights.safetensors').write_bytes(b'weights')
    (tmp_path / 'model.onnx').write_bytes(b'onnx')
    card = ModelCard(id='', name='prom_net_test', arch={'hidden': 32}, n_in=10, n_out=10, height=64, width=64,
                     channels=1, frame_period=0.1, latent_shape=[32, 8, 8], weights='weights.safetensors',
                     onnx='model.onnx', root=tmp_path,
                     inputs=[TensorSpec('frames', ['batch', 10, 1, 64, 64], 'float32', [0.0, 1.0])])
    card.record_files()
    card.save(tmp_path / 'card.json')
    return card


def test_round_trip_keeps_every_field(tmp_path):
    card = _card(tmp_path)
    loaded = load_card(tmp_path)
    assert loaded == card and loaded.id.startswith('prom_net_test-') and len(loaded.id) == len('prom_net_test-') + 12
    assert loaded.inputs[0].shape == ['batch', 10, 1, 64, 64]


def test_swapped_weights_are_refused(tmp_path):
    _card(tmp_path)
    (tmp_path / 'weights.safetensors').write_bytes(b'other weights')
    with pytest.raises(ModelCardError, match='does not match the sha256'):
        load_card(tmp_path / 'card.json')


def test_missing_file_and_missing_card_are_named(tmp_path):
    _card(tmp_path)
    (tmp_path / 'model.onnx').unlink()
    with pytest.raises(ModelCardError, match='model.onnx, which does not exist'):
        load_card(tmp_path)
    with pytest.raises(ModelCardError, match='no model card at'):
        load_card(tmp_path / 'nowhere' / 'card.json')


def test_nonsense_values_are_refused(tmp_path):
    _card(tmp_path)
    data = json.loads((tmp_path / 'card.json').read_text())
    data['frame_period'] = 0
    (tmp_path / 'card.json').write_text(json.dumps(data))
    with pytest.raises(ModelCardError, match='frame_period must be a positive'):
        load_card(tmp_path)
    (tmp_path / 'card.json').write_text('{not json')
    with pytest.raises(ModelCardError, match='cannot read model card'):
        load_card(tmp_path)


def test_a_card_from_before_conditioning_loads_as_a_model_of_frames_alone(tmp_path):
    card = _card(tmp_path)
    data = json.loads((tmp_path / 'card.json').read_text())
    del data['conditioning']   # as every card written before it
    (tmp_path / 'card.json').write_text(json.dumps(data))
    loaded = load_card(tmp_path)
    assert loaded == card and loaded.conditioning == {} and loaded.input_names == ['frames']


@pytest.mark.parametrize('conditioning, match', [
    ({'speed': {}}, 'must map inputs among motion, base'),
    ({'motion': 'odometry'}, 'must map inputs among motion, base'),
    ({'base': {}}, 'but not on "motion"'),
])
def test_a_conditioning_the_node_cannot_feed_is_refused(tmp_path, conditioning, match):
    _card(tmp_path)
    data = json.loads((tmp_path / 'card.json').read_text())
    (tmp_path / 'card.json').write_text(json.dumps(dict(data, conditioning=conditioning)))
    with pytest.raises(ModelCardError, match=match):
        load_card(tmp_path)
