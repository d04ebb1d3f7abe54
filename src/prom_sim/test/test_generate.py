"""The dataset generator: deterministic, ARM layout, the manifest contract, and clear errors for bad input."""
from __future__ import annotations

import hashlib
import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest
from prom_common.footage import read_frames
from prom_sim.errors import OutputError, PresetError
from prom_sim.generate import generate, main_cli, simulate
from prom_sim.presets import PAPER_GOALS, preset_specs


def _frames_hash(root: Path, names: list[str] | None = None) -> str:
    h = hashlib.sha256()
    for path in sorted(root.rglob('*.avi')):
        if names is not None and path.relative_to(root).as_posix() not in names:
            continue
        frames, _, _ = read_frames(path, (80, 60), grey=False)
        h.update(path.relative_to(root).as_posix().encode())
        h.update(frames.tobytes())
    videos = json.loads((root / 'manifest.json').read_text())['videos']
    h.update(json.dumps([v for v in videos if names is None or v['path'] in names]).encode())
    return h.hexdigest()


def test_same_seed_gives_the_same_frames_bit_for_bit(tiny_paper, tiny, tmp_path):
    again = tmp_path / 'again'
    specs = preset_specs('paper', seed=0, **tiny)[1:3]  # a different subset, order and worker count
    generate(specs, again, 'paper', 0, workers=2, progress=False)
    names = [s.path for s in specs]
    assert _frames_hash(again) == _frames_hash(tiny_paper, names)


def test_another_seed_gives_other_trajectories():
    a = preset_specs('paper', seed=0, limit=4)
    b = preset_specs('paper', seed=1, limit=4)
    assert [s.start for s in a] != [s.start for s in b]
    assert [s.gains for s in a] != [s.gains for s in b]


def test_output_is_in_arm_layout_with_a_manifest_entry_per_video(tiny_paper):
    manifest = json.loads((tiny_paper / 'manifest.json').read_text())
    assert manifest['format'] == 'prom-arm-manifest/2' and manifest['preset'] == 'paper' and manifest['seed'] == 0
    files = sorted(p.relative_to(tiny_paper).as_posix() for p in tiny_paper.rglob('*.avi'))
    assert files == [v['path'] for v in manifest['videos']]
    for entry in manifest['videos']:
        env, kind, name = entry['path'].split('/')
        assert (env, kind) == (entry['environment'], entry['trajectory_type'])
        assert tuple(entry['goal']) in PAPER_GOALS
        frames, fps, size = read_frames(tiny_paper / entry['path'], (80, 60), grey=True)
        assert len(frames) == entry['frames'] == len(entry['poses'])
        assert fps == entry['fps'] == 10.0 and size == (entry['width'], entry['height']) == (80, 60)
        cam = entry['camera']
        assert len(cam['K']) == 9 and cam['distortion_model'] == 'plumb_bob'
        assert cam['frame_id'] == 'camera_optical_frame' and cam['extrinsics']['frame'] == 'observer base_link'
        assert set(entry['pid_gains']) >= {'kp_distance', 'kp_heading'}
        times = [p[0] for p in entry['poses']]
        assert times == pytest.approx([k / 10.0 for k in range(len(times))])


def test_the_video_is_lossless(tiny_paper, tiny):
    """FFV1: what the loader decodes is exactly what was rendered."""
    manifest = json.loads((tiny_paper / 'manifest.json').read_text())
    first = preset_specs('paper', seed=0, **tiny)[0]
    rendered, _, _ = simulate(first)
    entry = next(v for v in manifest['videos'] if v['path'] == first.path)
    decoded, _, _ = read_frames(tiny_paper / entry['path'], (80, 60), grey=False)
    assert np.array_equal(decoded, np.stack(rendered).transpose(0, 3, 1, 2))


@pytest.mark.parametrize('goal_index', range(4))
def test_the_mover_reaches_its_goal_under_pid(goal_index):
    spec = preset_specs('paper', seed=5, limit=4)[goal_index]
    _, poses, reached = simulate(spec, render=False)
    x, y = poses[-1][1:3]
    assert reached and math.hypot(x - spec.goal[0], y - spec.goal[1]) < 0.08
    assert poses[-1][0] <= spec.max_duration
    travelled = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in zip(poses, poses[1:], strict=False))
    assert travelled > 0.9  # it really drove from A to B (starts are 1.0–1.6 m from the goal)


def test_paper_preset_has_twenty_videos_per_goal_and_different_gains():
    specs = preset_specs('paper', seed=0)
    assert len(specs) == 80
    for goal in PAPER_GOALS:
        mine = [s for s in specs if s.goal == goal]
        assert len(mine) == 20 and len({s.gains for s in mine}) == 20


def test_arm_preset_covers_every_cell_four_times():
    specs = preset_specs('arm', seed=0)
    cells = {(s.environment, s.trajectory_type, s.depth) for s in specs}
    assert len(specs) == 192 and len(cells) == 48
    assert len({s.path for s in specs}) == 192


def test_presets_joined_by_plus_hold_each_ones_videos_as_drawn_alone():
    union = preset_specs('arm+paper', seed=0)
    assert union == preset_specs('arm', seed=0) + preset_specs('paper', seed=0)   # the same videos: paths, gains, seeds
    assert len({s.path for s in union}) == len(union) == 272


@pytest.mark.parametrize('name', ['gazebo', 'arm+gazebo', 'arm+arm'])
def test_unknown_preset_is_a_clear_error(name):
    with pytest.raises(PresetError, match=re.escape(f"unknown or repeated preset '{name}'") + '.*arm, ego, paper'):
        preset_specs(name, seed=0)


def test_unwritable_output_is_a_clear_error(tiny, tmp_path):
    blocked = tmp_path / 'file'
    blocked.write_text('not a folder')
    with pytest.raises(OutputError, match='cannot write to output folder'):
        generate(preset_specs('paper', seed=0, **tiny)[:1], blocked / 'out', 'paper', 0, progress=False)


@pytest.mark.skipif(os.geteuid() == 0, reason='root can write anywhere')
def test_read_only_output_is_a_clear_error(tiny, tmp_path):
    ro = tmp_path / 'ro'
    ro.mkdir()
    ro.chmod(0o500)
    with pytest.raises(OutputError):
        generate(preset_specs('paper', seed=0, **tiny)[:1], ro, 'paper', 0, progress=False)


def test_command_line_prints_a_summary(tmp_path, capsys):
    assert main_cli(['--preset', 'paper', '--out', str(tmp_path), '--limit', '1', '--size', '64x48',
                     '--fps', '10', '--max-seconds', '0.5', '--quiet']) == 0
    assert 'wrote 1 videos' in capsys.readouterr().out


def test_only_selects_videos_by_path(tmp_path, capsys):
    assert main_cli(['--preset', 'arm', '--out', str(tmp_path), '--only', 'airstrip/arc/arc_near_[02]*', '--size',
                     '32x24', '--fps', '5', '--max-seconds', '0.4', '--quiet']) == 0
    assert sorted(p.name for p in tmp_path.rglob('*.avi')) == ['arc_near_0.avi', 'arc_near_2.avi']
    with pytest.raises(PresetError, match='matches --only'):
        main_cli(['--preset', 'arm', '--out', str(tmp_path), '--only', 'moon/*'])


def test_command_line_errors_are_one_line_and_exit_1(tmp_path, capsys):
    from prom_common.cli import run_cli
    assert run_cli(main_cli, ['--preset', 'gazebo', '--out', str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and "unknown or repeated preset 'gazebo'" in err
    blocked = tmp_path / 'file'
    blocked.write_text('')
    assert run_cli(main_cli, ['--preset', 'paper', '--out', str(blocked / 'x'), '--limit', '1']) == 1
    assert 'cannot write to output folder' in capsys.readouterr().err
