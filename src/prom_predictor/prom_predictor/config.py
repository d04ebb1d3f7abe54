"""The prom_predictor node's settings: one dataclass, declared as ROS parameters by the node, set by
prom_bringup/config/prom_predictor.yaml (what the stack changes), tabulated in docs/prom_predictor.md. Plain Python."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from prom_common.camera import mounting_field
from prom_common.params import param

from prom_predictor.errors import ModelCardError
from prom_predictor.inference import AUTO, BACKENDS, MODEL_FREE, model_free_card
from prom_predictor.model_card import ModelCard, load_card

DEFAULT_MODEL = Path('models') / 'prom_net_small_arm' / 'card.json'   # the shipped model: the node's default
IMAGE_TRANSPORTS = ('raw', 'compressed')


@dataclass
class ModelFreeConfig:
    """The frame contract of a backend that needs no model (a model card states its own); defaults: the shipped
    model's, so the planner's defaults fit either."""
    n_in: int = field(default=10, metadata=param(
        'Model-free backends: frames each prediction is made from', min=2, max=100, read_only=True))
    n_out: int = field(default=10, metadata=param(
        'Model-free backends: frames predicted (the horizon)', min=1, max=100, read_only=True))
    frame_period: float = field(default=0.1, metadata=param(
        'Model-free backends: seconds between input (and predicted) frames', min=0.001, max=10.0, read_only=True))
    width: int = field(default=64, metadata=param(
        'Model-free backends: frame width the camera images are resized to', min=16, max=4096, read_only=True))
    height: int = field(default=64, metadata=param(
        'Model-free backends: frame height', min=16, max=4096, read_only=True))
    grey: bool = field(default=True, metadata=param(
        'Model-free backends: grey frames (mono8 predictions); false = RGB (rgb8)', read_only=True))


@dataclass
class PredictorConfig:
    model: str = field(default='', metadata=param(
        "Model card (card.json or its folder); '' = the shipped models/prom_net_small_arm", read_only=True))
    backend: str = field(default=AUTO, metadata=param(
        'Inference backend; auto = time the backends whose accuracy the model card vouches for on this CPU at '
        'start-up and take the fastest (changing it reloads the model); optical_flow needs no model (model_free.*, '
        'read at start-up)', choices=(AUTO, *BACKENDS)))
    threads: int = field(default=2, metadata=param('Inference threads (changing it reloads the model)', min=1, max=64))
    image_transport: str = field(default='raw', metadata=param(
        "How images arrive, as image_transport names it: raw = sensor_msgs/Image on camera/image_raw; compressed = "
        'sensor_msgs/CompressedImage (jpeg, png) on camera/image_raw/compressed, decoded by OpenCV',
        choices=IMAGE_TRANSPORTS, read_only=True))
    reliability: str = field(default='best_effort', metadata=param(
        'Image subscription reliability (REP-2003: sensor data is best effort)', choices=('best_effort', 'reliable'),
        read_only=True))
    depth: int = field(default=5, metadata=param('Image subscription queue depth', min=1, max=100, read_only=True))
    predict_rate: float = field(default=0.0, metadata=param(
        'Predictions per second; 0 = one per newly resampled frame once the buffer is full', min=0.0, max=100.0))
    max_gap: float = field(default=0.25, metadata=param(
        'Longest stamp gap (s) bridged by holding the last frame; a longer gap resets the buffer', min=0.0, max=60.0))
    float_max: float = field(default=1.0, metadata=param(
        '32FC1 value shown as white (pixels are divided by it, then clipped to [0, 1])', min=1e-6, max=1e6))
    publish_filmstrip: bool = field(default=True, metadata=param(
        'Publish prom/prediction_image (inputs and predictions side by side, mono8)'))
    self_evaluation: bool = field(default=True, metadata=param(
        'Score each prediction, and copy-last on the same frames, per horizon (SSIM/PSNR) once the real frames '
        'arrive'))
    fallback_to_copy_last: bool = field(default=True, metadata=param(
        "At each horizon where the model's running mean SSIM (self_evaluation, over stats_window) is below "
        "copy-last's, publish the newest input frame instead (Prediction.held_last says where): on footage it does "
        'not know, the node then does no worse than doing nothing; the model keeps being scored and takes over again '
        'where it does better'))
    fallback_min_scores: int = field(default=10, metadata=param(
        'Scores a horizon needs before fallback_to_copy_last judges it', min=1, max=100000))
    diagnostics_period: float = field(default=1.0, metadata=param(
        'Seconds between /diagnostics messages', min=0.1, max=60.0))
    input_timeout: float = field(default=2.0, metadata=param(
        'No image for this long (node clock) → diagnostics WARN', min=0.1, max=3600.0))
    stats_window: int = field(default=200, metadata=param(
        'Predictions the latency percentiles and SSIM/PSNR means are taken over', min=10, max=100000))
    motion_timeout: float = field(default=0.5, metadata=param(
        "Models conditioned on motion: odometry farther than this (s) from an input frame's stamp, or a velocity plan "
        "stamped farther than this from the newest frame's, is not used; zeros (standing still) stand in, and "
        'diagnostics say so', min=0.01, max=10.0))
    # the camera's mounting, as mpc_planner declares it (the same names and defaults): an ego-warp model warps the
    # last frame through it and camera_info's intrinsics
    camera_height: float = mounting_field('camera_height', 'Ego-warp models: ')
    camera_pitch: float = mounting_field('camera_pitch', 'Ego-warp models: ')
    camera_x_offset: float = mounting_field('camera_x_offset', 'Ego-warp models: ')
    model_free: ModelFreeConfig = field(default_factory=ModelFreeConfig)

    def validate(self) -> None:
        if self.model and not self.model.strip():
            raise ValueError("parameter 'model': a blank path; leave it '' for the shipped model or name a card.json")


def open_card(config: PredictorConfig) -> ModelCard:
    """The card the node runs: the model card `model` names, or, for a model-free backend, one made from
    `model_free` (no files; `model` is not read)."""
    if config.backend in MODEL_FREE:
        m = config.model_free
        return model_free_card(config.backend, m.n_in, m.n_out, m.frame_period, m.width, m.height, 1 if m.grey else 3)
    return load_card(resolve_model_path(config.model))


def resolve_model_path(model: str, share_dir: Path | None = None, search_from: Path | None = None) -> Path:
    """The card a `model` parameter names. '' → DEFAULT_MODEL under the package's share dir
    (share/prom_predictor/models/..., where a ROS install puts it) and, failing that, under the repository's models/
    folder (found by walking up from this source file, as in a --symlink-install workspace)."""
    if model:
        return Path(model).expanduser()
    candidates = []
    share = share_dir if share_dir is not None else _share_dir()
    if share is not None:
        candidates.append(share / DEFAULT_MODEL)
    start = (search_from or Path(__file__)).resolve()
    candidates += [parent / DEFAULT_MODEL for parent in start.parents]
    for card in candidates:
        if card.is_file():
            return card
    raise ModelCardError(f'no shipped model found ({DEFAULT_MODEL} under {share or "the package share dir"} or any '
                         f'folder above {start.parent}); train and export one (`ros2 run prom_predictor train`, then '
                         "`export`) or set the parameter model:=<path to card.json>")


def _share_dir() -> Path | None:
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:
        return None
    try:
        return Path(get_package_share_directory('prom_predictor'))
    except (PackageNotFoundError, ValueError):
        return None
