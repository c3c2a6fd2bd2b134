"""Benchmark of the training pipeline (examples/sard) on LocomotionFlat: the old configuration (one process, one
torch thread: ``workers = 1, threads = 1``) against the new default (``workers = 2`` rollout worker processes, the
learner's ``threads``), measured in the same run, with the ratios.

Run from the repository root::

    .venv/bin/python benchmarks/bench_train.py [--repeat 2] [--scaling] [--ray]

Figures (issue 14's targets in brackets):

1. sampling with the policy in the loop (the sampler's ``collect`` of a CPU-default batch, 32 envs, design steps and
   redesigns included, every episode finished), env steps/s of each configuration and the ratio [>= 5,000 env
   steps/s];
2. one PPO update (values, GAE, ``epochs`` epochs) of the same batch, seconds and the ratio;
3. end to end (``train``, 3 iterations of the CPU default: sampling, updates, metrics, checkpoints), transitions/s
   and the ratio [>= 2x];
4. ``--scaling``: sampling with 1 and 2 local workers (and ``--ray``: 1 and 2 Ray actors on a local cluster), env
   steps/s and the efficiency (rate / (workers x the one-worker rate)); the bytes sent per iteration (weights to
   every worker, the batch back) and the time of one weight broadcast (``ray.put`` of the state dict).

Each figure is the best of ``--repeat`` measurements, the configurations measured in turns (the machine may be
shared: the load average is printed).
"""

from __future__ import annotations

import argparse
import os
import pickle
import tempfile
import time

import torch

import symdesign as sd
from sard.config import TrainConfig
from sard.ppo import gae, make_optimiser, ppo_update, rollout_values
from sard.sampler import RolloutBatch
from sard.train import make_agent, train
from sard.workers import make_sampler

OLD = {"workers": 1, "threads": 1}


def load() -> str:
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def sampling(configs: list[TrainConfig], repeat: int) -> tuple[list[float], RolloutBatch]:
    """Best env steps/s of ``repeat`` batches of each configuration (after one warm-up batch each), measured in turns
    (so a change of the machine's load hits all alike), and the first configuration's last batch."""
    samplers = [make_sampler(cfg, make_agent(cfg)) for cfg in configs]
    point = sd.Dihedral(configs[0].n).trivial
    best = [0.0] * len(configs)
    first: RolloutBatch | None = None
    try:
        for sampler in samplers:
            sampler.collect(point, seed=0)
        for i in range(repeat):
            for k, sampler in enumerate(samplers):
                t = time.perf_counter()
                batch = sampler.collect(point, seed=1 + i)
                best[k] = max(best[k], batch.env_steps / (time.perf_counter() - t))
                first = batch if k == 0 else first
    finally:
        for sampler in samplers:
            sampler.close()
    return best, first


def update(cfg: TrainConfig, batch: RolloutBatch, threads: int, repeat: int) -> float:
    """Best seconds of one PPO update (values, GAE, ``cfg.epochs`` epochs) of ``batch`` with ``threads``."""
    before = torch.get_num_threads()
    torch.set_num_threads(threads)
    best = float("inf")
    try:
        for _ in range(repeat):
            agent = make_agent(cfg)
            optimiser = make_optimiser(agent, cfg)
            torch.manual_seed(0)
            t = time.perf_counter()
            values, boot = rollout_values(agent, batch)
            adv, ret = gae(batch.rewards, values, batch.next_index, batch.terminated, batch.bootstrap_index, boot,
                           cfg.gamma, cfg.gae_lambda)
            ppo_update(agent, optimiser, batch, adv, ret, cfg)
            best = min(best, time.perf_counter() - t)
    finally:
        torch.set_num_threads(before)
    return best


def end_to_end(configs: list[TrainConfig], repeat: int) -> list[float]:
    """Best transitions/s of ``train`` over a whole run (wall clock from its first iteration), in turns."""
    best = [0.0] * len(configs)
    for _ in range(repeat):
        for k, cfg in enumerate(configs):
            with tempfile.TemporaryDirectory() as out:
                records = train(cfg, out, progress=False)
            best[k] = max(best[k], records[-1]["total_steps"] / records[-1]["wall_seconds"])
    return best


def scaling(base: TrainConfig, repeat: int, ray_too: bool) -> None:
    """Sampling env steps/s with 1 and 2 workers per backend, the efficiency, bytes and broadcast time."""
    rows = [("local", 1), ("local", 2)] + ([("ray", 1), ("ray", 2)] if ray_too else [])
    configs = [TrainConfig(**{**base.to_dict(), "backend": backend, "workers": workers, "gnn": base.gnn,
                              "jsmlp": base.jsmlp}) for backend, workers in rows]
    rates, batch = sampling(configs[:2], repeat)
    # each Ray configuration on its own: an actor asks for one CPU, so 1 + 2 actors at once would wait forever for
    # a third CPU on a 2-core machine
    rates += [sampling([cfg], repeat)[0][0] for cfg in configs[2:]]
    for (backend, workers), rate in zip(rows, rates):
        print(f"[scaling] {backend:5s} {workers} worker(s): {rate:7,.0f} env steps/s, efficiency "
              f"{rate / (workers * rates[0]):.2f} (against one local worker)  ({load()})", flush=True)
    state = make_agent(base).state_dict()
    weights = len(pickle.dumps(state))
    print(f"[scaling] per iteration: weights {weights / 1e6:.2f} MB to every worker, the batch back "
          f"{len(pickle.dumps(batch)) / 1e6:.2f} MB ({len(batch)} transitions)")
    if ray_too:
        import ray

        t = time.perf_counter()
        for _ in range(10):
            ray.put(state)
        print(f"[scaling] one weight broadcast (ray.put of the state dict): {(time.perf_counter() - t) / 10 * 1e3:.1f} "
              f"ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=2, help="measurements per figure (the best is printed)")
    parser.add_argument("--scaling", action="store_true", help="also the scaling table (1 and 2 workers)")
    parser.add_argument("--ray", action="store_true", help="with --scaling: Ray actors too (the cluster extra)")
    args = parser.parse_args()
    new = TrainConfig()
    old = TrainConfig(**OLD)
    threads = new.threads or os.cpu_count() or 1
    print(f"CPU default: {new.num_envs} envs, batch {new.batch_size}, minibatch {new.minibatch_size}, {new.epochs} "
          f"epochs; old: 1 process, 1 thread; new: {new.workers} rollout workers, {threads} learner thread(s); "
          f"{os.cpu_count()} CPUs, {load()}", flush=True)
    (s_old, s_new), batch = sampling([old, new], args.repeat)
    print(f"[sampling] old {s_old:,.0f} env steps/s, new {s_new:,.0f} env steps/s; ratio {s_new / s_old:.2f}  "
          f"[target >= 5,000]  ({load()})", flush=True)
    u_old, u_new = update(old, batch, 1, args.repeat), update(new, batch, threads, args.repeat)
    print(f"[update] one PPO update of {len(batch)} transitions: old {u_old:.2f} s, new {u_new:.2f} s; ratio "
          f"{u_old / u_new:.2f}  ({load()})", flush=True)
    iterations = 3 * new.batch_size
    e_old, e_new = end_to_end([TrainConfig(**OLD, timesteps=iterations), TrainConfig(timesteps=iterations)],
                              args.repeat)
    print(f"[end to end, 3 iterations] old {e_old:,.0f} transitions/s, new {e_new:,.0f} transitions/s; ratio "
          f"{e_new / e_old:.2f}  [target >= 2]  ({load()})", flush=True)
    if args.scaling:
        scaling(new, args.repeat, args.ray)


if __name__ == "__main__":
    main()
