"""Fig. 5: per-frame PSNR between videos of two environments."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from prom_common.errors import DatasetLayoutError
from prom_sim.generate import generate
from prom_sim.presets import preset_specs
from prom_sim.psnr_plot import main_cli, psnr_per_frame

ENVS = ('atrium_day', 'pavement', 'airstrip')


@pytest.fixture(scope='module')
def tiny_arm(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The same trajectory (straight, near, video 0) in three ARM environments, 1 s at 10 fps."""
    specs = [s for s in preset_specs('arm', seed=0, fps=10.0, size=(64, 48), max_duration=1.0)
             if s.path.endswith('straight_near_0.avi') and s.environment in ENVS]
    out = tmp_path_factory.mktemp('arm')
    generate(specs, out, 'arm', 0, progress=False)
    return out


def test_psnr_of_identical_frames_is_infinite_and_drops_with_noise():
    a = np.full((3, 1, 8, 8), 100, np.uint8)
    b = a.copy()
    b[1] += 10
    b[2] += 40
    values = psnr_per_frame(a, b)
    assert np.isinf(values[0]) and values[1] == pytest.approx(10 * np.log10(255 ** 2 / 100)) and values[2] < values[1]


def test_dataset_mode_plots_every_pair_of_two_environments(tiny_arm, tmp_path, capsys):
    out = tmp_path / 'fig5.png'
    assert main_cli(['--dataset', str(tiny_arm), '--environments', 'atrium_day', 'airstrip', '--out', str(out)]) == 0
    assert out.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    report = json.loads(out.with_suffix('.json').read_text())
    (pair,) = report['pairs']
    assert pair['frames'] == 11 and 5.0 < pair['mean_psnr_db'] < 30.0  # different places look different
    assert 'mean PSNR' in capsys.readouterr().out
    many = tmp_path / 'many.png'
    assert main_cli(['--dataset', str(tiny_arm), '--environments', *ENVS, '--out', str(many)]) == 0
    assert len(json.loads(many.with_suffix('.json').read_text())['pairs']) == 2  # the first vs each other one


def test_two_video_mode(tiny_arm, tmp_path):
    a = tiny_arm / 'atrium_day' / 'straight' / 'straight_near_0.avi'
    b = tiny_arm / 'pavement' / 'straight' / 'straight_near_0.avi'
    assert main_cli([str(a), str(b), '--out', str(tmp_path / 'f.png'), '--size', '32x24']) == 0
    assert json.loads((tmp_path / 'f.json').read_text())['size'] == [32, 24]


def test_environments_without_common_videos_are_a_clear_error(tiny_arm, tmp_path):
    with pytest.raises(DatasetLayoutError, match='share a <trajectory_type>/<name>'):
        main_cli(['--dataset', str(tiny_arm), '--environments', 'atrium_day', 'moon', '--out', str(tmp_path / 'x.png')])
