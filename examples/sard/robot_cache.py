"""The compile cache: a design's ``MjModel`` with its index arrays (:class:`RobotModel`), compiled once per distinct
content (:class:`ModelCache`, keyed by the design's digest, bounds, build config and arena) and shared by every env
that simulates it. The spec comes from :mod:`sard.robot_builder`.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from dataclasses import dataclass, field

import mujoco
import numpy as np

import symdesign as sd

from .arenas import Arena
from .robot_bounds import AttributeBounds
from .robot_builder import BuildConfig, LimbGeometry, address_name, check_design, limb_geometry, spec_of_geometry

__all__ = ["ModelCache", "RobotModel", "compile_design", "default_cache", "design_digest"]


@dataclass(frozen=True)
class RobotModel:
    """A compiled design: the shared ``MjModel`` (treat it as read-only; copy it to write heightfield data) and
    index arrays in node order.

    ``limb_body``, ``qpos_adr``, ``dof_adr``, ``touch_adr``: per node; ``ctrl[i]`` drives node ``i``;
    ``imu_adr``: start of the 9 IMU values (accelerometer, gyro, velocimeter); ``angmom_adr``: start of the torso
    subtree's angular momentum (3); ``torso_geom``: the torso's geom id; ``init_height``: torso height at
    ``qpos0``; ``key``: the cache key.
    """

    model: mujoco.MjModel
    n: int
    config: BuildConfig
    geometry: LimbGeometry
    torso_body: int
    limb_body: np.ndarray
    qpos_adr: np.ndarray
    dof_adr: np.ndarray
    touch_adr: np.ndarray
    imu_adr: int
    angmom_adr: int
    torso_geom: int
    init_height: float
    key: tuple = field(repr=False)


def design_digest(design: sd.DesignGraph) -> str:
    """The content hash of a design (skeleton and attributes), the cache's key.

    >>> import symdesign as sd
    >>> design_digest(sd.DesignGraph(2, 3)) == design_digest(sd.DesignGraph(2, 3))
    True
    """
    return hashlib.sha1(design.to_json().encode()).hexdigest()


def _sensor_adr(model: mujoco.MjModel, name: str) -> int:
    return int(model.sensor_adr[model.sensor(name).id])


def _compile(design: sd.DesignGraph, bounds: AttributeBounds, config: BuildConfig, arena: Arena | None, key: tuple):
    geo = limb_geometry(design, bounds, config)
    model = spec_of_geometry(geo, config, arena, design.n).compile()
    if config.source is None:
        torso = "torso"
        bodies = [model.body(f"limb_{address_name(a)}").id for a in geo.addresses]
        touch = [f"touch_{address_name(a)}" for a in geo.addresses]
    else:
        torso, bodies = config.source.torso, list(config.source.bodies)
        touch = [f"touch_{i}" for i in range(len(bodies))]
    joints = [int(model.body_jntadr[b]) for b in bodies]
    return RobotModel(
        model=model,
        n=design.n,
        config=config,
        geometry=geo,
        torso_body=model.body(torso).id,
        limb_body=np.array(bodies, dtype=np.intp),
        qpos_adr=model.jnt_qposadr[joints].astype(np.intp),
        dof_adr=model.jnt_dofadr[joints].astype(np.intp),
        touch_adr=np.array([_sensor_adr(model, s) for s in touch], dtype=np.intp),
        imu_adr=_sensor_adr(model, "torso_accel"),
        angmom_adr=_sensor_adr(model, "torso_angmom"),
        torso_geom=int(model.body_geomadr[model.body(torso).id]),
        init_height=float(model.body_pos[model.body(torso).id][2]),
        key=key,
    )


class ModelCache:
    """An LRU cache of compiled designs keyed by content: ``(design_digest, bounds, config, arena)``.

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2, 3); D.set_attributes(vectors=[[0.4, 0, 0], [-0.4, 0, 0]])
    >>> cache = ModelCache(maxsize=4)
    >>> cache.get(D) is cache.get(D.copy()), cache.hits, cache.misses
    (True, 1, 1)
    """

    def __init__(self, maxsize: int = 256) -> None:
        if isinstance(maxsize, bool) or not isinstance(maxsize, int) or maxsize < 1:
            raise ValueError(f"maxsize must be an int >= 1, got {maxsize!r}")
        self.maxsize = maxsize
        self.hits = 0
        self.misses = 0
        self._store: OrderedDict[tuple, RobotModel] = OrderedDict()

    def __len__(self) -> int:
        return len(self._store)

    def clear(self) -> None:
        """Drop every entry and reset the counters."""
        self._store.clear()
        self.hits = self.misses = 0

    def get(
        self,
        design: sd.DesignGraph,
        bounds: AttributeBounds | None = None,
        config: BuildConfig | None = None,
        arena: Arena | None = None,
    ) -> RobotModel:
        """The compiled model of ``design``, compiling it only the first time its content is seen."""
        bounds = AttributeBounds() if bounds is None else bounds
        config = BuildConfig() if config is None else config
        key = (design_digest(check_design(design)), bounds, config, arena)
        hit = self._store.get(key)
        if hit is not None:
            self.hits += 1
            self._store.move_to_end(key)
            return hit
        self.misses += 1
        out = _compile(design, bounds, config, arena, key)
        self._store[key] = out
        if len(self._store) > self.maxsize:
            self._store.popitem(last=False)
        return out


default_cache = ModelCache()


def compile_design(
    design: sd.DesignGraph,
    bounds: AttributeBounds | None = None,
    config: BuildConfig | None = None,
    arena: Arena | None = None,
    cache: ModelCache | None = None,
) -> RobotModel:
    """Compile a design through a cache (default: the module's :data:`default_cache`).

    >>> import symdesign as sd
    >>> D = sd.DesignGraph(1, 3); D.set_node((0,), vectors=[0.0, 0.0, -1.0])
    >>> compile_design(D).model.nu
    1
    """
    return (default_cache if cache is None else cache).get(design, bounds, config, arena)
