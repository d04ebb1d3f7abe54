"""The node's settings: one dataclass, and the default model is found where a ROS install or this repository puts it."""
from __future__ import annotations

import pytest
from prom_common.params import from_values, param_fields
from prom_predictor.config import DEFAULT_MODEL, ModelFreeConfig, PredictorConfig, open_card, resolve_model_path
from prom_predictor.errors import ConfigError, ModelCardError


def test_defaults_are_valid_and_start_up_only_settings_are_read_only():
    cfg = from_values(PredictorConfig)
    assert cfg.backend == 'auto' and cfg.reliability == 'best_effort' and cfg.model == ''
    read_only = {f.name for f in param_fields(PredictorConfig) if f.spec.read_only}
    model_free = {f'model_free.{f.name}' for f in param_fields(ModelFreeConfig)}   # the frame contract: start-up
    assert read_only == {'model', 'image_transport', 'reliability', 'depth', *model_free}


def test_a_model_free_backend_runs_on_the_model_free_parameters_and_reads_no_model(tmp_path):
    values = {'backend': 'optical_flow', 'model': str(tmp_path / 'missing.json'), 'model_free.n_in': 4,
              'model_free.n_out': 6, 'model_free.frame_period': 0.2, 'model_free.width': 80, 'model_free.grey': False}
    card = open_card(from_values(PredictorConfig, values))
    assert (card.id, card.n_in, card.n_out, card.frame_period) == ('optical_flow', 4, 6, 0.2)
    assert (card.width, card.height, card.channels, card.latent_shape) == (80, 64, 3, [])
    with pytest.raises(ModelCardError, match='no model card'):   # a model backend does read it
        open_card(from_values(PredictorConfig, {'model': str(tmp_path / 'missing.json')}))


@pytest.mark.parametrize('values, match', [
    ({'backend': 'tensorrt'}, 'not one of'), ({'threads': 0}, 'below the minimum'),
    ({'reliability': 'sometimes'}, 'not one of'), ({'model': '  '}, 'blank path'),
    ({'model_free.n_in': 1}, 'below the minimum'),   # optical flow needs two frames
])
def test_bad_values_are_refused_with_the_reason(values, match):
    with pytest.raises(ConfigError, match=match):
        from_values(PredictorConfig, values)


def test_an_explicit_model_path_is_taken_as_given(tmp_path):
    assert resolve_model_path(str(tmp_path / 'card.json')) == tmp_path / 'card.json'


def test_default_model_prefers_the_share_dir_then_the_repository(tmp_path):
    share, repo = tmp_path / 'share', tmp_path / 'repo'
    source = repo / 'src' / 'prom_predictor' / 'prom_predictor' / 'config.py'
    source.parent.mkdir(parents=True)
    (repo / DEFAULT_MODEL).parent.mkdir(parents=True)
    (repo / DEFAULT_MODEL).write_text('{}')
    assert resolve_model_path('', share_dir=share, search_from=source) == repo / DEFAULT_MODEL
    (share / DEFAULT_MODEL).parent.mkdir(parents=True)
    (share / DEFAULT_MODEL).write_text('{}')
    assert resolve_model_path('', share_dir=share, search_from=source) == share / DEFAULT_MODEL


def test_no_shipped_model_is_a_clear_error(tmp_path):
    with pytest.raises(ModelCardError, match='no shipped model found.*model:=<path to card.json>'):
        resolve_model_path('', share_dir=tmp_path / 'share', search_from=tmp_path / 'a' / 'b.py')
