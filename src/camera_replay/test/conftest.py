"""Fixtures for the ROS-free tests of camera_replay: small synthetic footage with known pixels in tmp dirs."""
from __future__ import annotations

import threading
from pathlib import Path

import pytest

from prom_testing import footage


class FakeTime(threading.Event):
    """A monotonic clock that only moves when the player waits (or a test says so): schedules without sleeping."""

    def __init__(self) -> None:
        super().__init__()
        self.now = 100.0

    def __call__(self) -> float:
        return self.now

    def wait(self, timeout: float | None = None) -> bool:
        self.now += timeout or 0.0
        return self.is_set()


@pytest.fixture
def fake_time() -> FakeTime:
    return FakeTime()


@pytest.fixture
def colour_frames():
    return footage.frames(12, 32, 24, 3, seed=1)


@pytest.fixture
def video(tmp_path: Path, colour_frames) -> Path:
    return footage.write_video(tmp_path / 'clip.avi', colour_frames, fps=25.0)


@pytest.fixture
def mono_folder(tmp_path: Path):
    images = footage.frames(5, 16, 8, 1, seed=2)
    return footage.write_image_folder(tmp_path / 'pngs', images), images
