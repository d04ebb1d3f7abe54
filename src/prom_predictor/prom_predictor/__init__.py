"""PROM-Net: a light ConvLSTM encoder-decoder that predicts the next frames of a camera stream; model, training,
evaluation, export and the ROS node.
"""
