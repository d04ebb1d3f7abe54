"""PROM-Net: the paper's ConvLSTM encoder–forecaster that predicts the next frames of a camera stream.

Per input frame two convolutions and two ConvLSTM layers encode 64×64 down to the 32×8×8 latent handed to the
controller; an encoder–forecaster decoder (Shi et al. 2015: three ConvLSTMs whose states start from the encoder's,
unrolled n_out steps with no frame fed back) and transposed convolutions draw the frames, with skip connections from
the encoder. Two additions where the paper is silent, both measured in docs/prom_net.md: a full-size skip (`skip64`)
and a composite output (a mask chooses per pixel between the last input frame and a drawn value); `skip64=False,
output='frame'` is the paper's text. `width_mult` scales every channel count, `channels=3` makes it RGB. With
`motion`, the model is told how the camera's robot moves (its measured velocity over the input frames, its planned
velocity over the predicted ones), tiled into the 8×8 bottleneck as CDNA and SAVP tile actions. With `ego_warp` as
well, each predicted frame is composited against the last frame warped by the planned ego-motion (prom_predictor.
ego_warp: the ground-plane homography of the camera model, computed outside the network from the camera the frames
come from), and the full-size skip reads that warped frame: the network only has to draw what the warp gets wrong,
the movers. With `flow_base` instead (a still or a moving camera, no motion needed), the frame composited against
is the last frame extrapolated by dense optical flow (prom_predictor.baselines.flow_extrapolation, computed outside
the network from the frames): sub-pixel motion, which the drawn frames blur, comes from the flow, and the network
draws where the flow goes wrong. Plain torch."""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, fields
from typing import TYPE_CHECKING, Any

import torch
from torch import Tensor, nn

if TYPE_CHECKING:
    from prom_predictor.model_card import ModelCard


OUTPUTS = ('frame', 'composite')
MOTION_SCALE = (0.3, 1.0)   # m/s, rad/s: the robot's (v, w) divided by these is about ±1 (prom_sim's ego: 0.3, 2)


@dataclass
class PromNetConfig:
    arch: str = 'prom_net'
    n_in: int = 10  # input frames (1 s of history at 10 Hz)
    n_out: int = 10  # predicted frames
    height: int = 64
    width: int = 64
    channels: int = 1  # 1 = grey (the paper), 3 = RGB
    width_mult: float = 1.0  # multiplier on every channel count below
    conv1: int = 8  # first convolution: 3×3, then max-pool /2
    conv2: int = 16  # second convolution: 5×5 stride 2
    enc1: int = 16  # ConvLSTM E1 at H/4 (its state seeds D2)
    enc2: int = 32  # ConvLSTM E2 at H/8: the latent (seeds D1)
    dec3: int = 8  # ConvLSTM D3 at H/2
    kernel: int = 5  # ConvLSTM kernels
    skip64: bool = True  # also skip the first convolution's full-size features into a 3×3 output convolution
    output: str = 'composite'  # 'frame': the decoder draws each frame (the paper); 'composite': see the module doc
    motion: bool = False  # conditioned on the robot's (v, w) per frame: measured over the inputs, planned after
    ego_warp: bool = False  # composite against the ego-warped last frame (a `base` input); needs motion, composite
    flow_base: bool = False  # composite against the flow-extrapolated last frame (a `base` made from the frames)
    flow_pairs: int = 1  # the flow base's flow averaged over the last frame against each of this many before it
    mask_calibration: bool = False  # a gain and a shift per predicted frame on the mask's logit (--calibrate-mask)

    def ch(self, n: int) -> int:
        return max(1, round(n * self.width_mult))

    @property
    def uses_base(self) -> bool:
        """The composite is against a `base` input (ego-warped or flow-extrapolated), not the last frame."""
        return self.ego_warp or self.flow_base

    @property
    def latent_shape(self) -> list[int]:
        return [self.ch(self.enc2), self.height // 8, self.width // 8]

    def validate(self) -> None:
        if self.height % 8 or self.width % 8:
            raise ValueError(f'frame size must be a multiple of 8, got {self.height}×{self.width}')
        if self.channels not in (1, 3):
            raise ValueError(f'channels must be 1 (grey) or 3 (RGB), got {self.channels}')
        if self.n_in < 1 or self.n_out < 1 or self.width_mult <= 0:
            raise ValueError('n_in, n_out and width_mult must be positive')
        if self.output not in OUTPUTS:
            raise ValueError(f'output must be one of {", ".join(OUTPUTS)}, got {self.output!r}')
        if self.ego_warp and not (self.motion and self.output == 'composite' and self.skip64):
            raise ValueError('ego_warp needs motion, the composite output and skip64')
        if self.flow_base and (self.ego_warp or self.motion or self.output != 'composite' or not self.skip64
                               or self.n_in < 2):
            raise ValueError('flow_base needs the composite output, skip64 and two input frames or more (the flow '
                             'is taken between the last two), and excludes motion and ego_warp')
        if self.flow_pairs != 1 and not (self.flow_base and 1 <= self.flow_pairs < self.n_in):
            raise ValueError(f'flow_pairs {self.flow_pairs}: needs flow_base, and 1 ≤ flow_pairs < n_in')
        if self.mask_calibration and self.output != 'composite':
            raise ValueError('mask_calibration needs the composite output (it calibrates the mask)')


@dataclass
class FcLstmConfig:
    """Srivastava et al. (2015) future predictor: flattened frames → LSTM encoder → LSTM decoder → frames."""

    arch: str = 'fc_lstm'
    n_in: int = 10
    n_out: int = 10
    height: int = 64
    width: int = 64
    channels: int = 1
    hidden: int = 1024  # one LSTM layer each side; see docs/prom_net.md for why this size

    @property
    def latent_shape(self) -> list[int]:
        return [self.hidden]

    def validate(self) -> None:
        if self.channels not in (1, 3) or self.hidden < 1 or self.n_in < 1 or self.n_out < 1:
            raise ValueError('fc_lstm needs channels 1 or 3 and positive hidden, n_in, n_out')


class ConvLSTMCell(nn.Module):
    """One ConvLSTM layer (Shi et al. 2015, without peepholes): all four gates from one convolution of [x, h]."""

    def __init__(self, in_ch: int, hidden: int, kernel: int) -> None:
        super().__init__()
        self.hidden = hidden
        self.gates = nn.Conv2d(in_ch + hidden, 4 * hidden, kernel, padding=kernel // 2)

    def forward(self, x: Tensor | None, state: tuple[Tensor, Tensor]) -> tuple[Tensor, Tensor]:
        h, c = state  # (B, hidden, H, W) each
        z = self.gates(h if x is None else torch.cat([x, h], dim=1))  # gates i, f, o, g along the channels
        # one sigmoid over i, f, o, and split sizes that are constants: in the exported graph a few nodes per cell
        # instead of a chain of shape arithmetic and a slice per gate
        sig, g = torch.split(z, [3 * self.hidden, self.hidden], dim=1)
        i, f, o = torch.split(torch.sigmoid(sig), self.hidden, dim=1)
        c = f * c + i * torch.tanh(g)
        h = o * torch.tanh(c)
        return h, c


class PromNet(nn.Module):
    def __init__(self, cfg: PromNetConfig) -> None:
        super().__init__()
        cfg.validate()
        self.cfg = cfg
        c1, c2, e1, e2, d3 = (cfg.ch(n) for n in (cfg.conv1, cfg.conv2, cfg.enc1, cfg.enc2, cfg.dec3))
        k = cfg.kernel
        self.conv1 = nn.Conv2d(cfg.channels, c1, 3, padding=1)
        self.conv2 = nn.Conv2d(c1, c2, 5, stride=2, padding=2)
        self.enc1 = ConvLSTMCell(c2, e1, k)
        m = 2 if cfg.motion else 0  # (v, w) tiled over the 8×8 bottleneck, into E2 and D1
        self.enc2 = ConvLSTMCell(e1 + m, e2, k)
        # Forecaster: D1 has no input (Shi et al.) but the planned motion, D2/D3 read the upsampled layer below plus
        # the encoder skip.
        self.dec1 = ConvLSTMCell(m, e2, k)
        self.bn1 = nn.BatchNorm2d(e2)
        self.up1 = nn.ConvTranspose2d(e2, e1, 4, stride=2, padding=1)
        self.dec2 = ConvLSTMCell(e1 + e1, e1, k)
        self.bn2 = nn.BatchNorm2d(e1)
        self.up2 = nn.ConvTranspose2d(e1, d3, 4, stride=2, padding=1)
        self.dec3 = ConvLSTMCell(d3 + c1, d3, k)
        self.bn3 = nn.BatchNorm2d(d3)
        out_ch = cfg.channels + (cfg.output == 'composite')  # + the mask's logit
        if cfg.skip64:
            self.up3 = nn.ConvTranspose2d(d3, c1, 4, stride=2, padding=1)
            self.head: nn.Module = nn.Conv2d(c1 + c1, out_ch, 3, padding=1)
        else:
            self.up3 = nn.ConvTranspose2d(d3, out_ch, 4, stride=2, padding=1)
            self.head = nn.Identity()
        if cfg.uses_base:
            self.trust_base()
        if cfg.mask_calibration:   # the identity until fitted: logit · gain[k] + shift[k] for predicted frame k
            self.mask_gain = nn.Parameter(torch.ones(cfg.n_out))
            self.mask_shift = nn.Parameter(torch.zeros(cfg.n_out))

    def calibration_parameters(self) -> list[nn.Parameter]:
        """What `train --calibrate-mask` fits, everything else frozen: how far to trust the mask at each horizon."""
        return [self.mask_gain, self.mask_shift] if self.cfg.mask_calibration else []

    def trust_base(self) -> None:
        """Start by trusting the base (the mask's bias at 4: it keeps ≈ 0.98 of the base everywhere): the network
        learns where the base is wrong."""
        assert self.cfg.uses_base and isinstance(self.head, nn.Conv2d) and self.head.bias is not None
        with torch.no_grad():
            self.head.bias[self.cfg.channels:] = 4.0

    def forward(self, frames: Tensor, motion: Tensor | None = None, base: Tensor | None = None
                ) -> tuple[Tensor, Tensor]:
        """frames (B, n_in, C, H, W) in [0, 1] → predicted (B, n_out, C, H, W) in [0, 1], latent (B, 32, H/8, W/8).
        motion (B, n_in + n_out, 2): the robot's (v, w) in m/s and rad/s, measured while each input frame was taken,
        then planned on the way to each predicted one (required with cfg.motion, else ignored). base (B, n_out, C, H,
        W): the last frame warped to each predicted frame's planned pose (required with cfg.ego_warp), or extrapolated
        by optical flow (with cfg.flow_base). Pass the conditions by name (export.input_names gives a card's)."""
        B, T, C, H, W = frames.shape
        tiled = self.checked_conditions(frames, motion, base)
        # The two convolutions do not depend on time: run them on all frames at once.
        x = frames.reshape(B * T, C, H, W)
        full = torch.relu(self.conv1(x))  # (B*T, c1, H, W)
        pooled = nn.functional.max_pool2d(full, 2)  # (B*T, c1, H/2, W/2)
        feats = torch.relu(self.conv2(pooled))  # (B*T, c2, H/4, W/4)
        feats = feats.reshape(B, T, *feats.shape[1:])
        s1 = self._zeros(frames, self.enc1.hidden, H // 4, W // 4)
        s2 = self._zeros(frames, self.enc2.hidden, H // 8, W // 8)
        for t in range(T):
            s1 = self.enc1(feats[:, t], s1)
            below = nn.functional.max_pool2d(s1[0], 2)   # (B, e1, H/8, W/8)
            s2 = self.enc2(below if tiled is None else torch.cat([below, tiled[:, t]], dim=1), s2)
        latent = s2[0]  # (B, e2, H/8, W/8): the encoder state after the last input frame
        skip16 = s1[0]  # (B, e1, H/4, W/4)
        skip32 = pooled.reshape(B, T, *pooled.shape[1:])[:, -1]  # (B, c1, H/2, W/2)
        skip64 = full.reshape(B, T, *full.shape[1:])[:, -1]  # (B, c1, H, W)
        if base is not None and self.cfg.uses_base:   # the base frames' features instead, one per predicted frame
            warped = torch.relu(self.conv1(base.reshape(B * self.cfg.n_out, C, H, W)))
            warped = warped.reshape(B, self.cfg.n_out, *warped.shape[1:])
        d1, d2 = s2, s1  # forecaster states start from the encoder's
        d3 = self._zeros(frames, self.dec3.hidden, H // 2, W // 2)
        out = []
        for k in range(self.cfg.n_out):
            d1 = self.dec1(None if tiled is None else tiled[:, T + k], d1)
            y = torch.relu(self.up1(self.bn1(d1[0])))  # (B, e1, H/4, W/4)
            d2 = self.dec2(torch.cat([y, skip16], dim=1), d2)
            y = torch.relu(self.up2(self.bn2(d2[0])))  # (B, d3, H/2, W/2)
            d3 = self.dec3(torch.cat([y, skip32], dim=1), d3)
            y = self.up3(self.bn3(d3[0]))
            if self.cfg.skip64:  # (B, c1, H, W) + the last (or warped) frame's features → (B, C[+1], H, W)
                y = self.head(torch.cat([torch.relu(y), warped[:, k] if self.cfg.uses_base else skip64], dim=1))
            if self.cfg.output == 'composite':
                out.append(self.composite(y, base[:, k] if base is not None and self.cfg.uses_base
                                          else frames[:, -1], k))
            else:
                out.append(torch.sigmoid(y))  # (B, C, H, W)
        return torch.stack(out, dim=1), latent

    def composite(self, y: Tensor, kept: Tensor, k: int) -> Tensor:
        """Predicted frame k from the head's output y (B, C + 1, H, W): mask · kept (the last frame, or the base)
        + (1 − mask) · the drawn frame, the mask's logit calibrated for horizon k where the model has that."""
        C = self.cfg.channels
        logit = y[:, C:]
        if self.cfg.mask_calibration:
            logit = logit * self.mask_gain[k] + self.mask_shift[k]
        mask = torch.sigmoid(logit)
        return mask * kept + (1 - mask) * torch.sigmoid(y[:, :C])

    def checked_conditions(self, frames: Tensor, motion: Tensor | None, base: Tensor | None) -> Tensor | None:
        """ValueError unless the model gets the conditions it takes, in their shapes; the motion tiled over the 8×8
        bottleneck (B, T + n_out, 2, H/8, W/8), or None for a model without motion."""
        B, T, C, H, W = frames.shape
        if self.cfg.uses_base and (base is None or base.shape != (B, self.cfg.n_out, C, H, W)):
            raise ValueError(f'this model composites against the {"ego-warped" if self.cfg.ego_warp else "flow"} '
                             f'last frame: pass base (B, {self.cfg.n_out}, {C}, {H}, {W})')
        if not self.cfg.motion:
            return None
        if motion is None or motion.shape != (B, T + self.cfg.n_out, 2):
            raise ValueError(f'this model is conditioned on motion: pass (B, {T + self.cfg.n_out}, 2) (v, w)')
        return self.tile_motion(motion, H, W)

    @staticmethod
    def tile_motion(motion: Tensor, height: int, width: int) -> Tensor:
        """motion (B, T, 2) → (B, T, 2, H/8, W/8): each row scaled to about ±1 and spread over the 8×8 bottleneck."""
        return (motion / motion.new_tensor(MOTION_SCALE))[..., None, None].expand(-1, -1, -1, height // 8, width // 8)

    @staticmethod
    def _zeros(like: Tensor, ch: int, h: int, w: int) -> tuple[Tensor, Tensor]:
        z = like.new_zeros(like.shape[0], ch, h, w)
        return z, z


class FcLstm(nn.Module):
    """The paper's comparison: an LSTM over flattened frames, the decoder seeded with the encoder's state and unrolled
    without input (Srivastava's unconditioned future predictor), a linear read-out with a sigmoid per frame."""

    def __init__(self, cfg: FcLstmConfig) -> None:
        super().__init__()
        cfg.validate()
        self.cfg = cfg
        d = cfg.channels * cfg.height * cfg.width
        self.encoder = nn.LSTMCell(d, cfg.hidden)
        self.decoder = nn.LSTMCell(1, cfg.hidden)  # a constant zero input: unconditioned
        self.readout = nn.Linear(cfg.hidden, d)

    def forward(self, frames: Tensor) -> tuple[Tensor, Tensor]:
        B, T, C, H, W = frames.shape
        x = frames.reshape(B, T, C * H * W)
        h = c = x.new_zeros(B, self.cfg.hidden)
        for t in range(T):
            h, c = self.encoder(x[:, t], (h, c))
        latent = h  # (B, hidden)
        zero = x.new_zeros(B, 1)
        out = []
        for _ in range(self.cfg.n_out):
            h, c = self.decoder(zero, (h, c))
            out.append(torch.sigmoid(self.readout(h)).reshape(B, C, H, W))
        return torch.stack(out, dim=1), latent


ARCHS: dict[str, tuple[type, type[nn.Module]]] = {
    'prom_net': (PromNetConfig, PromNet),
    'fc_lstm': (FcLstmConfig, FcLstm),
}


def config_from_dict(arch: dict[str, Any]) -> PromNetConfig | FcLstmConfig:
    """Rebuild a config from its dict form (a model card's or checkpoint's `arch`); unknown keys are an error."""
    name = arch.get('arch', 'prom_net')
    if name not in ARCHS:
        raise ValueError(f'unknown architecture {name!r}; known: {", ".join(ARCHS)}')
    cls = ARCHS[name][0]
    known = {f.name for f in fields(cls)}
    extra = set(arch) - known
    if extra:
        raise ValueError(f'{name} config has unknown fields {sorted(extra)}')
    cfg: PromNetConfig | FcLstmConfig = cls(**arch)
    return cfg


def build_model(cfg: PromNetConfig | FcLstmConfig) -> nn.Module:
    return ARCHS[cfg.arch][1](cfg)


def config_to_dict(cfg: PromNetConfig | FcLstmConfig) -> dict[str, Any]:
    return json.loads(json.dumps(asdict(cfg)))


def count_params(model: nn.Module) -> int:
    return sum(p.numel() for p in model.parameters())


def count_flops(model: nn.Module, n_in: int, channels: int, height: int, width: int) -> int:
    """FLOPs of one full prediction at batch 1 (a multiply-add counts 2) as torch runs it: every convolution and
    matrix product torch's FlopCounterMode sees (element-wise gate maths excluded)."""
    from torch.utils.flop_counter import FlopCounterMode

    was_training = model.training
    model.eval()
    try:
        with torch.no_grad(), FlopCounterMode(display=False) as counter:
            cfg = getattr(model, 'cfg', None)
            n_out = int(getattr(cfg, 'n_out', 0))
            conditions = {}
            if getattr(cfg, 'motion', False):
                conditions['motion'] = torch.zeros(1, n_in + n_out, 2)
            if getattr(cfg, 'uses_base', False):
                conditions['base'] = torch.zeros(1, n_out, channels, height, width)
            model(torch.zeros(1, n_in, channels, height, width), **conditions)
    finally:
        model.train(was_training)
    return int(counter.get_total_flops())


def load_model(card: ModelCard) -> nn.Module:
    """The model a card describes, built from `card.arch`, weights from its safetensors file (no pickle), eval mode.
    `forward(frames)` takes (B, n_in, C, H, W) in [0, 1] and returns (predicted (B, n_out, C, H, W), latent)."""
    from safetensors.torch import load_file

    from prom_predictor.errors import ModelCardError

    try:
        cfg = config_from_dict(card.arch)
    except (TypeError, ValueError) as e:
        raise ModelCardError(f'model card {card.root / "card.json"}: bad "arch": {e}') from None
    model = build_model(cfg)
    try:
        state = load_file(str(card.weights_path))
        model.load_state_dict(state)
    except (OSError, RuntimeError) as e:
        raise ModelCardError(f'cannot load weights {card.weights_path} for {cfg.arch}: {e}') from None
    return model.eval()
