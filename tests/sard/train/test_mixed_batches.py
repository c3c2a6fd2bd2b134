"""Mixed batches: the search assigns a point per environment slot, the sampler runs every environment at its point
in one pass to one threshold, PPO scores every design at its own point, and the search gets every episode's return
with its point."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

import symdesign as sd
from sard.config import TrainConfig
from sard.policies import EpisodeStage
from sard.ppo import minibatch_log_prob
from sard.sampler import RolloutBatch
from sard.train import collect_mixed, load_checkpoint, make_agent, make_search, train
from sard.workers import make_sampler

TINY = dict(num_envs=4, batch_size=160, minibatch_size=80, max_episode_steps=20, epochs=1, gnn=(16,), jsmlp=(16,),
            workers=1)
G = sd.Dihedral(4)


def test_collect_mixed_scores_every_transition_at_its_own_point() -> None:
    """A mixed batch comes back grouped by point; every transition is scored at its own point exactly as stored
    (PPO's first ratio is 1), and at another point it is not; every episode's design is symmetric at its point."""
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    points = [G.trivial, G.subgroup("K_0"), G.trivial, G.subgroup("K_0")]
    sampler = make_sampler(cfg, agent)
    try:
        torch.manual_seed(0)
        mixed = collect_mixed(sampler, points, cfg, seed=5)
    finally:
        sampler.close()
    assert [p for p, _, _ in mixed.mix] == [G.trivial, G.subgroup("K_0")]
    assert sum(n for _, n, _ in mixed.mix) == len(mixed) and sum(e for _, _, e in mixed.mix) == len(mixed.episodes)
    steps = cfg.skeleton_steps + 1  # each part holds its episodes' design and control steps, and only those
    for (p, n, e), start in zip(mixed.mix, (0, mixed.mix[0][1])):
        part = [ep for ep, q in zip(mixed.episodes, mixed.episode_points()) if q == p]
        assert len(part) == e and n == sum(ep.length + steps for ep in part)
        nxt = mixed.next_index[start:start + n]
        assert ((nxt == -1) | ((nxt > np.arange(start, start + n)) & (nxt < start + n))).all()
    with torch.no_grad():
        together = minibatch_log_prob(agent, mixed, torch.arange(len(mixed)), cfg)
        swapped = minibatch_log_prob(agent, mixed.grouped([G.trivial] * len(mixed), mixed.episode_points(),
                                                          mixed.episode_points()), torch.arange(len(mixed)), cfg)
    assert torch.allclose(together, mixed.log_prob, atol=1e-5)
    design = mixed.states.stage != EpisodeStage.CONTROL
    k0 = torch.tensor([q == G.subgroup("K_0") for q in mixed.transition_points()])
    assert not torch.allclose(swapped[design & k0], mixed.log_prob[design & k0], atol=1e-3)
    assert all(sd.is_symmetric(D, p) for D, p in zip(mixed.built, mixed.episode_points()))
    assert all(sd.is_symmetric(e.design, p) for e, p in zip(mixed.episodes, mixed.episode_points()))


def test_a_mixed_batch_overshoots_its_threshold_as_one_point_does() -> None:
    """One pass to one threshold: after it, each environment finishes at most the episode it is in (the sampler's
    rule), however many points share the batch (collected one point after another, each part overshot its share)."""
    cfg = TrainConfig(**{**TINY, "num_envs": 10, "batch_size": 200, "minibatch_size": 100})
    points = list(dict.fromkeys([G.trivial, *G.subgroups()]))
    assert len(points) == cfg.num_envs  # every subgroup of Dih_4, one environment each, as screening gives them
    sampler = make_sampler(cfg, make_agent(cfg))
    try:
        torch.manual_seed(0)
        mixed = collect_mixed(sampler, points, cfg, seed=1)
    finally:
        sampler.close()
    one_episode = cfg.skeleton_steps + 1 + cfg.max_episode_steps
    assert cfg.batch_size <= len(mixed) < cfg.batch_size + cfg.num_envs * one_episode
    assert [p for p, _, _ in mixed.mix] == points and all(e >= 1 for _, _, e in mixed.mix)


def test_collect_mixed_errors() -> None:
    import pytest

    cfg = TrainConfig(**TINY)
    sampler = make_sampler(cfg, make_agent(cfg))
    try:
        with pytest.raises(ValueError, match=r"points must give one point per environment slot \(cfg.num_envs = 4\)"):
            collect_mixed(sampler, [G.trivial] * 3, cfg, seed=0)
        with pytest.raises(ValueError, match="point must be one point or one per environment"):
            sampler.collect([G.trivial] * 5, seed=0)
    finally:
        sampler.close()


def test_grouped_errors() -> None:
    import pytest

    cfg = TrainConfig(**TINY)
    sampler = make_sampler(cfg, make_agent(cfg))
    try:
        batch = sampler.collect(G.trivial, seed=0)
    finally:
        sampler.close()
    with pytest.raises(ValueError, match=f"transition_points must give {len(batch)} points"):
        batch.grouped([G.trivial], batch.episode_points(), batch.episode_points())
    with pytest.raises(ValueError, match="built_points must give"):
        batch.grouped(batch.transition_points(), batch.episode_points(), [])
    assert batch.grouped(batch.transition_points(), batch.episode_points(), batch.episode_points()).mix == ()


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
    assert RolloutBatch.cat([b]) is b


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
