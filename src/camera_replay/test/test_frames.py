from __future__ import annotations

import numpy as np
import pytest
from camera_replay.frames import convert_encoding, resize


def test_grayscale_conversion_and_passthrough():
    bgr = np.zeros((2, 2, 3), np.uint8)
    bgr[..., 2] = 255           # red
    mono, encoding = convert_encoding(bgr, 'bgr8', 'mono8')
    assert encoding == 'mono8' and mono.shape == (2, 2) and mono[0, 0] == 76     # 0.299 * 255
    assert convert_encoding(bgr, 'bgr8', 'passthrough')[0] is bgr
    rgb, _ = convert_encoding(bgr, 'bgr8', 'rgb8')
    assert rgb[0, 0].tolist() == [255, 0, 0]
    with pytest.raises(ValueError, match='cannot convert'):
        convert_encoding(np.zeros((2, 2), np.uint16), 'mono16', 'mono8')


def test_resize_to_the_output_size():
    assert resize(np.zeros((24, 32, 3), np.uint8), 16, 12).shape == (12, 16, 3)
