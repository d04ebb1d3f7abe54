"""The documented parameters are the real ones: the README/docs tables are those scripts/param_tables.py generates
from the config dataclasses. (The parameter files are checked in src/prom_bringup/test.)"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_parameter_tables_are_generated_from_the_dataclasses():
    check = subprocess.run([sys.executable, str(ROOT / 'scripts' / 'param_tables.py')], capture_output=True, text=True)
    assert check.returncode == 0, f'run scripts/param_tables.py --write:\n{check.stdout}{check.stderr}'
