"""Shared fixtures: one tiny generated dataset (a few short, low-resolution videos) for the whole session."""
from __future__ import annotations

from pathlib import Path

import pytest
from prom_sim.generate import generate
from prom_sim.presets import preset_specs

TINY = dict(fps=10.0, size=(80, 60), limit=4, max_duration=1.5)  # one video per paper goal, 16 frames each


@pytest.fixture(scope='session')
def tiny() -> dict:
    """preset_specs options of the tiny dataset."""
    return dict(TINY)


@pytest.fixture(scope='session')
def tiny_paper(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp('paper')
    generate(preset_specs('paper', seed=0, **TINY), out, 'paper', 0, progress=False)
    return out
