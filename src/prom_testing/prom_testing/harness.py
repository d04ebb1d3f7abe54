"""What the integration tests and benchmarks use to run the real node executables and watch them over real Fast DDS.

`NodeProcess` starts an installed executable (<prefix>/lib/<pkg>/<name>, what `ros2 run` would start)
in its own process; `Probe` is an rclpy node in this test process, in its own context, spun by a background thread,
that subscribes, publishes and waits for conditions. Nothing here mocks ROS or DDS.
"""
from __future__ import annotations

import os
import signal
import subprocess
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile


def executable(package: str, name: str = 'node') -> Path:
    """The installed executable `ros2 run <package> <name>` would start."""
    from ament_index_python.packages import PackageNotFoundError, get_package_prefix

    try:
        path = Path(get_package_prefix(package)) / 'lib' / package / name
    except PackageNotFoundError:
        raise FileNotFoundError(f'package {package} is not built: run `make setup` first') from None
    if not path.is_file():
        raise FileNotFoundError(f'{path} is not built: run `make setup` first')
    return path


def ros_args(params: dict[str, Any] | None = None, remaps: dict[str, str] | None = None) -> list[str]:
    """`--ros-args -p name:=value ... -r from:=to ...` for the given parameters and remappings."""
    out = ['--ros-args']
    for key, value in (params or {}).items():
        text = str(value).lower() if isinstance(value, bool) else str(value)
        out += ['-p', f'{key}:={text}']
    for src, dst in (remaps or {}).items():
        out += ['-r', f'{src}:={dst}']
    return out


class NodeProcess:
    """An installed executable running in its own process; its output goes to a log file read on demand."""

    def __init__(self, package: str, name: str = 'node', args: Sequence[str] = (),
                 params: dict[str, Any] | None = None, remaps: dict[str, str] | None = None,
                 env: dict[str, str] | None = None, cpus: str = '') -> None:
        """`cpus`: a CPU list (`taskset -c` syntax, '1' or '0,2-3') the process and all its threads are held to."""
        cmd = [*(['taskset', '-c', cpus] if cpus else []), str(executable(package, name)), *args]
        if params or remaps:
            cmd += ros_args(params, remaps)
        self.cmd = cmd
        self._log = tempfile.NamedTemporaryFile(prefix=f'{package}-{name}-', suffix='.log', delete=False)
        if signal.getsignal(signal.SIGINT) is signal.SIG_IGN and threading.current_thread() is threading.main_thread():
            # a shell that starts us in the background ignores SIGINT, and the node would inherit that: not a user's
            signal.signal(signal.SIGINT, signal.default_int_handler)
        self.started = time.monotonic()
        self.proc = subprocess.Popen(cmd, stdout=self._log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                     env={**os.environ, 'PYTHONUNBUFFERED': '1', **(env or {})})

    def output(self) -> str:
        return Path(self._log.name).read_text(errors='replace')

    def running(self) -> bool:
        return self.proc.poll() is None

    def cpu_seconds(self) -> float:
        """CPU time (user + system) the process has used so far; NaN once it has exited."""
        return cpu_seconds(self.proc.pid)

    def wait(self, timeout: float) -> int:
        """Wait for the process to exit by itself; its exit code."""
        return self.proc.wait(timeout=timeout)

    def interrupt(self, timeout: float = 10.0) -> int:
        """Ctrl-C, as a user or a launch system would; the exit code. Killed (and an error) if it hangs."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                return self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
                raise AssertionError(f'{self.cmd[0]} ignored SIGINT for {timeout} s:\n{self.output()}') from None
        return self.proc.returncode

    def __enter__(self) -> NodeProcess:
        return self

    def __exit__(self, *exc: object) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self._log.close()
        os.unlink(self._log.name)


class Probe:
    """An rclpy node for the test process, in its own context, spun in a background thread."""

    def __init__(self, name: str = 'test_probe') -> None:
        self.context = Context()
        rclpy.init(args=[], context=self.context)   # not the ROS arguments of the test's or script's command line
        self.node = Node(name, context=self.context)
        self._executor = SingleThreadedExecutor(context=self.context)
        self._executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        try:
            while self.context.ok():
                self._executor.spin_once(timeout_sec=0.05)
        except Exception:  # noqa: BLE001 - the context was shut down under the executor
            pass

    def collect(self, msg_type: Any, topic: str, qos: QoSProfile | int = 10) -> list[Any]:
        """Subscribe and append every received message (with its receive time) to the returned list."""
        received: list[Any] = []
        self.node.create_subscription(msg_type, topic, received.append, qos)
        return received

    def publisher(self, msg_type: Any, topic: str, qos: QoSProfile | int = 10) -> Any:
        return self.node.create_publisher(msg_type, topic, qos)

    def node_names(self) -> list[str]:
        return self.node.get_node_names()

    @staticmethod
    def wait_until(condition: Callable[[], bool], timeout: float, interval: float = 0.02) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if condition():
                return True
            time.sleep(interval)
        return condition()

    def close(self) -> None:
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)
        self._thread.join(timeout=2.0)


def cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of a process so far, from /proc/<pid>/stat (NaN if it is gone)."""
    try:
        fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    except (FileNotFoundError, ProcessLookupError):
        return float('nan')
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')   # utime, stime: fields 14 and 15


def last_status(diagnostics: list[Any], name: str) -> dict[str, str] | None:
    """The newest DiagnosticStatus called `name` among received DiagnosticArrays: its key/values, plus '_level' and
    '_message'; None if none came yet."""
    found = [s for a in list(diagnostics) for s in a.status if s.name == name]
    if not found:
        return None
    s = found[-1]
    return {kv.key: kv.value for kv in s.values} | {'_message': s.message, '_level': str(s.level[0])}


def set_parameters(probe: Probe, node: str, **values: Any) -> list[Any]:
    """Set parameters of a running node through its set_parameters service; the SetParametersResults."""
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import SetParameters

    client = probe.node.create_client(SetParameters, f'/{node}/set_parameters')
    assert client.wait_for_service(timeout_sec=20), f'/{node}/set_parameters never came up'
    kinds = {bool: (ParameterType.PARAMETER_BOOL, 'bool_value'),
             float: (ParameterType.PARAMETER_DOUBLE, 'double_value'),
             int: (ParameterType.PARAMETER_INTEGER, 'integer_value'),
             str: (ParameterType.PARAMETER_STRING, 'string_value'),
             list: (ParameterType.PARAMETER_STRING_ARRAY, 'string_array_value')}   # a list of str
    params = []
    for key, value in values.items():   # a group's parameter by its dotted name: **{'goal.enabled': False}
        kind, attr = kinds[type(value)]
        params.append(Parameter(name=key, value=ParameterValue(type=kind, **{attr: value})))
    future = client.call_async(SetParameters.Request(parameters=params))
    assert probe.wait_until(future.done, 20), f'/{node}/set_parameters did not answer'
    return list(future.result().results)
