"""Does ``torch.compile`` speed up the policy towers on a CPU? Eager against compiled, measured in the same run.

One :class:`sard.policies.Tower` of the CPU default (GraphConv 64-64-64, joint-specialised MLP 128-128) on a
minibatch of the CPU default (2,048 designs of 13 nodes, each a chain: the sparse CSR adjacency the pipeline uses),
forward and backward. Three variants, measured in turns: eager; ``torch.compile`` of the joint MLP only (the sparse
GraphConv stays eager); ``torch.compile`` of the whole tower (dynamo breaks the graph at the sparse matmul). A
compile that fails (no C++ compiler, an unsupported op) is reported with its reason and the variant is skipped.

Run from the repository root::

    .venv/bin/python benchmarks/bench_compile.py [--threads 1] [--repeat 10]

The pipeline keeps the eager towers: on this project's 2-core machine neither compiled variant was faster (see
docs/scaling.md).
"""

from __future__ import annotations

import argparse
import os
import time
import warnings
from collections.abc import Callable

import torch

from sard.policies import Tower

B, P, IN = 2048, 13, 40


def chain_adjacency(batch: int, nodes: int) -> torch.Tensor:
    """The flattened batch's adjacency of ``batch`` chains of ``nodes`` nodes, both ways, as sparse CSR."""
    src = torch.arange(batch * nodes).reshape(batch, nodes)[:, 1:].reshape(-1)
    row, col = torch.cat([src, src - 1]), torch.cat([src - 1, src])
    n = batch * nodes
    order = torch.argsort(row * n + col)
    crow = torch.zeros(n + 1, dtype=torch.int64)
    crow[1:] = torch.cumsum(torch.bincount(row, minlength=n), 0)
    with warnings.catch_warnings():  # "sparse CSR support is in beta"
        warnings.simplefilter("ignore")
        return torch.sparse_csr_tensor(crow, col[order], torch.ones(len(row)), size=(n, n))


def step_seconds(tower: Callable[..., torch.Tensor], x: torch.Tensor, adj: torch.Tensor, repeat: int) -> float:
    """Mean seconds of one forward and backward (after 3 warm-up calls, which include any compile)."""
    for _ in range(3):
        tower(x, adj).sum().backward()
    t0 = time.perf_counter()
    for _ in range(repeat):
        tower(x, adj).sum().backward()
    return (time.perf_counter() - t0) / repeat


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    parser.add_argument("--repeat", type=int, default=10, help="timed calls per variant and round")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    x, adj = torch.randn(B, P, IN), chain_adjacency(B, P)
    variants: dict[str, Callable[..., torch.Tensor]] = {"eager": Tower(IN, (64, 64, 64), (128, 128), P)}
    for name, compile_whole in (("compiled MLP", False), ("compiled tower", True)):
        tower = Tower(IN, (64, 64, 64), (128, 128), P)
        t0 = time.perf_counter()
        try:
            if compile_whole:
                tower = torch.compile(tower, dynamic=False)
            else:
                tower.mlp = torch.compile(tower.mlp, dynamic=False)
            tower(x, adj).sum().backward()
        except Exception as exc:  # the fallback: report and keep eager
            print(f"{name}: torch.compile failed ({type(exc).__name__}: {str(exc)[:160]}); skipped")
            continue
        print(f"{name}: first call (compile included) {time.perf_counter() - t0:.1f} s")
        variants[name] = tower
    print("load average " + ", ".join(f"{v:.2f}" for v in os.getloadavg()))
    best = dict.fromkeys(variants, float("inf"))
    for _ in range(2):  # in turns, so a change of the machine's load hits every variant alike
        for name, f in variants.items():
            best[name] = min(best[name], step_seconds(f, x, adj, args.repeat))
    for name, seconds in best.items():
        print(f"{name:15s} {seconds * 1e3:7.1f} ms forward + backward   {best['eager'] / seconds:5.2f}x eager")


if __name__ == "__main__":
    main()
