"""The one configuration of the replay node: defaults here, ROS parameters declared from it, YAML in
prom_bringup/config/camera_replay.yaml (what the stack changes), the README table generated from it."""
from __future__ import annotations

from dataclasses import dataclass, field

from prom_common.params import param

from camera_replay.frames import OUTPUT_ENCODINGS
from camera_replay.sources import SOURCES

SOURCE_FPS = -1.0   # `fps` value meaning "the source's own frame rate"


@dataclass
class ReplayConfig:
    source: str = field(default='', metadata=param(
        'Video file, image folder, ARM-layout folder or rosbag2 (folder, .mcap or .db3) to play', read_only=True))
    source_kind: str = field(default='auto', metadata=param(
        'Kind of source; auto detects it from the path', choices=('auto', *SOURCES), read_only=True))
    topic: str = field(default='', metadata=param(
        "rosbag2 sources: the image topic to play, sensor_msgs/Image or CompressedImage (a raw name finds its "
        "'/compressed' too; '' = the bag's only image topic)", read_only=True))
    republish_compressed: bool = field(default=False, metadata=param(
        'Bags of CompressedImage: also publish the compressed messages as recorded on camera/image_raw/compressed '
        '(camera/image_raw always gets them decoded)', read_only=True))
    select: str = field(default='', metadata=param(
        "ARM folders: fnmatch pattern on '<environment>/<trajectory_type>/<video>' choosing the videos "
        "('' = all, in name order)", read_only=True))
    rate: float = field(default=1.0, metadata=param(
        'Playback speed multiplier (2.0 = twice as fast)', min=0.01, max=100.0, read_only=True))
    fps: float = field(default=SOURCE_FPS, metadata=param(
        'Frames per second to play at, re-timing every frame as index / fps; -1 = the source\'s own rate '
        '(container, manifest, bag stamps; image folders 30)', read_only=True))
    loop: bool = field(default=False, metadata=param(
        'Play the source again from the start when it ends (stamps keep increasing across loops)', read_only=True))
    start_offset: float = field(default=0.0, metadata=param(
        'Seconds of the source skipped at the start of every pass', min=0.0, read_only=True))
    publish_clock: bool = field(default=False, metadata=param(
        'Publish /clock (rosgraph_msgs/Clock) with each frame so use_sim_time nodes follow the replay',
        read_only=True))
    encoding: str = field(default='passthrough', metadata=param(
        'Output encoding: passthrough = as the source has it (videos bgr8); mono8 = grayscale',
        choices=OUTPUT_ENCODINGS, read_only=True))
    width: int = field(default=0, metadata=param(
        'Resize to this width in pixels (0 = keep; with height 0 too, the source size)', min=0, max=16384,
        read_only=True))
    height: int = field(default=0, metadata=param(
        'Resize to this height in pixels (0 = keep the aspect ratio of width, or the source size)', min=0,
        max=16384, read_only=True))
    frame_id: str = field(default='', metadata=param(
        "header.frame_id ('' = the source's own: recorded in a bag, the manifest's camera, else "
        "camera_optical_frame)", read_only=True))
    camera_k: list[float] = field(default_factory=list, metadata=param(
        'CameraInfo K, 9 numbers row-major at the source size ([] = from the ARM manifest or bag, else '
        'uncalibrated, all zeros)', read_only=True))
    camera_d: list[float] = field(default_factory=list, metadata=param(
        'CameraInfo distortion coefficients (used with camera_k)', read_only=True))
    distortion_model: str = field(default='plumb_bob', metadata=param(
        'CameraInfo distortion model (used with camera_k)', read_only=True))
    qos_depth: int = field(default=10, metadata=param(
        'History depth of the image and camera_info publishers (KEEP_LAST)', min=1, max=10000, read_only=True))
    qos_reliability: str = field(default='reliable', metadata=param(
        'Reliability of the publishers (REP-2003: drivers publish reliable)', choices=('reliable', 'best_effort'),
        read_only=True))
    decode_ahead: int = field(default=0, metadata=param(
        'Frames decoded ahead in a thread of their own (0 = decode between frames: least jitter; raise it when '
        'decoding one frame takes near a frame period, e.g. big videos at high rates)', min=0, max=64,
        read_only=True))
    wait_for_subscribers: int = field(default=0, metadata=param(
        'Hold the first frame until this many subscribers match /camera/image_raw, then up to 2 s more until as many '
        '(or all the graph shows) match camera_info and /clock (so none miss the start)',
        min=0, max=1000, read_only=True))

    def validate(self) -> None:
        if not self.source:
            raise ValueError("parameter 'source' is empty: give a video, image folder, ARM folder or rosbag2 "
                             '(-p source:=PATH)')
        if self.fps != SOURCE_FPS and not self.fps > 0:
            raise ValueError(f"parameter 'fps': {self.fps:g} is not a frame rate: give a positive number of frames "
                             "per second, or -1 for the source's own rate")
        if self.height and not self.width:
            raise ValueError("parameter 'height' is set without 'width': set both, or width alone to keep the "
                             'aspect ratio')
        if self.camera_k and len(self.camera_k) != 9:
            raise ValueError(f"parameter 'camera_k' has {len(self.camera_k)} numbers: K is 3×3, give 9 (row-major)")
        if self.camera_d and not self.camera_k:
            raise ValueError("parameter 'camera_d' is set without 'camera_k': give the intrinsics too")

    @property
    def fps_override(self) -> float | None:
        return None if self.fps == SOURCE_FPS else self.fps
