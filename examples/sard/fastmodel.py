"""No compile per episode: one compiled model per skeleton, a design's attributes written into it.

Two designs with the same skeleton (the same ``n`` and node addresses) compile to models of the same sizes, element
order and names; they differ only in numbers. :class:`SkeletonModels` compiles the first design of a skeleton once
(a template, through the compile cache :class:`sard.robot_cache.ModelCache`) and every later design of that
skeleton is *written* into a copy of the template: the bodies' positions, the capsule geoms' and touch sites'
frames and sizes (from their ``fromto``), the hinge axes, the gears, the torso's height (and the free joint's
``qpos0``), and the masses, inertias and bounding volumes they imply, with MuJoCo's own compiler arithmetic
(``user_objects.cc``: ``mjCGeom::Compile`` with ``fromto``, ``mjuu_z2quat``, ``GetVolume``, ``SetInertia``, a
single-geom body's inertial frame, ``MakeBVH``) done here operation for operation in IEEE double precision; then
``mj_setConst`` recomputes what the compiler derives from them (subtree masses, ``qpos0`` inertias and invweights,
actuator lengths and accelerations, the same-frame flags) and the model statistics are computed as the compiler's
``setStat`` does (``mj_setConst`` of the bindings leaves them). The result equals a fresh compile of the design
**bit for bit** in every numeric field (``tests/sard/mujoco/test_fastmodel.py`` compares every array of the
``MjModel`` and simulates both), so training with it gives the same numbers as compiling every design.

A :class:`ModelSlot` is one environment's model and ``MjData``: a design of the slot's current skeleton is written
into the slot's own model and the ``MjData`` reused (``mj_resetData`` restores a fresh one's state); a design of
another skeleton takes a (model, data) pair of that skeleton from the process's free pairs, or a copy of its
template. Models are owned by their slot (an environment may write heightfield data into its own).

Written, not compiled: the 3-D builder without struts (``BuildConfig.attach <= torso_radius``), the default. The
planar mode, prebuilt MJCF robots (``BuildConfig.source``) and struts are compiled per design as before (the torso
then carries several geoms whose combined principal axes the compiler finds by an eigen-decomposition, which is not
replicated here); :func:`writable` says which.

Examples
--------
>>> import symdesign as sd
>>> D = sd.DesignGraph(2, 3); D.set_attributes(vectors=[[0.6, 0, 0], [-0.6, 0, 0]])
>>> E = D.copy(); E.set_attributes(vectors=[[0.4, 0.1, 0], [-0.4, -0.1, 0]], scalars=[[0.5, 0, 0], [0.5, 0, 0]])
>>> slot = ModelSlot(SkeletonModels())
>>> a, _ = slot.load(D); b, _ = slot.load(E)
>>> a.model is b.model, slot.models.compiles, slot.models.writes
(True, 1, 2)
"""

from __future__ import annotations

import copy
import math
from collections import OrderedDict
from dataclasses import dataclass, replace

import mujoco
import numpy as np

import symdesign as sd

from .arenas import Arena
from .robot_bounds import AttributeBounds
from .robot_builder import BuildConfig, LimbGeometry, limb_geometry
from .robot_cache import ModelCache, RobotModel, default_cache

__all__ = ["ModelSlot", "SkeletonModels", "skeleton_key", "writable", "write_design"]

_EPS = 1e-14  # the compiler's mjEPS (user_util.h)
#: The corners of an axis-aligned box in the compiler's order: corner ``v`` takes the maximum along axis ``k`` where
#: bit ``k`` of ``v`` is set.
_CORNERS = np.array([[v & 1, v & 2, v & 4] for v in range(8)], dtype=bool)


def writable(config: BuildConfig) -> bool:
    """Whether designs built with ``config`` are written into a skeleton's model (module docstring) rather than
    compiled.

    >>> writable(BuildConfig()), writable(BuildConfig(attach_radius=0.4))
    (True, False)
    """
    return config.source is None and config.planar is None and not config.attach > config.torso_radius


def skeleton_key(design: sd.DesignGraph) -> tuple:
    """What a design's compiled model's structure depends on: ``n``, the vector dimension and the node addresses.

    >>> skeleton_key(sd.DesignGraph(2, 3))
    (2, 3, ((0,), (1,)))
    """
    return design.n, design.vector_dim, design.nodes


@dataclass(frozen=True)
class _Index:
    """A template's element ids per node (the limb body's geom, site, joint) and the torso's free joint."""

    geom: np.ndarray
    site: np.ndarray
    joint: np.ndarray
    bvh: np.ndarray
    parent: np.ndarray
    torso_qpos: int


def _index(robot: RobotModel) -> _Index:
    m = robot.model
    b = robot.limb_body
    sites = [np.flatnonzero(m.site_bodyid == i) for i in b]
    if not (np.all(m.body_geomnum[b] == 1) and all(len(s) == 1 for s in sites) and np.all(m.body_bvhnum[b] == 1)):
        raise ValueError("a limb body must carry one geom, one site and one bounding volume (the 3-D builder's)")
    return _Index(geom=m.body_geomadr[b].astype(np.intp), site=np.concatenate(sites).astype(np.intp),
                  joint=m.body_jntadr[b].astype(np.intp), bvh=m.body_bvhadr[b].astype(np.intp),
                  parent=robot.geometry.parent,
                  torso_qpos=int(m.jnt_qposadr[m.body_jntadr[robot.torso_body]]))


def _normalise(v: np.ndarray) -> np.ndarray:
    """``mjuu_normvec`` row by row: the norm (0 where its square is below mjEPS), rows divided by it unless it is
    within mjEPS of 1. ``v`` is changed in place."""
    nrm = v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2]
    small = nrm < _EPS
    nrm = np.sqrt(nrm)
    scale = ~small & (np.abs(nrm - 1) > _EPS)
    v[scale] /= nrm[scale, None]
    return np.where(small, 0.0, nrm)


def _z2quat(v: np.ndarray) -> np.ndarray:
    """``mjuu_z2quat``: the minimal rotation from ``e_z`` to each row of ``v`` (already normalised)."""
    q = np.empty((len(v), 4))
    q[:, 1] = 0.0 * v[:, 2] - 1.0 * v[:, 1]  # cross((0, 0, 1), v), written as the C code evaluates it
    q[:, 2] = 1.0 * v[:, 0] - 0.0 * v[:, 2]
    q[:, 3] = 0.0 * v[:, 1] - 0.0 * v[:, 0]
    s = _normalise(q[:, 1:])
    q[s < 1e-10, 1:] = (1.0, 0.0, 0.0)
    for i in range(len(v)):  # libm's atan2, cos and sin, as the compiler calls them
        ang = math.atan2(float(s[i]), float(v[i, 2]))
        half = math.sin(ang / 2)
        q[i, 0] = math.cos(ang / 2)
        q[i, 1:] *= half
    return q


def _rotate(vec: np.ndarray, quat: np.ndarray) -> np.ndarray:
    """``mjuu_rotVecQuat`` for ``vec`` ``(N, 8, 3)`` and one quaternion per row ``quat`` ``(N, 4)``."""
    w, x, y, z = (quat[:, k, None] for k in range(4))
    v0, v1, v2 = vec[..., 0], vec[..., 1], vec[..., 2]
    t0 = w * v0 + y * v2 - z * v1
    t1 = w * v1 + z * v0 - x * v2
    t2 = w * v2 + x * v1 - y * v0
    res = np.empty_like(vec)
    res[..., 0] = v0 + 2 * (y * t2 - z * t1)
    res[..., 1] = v1 + 2 * (z * t0 - x * t2)
    res[..., 2] = v2 + 2 * (x * t1 - y * t0)
    null = (quat[:, 0] == 1) & (quat[:, 1] == 0) & (quat[:, 2] == 0) & (quat[:, 3] == 0)
    if null.any():
        res[null] = vec[null]
    zero = (v0 == 0) & (v1 == 0) & (v2 == 0)
    if zero.any():
        res[zero] = 0.0
    return res


def _capsules(fromto: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(pos, quat, half length)`` of capsules given by ``fromto`` ``(N, 6)`` (``mjCGeom::Compile``)."""
    vec = fromto[:, :3] - fromto[:, 3:]
    half = _normalise(vec) / 2
    pos = (fromto[:, :3] + fromto[:, 3:]) / 2
    return pos, _z2quat(vec), half


def _bounding_boxes(r: np.ndarray, h: np.ndarray, quat: np.ndarray) -> np.ndarray:
    """A single-capsule body's bounding volume ``(N, 6)`` (center, half sizes) in its inertial frame, which is the
    capsule's own (``mjCBoundingVolumeHierarchy::MakeBVH`` with one element)."""
    hi = np.stack([r, r, r + h], axis=1)
    vert = np.where(_CORNERS, hi[:, None, :], -hi[:, None, :])  # aamm corners, the aabb centred at 0
    box = _rotate(vert, quat) + 0.0  # + (geom pos - ipos), which is 0
    inverse = quat * np.array([1.0, -1.0, -1.0, -1.0])
    vert = _rotate(box, inverse)
    lo, up = vert.min(axis=1), vert.max(axis=1)
    flat = np.abs(lo - up) < _EPS
    lo, up = np.where(flat, lo - _EPS, lo), np.where(flat, up + _EPS, up)
    return np.concatenate([(up + lo) / 2, (up - lo) / 2], axis=1)


def _capsule_inertia(density: float, r: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(mass, diagonal inertia (N, 3))`` of solid capsules (``GetVolume``, ``SetInertia``)."""
    height = 2 * h
    mass = density * (math.pi * (r * r * height + 4 * r * r * r / 3))
    sphere = mass * 4 * r / (4 * r + 3 * height)
    cylinder = mass - sphere
    side = cylinder * (3 * r * r + height * height) / 12
    axial = cylinder * r * r / 2
    inner = 2 * sphere * r * r / 5
    side = side + (inner + sphere * height * (3 * r + 2 * height) / 8)
    axial = axial + inner
    return mass, np.stack([side, side, axial], axis=1)


def _dist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``mju_dist3`` row by row."""
    d = a - b
    return np.sqrt(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2])


def _sequential_sum(values: np.ndarray) -> float:
    """A sum in index order (as a C loop adds; ``np.sum`` adds pairwise)."""
    return float(np.add.accumulate(values)[-1]) if len(values) else 0.0


def _statistics(m: mujoco.MjModel, d: mujoco.MjData) -> None:
    """The model statistics the compiler computes after ``mj_setConst`` (``setStat`` of ``engine_setconst.c``:
    centre, extent, mean body size, mass and diagonal inertia at ``qpos0``), from ``d`` in the ``qpos0`` state;
    ``mj_setConst`` of the Python bindings leaves ``m.stat`` as it was. Maxima and minima are exact in any order;
    the sums are taken in the C loops' order."""
    rbound = m.geom_rbound.copy()
    for g in np.flatnonzero(~(rbound > 0)):
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
            sx, sy = float(m.geom_size[g, 0]), float(m.geom_size[g, 1])
            rbound[g] = max(sx, sy) * 0.1 if (sx or sy) else 0.01
        elif m.geom_type[g] == mujoco.mjtGeom.mjGEOM_HFIELD:
            rbound[g] = float(np.max(m.hfield_size[m.geom_dataid[g]])) * 0.1
        else:
            rbound[g] = 0.0
    points = np.concatenate([d.xpos[1:], d.xipos[1:], d.xanchor, d.site_xpos])
    lo = np.minimum(np.min(points, axis=0, initial=1e10), np.min(d.geom_xpos - rbound[:, None], axis=0, initial=1e10))
    hi = np.maximum(np.max(points, axis=0, initial=-1e10),
                    np.max(d.geom_xpos + rbound[:, None], axis=0, initial=-1e10))
    m.stat.center = (lo + hi) * 0.5
    extent = float(m.stat.extent)
    if hi[0] > lo[0]:
        extent = max(1e-5, max(float(hi[0] - lo[0]), max(float(hi[1] - lo[1]), float(hi[2] - lo[2]))))
    size = np.zeros(m.nbody)
    body = m.jnt_bodyid
    np.maximum.at(size, body, _dist(d.xipos[body], d.xanchor))
    parent = m.body_parentid[body]
    np.maximum.at(size, parent, _dist(d.xipos[parent], d.xanchor))
    size[0] = 0.0
    geoms = np.flatnonzero((m.geom_rbound > 0) & (m.geom_bodyid > 0))
    owner = m.geom_bodyid[geoms]
    np.maximum.at(size, owner, m.geom_rbound[geoms] + _dist(d.xipos[owner], d.geom_xpos[geoms]))
    if m.nbody > 1:
        m.stat.meansize = _sequential_sum(np.maximum(size[1:], 1e-5) / (m.nbody - 1))
        m.stat.meanmass = _sequential_sum(m.body_mass[1:]) / (m.nbody - 1)
    m.stat.extent = max(extent, 2 * float(m.stat.meansize))
    if m.nv:
        m.stat.meaninertia = _sequential_sum(d.M[m.M_rowadr + m.M_rownnz - 1]) / m.nv


def write_design(model: mujoco.MjModel, data: mujoco.MjData, template: RobotModel, geo: LimbGeometry,
                 config: BuildConfig, index: _Index | None = None) -> float:
    """Write the design ``geo`` (its :func:`sard.robot_builder.limb_geometry`) into ``model``, a copy of ``template``'s
    (same skeleton), and rerun ``mj_setConst`` with ``data`` as scratch (reset it afterwards); returns the torso's
    height at ``qpos0`` (:attr:`RobotModel.init_height`); ``index``: the template's element ids, if already known.
    See the module docstring.

    >>> import symdesign as sd
    >>> D = sd.DesignGraph(1, 3); D.set_node((0,), vectors=[0.8, 0.0, 0.0])
    >>> E = D.copy(); E.set_node((0,), vectors=[0.4, 0.0, 0.0])
    >>> from sard.robot_cache import compile_design
    >>> t = compile_design(D, cache=ModelCache(1)); m = copy.copy(t.model); d = mujoco.MjData(m)
    >>> h = write_design(m, d, t, limb_geometry(E), BuildConfig())
    >>> fresh = compile_design(E, cache=ModelCache(1)).model
    >>> bool(np.array_equal(m.body_inertia, fresh.body_inertia)), h == float(fresh.body_pos[1, 2])
    (True, True)
    """
    ix = _index(template) if index is None else index
    start, end = geo.capsule_from, geo.capsule_to
    fromto = np.concatenate([start - geo.joint, end - geo.joint], axis=1)
    pos, quat, half = _capsules(fromto)
    r = geo.radius
    body = template.limb_body
    root = geo.parent < 0
    model.body_pos[body] = np.where(root[:, None], geo.joint, geo.joint - geo.joint[np.maximum(geo.parent, 0)])
    model.geom_pos[ix.geom] = pos
    model.geom_quat[ix.geom] = quat
    model.geom_size[ix.geom, 0] = r
    model.geom_size[ix.geom, 1] = half
    model.geom_rbound[ix.geom] = r + half
    model.geom_aabb[ix.geom] = np.stack([np.zeros_like(r)] * 3 + [r, r, r + half], axis=1)
    model.site_pos[ix.site] = pos
    model.site_quat[ix.site] = quat
    model.site_size[ix.site, 0] = r * 1.1
    model.site_size[ix.site, 1] = half
    mass, inertia = _capsule_inertia(config.density, r, half)
    model.body_ipos[body] = pos
    model.body_iquat[body] = quat
    model.body_mass[body] = mass
    model.body_inertia[body] = inertia
    model.bvh_aabb[ix.bvh] = _bounding_boxes(r, half, quat)
    axis = geo.axis.copy()
    _normalise(axis)
    model.jnt_axis[ix.joint] = axis
    model.actuator_gear[:, 0] = geo.gear
    lowest = float(np.min(np.minimum(start[:, 2], end[:, 2]) - r))
    height = config.clearance - min(-config.torso_radius, lowest)
    model.body_pos[template.torso_body] = (0.0, 0.0, height)
    q = ix.torso_qpos
    model.qpos0[q : q + 3] = model.body_pos[template.torso_body]
    model.qpos_spring[q : q + 3] = model.qpos0[q : q + 3]
    disable, enable = model.opt.disableflags, model.opt.enableflags
    model.opt.disableflags = disable | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)  # as the compiler runs mj_setConst
    model.opt.enableflags = enable & ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    try:
        mujoco.mj_setConst(model, data)
        _statistics(model, data)
    finally:
        model.opt.disableflags, model.opt.enableflags = disable, enable
    return float(model.body_pos[template.torso_body][2])


class SkeletonModels:
    """A process's compiled templates, one per skeleton (and bounds, build config, arena), and its free (model,
    data) pairs: at most ``max_free`` of them holding at most ``max_bytes`` of model and data buffers (the MjData
    arena not counted: its pages are taken as a simulation touches them), the oldest dropped first.

    Templates, and the designs of a configuration that is not :func:`writable`, are compiled through ``cache``
    (default :data:`sard.robot_cache.default_cache`); a template is kept here even when the cache drops it.
    ``compiles`` counts the templates made, ``writes`` the designs written into a model.

    Examples
    --------
    >>> SkeletonModels(max_free=8).max_free
    8
    """

    def __init__(self, cache: ModelCache | None = None, max_free: int = 64, max_bytes: int = 256 * 2**20,
                 max_templates: int = 4096) -> None:
        for name, value in (("max_free", max_free), ("max_bytes", max_bytes), ("max_templates", max_templates)):
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"{name} must be an int >= 0, got {value!r}")
        self.max_free, self.max_bytes, self.max_templates = max_free, max_bytes, max_templates
        self.compiles = self.writes = 0
        self._templates: OrderedDict[tuple, tuple[RobotModel, _Index]] = OrderedDict()
        self._free: OrderedDict[int, tuple[tuple, mujoco.MjModel, mujoco.MjData]] = OrderedDict()
        self._free_bytes = 0
        self.cache = default_cache if cache is None else cache

    def template(self, key: tuple, design: sd.DesignGraph, bounds: AttributeBounds, config: BuildConfig,
                 arena: Arena | None) -> tuple[RobotModel, _Index]:
        """The template of ``key`` (:func:`skeleton_key` with the build settings), compiled from ``design`` the
        first time, and its element ids."""
        entry = self._templates.get(key)
        if entry is None:
            robot = self.cache.get(design, bounds, config, arena)
            self.compiles += 1
            entry = self._templates[key] = (robot, _index(robot))
            if len(self._templates) > self.max_templates:
                self._templates.popitem(last=False)
        else:
            self._templates.move_to_end(key)
        return entry

    def take(self, key: tuple, template: RobotModel) -> tuple[mujoco.MjModel, mujoco.MjData]:
        """A free (model, data) pair of ``key``'s skeleton, or a new one (a copy of the template's model)."""
        for ident, (k, model, data) in reversed(self._free.items()):
            if k == key:
                del self._free[ident]
                self._free_bytes -= model.nbuffer + data.nbuffer
                return model, data
        model = copy.copy(template.model)
        return model, mujoco.MjData(model)

    def give(self, key: tuple, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Hand a pair back for reuse (its holder keeps no reference to it)."""
        self._free[id(model)] = (key, model, data)
        self._free_bytes += model.nbuffer + data.nbuffer
        while self._free and (len(self._free) > self.max_free or self._free_bytes > self.max_bytes):
            _, old, old_data = self._free.popitem(last=False)[1]
            self._free_bytes -= old.nbuffer + old_data.nbuffer

    @property
    def free(self) -> int:
        """How many free pairs are held."""
        return len(self._free)


#: The process's templates and free pairs, shared by its environments.
default_models = SkeletonModels()


class ModelSlot:
    """One environment's compiled design: its own ``MjModel`` and ``MjData`` (module docstring).

    Parameters
    ----------
    models : SkeletonModels, optional
        Default: the process's :data:`default_models`.
    """

    def __init__(self, models: SkeletonModels | None = None) -> None:
        self.models = default_models if models is None else models
        self._key: tuple | None = None
        self.robot: RobotModel | None = None
        self.data: mujoco.MjData | None = None

    def load(self, design: sd.DesignGraph, bounds: AttributeBounds | None = None, config: BuildConfig | None = None,
             arena: Arena | None = None) -> tuple[RobotModel, mujoco.MjData]:
        """The model of ``design`` in this slot and its ``MjData`` (to be reset by the caller); the previous
        design's model is overwritten or handed back. The same design (skeleton and attributes) as the slot holds
        returns the slot's robot and data as they are."""
        bounds = AttributeBounds() if bounds is None else bounds
        config = BuildConfig() if config is None else config
        if not writable(config):
            robot = self.models.cache.get(design, bounds, config, arena)
            if self.robot is None or robot.key != self.robot.key:
                self.release()
                model = copy.copy(robot.model)
                self.robot, self.data = replace(robot, model=model), mujoco.MjData(model)
            return self.robot, self.data
        key = (skeleton_key(design), bounds, config, arena)
        content = (key, design.scalars.tobytes(), design.vectors.tobytes())
        if self.robot is not None and content == self.robot.key:
            return self.robot, self.data  # the same design again
        geo = limb_geometry(design, bounds, config)
        template, index = self.models.template(key, design, bounds, config, arena)
        if key != self._key:
            self.release()
            model, self.data = self.models.take(key, template)
            self._key = key
        else:
            model = self.robot.model
        height = write_design(model, self.data, template, geo, config, index)
        self.models.writes += 1
        self.robot = replace(template, model=model, geometry=geo, init_height=height, key=content)
        return self.robot, self.data

    def release(self) -> None:
        """Hand this slot's model and data back to the free pairs (the slot is empty afterwards)."""
        if self._key is not None:
            self.models.give(self._key, self.robot.model, self.data)
        self._key, self.robot, self.data = None, None, None
