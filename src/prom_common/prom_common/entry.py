"""The first code that an installed node executable runs (`lib/<package>/node`, written by prom_common.entry_scripts).

Its first statements make SIGINT and SIGTERM end the process with exit code 0 at once: until the program puts its
own handling in place (run_node, the stack runner), nothing has started that needs stopping. Then it adds
site-packages (the executable starts `python -S`, so no .pth file runs before this module), imports the program and
runs it; once the program returns, a late signal is ignored. What is left is the interpreter's own start-up before
this module runs, measured in docs/reliability.md. Nothing else is imported here: every import is start-up left open.
"""
import _signal  # not `signal`, which imports enum first: about a third of the start-up left open
import sys

STOP_SIGNALS = (_signal.SIGINT, _signal.SIGTERM)


def _exit_now(signum: int, frame: object) -> None:
    import os  # here, not above: `python -S` has not imported it yet (1.5 ms)

    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except Exception:  # interrupted in the middle of a write: nothing more to save
            pass
    os._exit(0)


for _stop in STOP_SIGNALS:
    _signal.signal(_stop, _exit_now)
# a parent that starts us with them blocked (prom_common.signals.held) has them delivered now, to the handler above
_signal.pthread_sigmask(_signal.SIG_UNBLOCK, STOP_SIGNALS)


def run(module: str, function: str) -> None:
    """`sys.exit(module.function())`, as setuptools' console-script wrapper does."""
    if sys.flags.no_site:
        # The ROS wheels' .pth file re-executes Python once to set LD_LIBRARY_PATH; a signal held back meanwhile
        # stays pending across the exec, and the new process's handler takes it.
        held = _signal.pthread_sigmask(_signal.SIG_BLOCK, STOP_SIGNALS)
        import site
        site.main()
        _signal.pthread_sigmask(_signal.SIG_SETMASK, held)
    try:
        code = getattr(__import__(module, fromlist=[function]), function)()
    finally:
        # done: Python's finalisation would put back the default handlers, and a late signal would end a clean
        # exit as -2/-15
        for stop in STOP_SIGNALS:
            _signal.signal(stop, _signal.SIG_IGN)
    sys.exit(code)
