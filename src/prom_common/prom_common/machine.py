"""What a benchmark records about the machine it ran on, and the load it can put on it."""
from __future__ import annotations

import platform
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def cpu_model() -> str:
    """The CPU's name as Linux reports it (/proc/cpuinfo), else what platform knows."""
    try:
        for line in Path('/proc/cpuinfo').read_text().splitlines():
            if line.startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


@contextmanager
def busy_cores(n: int) -> Iterator[None]:
    """`n` cores held by busy loops in processes of their own for the duration (a benchmark's "one core busy")."""
    busy = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(n)]
    try:
        yield
    finally:
        for proc in busy:
            proc.kill()
            proc.wait()
