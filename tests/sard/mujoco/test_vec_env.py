"""The vectorised environment: batching, padding, agreement with the single env, autoreset, design swaps."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("mujoco")
gymnasium = pytest.importorskip("gymnasium")

from gymnasium.vector import AutoresetMode  # noqa: E402

from sard import env as sard_env  # noqa: E402
from sard import tasks, vec_env  # noqa: E402


def test_matches_single_envs_with_padding(quad_design, random_design):
    designs = [quad_design, random_design(4, seed=5), quad_design]
    venv = vec_env.SardVectorEnv("PointNav", designs, max_episode_steps=20)
    assert venv.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    singles = [tasks.PointNavEnv(D, max_episode_steps=20) for D in designs]
    obs, _ = venv.reset(seed=3)
    assert venv.observation_space.contains(obs)
    for b, env in enumerate(singles):
        ref, _ = env.reset(seed=3 + b)
        np.testing.assert_allclose(obs["nodes"][b, : len(designs[b]) + 1], ref["nodes"], rtol=1e-6, atol=1e-6)
    rng = np.random.default_rng(0)
    for _ in range(4):
        actions = rng.uniform(-1, 1, venv.action_space.shape).astype(np.float32)
        obs, rewards, terminated, truncated, info = venv.step(actions)
        for b, env in enumerate(singles):
            N = len(designs[b])
            ref, r, *_ = env.step(actions[b, :N])
            np.testing.assert_allclose(obs["nodes"][b, : N + 1], ref["nodes"], rtol=1e-6, atol=1e-6)
            np.testing.assert_allclose(obs["global"][b], ref["global"], rtol=1e-6, atol=1e-6)
            np.testing.assert_array_equal(obs["edge_index"][b, :, :N], ref["edge_index"])
            assert np.all(obs["edge_index"][b, :, N:] == -1) and np.all(obs["nodes"][b, N + 1 :] == 0)
            assert obs["node_mask"][b].sum() == N + 1
            assert rewards[b] == pytest.approx(r, rel=1e-9)
    assert info["goal_distance"].shape == (3,) and info["_goal_distance"].all()


def test_next_step_autoreset(quad_design):
    config = sard_env.TaskConfig(reset_noise_torso=False)  # the torso starts at its height at qpos0
    venv = vec_env.SardVectorEnv("LocomotionFlat", [quad_design] * 2, max_episode_steps=2, config=config)
    first, _ = venv.reset(seed=0)
    zero = np.zeros(venv.action_space.shape, dtype=np.float32)
    for _ in range(2):
        _, _, _, truncated, _ = venv.step(zero)
    assert truncated.all()
    obs, rewards, terminated, truncated, _ = venv.step(zero)  # the autoreset step
    assert not terminated.any() and not truncated.any() and np.all(rewards == 0)
    assert obs["global"][:, 0] == pytest.approx(first["global"][:, 0], abs=0.05)  # back at the start height
    _, _, _, truncated, _ = venv.step(zero)
    assert not truncated.any()


def test_partial_reset_and_design_swap(quad_design, random_design):
    venv = vec_env.SardVectorEnv("LocomotionFlat", [quad_design] * 2, max_nodes=12, max_episode_steps=5)
    venv.reset(seed=0)
    other = random_design(4, seed=8, max_nodes=10)
    obs, _ = venv.reset(seed=1, options={"designs": [None, other], "reset_mask": [False, True]})
    assert obs["node_mask"].sum(axis=1).tolist() == [9, len(other) + 1]
    venv.step(venv.action_space.sample())
    too_big = quad_design.copy()
    for _ in range(5):
        too_big.set_node(too_big.add_child((0, 0)), vectors=[0.0, 0.0, -0.5])
    with pytest.raises(ValueError, match=r"designs\[0\] has 13 limbs, more than max_nodes = 12"):
        venv.reset(options={"designs": [too_big, None]})
    with pytest.raises(ValueError, match="more than max_nodes = 8"):
        vec_env.SardVectorEnv("LocomotionFlat", [quad_design, other], max_nodes=8)


def test_bad_inputs(quad_design):
    with pytest.raises(ValueError, match="unknown task"):
        vec_env.SardVectorEnv("Fly", [quad_design])
    with pytest.raises(ValueError, match="at least one design"):
        vec_env.SardVectorEnv("PointNav", [])
    venv = vec_env.SardVectorEnv("PointNav", [quad_design] * 2)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match="actions must have shape"):
        venv.step(np.zeros((3, 8)))
    shape = venv.action_space.shape
    for bad, what in [(np.zeros(shape, dtype=bool), "bool"), (np.zeros(shape, dtype=complex), "complex")]:
        with pytest.raises(TypeError, match=f"actions must hold real numbers, got {what}"):  # never cast silently
            venv.step(bad)
    with pytest.raises(ValueError, match="unknown reset options"):
        venv.reset(options={"design": quad_design})


@pytest.mark.parametrize("task", ["LocomotionVariable", "Patrol", "ManipulateBox"])
def test_bit_for_bit_the_single_envs(task, quad_design, random_design):
    """The vectorised env's outputs equal stepping its designs' single envs one by one, bit for bit: partial resets
    (which gather only the reset environments), design swaps, idle environments, episodes that terminate and that
    are truncated, NEXT_STEP autoresets and diverged (unstable) steps."""
    designs = [quad_design, random_design(4, seed=5), random_design(4, seed=6)]
    config = sard_env.TaskConfig(max_episode_steps=6, ctrl_cost=1e-3, rotation_limit=2.0)  # rotation: terminations
    params = tasks.LocomotionVariableParams(x_range=(-3.0, 17.0), half_width=6.0) if task == "LocomotionVariable" \
        else None  # a smaller terrain, drawn faster
    venv = vec_env.SardVectorEnv(task, designs, max_nodes=12, config=config, params=params)
    singles = [tasks.make_task(task, D, config=config, params=params) for D in designs]
    rng = np.random.default_rng(0)
    obs, _ = venv.reset(seed=3)
    refs = [env.reset(seed=3 + b)[0] for b, env in enumerate(singles)]
    autoreset = np.zeros(3, dtype=bool)
    seen = {"terminated": 0, "truncated": 0, "unstable": 0, "partial": 0}

    def check(obs, refs):
        for b, ref in enumerate(refs):
            N = len(singles[b].design)
            assert np.array_equal(obs["nodes"][b, : N + 1], ref["nodes"]) and not obs["nodes"][b, N + 1 :].any()
            assert np.array_equal(obs["global"][b], ref["global"])
            assert np.array_equal(obs["edge_index"][b, :, :N], ref["edge_index"])

    check(obs, refs)
    for t in range(40):
        actions = rng.uniform(-1.5, 1.5, venv.action_space.shape)
        if t == 6:
            actions[1, 0] = 1e9  # a huge control is clamped by MuJoCo; a huge speed below makes the step unstable
            singles[1].data.qvel[-1] = venv.envs[1].data.qvel[-1] = 1e3
        active = rng.uniform(size=3) < 0.8
        obs, rewards, terminated, truncated, info = venv.step(actions, active=active)
        for b, env in enumerate(singles):
            if not active[b]:
                assert rewards[b] == 0 and not terminated[b] and not truncated[b]
                continue
            if autoreset[b]:
                env.reset_state()
                refs[b], autoreset[b] = env._observe(), False
                assert rewards[b] == 0 and not terminated[b] and not truncated[b]
                continue
            refs[b], r, te, tr, ref_info = env.step(actions[b, : len(env.design)])
            assert rewards[b] == r and terminated[b] == te and truncated[b] == tr
            assert sorted(k for k in info if not k.startswith("_") and info[f"_{k}"][b]) == sorted(ref_info)
            assert all(info[k][b] == v for k, v in ref_info.items())
            autoreset[b] = te or tr
            seen["terminated"] += te
            seen["truncated"] += tr and not te
            seen["unstable"] += ref_info["unstable"]
        check(obs, refs)
        done = autoreset & (rng.uniform(size=3) < 0.5)
        if done.any() and t % 3 == 0:  # the sampler's way: a new design and a reset, only where an episode ended
            seen["partial"] += not done.all()
            new = [random_design(4, seed=100 + t + b) if done[b] else None for b in range(3)]
            obs, _ = venv.reset(options={"designs": new, "reset_mask": done})
            for b in np.flatnonzero(done):
                refs[b], autoreset[b] = singles[b].reset(options={"design": new[b]})[0], False
            check(obs, refs)
    assert all(seen.values()), seen


@pytest.mark.parametrize("task", ["ManipulateBox", "Patrol", "LocomotionFlat"])
def test_element_ids_of_every_design_are_its_models(task, quad_design, random_design):
    """The ids the env reads every step (box, box joint, goal marker, floor, torso joint), kept per compiled model,
    equal a fresh name lookup in the model of every design it gets: new skeletons, a skeleton seen before (its
    model reused with other attributes) and back."""
    import mujoco

    other = quad_design.copy()
    other.set_attributes(scalars=np.tile([0.5, 0.0, -1.0], (len(other), 1)))
    designs = [random_design(4, seed=1), quad_design, random_design(4, seed=2), other, random_design(4, seed=1)]
    env = tasks.make_task(task, designs[0])
    for D in designs:
        env.reset(seed=0, options={"design": D})
        m, arena = env.model, env.arena
        free = int(m.body_jntadr[env.robot.torso_body])
        fresh = (m.body("box").id if arena.box_size else -1,
                 int(m.jnt_qposadr[m.joint("box_root").id]) if arena.box_size else -1,
                 int(m.body_mocapid[m.body("goal").id]) if arena.goal else -1,
                 mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "floor"), int(m.jnt_qposadr[free]),
                 int(m.jnt_dofadr[free]))
        assert (env._box, env._box_qpos, env._goal_mocap, env._floor, env._torso_qpos, env._torso_dof) == fresh
        assert (fresh[0] >= 0) == bool(arena.box_size) and (fresh[2] >= 0) == arena.goal and fresh[3] >= 0
    env.close()
