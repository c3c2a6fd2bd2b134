"""The worlds the robots stand in: arenas (floor, walls, heightfield, goal marker, box) and the tasks' terrain
generators, as the published code (DERL/SARD ``modules/terrain.py``, ``modules/bowl.py``) builds them.

An arena is hashable (it is part of the compile cache key, :class:`sard.robots.ModelCache`) and adds itself to an
``MjSpec``. :class:`FlatArena` is the builder's default floor; :class:`TaskArena` is a task's world: a floor of
``size`` metres centred on ``center`` (the ground is at ``z = 0``; the published floors' top is at ``z = 1``, which
only shifts every height), optionally boundary walls (published: half-thickness 0.5 m, reaching 2 m above and below
the ground, 0.5 m outside the floor's edge), a heightfield, a goal marker and a free box. Terrain is a heightfield
``(nrow, ncol)`` in metres (rows along y, columns along x) drawn per episode by :func:`variable_terrain` (hills,
steps, rubble) or :func:`bowl_terrain` (the escape bowl) and written into the model by the env
(:meth:`sard.env.SardEnv.set_heights`); :meth:`TaskArena.lookup` reads it at world points.

The planar tasks' worlds (:mod:`sard.planar`, Transform2Act's published ones) live here too: :class:`FlatFloor` (the
hopper's plane), :class:`GapTerrain` (the gap heightfield image, :data:`GAP_TERRAIN`) and :class:`Fluid` (the
swimmer's medium, no floor); :class:`GeomContact` is a geom's contact parameters, shared by those floors and the
planar robots' geoms (:class:`sard.robots.PlanarConfig`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar, Protocol

import mujoco
import numpy as np

__all__ = [
    "GAP_TERRAIN",
    "Arena",
    "FlatArena",
    "FlatFloor",
    "Fluid",
    "GapTerrain",
    "GeomContact",
    "TaskArena",
    "VariableTerrainParams",
    "add_floor_plane",
    "add_light_and_floor_material",
    "bowl_terrain",
    "cubic_upsample",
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


def add_floor_plane(spec: mujoco.MjSpec, size: tuple[float, float], center: tuple[float, float] = (0.0, 0.0)) -> None:
    """A floor plane ``"floor"`` of ``size`` (x, y) metres centred on ``center``, with the ``"floor"`` material
    (MuJoCo planes collide everywhere; the size is what is drawn)."""
    spec.worldbody.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        pos=[center[0], center[1], 0.0],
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
    """A task's world (module docstring): a floor of ``size`` metres centred on ``center``, a plane
    (``terrain=False``) or a heightfield ``"terrain"`` at ``resolution`` (heights up to ``max_height``); ``walls``;
    a mocap goal marker; optionally a free box of side ``box_size`` and mass ``box_mass``. The ground geoms (those
    a torso must not touch) are named ``"floor"``; walls ``"wall_<side>"``.

    Examples
    --------
    >>> a = TaskArena((100.0, 100.0), center=(47.0, 0.0), terrain=True, resolution=0.1)
    >>> a.shape, a.bounds
    ((1001, 1001), (-3.0, 97.0, -50.0, 50.0))
    """

    size: tuple[float, float]
    center: tuple[float, float] = (0.0, 0.0)
    walls: bool = False
    terrain: bool = False
    resolution: float = 0.1
    max_height: float = 1.5
    goal: bool = False
    box_size: float = 0.0
    box_mass: float = 1.0

    @property
    def shape(self) -> tuple[int, int]:
        """Heightfield ``(nrow, ncol)``: rows along y, columns along x."""
        return int(round(self.size[1] / self.resolution)) + 1, int(round(self.size[0] / self.resolution)) + 1

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """The floor's ``(x_min, x_max, y_min, y_max)``."""
        (cx, cy), (sx, sy) = self.center, self.size
        return cx - sx / 2, cx + sx / 2, cy - sy / 2, cy + sy / 2

    def cells(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The nearest heightfield ``(rows, cols)`` of world points ``(K, 2)``, clamped to the field."""
        nrow, ncol = self.shape
        x0, _, y0, _ = self.bounds
        ix = np.clip(np.rint((xy[:, 0] - x0) / self.resolution), 0, ncol - 1).astype(np.intp)
        iy = np.clip(np.rint((xy[:, 1] - y0) / self.resolution), 0, nrow - 1).astype(np.intp)
        return iy, ix

    def lookup(self, heights: np.ndarray, xy: np.ndarray) -> np.ndarray:
        """Nearest-cell heights at world points ``(K, 2)`` (outside the field: the edge value)."""
        iy, ix = self.cells(np.asarray(xy, dtype=np.float64).reshape(-1, 2))
        return heights[iy, ix]

    def add_to(self, spec: mujoco.MjSpec) -> None:
        """Add the floor (plane or heightfield ``"terrain"``), walls, the goal marker and the box to ``spec``."""
        add_light_and_floor_material(spec)
        if self.terrain:
            nrow, ncol = self.shape
            field = spec.add_hfield(name="terrain", nrow=nrow, ncol=ncol,
                                    size=[self.size[0] / 2, self.size[1] / 2, self.max_height, 0.5])
            field.userdata = np.zeros(nrow * ncol)
            spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="terrain",
                                    pos=[*self.center, 0.0], material="floor", contype=1, conaffinity=1)
        else:
            add_floor_plane(spec, self.size, self.center)
        if self.walls:
            self._add_walls(spec)
        if self.goal:
            marker = spec.worldbody.add_body(name="goal", mocap=True)
            marker.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.5, 0.5, 0.01], rgba=[0.9, 0.1, 0.1, 0.5],
                            contype=0, conaffinity=0)
        if self.box_size:
            box = spec.worldbody.add_body(name="box", pos=[0, 0, self.box_size])
            box.add_freejoint(name="box_root")
            box.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[self.box_size / 2] * 3, mass=self.box_mass,
                         rgba=[0.9, 0.7, 0.2, 1], contype=1, conaffinity=1)

    def _add_walls(self, spec: mujoco.MjSpec) -> None:
        x0, x1, y0, y1 = self.bounds
        cx, cy = self.center
        hx, hy = self.size[0] / 2 + 1.0, self.size[1] / 2 + 1.0
        for name, pos, size in (("back", (x0 - 0.5, cy), (0.5, hy)), ("front", (x1 + 0.5, cy), (0.5, hy)),
                                ("right", (cx, y0 - 0.5), (hx, 0.5)), ("left", (cx, y1 + 0.5), (hx, 0.5))):
            spec.worldbody.add_geom(name=f"wall_{name}", type=mujoco.mjtGeom.mjGEOM_BOX, pos=[*pos, 0.0],
                                    size=[*size, 2.0], rgba=[0.5, 0.5, 0.55, 0.3], contype=1, conaffinity=1)


@dataclass(frozen=True)
class VariableTerrainParams:
    """The published variable-terrain corridor (DERL ``modules/terrain.py``, SARD ``locomotion_vt.yml``): the first
    ``start_flat`` m flat, then flat segments of ``flat`` m alternating with obstacles drawn uniformly from hills
    (``hill_length`` m, ``a sin(pi u)`` along x with ``a`` in ``hill_amplitude``), steps (``step_length`` m, levels
    ``0, h, 2h, 3h, 3h, 2h, h, 0`` with ``h = step_height``) and rubble (``rubble_length`` m; bands of
    ``rubble_band`` m across y, each a triangle wave of ``f / 2`` periods over the segment, ``f`` in
    ``rubble_frequency``, ranging over ``[0, 2]`` and clipped at ``c`` in ``rubble_clip``). An obstacle that does not
    fit before the end is dropped.

    Examples
    --------
    >>> VariableTerrainParams().step_length
    (24.0, 32.0)
    """

    start_flat: float = 6.0
    flat: tuple[float, ...] = (2.0, 4.0, 6.0)
    hill_length: tuple[float, ...] = (8.0, 16.0)
    hill_amplitude: tuple[float, ...] = (0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2)
    step_length: tuple[float, ...] = (24.0, 32.0)
    step_height: float = 0.2
    rubble_length: tuple[float, ...] = (8.0, 16.0)
    rubble_band: tuple[float, float] = (1.0, 1.9)
    rubble_frequency: tuple[float, ...] = (10.0, 15.0)
    rubble_clip: tuple[float, ...] = (0.2, 0.3)


def _obstacle(rng: np.random.Generator, kind: int, ncols: int, nrow: int, p: VariableTerrainParams,
              resolution: float) -> np.ndarray:
    """One obstacle's heights ``(nrow, ncols)``: 0 hills, 1 steps, 2 rubble."""
    u = np.linspace(0.0, 1.0, ncols)
    if kind == 0:
        return np.broadcast_to(rng.choice(p.hill_amplitude) * np.sin(np.pi * u), (nrow, ncols)).copy()
    if kind == 1:
        levels = p.step_height * np.array([0, 1, 2, 3, 3, 2, 1, 0])
        return np.broadcast_to(levels[np.minimum((u * 8).astype(np.intp), 7)], (nrow, ncols)).copy()
    out = np.zeros((nrow, ncols))
    row = 0
    lo, hi = (int(round(b / resolution)) for b in p.rubble_band)
    while row < nrow:
        rows = int(rng.integers(lo, hi + 1))
        t = np.linspace(0.0, rng.choice(p.rubble_frequency) * np.pi, ncols)
        tri = 2.0 - 4.0 * np.abs((t / (2 * np.pi)) % 1.0 - 0.5)  # triangle wave in [0, 2], 0 at t = 0
        out[row:row + rows] = np.minimum(tri, rng.choice(p.rubble_clip))
        row += rows
    return out


def variable_terrain(rng: np.random.Generator, arena: TaskArena, p: VariableTerrainParams) -> np.ndarray:
    """Heights ``(nrow, ncol)`` of the published variable-terrain corridor along +x (:class:`VariableTerrainParams`),
    constant across y except the rubble bands.

    >>> a = TaskArena((100.0, 10.0), center=(47.0, 0.0), terrain=True)
    >>> h = variable_terrain(np.random.default_rng(0), a, VariableTerrainParams())
    >>> h.shape, bool(h[:, :60].max() == 0.0), bool(h.max() > 0.1)
    ((101, 1001), True, True)
    """
    nrow, ncol = arena.shape
    res = arena.resolution
    h = np.zeros((nrow, ncol))
    col = int(round(p.start_flat / res))
    while True:
        col += int(round(rng.choice(p.flat) / res))
        kind = int(rng.integers(3))
        length = rng.choice((p.hill_length, p.step_length, p.rubble_length)[kind])
        n = int(round(length / res))
        if col + n > ncol:
            break
        h[:, col:col + n] = _obstacle(rng, kind, n, nrow, p, res)
        col += n
    return np.clip(h, 0.0, arena.max_height)


def cubic_upsample(values: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Separable cubic-convolution (Keys, ``a = -1/2``) upsampling of a 2-D grid onto ``shape``, corners on corners.

    >>> cubic_upsample(np.ones((3, 3)), (5, 7)).round(12).tolist()[0]
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    """
    def weights(n_in: int, n_out: int) -> np.ndarray:
        x = np.linspace(0.0, n_in - 1.0, n_out)
        base = np.floor(x).astype(np.intp)
        W = np.zeros((n_out, n_in))
        for k in range(-1, 3):
            s = np.abs(x - (base + k))
            w = np.where(s <= 1, 1.5 * s**3 - 2.5 * s**2 + 1, np.where(s < 2, -0.5 * s**3 + 2.5 * s**2 - 4 * s + 2, 0))
            np.add.at(W, (np.arange(n_out), np.clip(base + k, 0, n_in - 1)), w)
        return W

    values = np.asarray(values, dtype=np.float64)
    return weights(values.shape[0], shape[0]) @ values @ weights(values.shape[1], shape[1]).T


def bowl_terrain(rng: np.random.Generator, arena: TaskArena, max_z: float = 1.3,
                 bumps: tuple[float, float] = (0.15, 1.0), bump_grid: int = 50) -> np.ndarray:
    """Heights ``(nrow, ncol)`` of the published escape bowl (DERL ``modules/bowl.py``): with ``X, Y`` in
    ``[-1, 1]`` over the arena and ``rho = clip(|(X, Y)|, 0.04, 1)``, ``h = b * (1 - cos(2 pi rho)) / 2 * max_z``:
    a ring rising to its rim at half the arena's half-width and falling back to 0 at the edge, ``b`` uniform in
    ``bumps`` on a ``bump_grid`` square grid upsampled cubically (:func:`cubic_upsample`).

    >>> a = TaskArena((100.0, 100.0), terrain=True)
    >>> h = bowl_terrain(np.random.default_rng(0), a)
    >>> h.shape, bool(h[500, 500] < 0.05), bool(h[500, 750] > 0.15), bool(h[500, 1000] < 0.01)
    ((1001, 1001), True, True, True)
    """
    nrow, ncol = arena.shape
    X, Y = np.meshgrid(np.linspace(-1.0, 1.0, ncol), np.linspace(-1.0, 1.0, nrow))
    rho = np.clip(np.hypot(X, Y), 0.04, 1.0)
    shape = 0.5 - np.cos(2 * np.pi * rho) / 2
    b = cubic_upsample(rng.uniform(*bumps, (bump_grid, bump_grid)), (nrow, ncol))
    return np.clip(b * shape * max_z, 0.0, arena.max_height)


@dataclass(frozen=True)
class GeomContact:
    """A geom's contact parameters (MuJoCo's ``condim``, ``solref``, ``solimp``, ``margin``); the defaults are
    Transform2Act's ``<default><geom>`` of ``assets/mujoco_envs/hopper.xml`` and ``gap.xml``, whose floors set
    ``condim = 3``.

    Examples
    --------
    >>> s = mujoco.MjSpec(); g = s.worldbody.add_geom(); GeomContact(condim=3).apply(g); g.condim, g.margin
    (3, 0.001)
    """

    condim: int = 1
    solref: tuple[float, float] = (0.02, 1.0)
    solimp: tuple[float, float, float] = (0.8, 0.8, 0.01)
    margin: float = 0.001

    def apply(self, geom: Any) -> None:
        """Set these parameters on an ``MjsGeom``."""
        geom.condim = self.condim
        geom.solref = list(self.solref)
        geom.solimp = [*self.solimp, 0.5, 2.0]
        geom.margin = self.margin


# ------------------------------------------------------------------ the planar tasks' worlds (:mod:`sard.planar`)

#: Transform2Act's gap heightfield (``assets/mujoco_terrains/gap_terrain.png``, vendored unchanged).
GAP_TERRAIN = Path(__file__).resolve().parent / "assets" / "gap_terrain.png"
#: The published floors' contact: the default class's (:class:`GeomContact`) with ``condim = 3``.
_FLOOR_CONTACT = GeomContact(condim=3)


class _PlanarWorld:
    """What :class:`sard.env.SardEnv` reads of an arena: no regenerated terrain, goal or box."""

    terrain: ClassVar[bool] = False
    goal: ClassVar[bool] = False
    box_size: ClassVar[float] = 0.0


@dataclass(frozen=True)
class FlatFloor(_PlanarWorld):
    """The published hopper's floor (``hopper.xml``): a plane of ``size`` metres at ``z = 0``.

    Examples
    --------
    >>> s = mujoco.MjSpec(); FlatFloor().add_to(s); s.geom("floor").condim, float(s.geom("floor").size[0])
    (3, 200.0)
    """

    size: float = 400.0

    def add_to(self, spec: mujoco.MjSpec) -> None:
        add_light_and_floor_material(spec)
        add_floor_plane(spec, (self.size, self.size))
        _FLOOR_CONTACT.apply(spec.geom("floor"))


@dataclass(frozen=True)
class GapTerrain(_PlanarWorld):
    """The published gap terrain (``gap.xml``): the heightfield image ``file`` (``size`` its MuJoCo ``(x, y, z,
    base)`` half-sizes) laid twice, centred on each x of ``centers`` at height ``z``. MuJoCo scales the image's red
    channel to [0, 1]: platforms 2.23 m long at ``z + size[2] = 0.5`` m, ramps of one sample (0.13 m), gaps 0.78 m
    at ``z = -1.5`` m, every 3.21 m; the robot starts on the platform over ``x in [-1.2, 0.8]``.

    Examples
    --------
    >>> s = mujoco.MjSpec(); GapTerrain().add_to(s); m = s.compile(); int(m.hfield_ncol[0]), m.ngeom
    (496, 2)
    """

    file: str = str(GAP_TERRAIN)
    size: tuple[float, float, float, float] = (32.0, 32.0, 2.0, 0.1)
    centers: tuple[float, ...] = (17.0, 49.0)
    z: float = -1.5

    def add_to(self, spec: mujoco.MjSpec) -> None:
        add_light_and_floor_material(spec)
        spec.add_hfield(name="gap", file=self.file, size=list(self.size))
        for k, x in enumerate(self.centers):
            geom = spec.worldbody.add_geom(name="floor" if k == 0 else f"floor_{k + 1}",
                                           type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="gap", pos=[x, 0.0, self.z],
                                           material="floor", contype=1, conaffinity=1)
            _FLOOR_CONTACT.apply(geom)


@dataclass(frozen=True)
class Fluid(_PlanarWorld):
    """The published swimmer's medium (``swimmer.xml``: ``density = 4000``, ``viscosity = 0.1``, MuJoCo's
    inertia-box drag); no floor (the published one collides with nothing) and no gravity (the published
    swimmer has no vertical freedom, :mod:`sard.planar`).

    Examples
    --------
    >>> s = mujoco.MjSpec(); Fluid().add_to(s); m = s.compile(); m.opt.viscosity, m.opt.gravity.tolist()
    (0.1, [0.0, 0.0, 0.0])
    """

    density: float = 4000.0
    viscosity: float = 0.1

    def add_to(self, spec: mujoco.MjSpec) -> None:
        add_light_and_floor_material(spec)
        spec.option.density = self.density
        spec.option.viscosity = self.viscosity
        spec.option.gravity = [0.0, 0.0, 0.0]
