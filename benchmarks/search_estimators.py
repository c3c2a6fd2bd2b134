"""Measure the symmetry search's estimators on the real pipeline: LocomotionFlat at the CPU preset, a few seeds.

For each estimator and seed it trains SARD (``sard.train.train``, the CPU preset with the given budget; a finished
run is reused, an unfinished one resumed) and reads back, from the run's metrics, what the search did
(``sard.report.search_summary``): the distinct points it trained on, the iteration from which it stayed on its
final point, and that point. It writes a Markdown table (``<out>/search_estimators.md``) and prints it.

Run from the repository root::

    .venv/bin/python benchmarks/search_estimators.py --timesteps 57344 --out runs/estimators
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from sard.config import TrainConfig
from sard.experiments import run_state
from sard.report import load_runs, search_summary
from sard.train import train
from symdesign.io import write_text_atomic


def run_all(out: Path, estimators: list[str], seeds: list[int], timesteps: int) -> None:
    """Train (or finish) every (estimator, seed) run under ``out/<estimator>/seed<k>``, seed by seed."""
    for seed in seeds:
        for estimator in estimators:
            run = out / estimator / f"seed{seed}"
            state = run_state(run, timesteps)
            if state == "done":
                continue
            cfg = TrainConfig.cpu(task="LocomotionFlat", seed=seed, estimator=estimator, timesteps=timesteps)
            t0 = time.perf_counter()
            train(cfg, run, resume=state == "partial", progress=False)
            print(f"{estimator} seed {seed}: {time.perf_counter() - t0:.0f} s", flush=True)


def table(out: Path) -> str:
    """The Markdown table of every run under ``out``: estimator, seed, iterations, points visited, settled at,
    final point, and the points held with their iterations."""
    lines = ["| estimator | seed | iterations | points visited | settled at iteration | final point | held |",
             "|---|---|---|---|---|---|---|"]
    for r in sorted(load_runs([out]), key=lambda r: (r.config.estimator, r.seed)):
        s = search_summary(r)
        held = ", ".join(f"{p.name} x{k}" for p, k in s.held)
        lines.append(f"| {r.config.estimator} | {r.seed} | {len(r.metrics)} | {s.points} | {s.settled_at} | "
                     f"`{s.final.name}` | {held} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, default=Path("runs/estimators"))
    p.add_argument("--timesteps", type=int, default=57344, help="step budget per run (default 7 CPU-preset batches)")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--estimators", nargs="+", default=["latest", "trend"])
    args = p.parse_args()
    run_all(args.out, args.estimators, args.seeds, args.timesteps)
    text = table(args.out)
    write_text_atomic(args.out / "search_estimators.md", text)
    print(text)


if __name__ == "__main__":
    main()
