"""What a benchmark records about the machine it ran on, and the load it can put on it."""
from __future__ import annotations

import platform
import subprocess
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def cpu_model() -> str:
    """The CPU's name as Linux reports it (/proc/cpuinfo) with its family and model numbers, which tell apart the
    generations a cloud names alike ("AMD EPYC (family 26, model 2)"), else what platform knows."""
    fields = _cpuinfo()
    name = fields.get('model name') or platform.processor() or platform.machine()
    labels = {'cpu family': 'family', 'model': 'model'}
    numbers = [f'{label} {fields[key]}' for key, label in labels.items() if key in fields]
    return f"{name} ({', '.join(numbers)})" if numbers else name


def vector_extensions() -> list[str]:
    """The CPU's SIMD extensions that decide which inference backend wins (Linux /proc/cpuinfo flags)."""
    fields = _cpuinfo()
    flags = set((fields.get('flags') or fields.get('Features') or '').split())   # x86, Arm
    wanted = ('avx2', 'fma', 'avx512f', 'avx512_vnni', 'avx512_bf16', 'avx_vnni', 'amx_tile', 'amx_bf16', 'amx_int8',
              'asimd', 'asimddp', 'sve', 'i8mm', 'bf16')
    return [f for f in wanted if f in flags] or ['none of ' + ', '.join(wanted[:3])]


def _cpuinfo() -> dict[str, str]:
    """The first processor's fields in /proc/cpuinfo ({} where there is none)."""
    fields: dict[str, str] = {}
    try:
        for line in Path('/proc/cpuinfo').read_text().splitlines():
            if not line.strip():
                break
            key, _, value = line.partition(':')
            fields.setdefault(key.strip(), value.strip())
    except OSError:
        pass
    return fields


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
