"""The paper's six tasks (appendix "Details of the Tasks", adapted from DERL) as gymnasium 1.x environments.

Registered ids (``gymnasium.make(id, design=D, ...)``): ``symdesign/LocomotionFlat-v0``,
``symdesign/LocomotionVariable-v0``, ``symdesign/EscapeBowl-v0``, ``symdesign/PointNav-v0``,
``symdesign/Patrol-v0``, ``symdesign/ManipulateBox-v0``; :func:`make_task` takes the short names of
:data:`TASKS`.

Common rules (DERL's where the paper is silent): timestep 0.005 s, frame skip 4 (``dt = 0.02`` s), episodes of
1,000 steps (truncated), control cost ``w_c ||a||^2`` with ``w_c = 1e-3``, termination when the torso falls (its
height above the ground below it drops under ``fall_fraction`` of its height at ``qpos0``) or leaves the arena
(closer than 1 m to its edge), or when the simulation diverges (MuJoCo's ``BADQACC`` warning, after which it
resets the state, or a joint speed above :data:`DIVERGED_QVEL`; the step then earns no task reward, only the
control cost, and ``info["unstable"]`` is set). Resets add uniform noise of ``reset_noise`` to the hinge angles and
velocities.
Terrain is regenerated per episode by writing ``model.hfield_data`` (each terrain env owns a copy of the cached
model), never by recompiling. Goals and boxes are given in the torso frame.

Rewards, with ``a`` the action and per-step differences over one env step:

* LocomotionFlat (150 x 150 m, start at the -x end), LocomotionVariable (100 x 100 m, hills/steps/rubble along +x):
  ``r = w_x (x_t - x_{t-1}) / dt - w_c ||a||^2``, ``w_x = 1`` (DERL's forward velocity).
* EscapeBowl (30 x 30 m bowl of radius 10 m with small hills, start at the centre):
  ``r = w_d (d_t - d_{t-1}) - w_c ||a||^2``, ``d`` the horizontal distance from the start, ``w_d = 1``; escaping the
  bowl (``d > bowl_radius``) terminates.
* PointNav (100 x 100 m, start at the centre, goal uniform over the arena less 5 m margins):
  ``r = w_ag (g_{t-1} - g_t) - w_c ||a||^2``, ``g`` the horizontal distance to the goal, ``w_ag = 100``.
* Patrol (targets at ``x = +-5`` m): PointNav's reward plus ``10`` when within 0.5 m of the goal, which then flips.
* ManipulateBox (60 x 40 m variable terrain, 0.2 m cube): ``r = w_ao (o_{t-1} - o_t) + w_og (b_{t-1} - b_t) -
  w_c ||a||^2``, ``o`` the agent-box and ``b`` the box-goal horizontal distances, ``w_ao = w_og = 100`` (DERL's
  form; the weights are this module's choice). The box starts 2-4 m ahead of the agent, the goal 4-8 m beyond it.

Observation (a ``Dict`` space, float32 but ``edge_index``; fixed per design; values clipped to
``+-OBS_LIMIT``):

* ``"nodes"`` ``(N + 1, NODE_DIM)``: row 0 the torso, row ``i + 1`` node ``D.nodes[i]``. Columns
  (:data:`NODE_FEATURES`): joint angle, joint velocity, body position (joint anchor) in the torso frame (3),
  body linear velocity in the torso frame (3), touch force, depth, normalised scalars ``(gear, radius,
  ext_start)`` (3), normalised offset (3), is-torso flag. The torso row holds its own velocity and zeros elsewhere.
* ``"global"`` ``(GLOBAL_DIM + task_dim,)``: torso height above the ground below it, torso orientation (rotation
  matrix, row-major, 9), torso linear and angular velocity in the torso frame (3 + 3), then the task inputs: the
  goal (PointNav, Patrol) or box and goal (ManipulateBox) in the torso frame (3 each), and, where terrain matters,
  an egocentric heightfield crop: ``crop x crop`` terrain heights relative to the torso, on a grid of
  ``crop_spacing`` aligned with the torso's heading (row-major, x fastest).
* ``"edge_index"`` ``(2, N)`` int64: parent row (0 the torso) and child row of every limb, in node order.

Actions: ``Box(-1, 1, (N,))``, ``ctrl[i]`` for node ``D.nodes[i]`` (scaled by its gear).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

import symdesign as sd

from . import robots

__all__ = [
    "Batch",
    "DIVERGED_QVEL",
    "GLOBAL_DIM",
    "NODE_DIM",
    "NODE_FEATURES",
    "OBS_LIMIT",
    "TASKS",
    "EscapeBowlEnv",
    "LocomotionFlatEnv",
    "LocomotionVariableEnv",
    "ManipulateBoxEnv",
    "PatrolEnv",
    "PointNavEnv",
    "SardEnv",
    "TaskArena",
    "TaskConfig",
    "edge_index",
    "make_task",
    "observation_space",
    "static_node_features",
    "variable_terrain",
]

NODE_FEATURES = (
    "joint_angle", "joint_velocity", "pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z", "touch", "depth",
    "gear", "radius", "ext_start", "offset_x", "offset_y", "offset_z", "is_torso",
)
NODE_DIM = len(NODE_FEATURES)
GLOBAL_DIM = 16
OBS_LIMIT = 1e6
#: Joint speed (rad/s or m/s) beyond which a simulation counts as diverged (see :meth:`SardEnv.advance`); a damped
#: walker stays far below it (random actions: about 20).
DIVERGED_QVEL = 100.0


@dataclass(frozen=True)
class TaskConfig:
    """Settings common to all tasks (defaults: DERL's). ``crop``/``crop_spacing``: the heightfield crop grid.

    ``fall_fraction``: an episode terminates when the torso's height above the ground below it drops under this
    fraction of its height at ``qpos0`` (the torso sphere cannot sink below its radius, so robots standing lower
    than ``torso_radius / fall_fraction`` never count as fallen).
    """

    frame_skip: int = 4
    max_episode_steps: int = 1000
    ctrl_cost: float = 1e-3
    fall_fraction: float = 0.5
    reset_noise: float = 0.1
    crop: int = 9
    crop_spacing: float = 0.25
    bounds: robots.AttributeBounds = field(default_factory=robots.AttributeBounds)
    build: robots.BuildConfig = field(default_factory=robots.BuildConfig)

    def __post_init__(self) -> None:
        for name in ("frame_skip", "max_episode_steps", "crop"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"TaskConfig.{name} must be an int >= 1, got {v!r}")
        for name in ("ctrl_cost", "fall_fraction", "reset_noise", "crop_spacing"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"TaskConfig.{name} must be >= 0, got {getattr(self, name)!r}")


@dataclass(frozen=True)
class TaskArena:
    """A task's world: a plane (``terrain=False``) or a heightfield of ``size`` metres at ``resolution``; a mocap
    goal marker; optionally a free box of side ``box_size`` and mass ``box_mass``."""

    size: tuple[float, float]
    terrain: bool = False
    resolution: float = 0.25
    max_height: float = 1.5
    goal: bool = False
    box_size: float = 0.0
    box_mass: float = 0.5

    @property
    def shape(self) -> tuple[int, int]:
        """Heightfield ``(nrow, ncol)``: rows along y, columns along x."""
        return int(round(self.size[1] / self.resolution)) + 1, int(round(self.size[0] / self.resolution)) + 1

    def add_to(self, spec: mujoco.MjSpec) -> None:
        robots.add_light_and_floor_material(spec)
        if self.terrain:
            nrow, ncol = self.shape
            spec.add_hfield(name="terrain", nrow=nrow, ncol=ncol, userdata=[0.0] * (nrow * ncol),
                            size=[self.size[0] / 2, self.size[1] / 2, self.max_height, 0.5])
            spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="terrain",
                                    material="floor", contype=1, conaffinity=1)
        else:
            robots.add_floor_plane(spec, self.size)
        if self.goal:
            marker = spec.worldbody.add_body(name="goal", mocap=True)
            marker.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.25, 0.25, 0.01], rgba=[0.9, 0.1, 0.1, 0.7],
                            contype=0, conaffinity=0)
        if self.box_size:
            box = spec.worldbody.add_body(name="box", pos=[0, 0, self.box_size])
            box.add_freejoint(name="box_root")
            box.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[self.box_size / 2] * 3, mass=self.box_mass,
                         rgba=[0.9, 0.7, 0.2, 1], contype=1, conaffinity=1)


def observation_space(n_nodes: int, task_dim: int) -> spaces.Dict:
    """The observation space of a design with ``n_nodes`` limbs and ``task_dim`` task inputs.

    >>> observation_space(3, 0)["nodes"].shape, observation_space(3, 0)["edge_index"].shape
    ((4, 17), (2, 3))
    """
    return spaces.Dict({
        "nodes": spaces.Box(-OBS_LIMIT, OBS_LIMIT, (n_nodes + 1, NODE_DIM), np.float32),
        "global": spaces.Box(-OBS_LIMIT, OBS_LIMIT, (GLOBAL_DIM + task_dim,), np.float32),
        "edge_index": spaces.Box(0, n_nodes, (2, n_nodes), np.int64),
    })


def static_node_features(robot: robots.RobotModel, design: sd.DesignGraph) -> np.ndarray:
    """The constant columns of ``"nodes"`` (depth, attributes, is-torso); dynamic columns zero."""
    out = np.zeros((len(design) + 1, NODE_DIM))
    z = design.vectors
    out[1:, 9] = robot.geometry.depth
    out[1:, 10:13] = design.scalars
    out[1:, 13:13 + z.shape[1]] = z
    out[0, 16] = 1.0
    return out


def edge_index(design: sd.DesignGraph) -> np.ndarray:
    """``(2, N)`` parent/child rows with the torso as node 0.

    >>> D = sd.DesignGraph(2); _ = D.add_child((1,)); edge_index(D)
    array([[0, 0, 2],
           [1, 2, 3]])
    """
    return np.stack([design.parent_indices() + 1, np.arange(1, len(design) + 1)]).astype(np.int64)


class Batch:
    """Padded buffers that assemble the observations of many (robot, data) pairs at once.

    Each slot ``b`` holds one environment's design (``set_design``); :meth:`gather` copies the raw MuJoCo arrays
    of every slot, then all frame changes run as batched numpy over the padded arrays.
    """

    def __init__(self, size: int, max_nodes: int) -> None:
        self.size, self.max_nodes = size, max_nodes
        P = max_nodes + 1
        self.static = np.zeros((size, P, NODE_DIM))
        self.mask = np.zeros((size, P), dtype=bool)
        self.rows = np.zeros((size, P), dtype=np.intp)  # body ids: torso, limbs, padding -> torso
        self.qpos = np.zeros((size, P))
        self.qvel = np.zeros((size, P))
        self.touch = np.zeros((size, P))
        self.xpos = np.zeros((size, P, 3))
        self.cvel = np.zeros((size, P, 6))
        self.com = np.zeros((size, 3))
        self.R = np.zeros((size, 3, 3))
        self.nodes = np.zeros((size, P, NODE_DIM))

    def set_design(self, b: int, robot: robots.RobotModel, design: sd.DesignGraph) -> None:
        """Load slot ``b`` with a design of at most ``max_nodes`` limbs (checked by the caller)."""
        N = len(design)
        self.static[b] = 0.0
        self.static[b, : N + 1] = static_node_features(robot, design)
        self.mask[b] = False
        self.mask[b, : N + 1] = True
        self.rows[b] = robot.torso_body
        self.rows[b, 1 : N + 1] = robot.limb_body
        self.qpos[b] = self.qvel[b] = self.touch[b] = 0.0

    def gather(self, b: int, robot: robots.RobotModel, data: mujoco.MjData) -> None:
        """Copy slot ``b``'s state (positions and velocities up to date: kinematics and com velocities rerun)."""
        m = robot.model
        mujoco.mj_kinematics(m, data)
        mujoco.mj_comPos(m, data)
        mujoco.mj_comVel(m, data)
        N = len(robot.limb_body)
        self.qpos[b, 1 : N + 1] = data.qpos[robot.qpos_adr]
        self.qvel[b, 1 : N + 1] = data.qvel[robot.dof_adr]
        self.touch[b, 1 : N + 1] = data.sensordata[robot.touch_adr]
        rows = self.rows[b]
        self.xpos[b] = data.xpos[rows]
        self.cvel[b] = data.cvel[rows]
        self.com[b] = data.subtree_com[robot.torso_body]
        self.R[b] = data.xmat[robot.torso_body].reshape(3, 3)

    def assemble(self) -> tuple[np.ndarray, np.ndarray]:
        """``(nodes (B, P, NODE_DIM), torso (B, 15))``: node features and the global robot part after the height
        (orientation 9, linear and angular velocity in the torso frame)."""
        R = self.R
        rel = self.xpos - self.xpos[:, :1]
        w, r = self.cvel[..., :3], self.xpos - self.com[:, None]
        v = self.cvel[..., 3:].copy()  # + w x r, written out (np.cross is slow on small arrays)
        v[..., 0] += w[..., 1] * r[..., 2] - w[..., 2] * r[..., 1]
        v[..., 1] += w[..., 2] * r[..., 0] - w[..., 0] * r[..., 2]
        v[..., 2] += w[..., 0] * r[..., 1] - w[..., 1] * r[..., 0]
        out = self.nodes
        out[:] = self.static
        out[..., 0] = self.qpos
        out[..., 1] = self.qvel
        out[..., 2:5] = np.einsum("bji,bnj->bni", R, rel)
        out[..., 5:8] = np.einsum("bji,bnj->bni", R, v)
        out[..., 8] = self.touch
        out[~self.mask] = 0.0
        omega = np.einsum("bji,bj->bi", R, self.cvel[:, 0, :3])
        torso = np.concatenate([R.reshape(-1, 9), out[:, 0, 5:8], omega], axis=1)
        return out, torso


class SardEnv(gymnasium.Env):
    """Base of the six tasks: one design, compiled through the cache, simulated with MuJoCo.

    Parameters
    ----------
    design : symdesign.DesignGraph
        The robot (see :mod:`sard.robots` for the attribute conventions); ``reset(options={"design": D})`` swaps
        it (same ``n``; the spaces then follow the new design).
    config : TaskConfig, optional
        Common settings; ``max_episode_steps`` overrides ``config.max_episode_steps``.
    render_mode : {"rgb_array", None}
    cache : robots.ModelCache, optional
        Default: :data:`sard.robots.default_cache`.

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2, 3); D.set_attributes(vectors=[[0.6, 0, -0.4], [-0.6, 0, -0.4]])
    >>> env = LocomotionFlatEnv(D, max_episode_steps=5)
    >>> obs, info = env.reset(seed=0)
    >>> obs["nodes"].shape, obs["global"].shape, env.action_space.shape
    ((3, 17), (16,), (2,))
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 50}
    task_dim: ClassVar[int] = 0
    uses_crop: ClassVar[bool] = False

    def __init__(
        self,
        design: sd.DesignGraph,
        config: TaskConfig | None = None,
        max_episode_steps: int | None = None,
        render_mode: str | None = None,
        cache: robots.ModelCache | None = None,
    ) -> None:
        config = TaskConfig() if config is None else config
        if not isinstance(config, TaskConfig):
            raise TypeError(f"config must be a TaskConfig, got {type(config).__name__}")
        if max_episode_steps is not None:
            config = replace(config, max_episode_steps=max_episode_steps)
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.config = config
        self.render_mode = render_mode
        self.cache = robots.default_cache if cache is None else cache
        self.dt = config.build.timestep * config.frame_skip
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.dt))}
        self.n = design.n if isinstance(design, sd.DesignGraph) else None
        self.arena = self.make_arena()
        self._batch: Batch | None = None
        self._renderer = None
        self.heights: np.ndarray | None = None
        self.design: sd.DesignGraph | None = None
        self._set_design(design)

    # ------------------------------------------------------------------ hooks
    def make_arena(self) -> TaskArena:
        """The task's world (part of the compile cache key)."""
        raise NotImplementedError

    def start_xy(self) -> np.ndarray:
        """Where the torso starts (x, y)."""
        return np.zeros(2)

    def reset_task(self) -> None:
        """Draw the episode's terrain, goal and box with ``self.np_random`` (called after the robot is placed)."""

    def task_inputs(self) -> np.ndarray:
        """The task part of ``"global"`` before the crop, in the torso frame."""
        return np.zeros(0)

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        """``(reward without control cost, terminated, info)`` from the torso position before and after a step."""
        raise NotImplementedError

    # ----------------------------------------------------------------- design
    def _set_design(self, design: sd.DesignGraph) -> None:
        if not isinstance(design, sd.DesignGraph):
            raise TypeError(f"design must be a symdesign.DesignGraph, got {type(design).__name__}")
        if design.n != self.n:
            raise ValueError(f"design has n = {design.n} root slots but this environment was made for n = {self.n}")
        robot = self.cache.get(design, self.config.bounds, self.config.build, self.arena)
        if self.design is not None and robot.key == self.robot.key:
            return
        self.robot = robot
        self.design = design.copy()
        self.model = copy.copy(robot.model) if self.arena.terrain else robot.model
        self.data = mujoco.MjData(self.model)
        N = len(design)
        self.observation_space = observation_space(N, self.task_dim + (self.config.crop**2 if self.uses_crop else 0))
        self.action_space = spaces.Box(-1.0, 1.0, (N,), np.float32)
        self._edges = edge_index(design)
        self._batch = Batch(1, N)
        self._batch.set_design(0, robot, design)
        self._box = self.model.body("box").id if self.arena.box_size else -1
        self._box_qpos = int(self.model.jnt_qposadr[self.model.joint("box_root").id]) if self.arena.box_size else -1
        self._goal_mocap = int(self.model.body_mocapid[self.model.body("goal").id]) if self.arena.goal else -1
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # ---------------------------------------------------------------- terrain
    def ground_height(self, x: float, y: float) -> float:
        """Terrain height (m) below ``(x, y)`` (nearest grid point); 0 on a plane."""
        if self.heights is None:
            return 0.0
        nrow, ncol = self.arena.shape
        res = self.arena.resolution
        ix = min(max(round((x + self.arena.size[0] / 2) / res), 0), ncol - 1)
        iy = min(max(round((y + self.arena.size[1] / 2) / res), 0), nrow - 1)
        return float(self.heights[iy, ix])

    def _lookup(self, xy: np.ndarray) -> np.ndarray:
        """Nearest-grid terrain heights at points ``(K, 2)`` (outside the arena: the edge value)."""
        nrow, ncol = self.arena.shape
        sx, sy = self.arena.size
        ix = np.clip(np.rint((xy[:, 0] + sx / 2) / self.arena.resolution), 0, ncol - 1).astype(np.intp)
        iy = np.clip(np.rint((xy[:, 1] + sy / 2) / self.arena.resolution), 0, nrow - 1).astype(np.intp)
        return self.heights[iy, ix]

    def set_heights(self, heights: np.ndarray) -> None:
        """Write a terrain ``(nrow, ncol)`` in metres into the model (and the render context, if open)."""
        heights = np.clip(np.asarray(heights, dtype=np.float64), 0.0, self.arena.max_height)
        if heights.shape != self.arena.shape:
            raise ValueError(f"heights must have shape {self.arena.shape}, got {heights.shape}")
        self.heights = heights
        hid = self.model.hfield("terrain").id
        adr, n = self.model.hfield_adr[hid], self.model.hfield_nrow[hid] * self.model.hfield_ncol[hid]
        self.model.hfield_data[adr : adr + n] = (heights / self.arena.max_height).ravel()
        if self._renderer is not None:
            self._renderer.upload_hfield(hid)

    def _crop(self) -> np.ndarray:
        k, s = self.config.crop, self.config.crop_spacing
        g = (np.arange(k) - (k - 1) / 2) * s
        gx, gy = np.meshgrid(g, g)
        R = self.data.xmat[self.robot.torso_body].reshape(3, 3)
        heading = R[:2, 0] / max(np.linalg.norm(R[:2, 0]), 1e-9)
        pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
        rot = np.array([[heading[0], -heading[1]], [heading[1], heading[0]]])
        world = self.data.qpos[:2] + pts @ rot.T
        return self._lookup(world) - self.data.qpos[2]

    # -------------------------------------------------------------------- api
    def torso_local(self, point: np.ndarray) -> np.ndarray:
        """A world point in the torso frame."""
        R = self.data.xmat[self.robot.torso_body].reshape(3, 3)
        return (np.asarray(point) - self.data.qpos[:3]) @ R

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict, dict]:
        """Start an episode; ``options={"design": D}`` first switches to design ``D`` (compiled once, cached)."""
        super().reset(seed=seed)
        self.reset_state(options)
        return self._observe(), {}

    def reset_state(self, options: dict[str, Any] | None = None) -> None:
        """The physics part of :meth:`reset` (no seeding, no observation; shared with the vectorised env)."""
        options = {} if options is None else options
        unknown = set(options) - {"design"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)}; the only option is 'design'")
        if "design" in options:
            self._set_design(options["design"])
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        self.reset_task()
        x, y = self.start_xy()
        d.qpos[:2] = x, y
        d.qpos[2] = self.robot.init_height + self.ground_height(x, y)
        noise = self.config.reset_noise
        if noise:
            r = self.robot
            d.qpos[r.qpos_adr] += self.np_random.uniform(-noise, noise, len(r.qpos_adr))
            d.qvel[r.dof_adr] += self.np_random.uniform(-noise, noise, len(r.dof_adr))
        mujoco.mj_forward(m, d)
        self._steps = 0

    def step(self, action: Any) -> tuple[dict, float, bool, bool, dict]:
        reward, terminated, truncated, info = self.advance(action)
        return self._observe(), reward, terminated, truncated, info

    def advance(self, action: Any) -> tuple[float, bool, bool, dict[str, Any]]:
        """The physics part of :meth:`step`: ``(reward, terminated, truncated, info)`` without the observation."""
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ValueError(f"action must have shape {self.action_space.shape}, got {a.shape}")
        before = self.data.qpos[:3].copy()
        badqacc = self.data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number
        self.data.ctrl[:] = a  # MuJoCo clamps controls to ctrlrange [-1, 1]; the control cost uses a as given
        mujoco.mj_step(self.model, self.data, self.config.frame_skip)
        self._steps += 1
        reward, terminated, info = self.step_outcome(before, a)
        # a diverged simulation (MuJoCo then resets the state, teleporting the torso) earns no task reward
        unstable = (self.data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number != badqacc
                    or not np.abs(self.data.qvel).max(initial=0.0) <= DIVERGED_QVEL)
        info["unstable"] = unstable
        if unstable:
            reward, terminated = info["reward_ctrl"], True
        return reward, terminated, self._steps >= self.config.max_episode_steps, info

    def step_outcome(self, before: np.ndarray, action: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        """Reward (task reward less control cost), termination and info after the physics of one step."""
        after = self.data.qpos[:3]
        task, terminated, info = self.task_reward(before, after)
        ctrl = self.config.ctrl_cost * float(action @ action)
        x, y, z = after.tolist()
        fallen = z - self.ground_height(x, y) < self.config.fall_fraction * self.robot.init_height
        hx, hy = self.arena.size[0] / 2 - 1.0, self.arena.size[1] / 2 - 1.0
        outside = abs(x) > hx or abs(y) > hy
        info.update(reward_task=task, reward_ctrl=-ctrl, fallen=fallen, outside=outside)
        return task - ctrl, bool(terminated or fallen or outside), info

    def global_features(self, torso: np.ndarray) -> np.ndarray:
        """``"global"`` from the batched torso part (orientation and velocities)."""
        q = self.data.qpos
        parts = [[q[2] - self.ground_height(q[0], q[1])], torso, self.task_inputs()]
        if self.uses_crop:
            parts.append(self._crop())
        return np.concatenate(parts)

    def _observe(self) -> dict[str, np.ndarray]:
        self._batch.gather(0, self.robot, self.data)
        nodes, torso = self._batch.assemble()
        return {
            "nodes": np.clip(nodes[0], -OBS_LIMIT, OBS_LIMIT).astype(np.float32),
            "global": np.clip(self.global_features(torso[0]), -OBS_LIMIT, OBS_LIMIT).astype(np.float32),
            "edge_index": self._edges.copy(),
        }

    def render(self) -> np.ndarray | None:
        """An ``rgb_array`` frame (``render_mode="rgb_array"``) from a camera tracking the torso; raises
        :class:`sard.render.RenderUnavailable` with the reason where no GL backend works."""
        if self.render_mode is None:
            gymnasium.logger.warn("render() called without render_mode; pass render_mode='rgb_array'")
            return None
        from .render import Renderer

        if self._renderer is None:
            self._renderer = Renderer(self.model)
            if self.heights is not None:
                self._renderer.upload_hfield(self.model.hfield("terrain").id)
        return self._renderer.render(self.data, self.robot.torso_body)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


def _horizontal(a: np.ndarray, b: np.ndarray) -> float:
    return math.hypot(float(a[0] - b[0]), float(a[1] - b[1]))


@dataclass(frozen=True)
class LocomotionParams:
    """``arena``: size (m); ``forward_weight``: ``w_x``."""

    arena: tuple[float, float] = (150.0, 150.0)
    forward_weight: float = 1.0


class LocomotionFlatEnv(SardEnv):
    """Locomotion on Flat Terrain: start 2 m from the -x end of a 150 m square, reward the +x velocity."""

    def __init__(self, design: sd.DesignGraph, params: LocomotionParams | None = None, **kwargs: Any) -> None:
        self.params = LocomotionParams() if params is None else params
        super().__init__(design, **kwargs)

    def make_arena(self) -> TaskArena:
        return TaskArena(self.params.arena)

    def start_xy(self) -> np.ndarray:
        return np.array([-self.params.arena[0] / 2 + 2.0, 0.0])

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        vx = float(after[0] - before[0]) / self.dt
        return self.params.forward_weight * vx, False, {"x_velocity": vx}


@dataclass(frozen=True)
class VariableTerrainParams:
    """Segment lengths and obstacle ranges of the paper: flat ``[1, 3]`` m, obstacles ``[4, 8]`` m; hills of
    amplitude ``[0.6, 1.2]`` m, 8 steps of 0.2 m (4 up, 4 down), rubble bumps clipped at ``[0.2, 0.3]`` m."""

    arena: tuple[float, float] = (100.0, 100.0)
    forward_weight: float = 1.0
    flat: tuple[float, float] = (1.0, 3.0)
    obstacle: tuple[float, float] = (4.0, 8.0)
    hill_amplitude: tuple[float, float] = (0.6, 1.2)
    step_height: float = 0.2
    steps: int = 8
    rubble_clip: tuple[float, float] = (0.2, 0.3)
    rubble_period: float = 1.0
    start_flat: float = 4.0


def variable_terrain(rng: np.random.Generator, arena: TaskArena, p: VariableTerrainParams) -> np.ndarray:
    """Heights ``(nrow, ncol)``: from the -x end, ``start_flat`` m flat, then flat and obstacle segments drawn
    uniformly (hills: ``a sin(pi u)`` ridges modulated across y; steps; rubble: a triangular sawtooth in x and y
    clipped per bump at a random height).

    >>> h = variable_terrain(np.random.default_rng(0), TaskArena((20.0, 10.0), terrain=True), VariableTerrainParams())
    >>> h.shape, bool(h[:, :16].max() == 0.0), bool(h.max() > 0.1)
    ((41, 81), True, True)
    """
    nrow, ncol = arena.shape
    x = np.linspace(-arena.size[0] / 2, arena.size[0] / 2, ncol)
    y = np.linspace(-arena.size[1] / 2, arena.size[1] / 2, nrow)[:, None]
    h = np.zeros((nrow, ncol))
    pos = x[0] + p.start_flat
    while pos < x[-1]:
        pos += rng.uniform(*p.flat)
        length = rng.uniform(*p.obstacle)
        cols = slice(*np.searchsorted(x, [pos, pos + length]))
        u = (x[cols] - pos) / length
        kind = rng.integers(3)
        if kind == 0:
            seg = rng.uniform(*p.hill_amplitude) * np.sin(np.pi * u) * (0.75 + 0.25 * np.cos(2 * np.pi * y / length))
        elif kind == 1:
            k = np.minimum(np.floor(u * p.steps), p.steps - 1)
            seg = p.step_height * np.where(k < p.steps // 2, k + 1, p.steps - k) + 0.0 * y
        else:
            cx, cy = (x[cols] - pos) / p.rubble_period, (y - y[0]) / p.rubble_period
            tri = 2.0 - np.abs(cx % 2 - 1.0) - np.abs(cy % 2 - 1.0)
            clip = rng.uniform(*p.rubble_clip, (int(cy[-1, 0]) + 1, int(length / p.rubble_period) + 1))
            seg = np.minimum(0.2 * tri, clip[cy.astype(np.intp), cx.astype(np.intp)])
        h[:, cols] = seg
        pos += length
    return np.clip(h, 0.0, arena.max_height)


class LocomotionVariableEnv(SardEnv):
    """Locomotion on Variable Terrain: a new hills/steps/rubble heightfield every episode, reward the +x velocity;
    observes an egocentric heightfield crop."""

    uses_crop = True

    def __init__(self, design: sd.DesignGraph, params: VariableTerrainParams | None = None, **kwargs: Any) -> None:
        self.params = VariableTerrainParams() if params is None else params
        super().__init__(design, **kwargs)

    def make_arena(self) -> TaskArena:
        return TaskArena(self.params.arena, terrain=True)

    def start_xy(self) -> np.ndarray:
        return np.array([-self.params.arena[0] / 2 + 2.0, 0.0])

    def reset_task(self) -> None:
        self.set_heights(variable_terrain(self.np_random, self.arena, self.params))

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        vx = float(after[0] - before[0]) / self.dt
        return self.params.forward_weight * vx, False, {"x_velocity": vx}


@dataclass(frozen=True)
class EscapeBowlParams:
    """A bowl ``depth * (r / radius)^2`` (``r <= radius``, flat beyond) with ``hills`` random bumps of height
    ``hill_height`` and width ``hill_sigma`` in the ring ``[0.3, 1] * radius``; ``distance_weight``: ``w_d``."""

    arena: tuple[float, float] = (30.0, 30.0)
    radius: float = 10.0
    depth: float = 1.0
    hills: int = 40
    hill_height: tuple[float, float] = (0.1, 0.4)
    hill_sigma: tuple[float, float] = (0.4, 1.0)
    distance_weight: float = 1.0


class EscapeBowlEnv(SardEnv):
    """Escape Bowl: start at the centre of a hilly bowl; reward the growth of the distance from the start;
    escaping (distance > radius) terminates."""

    uses_crop = True

    def __init__(self, design: sd.DesignGraph, params: EscapeBowlParams | None = None, **kwargs: Any) -> None:
        self.params = EscapeBowlParams() if params is None else params
        super().__init__(design, **kwargs)

    def make_arena(self) -> TaskArena:
        return TaskArena(self.params.arena, terrain=True)

    def reset_task(self) -> None:
        p, rng = self.params, self.np_random
        nrow, ncol = self.arena.shape
        X, Y = np.meshgrid(np.linspace(-p.arena[0] / 2, p.arena[0] / 2, ncol),
                           np.linspace(-p.arena[1] / 2, p.arena[1] / 2, nrow))
        r = np.hypot(X, Y)
        h = p.depth * np.minimum(r / p.radius, 1.0) ** 2
        rad = rng.uniform(0.3, 1.0, p.hills) * p.radius
        phi = rng.uniform(0, 2 * np.pi, p.hills)
        amp, sig = rng.uniform(*p.hill_height, p.hills), rng.uniform(*p.hill_sigma, p.hills)
        for k in range(p.hills):
            d2 = (X - rad[k] * np.cos(phi[k])) ** 2 + (Y - rad[k] * np.sin(phi[k])) ** 2
            h += amp[k] * np.exp(-d2 / (2 * sig[k] ** 2))
        self.set_heights(h)

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        d0, d1 = _horizontal(before, np.zeros(2)), _horizontal(after, np.zeros(2))
        return self.params.distance_weight * (d1 - d0), d1 > self.params.radius, {"distance": d1}


class _GoalEnv(SardEnv):
    """A task with a goal on the ground, observed in the torso frame."""

    task_dim = 3

    def make_arena(self) -> TaskArena:
        return TaskArena(self.params.arena, goal=True)

    def set_goal(self, xy: Any) -> None:
        """Move the goal (and its marker) to ``(x, y)`` on the ground."""
        x, y = np.asarray(xy, dtype=np.float64)
        self.goal = np.array([x, y, self.ground_height(x, y)])
        self.data.mocap_pos[self._goal_mocap] = self.goal

    def task_inputs(self) -> np.ndarray:
        return self.torso_local(self.goal)


@dataclass(frozen=True)
class PointNavParams:
    """``goal_weight``: ``w_ag``; goals uniform over the arena less ``margin``."""

    arena: tuple[float, float] = (100.0, 100.0)
    goal_weight: float = 100.0
    margin: float = 5.0


class PointNavEnv(_GoalEnv):
    """Point Navigation: reach a random goal; reward the decrease of the distance to it (``w_ag = 100``)."""

    def __init__(self, design: sd.DesignGraph, params: PointNavParams | None = None, **kwargs: Any) -> None:
        self.params = PointNavParams() if params is None else params
        super().__init__(design, **kwargs)

    def reset_task(self) -> None:
        half = np.asarray(self.params.arena) / 2 - self.params.margin
        self.set_goal(self.np_random.uniform(-half, half))

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        g0, g1 = _horizontal(before, self.goal), _horizontal(after, self.goal)
        return self.params.goal_weight * (g0 - g1), False, {"goal_distance": g1}


@dataclass(frozen=True)
class PatrolParams:
    """Targets at ``x = +-half_distance``; ``bonus`` within ``radius`` of the goal, which then flips."""

    arena: tuple[float, float] = (30.0, 30.0)
    goal_weight: float = 100.0
    half_distance: float = 5.0
    radius: float = 0.5
    bonus: float = 10.0


class PatrolEnv(_GoalEnv):
    """Patrol: run back and forth between ``(+-5, 0)``; PointNav's reward plus 10 at each reached goal, which
    then flips to the other target (the first goal's side is random)."""

    def __init__(self, design: sd.DesignGraph, params: PatrolParams | None = None, **kwargs: Any) -> None:
        self.params = PatrolParams() if params is None else params
        super().__init__(design, **kwargs)

    def reset_task(self) -> None:
        sign = 1.0 if self.np_random.random() < 0.5 else -1.0
        self.set_goal([sign * self.params.half_distance, 0.0])

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        g0, g1 = _horizontal(before, self.goal), _horizontal(after, self.goal)
        reward = self.params.goal_weight * (g0 - g1)
        reached = g1 < self.params.radius
        if reached:
            reward += self.params.bonus
            self.set_goal([-self.goal[0], 0.0])
        return reward, False, {"goal_distance": g1, "reached": bool(reached)}


@dataclass(frozen=True)
class ManipulateBoxParams:
    """Arena, box (side, mass), placement ranges ahead of the agent and the weights ``w_ao``, ``w_og``."""

    arena: tuple[float, float] = (60.0, 40.0)
    box_size: float = 0.2
    box_mass: float = 0.5
    box_ahead: tuple[float, float] = (2.0, 4.0)
    goal_ahead: tuple[float, float] = (4.0, 8.0)
    lateral: float = 2.0
    agent_weight: float = 100.0
    goal_weight: float = 100.0
    terrain: VariableTerrainParams = field(default_factory=lambda: VariableTerrainParams(arena=(60.0, 40.0)))


class ManipulateBoxEnv(SardEnv):
    """Manipulate Box: push a 0.2 m cube to a goal on variable terrain; observes box and goal in the torso frame."""

    task_dim = 6
    uses_crop = True

    def __init__(self, design: sd.DesignGraph, params: ManipulateBoxParams | None = None, **kwargs: Any) -> None:
        self.params = ManipulateBoxParams() if params is None else params
        super().__init__(design, **kwargs)

    def make_arena(self) -> TaskArena:
        p = self.params
        return TaskArena(p.arena, terrain=True, goal=True, box_size=p.box_size, box_mass=p.box_mass)

    def start_xy(self) -> np.ndarray:
        return np.array([-self.params.arena[0] / 2 + 2.0, 0.0])

    def reset_task(self) -> None:
        p, rng = self.params, self.np_random
        self.set_heights(variable_terrain(rng, self.arena, p.terrain))
        start = self.start_xy()
        box = start + [rng.uniform(*p.box_ahead), rng.uniform(-p.lateral, p.lateral)]
        goal = box + [rng.uniform(*p.goal_ahead), rng.uniform(-p.lateral, p.lateral)]
        q = self._box_qpos
        self.data.qpos[q : q + 3] = [*box, self.ground_height(*box) + p.box_size / 2 + 0.01]
        self.data.qpos[q + 3 : q + 7] = [1.0, 0.0, 0.0, 0.0]
        self.goal = np.array([*goal, self.ground_height(*goal)])
        self.data.mocap_pos[self._goal_mocap] = self.goal
        self._box_before = self.data.qpos[q : q + 3].copy()

    def box_position(self) -> np.ndarray:
        """The box centre (world)."""
        return self.data.qpos[self._box_qpos : self._box_qpos + 3].copy()

    def task_inputs(self) -> np.ndarray:
        return np.concatenate([self.torso_local(self.box_position()), self.torso_local(self.goal)])

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        box0, box1 = self._box_before, self.box_position()
        o0, o1 = _horizontal(before, box0), _horizontal(after, box1)
        b0, b1 = _horizontal(box0, self.goal), _horizontal(box1, self.goal)
        self._box_before = box1
        p = self.params
        reward = p.agent_weight * (o0 - o1) + p.goal_weight * (b0 - b1)
        return reward, False, {"box_distance": o1, "goal_distance": b1}


TASKS: dict[str, type[SardEnv]] = {
    "LocomotionFlat": LocomotionFlatEnv,
    "LocomotionVariable": LocomotionVariableEnv,
    "EscapeBowl": EscapeBowlEnv,
    "PointNav": PointNavEnv,
    "Patrol": PatrolEnv,
    "ManipulateBox": ManipulateBoxEnv,
}


def make_task(name: str, design: sd.DesignGraph, **kwargs: Any) -> SardEnv:
    """Construct a task by short name (a key of :data:`TASKS`) without gymnasium's wrappers.

    >>> import symdesign as sd
    >>> D = sd.DesignGraph(1, 3); D.set_node((0,), vectors=[1.0, 0.0, -0.5])
    >>> type(make_task("PointNav", D)).__name__
    'PointNavEnv'
    """
    if name not in TASKS:
        raise ValueError(f"unknown task {name!r}; the tasks are {sorted(TASKS)}")
    return TASKS[name](design, **kwargs)


def register() -> None:
    """Register the six tasks under ``symdesign/<Name>-v0`` (done on import; idempotent)."""
    for name, cls in TASKS.items():
        env_id = f"symdesign/{name}-v0"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=f"{__name__}:{cls.__name__}")


register()
