"""Benchmark of the training pipeline (examples/sard: sampler, PPO update, the SARD loop), each stage against a
baseline measured in the same run, on LocomotionFlat, float32, one torch thread.

Run from the repository root::

    PYTHONPATH=examples .venv/bin/python benchmarks/bench_train.py [--quick]

Stages and the figures printed (issue 8's targets in brackets):

1. bare vectorised env: ``SardVectorEnv.step`` with random actions on the sampled designs (no policy), env steps/s;
2. sampling with the policy in the loop (``Sampler.collect``, 32 and 64 envs, one batched forward per step, design
   steps and redesigns included), env steps/s [>= 5,000] and its ratio to stage 1;
3. one PPO epoch (``ppo_update``) against the bare forward + backward of the same networks on the same minibatches
   (each tower's forward on its rows, value forward, backward of a scalar), seconds and ratio [<= 1.5];
4. end to end (``train``: sampling, GAE, updates, metrics, checkpoints): the CPU default for 3 iterations and the
   paper's Table 5 settings for 1 iteration (50,000 steps, 10 epochs), transitions/s [>= 1,500 and >= 390].
"""

from __future__ import annotations

import argparse
import tempfile
import time

import numpy as np
import torch

from sard.config import TrainConfig
from sard.policies import Stage, adjacency
from sard.ppo import gae, make_optimiser, ppo_update, rollout_values
from sard.sampler import RolloutBatch, Sampler
from sard.train import make_agent, make_search, train


def bare_env(sampler: Sampler, ticks: int) -> float:
    """Env steps/s of the sampler's vectorised env with random actions."""
    venv = sampler.venv
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (ticks, *venv.action_space.shape))
    t = time.perf_counter()
    for a in actions:
        venv.step(a)
    return ticks * venv.num_envs / (time.perf_counter() - t)


def sampling(cfg: TrainConfig) -> tuple[Sampler, RolloutBatch, float, float]:
    """Collect two batches (the first warms the compile cache up); env steps/s and transitions/s of the second."""
    agent = make_agent(cfg)
    sampler = Sampler(cfg, agent)
    point = make_search(cfg).current
    sampler.collect(point, seed=0)
    t = time.perf_counter()
    rollout = sampler.collect(point, seed=1)
    dt = time.perf_counter() - t
    return sampler, rollout, rollout.env_steps / dt, len(rollout) / dt


def bare_forward_backward(sampler: Sampler, rollout: RolloutBatch, perm: torch.Tensor, size: int) -> float:
    """Seconds for the towers' forward + backward over the minibatches of ``perm`` (no PPO, no symmetry maps)."""
    agent = sampler.agent
    towers = {Stage.CONTROL: agent.control_tower, Stage.SKELETON: agent.skeleton_tower,
              Stage.ATTRIBUTE: agent.attribute_tower}
    t = time.perf_counter()
    for k in range(0, len(perm), size):
        states = rollout.states[perm[k:k + size]]
        loss = agent.value(states).sum()
        for stage, tower in towers.items():
            st = states[torch.nonzero(states.stage == stage).squeeze(1)]
            if len(st):
                loss = loss + tower(agent.inputs(st), adjacency(st)).sum()
        agent.zero_grad()
        loss.backward()
    return time.perf_counter() - t


def update_vs_bare(cfg: TrainConfig, sampler: Sampler, rollout: RolloutBatch) -> tuple[float, float]:
    """One PPO epoch and the bare passes on the same minibatches (the same permutation)."""
    agent = sampler.agent
    values, boot = rollout_values(agent, rollout)
    adv, ret = gae(rollout.rewards, values, rollout.next_index, rollout.terminated, rollout.bootstrap_index, boot,
                   cfg.gamma, cfg.gae_lambda)
    one = TrainConfig(**{**cfg.to_dict(), "epochs": 1, "gnn": cfg.gnn, "jsmlp": cfg.jsmlp})
    optimiser = make_optimiser(agent, one)
    torch.manual_seed(0)
    perm = torch.randperm(len(rollout))
    bare_forward_backward(sampler, rollout, perm, cfg.minibatch_size)  # warm-up
    bare = bare_forward_backward(sampler, rollout, perm, cfg.minibatch_size)
    torch.manual_seed(0)
    t = time.perf_counter()
    rv = rollout_values(agent, rollout)
    gae(rollout.rewards, rv[0], rollout.next_index, rollout.terminated, rollout.bootstrap_index, rv[1], cfg.gamma,
        cfg.gae_lambda)
    ppo_update(agent, optimiser, rollout, adv, ret, one)
    return time.perf_counter() - t, bare


def end_to_end(cfg: TrainConfig) -> float:
    """Transitions/s of ``train`` over the whole run (wall clock, setup excluded)."""
    with tempfile.TemporaryDirectory() as out:
        records = train(cfg, out, progress=False)
    return records[-1]["total_steps"] / records[-1]["wall_seconds"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="skip the Table 5 end-to-end run")
    args = parser.parse_args()
    torch.set_num_threads(1)
    cpu = TrainConfig()
    print(f"CPU default: {cpu.num_envs} envs, batch {cpu.batch_size}, minibatch {cpu.minibatch_size}, "
          f"{cpu.epochs} epochs, episodes of {cpu.max_episode_steps} steps; torch threads 1")
    for envs in (32, 64):
        cfg = TrainConfig(num_envs=envs)
        sampler, rollout, env_rate, rate = sampling(cfg)
        bare = bare_env(sampler, 200)
        print(f"[sampling {envs} envs] policy in the loop {env_rate:,.0f} env steps/s ({rate:,.0f} transitions/s, "
              f"{rollout.design_steps} of {len(rollout)} design steps, {len(rollout.episodes)} episodes); bare "
              f"vectorised env {bare:,.0f} env steps/s; ratio {env_rate / bare:.2f}  [target >= 5,000]")
        if envs == 32:
            upd, bare_fb = update_vs_bare(cfg, sampler, rollout)
            print(f"[update] one PPO epoch over {len(rollout)} transitions in minibatches of {cfg.minibatch_size}: "
                  f"{upd:.2f} s (values + GAE + update); bare forward + backward {bare_fb:.2f} s; ratio "
                  f"{upd / bare_fb:.2f}  [target <= 1.5]")
        sampler.close()
    rate = end_to_end(TrainConfig(timesteps=3 * cpu.batch_size))
    print(f"[end to end, CPU default, 3 iterations] {rate:,.0f} transitions/s  [target >= 1,500]")
    if not args.quick:
        rate = end_to_end(TrainConfig.paper(timesteps=50_000))
        print(f"[end to end, Table 5, 1 iteration of 50,000 steps, 10 epochs] {rate:,.0f} transitions/s  "
              f"[target >= 390]")


if __name__ == "__main__":
    main()
