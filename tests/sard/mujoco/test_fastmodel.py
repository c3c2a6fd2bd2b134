"""sard.fastmodel: a design written into its skeleton's compiled model equals a fresh compile of it in every field
of the MjModel, bit for bit, and simulates the same trajectory (issue 31's "no compile per episode")."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

import symdesign as sd
from sard import tasks
from sard.env import SardEnv
from sard.fastmodel import ModelSlot, SkeletonModels, writable
from sard.mjcf_import import import_ant
from sard.robot_builder import BuildConfig, PlanarConfig
from sard.robot_cache import ModelCache, compile_design

THREE_D = ("LocomotionFlat", "LocomotionVariable", "EscapeBowl", "PointNav", "Patrol", "ManipulateBox")


def random_design(rng: np.random.Generator, n: int = 4, extra: int = 4) -> sd.DesignGraph:
    D = sd.DesignGraph(n, 3, 3)
    for _ in range(extra):
        a = D.nodes[rng.integers(len(D.nodes))]
        if len(a) < 3:
            D.add_child(a)
    return with_attributes(D, rng)


def with_attributes(D: sd.DesignGraph, rng: np.random.Generator) -> sd.DesignGraph:
    E = D.copy()
    E.set_attributes(scalars=rng.uniform(-1, 1, (len(D), 3)), vectors=rng.uniform(-1, 1, (len(D), 3)))
    return E


def fields(m: mujoco.MjModel) -> dict[str, np.ndarray]:
    """Every array of the model, and the option and statistic structs' fields."""
    out = {name: getattr(m, name) for name in dir(m)
           if not name.startswith("_") and isinstance(getattr(m, name, None), np.ndarray)}
    for struct in ("opt", "stat"):
        s = getattr(m, struct)
        for name in dir(s):
            value = getattr(s, name)
            if not name.startswith("_") and isinstance(value, (int, float, np.ndarray)):
                out[f"{struct}.{name}"] = np.asarray(value)
    return out


def assert_same_model(a: mujoco.MjModel, b: mujoco.MjModel) -> None:
    fa, fb = fields(a), fields(b)
    assert fa.keys() == fb.keys() and len(fa) > 300
    different = [k for k in fb if fa[k].shape != fb[k].shape or not np.array_equal(fa[k], fb[k])]
    assert not different, f"fields differing from a fresh compile: {different}"


def fresh(env: SardEnv, design: sd.DesignGraph) -> mujoco.MjModel:
    return compile_design(design, env.config.bounds, env.config.build, env.arena, cache=ModelCache(1)).model


@pytest.mark.parametrize("task", THREE_D)
def test_a_written_design_is_a_fresh_compile_bit_for_bit(task: str) -> None:
    rng = np.random.default_rng(THREE_D.index(task))
    skeletons = [random_design(rng, extra=k) for k in (0, 3, 5)]
    env = tasks.make_task(task, skeletons[0])
    c = env.config
    models = SkeletonModels()
    slot = ModelSlot(models)
    for _ in range(3):  # the slot switches skeletons: pairs go back to the free list and are taken again
        for D in skeletons:
            for design in (with_attributes(D, rng), with_attributes(D, rng)):  # overwritten in place
                robot, data = slot.load(design, c.bounds, c.build, env.arena)
                expected = fresh(env, design)
                assert_same_model(robot.model, expected)
                assert robot.init_height == float(expected.body_pos[robot.torso_body, 2])
                assert robot.model.nbuffer == data.model.nbuffer
    assert models.compiles == len(skeletons) and models.writes == 3 * 2 * len(skeletons)


def test_vertical_and_extreme_limbs() -> None:
    """Limbs straight down (the capsule's frame is the identity, the compiler's special cases), at the bounds'
    corners and at the shortest length."""
    D = sd.DesignGraph(3, 3, 3)
    D.add_child((0,))
    D.add_child((1,))
    vectors = np.array([[0.0, 0.0, 1.0], [1.0, 1.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [1e-3, 0.0, 0.0]])
    scalars = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0], [1.0, -1.0, 1.0], [0.0, 0.0, 0.0], [-1.0, 1.0, -1.0]])
    D.set_attributes(scalars=scalars, vectors=vectors)
    env = tasks.make_task("LocomotionFlat", D)
    slot = ModelSlot(SkeletonModels())
    E = with_attributes(D, np.random.default_rng(0))
    slot.load(E, env.config.bounds, env.config.build, env.arena)  # the template is E's; D is written into it
    robot, _ = slot.load(D, env.config.bounds, env.config.build, env.arena)
    assert_same_model(robot.model, fresh(env, D))


def simulate(m: mujoco.MjModel, d: mujoco.MjData, controls: np.ndarray, qpos: np.ndarray, qvel: np.ndarray,
             ) -> np.ndarray:
    mujoco.mj_resetData(m, d)
    d.qpos[:], d.qvel[:] = qpos, qvel
    mujoco.mj_forward(m, d)
    states = []
    for u in controls:
        d.ctrl[:] = u
        mujoco.mj_step(m, d, 4)
        states.append(np.concatenate([d.qpos, d.qvel, d.sensordata, [d.ncon]]))
    return np.array(states)


def test_the_same_trajectory_as_a_fresh_compile_with_a_reused_data() -> None:
    rng = np.random.default_rng(3)
    D = random_design(rng, extra=4)
    env = tasks.make_task("LocomotionFlat", D)
    c = env.config
    slot = ModelSlot(SkeletonModels())
    robot, data = slot.load(with_attributes(D, rng), c.bounds, c.build, env.arena)
    controls = rng.uniform(-1, 1, (150, robot.model.nu))
    simulate(robot.model, data, controls, robot.model.qpos0, np.zeros(robot.model.nv))  # data used before
    E = with_attributes(D, rng)
    robot, data = slot.load(E, c.bounds, c.build, env.arena)
    m = fresh(env, E)
    qpos = m.qpos0 + rng.uniform(-0.1, 0.1, m.nq)
    qpos[3:7] /= np.linalg.norm(qpos[3:7])
    qvel = rng.uniform(-0.1, 0.1, m.nv)
    a = simulate(robot.model, data, controls, qpos, qvel)
    b = simulate(m, mujoco.MjData(m), controls, qpos, qvel)
    assert np.array_equal(a, b) and a[:, -1].max() > 0  # bit for bit, contacts included


@pytest.mark.parametrize("config", [BuildConfig(attach_radius=0.4), BuildConfig(planar=PlanarConfig(),
                                                                                   attach_radius=0.2)],
                         ids=["struts", "planar"])
def test_builds_it_does_not_write_are_compiled(config: BuildConfig) -> None:
    assert not writable(config)
    rng = np.random.default_rng(5)
    n = 4 if config.planar is None else 2
    D = random_design(rng, n=n, extra=2)
    models = SkeletonModels()
    slot = ModelSlot(models)
    robot, _ = slot.load(D, config=config)
    again, _ = slot.load(D.copy(), config=config)  # the same design: the same model, no new compile
    assert again is robot and models.writes == 0
    assert_same_model(robot.model, compile_design(D, config=config, cache=ModelCache(1)).model)
    other, _ = slot.load(with_attributes(D, rng), config=config)
    assert other.model is not robot.model


def test_the_ant_is_compiled_once() -> None:
    ant = import_ant()
    assert not writable(ant.config)
    slot = ModelSlot(SkeletonModels())
    robot, data = slot.load(ant.design, ant.bounds, ant.config)
    again, same = slot.load(ant.design, ant.bounds, ant.config)
    assert again is robot and same is data


def test_free_pairs_are_bounded_and_reused() -> None:
    rng = np.random.default_rng(7)
    designs = [random_design(rng, extra=k) for k in range(3)]
    models = SkeletonModels(max_free=2)
    slots = [ModelSlot(models) for _ in designs]
    pairs = [slot.load(D) for slot, D in zip(slots, designs)]
    for slot in slots:
        slot.release()
    assert models.free == 2  # the oldest dropped
    robot, data = ModelSlot(models).load(with_attributes(designs[2], rng))
    assert robot.model is pairs[2][0].model and data is pairs[2][1] and models.free == 1
    one = pairs[0][0].model.nbuffer + pairs[0][1].nbuffer
    small = SkeletonModels(max_bytes=one)
    for D in designs[:2]:
        slot = ModelSlot(small)
        slot.load(D)
        slot.release()
    assert small.free <= 1
    same = ModelSlot(models)
    first, again = same.load(designs[0]), same.load(designs[0].copy())  # the same design: nothing written
    assert first[0] is again[0] and first[1] is again[1]
    with pytest.raises(ValueError, match="max_free"):
        SkeletonModels(max_free=-1)


def test_free_pairs_of_one_skeleton_newest_taken_oldest_dropped() -> None:
    rng = np.random.default_rng(8)
    D = random_design(rng, extra=2)
    models = SkeletonModels(max_free=2)
    slots = [ModelSlot(models) for _ in range(3)]
    pairs = [slot.load(with_attributes(D, rng))[0].model for slot in slots]
    for slot in slots:
        slot.release()
    assert models.free == 2  # the oldest of the skeleton's three dropped
    taken = [ModelSlot(models).load(with_attributes(D, rng))[0].model for _ in range(3)]
    assert taken[0] is pairs[2] and taken[1] is pairs[1] and models.free == 0
    assert all(taken[2] is not m for m in pairs)  # none left: a new copy of the template


@pytest.mark.parametrize("cap", [0, 4096])
def test_a_batch_is_the_same_whatever_the_free_pairs_reused(monkeypatch: pytest.MonkeyPatch, cap: int) -> None:
    # a reused (model, data) pair is rewritten whole: the sampler's batch does not depend on how many are kept
    import torch

    from sard import fastmodel
    from sard.config import TrainConfig
    from sard.sampler import Sampler
    from sard.train import make_agent

    cfg = TrainConfig(num_envs=4, batch_size=400, minibatch_size=100, max_episode_steps=30, gnn=(16,), jsmlp=(16,),
                      workers=1)
    batches, takes = [], []
    for max_free in (fastmodel.SkeletonModels().max_free, cap):
        models = fastmodel.SkeletonModels(max_free=max_free)
        monkeypatch.setattr(fastmodel, "default_models", models)
        torch.manual_seed(0)
        sampler = Sampler(cfg, make_agent(cfg))
        try:
            batches.append([sampler.collect(sd.Dihedral(cfg.n).trivial, seed=s) for s in range(2)])
        finally:
            sampler.close()
        takes.append(models.free)
    for a, b in zip(*batches):
        assert torch.equal(a.actions, b.actions) and torch.equal(a.log_prob, b.log_prob)
        assert torch.equal(a.states.nodes, b.states.nodes)
        np.testing.assert_array_equal(a.rewards, b.rewards)
        assert [e.design.skeleton_key for e in a.episodes] == [e.design.skeleton_key for e in b.episodes]
    assert takes[1] == 0 if cap == 0 else takes[1] >= takes[0]
