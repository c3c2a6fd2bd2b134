"""Benchmark: the symmetric distributions against the unwrapped ones on a ragged batch of 2,048 designs.

Run: ``python benchmarks/bench_distributions.py``. Ratios are against the unwrapped torch distributions measured in
the same run (sample + log_prob); CPU time of this process, one torch thread.
"""

from __future__ import annotations

import numpy as np
import torch
from _timing import timeit
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.distributions import SymmetricCategorical, SymmetricNormal

torch.set_num_threads(1)


def ragged_batch(num: int, rng: np.random.Generator, midpoints: bool) -> sd.DesignBatch:
    G = sd.Dihedral(4)
    S = sd.SymmetrySpace(G, K=3)
    shapes = []
    for k in range(1, 8):
        E = sd.DesignGraph(4)
        parent = (0,)
        for _ in range(k):
            parent = E.add_child(parent) if rng.random() < 0.5 else E.add_child((0,))
        shapes.append(sd.symmetrize(E, G.whole))
    points = [p for p in S.points if midpoints or isinstance(p, sd.Subgroup)]
    designs = [shapes[i] for i in rng.integers(0, len(shapes), size=num)]
    return sd.DesignBatch(designs, [points[i] for i in rng.integers(0, len(points), size=num)])


def bench(batch: sd.DesignBatch) -> dict[str, float]:
    """Seconds for sample + log_prob, plain and symmetric, on one packed batch."""
    N = batch.num_nodes
    logits, loc, scale = torch.randn(N, 3), torch.randn(N, 3), torch.rand(N, 3) + 0.5

    def plain_c():
        d = Categorical(logits=logits)
        d.log_prob(d.sample())

    def wrapped_c():
        d = SymmetricCategorical(Categorical(logits=logits), batch)
        d.log_prob(d.sample())

    def plain_v():
        d = Normal(loc, scale)
        d.log_prob(d.sample())

    def wrapped_v(validate=True):
        d = SymmetricNormal(Normal(loc, scale), batch, validate_args=validate)
        d.log_prob(d.sample())

    return {"plain_c": timeit(plain_c), "wrapped_c": timeit(wrapped_c), "plain_v": timeit(plain_v),
            "wrapped_v": timeit(wrapped_v), "wrapped_v_fast": timeit(lambda: wrapped_v(False))}


def main() -> None:
    rng = np.random.default_rng(0)
    for midpoints in (False, True):
        batch = ragged_batch(2048, rng, midpoints)
        t = bench(batch)
        label = "subgroups and midpoints" if midpoints else "subgroups only"
        print(f"2048 designs, {batch.num_nodes} nodes, {label} (per call, after the first):")
        print(f"  skeleton Categorical: plain {t['plain_c'] * 1e3:6.2f} ms, symmetric {t['wrapped_c'] * 1e3:6.2f} ms"
              f" -> {t['wrapped_c'] / t['plain_c']:4.1f}x")
        print(f"  vector Normal (3-D) : plain {t['plain_v'] * 1e3:6.2f} ms, symmetric {t['wrapped_v'] * 1e3:6.2f} ms"
              f" -> {t['wrapped_v'] / t['plain_v']:4.1f}x (validate_args=False: {t['wrapped_v_fast'] * 1e3:6.2f} ms"
              f" -> {t['wrapped_v_fast'] / t['plain_v']:4.1f}x)")


if __name__ == "__main__":
    main()
