"""The symmetry search under a simulated training curve: which estimators find the best point while
returns rise.

The simulated mean return of a batch at iteration ``t`` under the point ``p`` is ``growth(t) + quality(p) + noise``:
``growth(t) = 60 (1 - exp(-t / 100))`` (concave, like a learning curve: 0.6 per iteration at first, much more than the
quality gap of 1 between neighbours), ``quality(p) = -(lattice distance from p to H_{2,0})`` and Gaussian noise of
standard deviation ``0.2`` (``1.0`` for the 5x test). An evaluation of ``"neighbours"`` is drawn from the same
function (as many episodes as a training batch, so the same noise).
"""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import pytest

from symdesign.groups import Dihedral
from symdesign.lattice import Lattice, Point, SymmetrySpace
from symdesign.search import SymmetrySearch

G4 = Dihedral(4)
SPACE = SymmetrySpace(G4, K=1)
BEST = G4.subgroup("H_{2,0}")
QUALITY = {H: -float(d) for H, d in
           nx.single_source_shortest_path_length(Lattice.of(G4).graph.to_undirected(), BEST).items()}
SEEDS, ITERATIONS, NOISE = 20, 300, 0.2


def simulated_return(point: Point, t: int, noise: float, rng: np.random.Generator) -> float:
    """The simulated mean return of a batch (or an evaluation) under ``point`` at iteration ``t``."""
    return 60.0 * (1.0 - math.exp(-t / 100.0)) + QUALITY[point] + noise * float(rng.standard_normal())


def simulate(estimator: str, seed: int, noise: float, iterations: int = ITERATIONS) -> tuple[bool, int | None]:
    """One run from the trivial group: (ended at the best point, first iteration at it or None)."""
    rng = np.random.default_rng(seed + 10_000)
    search = SymmetrySearch(SPACE, epsilon=0.01, seed=seed, estimator=estimator)
    first = None
    for t in range(iterations):
        search.report(search.current, simulated_return(search.current, t, noise, rng))
        for p in search.evaluation_due():
            search.report_evaluation(p, simulated_return(p, t, noise, rng))
        if search.step() == BEST and first is None:
            first = t + 1
    return search.current == BEST, first


def fraction_at_best(estimator: str, noise: float) -> float:
    hits = [simulate(estimator, seed, noise)[0] for seed in range(SEEDS)]
    return sum(hits) / SEEDS


def test_quality_peaks_at_one_subgroup():
    assert max(QUALITY, key=QUALITY.get) == BEST and sorted(QUALITY.values())[-2] == -1.0
    assert len(QUALITY) == len(SPACE.points) == 10


def test_estimators_find_the_best_point():
    fractions = {e: fraction_at_best(e, NOISE) for e in ("latest", "ema", "trend", "neighbours")}
    print("at the best point after 300 iterations (noise 0.2):", fractions)
    assert fractions["trend"] >= 18 / 20
    assert fractions["neighbours"] >= 18 / 20


@pytest.mark.parametrize("scale", [5])
def test_estimators_under_more_noise(scale):
    fractions = {e: fraction_at_best(e, scale * NOISE) for e in ("latest", "ema", "trend", "neighbours")}
    print(f"at the best point after 300 iterations (noise {scale * NOISE}):", fractions)
    assert max(fractions.values()) >= 0.75
