"""The worlds the robots stand in: arenas (floor, heightfield, goal marker, box) and the tasks' terrain generators.

An arena is hashable (it is part of the compile cache key, :class:`sard.robots.ModelCache`) and adds itself to an
``MjSpec``. :class:`FlatArena` is the builder's default floor; :class:`TaskArena` is a task's world. Terrain is a
heightfield ``(nrow, ncol)`` in metres (rows along y, columns along x) drawn per episode by :func:`variable_terrain`
(hills, steps, rubble) or :func:`bowl_terrain` (a hilly bowl) and written into the model by the env
(:meth:`sard.env.SardEnv.set_heights`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import mujoco
import numpy as np

__all__ = [
    "Arena",
    "FlatArena",
    "TaskArena",
    "VariableTerrainParams",
    "add_floor_plane",
    "add_light_and_floor_material",
    "bowl_terrain",
    "variable_terrain",
]


class Arena(Protocol):
    """What a task adds to the world: hashable (it is part of the cache key) and able to add itself to a spec."""

    def __hash__(self) -> int: ...

    def add_to(self, spec: mujoco.MjSpec) -> None: ...


@dataclass(frozen=True)
class FlatArena:
    """A flat floor plane of ``size`` (x, y) metres, centred on the origin, and a light.

    >>> s = mujoco.MjSpec(); FlatArena((10.0, 10.0)).add_to(s); s.geom("floor").size[:2]
    array([5., 5.])
    """

    size: tuple[float, float] = (150.0, 150.0)

    def add_to(self, spec: mujoco.MjSpec) -> None:
        add_light_and_floor_material(spec)
        add_floor_plane(spec, self.size)


def add_floor_plane(spec: mujoco.MjSpec, size: tuple[float, float]) -> None:
    """A floor plane ``"floor"`` of ``size`` (x, y) metres with the ``"floor"`` material."""
    spec.worldbody.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[size[0] / 2, size[1] / 2, 0.1],
        material="floor",
        conaffinity=1,
        contype=1,
    )


def add_light_and_floor_material(spec: mujoco.MjSpec) -> None:
    """A directional light, a checker floor material ``"floor"`` and a skybox (shared by the arenas)."""
    spec.worldbody.add_light(pos=[0, 0, 4], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
    spec.add_texture(
        name="checker",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        width=64,
        height=64,
        rgb1=[0.25, 0.3, 0.35],
        rgb2=[0.45, 0.5, 0.55],
    )
    spec.add_texture(
        name="sky",
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        width=64,
        height=64,
        rgb1=[0.6, 0.75, 0.9],
        rgb2=[0.1, 0.1, 0.15],
    )
    spec.add_material(name="floor", textures=["", "checker"], texrepeat=[1, 1], texuniform=True)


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
        """Add the floor (plane or heightfield ``"terrain"``), the goal marker and the box to ``spec``."""
        add_light_and_floor_material(spec)
        if self.terrain:
            nrow, ncol = self.shape
            spec.add_hfield(name="terrain", nrow=nrow, ncol=ncol, userdata=[0.0] * (nrow * ncol),
                            size=[self.size[0] / 2, self.size[1] / 2, self.max_height, 0.5])
            spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="terrain",
                                    material="floor", contype=1, conaffinity=1)
        else:
            add_floor_plane(spec, self.size)
        if self.goal:
            marker = spec.worldbody.add_body(name="goal", mocap=True)
            marker.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.25, 0.25, 0.01], rgba=[0.9, 0.1, 0.1, 0.7],
                            contype=0, conaffinity=0)
        if self.box_size:
            box = spec.worldbody.add_body(name="box", pos=[0, 0, self.box_size])
            box.add_freejoint(name="box_root")
            box.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[self.box_size / 2] * 3, mass=self.box_mass,
                         rgba=[0.9, 0.7, 0.2, 1], contype=1, conaffinity=1)


@dataclass(frozen=True)
class VariableTerrainParams:
    """Segment lengths and obstacle ranges of the paper: flat ``[1, 3]`` m, obstacles ``[4, 8]`` m; hills of
    amplitude ``[0.6, 1.2]`` m, 8 steps of 0.2 m (4 up, 4 down), rubble bumps clipped at ``[0.2, 0.3]`` m.

    Examples
    --------
    >>> VariableTerrainParams().steps
    8
    """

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


def bowl_terrain(rng: np.random.Generator, arena: TaskArena, radius: float = 10.0, depth: float = 1.0, hills: int = 40,
                 hill_height: tuple[float, float] = (0.1, 0.4), hill_sigma: tuple[float, float] = (0.4, 1.0),
                 ) -> np.ndarray:
    """Heights ``(nrow, ncol)`` of a bowl ``depth * (r / radius)^2`` centred on the origin (``r <= radius``, flat
    beyond) with ``hills`` random bumps of height ``hill_height`` and width ``hill_sigma`` in the ring
    ``[0.3, 1] * radius``.

    >>> h = bowl_terrain(np.random.default_rng(0), TaskArena((30.0, 30.0), terrain=True))
    >>> h.shape, bool(h[60, 60] < 0.1), bool(h[0, 0] >= 1.0)
    ((121, 121), True, True)
    """
    nrow, ncol = arena.shape
    X, Y = np.meshgrid(np.linspace(-arena.size[0] / 2, arena.size[0] / 2, ncol),
                       np.linspace(-arena.size[1] / 2, arena.size[1] / 2, nrow))
    r = np.hypot(X, Y)
    h = depth * np.minimum(r / radius, 1.0) ** 2
    rad = rng.uniform(0.3, 1.0, hills) * radius
    phi = rng.uniform(0, 2 * np.pi, hills)
    amp, sig = rng.uniform(*hill_height, hills), rng.uniform(*hill_sigma, hills)
    for k in range(hills):
        d2 = (X - rad[k] * np.cos(phi[k])) ** 2 + (Y - rad[k] * np.sin(phi[k])) ** 2
        h += amp[k] * np.exp(-d2 / (2 * sig[k] ** 2))
    return h
