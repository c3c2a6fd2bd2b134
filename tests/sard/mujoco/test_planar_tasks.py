"""Transform2Act's planar tasks (sard.planar) and the builder's planar mode: the published robots simulate as the
published MJCF does, the episode rules and terrain as published, the groups Dih_1 and Dih_2 act on the x-z plane
(mirror pi_0 on x), symmetric designs move symmetrically, and both methods train on all three tasks."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import symdesign as sd

mujoco = pytest.importorskip("mujoco")
pytest.importorskip("gymnasium")

from sard import arenas, robots, tasks  # noqa: E402
from sard.experiments import Grid, run_grid  # noqa: E402
from sard.report import write_report  # noqa: E402

PLANAR = ("Swimmer", "Locomotion2D", "GapCrosser")

# Transform2Act's assets/mujoco_envs/hopper.xml (commit 23c5f0a), robot and floor, rewritten from its global
# coordinates (which MuJoCo >= 2.3.4 rejects) to local ones; visuals dropped.
T2A_HOPPER = """<mujoco model="hopper">
  <compiler angle="degree" inertiafromgeom="true"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom conaffinity="1" condim="1" contype="1" margin="0.001" solimp=".8 .8 .01" solref=".02 1"/>
    <motor ctrllimited="true" ctrlrange="-.4 .4"/>
  </default>
  <option integrator="RK4" timestep="0.002"/>
  <worldbody>
    {floor}
    <body name="0" pos="0 0 1.25">
      <joint armature="0" axis="1 0 0" damping="0" limited="false" name="rootx" stiffness="0" type="slide"/>
      <joint armature="0" axis="0 0 1" damping="0" limited="false" name="rootz" ref="1.25" stiffness="0"
             type="slide"/>
      <joint armature="0" axis="0 1 0" damping="0" limited="false" name="0_joint" stiffness="0" type="hinge"/>
      <geom friction="0.9" fromto="0 0 0.2 0 0 -0.2" size="0.05" type="capsule"/>
      <body name="1" pos="0 0 -0.2">
        <joint axis="0 -1 0" name="1_joint" range="-360 360" type="hinge"/>
        <geom friction="2.0" fromto="0 0 0 0 0 -0.45" size="0.05" type="capsule"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor ctrllimited="true" ctrlrange="-1.0 1.0" gear="200" joint="1_joint" name="1_joint"/></actuator>
  {asset}
</mujoco>"""
HOPPER_FLOOR = '<geom conaffinity="1" condim="3" name="floor" size="200 200 .125" type="plane"/>'
# gap.xml: the same robot over two copies of the heightfield
GAP_FLOOR = ('<geom name="floor1" pos="17 0 -1.5" type="hfield" conaffinity="1" condim="3" hfield="floor"/>'
             '<geom name="floor2" pos="49 0 -1.5" type="hfield" conaffinity="1" condim="3" hfield="floor"/>')
GAP_ASSET = f'<asset><hfield name="floor" size="32 32 2 0.1" file="{arenas.GAP_TERRAIN}"/></asset>'
# swimmer.xml: collision="predefined" without pairs (no contacts) here contype = conaffinity = 0, no floor
T2A_SWIMMER = """<mujoco model="swimmer">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option density="4000" integrator="RK4" timestep="0.01" viscosity="0.1"/>
  <default><geom conaffinity="0" condim="1" contype="0" margin="0.001"/><joint armature="0.1"/></default>
  <worldbody>
    <body name="0" pos="0 0 0">
      <joint axis="1 0 0" name="slider1" type="slide"/>
      <joint axis="0 1 0" name="slider2" type="slide"/>
      <joint axis="0 0 1" name="0_joint" type="hinge"/>
      <geom density="1000" fromto="0 0 0 0 -1 0" size="0.08" type="capsule"/>
      <body name="1" pos="0 -1 0">
        <joint axis="0 0 1" limited="true" name="1_joint" range="-100 100" type="hinge"/>
        <geom density="1000" fromto="0 0 0 0 -1 0" size="0.08" type="capsule"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor ctrllimited="true" ctrlrange="-1 1" gear="150" joint="1_joint" name="1_joint"/></actuator>
</mujoco>"""


def _initial_robot(task: str) -> sd.DesignGraph:
    """Transform2Act's initial robot of ``task`` as a design: one limb below the root (hopper: 0.45 m, radius 0.05,
    gear 200; swimmer: 1 m, radius 0.08, gear 150), ``ext_start`` 0."""
    b = tasks.task_config(task, 1).bounds
    gear, radius, length = (150.0, 0.08, 1.0) if task == "Swimmer" else (200.0, 0.05, 0.45)
    D = sd.DesignGraph(1, 3, 3)
    D.set_attributes(scalars=b.scalars_from_physical([[gear, radius, 0.0]]), vectors=[[length / b.offset[1], 0, 0]])
    return D


def _rollout(model: mujoco.MjModel, controls: np.ndarray) -> np.ndarray:
    data = mujoco.MjData(model)
    out = []
    for u in controls:
        data.ctrl[:] = u
        mujoco.mj_step(model, data, 4)
        out.append(data.qpos.copy())
    return np.array(out)


@pytest.mark.parametrize("task,floor,asset", [("Locomotion2D", HOPPER_FLOOR, ""), ("GapCrosser", GAP_FLOOR, GAP_ASSET)],
                         ids=["hopper", "gap"])
def test_the_published_hopper_moves_as_the_published_mjcf(task, floor, asset):
    published = mujoco.MjModel.from_xml_string(T2A_HOPPER.format(floor=floor, asset=asset))
    ours = tasks.make_task(task, _initial_robot(task)).model
    np.testing.assert_array_equal(ours.body_mass, published.body_mass)
    np.testing.assert_array_equal(ours.qpos0, published.qpos0)
    controls = np.random.default_rng(0).uniform(-1, 1, (300, 1))
    np.testing.assert_allclose(_rollout(ours, controls), _rollout(published, controls), rtol=0, atol=1e-12)


def test_the_published_swimmer_moves_as_the_published_mjcf_turned_onto_xz():
    """Transform2Act's x-y swimmer, turned onto x-z: x and z (its y) and the limb angle agree, the root angle (about
    its z, here about y) changes sign."""
    published = mujoco.MjModel.from_xml_string(T2A_SWIMMER)
    env = tasks.make_task("Swimmer", _initial_robot("Swimmer"))
    np.testing.assert_allclose(env.model.body_mass, published.body_mass, rtol=1e-14)
    controls = np.random.default_rng(1).uniform(-1, 1, (300, 1))
    ours, theirs = _rollout(env.model, controls), _rollout(published, controls)
    np.testing.assert_allclose(ours * [1, 1, -1, 1], theirs, rtol=0, atol=1e-12)
    assert abs(theirs[-1, 0]) > 0.05  # it swims


def test_the_swimmer_medium_and_the_ordinary_floors():
    env = tasks.make_task("Swimmer", _initial_robot("Swimmer"))
    m = env.model
    assert (m.opt.density, m.opt.viscosity, m.opt.timestep) == (4000.0, 0.1, 0.01)
    assert m.opt.gravity.tolist() == [0.0, 0.0, 0.0] and env.dt == pytest.approx(0.04)
    assert not np.any(m.geom_contype & m.geom_conaffinity[:, None])  # nothing collides
    hop = tasks.make_task("Locomotion2D", _initial_robot("Locomotion2D")).model
    assert hop.opt.gravity[2] == pytest.approx(-9.81) and hop.opt.timestep == 0.002
    assert [hop.jnt(j).name for j in range(3)] == ["root_x", "root_z", "root_y"]
    assert hop.jnt_range[3].tolist() == pytest.approx([-2 * math.pi, 2 * math.pi])


def _run(env, action, steps):
    """``(steps taken, last info, rewards)`` until the episode ends or ``steps`` pass."""
    rewards = []
    for t in range(steps):
        _, r, terminated, truncated, info = env.step(np.full(env.action_space.shape, action, dtype=np.float32))
        rewards.append(r)
        if terminated or truncated:
            return t + 1, info, rewards, terminated
    return steps, info, rewards, False


@pytest.mark.parametrize("task", PLANAR)
def test_rewards_are_the_published_terms(task):
    env = tasks.make_task(task, _initial_robot(task), max_episode_steps=30)
    env.reset(seed=0)
    before = env.torso_position()
    _, reward, _, _, info = env.step(np.full(1, 0.7, dtype=np.float32))
    after = env.torso_position()
    terms = {k: v for k, v in info.items() if k.startswith("reward_")}
    assert reward == pytest.approx(sum(terms.values()), abs=1e-12)
    assert info["reward_forward"] == pytest.approx((after[0] - before[0]) / env.dt, abs=1e-12)
    assert info["reward_alive"] == {"Swimmer": 0.0, "Locomotion2D": 1.0, "GapCrosser": 0.1}[task]
    assert info["reward_ctrl"] == pytest.approx(-env.config.ctrl_cost * 0.49)
    assert env.dt == pytest.approx(0.04 if task == "Swimmer" else 0.008)


def test_the_swimmer_never_terminates_and_pays_alive_on_the_last_step():
    env = tasks.make_task("Swimmer", _initial_robot("Swimmer"), max_episode_steps=40)
    env.reset(seed=0)
    t, _, _, terminated = _run(env, 1.0, 100)
    assert (t, terminated) == (40, False)
    hop = tasks.make_task("Locomotion2D", _initial_robot("Locomotion2D"), max_episode_steps=5)
    hop.reset(seed=0)
    t, info, _, terminated = _run(hop, 0.0, 10)
    assert (t, terminated, info["reward_alive"]) == (5, False, 1.0)  # published: alive on every step


@pytest.mark.parametrize("task,low", [("Locomotion2D", 0.7), ("GapCrosser", 1.0)])
def test_height_and_pitch_end_the_episode(task, low):
    env = tasks.make_task(task, _initial_robot(task))
    q = env._torso_qpos
    for index, value, rule in ((q + 2, math.radians(21), "pitch"), (q + 1, low - 0.01, "low"), (q + 1, 2.05, "high")):
        env.reset(seed=0)
        env.data.qpos[index] = value
        env.data.qvel[:] = 0.0
        mujoco.mj_forward(env.model, env.data)
        _, reward, terminated, _, info = env.step(np.zeros(1, dtype=np.float32))
        assert terminated and not info["healthy"], rule
        assert info["reward_alive"] == env.config.alive_bonus  # published: paid on the terminal step too
    env.reset(seed=0)
    t, info, _, terminated = _run(env, 0.0, 3)
    assert not terminated and info["healthy"] and 1.2 < info["height"] < 1.3


def test_the_gap_terrain_and_the_published_reset():
    env = tasks.make_task("GapCrosser", _initial_robot("GapCrosser"))
    m, d = env.model, env.data
    hid = m.hfield("gap").id
    assert (int(m.hfield_ncol[hid]), m.hfield_size[hid].tolist()) == (496, [32.0, 32.0, 2.0, 0.1])
    heights = m.hfield_data[m.hfield_adr[hid]:][: m.hfield_ncol[hid]] * 2.0 - 1.5
    x = 17.0 - 32.0 + 64.0 * np.arange(496) / 495
    assert heights[np.argmin(np.abs(x))] == 0.5 and heights[np.argmin(np.abs(x - 1.4))] == -1.5
    top = x[heights == 0.5]
    starts = top[1:][np.diff(top) > 0.5]  # platform starts: every 3.21 m
    assert np.diff(starts).mean() == pytest.approx(3.215, abs=0.01)
    env.reset(seed=0)
    assert env.observation_space["global"].shape == (17,)
    obs, *_ = env.step(np.zeros(1, dtype=np.float32))
    u = d.qpos[0] / 3.2
    assert obs["global"][-1] == pytest.approx(u - math.trunc(u), abs=1e-6)
    # a leg reaching below the platform: the reset raises the robot in 0.05 m steps until nothing touches the ground
    D = _initial_robot("GapCrosser")
    _ = D.add_child((0,))
    D.set_node((0, 0), scalars=D.scalars[0], vectors=[1.0, 0.0, 0.0])
    deep = tasks.make_task("GapCrosser", D)
    deep.reset(seed=0)
    lifted = deep.data.qpos[1] - 1.25
    assert lifted > 0.25 and deep.data.ncon == 0
    assert round(lifted / 0.05) == pytest.approx(lifted / 0.05, abs=0.11)  # whole steps plus the +-0.005 noise


def test_the_groups_act_on_the_xz_plane_with_the_mirror_on_x(random_design):
    """Dih_1's pi_0 flips world x; a K_0-symmetric design of n = 1 is a vertical pole (every node is fixed by
    pi_0). Dih_2: pi_0 flips x, pi_1 flips z and swaps the slots above and below, rho is the half-turn."""
    P = robots.PLANAR_FRAME
    (_, mirror), = [(g, P @ g.matrix_nd(3) @ P.T) for g in sd.Dihedral(1).elements if g.s]
    np.testing.assert_array_equal(mirror, np.diag([-1.0, 1.0, 1.0]))
    world = {str(g): P @ g.matrix_nd(3) @ P.T for g in sd.Dihedral(2).elements}
    np.testing.assert_array_equal(world["pi_0"], np.diag([-1.0, 1.0, 1.0]))
    np.testing.assert_array_equal(world["pi_1"], np.diag([1.0, 1.0, -1.0]))
    np.testing.assert_array_equal(world["rho^1"], np.diag([-1.0, 1.0, -1.0]))
    cfg = tasks.task_config("Locomotion2D", 1).build
    pole = sd.symmetrize(random_design(1, seed=3, max_nodes=4), sd.Dihedral(1).subgroup("K_0"))
    geo = robots.limb_geometry(pole, config=cfg)
    np.testing.assert_allclose(geo.offset[:, 0], 0.0, atol=1e-12)
    np.testing.assert_allclose(geo.joint[:, 0], 0.0, atol=1e-12)
    assert geo.joint[0, 2] == pytest.approx(-0.2) and (geo.axis == [0, -1, 0]).all()
    two = tasks.task_config("Locomotion2D", 2).build
    assert robots.limb_geometry(sd.DesignGraph(2, 3, 3), config=two).joint[:, 2].tolist() == [-0.2, 0.2]


@pytest.mark.parametrize("n", [1, 2])
def test_symmetric_designs_build_symmetric_models(n, random_design):
    cfg = tasks.task_config("Locomotion2D", n)
    for k, H in enumerate(sd.Dihedral(n).subgroups()):
        D = sd.symmetrize(random_design(n, seed=7 * n + k, max_nodes=3 * n), H)
        robot = robots.compile_design(D, cfg.bounds, cfg.build, cache=robots.ModelCache())
        assert set(H.elements) <= set(robots.model_symmetric_elements(robot, atol=1e-8)), H.name


def _deviation(D: sd.DesignGraph, H: sd.Subgroup, controls: np.ndarray) -> float:
    """Max over steps, limbs and ``g`` in ``H`` of ``|x(alpha_g v) - Q(g) x(v)|`` (world, about the root's start),
    swimming in the Swimmer's fluid (drag, no gravity, no contacts)."""
    cfg = tasks.task_config("Swimmer", D.n)
    robot = robots.compile_design(D, cfg.bounds, cfg.build, arenas.Fluid(), cache=robots.ModelCache())
    m = robot.model
    d = mujoco.MjData(m)
    index = {a: i for i, a in enumerate(D.nodes)}
    P = robots.PLANAR_FRAME
    maps = [(np.array([index[(int(g.permutation[a[0]]), *a[1:])] for a in D.nodes]), P @ g.matrix_nd(3) @ P.T)
            for g in H.elements]
    worst = 0.0
    for u in controls:
        d.ctrl[:] = u
        mujoco.mj_step(m, d, 4)
        x = d.xpos[robot.limb_body] - robot.model.body_pos[robot.torso_body]
        for img, Q in maps:
            worst = max(worst, float(np.abs(x[img] - x @ Q.T).max()))
    return worst


def test_symmetric_motions_take_negated_controls_on_mirrored_joints(random_design, symmetric_controls):
    """Every hinge turns about -e_y, so a mirror's image of a motion has negated joint angles: under K_1 of Dih_2
    (the z mirror, swapping the slots) negated controls keep a symmetric design's motion symmetric to 1e-9 m and
    equal controls break it; under the half-turn H_1 equal controls keep it."""
    G = sd.Dihedral(2)
    D = sd.symmetrize(random_design(2, seed=5, max_nodes=6), G.subgroup("K_1"))
    assert _deviation(D, G.subgroup("K_1"), symmetric_controls(D, G.subgroup("K_1"), 100, -1.0, 0)) < 1e-9
    assert _deviation(D, G.subgroup("K_1"), symmetric_controls(D, G.subgroup("K_1"), 100, +1.0, 0)) > 1e-3
    R = sd.symmetrize(random_design(2, seed=6, max_nodes=6), G.subgroup("H_1"))
    assert _deviation(R, G.subgroup("H_1"), symmetric_controls(R, G.subgroup("H_1"), 100, +1.0, 1)) < 1e-9


def test_both_methods_train_on_the_three_tasks(tmp_path: Path):
    """A tiny grid through the runner (sard.experiments): SARD and Transform2Act-like on the three tasks, Dih_2."""
    config = {"n": 2, "timesteps": 120, "batch_size": 120, "minibatch_size": 60, "num_envs": 2, "max_episode_steps": 20,
              "epochs": 1, "gnn": [8], "jsmlp": [8], "workers": 1, "threads": 1, "max_depth": 2, "max_children": 2}
    grid = Grid(("sard", "transform2act"), PLANAR, (0,), tmp_path / "runs", config=config)
    assert [r["action"] for r in run_grid(grid, progress=False)] == ["trained"] * 6
    for spec in grid.runs():
        records = [json.loads(line) for line in (spec.out / "metrics.jsonl").read_text().splitlines()]
        assert records[-1]["total_steps"] >= 120 and all(r["designs_symmetric"] for r in records)
        assert all(math.isfinite(r["mean_return"]) for r in records)
        if spec.method == "transform2act":
            assert {r["point"] for r in records} == {"H_2"}  # the trivial group of Dih_2
        xml = (spec.out / "best_design.xml").read_text()
        assert 'name="root_z"' in xml and "<freejoint" not in xml  # the planar robot
    table = (write_report([grid.out], grid.out / "report", render=False).parent / "table.md").read_text()
    assert all(task in table for task in PLANAR)


def test_configuration_of_the_planar_mode_is_checked():
    with pytest.raises(ValueError, match="joint_range_deg must be in \\(0, 360\\]"):
        robots.BuildConfig(planar=robots.PlanarConfig(), joint_range_deg=400.0)
    with pytest.raises(ValueError, match="joint_range_deg must be in \\(0, 180\\]"):
        robots.BuildConfig(joint_range_deg=360.0)
    with pytest.raises(ValueError, match="attach_radius must be > 0"):
        robots.BuildConfig(planar=robots.PlanarConfig(), attach_radius=0.0)
    with pytest.raises(ValueError, match="PlanarConfig.torso_back"):
        robots.PlanarConfig(torso_back=-0.1)
    with pytest.raises(ValueError, match="unknown task"):
        tasks.task_config("Hopper", 1)
