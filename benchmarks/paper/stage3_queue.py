"""Stage 3's queue: train the runs of execution orders that are not yet committed, one at a time, and commit the
small files of the finished ones, so that a stage longer than a session survives the session's end.

A session's checkout is new: ``runs/`` (ignored by git) starts empty, and what a session trained and did not
commit is lost (docs/results.md, "Stage 3 log", 2026-12-25). So every run at the budget is copied into
``benchmarks/paper/stage3-progress/runs/<task>/<method>/seed<k>/`` (its small files, as ``run.py`` collects them:
no checkpoint) and committed; this script trains only the runs that no committed folder holds at the budget.
Nothing reads ``stage3-progress/`` but this script and the final collection: the stage's tables and tests are
written once every run of the plan is at the budget (``stage3.py``).

Run it with the interpreter of the worktree whose code trains the runs (the Stage 3 log names it), from that
worktree's root, so that its ``sard`` trains them::

    cd /work/stage3 && P=/work/main/benchmarks/paper && .venv/bin/python $P/stage3_queue.py \\
        $P/stage3-locomotion-unmixed.toml --method transform2act --method 'fixed:H_{2,0}' \\
        --committed $P/stage3-progress/runs --committed $P/pilot27/runs

(an order's ``out`` is relative to its file, so main's order files train into main's ``runs/paper-stage3/``).

Two such queues (one per worktree) train two runs at a time; two queues on the same order never train the same
run (a run's directory is locked while it trains, and a locked or finished run is passed over), and with
``--reverse`` a second queue takes the order from its end. ``--collect DIR`` trains nothing: it copies every run of
the orders at the budget into ``DIR`` (what a session does before it stops). A run still training when its session
ends is lost (its checkpoint is not committed), so ``--deadline T --run-minutes M`` starts no run later than ``M``
minutes before the Unix time ``T``. ``benchmarks/paper/stage3_lanes.sh`` runs the two queues of stage 3.

Training uses only what both pinned commits of stage 3 (``2da7c6a``, ``2819db9``) and today's code have in
common: ``load_grid``, ``Grid.runs``, ``run_state``, ``run_one``, ``read_metrics`` and ``RunLockedError``;
``--collect`` copies with ``run.py`` beside this script, so it runs with today's interpreter (``.venv`` of main).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path


def relative(spec: object, grid: object) -> Path:
    """A run's folder relative to its grid's ``out``: ``<task>/<method>/seed<k>``."""
    return Path(spec.out).resolve().relative_to(Path(grid.out).resolve())


def committed_steps(folder: Path, spec: object) -> int:
    """The last ``total_steps`` of a committed run folder's ``metrics.jsonl`` (0 if it has none); a folder whose
    ``config.toml`` is not ``spec``'s configuration is an error, not a copy of that run."""
    from sard.config import config_differences, load_toml
    from sard.rundir import read_metrics

    if not (folder / "metrics.jsonl").exists():
        return 0
    diff = config_differences(load_toml(folder / "config.toml"), spec.config)
    if diff:
        raise ValueError(f"committed run folder {folder} holds another configuration ({'; '.join(diff)})")
    records = read_metrics(folder / "metrics.jsonl")
    return int(records[-1]["total_steps"]) if records else 0


def queue(orders: Sequence[Path], methods: Sequence[str], committed: Sequence[Path]) -> list[tuple]:
    """The runs of ``orders`` (in their order, ``methods`` only if given) with no committed copy at the budget,
    as ``(spec, grid)`` pairs."""
    from sard.experiments import load_grid

    todo = []
    for path in orders:
        grid = load_grid(path)
        for spec in grid.runs():
            if methods and spec.method not in methods:
                continue
            rel = relative(spec, grid)
            if any(committed_steps(root / rel, spec) >= spec.config.timesteps for root in committed):
                continue
            todo.append((spec, grid))
    return todo


def collect(orders: Sequence[Path], into: Path) -> list[Path]:
    """Copy the small files of every run of ``orders`` at the budget into ``into/<task>/<method>/seed<k>``
    (``run.py``'s :func:`copy_small_files`: run it with today's interpreter); returns the copies made."""
    from run import copy_small_files

    from sard.experiments import load_grid, run_state

    copies = []
    for path in orders:
        grid = load_grid(path)
        for spec in grid.runs():
            if run_state(spec.out, spec.config.timesteps, spec.method) == "done":
                copies.append(copy_small_files(Path(spec.out), into / relative(spec, grid)))
    return copies


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (module docstring); returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("orders", type=Path, nargs="+", help="execution-order grid files, trained in this order")
    p.add_argument("--method", action="append", default=[],
                   help="only this method (repeatable; default: all); point names hold commas, so no list")
    p.add_argument("--committed", type=Path, action="append", default=[],
                   help="a folder of committed run copies (<task>/<method>/seed<k>); repeatable")
    p.add_argument("--reverse", action="store_true", help="take the queue from its end")
    p.add_argument("--collect", type=Path, help="train nothing; copy the finished runs' small files here")
    p.add_argument("--list", action="store_true", help="train nothing; print the queue")
    p.add_argument("--deadline", type=float,
                   help="a Unix time: start no run that would not finish by then (with --run-minutes)")
    p.add_argument("--run-minutes", type=float, default=40.0,
                   help="what a run is expected to take, for --deadline (default 40)")
    args = p.parse_args(argv)
    import sard
    from sard.experiments import run_one, run_state
    from sard.rundir import RunLockedError

    print(f"sard from {Path(sard.__file__).parent}", flush=True)  # the worktree whose code trains

    if args.collect is not None:
        copies = collect(args.orders, args.collect)
        print(f"{len(copies)} runs at the budget copied into {args.collect}")
        return 0
    todo = queue(args.orders, args.method, args.committed)
    todo = list(reversed(todo)) if args.reverse else todo
    print(f"{len(todo)} runs to train", flush=True)
    if args.list:
        print("\n".join(f"{spec.method} on {spec.task}, seed {spec.seed}" for spec, _grid in todo))
        return 0
    for spec, _grid in todo:
        if run_state(spec.out, spec.config.timesteps, spec.method) == "done":
            continue
        if args.deadline is not None and time.time() + 60 * args.run_minutes > args.deadline:
            print(f"[deadline] {spec.method} on {spec.task}, seed {spec.seed} would not finish by "
                  f"{time.strftime('%H:%M', time.localtime(args.deadline))}; stopping", flush=True)
            break
        t0 = time.perf_counter()
        try:
            result = run_one(spec)
        except RunLockedError:
            print(f"[locked] {spec.method} on {spec.task}, seed {spec.seed}: another queue trains it", flush=True)
            continue
        print(f"[{result['action']}] {spec.method} on {spec.task}, seed {spec.seed} "
              f"({time.perf_counter() - t0:.0f} s)", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
