"""Evaluation finds the mover where it is, and scores every horizon of every predictor."""
from __future__ import annotations

import json

import numpy as np
import pytest
import torch
from prom_predictor.evaluate import accuracy_gate, foreground_position, main, position_error


def _frame_with_square(u0, v0, size=32, side=4):
    bg = np.full((1, size, size), 0.2, np.float32)
    frame = bg.copy()
    frame[0, v0:v0 + side, u0:u0 + side] = 0.9
    return frame, bg


def test_foreground_centroid_is_the_square_centre():
    frame, bg = _frame_with_square(10, 5)
    np.testing.assert_allclose(foreground_position(frame, bg), [11.5, 6.5])
    assert np.isnan(foreground_position(bg, bg)).all()  # nothing moved: no position, not (0, 0)


def test_position_error_is_the_displacement():
    a, bg = _frame_with_square(10, 5)
    b, _ = _frame_with_square(13, 9)
    dist, found = position_error(b[None], a[None], bg)
    np.testing.assert_allclose(dist, [5.0])
    assert found.all()


def test_evaluate_writes_tables_plots_and_json(tmp_path):
    out = tmp_path / 'res' / 'syn'
    assert main(['--synthetic', '8', '--test-step', '3', '--threads', '1', '--out', str(out)]) == 0
    result = json.loads(out.with_suffix('.json').read_text())
    copy_last = result['models']['copy_last']
    assert len(copy_last['ssim']) == len(copy_last['psnr']) == len(copy_last['position_error_px']) == 10
    # The square keeps moving: copying the last frame gets worse with the horizon.
    assert copy_last['mse'][-1] > copy_last['mse'][0] and copy_last['position_error_px'][-1] > 2.0
    assert result['estimator_vs_manifest_px']['median'] < 1.0  # the estimator finds the drawn square
    assert '| copy_last |' in out.with_suffix('.md').read_text()
    for suffix in ('ssim', 'psnr', 'position', 'filmstrip'):
        assert (tmp_path / 'res' / f'syn_{suffix}.png').stat().st_size > 1000


REFERENCE = {'ssim': [0.980, 0.970, 0.960], 'psnr': [33.0, 32.0, None]}


@pytest.mark.parametrize('ssim, psnr, passed, worst', [
    ([0.9785, 0.9718, 0.960], [32.75, 32.29, None], True, (0.0018, 0.29)),   # inside at every horizon
    ([0.980, 0.9679, 0.960], [33.0, 32.0, None], False, (-0.0021, 0.0)),     # SSIM 0.0021 off at one horizon
    ([0.980, 0.970, 0.960], [32.69, 32.0, None], False, (0.0, -0.31)),        # PSNR 0.31 dB off at one horizon
    ([0.983, 0.970, 0.960], [33.0, 32.0, None], False, (0.003, 0.0)),         # better by more: not the same
])
def test_the_accuracy_gate_holds_every_horizon_to_the_bound(ssim, psnr, passed, worst):
    verdict = accuracy_gate(REFERENCE, {'ssim': ssim, 'psnr': psnr})
    assert verdict['passed'] is passed
    assert (verdict['worst_ssim_delta'], verdict['worst_psnr_delta_db']) == pytest.approx(worst)
    assert len(verdict['ssim_delta']) == 3 and verdict['psnr_delta_db'][2] == 0.0  # no PSNR on either side


def test_a_horizon_scored_on_one_side_only_fails_the_gate():
    verdict = accuracy_gate(REFERENCE, {'ssim': REFERENCE['ssim'], 'psnr': [33.0, 32.0, 40.0]})
    assert not verdict['passed'] and verdict['psnr_delta_db'][2] is None


def test_a_motion_conditioned_model_is_scored_with_the_windows_motion(tmp_path):
    from prom_predictor.train import main as train
    run = tmp_path / 'run'
    assert train(['--synthetic', '8', '--size', '32', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25',
                  '--batch', '4', '--threads', '1', '--steps', '1', '--motion', '--out', str(run)]) == 0
    out = tmp_path / 'res'
    assert main(['--synthetic', '8', '--test-step', '3', '--threads', '1', '--model', f'moving={run}/checkpoint.pt',
                 '--out', str(out)]) == 0
    scored = json.loads(out.with_suffix('.json').read_text())['models']['moving']
    assert len(scored['ssim']) == 2 and all(np.isfinite(scored['mse']))


def test_validation_and_test_parts_are_scored_apart_with_every_baseline_beside_the_model(tmp_path):
    from prom_predictor.train import main as train
    run = tmp_path / 'run'
    assert train(['--synthetic', '8', '--size', '32', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25',
                  '--batch', '4', '--threads', '1', '--steps', '1', '--test-fraction', '0.5', '--out', str(run)]) == 0
    results = {}
    for part in ('val', 'test'):
        out = tmp_path / part
        # the split (kind, seed, fractions) is the model's own, read from its run folder
        assert main(['--synthetic', '8', '--threads', '1', '--model', f'prom_net={run}', '--part', part,
                     '--out', str(out)]) == 0
        results[part] = json.loads(out.with_suffix('.json').read_text())
        assert set(results[part]['models']) == {'prom_net', 'copy_last', 'optical_flow'}
        table = out.with_suffix('.md').read_text()
        for name in ('prom_net', 'copy_last', 'optical_flow'):   # a row per predictor in every metric's table
            assert table.count(f'| {name} |') == 4
        assert ('validation windows' in table) == (part == 'val')
    val, test = results['val'], results['test']
    assert val['part'] == 'val' and test['part'] == 'test' and val['split'] == test['split'] == 'trajectory'
    bases = [{name.split('[')[0] for name in r['videos']} for r in (val, test)]
    assert not bases[0] & bases[1]   # no video of the validation part is in the test part
    state = torch.load(run / 'checkpoint.pt', weights_only=True)
    assert val['n_windows'] == state['val_windows']   # exactly the windows training validated on
    assert val['data']['test_fraction'] == test['data']['test_fraction'] == 0.5   # the model's own split
    other = tmp_path / 'other'   # other data than the model's: its split settings do not apply
    assert main(['--synthetic', '12', '--threads', '1', '--model', f'prom_net={run}', '--out', str(other)]) == 0
    assert json.loads(other.with_suffix('.json').read_text())['data']['test_fraction'] == 0.25


def test_on_a_moving_camera_the_background_of_each_predicted_frame_is_the_floor_seen_from_its_planned_pose():
    from prom_common.camera import CameraModel
    from prom_common.floor_warp import future_poses
    from prom_predictor.evaluate import moving_backgrounds
    from prom_testing.footage import floor_view

    camera = CameraModel.from_fov(64, 48, 100.0, position=(0.0, 0.0, 0.3), pitch=0.1396)
    n_in, n_out, dt = 6, 4, 0.1
    motion = np.tile([0.3, 0.4], (n_in + n_out, 1))                       # driving forward and turning left
    poses = np.vstack([np.zeros((1, 3)), future_poses(motion[:-1], dt)])   # each frame's pose
    views = np.stack([floor_view(camera, tuple(p)) for p in poses]).astype(np.float32)[:, None] / 255.0
    bg = moving_backgrounds(views[None, :n_in], motion[None], camera, dt, n_out)[0]     # (n_out, 1, H, W)
    floor = slice(int(camera.horizon_row()) + 8, 48)                       # rows well below the horizon
    error = np.abs(bg - views[n_in:])[:, 0, floor, 4:-4]
    still = np.abs(np.median(views[:n_in], axis=0) - views[n_in:])[:, 0, floor, 4:-4]
    assert np.median(error) < 0.01 and np.median(error) < 0.2 * np.median(still)
    # a crosser in the true frame is found there, against that background (on the rows where the test texture is
    # not finer than a pixel: near the horizon it aliases)
    frame = views[n_in + 2].copy()
    frame[0, 34:40, 20:26] = 1.0
    found = foreground_position(frame[:, floor], bg[2][:, floor])
    assert np.linalg.norm(found - [22.5, 36.5 - floor.start]) < 1.0


def _write_clip(path, moving, n=120, size=32):
    import cv2
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*'FFV1'), 10, (size, size))
    for t in range(n):
        frame = np.full((size, size, 3), 50, np.uint8)
        u = 2 + (t % 24 if moving else 10)
        frame[12:18, u:u + 6] = 230
        writer.write(frame)
    writer.release()


def test_arm_footage_is_scored_in_each_environment_apart(tmp_path):
    # two environments in the ARM layout: in one the square moves, in the other it stands
    for k in range(4):
        _write_clip(tmp_path / 'data' / 'lab' / 'straight' / f'v{k}.avi', moving=True)
        _write_clip(tmp_path / 'data' / 'yard' / 'straight' / f'v{k}.avi', moving=False)
    out = tmp_path / 'res' / 'arm'
    assert main(['--data', str(tmp_path / 'data'), '--split', 'time', '--test-step', '5', '--threads', '1',
                 '--out', str(out)]) == 0
    result = json.loads(out.with_suffix('.json').read_text())
    envs = result['by_environment']
    assert set(envs) == {'lab', 'yard'}
    assert sum(e['n_windows'] for e in envs.values()) == result['n_windows']
    still, moving = envs['yard']['models']['copy_last'], envs['lab']['models']['copy_last']
    assert min(still['ssim']) > 0.99 > moving['ssim'][-1]   # copy-last is right where nothing moves, only there
    table = out.with_suffix('.md').read_text()
    assert '**SSIM ↑ per environment**' in table and '| yard | optical_flow |' in table
    assert (tmp_path / 'res' / 'arm_environments.png').stat().st_size > 1000
