"""The paper's comparison (its Figure 3 and Table 4): run the grid, write its report, commit-sized results.

Runs the grid of ``comparison.toml`` (SARD, Transform2Act-like, fixed ``H_{2,0}`` and the handcrafted Ant on two
tasks x 3 seeds) with :func:`sard.experiments.run_grid`: finished runs are skipped, unfinished ones resumed, so
running this again after raising ``timesteps`` extends every run. Then, over the runs that reached the grid's
budget, it writes

- ``<results>/report/`` (``<results>``: by default the grid file's folder and stem, ``comparison/`` for
  ``comparison.toml``): the report (:func:`sard.report.write_report`: ``index.md``, the curves with 95% intervals,
  the symmetry trajectories, the final-return table, SARD against each baseline with Welch's t-test, the best
  robots; written from the copies below, so that its links resolve in the repository, except with
  ``--gif-steps``, whose rollouts need the runs' checkpoints), and
- ``<results>/runs/<task>/<method>/seed<k>/``: every such run's small files (``metrics.jsonl``, ``config.toml``,
  ``experiment.json``, ``best_design.json``, ``best_design.xml``), without checkpoints, so that the numbers can be
  committed and checked;
- ``<results>/status.md``: each run of the grid, and how far the unfinished ones got;
- with ``--budgets B1,B2,...`` (earlier stages' budgets), ``<results>/report/budgets.md``: the final-return table
  and the comparison with every collected run read as it stood at each of them (:func:`sard.report.budget_blocks`),
  so that the earlier stages come from the same run files as the last.

``--no-train`` skips the grid and only collects and reports (what a session does before it stops with runs still
going in the background). ``--doc docs/results.md`` then writes the tables into that page, between its markers
``<!-- grid:NAME -->`` and ``<!-- /grid:NAME -->`` (NAME: ``status``, ``table``, ``comparison``, and ``budgets``
with ``--budgets``), so every number on the page comes from this command.

Run from the repository root::

    .venv/bin/python benchmarks/paper/run.py [--grid benchmarks/paper/comparison.toml] [--no-train]
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from sard.experiments import Grid, load_grid, run_grid, run_state
from sard.methods import slug
from sard.page import to_markdown
from sard.report import budget_blocks, load_runs, write_report
from sard.rundir import read_metrics
from symdesign.io import write_text_atomic

HERE = Path(__file__).resolve().parent
SMALL_FILES = ("metrics.jsonl", "config.toml", "experiment.json", "best_design.json", "best_design.xml")
STATUS_HEADER = "| Task | Method | Seed | State | Steps |\n| --- | --- | --- | --- | --- |\n"


def copy_small_files(run: Path, dest: Path) -> Path:
    """Copy the small files of the run folder ``run`` (:data:`SMALL_FILES`, no checkpoints) into ``dest``, made if
    missing; returns ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in SMALL_FILES:
        if (run / name).exists():
            shutil.copyfile(run / name, dest / name)
    return dest


def collect(grid: Grid, results: Path) -> tuple[list[Path], list[Path], list[str]]:
    """Copy the small files of every run of ``grid`` that reached its budget into ``results/runs``; returns the
    copied run folders, their copies and one status line per run of the grid."""
    copied, copies, status = [], [], []
    for spec in grid.runs():
        state = run_state(spec.out, spec.config.timesteps, spec.method)
        records = read_metrics(spec.out / "metrics.jsonl")
        steps = records[-1]["total_steps"] if records else 0
        status.append(f"| {spec.task} | {spec.method} | {spec.seed} | {state} | {steps:,} of "
                      f"{spec.config.timesteps:,} |")
        if state != "done":
            continue
        copied.append(spec.out)
        copies.append(copy_small_files(spec.out, results / "runs" / spec.task / slug(spec.method) / f"seed{spec.seed}"))
    return copied, copies, status


def update_doc(text: str, sections: dict[str, str]) -> str:
    """``text`` with the lines between ``<!-- grid:NAME -->`` and ``<!-- /grid:NAME -->`` replaced by
    ``sections[NAME]``, for every NAME; a missing marker is a ``ValueError`` naming it."""
    for name, body in sections.items():
        start, end = f"<!-- grid:{name} -->\n", f"<!-- /grid:{name} -->"
        i, j = text.find(start), text.find(end)
        if i < 0 or j < i:
            raise ValueError(f"the page has no section {start.strip()} ... {end}")
        text = text[: i + len(start)] + body.rstrip("\n") + "\n" + text[j:]
    return text


def budgets(text: str) -> tuple[int, ...]:
    """``--budgets``: comma-separated step counts, each an int >= 1.

    >>> budgets("262144,524288")
    (262144, 524288)
    """
    try:
        values = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated step counts, got {text!r}") from None
    if any(v < 1 for v in values):
        raise argparse.ArgumentTypeError(f"every budget must be >= 1, got {text!r}")
    return values


def main(argv: Sequence[str] | None = None) -> int:
    """Run the grid, collect and report; returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--grid", type=Path, default=HERE / "comparison.toml", help="the grid file")
    p.add_argument("--results", type=Path,
                   help="where the committed results go (default: beside the grid file, named as it: comparison/)")
    p.add_argument("--workers", type=int, help="parallel processes (default: the grid file's)")
    p.add_argument("--timesteps", type=int,
                   help="every run's budget in this call (default: the grid file's); a larger one extends every run")
    p.add_argument("--no-train", action="store_true", help="only collect the finished runs and write the report")
    p.add_argument("--no-render", action="store_true", help="skip the robot renders in the report")
    p.add_argument("--gif-steps", type=int, default=0,
                   help="control steps in each best robot's GIF (default 0: stills only, small enough for git)")
    p.add_argument("--budgets", type=budgets, default=(),
                   help="earlier budgets to read the collected runs at, comma-separated (e.g. 262144,524288)")
    p.add_argument("--doc", type=Path, help="a page to write the tables into (between its grid: markers)")
    args = p.parse_args(argv)
    try:
        grid = load_grid(args.grid)
        if args.timesteps is not None:
            if args.timesteps < 1:
                raise ValueError(f"--timesteps must be an int >= 1, got {args.timesteps}")
            grid = replace(grid, config={**grid.config, "timesteps": args.timesteps})
        args.results = args.grid.parent / args.grid.stem if args.results is None else args.results
        t0 = time.perf_counter()
        if not args.no_train:
            run_grid(grid, workers=args.workers)
        seconds = time.perf_counter() - t0
        if (args.results / "runs").exists():
            shutil.rmtree(args.results / "runs")  # the copies are rebuilt from the grid's own folders
        copied, copies, status = collect(grid, args.results)
        write_text_atomic(args.results / "status.md", STATUS_HEADER + "\n".join(status) + "\n")
        if not copied:
            print(f"no run has reached the budget of {grid.runs()[0].config.timesteps:,} steps yet", file=sys.stderr)
            return 1
        # from the committed copies, so that the report's run links resolve in the repository; a GIF rolls the
        # trained policy out, which needs the run's own folder (its checkpoint)
        sources = copied if args.gif_steps else copies
        index = write_report(sources, args.results / "report", render=not args.no_render, gif_steps=args.gif_steps)
        report = index.parent
        if args.budgets:
            write_text_atomic(report / "budgets.md", to_markdown(budget_blocks(load_runs(copies), args.budgets)))
        else:
            (report / "budgets.md").unlink(missing_ok=True)  # never an earlier call's tables beside this one's
        if args.doc is not None:
            comparison = report / "comparison.md"
            sections = {"status": (args.results / "status.md").read_text(), "table": (report / "table.md").read_text(),
                        "comparison": comparison.read_text() if comparison.exists() else "(no comparison yet)\n"}
            if args.budgets:
                sections["budgets"] = (report / "budgets.md").read_text()
            write_text_atomic(args.doc, update_doc(args.doc.read_text(), sections))
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"\n{len(copied)} of {len(status)} runs at the budget; {seconds:.0f} s of training in this call\n")
    print((index.parent / "table.md").read_text())
    print((index.parent / "comparison.md").read_text() if (index.parent / "comparison.md").exists() else "")
    print(f"report: {index}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
