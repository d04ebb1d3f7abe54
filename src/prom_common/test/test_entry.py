"""A node executable written by prom_common.entry_scripts: stopped while it starts, it exits 0 at once; otherwise it
runs its program, with site-packages, and keeps its exit code."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from prom_common.entry_scripts import MARK, NodeScriptWriter
from prom_common.signals import held

pytestmark = pytest.mark.filterwarnings('ignore:pkg_resources is deprecated')   # setuptools' easy_install
BLOCKING_ENV = '/usr/bin/env -S --block-signal=INT,TERM'
STOPS = 1 << (signal.SIGINT - 1) | 1 << (signal.SIGTERM - 1)   # in /proc/<pid>/status SigBlk

PROGRAM = '''\
import sys
import time

print('importing', flush=True)
time.sleep(float(sys.argv[1]))   # the heavy imports of a node: rclpy, numpy, onnxruntime


def main():
    import yaml  # noqa: F401 - from site-packages, which the executable adds itself

    print('ran', flush=True)
    return 3
'''


class _Dist:
    def as_requirement(self) -> str:
        return 'demo'

    def get_entry_map(self, group: str) -> dict[str, SimpleNamespace]:
        if group != 'console_scripts':
            return {}
        return {name: SimpleNamespace(module_name='demo_program', attrs=('main',)) for name in ('node', 'tool')}


class _Writer(NodeScriptWriter):
    names = frozenset({'node'})


@pytest.fixture
def scripts(tmp_path: Path) -> dict[str, Path]:
    (tmp_path / 'demo_program.py').write_text(PROGRAM)
    out = {}
    for name, text in _Writer.get_args(_Dist()):
        out[name] = tmp_path / name
        out[name].write_text(text)
        out[name].chmod(0o755)
    return out


def _start(script: Path, import_time: float) -> subprocess.Popen[str]:
    env = {**os.environ, 'PYTHONPATH': os.pathsep.join([str(script.parent), os.environ.get('PYTHONPATH', '')])}
    return subprocess.Popen([str(script), str(import_time)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)


def test_only_the_named_scripts_start_in_prom_common_entry_with_no_site(scripts):
    node, tool = scripts['node'].read_text(), scripts['tool'].read_text()
    assert node.splitlines()[0] in (f'#!{sys.executable} -S', f'#!{BLOCKING_ENV} {sys.executable} -S')
    assert node.splitlines()[1].startswith(MARK) and "entry.run('demo_program', 'main')" in node
    assert MARK not in tool and not tool.splitlines()[0].endswith('-S')


def test_the_program_runs_with_site_packages_and_keeps_its_exit_code(scripts):
    proc = _start(scripts['node'], 0.0)
    out, err = proc.communicate(timeout=30)
    assert (proc.returncode, out, err) == (3, 'importing\nran\n', '')


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_a_stop_while_the_program_imports_exits_0_at_once(scripts, sig):
    proc = _start(scripts['node'], 30.0)
    assert proc.stdout is not None and proc.stdout.readline() == 'importing\n'
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=5)
    assert (proc.returncode, out, err) == (0, '', '')


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_started_with_the_signals_held_a_node_stopped_at_once_exits_0(scripts, sig):
    """What the stack runner does: the signal waits until the executable's handler is in place, so a stop even
    in the interpreter's own start-up is clean."""
    with held():
        proc = _start(scripts['node'], 30.0)
        proc.send_signal(sig)
    out, err = proc.communicate(timeout=10)
    assert (proc.returncode, err) == (0, '') and out in ('', 'importing\n')


def _blocked_in_start_up(proc: subprocess.Popen[str]) -> bool | None:
    """True while the process has SIGINT and SIGTERM blocked; False once it runs Python without them blocked
    (prom_common.entry has its handlers); None before that (still forking or in env)."""
    status = Path(f'/proc/{proc.pid}/status').read_text()
    blocked = int(status.split('SigBlk:')[1].split()[0], 16)
    if blocked & STOPS == STOPS:
        return True
    python = Path(f'/proc/{proc.pid}/cmdline').read_bytes().split(b'\0')[:2] == [sys.executable.encode(), b'-S']
    return False if python else None


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_stopped_in_the_interpreters_start_up_a_node_exits_0_where_env_blocks_the_signals(scripts, sig):
    """env holds the signals back through the interpreter's start-up: only env's own start is left open."""
    if not scripts['node'].read_text().startswith(f'#!{BLOCKING_ENV}'):
        pytest.skip("this machine's env cannot start a program with signals blocked (GNU coreutils < 8.31)")
    for _ in range(20):   # catch one in its start-up (it lasts ~10 ms)
        proc = _start(scripts['node'], 30.0)
        while (state := _blocked_in_start_up(proc)) is None:
            pass
        if state:
            proc.send_signal(sig)
            out, err = proc.communicate(timeout=10)
            assert (proc.returncode, err) == (0, '') and out in ('', 'importing\n')
            return
        proc.kill()
        proc.communicate()
    pytest.fail('never caught the interpreter in its start-up')
