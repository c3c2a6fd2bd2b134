"""The search presets on simulated learners fitted to the committed comparison runs (not a timed test).

A learner is simulated, not trained, so that every preset can be driven through the public API of
:class:`symdesign.SymmetrySearch` (``assign``, ``report_episodes``, ``evaluation_due``, ``report_evaluation``,
``step``) for 100+ paired seeds on several landscapes in seconds. The model and every parameter, with how it was
fitted (``fit`` reads ``benchmarks/paper/comparison/runs/LocomotionFlat``):

* **Progress.** The shared policy has a competence ``c_p`` at every point ``p`` of the space (iterations of
  Transform2Act-equivalent training). An iteration whose batch gives the share ``w_p`` of its episodes to ``p``
  raises every ``c_q`` by ``sum_p w_p rho**d(p, q)``, where ``d`` is the lattice distance in the K-midpoint space
  (steps along ``Neighbor``) and ``rho`` the progress carried over per lattice step. Evaluation episodes (the
  ``"published"`` preset) cost steps but do not train.
* **Mean return** of an episode at ``p``: ``q(p) f(c_p)``. ``f`` is the mean Transform2Act curve on LocomotionFlat
  (3 seeds), smoothed (a running mean over 9 iterations) and continued past its end with the slope of its last 30
  iterations. ``q`` is a point's quality; it is that of the point's skeleton group (a strict midpoint ``(G, G', t)``
  builds its skeleton from the orbits of ``G'``), and ``q(trivial) = 1`` (Transform2Act trains the trivial group).
  Interpolating ``q`` linearly in ``t`` instead fits the committed runs worse (a larger residual at every ``rho``).
* **Quality by order, and rho**, fitted together by least squares to every iteration of the committed
  LocomotionFlat runs of SARD (5 seeds, their recorded paths), the fixed ``H_{2,0}`` (5) and Transform2Act (3):
  ``q`` of a subgroup depends on its order only (``q_1 = 1``, ``q_2``, ``q_4``, ``q_8``), the run's competences
  follow the progress rule above along its path, and ``rho`` is the value on a grid of 0.70 to 1.00 (step 0.025)
  with the smallest residual; for each ``rho`` the ``q`` are linear least squares.
* **Noise.** An episode's return is normal around its mean with the standard deviation ``a + b |mean|``; ``a, b`` are
  fitted by least squares to the committed runs' batch noise (the standard deviation of consecutive differences of a
  run's batch means over sqrt 2, times sqrt(episodes)).
* **Episodes per batch**: ``batch / (L0 + L1 * mean)`` steps each (``batch = 8192``), ``L0, L1`` fitted by least
  squares to the runs' ``8192 / episodes`` against ``mean_return``. The budget is 1,179,648 steps, as in stage 2c.
* **Landscapes** (``q`` per subgroup): ``"fitted"``: the fitted ``q`` by order; ``"H_{2,0}"``: best at ``H_{2,0}``
  (``q_max``, the largest fitted ``q``), falling linearly with the distance to it in the subgroup lattice, to 1 at
  the trivial group; ``"K_0"``: the same with the best point ``K_0``, a small group, so that a rule that only
  climbs cannot win.

It prints, per landscape and preset, the gain of the curve area (mean return over the iterations) and of the final
return over Transform2Act's, as a fraction of the best fixed point's gain (the best of all 40 fixed points, noise
free), and the share of paired seeds in which the preset's curve area beats Transform2Act's. The target of the new
default (``"duel"``) is a fraction >= 0.5 on every landscape and >= 90% of seeds ahead.

Run from the repository root::

    .venv/bin/python benchmarks/search_landscape.py --seeds 100
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import networkx as nx
import numpy as np

import symdesign as sd

ROOT = Path(__file__).resolve().parents[1]
RUNS = ROOT / "benchmarks" / "paper" / "comparison" / "runs" / "LocomotionFlat"
BATCH = 8192
BUDGET = 1_179_648
EVAL_EPISODES = 20
ORDERS = (1, 2, 4, 8)


@dataclass(frozen=True)
class Fit:
    """The simulated learner's parameters fitted to the committed runs (see the module docstring)."""

    f: np.ndarray          # the smoothed Transform2Act curve, f[i] = mean return after i iterations
    tail_slope: float      # its continuation per iteration past the end
    rho: float             # progress carried over per lattice step
    q: dict[int, float]    # quality by subgroup order
    noise_a: float
    noise_b: float
    length0: float
    length1: float

    def curve(self, c: np.ndarray) -> np.ndarray:
        """``f(c)`` for competences ``c`` (linear interpolation, continued with ``tail_slope``)."""
        end = len(self.f) - 1
        inside = np.interp(np.minimum(c, end), np.arange(len(self.f)), self.f)
        return inside + self.tail_slope * np.maximum(c - end, 0.0)


def _runs(method: str) -> list[list[dict]]:
    return [[json.loads(line) for line in (d / "metrics.jsonl").read_text().splitlines() if line.strip()]
            for d in sorted((RUNS / method).glob("seed*"))]


def fit() -> Fit:
    """Fit the simulated learner to the committed LocomotionFlat runs of Transform2Act and the fixed ``H_{2,0}``."""
    t2a, h20 = _runs("transform2act"), _runs("fixed-H_2_0")
    n = min(len(r) for r in t2a + h20)
    mean_t2a = np.mean([[m["mean_return"] for m in r[:n]] for r in t2a], axis=0)
    kernel = np.ones(9) / 9
    padded = np.concatenate([np.full(4, mean_t2a[0]), mean_t2a, np.full(4, mean_t2a[-1])])
    f = np.concatenate([[0.0], np.convolve(padded, kernel, mode="valid")])  # f[0] = 0: before any training
    tail = float(np.polyfit(np.arange(30), f[-30:], 1)[0])
    rho, q = _fit_quality(Fit(f, tail, 1.0, {}, 0, 0, 0, 0), [*t2a, *h20, *_runs("sard")])
    # noise and episode lengths over every iteration of both methods
    means, noise, lengths = [], [], []
    for r in t2a + h20:
        ret = np.array([m["mean_return"] for m in r])
        eps = np.array([m["episodes"] for m in r], dtype=float)
        d = np.abs(np.diff(ret)) / math.sqrt(2) * np.sqrt(eps[1:])  # one |difference| per iteration: E|x| ~ 0.8 std
        means += list(ret[1:])
        noise += list(d / math.sqrt(2 / math.pi))
        lengths += list(BATCH / eps)
    A = np.column_stack([np.ones(len(means)), np.abs(means)])
    (a, b), *_ = np.linalg.lstsq(A, np.array(noise), rcond=None)
    A = np.column_stack([np.ones(len(means)), np.array(means) + 0.0])
    (l0, l1), *_ = np.linalg.lstsq(A, np.array(lengths[:len(means)]), rcond=None)
    return Fit(f, tail, rho, q, float(max(a, 0.0)), float(b), float(l0), float(l1))


def _fit_quality(partial: Fit, runs: list[list[dict]]) -> tuple[float, dict[int, float]]:
    """``rho`` (grid) and ``q`` by order (least squares) fitted to the runs' returns along their recorded paths."""
    space = sd.SymmetrySpace(sd.Dihedral(4), K=3)
    points, D = distances(space)
    index = {p: i for i, p in enumerate(points)}
    best = None
    for rho in np.arange(0.70, 1.0001, 0.025):
        W = rho ** D
        rows, ys = [], []
        for run in runs:
            c = np.zeros(len(points))
            for m in run:
                i = index[space.point(m["point"])]
                x = np.zeros(len(ORDERS))
                x[ORDERS.index(sd.point_endpoints(points[i])[1].order)] = 1.0  # the skeleton group's order
                rows.append(x * partial.curve(np.array([c[i]]))[0])
                ys.append(m["mean_return"])
                c = c + W[i]
        A, y = np.array(rows), np.array(ys)
        q, *_ = np.linalg.lstsq(A[:, 1:], y - A[:, 0], rcond=None)  # q_1 = 1
        rss = float(np.sum((y - A[:, 0] - A[:, 1:] @ q) ** 2))
        if best is None or rss < best[0]:
            best = (rss, float(rho), {1: 1.0, **{o: float(v) for o, v in zip(ORDERS[1:], q)}})
    return best[1], best[2]


def distances(space: sd.SymmetrySpace) -> tuple[list, np.ndarray]:
    """All points of ``space`` (sorted by name) and their lattice distances (breadth-first along ``Neighbor``)."""
    points = sorted(space.points, key=lambda p: p.name)
    index = {p: i for i, p in enumerate(points)}
    D = np.full((len(points), len(points)), np.inf)
    for i, p in enumerate(points):
        D[i, i] = 0
        queue = deque([p])
        while queue:
            u = queue.popleft()
            for v in space.neighbors(u):
                if D[i, index[v]] == np.inf:
                    D[i, index[v]] = D[i, index[u]] + 1
                    queue.append(v)
    return points, D


def landscape(name: str, points: list, D: np.ndarray, fit_: Fit, group: sd.Dihedral) -> np.ndarray:
    """``q`` per point for a landscape (see the module docstring)."""
    def interpolate(q_of_subgroup) -> np.ndarray:  # a point's q is its skeleton group's
        return np.array([q_of_subgroup(sd.point_endpoints(p)[1] if isinstance(p, sd.Midpoint) else p) for p in points])

    if name == "fitted":
        return interpolate(lambda H: fit_.q[H.order])
    q_max = max(fit_.q.values())
    best = group.subgroup(name)
    lattice = nx.Graph(sd.SymmetrySpace(group, K=1).graph)
    d = nx.single_source_shortest_path_length(lattice, best)
    return interpolate(lambda H: q_max - (q_max - 1) * d[H] / d[group.trivial])


def simulate(search: sd.SymmetrySearch, fit_: Fit, points: list, D: np.ndarray, q: np.ndarray,
             rng: np.random.Generator) -> tuple[float, float]:
    """Drive ``search`` through the public API to the budget; the curve area and the mean of the last 5 batches."""
    index = {p: i for i, p in enumerate(points)}
    c = np.zeros(len(points))
    W = fit_.rho ** D  # W[p, q]: progress carried from p to q
    steps, curve = 0, []
    while steps < BUDGET:
        def mean_len(i: int, c: np.ndarray = c) -> float:
            return fit_.length0 + fit_.length1 * q[i] * fit_.curve(c[i])

        episodes = max(1, int(round(BATCH / mean_len(index[search.current]))))
        assigned = search.assign(episodes)
        idx = np.array([index[p] for p in assigned])
        mu = q[idx] * fit_.curve(c[idx])
        returns = mu + rng.standard_normal(len(idx)) * (fit_.noise_a + fit_.noise_b * np.abs(mu))
        share = np.bincount(idx, minlength=len(points)) / len(idx)
        steps += int(sum(mean_len(i) for i in idx))
        curve.append(float(returns.mean()))
        c = c + share @ W
        search.report_episodes(assigned, returns.tolist())
        for p in search.evaluation_due():
            i = index[p]
            mu_e = q[i] * fit_.curve(c[i])
            r = mu_e + rng.standard_normal(EVAL_EPISODES) * (fit_.noise_a + fit_.noise_b * abs(mu_e))
            steps += int(EVAL_EPISODES * mean_len(i))
            search.report_evaluation(p, float(r.mean()))
        search.step()
    return float(np.mean(curve)), float(np.mean(curve[-5:]))


def fixed_area(fit_: Fit, q_i: float, i: int, W: np.ndarray) -> tuple[float, float]:
    """The noise-free curve area and final return of a fixed point (competence rises by 1 per batch)."""
    c, steps, curve = 0.0, 0, []
    while steps < BUDGET:
        mu = q_i * fit_.curve(np.array([c]))[0]
        length = fit_.length0 + fit_.length1 * mu
        steps += int(round(BATCH / length)) * length
        curve.append(mu)
        c += 1.0
    return float(np.mean(curve)), float(np.mean(curve[-5:]))


PRESETS = {
    "trend": dict(preset="trend"),
    "paper": dict(preset="paper"),
    "published": dict(preset="published"),
    "duel": dict(preset="duel"),
    "duel, up": dict(preset="duel", direction="up"),
}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seeds", type=int, default=100)
    p.add_argument("--landscapes", nargs="+", default=["fitted", "H_{2,0}", "K_0"])
    p.add_argument("--presets", nargs="+", default=list(PRESETS))
    args = p.parse_args()
    t0 = time.perf_counter()
    fit_ = fit()
    G = sd.Dihedral(4)
    space = sd.SymmetrySpace(G, K=3)
    points, D = distances(space)
    horizon = BUDGET // BATCH
    quality = ", ".join(f"{o}: {v:.3f}" for o, v in fit_.q.items())
    print(f"fit: rho = {fit_.rho:.3f}, q by order = {{{quality}}}, "
          f"noise = {fit_.noise_a:.2f} + {fit_.noise_b:.3f} |mean|, "
          f"episode length = {fit_.length0:.1f} + {fit_.length1:.3f} mean, f(end) = {fit_.f[-1]:.1f} "
          f"(+{fit_.tail_slope:.3f}/iteration), {args.seeds} paired seeds, horizon {horizon}")
    print()
    print("| landscape | best fixed point | preset | area gain / best fixed's | final gain / best fixed's "
          "| seeds ahead of T2A (area) |")
    print("|---|---|---|---|---|---|")
    W = fit_.rho ** D
    for name in args.landscapes:
        q = landscape(name, points, D, fit_, G)
        fixed = [fixed_area(fit_, q[i], i, W) for i in range(len(points))]
        best = int(np.argmax([a for a, _ in fixed]))
        t2a = []
        for seed in range(args.seeds):
            s = sd.SymmetrySearch(space, seed=seed, preset="trend", fixed=True)
            t2a.append(simulate(s, fit_, points, D, q, np.random.default_rng(10_000 + seed)))
        t2a_a = np.array(t2a)
        for label in args.presets:
            res = []
            for seed in range(args.seeds):
                s = sd.SymmetrySearch(space, seed=seed, horizon=horizon, **PRESETS[label])
                res.append(simulate(s, fit_, points, D, q, np.random.default_rng(10_000 + seed)))
            r = np.array(res)
            gain_area = (r[:, 0].mean() - t2a_a[:, 0].mean()) / (fixed[best][0] - t2a_a[:, 0].mean())
            gain_final = (r[:, 1].mean() - t2a_a[:, 1].mean()) / (fixed[best][1] - t2a_a[:, 1].mean())
            ahead = float(np.mean(r[:, 0] > t2a_a[:, 0]))
            print(f"| {name} | `{points[best].name}` | {label} | {gain_area:.2f} | {gain_final:.2f} | {ahead:.0%} |",
                  flush=True)
    print(f"\n({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
