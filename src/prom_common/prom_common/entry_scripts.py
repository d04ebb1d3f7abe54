"""setup.py time: a package's node executables start in prom_common.entry instead of setuptools' wrapper.

setuptools' console-script wrapper imports importlib.metadata and searches every path entry for the package before
any code of the package runs (80 ms after exec here, 0.3 s on a loaded machine), and the interpreter has run every
.pth file before that; a stop signal in that time ended the node with a traceback or -2/-15. The script written
here runs `python -S`, whose first import is prom_common.entry, and where the machine's env can (GNU coreutils
8.31 or later), env starts it with SIGINT and SIGTERM blocked until prom_common.entry has its handlers: what is
left open is env's own start (docs/reliability.md).

    from prom_common.entry_scripts import node_entry_scripts
    node_entry_scripts('node')   # in setup.py, before setup(); other console scripts keep setuptools' wrapper

Only for programs that need no `-S` in their children: a `multiprocessing` spawn passes the flag on.
colcon's `setup.py develop` (--symlink-install) and `setup.py install` both write console scripts through
setuptools' easy_install.ScriptWriter (colcon needs setuptools < 80), which this replaces.
"""
from __future__ import annotations

import re
import subprocess
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from setuptools.command import easy_install

MARK = '# prom_common entry script'
SCRIPT = MARK + ''' (prom_common/entry_scripts.py): {name} = {module}:{function}
try:
    import prom_common.entry as entry
except ImportError:  # prom_common is not on PYTHONPATH but in site-packages, which -S leaves out
    import site
    site.main()
    import prom_common.entry as entry
entry.run({module!r}, {function!r})
'''


class NodeScriptWriter(easy_install.ScriptWriter):
    names: frozenset[str] = frozenset()   # the console scripts written by this writer

    @classmethod
    def get_args(cls, dist: Any, header: str | None = None) -> Iterator[tuple[Any, ...]]:
        entry_points = dist.get_entry_map('console_scripts')
        if missing := cls.names - set(entry_points):
            raise ValueError(f"node_entry_scripts: no console script {', '.join(sorted(missing))} in setup.py")
        for args in super().get_args(dist, header):
            if args[0] not in cls.names or len(args) != 2:   # not a node, or a Windows launcher
                yield args
                continue
            target = entry_points[args[0]]
            yield args[0], shebang(args[1].splitlines()[0]) + '\n' + SCRIPT.format(
                name=args[0], module=target.module_name, function=target.attrs[0])


def shebang(setuptools_shebang: str) -> str:
    """`#!<python> -S`, through `env --block-signal` where that works here; setuptools' line if it is more than
    the interpreter's path (its one argument would not take another)."""
    python = setuptools_shebang[2:]
    if not re.fullmatch(r'\S+', python):
        return setuptools_shebang
    blocked = f'#!/usr/bin/env -S --block-signal=INT,TERM {python} -S'
    # 127: the longest line every Linux kernel reads whole
    return blocked if len(blocked) <= 127 and _starts_blocked(blocked) else f'#!{python} -S'


def _starts_blocked(line: str) -> bool:
    """Whether a script starting with `line` runs with SIGINT and SIGTERM blocked."""
    with tempfile.TemporaryDirectory() as folder:
        probe = Path(folder) / 'probe'
        probe.write_text(f'{line}\nimport _signal, sys\n'
                         'blocked = _signal.pthread_sigmask(_signal.SIG_BLOCK, [])\n'
                         'sys.exit(not {_signal.SIGINT, _signal.SIGTERM} <= blocked)\n')
        probe.chmod(0o755)
        try:
            return subprocess.run([probe], capture_output=True, timeout=30).returncode == 0
        except (OSError, subprocess.TimeoutExpired):
            return False


def node_entry_scripts(*names: str) -> None:
    NodeScriptWriter.names = frozenset(names)
    easy_install.ScriptWriter = NodeScriptWriter
