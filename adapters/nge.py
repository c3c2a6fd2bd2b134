"""An NGE-like evolutionary designer made symmetry-aware: symmetric mutations, a loop, and SARD's symmetry search.

NGE (Wang et al., 2019) evolves a population of design graphs with three mutations, add limb / delete limb /
perturb attributes (mix 0.2 / 0.2 / 0.6), and culls the worst half each generation. Here every mutation acts on
one *orbit* of the point's group (of the upper group ``G'`` at a midpoint ``(G, G', t)``) and every child then
passes through the symmetry maps (:func:`symdesign.project_vectors`, :func:`symdesign.symmetrize_scalars`), so
each child is symmetric under the point in force; depth, child-count and attribute bounds are kept. SARD + NGE
chooses that point each generation with :class:`symdesign.search.SymmetrySearch` from the children's mean fitness.

* :func:`mutate_population` (and :func:`mutate` for one design): the symmetric mutations, batched maps.
* :class:`Evolution`: the loop: evaluation through any ``concurrent.futures.Executor`` (a process pool, a Dask
  ``distributed.Client`` or its ``get_executor()``; :class:`SerialExecutor` by default), failures and timeouts
  recorded, atomic JSON checkpoints that resume exactly, a JSON-lines history and :func:`plot_history`.
* :class:`TargetFitness`: a fast analytic fitness (minus the distance to a target design) for tests and examples.

Every random draw comes from seeded ``numpy.random.Generator`` objects held by the loop and the search, made in the
calling process in a fixed order: serial, process-pool and Dask runs with one seed give the same history.

Examples
--------
>>> import symdesign as sd
>>> from symdesign.search import SymmetrySearch
>>> G = sd.Dihedral(4)
>>> fitness = TargetFitness.radial(G, depth=2)                 # its optimum is G-symmetric
>>> population = random_population(G, 8, seed=0)
>>> search = SymmetrySearch(sd.SymmetrySpace(G, K=1), seed=0)
>>> evo = Evolution(fitness, population, EvolutionConfig(generations=3), search=search)
>>> records = evo.run()
>>> [r["generation"] for r in records], records[-1]["evaluations"]
([0, 1, 2, 3], 20)
"""

from __future__ import annotations

import json
import math
import numbers
import os
import tempfile
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, Future
from dataclasses import asdict, dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np

import symdesign as sd
from symdesign.design import Address
from symdesign.lattice import Point
from symdesign.search import SymmetrySearch

__all__ = [
    "MUTATIONS",
    "Evolution",
    "EvolutionConfig",
    "Mutation",
    "MutationConfig",
    "SerialExecutor",
    "TargetFitness",
    "cull_and_refill",
    "feasible_mutations",
    "inherit",
    "mutate",
    "mutate_population",
    "plot_history",
    "random_population",
    "read_history",
    "tournament",
    "write_json_atomic",
]

#: The mutation kinds, in the order of :attr:`MutationConfig.probabilities`.
MUTATIONS = ("add_limb", "delete_limb", "perturb")

_FORMAT = "symdesign.adapters.nge.Evolution/1"


# ----------------------------------------------------------------------------------------------------- configs
def _check_int(x: object, name: str, low: int) -> int:
    if isinstance(x, bool) or not isinstance(x, numbers.Integral) or x < low:
        raise ValueError(f"{name} must be an int >= {low}, got {x!r}")
    return int(x)


def _check_float(x: object, name: str) -> float:
    if isinstance(x, bool) or not isinstance(x, numbers.Real) or not math.isfinite(float(x)):
        raise ValueError(f"{name} must be a finite real number, got {x!r}")
    return float(x)


@dataclass(frozen=True)
class MutationConfig:
    """The mutation operators' settings.

    Parameters
    ----------
    probabilities : tuple of 3 floats
        The mix of ``(add_limb, delete_limb, perturb)`` (NGE's 0.2 / 0.2 / 0.6); non-negative, summing to one.
        A kind that is infeasible for a design (nothing to add to within the bounds, no leaf to delete) is left out
        and the others renormalised; if none is left the child is a perturbation.
    max_depth : int
        Deepest node allowed (root slots have depth 1).
    max_children : int
        Most children a node may have.
    scalar_bounds : tuple of 2 floats
        Every scalar attribute is clipped into ``[low, high]`` after the maps.
    max_vector_norm : float
        Every vector attribute is scaled into the ball of this radius after the maps (a norm bound commutes with
        the orthogonal ``M(g)``, so it keeps symmetry; a box bound would not).
    sigma : float
        Standard deviation of the Gaussian noise of a perturbation (and of a new limb around its parent's values).
    scalar_mode : {"representative", "mean"}
        The scalar map (:func:`symdesign.symmetrize_scalars`).

    Examples
    --------
    >>> MutationConfig().probabilities
    (0.2, 0.2, 0.6)
    >>> MutationConfig(probabilities=(0.5, 0.5, 0.5))
    Traceback (most recent call last):
    ...
    ValueError: probabilities must sum to one, got (0.5, 0.5, 0.5) (sum 1.5)
    """

    probabilities: tuple[float, float, float] = (0.2, 0.2, 0.6)
    max_depth: int = 3
    max_children: int = 2
    scalar_bounds: tuple[float, float] = (-1.0, 1.0)
    max_vector_norm: float = 1.0
    sigma: float = 0.1
    scalar_mode: str = "representative"

    def __post_init__(self) -> None:
        p = tuple(_check_float(x, "probabilities[i]") for x in self.probabilities)
        if len(p) != len(MUTATIONS):
            raise ValueError(f"probabilities must hold {len(MUTATIONS)} numbers {MUTATIONS}, got {p}")
        if min(p) < 0:
            raise ValueError(f"probabilities must be non-negative, got {p}")
        if abs(sum(p) - 1.0) > 1e-9:
            raise ValueError(f"probabilities must sum to one, got {p} (sum {sum(p):g})")
        bounds = tuple(_check_float(x, "scalar_bounds[i]") for x in self.scalar_bounds)
        if len(bounds) != 2 or bounds[0] > bounds[1]:
            raise ValueError(f"scalar_bounds must be (low, high) with low <= high, got {self.scalar_bounds}")
        if _check_float(self.max_vector_norm, "max_vector_norm") <= 0:
            raise ValueError(f"max_vector_norm must be > 0, got {self.max_vector_norm}")
        if _check_float(self.sigma, "sigma") < 0:
            raise ValueError(f"sigma must be >= 0, got {self.sigma}")
        if self.scalar_mode not in ("representative", "mean"):
            raise ValueError(f"scalar_mode must be 'representative' or 'mean', got {self.scalar_mode!r}")
        object.__setattr__(self, "probabilities", p)
        object.__setattr__(self, "scalar_bounds", bounds)
        object.__setattr__(self, "max_depth", _check_int(self.max_depth, "max_depth", 1))
        object.__setattr__(self, "max_children", _check_int(self.max_children, "max_children", 0))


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
        long once the one before it is in); ``None`` waits forever. :class:`SerialExecutor` runs an evaluation to
        completion at submission, so timeouts need a pool or a cluster.
    seed : int
        Seed of the loop's generator (selection and mutation). The search has its own seed.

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

    def __post_init__(self) -> None:
        _check_int(self.generations, "generations", 0)
        if self.selection not in ("cull", "tournament"):
            raise ValueError(f"selection must be 'cull' or 'tournament', got {self.selection!r}")
        if not 0.0 < _check_float(self.cull_fraction, "cull_fraction") < 1.0:
            raise ValueError(f"cull_fraction must lie strictly between 0 and 1, got {self.cull_fraction}")
        _check_int(self.tournament_size, "tournament_size", 1)
        _check_int(self.elite, "elite", 0)
        if self.timeout is not None and _check_float(self.timeout, "timeout") <= 0:
            raise ValueError(f"timeout must be None or > 0 seconds, got {self.timeout}")
        _check_int(self.seed, "seed", 0)


# --------------------------------------------------------------------------------------------------- mutations
@dataclass(frozen=True, eq=False)
class Mutation:
    """What one mutation did.

    Attributes
    ----------
    kind : str
        One of :data:`MUTATIONS`.
    orbit : tuple of addresses
        The orbit acted on (addresses in the parent after closing its skeleton; sorted, the representative first).
    parent_index : ndarray of int
        For each node of the child (in its node order), the index of the same node in the parent (of the node it
        was copied from, where closing the parent's skeleton under the point copied a subtree), or ``-1`` for a
        new limb.

    Examples
    --------
    >>> import numpy as np
    >>> Mutation("perturb", ((0,),), np.array([0])).kind
    'perturb'
    """

    kind: str
    orbit: tuple[Address, ...]
    parent_index: np.ndarray


def _feasible(nodes: tuple[Address, ...], orbits: sd.Orbits, config: MutationConfig) -> list[list[int]]:
    """The orbits (numbers into ``orbits.reps``) each mutation kind may act on; orbit members share their depth
    and child count, so the representative decides."""
    counts: dict[Address, int] = {}
    for a in nodes:
        if len(a) > 1:
            counts[a[:-1]] = counts.get(a[:-1], 0) + 1
    reps = [nodes[r] for r in orbits.reps.tolist()]
    add = [k for k, a in enumerate(reps) if len(a) < config.max_depth and counts.get(a, 0) < config.max_children]
    delete = [k for k, a in enumerate(reps) if a not in counts and len(a) >= 2]
    return [add, delete, list(range(len(reps)))]


def _closed(design: sd.DesignGraph, point: Point) -> sd.DesignGraph:
    """``design`` if its skeleton is closed under the point's upper group, else :func:`symdesign.symmetrize`."""
    _, upper, _ = sd.point_endpoints(point)
    try:
        sd.orbits(design, upper)
    except sd.SkeletonClosureError:
        return sd.symmetrize(design, point)
    return design


def feasible_mutations(design: sd.DesignGraph, point: Point, config: MutationConfig | None = None) -> np.ndarray:
    """Which of :data:`MUTATIONS` can act on ``design`` at ``point`` within the bounds (a bool array of 3).

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> feasible_mutations(sd.DesignGraph(4), G.whole, MutationConfig(max_depth=1))
    array([False, False,  True])
    """
    config = MutationConfig() if config is None else config
    design = _closed(_check_population([design], "design", point)[0], point)
    _, upper, _ = sd.point_endpoints(point)
    return np.array([bool(k) for k in _feasible(design.nodes, sd.orbits(design, upper), config)])


def _choose_kind(rng: np.random.Generator, probabilities: tuple[float, ...], feasible: list[list[int]]) -> int:
    p = [q if f else 0.0 for q, f in zip(probabilities, feasible)]
    if sum(p) <= 0:
        return MUTATIONS.index("perturb")
    u, last = rng.random() * sum(p), max(k for k, q in enumerate(p) if q > 0)
    for k, q in enumerate(p):
        if u < q:
            return k
        u -= q
    return last  # u landed on the rounding error at the top end


def _deleted_map(nodes: tuple[Address, ...], deleted: set[Address]) -> dict[Address, Address]:
    """Old address -> new address after deleting the leaves ``deleted`` (later siblings' indices compacted)."""
    out = {}
    for a in nodes:
        if a in deleted:
            continue
        new = list(a)
        for d in deleted:
            depth = len(d) - 1
            if len(a) > depth and a[:depth] == d[:depth] and a[depth] > d[depth]:
                new[depth] -= 1
        out[tuple(new)] = a
    return out


def _noise(rng: np.random.Generator, rows: int, design: sd.DesignGraph, sigma: float) -> tuple[np.ndarray, ...]:
    """Gaussian noise for ``rows`` nodes' scalars and vectors, in one draw."""
    e = rng.normal(scale=sigma, size=(rows, design.scalar_dim + design.vector_dim))
    return e[:, : design.scalar_dim], e[:, design.scalar_dim:]


def _mutate_one(design: sd.DesignGraph, point: Point, rng: np.random.Generator,
                config: MutationConfig) -> tuple[sd.DesignGraph, Mutation, np.ndarray, np.ndarray]:
    """One orbit-wise mutation before the maps: the child, its record, and its raw scalars and vectors."""
    _, upper, _ = sd.point_endpoints(point)
    nodes, orbits = design.nodes, sd.orbits(design, upper)
    feasible = _feasible(nodes, orbits, config)
    kind = MUTATIONS[_choose_kind(rng, config.probabilities, feasible)]
    choices = feasible[MUTATIONS.index(kind)]
    orbit = np.flatnonzero(orbits.orbit_id == choices[int(rng.integers(len(choices)))])
    child, s, z = design.copy(), design.scalars, design.vectors
    if kind == "perturb":
        parent_index = np.arange(len(nodes))
        ds, dz = _noise(rng, len(orbit), design, config.sigma)
        s[orbit] += ds
        z[orbit] += dz
    else:
        # orbit members sit in different root slots, so acting on one never moves another's address
        act = child.add_child if kind == "add_limb" else child.remove
        for i in orbit:
            act(nodes[i])
        index = {a: i for i, a in enumerate(nodes)}
        child_nodes = child.nodes
        if kind == "add_limb":
            parent_index = np.array([index.get(a, -1) for a in child_nodes])
        else:
            old = _deleted_map(nodes, {nodes[i] for i in orbit})
            parent_index = np.array([index[old[a]] for a in child_nodes])
        # a new limb starts as a noisy copy of the node it hangs from
        new = np.flatnonzero(parent_index < 0)
        source = parent_index.copy()
        source[new] = [index[child_nodes[i][:-1]] for i in new]
        s, z = s[source], z[source]
        ds, dz = _noise(rng, len(new), design, config.sigma)
        s[new] += ds
        z[new] += dz
    return child, Mutation(kind, tuple(sorted(nodes[i] for i in orbit)), parent_index), s, z


def _through_closure(record: Mutation, parent: sd.DesignGraph, closed: sd.DesignGraph, point: Point) -> Mutation:
    """``record`` with ``parent_index`` into ``parent`` rather than its closed copy: a node the closure copied from
    the representative slot's subtree maps to that node."""
    _, upper, _ = sd.point_endpoints(point)
    perms = upper.group.permutations()[upper.element_indices]
    index = {a: i for i, a in enumerate(parent.nodes)}
    source = np.array([index[a] if a in index else index[(int(perms[:, a[0]].min()), *a[1:])] for a in closed.nodes])
    kept = record.parent_index >= 0
    return Mutation(record.kind, record.orbit, np.where(kept, source[np.where(kept, record.parent_index, 0)], -1))


def _clip(s: np.ndarray, z: np.ndarray, config: MutationConfig) -> tuple[np.ndarray, np.ndarray]:
    norms = np.linalg.norm(z, axis=-1, keepdims=True)
    scale = np.minimum(1.0, config.max_vector_norm / np.maximum(norms, 1e-300))
    return np.clip(s, *config.scalar_bounds), z * scale


def mutate_population(designs: Sequence[sd.DesignGraph], point: Point, rng: np.random.Generator,
                      config: MutationConfig | None = None) -> list[tuple[sd.DesignGraph, Mutation]]:
    """One symmetric mutation of each design; returns ``(child, record)`` pairs.

    Each parent's skeleton is first made closed under the point's upper group (:func:`symdesign.symmetrize`, only
    if it is not). Then one mutation kind is drawn from the mix and one orbit of the upper group it can act on:
    ``add_limb`` appends a child (a noisy copy of its parent node's attributes) to every member of the orbit,
    ``delete_limb`` removes every member (leaves, not root slots), ``perturb`` adds Gaussian noise to every member's
    attributes. Finally every child passes through the maps at ``point`` (one batched call for all children) and
    the attribute bounds. The children are symmetric under ``point`` (under its lower group at a midpoint, with
    skeletons closed under the upper one). At a strict midpoint the map is not idempotent
    (``Pi^2 = (1 - t)^2 Pi_G + (1 - (1 - t)^2) Pi_G'``), so a lineage kept there drifts towards ``G'``-symmetry
    generation by generation: the midpoint is a soft constraint.

    Parameters
    ----------
    designs : sequence of DesignGraph
        The parents (not modified), all with the point's ``n``.
    point : Subgroup or Midpoint
        The point in force.
    rng : numpy.random.Generator
        The source of every random draw.
    config : MutationConfig, optional

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); H = G.subgroup("K_0")
    >>> parents = random_population(G, 3, seed=1)
    >>> out = mutate_population(parents, H, np.random.default_rng(0))
    >>> all(sd.is_symmetric(child, H) for child, _ in out)
    True
    """
    config = MutationConfig() if config is None else config
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    designs = _check_population(designs, "designs", point)
    closed = [_closed(d, point) for d in designs]
    for i, D in enumerate(closed):
        if not len(D):
            raise ValueError(f"designs[{i}] has no nodes once its skeleton is closed under {point.name} (each root "
                             f"slot takes its orbit representative's subtree, and that slot is empty)")
    raw = [_mutate_one(D, point, rng, config) for D in closed]
    records = [r[1] if D is C else _through_closure(r[1], D, C, point) for D, C, r in zip(designs, closed, raw)]
    children = [c for c, _, _, _ in raw]
    batch = sd.DesignBatch(children, point)
    z = batch.project_vectors(np.concatenate([r[3] for r in raw]))
    s = np.concatenate([r[2] for r in raw])
    if s.shape[1]:
        s = batch.symmetrize_scalars(s, mode=config.scalar_mode)
    s, z = _clip(s, z, config)
    for child, lo, hi in zip(children, batch.offsets[:-1], batch.offsets[1:]):
        child.set_attributes(scalars=s[lo:hi], vectors=z[lo:hi])
    return list(zip(children, records))


def mutate(design: sd.DesignGraph, point: Point, rng: np.random.Generator,
           config: MutationConfig | None = None) -> tuple[sd.DesignGraph, Mutation]:
    """One symmetric mutation of one design (see :func:`mutate_population`).

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> child, record = mutate(sd.DesignGraph(4), G.whole, np.random.default_rng(0), MutationConfig((1, 0, 0)))
    >>> record.kind, record.orbit, len(child)
    ('add_limb', ((0,), (1,), (2,), (3,)), 8)
    """
    return mutate_population([design], point, rng, config)[0]


def inherit(params: np.ndarray | None, mutation: Mutation, child: sd.DesignGraph) -> np.ndarray | None:
    """Map per-node controller parameters from parent to child, node by node (leading axis: the nodes).

    A kept node keeps its row; a new limb copies the row of the node it hangs from.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(2)
    >>> child, m = mutate(sd.DesignGraph(2), G.whole, np.random.default_rng(0), MutationConfig((1, 0, 0)))
    >>> inherit(np.array([[1.0], [2.0]]), m, child)[:, 0]
    array([1., 2., 1., 2.])
    """
    if params is None:
        return None
    params = np.asarray(params)
    index = {a: i for i, a in enumerate(child.nodes)}
    source = np.array([p if p >= 0 else int(mutation.parent_index[index[a[:-1]]])
                       for a, p in zip(child.nodes, mutation.parent_index)], dtype=np.intp)
    return params[source]


def random_population(group: sd.Dihedral, size: int, seed: int = 0, point: Point | None = None,
                      config: MutationConfig | None = None, scalar_dim: int = 1, vector_dim: int = 3,
                      mutations: int = 3) -> list[sd.DesignGraph]:
    """``size`` random designs symmetric under ``point`` (default: the trivial group, i.e. any design).

    Each starts as the torso with its ``n`` root slots, attributes uniform in the bounds (vectors in the box of
    half-width ``max_vector_norm / sqrt(3)``), and then takes up to ``mutations`` random symmetric mutations.

    Examples
    --------
    >>> import symdesign as sd
    >>> [len(D) >= 4 for D in random_population(sd.Dihedral(4), 3)]
    [True, True, True]
    """
    config = MutationConfig() if config is None else config
    _check_int(size, "size", 1)
    point = group.trivial if point is None else point
    rng = np.random.default_rng(_check_int(seed, "seed", 0))
    out = []
    for _ in range(size):
        D = sd.DesignGraph(group.n, scalar_dim, vector_dim)
        half = config.max_vector_norm / math.sqrt(3)
        D.set_attributes(scalars=rng.uniform(*config.scalar_bounds, size=(group.n, scalar_dim)),
                         vectors=rng.uniform(-half, half, size=(group.n, vector_dim)))
        D = sd.symmetrize(D, point, config.scalar_mode)
        for _ in range(int(rng.integers(0, mutations + 1))):
            D = mutate(D, point, rng, config)[0]
        out.append(D)
    return out


# --------------------------------------------------------------------------------------------------- selection
def _ranking(fitness: np.ndarray) -> np.ndarray:
    """Indices from best to worst (failed evaluations, ``-inf``, last); ties by index."""
    return np.argsort(-fitness, kind="stable")


def cull_and_refill(fitness: Sequence[float], rng: np.random.Generator,
                    cull_fraction: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """NGE's selection: cull the worst ``cull_fraction`` and refill with children of uniformly drawn survivors.

    Returns ``(survivors, parents)``: indices of the individuals kept (best first) and one parent per child.
    Failed evaluations (``-inf``) are culled first; ties go to the lower index.

    Examples
    --------
    >>> import numpy as np
    >>> kept, parents = cull_and_refill([1.0, 4.0, 3.0, -np.inf], np.random.default_rng(0))
    >>> kept, sorted(set(parents) - set(kept))
    (array([1, 2]), [])
    """
    f = np.asarray(fitness, dtype=np.float64)
    n_cull = min(max(int(round(cull_fraction * len(f))), 1), len(f) - 1)
    if n_cull < 1:
        raise ValueError(f"fitness must hold at least 2 individuals for cull-and-refill, got {len(f)}")
    survivors = _ranking(f)[: len(f) - n_cull]
    return survivors, survivors[rng.integers(len(survivors), size=n_cull)]


def tournament(fitness: Sequence[float], rng: np.random.Generator, size: int = 3,
               elite: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Tournament selection with elitism: keep the ``elite`` best, and each other place goes to the child of the
    best of ``size`` contestants drawn uniformly with replacement.

    Returns ``(elites, parents)``.

    Examples
    --------
    >>> import numpy as np
    >>> elites, parents = tournament([1.0, 4.0, 3.0, 0.0], np.random.default_rng(0), size=4, elite=1)
    >>> elites, len(parents)
    (array([1]), 3)
    """
    f = np.asarray(fitness, dtype=np.float64)
    if not 0 <= elite < len(f):
        raise ValueError(f"elite must lie in [0, {len(f)}) for a population of {len(f)}, got {elite}")
    contestants = rng.integers(len(f), size=(len(f) - elite, size))
    winners = contestants[np.arange(len(contestants)), np.argmax(f[contestants], axis=1)]
    return _ranking(f)[:elite], winners


# -------------------------------------------------------------------------------------------------- evaluation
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


# ----------------------------------------------------------------------------------------------------- helpers
def write_json_atomic(path: str | os.PathLike, obj: Any) -> None:
    """Write ``obj`` as JSON atomically: a temporary file in the same folder, flushed and fsynced, then
    ``os.replace``: a reader sees the old file or the new one, never a torn one.

    Examples
    --------
    >>> import json, tempfile
    >>> path = Path(tempfile.mkdtemp()) / "state.json"
    >>> write_json_atomic(path, {"a": 1}); json.loads(path.read_text())
    {'a': 1}
    """
    text = json.dumps(obj, allow_nan=False)  # one shot: the C encoder (json.dump streams through the Python one)
    _replace_atomic(Path(path), lambda fh: fh.write(text))


def _replace_atomic(path: Path, write: Callable[[Any], Any]) -> None:
    """``write(file)`` into a temporary file beside ``path`` (mode 0644, or the old file's), fsync, replace."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, path.stat().st_mode & 0o777 if path.exists() else 0o644)
        with os.fdopen(fd, "w") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def read_history(path: str | os.PathLike) -> list[dict[str, Any]]:
    """The records of a JSON-lines history file, one dict per generation.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "history.jsonl"
    >>> _ = path.write_text('{"generation": 0}\\n')
    >>> read_history(path)
    [{'generation': 0}]
    """
    with open(path) as fh:
        return [json.loads(line) for line in fh if line.strip()]


def _point_to_json(point: Point) -> dict[str, Any]:
    lo, hi, t = sd.point_endpoints(point)
    return {"n": lo.group.n, "layout": lo.group.layout, "lower": lo.name, "upper": hi.name, "t": str(t)}


def _point_from_json(data: dict[str, Any]) -> Point:
    G = sd.Dihedral(data["n"], data["layout"])
    t = Fraction(data["t"])
    return G.subgroup(data["lower"]) if t == 0 else sd.Midpoint(G.subgroup(data["lower"]), G.subgroup(data["upper"]), t)


def _effective_order(point: Point) -> float:
    """``(1 - t) |G| + t |G'|``: a point's place between its endpoints, for plots."""
    lo, hi, t = sd.point_endpoints(point)
    return float((1 - t) * lo.order + t * hi.order)


def _check_population(population: Sequence[sd.DesignGraph], name: str,
                      point: Point | None = None) -> list[sd.DesignGraph]:
    """The designs as a list, after checking: non-empty, alike (``n``, widths), with nodes, and ``n`` matching
    ``point``'s group when given."""
    if isinstance(population, sd.DesignGraph) or not isinstance(population, Sequence):
        raise TypeError(f"{name} must be a sequence of DesignGraph, got {type(population).__name__}")
    if not population:
        raise ValueError(f"{name} must hold at least one design, got an empty sequence")
    for i, D in enumerate(population):
        if not isinstance(D, sd.DesignGraph):
            raise TypeError(f"{name}[{i}] must be a DesignGraph, got {type(D).__name__}")
        if not len(D):
            raise ValueError(f"{name}[{i}] has no nodes (every root slot removed): nothing to mutate")
        shape, first = (D.n, D.scalar_dim, D.vector_dim), population[0]
        if shape != (first.n, first.scalar_dim, first.vector_dim):
            raise ValueError(f"{name}[{i}] has (n, scalar_dim, vector_dim) = {shape}, unlike {name}[0]'s "
                             f"{(first.n, first.scalar_dim, first.vector_dim)}")
    if point is not None:
        lo, _, _ = sd.point_endpoints(point)
        if population[0].n != lo.group.n:
            raise ValueError(f"{name} has n = {population[0].n} root slots but the point lives in Dih_{lo.group.n}")
    return list(population)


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
        exception (or a timeout) is recorded and the individual ranks last; a NaN or inf fitness is an error.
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
        pop = _check_population(population, "population")
        self.search = search
        self._fixed = sd.Dihedral(pop[0].n).trivial if point is None and search is None else point
        _check_population(pop, "population", self.point)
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
            self.history_path.write_text("")  # a new run starts its history afresh (resume rewrites it)
        self._rng = np.random.default_rng(self.config.seed)
        self._s = _State([D.copy() for D in pop], [None] * len(pop), [None] * len(pop))

    # ------------------------------------------------------------------------------------------- read-only
    @property
    def point(self) -> Point:
        """The point in force for the next generation's children.

        >>> import symdesign as sd
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).point
        H_2
        """
        return self.search.current if self.search is not None else self._fixed  # type: ignore[return-value]

    @property
    def population(self) -> list[sd.DesignGraph]:
        """The current population (copies).

        >>> import symdesign as sd
        >>> len(Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 3)).population)
        3
        """
        return [D.copy() for D in self._s.population]

    @property
    def fitness(self) -> list[float | None]:
        """The population's fitness (``None``: failed or not evaluated yet).

        >>> import symdesign as sd
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).fitness
        [None, None]
        """
        return list(self._s.fitness)

    @property
    def params(self) -> list[np.ndarray | None]:
        """The population's controller parameters as returned by ``evaluate`` (``None`` where none).

        >>> import symdesign as sd
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).params
        [None, None]
        """
        return list(self._s.params)

    @property
    def generation(self) -> int:
        """The last completed generation (``-1`` before the initial evaluation).

        >>> import symdesign as sd
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).generation
        -1
        """
        return self._s.generation

    @property
    def evaluations(self) -> int:
        """Evaluations submitted so far.

        >>> import symdesign as sd
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).evaluations
        0
        """
        return self._s.evaluations

    @property
    def history(self) -> list[dict[str, Any]]:
        """One JSON-ready record per completed generation (see :meth:`step`).

        >>> import symdesign as sd
        >>> Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2)).history
        []
        """
        return [dict(r) for r in self._s.history]

    def best(self) -> tuple[sd.DesignGraph, float]:
        """The best design of the current population and its fitness.

        >>> import symdesign as sd
        >>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 2))
        >>> _ = evo.step(); evo.best()[1] <= 0.0
        True
        """
        f = self._fitness_array()
        if not np.isfinite(f).any():
            raise ValueError("no individual of the population has a fitness yet (run a generation first)")
        i = int(_ranking(f)[0])
        return self._s.population[i].copy(), float(f[i])

    def _fitness_array(self) -> np.ndarray:
        return np.array([-np.inf if f is None else f for f in self._s.fitness])

    # ---------------------------------------------------------------------------------------------- the loop
    def _evaluate(self, designs: list[sd.DesignGraph], inherited: list[np.ndarray | None],
                  offset: int) -> tuple[list[float | None], list[np.ndarray | None], list[dict[str, Any]]]:
        futures = [self.executor.submit(self.evaluate, D, p) for D, p in zip(designs, inherited)]
        self._s.evaluations += len(futures)
        fitness: list[float | None] = []
        params: list[np.ndarray | None] = []
        errors = []
        for i, (D, (value, error)) in enumerate(zip(designs, _collect(futures, self.config.timeout))):
            if error is None:
                f, p = _as_result(value, D, f"population[{offset + i}] of generation {self._s.generation + 1}")
            else:
                f, p = None, None
                errors.append({"index": offset + i, "error": error})
            fitness.append(f)
            params.append(p)
        return fitness, params, errors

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
            "order": _effective_order(point),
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
            with open(self.history_path, "a") as fh:
                fh.write(json.dumps(record, allow_nan=False) + "\n")
        if self.checkpoint is not None:
            write_json_atomic(self.checkpoint, self.state_dict())

    def run(self, until: int | None = None) -> list[dict[str, Any]]:
        """Run generations until generation ``until`` (default ``config.generations``) is complete; returns the
        records of the generations run now.

        Examples
        --------
        >>> import symdesign as sd
        >>> evo = Evolution(TargetFitness.radial(sd.Dihedral(2)), random_population(sd.Dihedral(2), 4))
        >>> len(evo.run(until=2)), len(evo.run(until=3)), evo.generation
        (3, 1, 3)
        """
        until = self.config.generations if until is None else _check_int(until, "until", 0)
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
            "rng": self._rng.bit_generator.state,
            "search": None if self.search is None else self.search.state_dict(),
            "point": None if self.search is not None else _point_to_json(self._fixed),  # type: ignore[arg-type]
            "history": s.history,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore a :meth:`state_dict` (from a loop with the same search-or-fixed-point setup): the run then
        continues exactly as if uninterrupted.

        Examples
        --------
        >>> import symdesign as sd
        >>> G = sd.Dihedral(2); fit = TargetFitness.radial(G)
        >>> a = Evolution(fit, random_population(G, 4)); _ = a.run(until=1)
        >>> b = Evolution(fit, random_population(G, 4, seed=5)); b.load_state_dict(a.state_dict())
        >>> a.run(until=3) == b.run(until=3)
        True
        """
        if not isinstance(state, dict) or state.get("format") != _FORMAT:
            raise ValueError(f"state must be a dict from Evolution.state_dict() (format {_FORMAT!r})")
        if (state["search"] is None) != (self.search is None):
            raise ValueError("state and this loop must both have a search, or both a fixed point")
        self.config = EvolutionConfig(**state["config"])
        self.mutation = MutationConfig(**state["mutation"])
        if self.search is not None:
            self.search.load_state_dict(state["search"])
        else:
            self._fixed = _point_from_json(state["point"])
        bit_generator = getattr(np.random, state["rng"]["bit_generator"])()
        bit_generator.state = state["rng"]
        self._rng = np.random.Generator(bit_generator)
        params = [None if p is None else np.array(p["values"], dtype=np.float64).reshape(p["shape"])
                  for p in state["params"]]
        self._s = _State([sd.DesignGraph.from_dict(d) for d in state["population"]], list(state["fitness"]),
                         params, state["generation"], state["evaluations"], [dict(r) for r in state["history"]])

    @classmethod
    def resume(cls, checkpoint: str | os.PathLike, evaluate: Callable[[sd.DesignGraph, Any], Any],
               executor: Any = None, history: str | os.PathLike | None = None,
               annotate: Callable[[], dict[str, Any]] | None = None) -> Evolution:
        """Rebuild a loop from its checkpoint file (it keeps writing there); ``history``, if given, is rewritten
        from the checkpoint's records so that it matches the resumed run.

        Examples
        --------
        >>> import os, tempfile, symdesign as sd
        >>> G = sd.Dihedral(2); fit = TargetFitness.radial(G); path = os.path.join(tempfile.mkdtemp(), "ck.json")
        >>> _ = Evolution(fit, random_population(G, 4), EvolutionConfig(generations=3), checkpoint=path).run(until=1)
        >>> evo = Evolution.resume(path, fit); evo.generation, len(evo.run())
        (1, 2)
        """
        with open(checkpoint) as fh:
            state = json.load(fh)
        if not isinstance(state, dict) or state.get("format") != _FORMAT:
            raise ValueError(f"checkpoint {checkpoint} is not an Evolution checkpoint (format {_FORMAT!r})")
        search = None
        if state["search"] is not None:
            sp = state["search"]["space"]
            search = SymmetrySearch(sd.SymmetrySpace(sd.Dihedral(sp["n"], sp["layout"]), sp["K"]))
        population = [sd.DesignGraph.from_dict(d) for d in state["population"]]
        point = None if search is not None else _point_from_json(state["point"])
        evo = cls(evaluate, population, EvolutionConfig(**state["config"]), MutationConfig(**state["mutation"]),
                  search=search, point=point, executor=executor, checkpoint=checkpoint, annotate=annotate)
        evo.load_state_dict(state)
        if history is not None:
            evo.history_path = Path(history)
            lines = [json.dumps(r, allow_nan=False) + "\n" for r in evo._s.history]
            _replace_atomic(evo.history_path, lambda fh: fh.writelines(lines))
        return evo




# --------------------------------------------------------------------------------------------------------- plot
def plot_history(history: Sequence[dict[str, Any]] | str | os.PathLike, path: str | os.PathLike,
                 title: str = "") -> Path:
    """Plot best and mean fitness and the symmetry trajectory per generation to an image file (matplotlib's Agg
    canvas; pyplot and the global backend are left alone).

    The trajectory's height is the point's effective order ``(1 - t)|G| + t|G'|`` (log scale), labelled with the
    point's name wherever it changes.

    Examples
    --------
    >>> import os, tempfile
    >>> records = [{"generation": g, "best": -1.0 / (g + 1), "mean": -2.0 / (g + 1), "point": "H_4", "order": 1.0}
    ...            for g in range(3)]
    >>> plot_history(records, os.path.join(tempfile.mkdtemp(), "h.png")).suffix
    '.png'
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    records = read_history(history) if isinstance(history, (str, os.PathLike)) else list(history)
    if not records:
        raise ValueError("history must hold at least one record")
    gens = [r["generation"] for r in records]

    def series(key: str) -> list[float]:
        return [np.nan if r[key] is None else r[key] for r in records]

    fig = Figure(figsize=(7, 5), layout="constrained")
    FigureCanvasAgg(fig)
    top, bottom = fig.subplots(2, 1, sharex=True)
    top.plot(gens, series("best"), label="best")
    top.plot(gens, series("mean"), label="mean")
    top.set_ylabel("fitness")
    top.legend()
    top.set_title(title)
    bottom.step(gens, [r["order"] for r in records], where="post")
    bottom.set_yscale("log", base=2)
    bottom.set_ylabel("symmetry (effective |G|)")
    bottom.set_xlabel("generation")
    for i, r in enumerate(records):
        if i == 0 or r["point"] != records[i - 1]["point"]:
            bottom.annotate(r["point"], (r["generation"], r["order"]), fontsize=7, rotation=30)
    fig.savefig(path)
    return Path(path)


# ------------------------------------------------------------------------------------------- analytic fitness
@dataclass(frozen=True, eq=False)
class TargetFitness:
    """An analytic fitness: minus the distance of a design to a target design (0 at the target, higher is better).

    ``-(sum over shared nodes of |s - s*|^2 + |z - z*|^2) - node_penalty * (nodes in one design only)``. It costs
    microseconds, is deterministic and picklable, and returns the fitness alone (no controller parameters).
    With :meth:`radial` the target, hence the optimum, is symmetric under the whole ``Dih_n``: this is the
    fitness on which SARD + NGE should beat plain NGE.

    Examples
    --------
    >>> import symdesign as sd
    >>> f = TargetFitness.radial(sd.Dihedral(4), depth=2)
    >>> f(f.target, None), f(sd.DesignGraph(4, 1, 3), None) < 0
    (0.0, True)
    """

    target: sd.DesignGraph
    node_penalty: float = 1.0

    @classmethod
    def radial(cls, group: sd.Dihedral, depth: int = 2, scalar_dim: int = 1, vector_dim: int = 3,
               radius: float = 0.6, drop: float = 0.3, scalar: float = 0.5) -> TargetFitness:
        """The target: every root slot carries a chain of ``depth`` nodes whose vectors point radially out
        (``radius`` along the slot's direction, ``-drop`` per level in z) with scalars ``scalar``: symmetric under
        the whole group, inside the default bounds.

        >>> import symdesign as sd
        >>> sd.stabilizer(TargetFitness.radial(sd.Dihedral(4)).target).name
        'H_{1,0}'
        """
        D = sd.DesignGraph(group.n, scalar_dim, vector_dim)
        for j in range(group.n):
            address: Address = (j,)
            for _ in range(depth - 1):
                address = D.add_child(address)
        u = group.slot_vectors()
        z = np.array([[*(radius * u[a[0]]), -drop * (len(a) - 1)][:vector_dim] for a in D.nodes])
        D.set_attributes(scalars=np.full((len(D), scalar_dim), scalar), vectors=z)
        return cls(D)

    def __call__(self, design: sd.DesignGraph, inherited: Any = None) -> float:
        target = {a: i for i, a in enumerate(self.target.nodes)}
        mine = design.nodes
        shared = [(i, target[a]) for i, a in enumerate(mine) if a in target]
        err = 0.0
        if shared:
            i, j = np.array(shared).T
            err = float(((design.scalars[i] - self.target.scalars[j]) ** 2).sum()
                        + ((design.vectors[i] - self.target.vectors[j]) ** 2).sum())
        unmatched = len(mine) + len(target) - 2 * len(shared)
        return -err - self.node_penalty * unmatched

