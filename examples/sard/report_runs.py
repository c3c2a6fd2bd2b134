"""Reading run directories for the report: each run's method, task, seed, configuration, metrics and best design,
and a run as it stood at an earlier step budget. Every read of a run's files (``metrics.jsonl``, ``config.toml``,
``experiment.json``, ``best_design.json``) happens in this module; :mod:`sard.report_tables`,
:mod:`sard.report_plots`, :mod:`sard.report_replay` and :mod:`sard.report` work on the :class:`Run` it returns.

**Run files are not trusted** (a report may read someone else's runs): a run file is read only if it is a regular
file inside its run directory (a symlink leading out of it, a FIFO, a device or a directory is refused without being
opened for reading), with a bounded read; a method name (``experiment.json``'s ``method``) must be a string of 1 to
:data:`MAX_METHOD_CHARS` printable characters (spaces, tabs and newlines allowed; no other control character, no
lone surrogate) before it names a file (through :func:`sard.methods.slug`) or a page's text (escaped there). A run
whose files break these rules, or whose ``experiment.json`` has no ``method``, is left out with a
:class:`ReportWarning` naming the file and why; a ``best_design.json`` or ``best_design.xml`` that breaks them leaves
the run in, without its best design.
"""

from __future__ import annotations

import json
import math
import os
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from symdesign.validation import check_int

from .config import TrainConfig, load_toml
from .methods import METHODS, NGE_METHODS, method_of
from .rundir import read_bounded, read_metrics

__all__ = ["MAX_METHOD_CHARS", "ReportWarning", "Run", "RunFileRefused", "at_budget", "checkpoint_agent_state",
           "copy_best_mjcf", "final_return", "load_runs", "methods_and_tasks", "relative_path", "run_file"]

#: The longest method name read from a run (a file name holds its slug; the longest of :mod:`sard.methods` is 30).
MAX_METHOD_CHARS = 100
_MAX_JSON_BYTES = 1 << 24


class ReportWarning(UserWarning):
    """A run, or its best design, left out of a report because its files are not what a run writes (the message
    names the file and why)."""


class RunFileRefused(ValueError):
    """A run file that is not read: a symlink leading out of its run, not a regular file, unreadable JSON, a bad
    method name (the message names the file and why)."""


def run_file(run_dir: str | os.PathLike, name: str) -> Path | None:
    """The run file ``name`` of ``run_dir`` if it is a regular file inside the run directory (a symlink to one there
    is followed), ``None`` if there is nothing at that name.

    Raises
    ------
    RunFileRefused
        (a ``ValueError``) naming the file, if it is a symlink leading out of the run directory or not a regular file
        (a directory, a FIFO, a device).

    Examples
    --------
    >>> import tempfile
    >>> d = Path(tempfile.mkdtemp()); (d / "best_design.xml").symlink_to("/etc/hostname")
    >>> run_file(d, "metrics.jsonl") is None
    True
    >>> run_file(d, "best_design.xml")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    sard.report_runs.RunFileRefused: run file '.../best_design.xml' leads out of its run directory (to ...): not read
    """
    path = Path(run_dir) / name
    if not os.path.lexists(path):
        return None
    root, real = Path(run_dir).resolve(), path.resolve()
    if root not in real.parents:
        raise RunFileRefused(f"run file {os.fspath(path)!r} leads out of its run directory (to {os.fspath(real)!r}): "
                             f"not read")
    try:
        regular = real.is_file()  # stat only: a FIFO is not opened
    except OSError:
        regular = False
    if not regular:
        raise RunFileRefused(f"run file {os.fspath(path)!r} is not a regular file: not read")
    return real


def _json_file(run_dir: Path, name: str) -> Any:
    """The JSON content of a run file (:func:`run_file`, bounded), ``None`` where it is absent."""
    path = run_file(run_dir, name)
    if path is None:
        return None
    try:
        return json.loads(read_bounded(path, _MAX_JSON_BYTES, "run file"))
    except (ValueError, RecursionError, OSError) as exc:
        raise RunFileRefused(f"run file {os.fspath(run_dir / name)!r} is not readable JSON ({type(exc).__name__}: "
                             f"{str(exc)[:200]})") from None


def _checked_method(method: object, where: Path) -> str:
    if not (isinstance(method, str) and 1 <= len(method) <= MAX_METHOD_CHARS
            and all(c.isprintable() or c in "\t\n" for c in method)):
        shown = repr(method[:60] if isinstance(method, str) else method)[:80]
        size = f" of {len(method)} characters" if isinstance(method, str) else ""
        raise RunFileRefused(f"run file {os.fspath(where)!r} names the method {shown}{size} (of type "
                             f"{type(method).__name__}); a method is a string of 1 to {MAX_METHOD_CHARS} printable "
                             f"characters")
    return method


def _read_best(run_dir: Path) -> dict[str, Any] | None:
    """``best_design.json``'s content if it is what a run writes (with a readable ``best_design.xml`` beside it),
    else ``None`` (with a :class:`ReportWarning` unless there is none)."""
    try:
        best = _json_file(run_dir, "best_design.json")
    except RunFileRefused as exc:
        warnings.warn(f"{exc}; the run is reported without its best design", ReportWarning, stacklevel=4)
        return None
    if best is None:
        return None
    where = os.fspath(run_dir / "best_design.json")
    ret = best.get("return") if isinstance(best, dict) else None
    iteration = best.get("iteration") if isinstance(best, dict) else None
    if not (isinstance(ret, (int, float)) and not isinstance(ret, bool) and math.isfinite(ret)
            and isinstance(iteration, int) and not isinstance(iteration, bool) and isinstance(best.get("point"), str)
            and isinstance(best.get("design"), dict)):
        warnings.warn(f"run file {where!r} is not a best design (a JSON object with a finite 'return', an int "
                      f"'iteration', a 'point' and a 'design'): the run is reported without its best design",
                      ReportWarning, stacklevel=4)
        return None
    try:
        run_file(run_dir, "best_design.xml")
    except RunFileRefused as exc:
        warnings.warn(f"{exc}; the run is reported without its best design", ReportWarning, stacklevel=4)
        return None
    return best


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
    """The run in ``path``; ``None`` if it has no finished iteration, or (with a :class:`ReportWarning`) if its files
    are refused (module docstring)."""
    try:
        for name in ("metrics.jsonl", "config.toml"):
            run_file(path, name)
        metrics = read_metrics(path / "metrics.jsonl")  # a torn last line (a run being written, or killed) is dropped
        if not metrics:
            return None
        cfg = load_toml(path / "config.toml")
        experiment = _json_file(path, "experiment.json")
        if experiment is None:
            method = method_of(cfg)
        elif not isinstance(experiment, dict) or "method" not in experiment:
            raise RunFileRefused(f"run file {os.fspath(path / 'experiment.json')!r} names no method (a JSON object "
                                 f"with a 'method')")
        else:
            method = _checked_method(experiment["method"], path / "experiment.json")
    except (ValueError, OSError) as exc:  # RunFileRefused, a corrupt metrics line, a bad config file
        warnings.warn(f"run {os.fspath(path)!r} left out of the report: {exc}", ReportWarning, stacklevel=3)
        return None
    return Run(path, method, cfg.task, cfg.seed, cfg, tuple(metrics), _read_best(path))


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
    method and seed; runs with no finished iteration yet are left out, and so (with a :class:`ReportWarning`) are
    runs whose files are refused (module docstring). With ``until``, each run is read as it stood at that many steps
    (:func:`at_budget`).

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
    ValueError
        If it is not a regular file inside the run directory, or larger than 16 MiB (:func:`run_file`).
    """
    source = run_file(run.path, "best_design.xml")
    if source is None:
        raise FileNotFoundError(f"run {os.fspath(run.path)!r} has no best_design.xml")
    Path(dest).write_bytes(read_bounded(source, _MAX_JSON_BYTES, "run file"))
    return Path(dest)


def checkpoint_agent_state(run: Run) -> dict[str, Any] | None:
    """The trained agent's weights (``state_dict``) in the run's ``checkpoint.pt``
    (:func:`sard.train.load_checkpoint`), or ``None`` where the run has no checkpoint. Needs torch only then.

    >>> checkpoint_agent_state(Run(Path("no-such-run"), "sard", "LocomotionFlat", 0, TrainConfig(), (), None)) is None
    True
    """
    path = run_file(run.path, "checkpoint.pt")  # inside the run; load_checkpoint reads regular files only, bounded
    if path is None:
        return None
    from .train import load_checkpoint

    return load_checkpoint(path)["agent"]
