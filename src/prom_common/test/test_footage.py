"""The footage reader's manifest contract: both versions are read, anything else is one clear error."""
from __future__ import annotations

import json

import pytest
from prom_common.errors import DatasetLayoutError
from prom_common.footage import MANIFEST_FORMATS, ego_relative, read_manifest


@pytest.mark.parametrize('version', MANIFEST_FORMATS)
def test_both_manifest_versions_are_read(tmp_path, version):
    (tmp_path / 'manifest.json').write_text(json.dumps({'format': version, 'videos': [{'path': 'a/b/c.avi'}]}))
    assert list(read_manifest(tmp_path)) == ['a/b/c.avi']


def test_an_unknown_manifest_version_is_refused_naming_the_ones_read(tmp_path):
    (tmp_path / 'manifest.json').write_text(json.dumps({'format': 'prom-arm-manifest/3', 'videos': []}))
    with pytest.raises(DatasetLayoutError, match='prom-arm-manifest/3.*prom-arm-manifest/1, prom-arm-manifest/2'):
        read_manifest(tmp_path)


def test_a_crosser_is_seen_from_where_the_ego_was():
    ego = [[0.0, 1.0, 2.0, 1.5707963, 0, 0, 0, 0, 0, 0, 0]]                 # at (1, 2), facing +y
    (t, x, y, yaw), = ego_relative(ego, [[0.0, 1.0, 3.0, 0.0]])              # 1 m further along +y
    assert (t, round(x, 6), round(y, 6), round(yaw, 6)) == (0.0, 1.0, 0.0, round(-1.5707963, 6))
