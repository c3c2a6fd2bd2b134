"""What a built design gives out: its MJCF text (:func:`to_mjcf`) and the symmetry its compiled model actually has
(:func:`model_symmetric_elements`, read back from MuJoCo, not from the design).
"""

from __future__ import annotations

import os

import mujoco
import numpy as np

import symdesign as sd
from symdesign.io import write_text_atomic

from .arenas import Arena
from .robot_bounds import AttributeBounds
from .robot_builder import PLANAR_FRAME, BuildConfig, build_spec
from .robot_cache import RobotModel

__all__ = ["model_symmetric_elements", "to_mjcf"]


def to_mjcf(
    design: sd.DesignGraph,
    bounds: AttributeBounds | None = None,
    config: BuildConfig | None = None,
    arena: Arena | None = None,
    path: str | os.PathLike | None = None,
) -> str:
    """The design's model as MJCF XML text (written to ``path`` too if given); it loads with
    ``mujoco.MjModel.from_xml_string``.

    >>> import symdesign as sd
    >>> D = sd.DesignGraph(1, 3); D.set_node((0,), vectors=[1.0, 0.0, 0.0])
    >>> xml = to_mjcf(D); mujoco.MjModel.from_xml_string(xml).nu
    1
    """
    spec = build_spec(design, bounds, config, arena)
    spec.compile()
    xml = spec.to_xml()
    if path is not None:
        write_text_atomic(path, xml)
    return xml


def model_symmetric_elements(robot: RobotModel, atol: float = 1e-9) -> tuple[sd.GroupElement, ...]:
    """The elements ``g`` of ``Dih_n`` (the robot's layout) that map the *compiled model* onto itself at ``qpos0``.

    Read from the compiled model after ``mj_forward``, in the torso frame: ``g`` passes when for every limb ``v``
    the limb ``w = alpha_g(v)`` exists and its body position is ``Q x_v`` (``Q = blockdiag(M(g), 1)``), its body
    frame ``Q R_v Q^T``, its capsule centre ``Q c_v`` and axis ``+-Q a_v``, its hinge anchor ``Q p_v`` and axis
    ``det(Q) Q axis_v`` (the hinge rule), and its geom size, mass, gear, joint range and damping equal ``v``'s.
    In the planar mode ``Q = PLANAR_FRAME blockdiag(M(g), 1) PLANAR_FRAME^T`` and the hinge axis must be
    ``Q axis_v`` (every hinge turns about ``-e_y``: the image motion has the controls times ``det(Q)``).

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2, 3); D.set_attributes(vectors=[[0.6, 0.2, 0], [-0.6, -0.2, 0]])
    >>> from sard.robot_cache import compile_design
    >>> model_symmetric_elements(compile_design(D))
    (e, rho^1)
    """
    m = robot.model
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    t = robot.torso_body
    Rt, pt = d.xmat[t].reshape(3, 3), d.xpos[t]
    bodies = robot.limb_body
    geoms = np.array([m.body_geomadr[b] for b in bodies])
    joints = np.array([m.body_jntadr[b] for b in bodies])

    def local(x: np.ndarray) -> np.ndarray:
        return (x - pt) @ Rt

    xpos = local(d.xpos[bodies])
    xmat = np.einsum("ji,njk->nik", Rt, d.xmat[bodies].reshape(-1, 3, 3))
    gpos = local(d.geom_xpos[geoms])
    gaxis = np.einsum("ji,nj->ni", Rt, d.geom_xmat[geoms].reshape(-1, 3, 3)[:, :, 2])
    anchor = local(d.xanchor[joints])
    jaxis = d.xaxis[joints] @ Rt
    invariant = np.column_stack([
        m.geom_size[geoms], m.body_mass[bodies], m.actuator_gear[:, 0], m.jnt_range[joints], m.dof_damping[
            m.jnt_dofadr[joints]],
    ])
    group = sd.Dihedral(robot.n, robot.config.layout)
    index = {a: i for i, a in enumerate(robot.geometry.addresses)}
    out = []
    planar = robot.config.planar is not None
    for g, Q in zip(group.elements, group.matrices(3)):
        if planar:
            Q = PLANAR_FRAME @ Q @ PLANAR_FRAME.T
        sigma = g.permutation
        try:
            img = np.array([index[(sigma[a[0]], *a[1:])] for a in robot.geometry.addresses])
        except KeyError:
            continue
        det = 1.0 if planar else np.linalg.det(Q)
        ok = (
            np.allclose(xpos[img], xpos @ Q.T, atol=atol)
            and np.allclose(xmat[img], Q @ xmat @ Q.T, atol=atol)
            and np.allclose(gpos[img], gpos @ Q.T, atol=atol)
            and np.allclose(np.abs(np.sum(gaxis[img] * (gaxis @ Q.T), axis=1)), 1.0, atol=atol)
            and np.allclose(anchor[img], anchor @ Q.T, atol=atol)
            and np.allclose(jaxis[img], det * jaxis @ Q.T, atol=atol)
            and np.allclose(invariant[img], invariant, atol=atol)
        )
        if ok:
            out.append(g)
    return tuple(out)
