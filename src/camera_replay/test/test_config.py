from __future__ import annotations

import pytest
from camera_replay.config import ReplayConfig
from prom_common.errors import ConfigError
from prom_common.params import from_values, param_fields


def test_defaults_play_at_the_sources_own_rate_and_ros_sees_every_field():
    config = from_values(ReplayConfig, {'source': 'clip.avi'})
    assert config.fps_override is None and config.rate == 1.0 and config.qos_reliability == 'reliable'
    assert {f.name for f in param_fields(ReplayConfig)} >= {'source', 'rate', 'fps', 'loop', 'start_offset',
                                                          'publish_clock', 'encoding', 'frame_id', 'qos_depth'}


@pytest.mark.parametrize(('values', 'message'), [
    ({'source': ''}, "'source' is empty"),
    ({'rate': -1.0}, "'rate'.*below the minimum"),
    ({'rate': 0.0}, "'rate'.*below the minimum"),
    ({'fps': 0.0}, "'fps': 0 is not a frame rate"),
    ({'fps': -5.0}, "'fps': -5 is not a frame rate"),
    ({'start_offset': -1.0}, "'start_offset'.*below the minimum"),
    ({'encoding': 'yuv422'}, "'encoding'.*not one of"),
    ({'qos_depth': 0}, "'qos_depth'.*below the minimum"),
    ({'height': 10}, "'height' is set without 'width'"),
    ({'camera_k': [1.0, 2.0]}, "'camera_k' has 2 numbers"),
])
def test_nonsense_parameters_are_rejected_with_the_reason(values, message):
    with pytest.raises(ConfigError, match=message):
        from_values(ReplayConfig, {'source': 'clip.avi', **values})
