"""Stage 3's pre-registered analysis (docs/results.md, "Stage 3: the plan"): its tests, what the searches used, and
its figures, from the runs of ``stage3-locomotion.toml`` and ``stage3-pointnav.toml``.

The plan, as committed before the first run (arms by letter, :data:`ARMS`):

- primary (LocomotionFlat, curve area, one family, Holm-adjusted, alpha 0.05): B > A, D > A, D > C;
- exploratory (estimates, intervals and unadjusted p only): the same three on the secondary measure (the mean of the
  last 5 iterations), D against B, E and F against D on both measures, and on PointNav B > A, D > A and D > B on
  both measures.

The runs are read from the committed copies that ``run.py --no-train`` writes beside each grid file
(``stage3-locomotion/runs``, ``stage3-pointnav/runs``), and only once every run of both grids has reached its
budget: a partial stage never reaches the page. ``--partial`` previews the tests on the runs finished so far (read
from the grids' own run folders) and writes nothing but the preview folder it is given.

Run from the repository root::

    .venv/bin/python benchmarks/paper/run.py --grid benchmarks/paper/stage3-locomotion.toml --no-train --no-render
    .venv/bin/python benchmarks/paper/run.py --grid benchmarks/paper/stage3-pointnav.toml --no-train --no-render
    .venv/bin/python benchmarks/paper/stage3.py --doc docs/results.md

writes ``benchmarks/paper/stage3/`` (``tests.md``: the tests and the searching arms' budgets; ``LocomotionFlat.png``
/ ``.svg`` and ``PointNav.png`` / ``.svg``: per arm the curve mean with its 95% band, and each searching run's path
coloured by skeleton-group order) and, with ``--doc``, the tests into the page between ``<!-- grid:stage3-tests -->``
and ``<!-- /grid:stage3-tests -->``.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from sard.experiments import Grid, load_grid, run_state
from sard.methods import slug
from sard.page import to_markdown
from sard.report import load_runs
from sard.report_plan import PlannedTest, plan_blocks
from sard.report_plots import plot_plan
from symdesign.io import write_text_atomic

HERE = Path(__file__).resolve().parent
GRIDS = (HERE / "stage3-locomotion.toml", HERE / "stage3-pointnav.toml")
#: The plan's arms by letter.
ARMS = {"A": "transform2act", "B": "fixed:H_{2,0}", "C": "sard-trend", "D": "sard", "E": "sard-paper",
        "F": "sard-up"}
LOCO, NAV = "LocomotionFlat", "PointNav"


def _test(task: str, a: str, b: str, measure: str = "area", primary: bool = False) -> PlannedTest:
    return PlannedTest(task, ARMS[a], ARMS[b], measure, primary)


#: The planned tests, in the plan's order: the primary family first.
TESTS = (
    *(_test(LOCO, a, b, primary=True) for a, b in (("B", "A"), ("D", "A"), ("D", "C"))),
    *(_test(LOCO, a, b, "last5") for a, b in (("B", "A"), ("D", "A"), ("D", "C"))),
    *(_test(LOCO, a, b, m) for a, b in (("D", "B"), ("E", "D"), ("F", "D")) for m in ("area", "last5")),
    *(_test(NAV, a, b, m) for a, b in (("B", "A"), ("D", "A"), ("D", "B")) for m in ("area", "last5")),
)


def unfinished(grids: Sequence[Grid]) -> list[str]:
    """``task method seed`` of every run of ``grids`` that has not reached its budget."""
    return [f"{s.task} {s.method} {s.seed}" for g in grids for s in g.runs()
            if run_state(s.out, s.config.timesteps, s.method) != "done"]


def run_folders(grids: Sequence[Grid], partial: bool) -> list[Path]:
    """Where the runs are read: the committed copies (``<grid stem>/runs/<task>/<method>/seed<k>``), or with
    ``partial`` the finished runs' own folders."""
    out = []
    for path, grid in zip(GRIDS, grids):
        for s in grid.runs():
            if partial:
                if run_state(s.out, s.config.timesteps, s.method) == "done":
                    out.append(s.out)
                continue
            copy = path.parent / path.stem / "runs" / s.task / slug(s.method) / f"seed{s.seed}"
            if not (copy / "metrics.jsonl").exists():
                raise FileNotFoundError(f"{copy} is missing: run run.py --grid {path.name} --no-train first")
            out.append(copy)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Write the analysis; returns the exit status (1: the stage is not complete, 2: bad input)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, default=HERE / "stage3", help="the folder of tests.md and the figures")
    p.add_argument("--doc", type=Path, help="a page to write the tests into (between its grid:stage3-tests markers)")
    p.add_argument("--partial", type=Path, metavar="FOLDER",
                   help="preview the finished runs' tests into FOLDER (never the page, never --out)")
    args = p.parse_args(argv)
    if args.partial is not None and args.doc is not None:
        print("error: --partial previews only; it never writes --doc", file=sys.stderr)
        return 2
    grids = [load_grid(g) for g in GRIDS]
    missing = unfinished(grids)
    if missing and args.partial is None:
        print(f"stage 3 is not complete: {len(missing)} of {sum(len(g.runs()) for g in grids)} runs are short of "
              f"the budget (first: {missing[0]}); --partial FOLDER previews the finished ones", file=sys.stderr)
        return 1
    try:
        runs = load_runs(run_folders(grids, args.partial is not None))
        present = {(r.task, r.method) for r in runs}
        tests = [t for t in TESTS if {(t.task, t.a), (t.task, t.b)} <= present] if args.partial else list(TESTS)
        out = args.out if args.partial is None else args.partial
        text = to_markdown(plan_blocks(runs, tests))
        write_text_atomic(out / "tests.md", text)
        for task in sorted({r.task for r in runs}):
            plot_plan(runs, task, out / task)
        if args.doc is not None:
            from run import update_doc  # benchmarks/paper/run.py, beside this script

            write_text_atomic(args.doc, update_doc(args.doc.read_text(), {"stage3-tests": text}))
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(text)
    print(f"written: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
