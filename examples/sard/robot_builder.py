"""The builder ``DesignGraph -> MjSpec``: the build settings (:class:`BuildConfig`, the planar mode, a prebuilt MJCF
robot), a design's limbs in physical units (:func:`limb_geometry`) and the ``MjSpec`` of the robot in an arena
(:func:`build_spec`). The rules it follows (attributes, vector frame, limbs, vertical offset, hinge axes, physics,
contacts, the planar mode, prebuilt robots) are stated in :mod:`sard.robots`; compiling and caching the spec is
:mod:`sard.robot_cache`'s job.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

import symdesign as sd

from .arenas import Arena, FlatArena, GeomContact
from .robot_bounds import SCALAR_NAMES, AttributeBounds

__all__ = [
    "PLANAR_FRAME",
    "BuildConfig",
    "LimbGeometry",
    "MjcfSource",
    "PlanarConfig",
    "add_robot",
    "add_torso_sensors",
    "address_name",
    "build_spec",
    "check_design",
    "friction_cone",
    "limb_geometry",
    "planar_torso",
    "sard_offsets",
    "source_spec",
    "spec_of_geometry",
]

_SLACK = 1e-9  # rounding slack on the normalised bounds
_TINY = 1e-6  # metres: below this a horizontal direction counts as zero


@dataclass(frozen=True)
class MjcfSource:
    """A prebuilt robot: the MJCF file ``path`` whose mechanism is simulated as shipped.

    ``bodies``: the source model's body id of each design node (node order); ``torso``: the torso body's name.
    Hashable, so it is part of the compile cache key.

    Examples
    --------
    >>> MjcfSource("ant.xml", (3, 4), "torso").bodies
    (3, 4)
    """

    path: str
    bodies: tuple[int, ...]
    torso: str = "torso"


#: Planar mode's frame: ``PLANAR_FRAME @ (a1, a2, a3)`` is the world vector ``(x, y, z) = (a2, a3, -a1)`` of a
#: vector in the group's coordinates (``a3``, the vertical of 3-D mode, becomes y; the builder drops it).
PLANAR_FRAME = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]])


@dataclass(frozen=True)
class PlanarConfig:
    """The planar mode's settings (:mod:`sard.robots`), defaults Transform2Act's ``hopper.xml``: the torso capsule
    reaches ``torso_back`` behind the root hinge when ``n = 1`` (the root's published ``ext_start``: 0.2 m, the
    swimmer's 0); the root hinge starts ``root_height`` m above ``z = 0`` (``None``: ``BuildConfig.clearance`` below
    the lowest point); ``root_armature`` on the three root joints (0; the swimmer's default class gives 0.1);
    ``torso_friction`` (the root geom's 0.9); ``contact`` for every robot geom (:class:`GeomContact`).

    Examples
    --------
    >>> PlanarConfig().root_height, PlanarConfig().contact.solimp
    (1.25, (0.8, 0.8, 0.01))
    """

    torso_back: float = 0.2
    root_height: float | None = 1.25
    root_armature: float = 0.0
    torso_friction: tuple[float, float, float] = (0.9, 0.005, 0.0001)
    contact: GeomContact = field(default_factory=GeomContact)

    def __post_init__(self) -> None:
        for name in ("torso_back", "root_armature"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"PlanarConfig.{name} must be >= 0, got {getattr(self, name)!r}")
        if self.root_height is not None and not self.root_height >= 0:
            raise ValueError(f"PlanarConfig.root_height must be >= 0 or None, got {self.root_height!r}")


@dataclass(frozen=True)
class BuildConfig:
    """Everything of the built model that is not a design attribute.

    ``layout`` places the root slots (``"plus"``: slot 0 on +x; ``"cross"``: between the axes, like the Ant);
    ``attach_radius`` is the distance of root-slot joints from the torso centre (``None``: the torso radius; where it
    is larger a rigid strut joins torso and joint). Physics defaults are the published SARD template's (module
    docstring): density 500, timestep 0.01 s with RK4 (frame skip 4 in :class:`sard.env.TaskConfig`: a control
    step of 0.04 s), joint range +-60 degrees, damping, armature and stiffness 1 (the spring pulls to ``qpos0``),
    ``solimplimit`` (0, 0.99, 0.01), friction (0.7, 0.1, 0.1). The friction ``cone``, ``"auto"`` by default, is
    :func:`friction_cone`'s for the design's ``n`` and the layout: MuJoCo's pyramid (the published template's) where
    ``Dih_n`` maps the pyramid's edges onto themselves (n = 1, 2, 4), the elliptic cone otherwise, so floor contact
    keeps every symmetry the design has; ``"pyramidal"`` or ``"elliptic"`` force one.
    ``offset_z``: ``"sard"`` (the limb slopes down at ``z = -|h|/2``, :mod:`sard.robots`) or ``"free"`` (the design's
    z). ``clearance`` is the gap between the lowest point and the ground at ``qpos0`` (0.2 m: the published
    ``FLOOR_OFFSET``, which the reset noise of +-0.1 m on the torso height cannot push into the floor).
    ``source``: a prebuilt MJCF robot (:class:`MjcfSource`), simulated with the file's own physics: the physics
    fields here are then ignored (``layout``, ``torso_radius`` and ``attach_radius`` still describe its design).
    ``planar``: the planar mode (:class:`PlanarConfig`, :mod:`sard.robots`); ``torso_radius`` is then the torso
    capsule's radius, ``attach_radius`` the slot joints' distance from the root hinge, ``offset_z`` is unused and
    ``joint_range_deg`` may reach 360 (the published hopper's).

    Examples
    --------
    >>> c = BuildConfig(); c.density, c.timestep, c.integrator, c.joint_range_deg
    (500.0, 0.01, 'rk4', 60.0)
    """

    layout: str = "plus"
    torso_radius: float = 0.25
    attach_radius: float | None = None
    joint_range_deg: float = 60.0
    density: float = 500.0
    damping: float = 1.0
    armature: float = 1.0
    stiffness: float = 1.0
    solimplimit: tuple[float, float, float] = (0.0, 0.99, 0.01)
    friction: tuple[float, float, float] = (0.7, 0.1, 0.1)
    timestep: float = 0.01
    integrator: str = "rk4"
    cone: str = "auto"
    offset_z: str = "sard"
    min_limb_length: float = 1e-3
    clearance: float = 0.2
    self_collision: bool = False
    source: MjcfSource | None = None
    planar: PlanarConfig | None = None

    def __post_init__(self) -> None:
        if self.layout not in ("plus", "cross"):
            raise ValueError(f"BuildConfig.layout must be 'plus' or 'cross', got {self.layout!r}")
        if self.integrator not in ("euler", "rk4", "implicit", "implicitfast"):
            raise ValueError(
                f"BuildConfig.integrator must be euler, rk4, implicit or implicitfast, got {self.integrator!r}"
            )
        if self.cone not in ("auto", "pyramidal", "elliptic"):
            raise ValueError(f"BuildConfig.cone must be 'auto', 'pyramidal' or 'elliptic', got {self.cone!r}")
        if self.offset_z not in ("sard", "free"):
            raise ValueError(f"BuildConfig.offset_z must be 'sard' or 'free', got {self.offset_z!r}")
        for name in ("torso_radius", "density", "timestep", "min_limb_length"):
            if not getattr(self, name) > 0:
                raise ValueError(f"BuildConfig.{name} must be > 0, got {getattr(self, name)!r}")
        for name in ("damping", "armature", "stiffness", "clearance"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"BuildConfig.{name} must be >= 0, got {getattr(self, name)!r}")
        top = 180 if self.planar is None else 360
        if not 0 < self.joint_range_deg <= top:
            raise ValueError(f"BuildConfig.joint_range_deg must be in (0, {top}], got {self.joint_range_deg!r}")
        if self.attach_radius is not None and not self.attach_radius >= 0:
            raise ValueError(f"BuildConfig.attach_radius must be >= 0 or None, got {self.attach_radius!r}")
        if self.planar is not None and not self.attach > 0:
            raise ValueError(f"BuildConfig.attach_radius must be > 0 in the planar mode, got {self.attach_radius!r}")

    @property
    def attach(self) -> float:
        """The root-slot joint distance from the torso centre."""
        return self.torso_radius if self.attach_radius is None else self.attach_radius


def sard_offsets(offset: Any, min_length: float = 1e-3) -> np.ndarray:
    """The published vertical-offset rule on physical offsets ``(N, 3)``: ``z = -|h| / 2`` (``h = (x, y)``); a limb
    with ``|h| < min_length`` becomes ``(0, 0, -min_length)``.

    >>> sard_offsets([[0.4, 0.0, 0.3], [0.0, 0.0, -0.5]])
    array([[ 0.4  ,  0.   , -0.2  ],
           [ 0.   ,  0.   , -0.001]])
    """
    out = np.array(offset, dtype=np.float64)
    r = _norms(out[:, :2])
    out[:, 2] = -0.5 * r
    out[r < min_length] = (0.0, 0.0, -min_length)
    return out


def _norms(x: np.ndarray) -> np.ndarray:
    """The rows' Euclidean norms of a float array ``(N, k)`` as ``np.linalg.norm(x, axis=1)`` computes them
    (``sqrt(add.reduce(x * x, axis=1))``, the same bits), without its dispatch."""
    return np.sqrt(np.add.reduce(x * x, axis=1))


def address_name(address: tuple[int, ...]) -> str:
    """The name suffix used for a node's elements: ``(0, 1) -> "0_1"``.

    >>> address_name((2, 0, 1))
    '2_0_1'
    """
    return "_".join(str(a) for a in address)


@dataclass(frozen=True)
class LimbGeometry:
    """A design in physical units, torso frame, node order (``D.nodes``); see :mod:`sard.robots`.

    ``joint``: joint positions ``(N, 3)``; ``offset``: limb vectors ``(N, 3)``; ``axis``: hinge axes ``(N, 3)``;
    ``gear``, ``radius``, ``ext_start``: ``(N,)``; ``parent``: parent node index or -1 (the torso); ``depth``;
    ``torso``: the planar mode's torso capsule ends ``(2, 3)`` (:func:`planar_torso`), ``None`` for a sphere (3-D
    mode, planar ``n >= 3``).
    """

    addresses: tuple[tuple[int, ...], ...]
    parent: np.ndarray
    depth: np.ndarray
    joint: np.ndarray
    offset: np.ndarray
    axis: np.ndarray
    gear: np.ndarray
    radius: np.ndarray
    ext_start: np.ndarray
    torso: np.ndarray | None = None

    @property
    def capsule_from(self) -> np.ndarray:
        """Capsule start points ``joint - ext_start * d``, torso frame."""
        d = self.offset / np.linalg.norm(self.offset, axis=1, keepdims=True)
        return self.joint - self.ext_start[:, None] * d

    @property
    def capsule_to(self) -> np.ndarray:
        """Capsule end points ``joint + offset``, torso frame."""
        return self.joint + self.offset


def check_design(design: Any) -> sd.DesignGraph:
    """``design`` if this builder can build it: a :class:`symdesign.DesignGraph` with at least one limb and
    ``scalar_dim == 3`` (:data:`~sard.robot_bounds.SCALAR_NAMES`).

    Examples
    --------
    >>> import symdesign as sd
    >>> len(check_design(sd.DesignGraph(2, scalar_dim=3)))
    2
    >>> check_design(sd.DesignGraph(2, scalar_dim=2))
    Traceback (most recent call last):
    ...
    ValueError: design.scalar_dim must be 3 (scalars = ('gear', 'radius', 'ext_start')), got 2

    Raises
    ------
    TypeError
        If ``design`` is not a :class:`symdesign.DesignGraph`.
    ValueError
        If it has no limbs or the wrong ``scalar_dim``.
    """
    if not isinstance(design, sd.DesignGraph):
        raise TypeError(f"design must be a symdesign.DesignGraph, got {type(design).__name__}")
    if len(design) == 0:
        raise ValueError("design has no limbs: every root slot was removed; a robot needs at least one limb")
    if design.scalar_dim != len(SCALAR_NAMES):
        raise ValueError(
            f"design.scalar_dim must be {len(SCALAR_NAMES)} (scalars = {SCALAR_NAMES}), got {design.scalar_dim}"
        )
    return design


def _check_normalised(values: np.ndarray, names: tuple[str, ...], kind: str, nodes: tuple) -> None:
    if np.abs(values).max(initial=0.0) <= 1.0 + _SLACK:  # False for a NaN too: the checks below name it
        return
    bad_nan = ~np.isfinite(values)
    if bad_nan.any():
        i, k = np.argwhere(bad_nan)[0]
        raise ValueError(f"design node {nodes[i]}: {kind} attribute {names[k]!r} is {values[i, k]} (must be finite)")
    bad = np.abs(values) > 1.0 + _SLACK
    if bad.any():
        i, k = np.argwhere(bad)[0]
        raise ValueError(
            f"design node {nodes[i]}: {kind} attribute {names[k]!r} = {values[i, k]:.6g} is outside the normalised "
            "range [-1, 1] (see AttributeBounds)"
        )


def limb_geometry(
    design: sd.DesignGraph,
    bounds: AttributeBounds | None = None,
    config: BuildConfig | None = None,
    scalars: Any = None,
    vectors: Any = None,
) -> LimbGeometry:
    """Check a design's normalised attributes and compute its limbs in physical units (torso frame).

    Parameters
    ----------
    design : symdesign.DesignGraph
        ``scalar_dim == 3`` (gear, radius, ext_start), ``vector_dim`` 2 or 3, at least one node.
    bounds, config : AttributeBounds, BuildConfig
        Defaults: ``AttributeBounds()``, ``BuildConfig()``.
    scalars, vectors : array_like, optional
        Attributes to use instead of the design's own (e.g. a policy's output before it is written to the design).

    Raises
    ------
    ValueError
        An attribute that is NaN, infinite or outside ``[-1, 1]`` (naming node and attribute), a limb shorter than
        ``config.min_limb_length``, a design without limbs or with the wrong ``scalar_dim``.

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2, scalar_dim=3); D.set_attributes(vectors=[[0.4, 0, 0], [-0.4, 0, 0]])
    >>> g = limb_geometry(D)
    >>> g.offset[:, 2]
    array([-0.1, -0.1])
    >>> g.joint[:, 0], g.offset[:, 0], g.axis
    (array([ 0.25, -0.25]), array([ 0.2, -0.2]), array([[ 0.,  1.,  0.],
           [ 0., -1.,  0.]]))
    """
    design = check_design(design)
    bounds = AttributeBounds() if bounds is None else bounds
    config = BuildConfig() if config is None else config
    nodes = design.nodes
    s = np.asarray(design.scalars if scalars is None else scalars, dtype=np.float64)
    z = np.asarray(design.vectors if vectors is None else vectors, dtype=np.float64)
    if s.shape != (len(nodes), len(SCALAR_NAMES)):
        raise ValueError(f"scalars must have shape ({len(nodes)}, {len(SCALAR_NAMES)}), got {s.shape}")
    if z.shape != (len(nodes), design.vector_dim):
        raise ValueError(f"vectors must have shape ({len(nodes)}, {design.vector_dim}), got {z.shape}")
    _check_normalised(s, SCALAR_NAMES, "scalar", nodes)
    _check_normalised(z, ("offset_x", "offset_y", "offset_z")[: z.shape[1]], "vector", nodes)
    phys = bounds.scalars_to_physical(s)
    parent, depth = design.parent_indices(), design.depths()
    limbs = _spatial_limbs if config.planar is None else _planar_limbs
    joint, offset, axis = limbs(design, parent, depth, bounds.vectors_to_physical(z), config)
    return LimbGeometry(
        addresses=nodes,
        parent=parent,
        depth=depth,
        joint=joint,
        offset=offset,
        axis=axis,
        gear=phys[:, 0],
        radius=phys[:, 1],
        ext_start=phys[:, 2],
        torso=None if config.planar is None else planar_torso(design.n, config),
    )


@functools.lru_cache(maxsize=64)
def _slot_units(n: int, layout: str) -> np.ndarray:
    """The root slots' unit vectors ``(n, 3)`` in the group's coordinates (z = 0); read-only (cached)."""
    angles = sd.Dihedral(n, layout).slot_angles()
    units = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(n)])
    units.setflags(write=False)
    return units


def _slot_directions(design: sd.DesignGraph, layout: str) -> np.ndarray:
    """Each node's root-slot unit vector ``(N, 3)`` in the group's coordinates (z = 0)."""
    return _slot_units(design.n, layout)[[a[0] for a in design.nodes]]


def _joints(parent: np.ndarray, depth: np.ndarray, slot: np.ndarray, offset: np.ndarray, attach: float,
            ) -> np.ndarray:
    """Joint positions ``(N, 3)``: root-slot joints at ``attach * slot``, deeper ones at their parent's limb end
    (``parent``, ``depth``: the design's), one depth at a time."""
    joint = np.zeros((len(parent), 3))
    root = parent < 0
    joint[root] = attach * slot[root]
    for k in range(2, int(depth.max(initial=1)) + 1):  # parents first
        at = depth == k
        p = parent[at]
        joint[at] = joint[p] + offset[p]
    return joint


def _spatial_limbs(design: sd.DesignGraph, parent: np.ndarray, depth: np.ndarray, offset: np.ndarray,
                   config: BuildConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(joint, offset, axis)`` of the 3-D builder (:mod:`sard.robots`: vertical offset and hinge rules)."""
    nodes = design.nodes
    if config.offset_z == "sard":
        offset = sard_offsets(offset, config.min_limb_length)
    short = _norms(offset) < config.min_limb_length
    if short.any():
        i = int(np.argmax(short))
        raise ValueError(
            f"design node {nodes[i]}: limb offset {offset[i]} m is shorter than BuildConfig.min_limb_length = "
            f"{config.min_limb_length} m"
        )
    joint = _joints(parent, depth, _slot_directions(design, config.layout), offset, config.attach)
    h = offset.copy()
    h[:, 2] = 0.0
    vertical = _norms(h) < _TINY
    if vertical.any():
        h[vertical] = joint[vertical] * np.array([1.0, 1.0, 0.0])
    axis = np.empty_like(h)  # cross((0, 0, 1), h) as np.cross evaluates it (the products keep the signs of zero)
    axis[:, 0] = 0.0 * h[:, 2] - 1.0 * h[:, 1]
    axis[:, 1] = 1.0 * h[:, 0] - 0.0 * h[:, 2]
    axis[:, 2] = 0.0 * h[:, 1] - 0.0 * h[:, 0]
    norm = _norms(axis)
    degenerate = norm < _TINY
    if degenerate.any():
        axis[degenerate] = (1.0, 0.0, 0.0)
        norm[degenerate] = 1.0
    return joint, offset, axis / norm[:, None]


def planar_torso(n: int, config: BuildConfig) -> np.ndarray | None:
    """The planar mode's torso capsule ends ``(2, 3)`` (world axes, root hinge at the origin): ``n = 1`` from
    ``torso_back`` behind the hinge to the slot joint, ``n = 2`` between the two slot joints; ``None`` for ``n >= 3``
    (a sphere).

    Examples
    --------
    >>> planar_torso(1, BuildConfig(planar=PlanarConfig(), attach_radius=0.2)).round(3).tolist()
    [[0.0, 0.0, 0.2], [0.0, 0.0, -0.2]]
    """
    if n > 2:
        return None
    slot = _slot_units(n, config.layout) @ PLANAR_FRAME.T
    if n == 1:
        return np.stack([-config.planar.torso_back * slot[0], config.attach * slot[0]])
    return config.attach * slot[[1, 0]]


def _planar_limbs(design: sd.DesignGraph, parent: np.ndarray, depth: np.ndarray, offset: np.ndarray,
                  config: BuildConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(joint, offset, axis)`` of the planar mode (:mod:`sard.robots`), world axes, torso at the origin."""
    slot = _slot_directions(design, config.layout) @ PLANAR_FRAME.T
    offset = offset @ PLANAR_FRAME.T
    offset[:, 1] = 0.0
    short = np.linalg.norm(offset, axis=1) < config.min_limb_length
    offset[short] = config.min_limb_length * slot[short]
    joint = _joints(parent, depth, slot, offset, config.attach)
    return joint, offset, np.tile([0.0, -1.0, 0.0], (len(offset), 1))


_INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}
_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}


@functools.cache
def friction_cone(n: int, layout: str = "plus") -> str:
    """The friction cone that keeps floor contact as symmetric as ``Dih_n`` in ``layout`` (``BuildConfig.cone =
    "auto"``). MuJoCo's pyramidal cone has its edges along the contact frame's tangent axes, on the floor the world x
    and y axes: a rotation or mirror of the group that does not map those axes onto themselves (up to sign) changes the
    friction a mirrored limb feels, and a symmetric design's motion drifts apart (up to metres in 100 control steps at
    n = 3, 5, 6, ``docs/mujoco.md``). So: ``"pyramidal"`` where every element of ``Dih_n`` maps the world axes onto
    themselves (n = 1, 2, 4 in both layouts: the paper's n = 4 keeps the published template's physics bit for bit),
    ``"elliptic"`` (invariant under every rotation and mirror about the normal) otherwise.

    Examples
    --------
    >>> [friction_cone(n) for n in (1, 2, 3, 4, 5, 6, 8)], friction_cone(4, "cross")
    (['pyramidal', 'pyramidal', 'elliptic', 'pyramidal', 'elliptic', 'elliptic', 'elliptic'], 'pyramidal')
    """
    for g in sd.Dihedral(n, layout).elements:
        q = np.abs(g.matrix_nd(2))
        if not np.allclose(q, np.round(q), atol=1e-9):  # a signed permutation maps the axes onto themselves
            return "elliptic"
    return "pyramidal"


def build_spec(
    design: sd.DesignGraph,
    bounds: AttributeBounds | None = None,
    config: BuildConfig | None = None,
    arena: Arena | None = None,
) -> mujoco.MjSpec:
    """The ``MjSpec`` of a design's robot in an arena (default: a 150 m flat floor); not compiled. With
    ``config.source`` set, the prebuilt robot's (:func:`source_spec`).

    Element names: body ``torso`` (free joint ``root``, geom ``torso_geom``, site ``imu``), per node with address
    ``a``: body/geom/joint/actuator/site/sensor ``limb_a``/``limb_geom_a``/``joint_a``/``motor_a``/``touch_site_a``/
    ``touch_a`` (``a`` as :func:`address_name`); torso sensors ``torso_accel``, ``torso_gyro``, ``torso_vel``.
    The robot comes first, so the torso's free joint is ``qpos[0:7]`` (position, quaternion) and ``qvel[0:6]``;
    actuators are in node order, so ``ctrl[i]`` drives node ``D.nodes[i]``.

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(3, scalar_dim=3); D.set_attributes(vectors=[[0.5, 0, 0], [-0.25, 0.4, 0], [-0.25, -0.4, 0]])
    >>> m = build_spec(D).compile()
    >>> m.nu, m.body("limb_1").name
    (3, 'limb_1')
    """
    bounds = AttributeBounds() if bounds is None else bounds
    config = BuildConfig() if config is None else config
    return spec_of_geometry(limb_geometry(design, bounds, config), config, arena, design.n)


def spec_of_geometry(geo: LimbGeometry, config: BuildConfig, arena: Arena | None, n: int) -> mujoco.MjSpec:
    """:func:`build_spec` from the design's limb geometry (:func:`limb_geometry`), so that a caller holding the
    geometry (the compile cache) does not compute it twice; ``n`` is the design's (for ``cone = "auto"``).

    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2, scalar_dim=3); D.set_attributes(vectors=[[0.4, 0, 0], [-0.4, 0, 0]])
    >>> spec_of_geometry(limb_geometry(D), BuildConfig(), None, D.n).compile().nu
    2
    """
    if config.source is not None:
        return source_spec(config.source, len(geo.addresses), arena)
    spec = mujoco.MjSpec()
    spec.modelname = "symdesign_robot"
    spec.compiler.degree = False
    spec.option.timestep = config.timestep
    spec.option.integrator = _INTEGRATORS[config.integrator]
    auto = "pyramidal" if config.planar is not None else friction_cone(n, config.layout)  # planar: in its plane
    spec.option.cone = _CONES[auto if config.cone == "auto" else config.cone]
    add_robot(spec, geo, config)  # first: the torso's free joint is qpos[0:7], qvel[0:6]
    (FlatArena() if arena is None else arena).add_to(spec)
    return spec


def _lowest_limb_point(geo: LimbGeometry) -> float:
    """The lowest point of the limb capsules at ``qpos0`` (torso frame z)."""
    return float(np.min(np.minimum(geo.capsule_from[:, 2], geo.capsule_to[:, 2]) - geo.radius))


def _add_torso(spec: mujoco.MjSpec, geo: LimbGeometry, config: BuildConfig, common: dict) -> Any:
    """The 3-D torso: a sphere on a free joint ``root``, ``clearance`` above the ground at ``qpos0``."""
    lowest = min(-config.torso_radius, _lowest_limb_point(geo))
    torso = spec.worldbody.add_body(name="torso", pos=[0.0, 0.0, config.clearance - lowest])
    torso.add_freejoint(name="root")
    _add_sphere(torso, config, common)
    return torso


def _add_sphere(torso: Any, config: BuildConfig, common: dict) -> Any:
    """The torso sphere ``torso_geom``."""
    return torso.add_geom(
        name="torso_geom", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[config.torso_radius, 0, 0],
        rgba=[0.8, 0.6, 0.4, 1], **common,
    )


def _add_planar_torso(spec: mujoco.MjSpec, geo: LimbGeometry, config: BuildConfig, common: dict) -> Any:
    """The planar torso: a capsule on the root joints ``root_x`` (slide x), ``root_z`` (slide z, ``qpos`` = height)
    and ``root_y`` (hinge y), all at its body origin (:mod:`sard.robots`)."""
    p = config.planar
    height = p.root_height
    if height is None:
        top = 0.0 if geo.torso is None else float(np.min(geo.torso[:, 2]))
        height = config.clearance - min(top - config.torso_radius, _lowest_limb_point(geo))
    torso = spec.worldbody.add_body(name="torso", pos=[0.0, 0.0, height])
    slide, hinge = mujoco.mjtJoint.mjJNT_SLIDE, mujoco.mjtJoint.mjJNT_HINGE
    for name, kind, axis, ref in (("root_x", slide, [1, 0, 0], 0.0), ("root_z", slide, [0, 0, 1], height),
                                  ("root_y", hinge, [0, 1, 0], 0.0)):
        torso.add_joint(name=name, type=kind, axis=axis, ref=ref, armature=p.root_armature,
                        limited=mujoco.mjtLimited.mjLIMITED_FALSE)
    common = {**common, "friction": list(p.torso_friction)}
    if geo.torso is None:
        geom = _add_sphere(torso, config, common)
    else:
        geom = torso.add_geom(name="torso_geom", type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=geo.torso.ravel().tolist(),
                              size=[config.torso_radius, 0, 0], rgba=[0.8, 0.6, 0.4, 1], **common)
    p.contact.apply(geom)
    return torso


def _add_capsule(body: Any, config: BuildConfig, **kwargs: Any) -> None:
    """A capsule geom on ``body`` (with the planar mode's contact parameters in that mode)."""
    geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, **kwargs)
    if config.planar is not None:
        config.planar.contact.apply(geom)


def add_robot(spec: mujoco.MjSpec, geo: LimbGeometry, config: BuildConfig) -> None:
    """Add the torso (free joint; planar mode: the root joints) and the limbs of ``geo`` to ``spec`` (see
    :func:`build_spec` for names)."""
    start, end = geo.capsule_from, geo.capsule_to
    affinity = 1 if config.self_collision else 0
    common = dict(density=config.density, friction=list(config.friction), contype=1, conaffinity=affinity)
    torso = (_add_torso if config.planar is None else _add_planar_torso)(spec, geo, config, common)
    torso.add_site(name="imu", size=[0.01, 0, 0])
    bodies = []
    lo, hi = -np.deg2rad(config.joint_range_deg), np.deg2rad(config.joint_range_deg)
    for i, a in enumerate(geo.addresses):
        name = address_name(a)
        p = geo.parent[i]
        parent_body = torso if p < 0 else bodies[p]
        pos = geo.joint[i] if p < 0 else geo.joint[i] - geo.joint[p]
        if p < 0 and geo.torso is None and config.attach > config.torso_radius:
            _add_capsule(torso, config, name=f"strut_{name}", fromto=[0, 0, 0, *geo.joint[i]],
                         size=[geo.radius[i], 0, 0], rgba=[0.8, 0.6, 0.4, 1], **common)
        body = parent_body.add_body(name=f"limb_{name}", pos=pos)
        bodies.append(body)
        body.add_joint(
            name=f"joint_{name}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=geo.axis[i], range=[lo, hi],
            limited=mujoco.mjtLimited.mjLIMITED_TRUE, damping=config.damping, armature=config.armature,
            stiffness=config.stiffness, solimp_limit=[*config.solimplimit, 0.5, 2.0],
        )
        fromto = [*(start[i] - geo.joint[i]), *(end[i] - geo.joint[i])]
        _add_capsule(body, config, name=f"limb_geom_{name}", fromto=fromto, size=[geo.radius[i], 0, 0],
                     rgba=[0.3, 0.55, 0.8, 1], **common)
        body.add_site(
            name=f"touch_site_{name}", type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=fromto,
            size=[geo.radius[i] * 1.1, 0, 0], rgba=[0, 0, 0, 0],
        )
        spec.add_exclude(bodyname1=parent_body.name, bodyname2=body.name)
    for i, a in enumerate(geo.addresses):
        name = address_name(a)
        spec.add_actuator(
            name=f"motor_{name}", target=f"joint_{name}", trntype=mujoco.mjtTrn.mjTRN_JOINT,
            gear=[geo.gear[i], 0, 0, 0, 0, 0], ctrlrange=[-1.0, 1.0], ctrllimited=mujoco.mjtLimited.mjLIMITED_TRUE,
        )
    for a in geo.addresses:
        name = address_name(a)
        spec.add_sensor(
            name=f"touch_{name}", type=mujoco.mjtSensor.mjSENS_TOUCH, objtype=mujoco.mjtObj.mjOBJ_SITE,
            objname=f"touch_site_{name}",
        )
    add_torso_sensors(spec, "torso")


def add_torso_sensors(spec: mujoco.MjSpec, torso: str) -> None:
    """The torso's sensors: accelerometer, gyro and velocimeter on its site ``imu`` (``torso_accel``,
    ``torso_gyro``, ``torso_vel``) and the angular momentum of its subtree about the subtree's centre of mass
    (``torso_angmom``, the published rotation rule's input)."""
    for kind, sensor in (("accel", "mjSENS_ACCELEROMETER"), ("gyro", "mjSENS_GYRO"), ("vel", "mjSENS_VELOCIMETER")):
        spec.add_sensor(
            name=f"torso_{kind}", type=getattr(mujoco.mjtSensor, sensor), objtype=mujoco.mjtObj.mjOBJ_SITE,
            objname="imu",
        )
    spec.add_sensor(name="torso_angmom", type=mujoco.mjtSensor.mjSENS_SUBTREEANGMOM, objtype=mujoco.mjtObj.mjOBJ_BODY,
                    objname=torso)


def source_spec(source: MjcfSource, n_nodes: int, arena: Arena | None = None) -> mujoco.MjSpec:
    """The ``MjSpec`` of a prebuilt MJCF robot in an arena: the file as shipped (option, defaults, bodies, joints,
    gears) less its world geoms and lights (the arena brings its floor), with the actuators reordered to node order
    (``ctrl[i]`` drives node ``i``'s first hinge), a touch sensor ``touch_i`` per node on a capsule site over the
    node body's first geom, and the torso sensors of :func:`add_torso_sensors` on a site ``imu`` at the torso centre.

    Examples
    --------
    >>> from sard.mjcf_import import import_ant
    >>> m = source_spec(import_ant().config.source, 8).compile()
    >>> m.nu, m.opt.timestep, m.actuator(0).name
    (8, 0.01, 'motor_0')
    """
    if len(source.bodies) != n_nodes:
        raise ValueError(f"the MJCF source names {len(source.bodies)} node bodies, the design has {n_nodes} nodes")
    spec = mujoco.MjSpec.from_file(source.path)
    for el in [*spec.worldbody.geoms, *spec.worldbody.lights]:
        spec.delete(el)
    for tex in list(spec.textures):
        if tex.type == mujoco.mjtTexture.mjTEXTURE_SKYBOX:
            spec.delete(tex)
    bodies = spec.worldbody.find_all(mujoco.mjtObj.mjOBJ_BODY)  # compiled body ids 1, 2, ... in this order
    actuators = {a.target: a for a in spec.actuators}
    specs = []
    for i, b in enumerate(source.bodies):
        body = bodies[b - 1]
        joint = body.joints[0].name
        a = actuators.pop(joint)
        specs.append((joint, a.gear[0], list(a.ctrlrange), a.ctrllimited))
        geom = body.geoms[0]
        body.add_site(name=f"touch_site_{i}", type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=list(geom.fromto),
                      size=[geom.size[0] * 1.1, 0, 0], rgba=[0, 0, 0, 0])
        spec.add_sensor(name=f"touch_{i}", type=mujoco.mjtSensor.mjSENS_TOUCH, objtype=mujoco.mjtObj.mjOBJ_SITE,
                        objname=f"touch_site_{i}")
    if actuators:
        raise ValueError(f"the MJCF source has actuators on joints of no design node: {sorted(actuators)}")
    for a in list(spec.actuators):
        spec.delete(a)
    for i, (joint, gear, ctrlrange, limited) in enumerate(specs):
        spec.add_actuator(name=f"motor_{i}", target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT,
                          gear=[gear, 0, 0, 0, 0, 0], ctrlrange=ctrlrange, ctrllimited=limited)
    spec.body(source.torso).add_site(name="imu", size=[0.01, 0, 0])
    add_torso_sensors(spec, source.torso)
    (FlatArena() if arena is None else arena).add_to(spec)
    return spec
