"""No compile per episode: one compiled model per skeleton, a design's attributes written into it.

Two designs with the same skeleton (the same ``n`` and node addresses) compile to models of the same sizes, element
order and names; they differ only in numbers. :class:`SkeletonModels` compiles the first design of a skeleton once
(a template, through the compile cache :class:`sard.robot_cache.ModelCache`) and every later design of that
skeleton is *written* into a copy of the template: the bodies' positions, the capsule geoms' and touch sites'
frames and sizes (from their ``fromto``), the hinge axes, the gears, the torso's height (and the free joint's
``qpos0``), and the masses, inertias and bounding volumes they imply, with MuJoCo's own compiler arithmetic
(``user_objects.cc``: ``mjCGeom::Compile`` with ``fromto``, ``mjuu_z2quat``, ``GetVolume``, ``SetInertia``, a
single-geom body's inertial frame, ``MakeBVH``) done here operation for operation in IEEE double precision (the
bounding volume less operations that provably change no bit, :func:`_bounding_boxes`; what does not depend on the
attributes is found once per skeleton); then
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
    """What every design of a template's skeleton shares: the element ids per node (the limb body and its geom,
    site, joint and bounding volume; the parent's node index, 0 for a root, where ``root``), the torso's body and
    free-joint ``qpos`` address, and what :func:`_statistics` needs: the geoms' bounding radii as ``setStat`` takes
    them (a plane's or heightfield's stand-in; the limbs' entries are overwritten per design), the body-size
    candidates (a joint's body and its parent to the joint's anchor, a geom's body to the geom; rows of ``xipos``
    and of ``concat(xanchor, geom_xpos)``, the geoms last) grouped by body, and the ``M`` diagonal's addresses."""

    body: np.ndarray
    geom: np.ndarray
    site: np.ndarray
    joint: np.ndarray
    bvh: np.ndarray
    parent: np.ndarray
    root: np.ndarray
    torso_body: int
    torso_qpos: int
    rbound: np.ndarray
    size_body: np.ndarray
    size_point: np.ndarray
    size_geom: np.ndarray
    size_order: np.ndarray
    size_start: np.ndarray
    size_target: np.ndarray
    diagonal: np.ndarray


def _index(robot: RobotModel) -> _Index:
    m = robot.model
    b = robot.limb_body
    sites = [np.flatnonzero(m.site_bodyid == i) for i in b]
    if not (np.all(m.body_geomnum[b] == 1) and all(len(s) == 1 for s in sites) and np.all(m.body_bvhnum[b] == 1)):
        raise ValueError("a limb body must carry one geom, one site and one bounding volume (the 3-D builder's)")
    geom = m.body_geomadr[b].astype(np.intp)
    rbound = m.geom_rbound.copy()
    for g in np.flatnonzero(~(rbound > 0)):  # limb geoms have r + h/2 > 0: never here
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
            sx, sy = float(m.geom_size[g, 0]), float(m.geom_size[g, 1])
            rbound[g] = max(sx, sy) * 0.1 if (sx or sy) else 0.01
        elif m.geom_type[g] == mujoco.mjtGeom.mjGEOM_HFIELD:
            rbound[g] = float(np.max(m.hfield_size[m.geom_dataid[g]])) * 0.1
        else:
            rbound[g] = 0.0
    joints = np.arange(m.njnt)
    geoms = np.flatnonzero((m.geom_rbound > 0) & (m.geom_bodyid > 0))
    owner = np.concatenate([m.jnt_bodyid, m.body_parentid[m.jnt_bodyid], m.geom_bodyid[geoms]]).astype(np.intp)
    order = np.argsort(owner, kind="stable")
    target, start = np.unique(owner[order], return_index=True)
    parent = robot.geometry.parent
    return _Index(body=b, geom=geom, site=np.concatenate(sites).astype(np.intp),
                  joint=m.body_jntadr[b].astype(np.intp), bvh=m.body_bvhadr[b].astype(np.intp),
                  parent=np.maximum(parent, 0), root=(parent < 0)[:, None], torso_body=robot.torso_body,
                  torso_qpos=int(m.jnt_qposadr[m.body_jntadr[robot.torso_body]]), rbound=rbound,
                  size_body=owner, size_point=np.concatenate([joints, joints, m.njnt + geoms]).astype(np.intp),
                  size_geom=geoms, size_order=order, size_start=start.astype(np.intp),
                  size_target=target.astype(np.intp), diagonal=(m.M_rowadr + m.M_rownnz - 1).astype(np.intp))


def _normvec(x: float, y: float, z: float) -> tuple[float, float, float, float]:
    """``mjuu_normvec``: ``(x, y, z)`` divided by its norm unless the norm is within mjEPS of 1 (unchanged where its
    square is below mjEPS), and the norm (0 there)."""
    nrm = x * x + y * y + z * z
    if nrm < _EPS:
        return x, y, z, 0.0
    nrm = math.sqrt(nrm)
    if abs(nrm - 1) > _EPS:
        x, y, z = x / nrm, y / nrm, z / nrm
    return x, y, z, nrm


def _z2quat(x: float, y: float, z: float) -> tuple[float, float, float, float]:
    """``mjuu_z2quat``: the minimal rotation from ``e_z`` to the unit vector ``(x, y, z)``, with libm's atan2, cos
    and sin as the compiler calls them."""
    # cross((0, 0, 1), v), written as the C code evaluates it (the products keep the signs of zero)
    qx, qy, qz, s = _normvec(0.0 * z - 1.0 * y, 1.0 * x - 0.0 * z, 0.0 * y - 0.0 * x)
    if s < 1e-10:
        qx, qy, qz = 1.0, 0.0, 0.0
    ang = math.atan2(s, z)
    half = math.sin(ang / 2)
    return math.cos(ang / 2), qx * half, qy * half, qz * half


#: The columns of :func:`_limb_rows`: capsule (= site = body inertial) frame, geom size, geom aabb (its last three:
#: the bounding box's half sizes), mass, diagonal inertia, the touch site's radius, the normalised hinge axis.
_POS, _QUAT, _SIZE, _AABB, _HI, _RBOUND, _MASS, _INERTIA, _SITE, _AXIS = (
    slice(0, 3), slice(3, 7), slice(7, 9), slice(9, 15), slice(12, 15), 14, 15, slice(16, 19), 19, slice(20, 23))


def _limb_rows(a: np.ndarray, b: np.ndarray, radius: np.ndarray, axis: np.ndarray, density: float) -> np.ndarray:
    """Per limb ``(N, 23)`` (columns above): the capsule with ``fromto = (a, b)`` (``mjCGeom::Compile``: its frame
    from ``mjuu_z2quat`` of the normalised ``a - b``, half length), its solid mass and inertia (``GetVolume``,
    ``SetInertia``) and the hinge ``axis`` normalised, in IEEE double precision operation for operation."""
    rows = []
    for (ax, ay, az), (bx, by, bz), r, (hx, hy, hz) in zip(a.tolist(), b.tolist(), radius.tolist(), axis.tolist()):
        vx, vy, vz, length = _normvec(ax - bx, ay - by, az - bz)
        h = length / 2
        qw, qx, qy, qz = _z2quat(vx, vy, vz)
        height = 2 * h
        mass = density * (math.pi * (r * r * height + 4 * r * r * r / 3))
        sphere = mass * 4 * r / (4 * r + 3 * height)
        cylinder = mass - sphere
        side = cylinder * (3 * r * r + height * height) / 12
        axial = cylinder * r * r / 2
        inner = 2 * sphere * r * r / 5
        side = side + (inner + sphere * height * (3 * r + 2 * height) / 8)
        axial = axial + inner
        hx, hy, hz, _ = _normvec(hx, hy, hz)
        rows.append(((ax + bx) / 2, (ay + by) / 2, (az + bz) / 2, qw, qx, qy, qz, r, h, 0.0, 0.0, 0.0, r, r, r + h,
                     mass, side, side, axial, r * 1.1, hx, hy, hz))
    return np.array(rows)


#: The signs of the x and y half sizes at the four corners of an aabb with z at its maximum; the other four corners
#: are their negatives.
_SIGN_X, _SIGN_Y = np.array([-1.0, 1.0, -1.0, 1.0]), np.array([-1.0, -1.0, 1.0, 1.0])


def _bounding_boxes(hi: np.ndarray, quat: np.ndarray) -> np.ndarray:
    """A single-capsule body's bounding volume ``(N, 6)`` (center, half sizes) in its inertial frame, which is the
    capsule's own (``mjCBoundingVolumeHierarchy::MakeBVH`` with one element); ``hi``: the capsule's aabb half sizes
    ``(r, r, H = r + h)``, ``quat`` its frame (``mjuu_z2quat``'s: its z component is +-0).

    The compiler rotates the aabb's eight corners by ``quat`` (``mjuu_rotVecQuat``), adds the geom's offset from
    the inertial frame (+0), rotates them back by the inverse and takes their minima and maxima. Done here with
    the same operations in the same order, less three facts that leave every bit of the result as it is:

    - the terms with the quaternion's z component are +-0: adding one to a number, or subtracting it, returns the
      number, so they are left out (a sign of zero can differ in between; no result below is zero, so none
      changes: the corners come back to within rounding of ``(+-r, +-r, +-H)``, ``r > 0``);
    - a corner's negative rotates to the negative of its rotation, bit for bit (round-to-nearest is symmetric in
      sign; again up to signs of zero that reach no result), so only the four corners with ``z = +H`` are rotated,
      the maxima are their coordinates' largest magnitudes and the minima the maxima's negatives;
    - the null quaternion's special case returns the corner, as the general formula does for a nonzero corner.
    """
    r, H = hi[:, :1], hi[:, 2:]
    w, x, y = quat[:, :1], quat[:, 1:2], quat[:, 2:3]
    v0, v1 = _SIGN_X * r, _SIGN_Y * r  # the corners (v0, v1, H), exact
    # t = the quaternion product q * (0, v) (mjuu_rotVecQuat), res = v + 2 (q_xyz x t)
    t0 = w * v0 + y * H
    t1 = w * v1 - x * H
    t2 = w * H + x * v1 - y * v0
    b0 = v0 + 2 * (y * t2)
    b1 = v1 - 2 * (x * t2)
    b2 = H + 2 * (x * t1 - y * t0)
    # and back by the inverse (w, -x, -y, -z)
    t0 = w * b0 - y * b2
    t1 = w * b1 + x * b2
    t2 = w * b2 - x * b1 + y * b0
    up = np.empty((len(r), 3))
    up[:, 0] = np.abs(b0 - 2 * (y * t2)).max(axis=1)
    up[:, 1] = np.abs(b1 + 2 * (x * t2)).max(axis=1)
    up[:, 2] = np.abs(b2 + 2 * (y * t0 - x * t1)).max(axis=1)
    lo = -up
    flat = np.abs(lo - up) < _EPS
    if flat.any():
        lo, up = np.where(flat, lo - _EPS, lo), np.where(flat, up + _EPS, up)
    return np.concatenate([(up + lo) / 2, (up - lo) / 2], axis=1)


def _sequential_sum(values: np.ndarray) -> float:
    """A sum in index order (as a C loop adds; ``np.sum`` adds pairwise)."""
    return float(np.add.accumulate(values)[-1]) if len(values) else 0.0


def _statistics(m: mujoco.MjModel, d: mujoco.MjData, ix: _Index, rbound: np.ndarray) -> None:
    """The model statistics the compiler computes after ``mj_setConst`` (``setStat`` of ``engine_setconst.c``:
    centre, extent, mean body size, mass and diagonal inertia at ``qpos0``), from ``d`` in the ``qpos0`` state and
    the limb geoms' bounding radii ``rbound``; ``mj_setConst`` of the Python bindings leaves ``m.stat`` as it was.
    Maxima and minima are exact in any order; the sums are taken in the C loops' order."""
    radius = ix.rbound.copy()
    radius[ix.geom] = rbound
    geom_xpos, xipos, xanchor = d.geom_xpos, d.xipos, d.xanchor
    points = np.concatenate([d.xpos[1:], xipos[1:], xanchor, d.site_xpos])
    lo = np.minimum(np.min(points, axis=0, initial=1e10), np.min(geom_xpos - radius[:, None], axis=0, initial=1e10))
    hi = np.maximum(np.max(points, axis=0, initial=-1e10),
                    np.max(geom_xpos + radius[:, None], axis=0, initial=-1e10))
    m.stat.center = (lo + hi) * 0.5
    extent = float(m.stat.extent)
    if hi[0] > lo[0]:
        extent = max(1e-5, max(float(hi[0] - lo[0]), max(float(hi[1] - lo[1]), float(hi[2] - lo[2]))))
    delta = xipos[ix.size_body] - np.concatenate([xanchor, geom_xpos])[ix.size_point]  # mju_dist3 of each
    dist = np.sqrt(delta[:, 0] * delta[:, 0] + delta[:, 1] * delta[:, 1] + delta[:, 2] * delta[:, 2])
    first = len(dist) - len(ix.size_geom)
    dist[first:] += radius[ix.size_geom]
    size = np.zeros(m.nbody)  # every candidate is >= +0, so a body's maximum over them is its maximum with 0
    if len(dist):
        size[ix.size_target] = np.maximum.reduceat(dist[ix.size_order], ix.size_start)
    size[0] = 0.0
    if m.nbody > 1:
        m.stat.meansize = _sequential_sum(np.maximum(size[1:], 1e-5) / (m.nbody - 1))
        m.stat.meanmass = _sequential_sum(m.body_mass[1:]) / (m.nbody - 1)
    m.stat.extent = max(extent, 2 * float(m.stat.meansize))
    if m.nv:
        m.stat.meaninertia = _sequential_sum(d.M[ix.diagonal]) / m.nv


def write_design(model: mujoco.MjModel, data: mujoco.MjData, template: RobotModel, geo: LimbGeometry,
                 config: BuildConfig, index: _Index | None = None) -> float:
    """Write the design ``geo`` (its :func:`sard.robot_builder.limb_geometry`) into ``model``, a copy of ``template``'s
    (same skeleton), and rerun ``mj_setConst`` with ``data`` as scratch (reset it afterwards); returns the torso's
    height at ``qpos0`` (:attr:`RobotModel.init_height`); ``index``: what the template's designs share, if already
    known. See the module docstring.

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
    joint, start, end, r = geo.joint, geo.capsule_from, geo.capsule_to, geo.radius
    limb = _limb_rows(start - joint, end - joint, r, geo.axis, config.density)  # fromto in the limb body's frame
    pos, quat = limb[:, _POS], limb[:, _QUAT]
    model.body_pos[ix.body] = np.where(ix.root, joint, joint - joint[ix.parent])
    model.geom_pos[ix.geom] = pos
    model.geom_quat[ix.geom] = quat
    model.geom_size[ix.geom, :2] = limb[:, _SIZE]
    model.geom_rbound[ix.geom] = limb[:, _RBOUND]
    model.geom_aabb[ix.geom] = limb[:, _AABB]
    model.site_pos[ix.site] = pos
    model.site_quat[ix.site] = quat
    model.site_size[ix.site, 0] = limb[:, _SITE]
    model.site_size[ix.site, 1] = limb[:, _SIZE.start + 1]
    model.body_ipos[ix.body] = pos
    model.body_iquat[ix.body] = quat
    model.body_mass[ix.body] = limb[:, _MASS]
    model.body_inertia[ix.body] = limb[:, _INERTIA]
    model.bvh_aabb[ix.bvh] = _bounding_boxes(limb[:, _HI], quat)
    model.jnt_axis[ix.joint] = limb[:, _AXIS]
    model.actuator_gear[:, 0] = geo.gear
    lowest = float(np.min(np.minimum(start[:, 2], end[:, 2]) - r))
    height = config.clearance - min(-config.torso_radius, lowest)
    q = ix.torso_qpos
    model.body_pos[ix.torso_body] = model.qpos0[q : q + 3] = model.qpos_spring[q : q + 3] = (0.0, 0.0, height)
    disable, enable = model.opt.disableflags, model.opt.enableflags
    model.opt.disableflags = disable | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)  # as the compiler runs mj_setConst
    model.opt.enableflags = enable & ~int(mujoco.mjtEnableBit.mjENBL_SLEEP)
    try:
        mujoco.mj_setConst(model, data)
        _statistics(model, data, ix, limb[:, _RBOUND])
    finally:
        model.opt.disableflags, model.opt.enableflags = disable, enable
    return height


class SkeletonModels:
    """A process's compiled templates, one per skeleton (and bounds, build config, arena), and its free (model,
    data) pairs: at most ``max_free`` of them holding at most ``max_bytes`` of model and data buffers (the MjData
    arena not counted: its pages are taken as a simulation touches them), the oldest dropped first.

    Templates, and the designs of a configuration that is not :func:`writable`, are compiled through ``cache``
    (default :data:`sard.robot_cache.default_cache`); a template is kept here even when the cache drops it.
    ``compiles`` counts the templates made, ``writes`` the designs written into a model.

    The default ``max_free`` holds a pair of every skeleton a batch meets: early in training a CPU-default batch
    meets about 80 skeletons over its ~360 episodes, and at 64 free pairs about 40% of the episodes found none of
    their skeleton and copied the template (a new ``MjModel`` and ``MjData``); ``max_bytes`` bounds the memory.

    Examples
    --------
    >>> SkeletonModels(max_free=8).max_free
    8
    """

    def __init__(self, cache: ModelCache | None = None, max_free: int = 1024, max_bytes: int = 256 * 2**20,
                 max_templates: int = 4096) -> None:
        for name, value in (("max_free", max_free), ("max_bytes", max_bytes), ("max_templates", max_templates)):
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"{name} must be an int >= 0, got {value!r}")
        self.max_free, self.max_bytes, self.max_templates = max_free, max_bytes, max_templates
        self.compiles = self.writes = 0
        self._templates: OrderedDict[tuple, tuple[RobotModel, _Index]] = OrderedDict()
        self._free: OrderedDict[int, tuple[tuple, mujoco.MjModel, mujoco.MjData]] = OrderedDict()
        self._free_of: dict[tuple, list[int]] = {}  # a skeleton's free pairs (their ids in _free), oldest first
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
        idents = self._free_of.get(key)
        if idents:
            _, model, data = self._free.pop(idents.pop())  # the newest
            if not idents:
                del self._free_of[key]
            self._free_bytes -= model.nbuffer + data.nbuffer
            return model, data
        model = copy.copy(template.model)
        return model, mujoco.MjData(model)

    def give(self, key: tuple, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Hand a pair back for reuse (its holder keeps no reference to it)."""
        self._free[id(model)] = (key, model, data)
        self._free_of.setdefault(key, []).append(id(model))
        self._free_bytes += model.nbuffer + data.nbuffer
        while self._free and (len(self._free) > self.max_free or self._free_bytes > self.max_bytes):
            ident, (old_key, old, old_data) = self._free.popitem(last=False)
            idents = self._free_of[old_key]
            idents.remove(ident)  # the oldest of its skeleton: the list's first
            if not idents:
                del self._free_of[old_key]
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
        scalars, vectors = design.scalars, design.vectors
        content = (key, scalars.tobytes(), vectors.tobytes())
        if self.robot is not None and content == self.robot.key:
            return self.robot, self.data  # the same design again
        geo = limb_geometry(design, bounds, config, scalars, vectors)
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
