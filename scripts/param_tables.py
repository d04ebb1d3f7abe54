#!/usr/bin/env python3
"""Keep the parameter tables in README.md and docs/*.md generated from the config dataclasses.

A table lives between `<!-- params node=NODE config=MODULE:CLASS -->` and `<!-- /params -->`; a start marker alone
is enough for a new table (`--write` adds the end marker). `--write` regenerates every table; `--check` (the
default, run by the tests) exits 1 naming each stale table."""
from __future__ import annotations

import argparse
import importlib
import re
import sys
from pathlib import Path

from prom_common.params import markdown_table

ROOT = Path(__file__).resolve().parents[1]
MARKER = re.compile(r'(<!-- params node=(\S+) config=(\S+):(\S+) -->\n)(.*?)(<!-- /params -->)', re.S)


def config_class(module: str, name: str) -> type:
    return getattr(importlib.import_module(module), name)


def markers(text: str) -> list[re.Match[str]]:
    return list(MARKER.finditer(text))


START = re.compile(r'<!-- params node=\S+ config=\S+ -->\n')


def close_markers(text: str) -> str:
    """A start marker with no end marker before the next table (or the end) gets one, so a new table is just its
    start marker line."""
    out, pos = [], 0
    starts = list(START.finditer(text))
    for i, m in enumerate(starts):
        nxt = starts[i + 1].start() if i + 1 < len(starts) else len(text)
        out.append(text[pos:m.end()])
        if '<!-- /params -->' not in text[m.end():nxt]:
            out.append('<!-- /params -->\n')
        pos = m.end()
    out.append(text[pos:])
    return ''.join(out)


def render(text: str) -> str:
    text = close_markers(text)
    return MARKER.sub(lambda m: m[1] + markdown_table(config_class(m[3], m[4])) + '\n' + m[6], text)


def documents() -> list[Path]:
    return [ROOT / 'README.md', *sorted((ROOT / 'docs').glob('*.md'))]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--write', action='store_true', help='regenerate the tables in place')
    args = parser.parse_args(argv)
    stale = []
    for doc in documents():
        if not doc.exists():
            continue
        text = doc.read_text()
        new = render(text)
        if new != text:
            if args.write:
                doc.write_text(new)
                print(f'updated {doc.relative_to(ROOT)}')
            else:
                stale.append(str(doc.relative_to(ROOT)))
    if stale:
        print(f'stale parameter tables in {", ".join(stale)}: run scripts/param_tables.py --write', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
