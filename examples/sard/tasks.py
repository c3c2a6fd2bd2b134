"""The paper's six tasks as the published SARD code runs them (``design_opt/cfg/derl_configs/eval/*.yml`` and
DERL's task files, vendored by SARD), as gymnasium 1.x environments.

Registered ids (``gymnasium.make(id, design=D, ...)``): ``symdesign/LocomotionFlat-v0``,
``symdesign/LocomotionVariable-v0``, ``symdesign/EscapeBowl-v0``, ``symdesign/PointNav-v0``,
``symdesign/Patrol-v0``, ``symdesign/ManipulateBox-v0``; :func:`make_task` takes the short names of
:data:`TASKS`. :data:`TASKS` also holds Transform2Act's three planar tasks of the paper's Table 7
(:mod:`sard.planar`): ``Swimmer``, ``Locomotion2D`` and ``GapCrosser``, registered the same way.

The episode rules (1,000 steps, alive bonus, control cost, the terminations and which task applies which), the
observation and the actions are :mod:`sard.env`'s and :mod:`sard.observations`'; arenas and terrain
:mod:`sard.arenas`. Each task's class docstring tables its reward terms (reported in ``info`` as
``reward_<name>``, with ``reward_alive`` and ``reward_ctrl`` of every task), terminations and task observation.
Distances use the torso body's position, horizontal unless stated; per-step differences are over one control step
(``dt = 0.04`` s). The world's ground is at ``z = 0`` (the published floors' top is at ``z = 1``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, ClassVar

import gymnasium
import mujoco
import numpy as np

import symdesign as sd

from .arenas import TaskArena, VariableTerrainParams, bowl_terrain, variable_terrain
from .env import SardEnv, TaskConfig
from .planar import GapCrosserEnv, Locomotion2DEnv, PlanarEnv, SwimmerEnv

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
    "task_config",
]


def _horizontal(a: np.ndarray, b: np.ndarray) -> float:
    return math.hypot(float(a[0] - b[0]), float(a[1] - b[1]))


def _corridor(x_range: tuple[float, float], half_width: float, **kwargs: Any) -> TaskArena:
    x0, x1 = x_range
    return TaskArena((x1 - x0, 2 * half_width), center=((x0 + x1) / 2, 0.0), **kwargs)


@dataclass(frozen=True)
class LocomotionParams:
    """Locomotion on Flat Terrain's parameters (published ``locomotion_ft.yml``: terrain size (75, 75),
    ``START_FLAT 3``).

    ==================  =================  =============================================================================
    field               default            meaning
    ==================  =================  =============================================================================
    ``x_range``         ``(-3.0, 147.0)``  the walled corridor's x extent (m); the robot starts at the origin
    ``half_width``      ``75.0``           the corridor spans ``[-half_width, half_width]`` in y (m)
    ``walls``           ``True``           walls 0.5 m outside the floor's edges
    ``forward_weight``  ``1.0``            ``w_x``, the weight of the forward-velocity term
    ==================  =================  =============================================================================

    Examples
    --------
    >>> LocomotionParams().x_range
    (-3.0, 147.0)
    """

    x_range: tuple[float, float] = (-3.0, 147.0)
    half_width: float = 75.0
    walls: bool = True
    forward_weight: float = 1.0


class LocomotionFlatEnv(SardEnv):
    """Locomotion on Flat Terrain: walk along +x of a flat walled corridor, starting at the origin.

    ==================  ================================================================================
    reward term         ``forward = w_x (x_t - x_{t-1}) / dt``, ``w_x = 1``
    terminations        falling, torso touches the floor, within 1 m of a side edge (``|y| >= 74``)
    task observation    none
    arena               flat, x in [-3, 147], y in [-75, 75], walls 0.5 m outside
    ==================  ================================================================================
    """

    terminations: ClassVar[frozenset[str]] = frozenset({"fall", "torso_contact", "edge"})

    params_class = LocomotionParams

    def make_arena(self) -> TaskArena:
        p = self.params
        return _corridor(p.x_range, p.half_width, walls=p.walls)

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        vx = float(after[0] - before[0]) / self.dt
        return {"forward": self.params.forward_weight * vx}, False, {"x_velocity": vx}


@dataclass(frozen=True)
class LocomotionVariableParams:
    """Locomotion on Variable Terrain's parameters (published ``locomotion_vt.yml``: terrain size (50, 50),
    ``START_FLAT 3``).

    ==================  ===========================  ===================================================================
    field               default                      meaning
    ==================  ===========================  ===================================================================
    ``x_range``         ``(-3.0, 97.0)``             the walled corridor's x extent (m); the robot starts at the origin
    ``half_width``      ``50.0``                     the corridor spans ``[-half_width, half_width]`` in y (m)
    ``walls``           ``True``                     walls 0.5 m outside the floor's edges
    ``resolution``      ``0.1``                      the heightfield's cell size (m)
    ``forward_weight``  ``1.0``                      ``w_x``, the weight of the forward-velocity term
    ``terrain``         ``VariableTerrainParams()``  the terrain generator's settings
                                                     (:class:`sard.arenas.VariableTerrainParams`); a new terrain every
                                                     episode
    ==================  ===========================  ===================================================================

    Examples
    --------
    >>> LocomotionVariableParams().terrain.step_height
    0.2
    """

    x_range: tuple[float, float] = (-3.0, 97.0)
    half_width: float = 50.0
    walls: bool = True
    resolution: float = 0.1
    forward_weight: float = 1.0
    terrain: VariableTerrainParams = field(default_factory=VariableTerrainParams)


class LocomotionVariableEnv(LocomotionFlatEnv):
    """Locomotion on Variable Terrain: as LocomotionFlat on a new hills/steps/rubble heightfield every episode.

    ==================  ================================================================================
    reward term         ``forward = w_x (x_t - x_{t-1}) / dt``, ``w_x = 1``
    terminations        falling, torso touches the terrain, within 1 m of a side edge (``|y| >= 49``)
    task observation    the heightfield crop (1,410 heights, :func:`sard.observations.crop_offsets`)
    arena               x in [-3, 97], y in [-50, 50], walls; 6 m flat start, then flat segments of 2, 4 or 6 m
                        between hills (8 or 16 m, 0.6-1.2 m high), steps (24 or 32 m, 0.2 m each, up to 0.6 m)
                        and rubble (8 or 16 m, ridges 0.2-0.3 m), heights every 0.1 m
    ==================  ================================================================================
    """

    uses_crop = True

    params_class = LocomotionVariableParams

    def make_arena(self) -> TaskArena:
        p = self.params
        return _corridor(p.x_range, p.half_width, walls=p.walls, terrain=True, resolution=p.resolution)

    def reset_task(self) -> None:
        self.set_heights(variable_terrain(self.np_random, self.arena, self.params.terrain))


@dataclass(frozen=True)
class EscapeBowlParams:
    """Escape Bowl's parameters (published ``escape.yml``, DERL ``modules/bowl.py``).

    ===================  ===============  ==============================================================================
    field                default          meaning
    ===================  ===============  ==============================================================================
    ``size``             ``100.0``        the square heightfield's side (m), centred on the origin
    ``resolution``       ``0.1``          the heightfield's cell size (m)
    ``max_z``            ``1.3``          the bowl's height scale (m) (:func:`sard.arenas.bowl_terrain`)
    ``bumps``            ``(0.15, 1.0)``  the range of the uniform bump factors that multiply ``max_z``
    ``bump_grid``        ``50``           bumps per side of the square (a 2 m grid at the defaults)
    ``escape_distance``  ``42.0``         the horizontal distance from the centre (m) that counts as escaped; it ends
                                          the episode
    ``escape_bonus``     ``100.0``        the reward paid on the step of the escape
    ``distance_weight``  ``1.0``          ``w_d``, the weight of the distance-gained term
    ===================  ===============  ==============================================================================

    Examples
    --------
    >>> EscapeBowlParams().escape_distance
    42.0
    """

    size: float = 100.0
    resolution: float = 0.1
    max_z: float = 1.3
    bumps: tuple[float, float] = (0.15, 1.0)
    bump_grid: int = 50
    escape_distance: float = 42.0
    escape_bonus: float = 100.0
    distance_weight: float = 1.0


class EscapeBowlEnv(SardEnv):
    """Escape Bowl: start at the centre of a bumpy bowl and get away from it.

    ==================  ================================================================================
    reward terms        ``distance = w_d (d_t - d_{t-1})``, ``d = ||(x, y)||`` (metres per step, not per second:
                        the published form), ``w_d = 1``; ``escape = 100`` on the step ``d >= 42``
    terminations        torso touches the terrain, rotation, escape (``d >= 42``); no falling rule (published)
    task observation    the heightfield crop (1,410 heights)
    arena               100 x 100 m heightfield at 0.1 m, no walls: a ring rising to its rim at 25 m and falling
                        to 0 at 50 m, 1.3 m times bumps uniform in [0.15, 1] on a 2 m grid
    ==================  ================================================================================
    """

    uses_crop = True
    terminations: ClassVar[frozenset[str]] = frozenset({"torso_contact", "rotation"})

    params_class = EscapeBowlParams

    def make_arena(self) -> TaskArena:
        p = self.params
        return TaskArena((p.size, p.size), terrain=True, resolution=p.resolution, max_height=1.5 * p.max_z)

    def reset_task(self) -> None:
        p = self.params
        self.set_heights(bowl_terrain(self.np_random, self.arena, p.max_z, p.bumps, p.bump_grid))

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        p = self.params
        d0, d1 = _horizontal(before, np.zeros(2)), _horizontal(after, np.zeros(2))
        escaped = d1 >= p.escape_distance
        terms = {"distance": p.distance_weight * (d1 - d0), "escape": p.escape_bonus if escaped else 0.0}
        return terms, escaped, {"distance": d1, "escaped": escaped}


class _GoalEnv(SardEnv):
    """A task with a goal, observed relative to the torso in its frame (3-D)."""

    task_dim = 3

    def set_goal(self, xy: Any) -> None:
        """Move the goal (and its marker) to ``(x, y)``, ``goal_height`` above the ground."""
        x, y = np.asarray(xy, dtype=np.float64)
        self.goal = np.array([x, y, self.ground_height(x, y) + self.params.goal_height])
        self.data.mocap_pos[self._goal_mocap] = self.goal

    def task_inputs(self) -> np.ndarray:
        return self.torso_local(self.goal)

    def reach_terms(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], float]:
        """The published ``ReachReward``: ``goal = w_ag (g_{t-1} - g_t)``, ``reach = bonus`` if ``g_t <= radius``."""
        p = self.params
        g0, g1 = _horizontal(before, self.goal), _horizontal(after, self.goal)
        return {"goal": p.goal_weight * (g0 - g1), "reach": p.bonus if g1 <= p.radius else 0.0}, g1


@dataclass(frozen=True)
class PointNavParams:
    """Point Navigation's parameters (published ``point_nav.yml``: terrain size (50, 50), ``CENTER_FLAT 50``).

    ===============  ================  =================================================================================
    field            default           meaning
    ===============  ================  =================================================================================
    ``x_range``      ``(0.0, 100.0)``  the walled square's x extent (m)
    ``half_width``   ``50.0``          the square spans ``[-half_width, half_width]`` in y (m)
    ``walls``        ``True``          walls 0.5 m outside the floor's edges
    ``start``        ``(50.0, 0.0)``   where the torso starts, ``(x, y)`` (m): the floor's centre
    ``goal_margin``  ``(6.5, 10.5)``   the goals' least distance ``(x, y)`` from the floor's edges (m)
    ``grid``         ``0.1``           the goals' lattice spacing (m)
    ``goal_height``  ``0.11``          the goal's height above the ground (m)
    ``goal_weight``  ``100.0``         ``w_ag``, the weight of the distance-to-goal term
    ``bonus``        ``10.0``          the reward on every step within ``radius`` of the goal
    ``radius``       ``0.5``           the success radius (m)
    ===============  ================  =================================================================================

    Examples
    --------
    >>> PointNavParams().start
    (50.0, 0.0)
    """

    x_range: tuple[float, float] = (0.0, 100.0)
    half_width: float = 50.0
    walls: bool = True
    start: tuple[float, float] = (50.0, 0.0)
    goal_margin: tuple[float, float] = (6.5, 10.5)
    grid: float = 0.1
    goal_height: float = 0.11
    goal_weight: float = 100.0
    bonus: float = 10.0
    radius: float = 0.5


class PointNavEnv(_GoalEnv):
    """Point Navigation: reach a random goal; a new goal every episode.

    ==================  ================================================================================
    reward terms        ``goal = w_ag (g_{t-1} - g_t)``, ``g`` the horizontal torso-goal distance, ``w_ag = 100``;
                        ``reach = 10`` on every step with ``g_t <= 0.5`` (no termination on success)
    terminations        falling, torso touches the floor, rotation
    task observation    goal minus torso position in the torso frame (3)
    arena               flat 100 x 100 m (x in [0, 100]), walls; start at the centre (50, 0); goal uniform on the
                        0.1 m lattice, x in [6.5, 93.4], y in [-39.5, 39.4]
    ==================  ================================================================================
    """

    params_class = PointNavParams

    def make_arena(self) -> TaskArena:
        p = self.params
        return _corridor(p.x_range, p.half_width, walls=p.walls, goal=True)

    def start_xy(self) -> np.ndarray:
        return np.array(self.params.start)

    def reset_task(self) -> None:
        p, (x0, x1, y0, y1) = self.params, self.arena.bounds
        (mx, my), g = p.goal_margin, p.grid
        col = self.np_random.integers(round(mx / g), round((x1 - x0 - mx) / g))
        row = self.np_random.integers(round(my / g), round((y1 - y0 - my) / g))
        self.set_goal([x0 + col * g, y0 + row * g])

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        terms, g1 = self.reach_terms(before, after)
        return terms, False, {"goal_distance": g1, "reached": bool(terms["reach"])}


@dataclass(frozen=True)
class PatrolParams:
    """Patrol's parameters (published ``patrol.yml``: a 60 x 60 m box, no walls).

    =================  ===============  ================================================================================
    field              default          meaning
    =================  ===============  ================================================================================
    ``size``           ``60.0``         the square floor's side (m), centred on the origin
    ``start``          ``(-5.0, 0.0)``  where the torso starts, ``(x, y)`` (m)
    ``half_distance``  ``5.0``          the two targets are ``(+-half_distance, 0)`` (m)
    ``goal_height``    ``0.11``         the goal's height above the ground (m)
    ``goal_weight``    ``100.0``        ``w_ag``, the weight of the distance-to-goal term (as PointNav)
    ``bonus``          ``10.0``         the reward on the step that reaches the goal (as PointNav)
    ``radius``         ``0.5``          within this distance (m) the goal is reached and switches to the other target
    =================  ===============  ================================================================================

    Examples
    --------
    >>> PatrolParams().half_distance
    5.0
    """

    size: float = 60.0
    start: tuple[float, float] = (-5.0, 0.0)
    half_distance: float = 5.0
    goal_height: float = 0.11
    goal_weight: float = 100.0
    bonus: float = 10.0
    radius: float = 0.5


class PatrolEnv(_GoalEnv):
    """Patrol: run back and forth between ``(+5, 0)`` and ``(-5, 0)``, starting at ``(-5, 0)`` with the goal
    ``(+5, 0)``; within 0.5 m the goal switches to the other target (the step is paid against the goal it reached).

    ==================  ================================================================================
    reward terms        ``goal = w_ag (g_{t-1} - g_t)`` toward the current goal, ``w_ag = 100``;
                        ``reach = 10`` on the step ``g_t <= 0.5`` (the goal then switches)
    terminations        falling, torso touches the floor, rotation
    task observation    goal minus torso position in the torso frame (3)
    arena               flat 60 x 60 m centred on the origin, no walls
    ==================  ================================================================================
    """

    params_class = PatrolParams

    def make_arena(self) -> TaskArena:
        return TaskArena((self.params.size, self.params.size), goal=True)

    def start_xy(self) -> np.ndarray:
        return np.array(self.params.start)

    def reset_task(self) -> None:
        self.set_goal([self.params.half_distance, 0.0])

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        terms, g1 = self.reach_terms(before, after)
        reached = bool(terms["reach"])
        if reached:
            self.set_goal([-self.goal[0], 0.0])
        return terms, False, {"goal_distance": g1, "reached": reached}


@dataclass(frozen=True)
class ManipulateBoxParams:
    """Manipulate Box's parameters (published ``manipulation_box.yml``: terrain size (15, 15), ``START_FLAT 2``, flat).

    ================  ================  ================================================================================
    field             default           meaning
    ================  ================  ================================================================================
    ``x_range``       ``(-2.0, 28.0)``  the walled corridor's x extent (m)
    ``half_width``    ``15.0``          the corridor spans ``[-half_width, half_width]`` in y (m)
    ``walls``         ``True``          walls 0.5 m outside the floor's edges
    ``box_size``      ``0.4``           the cube's side (m; the published ``BOX_SIDE 0.2`` is the half-size)
    ``box_mass``      ``1.0``           the cube's mass (kg)
    ``box_x``         ``(15, 25)``      the box's x is ``min(k, box_x_max)``, ``k`` an integer in this half-open range
    ``box_x_max``     ``21.8``          the cap on the box's x (m)
    ``box_y``         ``4.8``           the box's y lies on the 0.1 m lattice in ``[-box_y, box_y)``
    ``goal_x``        ``21.5``          the goal's x (m)
    ``goal_y``        ``4.5``           the goal's y lies on the 0.1 m lattice in ``[-goal_y, goal_y)``
    ``goal_height``   ``0.11``          the goal's height above the ground (m)
    ``reach_weight``  ``100.0``         ``w_ao``, the weight of the robot-box distance term
    ``push_weight``   ``100.0``         ``w_og``, the weight of the box-goal distance term
    ``bonus``         ``10.0``          ``reach_bonus`` (once, on reaching the box) and ``push_bonus`` (every step the
                                        box is within ``radius`` of the goal)
    ``radius``        ``0.5``           the success radius (m) of both: robot to box and box to goal
    ================  ================  ================================================================================

    Examples
    --------
    >>> ManipulateBoxParams().box_size
    0.4
    """

    x_range: tuple[float, float] = (-2.0, 28.0)
    half_width: float = 15.0
    walls: bool = True
    box_size: float = 0.4
    box_mass: float = 1.0
    box_x: tuple[int, int] = (15, 25)
    box_x_max: float = 21.8
    box_y: float = 4.8
    goal_x: float = 21.5
    goal_y: float = 4.5
    goal_height: float = 0.11
    reach_weight: float = 100.0
    push_weight: float = 100.0
    bonus: float = 10.0
    radius: float = 0.5


class ManipulateBoxEnv(SardEnv):
    """Manipulate Box: reach a 0.4 m cube, then push it to a goal (the published staging).

    ==================  ================================================================================
    reward terms        ``reach = w_ao (o_{t-1} - o_t)`` every step, ``o`` the smallest 3-D distance between the
                        robot's points (torso centre, every limb capsule's centre and ends) and the box's face
                        centres, ``w_ao = 100``; ``reach_bonus = 10`` once, on the first step ``o_t <= 0.5``
                        (the box is then reached); once reached (from that step on): ``push = w_og (b_{t-1} -
                        b_t)``, ``b`` the horizontal box-goal distance, ``w_og = 100``, and ``push_bonus = 10``
                        on every step ``b_t <= 0.5`` (no termination on success)
    terminations        falling, torso touches the floor, rotation
    task observation    12, each row in the torso frame: box minus torso position, box minus torso linear
                        velocity, the box's angular velocity (its free joint's, box-local: the published quirk),
                        goal minus torso position
    arena               flat corridor x in [-2, 28], y in [-15, 15], walls; box at x in {15, ..., 21, 21.8},
                        y in [-4.8, 4.7] (0.1 m lattice), dropped from 0.1 m; goal at x = 21.5, y in [-4.5, 4.4]
    ==================  ================================================================================
    """

    task_dim = 12

    params_class = ManipulateBoxParams

    def make_arena(self) -> TaskArena:
        p = self.params
        return _corridor(p.x_range, p.half_width, walls=p.walls, goal=True, box_size=p.box_size,
                         box_mass=p.box_mass)

    def reset_task(self) -> None:
        p, rng = self.params, self.np_random
        box = np.array([min(float(rng.integers(*p.box_x)), p.box_x_max), rng.integers(-10 * p.box_y,
                                                                                          10 * p.box_y) / 10])
        q = self._box_qpos
        self.data.qpos[q : q + 3] = [*box, self.ground_height(*box) + p.box_size / 2 + 0.1]
        self.data.qpos[q + 3 : q + 7] = [1.0, 0.0, 0.0, 0.0]
        gx, gy = p.goal_x, rng.integers(-10 * p.goal_y, 10 * p.goal_y) / 10
        self.goal = np.array([gx, gy, self.ground_height(gx, gy) + p.goal_height])
        self.data.mocap_pos[self._goal_mocap] = self.goal
        m = self.model
        subtree = {self.robot.torso_body}
        for b in range(self.robot.torso_body + 1, m.nbody):
            if m.body_parentid[b] in subtree:
                subtree.add(b)
        self._agent_geoms = np.array([g for g in range(m.ngeom) if m.geom_bodyid[g] in subtree], dtype=np.intp)
        self.reached = False

    def reset_state(self, options: dict[str, Any] | None = None) -> None:
        super().reset_state(options)
        self._o, self._b = self.distances()

    def box_position(self) -> np.ndarray:
        """The box centre (world)."""
        return self.data.qpos[self._box_qpos : self._box_qpos + 3].copy()

    def agent_points(self) -> np.ndarray:
        """The robot's points ``(K, 3)`` (world): every robot geom's centre and, for capsules, its two ends."""
        d, g = self.data, self._agent_geoms
        centre, axis = d.geom_xpos[g], d.geom_xmat[g].reshape(-1, 3, 3)[:, :, 2]
        capsule = self.model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE
        half = np.where(capsule, self.model.geom_size[g, 1], 0.0)[:, None]
        return np.concatenate([centre, centre + half * axis, centre - half * axis])

    def box_faces(self) -> np.ndarray:
        """The box's six face centres ``(6, 3)`` (world)."""
        h = self.params.box_size / 2
        R = self.data.xmat[self._box].reshape(3, 3)
        return self.data.xpos[self._box] + np.concatenate([R.T, -R.T]) * h

    def distances(self) -> tuple[float, float]:
        """``(o, b)``: the robot-box distance (closest robot point to closest face centre, 3-D) and the horizontal
        box-goal distance, at the current kinematics."""
        diff = self.agent_points()[:, None] - self.box_faces()[None]
        return float(np.sqrt((diff**2).sum(-1)).min()), _horizontal(self.data.xpos[self._box], self.goal)

    def task_inputs(self) -> np.ndarray:
        q, d, t = self._box_qpos, self.data, self._torso_dof
        dof = int(self.model.jnt_dofadr[self.model.joint("box_root").id])
        R = d.xmat[self.robot.torso_body].reshape(3, 3)
        return np.concatenate([
            self.torso_local(d.qpos[q : q + 3]),
            (d.qvel[dof : dof + 3] - d.qvel[t : t + 3]) @ R,
            d.qvel[dof + 3 : dof + 6] @ R,
            self.torso_local(self.goal),
        ])

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        p = self.params
        mujoco.mj_kinematics(self.model, self.data)
        o1, b1 = self.distances()
        o0, b0 = self._o, self._b
        self._o, self._b = o1, b1
        terms = {"reach": p.reach_weight * (o0 - o1), "reach_bonus": 0.0, "push": 0.0, "push_bonus": 0.0}
        if not self.reached and o1 <= p.radius:
            self.reached = True
            terms["reach_bonus"] = p.bonus
        if self.reached:
            terms["push"] = p.push_weight * (b0 - b1)
            terms["push_bonus"] = p.bonus if b1 <= p.radius else 0.0
        return terms, False, {"box_distance": o1, "goal_distance": b1, "reached_box": self.reached}


TASKS: dict[str, type[SardEnv]] = {
    "LocomotionFlat": LocomotionFlatEnv,
    "LocomotionVariable": LocomotionVariableEnv,
    "EscapeBowl": EscapeBowlEnv,
    "PointNav": PointNavEnv,
    "Patrol": PatrolEnv,
    "ManipulateBox": ManipulateBoxEnv,
    "Swimmer": SwimmerEnv,
    "Locomotion2D": Locomotion2DEnv,
    "GapCrosser": GapCrosserEnv,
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


def task_config(name: str, n: int) -> TaskConfig:
    """The :class:`~sard.env.TaskConfig` task ``name`` runs designs with ``n`` root slots with by default: the plain
    ``TaskConfig()`` of the six 3-D tasks, the published values of a planar task (:meth:`PlanarEnv.default_config`).

    Examples
    --------
    >>> task_config("LocomotionFlat", 4) == TaskConfig(), task_config("Locomotion2D", 1).build.timestep
    (True, 0.002)
    """
    if name not in TASKS:
        raise ValueError(f"unknown task {name!r}; the tasks are {sorted(TASKS)}")
    cls = TASKS[name]
    return cls.default_config(n) if issubclass(cls, PlanarEnv) else TaskConfig()


def register() -> None:
    """Register the tasks of :data:`TASKS` under ``symdesign/<Name>-v0`` (done on import; idempotent)."""
    for name, cls in TASKS.items():
        env_id = f"symdesign/{name}-v0"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=f"{__name__}:{cls.__name__}")


register()
