"""GAE over design-MDP chains and the PPO update of :mod:`sard.ppo` on real MuJoCo rollouts."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from sard.config import TrainConfig
from sard.ppo import gae, make_optimiser, minibatch_log_prob, ppo_update, rollout_values
from sard.sampler import Sampler
from sard.train import make_agent, make_search


def tiny(**overrides: object) -> TrainConfig:
    values = dict(num_envs=4, batch_size=240, minibatch_size=80, max_episode_steps=30, epochs=2, timesteps=480)
    values.update(overrides)
    return TrainConfig(**values)


def test_gae_bootstraps_truncation_but_not_termination() -> None:
    gamma, lam = 0.9, 0.8
    rewards = np.array([0.0, 1.0, 2.0, 0.0, 3.0])
    values = np.array([0.1, 0.2, 0.3, 0.4, 0.5])
    # episode A: 0 -> 1 -> 2 (terminated); episode B: 3 -> 4 (truncated, bootstrap 10)
    next_index = np.array([1, 2, -1, 4, -1])
    terminated = np.array([False, False, True, False, False])
    adv, ret = gae(rewards, values, next_index, terminated, np.array([4]), np.array([10.0]), gamma, lam)
    d2 = 2.0 - 0.3
    d1 = 1.0 + gamma * 0.3 - 0.2
    d0 = 0.0 + gamma * 0.2 - 0.1
    d4 = 3.0 + gamma * 10.0 - 0.5
    d3 = 0.0 + gamma * 0.5 - 0.4
    expected = [d0 + gamma * lam * (d1 + gamma * lam * d2), d1 + gamma * lam * d2, d2, d3 + gamma * lam * d4, d4]
    np.testing.assert_allclose(adv, expected)
    np.testing.assert_allclose(ret, adv + values)


def test_gae_rejects_a_bootstrapped_termination() -> None:
    with pytest.raises(ValueError, match="terminated"):
        gae(np.zeros(1), np.zeros(1), np.array([-1]), np.array([True]), np.array([0]), np.array([1.0]), 0.9, 0.9)


@pytest.fixture(scope="module")
def rollout_and_agent():
    cfg = tiny(symmetry="fixed:H_4->K_0@1/3")
    agent = make_agent(cfg)
    sampler = Sampler(cfg, agent)
    torch.manual_seed(0)
    rollout = sampler.collect(make_search(cfg).current, seed=0)
    sampler.close()
    return cfg, agent, rollout


def test_rollout_structure(rollout_and_agent) -> None:
    cfg, _, r = rollout_and_agent
    assert len(r) >= cfg.batch_size and r.env_steps + r.design_steps == len(r)
    stage = r.states.stage.numpy()
    # every episode: skeleton_steps skeleton steps, one attribute step, then control
    starts = np.flatnonzero(stage == 0)
    firsts = [i for i in starts if i not in set(r.next_index[r.next_index >= 0].tolist())]
    assert len(firsts) == len(r.built)
    for i in firsts:
        chain = [i]
        while r.next_index[chain[-1]] >= 0:
            chain.append(int(r.next_index[chain[-1]]))
        assert stage[chain].tolist()[: cfg.skeleton_steps + 1] == [0] * cfg.skeleton_steps + [1]
        assert set(stage[chain[cfg.skeleton_steps + 1:]].tolist()) <= {2}
    assert r.rewards[stage != 2].sum() == 0  # design steps give no reward
    ended = r.next_index < 0
    assert np.all(r.terminated[ended] | np.isin(np.flatnonzero(ended), r.bootstrap_index))


def test_stored_log_probs_are_those_recomputed(rollout_and_agent) -> None:
    cfg, agent, r = rollout_and_agent
    with torch.no_grad():
        lp = minibatch_log_prob(agent, r, torch.arange(len(r)), cfg)
    torch.testing.assert_close(lp, r.log_prob, atol=1e-4, rtol=1e-5)


def test_first_minibatch_ratio_is_one_and_update_is_finite(rollout_and_agent) -> None:
    cfg, agent, r = rollout_and_agent
    values, boot = rollout_values(agent, r)
    adv, ret = gae(r.rewards, values, r.next_index, r.terminated, r.bootstrap_index, boot, cfg.gamma, cfg.gae_lambda)
    before = [p.detach().clone() for p in agent.parameters()]
    torch.manual_seed(1)
    stats = ppo_update(agent, make_optimiser(agent, cfg), r, adv, ret, cfg)
    assert stats.first_ratio_error < 1e-5
    assert stats.minibatches == cfg.epochs * -(-len(r) // cfg.minibatch_size)
    assert all(np.isfinite([stats.policy_loss, stats.value_loss, stats.approx_kl]))
    assert any(not torch.equal(a, b) for a, b in zip(before, agent.parameters()))


def test_update_on_a_pickled_batch_is_bit_identical(rollout_and_agent) -> None:
    """A batch sent between processes (pickled: designs travel as addresses and two stacked arrays) gives the
    same update, bit for bit: same losses and the same parameters afterwards."""
    import copy
    import pickle

    cfg, agent, r = rollout_and_agent
    back = pickle.loads(pickle.dumps(r))
    assert sorted(back.designs) == sorted(r.designs)
    for i, D in r.designs.items():
        E = back.designs[i]
        assert E == D and E.nodes == D.nodes and np.array_equal(E.scalars, D.scalars)
        assert np.array_equal(E.vectors, D.vectors) and np.array_equal(E.parent_indices(), D.parent_indices())
    results = []
    for batch in (r, back):
        a = copy.deepcopy(agent)
        values, boot = rollout_values(a, batch)
        adv, ret = gae(batch.rewards, values, batch.next_index, batch.terminated, batch.bootstrap_index, boot,
                       cfg.gamma, cfg.gae_lambda)
        torch.manual_seed(2)
        stats = ppo_update(a, make_optimiser(a, cfg), batch, adv, ret, cfg)
        results.append((stats, [p.detach().clone() for p in a.parameters()]))
    (s1, p1), (s2, p2) = results
    assert (s1.policy_loss, s1.value_loss, s1.approx_kl, s1.clip_fraction, s1.first_ratio_error) == (
        s2.policy_loss, s2.value_loss, s2.approx_kl, s2.clip_fraction, s2.first_ratio_error)
    assert all(torch.equal(x, y) for x, y in zip(p1, p2))
