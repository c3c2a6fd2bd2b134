"""The base of the six tasks: one design, written into its skeleton's compiled model (:mod:`sard.fastmodel`),
simulated with MuJoCo, observed in the layout of :mod:`sard.observations`; and the episode rules common to all tasks
(:class:`TaskConfig`).

Episode rules, as the published SARD code runs them (``design_opt/envs/derl_envs/``; sources in
``docs/mujoco.md``), each a named field of :class:`TaskConfig` that switches it off:

=====================  ========================================================================================
frame skip             4 physics steps per control step (``dt = 0.04`` s at the default 0.01 s timestep)
episode length         1,000 control steps, then truncated
alive bonus            ``+0.01`` on every step that does not end the episode (``alive_bonus``)
control cost           ``ctrl_cost * ||a||^2``, weight 0 (``ctrl_cost``; DERL's 1e-3)
falling                torso height above the terrain cell under it ``<= 0.1 x`` its height at ``qpos0``
                       (``fall_fraction``)
torso touches floor    a contact between the torso geom and any ground geom (``torso_contact``; the published
                       code checks only its first floor segment ``floor/0``, a bug: here every geom named
                       ``"floor"``, plane or heightfield, counts)
rotation               the running mean since the episode start of ``||L||``, the torso subtree's angular momentum
                       about its centre of mass (kg m^2/s, sensor ``torso_angmom``), rounded to 0.01, ``>= 35``
                       (``rotation_limit``)
side edge              the torso within 1 m of the floor's side edge (``edge_margin``)
reset noise            uniform ``+-0.1`` on every robot ``qpos`` and ``qvel``, the torso's free joint included
                       (position, quaternion, then normalised, and its 6 velocities; ``reset_noise``,
                       ``reset_noise_torso``)
=====================  ========================================================================================

Which task applies which termination is the task class's :attr:`SardEnv.terminations` (the published choice:
Locomotion falling, floor and edge; EscapeBowl floor and rotation; the others falling, floor and rotation).
A project safety net on top: when the simulation diverges (MuJoCo's ``BADQPOS``, ``BADQVEL`` or ``BADQACC``
warning, after which it resets the state, or a joint speed above :data:`DIVERGED_QVEL`) the episode terminates, the
step earns only the control cost, and ``info["unstable"]`` is set. A NaN or infinite action is refused
(``TaskConfig.invalid_action``); complex or bool actions are a ``TypeError``.

Every reward term is reported in ``info`` under ``reward_<name>`` (gymnasium's convention): the task's terms,
``reward_alive`` and ``reward_ctrl`` (negative); the step's reward is their sum.
Terrain is regenerated per episode by writing ``model.hfield_data`` (each env owns its model), never by
recompiling; a new design is not compiled either, where its skeleton has been (:class:`sard.fastmodel.ModelSlot`).
Goals and boxes are given in the torso frame.

A task (:mod:`sard.tasks`) subclasses :class:`SardEnv` and fills in its hooks: :meth:`~SardEnv.make_arena`,
:meth:`~SardEnv.start_xy`, :meth:`~SardEnv.reset_task`, :meth:`~SardEnv.task_inputs` and
:meth:`~SardEnv.task_reward`.

Actions: ``Box(-1, 1, (N,))``, ``ctrl[i]`` for node ``D.nodes[i]`` (scaled by its gear).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

import symdesign as sd
from symdesign.validation import check_real_array

from . import robots
from .arenas import TaskArena
from .fastmodel import ModelSlot, SkeletonModels
from .observations import OBS_LIMIT, ObservationBuffers, crop_offsets, edge_index, observation_space

__all__ = ["DIVERGED_QVEL", "SardEnv", "TaskConfig"]

#: Joint speed (rad/s or m/s) beyond which a simulation counts as diverged (see :meth:`SardEnv.advance`); a damped
#: walker stays far below it (random actions: about 20).
DIVERGED_QVEL = 100.0

#: The warnings after which MuJoCo resets a diverged state (bad qpos, qvel, qacc), as indices of ``MjData.warning``.
_DIVERGENCE = np.array([mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                        mujoco.mjtWarning.mjWARN_BADQACC], dtype=np.intp)


@dataclass(frozen=True)
class TaskConfig:
    """The episode rules common to all tasks (module docstring; defaults: the published SARD code's).

    ``fall_fraction``, ``rotation_limit``, ``edge_margin``: ``None`` switches the rule off; ``torso_contact``:
    ``False`` switches it off. ``invalid_action``: what a NaN or infinite action does, ``"raise"`` (a
    ``ValueError`` naming the entry) or ``"terminate"`` (the episode ends with reward 0, ``info["invalid_action"]``
    and ``info["unstable"]`` set). ``crop``: the heightfield crop's extent ``(behind, ahead, side)`` in metres
    (:func:`sard.observations.crop_offsets`). ``bounds``, ``build``: the robot builder's settings.

    Examples
    --------
    >>> c = TaskConfig(); c.alive_bonus, c.ctrl_cost, c.fall_fraction, c.rotation_limit
    (0.01, 0.0, 0.1, 35.0)
    >>> TaskConfig(rotation_limit=None).rotation_limit is None
    True
    """

    frame_skip: int = 4
    max_episode_steps: int = 1000
    ctrl_cost: float = 0.0
    alive_bonus: float = 0.01
    fall_fraction: float | None = 0.1
    torso_contact: bool = True
    rotation_limit: float | None = 35.0
    edge_margin: float | None = 1.0
    reset_noise: float = 0.1
    reset_noise_torso: bool = True
    invalid_action: str = "raise"
    crop: tuple[float, float, float] = (1.0, 4.0, 4.0)
    bounds: robots.AttributeBounds = field(default_factory=robots.AttributeBounds)
    build: robots.BuildConfig = field(default_factory=robots.BuildConfig)

    def __post_init__(self) -> None:
        for name in ("frame_skip", "max_episode_steps"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"TaskConfig.{name} must be an int >= 1, got {v!r}")
        for name in ("ctrl_cost", "alive_bonus", "reset_noise"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"TaskConfig.{name} must be >= 0, got {getattr(self, name)!r}")
        for name in ("fall_fraction", "rotation_limit", "edge_margin"):
            v = getattr(self, name)
            if v is not None and not v >= 0:
                raise ValueError(f"TaskConfig.{name} must be >= 0 or None (off), got {v!r}")
        if self.invalid_action not in ("raise", "terminate"):
            raise ValueError(f"TaskConfig.invalid_action must be 'raise' or 'terminate', got {self.invalid_action!r}")
        if not isinstance(self.torso_contact, bool):
            raise ValueError(f"TaskConfig.torso_contact must be a bool, got {self.torso_contact!r}")
        if len(self.crop) != 3 or not all(v > 0 for v in self.crop):
            raise ValueError(f"TaskConfig.crop must be (behind, ahead, side) metres > 0, got {self.crop!r}")


class SardEnv(gymnasium.Env):
    """Base of the six tasks: one design, compiled through the cache, simulated with MuJoCo.

    Parameters
    ----------
    design : symdesign.DesignGraph
        The robot (see :mod:`sard.robots` for the attribute conventions); ``reset(options={"design": D})`` swaps
        it (same ``n``; the spaces then follow the new design).
    params : the task's :attr:`params_class`, optional
        The task's own parameters (its arena, reward weights, goals; each params class tables its fields); ``None``:
        ``params_class()``, the published values. Stored as ``self.params``.
    config : TaskConfig, optional
        Common settings; ``max_episode_steps`` overrides ``config.max_episode_steps``.
    render_mode : {"rgb_array", None}
    cache : robots.ModelCache, optional
        Where skeletons' templates (and designs that are not written, :func:`sard.fastmodel.writable`) are compiled;
        default :data:`sard.robots.default_cache` with the process's shared :data:`sard.fastmodel.default_models`.
        The env owns its model and ``MjData`` (:class:`sard.fastmodel.ModelSlot`): a new design of the same skeleton
        is written into the model and the ``MjData`` reused, bit for bit a fresh compile's.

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

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 25}
    task_dim: ClassVar[int] = 0
    uses_crop: ClassVar[bool] = False
    #: The terminations this task applies (of ``"fall"``, ``"torso_contact"``, ``"rotation"``, ``"edge"``), each
    #: switched off globally by its :class:`TaskConfig` field.
    terminations: ClassVar[frozenset[str]] = frozenset({"fall", "torso_contact", "rotation"})
    #: The task's parameters dataclass: ``params=None`` builds its defaults, any other ``params`` must be one.
    params_class: ClassVar[type]

    def __init__(
        self,
        design: sd.DesignGraph,
        params: Any = None,
        config: TaskConfig | None = None,
        max_episode_steps: int | None = None,
        render_mode: str | None = None,
        cache: robots.ModelCache | None = None,
    ) -> None:
        if params is None:
            params = self.params_class()
        elif not isinstance(params, self.params_class):
            raise TypeError(f"params of {type(self).__name__} must be a {self.params_class.__name__}, got "
                            f"{type(params).__name__}")
        self.params = params
        config = TaskConfig() if config is None else config
        if not isinstance(config, TaskConfig):
            raise TypeError(f"config must be a TaskConfig, got {type(config).__name__}")
        if max_episode_steps is not None:
            config = replace(config, max_episode_steps=max_episode_steps)
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.config = config
        self.render_mode = render_mode
        self._slot = ModelSlot(None if cache is None else SkeletonModels(cache))
        self.n = design.n if isinstance(design, sd.DesignGraph) else None
        self.arena = self.make_arena()
        self._crop_points = crop_offsets(*config.crop, self.arena.resolution) if self.uses_crop else np.zeros((0, 2))
        self._buffers: ObservationBuffers | None = None  # built by _observe, once per design
        self._spaces: dict[int, tuple[spaces.Dict, spaces.Box]] = {}  # (observation, action) by number of limbs
        # per compiled model (weakly held: models handed back and dropped are forgotten): torso body, element ids
        self._model_ids: weakref.WeakKeyDictionary[mujoco.MjModel, tuple[int, ...]] = weakref.WeakKeyDictionary()
        self._renderer = None
        self.heights: np.ndarray | None = None
        self.design: sd.DesignGraph | None = None
        self._set_design(design)
        self.dt = float(self.model.opt.timestep) * config.frame_skip
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.dt))}
        self._angmom_sum, self._angmom_count = 0.0, 0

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

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        """``(reward terms, terminated, info)`` from the torso position before and after a step; the terms (by
        name, without ``reward_``) are summed into the reward and reported as ``info["reward_<name>"]``."""
        raise NotImplementedError

    # ----------------------------------------------------------------- design
    def _set_design(self, design: sd.DesignGraph) -> None:
        if not isinstance(design, sd.DesignGraph):
            raise TypeError(f"design must be a symdesign.DesignGraph, got {type(design).__name__}")
        if design.n != self.n:
            raise ValueError(f"design has n = {design.n} root slots but this environment was made for n = {self.n}")
        robot, data = self._slot.load(design, self.config.bounds, self.config.build, self.arena)
        if self.design is not None and robot is self.robot:
            return
        self.robot = robot
        self.design = design.copy()
        self._buffers = None
        N = len(design)
        if N not in self._spaces:  # the spaces depend on the number of limbs only: made once per size
            self._spaces[N] = (observation_space(N, self.task_dim + len(self._crop_points)),
                               spaces.Box(-1.0, 1.0, (N,), np.float32))
        self.observation_space, self.action_space = self._spaces[N]
        self._edges = edge_index(design)
        self.model, self.data = robot.model, data
        self._warnings = data.warning.number  # a view of the MjData's counters, read twice per step
        ids = self._model_ids.get(self.model)
        if ids is None or ids[0] != robot.torso_body:
            self._model_ids[self.model] = ids = (robot.torso_body, *self._element_ids(self.model, robot.torso_body))
        self._box, self._box_qpos, self._goal_mocap, self._floor, self._torso_qpos, self._torso_dof = ids[1:]
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def _element_ids(self, m: mujoco.MjModel, torso_body: int) -> tuple[int, int, int, int, int, int]:
        """The ids read every step: the box body and its joint's qpos address, the goal's mocap index (-1 where the
        arena has none), the floor geom (names are unique; -1 if none), the torso's free joint qpos and dof
        addresses. They depend on the compiled model only (attributes are written into it), so :meth:`_set_design`
        keeps them per model."""
        box = m.body("box").id if self.arena.box_size else -1
        box_qpos = int(m.jnt_qposadr[m.joint("box_root").id]) if self.arena.box_size else -1
        goal_mocap = int(m.body_mocapid[m.body("goal").id]) if self.arena.goal else -1
        floor = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor")
        free = int(m.body_jntadr[torso_body])
        return box, box_qpos, goal_mocap, floor, int(m.jnt_qposadr[free]), int(m.jnt_dofadr[free])

    # ---------------------------------------------------------------- terrain
    def ground_height(self, x: float, y: float) -> float:
        """Terrain height (m) below ``(x, y)`` (nearest cell); 0 on a plane."""
        if self.heights is None:
            return 0.0
        return float(self.arena.lookup(self.heights, [x, y])[0])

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
        """The published egocentric crop: the offsets rotated by the torso's yaw, heights relative to the cell under
        the torso."""
        R = self.data.xmat[self.robot.torso_body].reshape(3, 3)
        heading = R[:2, 0] / max(np.linalg.norm(R[:2, 0]), 1e-9)
        rot = np.array([[heading[0], -heading[1]], [heading[1], heading[0]]])
        torso = self.data.xpos[self.robot.torso_body, :2]
        heights = self.arena.lookup(self.heights, torso + self._crop_points @ rot.T)
        return heights - self.arena.lookup(self.heights, torso)[0]

    # -------------------------------------------------------------------- api
    def torso_local(self, point: np.ndarray) -> np.ndarray:
        """A world point in the torso frame."""
        R = self.data.xmat[self.robot.torso_body].reshape(3, 3)
        return (np.asarray(point) - self.data.xpos[self.robot.torso_body]) @ R

    def torso_position(self) -> np.ndarray:
        """The torso's world position (its free joint's ``qpos``)."""
        return self.data.qpos[self._torso_qpos : self._torso_qpos + 3].copy()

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
        self.place_robot()
        mujoco.mj_forward(m, d)
        self._steps = 0
        self._angmom_sum, self._angmom_count = 0.0, 0

    def place_robot(self) -> None:
        """Put the torso at :meth:`start_xy`, ``init_height`` above the ground, and add the reset noise (called by
        :meth:`reset_state` after :meth:`reset_task`; ``mj_forward`` follows)."""
        d = self.data
        x, y = self.start_xy()
        q, v = self._torso_qpos, self._torso_dof
        d.qpos[q : q + 3] = x, y, self.robot.init_height + self.ground_height(x, y)
        noise = self.config.reset_noise
        if noise:
            r, rng = self.robot, self.np_random
            qpos, dofs = r.qpos_adr, r.dof_adr
            if self.config.reset_noise_torso:
                qpos, dofs = np.r_[np.arange(q, q + 7), qpos], np.r_[np.arange(v, v + 6), dofs]
            d.qpos[qpos] += rng.uniform(-noise, noise, len(qpos))
            d.qvel[dofs] += rng.uniform(-noise, noise, len(dofs))
            d.qpos[q + 3 : q + 7] /= np.linalg.norm(d.qpos[q + 3 : q + 7])

    def step(self, action: Any) -> tuple[dict, float, bool, bool, dict]:
        reward, terminated, truncated, info = self.advance(action)
        return self._observe(), reward, terminated, truncated, info

    def advance(self, action: Any) -> tuple[float, bool, bool, dict[str, Any]]:
        """The physics part of :meth:`step`: ``(reward, terminated, truncated, info)`` without the observation."""
        a = check_real_array(action, "action")  # complex, bool, text: a TypeError, never cast silently
        if a.shape != self.action_space.shape:
            raise ValueError(f"action must have shape {self.action_space.shape}, got {a.shape}")
        return self._advance(a)

    def _advance(self, a: np.ndarray) -> tuple[float, bool, bool, dict[str, Any]]:
        """:meth:`advance` of an action already checked: a float64 array of the action space's shape (the
        vectorised env checks a batch of actions once)."""
        finite = np.isfinite(a)
        if not finite.all():
            if self.config.invalid_action == "raise":
                i = int(np.flatnonzero(~finite)[0])
                raise ValueError(f"action[{i}] is not finite ({a[i]}); TaskConfig.invalid_action='terminate' ends "
                                 f"the episode instead")
            self._steps += 1
            return 0.0, True, False, {"unstable": True, "invalid_action": True}
        before = self.torso_position()
        warnings = self._divergence_warnings()
        self.data.ctrl[:] = a  # MuJoCo clamps controls to ctrlrange [-1, 1]; the control cost uses a as given
        mujoco.mj_step(self.model, self.data, self.config.frame_skip)
        self._steps += 1
        reward, terminated, info = self.step_outcome(before, a)
        # a diverged simulation (MuJoCo then resets the state, teleporting the torso) earns no task reward
        unstable = (self._divergence_warnings() != warnings
                    or not np.abs(self.data.qvel).max(initial=0.0) <= DIVERGED_QVEL)
        info["unstable"], info["invalid_action"] = unstable, False
        if unstable:
            reward, terminated = info["reward_ctrl"], True
        return reward, terminated, self._steps >= self.config.max_episode_steps, info

    def _divergence_warnings(self) -> tuple[int, ...]:
        """MuJoCo's counters of the warnings after which it resets a diverged state (bad qpos, qvel, qacc)."""
        return tuple(self._warnings[_DIVERGENCE].tolist())

    def step_outcome(self, before: np.ndarray, action: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        """Reward (the sum of the terms), termination and info after the physics of one step."""
        after = self.torso_position()
        terms, task_done, info = self.task_reward(before, after)
        ended = self.episode_rules(after)
        terminated = bool(task_done or any(ended.values()))
        done = terminated or self._steps >= self.config.max_episode_steps
        terms = {**terms, "alive": 0.0 if done else self.config.alive_bonus,
                 "ctrl": -self.config.ctrl_cost * float(action @ action)}
        info.update({f"reward_{k}": float(v) for k, v in terms.items()}, **ended)
        return float(sum(terms.values())), terminated, info

    def episode_rules(self, torso: np.ndarray) -> dict[str, bool]:
        """The terminations of :attr:`terminations` after a step, by name (``fallen``, ``torso_contact``,
        ``rotation``, ``outside``); a rule not applied or switched off is ``False``."""
        c, rules = self.config, self.terminations
        fallen = contact = rotation = outside = False
        if c.fall_fraction is not None and "fall" in rules:
            ground = self.ground_height(torso[0], torso[1])
            fallen = bool(torso[2] - ground <= c.fall_fraction * self.robot.init_height)
        if c.torso_contact and "torso_contact" in rules:
            contact = self.torso_touches_ground()
        if c.rotation_limit is not None:
            a = self.robot.angmom_adr
            L = self.data.sensordata[a : a + 3]
            self._angmom_sum += math.sqrt(float(L.dot(L)))  # np.linalg.norm's arithmetic: sqrt(x . x)
            self._angmom_count += 1
            if "rotation" in rules:
                rotation = round(self._angmom_sum / self._angmom_count, 2) >= c.rotation_limit
        if c.edge_margin is not None and "edge" in rules:
            _, _, y0, y1 = self.arena.bounds
            outside = bool(min(torso[1] - y0, y1 - torso[1]) <= c.edge_margin)
        return {"fallen": fallen, "torso_contact": contact, "rotation": rotation, "outside": outside}

    def torso_touches_ground(self) -> bool:
        """Whether a contact of the last step joins the torso geom and the ground (the geom named ``"floor"``)."""
        n = self.data.ncon
        if not n or self._floor < 0:
            return False
        torso, floor = self.robot.torso_geom, self._floor  # two distinct geoms: a pair holds both, either way round
        return any((g1 == torso and g2 == floor) or (g1 == floor and g2 == torso)
                   for g1, g2 in self.data.contact.geom[:n].tolist())  # Python: numpy is slower on a few rows

    def global_features(self, torso: np.ndarray) -> np.ndarray:
        """``"global"`` from the batched torso part (orientation and velocities)."""
        q = self.torso_position()
        parts = [[q[2] - self.ground_height(q[0], q[1])], torso, self.task_inputs()]
        if self.uses_crop:
            parts.append(self._crop())
        return np.concatenate(parts)

    def _observe(self) -> dict[str, np.ndarray]:
        if self._buffers is None:
            self._buffers = ObservationBuffers(1, len(self.design))
            self._buffers.set_design(0, self.robot, self.design)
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
