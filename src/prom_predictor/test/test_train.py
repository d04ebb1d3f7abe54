"""Training checkpoints atomically, resumes exactly where it stopped, stops cleanly on SIGTERM, and runs under DDP."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
from prom_predictor.train import main

TINY = ['--synthetic', '8', '--size', '32', '--n-in', '3', '--n-out', '2', '--width-mult', '0.25', '--batch', '4',
        '--threads', '1', '--log-every', '1']


def _state(run):
    return torch.load(run / 'checkpoint.pt', weights_only=True)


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
    assert len(b['commands']) == 2 and (split / 'metrics.csv').read_text().count('\n') == 7  # header + 6 steps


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
    assert steps_logged == [str(s) for s in range(1, 9)], 'each step logged once'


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
