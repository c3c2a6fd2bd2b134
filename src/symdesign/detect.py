"""Symmetry detection and symmetrisation of whole designs.

* :func:`symmetric_elements`, :func:`is_symmetric`: is a design (skeleton and attributes, to a tolerance)
  G-symmetric, i.e. ``s_{alpha_g v} = s_v`` and ``z_{alpha_g v} = M(g) z_v`` for every ``g``?
* :func:`stabilizer`: the largest subgroup under which it is symmetric ("what is this robot's symmetry?").
* :func:`symmetrize`: make a design symmetric at a point: the skeleton by the representatives (each root-slot
  orbit takes its representative slot's subtree), then the attributes by the maps.

Everything here uses the group only through the :class:`~symdesign.groups.FiniteGroup` interface; the functions
that take a design alone act with its own group (``design.group``, set by ``from_t2a``), else with
``Dihedral(design.n, layout)``, unless given ``group``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .design import DesignGraph, DesignNode
from .groups import Dihedral, FiniteGroup, FiniteSubgroup, is_subgroup
from .lattice import Midpoint, Point, point_endpoints
from .maps import project_vectors, symmetrize_scalars
from .validation import check_real, check_real_array

__all__ = ["MAX_CHECKS", "is_symmetric", "stabilizer", "symmetric_elements", "symmetrize"]

#: The most ``(element, node)`` pairs one call may check: ``len(group) * len(design)`` for
#: :func:`symmetric_elements` and :func:`stabilizer`, ``len(H) * len(design)`` for :func:`is_symmetric` and
#: :func:`symmetrize` (``H`` the point's upper group). Each pair is
#: ``O(1)`` work (about 3 seconds at the bound on a 2-core machine; ``stabilizer(DesignGraph(3000))`` checks
#: 18 million); a larger call is refused up front with a ``ValueError`` naming the design, the group and this bound.
MAX_CHECKS = 2**25

#: The ``scalar_mode`` values of :func:`symmetrize` (those of :func:`~symdesign.symmetrize_scalars`).
SCALAR_MODES = ("representative", "mean")


def _attrs(design: DesignGraph, values: Any, default: np.ndarray, name: str) -> np.ndarray:
    arr = default if values is None else check_real_array(values, name)
    if arr.ndim != 2 or arr.shape[0] != len(design):
        raise ValueError(f"{name} must have shape ({len(design)}, width) with one row per node, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds NaN or inf values")
    return arr


def _own_group(design: DesignGraph) -> FiniteGroup | None:
    """The group a design carries (``design.group``, set by ``from_t2a``), checked, or None."""
    own = getattr(design, "group", None)
    if own is None:
        return None
    if not isinstance(own, FiniteGroup):
        raise TypeError(f"design.group must be a symdesign.FiniteGroup or None, got {type(own).__name__}")
    if own.n != design.n:
        raise ValueError(f"design.group is {own.name} but the design has n = {design.n} root slots")
    return own


def _describe(group: FiniteGroup) -> str:
    layout = getattr(group, "layout", None)
    return f"{group.name} ({layout} layout)" if layout else group.name


def _group_for(design: DesignGraph, group: FiniteGroup | None, layout: str) -> FiniteGroup:
    """``group``, else the design's own group (``design.group``), else ``Dihedral(design.n, layout)``."""
    if group is None:
        if not isinstance(design, DesignGraph):
            raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
        own = _own_group(design)
        if own is not None and layout == "plus":
            return own
        return Dihedral(design.n, layout)  # type: ignore[arg-type]
    if layout != "plus":
        raise ValueError(f"layout must be left at its default when group is given (the group has its own), "
                         f"got layout={layout!r}")
    if not isinstance(group, FiniteGroup):
        raise TypeError(f"group must be a Dihedral (or another symdesign.FiniteGroup), got {type(group).__name__}")
    return group


def _check_work(design: DesignGraph, elements: int, group: FiniteGroup) -> None:
    """Refuse a call that would check more than :data:`MAX_CHECKS` ``(element, node)`` pairs, naming the design."""
    if elements * len(design) > MAX_CHECKS:
        raise ValueError(f"design has {len(design)} nodes and the call needs {elements} elements of {group.name}: "
                         f"{elements * len(design)} (element, node) pairs, beyond symdesign.detect.MAX_CHECKS = "
                         f"{MAX_CHECKS}")


#: Entries per block of slot-permutation rows (or image rows) held at once: the checks use ``O(N + n)`` memory.
_BLOCK = 2**18


def _blocks(indices: np.ndarray, width: int) -> list[np.ndarray]:
    """``indices`` cut into blocks of rows that hold at most ``_BLOCK`` entries of ``width`` each."""
    step = max(1, _BLOCK // max(width, 1))
    return [indices[i:i + step] for i in range(0, len(indices), step)]


class _Checker:
    """Which elements of ``group`` a design is symmetric under, each element checked once, on demand, in
    blocks (never a ``len(G) x N`` table): ``O(N)`` work per element, ``O(N + n)`` memory per block."""

    def __init__(self, design: DesignGraph, group: FiniteGroup, vectors: Any, scalars: Any, atol: object,
                 elements: int | None = None) -> None:
        if not isinstance(design, DesignGraph):
            raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
        if design.n != group.n:
            raise ValueError(f"design has n = {design.n} root slots but the group is {group.name}")
        _check_work(design, len(group) if elements is None else elements, group)
        self.atol = check_real(atol, "atol", finite=False)
        if self.atol < 0:
            raise ValueError(f"atol must be a float >= 0, got {atol!r}")
        self.z = _attrs(design, vectors, design.vectors, "vectors")
        self.s = _attrs(design, scalars, design.scalars, "scalars")
        if self.z.shape[1] not in (2, 3):
            raise ValueError(f"vectors must have width 2 or 3, got {self.z.shape[1]}")
        self.group = group
        nodes = design.nodes
        paths: dict[tuple[int, ...], int] = {}
        self.slot = np.array([a[0] for a in nodes], dtype=np.int64)
        self.pid = np.array([paths.setdefault(a[1:], len(paths)) for a in nodes], dtype=np.int64)
        self.width = max(len(paths), 1)
        self.table = None
        if group.n * self.width <= _BLOCK:  # (slot, path) -> node as a dense table, else a sorted key search
            self.table = np.full((group.n, self.width), -1, dtype=np.intp)
            self.table[self.slot, self.pid] = np.arange(len(nodes))
        keys = self.slot * self.width + self.pid
        self.order = np.argsort(keys, kind="stable")
        self.keys = keys[self.order]
        self.known = np.full(len(group), -1, dtype=np.int8)  # -1 unknown, 0 fails, 1 passes

    def images(self, indices: np.ndarray) -> np.ndarray:
        """``images[g, v]``: the node index of ``alpha_g(v)`` (``-1`` where the design lacks it)."""
        perms = self.group.permutations(indices)
        if self.table is not None:
            return self.table[perms[:, self.slot], self.pid[None, :]]
        want = perms[:, self.slot] * self.width + self.pid[None, :]
        pos = np.minimum(np.searchsorted(self.keys, want), max(len(self.keys) - 1, 0))
        if not len(self.keys):
            return np.zeros((len(indices), 0), dtype=np.intp)
        return np.where(self.keys[pos] == want, self.order[pos], -1)

    def _evaluate(self, indices: np.ndarray) -> np.ndarray:
        images = self.images(indices)
        ok = (images >= 0).all(axis=1)
        if images.shape[1]:
            idx = np.where(images >= 0, images, 0)
            M = self.group.matrices(self.z.shape[1])[indices]
            moved = self.z[None] @ M.transpose(0, 2, 1)  # M(g) z_v, shape (g, N, width)
            ok &= (np.abs(self.z[idx] - moved) <= self.atol).all(axis=(1, 2))
            if self.s.shape[1]:
                ok &= (np.abs(self.s[idx] - self.s[None]) <= self.atol).all(axis=(1, 2))
        return ok

    def passes(self, indices: Any, stop_early: bool = False) -> np.ndarray:
        """Whether each element at ``indices`` passes; with ``stop_early``, blocks stop at the first failure
        (the rest may stay unchecked and read as passing: only ``.all()`` of the answer is meaningful)."""
        indices = np.asarray(indices, dtype=np.intp)
        todo = np.unique(indices[self.known[indices] < 0])
        for block in _blocks(todo, len(self.slot) + self.group.n):
            self.known[block] = self._evaluate(block)
            if stop_early and not self.known[block].all():
                break
        return self.known[indices] != 0


def symmetric_elements(
    design: DesignGraph, vectors: Any = None, scalars: Any = None, atol: float = 1e-9, layout: str = "plus",
    group: FiniteGroup | None = None,
) -> tuple[Any, ...]:
    """The elements ``g`` of ``group`` (default ``design.group``, else ``Dihedral(design.n, layout)``) under which the
    design is symmetric
    (``vectors``/``scalars`` default to the design's own attributes). At most :data:`MAX_CHECKS` pairs
    ``len(group) * len(design)``.

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(4, vector_dim=2)
    >>> D.set_node((0,), vectors=[1.0, 0.0])
    >>> symmetric_elements(D)
    (e, pi_0)
    """
    group = _group_for(design, group, layout)
    mask = _Checker(design, group, vectors, scalars, atol).passes(np.arange(len(group)))
    return tuple(g for g, m in zip(group.elements, mask) if m)


def is_symmetric(
    design: DesignGraph, H: Point, vectors: Any = None, scalars: Any = None, atol: float = 1e-9
) -> bool:
    """Whether the design is ``H``-symmetric: skeleton closed under ``H`` and attributes related by ``M``.

    For a midpoint ``(G, G', t)`` this asks for ``G``-symmetry, which Theorem 3 guarantees. At most
    :data:`MAX_CHECKS` pairs ``len(H) * len(design)``.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4, vector_dim=2)
    >>> z = sd.project_vectors(D, G.subgroup("H_2"), np.random.default_rng(0).normal(size=(4, 2)))
    >>> is_symmetric(D, G.subgroup("H_2"), vectors=z), is_symmetric(D, G.subgroup("H_1"), vectors=z)
    (True, False)
    """
    if not (isinstance(H, Midpoint) or is_subgroup(H)):
        raise TypeError(f"H must be a Subgroup or a Midpoint, got {H!r} of type {type(H).__name__}")
    lo, _, _ = point_endpoints(H)
    own = _own_group(design) if isinstance(design, DesignGraph) else None
    if own is not None and own != lo.group:
        raise ValueError(f"H is a point of {_describe(lo.group)} but the design's group (design.group) is "
                         f"{_describe(own)}: another slot layout has other M(g)")
    check = _Checker(design, lo.group, vectors, scalars, atol, elements=len(lo.element_indices))
    return bool(check.passes(lo.element_indices, stop_early=True).all())


def stabilizer(
    design: DesignGraph, vectors: Any = None, scalars: Any = None, atol: float = 1e-9, layout: str = "plus",
    group: FiniteGroup | None = None,
) -> FiniteSubgroup:
    """The largest subgroup ``H`` of ``group`` (default ``design.group``, else ``Dihedral(design.n, layout)``) under
    which the design is symmetric.

    The symmetric elements of an exactly symmetric design form a subgroup, which is returned. With a tolerance
    they may not (approximate equality is not transitive); then the largest subgroup all of whose elements pass
    is returned (ties: the first in ``group.subgroups()`` order, reversed). Both are the first subgroup, from the
    largest down, all of whose elements pass. At most :data:`MAX_CHECKS` pairs ``len(group) * len(design)``.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4)
    >>> stabilizer(D).name
    'H_{1,0}'
    >>> _ = D.add_child((0,)); _ = D.add_child((2,))
    >>> stabilizer(D).name
    'H_{2,0}'
    >>> D.group = sd.Dihedral(4, layout="cross"); stabilizer(D).name   # a design that carries its group
    'H_{2,1}'
    """
    group = _group_for(design, group, layout)
    check = _Checker(design, group, vectors, scalars, atol)
    for K in reversed(group.subgroups()):
        if (check.known[K.element_indices] != 0).all() and check.passes(K.element_indices, stop_early=True).all():
            return K
    raise AssertionError("unreachable: the trivial subgroup always passes")


def symmetrize(design: DesignGraph, point: Point, scalar_mode: str = "representative") -> DesignGraph:
    """A symmetric copy of ``design`` at ``point``.

    The skeleton is made closed under the point's upper group ``G'`` by the representatives: each root-slot
    orbit takes the subtree of its representative slot (the smallest), nodes keeping their own attributes where
    they exist and taking the representative's (moved by ``M``) where they are new. Then the attribute maps are
    applied: :func:`~symdesign.project_vectors` and :func:`~symdesign.symmetrize_scalars` (``scalar_mode``).
    A design that is already symmetric comes back unchanged. At most :data:`MAX_CHECKS` pairs
    ``len(G') * len(design)``.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4, vector_dim=2)
    >>> _ = D.add_child((0,)); D.set_node((0, 0), vectors=[1.0, 0.5])
    >>> E = symmetrize(D, G.subgroup("H_1"))
    >>> E.nodes
    ((0,), (1,), (2,), (3,), (0, 0), (1, 0), (2, 0), (3, 0))
    >>> np.round(E.vectors[4:], 6) + 0.0
    array([[ 1. ,  0.5],
           [-0.5,  1. ],
           [-1. , -0.5],
           [ 0.5, -1. ]])
    >>> stabilizer(E).name
    'H_1'
    >>> symmetrize(D, G.whole, scalar_mode="median")
    Traceback (most recent call last):
    ...
    ValueError: scalar_mode must be one of ('representative', 'mean'), got 'median'
    """
    if not isinstance(design, DesignGraph):
        raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
    if scalar_mode not in SCALAR_MODES:
        raise ValueError(f"scalar_mode must be one of {SCALAR_MODES}, got {scalar_mode!r}")
    _, hi, _ = point_endpoints(point)
    group = hi.group
    if design.n != group.n:
        raise ValueError(f"design has n = {design.n} root slots but the point lives in {group.name}")
    elems = np.asarray(hi.element_indices, dtype=np.intp)
    _check_work(design, len(elems), group)
    M = group.matrices(design.vector_dim)
    rep, mover = _representatives(group, elems)
    out = design.copy()
    for j in np.flatnonzero(rep != np.arange(design.n)):
        r = int(rep[j])
        out.set_subtree((int(j),), _merge(_slot_tree(design, r), _slot_tree(design, int(j)), M[mover[j]]))
    vectors = project_vectors(out, point, out.vectors)
    scalars = symmetrize_scalars(out, point, out.scalars, mode=scalar_mode) if out.scalar_dim else None
    out.set_attributes(scalars=scalars, vectors=vectors)
    return out


def _representatives(group: FiniteGroup, elems: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each slot ``j``: its orbit's representative ``r`` (the smallest slot) and the first element ``g`` of
    ``elems`` with ``sigma_g(r) = j``, from permutation rows in blocks (``O(n)`` memory per block)."""
    n = group.n
    rep = np.arange(n)
    for block in _blocks(elems, n):
        rep = np.minimum(rep, group.permutations(block).min(axis=0))
    mover = np.full(n, -1, dtype=np.intp)
    for block in _blocks(elems, n):
        hit = group.permutations(block)[:, rep] == np.arange(n)[None, :]
        first = np.argmax(hit, axis=0)
        new = (mover < 0) & hit[first, np.arange(n)]
        mover[new] = block[first[new]]
    return rep, mover


def _slot_tree(design: DesignGraph, j: int) -> DesignNode | None:
    return design.subtree((j,)) if (j,) in design else None


def _merge(rep: DesignNode | None, own: DesignNode | None, M: np.ndarray) -> DesignNode | None:
    """The representative's subtree moved by ``M``, keeping ``own``'s attributes where ``own`` has the node
    (iteratively: any depth)."""
    if rep is None:
        return None
    order, stack = [], [(rep, own)]
    while stack:
        r, o = stack.pop()
        order.append((r, o))
        if o is not None:
            stack.extend((c, o.children[i] if i < len(o.children) else None) for i, c in enumerate(r.children))
    built: dict[int, DesignNode] = {}
    for r, o in reversed(order):
        built[id(r)] = r.moved(M) if o is None else DesignNode(
            o.scalars, o.vectors, tuple(built.pop(id(c)) for c in r.children))  # type: ignore[arg-type]
    return built[id(rep)]
