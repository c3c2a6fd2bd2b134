"""Mixed batches: the search assigns a point per environment slot, the sampler collects each point's share, PPO
scores every design at its own point, and the search gets every episode's return with its point."""

from __future__ import annotations

from pathlib import Path

import torch

import symdesign as sd
from sard.config import TrainConfig
from sard.ppo import minibatch_log_prob
from sard.sampler import RolloutBatch
from sard.train import collect_mixed, load_checkpoint, make_agent, make_search, train
from sard.workers import make_sampler

TINY = dict(num_envs=4, batch_size=160, minibatch_size=80, max_episode_steps=20, epochs=1, gnn=(16,), jsmlp=(16,),
            workers=1)
G = sd.Dihedral(4)


def test_collect_mixed_log_probs_equal_single_point_batches() -> None:
    """Every transition of a mixed batch is scored at its own point exactly as in a batch of that point alone."""
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    points = [G.trivial, G.trivial, G.trivial, G.subgroup("K_0")]
    sampler = make_sampler(cfg, agent)
    try:
        torch.manual_seed(0)
        mixed = collect_mixed(sampler, points, cfg, seed=5)
        torch.manual_seed(0)
        parts = [sampler.collect(G.trivial, seed=5, batch_size=120), sampler.collect(G.subgroup("K_0"), seed=6,
                                                                                     batch_size=40)]
    finally:
        sampler.close()
    assert [(p, n, e) for p, n, e in mixed.mix] == [(q.point, len(q), len(q.episodes)) for q in parts]
    assert mixed.episode_points() == [G.trivial] * len(parts[0].episodes) + [G.subgroup("K_0")] * len(parts[1].episodes)
    with torch.no_grad():
        together = minibatch_log_prob(agent, mixed, torch.arange(len(mixed)), cfg)
        alone = torch.cat([minibatch_log_prob(agent, q, torch.arange(len(q)), cfg) for q in parts])
    assert torch.equal(together, alone)
    assert torch.allclose(together, mixed.log_prob, atol=1e-5)  # the stored log-probs: PPO's first ratio is 1
    assert all(sd.is_symmetric(D, p) for D, p in zip(mixed.built, mixed.episode_points()))


def test_a_one_point_assignment_is_an_ordinary_batch() -> None:
    cfg = TrainConfig(**TINY)
    sampler = make_sampler(cfg, make_agent(cfg))
    try:
        torch.manual_seed(0)
        a = collect_mixed(sampler, [G.trivial] * 4, cfg, seed=3)
        torch.manual_seed(0)
        b = sampler.collect(G.trivial, seed=3)
    finally:
        sampler.close()
    assert a.mix == () and torch.equal(a.log_prob, b.log_prob) and a.rewards.tolist() == b.rewards.tolist()
    assert RolloutBatch.mixed([b]) is b


def test_the_duel_default_trains_mixed_batches_and_reports_every_point(tmp_path: Path) -> None:
    cfg = TrainConfig(**{**TINY, "num_envs": 10, "batch_size": 200, "minibatch_size": 100}, timesteps=800,
                      search_horizon=20)  # screening for 3 of the 20 planned iterations, a slot for every point
    assert cfg.search == "duel" and make_search(cfg).preset == "duel"
    records = train(cfg, tmp_path / "run", progress=False)
    first = records[0]
    assert set(first["points"]) == {p.name for p in [G.trivial, *G.subgroups()]}  # screening: every subgroup
    assert sum(n for n, _, _ in first["points"].values()) == first["batch_transitions"]
    assert sum(e for _, e, _ in first["points"].values()) == first["episodes"]
    assert all(r["designs_symmetric"] for r in records)
    state = load_checkpoint(tmp_path / "run" / "checkpoint.pt")["search"]
    assert state["settings"]["preset"] == "duel" and state["settings"]["horizon"] == 20


def test_a_config_from_before_presets_means_the_greedy_rule() -> None:
    saved = TrainConfig.from_dict({"estimator": "trend", "epsilon": 0.01, "trend_window": 100})
    assert saved.search == "greedy"
    a, b = make_search(saved), make_search(TrainConfig(search="trend"))
    same = {"preset": "trend", "horizon": 0, "evaluation_episodes": 0}  # (the last is used by "neighbours" only)
    assert {**a.state_dict()["settings"], **same} == {**b.state_dict()["settings"], **same}
    assert TrainConfig().search == "duel" and TrainConfig(estimator="ema").search == "greedy"


def test_search_config_errors() -> None:
    import pytest

    with pytest.raises(ValueError, match="TrainConfig.search must be one of"):
        TrainConfig(search="duel2")
    with pytest.raises(ValueError, match="TrainConfig.estimator applies to search = 'greedy'"):
        TrainConfig(search="paper", estimator="ema")
    with pytest.raises(ValueError, match="search_horizon"):
        TrainConfig(search_horizon=-1)


def test_the_search_methods() -> None:
    from sard.methods import method_overrides

    for method, preset in [("sard", "duel"), ("sard-trend", "trend"), ("sard-paper", "paper"),
                           ("sard-published", "published"), ("sard-up", "duel")]:
        search = make_search(TrainConfig(**method_overrides(method)))
        assert search.preset == preset
    assert make_search(TrainConfig(**method_overrides("sard-up"))).direction == "up"
    import pytest

    with pytest.raises(ValueError, match="search_direction applies to search = 'duel'"):
        TrainConfig(search="trend", search_direction="up")
