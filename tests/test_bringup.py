"""`ros2 run prom_bringup stack`: the stack's nodes from its one description, each line prefixed with its node's name;
all stopped on Ctrl-C or when one exits, and a non-zero exit when any of them failed."""
from __future__ import annotations

from pathlib import Path

from prom_testing.harness import NodeProcess

REPO = Path(__file__).resolve().parents[1]

IMAGES = REPO / 'src/camera_replay/test/data/images'
DDS_LEASE = 20.0   # s: Fast DDS's default participant lease duration


def test_a_replay_that_ends_stops_the_stack_and_it_exits_zero():
    with NodeProcess('prom_bringup', 'stack', args=[f'source:={IMAGES}']) as stack:
        code = stack.wait(timeout=120)
        out = stack.output()
        assert code == 0, out
        for name in ('camera_replay', 'prom_predictor', 'mpc_planner'):
            assert f'[{name}] ' in out, out
        assert 'camera_replay exited; stopping the others' in out, out
        # that the stack's replay waits for the predictor is prom_bringup's test_stack (wait_for_subscribers 1), and
        # that such a wait loses no frame test_camera_replay's: here its "waiting for" line is there only when the
        # predictor subscribes after the replay got to its first frame, which on a quiet machine it need not


def test_ctrl_c_stops_every_node_and_it_exits_zero(probe):
    with NodeProcess('prom_bringup', 'stack', args=['use_camera:=false']) as stack:
        # up: both in the graph and the model loaded (the predictor joins the graph before it loads the model)
        assert probe.wait_until(lambda: {'prom_predictor', 'mpc_planner'} <= set(probe.node_names())
                                and 'thread(s)' in stack.output() or not stack.running(), timeout=60), stack.output()
        assert stack.running(), stack.output()
        assert stack.interrupt(timeout=30) == 0, stack.output()   # 0: every node exited, and exited 0
        # and they left the ROS graph. A participant that shuts down says so at once; where that last message is
        # lost (a loaded machine), the others drop it when its lease runs out: 20 s, Fast DDS's default
        assert probe.wait_until(lambda: not {'prom_predictor', 'mpc_planner'} & set(probe.node_names()),
                                timeout=DDS_LEASE + 5.0), probe.node_names()
        assert 'interrupted; stopping the others' in stack.output()


def test_a_node_that_fails_stops_the_others_and_the_stack_exits_non_zero(tmp_path):
    with NodeProcess('prom_bringup', 'stack', args=[f'source:={tmp_path / "missing.avi"}']) as stack:
        code = stack.wait(timeout=60)
        out = stack.output()
        assert code == 1, out
        assert '[camera_replay] ' in out and 'does not exist' in out, out
        assert 'stack: camera_replay exited with 1' in out, out


def test_a_bad_argument_is_one_line_and_exit_one():
    with NodeProcess('prom_bringup', 'stack', args=['simulate:=true']) as stack:
        assert stack.wait(timeout=30) == 1
        assert stack.output().strip().splitlines() == ["stack: error: unknown argument 'simulate' (the stack takes "
                                                       'source, sim, use_camera, model, wait_for_subscribers)']
