"""Reading run directories for the report: each run's method, task, seed, configuration, metrics and best design,
and a run as it stood at an earlier step budget. Every read of a run's files (``metrics.jsonl``, ``config.toml``,
``experiment.json``, ``best_design.json``) happens in this module; :mod:`sard.report_tables`,
:mod:`sard.report_plots`, :mod:`sard.report_replay` and :mod:`sard.report` work on the :class:`Run` it returns.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from symdesign.validation import check_int

from .config import TrainConfig, load_toml
from .methods import METHODS, NGE_METHODS, method_of
from .rundir import read_metrics

__all__ = ["Run", "at_budget", "checkpoint_agent_state", "copy_best_mjcf", "final_return", "load_runs",
           "methods_and_tasks", "relative_path"]


@dataclass(frozen=True)
class Run:
    """One run directory, read: its method, task, seed, configuration, metrics and best design (or ``None``)."""

    path: Path
    method: str
    task: str
    seed: int
    config: TrainConfig
    metrics: tuple[dict[str, Any], ...]
    best: dict[str, Any] | None


def _read_run(path: Path) -> Run | None:
    metrics = read_metrics(path / "metrics.jsonl")  # a torn last line (a run being written, or killed) is dropped
    if not metrics:
        return None
    cfg = load_toml(path / "config.toml")
    exp_file = path / "experiment.json"
    method = json.loads(exp_file.read_text())["method"] if exp_file.exists() else method_of(cfg)
    best_file = path / "best_design.json"
    best = json.loads(best_file.read_text()) if best_file.exists() else None
    return Run(path, method, cfg.task, cfg.seed, cfg, tuple(metrics), best)


def at_budget(run: Run, steps: int) -> Run:
    """``run`` as it stood when it first reached ``steps`` total steps: its iterations up to and including the first
    whose ``total_steps`` reaches ``steps``, which is where a run trained with ``timesteps = steps`` stops. So a run
    extended in stages, read at an earlier stage's budget, gives that stage's numbers. Its best design is kept only
    if it was found by then (``None`` otherwise: the run files do not say which design was best at that point).

    Examples
    --------
    >>> metrics = tuple({"iteration": i, "total_steps": 100 * i, "mean_return": float(i)} for i in (1, 2, 3))
    >>> run = Run(Path("."), "sard", "LocomotionFlat", 0, TrainConfig(), metrics, {"iteration": 3, "return": 9.0})
    >>> early = at_budget(run, 150)
    >>> [m["iteration"] for m in early.metrics], final_return(early), early.best
    ([1, 2], 2.0, None)
    >>> at_budget(run, 300).best
    {'iteration': 3, 'return': 9.0}

    Raises
    ------
    TypeError
        If ``steps`` is not an int.
    ValueError
        If ``steps`` is below 1, or the run has not reached it (naming the run and how far it got).
    """
    check_int(steps, "steps", low=1)
    for k, record in enumerate(run.metrics):
        if record["total_steps"] >= steps:
            metrics = run.metrics[: k + 1]
            best = run.best if run.best is None or run.best["iteration"] <= record["iteration"] else None
            return replace(run, metrics=metrics, best=best)
    raise ValueError(f"run {os.fspath(run.path)!r} has not reached steps = {steps:,}: it stops at "
                     f"{run.metrics[-1]['total_steps']:,}")


def load_runs(paths: Iterable[str | os.PathLike], until: int | None = None) -> list[Run]:
    """Every run (a folder holding ``metrics.jsonl`` and ``config.toml``) at or under ``paths``, sorted by task,
    method and seed; runs with no finished iteration yet are left out. With ``until``, each run is read as it stood
    at that many steps (:func:`at_budget`).

    Raises
    ------
    FileNotFoundError
        If a path does not exist.
    ValueError
        If a run has not reached ``until`` steps.
    """
    found: dict[Path, None] = {}
    for p in paths:
        p = Path(p)
        if not p.exists():
            raise FileNotFoundError(f"run path {os.fspath(p)!r} does not exist")
        candidates = [p] if (p / "metrics.jsonl").exists() else [m.parent for m in sorted(p.rglob("metrics.jsonl"))]
        for c in candidates:
            if (c / "config.toml").exists():
                found[c.resolve()] = None
    runs = _name_spaces([r for r in (_read_run(c) for c in found) if r is not None])
    if until is not None:
        runs = [at_budget(r, until) for r in runs]
    return sorted(runs, key=lambda r: (r.task, r.method, r.seed, os.fspath(r.path)))


def _name_spaces(runs: list[Run]) -> list[Run]:
    """Where one method's runs search different spaces (different n), each run's method gains its groups, e.g.
    ``"sard (Dih_3, Dih_4, Dih_5)"`` beside ``"sard (Dih_4)"``: their seeds are two experiments, never one table
    cell (whose ``(n = k)`` counts seeds)."""
    spaces: dict[str, set[tuple[int, ...]]] = {}
    for r in runs:
        spaces.setdefault(r.method, set()).add(r.config.ns)
    return [replace(r, method=f"{r.method} ({', '.join(f'Dih_{n}' for n in r.config.ns)})")
            if len(spaces[r.method]) > 1 else r for r in runs]


def final_return(run: Run) -> float:
    """The ``mean_return`` of the run's last iteration (see the module docstring)."""
    return float(run.metrics[-1]["mean_return"])


def methods_and_tasks(runs: Sequence[Run]) -> tuple[list[str], list[str]]:
    """The methods (SARD and its variants first, in :data:`~sard.methods.METHODS` order, then the rest
    alphabetically) and the tasks (alphabetically) of ``runs``.

    >>> metrics = ({"iteration": 1, "total_steps": 10, "mean_return": 0.0},)
    >>> runs = [Run(Path(m), m, t, 0, TrainConfig(), metrics, None)
    ...         for m, t in [("zeta", "B"), ("fixed", "A"), ("sard", "B")]]
    >>> methods_and_tasks(runs)
    (['sard', 'fixed', 'zeta'], ['A', 'B'])
    """
    order = [*METHODS, *NGE_METHODS]
    methods = sorted({r.method for r in runs}, key=lambda m: (order.index(m) if m in order else len(order), m))
    return methods, sorted({r.task for r in runs})


def relative_path(path: Path, root: Path) -> str:
    """``path`` relative to ``root`` with ``/`` separators: how the report's pages link the files and runs.

    >>> relative_path(Path("runs/grid/run-0"), Path("runs/grid/report"))
    '../run-0'
    """
    return os.path.relpath(path, root).replace(os.sep, "/")


def copy_best_mjcf(run: Run, dest: str | os.PathLike) -> Path:
    """Copy the MJCF of the run's best design (its ``best_design.xml``) to ``dest``; returns ``dest``.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     _ = (Path(d) / "best_design.xml").write_text("<mujoco/>")
    ...     run = Run(Path(d), "sard", "LocomotionFlat", 0, TrainConfig(), (), None)
    ...     copy_best_mjcf(run, Path(d) / "copy.xml").read_text()
    '<mujoco/>'

    Raises
    ------
    FileNotFoundError
        If the run has no ``best_design.xml`` (naming the run).
    """
    source = run.path / "best_design.xml"
    if not source.is_file():
        raise FileNotFoundError(f"run {os.fspath(run.path)!r} has no best_design.xml")
    shutil.copyfile(source, dest)
    return Path(dest)


def checkpoint_agent_state(run: Run) -> dict[str, Any] | None:
    """The trained agent's weights (``state_dict``) in the run's ``checkpoint.pt``
    (:func:`sard.train.load_checkpoint`), or ``None`` where the run has no checkpoint. Needs torch only then.

    >>> checkpoint_agent_state(Run(Path("no-such-run"), "sard", "LocomotionFlat", 0, TrainConfig(), (), None)) is None
    True
    """
    path = run.path / "checkpoint.pt"
    if not path.exists():
        return None
    from .train import load_checkpoint

    return load_checkpoint(path)["agent"]
