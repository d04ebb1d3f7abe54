"""PromNet rearranged for inference: the same function as `model.PromNet.forward`, with a fifth fewer FLOPs.

A ConvLSTM gate convolution over concatenated inputs is a sum of one convolution per input (convolution is linear),
so the parts that do not change between steps are computed once: the decoder's skip inputs (the encoder's last E1
state, the last frame's 32×32 and 64×64 features) are constant over the n_out steps, and the encoder's inputs are
known for all frames up front, so E1's input half runs as one batched convolution. The zero initial states' halves
are left out. 1.46 → 1.18 GFLOP for the shipped model; equal to PromNet to float32 rounding (test_inference_graph).
A model conditioned on motion (tiled into E2 and D1) or compositing against a base (the base frames' features in
the head, one per predicted frame, computed for all of them at once) is rearranged the same way.
`encode_ahead` and `finish` are the same function cut after the encoder's first n_in − 1 steps: a node that runs the
first part while it waits for a window's last frame has only the second left when that frame comes
(`OnnxRuntimeAheadBackend`).
`export` writes these graphs to ONNX; training and the torch backend keep the plain PromNet. Plain torch.
"""
from __future__ import annotations

from typing import cast

import torch
from torch import Tensor, nn
from torch.nn import functional as F  # noqa: N812 - torch's own convention

from prom_predictor.model import ConvLSTMCell, PromNet


def _gates(z: Tensor, c: Tensor, hidden: int) -> tuple[Tensor, Tensor]:
    """The ConvLSTM update from its gate pre-activations z (B, 4·hidden, H, W), as ConvLSTMCell does it."""
    sig, g = torch.split(z, [3 * hidden, hidden], dim=1)
    i, f, o = torch.split(torch.sigmoid(sig), hidden, dim=1)
    c = f * c + i * torch.tanh(g)
    return o * torch.tanh(c), c


def _split(cell: ConvLSTMCell | nn.Conv2d, sizes: list[int]) -> tuple[Tensor, ...]:
    """A convolution's weight split along its input channels, in the order torch.cat put them."""
    conv = cell.gates if isinstance(cell, ConvLSTMCell) else cell
    return tuple(torch.split(conv.weight, sizes, dim=1))


class PromNetInference(nn.Module):
    def __init__(self, model: PromNet) -> None:
        super().__init__()
        if not model.cfg.skip64 or model.cfg.output != 'composite':
            raise ValueError('the inference graph is written for skip64=True, output=composite (the shipped model)')
        self.model = model
        self.cfg = model.cfg
        self.eval()   # and so the model: torch.onnx.export puts back the mode it found, and a batch norm in training
        # mode would move its statistics on every forward after it (export's latent shape and FLOP count)

    def forward(self, frames: Tensor, motion: Tensor | None = None, base: Tensor | None = None
                ) -> tuple[Tensor, Tensor]:
        """frames (B, n_in, C, H, W) in [0, 1] (and motion, base as PromNet.forward takes them) → predicted
        (B, n_out, C, H, W), latent (B, e2, H/8, W/8)."""
        tiled = self.model.checked_conditions(frames, motion, base)   # PromNet's own checks and tiling
        state, full, pooled = self._encode(frames, tiled)
        return self._decode(state, full, pooled, frames, tiled, base)

    def encode_ahead(self, frames: Tensor, motion: Tensor | None = None) -> tuple[Tensor, ...]:
        """The encoder's states (E1's h, c, E2's h, c) after frames (B, T, C, H, W), T < n_in, the first frames of a
        window (and motion (B, T, 2), their rows of it, for a model conditioned on motion): what `finish` goes on
        from. Together the two are `forward`, to float32 rounding."""
        return self._encode(frames, None if motion is None else PromNet.tile_motion(motion, *frames.shape[-2:]))[0]

    def finish(self, h1: Tensor, c1: Tensor, h2: Tensor, c2: Tensor, frame: Tensor, motion: Tensor | None = None,
               base: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """`forward` of a window from `encode_ahead`'s states over its first n_in − 1 frames and its last frame
        (B, 1, C, H, W); motion (B, 1 + n_out, 2): the window's rows from that frame's on; base as forward's."""
        tiled = None if motion is None else PromNet.tile_motion(motion, *frame.shape[-2:])
        state, full, pooled = self._encode(frame, tiled, (h1, c1, h2, c2))
        return self._decode(state, full, pooled, frame, tiled, base)

    def _encode(self, frames: Tensor, tiled: Tensor | None, state: tuple[Tensor, ...] | None = None
                ) -> tuple[tuple[Tensor, ...], Tensor, Tensor]:
        """(E1's h, c, E2's h, c) after the frames, starting from `state` (None: the zero state of a window's
        start), and the frames' first features (conv1's, and pooled) that the decoder's skips take."""
        m, cfg = self.model, self.cfg
        B, T, C, H, W = frames.shape
        pad = cfg.kernel // 2
        e1, e2 = m.enc1.hidden, m.enc2.hidden
        x = frames.reshape(B * T, C, H, W)
        full = torch.relu(m.conv1(x))  # (B*T, c1, H, W)
        pooled = F.max_pool2d(full, 2)  # (B*T, c1, H/2, W/2)
        feats = torch.relu(m.conv2(pooled))  # (B*T, c2, H/4, W/4)
        c2 = feats.shape[1]

        # E1's input half for every frame at once; no state half while the state is still zero
        w1x, w1h = _split(m.enc1, [c2, e1])
        z1 = F.conv2d(feats, w1x, m.enc1.gates.bias, padding=pad).reshape(B, T, 4 * e1, H // 4, W // 4)
        w2x, w2h = _split(m.enc2, [e1 + (2 if cfg.motion else 0), e2])
        if state is None:
            h1 = cell1 = frames.new_zeros(B, e1, H // 4, W // 4)
            h2 = cell2 = frames.new_zeros(B, e2, H // 8, W // 8)
        else:
            h1, cell1, h2, cell2 = state
        for t in range(T):
            zero = state is None and t == 0
            h1, cell1 = _gates(z1[:, t] if zero else z1[:, t] + F.conv2d(h1, w1h, padding=pad), cell1, e1)
            below = F.max_pool2d(h1, 2)
            if tiled is not None:
                below = torch.cat([below, tiled[:, t]], dim=1)
            z2 = (F.conv2d(below, w2x, m.enc2.gates.bias, padding=pad) if zero
                  else m.enc2.gates(torch.cat([below, h2], dim=1)))
            h2, cell2 = _gates(z2, cell2, e2)
        return (h1, cell1, h2, cell2), full, pooled

    def _decode(self, state: tuple[Tensor, ...], full: Tensor, pooled: Tensor, frames: Tensor, tiled: Tensor | None,
                base: Tensor | None) -> tuple[Tensor, Tensor]:
        """The n_out predicted frames from the encoder's state after the frames (B, T, C, H, W) (`_encode`'s
        results on them; `tiled` has their T motion rows first, then the n_out planned ones), and the latent."""
        m, cfg = self.model, self.cfg
        B, T, C, H, W = frames.shape
        n_out, pad = cfg.n_out, cfg.kernel // 2
        e1, d3h = m.enc1.hidden, m.dec3.hidden
        h1, cell1, h2, cell2 = state
        c1 = full.shape[1]
        latent = h2  # (B, e2, H/8, W/8)

        # the skips' halves of D2, D3 and the head are the same at every step
        skip16 = h1  # (B, e1, H/4, W/4)
        skip32 = pooled.reshape(B, T, c1, H // 2, W // 2)[:, -1]
        skip64 = full.reshape(B, T, c1, H, W)[:, -1]
        wy2, ws2, wh2 = _split(m.dec2, [e1, e1, e1])
        const2 = F.conv2d(skip16, ws2, m.dec2.gates.bias, padding=pad)
        w2 = torch.cat([wy2, wh2], dim=1)
        wy3, ws3, wh3 = _split(m.dec3, [d3h, c1, d3h])
        const3 = F.conv2d(skip32, ws3, m.dec3.gates.bias, padding=pad)
        w3 = torch.cat([wy3, wh3], dim=1)
        head = cast(nn.Conv2d, m.head)  # skip64=True: a Conv2d (checked in __init__)
        wyh, wsh = _split(head, [c1, c1])
        if base is not None and cfg.uses_base:   # the base frames' features, one per predicted frame, all at once
            feats64 = torch.relu(m.conv1(base.reshape(B * n_out, C, H, W)))
            const_heads = F.conv2d(feats64, wsh, head.bias, padding=1).reshape(B, n_out, -1, H, W)
        else:
            const_heads = F.conv2d(skip64, wsh, head.bias, padding=1)[:, None].expand(-1, n_out, -1, -1, -1)
        kept = base if base is not None and cfg.uses_base else frames[:, -1:].expand(-1, n_out, -1, -1, -1)
        d1 = (h2, cell2)
        hd2, cd2 = h1, cell1
        hd3 = cd3 = frames.new_zeros(B, d3h, H // 2, W // 2)
        out = []
        for step in range(n_out):
            d1 = m.dec1(None if tiled is None else tiled[:, T + step], d1)
            y = torch.relu(m.up1(m.bn1(d1[0])))  # (B, e1, H/4, W/4)
            hd2, cd2 = _gates(const2 + F.conv2d(torch.cat([y, hd2], dim=1), w2, padding=pad), cd2, e1)
            y = torch.relu(m.up2(m.bn2(hd2)))  # (B, d3, H/2, W/2)
            z3 = (const3 + F.conv2d(y, wy3, padding=pad) if step == 0
                  else const3 + F.conv2d(torch.cat([y, hd3], dim=1), w3, padding=pad))
            hd3, cd3 = _gates(z3, cd3, d3h)
            y = const_heads[:, step] + F.conv2d(torch.relu(m.up3(m.bn3(hd3))), wyh, padding=1)  # (B, C + 1, H, W)
            out.append(m.composite(y, kept[:, step], step))
        return torch.stack(out, dim=1), latent


class EncodeAhead(nn.Module):
    """`PromNetInference.encode_ahead` as a module of its own, for export: frames (and motion) → the 4 states."""

    def __init__(self, graph: PromNetInference) -> None:
        super().__init__()
        self.graph = graph
        self.eval()

    def forward(self, frames: Tensor, motion: Tensor | None = None) -> tuple[Tensor, ...]:
        return self.graph.encode_ahead(frames, motion)


class Finish(nn.Module):
    """`PromNetInference.finish` as a module of its own, for export."""

    def __init__(self, graph: PromNetInference) -> None:
        super().__init__()
        self.graph = graph
        self.eval()

    def forward(self, h1: Tensor, c1: Tensor, h2: Tensor, c2: Tensor, frames: Tensor, motion: Tensor | None = None,
                base: Tensor | None = None) -> tuple[Tensor, Tensor]:
        return self.graph.finish(h1, c1, h2, c2, frames, motion, base)


def inference_graph(model: nn.Module) -> nn.Module:
    """What `export` writes to ONNX for `model`: the rearranged graph where it applies, else the model itself."""
    if isinstance(model, PromNet) and model.cfg.skip64 and model.cfg.output == 'composite':
        return PromNetInference(model)
    return model
