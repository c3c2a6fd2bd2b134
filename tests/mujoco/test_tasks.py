"""The six task environments: gymnasium's checker, seeding, rewards against their formulas, terrain, bad input."""

from __future__ import annotations

import numpy as np
import pytest

import symdesign as sd

mujoco = pytest.importorskip("mujoco")
gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from sard import env as sard_env  # noqa: E402
from sard import mjcf_import, observations, render, robots, tasks  # noqa: E402

NAMES = sorted(tasks.TASKS)


@pytest.mark.parametrize("name", NAMES)
def test_check_env(name, quad_design):
    env = gymnasium.make(f"symdesign/{name}-v0", design=quad_design, max_episode_steps=10)
    check_env(env.unwrapped, skip_render_check=not render.gl_status()[0])
    env.close()


@pytest.mark.parametrize("name", NAMES)
def test_seeded_resets_reproduce(name, quad_design):
    a = tasks.make_task(name, quad_design, max_episode_steps=20)
    b = tasks.make_task(name, quad_design, max_episode_steps=20)
    actions = np.random.default_rng(0).uniform(-1, 1, (5, len(quad_design))).astype(np.float32)
    runs = []
    for env in (a, b, a):
        obs, _ = env.reset(seed=11)
        trace = [obs["global"], obs["nodes"].ravel()]
        for act in actions:
            obs, r, *_ = env.step(act)
            trace += [obs["global"], obs["nodes"].ravel(), [r]]
        runs.append(np.concatenate([np.ravel(t) for t in trace]))
    np.testing.assert_array_equal(runs[0], runs[1])
    np.testing.assert_array_equal(runs[0], runs[2])
    other, _ = a.reset(seed=12)
    assert not np.array_equal(other["nodes"], a.reset(seed=11)[0]["nodes"])  # the reset noise follows the seed


def _pushed(env, velocity, action):
    """One step with the torso's linear velocity set to ``velocity``: (reward, info, qpos before, qpos after)."""
    env.data.qvel[:3] = velocity
    before = env.data.qpos[:3].copy()
    _, reward, terminated, truncated, info = env.step(action)
    return reward, info, before, env.data.qpos[:3].copy()


def _action(env, value=0.5):
    return np.full(env.action_space.shape, value, dtype=np.float32)


def test_locomotion_rewards_forward_velocity(quad_design):
    for cls in (tasks.LocomotionFlatEnv, tasks.LocomotionVariableEnv):
        env = cls(quad_design, max_episode_steps=50)
        env.reset(seed=0)
        a = _action(env)
        reward, info, x0, x1 = _pushed(env, [2.0, 0.0, 0.0], a)
        assert x1[0] - x0[0] > 0.01
        expected = (x1[0] - x0[0]) / env.dt - 1e-3 * float(a.astype(np.float64) @ a)
        assert reward == pytest.approx(expected, rel=1e-9)
        assert info["reward_ctrl"] == pytest.approx(-1e-3 * 0.25 * len(quad_design))


def test_escape_bowl_reward_and_escape(quad_design):
    env = tasks.EscapeBowlEnv(quad_design, max_episode_steps=50)
    env.reset(seed=0)
    a = _action(env, 0.0)
    reward, info, p0, p1 = _pushed(env, [1.5, 1.0, 0.0], a)
    assert reward == pytest.approx(np.hypot(*p1[:2]) - np.hypot(*p0[:2]), rel=1e-9)
    assert reward > 0
    env.data.qpos[:2] = [env.params.radius + 0.5, 0.0]
    env.data.qpos[2] = env.robot.init_height + env.ground_height(env.params.radius + 0.5, 0.0)
    _, _, terminated, _, info = env.step(a)
    assert terminated and info["distance"] > env.params.radius


def test_point_nav_reward(quad_design):
    env = tasks.PointNavEnv(quad_design, max_episode_steps=50)
    env.reset(seed=0)
    env.set_goal(env.data.qpos[:2] + [10.0, 0.0])
    a = _action(env)
    reward, info, p0, p1 = _pushed(env, [2.0, 0.0, 0.0], a)
    g = env.goal
    expected = 100 * (np.hypot(*(p0[:2] - g[:2])) - np.hypot(*(p1[:2] - g[:2]))) - 1e-3 * float(a @ a)
    assert reward == pytest.approx(expected, rel=1e-9) and reward > 0
    obs = env._observe()
    np.testing.assert_allclose(obs["global"][16:19], env.torso_local(g), rtol=1e-5, atol=1e-5)


def test_patrol_bonus_and_flip(quad_design):
    env = tasks.PatrolEnv(quad_design, max_episode_steps=50)
    env.reset(seed=0)
    x = env.data.qpos[0]
    env.goal[:] = [x + 0.2, env.data.qpos[1], 0.0]
    a = _action(env, 0.0)
    reward, info, p0, p1 = _pushed(env, [0.0, 0.0, 0.0], a)
    g = np.array([x + 0.2, p0[1]])
    expected = 100 * (np.hypot(*(p0[:2] - g)) - np.hypot(*(p1[:2] - g))) + 10.0
    assert info["reached"] and reward == pytest.approx(expected, rel=1e-9)
    assert env.goal[0] == pytest.approx(-(x + 0.2))
    env.reset(seed=1)
    assert abs(env.goal[0]) == 5.0 and env.goal[1] == 0.0


def test_manipulate_box_reward(quad_design):
    env = tasks.ManipulateBoxEnv(quad_design, max_episode_steps=50)
    env.reset(seed=0)
    box0, goal = env.box_position(), env.goal.copy()
    assert 2.0 <= box0[0] - env.start_xy()[0] <= 4.0 and 4.0 <= goal[0] - box0[0] <= 8.0
    q = env.model.jnt_dofadr[env.model.joint("box_root").id]
    env.data.qvel[q : q + 3] = [2.0, 0.0, 0.0]
    a = _action(env, 0.0)
    reward, info, p0, p1 = _pushed(env, [0.0, 0.0, 0.0], a)
    box1 = env.box_position()
    o = np.hypot(*(p0[:2] - box0[:2])) - np.hypot(*(p1[:2] - box1[:2]))
    b = np.hypot(*(box0[:2] - goal[:2])) - np.hypot(*(box1[:2] - goal[:2]))
    assert reward == pytest.approx(100 * o + 100 * b, rel=1e-9) and b > 0
    np.testing.assert_allclose(env._observe()["global"][16:19], env.torso_local(box1), rtol=1e-5, atol=1e-5)


def test_falling_terminates(quad_design):
    env = tasks.LocomotionFlatEnv(quad_design, config=sard_env.TaskConfig(fall_fraction=0.7), max_episode_steps=50)
    env.reset(seed=0)
    assert 0.7 * env.robot.init_height > 0.27
    env.data.qpos[3:7] = [0.0, 1.0, 0.0, 0.0]  # upside down: the torso lies on its back, low
    env.data.qpos[2] = 0.26
    _, _, terminated, truncated, info = env.step(_action(env, 0.0))
    assert terminated and info["fallen"] and not truncated


def test_truncation_after_max_steps(quad_design):
    env = tasks.PointNavEnv(quad_design, max_episode_steps=3)
    env.reset(seed=0)
    flags = [env.step(_action(env, 0.0))[3] for _ in range(3)]
    assert flags == [False, False, True]


def test_terrain_regenerates_without_recompiling(quad_design):
    cache = robots.ModelCache()
    env = tasks.LocomotionVariableEnv(quad_design, max_episode_steps=5, cache=cache)
    env.reset(seed=0)
    first = env.model.hfield_data.copy()
    env.reset(seed=1)
    assert cache.misses == 1 and not np.array_equal(first, env.model.hfield_data)
    assert env.model is not cache.get(quad_design, env.config.bounds, env.config.build, env.arena).model
    assert np.all(cache.get(quad_design, env.config.bounds, env.config.build, env.arena).model.hfield_data == 0)
    h = env.heights
    assert h.max() > 0.2 and h[:, : int(4 / env.arena.resolution)].max() == 0.0  # flat start, then obstacles
    obs, _ = env.reset(seed=1)
    crop = obs["global"][16:]
    assert crop.shape == (81,) and np.all(crop < 0)  # the terrain is below the torso at the start


def test_observation_layout(quad_design):
    env = tasks.LocomotionFlatEnv(quad_design, config=sard_env.TaskConfig(reset_noise=0.0))
    obs, _ = env.reset(seed=0)
    nodes, glob = obs["nodes"], obs["global"]
    geo = env.robot.geometry
    assert nodes.shape == (9, observations.NODE_DIM) and nodes[0, 16] == 1 and np.all(nodes[1:, 16] == 0)
    np.testing.assert_allclose(nodes[1:, 2:5], geo.joint, atol=1e-6)
    np.testing.assert_allclose(nodes[1:, 9], geo.depth)
    np.testing.assert_allclose(nodes[1:, 10:13], quad_design.scalars, atol=1e-6)
    np.testing.assert_allclose(nodes[1:, 13:16], quad_design.vectors, atol=1e-6)
    np.testing.assert_array_equal(obs["edge_index"], [[0, 0, 0, 0, 1, 2, 3, 4], [1, 2, 3, 4, 5, 6, 7, 8]])
    assert glob[0] == pytest.approx(env.robot.init_height, abs=1e-6)
    np.testing.assert_allclose(glob[1:10], np.eye(3).ravel(), atol=1e-6)
    # pushing the torso along +x shows up as torso-frame velocity of every limb
    env.data.qvel[0] = 1.0
    obs = env._observe()
    np.testing.assert_allclose(obs["nodes"][:, 5], 1.0, atol=1e-5)
    np.testing.assert_allclose(obs["global"][10:13], [1.0, 0.0, 0.0], atol=1e-5)


def test_design_swap_on_reset(quad_design, random_design):
    env = tasks.PointNavEnv(quad_design, max_episode_steps=5)
    env.reset(seed=0)
    other = random_design(4, seed=3)
    obs, _ = env.reset(seed=0, options={"design": other})
    assert obs["nodes"].shape == (len(other) + 1, observations.NODE_DIM) and env.action_space.shape == (len(other),)
    assert env.observation_space.contains(obs)
    env.step(env.action_space.sample())


def test_imported_ant_walks(quad_design):
    ant = mjcf_import.import_ant()
    env = tasks.LocomotionFlatEnv(ant.design, config=sard_env.TaskConfig(bounds=ant.bounds, build=ant.config),
                                  max_episode_steps=200)
    env.reset(seed=0)
    env.action_space.seed(0)
    for _ in range(200):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        assert np.isfinite(reward) and all(np.all(np.isfinite(v)) for v in obs.values())
        if terminated or truncated:
            env.reset()
    assert sd.stabilizer(ant.design, layout="cross").name == "H_{1,0}"


def test_bad_inputs(quad_design):
    with pytest.raises(ValueError, match="unknown task 'Swim'"):
        tasks.make_task("Swim", quad_design)
    with pytest.raises(gymnasium.error.Error):
        gymnasium.make("symdesign/Swim-v0", design=quad_design)
    env = tasks.LocomotionFlatEnv(quad_design, max_episode_steps=5)
    wrong_n = sd.DesignGraph(3, 3)
    wrong_n.set_attributes(vectors=np.eye(3))
    with pytest.raises(ValueError, match="n = 3 root slots but this environment was made for n = 4"):
        env.reset(options={"design": wrong_n})
    with pytest.raises(ValueError, match="unknown reset options"):
        env.reset(options={"terrain": 1})
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must have shape"):
        env.step(np.zeros(3))
    empty = sd.DesignGraph(4, 3)
    for j in range(4):
        empty.remove((j,))
    with pytest.raises(ValueError, match="no limbs"):
        tasks.LocomotionFlatEnv(empty)
    bad = quad_design.copy()
    bad.set_node((0,), scalars=[1.2, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"node \(0,\): scalar attribute 'gear' = 1.2"):
        tasks.PatrolEnv(bad)
    with pytest.raises(TypeError, match="DesignGraph"):
        tasks.LocomotionFlatEnv({"n": 4})
    with pytest.raises(ValueError, match="max_episode_steps"):
        sard_env.TaskConfig(max_episode_steps=0)
    with pytest.raises(ValueError, match="render_mode"):
        tasks.LocomotionFlatEnv(quad_design, render_mode="human")
