"""The node's settings: one dataclass, and the default model is found where a ROS install or this repository puts it."""
from __future__ import annotations

import pytest
from prom_common.params import from_values, param_fields
from prom_predictor.config import DEFAULT_MODEL, PredictorConfig, resolve_model_path
from prom_predictor.errors import ConfigError, ModelCardError


def test_defaults_are_valid_and_start_up_only_settings_are_read_only():
    cfg = from_values(PredictorConfig)
    assert cfg.backend == 'auto' and cfg.reliability == 'best_effort' and cfg.model == ''
    read_only = {f.name for f in param_fields(PredictorConfig) if f.spec.read_only}
    assert read_only == {'model', 'image_transport', 'reliability', 'depth'}


@pytest.mark.parametrize('values, match', [
    ({'backend': 'tensorrt'}, 'not one of'), ({'threads': 0}, 'below the minimum'),
    ({'reliability': 'sometimes'}, 'not one of'), ({'model': '  '}, 'blank path'),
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
