"""Integration tests: real node executables in separate processes over real Fast DDS."""
from __future__ import annotations

import os
import random
from collections.abc import Iterator

import pytest

# Isolate DDS when pytest is run by hand (make sets these too): a domain of our own, discovery on localhost only.
os.environ.setdefault('ROS_DOMAIN_ID', str(random.Random(os.getpid()).randint(1, 100)))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from prom_testing.harness import Probe  # noqa: E402


@pytest.fixture
def probe() -> Iterator[Probe]:
    p = Probe()
    try:
        yield p
    finally:
        p.close()
