"""`predict` runs a card over a whole clip: every window scored against copy-last and optical flow at the model's
frame period, a labelled side-by-side video, a filmstrip and the JSON; bad input is one line and exit code 1."""
from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
from prom_predictor.filmstrip import GAP
from prom_predictor.predict import main, output_paths, resample
from prom_testing.fixture_model import write_fixture_model
from prom_testing.footage import write_bag, write_image_folder, write_video

N_IN, N_OUT, SIZE = 3, 4, 32


@pytest.fixture(scope='module')
def card(tmp_path_factory):
    """The copy-last fixture (prom_testing): a tiny card with the shipped model's I/O contract."""
    return write_fixture_model(tmp_path_factory.mktemp('model'), n_in=N_IN, n_out=N_OUT, height=SIZE, width=SIZE)


def panning(count: int, shift: int = 1) -> list[np.ndarray]:
    """BGR frames of a smooth texture moving right `shift` px a frame, 64×64 (the model sees it at 32×32)."""
    rng = np.random.default_rng(0)
    texture = cv2.GaussianBlur(rng.random((64, 64 + count * shift)).astype(np.float32), (0, 0), 3)
    texture = (texture - texture.min()) / np.ptp(texture)
    return [cv2.cvtColor((texture[:, (count - i) * shift:(count - i) * shift + 64] * 255).astype(np.uint8),
                         cv2.COLOR_GRAY2BGR) for i in range(count)]


def test_the_clip_is_resampled_to_the_models_period_as_the_node_resamples_a_camera():
    assert resample(30, 30.0, 0.1) == (list(range(0, 30, 3)), 0)     # 30 fps → every third frame
    assert resample(25, 25.0, 0.1)[0] == [0, 2, 5, 7, 10, 12, 15, 17, 20, 22]   # the nearer frame (ties: later)
    indices, held = resample(10, 5.0, 0.1)                           # slower than the model: frames repeated
    assert indices[:4] == [0, 0, 1, 1] and held == 9


def test_predict_scores_every_window_and_writes_the_video_the_filmstrip_and_the_json(card, tmp_path, capsys):
    clip = write_video(tmp_path / 'clip.avi', panning(90), fps=30)   # 3 s, lossless; 30 ticks at 0.1 s
    out = tmp_path / 'out' / 'clip'
    assert main(['--model', str(card), '--video', str(clip), '--out', str(out), '--horizon', '2', '4',
                 '--threads', '1']) == 0
    result = json.loads((tmp_path / 'out' / 'clip.json').read_text())
    assert result['footage']['fps'] == 30 and result['footage']['resampled_frames'] == 30
    assert result['windows'] == 30 - N_IN - N_OUT + 1 and result['horizons_s'] == [0.1, 0.2, 0.3, 0.4]
    model, copy, flow = (result['scores'][n] for n in ('model', 'copy_last', 'optical_flow'))
    assert model == copy, 'the fixture is copy-last: scored on the same windows, it scores the same'
    assert result['scores']['model_fallback'] == model and result['fallback_share'] == [0.0] * N_OUT   # never worse
    assert all(a > b for a, b in zip(copy['ssim'], copy['ssim'][1:], strict=False)), 'copy-last falls with horizon'
    # the texture moves 3 px a tick: flow carries it on, copy-last leaves it where it was
    assert all(f > c + 0.02 for f, c in zip(flow['ssim'], copy['ssim'], strict=True)), (flow, copy)
    assert all(f > c for f, c in zip(flow['psnr'], copy['psnr'], strict=True))
    assert result['model_beats']['optical_flow'] == [False] * N_OUT

    video = cv2.VideoCapture(str(tmp_path / 'out' / 'clip.mp4'))
    frames = []
    while (got := video.read())[0]:
        frames.append(got[1])
    assert len(frames) == result['windows'] and video.get(cv2.CAP_PROP_FPS) == pytest.approx(10.0)
    scale = 6                                                         # default: tiles of at least 192 px
    assert frames[0].shape == (2 * (18 + scale * SIZE), 3 * scale * SIZE, 3)   # a row per horizon, three tiles
    strip = cv2.imread(str(tmp_path / 'out' / 'clip_filmstrip.png'), cv2.IMREAD_UNCHANGED)
    assert strip.shape == (4 * (SIZE + GAP) - GAP, max(N_IN, N_OUT) * (SIZE + GAP) - GAP)   # in/truth/model/flow
    printed = capsys.readouterr().out
    assert '| optical_flow |' in printed and 'SSIM' in printed and str(out) + '.mp4' in printed


def test_an_image_folder_at_a_given_rate_and_an_avi_out(card, tmp_path):
    folder = write_image_folder(tmp_path / 'frames', panning(24))
    out = tmp_path / 'folder.avi'
    assert main(['--model', str(card), '--video', str(folder), '--fps', '10', '--out', str(out)]) == 0
    result = json.loads((tmp_path / 'folder.json').read_text())
    assert result['footage']['fps_from'] == 'option' and result['footage']['resampled_frames'] == 24
    assert result['outputs']['video'] == str(out) and out.stat().st_size > 0
    assert result['outputs']['video_horizons'] == [N_OUT]              # the default: the model's last horizon
    assert output_paths('runs/clip') == (out.__class__('runs/clip.mp4'), 'runs/clip')


# Changed on purpose (issue 15): --bag was answered with "cannot read rosbag2 files yet"; the footage reader reads them.
def test_a_robots_compressed_bag_is_predicted_from_its_stamps(card, tmp_path):
    bag = write_bag(tmp_path / 'bag', panning(30), fps=15.0, compression='png', topic='/front/image_raw')
    out = tmp_path / 'bag_run'
    assert main(['--model', str(card), '--bag', str(bag), '--topic', '/front/image_raw', '--out', str(out)]) == 0
    result = json.loads((tmp_path / 'bag_run.json').read_text())
    assert result['footage']['fps'] == pytest.approx(15.0) and result['footage']['fps_from'] == 'bag stamps'
    assert result['footage']['frames'] == 30 and result['footage']['resampled_frames'] == 20   # 2 s at 0.1 s
    assert result['scores']['model'] == result['scores']['copy_last']


@pytest.mark.parametrize('args, says', [
    (['--video', '{tmp}/missing.mp4'], 'does not exist'),
    (['--video', '{tmp}/short.avi'], 'needs at least 7 (0.7 s): use a longer clip'),
    (['--video', '{tmp}/short.avi', '--horizon', '5'], 'predicts 1 … 4 steps'),
    (['--bag', '{tmp}/short.avi'], 'not a rosbag2'),
    (['--video', '{tmp}/short.avi', '--model', '{tmp}'], 'no model card'),
])
def test_bad_input_is_one_line_and_exit_code_one(card, tmp_path, capsys, args, says):
    write_video(tmp_path / 'short.avi', panning(15), fps=30)          # 5 ticks: fewer than n_in + n_out
    argv = ['--model', str(card), '--out', str(tmp_path / 'o'), *[a.format(tmp=tmp_path) for a in args]]
    assert main(argv) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ': error: ' in err[0] and says in err[0], err   # run_cli's line
    assert not (tmp_path / 'o.json').exists()
