"""The six task environments: gymnasium's checker, seeding, rewards against their formulas, terrain, bad input."""

from __future__ import annotations

import dataclasses
import inspect
import re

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


def _default_shown(field: dataclasses.Field) -> str:
    """A field's default as its params docstring's table shows it: the repr, or ``Cls()`` for a default instance."""
    value = field.default if field.default is not dataclasses.MISSING else field.default_factory()
    if dataclasses.is_dataclass(value) and value == type(value)():
        return f"{type(value).__name__}()"
    return repr(value)


@pytest.mark.parametrize("name", NAMES)
def test_every_task_builds_its_params_from_its_params_class(name, quad_design):
    """One idiom for the task defaults: the task names its ``params_class``, the base class builds ``self.params``
    (no task writes it by hand), a params object of another class is refused, and the class's docstring tables
    every field with its default."""
    cls = tasks.TASKS[name]
    params_class = cls.params_class
    assert dataclasses.is_dataclass(params_class)
    assert "self.params =" not in inspect.getsource(cls)
    env = cls(quad_design, max_episode_steps=2)
    assert type(env.params) is params_class and env.params == params_class()
    chosen = params_class()
    assert cls(quad_design, params=chosen, max_episode_steps=2).params is chosen
    with pytest.raises(TypeError, match=f"params of {cls.__name__} must be a {params_class.__name__}, got dict"):
        cls(quad_design, params={}, max_episode_steps=2)
    rows = {}
    for line in params_class.__doc__.splitlines():
        cells = re.split(r"\s{2,}", line.strip())
        if cells[0].startswith("``") and len(cells) >= 3:
            rows[cells[0]] = cells[1]
    assert list(rows) == [f"``{f.name}``" for f in dataclasses.fields(params_class)], params_class.__name__
    for field in dataclasses.fields(params_class):
        assert rows[f"``{field.name}``"] == f"``{_default_shown(field)}``", (params_class.__name__, field.name)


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
    """One step with the torso's linear velocity set to ``velocity``: (reward, info, position before, after)."""
    env.data.qvel[:3] = velocity
    before = env.torso_position()
    _, reward, terminated, truncated, info = env.step(action)
    info["done"] = terminated or truncated
    return reward, info, before, env.torso_position()


def _action(env, value=0.5):
    return np.full(env.action_space.shape, value, dtype=np.float32)


def _check_sum(env, reward, info, a):
    """The reward is the sum of the ``reward_*`` terms; alive and control terms follow their rules."""
    terms = {k: v for k, v in info.items() if k.startswith("reward_")}
    assert reward == pytest.approx(sum(terms.values()), rel=1e-12, abs=1e-12)
    assert info["reward_alive"] == (0.0 if info["done"] else env.config.alive_bonus)
    assert info["reward_ctrl"] == pytest.approx(-env.config.ctrl_cost * float(a.astype(np.float64) @ a))


CTRL = sard_env.TaskConfig(ctrl_cost=1e-3, torso_contact=False, fall_fraction=None, rotation_limit=None)


def test_locomotion_rewards_forward_velocity(quad_design):
    for cls in (tasks.LocomotionFlatEnv, tasks.LocomotionVariableEnv):
        env = cls(quad_design, config=CTRL, max_episode_steps=50)
        env.reset(seed=0)
        a = _action(env)
        reward, info, x0, x1 = _pushed(env, [2.0, 0.0, 0.0], a)
        assert x1[0] - x0[0] > 0.01 and not info["done"]
        assert info["reward_forward"] == pytest.approx((x1[0] - x0[0]) / env.dt, rel=1e-9)
        expected = (x1[0] - x0[0]) / env.dt + 0.01 - 1e-3 * float(a.astype(np.float64) @ a)
        assert reward == pytest.approx(expected, rel=1e-9)
        assert info["reward_ctrl"] == pytest.approx(-1e-3 * 0.25 * len(quad_design))
        _check_sum(env, reward, info, a)


def test_escape_bowl_reward_and_escape(quad_design):
    env = tasks.EscapeBowlEnv(quad_design, config=CTRL, max_episode_steps=50)
    env.reset(seed=0)
    a = _action(env, 0.0)
    reward, info, p0, p1 = _pushed(env, [1.5, 1.0, 0.0], a)
    assert info["reward_distance"] == pytest.approx(np.hypot(*p1[:2]) - np.hypot(*p0[:2]), rel=1e-9)
    assert reward == pytest.approx(np.hypot(*p1[:2]) - np.hypot(*p0[:2]) + 0.01, rel=1e-9) and reward > 0
    _check_sum(env, reward, info, a)
    # just inside 42 m: no escape; pushed across it: done with +100
    x = 41.9
    env.data.qpos[:3] = [x, 0.0, env.robot.init_height + env.ground_height(x, 0.0)]
    env.data.qvel[:] = 0.0
    reward, info, p0, p1 = _pushed(env, [3.0, 0.0, 0.0], a)
    assert p0[0] < 42.0 <= np.hypot(*p1[:2])
    assert info["escaped"] and info["reward_escape"] == 100.0 and info["done"]
    assert reward == pytest.approx(100.0 + np.hypot(*p1[:2]) - np.hypot(*p0[:2]), rel=1e-9)
    _check_sum(env, reward, info, a)


def test_point_nav_reward(quad_design):
    env = tasks.PointNavEnv(quad_design, config=CTRL, max_episode_steps=50)
    env.reset(seed=0)
    assert np.allclose(env.start_xy(), [50.0, 0.0])
    env.set_goal(env.torso_position()[:2] + [10.0, 0.0])
    a = _action(env)
    reward, info, p0, p1 = _pushed(env, [2.0, 0.0, 0.0], a)
    g = env.goal
    expected = 100 * (np.hypot(*(p0[:2] - g[:2])) - np.hypot(*(p1[:2] - g[:2]))) - 1e-3 * float(a @ a) + 0.01
    assert reward == pytest.approx(expected, rel=1e-9) and reward > 0 and info["reward_reach"] == 0.0
    _check_sum(env, reward, info, a)
    obs = env._observe()
    np.testing.assert_allclose(obs["global"][16:19], env.torso_local(g), rtol=1e-5, atol=1e-5)
    # +10 on every step within 0.5 m, no termination
    for _ in range(2):
        env.set_goal(env.torso_position()[:2] + [0.1, 0.0])
        reward, info, p0, p1 = _pushed(env, [0.0, 0.0, 0.0], a)
        d0, d1 = np.hypot(*(p0[:2] - env.goal[:2])), np.hypot(*(p1[:2] - env.goal[:2]))
        assert info["reward_reach"] == 10.0 and not info["done"]
        assert info["reward_goal"] == pytest.approx(100 * (d0 - d1), rel=1e-9)
        _check_sum(env, reward, info, a)
    # goals on the published 0.1 m lattice, x in [6.5, 93.4], y in [-39.5, 39.4]
    goals = np.array([(env.reset(seed=s), env.goal[:2].copy())[1] for s in range(30)])
    assert goals[:, 0].min() >= 6.5 - 1e-9 and goals[:, 0].max() <= 93.4 + 1e-9
    assert np.abs(goals[:, 1]).max() <= 39.5 + 1e-9
    np.testing.assert_allclose(goals * 10, np.round(goals * 10), atol=1e-6)


def test_patrol_bonus_and_flip(quad_design):
    env = tasks.PatrolEnv(quad_design, config=CTRL, max_episode_steps=50)
    env.reset(seed=0)
    assert np.allclose(env.start_xy(), [-5.0, 0.0]) and np.allclose(env.goal[:2], [5.0, 0.0])
    x = env.torso_position()[0]
    env.goal[:] = [x + 0.2, env.torso_position()[1], 0.0]
    a = _action(env, 0.0)
    reward, info, p0, p1 = _pushed(env, [0.0, 0.0, 0.0], a)
    g = np.array([x + 0.2, p0[1]])
    expected = 100 * (np.hypot(*(p0[:2] - g)) - np.hypot(*(p1[:2] - g))) + 10.0 + 0.01
    assert info["reached"] and reward == pytest.approx(expected, rel=1e-9)
    _check_sum(env, reward, info, a)
    assert env.goal[0] == pytest.approx(-(x + 0.2))
    env.reset(seed=1)
    assert env.goal[0] == 5.0 and env.goal[1] == 0.0


def test_manipulate_box_reward(quad_design):
    env = tasks.ManipulateBoxEnv(quad_design, config=CTRL, max_episode_steps=50)
    boxes = []
    for seed in range(20):
        env.reset(seed=seed)
        boxes.append(env.box_position())
        assert env.goal[0] == 21.5 and abs(env.goal[1]) <= 4.5
    boxes = np.array(boxes)
    assert set(np.round(boxes[:, 0], 6)) <= {15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 21.0, 21.8}
    assert np.abs(boxes[:, 1]).max() <= 4.8 and env.params.box_size == 0.4
    assert env.model.body_mass[env.model.body("box").id] == pytest.approx(1.0)
    a = _action(env, 0.0)
    # reach stage: only the reach term until the robot is within 0.5 m of a box face
    o_before = env.distances()[0]
    reward, info, *_ = _pushed(env, [0.0, 0.0, 0.0], a)
    assert not info["reached_box"] and info["reward_push"] == 0.0 and info["reward_reach_bonus"] == 0.0
    assert info["reward_reach"] == pytest.approx(100 * (o_before - info["box_distance"]), rel=1e-9, abs=1e-9)
    _check_sum(env, reward, info, a)
    # the box next to the torso: the +10 once, and pushing pays from that step on
    q = env._box_qpos
    t = env.torso_position()
    env.data.qpos[q : q + 3] = [t[0] + 0.6, t[1], 0.2]
    dof = env.model.jnt_dofadr[env.model.joint("box_root").id]
    env.data.qvel[dof : dof + 3] = [2.0, 0.0, 0.0]
    mujoco.mj_kinematics(env.model, env.data)
    o0, b0 = env.distances()
    env._o, env._b = o0, b0
    reward, info, *_ = _pushed(env, [0.0, 0.0, 0.0], a)
    assert info["reached_box"] and info["reward_reach_bonus"] == 10.0
    assert info["reward_reach"] == pytest.approx(100 * (o0 - info["box_distance"]), rel=1e-9, abs=1e-9)
    assert info["reward_push"] == pytest.approx(100 * (b0 - info["goal_distance"]), rel=1e-9) and b0 > info[
        "goal_distance"]
    _check_sum(env, reward, info, a)
    reward, info, *_ = _pushed(env, [0.0, 0.0, 0.0], a)
    assert info["reward_reach_bonus"] == 0.0  # once only
    # the box within 0.5 m of the goal: +10 every step
    env.data.qpos[q : q + 3] = [env.goal[0] + 0.2, env.goal[1], 0.2]
    env.data.qvel[dof : dof + 6] = 0.0
    mujoco.mj_kinematics(env.model, env.data)
    env._o, env._b = env.distances()
    for _ in range(2):
        reward, info, *_ = _pushed(env, [0.0, 0.0, 0.0], a)
        assert info["reward_push_bonus"] == 10.0
        _check_sum(env, reward, info, a)
    obs = env._observe()
    np.testing.assert_allclose(obs["global"][16:19], env.torso_local(env.box_position()), rtol=1e-5, atol=1e-5)
    assert obs["global"].shape == (16 + 12,)


def test_falling_terminates(quad_design):
    config = sard_env.TaskConfig(fall_fraction=0.7, torso_contact=False)
    env = tasks.LocomotionFlatEnv(quad_design, config=config, max_episode_steps=50)
    env.reset(seed=0)
    assert 0.7 * env.robot.init_height > 0.27
    env.data.qpos[3:7] = [0.0, 1.0, 0.0, 0.0]  # upside down: the torso lies on its back, low
    env.data.qpos[2] = 0.26
    _, _, terminated, truncated, info = env.step(_action(env, 0.0))
    assert terminated and info["fallen"] and not truncated


def test_a_diverged_simulation_earns_no_task_reward() -> None:
    D = sd.DesignGraph(4, 3, 3)
    D.set_attributes(vectors=[[0.6, 0.0, -0.5], [0.0, 0.6, -0.5], [-0.6, 0.0, -0.5], [0.0, -0.6, -0.5]])
    env = tasks.make_task("LocomotionFlat", D, config=sard_env.TaskConfig(ctrl_cost=1e-3))
    env.reset(seed=0)
    _, reward, terminated, _, info = env.step(np.zeros(4))
    assert not info["unstable"] and not terminated
    env.data.qvel[:] = 10 * sard_env.DIVERGED_QVEL  # a blown-up state
    _, reward, terminated, _, info = env.step(np.full(4, 0.5))
    assert info["unstable"] and terminated and reward == info["reward_ctrl"] == -1e-3 * 4 * 0.25


def test_truncation_after_max_steps(quad_design):
    env = tasks.PointNavEnv(quad_design, max_episode_steps=3)
    env.reset(seed=0)
    flags = [env.step(_action(env, 0.0))[3] for _ in range(3)]
    assert flags == [False, False, True]


def test_terrain_regenerates_without_recompiling(quad_design):
    cache = robots.ModelCache()
    env = tasks.LocomotionVariableEnv(quad_design, config=sard_env.TaskConfig(reset_noise=0.0), max_episode_steps=5,
                                      cache=cache)
    env.reset(seed=0)
    first = env.model.hfield_data.copy()
    env.reset(seed=1)
    assert cache.misses == 1 and not np.array_equal(first, env.model.hfield_data)
    assert env.model is not cache.get(quad_design, env.config.bounds, env.config.build, env.arena).model
    assert np.all(cache.get(quad_design, env.config.bounds, env.config.build, env.arena).model.hfield_data == 0)
    h = env.heights
    assert h.max() > 0.2 and h[:, : int(6 / env.arena.resolution)].max() == 0.0  # flat start, then obstacles
    obs, _ = env.reset(seed=1)
    crop = obs["global"][16:]
    # the published crop: 30 x 47 heights relative to the cell under the torso, flat at the start
    assert crop.shape == (1410,) and np.all(crop == 0)
    env.set_heights(np.where(np.arange(h.shape[1]) > 35, 0.3, 0.0)[None].repeat(h.shape[0], 0))  # a ledge at x=0.5
    crop = env._observe()["global"][16:].reshape(47, 30)
    x = np.unique(observations.crop_offsets()[:, 0])
    t = env.torso_position()[0]
    assert np.all(crop[:, t + x < 0.45] == 0) and np.all(crop[:, t + x > 0.55] == pytest.approx(0.3))


def test_observation_layout(quad_design):
    env = tasks.LocomotionFlatEnv(quad_design, config=sard_env.TaskConfig(reset_noise=0.0))
    obs, _ = env.reset(seed=0)
    assert env.dt == pytest.approx(0.04)
    nodes, glob = obs["nodes"], obs["global"]
    geo = env.robot.geometry
    assert nodes.shape == (9, observations.NODE_DIM) and nodes[0, 16] == 1 and np.all(nodes[1:, 16] == 0)
    np.testing.assert_allclose(nodes[1:, 2:5], geo.joint, atol=1e-6)
    np.testing.assert_allclose(nodes[1:, 9], geo.depth)
    np.testing.assert_allclose(nodes[1:, 10:13], quad_design.scalars, atol=1e-6)
    np.testing.assert_allclose(nodes[1:, 13:16], quad_design.vectors, atol=1e-6)  # the attributes as designed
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


def _standing_env(**config: object) -> tasks.LocomotionFlatEnv:
    D = sd.DesignGraph(4, 3, 3)
    D.set_attributes(vectors=[[0.6, 0.0, -0.5], [0.0, 0.6, -0.5], [-0.6, 0.0, -0.5], [0.0, -0.6, -0.5]])
    env = tasks.make_task("LocomotionFlat", D, config=sard_env.TaskConfig(**config))
    env.reset(seed=0)
    return env


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_actions_are_refused_by_default(bad: float) -> None:
    # NaN or infinite actions gave reward NaN / -inf with terminated=False
    env = _standing_env()
    action = np.zeros(4)
    action[2] = bad
    with pytest.raises(ValueError, match=r"action\[2\] is not finite"):
        env.step(action)


def test_non_finite_actions_terminate_when_asked() -> None:
    env = _standing_env(invalid_action="terminate")
    _, reward, terminated, truncated, info = env.step(np.array([0.0, np.nan, 0.0, 0.0]))
    assert terminated and not truncated and reward == 0.0
    assert info["invalid_action"] and info["unstable"]
    _, reward, terminated, _, info = _standing_env(invalid_action="terminate").step(np.zeros(4))
    assert np.isfinite(reward) and not info["invalid_action"]


@pytest.mark.parametrize("action", [np.zeros(4, dtype=complex), np.zeros(4, dtype=bool)])
def test_complex_and_bool_actions_are_refused(action: np.ndarray) -> None:
    # complex actions were cast to real, bool actions accepted
    with pytest.raises(TypeError, match="action must hold real numbers"):
        _standing_env().step(action)


def test_invalid_action_setting_is_checked() -> None:
    with pytest.raises(ValueError, match="TaskConfig.invalid_action must be 'raise' or 'terminate'"):
        sard_env.TaskConfig(invalid_action="ignore")
