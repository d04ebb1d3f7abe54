"""What every node of the PROM-Net stack shares: one configuration path, the node runner, CLI error handling."""
from prom_common.signals import keep_early_stops

keep_early_stops()  # a node executable imports this early: a Ctrl-C during its imports becomes a clean exit
