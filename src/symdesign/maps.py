"""The symmetry maps of the paper (eqs. 1-4), in index form, for numpy arrays and torch tensors.

For a point with lower group ``G``, upper group ``G'`` and fraction ``t`` (a subgroup ``H`` is ``(H, H, 0)``):

* skeleton (eq. 1): every node takes its orbit representative's action, ``a_v <- a_{rep(v)}``;
* scalars (eq. 2): the representative's value (``mode="representative"``) or the orbit mean (``mode="mean"``);
* vectors (eqs. 3-4): ``Pi_{G,G',beta} = (1 - t) Pi_G + t Pi_{G'}`` with
  ``Pi_G(z)_v = (1/|G|) sum_{g in G} M(g) z_{alpha_g^-1(v)}``.

At a strict midpoint the skeleton and representative maps use the orbits of ``G'``, and every map needs a skeleton
closed under ``G'`` (``docs/concepts.md``, "Maps at a midpoint").

``Pi_G`` is computed without dense ``|V| x |V|`` matrices. For each node ``u`` with representative ``r``,
``B_u = (1/|G|) sum_{g : g u = r} M(g)``; ``y_r = sum_{u in orbit(r)} B_u z_u`` is one scatter-add over orbits and
``Pi_G(z)_v = M(c_v) y_{rep(v)}`` (``c_v r = v``) one gather: ``O(|V|)`` work whatever ``|G|`` is.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np

from .design import Address, DesignGraph
from .groups import FiniteSubgroup, is_subgroup
from .lattice import Midpoint, Point, point_endpoints

__all__ = [
    "BatchEntry",
    "DesignBatch",
    "OrbitTable",
    "Orbits",
    "image_table",
    "SkeletonClosureError",
    "orbits",
    "orbits_of_skeleton",
    "project_vectors",
    "symmetrize_scalars",
    "symmetrize_skeleton",
]


class SkeletonClosureError(ValueError):
    """The skeleton is not closed under the group a map needs (the upper group of a midpoint included)."""


# --------------------------------------------------------------------------------------------- orbits
@dataclass(frozen=True, eq=False)
class Orbits:
    """The orbits of one subgroup on one skeleton, with the index arrays the maps use (all read-only).

    Attributes
    ----------
    subgroup : FiniteSubgroup
    images : ndarray, shape (|H|, N)
        ``images[g, v]`` is the node index of ``alpha_g(v)`` for the ``g``-th element of ``subgroup.elements``.
    rep : ndarray, shape (N,)
        Index of each node's orbit representative (the member with the smallest address).
    orbit_id : ndarray, shape (N,)
        Orbit number of each node, orbits numbered by their representatives' order.
    reps : ndarray, shape (n_orbits,)
        The representatives.
    sizes : ndarray, shape (n_orbits,)
        Orbit sizes.
    B, C : ndarray, shape (N, 2, 2)
        ``B_u = (1/|H|) sum_{g : g u = rep(u)} M(g)`` and ``C_v = M(c_v)`` with ``c_v rep(v) = v``.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4)
    >>> O = orbits(D, G.subgroup("K_0"))
    >>> O.rep, O.sizes
    (array([0, 1, 2, 1]), array([1, 2, 1]))
    """

    subgroup: FiniteSubgroup
    images: np.ndarray
    rep: np.ndarray
    orbit_id: np.ndarray
    reps: np.ndarray
    sizes: np.ndarray
    B: np.ndarray
    C: np.ndarray

    @property
    def n_orbits(self) -> int:
        """Number of orbits.

        Examples
        --------
        >>> import symdesign as sd
        >>> orbits(sd.DesignGraph(4), sd.Dihedral(4).subgroup("H_1")).n_orbits
        1
        """
        return len(self.reps)

    def members(self) -> list[np.ndarray]:
        """The node indices of each orbit, in orbit order.

        Examples
        --------
        >>> import symdesign as sd
        >>> orbits(sd.DesignGraph(4), sd.Dihedral(4).subgroup("K_1")).members()
        [array([0, 1]), array([2, 3])]
        """
        order = np.argsort(self.orbit_id, kind="stable")
        return np.split(order, np.cumsum(self.sizes)[:-1]) if self.n_orbits else []


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.flags.writeable = False
    return a


def image_table(skeleton_key: tuple, perms: np.ndarray) -> np.ndarray:
    """``images[g, v]``: the node index of ``alpha_g(v)`` for slot permutations ``perms`` (``-1`` where missing).

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2); D.remove((1,))
    >>> image_table(D.skeleton_key, sd.Dihedral(2).permutations())
    array([[ 0],
           [-1],
           [ 0],
           [-1]])
    """
    n = skeleton_key[0]
    nodes: tuple[Address, ...] = skeleton_key[1:]
    N = len(nodes)
    paths: dict[Address, int] = {}
    slot = np.empty(N, dtype=np.intp)
    pid = np.empty(N, dtype=np.intp)
    for v, a in enumerate(nodes):
        slot[v] = a[0]
        pid[v] = paths.setdefault(a[1:], len(paths))
    table = np.full((n, max(len(paths), 1)), -1, dtype=np.intp)
    table[slot, pid] = np.arange(N)
    return table[perms[:, slot], pid[None, :]]


def orbits_of_skeleton(skeleton_key: tuple, subgroup: FiniteSubgroup) -> Orbits:
    """The orbits of ``subgroup`` on a skeleton given by its key, computed afresh (:func:`orbits` caches).

    Raises :class:`SkeletonClosureError` if the skeleton is not closed under ``subgroup``.

    Examples
    --------
    >>> import symdesign as sd
    >>> orbits_of_skeleton(sd.DesignGraph(4).skeleton_key, sd.Dihedral(4).subgroup("H_1")).sizes
    array([4])
    """
    nodes: tuple[Address, ...] = skeleton_key[1:]
    N = len(nodes)
    elem = subgroup.element_indices
    perms = subgroup.group.permutations(elem)  # (|H|, n): only the subgroup's rows
    images = image_table(skeleton_key, perms)  # (|H|, N)
    if N and (images < 0).any():
        g, v = np.argwhere(images < 0)[0]
        image = (int(perms[g, nodes[v][0]]),) + nodes[v][1:]
        raise SkeletonClosureError(
            f"the skeleton is not closed under {subgroup.name}: {subgroup.elements[g]!r} maps node {nodes[v]} "
            f"to {image}, which the design lacks; symmetrize the skeleton first (sd.symmetrize)"
        )
    rep = images.min(axis=0) if N else np.zeros(0, dtype=np.intp)
    reps, orbit_id, sizes = np.unique(rep, return_inverse=True, return_counts=True)
    M = subgroup.group.matrices(2)[elem]  # (|H|, 2, 2)
    to_rep = images == rep[None, :]  # g with g u = rep(u)
    B = np.einsum("gn,gab->nab", to_rep.astype(np.float64), M) / len(elem)
    hit = images[:, rep] == np.arange(N)[None, :]  # g with g rep(v) = v
    C = M[np.argmax(hit, axis=0)] if N else np.zeros((0, 2, 2))
    return Orbits(
        subgroup, _frozen(images), _frozen(rep), _frozen(orbit_id.reshape(-1)), _frozen(reps), _frozen(sizes),
        _frozen(B), _frozen(C),
    )


_orbits_cached = lru_cache(maxsize=4096)(orbits_of_skeleton)


def _check_design(design: object, group: Any, name: str = "design") -> DesignGraph:
    if not isinstance(design, DesignGraph):
        raise TypeError(f"{name} must be a DesignGraph, got {type(design).__name__}")
    if design.n != group.n:
        raise ValueError(f"{name} has n = {design.n} root slots but the point lives in {group.name}")
    return design


def orbits(design: DesignGraph, subgroup: FiniteSubgroup) -> Orbits:
    """The orbits of ``subgroup`` on the skeleton of ``design``, cached per (skeleton, subgroup).

    Raises :class:`SkeletonClosureError` if the skeleton is not closed under ``subgroup``.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4); D.add_child((1,))
    (1, 0)
    >>> orbits(D, G.trivial).n_orbits
    5
    """
    if not is_subgroup(subgroup):
        raise TypeError(f"subgroup must be a Subgroup, got {type(subgroup).__name__}")
    _check_design(design, subgroup.group)
    return _orbits_cached(design.skeleton_key, subgroup)


class BatchEntry(NamedTuple):
    """One design of a :class:`DesignBatch`, by its skeleton and point: what every map of it depends on.

    Entries are hashable, so per-design data derived from them can be cached (:func:`functools.lru_cache`).

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(2)
    >>> e = DesignBatch([sd.DesignGraph(2)], G.whole).entries[0]
    >>> e.skeleton_key, e.lower, e.upper, e.t
    ((2, (0,), (1,)), H_{1,0}, H_{1,0}, Fraction(0, 1))
    >>> e.upper_orbits().n_orbits
    1
    """

    skeleton_key: tuple
    lower: FiniteSubgroup
    upper: FiniteSubgroup
    t: Fraction

    def lower_orbits(self) -> Orbits:
        """The orbits of the lower group on the skeleton (cached).

        Examples
        --------
        >>> import symdesign as sd
        >>> DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial).entries[0].lower_orbits().n_orbits
        2
        """
        return _orbits_cached(self.skeleton_key, self.lower)

    def upper_orbits(self) -> Orbits:
        """The orbits of the upper group on the skeleton (cached); the lower group's at a subgroup point.

        Examples
        --------
        >>> import symdesign as sd
        >>> DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial).entries[0].upper_orbits().sizes
        array([1, 1])
        """
        return _orbits_cached(self.skeleton_key, self.upper)


class OrbitTable(NamedTuple):
    """The orbits of a :class:`DesignBatch` (one side: lower or upper groups), in the order of
    :meth:`DesignBatch.orbit_sums`; numpy arrays of length ``n_orbits``.

    Attributes
    ----------
    reps : ndarray
        Each orbit's representative, as a packed node index.
    sizes : ndarray
        Orbit sizes ``m``.
    fixed_dims : ndarray
        Dimension (0, 1 or 2) of the plane fixed by the representative's stabilizer: the free coordinates of a
        symmetric 2-D vector on the orbit.
    design : ndarray
        The design (batch position) each orbit belongs to.

    Examples
    --------
    >>> import symdesign as sd
    >>> table = DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("K_0")).orbit_table()
    >>> sorted(zip(table.reps.tolist(), table.sizes.tolist(), table.fixed_dims.tolist()))
    [(0, 1, 1), (1, 2, 2), (2, 1, 1)]
    """

    reps: np.ndarray
    sizes: np.ndarray
    fixed_dims: np.ndarray
    design: np.ndarray


# ------------------------------------------------------------------------------------------ the plan
class _Shape(NamedTuple):
    """The orbits of one design that share a stabilizer: ``nodes[o, i]`` is member ``i`` of orbit ``o``, members
    ordered by the first group element that carries the representative there, so that every orbit of the shape has
    the same per-member matrices ``B`` and ``C``."""

    key: tuple
    nodes: np.ndarray  # (n_orbits, m) local node indices
    reps: np.ndarray  # (n_orbits,) each orbit's representative (local index)
    B: np.ndarray  # (m, 2, 2)
    C: np.ndarray  # (m, 2, 2)
    fixed_dim: int  # dimension of the stabilizer's fixed plane (0, 1 or 2)


@lru_cache(maxsize=4096)
def _shapes(skeleton_key: tuple, subgroup: FiniteSubgroup) -> tuple[_Shape, ...]:
    orb = _orbits_cached(skeleton_key, subgroup)
    N = len(orb.rep)
    if not N:
        return ()
    first = np.argmax(orb.images[:, orb.rep] == np.arange(N)[None, :], axis=0)  # first g with g rep(v) = v
    stab = (orb.images[:, orb.reps] == orb.reps[None, :]).T  # (n_orbits, |H|)
    keys, shape_of_orbit = np.unique(stab, axis=0, return_inverse=True)
    shape_of_orbit = shape_of_orbit.reshape(-1)
    order = np.lexsort((first, orb.orbit_id, shape_of_orbit[orb.orbit_id]))
    M = subgroup.group.matrices(2)[subgroup.element_indices]
    out, pos = [], 0
    for s, key in enumerate(keys):
        n_orb = int((shape_of_orbit == s).sum())
        m = len(subgroup.element_indices) // int(key.sum())
        nodes = order[pos: pos + n_orb * m].reshape(n_orb, m)
        pos += n_orb * m
        fixed = int(round(float(np.trace(M[key].mean(axis=0)))))
        reps = orb.rep[nodes[:, 0]]
        out.append(_Shape((subgroup, key.tobytes()), nodes, reps, orb.B[nodes[0]], orb.C[nodes[0]], fixed))
    return tuple(out)


def _stage_matrices(B: np.ndarray, C: np.ndarray, width: int) -> tuple[np.ndarray, np.ndarray]:
    """``(m * width, width)`` and ``(width, m * width)`` matrices: the orbit sum ``y = z_flat @ Bm`` and the
    broadcast ``out_flat = y @ Cm`` for width-2 vectors or width-3 vectors (the third coordinate: the mean)."""
    m = len(B)
    Bm = np.zeros((m, width, width))
    Cm = np.zeros((width, m, width))
    Bm[:, :2, :2] = B.transpose(0, 2, 1)
    Cm[:2, :, :2] = C.transpose(2, 0, 1)
    if width == 3:
        Bm[:, 2, 2] = 1.0 / m
        Cm[2, :, 2] = 1.0
    return Bm.reshape(m * width, width), Cm.reshape(width, m * width)


def _square_matrix(B: np.ndarray, width: int) -> np.ndarray:
    """``(m * width, 3 or 4)``: per-node variances (flattened) to the entries ``(S00, S01, S11[, Szz])`` of the
    covariance of the orbit sum ``y = sum_u B_u z_u`` of independent coordinates."""
    m = len(B)
    Q = np.zeros((m, width, 3 if width == 2 else 4))
    Q[:, :2, 0] = B[:, 0, :] ** 2
    Q[:, :2, 1] = B[:, 0, :] * B[:, 1, :]
    Q[:, :2, 2] = B[:, 1, :] ** 2
    if width == 3:
        Q[:, 2, 3] = 1.0 / m**2
    return Q.reshape(m * width, -1)


class _Block(NamedTuple):
    """Orbits of one shape over the whole batch: rows ``start:stop`` of the plan order, ``m`` members each."""

    start: int
    stop: int
    m: int
    B: np.ndarray
    C: np.ndarray
    fixed_dim: int


class _Side:
    """One side (lower or upper group) of a packed batch as a plan: the nodes reordered so that every orbit is
    contiguous and orbits of one shape form one block; ``Pi`` is then one gather, two small matrix products per
    block and one gather back, with no loop over orbits or designs."""

    def __init__(self, entries: Sequence[BatchEntry], offsets: np.ndarray, upper: bool) -> None:
        by_entry: dict[BatchEntry, list[int]] = {}
        for i, e in enumerate(entries):
            by_entry.setdefault(e, []).append(i)
        groups: dict[tuple, list[tuple[np.ndarray, np.ndarray]]] = {}
        meta: dict[tuple, _Shape] = {}
        for e, which in by_entry.items():
            off = offsets[:-1][np.array(which)]
            for shape in _shapes(e.skeleton_key, e.upper if upper else e.lower):
                nodes = (shape.nodes[None] + off[:, None, None]).reshape(-1, shape.nodes.shape[1])
                groups.setdefault(shape.key, []).append((nodes, (shape.reps[None] + off[:, None]).reshape(-1)))
                meta.setdefault(shape.key, shape)
        perm, reps, blocks, pos = [], [], [], 0
        for key, parts in groups.items():
            nodes = np.concatenate([p[0] for p in parts])
            perm.append(nodes.reshape(-1))
            reps.append(np.concatenate([p[1] for p in parts]))
            sh = meta[key]
            blocks.append(_Block(pos, pos + nodes.size, nodes.shape[1], sh.B, sh.C, sh.fixed_dim))
            pos += nodes.size
        N = int(offsets[-1])
        self.perm = np.concatenate(perm).astype(np.intp) if perm else np.zeros(0, dtype=np.intp)
        self.inv = np.empty(N, dtype=np.intp)
        self.inv[self.perm] = np.arange(N)
        self.orbit_reps = np.concatenate(reps).astype(np.intp) if reps else np.zeros(0, dtype=np.intp)
        self.blocks = tuple(blocks)
        counts = [(b.stop - b.start) // b.m for b in blocks]
        sizes = np.repeat([b.m for b in blocks], counts).astype(np.intp)
        self.rep = np.empty(N, dtype=np.intp)
        self.rep[self.perm] = np.repeat(self.orbit_reps, sizes)
        self.n_orbits = len(self.orbit_reps)
        owner = np.repeat(np.arange(len(entries)), np.diff(offsets))
        fixed = np.repeat([b.fixed_dim for b in blocks], counts).astype(np.intp)
        self.table = OrbitTable(_frozen(self.orbit_reps), _frozen(sizes), _frozen(fixed),
                                _frozen(owner[self.orbit_reps]))
        self._cache: dict[Any, Any] = {}
        self._local = threading.local()

    def matrices(self, width: int, kind: str, device: Any = None, dtype: Any = None) -> list[tuple[Any, Any]]:
        """Per block, the two stage matrices for ``width`` (numpy, or torch on ``device``)."""
        key = (width, kind, str(device), dtype)
        if key not in self._cache:
            mats = [(*_stage_matrices(b.B, b.C, width), _square_matrix(b.B, width)) for b in self.blocks]
            if kind == "torch":
                import torch

                mats = [tuple(torch.as_tensor(a, dtype=dtype, device=device) for a in ms) for ms in mats]
            else:
                mats = [tuple(a.astype(dtype) for a in ms) for ms in mats]
            self._cache[key] = mats
        return self._cache[key]

    def scratch(self, shape: tuple[int, ...], dtype: np.dtype) -> np.ndarray:
        """A work array of this thread, kept between calls: a fresh large temporary costs page faults that
        dominate the numpy kernels."""
        key = (tuple(shape), np.dtype(dtype))
        store = self._local.__dict__.setdefault("arrays", {})
        if key not in store:
            store.clear()
            store[key] = np.empty(shape, dtype=dtype)
        return store[key]

    def index(self, name: str, device: Any) -> Any:
        """An index array of the plan (``perm``, ``inv``, ``rep``, ``orbit_reps``) as a torch tensor on device."""
        import torch

        key = (name, str(device))
        if key not in self._cache:
            self._cache[key] = torch.as_tensor(getattr(self, name), device=device)
        return self._cache[key]


class DesignBatch:
    """A packed batch of designs, each with its own skeleton and point, for one call of each map.

    Per-node arrays of the batch are the designs' arrays concatenated along the node axis, in the given order
    (``offsets[i]:offsets[i+1]`` are design ``i``'s nodes). No value crosses from one design to another.

    Parameters
    ----------
    designs : sequence of DesignGraph
    points : a point, or a sequence of points (one per design)

    Attributes
    ----------
    entries : tuple of BatchEntry
        Each design's skeleton key and point (lower group, upper group, ``t``), in batch order.
    offsets : ndarray
        ``offsets[i]:offsets[i+1]`` are design ``i``'s nodes; ``num_nodes = offsets[-1]``.
    representatives : ndarray
        The (upper group's) orbit representative of every packed node, as a packed node index.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> D1 = sd.DesignGraph(4); D2 = sd.DesignGraph(4); _ = D2.add_child((0,))
    >>> batch = DesignBatch([D1, D2], [G.subgroup("K_0"), G.trivial])
    >>> batch.offsets
    array([0, 4, 9])
    >>> z = np.random.default_rng(0).normal(size=(9, 2))
    >>> out = batch.project_vectors(z)
    >>> np.allclose(out[:4], sd.project_vectors(D1, G.subgroup("K_0"), z[:4])), np.allclose(out[4:], z[4:])
    (True, True)
    """

    def __init__(self, designs: Sequence[DesignGraph], points: Point | Sequence[Point]) -> None:
        if isinstance(designs, DesignGraph) or not isinstance(designs, Sequence):
            raise TypeError("designs must be a sequence of DesignGraph (use the map functions for one design)")
        if not designs:
            raise ValueError("designs must hold at least one design")
        if isinstance(points, Midpoint) or is_subgroup(points):
            points = [points] * len(designs)
        points = list(points)
        if len(points) != len(designs):
            raise ValueError(f"points must hold one point per design: {len(points)} points for {len(designs)} designs")
        entries = []
        for i, (d, p) in enumerate(zip(designs, points)):
            lo, hi, t = point_endpoints(p)
            _check_design(d, lo.group, f"designs[{i}]")
            entries.append(BatchEntry(d.skeleton_key, lo, hi, t))
        self._init(entries)

    @classmethod
    def from_entries(cls, entries: Sequence[BatchEntry]) -> DesignBatch:
        """A batch from :class:`BatchEntry` values (another batch's :attr:`entries`, changed or not), unchecked.

        Examples
        --------
        >>> import symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> DesignBatch.from_entries(b.entries).offsets
        array([0, 2])
        """
        self = cls.__new__(cls)
        self._init([BatchEntry(*e) for e in entries])
        return self

    def _init(self, entries: list[BatchEntry]) -> None:
        self.entries = tuple(entries)
        sizes = [len(e.skeleton_key) - 1 for e in entries]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.intp)
        self.num_nodes = int(self.offsets[-1])
        self.lower = _Side(entries, self.offsets, upper=False)
        self.has_midpoints = any(e.t != 0 for e in entries)
        if self.has_midpoints:
            self.upper = _Side(entries, self.offsets, upper=True)
            self.t = np.repeat(np.array([float(e.t) for e in entries]), sizes)
        else:
            self.upper = self.lower
            self.t = np.zeros(self.num_nodes)
        self._memo: dict[Any, Any] = {}

    @property
    def representatives(self) -> np.ndarray:
        """The orbit representative of every packed node under its design's upper group (packed indices).

        Examples
        --------
        >>> import symdesign as sd
        >>> DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("K_0")).representatives
        array([0, 1, 2, 1])
        """
        return self.upper.rep

    def at_lower(self) -> DesignBatch:
        """The same designs at the lower groups of their points (memoised): a midpoint's output is symmetric
        under its lower group, and this batch's maps test that.

        Examples
        --------
        >>> from fractions import Fraction
        >>> import symdesign as sd
        >>> G = sd.Dihedral(2); m = sd.Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 2))
        >>> DesignBatch([sd.DesignGraph(2)], m).at_lower().has_midpoints
        False
        """
        return self.memo("at_lower", lambda: DesignBatch.from_entries(
            [BatchEntry(e.skeleton_key, e.lower, e.lower, Fraction(0)) for e in self.entries]))

    def memo(self, key: Hashable, build: Callable[[], Any]) -> Any:
        """``build()``, computed once per ``key`` and kept with the batch: for data derived from it (index
        tensors on a device, packed blocks) by code that maps over the same batch many times.

        Examples
        --------
        >>> import symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> b.memo("twice", lambda: 2 * b.num_nodes), b.memo("twice", lambda: 0)
        (4, 4)
        """
        if key not in self._memo:
            self._memo[key] = build()
        return self._memo[key]

    def __len__(self) -> int:
        return len(self.entries)

    def __repr__(self) -> str:
        return f"DesignBatch({len(self)} designs, {self.num_nodes} nodes, midpoints={self.has_midpoints})"

    def _t_for(self, z: Any) -> Any:
        def build() -> Any:
            if _kind(z) == "torch":
                import torch

                return torch.as_tensor(self.t, dtype=z.dtype, device=z.device)
            return self.t.astype(z.dtype)

        return self.memo(("t", _kind(z), str(getattr(z, "device", None)), z.dtype), build)

    def sum_per_design(self, x: Any) -> Any:
        """Sum a packed per-node array (nodes on axis 0, any trailing axes) per design: shape ``(len(batch),)``.

        This is how per-node log-probabilities and entropies (see :mod:`symdesign.distributions`) become each
        design's; numpy in, numpy out; torch in, torch out (differentiable, same device).

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2), sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> b.sum_per_design(np.arange(8.0).reshape(4, 2))
        array([ 6., 22.])
        """
        if x.shape[0] != self.num_nodes:
            raise ValueError(f"x must have one row per node on axis 0 ({self.num_nodes}), got shape {tuple(x.shape)}")
        flat = x.reshape(self.num_nodes, -1).sum(-1)
        owner = np.repeat(np.arange(len(self)), np.diff(self.offsets))  # the design of every node
        if _kind(x) == "numpy":
            return np.bincount(owner, weights=flat, minlength=len(self)).astype(flat.dtype, copy=False)
        import torch

        index = self.memo(("owner", str(x.device)), lambda: torch.as_tensor(owner, device=x.device))
        return flat.new_zeros(len(self)).index_add(0, index, flat)

    # ---------------------------------------------------------------------------------- per orbit
    def orbit_table(self, upper: bool = False) -> OrbitTable:
        """The orbits of the lower (or ``upper``) groups of the designs' points, in :meth:`orbit_sums` order.

        Examples
        --------
        >>> import symdesign as sd
        >>> DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).whole).orbit_table().sizes
        array([4])
        """
        return (self.upper if upper else self.lower).table

    def orbit_sums(self, z: Any, upper: bool = False, kind: str = "vector", variance: bool = False) -> Any:
        """Per orbit, the symmetrised value at its representative: ``y_r = sum_u B_u z_u`` for vectors ``z`` of
        shape ``(..., num_nodes, 2 or 3)`` (the third coordinate: the orbit mean), or the orbit mean of every
        column for ``kind="scalar"``; shape ``(..., n_orbits, width)``, orbits in :meth:`orbit_table` order.

        ``variance=True`` takes ``z`` as the variances of independent coordinates and returns the covariance of
        ``y_r``: entries ``(S00, S01, S11[, Szz])`` for vectors, one variance per column for scalars. This is what
        a density of symmetric actions needs (:mod:`symdesign.distributions`). numpy or torch, like the maps.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> b.orbit_sums(np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 1.0]]))       # Pi(z) at the representative
        array([[0.5, 0. , 2. ]])
        >>> b.orbit_sums(np.ones((2, 1)), kind="scalar", variance=True)     # the mean of two: variance 1/2
        array([[0.5]])
        """
        if kind not in ("vector", "scalar"):
            raise ValueError(f"kind must be 'vector' or 'scalar', got {kind!r}")
        z = _check_values(z, self.num_nodes, "z", check_finite=False)
        side = self.upper if upper else self.lower
        lead, width = z.shape[:-2], z.shape[-1]
        numpy = _kind(z) == "numpy"
        if kind == "vector":
            if width not in (2, 3):
                raise ValueError(f"z must have vectors of width 2 or 3 in its last axis, got width {width}")
            mats = side.matrices(width, "numpy", dtype=z.dtype) if numpy else side.matrices(
                width, "torch", z.device, z.dtype)
        zs = np.take(z, side.perm, axis=-2) if numpy else z.index_select(z.ndim - 2, side.index("perm", z.device))
        parts = []
        for i, b in enumerate(side.blocks):
            seg = zs[..., b.start:b.stop, :]
            if kind == "vector":
                parts.append(seg.reshape(*lead, -1, b.m * width) @ mats[i][2 if variance else 0])
            else:
                mean = seg.reshape(*lead, -1, b.m, width).sum(-2) / b.m
                parts.append(mean / b.m if variance else mean)
        if not parts:
            return z[..., :0, :]
        return np.concatenate(parts, axis=-2) if numpy else _cat(parts, z.ndim - 2)

    # ------------------------------------------------------------------------------------------ maps
    def project_vectors(self, z: Any, check_finite: bool = True) -> Any:
        """``Pi`` of every design on packed vectors ``z`` of shape ``(..., num_nodes, 2 or 3)``; same kind back.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> G = sd.Dihedral(2); b = DesignBatch([sd.DesignGraph(2)], G.whole)
        >>> b.project_vectors(np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 1.0]]))
        array([[ 0.5,  0. ,  2. ],
               [-0.5,  0. ,  2. ]])
        """
        z = _check_values(z, self.num_nodes, "z", check_finite)
        if z.shape[-1] not in (2, 3):
            raise ValueError(f"z must have vectors of width 2 or 3 in its last axis, got width {z.shape[-1]}")
        return self._mix(_project_side, z)

    def symmetrize_scalars(self, s: Any, mode: str = "representative", check_finite: bool = True) -> Any:
        """The scalar map on packed ``s`` of shape ``(..., num_nodes, m)``: ``"representative"`` or ``"mean"``.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> b.symmetrize_scalars(np.array([[1.0], [3.0]]), mode="mean")[:, 0]
        array([2., 2.])
        """
        s = _check_values(s, self.num_nodes, "s", check_finite)
        if mode == "representative":
            return _take(s, self.upper.rep, axis=-2, side=self.upper)
        if mode == "mean":
            return self._mix(_mean_side, s)
        raise ValueError(f"mode must be 'representative' or 'mean', got {mode!r}")

    def symmetrize_skeleton(self, a: Any, num_actions: int | None = 3) -> Any:
        """The skeleton map on packed integer actions ``a`` of shape ``(..., num_nodes)``.

        ``num_actions`` bounds the action values (``None`` skips the range check).

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("H_2"))
        >>> b.symmetrize_skeleton(np.array([1, 2, 0, 0]))
        array([1, 2, 1, 2])
        """
        a = _check_actions(a, self.num_nodes, num_actions)
        return _take(a, self.upper.rep, axis=-1, side=self.upper)

    # ------------------------------------------------------------------------------------ kernels
    def _mix(self, kernel: Any, x: Any) -> Any:
        """``kernel`` on the lower side, mixed with the upper side as ``(1 - t) lo + t hi`` where there are
        midpoints."""
        lo = kernel(self.lower, x)
        if not self.has_midpoints:
            return lo
        hi = kernel(self.upper, x)
        return lo + self._t_for(x)[:, None] * (hi - lo)


def _kind(x: Any) -> str:
    return "torch" if type(x).__module__.startswith("torch") else "numpy"


def _check_values(x: Any, num_nodes: int, name: str, check_finite: bool) -> Any:
    if (x.is_complex() if _kind(x) == "torch" else np.iscomplexobj(x)):
        raise TypeError(f"{name} must hold real numbers, got complex values")
    if _kind(x) == "numpy":
        x = np.asarray(x)
        if not np.issubdtype(x.dtype, np.floating):
            x = x.astype(np.float64)
    elif not x.is_floating_point():
        x = x.double()
    if x.ndim < 2 or x.shape[-2] != num_nodes:
        raise ValueError(
            f"{name} must have shape (..., {num_nodes}, width) with one row per node, got {tuple(x.shape)}"
        )
    if check_finite and not _sum_is_finite(x):  # one cheap reduction; the exact test only when it fails
        bad = ~np.isfinite(x) if _kind(x) == "numpy" else ~x.isfinite()
        if bad.any():
            raise ValueError(f"{name} holds NaN or inf values (e.g. at index {tuple(int(i) for i in _argwhere(bad))})")
    return x


def _sum_is_finite(x: Any) -> bool:
    """NaN and inf propagate through a sum; a finite sum proves every entry finite (an overflowing sum of finite
    values only costs the exact test)."""
    with np.errstate(over="ignore", invalid="ignore"):
        return bool(np.isfinite(x.sum() if _kind(x) == "numpy" else float(x.detach().sum())))


def _numel(x: Any) -> int:
    return int(x.size) if _kind(x) == "numpy" else int(x.numel())


def _argwhere(mask: Any) -> Any:
    if _kind(mask) == "numpy":
        return np.argwhere(mask)[0]
    return mask.nonzero()[0].tolist()


def _check_actions(a: Any, num_nodes: int, num_actions: int | None) -> Any:
    if _kind(a) == "numpy":
        a = np.asarray(a)
        is_int = np.issubdtype(a.dtype, np.integer)
    else:
        import torch

        is_int = not (a.is_floating_point() or a.is_complex() or a.dtype == torch.bool)
    if not is_int:
        raise TypeError(f"a must hold integer actions, got dtype {a.dtype}")
    if a.ndim < 1 or a.shape[-1] != num_nodes:
        raise ValueError(f"a must have shape (..., {num_nodes}) with one action per node, got {tuple(a.shape)}")
    if num_actions is not None:
        bad = (a < 0) | (a >= num_actions)
        if bad.any():
            raise ValueError(f"a must hold actions in [0, {num_actions}); got values {a[bad][:5].tolist()}")
    return a


def _take(x: Any, index: np.ndarray, axis: int, side: _Side) -> Any:
    if _kind(x) == "numpy":
        return np.take(x, index, axis=axis)
    return x.index_select(x.ndim + axis, side.index("rep", x.device))


def _project_side(side: _Side, z: Any) -> Any:
    """``Pi_G`` of one side: per block of orbits of one shape, ``out = (z_orbit @ Bm) @ Cm`` on the orbit's
    members laid side by side (``y = z_orbit @ Bm`` is ``sum_u B_u z_u``)."""
    if _numel(z) == 0:
        return z * 1
    width = z.shape[-1]
    lead = z.shape[:-2]
    if _kind(z) == "numpy":
        zs = np.take(z, side.perm, axis=-2, out=side.scratch(z.shape, z.dtype))  # in plan order, then in place
        for b, (Bm, Cm, _) in zip(side.blocks, side.matrices(width, "numpy", dtype=z.dtype)):
            seg = zs[..., b.start:b.stop, :].reshape(*lead, -1, b.m * width)  # a view: written in place
            np.matmul(seg @ Bm, Cm, out=seg)
        return np.take(zs, side.inv, axis=-2)
    parts = []
    zs = z.index_select(z.ndim - 2, side.index("perm", z.device))
    for b, (Bm, Cm, _) in zip(side.blocks, side.matrices(width, "torch", z.device, z.dtype)):
        seg = zs[..., b.start:b.stop, :].reshape(*lead, -1, b.m * width)
        parts.append(((seg @ Bm) @ Cm).reshape(*lead, -1, width))
    return _cat(parts, z.ndim - 2).index_select(z.ndim - 2, side.index("inv", z.device))


def _cat(parts: list[Any], dim: int) -> Any:
    import torch

    return parts[0] if len(parts) == 1 else torch.cat(parts, dim=dim)


def _mean_side(side: _Side, s: Any) -> Any:
    """The orbit mean of one side, for every column of ``s``."""
    if _numel(s) == 0:
        return s * 1
    lead, width = s.shape[:-2], s.shape[-1]
    numpy = _kind(s) == "numpy"
    ss = np.take(s, side.perm, axis=-2) if numpy else s.index_select(s.ndim - 2, side.index("perm", s.device))
    parts = []
    for b in side.blocks:
        seg = ss[..., b.start:b.stop, :].reshape(*lead, -1, b.m, width)
        mean = seg.mean(axis=-2, keepdims=True) if numpy else seg.mean(dim=-2, keepdim=True)
        parts.append(mean.repeat(b.m, axis=-2) if numpy else mean.expand(seg.shape))
    if numpy:
        out = np.concatenate([p.reshape(*lead, -1, width) for p in parts], axis=-2)
        return np.take(out, side.inv, axis=-2)
    out = _cat([p.reshape(*lead, -1, width) for p in parts], s.ndim - 2)
    return out.index_select(s.ndim - 2, side.index("inv", s.device))


# ------------------------------------------------------------------------------------ public maps
@lru_cache(maxsize=4096)
def _single(entry: BatchEntry) -> DesignBatch:
    return DesignBatch.from_entries([entry])


def _batch_for(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Any) -> DesignBatch:
    if isinstance(design, DesignBatch):
        if point is not None:
            raise ValueError("point must be None when design is a DesignBatch (its points are fixed)")
        return design
    if isinstance(design, DesignGraph):
        lo, hi, t = point_endpoints(point)
        _check_design(design, lo.group)
        return _single(BatchEntry(design.skeleton_key, lo, hi, t))
    return DesignBatch(design, point)


def project_vectors(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Point | None, z: Any,
                    check_finite: bool = True) -> Any:
    """``Pi_G(z)`` (eq. 3) or ``Pi_{G,G',beta}(z)`` (eq. 4) on node vectors ``z`` of shape ``(..., N, 2 or 3)``.

    3-D vectors transform by ``blockdiag(M, 1)``: the z-coordinate is averaged over each orbit. ``design`` may
    be one design, a sequence of designs (``z`` packed along the node axis, ``point`` one or one per design), or
    a :class:`DesignBatch` (``point=None``). numpy in, numpy out; torch in, torch out (differentiable).

    Examples
    --------
    The appendix's worked example, ``Pi_{K_0}`` on four root slots:

    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> c = np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0], [7.0, 8.0]])   # rows (x_j, y_j)
    >>> project_vectors(sd.DesignGraph(4), G.subgroup("K_0"), c)
    array([[ 1.,  0.],
           [ 5., -2.],
           [ 5.,  0.],
           [ 5.,  2.]])
    """
    return _batch_for(design, point).project_vectors(z, check_finite)


def symmetrize_scalars(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Point | None, s: Any,
                       mode: str = "representative", check_finite: bool = True) -> Any:
    """The scalar map (eq. 2) on ``s`` of shape ``(..., N, m)``: copy the representative, or the orbit mean.

    At a midpoint, ``"representative"`` uses the orbits of the upper group; ``"mean"`` mixes the two orbit means
    with the same ``t`` as the vectors.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4)
    >>> s = np.array([[1.0], [2.0], [3.0], [4.0]])
    >>> symmetrize_scalars(D, G.subgroup("K_0"), s)[:, 0]
    array([1., 2., 3., 2.])
    >>> symmetrize_scalars(D, G.subgroup("K_0"), s, mode="mean")[:, 0]
    array([1., 3., 3., 3.])
    """
    return _batch_for(design, point).symmetrize_scalars(s, mode, check_finite)


def symmetrize_skeleton(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Point | None, a: Any,
                        num_actions: int | None = 3) -> Any:
    """The skeleton map (eq. 1): every node takes its orbit representative's action; ``a`` is ``(..., N)``.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> symmetrize_skeleton(sd.DesignGraph(4), G.subgroup("K_0"), np.array([0, 1, 2, 0]))
    array([0, 1, 2, 1])
    """
    return _batch_for(design, point).symmetrize_skeleton(a, num_actions)
