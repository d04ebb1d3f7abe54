"""PROM-Net: a light ConvLSTM encoder-decoder that predicts the next frames of a camera stream; model, training,
evaluation, export and the ROS node.
"""
import prom_common  # noqa: F401 - first of all: a stop signal during the node's imports is kept (prom_common.signals)
