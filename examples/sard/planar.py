"""Transform2Act's planar tasks (the paper's Table 7): Swimmer, 2D Locomotion and Gap Crosser, as Transform2Act's
published code runs them (``design_opt/envs/{swimmer,hopper,gap}.py``, ``design_opt/cfg/{swimmer,hopper,gap}.yml``
and ``assets/mujoco_envs/*.xml`` of ``Khrylx/Transform2Act``; sources per value in ``docs/planar.md``).

Registered with the six 3-D tasks (:data:`sard.tasks.TASKS`): ``Swimmer``, ``Locomotion2D`` (the paper's
"2D Locomotion", Transform2Act's ``hopper``) and ``GapCrosser`` (``gap``); gymnasium ids
``symdesign/<name>-v0``. The robots are the design builder's planar mode (:class:`sard.robots.PlanarConfig`): the
robot moves in the x-z plane, the group (``Dih_1`` or ``Dih_2`` for the paper's comparison, ``"plus"`` layout;
any ``n`` builds) acts on it with its mirror ``pi_0`` flipping x, the torso is Transform2Act's root capsule on
three root joints (slide x, slide z, hinge y), every limb hinges about ``-e_y``. The Swimmer's plane is
Transform2Act's x-y plane turned onto x-z (its y becomes z): the published swimmer has no vertical freedom, so
gravity does nothing there, and here it is switched off.

Episode rules (each task's :class:`~sard.env.TaskConfig`, from :meth:`PlanarEnv.default_config`): frame skip 4,
1,000 control steps, the reward ``forward = (x_t - x_{t-1}) / dt`` of the root's x, plus ``alive`` (the published
``alive_bonus``, paid on *every* step, the last included, as published) and ``ctrl = -w mean(a^2)`` (the published
mean over actuators), each in ``info["reward_<name>"]``; reset noise uniform on every ``qpos`` and ``qvel``, the
root joints included; the published terminations in :meth:`PlanarEnv.task_reward` (none for the Swimmer).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

import mujoco
import numpy as np

import symdesign as sd

from .arenas import FlatFloor, Fluid, GapTerrain, GeomContact
from .env import SardEnv, TaskConfig
from .robots import AttributeBounds, BuildConfig, PlanarConfig

__all__ = [
    "GapCrosserEnv",
    "GapCrosserParams",
    "Locomotion2DEnv",
    "Locomotion2DParams",
    "PlanarEnv",
    "SwimmerEnv",
    "SwimmerParams",
]


def _hopper_bounds() -> AttributeBounds:
    """``hopper.yml`` / ``gap.yml``: offset +-0.5 m per axis, size 0.03-0.08 m, ext_start 0-0.5 m, gear 20-400."""
    return AttributeBounds(offset=(-0.5, 0.5), gear=(20.0, 400.0), radius=(0.03, 0.08), ext_start=(0.0, 0.5))


def _hopper_build() -> BuildConfig:
    """``hopper.xml`` / ``gap.xml``: root capsule 0.4 m (radius 0.05, hinge at its centre) 1.25 m up, density 1000,
    timestep 0.002 s with RK4, limb joints +-360 degrees with damping and armature 1, limb friction 2.0, root 0.9,
    every robot geom colliding (parent-child pairs excluded)."""
    return BuildConfig(planar=PlanarConfig(), torso_radius=0.05, attach_radius=0.2, joint_range_deg=360.0,
                       density=1000.0, damping=1.0, armature=1.0, stiffness=0.0, solimplimit=(0.9, 0.95, 0.001),
                       friction=(2.0, 0.005, 0.0001), timestep=0.002, integrator="rk4", self_collision=True)


class PlanarEnv(SardEnv):
    """Base of the planar tasks (module docstring): the root's planar joints, the published reward composition and
    reset noise, the tasks' :class:`~sard.env.TaskConfig` defaults.

    ``torso_position`` is ``(x, 0, z)`` of the root hinge, read from the root joints; ``qpos[0:3]`` are x, height
    and pitch (``root_x``, ``root_z``, ``root_y``).

    Examples
    --------
    >>> D = sd.DesignGraph(1, 3, 3); D.set_node((0,), vectors=[0.9, 0.0, 0.0])
    >>> env = Locomotion2DEnv(D); _ = env.reset(seed=0); env.torso_position().round(2).tolist()
    [0.0, 0.0, 1.25]
    """

    terminations: ClassVar[frozenset[str]] = frozenset()

    def __init__(self, design: sd.DesignGraph, params: Any = None, config: TaskConfig | None = None,
                 **kwargs: Any) -> None:
        if config is None:
            config = self.default_config(design.n if isinstance(design, sd.DesignGraph) else 1)
        super().__init__(design, params, config=config, **kwargs)

    @classmethod
    def default_config(cls, n: int) -> TaskConfig:
        """The published episode rules, attribute bounds and physics of the task for a design with ``n`` slots."""
        raise NotImplementedError

    def torso_position(self) -> np.ndarray:
        q = self._torso_qpos
        return np.array([self.data.qpos[q], 0.0, self.data.qpos[q + 1]])

    def pitch(self) -> float:
        """The root hinge's angle (rad; the published ``qpos[2]``)."""
        return float(self.data.qpos[self._torso_qpos + 2])

    def place_robot(self) -> None:
        """The published reset: ``qpos0`` (root hinge at ``PlanarConfig.root_height``, x = 0) plus uniform noise of
        ``reset_noise`` on every robot ``qpos`` and ``qvel`` (the root joints too, ``reset_noise_torso``)."""
        noise = self.config.reset_noise
        if not noise:
            return
        r, d, rng = self.robot, self.data, self.np_random
        qpos, dofs = r.qpos_adr, r.dof_adr
        if self.config.reset_noise_torso:
            q, v = self._torso_qpos, self._torso_dof
            qpos, dofs = np.r_[np.arange(q, q + 3), qpos], np.r_[np.arange(v, v + 3), dofs]
        d.qpos[qpos] += rng.uniform(-noise, noise, len(qpos))
        d.qvel[dofs] += rng.uniform(-noise, noise, len(dofs))

    def step_outcome(self, before: np.ndarray, action: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        """The published reward: the task's terms, ``alive`` on every step and ``ctrl = -ctrl_cost mean(a^2)``."""
        terms, terminated, info = self.task_reward(before, self.torso_position())
        c = self.config
        terms = {**terms, "alive": c.alive_bonus, "ctrl": -c.ctrl_cost * float(np.mean(np.square(action)))}
        info.update({f"reward_{k}": float(v) for k, v in terms.items()})
        return float(sum(terms.values())), bool(terminated), info

    def x_velocity(self, before: np.ndarray, after: np.ndarray) -> float:
        """The root's x velocity over the last control step (m/s)."""
        return float(after[0] - before[0]) / self.dt


@dataclass(frozen=True)
class SwimmerParams:
    """Swimmer's parameters (published ``swimmer.py``).

    ==================  =======  =======================================================================================
    field               default  meaning
    ==================  =======  =======================================================================================
    ``forward_weight``  ``1.0``  the weight of the forward-velocity term (published 1)
    ==================  =======  =======================================================================================

    Examples
    --------
    >>> SwimmerParams().forward_weight
    1.0
    """

    forward_weight: float = 1.0


class SwimmerEnv(PlanarEnv):
    """Swimmer: swim along +x in a viscous fluid (published ``swimmer.py``, ``swimmer.yml``, ``swimmer.xml``).

    ==================  ================================================================================
    reward terms        ``forward = (x_t - x_{t-1}) / dt`` (dt = 0.04 s); ``ctrl = -1e-4 mean(a^2)``;
                        ``alive = 0``
    terminations        none (truncated after 1,000 steps)
    task observation    none
    arena               fluid of density 4000 and viscosity 0.1, no floor, no gravity (:class:`sard.arenas.Fluid`)
    robot               root capsule 1 m long (radius 0.08) with the hinge at its top end, limbs +-100 degrees,
                        armature 0.1, no damping, density 1000, timestep 0.01 s (RK4); offsets +-1.5 m,
                        radius 0.06-0.20 m, ext_start 0-0.2 m, gear 20-300; no contacts
    ==================  ================================================================================

    Examples
    --------
    >>> D = sd.DesignGraph(1, 3, 3); D.set_node((0,), vectors=[0.6, 0.0, 0.0])
    >>> env = SwimmerEnv(D); _ = env.reset(seed=0); _, r, term, trunc, info = env.step(np.ones(1, np.float32))
    >>> term, info["reward_alive"], env.dt
    (False, 0.0, 0.04)
    """

    params_class = SwimmerParams

    @classmethod
    def default_config(cls, n: int) -> TaskConfig:
        """Published values; with ``n = 2`` the two slot joints end the same 1 m root capsule.

        Examples
        --------
        >>> c = SwimmerEnv.default_config(1); c.ctrl_cost, c.reset_noise, c.build.attach, c.build.timestep
        (0.0001, 0.1, 1.0, 0.01)
        """
        planar = PlanarConfig(torso_back=0.0, root_height=0.0, root_armature=0.1, torso_friction=(1.0, 0.005, 0.0001),
                              contact=GeomContact(solimp=(0.9, 0.95, 0.001)))
        build = BuildConfig(planar=planar, torso_radius=0.08, attach_radius=1.0 if n == 1 else 0.5,
                            joint_range_deg=100.0, density=1000.0, damping=0.0, armature=0.1, stiffness=0.0,
                            solimplimit=(0.9, 0.95, 0.001), friction=(1.0, 0.005, 0.0001), timestep=0.01,
                            integrator="rk4", self_collision=False)
        bounds = AttributeBounds(offset=(-1.5, 1.5), gear=(20.0, 300.0), radius=(0.06, 0.20), ext_start=(0.0, 0.2))
        return TaskConfig(ctrl_cost=1e-4, alive_bonus=0.0, fall_fraction=None, torso_contact=False, rotation_limit=None,
                          edge_margin=None, reset_noise=0.1, bounds=bounds, build=build)

    def make_arena(self) -> Fluid:
        return Fluid()

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        vx = self.x_velocity(before, after)
        return {"forward": self.params.forward_weight * vx}, False, {"x_velocity": vx}


@dataclass(frozen=True)
class Locomotion2DParams:
    """2D Locomotion's parameters: the published ``done_condition`` (``hopper.py``: the root height in
    ``(min_height, max_height)``; ``hopper.yml``: ``|pitch| < max_angle_deg``), the forward weight and the world.

    ==================  ===============  ===============================================================================
    field               default          meaning
    ==================  ===============  ===============================================================================
    ``min_height``      ``0.7``          the episode ends when the root height falls to this (m)
    ``max_height``      ``2.0``          the episode ends when the root height rises to this (m)
    ``max_angle_deg``   ``20.0``         the episode ends when ``|pitch|`` reaches this (degrees)
    ``forward_weight``  ``1.0``          the weight of the forward-velocity term
    ``floor``           ``FlatFloor()``  the world (:class:`sard.arenas.FlatFloor`)
    ==================  ===============  ===============================================================================

    Examples
    --------
    >>> p = Locomotion2DParams(); p.min_height, p.max_height, p.max_angle_deg
    (0.7, 2.0, 20.0)
    """

    min_height: float = 0.7
    max_height: float = 2.0
    max_angle_deg: float = 20.0
    forward_weight: float = 1.0
    floor: Any = field(default_factory=FlatFloor)


class Locomotion2DEnv(PlanarEnv):
    """2D Locomotion (the paper's name; Transform2Act's ``hopper``): run along +x on a flat floor (published
    ``hopper.py``, ``hopper.yml``, ``hopper.xml``).

    ==================  ================================================================================
    reward terms        ``forward = (x_t - x_{t-1}) / dt`` (dt = 0.008 s); ``alive = 1`` on every step;
                        ``ctrl = 0``
    terminations        root height ``z`` outside ``(0.7, 2.0)`` m or ``|pitch| >= 20`` degrees
                        (``info["healthy"]`` false)
    task observation    none
    arena               a 400 m plane at ``z = 0`` (:class:`sard.arenas.FlatFloor`)
    robot               root capsule 0.4 m (radius 0.05, hinge at its centre, 1.25 m up), limbs +-360 degrees,
                        damping and armature 1, friction 2.0 (root 0.9), density 1000, timestep 0.002 s (RK4),
                        soft contacts (solref 0.02 1, solimp 0.8 0.8 0.01); offsets +-0.5 m, radius 0.03-0.08 m,
                        ext_start 0-0.5 m, gear 20-400; reset noise +-0.005
    ==================  ================================================================================

    Examples
    --------
    >>> D = sd.DesignGraph(1, 3, 3); D.set_node((0,), vectors=[0.9, 0.0, 0.0])
    >>> env = Locomotion2DEnv(D); _ = env.reset(seed=0); _, r, term, trunc, info = env.step(np.zeros(1, np.float32))
    >>> term, info["healthy"], info["reward_alive"]
    (False, True, 1.0)
    """

    params_class = Locomotion2DParams

    @classmethod
    def default_config(cls, n: int) -> TaskConfig:
        """Published values (``n`` does not change them).

        Examples
        --------
        >>> c = Locomotion2DEnv.default_config(1); c.alive_bonus, c.reset_noise, c.build.timestep
        (1.0, 0.005, 0.002)
        """
        return TaskConfig(ctrl_cost=0.0, alive_bonus=1.0, fall_fraction=None, torso_contact=False, rotation_limit=None,
                          edge_margin=None, reset_noise=0.005, bounds=_hopper_bounds(), build=_hopper_build())

    def make_arena(self) -> Any:
        return self.params.floor

    def task_reward(self, before: np.ndarray, after: np.ndarray) -> tuple[dict[str, float], bool, dict[str, Any]]:
        p = self.params
        vx = self.x_velocity(before, after)
        height, pitch = float(after[2]), self.pitch()
        healthy = p.min_height < height < p.max_height and abs(pitch) < math.radians(p.max_angle_deg)
        info = {"x_velocity": vx, "height": height, "pitch": pitch, "healthy": healthy}
        return {"forward": p.forward_weight * vx}, not healthy, info


@dataclass(frozen=True)
class GapCrosserParams(Locomotion2DParams):
    """Gap Crosser's parameters (``gap.yml``, ``gap.py``): Locomotion2D's, with the platforms' height, the phase
    observation's period, the published reset's lift and the gap terrain.

    ==================  ================  ==============================================================================
    field               default           meaning
    ==================  ================  ==============================================================================
    ``min_height``      ``1.0``           the episode ends when the root height falls to this (m; the platforms' top is
                                          at 0.5 m)
    ``max_height``      ``2.0``           the episode ends when the root height rises to this (m)
    ``max_angle_deg``   ``20.0``          the episode ends when ``|pitch|`` reaches this (degrees)
    ``forward_weight``  ``1.0``           the weight of the forward-velocity term
    ``floor``           ``GapTerrain()``  the world (:class:`sard.arenas.GapTerrain`)
    ``period``          ``3.2``           the gap period of the phase observation ``x / period - trunc(x / period)`` (m)
    ``lift``            ``0.05``          the published reset raises the robot by this step (m) until no geom touches
                                          the terrain
    ==================  ================  ==============================================================================

    Examples
    --------
    >>> p = GapCrosserParams(); p.min_height, p.period, type(p.floor).__name__
    (1.0, 3.2, 'GapTerrain')
    """

    min_height: float = 1.0
    period: float = 3.2
    lift: float = 0.05
    floor: Any = field(default_factory=GapTerrain)


class GapCrosserEnv(Locomotion2DEnv):
    """Gap Crosser: run along +x over a terrain of platforms and gaps (published ``gap.py``, ``gap.yml``,
    ``gap.xml``).

    ==================  ================================================================================
    reward terms        ``forward = (x_t - x_{t-1}) / dt`` (dt = 0.008 s); ``alive = 0.1`` on every step;
                        ``ctrl = 0``
    terminations        root height ``z`` outside ``(1.0, 2.0)`` m (0.5-1.5 m above the platforms) or
                        ``|pitch| >= 20`` degrees
    task observation    the published phase ``x / 3.2 - trunc(x / 3.2)`` (1)
    arena               :class:`sard.arenas.GapTerrain` (platforms at 0.5 m, 0.78 m gaps 2 m deep, period 3.21 m)
    robot               as Locomotion2D; at reset the robot is raised by 0.05 m until no geom touches the terrain
    ==================  ================================================================================

    Examples
    --------
    >>> D = sd.DesignGraph(1, 3, 3); D.set_node((0,), vectors=[0.9, 0.0, 0.0])
    >>> env = GapCrosserEnv(D); obs, _ = env.reset(seed=0); obs["global"].shape, round(float(obs["global"][0]), 2)
    ((17,), 1.25)
    """

    task_dim = 1
    params_class = GapCrosserParams

    @classmethod
    def default_config(cls, n: int) -> TaskConfig:
        """Published values: Locomotion2D's but ``alive_bonus = 0.1``.

        Examples
        --------
        >>> GapCrosserEnv.default_config(1).alive_bonus
        0.1
        """
        return replace(Locomotion2DEnv.default_config(n), alive_bonus=0.1)

    def place_robot(self) -> None:
        """The published reset, then raise the root by ``lift`` until no contact touches a world geom."""
        super().place_robot()
        m, d, z = self.model, self.data, self._torso_qpos + 1
        ground = np.flatnonzero(m.geom_bodyid == 0)
        while True:
            mujoco.mj_forward(m, d)
            if not np.isin(d.contact.geom[: d.ncon], ground).any():
                return
            d.qpos[z] += self.params.lift

    def task_inputs(self) -> np.ndarray:
        u = float(self.data.qpos[self._torso_qpos]) / self.params.period
        return np.array([u - math.trunc(u)])
