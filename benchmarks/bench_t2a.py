"""Benchmark: Transform2Act's policy unwrapped and wrapped by ``T2APolicy``, per stage, one state and 80 states.

Run: ``python benchmarks/bench_t2a.py``. The network is Transform2Act-sized (three ``graph_conv`` layers of 64 and
an MLP of 128, 128 per stage; ``tests/adapters/t2a_shapes.py``'s stand-in in Transform2Act's shape), float64 as
Transform2Act trains, one torch thread, CPU time of this process. The states come from episodes of the Ant-shaped
environment (5 skeleton steps, as Transform2Act's Ant) sampled by the wrapped policy at a midpoint of
``SymmetrySpace(Dih_4 cross, K=3)``; a minibatch holds one stage's states, as Transform2Act's ``batch_design``
minibatches do. ``select_action`` is timed on one state (a sampler step, the check included), ``get_log_prob`` on
one state and on 80 (a PPO minibatch, with gradients on). Both columns of a row come from the same run.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch
from _timing import timeit

import symdesign as sd
from symdesign.adapters.transform2act import AttributeLayout, T2APolicy

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "adapters"))
import t2a_shapes  # noqa: E402 - the Transform2Act-shaped stand-ins live with the tests

torch.set_num_threads(1)
torch.set_default_dtype(torch.float64)
STAGES = ("skeleton", "attributes", "execution")


def collect(agent: t2a_shapes.Transform2ActAgent, per_stage: int) -> dict[int, list[tuple[list, torch.Tensor]]]:
    """``per_stage`` (state, action) pairs of each stage, from whole episodes sampled by the wrapped policy."""
    out: dict[int, list] = {0: [], 1: [], 2: []}
    with torch.no_grad():
        while min(len(v) for v in out.values()) < per_stage:
            state, done = agent.env.reset(), False
            while not done:
                x = agent.tensorfy([state])
                action = agent.policy_net.select_action(x)
                out[int(state[2][0])].append((x[0], action))
                state, _, done, _ = agent.env.step(action.numpy().astype(np.float64))
    rng = np.random.default_rng(0)
    return {k: [v[i] for i in rng.choice(len(v), per_stage, replace=False)] for k, v in out.items()}


def main() -> None:
    cfg = t2a_shapes.Config("ant")
    cfg.skel_transform_nsteps, cfg.exec_steps = 5, 20
    cfg.policy_specs = {"gnn": (64, 64, 64), "mlp": (128, 128)}
    torch.manual_seed(0)
    agent = t2a_shapes.Transform2ActAgent(cfg, torch.float64, torch.device("cpu"), 0, 1)
    net = agent.policy_net
    G = sd.Dihedral(4, layout="cross")
    point = next(p for p in sd.SymmetrySpace(G, K=3).points
                 if isinstance(p, sd.Midpoint) and sd.point_endpoints(p)[0].order > 1)
    wrapped = T2APolicy(net, G, AttributeLayout((2, 3, 4), (0, 1)), point=point)
    agent.policy_net = wrapped
    states = collect(agent, 80)
    sizes = [len(x[4]) for x, _ in states[1]]
    print(f"point {point.name}; attribute-stage designs of {min(sizes)} to {max(sizes)} bodies "
          f"(mean {np.mean(sizes):.1f}); times in ms (CPU, one thread), wrapped / unwrapped")
    print("| stage | call | states | unwrapped | wrapped | ratio |\n| --- | --- | --- | --- | --- | --- |")
    for code, stage in enumerate(STAGES):
        for call, n in (("select_action", 1), ("get_log_prob", 1), ("get_log_prob", 80)):
            x = [s for s, _ in states[code][:n]]
            a = [act for _, act in states[code][:n]]
            if call == "select_action":
                def run(policy, x=x):
                    with torch.no_grad():
                        return policy.select_action(x)
            else:
                def run(policy, x=x, a=a):
                    return policy.get_log_prob(x, a)
            t_net = timeit(lambda run=run: run(net), repeat=9, number=5 if n == 80 else 40)
            t_wrap = timeit(lambda run=run: run(wrapped), repeat=9, number=5 if n == 80 else 40)
            print(f"| {stage} | {call} | {n} | {1e3 * t_net:.3f} | {1e3 * t_wrap:.3f} | {t_wrap / t_net:.2f}x |")


if __name__ == "__main__":
    main()
