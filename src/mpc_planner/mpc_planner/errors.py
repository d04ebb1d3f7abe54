"""What can go wrong in the planner, each with a message that says what to do."""
from __future__ import annotations

from prom_common.errors import PromError


class MpcError(PromError):
    """Base class of the planner's errors."""


class PredictionRejected(MpcError):
    """A prediction message does not match what the planner was configured for; it is treated as no prediction.
    `kind` names the check that failed (frames, latent, encoding, image, period, stamp, motion, held), for
    per-kind counts."""

    def __init__(self, message: str, kind: str) -> None:
        super().__init__(message)
        self.kind = kind


class UnknownComponentError(MpcError):
    """A critic or obstacle predictor was asked for by a name that is not registered."""
