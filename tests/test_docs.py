"""The documented parameters are the real ones: README/docs tables match the config dataclasses, and every
ros2_ws/config YAML file sets only parameters that exist, with values the node accepts."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
import yaml
from prom_common.params import from_values

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'scripts'))
import param_tables  # noqa: E402


def _node_configs() -> dict[str, type]:
    found = {}
    for doc in param_tables.documents():
        if doc.exists():
            for m in param_tables.markers(doc.read_text()):
                found[m[2]] = param_tables.config_class(m[3], m[4])
    return found


def test_parameter_tables_are_generated_from_the_dataclasses():
    assert param_tables.main([]) == 0, 'run scripts/param_tables.py --write'


@pytest.mark.parametrize('yaml_file', sorted((ROOT / 'ros2_ws' / 'config').glob('*.yaml')), ids=lambda p: p.name)
def test_config_yaml_sets_known_parameters_to_valid_values(yaml_file):
    configs = _node_configs()
    doc = yaml.safe_load(yaml_file.read_text())
    for node_name, section in doc.items():
        assert node_name.lstrip('/') in configs, f'{yaml_file.name}: no documented config for node {node_name}'
        values = dict(section['ros__parameters'])
        values.pop('use_sim_time', None)
        # each value of the right type and in range; cross-field rules are left out because a file may leave a
        # required value to the command line (camera_replay's `source`)
        from_values(configs[node_name.lstrip('/')], values, cross_field=False)
