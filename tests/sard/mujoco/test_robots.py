"""The builder: compiled models of symmetric designs are symmetric; bounds, errors, cache, MJCF, Ant importer."""

from __future__ import annotations

import numpy as np
import pytest

import symdesign as sd

mujoco = pytest.importorskip("mujoco")
pytest.importorskip("gymnasium")

from sard import mjcf_import, robots  # noqa: E402

CASES = [(n, layout) for n in (3, 4) for layout in ("plus", "cross")]


@pytest.mark.parametrize("n,layout", CASES)
def test_symmetrised_designs_give_symmetric_models(n, layout, random_design):
    G = sd.Dihedral(n, layout)
    config = robots.BuildConfig(layout=layout)
    cache = robots.ModelCache()
    for seed, H in enumerate(G.subgroups()):
        D = sd.symmetrize(random_design(n, seed=100 * n + seed), H)
        robot = cache.get(D, config=config)
        found = set(robots.model_symmetric_elements(robot, atol=1e-8))
        assert set(H.elements) <= found, (H.name, found)
        # the model's symmetry is exactly the design's (nothing gained or lost in the build)
        assert found == set(sd.symmetric_elements(D, atol=1e-8, layout=layout)), H.name


@pytest.mark.parametrize("n,layout", CASES)
def test_asymmetric_design_is_reported_asymmetric(n, layout, random_design):
    D = random_design(n, seed=7, max_nodes=9)
    robot = robots.compile_design(D, config=robots.BuildConfig(layout=layout), cache=robots.ModelCache())
    assert robots.model_symmetric_elements(robot) == (sd.Dihedral(n, layout).identity,)
    assert sd.stabilizer(D, layout=layout).order == 1


def test_mirror_flips_hinge_axis_and_rotation_carries_it():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, 3)
    _ = D.add_child((0,))
    D.set_node((0,), vectors=[0.6, 0.3, -0.2])
    D.set_node((0, 0), vectors=[0.2, 0.5, -0.6])
    D = sd.symmetrize(D, G.whole)
    geo = robots.limb_geometry(D)
    i, j = D.index((0, 0)), D.index((1, 0))
    r, p = G.rotation(1).matrix_nd(3), G.reflection(2).matrix_nd(3)
    np.testing.assert_allclose(geo.axis[j], r @ geo.axis[i], atol=1e-12)
    k = D.index((G.reflection(2).permutation[0], 0))
    np.testing.assert_allclose(geo.axis[k], -(p @ geo.axis[i]), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(geo.axis, axis=1), 1.0)
    assert np.allclose(np.einsum("ij,ij->i", geo.axis, geo.offset), 0.0) and np.allclose(geo.axis[:, 2], 0.0)


def test_vertical_limb_swings_radially():
    D = sd.DesignGraph(2, 3)
    D.set_attributes(vectors=[[0.0, 0.0, -1.0], [0.0, 0.0, -1.0]])
    geo = robots.limb_geometry(D, config=robots.BuildConfig(offset_z="free"))
    np.testing.assert_allclose(geo.axis, [[0, 1, 0], [0, -1, 0]], atol=1e-12)


def test_attributes_map_to_bounds_and_model(quad_design):
    bounds = robots.AttributeBounds()
    D = quad_design.copy()
    s = D.scalars
    s[:, 0], s[:, 1], s[:, 2] = 1.0, -1.0, 0.0
    D.set_attributes(scalars=s)
    robot = robots.compile_design(D, cache=robots.ModelCache())
    m = robot.model
    np.testing.assert_allclose(m.actuator_gear[:, 0], bounds.gear[1])
    geoms = [m.geom(f"limb_geom_{robots.address_name(a)}").id for a in D.nodes]
    np.testing.assert_allclose(m.geom_size[geoms, 0], bounds.radius[0])
    # capsule half-length = (|offset| + ext_start) / 2, the offset's z from the published rule z = -|xy| / 2
    offset = robots.sard_offsets(bounds.vectors_to_physical(D.vectors))
    np.testing.assert_allclose(robot.geometry.offset, offset)
    length = np.linalg.norm(offset, axis=1) + np.mean(bounds.ext_start)
    np.testing.assert_allclose(m.geom_size[geoms, 1], length / 2)
    np.testing.assert_allclose(m.jnt_range[robot.qpos_adr - 6], np.deg2rad([-60.0, 60.0]) * np.ones((8, 1)))
    # the published template's physics
    assert (m.opt.timestep, m.opt.integrator) == (0.01, mujoco.mjtIntegrator.mjINT_RK4)
    np.testing.assert_allclose(m.jnt_stiffness[1:], 1.0)
    np.testing.assert_allclose(m.dof_damping[6:], 1.0)
    np.testing.assert_allclose(m.geom_friction[geoms], [[0.7, 0.1, 0.1]] * 8)
    torso = m.body("torso").id
    assert m.body_mass[torso] == pytest.approx(500.0 * 4 / 3 * np.pi * 0.25**3)
    # lowest point is `clearance` above the floor at qpos0
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    ends = d.geom_xpos[geoms][:, 2] - np.abs(d.geom_xmat[geoms].reshape(-1, 3, 3)[:, 2, 2]) * m.geom_size[geoms, 1]
    lowest = min(np.min(ends - m.geom_size[geoms, 0]), d.xpos[torso][2] - 0.25)  # here the torso is lowest
    assert lowest == pytest.approx(robots.BuildConfig().clearance)


def test_bad_inputs_raise_clear_errors(quad_design):
    empty = sd.DesignGraph(3, 3)
    for j in range(3):
        empty.remove((j,))
    with pytest.raises(ValueError, match="no limbs"):
        robots.limb_geometry(empty)
    with pytest.raises(ValueError, match="scalar_dim must be 3"):
        robots.limb_geometry(sd.DesignGraph(3, 1))
    with pytest.raises(TypeError, match="DesignGraph"):
        robots.compile_design("not a design")
    D = quad_design.copy()
    z = D.vectors
    z[5, 1] = 1.5
    D.set_attributes(vectors=z)
    with pytest.raises(ValueError, match=r"node \(1, 0\): vector attribute 'offset_y' = 1.5 is outside"):
        robots.compile_design(D, cache=robots.ModelCache())
    s = quad_design.scalars
    s[2, 0] = np.nan
    with pytest.raises(ValueError, match=r"node \(2,\): scalar attribute 'gear' is nan"):
        robots.limb_geometry(quad_design, scalars=s)
    with pytest.raises(ValueError, match="finite"):  # the design itself refuses NaN
        quad_design.copy().set_attributes(scalars=s)
    zero = quad_design.copy()
    zero.set_node((3,), vectors=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"node \(3,\).*shorter than"):
        robots.limb_geometry(zero, config=robots.BuildConfig(offset_z="free"))
    # the published z rule turns a limb without horizontal extent into a vertical stub (an equivariant choice)
    np.testing.assert_allclose(robots.limb_geometry(zero).offset[3], [0.0, 0.0, -1e-3])
    with pytest.raises(ValueError, match="layout"):
        robots.BuildConfig(layout="star")
    with pytest.raises(ValueError, match="symmetric about 0"):
        robots.AttributeBounds(offset=(-0.2, 0.5))


def test_cache_compiles_once_per_content(quad_design):
    cache = robots.ModelCache(maxsize=2)
    a = cache.get(quad_design)
    assert cache.get(quad_design.copy()) is a and (cache.hits, cache.misses) == (1, 1)
    other = quad_design.copy()
    other.set_node((0,), scalars=[0.5, 0.0, -1.0])
    assert cache.get(other) is not a and cache.misses == 2
    assert cache.get(quad_design, config=robots.BuildConfig(joint_range_deg=40.0)) is not a
    assert len(cache) == 2  # LRU bound
    cache.clear()
    assert len(cache) == 0 and cache.hits == 0


def test_mjcf_export_round_trips(tmp_path, quad_design):
    path = tmp_path / "robot.xml"
    xml = robots.to_mjcf(quad_design, path=path)
    m1 = robots.compile_design(quad_design, cache=robots.ModelCache()).model
    m2 = mujoco.MjModel.from_xml_path(str(path))
    assert xml == path.read_text()
    assert (m2.nbody, m2.nu, m2.nsensor) == (m1.nbody, m1.nu, m1.nsensor)
    for field in ("body_pos", "geom_size", "actuator_gear", "jnt_axis", "jnt_range", "body_mass"):
        np.testing.assert_allclose(getattr(m2, field), getattr(m1, field), atol=1e-5, err_msg=field)


def test_ant_import_symmetry_and_random_walk():
    ant = mjcf_import.import_ant()
    assert ant.config.layout == "cross" and ant.design.n == 4 and len(ant.design) == 8
    assert ant.config.attach == pytest.approx(0.2 * np.sqrt(2))
    offsets = ant.bounds.vectors_to_physical(ant.design.vectors)
    np.testing.assert_allclose(offsets[[0, 4]], [[0.2, 0.2, 0], [0.4, 0.4, 0]], atol=1e-12)
    np.testing.assert_allclose(ant.bounds.scalars_to_physical(ant.design.scalars)[0], [150.0, 0.08, 0.0], atol=1e-9)
    assert sd.stabilizer(ant.design, layout="cross", atol=0.0).name == "H_{1,0}"
    rebuilt = mjcf_import.import_ant(shipped=False)
    assert rebuilt.design.to_dict() == ant.design.to_dict() and rebuilt.config.source is None
    robot = robots.compile_design(rebuilt.design, rebuilt.bounds, rebuilt.config, cache=robots.ModelCache())
    assert len(robots.model_symmetric_elements(robot)) == 8
    m, d = robot.model, mujoco.MjData(robot.model)
    rng = np.random.default_rng(0)
    for _ in range(300):
        d.ctrl[:] = rng.uniform(-1, 1, m.nu)
        mujoco.mj_step(m, d, 4)
    assert np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))


def test_import_rejects_unknown_torso():
    with pytest.raises(ValueError, match="no body named 'body0'"):
        mjcf_import.import_mjcf_robot(mjcf_import.ant_xml_path(), torso="body0")
