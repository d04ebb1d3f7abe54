"""The MuJoCo scene both the dataset generator and the closed-loop environment are built on.

`SceneSpec` says what is in it (environment style, robots and their start poses, the camera and which robot carries
it); `Scene` compiles it to MJCF and offers what both users need: poses, wheel commands from (v, omega), stepping,
contacts between robots, rendering the camera, moving the clutter. Rendering uses MuJoCo's offscreen renderer with
shadows only where the environment asks for them and multisampling off (about 5 ms per 320×240 frame on llvmpipe).
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import mujoco
import numpy as np
from prom_common.camera import CameraModel

from .camera import mujoco_xyaxes, sim_camera
from .environments import EnvironmentStyle, Light
from .errors import RenderError
from .gl import render_failure_hint
from .robot import BASE_RADIUS, actuators_xml, robot_xml, wheel_speeds

PHYSICS_TIMESTEP = 0.002  # s
HIDDEN_GROUP = 3  # geoms of the robot carrying the camera: not rendered by its own camera
FLOOR_HALF_SIZE = 30.0


@dataclass(frozen=True)
class RobotSpec:
    name: str
    pose: tuple[float, float, float]  # x, y, yaw in the world
    rgba: tuple[float, float, float, float] | None = None  # None: the environment's mover colour


@dataclass(frozen=True)
class SceneSpec:
    style: EnvironmentStyle
    robots: tuple[RobotSpec, ...]
    camera: CameraModel = field(default_factory=sim_camera)
    camera_on: str | None = None  # None: a static observer at the world origin; else the robot carrying the camera
    seed: int = 0  # clutter placement and drift


def _f(values: tuple[float, ...] | list[float] | np.ndarray) -> str:
    return ' '.join(f'{float(v):.6g}' for v in values)


def _light_xml(light: Light) -> str:
    attrs = (f'pos="{_f(light.pos)}" dir="{_f(light.dir)}" diffuse="{_f(light.diffuse)}" specular="0.1 0.1 0.1" '
             f'castshadow="{"true" if light.castshadow else "false"}"')
    if light.kind == 'spot':
        return f'<light type="spot" {attrs} cutoff="{light.cutoff:.6g}" attenuation="{_f(light.attenuation)}"/>'
    return f'<light type="directional" {attrs}/>'


def scene_xml(spec: SceneSpec) -> str:
    style, cam = spec.style, spec.camera
    camera_xml = (f'<camera name="camera" pos="{_f(cam.position)}" xyaxes="{mujoco_xyaxes(cam)}" '
                  f'fovy="{cam.fovy_deg:.9g}"/>')
    bodies = []
    for r in spec.robots:
        carries = r.name == spec.camera_on
        bodies.append(robot_xml(r.name, r.pose, r.rgba or style.mover_rgba, style.mover_accent_rgba,
                                group=HIDDEN_GROUP if carries else 0, camera_xml=camera_xml if carries else ''))
    rng = np.random.default_rng(spec.seed + 7919)
    clutter = ''.join(
        f'<body name="clutter{i}" mocap="true" pos="{_f((rng.uniform(0.6, 3.0), rng.uniform(-1.5, 1.5), 0.004))}" '
        f'euler="0 0 {rng.uniform(0, math.pi):.6g}"><geom type="box" size="{_f(rng.uniform(0.015, 0.035, 2))} 0.004" '
        f'rgba="0.75 0.72 0.6 1" contype="0" conaffinity="0"/></body>'
        for i in range(style.clutter))
    props = ''.join(f'<geom type="box" pos="{_f(p.pos)}" size="{_f(p.size)}" material="prop{i}"/>'
                    for i, p in enumerate(style.props))
    prop_materials = ''.join(f'<material name="prop{i}" rgba="{_f(p.rgba)}" emission="{p.emission:.6g}"/>'
                             for i, p in enumerate(style.props))
    observer = camera_xml if spec.camera_on is None else ''
    texrepeat = 2 * FLOOR_HALF_SIZE / style.floor_tile_m
    return f"""<mujoco model="prom_sim_{style.name}">
  <compiler angle="radian"/>
  <!-- Fixed, so rendering (clip planes, shadow maps) never depends on where the robots start. -->
  <statistic center="2 0 0.3" extent="5"/>
  <option timestep="{PHYSICS_TIMESTEP}" integrator="implicitfast"/>
  <visual>
    <global offwidth="{max(cam.width, 64)}" offheight="{max(cam.height, 64)}"/>
    <quality shadowsize="1024" offsamples="0"/>
    <headlight ambient="{_f(style.ambient)}" diffuse="{_f(style.headlight)}" specular="0 0 0"/>
    <map znear="0.004" zfar="12"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="{_f(style.sky[0])}" rgb2="{_f(style.sky[1])}"
             width="64" height="64"/>
    <texture name="floor" type="2d" file="floor.png"/>
    <material name="floor" texture="floor" texrepeat="{texrepeat:.6g} {texrepeat:.6g}" reflectance="0"
              specular="0.05" shininess="0.1"/>
    {prop_materials}
  </asset>
  <worldbody>
    {''.join(_light_xml(light) for light in style.lights)}
    <geom name="floor" type="plane" size="{FLOOR_HALF_SIZE} {FLOOR_HALF_SIZE} 0.1" material="floor"
          friction="1.0 0.005 0.0001"/>
    {props}{observer}{clutter}{''.join(bodies)}
  </worldbody>
  <actuator>{''.join(actuators_xml(r.name) for r in spec.robots)}</actuator>
</mujoco>"""


@dataclass
class _Robot:
    body: int
    qpos: int  # address of the free joint's qpos (x y z qw qx qy qz)
    qvel: int
    act_left: int
    act_right: int
    geoms: frozenset[int]


class Scene:
    def __init__(self, spec: SceneSpec) -> None:
        self.spec = spec
        self.model = mujoco.MjModel.from_xml_string(scene_xml(spec), assets={'floor.png': spec.style.texture_png()})
        self.data = mujoco.MjData(self.model)
        self.robots: dict[str, _Robot] = {}
        for r in spec.robots:
            body = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, r.name)
            joint = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, f'{r.name}_root')
            geoms = frozenset(int(g) for g in range(self.model.ngeom)
                              if self._root_of(int(self.model.geom_bodyid[g])) == body)
            self.robots[r.name] = _Robot(
                body=body, qpos=int(self.model.jnt_qposadr[joint]), qvel=int(self.model.jnt_dofadr[joint]),
                act_left=mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_ACTUATOR, f'{r.name}_wheel_l'),
                act_right=mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_ACTUATOR, f'{r.name}_wheel_r'),
                geoms=geoms)
        self._clutter_mocap = [int(self.model.body_mocapid[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY,
                                                                              f'clutter{i}')])
                               for i in range(spec.style.clutter)]
        self._clutter_rng = np.random.default_rng(spec.seed + 104729)
        self._clutter_velocity = self._clutter_rng.normal(0.0, 0.03, (len(self._clutter_mocap), 2))
        self._renderer: mujoco.Renderer | None = None
        self._vopt = mujoco.MjvOption()
        self._vopt.geomgroup[HIDDEN_GROUP] = 0
        mujoco.mj_forward(self.model, self.data)

    def _root_of(self, body: int) -> int:
        while int(self.model.body_parentid[body]) != 0:
            body = int(self.model.body_parentid[body])
        return body

    # ---- state ------------------------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return float(self.data.time)

    def pose(self, name: str) -> tuple[float, float, float]:
        """(x, y, yaw) of a robot in the world."""
        r = self.robots[name]
        q = self.data.qpos
        x, y = float(q[r.qpos]), float(q[r.qpos + 1])
        w, qx, qy, qz = (float(v) for v in q[r.qpos + 3:r.qpos + 7])
        yaw = math.atan2(2.0 * (w * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
        return x, y, yaw

    def velocity(self, name: str) -> tuple[float, float]:
        """(v forward, omega) of a robot."""
        r = self.robots[name]
        vx, vy = float(self.data.qvel[r.qvel]), float(self.data.qvel[r.qvel + 1])
        yaw = self.pose(name)[2]
        return vx * math.cos(yaw) + vy * math.sin(yaw), float(self.data.qvel[r.qvel + 5])

    def copy_physics(self) -> Scene:
        """A Scene sharing this model with a copy of its current state and no renderer: for looking ahead."""
        other = copy.copy(self)
        other.data = mujoco.MjData(self.model)
        mujoco.mj_copyData(other.data, self.model, self.data)
        other._renderer = None
        other._clutter_rng = copy.deepcopy(self._clutter_rng)
        other._clutter_velocity = self._clutter_velocity.copy()
        return other

    def set_pose(self, name: str, pose: tuple[float, float, float]) -> None:
        """Place a robot at (x, y, yaw) on the ground, at rest."""
        r = self.robots[name]
        x, y, yaw = pose
        self.data.qpos[r.qpos:r.qpos + 7] = (x, y, 0.0, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
        self.data.qvel[r.qvel:r.qvel + 6] = 0.0

    def reset(self, poses: dict[str, tuple[float, float, float]], seed: int) -> None:
        """Back to time 0 with the robots at `poses` (others where the spec put them), clutter re-seeded."""
        mujoco.mj_resetData(self.model, self.data)
        for name, pose in poses.items():
            self.set_pose(name, pose)
        self._clutter_rng = np.random.default_rng(seed + 104729)
        self._clutter_velocity = self._clutter_rng.normal(0.0, 0.03, (len(self._clutter_mocap), 2))
        mujoco.mj_forward(self.model, self.data)

    def drive(self, name: str, v: float, omega: float) -> None:
        """Command the wheels of a robot for the unicycle motion (v, omega); held until the next call."""
        r = self.robots[name]
        left, right = wheel_speeds(v, omega)
        self.data.ctrl[r.act_left] = left
        self.data.ctrl[r.act_right] = right

    def step(self, duration: float) -> None:
        """Advance the physics by `duration` seconds (rounded to whole physics steps)."""
        n = max(1, int(round(duration / PHYSICS_TIMESTEP)))
        mujoco.mj_step(self.model, self.data, nstep=n)

    def touching(self, a: str, b: str) -> bool:
        """Whether any geom of robot a is in contact with any geom of robot b."""
        ga, gb = self.robots[a].geoms, self.robots[b].geoms
        for i in range(self.data.ncon):
            g1, g2 = int(self.data.contact[i].geom1), int(self.data.contact[i].geom2)
            if (g1 in ga and g2 in gb) or (g1 in gb and g2 in ga):
                return True
        return False

    def distance_between(self, a: str, b: str) -> float:
        """Centre distance minus both base radii (negative: overlapping footprints)."""
        pa, pb = self.pose(a), self.pose(b)
        return math.hypot(pa[0] - pb[0], pa[1] - pb[1]) - 2 * BASE_RADIUS

    def drift_clutter(self, dt: float) -> None:
        """Small debris blown about the ground: a slowly varying random walk."""
        for k, m in enumerate(self._clutter_mocap):
            self._clutter_velocity[k] = 0.9 * self._clutter_velocity[k] + self._clutter_rng.normal(0.0, 0.01, 2)
            self.data.mocap_pos[m, :2] += self._clutter_velocity[k] * dt

    # ---- camera -----------------------------------------------------------------------------------------------
    def render(self) -> np.ndarray:
        """The camera's current image, (H, W, 3) uint8 RGB."""
        cam = self.spec.camera
        if self._renderer is None:
            try:
                self._renderer = mujoco.Renderer(self.model, height=cam.height, width=cam.width)
            except mujoco.FatalError as e:
                raise RenderError(f'MuJoCo cannot create its renderer: {e}{render_failure_hint()}') from None
            self._renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(self.spec.style.shadows)
        mujoco.mj_forward(self.model, self.data)
        self._renderer.update_scene(self.data, camera='camera', scene_option=self._vopt)
        return self._renderer.render().copy()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __enter__(self) -> Scene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
