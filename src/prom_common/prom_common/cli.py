"""Command-line entry points: a user's mistake is one clear line on stderr and a non-zero exit, never a traceback."""
from __future__ import annotations

import os
import sys
from collections.abc import Callable, Sequence

from prom_common.errors import PromError


def run_cli(main: Callable[[list[str]], int | None], argv: Sequence[str] | None = None) -> int:
    """Run `main(argv)`; PromError and file errors → `prog: error: ...` and exit code 1 (argparse's own usage
    errors keep their exit code 2), Ctrl-C → 130."""
    prog = os.path.basename(sys.argv[0]) or 'prom'
    try:
        return int(main(list(sys.argv[1:] if argv is None else argv)) or 0)
    except PromError as e:
        print(f'{prog}: error: {e}', file=sys.stderr)
    except (FileNotFoundError, PermissionError, IsADirectoryError, NotADirectoryError) as e:
        print(f'{prog}: error: {e.strerror or e}: {e.filename}', file=sys.stderr)
    except KeyboardInterrupt:
        print(f'{prog}: interrupted', file=sys.stderr)
        return 130
    return 1
