"""The base of the six tasks: one design compiled through the cache, simulated with MuJoCo, observed in the layout
of :mod:`sard.observations`; and the settings common to all tasks.

Common rules (DERL's where the paper is silent): timestep 0.005 s, frame skip 4 (``dt = 0.02`` s), episodes of
1,000 steps (truncated), control cost ``w_c ||a||^2`` with ``w_c = 1e-3``, termination when the torso falls (its
height above the ground below it drops under ``fall_fraction`` of its height at ``qpos0``) or leaves the arena
(closer than 1 m to its edge), or when the simulation diverges (MuJoCo's ``BADQACC`` warning, after which it
resets the state, or a joint speed above :data:`DIVERGED_QVEL`; the step then earns no task reward, only the
control cost, and ``info["unstable"]`` is set). Resets add uniform noise of ``reset_noise`` to the hinge angles and
velocities.
Terrain is regenerated per episode by writing ``model.hfield_data`` (each terrain env owns a copy of the cached
model), never by recompiling. Goals and boxes are given in the torso frame.

A task (:mod:`sard.tasks`) subclasses :class:`SardEnv` and fills in its hooks: :meth:`~SardEnv.make_arena`,
:meth:`~SardEnv.start_xy`, :meth:`~SardEnv.reset_task`, :meth:`~SardEnv.task_inputs` and
:meth:`~SardEnv.task_reward`.

Actions: ``Box(-1, 1, (N,))``, ``ctrl[i]`` for node ``D.nodes[i]`` (scaled by its gear).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

import symdesign as sd

from . import robots
from .arenas import TaskArena
from .observations import OBS_LIMIT, ObservationBuffers, edge_index, observation_space

__all__ = ["DIVERGED_QVEL", "SardEnv", "TaskConfig"]

#: Joint speed (rad/s or m/s) beyond which a simulation counts as diverged (see :meth:`SardEnv.advance`); a damped
#: walker stays far below it (random actions: about 20).
DIVERGED_QVEL = 100.0


@dataclass(frozen=True)
class TaskConfig:
    """Settings common to all tasks (defaults: DERL's). ``crop``/``crop_spacing``: the heightfield crop grid.

    ``fall_fraction``: an episode terminates when the torso's height above the ground below it drops under this
    fraction of its height at ``qpos0`` (the torso sphere cannot sink below its radius, so robots standing lower
    than ``torso_radius / fall_fraction`` never count as fallen).

    Examples
    --------
    >>> TaskConfig(crop=5).crop_spacing
    0.25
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
    >>> from sard.tasks import LocomotionFlatEnv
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
        self._buffers: ObservationBuffers | None = None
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
        self._buffers = ObservationBuffers(1, N)
        self._buffers.set_design(0, robot, design)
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
        self._buffers.gather(0, self.robot, self.data)
        nodes, torso = self._buffers.assemble()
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
