"""The evolution loop: evaluation through any executor, selection, symmetric mutation, SARD's search, checkpoints.

:class:`Evolution` runs plain NGE (a fixed point, the trivial group by default) or SARD + NGE (a
:class:`symdesign.search.SymmetrySearch` chooses the point each generation from the children's mean fitness).
Evaluations go through any ``concurrent.futures.Executor`` (:class:`SerialExecutor` by default); failures and
timeouts are recorded; each generation appends a record to the JSON-lines history and writes an atomic JSON
checkpoint (:func:`symdesign.io.write_json_atomic`) from which :meth:`Evolution.resume` continues exactly.

Examples
--------
>>> import symdesign as sd
>>> from symdesign.adapters.nge import TargetFitness, random_population
>>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 4))
>>> len(evo.run(until=2)), evo.evaluations
(3, 8)
"""

from __future__ import annotations

import json
import math
import numbers
import os
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, Future
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import symdesign as sd
from symdesign.io import write_json_atomic
from symdesign.lattice import Point
from symdesign.search import SymmetrySearch
from symdesign.validation import check_int, check_real, rng_from_state, rng_state

from .history import append_record, write_history
from .mutation import MUTATIONS, Mutation, MutationConfig, check_population, inherit, mutate_population
from .selection import cull_and_refill, ranking, tournament

__all__ = ["Evolution", "EvolutionConfig", "SerialExecutor"]

_FORMAT = "symdesign.adapters.nge.Evolution/2"


@dataclass(frozen=True)
class EvolutionConfig:
    """The loop's settings.

    Parameters
    ----------
    generations : int
        Generations evolved after the initial population's evaluation (generation 0).
    selection : {"cull", "tournament"}
        ``"cull"``: NGE's cull-and-refill (:func:`cull_and_refill`); ``"tournament"``: :func:`tournament`.
    cull_fraction : float
        Fraction of the population culled and refilled with children each generation, in ``(0, 1)``.
    tournament_size : int
        Contestants per tournament.
    elite : int
        Best individuals carried over unchanged by the tournament policy.
    timeout : float or None
        Seconds to wait for each evaluation's result (in submission order, so an evaluation gets at least this
        long once the one before it is in); ``None`` waits forever. A timed-out evaluation is cancelled: with a
        :class:`~symdesign.adapters.nge.WorkerPool` its worker is killed and replaced; other executors cannot stop
        a running call. :class:`SerialExecutor` runs an evaluation to completion at submission, so timeouts need a
        pool or a cluster.
    seed : int
        Seed of the loop's generator (selection and mutation). The search has its own seed.
    on_invalid : {"fail", "raise"}
        What a fitness that is not a finite real number (NaN, inf, a string, ...) or malformed params are:
        ``"fail"`` records a failed evaluation (the individual ranks last, the run goes on, a resume too);
        ``"raise"`` stops the run with the error.

    Examples
    --------
    >>> EvolutionConfig(selection="tournament", elite=2).selection
    'tournament'
    """

    generations: int = 20
    selection: str = "cull"
    cull_fraction: float = 0.5
    tournament_size: int = 3
    elite: int = 1
    timeout: float | None = None
    seed: int = 0
    on_invalid: str = "fail"

    def __post_init__(self) -> None:
        check_int(self.generations, "generations", low=0)
        if self.selection not in ("cull", "tournament"):
            raise ValueError(f"selection must be 'cull' or 'tournament', got {self.selection!r}")
        check_real(self.cull_fraction, "cull_fraction", low=0.0, high=1.0, low_open=True, high_open=True)
        check_int(self.tournament_size, "tournament_size", low=1)
        check_int(self.elite, "elite", low=0)
        if self.timeout is not None:
            check_real(self.timeout, "timeout", low=0.0, low_open=True)
        check_int(self.seed, "seed", low=0)
        if self.on_invalid not in ("fail", "raise"):
            raise ValueError(f"on_invalid must be 'fail' or 'raise', got {self.on_invalid!r}")


class SerialExecutor(Executor):
    """A ``concurrent.futures.Executor`` that runs each call at submission, in the calling process.

    Examples
    --------
    >>> SerialExecutor().submit(pow, 2, 5).result()
    32
    """

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        future: Future = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as err:  # recorded by the future, as a pool would
            future.set_exception(err)
        return future


def _collect(futures: Sequence[Any], timeout: float | None) -> list[tuple[Any, str | None]]:
    """``(value, None)`` or ``(None, error)`` per future, waiting in order, each at most ``timeout`` seconds."""
    out = []
    for f in futures:
        try:
            out.append((f.result(timeout=timeout), None))
        except Exception as err:
            if isinstance(err, TimeoutError) and not f.done():
                f.cancel()
                out.append((None, f"TimeoutError: no result within timeout = {timeout} s"))
            else:
                out.append((None, f"{type(err).__name__}: {err}"))
    return out


def _as_result(value: Any, design: sd.DesignGraph, where: str) -> tuple[float, np.ndarray | None]:
    """``(fitness, params)`` from what ``evaluate`` returned: a real number or a ``(fitness, params)`` pair."""
    fitness, params = value if isinstance(value, tuple) and len(value) == 2 else (value, None)
    numeric = isinstance(fitness, numbers.Real) or (
        isinstance(fitness, np.ndarray) and fitness.shape == () and np.issubdtype(fitness.dtype, np.number))
    if isinstance(fitness, (bool, np.bool_)) or not numeric:
        raise TypeError(f"evaluate must return a real fitness or (fitness, params), got {value!r} for {where}")
    fitness = float(fitness)
    if not math.isfinite(fitness):
        raise ValueError(f"evaluate returned a non-finite fitness {fitness} for {where}; raise an exception "
                         f"instead to record a failed evaluation")
    if params is not None:
        params = np.asarray(params, dtype=np.float64)
        if params.ndim < 1 or params.shape[0] != len(design):
            raise ValueError(f"evaluate returned params of shape {params.shape} for {where}, whose design has "
                             f"{len(design)} nodes: the leading axis must be the nodes")
    return fitness, params


_STATE_KEYS = ("config", "mutation", "generation", "evaluations", "population", "fitness", "params", "rng",
               "search", "point", "history")


def _load_config(cls: type, data: object, name: str) -> Any:
    """``cls(**data)`` with a message naming the field: unknown keys and bad values alike."""
    if not isinstance(data, dict):
        raise TypeError(f"{name} must be a dict, got {type(data).__name__}")
    try:
        return cls(**data)
    except TypeError as err:
        raise TypeError(f"{name} is malformed: {err}") from None
    except ValueError as err:
        raise ValueError(f"{name} is malformed: {err}") from None


def _load_list(state: dict[str, Any], key: str, size: int | None = None) -> list[Any]:
    value = state[key]
    if not isinstance(value, list):
        raise TypeError(f"state['{key}'] must be a list, got {type(value).__name__}")
    if size is not None and len(value) != size:
        raise ValueError(f"state['{key}'] holds {len(value)} entries for a population of {size}")
    return value


def _load_params(p: object, design: sd.DesignGraph, name: str) -> np.ndarray | None:
    if p is None:
        return None
    if not isinstance(p, dict) or set(p) != {"shape", "values"}:
        raise ValueError(f"{name} must be None or a dict with 'shape' and 'values'")
    try:
        arr = np.array(p["values"], dtype=np.float64).reshape(p["shape"])
    except (TypeError, ValueError) as err:
        raise ValueError(f"{name} is malformed: {err}") from None
    if arr.ndim < 1 or arr.shape[0] != len(design):
        raise ValueError(f"{name} has shape {arr.shape}, not one row per node of its design ({len(design)})")
    return arr


def _load_run(state: dict[str, Any], point: Point, mutation: MutationConfig) -> _State:
    """The loop's run state from a checkpoint, checked for consistency (every message names the field)."""
    generation = check_int(state["generation"], "state['generation']", low=-1)
    evaluations = check_int(state["evaluations"], "state['evaluations']", low=0)
    data = _load_list(state, "population")
    population = []
    for i, d in enumerate(data):
        try:
            population.append(sd.DesignGraph.from_dict(d))
        except (TypeError, ValueError) as err:
            raise type(err)(f"state['population'][{i}] is malformed: {err}") from None
    if not population:
        raise ValueError("state['population'] must hold at least one design")
    try:
        check_population(population, "state['population']", point)
        _check_bounds(population, mutation)
    except ValueError as err:
        raise ValueError(f"state['population'] does not fit the checkpoint: {err}") from None
    fitness = [None if f is None else check_real(f, f"state['fitness'][{i}]")
               for i, f in enumerate(_load_list(state, "fitness", len(population)))]
    params = [_load_params(p, D, f"state['params'][{i}]")
              for i, (p, D) in enumerate(zip(_load_list(state, "params", len(population)), population))]
    history = _load_list(state, "history", generation + 1)
    if not all(isinstance(r, dict) for r in history):
        raise TypeError("state['history'] must hold one dict per generation")
    if evaluations < (len(population) if generation >= 0 else 0):
        raise ValueError(f"state['evaluations'] = {evaluations} is fewer than generation 0 alone needs")
    return _State(population, fitness, params, generation, evaluations, [dict(r) for r in history])


def _check_bounds(population: list[sd.DesignGraph], config: MutationConfig) -> None:
    for i, D in enumerate(population):
        depth = int(D.depths().max(initial=0))
        parents = D.parent_indices()
        widest = int(np.bincount(parents[parents >= 0], minlength=1).max(initial=0))
        if depth > config.max_depth or widest > config.max_children:
            raise ValueError(f"population[{i}] has depth {depth} and up to {widest} children, beyond "
                             f"max_depth = {config.max_depth} or max_children = {config.max_children}")


# -------------------------------------------------------------------------------------------------------- loop
@dataclass
class _State:
    population: list[sd.DesignGraph]
    fitness: list[float | None]
    params: list[np.ndarray | None]
    generation: int = -1
    evaluations: int = 0
    history: list[dict[str, Any]] = field(default_factory=list)


class Evolution:
    """The NGE-like loop, plain (a fixed point, the trivial group by default) or SARD + NGE (with a search).

    Generation 0 evaluates the given population. Each later generation: the point in force is ``search.current``
    (or the fixed point); the selection policy picks the kept individuals and one parent per child;
    :func:`mutate_population` makes the children, which inherit their parents' controller parameters node by node
    (:func:`inherit`); the children are evaluated; then the search is told the children's mean fitness at that
    point and steps.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(design, inherited) -> fitness`` or ``(fitness, params)``: a finite real fitness (higher is
        better) and optional per-node controller parameters (leading axis: the design's nodes) for the children
        to inherit; ``inherited`` is ``None`` in generation 0. It must be picklable for a process pool. An
        exception (or a timeout) is recorded and the individual ranks last; so is a fitness that is not a finite
        real number, unless ``config.on_invalid == "raise"``.
    population : sequence of DesignGraph
        The initial population (its size is kept), within the depth and child-count bounds (attributes are
        brought into their bounds by the first mutation).
    config : EvolutionConfig, optional
    mutation : MutationConfig, optional
    search : SymmetrySearch, optional
        SARD + NGE: the search chooses the point. Leave out for plain NGE.
    point : Subgroup or Midpoint, optional
        The fixed point without a search (default: the trivial group of ``Dih_n``).
    executor : concurrent.futures.Executor, optional
        Anything with ``submit(fn, *args) -> future`` whose futures have ``result(timeout=)``: a
        ``ProcessPoolExecutor``, a Dask ``distributed.Client`` (or ``client.get_executor()``), ...; default
        :class:`SerialExecutor`.
    checkpoint : path, optional
        A JSON checkpoint written atomically after every generation (see :meth:`resume`).
    history : path, optional
        A JSON-lines file, one record per generation, started afresh (emptied) here.
    annotate : callable, optional
        Called after each generation; the JSON-safe fields it returns are added to that generation's record (in
        the history and the checkpoint), e.g. ``lambda: {"env_steps": counter[0]}`` for a step budget.

    Attributes
    ----------
    population, fitness, params, generation, evaluations, history, point
        See the properties.

    Examples
    --------
    >>> import symdesign as sd
    >>> from symdesign.adapters.nge import TargetFitness, random_population
    >>> G = sd.Dihedral(4)
    >>> evo = Evolution(TargetFitness.radial(G), random_population(G, 6, seed=0), EvolutionConfig(generations=2))
    >>> [r["point"] for r in evo.run()]
    ['H_4', 'H_4', 'H_4']
    >>> evo.best()[1] == max(evo.fitness)
    True
    """

    def __init__(self, evaluate: Callable[[sd.DesignGraph, Any], Any], population: Sequence[sd.DesignGraph],
                 config: EvolutionConfig | None = None, mutation: MutationConfig | None = None,
                 search: SymmetrySearch | None = None, point: Point | None = None,
                 executor: Any = None, checkpoint: str | os.PathLike | None = None,
                 history: str | os.PathLike | None = None,
                 annotate: Callable[[], dict[str, Any]] | None = None) -> None:
        if not callable(evaluate):
            raise TypeError(f"evaluate must be callable, got {type(evaluate).__name__}")
        if search is not None and not isinstance(search, SymmetrySearch):
            raise TypeError(f"search must be a SymmetrySearch or None, got {type(search).__name__}")
        if search is not None and point is not None:
            raise ValueError("give either search (SARD + NGE) or a fixed point, not both")
        if annotate is not None and not callable(annotate):
            raise TypeError(f"annotate must be callable or None, got {type(annotate).__name__}")
        if executor is not None and not callable(getattr(executor, "submit", None)):
            raise TypeError(f"executor must have a submit(fn, *args) method, got {type(executor).__name__}")
        for name, value, cls in (("config", config, EvolutionConfig), ("mutation", mutation, MutationConfig)):
            if value is not None and not isinstance(value, cls):
                raise TypeError(f"{name} must be {cls.__name__} or None, got {type(value).__name__}")
        self.config = EvolutionConfig() if config is None else config
        self.mutation = MutationConfig() if mutation is None else mutation
        pop = check_population(population, "population")
        self.search = search
        self._fixed = sd.Dihedral(pop[0].n).trivial if point is None and search is None else point
        check_population(pop, "population", self.point)
        _check_bounds(pop, self.mutation)
        if self.config.selection == "cull" and len(pop) < 2:
            raise ValueError(f"population must hold at least 2 designs for cull-and-refill, got {len(pop)}")
        if self.config.selection == "tournament" and self.config.elite >= len(pop):
            raise ValueError(f"elite = {self.config.elite} must be smaller than the population ({len(pop)})")
        self.evaluate = evaluate
        self.annotate = annotate
        self.executor = SerialExecutor() if executor is None else executor
        self.checkpoint = None if checkpoint is None else Path(checkpoint)
        self.history_path = None if history is None else Path(history)
        if self.history_path is not None:
            write_history(self.history_path, [])  # a new run starts its history afresh (resume rewrites it)
        self._rng = np.random.default_rng(self.config.seed)
        self._s = _State([D.copy() for D in pop], [None] * len(pop), [None] * len(pop))

    # ------------------------------------------------------------------------------------------- read-only
    @property
    def point(self) -> Point:
        """The point in force for the next generation's children.

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).point
        H_2
        """
        return self.search.current if self.search is not None else self._fixed  # type: ignore[return-value]

    @property
    def population(self) -> list[sd.DesignGraph]:
        """The current population (copies).

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> len(Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 3)).population)
        3
        """
        return [D.copy() for D in self._s.population]

    @property
    def fitness(self) -> list[float | None]:
        """The population's fitness (``None``: failed or not evaluated yet).

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).fitness
        [None, None]
        """
        return list(self._s.fitness)

    @property
    def params(self) -> list[np.ndarray | None]:
        """The population's controller parameters as returned by ``evaluate`` (``None`` where none).

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).params
        [None, None]
        """
        return list(self._s.params)

    @property
    def generation(self) -> int:
        """The last completed generation (``-1`` before the initial evaluation).

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).generation
        -1
        """
        return self._s.generation

    @property
    def evaluations(self) -> int:
        """Evaluations submitted so far.

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).evaluations
        0
        """
        return self._s.evaluations

    @property
    def history(self) -> list[dict[str, Any]]:
        """One JSON-ready record per completed generation (see :meth:`step`).

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).history
        []
        """
        return [dict(r) for r in self._s.history]

    def best(self) -> tuple[sd.DesignGraph, float]:
        """The best design of the current population and its fitness.

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2))
        >>> _ = evo.step(); evo.best()[1] <= 0.0
        True
        """
        f = self._fitness_array()
        if not np.isfinite(f).any():
            raise ValueError("no individual of the population has a fitness yet (run a generation first)")
        i = int(ranking(f)[0])
        return self._s.population[i].copy(), float(f[i])

    def _fitness_array(self) -> np.ndarray:
        return np.array([-np.inf if f is None else f for f in self._s.fitness])

    # ---------------------------------------------------------------------------------------------- the loop
    def _evaluate(self, designs: list[sd.DesignGraph], inherited: list[np.ndarray | None],
                  offset: int) -> tuple[list[float | None], list[np.ndarray | None], list[dict[str, Any]]]:
        futures = [self._submit(D, p) for D, p in zip(designs, inherited)]
        self._s.evaluations += len(futures)
        fitness: list[float | None] = []
        params: list[np.ndarray | None] = []
        errors = []
        for i, (D, (value, error)) in enumerate(zip(designs, _collect(futures, self.config.timeout))):
            f, p = None, None
            if error is None:
                try:
                    f, p = _as_result(value, D, f"population[{offset + i}] of generation {self._s.generation + 1}")
                except (TypeError, ValueError) as err:
                    if self.config.on_invalid == "raise":
                        raise
                    error = f"{type(err).__name__}: {err}"
            if error is not None:
                errors.append({"index": offset + i, "error": error})
            fitness.append(f)
            params.append(p)
        return fitness, params, errors

    def _submit(self, design: sd.DesignGraph, inherited: np.ndarray | None) -> Any:
        try:
            return self.executor.submit(self.evaluate, design, inherited)
        except Exception as err:
            if type(err).__name__ in ("BrokenProcessPool", "BrokenExecutor"):
                raise RuntimeError(f"the executor is broken ({err}): a worker died and took the pool down; use "
                                   f"symdesign.adapters.nge.WorkerPool, which replaces dead workers") from err
            raise

    def _select(self) -> tuple[np.ndarray, np.ndarray]:
        f = self._fitness_array()
        if self.config.selection == "cull":
            return cull_and_refill(f, self._rng, self.config.cull_fraction)
        return tournament(f, self._rng, self.config.tournament_size, self.config.elite)

    def step(self) -> dict[str, Any]:
        """Run one generation and return its record.

        The record (JSON-ready): ``generation``, ``point`` (name) and ``order`` (``(1 - t)|G| + t|G'|``) of the
        point in force, ``evaluations`` (cumulative), ``best`` and ``mean`` fitness of the population (``None``
        if all failed), ``fitness`` per individual, ``children`` (their indices in the population), ``parents``
        (one index in the previous population per child), ``mutations`` (counts per kind) and ``errors``
        (``{"index", "error"}`` per failed evaluation).

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 4))
        >>> evo.step()["children"], evo.step()["children"]
        ([0, 1, 2, 3], [2, 3])
        """
        s, point = self._s, self.point
        if s.generation < 0:
            kept, parents, children, records = np.zeros(0, np.intp), np.zeros(0, np.intp), s.population, []
            inherited: list[np.ndarray | None] = [None] * len(children)
        else:
            kept, parents = self._select()
            pairs = mutate_population([s.population[i] for i in parents], point, self._rng, self.mutation)
            children, records = [c for c, _ in pairs], [m for _, m in pairs]
            inherited = [inherit(s.params[p], m, c) for p, (c, m) in zip(parents, pairs)]
        fitness, params, errors = self._evaluate(children, inherited, len(kept))
        s.population = [s.population[i] for i in kept] + list(children)
        s.fitness = [s.fitness[i] for i in kept] + fitness
        s.params = [s.params[i] for i in kept] + params
        if self.search is not None and s.generation >= 0:
            ok = [f for f in fitness if f is not None]
            if ok:
                self.search.report(point, float(np.mean(ok)))
            self.search.step()
        s.generation += 1
        record = self._record(point, kept, parents, records, errors)
        if self.annotate is not None:
            record.update(self.annotate())
        s.history.append(record)
        self._write(record)
        return dict(record)

    def _record(self, point: Point, kept: np.ndarray, parents: np.ndarray, records: list[Mutation],
                errors: list[dict[str, Any]]) -> dict[str, Any]:
        ok = [f for f in self._s.fitness if f is not None]
        return {
            "generation": self._s.generation,
            "point": point.name,
            "order": sd.effective_order(point),
            "evaluations": self._s.evaluations,
            "best": max(ok) if ok else None,
            "mean": float(np.mean(ok)) if ok else None,
            "fitness": list(self._s.fitness),
            "children": list(range(len(kept), len(self._s.population))),
            "parents": [int(p) for p in parents],
            "mutations": {k: sum(m.kind == k for m in records) for k in MUTATIONS},
            "errors": errors,
        }

    def _write(self, record: dict[str, Any]) -> None:
        if self.history_path is not None:
            append_record(self.history_path, record)
        if self.checkpoint is not None:
            write_json_atomic(self.checkpoint, self.state_dict())

    def run(self, until: int | None = None) -> list[dict[str, Any]]:
        """Run generations until generation ``until`` (default ``config.generations``) is complete; returns the
        records of the generations run now.

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 4))
        >>> len(evo.run(until=2)), len(evo.run(until=3)), evo.generation
        (3, 1, 3)
        """
        until = self.config.generations if until is None else check_int(until, "until", low=0)
        out = []
        while self._s.generation < until:
            out.append(self.step())
        return out

    # ------------------------------------------------------------------------------------------- checkpoints
    def state_dict(self) -> dict[str, Any]:
        """A JSON-serialisable snapshot: configs, population (``DesignGraph.to_dict``), fitness, parameters, the
        loop's generator state, the search's ``state_dict`` (or the fixed point) and the history.

        Examples
        --------
        >>> import json, symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2))
        >>> sorted(json.loads(json.dumps(evo.state_dict())))[:4]
        ['config', 'evaluations', 'fitness', 'format']
        """
        s = self._s
        return {
            "format": _FORMAT,
            "config": asdict(self.config),
            "mutation": asdict(self.mutation),
            "generation": s.generation,
            "evaluations": s.evaluations,
            "population": [D.to_dict() for D in s.population],
            "fitness": list(s.fitness),
            "params": [None if p is None else {"shape": list(p.shape), "values": p.ravel().tolist()}
                       for p in s.params],
            "rng": rng_state(self._rng),
            "search": None if self.search is None else self.search.state_dict(),
            "point": None if self.search is not None else sd.point_to_dict(self._fixed),  # type: ignore[arg-type]
            "history": s.history,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore a :meth:`state_dict` (from a loop with the same search-or-fixed-point setup): the run then
        continues exactly as if uninterrupted.

        Examples
        --------
        >>> import symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> G = sd.Dihedral(2); fit = TargetFitness.radial(G)
        >>> a = Evolution(fit, random_population(G, 4)); _ = a.run(until=1)
        >>> b = Evolution(fit, random_population(G, 4, seed=5)); b.load_state_dict(a.state_dict())
        >>> a.run(until=3) == b.run(until=3)
        True
        """
        if not isinstance(state, dict) or state.get("format") != _FORMAT:
            raise ValueError(f"state must be a dict from Evolution.state_dict() (format {_FORMAT!r})")
        missing = sorted(set(_STATE_KEYS) - set(state))
        if missing:
            raise ValueError(f"state is missing the keys {missing}")
        if (state["search"] is None) != (self.search is None):
            raise ValueError("state and this loop must both have a search, or both a fixed point")
        config = _load_config(EvolutionConfig, state["config"], "state['config']")
        mutation = _load_config(MutationConfig, state["mutation"], "state['mutation']")
        if self.search is not None:
            search = SymmetrySearch.from_state_dict(self.search.state_dict())  # a probe: the real load comes last
            search.load_state_dict(state["search"])
            point = search.current
        else:
            point = sd.point_from_dict(state["point"], "state['point']")
        rng = rng_from_state(state["rng"], "state['rng']")
        s = _load_run(state, point, mutation)
        if self.search is not None:
            self.search.load_state_dict(state["search"])
        else:
            self._fixed = point
        self.config, self.mutation, self._rng, self._s = config, mutation, rng, s

    @classmethod
    def resume(cls, checkpoint: str | os.PathLike, evaluate: Callable[[sd.DesignGraph, Any], Any],
               executor: Any = None, history: str | os.PathLike | None = None,
               annotate: Callable[[], dict[str, Any]] | None = None) -> Evolution:
        """Rebuild a loop from its checkpoint file (it keeps writing there); ``history``, if given, is rewritten
        from the checkpoint's records so that it matches the resumed run.

        Examples
        --------
        >>> import os, tempfile, symdesign as sd
        >>> from symdesign.adapters.nge import TargetFitness, random_population
        >>> G = sd.Dihedral(2); fit = TargetFitness.radial(G); path = os.path.join(tempfile.mkdtemp(), "ck.json")
        >>> _ = Evolution(fit, random_population(G, 4), EvolutionConfig(generations=3), checkpoint=path).run(until=1)
        >>> evo = Evolution.resume(path, fit); evo.generation, len(evo.run())
        (1, 2)
        """
        with open(checkpoint) as fh:
            state = json.load(fh)
        if not isinstance(state, dict) or state.get("format") != _FORMAT:
            raise ValueError(f"checkpoint {checkpoint} is not an Evolution checkpoint (format {_FORMAT!r})")
        search = None if state["search"] is None else SymmetrySearch.from_state_dict(state["search"])
        population = [sd.DesignGraph.from_dict(d) for d in state["population"]]
        point = None if search is not None else sd.point_from_dict(state["point"], "state['point']")
        evo = cls(evaluate, population, _load_config(EvolutionConfig, state["config"], "state['config']"),
                  _load_config(MutationConfig, state["mutation"], "state['mutation']"),
                  search=search, point=point, executor=executor, checkpoint=checkpoint, annotate=annotate)
        evo.load_state_dict(state)
        if history is not None:
            evo.history_path = Path(history)
            write_history(evo.history_path, evo._s.history)
        return evo
