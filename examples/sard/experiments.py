"""Experiment grids: every comparison of the paper (a method of :mod:`sard.methods`) run over tasks x seeds from one
TOML file.

**SARD + NGE runs** (``sard-nge``). The step budget ``timesteps`` counts the env steps the fitness evaluations
spend (every hill-climbing episode, to its termination or ``max_episode_steps``); generations run until that count
reaches the budget, and each generation's ``metrics.jsonl`` line reports it as ``total_steps`` (``design_steps``
is 0). A line's ``mean_return`` is the *best fitness of the population*: the best evolved open-loop gait's
episode return (``population_mean`` is the population's mean), a different quantity from a PPO run's mean
episode return of its stochastic policy's batch. The design space is the config's (``n``, ``max_depth``,
``max_children``), the search is :func:`sard.train.make_search`'s, episodes last ``max_episode_steps``; the
population and the climb come from the grid's optional ``[nge]`` table (:class:`NGESettings`). The run directory
holds NGE's ``checkpoint.json`` (atomic; it tells done from unfinished and resumes the run) and ``history.jsonl``,
with ``config.toml``, ``metrics.jsonl`` (rewritten from the checkpoint after each generation),
``best_design.json`` (its ``"gait"`` entry: the best individual's per-node ``(amplitude, phase)`` rows and the
frequency, which :mod:`sard.report` rolls out), ``best_design.xml`` and ``experiment.json``.

**The grid file** (TOML)::

    out = "runs/grid"               # the runs go to <out>/<task>/<method slug>/seed<k>
    methods = ["sard", "transform2act", "fixed:H_{2,0}"]
    tasks = ["LocomotionFlat", "PointNav"]
    seeds = [0, 1, 2]
    workers = 2                     # optional: parallel processes (1: in sequence, the default)
    preset = "cpu"                  # optional: "cpu" (default) or "paper"

    [config]                        # optional: TrainConfig fields shared by every run
    timesteps = 20000

    [nge]                           # optional: NGESettings fields of sard-nge runs
    population = 8

    [[more_seeds]]                  # optional, repeatable: more seeds for some cells (five where a test is close)
    tasks = ["PointNav"]
    methods = ["sard", "transform2act"]
    seeds = [3, 4]

A relative ``out`` is taken relative to the grid file. A ``[[more_seeds]]`` table (:class:`MoreSeeds`) adds its
seeds to the cells of its tasks x methods only, which must be the grid's; its runs come after the grid's own, and
the report counts each cell's seeds (``n = 3/5``), so a close comparison gets five seeds on both sides without
training every cell again. A run whose ``metrics.jsonl`` already reaches its budget is
skipped (a ``sard-nge`` run: whose NGE checkpoint does); one with a checkpoint short of it resumes
(``resume=True``); the rest start fresh. Each run directory also
holds ``experiment.json`` (method, task, seed), which :mod:`sard.report` reads to group runs. Each run takes its
directory's lock (:class:`sard.rundir.RunDir`) before it reads or writes anything there, ``experiment.json``
included: a grid run onto a directory another run holds fails at once with a
:class:`~sard.rundir.RunLockedError` naming the holder and leaves the holder's files as they are (NGE runs too,
whose stale temporary files a killed run left are removed when the lock is taken).

**On a cluster.** :func:`run_grid` takes any ``concurrent.futures.Executor`` (as the NGE adapter does): a Dask
``Client(...).get_executor()``, :class:`sard.ray_backend.RayExecutor` (``--ray`` on the command line, ``--ray-address``
for an existing cluster) or a process pool. Each run is one call of :func:`run_one` wherever it lands; it reads and
writes only its own run directory (which must be on a file system the workers share), so a run interrupted on one
node resumes from its checkpoint on another, and the run files are those of the serial grid.

Command line::

    python -m sard.experiments grid.toml [--workers 2] [--ray [--ray-address ADDRESS]] [--no-report]

Examples
--------
>>> import tempfile; run_state(tempfile.mkdtemp(), 100)
'new'
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import sys
import time
import tomllib
from collections.abc import Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from symdesign.io import write_text_atomic

from . import robots
from .config import TrainConfig, config_differences, load_toml, save_toml
from .gait import CountingGaitFitness
from .methods import NGE_METHODS, NGESettings, RunSpec, canonical_methods, method_overrides, slug
from .report import write_report
from .rundir import DiskFullError, RunDir, latest_checkpoint, read_metrics
from .tasks import TASKS

__all__ = ["Grid", "MoreSeeds", "load_grid", "main", "run_grid", "run_one", "run_state"]


def _seeds(value: Any, where: str) -> None:
    for s in value:
        if isinstance(s, bool) or not isinstance(s, int) or s < 0:
            raise ValueError(f"{where} must hold ints >= 0, got {s!r}")


@dataclass(frozen=True)
class MoreSeeds:
    """Seeds beyond the grid's own for the cells of ``tasks`` x ``methods`` (a grid file's ``[[more_seeds]]``).

    Attributes
    ----------
    tasks, methods : tuple of str
        Tasks and methods of the grid.
    seeds : tuple of int
        Seeds the grid does not already run.

    Examples
    --------
    >>> grid = Grid(("sard", "transform2act"), ("PointNav",), (0, 1), Path("runs"),
    ...             more_seeds=[{"tasks": ["PointNav"], "methods": ["transform2act"], "seeds": [2]}])
    >>> [(s.method, s.seed) for s in grid.runs()]
    [('sard', 0), ('transform2act', 0), ('sard', 1), ('transform2act', 1), ('transform2act', 2)]
    """

    tasks: tuple[str, ...]
    methods: tuple[str, ...]
    seeds: tuple[int, ...]

    def __post_init__(self) -> None:
        for name in ("tasks", "methods", "seeds"):
            value = getattr(self, name)
            if isinstance(value, list):
                object.__setattr__(self, name, value := tuple(value))
            if not isinstance(value, tuple) or not value:
                raise ValueError(f"MoreSeeds.{name} must be a non-empty list, got {value!r}")
            if len(set(value)) != len(value):
                raise ValueError(f"MoreSeeds.{name} has duplicates: {value!r}")
        _seeds(self.seeds, "MoreSeeds.seeds")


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
    nge : NGESettings
        The settings of the ``sard-nge`` runs (a dict of its fields is accepted).
    more_seeds : tuple of MoreSeeds
        Seeds beyond ``seeds`` for some cells (dicts of its fields are accepted); their runs come last.
    """

    methods: tuple[str, ...]
    tasks: tuple[str, ...]
    seeds: tuple[int, ...]
    out: Path
    config: dict[str, Any] = field(default_factory=dict)
    preset: str = "cpu"
    workers: int = 1
    nge: NGESettings = field(default_factory=NGESettings)
    more_seeds: tuple[MoreSeeds, ...] = ()

    def __post_init__(self) -> None:
        if isinstance(self.nge, dict):
            try:
                object.__setattr__(self, "nge", NGESettings(**self.nge))
            except TypeError as exc:
                raise ValueError(f"Grid.nge: {exc}; the fields are {sorted(asdict(NGESettings()))}") from None
        if not isinstance(self.nge, NGESettings):
            raise ValueError(f"Grid.nge must be NGESettings or a dict, got {self.nge!r}")
        for name in ("methods", "tasks", "seeds"):
            value = getattr(self, name)
            if not isinstance(value, tuple) or not value:
                raise ValueError(f"Grid.{name} must be a non-empty tuple, got {value!r}")
            if len(set(value)) != len(value):
                raise ValueError(f"Grid.{name} has duplicates: {value!r}")
        object.__setattr__(self, "methods", canonical_methods(self.methods, self.config.get("n", 4)))
        for t in self.tasks:
            if t not in TASKS:
                raise ValueError(f"Grid.tasks: unknown task {t!r}; the tasks are {sorted(TASKS)}")
        _seeds(self.seeds, "Grid.seeds")
        self._check_more_seeds()
        bad = sorted(set(self.config) & {"task", "seed", "symmetry", "K", "candidates", "design"})
        if bad:
            raise ValueError(f"Grid.config must not set {bad}: the grid's methods, tasks and seeds set them")
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 1:
            raise ValueError(f"Grid.workers must be an int >= 1, got {self.workers!r}")
        self.runs()  # validates every configuration up front

    def _check_more_seeds(self) -> None:
        more = []
        for entry in self.more_seeds:
            if isinstance(entry, dict):
                try:
                    entry = MoreSeeds(**entry)
                except TypeError as exc:
                    raise ValueError(f"Grid.more_seeds: {exc}; the fields are ['methods', 'seeds', 'tasks']") from None
            if not isinstance(entry, MoreSeeds):
                raise ValueError(f"Grid.more_seeds must hold MoreSeeds or dicts, got {entry!r}")
            methods = canonical_methods(entry.methods, self.config.get("n", 4))
            for name, value, known in (("tasks", entry.tasks, self.tasks), ("methods", methods, self.methods)):
                unknown = [v for v in value if v not in known]
                if unknown:
                    raise ValueError(f"Grid.more_seeds: {name} {unknown} are not the grid's; its {name} are "
                                     f"{list(known)}")
            more.append(MoreSeeds(entry.tasks, methods, entry.seeds))
        cells = {(t, m, s) for t in self.tasks for m in self.methods for s in self.seeds}
        for entry in more:
            added = {(t, m, s) for t in entry.tasks for m in entry.methods for s in entry.seeds}
            if again := sorted(added & cells):
                task, method, seed = again[0]
                raise ValueError(f"Grid.more_seeds: seed {seed} of ({task!r}, {method!r}) is already run; give "
                                 f"each run once")
            cells |= added
        object.__setattr__(self, "more_seeds", tuple(more))

    def runs(self) -> list[RunSpec]:
        """Every run, seed-major (then task, then method): each seed of every cell comes before the next seed, so a
        grid stopped part-way has compared every method on every task with as many seeds as it finished; then the
        runs of ``more_seeds``, in the same order.

        >>> [(s.seed, s.task) for s in Grid(("sard",), ("PointNav", "Patrol"), (0, 1), Path("runs")).runs()]
        [(0, 'PointNav'), (0, 'Patrol'), (1, 'PointNav'), (1, 'Patrol')]
        """
        cells = [(seed, task, method) for seed in self.seeds for task in self.tasks for method in self.methods]
        cells += [(seed, task, method) for more in self.more_seeds for seed in more.seeds
                  for task in self.tasks if task in more.tasks for method in self.methods if method in more.methods]
        specs = []
        for seed, task, method in cells:
            fields = {**self.config, **method_overrides(method), "task": task, "seed": seed}
            try:
                cfg = TrainConfig.from_dict(fields, preset=self.preset)
            except ValueError as exc:
                raise ValueError(f"grid run (method {method!r}, task {task!r}, seed {seed}): {exc}") from None
            specs.append(RunSpec(method, task, seed, cfg, self.out / task / slug(method) / f"seed{seed}", self.nge))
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
    known = {"out", "methods", "tasks", "seeds", "workers", "preset", "config", "nge", "more_seeds"}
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
                workers=data.get("workers", 1), nge=dict(data.get("nge", {})),
                more_seeds=tuple(data.get("more_seeds", ())))


def run_state(out: str | os.PathLike, timesteps: int, method: str = "") -> str:
    """``"done"`` (``metrics.jsonl`` reaches ``timesteps``), ``"partial"`` (a checkpoint short of it) or ``"new"``.

    A finished run stays done without its checkpoint (the committed copies of a run's small files, or a run whose
    checkpoints were removed to save disk); with no checkpoint to resume from, a larger budget trains it anew.

    For a method of :data:`NGE_METHODS` the NGE checkpoint ``checkpoint.json`` decides: its last generation's
    counted env steps against ``timesteps``.

    >>> import tempfile; run_state(tempfile.mkdtemp(), 100), run_state(tempfile.mkdtemp(), 100, "sard-nge")
    ('new', 'new')
    """
    out = Path(out)
    if method in NGE_METHODS:
        if not (out / "checkpoint.json").exists():
            return "new"
        history = json.loads((out / "checkpoint.json").read_text())["history"]
        return "done" if history and history[-1]["env_steps"] >= timesteps else "partial"
    records = read_metrics(out / "metrics.jsonl")
    if records and records[-1]["total_steps"] >= timesteps:  # a torn last line (a run killed mid-write) is dropped
        return "done"
    return "partial" if _has_checkpoint(out) else "new"


def _has_checkpoint(out: Path) -> bool:
    """Whether the run folder ``out`` holds a training checkpoint (the latest or the one before it)."""
    return (out / "checkpoint.pt").exists() or (out / "checkpoint.prev").exists()


def run_one(spec: RunSpec, progress: bool = False) -> dict[str, Any]:
    """Train one run unless it is finished: start it, or resume it from its checkpoint; all of it holding the run
    directory's lock (module docstring).

    Returns
    -------
    dict
        ``method``, ``task``, ``seed``, ``out`` (str), ``action`` (``"skipped"``, ``"resumed"`` or ``"trained"``)
        and ``seconds``.

    Raises
    ------
    sard.rundir.RunLockedError
        If another run holds the run directory (nothing in it is touched).
    """
    if spec.method in NGE_METHODS:
        if len(spec.config.ns) > 1:  # refused before anything is created
            raise ValueError(f"{spec.method} evolves designs of one n; got n = {spec.config.n} (TrainConfig.n): the "
                             f"population shares one Dih_n")
        with RunDir.open(spec.out):
            return _run_nge(spec, progress)
    from .train import train

    t0 = time.perf_counter()
    with RunDir.open(spec.out) as run:
        state = run_state(spec.out, spec.config.timesteps)
        if state != "new":
            saved = (TrainConfig.from_dict(latest_checkpoint(spec.out)[0]["config"]) if _has_checkpoint(spec.out)
                     else load_toml(spec.out / "config.toml"))
            diff = config_differences(saved, spec.config)
            if diff:
                raise ValueError(f"run directory {os.fspath(spec.out)!r} holds a run with another configuration "
                                 f"({'; '.join(diff)}); remove it or change the grid's out")
        if state != "done":
            write_text_atomic(spec.out / "experiment.json", json.dumps(
                {"method": spec.method, "task": spec.task, "seed": spec.seed}, indent=1) + "\n")
            train(spec.config, run, resume=state == "partial", progress=progress)
    action = {"done": "skipped", "partial": "resumed", "new": "trained"}[state]
    return {"method": spec.method, "task": spec.task, "seed": spec.seed, "out": os.fspath(spec.out), "action": action,
            "seconds": time.perf_counter() - t0}


def _nge_fitness(spec: RunSpec) -> CountingGaitFitness:
    """The step-counting gait fitness of a ``sard-nge`` run."""
    cfg, s = spec.config, spec.nge
    return CountingGaitFitness(cfg.task, steps=cfg.max_episode_steps, iterations=s.iterations, frequency=s.frequency,
                               sigma=s.sigma, seed=cfg.seed)


def _nge_files(out: Path, evo: Any, cfg: TrainConfig, s: NGESettings) -> None:
    """Rewrite ``metrics.jsonl`` from the loop's history and export the best individual if it is new."""
    import numpy as np

    lines = []
    for r in evo.history:
        best = float("nan") if r["best"] is None else r["best"]
        lines.append(json.dumps({
            "iteration": r["generation"], "point": r["point"], "total_steps": r["env_steps"],
            "env_steps": r["env_steps"], "design_steps": 0, "mean_return": best, "best_return": best,
            "population_mean": r["mean"], "evaluations": r["evaluations"], "errors": len(r["errors"]),
            "mutations": r["mutations"]}) + "\n")
    write_text_atomic(out / "metrics.jsonl", "".join(lines))
    fitness = np.array([-np.inf if f is None else f for f in evo.fitness])
    if not np.isfinite(fitness).any():
        return
    i = int(np.argmax(fitness))
    best_file = out / "best_design.json"
    old = json.loads(best_file.read_text())["return"] if best_file.exists() else -np.inf
    if fitness[i] > old:
        design, params, last = evo.population[i], evo.params[i], evo.history[-1]
        write_text_atomic(best_file, json.dumps({
            "return": float(fitness[i]), "point": last["point"], "iteration": last["generation"],
            "design": design.to_dict(),
            "gait": {"params": np.asarray(params).tolist(), "frequency": s.frequency,
                     "steps": cfg.max_episode_steps}}, indent=1))
        write_text_atomic(out / "best_design.xml", robots.to_mjcf(design))


def _run_nge(spec: RunSpec, progress: bool = False) -> dict[str, Any]:
    """:func:`run_one` for a ``sard-nge`` run (module docstring), its run directory's lock held by the caller."""
    import math

    import symdesign as sd
    from symdesign.adapters.nge import Evolution, EvolutionConfig, MutationConfig, random_population

    from .train import make_search

    cfg, s, out = spec.config, spec.nge, spec.out
    state = run_state(out, cfg.timesteps, spec.method)
    experiment = {"method": spec.method, "task": spec.task, "seed": spec.seed, "nge": asdict(s)}
    if state != "new":
        diff = config_differences(load_toml(out / "config.toml"), cfg)
        old = json.loads((out / "experiment.json").read_text()).get("nge")
        diff += [] if old == asdict(s) else [f"nge: saved {old!r}, given {asdict(s)!r}"]
        if diff:
            raise ValueError(f"run directory {os.fspath(out)!r} holds a run with another configuration "
                             f"({'; '.join(diff)}); remove it or change the grid's out")
    t0 = time.perf_counter()
    if state != "done":
        fitness = _nge_fitness(spec)

        def annotate() -> dict[str, Any]:  # every generation's record holds the cumulative env steps
            return {"env_steps": int(fitness.counter[0])}

        checkpoint, history = out / "checkpoint.json", out / "history.jsonl"
        if state == "partial":
            evo = Evolution.resume(checkpoint, fitness, history=history, annotate=annotate)
            fitness.counter[0] = evo.history[-1]["env_steps"]
        else:
            out.mkdir(parents=True, exist_ok=True)
            for name in ("metrics.jsonl", "best_design.json", "best_design.xml"):
                (out / name).unlink(missing_ok=True)
            save_toml(cfg, out / "config.toml")
            # planned generations: the budget spent with every episode at full length (a lower bound)
            per_eval = (s.iterations + 1) * cfg.max_episode_steps
            children = s.population - min(max(round(0.5 * s.population), 1), s.population - 1)
            planned = 1 + max(0, math.ceil((cfg.timesteps - s.population * per_eval) / (children * per_eval)))
            experiment["planned_generations"] = planned
            write_text_atomic(out / "experiment.json", json.dumps(experiment, indent=1) + "\n")
            mutation = MutationConfig(max_depth=cfg.max_depth, max_children=cfg.max_children)
            population = random_population(sd.Dihedral(cfg.n), s.population, seed=cfg.seed, config=mutation,
                                           scalar_dim=3)
            evo = Evolution(fitness, population, EvolutionConfig(generations=planned, seed=cfg.seed), mutation,
                            search=make_search(cfg), checkpoint=checkpoint, history=history, annotate=annotate)
        _nge_files(out, evo, cfg, s)
        while fitness.counter[0] < cfg.timesteps:
            record = evo.step()
            _nge_files(out, evo, cfg, s)
            if progress:
                print(f"{record['env_steps']} steps | generation {record['generation']} | point {record['point']} "
                      f"| best {record['best']}", flush=True)
    action = {"done": "skipped", "partial": "resumed", "new": "trained"}[state]
    return {"method": spec.method, "task": spec.task, "seed": spec.seed, "out": os.fspath(out), "action": action,
            "seconds": time.perf_counter() - t0}


def run_grid(grid: Grid, workers: int | None = None, progress: bool = True, executor: Executor | None = None,
             ) -> list[dict[str, Any]]:
    """Run every run of ``grid`` (in sequence, in ``workers`` spawned processes, or on ``executor``), skipping
    finished ones.

    Parameters
    ----------
    grid : Grid
    workers : int, optional
        Overrides ``grid.workers``.
    progress : bool
        Print one line per finished run.
    executor : concurrent.futures.Executor, optional
        Where to run the runs (module docstring: Dask, Ray, a pool); ``workers`` is then unused.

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
    if executor is None and workers == 1:
        for spec in specs:
            results.append(run_one(spec))
            report(results[-1])
        return results
    if executor is not None:
        return _run_on(executor, specs, report)
    # spawn: a fresh interpreter per worker (torch and MuJoCo are not fork-safe once initialised)
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        return _run_on(pool, specs, report)


def _run_on(executor: Executor, specs: Sequence[RunSpec], report: Any) -> list[dict[str, Any]]:
    """:func:`run_one` of every spec on ``executor``; the results in ``specs`` order."""
    if not isinstance(executor, Executor):
        raise TypeError(f"executor must be a concurrent.futures.Executor, got {type(executor).__name__}")
    results = []
    for fut in [executor.submit(run_one, spec) for spec in specs]:
        results.append(fut.result())
        report(results[-1])
    return results


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (module docstring); returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(prog="python -m sard.experiments", description=__doc__.split("\n")[0])
    p.add_argument("grid", type=Path, help="the grid TOML file")
    p.add_argument("--workers", type=int, help="parallel processes (default: the file's, else 1)")
    p.add_argument("--no-report", action="store_true", help="do not write the report (<out>/report)")
    p.add_argument("--ray", action="store_true", help="run the runs as Ray tasks (the cluster extra)")
    p.add_argument("--ray-address", default="", help="with --ray: an existing cluster (default: a local one)")
    args = p.parse_args(argv)
    try:
        grid = load_grid(args.grid)
        executor = None
        if args.ray:
            from .ray_backend import RayExecutor

            executor = RayExecutor(args.ray_address)
        run_grid(grid, workers=args.workers, executor=executor)
    except (ValueError, FileNotFoundError, FileExistsError, TypeError, DiskFullError) as exc:  # RunLockedError too
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not args.no_report:
        index = write_report([grid.out], grid.out / "report")
        print(f"report: {os.fspath(index)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
