"""Benchmark: the NGE adapter's two figures of issue 5.

1. Mutation plus projection of a population of 1,024 designs (target: under 0.5 s), at a subgroup and at a midpoint,
   against the same mutations with the maps called design by design (the unbatched baseline, same run).
2. The loop's own overhead per generation (selection, mutation, maps, bookkeeping, history and an atomic checkpoint;
   evaluation excluded) on a population of 64 (target: under 5% of a 1 s evaluation, i.e. 50 ms). It is measured
   directly, not by sleeping: serially, the time inside ``evaluate`` is clocked and subtracted from the
   generation's wall time; through a process pool, ``evaluate`` returns at once, so the wall time is all overhead
   (submission, pickling and collection included).

Run: ``python benchmarks/bench_nge.py``. Asserts nothing; every ratio is against a baseline measured in this run.
"""

from __future__ import annotations

import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from pathlib import Path

import numpy as np

import symdesign as sd
from symdesign.adapters.nge import (
    Evolution,
    EvolutionConfig,
    MutationConfig,
    TargetFitness,
    mutate,
    mutate_population,
    random_population,
)
from symdesign.search import SymmetrySearch

G = sd.Dihedral(4)
FIT = TargetFitness.radial(G, depth=3)


def best_of(fn, repeat: int = 5) -> float:
    """Best-of-``repeat`` seconds of one call (after one warm-up call)."""
    fn()
    out = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out = min(out, time.perf_counter() - t0)
    return out


class Clocked:
    """``evaluate`` wrapped to add up the seconds spent inside it."""

    def __init__(self, evaluate) -> None:
        self.evaluate, self.seconds = evaluate, 0.0

    def __call__(self, design, inherited):
        t0 = time.perf_counter()
        out = self.evaluate(design, inherited)
        self.seconds += time.perf_counter() - t0
        return out


def instant(design, inherited) -> float:
    """An evaluation that costs nothing (for the process-pool overhead)."""
    return float(len(design))


def bench_mutation() -> None:
    print("1. mutation + projection of 1,024 designs (target < 0.5 s)")
    grow = MutationConfig((0.6, 0.0, 0.4), max_depth=4, max_children=2)
    K0, H20 = G.subgroup("K_0"), G.subgroup("H_{2,0}")
    for point in (G.trivial, K0, sd.Midpoint(K0, H20, Fraction(1, 3))):
        population = random_population(G, 1024, seed=0, point=point, config=grow, mutations=12)
        nodes = np.mean([len(D) for D in population])
        rng = np.random.default_rng(0)
        batched = best_of(lambda P=population, p=point, r=rng: mutate_population(P, p, r))
        single = best_of(lambda P=population, p=point, r=rng: [mutate(D, p, r) for D in P], repeat=3)
        print(f"   {point.name:<22} {nodes:5.1f} nodes/design: batched {batched * 1e3:7.1f} ms "
              f"({batched / 0.5:5.1%} of the 0.5 s target); design by design {single * 1e3:7.1f} ms "
              f"(batched is {single / batched:4.1f}x faster)")


def overhead_serial(folder: Path, generations: int = 10) -> tuple[float, float]:
    evaluate = Clocked(FIT)
    search = SymmetrySearch(sd.SymmetrySpace(G, K=3), epsilon=0.1, seed=0)
    evo = Evolution(evaluate, random_population(G, 64, seed=0), EvolutionConfig(seed=0), search=search,
                    checkpoint=folder / "ck.json", history=folder / "history.jsonl")
    evo.step()
    per_generation = []
    for _ in range(generations):
        evaluate.seconds = 0.0
        t0 = time.perf_counter()
        evo.step()
        per_generation.append(time.perf_counter() - t0 - evaluate.seconds)
    mutation = best_of(lambda: mutate_population(evo.population[:32], evo.point, np.random.default_rng(0)))
    return float(np.median(per_generation)), mutation


def overhead_pool(folder: Path, generations: int = 10) -> float:
    with ProcessPoolExecutor(max_workers=2) as pool:
        search = SymmetrySearch(sd.SymmetrySpace(G, K=3), epsilon=0.1, seed=0)
        evo = Evolution(instant, random_population(G, 64, seed=0), EvolutionConfig(seed=0), search=search,
                        executor=pool, checkpoint=folder / "ck.json", history=folder / "history.jsonl")
        evo.step()
        per_generation = []
        for _ in range(generations):
            t0 = time.perf_counter()
            evo.step()
            per_generation.append(time.perf_counter() - t0)
    return float(np.median(per_generation))


def bench_overhead() -> None:
    print("2. loop overhead per generation, population 64, cull-and-refill (32 children), SARD search, "
          "checkpoint + history (target < 5% of a 1 s evaluation = 50 ms)")
    with tempfile.TemporaryDirectory() as tmp:
        serial, mutation = overhead_serial(Path(tmp))
    with tempfile.TemporaryDirectory() as tmp:
        pool = overhead_pool(Path(tmp))
    print(f"   serial executor:      {serial * 1e3:6.2f} ms = {serial / 1.0:6.2%} of a 1 s evaluation "
          f"(of which mutating the 32 children: {mutation * 1e3:5.2f} ms)")
    print(f"   process pool (2):     {pool * 1e3:6.2f} ms = {pool / 1.0:6.2%} of a 1 s evaluation "
          f"(submission and collection included; {pool / serial:4.1f}x the serial overhead)")


if __name__ == "__main__":
    bench_mutation()
    bench_overhead()
