"""Hypothesis strategies for groups, elements, subgroups, covering pairs, points and design graphs.

Needs ``hypothesis`` (the ``dev`` extra).

Examples
--------
>>> from hypothesis import given, settings
>>> @settings(max_examples=5)
... @given(groups(max_n=6))
... def check(G):
...     assert len(G) == 2 * G.n
>>> check()
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from hypothesis import strategies as st

from ..design import DesignGraph, DesignNode
from ..groups import Dihedral, GroupElement, Subgroup
from ..lattice import Lattice, Midpoint, Point, SymmetrySpace

__all__ = [
    "covering_pairs",
    "designs",
    "elements",
    "groups",
    "orders",
    "points",
    "subgroups",
    "symmetric_designs",
]


def orders(min_n: int = 1, max_n: int = 12) -> st.SearchStrategy[int]:
    """Group orders ``n`` in ``[min_n, max_n]``.

    Examples
    --------
    >>> orders(1, 4).example() in range(1, 5)
    True
    """
    return st.integers(min_n, max_n)


def groups(
    min_n: int = 1, max_n: int = 12, layouts: tuple[str, ...] = ("plus", "cross")
) -> st.SearchStrategy[Dihedral]:
    """``Dih_n`` for n in range, in either slot layout.

    Examples
    --------
    >>> isinstance(groups(max_n=3).example(), Dihedral)
    True
    """
    return st.builds(Dihedral, orders(min_n, max_n), st.sampled_from(layouts))


def elements(group: Dihedral) -> st.SearchStrategy[GroupElement]:
    """Elements of ``group``.

    Examples
    --------
    >>> elements(Dihedral(3)).example() in Dihedral(3)
    True
    """
    return st.sampled_from(group.elements)


def subgroups(group: Dihedral) -> st.SearchStrategy[Subgroup]:
    """Subgroups of ``group``.

    Examples
    --------
    >>> subgroups(Dihedral(4)).example().group
    Dihedral(4)
    """
    return st.sampled_from(group.subgroups())


def covering_pairs(group: Dihedral) -> st.SearchStrategy[tuple[Subgroup, Subgroup]]:
    """Covering pairs ``(lower, upper)`` of ``group``'s lattice (every Dih_n has at least one).

    Examples
    --------
    >>> lo, hi = covering_pairs(Dihedral(4)).example(); hi.covers(lo)
    True
    """
    return st.sampled_from(Lattice.of(group).edges)


@st.composite
def points(draw: st.DrawFn, group: Dihedral, max_K: int = 5, midpoints_only: bool = False) -> Point:
    """Points of a K-midpoint space of ``group`` for a random K (midpoints only if asked).

    Examples
    --------
    >>> isinstance(points(Dihedral(4), midpoints_only=True).example(), Midpoint)
    True
    """
    K = draw(st.integers(2, max_K))
    S = SymmetrySpace(group, K)
    if midpoints_only:
        lo, hi = draw(covering_pairs(group))
        return Midpoint(lo, hi, Fraction(draw(st.integers(1, K - 1)), K))
    return draw(st.sampled_from(S.points))


def _random_tree(rng: np.random.Generator, depth: int, max_depth: int, max_children: int,
                 scalar_dim: int, vector_dim: int) -> DesignNode:
    scalars, vectors = rng.normal(size=scalar_dim), rng.normal(size=vector_dim)
    children = []
    if depth < max_depth:
        for _ in range(int(rng.integers(0, max_children + 1))):
            children.append(_random_tree(rng, depth + 1, max_depth, max_children, scalar_dim, vector_dim))
    return DesignNode(scalars, vectors, tuple(children))


@st.composite
def designs(draw: st.DrawFn, n: int | st.SearchStrategy[int] = 4, max_depth: int = 3, max_children: int = 2,
            scalar_dim: int = 2, vector_dim: int | None = None, drop_slots: bool = True) -> DesignGraph:
    """Random designs: trees of random shape below each root slot (some slots possibly removed), with generic
    Gaussian attributes (``vector_dim`` None: 2 or 3 at random).

    Examples
    --------
    >>> D = designs(n=3).example(); D.n
    3
    """
    n = draw(n) if isinstance(n, st.SearchStrategy) else n
    vd = draw(st.sampled_from([2, 3])) if vector_dim is None else vector_dim
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    D = DesignGraph(n, scalar_dim, vd)
    for j in range(n):
        drop = drop_slots and rng.random() < 0.15
        D.set_subtree((j,), None if drop else _random_tree(rng, 1, max_depth, max_children, scalar_dim, vd))
    return D


@st.composite
def symmetric_designs(draw: st.DrawFn, H: Subgroup, max_depth: int = 3, max_children: int = 2,
                      scalar_dim: int = 2, vector_dim: int | None = None) -> DesignGraph:
    """Random ``H``-symmetric designs built orbit-wise, independently of the maps: a random subtree per root-slot
    orbit representative, its vectors averaged over the representative's stabilizer, copied to every orbit member
    ``c r`` moved by ``M(c)``.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4); D = symmetric_designs(G.subgroup("K_0")).example()
    >>> sd.is_symmetric(D, G.subgroup("K_0"))
    True
    """
    group = H.group
    vd = draw(st.sampled_from([2, 3])) if vector_dim is None else vector_dim
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    perms = group.permutations(H.element_indices)
    M = group.matrices(vd)[H.element_indices]
    D = DesignGraph(group.n, scalar_dim, vd)
    for r in range(group.n):
        if perms[:, r].min() != r:
            continue  # not a representative slot
        stab = M[perms[:, r] == r]
        tree = None if rng.random() < 0.1 else _random_tree(rng, 1, max_depth, max_children, scalar_dim, vd)
        if tree is not None:
            tree = tree.moved(stab.mean(axis=0))  # fixed by the representative's stabilizer
        for j in sorted(set(perms[:, r].tolist())):
            g = int(np.argmax(perms[:, r] == j))
            D.set_subtree((j,), None if tree is None else tree.moved(M[g]))
    return D
