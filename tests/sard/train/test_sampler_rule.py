"""The sampler's rule (every episode that starts in a batch finishes in it): unbiased values on a scripted env with
known episode lengths, complete episodes on the real env, and the real batch size in the metrics."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

import symdesign as sd
from sard.config import TrainConfig
from sard.observations import NODE_DIM, edge_index
from sard.sampler import Sampler, pool_size
from sard.train import make_agent, train


class ScriptedLengths:
    """A stand-in vectorised env: reward 1 per control step, each episode terminates after a length drawn
    uniformly from ``lo .. hi`` (mean return ``(lo + hi) / 2``); observations are zero but the design's layout."""

    def __init__(self, designs: list[sd.DesignGraph], lo: int, hi: int, seed: int, max_nodes: int, **_: object):
        self.num_envs, self.lo, self.hi = len(designs), lo, hi
        self.rng = np.random.default_rng(seed)
        self.left = np.zeros(self.num_envs, dtype=np.int64)
        P = max_nodes + 1
        D = designs[0]
        self.obs = {"nodes": np.zeros((self.num_envs, P, NODE_DIM), np.float32),
                    "global": np.zeros((self.num_envs, 16), np.float32),
                    "node_mask": np.zeros((self.num_envs, P), np.int8),
                    "edge_index": np.full((self.num_envs, 2, max_nodes), -1, np.int64)}
        self.obs["node_mask"][:, : len(D) + 1] = 1
        self.obs["edge_index"][:, :, : len(D)] = edge_index(D)

    def reset(self, *, seed: object = None, options: dict | None = None) -> tuple[dict, dict]:
        mask = (options or {}).get("reset_mask", np.ones(self.num_envs, dtype=bool))
        self.left[mask] = self.rng.integers(self.lo, self.hi + 1, int(np.sum(mask)))
        return self.obs, {}

    def step(self, actions: np.ndarray, active: np.ndarray) -> tuple:
        self.left[active] -= 1
        terminated = active & (self.left == 0)
        return self.obs, active.astype(np.float64), terminated, np.zeros(self.num_envs, dtype=bool), {}

    def close(self) -> None:
        pass


def test_the_value_of_a_point_is_the_mean_return_of_complete_episodes() -> None:
    lo, hi, batches = 1, 60, 100
    cfg = TrainConfig(design="ant", symmetry="none", num_envs=8, batch_size=480, minibatch_size=480,
                      max_episode_steps=1000, gnn=(8,), jsmlp=(8,), workers=1)
    sampler = Sampler(cfg, make_agent(cfg), make_env=lambda designs, **kw: ScriptedLengths(designs, lo, hi, 0, **kw))
    torch.manual_seed(0)
    values, per_batch = [], []
    for i in range(batches):
        batch = sampler.collect(sd.Dihedral(4).trivial, seed=i)
        assert len(batch) >= cfg.batch_size and sum(e.length for e in batch.episodes) == batch.env_steps
        assert all(e.terminated for e in batch.episodes) and len(batch.bootstrap_index) == 0
        values.append(np.mean([e.ret for e in batch.episodes]))  # what the training loop reports to the search
        per_batch.append(len(batch.episodes))
    sampler.close()
    true_mean = (lo + hi) / 2
    se = np.std(values, ddof=1) / np.sqrt(batches)
    print(f"mean value {np.mean(values):.3f} vs true {true_mean} (SE {se:.3f}, {np.mean(per_batch):.1f} episodes "
          f"per batch)")
    assert abs(np.mean(values) - true_mean) < 3 * se


def test_every_episode_of_a_real_batch_is_complete() -> None:
    cfg = TrainConfig(num_envs=4, batch_size=240, minibatch_size=80, max_episode_steps=30, workers=1)
    sampler = Sampler(cfg, make_agent(cfg))
    torch.manual_seed(0)
    batch = sampler.collect(sd.Dihedral(4).trivial, seed=0)
    sampler.close()
    assert len(batch) >= cfg.batch_size and len(batch.episodes) == len(batch.built) > cfg.num_envs
    assert sum(e.length for e in batch.episodes) == batch.env_steps
    assert batch.design_steps == len(batch.episodes) * (cfg.skeleton_steps + 1)
    # only the time limit truncates: one bootstrap per episode that ran its full length without terminating
    full = [e for e in batch.episodes if not e.terminated]
    assert all(e.length == cfg.max_episode_steps for e in full) and len(batch.bootstrap_index) == len(full)
    assert np.all(batch.terminated[batch.next_index < 0] | np.isin(np.flatnonzero(batch.next_index < 0),
                                                                  batch.bootstrap_index))


def test_the_metrics_log_the_real_batch_size_and_ppo_uses_all_of_it(tmp_path: Path) -> None:
    cfg = TrainConfig(num_envs=4, batch_size=240, minibatch_size=80, max_episode_steps=30, timesteps=240,
                      workers=1)
    (record,) = train(cfg, tmp_path, progress=False)
    assert record["batch_transitions"] == record["batch_env_steps"] + record["batch_design_steps"] >= 240
    assert record["minibatches"] == cfg.epochs * -(-record["batch_transitions"] // cfg.minibatch_size)
    assert record["workers_replaced"] == []
    assert json.loads((tmp_path / "metrics.jsonl").read_text())["batch_transitions"] == record["batch_transitions"]


def test_pool_size() -> None:
    assert pool_size(32, 32, 0, 0, 0, 8192, 128) == 32  # nothing ended yet: one design per environment
    assert pool_size(32, 32, 24, 4, 0, 8192, 2) == 2  # capped by most
    assert pool_size(0, 32, 0, 0, 0, 8192, 128) == 1  # never empty
    # 216 episodes' worth (200 ended + 32 half done) of 2,400 transitions: 11.1 each, 5,792 still needed
    assert pool_size(4, 32, 2400, 232, 200, 8192, 1000) == math.ceil(4 / 32 * 5792 / (2400 / 216))
    assert pool_size(32, 32, 9000, 432, 400, 8192, 128) == 1  # past the threshold: the least pool


def test_pool_size_errors() -> None:
    with pytest.raises(ValueError, match="num_envs"):
        pool_size(8, 4, 0, 0, 0, 100, 10)
    with pytest.raises(ValueError, match="ended"):
        pool_size(4, 4, 10, 2, 3, 100, 10)
    with pytest.raises(ValueError, match="most"):
        pool_size(4, 4, 0, 0, 0, 100, 0)
    with pytest.raises(ValueError, match="threshold"):
        pool_size(4, 4, 0, 0, 0, 0, 10)


@pytest.mark.parametrize("most", [2, 128])
def test_design_pools_are_handed_out_in_order_and_sized_to_the_batch(most: int) -> None:
    cfg = TrainConfig(num_envs=4, design_pool=most, batch_size=240, minibatch_size=80, max_episode_steps=30,
                      workers=1)
    sampler = Sampler(cfg, make_agent(cfg))
    pools, make = [], sampler._design_pool
    sampler._design_pool = lambda point, vec, k: pools.append(make(point, vec, k)) or pools[-1]
    torch.manual_seed(0)
    batch = sampler.collect(sd.Dihedral(4).trivial, seed=0)
    sampler.close()
    sizes = [p.size for p in pools]
    assert sizes[0] == min(cfg.num_envs, most) and max(sizes) <= most
    made = [D for p in pools for D in p.final]
    assert [len(p.final) for p in pools] == sizes
    assert batch.built == made[: len(batch.built)]  # every design used, in the order it was made
    assert len(made) - len(batch.built) < sizes[-1]  # only the last pool has designs left over
