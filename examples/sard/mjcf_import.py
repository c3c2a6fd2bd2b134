"""Existing MJCF robots as designs: the importer of hinged capsule robots, and gymnasium's Ant (the paper's
"Handcrafted Robot").

The importer reads the compiled source at ``qpos0`` and writes a design in the builder's conventions
(:mod:`sard.robots`: normalised attributes, torso-frame offsets), with the bounds and build config that rebuild it
through the design builder, or (``shipped=True``) that simulate the source file's own mechanism
(:class:`sard.robots.MjcfSource`): the design then gives the graph structure and the observation's attribute
columns, the file the physics. The handcrafted-Ant baseline trains the shipped Ant.

What a design cannot express of gymnasium's Ant (so the rebuilt Ant is a different robot): the **vertical hip
axes** (the hinge rule gives every limb a horizontal axis perpendicular to it); the **ankle ranges** ``[30, 70]``
and ``[-70, -30]`` degrees, which are asymmetric and do not contain ``qpos0`` (a design's range is the symmetric
``+-joint_range_deg`` for every joint); the ankle axes ``(+-1, 1, 0) / sqrt 2``, which the hinge rule reproduces only
up to sign; the file's physics (density 5, so 0.91 kg; friction ``(1, 0.5, 0.5)``; geom margin 0.01; no joint
stiffness; the torso's free joint without damping). Expressed exactly: the torso sphere, the fixed struts
(``attach_radius``), limb lengths, radii, gears and the tree, so the design's stabilizer is the Ant's ``H_{1,0}``.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass

import mujoco
import numpy as np

import symdesign as sd

from .robots import AttributeBounds, BuildConfig, MjcfSource, limb_geometry

__all__ = ["ImportedRobot", "ant_xml_path", "import_ant", "import_mjcf_robot"]


@dataclass(frozen=True)
class ImportedRobot:
    """An existing robot as a design: the design (normalised attributes), and the bounds and build config that
    rebuild it (``attach_radius``, ``torso_radius`` and ``layout`` taken from the source, ``offset_z = "free"``),
    or, with ``config.source`` set, that simulate the source as shipped."""

    design: sd.DesignGraph
    bounds: AttributeBounds
    config: BuildConfig


def ant_xml_path() -> str:
    """The path of gymnasium's bundled ``ant.xml`` (the paper's "Handcrafted Robot")."""
    import gymnasium

    return os.path.join(os.path.dirname(gymnasium.__file__), "envs", "mujoco", "assets", "ant.xml")


def import_mjcf_robot(
    path: str | os.PathLike,
    torso: str = "torso",
    bounds: AttributeBounds | None = None,
    config: BuildConfig | None = None,
    atol: float = 1e-6,
    shipped: bool = False,
) -> ImportedRobot:
    """Turn an MJCF robot of hinged capsule limbs below a free torso into a design.

    Every body below ``torso`` with a hinge joint becomes a node; its parent is the nearest ancestor with a hinge
    (root slot if none). The offset is the vector from the hinge anchor to the farther end of the body's capsule,
    at ``qpos0`` in the torso frame; gear comes from the joint's motor (its first gear entry), radius from the
    capsule, ``ext_start`` from the capsule's part behind the anchor. Root slots are matched to the slot angles
    of the layout (``"plus"`` or ``"cross"``) that fits the anchors' angles (within ``atol``); fixed capsules between
    torso and root joints become the struts of ``attach_radius``. Joint axes and ranges of the source are not
    attributes: the rebuilt robot follows this module's hinge rule. Attributes are rounded to 12 decimals, which
    removes the forward kinematics' rounding noise (a symmetric source gives an exactly symmetric design).
    ``shipped=True`` sets ``config.source`` (:class:`sard.robots.MjcfSource`): environments then simulate the source
    file's mechanism as shipped, with this design naming its nodes.

    Raises
    ------
    ValueError
        The source has no such torso, a hinged body without a capsule, root joints at different distances, or root
        anchors at angles fitting neither layout, or attributes beyond ``bounds``.

    Examples
    --------
    >>> r = import_mjcf_robot(ant_xml_path())
    >>> r.design.nodes, r.config.layout
    (((0,), (1,), (2,), (3,), (0, 0), (1, 0), (2, 0), (3, 0)), 'cross')
    """
    bounds = AttributeBounds() if bounds is None else bounds
    base = BuildConfig() if config is None else config
    model = mujoco.MjModel.from_xml_path(os.fspath(path))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    try:
        t = model.body(torso).id
    except KeyError as err:
        raise ValueError(f"the robot in {path} has no body named {torso!r} (torso=...)") from err
    R, p0 = data.xmat[t].reshape(3, 3), data.xpos[t]
    hinge_of: dict[int, int] = {}
    for j in range(model.njnt):
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
            hinge_of.setdefault(int(model.jnt_bodyid[j]), j)
    motor_gear = {int(model.actuator_trnid[a, 0]): float(model.actuator_gear[a, 0]) for a in range(model.nu)}

    def hinged_ancestor(b: int) -> int:
        b = int(model.body_parentid[b])
        while b != t and b not in hinge_of:
            b = int(model.body_parentid[b])
        return b

    limbs = [b for b in sorted(hinge_of) if _descends(model, b, t)]
    rows = {}
    for b in limbs:
        caps = [g for g in _body_geoms(model, b) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE]
        if not caps:
            raise ValueError(f"body {model.body(b).name!r} has a hinge but no capsule geom")
        g = caps[0]
        anchor = R.T @ (data.xanchor[hinge_of[b]] - p0)
        axis = R.T @ data.geom_xmat[g].reshape(3, 3)[:, 2]
        centre = R.T @ (data.geom_xpos[g] - p0)
        ends = [centre + model.geom_size[g, 1] * axis, centre - model.geom_size[g, 1] * axis]
        far, near = sorted(ends, key=lambda e: -np.linalg.norm(e - anchor))
        rows[b] = dict(
            anchor=anchor,
            offset=far - anchor,
            radius=float(model.geom_size[g, 0]),
            ext=max(0.0, float(np.dot(anchor - near, (far - anchor) / np.linalg.norm(far - anchor)))),
            gear=motor_gear.get(hinge_of[b], float(np.mean(bounds.gear))),
        )
    roots = [b for b in limbs if hinged_ancestor(b) == t]
    radii = np.array([np.linalg.norm(rows[b]["anchor"][:2]) for b in roots])
    if not len(roots) or np.ptp(radii) > atol:
        raise ValueError(f"the root joints of {path} must all sit at one distance from the torso axis, got {radii}")
    n = len(roots)
    angles = {b: np.arctan2(rows[b]["anchor"][1], rows[b]["anchor"][0]) for b in roots}
    slot_of = layout = None
    for candidate in ("plus", "cross"):
        slots = sd.Dihedral(n, candidate).slot_angles()
        match = {b: int(np.argmin(np.abs(np.angle(np.exp(1j * (slots - a)))))) for b, a in angles.items()}
        err = max(abs(np.angle(np.exp(1j * (slots[match[b]] - a)))) for b, a in angles.items())
        if err <= atol and len(set(match.values())) == n:
            slot_of, layout = match, candidate
            break
    if slot_of is None:
        raise ValueError(f"the root joints of {path} sit at angles {sorted(angles.values())} fitting no slot layout")
    torso_geoms = [g for g in _body_geoms(model, t) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE]
    torso_radius = float(model.geom_size[torso_geoms[0], 0]) if torso_geoms else base.torso_radius
    design = sd.DesignGraph(n, scalar_dim=3, vector_dim=3)
    address = {b: (slot_of[b],) for b in roots}
    children: dict[int, list[int]] = {}
    for b in limbs:
        if b not in address:
            children.setdefault(hinged_ancestor(b), []).append(b)
    order = sorted(roots, key=lambda b: slot_of[b])
    while order:
        b = order.pop(0)
        r = rows[b]
        phys = [[r["gear"], r["radius"], r["ext"]]]
        design.set_node(address[b], scalars=np.round(bounds.scalars_from_physical(phys)[0], 12),
                        vectors=np.round(bounds.vectors_from_physical(r["offset"]), 12) + 0.0)
        for c in children.get(b, []):
            address[c] = design.add_child(address[b])
            order.append(c)
    config = dataclasses.replace(base, layout=layout, torso_radius=torso_radius, attach_radius=float(np.mean(radii)),
                                 offset_z="free")
    if shipped:
        body_of = {a: b for b, a in address.items()}
        source = MjcfSource(os.fspath(path), tuple(int(body_of[a]) for a in design.nodes), model.body(t).name)
        config = dataclasses.replace(config, source=source)
    limb_geometry(design, bounds, config)  # bounds check with named errors
    return ImportedRobot(design=design, bounds=bounds, config=config)


def _body_geoms(model: mujoco.MjModel, b: int) -> range:
    return range(model.body_geomadr[b], model.body_geomadr[b] + model.body_geomnum[b])


def _descends(model: mujoco.MjModel, b: int, ancestor: int) -> bool:
    while b > 0:
        b = int(model.body_parentid[b])
        if b == ancestor:
            return True
    return False


def import_ant(bounds: AttributeBounds | None = None, config: BuildConfig | None = None,
               shipped: bool = True) -> ImportedRobot:
    """Gymnasium's Ant as a design: 4 root slots in the cross layout, two limbs per leg (hip, ankle); by default
    ``shipped``, so environments simulate gymnasium's ``ant.xml`` as shipped (the handcrafted baseline);
    ``shipped=False`` rebuilds it through the design builder (module docstring: what that changes).

    Its geometry is fully symmetric, so its stabilizer is the whole ``Dih_4`` (``H_{1,0}``):

    >>> r = import_ant()
    >>> sd.stabilizer(r.design, layout=r.config.layout, atol=0.0).name, r.config.source.torso
    ('H_{1,0}', 'torso')
    """
    return import_mjcf_robot(ant_xml_path(), bounds=bounds, config=config, shipped=shipped)
