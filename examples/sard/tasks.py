"""The paper's six tasks (appendix "Details of the Tasks", adapted from DERL) as gymnasium 1.x environments.

Registered ids (``gymnasium.make(id, design=D, ...)``): ``symdesign/LocomotionFlat-v0``,
``symdesign/LocomotionVariable-v0``, ``symdesign/EscapeBowl-v0``, ``symdesign/PointNav-v0``,
``symdesign/Patrol-v0``, ``symdesign/ManipulateBox-v0``; :func:`make_task` takes the short names of
:data:`TASKS`.

Common rules, observations and actions: :mod:`sard.env` (the base :class:`~sard.env.SardEnv`) and
:mod:`sard.observations`; arenas and terrain: :mod:`sard.arenas`.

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
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import gymnasium
import numpy as np

import symdesign as sd

from .arenas import TaskArena, VariableTerrainParams, bowl_terrain, variable_terrain
from .env import SardEnv

__all__ = [
    "TASKS",
    "EscapeBowlEnv",
    "EscapeBowlParams",
    "LocomotionFlatEnv",
    "LocomotionParams",
    "LocomotionVariableEnv",
    "LocomotionVariableParams",
    "ManipulateBoxEnv",
    "ManipulateBoxParams",
    "PatrolEnv",
    "PatrolParams",
    "PointNavEnv",
    "PointNavParams",
    "make_task",
    "register",
]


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
class LocomotionVariableParams:
    """``arena``: size (m); ``forward_weight``: ``w_x``; ``terrain``: the hills/steps/rubble generator's settings."""

    arena: tuple[float, float] = (100.0, 100.0)
    forward_weight: float = 1.0
    terrain: VariableTerrainParams = field(default_factory=VariableTerrainParams)


class LocomotionVariableEnv(SardEnv):
    """Locomotion on Variable Terrain: a new hills/steps/rubble heightfield every episode, reward the +x velocity;
    observes an egocentric heightfield crop."""

    uses_crop = True

    def __init__(self, design: sd.DesignGraph, params: LocomotionVariableParams | None = None, **kwargs: Any) -> None:
        self.params = LocomotionVariableParams() if params is None else params
        super().__init__(design, **kwargs)

    def make_arena(self) -> TaskArena:
        return TaskArena(self.params.arena, terrain=True)

    def start_xy(self) -> np.ndarray:
        return np.array([-self.params.arena[0] / 2 + 2.0, 0.0])

    def reset_task(self) -> None:
        self.set_heights(variable_terrain(self.np_random, self.arena, self.params.terrain))

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        vx = float(after[0] - before[0]) / self.dt
        return self.params.forward_weight * vx, False, {"x_velocity": vx}


@dataclass(frozen=True)
class EscapeBowlParams:
    """A bowl ``depth * (r / radius)^2`` (``r <= radius``, flat beyond) with ``hills`` random bumps of height
    ``hill_height`` and width ``hill_sigma`` in the ring ``[0.3, 1] * radius`` (:func:`sard.arenas.bowl_terrain`);
    ``distance_weight``: ``w_d``; escaping means ``radius`` from the start."""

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
        p = self.params
        self.set_heights(bowl_terrain(self.np_random, self.arena, p.radius, p.depth, p.hills, p.hill_height,
                                      p.hill_sigma))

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
    terrain: VariableTerrainParams = field(default_factory=VariableTerrainParams)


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
