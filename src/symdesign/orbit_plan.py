"""The orbit plans behind :class:`~symdesign.maps.DesignBatch`: a batch's orbits packed into blocks of one shape.

A :class:`BatchEntry` is one design of a batch (its skeleton and point); an :class:`OrbitPlan` is one side (the lower
or the upper groups) of a whole batch, laid out so that each map is a few gathers and small matrix products with no
loop over orbits or designs; :class:`OrbitTable` lists a plan's orbits.

Examples
--------
>>> import numpy as np, symdesign as sd
>>> e = BatchEntry(sd.DesignGraph(4).skeleton_key, *sd.point_endpoints(sd.Dihedral(4).whole))
>>> OrbitPlan([e, e], np.array([0, 4, 8]), upper=True).table.sizes
array([4, 4])
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from fractions import Fraction
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np

from .groups import FiniteSubgroup
from .skeleton_orbits import Orbits, frozen, orbits_cached

__all__ = ["BatchEntry", "OrbitPlan", "OrbitTable"]


class BatchEntry(NamedTuple):
    """One design of a :class:`DesignBatch`, by its skeleton and point: what every map of it depends on.

    Entries are hashable, so per-design data derived from them can be cached (:func:`functools.lru_cache`).

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(2)
    >>> e = sd.DesignBatch([sd.DesignGraph(2)], G.whole).entries[0]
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
        >>> sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial).entries[0].lower_orbits().n_orbits
        2
        """
        return orbits_cached(self.skeleton_key, self.lower)

    def upper_orbits(self) -> Orbits:
        """The orbits of the upper group on the skeleton (cached); the lower group's at a subgroup point.

        Examples
        --------
        >>> import symdesign as sd
        >>> sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial).entries[0].upper_orbits().sizes
        array([1, 1])
        """
        return orbits_cached(self.skeleton_key, self.upper)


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
    >>> table = sd.DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("K_0")).orbit_table()
    >>> sorted(zip(table.reps.tolist(), table.sizes.tolist(), table.fixed_dims.tolist()))
    [(0, 1, 1), (1, 2, 2), (2, 1, 1)]
    """

    reps: np.ndarray
    sizes: np.ndarray
    fixed_dims: np.ndarray
    design: np.ndarray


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
    orb = orbits_cached(skeleton_key, subgroup)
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


class OrbitPlan:
    """The orbit plan of one side (lower or upper groups) of a packed batch: the nodes reordered so that every orbit
    is contiguous and orbits of one shape form one block; ``Pi`` is then one gather, two small matrix products per
    block and one gather back, with no loop over orbits or designs (:class:`~symdesign.maps.DesignBatch` holds one
    per side as ``lower`` and ``upper``).

    Parameters
    ----------
    entries : sequence of BatchEntry
        The batch's designs, by skeleton and point.
    offsets : ndarray
        ``offsets[i]:offsets[i+1]`` are design ``i``'s packed nodes.
    upper : bool
        Plan the orbits of the points' upper groups (else their lower groups).

    Attributes
    ----------
    perm, inv : ndarray
        The plan order of the packed nodes and its inverse.
    rep : ndarray
        Every packed node's orbit representative (a packed index).
    orbit_reps : ndarray
        Each orbit's representative, in plan order.
    blocks : tuple
        The orbits of one shape each: rows ``start:stop`` of the plan order, ``m`` members per orbit.
    n_orbits : int
    table : OrbitTable

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> e = BatchEntry(sd.DesignGraph(4).skeleton_key, *sd.point_endpoints(sd.Dihedral(4).subgroup("K_0")))
    >>> plan = OrbitPlan([e], np.array([0, 4]), upper=False)
    >>> plan.n_orbits, plan.rep
    (3, array([0, 1, 2, 1]))
    """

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
        self.table = OrbitTable(frozen(self.orbit_reps), frozen(sizes), frozen(fixed),
                                frozen(owner[self.orbit_reps]))
        self._cache: dict[Any, Any] = {}
        self._local = threading.local()

    def matrices(self, width: int, kind: str, device: Any = None, dtype: Any = None) -> list[tuple[Any, Any]]:
        """Per block, the two stage matrices and the variance matrix for ``width`` (numpy, or torch on ``device``).

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> e = BatchEntry(sd.DesignGraph(2).skeleton_key, *sd.point_endpoints(sd.Dihedral(2).whole))
        >>> [m.shape for m in OrbitPlan([e], np.array([0, 2]), upper=False).matrices(2, "numpy", dtype=float)[0]]
        [(4, 2), (2, 4), (4, 3)]
        """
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
        dominate the numpy kernels.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> e = BatchEntry(sd.DesignGraph(2).skeleton_key, *sd.point_endpoints(sd.Dihedral(2).whole))
        >>> plan = OrbitPlan([e], np.array([0, 2]), upper=False)
        >>> plan.scratch((2, 3), np.float64) is plan.scratch((2, 3), np.float64)
        True
        """
        key = (tuple(shape), np.dtype(dtype))
        store = self._local.__dict__.setdefault("arrays", {})
        if key not in store:
            store.clear()
            store[key] = np.empty(shape, dtype=dtype)
        return store[key]

    def index(self, name: str, device: Any) -> Any:
        """An index array of the plan (``perm``, ``inv``, ``rep``, ``orbit_reps``) as a torch tensor on device.

        Examples
        --------
        >>> import numpy as np, torch, symdesign as sd
        >>> e = BatchEntry(sd.DesignGraph(2).skeleton_key, *sd.point_endpoints(sd.Dihedral(2).whole))
        >>> OrbitPlan([e], np.array([0, 2]), upper=False).index("rep", "cpu").tolist()
        [0, 0]
        """
        import torch

        key = (name, str(device))
        if key not in self._cache:
            self._cache[key] = torch.as_tensor(getattr(self, name), device=device)
        return self._cache[key]
