"""The first thing to run: SARD on Locomotion on Flat Terrain, on the CPU, in at most ten minutes, then its report.

It trains the CPU default configuration (:meth:`sard.config.TrainConfig.cpu`, the symmetry search with ``K = 3``)
into ``runs/demo`` and writes the report (:mod:`sard.report`) into ``runs/demo/report``. The run's step budget is
the config's ``timesteps``, but the demo also keeps to a wall-clock budget (``--minutes``, default 10, report
included): it trains in chunks, each resuming the run from its checkpoint (so the result equals one uninterrupted
run to the same step count), sizes each chunk from the measured speed, and stops early when the next chunk would
not fit. One progress bar (:class:`sard.progress.Progress`) shows the whole run, the step budget as its total, from
the steps already done (a continued run's) across all chunks. Running it again continues an unfinished run or, if it
is finished, only rewrites the report.

Command line (from the repository root)::

    python -m sard.demo [--out runs/demo] [--minutes 10] [--timesteps 600000]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .config import TrainConfig
from .experiments import run_state
from .progress import Progress
from .report import write_report
from .rundir import read_metrics

__all__ = ["DemoResult", "main", "run_demo"]

#: Seconds kept back from the budget for the report (plots, two renders and a GIF).
REPORT_RESERVE_S = 75.0


@dataclass(frozen=True)
class DemoResult:
    """What :func:`run_demo` did.

    Attributes
    ----------
    out, report : str
        The run directory and the report's index page.
    total_steps, timesteps : int
        The steps trained and the step budget.
    train_seconds, wall_seconds : float
        Wall time of the training (this call) and of the whole call, report included.
    stopped_early : bool
        Whether the wall-clock budget stopped the run short of ``timesteps``.
    final_return : float
        The last iteration's mean return.
    best_return : float or None
        The best finished episode's return.
    point : str
        The symmetry point of the last iteration.
    """

    out: str
    report: str
    total_steps: int
    timesteps: int
    train_seconds: float
    wall_seconds: float
    stopped_early: bool
    final_return: float
    best_return: float | None
    point: str


def _last_metrics(out: Path) -> dict[str, Any] | None:
    records = read_metrics(out / "metrics.jsonl")
    return records[-1] if records else None


def _steps_done(out: Path) -> int:
    """The steps the run in ``out`` has trained (0 for a new run)."""
    last = _last_metrics(out)
    return 0 if last is None or run_state(out, 1) == "new" else last["total_steps"]


def _train_chunks(cfg: TrainConfig, out: Path, deadline: float, bar: Progress) -> bool:
    """Train ``cfg`` in ``out`` in chunks (module docstring) until its budget or the ``deadline``
    (``time.perf_counter()``), all of them advancing ``bar``; returns whether the deadline stopped it short."""
    from .train import train

    rate: float | None = None  # steps per second of wall time, chunk overhead included
    chunk = 4 * cfg.batch_size
    if not cfg.search_horizon:  # the search plans for the whole budget, not the first chunk's
        cfg = TrainConfig.from_dict({**cfg.to_dict(), "search_horizon": max(1, cfg.timesteps // cfg.batch_size)})
    while True:
        done = _steps_done(out)
        if done >= cfg.timesteps:
            return False
        left = deadline - time.perf_counter()
        size = chunk if rate is None else min(chunk * 4, int(0.9 * rate * left))
        if size < cfg.batch_size:
            return True
        target = min(cfg.timesteps, done + size)
        t0 = time.perf_counter()
        train(TrainConfig.from_dict({**cfg.to_dict(), "timesteps": target}), out, resume=done > 0, progress=bar)
        rate = (_steps_done(out) - done) / (time.perf_counter() - t0)


def run_demo(out: str | os.PathLike = "runs/demo", minutes: float = 10.0, timesteps: int | None = None,
             progress: bool = True) -> DemoResult:
    """Train (or continue) the demo run within ``minutes`` of wall time, then write its report.

    Parameters
    ----------
    out : path
        The run directory; the report goes to ``<out>/report``.
    minutes : float
        The wall-clock budget, report included (at least 2).
    timesteps : int, optional
        The step budget (default: the CPU config's).
    progress : bool
        Show the training progress.
    """
    if not isinstance(minutes, (int, float)) or minutes < 2:
        raise ValueError(f"minutes must be a number >= 2, got {minutes!r}")
    start = time.perf_counter()
    out = Path(out)
    cfg = TrainConfig.cpu(task="LocomotionFlat") if timesteps is None else TrainConfig.cpu(task="LocomotionFlat",
                                                                                          timesteps=timesteps)
    bar = Progress(cfg.timesteps, min(_steps_done(out), cfg.timesteps), progress)
    try:
        stopped_early = _train_chunks(cfg, out, start + 60.0 * minutes - REPORT_RESERVE_S, bar)
    finally:
        bar.close()
    train_seconds = time.perf_counter() - start
    index = write_report([out], out / "report")
    last = _last_metrics(out)
    best = json.loads((out / "best_design.json").read_text()) if (out / "best_design.json").exists() else None
    return DemoResult(os.fspath(out), os.fspath(index), last["total_steps"], cfg.timesteps, train_seconds,
                      time.perf_counter() - start, stopped_early, last["mean_return"],
                      None if best is None else best["return"], last["point"])


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (module docstring); returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(prog="python -m sard.demo", description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, default=Path("runs/demo"), help="the run directory (default runs/demo)")
    p.add_argument("--minutes", type=float, default=10.0, help="wall-clock budget, report included (default 10)")
    p.add_argument("--timesteps", type=int, help="step budget (default: the CPU config's)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = p.parse_args(argv)
    try:
        r = run_demo(args.out, args.minutes, args.timesteps, progress=not args.no_progress)
    except (ValueError, FileNotFoundError, FileExistsError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    note = (f" (stopped at the {args.minutes:g}-minute budget, short of {r.timesteps} steps; run again to "
            f"continue)" if r.stopped_early else "")
    best = "none finished" if r.best_return is None else f"{r.best_return:.2f}"
    print(f"\nSARD on LocomotionFlat: {r.total_steps} steps{note} in {r.wall_seconds:.0f} s; final mean return "
          f"{r.final_return:.2f}, best episode {best}, symmetry {r.point}.")
    print(f"run directory: {r.out}")
    print(f"report: {Path(r.report).with_suffix('.html')} and {r.report}  (learning curves: "
          f"{Path(r.report).parent / 'curves-LocomotionFlat.png'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
