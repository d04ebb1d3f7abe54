"""The predictor with no model file (backend:=optical_flow) feeds the planner over real Fast DDS: its predictions
carry an empty latent with an empty shape, and mpc_planner, with its default latent_shape, takes them and drives.

Real node processes: prom_predictor and mpc_planner, fed camera images and camera_info by this test's probe."""
from __future__ import annotations

import threading

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from prom_testing.boxes import Box, camera_64, render
from prom_testing.harness import NodeProcess, last_status
from sensor_msgs.msg import CameraInfo, Image

from prom_msgs.msg import Prediction

CAMERA = camera_64()
FLOW = {'backend': 'optical_flow', 'model_free.n_in': 4, 'model_free.n_out': 10, 'reliability': 'reliable'}


class Camera:
    """Publishes a 64×64 camera stream, stamped now, at 30 Hz (a box crossing far ahead) and its camera_info."""

    def __init__(self, probe) -> None:
        self.probe = probe
        self.images = probe.publisher(Image, '/camera/image_raw', 10)
        self.info = probe.publisher(CameraInfo, '/camera/camera_info', 10)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        i = 0
        while not self._stop.wait(1 / 30):
            stamp = self.probe.node.get_clock().now().to_msg()
            pixels = render(CAMERA, [Box(4.0, -1.0 + 0.02 * (i % 100))])   # (H, W) uint8
            image = Image(height=CAMERA.height, width=CAMERA.width, encoding='mono8', step=CAMERA.width,
                          data=pixels.tobytes())
            image.header.stamp, image.header.frame_id = stamp, 'camera_optical_frame'
            self.images.publish(image)
            info = CameraInfo(width=CAMERA.width, height=CAMERA.height, k=list(CAMERA.K))
            info.header.stamp, info.header.frame_id = stamp, 'camera_optical_frame'
            self.info.publish(info)
            i += 1

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)


def test_optical_flow_predictions_have_no_latent_and_the_planner_drives_on_them(probe):
    predictions = probe.collect(Prediction, '/prom/prediction', 100)
    diagnostics = probe.collect(DiagnosticArray, '/diagnostics', 100)
    twists: list[Twist] = probe.collect(Twist, '/cmd_vel', 100)

    def planning() -> bool:   # the planner took predictions and drove on them
        status = last_status(diagnostics, 'mpc_planner: planning') or {}
        return int(status.get('predictions_accepted', 0)) >= 5 and any(t.linear.x > 0.05 for t in twists)

    def self_evaluated() -> bool:   # the predictor's diagnostics (1 Hz) carry its first score of copy-last
        status = last_status(diagnostics, 'prom_predictor: prediction') or {}
        try:
            return bool(np.isfinite(float(status.get('copy_last_ssim_h1', 'nan'))))
        except ValueError:
            return False

    with NodeProcess('prom_predictor', params=FLOW) as predictor, \
            NodeProcess('mpc_planner', params={'goal_x': 3.0, 'samples': 500}) as planner:
        camera = Camera(probe)
        try:
            # both, before the nodes stop: on a loaded machine the planner can drive before the predictor's
            # diagnostics have a score to report
            up = probe.wait_until(lambda: (planning() and self_evaluated())
                                  or not (predictor.running() and planner.running()), 60)
            assert up and planning() and self_evaluated(), predictor.output() + planner.output()
        finally:
            camera.close()
        assert predictor.interrupt() == 0, predictor.output()
        assert planner.interrupt() == 0, planner.output()
        assert 'no model (4→10 frames of 64×64×1, every 0.1 s) on optical_flow' in predictor.output()
        assert 'rejected prediction' not in planner.output()
    for msg in predictions:
        assert list(msg.latent_shape) == [] and len(msg.latent) == 0 and msg.model_id == 'optical_flow'
        assert len(msg.frames) == 10 and len(msg.input_stamps) == 4
        assert all((f.encoding, f.height, f.width) == ('mono8', 64, 64) for f in msg.frames)
    assert len(predictions) >= 5
    status = last_status(diagnostics, 'mpc_planner: planning')
    assert status is not None and status['predictions_rejected'] == '0'   # with the default latent_shape [32, 8, 8]
    flow = last_status(diagnostics, 'prom_predictor: prediction')
    assert flow is not None and flow['backend'] == 'optical_flow' and flow['model_id'] == 'optical_flow'
    assert np.isfinite(float(flow['copy_last_ssim_h1'])), flow   # the self-evaluation runs without a model too
