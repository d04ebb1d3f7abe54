"""The model card: everything needed to run, trust and reproduce a shipped model, in one JSON file.

A card sits beside its files (`models/<name>/card.json`, `weights.safetensors`, `model.onnx`, and what other
inference backends need, e.g. an int8 ONNX or an OpenVINO IR) and names them by relative path with their sha256, so a
node can refuse a card whose files were swapped or truncated. `conditioning` says what else a model takes besides the
frames (the robot's motion, the ego-warped frame), in which units, frames and time step; empty for a model of frames
alone, and absent from the cards written before it. `backends` says which files each extra backend runs and
how its accuracy compared with float32 ONNX Runtime on held-out data. The tensor specs say what the ONNX file takes
and returns, so the model runs with ONNX Runtime alone. Cards and every file they name are data (JSON, safetensors,
ONNX protobuf, OpenVINO XML and raw weights): loading them never unpickles anything.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import re
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from prom_predictor.errors import ModelCardError

CARD_FORMAT = 'prom-model-card/1'
CONDITIONS = ('motion', 'base')   # the inputs besides the frames a card may name in `conditioning`, in input order
FLOW_BASE = 'optical_flow'   # conditioning.base.source of a base made from the frames (else the ego-warped frame)


@dataclass(frozen=True)
class TensorSpec:
    name: str
    shape: list[int | str]  # a str names a dynamic axis, e.g. 'batch'
    dtype: str  # 'float32'
    range: list[float]  # [low, high] of the values


@dataclass
class ModelCard:
    id: str  # '<name>-<first 12 hex of the weights sha256>'
    name: str
    arch: dict[str, Any]  # the architecture config the model is rebuilt from
    n_in: int
    n_out: int
    height: int
    width: int
    channels: int  # 1 = grey, 3 = RGB
    frame_period: float  # seconds between consecutive input (and predicted) frames
    latent_shape: list[int]
    weights: str  # relative path of the .safetensors file
    onnx: str  # relative path of the .onnx file ('' when none was exported)
    files: dict[str, str] = field(default_factory=dict)  # relative path -> sha256 of every file above
    inputs: list[TensorSpec] = field(default_factory=list)
    outputs: list[TensorSpec] = field(default_factory=list)
    training: dict[str, Any] = field(default_factory=dict)
    params: int = 0
    flops: int = 0  # per full n_in -> n_out prediction, batch 1 (multiply-adds counted as 2)
    evaluation: dict[str, Any] = field(default_factory=dict)
    # backend name -> {'files': [relative paths], 'accuracy': evaluate.accuracy_gate's verdict on held-out data}
    backends: dict[str, dict[str, Any]] = field(default_factory=dict)
    # input name ('motion', 'base') -> what it holds (export.conditioning); {} = conditioned on the frames alone
    conditioning: dict[str, dict[str, Any]] = field(default_factory=dict)
    format: str = CARD_FORMAT
    root: Path = field(default=Path('.'), compare=False, repr=False)  # the card's folder; not serialised

    def path(self, relative: str) -> Path:
        return self.root / relative

    @property
    def weights_path(self) -> Path:
        return self.path(self.weights)

    @property
    def onnx_path(self) -> Path:
        return self.path(self.onnx)

    def backend_files(self, backend: str) -> list[str]:
        """The relative paths a backend runs from ([] when the card has none for it)."""
        return list(self.backends.get(backend, {}).get('files', []))

    @property
    def base_from_frames(self) -> bool:
        """Its `base` is the frames extrapolated by optical flow, made by whoever runs it, not a conditioning input
        from the robot's motion (prom_predictor.baselines.flow_extrapolation)."""
        return self.conditioning.get('base', {}).get('source') == FLOW_BASE

    @property
    def flow_pairs(self) -> int:
        """The frame pairs a flow base's flow is averaged over (PromNetConfig.flow_pairs; 1 for cards before it)."""
        return int(self.arch.get('flow_pairs', 1))

    @property
    def ego_warped(self) -> bool:
        """Its `base` is the last frame warped along the planned ego-motion (needs camera_info and motion)."""
        return 'base' in self.conditioning and not self.base_from_frames

    @property
    def input_names(self) -> list[str]:
        """The model's inputs in order: 'frames', then what it is conditioned on ('motion', then 'base')."""
        return ['frames', *(name for name in CONDITIONS if name in self.conditioning)]

    def record_files(self) -> None:
        """Hash the weights, the ONNX file and every backend's files into `files`; derive `id` from the weights."""
        named = [self.weights, self.onnx, *(rel for b in self.backends for rel in self.backend_files(b))]
        self.files = {rel: sha256_file(self.path(rel)) for rel in named if rel}
        self.id = f'{self.name}-{self.files[self.weights][:12]}'

    def verify(self) -> None:
        """Every listed file exists and matches its hash; raises ModelCardError naming the first that does not."""
        for required in (self.weights, self.onnx, *(rel for b in self.backends for rel in self.backend_files(b))):
            if required and required not in self.files:
                raise ModelCardError(f'model card {self.root / "card.json"}: {required} has no sha256 in "files"')
        for rel, digest in self.files.items():
            p = self.path(rel)
            if not p.is_file():
                raise ModelCardError(f'model card {self.root / "card.json"} names {rel}, which does not exist at {p}')
            if sha256_file(p) != digest:
                raise ModelCardError(f'{p} does not match the sha256 in its model card (file replaced or damaged); '
                                     're-export the model or restore the file')

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        data.pop('root')
        return data

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write card.json atomically (temp file + rename), so a crash never leaves half a card."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix='.card-', dir=path.parent)
        with os.fdopen(fd, 'w') as f:
            json.dump(self.to_json(), f, indent=2)
            f.write('\n')
        os.chmod(tmp, 0o644)  # mkstemp makes it owner-only; a shipped card is read by every user
        os.replace(tmp, path)


# An absolute path where it stands alone or follows '=', a quote or a space: '/work/data/paper', '--data=/x/y'
_ABSOLUTE_PATH = re.compile(r'(?<![\w.~-])/(?:[\w.+@:-]+/)*([\w.+@:-]*)')


def without_machine_paths(value: Any) -> Any:
    """`value` (a card's JSON) with every absolute path, also inside commands, cut to its last component:
    '--data /work/data/paper' becomes '--data paper'. A card names its data by content (data.source), not by where
    it lay on the machine that trained it."""
    if isinstance(value, str):
        return _ABSOLUTE_PATH.sub(lambda m: m.group(1) or '.', value)
    if isinstance(value, dict):
        return {k: without_machine_paths(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [without_machine_paths(v) for v in value]
    return value


def sha256_file(path: str | os.PathLike[str]) -> str:
    h = hashlib.sha256()
    with open(path, 'rb') as f:
        for block in iter(lambda: f.read(1 << 20), b''):
            h.update(block)
    return h.hexdigest()


_REQUIRED = ('id', 'name', 'arch', 'n_in', 'n_out', 'height', 'width', 'channels', 'frame_period', 'latent_shape',
             'weights', 'onnx', 'files')


def load_card(path: str | os.PathLike[str], verify: bool = True) -> ModelCard:
    """Read a model card (a card.json file, or the folder holding one), check it, and check its files' hashes."""
    path = Path(path)
    if path.is_dir():
        path = path / 'card.json'
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise ModelCardError(f'no model card at {path}: pass the path of a card.json (see models/)') from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ModelCardError(f'cannot read model card {path}: {e}') from None
    if not isinstance(data, dict):
        raise ModelCardError(f'model card {path} is not a JSON object')
    if data.get('format', CARD_FORMAT) != CARD_FORMAT:
        raise ModelCardError(f'model card {path} has format {data.get("format")!r}; this version reads {CARD_FORMAT}')
    missing = [k for k in _REQUIRED if k not in data]
    if missing:
        raise ModelCardError(f'model card {path} lacks {", ".join(missing)}')
    known = set(ModelCard.__dataclass_fields__) - {'root'}
    try:
        card = ModelCard(**{k: v for k, v in data.items() if k in known}, root=path.parent)
        card.inputs = [TensorSpec(**t) for t in data.get('inputs', [])]
        card.outputs = [TensorSpec(**t) for t in data.get('outputs', [])]
    except TypeError as e:
        raise ModelCardError(f'model card {path}: malformed tensor spec ({e})') from None
    _check_values(card, path)
    if verify:
        card.verify()
    return card


def _check_values(card: ModelCard, path: Path) -> None:
    ints = {'n_in': card.n_in, 'n_out': card.n_out, 'height': card.height, 'width': card.width}
    for name, value in ints.items():
        if not isinstance(value, int) or value < 1:
            raise ModelCardError(f'model card {path}: {name} must be a positive integer, got {value!r}')
    if card.channels not in (1, 3):
        raise ModelCardError(f'model card {path}: channels must be 1 (grey) or 3 (RGB), got {card.channels!r}')
    fp = card.frame_period
    if not isinstance(fp, int | float) or not math.isfinite(fp) or fp <= 0:
        raise ModelCardError(f'model card {path}: frame_period must be a positive number of seconds, got {fp!r}')
    if not card.latent_shape or not all(isinstance(d, int) and d > 0 for d in card.latent_shape):
        raise ModelCardError(f'model card {path}: latent_shape must be positive integers, got {card.latent_shape!r}')
    if not isinstance(card.conditioning, dict) or set(card.conditioning) - set(CONDITIONS) or not all(
            isinstance(c, dict) for c in card.conditioning.values()):
        raise ModelCardError(f'model card {path}: "conditioning" must map inputs among {", ".join(CONDITIONS)} to '
                             f'what they hold, got {card.conditioning!r}')
    if card.ego_warped and 'motion' not in card.conditioning:
        raise ModelCardError(f'model card {path}: conditioned on "base" (the ego-warped frame) but not on "motion", '
                             'which that frame is warped by')
    if not isinstance(card.backends, dict) or not all(
            isinstance(b, dict) and isinstance(b.get('files', []), list) for b in card.backends.values()):
        raise ModelCardError(f'model card {path}: "backends" must map backend names to {{"files": [...], ...}}')
    for name in card.backends:
        for rel in card.backend_files(name):
            if not isinstance(rel, str) or Path(rel).is_absolute() or '..' in Path(rel).parts:
                raise ModelCardError(f'model card {path}: backend {name} names {rel!r}; files must be relative '
                                     'paths inside the model folder')
