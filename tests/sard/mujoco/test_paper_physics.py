"""The paper's physics and episode rules in simulation: mirrored controls, termination of flipped robots, standing
robots, random-action bounds, the shipped Ant."""

from __future__ import annotations

import copy

import numpy as np
import pytest

import symdesign as sd

mujoco = pytest.importorskip("mujoco")
pytest.importorskip("gymnasium")

from sard import env as sard_env  # noqa: E402
from sard import mjcf_import, robots, tasks  # noqa: E402

GROUPS = [(n, layout) for n in (3, 4, 6) for layout in ("plus", "cross")]


def _image(address: tuple[int, ...], sigma: np.ndarray) -> tuple[int, ...]:
    return (int(sigma[address[0]]), *address[1:])


def _deviation(D, H, layout, controls) -> float:
    """Max over steps, limbs and ``g`` in ``H`` of ``|x(alpha_g(v)) - Q(g) x(v)|`` (world, torso from the origin),
    simulated in the air (no gravity, no contacts) at the default physics."""
    robot = robots.compile_design(D, config=robots.BuildConfig(layout=layout), cache=robots.ModelCache())
    m = copy.copy(robot.model)
    m.opt.gravity[:] = 0.0
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    d = mujoco.MjData(m)
    d.qpos[:3] = 0.0
    index = {a: i for i, a in enumerate(D.nodes)}
    maps = [(np.array([index[_image(a, g.permutation)] for a in D.nodes]), g.matrix_nd(3)) for g in H.elements]
    worst = 0.0
    for u in controls:
        d.ctrl[:] = u
        mujoco.mj_step(m, d, 4)
        x = d.xpos[robot.limb_body]
        for img, Q in maps:
            worst = max(worst, float(np.abs(x[img] - x @ Q.T).max()))
    return worst


@pytest.mark.parametrize("n,layout", GROUPS)
def test_mirrored_joints_take_equal_controls(n, layout, random_design, symmetric_controls):
    """The documented rule: a symmetric motion has equal controls on mirrored joints (the builder gives the mirrored
    hinge the axis ``-M a``, a pseudo-vector's image). Negated controls on mirrored joints break the symmetry."""
    G = sd.Dihedral(n, layout)
    broken = 0
    for k, H in enumerate(G.subgroups()):
        D = sd.symmetrize(random_design(n, seed=31 * n + k, max_nodes=2 * n), H)
        same = _deviation(D, H, layout, symmetric_controls(D, H, 100, +1.0, seed=k))
        assert same < 1e-9, (H.name, same)
        if any(g.s for g in H.elements):
            negated = symmetric_controls(D, H, 100, -1.0, seed=k)
            if np.abs(negated).max() > 0.05:  # all-zero when every node lies on a mirror of H
                dev = _deviation(D, H, layout, negated)
                assert dev > 1e-3, (H.name, dev)
                broken += 1
    assert broken >= 2


def _flip(env) -> None:
    """Turn the robot upside down, torso 1 cm above the floor."""
    q = env._torso_qpos
    env.data.qpos[q + 3 : q + 7] = [0.0, 1.0, 0.0, 0.0]
    env.data.qpos[q + 2] = env.model.geom_size[env.robot.torso_geom, 0] + 0.01
    env.data.qvel[:] = 0.0
    mujoco.mj_forward(env.model, env.data)


def _steps_to_end(env, steps: int, action=None) -> tuple[int, dict]:
    a = np.zeros(env.action_space.shape) if action is None else action
    for t in range(steps):
        _, _, terminated, truncated, info = env.step(a)
        if terminated or truncated:
            return t + 1, info
    return steps, info


def test_upside_down_robots_terminate_at_once(random_design):
    ant = mjcf_import.import_ant()
    envs = [tasks.LocomotionFlatEnv(random_design(4, seed=s)) for s in range(20)]
    envs.append(tasks.LocomotionFlatEnv(ant.design, config=sard_env.TaskConfig(bounds=ant.bounds, build=ant.config)))
    for k, env in enumerate(envs):
        env.reset(seed=k)
        _flip(env)
        t, info = _steps_to_end(env, 5)
        assert t < 5 and info["torso_contact"], (k, t)


def _four_legs() -> sd.DesignGraph:
    """Four legs of three limbs each along the slot direction (the published z rule slopes them down)."""
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, 3, 3)
    for j in range(4):
        D.add_child(D.add_child((j,)))
    vec = {}
    for j, M in enumerate(G.matrices(3)[:4]):
        for depth, x in enumerate((0.3, 1.0, 1.0)):
            vec[(j,) + (0,) * depth] = M @ [x, 0.0, 0.0]
    D.set_attributes(scalars=np.tile([0.0, 0.5, -1.0], (12, 1)), vectors=np.array([vec[a] for a in D.nodes]))
    return D


def test_standing_robots_last_a_whole_episode_at_zero_control():
    ant = mjcf_import.import_ant()
    for design, config in ((ant.design, sard_env.TaskConfig(bounds=ant.bounds, build=ant.config)),
                           (_four_legs(), sard_env.TaskConfig())):
        env = tasks.LocomotionFlatEnv(design, config=config)
        env.reset(seed=0)
        t, info = _steps_to_end(env, 1000)
        assert t == 1000 and not any(info[k] for k in ("fallen", "torso_contact", "rotation", "outside")), t


def test_random_actions_do_not_launch_robots(random_design):
    heights, speeds = [], []
    for s in range(50):
        env = tasks.LocomotionFlatEnv(random_design(4, seed=1000 + s))
        env.reset(seed=s)
        rng = np.random.default_rng(s)
        for _ in range(60):
            env.advance(rng.uniform(-1, 1, env.action_space.shape))  # ignoring terminations: the physics only
            heights.append(env.torso_position()[2])
            speeds.append(np.linalg.norm(env.data.qvel[:3]))
    msg = f"max torso height {max(heights):.3f} m, max torso speed {max(speeds):.2f} m/s over 50 designs"
    assert max(heights) < 2.0 and max(speeds) < 10.0, msg


def test_shipped_ant_is_gymnasiums_mechanism():
    ant = mjcf_import.import_ant()
    m = robots.compile_design(ant.design, ant.bounds, ant.config, cache=robots.ModelCache()).model
    ref = mujoco.MjModel.from_xml_path(mjcf_import.ant_xml_path())
    for j in range(1, ref.njnt):
        name = ref.joint(j).name
        np.testing.assert_array_equal(m.joint(name).axis, ref.joint(j).axis, err_msg=name)
        np.testing.assert_array_equal(m.joint(name).range, ref.joint(j).range, err_msg=name)
    gears = {ref.joint(ref.actuator_trnid[a, 0]).name: ref.actuator_gear[a] for a in range(ref.nu)}
    assert m.nu == ref.nu == 8
    for a in range(m.nu):
        np.testing.assert_array_equal(m.actuator_gear[a], gears[m.joint(m.actuator_trnid[a, 0]).name])
    np.testing.assert_array_equal(m.body_mass[1 : ref.nbody], ref.body_mass[1:])
    assert (m.opt.timestep, m.opt.integrator) == (ref.opt.timestep, ref.opt.integrator)
    hips = [m.joint(f"hip_{i}").id for i in range(1, 5)]
    np.testing.assert_array_equal(m.jnt_axis[hips], [[0, 0, 1]] * 4)  # vertical hips, as shipped
    # node i drives the hinge of the design's node i (hips first, then ankles, in slot order)
    robot = robots.compile_design(ant.design, ant.bounds, ant.config)
    np.testing.assert_array_equal(m.actuator_trnid[:, 0], m.body_jntadr[robot.limb_body])
