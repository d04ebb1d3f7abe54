"""SIGINT/SIGTERM become a request to stop (an event), not an exception wherever the code happens to be."""
from __future__ import annotations

import os
import signal

import pytest
from prom_common.signals import stop_on_signals


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_the_first_signal_sets_the_event_a_second_one_interrupts(sig):
    before = signal.getsignal(sig)
    with stop_on_signals() as stop:
        os.kill(os.getpid(), sig)
        assert stop.wait(2.0)
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), sig)
            for _ in range(1000):   # the handler runs between bytecodes of the main thread
                pass
    assert signal.getsignal(sig) is before and not stop.is_set()

