"""Symmetric evolutionary design on a fast analytic fitness: SARD + NGE against plain NGE, in seconds.

The fitness (:class:`symdesign.adapters.nge.TargetFitness.radial`) is minus the distance to a target robot whose
four legs (two segments each) point radially out: the target, hence the optimum, is symmetric under the whole
``Dih_4``. This is the situation SARD is made for: plain NGE mutates one limb at a time, while SARD + NGE searches
the symmetry space from the children's fitness, and under a larger group a mutation acts on a whole orbit of limbs
at once. Both variants get the same population, seeds and number of evaluations.

Run: ``python examples/nge_analytic.py [--seeds 5] [--generations 30] [--out DIR]``; it prints the best fitness of
each variant per seed and writes, for the first seed's SARD + NGE run, a JSON-lines history, a checkpoint and a
plot of best/mean fitness and the symmetry trajectory to ``DIR`` (default: a new temporary folder).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

import symdesign as sd
from symdesign.adapters.nge import Evolution, EvolutionConfig, TargetFitness, plot_history, random_population
from symdesign.search import SymmetrySearch


def run(seed: int, sard: bool, generations: int = 30, population: int = 16, out: Path | None = None) -> dict:
    """One evolution on the radial target; returns its last history record.

    Examples
    --------
    >>> run(0, sard=True, generations=2)["evaluations"]
    32
    """
    G = sd.Dihedral(4)
    search = SymmetrySearch(sd.SymmetrySpace(G, K=1), epsilon=0.1, seed=seed) if sard else None
    files = {} if out is None else {"checkpoint": out / "checkpoint.json", "history": out / "history.jsonl"}
    evo = Evolution(TargetFitness.radial(G, depth=2), random_population(G, population, seed=seed),
                    EvolutionConfig(generations=generations, seed=seed), search=search, **files)
    return evo.run()[-1]


def compare(seeds: int = 5, generations: int = 30, out: Path | None = None) -> tuple[list[float], list[float]]:
    """Best fitness of SARD + NGE and of plain NGE for each seed (same evaluations); prints a table.

    Examples
    --------
    >>> sard, plain = compare(seeds=1, generations=2)  # doctest: +ELLIPSIS
    seed ...
    >>> len(sard), len(plain)
    (1, 1)
    """
    print("seed  SARD + NGE   plain NGE   evaluations   last point (SARD)")
    sard, plain = [], []
    for seed in range(seeds):
        a = run(seed, True, generations, out=out if seed == 0 else None)
        b = run(seed, False, generations)
        sard.append(a["best"])
        plain.append(b["best"])
        print(f"{seed:4d}  {a['best']:10.4f}  {b['best']:10.4f}  {a['evaluations']:12d}   {a['point']}")
    print(f"mean  {np.mean(sard):10.4f}  {np.mean(plain):10.4f}   (0 is the target; higher is better)")
    return sard, plain


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--generations", type=int, default=30)
    parser.add_argument("--out", type=Path, default=None, help="folder for history, checkpoint and plot")
    args = parser.parse_args()
    out = Path(tempfile.mkdtemp(prefix="nge_analytic_")) if args.out is None else args.out
    out.mkdir(parents=True, exist_ok=True)
    for name in ("history.jsonl", "checkpoint.json"):
        (out / name).unlink(missing_ok=True)
    compare(args.seeds, args.generations, out)
    plot = plot_history(out / "history.jsonl", out / "history.png", title="SARD + NGE, radial target, seed 0")
    print(f"history, checkpoint and plot of seed 0's SARD + NGE run: {out / 'history.jsonl'}, "
          f"{out / 'checkpoint.json'}, {plot}")


if __name__ == "__main__":
    main()
