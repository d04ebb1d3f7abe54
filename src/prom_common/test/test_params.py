"""The one configuration path: dataclass → ROS parameters, with validation a user can see."""
from __future__ import annotations

from dataclasses import dataclass, field

import pytest
import rclpy
from prom_common.errors import ConfigError
from prom_common.params import bind_parameters, from_values, markdown_table, param
from rcl_interfaces.msg import SetParametersResult
from rclpy.parameter import Parameter


@dataclass
class ReplaySettings:
    source: str = field(default='', metadata=param('What to play', read_only=True))
    rate: float = field(default=1.0, metadata=param('Speed multiplier', min=0.01, max=100.0))
    depth: int = field(default=10, metadata=param('Queue depth', min=1, max=1000))
    loop: bool = field(default=False, metadata=param('Start again at the end'))
    encoding: str = field(default='passthrough', metadata=param('Output encoding', choices=('passthrough', 'mono8')))
    size: list[int] = field(default_factory=list, metadata=param('Resize to [width, height]; empty keeps it'))
    gains: list[float] = field(default_factory=lambda: [1.0, 0.5], metadata=param('Gains', min=0.0))

    def validate(self) -> None:
        if self.size and len(self.size) != 2:
            raise ValueError(f'size must be [width, height] or empty, got {self.size}')


@dataclass
class Smoothing:
    enabled: bool = field(default=True, metadata=param('Smooth the output'))
    window: int = field(default=3, metadata=param('Frames averaged', min=1, max=50))

    def validate(self) -> None:
        if self.window % 2 == 0:
            raise ValueError(f'smoothing.window: {self.window} is even; use an odd number')


@dataclass
class Pipeline:
    rate: float = field(default=1.0, metadata=param('Speed multiplier', min=0.01, max=100.0))
    smoothing: Smoothing = field(default_factory=lambda: Smoothing(window=5))   # a group: smoothing.*
    gain: float = field(default=1.0, metadata=param('Output gain', min=0.0))


def test_a_group_is_named_group_dot_field_in_place_with_its_default_from_the_enclosing_field():
    from prom_common.params import param_fields
    assert [(f.name, f.default) for f in param_fields(Pipeline)] == [
        ('rate', 1.0), ('smoothing.enabled', True), ('smoothing.window', 5), ('gain', 1.0)]
    cfg = from_values(Pipeline, {'smoothing.window': 7})
    assert cfg.smoothing == Smoothing(window=7) and Pipeline().smoothing.window == 5, 'copied, not changed'
    assert from_values(Pipeline, {'smoothing': {'enabled': False}}).smoothing == Smoothing(False, 5), 'as YAML nests'
    with pytest.raises(ConfigError, match="'smoothing.window'.*above the maximum"):
        from_values(Pipeline, {'smoothing.window': 51})
    with pytest.raises(ConfigError, match='smoothing.window: 4 is even'):
        from_values(Pipeline, {'smoothing.window': 4})
    with pytest.raises(ConfigError, match='unknown parameter.*smoothing.size'):
        from_values(Pipeline, {'smoothing': {'size': 2}})
    assert '| `smoothing.window` | int | `5` | 1 … 50 | Frames averaged |' in markdown_table(Pipeline)


def test_from_values_applies_and_checks_ranges_choices_and_cross_field_rules():
    cfg = from_values(ReplaySettings, {'rate': 2, 'size': [64, 48]})
    assert cfg.rate == 2.0 and isinstance(cfg.rate, float) and cfg.size == [64, 48]
    with pytest.raises(ConfigError, match="'rate'.*below the minimum"):
        from_values(ReplaySettings, {'rate': -1.0})
    with pytest.raises(ConfigError, match="'encoding'.*not one of"):
        from_values(ReplaySettings, {'encoding': 'yuv'})
    with pytest.raises(ConfigError, match='size must be'):
        from_values(ReplaySettings, {'size': [1, 2, 3]})
    with pytest.raises(ConfigError, match="'depth'.*not a int"):
        from_values(ReplaySettings, {'depth': 'ten'})
    with pytest.raises(ConfigError, match='unknown parameter.*speed'):
        from_values(ReplaySettings, {'speed': 2.0})
    with pytest.raises(ConfigError, match="'gains'.*below"):
        from_values(ReplaySettings, {'gains': [1.0, -0.1]})


def test_markdown_table_lists_every_field_with_default_and_range():
    table = markdown_table(ReplaySettings)
    assert '| `rate` | float | `1.0` | 0.01 … 100.0 | Speed multiplier |' in table
    assert 'read-only at run time' in table.split('`source`')[1].splitlines()[0]
    assert len(table.splitlines()) == 2 + 7


@pytest.fixture
def ros():
    rclpy.init()
    yield
    rclpy.try_shutdown()


def test_binding_reads_overrides_and_rejects_bad_values_at_start(ros):
    node = rclpy.create_node('bound', parameter_overrides=[Parameter('rate', value=3), Parameter('loop', value=True)])
    binding = bind_parameters(node, ReplaySettings)
    assert binding.config.rate == 3.0 and binding.config.loop is True
    d = node.describe_parameter('rate')
    assert d.description == 'Speed multiplier' and d.floating_point_range[0].to_value == 100.0
    node.destroy_node()
    bad = rclpy.create_node('bad', parameter_overrides=[Parameter('encoding', value='yuv')])
    with pytest.raises(ConfigError, match='not one of'):
        bind_parameters(bad, ReplaySettings)
    bad.destroy_node()


def test_runtime_set_takes_effect_or_is_rejected_with_a_reason(ros):
    node = rclpy.create_node('live')
    changes = []
    binding = bind_parameters(node, ReplaySettings, on_change=lambda cfg, names: changes.append((cfg, names)))
    ok = node.set_parameters([Parameter('rate', value=2.5)])[0]
    assert ok.successful and binding.config.rate == 2.5
    assert changes[-1][1] == {'rate'} and changes[-1][0].rate == 2.5
    rejected = node.set_parameters([Parameter('encoding', value='yuv')])[0]
    assert not rejected.successful and 'not one of' in rejected.reason
    assert binding.config.encoding == 'passthrough' and len(changes) == 1
    cross = node.set_parameters([Parameter('size', value=[1, 2, 3])])[0]
    assert not cross.successful and 'size must be' in cross.reason
    frozen = node.set_parameters([Parameter('source', value='/other')])[0]
    assert not frozen.successful and binding.config.source == ''
    node.destroy_node()


def test_a_group_binds_as_dotted_ros_parameters_from_a_yaml_file_and_at_run_time(ros, tmp_path):
    params = tmp_path / 'grouped.yaml'
    params.write_text('grouped:\n  ros__parameters:\n    smoothing:\n      window: 9\n')
    node = rclpy.create_node('grouped', cli_args=['--ros-args', '--params-file', str(params)])
    binding = bind_parameters(node, Pipeline)
    assert binding.config.smoothing.window == 9
    assert node.describe_parameter('smoothing.window').integer_range[0].to_value == 50
    assert node.set_parameters([Parameter('smoothing.enabled', value=False)])[0].successful
    assert binding.config.smoothing == Smoothing(False, 9)
    rejected = node.set_parameters([Parameter('smoothing.window', value=8)])[0]
    assert not rejected.successful and 'is even' in rejected.reason and binding.config.smoothing.window == 9
    node.destroy_node()


def test_every_refused_change_is_counted_once_with_the_nodes_own_rules_too(ros):
    """What a node reports as parameters_rejected: refusals by the binding, by rclpy's checks, and by a rule of the
    node's own (here: no loop at a rate above 10) that calls `refused()`."""
    node = rclpy.create_node('counted')
    binding = bind_parameters(node, ReplaySettings)

    def own_rule(params):
        values = {p.name: p.value for p in params}
        if values.get('loop') and binding.config.rate > 10.0 or values.get('encoding') == 'yuv':
            binding.refused()
            return SetParametersResult(successful=False, reason='not with this rate')
        return SetParametersResult(successful=True)
    node.add_on_set_parameters_callback(own_rule)
    assert node.set_parameters([Parameter('rate', value=20.0)])[0].successful
    assert binding.rejected == 0
    assert not node.set_parameters([Parameter('loop', value=True)])[0].successful        # the node's rule
    assert not node.set_parameters([Parameter('encoding', value='yuv')])[0].successful   # both: counted once
    assert not node.set_parameters([Parameter('depth', value=0)])[0].successful          # out of range
    assert not node.set_parameters([Parameter('source', value='/other')])[0].successful  # read-only
    assert binding.rejected == 4
    node.destroy_node()
