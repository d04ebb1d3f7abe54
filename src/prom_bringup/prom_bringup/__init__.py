"""The PROM-Net stack as a whole: what runs (stack.py), read by the launch file and by the `stack` runner."""
