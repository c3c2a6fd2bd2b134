"""Designs to MuJoCo robots: attribute bounds, the ``DesignGraph -> MjSpec -> MjModel`` builder, MJCF export and a
content-keyed compile cache (the importer of existing MJCF robots is :mod:`sard.mjcf_import`, the worlds
:mod:`sard.arenas`).

Conventions
-----------
**Attributes.** A design for this builder has ``scalar_dim == 3`` and ``vector_dim`` 3 (or 2: then the vertical
offset is 0). Every attribute is *normalised* to ``[-1, 1]`` and mapped linearly onto the physical range of
:class:`AttributeBounds` (``-1`` is the lower bound, ``1`` the upper). The scalar order is
``scalars = (gear, radius, ext_start)`` (:data:`SCALAR_NAMES`); the vector is the limb offset ``(x, y, z)``.
A value outside ``[-1, 1]`` (beyond a ``1e-9`` slack for rounding) or a NaN raises a :class:`ValueError` naming the
node and the attribute: nothing is clipped silently. The offset bound is a per-axis box, symmetric about zero, so
the linear map commutes with every ``M(g)``; rotations by angles other than multiples of 90 degrees can carry a
vector out of the box, so a design whose horizontal offsets lie in the unit disc stays in bounds under every group
element.

**Vector frame.** Every offset is expressed in the *torso frame* (x, y horizontal, z up), for root-slot limbs and
deeper limbs alike. Root-slot limb ``j`` has its joint on the torso at ``attach_radius * u_j``, ``u_j`` the unit
vector at the slot angle (layout ``"plus"``: ``2 pi j / n``; ``"cross"``: ``pi / n + 2 pi j / n``); a deeper
limb's joint sits at the end of its parent's offset. Hence the group acts on a design as a rigid motion of the
whole robot about the torso's vertical axis: ``M(g)`` maps joint positions, offsets and limb geometry of node
``v`` onto those of ``alpha_g(v)``, and symmetric designs give symmetric models. Every limb body frame is parallel
to the torso frame at ``qpos0``.

**Limb.** A capsule from ``joint - ext_start * d`` to ``joint + offset`` (``d`` the unit offset direction), with the
node's radius; a hinge at the joint; a motor with the node's gear (``ctrlrange [-1, 1]``); a touch sensor on a
capsule site slightly larger than the limb.

**Vertical offset.** With ``BuildConfig.offset_z = "sard"`` (the default, the published code's rule in
Transform2Act/SARD ``xml_robot.py::Body.set_params``) the design's z component is ignored and every limb slopes down
at ``atan(1/2)``: ``z = -|h| / 2``, ``h`` the horizontal part of the offset; a limb whose ``|h|`` is below
``min_limb_length`` becomes the vertical stub ``(0, 0, -min_limb_length)`` (the published code picks
``x = 0.001``, a direction that no rotation fixes; the stub keeps the rule equivariant). The rule depends on ``|h|``
only, so it commutes with every ``M(g)``. ``offset_z = "free"`` keeps the z attribute (the more general space).

**Hinge rule.** ``axis = normalize(cross(e_z, h))`` with ``h`` the horizontal part of the offset, or, for a vertical
limb, the horizontal part of the joint position (so a vertical leg swings radially), or ``e_x`` if both vanish
(a vertical limb on the torso's axis, the one case that is not equivariant). For an orthogonal ``Q = blockdiag(M,
1)``, ``cross(e_z, Q h) = det(Q) Q cross(e_z, h)``: a rotation carries the axis onto ``Q a``, a mirror onto
``-Q a``. A hinge axis is a pseudo-vector, and ``det(Q) Q a`` is exactly how a pseudo-vector transforms, so the
mirrored limb's hinge is the mirror image of the original's: **the mirror image of a motion has the same joint
angles and the same controls on mirrored joints** (simulated in the air by
``tests/sard/mujoco/test_paper_physics.py::test_mirrored_joints_take_equal_controls``: equal controls keep a
symmetric design's motion symmetric to 1e-9 m; negated controls break it, by more than the 1 mm the test asserts:
1.6 cm to 0.9 m over its cases).

**Physics.** :class:`BuildConfig`'s defaults are the published SARD template's (density 500, timestep 0.01 s with
RK4, joint range +-60 degrees, damping, armature and stiffness 1, ``solimplimit (0, 0.99, 0.01)``, friction
``(0.7, 0.1, 0.1)``, MuJoCo's pyramidal friction cone), except that the cone is elliptic where ``Dih_n`` does not
map the pyramid's edges onto themselves (n = 3, 5, 6, ...: :func:`~sard.robot_builder.friction_cone`), so floor
contact keeps the design's symmetry; ``docs/mujoco.md`` lists each with its source file.

**Contacts.** Limbs touch the terrain and objects but not each other (``contype=1, conaffinity=0`` as in the Ant);
parent-child pairs are also excluded explicitly, so :attr:`BuildConfig.self_collision` can switch the rest on.

**Planar mode.** A :class:`BuildConfig` with ``planar`` set (:class:`PlanarConfig`) builds Transform2Act's planar
robots (``design_opt/envs/{swimmer,hopper,gap}.py``): the robot moves in the world's x-z plane. The group's plane
``(a1, a2)`` is laid onto it with ``a1`` pointing *down* and ``a2`` along ``+x`` (:data:`PLANAR_FRAME`), so
``Dih_1``'s mirror ``pi_0`` flips x only, the single root slot of ``n = 1`` hangs below the torso (Transform2Act's
initial robot), and for ``n = 2`` (``"plus"`` layout) slot 1 sits above it: ``Dih_2``'s ``pi_0`` flips x,
``pi_1`` flips z (and swaps the slots), ``rho`` is the half-turn. The design's third vector component is ignored.
The torso is a capsule along slot 0's axis (``n = 1``: from ``torso_back`` behind the root hinge to the slot joint;
``n = 2``: between the two slot joints; ``n >= 3``: a sphere with struts, as in 3-D) on three root joints at its
body origin, slide x, slide z and hinge y (the published ``rootx``, ``rootz``, ``0_joint``: ``qpos[0:3]`` are x,
height and pitch). Every hinge turns about ``-e_y`` (as published), so a symmetry's image of a motion has the
controls multiplied by ``det M(g)``: equal controls under rotations, negated controls on mirrored joints. A limb
shorter than ``min_limb_length`` becomes a stub of that length along its root slot's direction (equivariant; the
published code adds ``1e-8`` to x).

**Prebuilt robots.** A :class:`BuildConfig` with a ``source`` (:class:`MjcfSource`) simulates that MJCF file's
mechanism as shipped (its own option, joints, ranges, gears, masses) in the task's arena; the design then only
names the nodes (graph structure and observation rows); see :func:`sard.mjcf_import.import_ant`.

The code is four modules, one per job, whose public names this module re-exports: :mod:`sard.robot_bounds` (the
attributes' physical ranges), :mod:`sard.robot_builder` (the build settings, the limb geometry and the ``MjSpec``),
:mod:`sard.robot_cache` (compiling, the content-keyed cache, :class:`RobotModel`) and :mod:`sard.robot_export`
(MJCF text and the compiled model's symmetry check).
"""

from __future__ import annotations

from .arenas import GeomContact
from .robot_bounds import SCALAR_NAMES, AttributeBounds
from .robot_builder import (
    PLANAR_FRAME,
    BuildConfig,
    LimbGeometry,
    MjcfSource,
    PlanarConfig,
    add_robot,
    add_torso_sensors,
    address_name,
    build_spec,
    friction_cone,
    limb_geometry,
    planar_torso,
    sard_offsets,
    source_spec,
)
from .robot_cache import ModelCache, RobotModel, compile_design, default_cache, design_digest
from .robot_export import model_symmetric_elements, to_mjcf

__all__ = [
    "SCALAR_NAMES",
    "PLANAR_FRAME",
    "AttributeBounds",
    "BuildConfig",
    "GeomContact",
    "LimbGeometry",
    "MjcfSource",
    "ModelCache",
    "PlanarConfig",
    "RobotModel",
    "add_robot",
    "add_torso_sensors",
    "address_name",
    "build_spec",
    "compile_design",
    "friction_cone",
    "default_cache",
    "design_digest",
    "limb_geometry",
    "model_symmetric_elements",
    "planar_torso",
    "sard_offsets",
    "source_spec",
    "to_mjcf",
]
