#!/usr/bin/env python3
"""What prom_predictor pays per camera image before the model: a sensor_msgs/Image's bytes → the model's 64×64 grey
frame, as the node does it (`stream.decode_pixels`, then `to_model_input`: scaled and shrunk in the encoding's own
channel order, reordered after), against the channels put in RGB order first (`decode_image`, then
`to_model_input`: a full-size reordered float copy before the resize, the node's path until 2026-12-17). Both give
the same frame, bit for bit; this checks that too. Interleaved rounds, median per image.

    source scripts/env.sh && python scripts/bench/image_conversion.py
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np
from prom_predictor.stream import decode_image, decode_pixels, to_model_input

SETUPS = (('320x240', 'mono8'), ('320x240', 'bgr8'), ('1280x720', 'mono8'), ('1280x720', 'bgr8'))


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--rounds', type=int, default=200)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    print(f'load average {os.getloadavg()[0]:.2f}; median ms per image over {args.rounds} interleaved rounds')
    print('| image | node (shrink, then reorder) | RGB first | frames equal |\n|---|---:|---:|---|')
    for size, encoding in SETUPS:
        width, height = map(int, size.split('x'))
        channels = 1 if encoding == 'mono8' else 3
        data = rng.integers(0, 256, (height, width, channels), np.uint8).tobytes()
        fields = (encoding, height, width, width * channels, data)
        paths = {'node': lambda f=fields: to_model_input(decode_pixels(*f), 1, 64, 64),
                 'rgb_first': lambda f=fields: to_model_input(decode_image(*f), 1, 64, 64)}
        equal = np.array_equal(paths['node'](), paths['rgb_first']())
        times: dict[str, list[float]] = {name: [] for name in paths}
        for _ in range(args.rounds):
            for name, path in paths.items():
                start = time.perf_counter()
                path()
                times[name].append((time.perf_counter() - start) * 1e3)
        node, rgb_first = (statistics.median(times[name]) for name in paths)
        print(f'| {size} {encoding} | {node:.2f} | {rgb_first:.2f} | {"yes" if equal else "NO"} |')
        if not equal:
            return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
