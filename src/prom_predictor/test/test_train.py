"""Training checkpoints atomically, resumes exactly where it stopped, stops cleanly on SIGTERM, and runs under DDP."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
from prom_predictor.train import build_parser, card_config, main, objective
from prom_testing.footage import merge_bags, scene, write_bag

TINY = ['--synthetic', '8', '--size', '32', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25', '--batch', '4',
        '--threads', '1', '--log-every', '1']


def _state(run):
    return torch.load(run / 'checkpoint.pt', weights_only=True)


def test_the_mover_weight_counts_errors_where_the_scene_moved_more_and_zero_is_plain_mse():
    target = torch.zeros(2, 3, 1, 4, 4)
    target[0, :, :, 1, 1] = 1.0                      # window 0: one pixel moved away from the base
    base = torch.zeros(2, 1, 1, 4, 4)                # doing nothing: the last frame, all black
    pred = torch.full_like(target, 0.1)              # the same error of 0.1 everywhere, window 0's pixel 0.9
    plain = objective(pred, target, base)
    torch.testing.assert_close(plain, (pred - target).square().flatten(1).mean(1))
    weighted = objective(pred, target, base, mover_weight=4.0)
    torch.testing.assert_close(weighted[1], plain[1])   # nothing moved: the MSE
    moved_error = 3 * 0.9 ** 2                          # the moved pixel in each of the 3 frames
    torch.testing.assert_close(weighted[0], plain[0] + 4.0 * moved_error / target[0].numel())


def test_base_relative_weighs_each_frame_by_how_far_doing_nothing_is_from_it():
    target = torch.zeros(1, 2, 1, 4, 4)
    target[0, 1] = 0.5                              # frame 1: the scene changed; frame 0: as the base
    base = torch.zeros(1, 1, 1, 4, 4)
    pred = torch.full_like(target, 0.1)             # MSE 0.01 on frame 0, 0.16 on frame 1
    eps = 0.01
    relative = objective(pred, target, base, base_relative=eps)
    # frame 0: the base is exact (weight 1); frame 1: the base's MSE is 0.25 (weight 0.01 / 0.26)
    torch.testing.assert_close(relative, torch.tensor([(0.4 ** 2 * eps / (eps + 0.25) + 0.01) / 2]))
    assert relative < objective(pred, target, base)   # the far frame, which doing nothing gets wrong, counts less


def test_resume_gives_the_same_weights_as_an_uninterrupted_run(tmp_path):
    straight, split = tmp_path / 'straight', tmp_path / 'split'
    assert main([*TINY, '--epochs', '9', '--steps', '6', '--out', str(straight)]) == 0
    assert main([*TINY, '--epochs', '9', '--steps', '3', '--out', str(split)]) == 0
    assert _state(split)['step'] == 3
    assert main([*TINY, '--epochs', '9', '--steps', '6', '--out', str(split), '--resume']) == 0
    a, b = _state(straight), _state(split)
    assert a['step'] == b['step'] == 6 and a['epoch'] == b['epoch']
    for name, tensor in a['model'].items():
        torch.testing.assert_close(tensor, b['model'][name], rtol=0, atol=0, msg=name)
    # header, step 0 (the validation loss before training), 6 steps
    assert len(b['commands']) == 2 and (split / 'metrics.csv').read_text().count('\n') == 8


def test_refuses_to_overwrite_or_to_resume_nothing(tmp_path, capsys):
    assert main([*TINY, '--steps', '1', '--out', str(tmp_path / 'run')]) == 0
    assert main([*TINY, '--steps', '1', '--out', str(tmp_path / 'run')]) == 1
    assert 'pass --resume' in capsys.readouterr().err
    assert main([*TINY, '--steps', '1', '--out', str(tmp_path / 'other'), '--resume']) == 1
    assert 'no checkpoint' in capsys.readouterr().err


def test_sigterm_checkpoints_and_exits(tmp_path):
    run = tmp_path / 'run'
    proc = subprocess.Popen([sys.executable, '-m', 'prom_predictor.train', *TINY, '--epochs', '1000',
                             '--out', str(run)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 120
        while not (run / 'metrics.csv').exists() or (run / 'metrics.csv').read_text().count('\n') < 3:
            assert proc.poll() is None and time.monotonic() < deadline, proc.stdout.read().decode()
            time.sleep(0.2)
        proc.send_signal(signal.SIGTERM)
        out = proc.communicate(timeout=60)[0].decode()
    finally:
        proc.kill()
    assert proc.returncode == 130, out
    assert 'continue with --resume' in out
    assert _state(run)['step'] >= 2


def test_ddp_two_processes_on_cpu(tmp_path):
    run = tmp_path / 'ddp'
    env = dict(os.environ, OMP_NUM_THREADS='1')
    result = subprocess.run([sys.executable, '-m', 'torch.distributed.run', '--standalone', '--nproc_per_node', '2',
                             '-m', 'prom_predictor.train', *TINY, '--steps', '2', '--out', str(run)],
                            capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    state = _state(run)
    assert state['world_size'] == 2 and state['step'] == 2 and state['batch'] == 4  # 2 per process
    assert all(torch.isfinite(t).all() for t in state['model'].values())


def _descendants(pid: int) -> list[int]:
    out = []
    for task in Path(f'/proc/{pid}/task').iterdir():
        for child in (task / 'children').read_text().split():
            out += [int(child), *_descendants(int(child))]
    return out


def _worker_of_rank(launcher: int, rank: int) -> int | None:
    for pid in _descendants(launcher):
        try:
            env = Path(f'/proc/{pid}/environ').read_bytes().split(b'\0')
        except OSError:
            continue
        if f'RANK={rank}'.encode() in env and b'prom_predictor.train' in Path(f'/proc/{pid}/cmdline').read_bytes():
            return pid
    return None


def test_ddp_a_stop_on_one_process_stops_both_at_the_same_log_step(tmp_path):
    """SIGTERM to rank 1 alone: the flag reaches rank 0 through the all_reduce at the next log step (without it,
    rank 0 would wait forever in DDP's gradient all_reduce), rank 0 checkpoints there and both exit."""
    run = tmp_path / 'ddp'
    assert TINY[-2:] == ['--log-every', '1']
    tiny = [*TINY[:-1], '2']   # a log step (and so a sync) every second step
    launcher = subprocess.Popen([sys.executable, '-m', 'torch.distributed.run', '--standalone', '--nproc_per_node',
                                 '2', '-m', 'prom_predictor.train', *tiny, '--epochs', '1000', '--out', str(run)],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                env=dict(os.environ, OMP_NUM_THREADS='1'))
    try:
        deadline = time.monotonic() + 240
        while not (run / 'metrics.csv').exists() or (run / 'metrics.csv').read_text().count('\n') < 3:
            assert launcher.poll() is None and time.monotonic() < deadline, launcher.stdout.read().decode()
            time.sleep(0.2)
        worker = _worker_of_rank(launcher.pid, 1)
        assert worker is not None
        os.kill(worker, signal.SIGTERM)
        out = launcher.communicate(timeout=120)[0].decode()
    finally:
        launcher.kill()
    assert 'continue with --resume' in out, out   # rank 0 (the one that logs) stopped too
    state = _state(run)
    assert state['world_size'] == 2 and state['step'] % 2 == 0 and state['step'] >= 4


@pytest.fixture(autouse=True)
def _keep_torch_threads():
    n = torch.get_num_threads()
    yield
    torch.set_num_threads(n)


def test_sigkill_mid_epoch_then_resume_gives_the_same_weights_as_an_uninterrupted_run(tmp_path):
    """Exactly the same (atol 0) on this CPU: the data order is (seed, epoch) and the checkpoint holds the batch."""
    straight, killed = tmp_path / 'straight', tmp_path / 'killed'
    steps = ['--epochs', '9', '--steps', '8', '--checkpoint-every', '2']
    assert main([*TINY, *steps, '--out', str(straight)]) == 0
    proc = subprocess.Popen([sys.executable, '-m', 'prom_predictor.train', *TINY, *steps, '--out', str(killed)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:   # SIGKILL as soon as a mid-run checkpoint is there: no handler runs, nothing is saved on the way out
        deadline = time.monotonic() + 120
        while not (killed / 'checkpoint.pt').exists():
            assert proc.poll() is None and time.monotonic() < deadline, 'ended before its first checkpoint'
            time.sleep(0.02)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        proc.kill()
    at = _state(killed)['step']
    assert 2 <= at < 8, f'killed at step {at}'
    assert main([*TINY, *steps, '--out', str(killed), '--resume']) == 0
    a, b = _state(straight), _state(killed)
    assert a['step'] == b['step'] == 8
    for name, tensor in a['model'].items():
        torch.testing.assert_close(tensor, b['model'][name], rtol=0, atol=0, msg=name)
    steps_logged = [line.split(',')[0] for line in (killed / 'metrics.csv').read_text().splitlines()[1:]]
    assert steps_logged == [str(s) for s in range(0, 9)], 'each step logged once (step 0: the validation loss)'


def test_a_corrupt_checkpoint_is_refused_with_one_line(tmp_path, capsys):
    run = tmp_path / 'run'
    assert main([*TINY, '--steps', '1', '--out', str(run)]) == 0
    (run / 'checkpoint.pt').write_bytes(b'not a checkpoint' * 10)
    capsys.readouterr()
    assert main([*TINY, '--steps', '2', '--out', str(run), '--resume']) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'cannot read checkpoint' in err[0], err


def test_a_motion_conditioned_model_trains_and_checkpoints_its_config(tmp_path):
    assert main([*TINY, '--motion', '--steps', '2', '--out', str(tmp_path / 'run')]) == 0
    assert _state(tmp_path / 'run')['arch']['motion'] is True


# ---- validation, best.pt, fine-tuning -----------------------------------------------------------------------------

def _val_losses(run: Path) -> dict[int, float]:
    """step -> validation loss, from metrics.csv."""
    rows = [line.split(',') for line in (run / 'metrics.csv').read_text().splitlines()]
    assert rows[0] == ['step', 'epoch', 'loss', 'lr', 'wall_s', 'val_loss']
    return {int(r[0]): float(r[5]) for r in rows[1:] if r[5]}


def _val_mse(model: torch.nn.Module, state: dict) -> float:
    """The model's mean MSE over the validation windows of the data a checkpoint records, computed afresh."""
    from prom_predictor.data import DataSpec, load_splits, make_windows

    data = state['data']
    spec = DataSpec(**{k: tuple(v) if k == 'held_out_goal' else v for k, v in data.items()
                       if k in DataSpec.__dataclass_fields__})
    windows = make_windows(load_splits(spec, synthetic=data['source']['videos']).val, spec, spec.test_step)
    x = torch.from_numpy(np.stack([windows[i] for i in range(len(windows))])).float() / 255
    with torch.no_grad():
        pred, _ = model.eval()(x[:, :spec.n_in])
    return float((pred - x[:, spec.n_in:]).square().flatten(1).mean(1).mean())


def test_best_pt_holds_the_lowest_validation_loss_and_resume_keeps_the_best_so_far(tmp_path):
    from prom_predictor.model import build_model, config_from_dict

    straight, split = tmp_path / 'straight', tmp_path / 'split'
    steps = ['--epochs', '9', '--checkpoint-every', '2', '--lr', '3e-3']
    assert main([*TINY, *steps, '--steps', '8', '--out', str(straight)]) == 0
    val = _val_losses(straight)
    assert sorted(val) == [0, 2, 4, 6, 8]   # before training, every --checkpoint-every steps, and at the end
    best = torch.load(straight / 'best.pt', weights_only=True)
    assert best['step'] == best['best_step'] == min(val, key=lambda s: val[s])
    assert best['best_val_loss'] == pytest.approx(val[best['step']], rel=1e-5)
    assert _state(straight)['best_val_loss'] == best['best_val_loss']
    model = build_model(config_from_dict(best['arch']))
    model.load_state_dict(best['model'])
    assert _val_mse(model, best) == pytest.approx(best['best_val_loss'], rel=1e-5)   # its weights give that loss

    assert main([*TINY, *steps, '--steps', '4', '--out', str(split)]) == 0
    assert main([*TINY, *steps, '--steps', '8', '--out', str(split), '--resume']) == 0
    resumed = torch.load(split / 'best.pt', weights_only=True)
    assert resumed['step'] == best['step'] and _val_losses(split) == pytest.approx(val)
    for name, tensor in best['model'].items():
        torch.testing.assert_close(tensor, resumed['model'][name], rtol=0, atol=0, msg=name)

    # A best so far that no later step beats: the resumed run must not replace best.pt with a worse one.
    state = _state(split)
    torch.save(dict(state, best_val_loss=0.0, best_step=3), split / 'checkpoint.pt')
    kept = (split / 'best.pt').read_bytes()
    assert main([*TINY, *steps, '--steps', '10', '--out', str(split), '--resume']) == 0
    assert (split / 'best.pt').read_bytes() == kept
    assert (_state(split)['best_val_loss'], _state(split)['best_step']) == (0.0, 3)


def test_no_validation_part_no_best_pt(tmp_path):
    assert main([*TINY, '--steps', '2', '--val-fraction', '0', '--out', str(tmp_path / 'run')]) == 0
    assert not (tmp_path / 'run' / 'best.pt').exists() and _state(tmp_path / 'run')['val_windows'] == 0


@pytest.fixture(scope='module')
def tiny_card(tmp_path_factory):
    """A model card exported from a short run's folder (so from its best.pt)."""
    from prom_predictor.export import export

    root = tmp_path_factory.mktemp('card')
    assert main([*TINY, '--steps', '4', '--checkpoint-every', '2', '--out', str(root / 'run')]) == 0
    export(root / 'run', root / 'tiny', 'tiny', {})
    return root / 'tiny', torch.load(root / 'run' / 'best.pt', weights_only=True)


def test_fine_tuning_starts_from_the_cards_weights_and_architecture(tiny_card, tmp_path):
    from prom_predictor.model import load_model
    from prom_predictor.model_card import load_card

    card_dir, source_best = tiny_card
    card = load_card(card_dir)
    assert card.training['checkpoint'] == 'best' and card.training['steps'] == source_best['step']
    run = tmp_path / 'fine'
    # no --size, --n-in, --n-out or --width-mult: the card's
    assert main(['--synthetic', '8', '--batch', '4', '--threads', '1', '--steps', '2', '--fine-tune', str(card_dir),
                 '--out', str(run)]) == 0
    state = _state(run)
    assert state['arch'] == card.arch and state['fine_tuned_from']['id'] == card.id
    start = _val_losses(run)[0]
    # step 0 is the card's model: its validation loss is the one its run chose it by, and computed afresh
    assert start == pytest.approx(source_best['best_val_loss'], rel=1e-5)
    assert start == pytest.approx(_val_mse(load_model(card), state), rel=1e-5)
    scratch = tmp_path / 'scratch'
    assert main([*TINY, '--steps', '1', '--out', str(scratch)]) == 0
    assert _val_losses(scratch)[0] != pytest.approx(start, rel=1e-3)   # from scratch it starts elsewhere


def test_a_flow_base_added_when_fine_tuning_keeps_the_cards_weights_and_composites_against_the_flow(tiny_card,
                                                                                                    tmp_path):
    from prom_predictor.model_card import load_card

    card_dir, source_best = tiny_card
    card = load_card(card_dir)
    assert not card.arch.get('flow_base', False)
    run = tmp_path / 'flow'
    assert main(['--synthetic', '8', '--batch', '4', '--threads', '1', '--steps', '1', '--fine-tune', str(card_dir),
                 '--flow-base', '--out', str(run)]) == 0
    state = _state(run)
    assert state['arch'] == {**card.arch, 'flow_base': True} and state['fine_tuned_from']['id'] == card.id
    # the same weights at step 0, now fed the flow's frames: another validation loss than the card's own
    assert _val_losses(run)[0] != pytest.approx(source_best['best_val_loss'], rel=1e-4)


def test_calibrating_the_mask_fits_only_its_gain_and_shift_per_horizon(tiny_card, tmp_path):
    from prom_predictor.model_card import load_card

    card_dir, source_best = tiny_card
    card = load_card(card_dir)
    run = tmp_path / 'calibrated'
    assert main(['--synthetic', '8', '--batch', '4', '--threads', '1', '--steps', '3', '--lr', '0.05',
                 '--fine-tune', str(card_dir), '--calibrate-mask', '--out', str(run)]) == 0
    state = _state(run)
    assert state['arch'] == {**card.arch, 'mask_calibration': True}
    # step 0 is the card's model exactly (the calibration starts as the identity)
    assert _val_losses(run)[0] == pytest.approx(source_best['best_val_loss'], rel=1e-5)
    weights = torch.load(run / 'checkpoint.pt', weights_only=True)['model']
    frozen = source_best['model']
    assert set(weights) - set(frozen) == {'mask_gain', 'mask_shift'}
    for name, value in frozen.items():   # every weight and batch statistic of the card, untouched
        assert torch.equal(weights[name], value), name
    n_out = card.n_out
    assert weights['mask_gain'].shape == weights['mask_shift'].shape == (n_out,)
    assert not torch.equal(weights['mask_shift'], torch.zeros(n_out))   # fitted


def test_more_flow_pairs_on_a_cards_flow_base_keep_its_weights_and_need_a_flow_base(tiny_card, tmp_path, capsys):
    from prom_predictor.model_card import load_card

    card_dir, _ = tiny_card
    card = load_card(card_dir)
    run = tmp_path / 'pairs'
    assert main(['--synthetic', '8', '--batch', '4', '--threads', '1', '--steps', '1', '--fine-tune', str(card_dir),
                 '--flow-base', '--flow-pairs', '2', '--out', str(run)]) == 0
    assert _state(run)['arch'] == {**card.arch, 'flow_base': True, 'flow_pairs': 2}
    # and back to one pair: any --flow-pairs given replaces the card's (not given, the card's stays)
    two_pairs = replace(card, arch={**card.arch, 'flow_base': True, 'flow_pairs': 2})
    args = (lambda *options: build_parser().parse_args(['--synthetic', '8', '--out', 'x', *options]))   # noqa: E731
    assert card_config(two_pairs, args('--flow-pairs', '1')).flow_pairs == 1
    assert card_config(two_pairs, args()).flow_pairs == 2
    capsys.readouterr()
    assert main(['--synthetic', '8', '--steps', '1', '--flow-pairs', '2', '--out', str(tmp_path / 'no_base')]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'flow_pairs 2: needs flow_base' in err[0], err
    # the same on a card without a flow base: one line that names the option and the card
    assert main(['--synthetic', '8', '--steps', '1', '--fine-tune', str(card_dir), '--flow-pairs', '2', '--out',
                 str(tmp_path / 'card_no_base')]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and '--flow-pairs on' in err[0] and 'needs flow_base' in err[0], err


def test_calibrating_the_mask_needs_a_card_to_calibrate(tmp_path, capsys):
    assert main(['--synthetic', '8', '--steps', '1', '--calibrate-mask', '--out', str(tmp_path / 'run')]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and '--calibrate-mask' in err[0] and '--fine-tune' in err[0], err


def test_fine_tuning_refuses_options_the_card_contradicts(tiny_card, tmp_path, capsys):
    card_dir, _ = tiny_card
    assert main(['--synthetic', '8', '--size', '64', '--rgb', '--steps', '1', '--fine-tune', str(card_dir),
                 '--out', str(tmp_path / 'run')]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and '--size 64 (the card has 32)' in err[0] and '--rgb True (the card has False)' in err[0]
    assert main(['--synthetic', '8', '--steps', '1', '--fine-tune', str(tmp_path / 'nowhere'),
                 '--out', str(tmp_path / 'run')]) == 1
    assert 'no model card at' in capsys.readouterr().err


def test_a_bag_with_two_cameras_needs_the_topic_and_trains_on_the_one_named(tmp_path, capsys):
    front = write_bag(tmp_path / 'front', scene(80, 64, 48), fps=10.0, compression='jpeg', topic='/front/image_raw')
    rear = write_bag(tmp_path / 'rear', scene(80, 64, 48, seed=1), fps=10.0, topic='/rear/image_raw')
    merge_bags(tmp_path / 'data' / 'robot', [front, rear])
    args = ['--data', str(tmp_path / 'data'), *TINY[2:], '--split', 'time', '--steps', '1']
    assert main([*args, '--out', str(tmp_path / 'run')]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and '2 image topics (/front/image_raw/compressed, /rear/image_raw)' in err[0], err
    assert '--topic' in err[0]
    # the raw name finds its compressed topic, as image_transport names it
    assert main([*args, '--topic', '/front/image_raw', '--out', str(tmp_path / 'run')]) == 0
    state = _state(tmp_path / 'run')
    assert state['step'] == 1 and state['data']['topic'] == '/front/image_raw'


@pytest.mark.parametrize('options', [['--flow-base', '--motion'], ['--flow-base', '--n-in', '1'],
                                     ['--flow-base', '--arch', 'fc_lstm']])
def test_a_flow_base_it_cannot_have_is_refused_with_one_line(options, tmp_path, capsys):
    assert main(['--synthetic', '8', '--steps', '1', *options, '--out', str(tmp_path / 'run')]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ('flow_base' in err[0] or '--flow-base' in err[0]), err
