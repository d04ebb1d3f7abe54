#!/usr/bin/env python3
"""What `make demo` shows: watches the running stack over DDS and prints what came out of it.

Counts camera frames, predictions and commands, keeps the predictor's last /diagnostics report (latency, online
SSIM/PSNR per horizon of the model and of copy-last on the same frames, drops) and saves its last filmstrip
(/prom/prediction_image) as a PNG. Runs until Ctrl-C (SIGINT), then prints the summary and writes it as JSON.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image

from prom_msgs.msg import Prediction


class DemoMonitor(Node):
    def __init__(self) -> None:
        super().__init__('demo_monitor')
        self.frames = 0
        self.predictions: list[float] = []  # receive times
        self.model_id = ''
        self.commands: list[tuple[float, float]] = []
        self.report: dict[str, str] = {}
        self.filmstrip: Image | None = None
        self.create_subscription(Image, '/camera/image_raw', self._frame, qos_profile_sensor_data)
        self.create_subscription(Prediction, '/prom/prediction', self._prediction, 10)
        self.create_subscription(Image, '/prom/prediction_image', self._filmstrip, 10)
        self.create_subscription(Twist, '/cmd_vel', self._command, 10)
        self.create_subscription(DiagnosticArray, '/diagnostics', self._diagnostics, 10)

    def _frame(self, msg: Image) -> None:
        self.frames += 1

    def _prediction(self, msg: Prediction) -> None:
        self.predictions.append(time.monotonic())
        self.model_id = msg.model_id

    def _filmstrip(self, msg: Image) -> None:
        self.filmstrip = msg

    def _command(self, msg: Twist) -> None:
        self.commands.append((msg.linear.x, msg.angular.z))

    def _diagnostics(self, msg: DiagnosticArray) -> None:
        for status in msg.status:
            if status.name.endswith(': prediction'):
                self.report = {kv.key: kv.value for kv in status.values} | {'message': status.message}

    def summary(self) -> dict[str, object]:
        r = self.report
        span = self.predictions[-1] - self.predictions[0] if len(self.predictions) > 1 else 0.0
        v = np.array([c[0] for c in self.commands]) if self.commands else np.zeros(0)
        horizons = sorted(int(k[6:]) for k in r if k.startswith('ssim_h'))
        return {
            'camera_frames_seen': self.frames,
            'predictions': len(self.predictions),
            'prediction_rate_hz': round((len(self.predictions) - 1) / span, 2) if span > 0 else 0.0,
            'model_id': self.model_id,
            'predictor_status': r.get('message', '(no /diagnostics received)'),
            'predictor_report': r,
            'online_ssim_by_horizon': [float(r[f'ssim_h{k}']) for k in horizons],
            'online_psnr_db_by_horizon': [float(r[f'psnr_h{k}_db']) for k in horizons],
            'online_copy_last_ssim_by_horizon': [float(r.get(f'copy_last_ssim_h{k}', 'nan')) for k in horizons],
            'online_copy_last_psnr_db_by_horizon': [float(r.get(f'copy_last_psnr_h{k}_db', 'nan')) for k in horizons],
            'beats_copy_last_by_horizon': [r.get(f'beats_copy_last_h{k}', 'unknown') for k in horizons],
            'horizons_beating_copy_last': r.get('horizons_beating_copy_last', ''),
            'cmd_vel_messages': len(self.commands),
            'cmd_vel_moving_fraction': round(float(np.mean(np.abs(v) > 1e-3)), 3) if len(v) else 0.0,
            'cmd_vel_mean_speed': round(float(np.mean(v)), 3) if len(v) else 0.0,
        }


def print_summary(s: dict, filmstrip: Path | None) -> None:
    print('\n=== demo: what the stack did ===')
    print(f"camera frames seen        {s['camera_frames_seen']}")
    print(f"predictions received      {s['predictions']}  ({s['prediction_rate_hz']} Hz)  model {s['model_id']}")
    print(f"predictor status          {s['predictor_status']}")
    r = s['predictor_report']
    for key in sorted(k for k in r if 'latency' in k or k.endswith('_ms') or 'dropped' in k or 'skipped' in k):
        print(f'  {key:<24}{r[key]}')
    if s['online_ssim_by_horizon']:
        n = len(s['online_ssim_by_horizon'])
        print(f'online self-evaluation (prediction vs the frames that then arrived), horizon 1..{n}:')
        print('  model      SSIM ' + ' '.join(f'{v:.3f}' for v in s['online_ssim_by_horizon']))
        print('  copy-last  SSIM ' + ' '.join(f'{v:.3f}' for v in s['online_copy_last_ssim_by_horizon']))
        print('  model      PSNR ' + ' '.join(f'{v:5.1f}' for v in s['online_psnr_db_by_horizon']) + ' dB')
        print('  copy-last  PSNR ' + ' '.join(f'{v:5.1f}' for v in s['online_copy_last_psnr_db_by_horizon']) + ' dB')
        print('  model beats copy-last (SSIM) ' + ' '.join(s['beats_copy_last_by_horizon'])
              + f"  ({s['horizons_beating_copy_last']} horizons)")
    print(f"cmd_vel messages          {s['cmd_vel_messages']}  (moving {100 * s['cmd_vel_moving_fraction']:.0f}% "
          f"of cycles, mean forward speed {s['cmd_vel_mean_speed']} m/s)")
    if filmstrip:
        print(f'filmstrip (inputs | predictions) saved to {filmstrip}')


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--out', type=Path, required=True, help='folder for summary.json and filmstrip.png')
    args = parser.parse_args()
    rclpy.init()
    node = DemoMonitor()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    summary = node.summary()
    filmstrip = None
    if node.filmstrip is not None:
        f = node.filmstrip
        img = np.frombuffer(bytes(f.data), np.uint8).reshape(f.height, f.step)[:, :f.width]
        filmstrip = args.out / 'filmstrip.png'
        cv2.imwrite(str(filmstrip), img)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / 'summary.json').write_text(json.dumps(summary, indent=2) + '\n')
    print_summary(summary, filmstrip)
    node.destroy_node()
    rclpy.try_shutdown()
    ok = summary['predictions'] > 0 and summary['cmd_vel_messages'] > 0
    if not ok:
        print('demo: the stack produced no predictions or no commands (see the node logs above)', file=sys.stderr)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
