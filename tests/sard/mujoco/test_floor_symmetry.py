"""Symmetric physics on the floor for every n: a symmetric design given equal controls on mirrored joints moves
exactly symmetrically under gravity and floor contact, for ``Dih_3``, ``Dih_4``, ``Dih_5`` and ``Dih_6`` in both
layouts. MuJoCo's pyramidal friction cone breaks this wherever the group does not map the pyramid's edges (the world
axes) onto themselves, so :func:`sard.robot_builder.friction_cone` picks the elliptic cone there and keeps the
published pyramid for n = 4 (whose runs stay bit for bit as they were)."""

from __future__ import annotations

import numpy as np
import pytest

import symdesign as sd

mujoco = pytest.importorskip("mujoco")

from sard import robots  # noqa: E402

GROUPS = [(n, layout) for n in (3, 4, 5, 6) for layout in ("plus", "cross")]


def _floor_motion(D: sd.DesignGraph, layout: str, controls: np.ndarray, cone: str = "auto"):
    """The limb positions ``(steps, N, 3)`` of ``D`` simulated on the floor (gravity, contacts, the default physics),
    its torso started above the origin; and the model's cone."""
    robot = robots.compile_design(D, config=robots.BuildConfig(layout=layout, cone=cone), cache=robots.ModelCache())
    m = robot.model
    d = mujoco.MjData(m)
    d.qpos[:2] = 0.0
    xs, contacts = [], 0
    for u in controls:
        d.ctrl[:] = u
        mujoco.mj_step(m, d, 4)
        xs.append(d.xpos[robot.limb_body].copy())
        contacts += d.ncon
    assert contacts > 0  # it landed: floor contact is part of the motion
    return np.array(xs), m.opt.cone


def _asymmetry(D: sd.DesignGraph, H: sd.Subgroup, x: np.ndarray) -> float:
    """Max over steps, limbs and ``g`` in ``H`` of ``|x(alpha_g(v)) - Q(g) x(v)|``."""
    index = {a: i for i, a in enumerate(D.nodes)}
    worst = 0.0
    for g in H.elements:
        image = np.array([index[(int(g.permutation[a[0]]), *a[1:])] for a in D.nodes])
        worst = max(worst, float(np.abs(x[:, image] - x @ g.matrix_nd(3).T).max()))
    return worst


@pytest.mark.parametrize("n,layout", GROUPS)
def test_symmetric_designs_move_symmetrically_on_the_floor(n, layout, random_design, symmetric_controls):
    G = sd.Dihedral(n, layout)
    expected = mujoco.mjtCone.mjCONE_PYRAMIDAL if n == 4 else mujoco.mjtCone.mjCONE_ELLIPTIC
    drift = []
    for k, H in enumerate(G.subgroups()):
        D = sd.symmetrize(random_design(n, seed=31 * n + k, max_nodes=2 * n), H)
        u = symmetric_controls(D, H, 100, +1.0, seed=k)
        x, cone = _floor_motion(D, layout, u)
        assert cone == expected
        assert _asymmetry(D, H, x) < 1e-7, (H.name, _asymmetry(D, H, x))
        if n != 4:  # the pyramid breaks it: the test can tell
            drift.append(_asymmetry(D, H, _floor_motion(D, layout, u, cone="pyramidal")[0]))
    assert n == 4 or max(drift) > 1e-2, drift


def test_the_paper_n_keeps_the_published_pyramid_bit_for_bit(quad_design, symmetric_controls):
    H = sd.Dihedral(4).subgroup("K_0")
    u = symmetric_controls(quad_design, H, 60, +1.0, seed=0)
    auto, cone = _floor_motion(quad_design, "plus", u)
    forced, _ = _floor_motion(quad_design, "plus", u, cone="pyramidal")
    assert cone == mujoco.mjtCone.mjCONE_PYRAMIDAL and np.array_equal(auto, forced)
    assert [robots.friction_cone(n, layout) for n in (1, 2, 3, 4, 5, 6, 8) for layout in ("plus", "cross")] == \
        ["pyramidal"] * 4 + ["elliptic"] * 2 + ["pyramidal"] * 2 + ["elliptic"] * 6
    with pytest.raises(ValueError, match="BuildConfig.cone must be 'auto', 'pyramidal' or 'elliptic'"):
        robots.BuildConfig(cone="cubic")
