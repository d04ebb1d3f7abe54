"""What every node of the PROM-Net stack shares: one configuration path, the node runner, CLI error handling."""
