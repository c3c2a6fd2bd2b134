"""Symmetric evolutionary design with a MuJoCo fitness: SARD + NGE on one of the paper's tasks.

Each evaluation trains a tiny open-loop sine gait for the design by hill climbing (:class:`sard.gait.GaitFitness`);
its parameters are inherited by the children (NGE's controller inheritance).

Designs use the builder's conventions (:mod:`sard.robots`): ``scalar_dim = 3`` (gear, radius, ext_start) and
offsets, all normalised to ``[-1, 1]``; the mutation bounds keep them there (a norm bound of 1 on offsets).

Run: ``python examples/nge_mujoco.py [--task LocomotionFlat] [--generations 6] [--population 8] [--workers 2]
[--out DIR]``; ``--workers`` > 0 evaluates through a process pool. A run of the defaults takes well under a minute.
"""

from __future__ import annotations

import argparse
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import symdesign as sd
from sard.gait import GaitFitness
from sard.tasks import TASKS
from symdesign.adapters.nge import Evolution, EvolutionConfig, plot_history, random_population
from symdesign.search import SymmetrySearch


def evolve(task: str = "LocomotionFlat", generations: int = 6, population: int = 8, seed: int = 0,
           executor: object = None, out: Path | None = None) -> list[dict]:
    """SARD + NGE on ``task`` for designs with four root slots (``Dih_4``); returns the history records.

    Examples
    --------
    >>> records = evolve(generations=1, population=2, seed=0)
    >>> [r["evaluations"] for r in records]
    [2, 3]
    """
    G = sd.Dihedral(4)
    files = {} if out is None else {"checkpoint": out / "checkpoint.json", "history": out / "history.jsonl"}
    evo = Evolution(GaitFitness(task, seed=seed), random_population(G, population, seed=seed, scalar_dim=3),
                    EvolutionConfig(generations=generations, seed=seed),
                    search=SymmetrySearch(sd.SymmetrySpace(G, K=1), epsilon=0.1, seed=seed),
                    executor=executor, **files)
    return evo.run()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="LocomotionFlat", choices=sorted(TASKS))
    parser.add_argument("--generations", type=int, default=6)
    parser.add_argument("--population", type=int, default=8)
    parser.add_argument("--workers", type=int, default=0, help="processes for the evaluations (0: serial)")
    parser.add_argument("--out", type=Path, default=None, help="folder for history, checkpoint and plot")
    args = parser.parse_args()
    out = Path(tempfile.mkdtemp(prefix="nge_mujoco_")) if args.out is None else args.out
    out.mkdir(parents=True, exist_ok=True)
    for name in ("history.jsonl", "checkpoint.json"):
        (out / name).unlink(missing_ok=True)
    pool = ProcessPoolExecutor(args.workers) if args.workers > 0 else None
    try:
        records = evolve(args.task, args.generations, args.population, executor=pool, out=out)
    finally:
        if pool is not None:
            pool.shutdown()
    for r in records:
        mean = "failed" if r["mean"] is None else f"{r['mean']:9.2f}"
        print(f"generation {r['generation']:3d}  point {r['point']:<8} best {r['best']:9.2f}  mean {mean}  "
              f"errors {len(r['errors'])}")
    plot = plot_history(records, out / "history.png", title=f"SARD + NGE on {args.task}")
    print(f"history, checkpoint and plot: {out / 'history.jsonl'}, {out / 'checkpoint.json'}, {plot}")


if __name__ == "__main__":
    main()
