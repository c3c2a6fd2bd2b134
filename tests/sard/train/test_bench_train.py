"""The throughput benchmark's recorder (benchmarks/bench_train.py): one entry per training iteration, mixed
batches included, and every episode recorded once."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from sard.config import TrainConfig

BENCH = Path(__file__).resolve().parents[3] / "benchmarks" / "bench_train.py"


def _load():
    spec = importlib.util.spec_from_file_location("bench_train", BENCH)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_run_training_records_one_entry_per_batch_mixed_or_not():
    bench = _load()
    # the duel screens candidates in these iterations: 4 sampler calls in 3 batches (one batch has two points)
    cfg = TrainConfig(num_envs=4, batch_size=120, minibatch_size=120, epochs=1, max_episode_steps=12, workers=1,
                      timesteps=360, search_horizon=3)
    run = bench.run_training(cfg)
    assert run["iterations"] == 3
    assert len(run["sample_wall"]) == len(run["sample_cpu"]) == len(run["update"]) == 3
    assert sum(length for _, length in run["episodes"]) == sum(run["env_steps"])
