"""`ros2 run prom_bringup stack [name:=value ...]`: the launch file's nodes, for machines without `ros2 launch`.

Takes the launch file's arguments (source:=PATH, sim:=true, use_camera:=false, model:=CARD), starts the nodes of
prom_bringup.stack with their parameter files, prefixes each output line with the node's name, stops them all on
Ctrl-C or as soon as one exits, and exits non-zero when any of them failed.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import IO, Any

from prom_common.cli import run_cli
from prom_common.errors import ConfigError
from prom_common.signals import held

from prom_bringup.stack import ARGUMENTS, NodeSpec, nodes

STOP_TIMEOUT = 10.0   # seconds a node gets to exit after Ctrl-C before it is terminated
USAGE = ('usage: stack [name:=value ...]\n'
         + ''.join(f'  {name}:=  {a.description} (default {a.default!r})\n' for name, a in ARGUMENTS.items()))


def parse(argv: Sequence[str]) -> dict[str, str]:
    values = {}
    for arg in argv:
        name, sep, value = arg.partition(':=')
        if not sep or not name:
            raise ConfigError(f"argument {arg!r} is not name:=value (the stack takes {', '.join(ARGUMENTS)})")
        values[name] = value
    return values


def _value(value: Any) -> str:
    """A parameter value as `-p name:=value` takes it (parsed as YAML: JSON strings stay strings)."""
    return str(value).lower() if isinstance(value, bool) else json.dumps(value)


def command(spec: NodeSpec) -> list[str]:
    """What `ros2 run` would start, with the node's name, parameter file and overrides."""
    from ament_index_python.packages import get_package_prefix

    exe = Path(get_package_prefix(spec.package)) / 'lib' / spec.package / spec.executable
    cmd = [str(exe), '--ros-args', '-r', f'__node:={spec.name}', '--params-file', str(spec.params_file)]
    for name, value in spec.overrides.items():
        cmd += ['-p', f'{name}:={_value(value)}']
    for old, new in spec.remaps.items():
        cmd += ['-r', f'{old}:={new}']
    return cmd


def _pipe(prefix: str, stream: IO[str], lock: threading.Lock) -> None:
    for line in stream:
        with lock:
            sys.stdout.write(f'[{prefix}] {line}')
            sys.stdout.flush()


class Stack:
    """The nodes as child processes, each in a session of its own so that only the runner decides when they stop."""

    def __init__(self, specs: Sequence[NodeSpec]) -> None:
        self.specs = list(specs)
        self.procs: list[subprocess.Popen[str]] = []
        self.stopped: set[int] = set()    # indices of the nodes this runner asked to stop
        self.lock = threading.Lock()
        self.threads: list[threading.Thread] = []

    def start(self) -> None:
        env = {**os.environ, 'PYTHONUNBUFFERED': '1'}
        for spec in self.specs:
            with held():   # a node stopped at once, still in its interpreter's start-up, still exits 0
                proc = subprocess.Popen(command(spec), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, text=True, env={**env, **spec.env},
                                        start_new_session=True)
            self.procs.append(proc)
            assert proc.stdout is not None
            thread = threading.Thread(target=_pipe, args=(spec.name, proc.stdout, self.lock), daemon=True)
            thread.start()
            self.threads.append(thread)

    def wait_any(self, interrupted: threading.Event) -> None:
        while not interrupted.is_set() and all(p.poll() is None for p in self.procs):
            interrupted.wait(0.1)

    def stop(self) -> None:
        """SIGINT to every running node (what Ctrl-C does), then SIGTERM and SIGKILL to any that hangs."""
        for i, proc in enumerate(self.procs):
            if proc.poll() is None:
                self.stopped.add(i)
                proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + STOP_TIMEOUT
        for sig in (signal.SIGTERM, signal.SIGKILL):
            for proc in self.procs:
                try:
                    proc.wait(max(0.0, deadline - time.monotonic()))
                except subprocess.TimeoutExpired:
                    proc.send_signal(sig)
            deadline = time.monotonic() + 5.0
        for thread in self.threads:
            thread.join(timeout=2.0)

    def failures(self) -> list[str]:
        return [f'{spec.name} exited with {proc.returncode}'
                for spec, proc in zip(self.specs, self.procs, strict=True) if proc.returncode != 0]


def run(argv: list[str]) -> int:
    if argv and argv[0] in ('-h', '--help'):
        print(USAGE, end='')
        return 0
    specs = nodes(parse(argv))
    stack = Stack(specs)
    interrupted = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: interrupted.set())
    print(f"stack: starting {', '.join(s.name for s in specs)}", flush=True)
    try:
        stack.start()
        stack.wait_any(interrupted)
        ended = [s.name for s, p in zip(stack.specs, stack.procs, strict=True) if p.poll() is not None]
        why = 'interrupted' if interrupted.is_set() else f"{', '.join(ended)} exited"
        print(f'stack: {why}; stopping the others', flush=True)
    finally:
        stack.stop()
    failed = stack.failures()
    for line in failed:
        print(f'stack: {line}', file=sys.stderr)
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    return run_cli(run, argv)


if __name__ == '__main__':
    sys.exit(main())
