"""Symmetric mutations (the adapter proper): NGE's three mutations acting orbit-wise, then the symmetry maps.

Every mutation acts on one *orbit* of the point's group (of the upper group ``G'`` at a midpoint ``(G, G', t)``)
and every child then passes through the maps (:func:`symdesign.project_vectors`,
:func:`symdesign.symmetrize_scalars`, one batched call per population), so each child is symmetric under the point
in force; depth, child-count and attribute bounds are kept.

Examples
--------
>>> import numpy as np, symdesign as sd
>>> G = sd.Dihedral(4)
>>> child, record = mutate(sd.DesignGraph(4), G.whole, np.random.default_rng(0), MutationConfig((0, 0, 1)))
>>> record.kind, sd.is_symmetric(child, G.whole)
('perturb', True)
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

import symdesign as sd
from symdesign.design import MAX_DEPTH, Address
from symdesign.lattice import Point
from symdesign.validation import check_int, check_real

__all__ = [
    "MUTATIONS",
    "Mutation",
    "MutationConfig",
    "check_population",
    "feasible_mutations",
    "inherit",
    "mutate",
    "mutate_population",
    "random_population",
]

#: The largest ``sigma`` and ``max_vector_norm`` a :class:`MutationConfig` takes.
MAX_SCALE = 1e6

#: The mutation kinds, in the order of :attr:`MutationConfig.probabilities`.
MUTATIONS = ("add_limb", "delete_limb", "perturb")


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
        Deepest node allowed (root slots have depth 1), at most :data:`symdesign.design.MAX_DEPTH`.
    max_children : int
        Most children a node may have.
    scalar_bounds : tuple of 2 floats
        Every scalar attribute is clipped into ``[low, high]`` after the maps.
    max_vector_norm : float
        Every vector attribute is scaled into the ball of this radius after the maps (a norm bound commutes with
        the orthogonal ``M(g)``, so it keeps symmetry; a box bound would not).
    sigma : float
        Standard deviation of the Gaussian noise of a perturbation (and of a new limb around its parent's values),
        in ``[0, MAX_SCALE]`` (``MAX_SCALE = 1e6``; so is ``max_vector_norm``: larger values overflow the norm
        bound and zero every vector).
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
        p = tuple(check_real(x, f"probabilities[{i}]") for i, x in enumerate(self.probabilities))
        if len(p) != len(MUTATIONS):
            raise ValueError(f"probabilities must hold {len(MUTATIONS)} numbers {MUTATIONS}, got {p}")
        if min(p) < 0:
            raise ValueError(f"probabilities must be non-negative, got {p}")
        if abs(sum(p) - 1.0) > 1e-9:
            raise ValueError(f"probabilities must sum to one, got {p} (sum {sum(p):g})")
        bounds = tuple(check_real(x, f"scalar_bounds[{i}]") for i, x in enumerate(self.scalar_bounds))
        if len(bounds) != 2 or bounds[0] > bounds[1]:
            raise ValueError(f"scalar_bounds must be (low, high) with low <= high, got {self.scalar_bounds}")
        check_real(self.max_vector_norm, "max_vector_norm", low=0.0, high=MAX_SCALE, low_open=True)
        check_real(self.sigma, "sigma", low=0.0, high=MAX_SCALE)
        if self.scalar_mode not in ("representative", "mean"):
            raise ValueError(f"scalar_mode must be 'representative' or 'mean', got {self.scalar_mode!r}")
        object.__setattr__(self, "probabilities", p)
        object.__setattr__(self, "scalar_bounds", bounds)
        object.__setattr__(self, "max_depth", check_int(self.max_depth, "max_depth", low=1, high=MAX_DEPTH))
        object.__setattr__(self, "max_children", check_int(self.max_children, "max_children", low=0))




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
    design = _closed(check_population([design], "design", point)[0], point)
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
    perms = upper.group.permutations(upper.element_indices)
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
    designs = check_population(designs, "designs", point)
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
    check_int(size, "size", low=1)
    point = group.trivial if point is None else point
    rng = np.random.default_rng(check_int(seed, "seed", low=0))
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


def check_population(population: Sequence[sd.DesignGraph], name: str,
                      point: Point | None = None) -> list[sd.DesignGraph]:
    """The designs as a list, after checking: non-empty, alike (``n``, widths), with nodes, and ``n`` matching
    ``point``'s group when given; the errors name ``name``.

    Examples
    --------
    >>> import symdesign as sd
    >>> len(check_population([sd.DesignGraph(4)] * 2, "population", sd.Dihedral(4).whole))
    2
    >>> check_population([sd.DesignGraph(3)], "population", sd.Dihedral(4).whole)
    Traceback (most recent call last):
    ...
    ValueError: population has n = 3 root slots but the point lives in Dih_4
    """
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
