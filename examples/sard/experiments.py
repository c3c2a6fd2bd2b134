"""Experiment grids: every comparison of the paper as one method name, run over tasks x seeds from one TOML file.

A *method* is a name that maps to :class:`~sard.config.TrainConfig` fields (:data:`METHODS`, plus
``"fixed:<point name>"`` for any point of the symmetry space):

=====================  ===========================================================================
``sard``               SARD: the symmetry search over the space with ``K = 3`` midpoints per edge
``sard-k1``            SARD with ``K = 1`` (subgroups only)
``sard-k5``            SARD with ``K = 5``
``sard-unstructured``  SARD searching every point at once (no lattice neighbourhoods)
``transform2act``      Transform2Act-like: the trivial group throughout (``symmetry = "none"``)
``handcrafted-ant``    the Handcrafted Ant: gymnasium's Ant imported (:func:`sard.robots.import_ant`), control
                       training only on that one design (``design = "ant"``, ``symmetry = "none"``)
``fixed:<name>``       one fixed point, e.g. ``fixed:H_{2,0}``, ``fixed:H_{1,0}``, ``fixed:K_0``
=====================  ===========================================================================

Not available: ``sard-nge`` (see :data:`UNAVAILABLE` for why).

**The grid file** (TOML)::

    out = "runs/grid"               # the runs go to <out>/<task>/<method slug>/seed<k>
    methods = ["sard", "transform2act", "fixed:H_{2,0}"]
    tasks = ["LocomotionFlat", "PointNav"]
    seeds = [0, 1, 2]
    workers = 2                     # optional: parallel processes (1: in sequence, the default)
    preset = "cpu"                  # optional: "cpu" (default) or "paper"

    [config]                        # optional: TrainConfig fields shared by every run
    timesteps = 20000

A relative ``out`` is taken relative to the grid file. A run whose ``metrics.jsonl`` already reaches its budget is
skipped; one with a checkpoint short of it resumes (``resume=True``); the rest start fresh. Each run directory also
holds ``experiment.json`` (method, task, seed), which :mod:`sard.report` reads to group runs.

Command line::

    python -m sard.experiments grid.toml [--workers 2] [--no-report]

Examples
--------
>>> method_overrides("sard-k5")
{'symmetry': 'search', 'K': 5}
>>> method_overrides("fixed:H_{2,0}")
{'symmetry': 'fixed:H_{2,0}'}
>>> slug("fixed:H_{2,0}")
'fixed-H_2_0'
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import re
import sys
import time
import tomllib
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .config import TrainConfig
from .tasks import TASKS

__all__ = ["METHODS", "UNAVAILABLE", "Grid", "RunSpec", "load_grid", "method_of", "method_overrides", "run_grid",
           "run_one", "run_state", "slug"]

#: The named methods and the TrainConfig fields each sets (``fixed:<name>`` is accepted on top of these).
METHODS: dict[str, dict[str, Any]] = {
    "sard": {"symmetry": "search", "K": 3},
    "sard-k1": {"symmetry": "search", "K": 1},
    "sard-k5": {"symmetry": "search", "K": 5},
    "sard-unstructured": {"symmetry": "search", "K": 3, "unstructured": True},
    "transform2act": {"symmetry": "none"},
    "handcrafted-ant": {"symmetry": "none", "design": "ant"},
}

#: Methods of the paper this runner cannot express with the current training API, and why.
UNAVAILABLE: dict[str, str] = {
    "sard-nge": "an NGE run (symdesign.adapters.nge.Evolution with examples/nge_mujoco.py's open-loop sine-gait "
                "fitness) is not a PPO run, and this runner and sard.report read every run as one: run_state needs "
                "a PPO checkpoint.pt to tell finished from unfinished runs, the report loads config.toml as a "
                "TrainConfig (which has no NGE fields) and renders the best robot with the checkpoint's control "
                "policy; run it with examples/nge_mujoco.py instead",
}


def method_overrides(method: str) -> dict[str, Any]:
    """The :class:`~sard.config.TrainConfig` fields that define ``method``.

    Raises
    ------
    ValueError
        For an unknown or unavailable method (the message lists the known ones).
    """
    if not isinstance(method, str):
        raise TypeError(f"method must be a str, got {type(method).__name__}")
    if method in METHODS:
        return dict(METHODS[method])
    if method.startswith("fixed:") and len(method) > len("fixed:"):
        return {"symmetry": method}
    if method in UNAVAILABLE:
        raise ValueError(f"method {method!r} is not available: {UNAVAILABLE[method]}")
    raise ValueError(f"unknown method {method!r}; the methods are {sorted(METHODS)} and 'fixed:<point name>'")


def method_of(cfg: TrainConfig) -> str:
    """The method name of a configuration (the inverse of :func:`method_overrides`, for runs made without a grid).

    >>> method_of(TrainConfig(symmetry="none")), method_of(TrainConfig(K=5))
    ('transform2act', 'sard-k5')
    >>> method_of(TrainConfig(symmetry="none", design="ant"))
    'handcrafted-ant'
    """
    if cfg.design == "ant":
        return "handcrafted-ant"
    if cfg.design:
        return "fixed-design"
    if cfg.symmetry.startswith("fixed:"):
        return cfg.symmetry
    if cfg.symmetry == "none":
        return "transform2act"
    for name, fields in METHODS.items():
        if fields["symmetry"] == "search" and fields["K"] == cfg.K and fields.get("unstructured", False) == \
                cfg.unstructured:
            return name
    return f"search-K{cfg.K}" + ("-unstructured" if cfg.unstructured else "")


def slug(method: str) -> str:
    """A directory name for a method: runs of anything but letters, digits, ``_``, ``.`` and ``-`` become ``-`` or
    ``_`` (braces and commas of point names become ``_``)."""
    s = re.sub(r"[{},]+", "_", method).strip("_")
    s = re.sub(r"_+", "_", s)
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", s)


@dataclass(frozen=True)
class RunSpec:
    """One run of a grid: its method, task, seed, full configuration and directory."""

    method: str
    task: str
    seed: int
    config: TrainConfig
    out: Path


@dataclass(frozen=True)
class Grid:
    """Methods x tasks x seeds on top of shared configuration fields (see the module docstring for the file).

    Attributes
    ----------
    methods, tasks : tuple of str
    seeds : tuple of int
    out : Path
        The root of the run directories.
    config : dict
        TrainConfig fields shared by every run (a method's own fields win over these, the task and seed too).
    preset : str
        ``"cpu"`` or ``"paper"``.
    workers : int
        Parallel processes (1 runs in sequence in this process).
    """

    methods: tuple[str, ...]
    tasks: tuple[str, ...]
    seeds: tuple[int, ...]
    out: Path
    config: dict[str, Any] = field(default_factory=dict)
    preset: str = "cpu"
    workers: int = 1

    def __post_init__(self) -> None:
        for name in ("methods", "tasks", "seeds"):
            value = getattr(self, name)
            if not isinstance(value, tuple) or not value:
                raise ValueError(f"Grid.{name} must be a non-empty tuple, got {value!r}")
            if len(set(value)) != len(value):
                raise ValueError(f"Grid.{name} has duplicates: {value!r}")
        for m in self.methods:
            method_overrides(m)
        for t in self.tasks:
            if t not in TASKS:
                raise ValueError(f"Grid.tasks: unknown task {t!r}; the tasks are {sorted(TASKS)}")
        for s in self.seeds:
            if isinstance(s, bool) or not isinstance(s, int) or s < 0:
                raise ValueError(f"Grid.seeds must hold ints >= 0, got {s!r}")
        bad = sorted(set(self.config) & {"task", "seed", "symmetry", "K", "unstructured", "design"})
        if bad:
            raise ValueError(f"Grid.config must not set {bad}: the grid's methods, tasks and seeds set them")
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 1:
            raise ValueError(f"Grid.workers must be an int >= 1, got {self.workers!r}")
        self.runs()  # validates every configuration up front

    def runs(self) -> list[RunSpec]:
        """Every run, task-major then method then seed."""
        specs = []
        for task in self.tasks:
            for method in self.methods:
                for seed in self.seeds:
                    fields = {**self.config, **method_overrides(method), "task": task, "seed": seed}
                    try:
                        cfg = TrainConfig.from_dict(fields, preset=self.preset)
                    except ValueError as exc:
                        raise ValueError(f"grid run (method {method!r}, task {task!r}, seed {seed}): {exc}") from None
                    specs.append(RunSpec(method, task, seed, cfg, self.out / task / slug(method) / f"seed{seed}"))
        return specs


def load_grid(path: str | os.PathLike) -> Grid:
    """Read a grid file (module docstring); a relative ``out`` is relative to the file's folder."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"grid file {os.fspath(path)!r} does not exist") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"grid file {os.fspath(path)!r} is not valid TOML: {exc}") from None
    known = {"out", "methods", "tasks", "seeds", "workers", "preset", "config"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise ValueError(f"grid file {os.fspath(path)!r}: unknown keys {unknown}; the keys are {sorted(known)}")
    missing = sorted({"out", "methods", "tasks", "seeds"} - set(data))
    if missing:
        raise ValueError(f"grid file {os.fspath(path)!r}: missing keys {missing}")
    out = Path(data["out"])
    if not out.is_absolute():
        out = (path.parent / out).resolve()
    return Grid(tuple(data["methods"]), tuple(data["tasks"]), tuple(data["seeds"]), out,
                config=dict(data.get("config", {})), preset=data.get("preset", "cpu"),
                workers=data.get("workers", 1))


def run_state(out: str | os.PathLike, timesteps: int) -> str:
    """``"done"`` (``metrics.jsonl`` reaches ``timesteps``), ``"partial"`` (a checkpoint short of it) or ``"new"``.

    >>> import tempfile; run_state(tempfile.mkdtemp(), 100)
    'new'
    """
    out = Path(out)
    if not (out / "checkpoint.pt").exists():
        return "new"
    lines = [ln for ln in (out / "metrics.jsonl").read_text().splitlines() if ln.strip()] \
        if (out / "metrics.jsonl").exists() else []
    if lines and json.loads(lines[-1])["total_steps"] >= timesteps:
        return "done"
    return "partial"


def run_one(spec: RunSpec, progress: bool = False) -> dict[str, Any]:
    """Train one run unless it is finished: start it, or resume it from its checkpoint.

    Returns
    -------
    dict
        ``method``, ``task``, ``seed``, ``out`` (str), ``action`` (``"skipped"``, ``"resumed"`` or ``"trained"``)
        and ``seconds``.
    """
    from .train import load_checkpoint, train

    state = run_state(spec.out, spec.config.timesteps)
    if state != "new":
        saved = TrainConfig.from_dict(load_checkpoint(spec.out / "checkpoint.pt")["config"])
        diff = sorted(k for k, v in spec.config.to_dict().items() if k != "timesteps" and saved.to_dict()[k] != v)
        if diff:
            raise ValueError(f"run directory {os.fspath(spec.out)!r} holds a run with another configuration (fields "
                             f"{diff} differ); remove it or change the grid's out")
    t0 = time.perf_counter()
    if state != "done":
        spec.out.mkdir(parents=True, exist_ok=True)
        (spec.out / "experiment.json").write_text(json.dumps(
            {"method": spec.method, "task": spec.task, "seed": spec.seed}, indent=1) + "\n")
        train(spec.config, spec.out, resume=state == "partial", progress=progress)
    action = {"done": "skipped", "partial": "resumed", "new": "trained"}[state]
    return {"method": spec.method, "task": spec.task, "seed": spec.seed, "out": os.fspath(spec.out), "action": action,
            "seconds": time.perf_counter() - t0}


def run_grid(grid: Grid, workers: int | None = None, progress: bool = True) -> list[dict[str, Any]]:
    """Run every run of ``grid`` (in sequence, or in ``workers`` spawned processes), skipping finished ones.

    Parameters
    ----------
    grid : Grid
    workers : int, optional
        Overrides ``grid.workers``.
    progress : bool
        Print one line per finished run.

    Returns
    -------
    list of dict
        :func:`run_one`'s result for every run, in :meth:`Grid.runs` order.
    """
    workers = grid.workers if workers is None else workers
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be an int >= 1, got {workers!r}")
    specs = grid.runs()

    def report(r: dict[str, Any]) -> None:
        if progress:
            print(f"[{r['action']}] {r['method']} on {r['task']}, seed {r['seed']} ({r['seconds']:.0f} s): "
                  f"{r['out']}", flush=True)

    results: list[dict[str, Any]] = []
    if workers == 1:
        for spec in specs:
            results.append(run_one(spec))
            report(results[-1])
        return results
    # spawn: a fresh interpreter per worker (torch and MuJoCo are not fork-safe once initialised)
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(run_one, spec) for spec in specs]
        for fut in futures:
            results.append(fut.result())
            report(results[-1])
    return results


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (module docstring); returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(prog="python -m sard.experiments", description=__doc__.split("\n")[0])
    p.add_argument("grid", type=Path, help="the grid TOML file")
    p.add_argument("--workers", type=int, help="parallel processes (default: the file's, else 1)")
    p.add_argument("--no-report", action="store_true", help="do not write the report (<out>/report)")
    args = p.parse_args(argv)
    try:
        grid = load_grid(args.grid)
        run_grid(grid, workers=args.workers)
    except (ValueError, FileNotFoundError, TypeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not args.no_report:
        from .report import write_report

        index = write_report([grid.out], grid.out / "report")
        print(f"report: {os.fspath(index)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
