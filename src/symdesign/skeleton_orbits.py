"""The orbits of a subgroup on a design's skeleton: the index arrays every symmetry map is built from.

:func:`orbits` (cached per skeleton and subgroup) gives an :class:`Orbits`: each node's images under the subgroup,
its orbit representative, and the per-node matrices ``B`` and ``C`` of ``Pi_G`` (:mod:`symdesign.maps`). A skeleton
that the subgroup does not close raises :class:`SkeletonClosureError`.

Examples
--------
>>> import symdesign as sd
>>> orbits(sd.DesignGraph(4), sd.Dihedral(4).subgroup("K_0")).sizes
array([1, 2, 1])
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from .design import Address, DesignGraph
from .groups import FiniteSubgroup, is_subgroup

__all__ = ["Orbits", "SkeletonClosureError", "check_design", "frozen", "image_table", "orbits", "orbits_cached",
           "orbits_of_skeleton"]


class SkeletonClosureError(ValueError):
    """The skeleton is not closed under the group a map needs (the upper group of a midpoint included)."""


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


def frozen(a: np.ndarray) -> np.ndarray:
    """A read-only C-contiguous view or copy of ``a``.

    Examples
    --------
    >>> frozen(np.arange(3)).flags.writeable
    False
    """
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
        subgroup, frozen(images), frozen(rep), frozen(orbit_id.reshape(-1)), frozen(reps), frozen(sizes),
        frozen(B), frozen(C),
    )


orbits_cached = lru_cache(maxsize=4096)(orbits_of_skeleton)


def check_design(design: object, group: Any, name: str = "design") -> DesignGraph:
    """``design`` if it is a :class:`~symdesign.design.DesignGraph` with ``group.n`` root slots.

    Examples
    --------
    >>> import symdesign as sd
    >>> check_design(sd.DesignGraph(3), sd.Dihedral(4))
    Traceback (most recent call last):
    ...
    ValueError: design has n = 3 root slots but the point lives in Dih_4
    """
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
    check_design(design, subgroup.group)
    return orbits_cached(design.skeleton_key, subgroup)
