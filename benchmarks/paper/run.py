"""The reduced-budget comparison of the paper (Table 4 and the learning curves): a grid run and its report.

Runs the grid of ``reduced.toml`` (SARD, Transform2Act-like and fixed ``H_{2,0}`` on two tasks x 3 seeds) with
:func:`sard.experiments.run_grid` (finished runs are skipped, unfinished ones resumed), then writes the report
(:func:`sard.report.write_report`: ``table.md``, the curves, the symmetry trajectories and the best robots) into
``<out>/report`` and prints the table.

Run from the repository root::

    PYTHONPATH=examples .venv/bin/python benchmarks/paper/run.py [--grid benchmarks/paper/reduced.toml] [--workers 2]
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from sard.experiments import load_grid, run_grid
from sard.report import write_report

HERE = Path(__file__).resolve().parent


def main(argv: Sequence[str] | None = None) -> int:
    """Run the grid and write the report; returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--grid", type=Path, default=HERE / "reduced.toml", help="the grid file (default reduced.toml)")
    p.add_argument("--workers", type=int, help="parallel processes (default: the grid file's)")
    p.add_argument("--no-render", action="store_true", help="skip the robot renders in the report")
    args = p.parse_args(argv)
    try:
        grid = load_grid(args.grid)
        t0 = time.perf_counter()
        results = run_grid(grid, workers=args.workers)
        seconds = time.perf_counter() - t0
        index = write_report([grid.out], grid.out / "report", render=not args.no_render)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    trained = sum(r["action"] != "skipped" for r in results)
    print(f"\n{len(results)} runs ({trained} trained or resumed) in {seconds:.0f} s; steps per run: "
          f"{grid.runs()[0].config.timesteps}\n")
    print((index.parent / "table.md").read_text())
    print(f"report: {index}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
