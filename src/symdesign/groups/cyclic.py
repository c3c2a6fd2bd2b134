"""The cyclic family ``C_n`` (rotations only): the example of a group family written against the interface alone.

This file is the whole of the family (``docs/concepts.md``, "Adding a group family"): a group class and a subgroup
class satisfying :class:`~symdesign.groups.FiniteGroup` and :class:`~symdesign.groups.FiniteSubgroup`, and one
:func:`~symdesign.groups.register_group_family` call. The lattice, the symmetry space, the maps, detection and
point serialisation take it unchanged (``tests/core/test_groups_cyclic.py``).

Element ``k`` of ``C_n`` rotates by ``2 pi k / n`` and moves root slot ``j`` to ``j + k mod n``; its subgroups are
``<r^d>`` for the divisors ``d`` of ``n``, named ``"R_d"`` (``R_n`` is the trivial group, ``R_1`` the whole group).

Examples
--------
>>> import symdesign as sd
>>> G = Cyclic(6)
>>> [H.name for H in G.subgroups()], sd.group_from_key(G.key) is G
(['R_6', 'R_3', 'R_2', 'R_1'], True)
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Any, ClassVar

import numpy as np

from .number_theory import check_n, divisors, prime_factors
from .protocols import register_group_family, register_subgroup_type

__all__ = ["Cyclic", "CyclicSubgroup"]


class CyclicSubgroup:
    """The subgroup ``<r^d>`` of ``C_n`` for a divisor ``d`` of ``n``, named ``"R_d"``; ``<=`` is inclusion.

    Parameters
    ----------
    group : Cyclic
        The group.
    d : int
        A divisor of ``group.n``: the subgroup's generator is ``r^d``.

    Examples
    --------
    >>> G = Cyclic(6)
    >>> H = G.subgroup("R_2")
    >>> H.order, H.elements, G.trivial <= H, H.covers(G.trivial)
    (3, (0, 2, 4), True, True)
    """

    def __init__(self, group: Cyclic, d: int) -> None:
        self.group, self.d = group, d

    @property
    def name(self) -> str:
        """``"R_d"``.

        Examples
        --------
        >>> Cyclic(4).whole.name
        'R_1'
        """
        return f"R_{self.d}"

    @property
    def order(self) -> int:
        """The number of elements, ``n / d``.

        Examples
        --------
        >>> Cyclic(4).subgroup("R_2").order
        2
        """
        return self.group.n // self.d

    @cached_property
    def element_indices(self) -> np.ndarray:
        """The positions of the elements in ``group.elements``: ``0, d, 2d, ...``.

        Examples
        --------
        >>> Cyclic(6).subgroup("R_3").element_indices
        array([0, 3])
        """
        return np.arange(0, self.group.n, self.d)

    @property
    def elements(self) -> tuple[int, ...]:
        """The elements (rotation indices), the identity ``0`` first.

        Examples
        --------
        >>> Cyclic(6).subgroup("R_3").elements
        (0, 3)
        """
        return tuple(int(k) for k in self.element_indices)

    def __le__(self, other: CyclicSubgroup) -> bool:
        return self.d % other.d == 0

    def __lt__(self, other: CyclicSubgroup) -> bool:
        return self <= other and self != other

    def covers(self, other: CyclicSubgroup) -> bool:
        """Whether ``other < self`` with nothing between: ``other.d / self.d`` is a prime.

        Examples
        --------
        >>> G = Cyclic(12)
        >>> G.subgroup("R_6").covers(G.trivial), G.subgroup("R_3").covers(G.trivial)
        (True, False)
        """
        ratio = other.d // self.d if other.d % self.d == 0 else 0
        return ratio > 1 and all(ratio % q for q in range(2, math.isqrt(ratio) + 1))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, CyclicSubgroup) and other.group is self.group and other.d == self.d

    def __hash__(self) -> int:
        return hash(("cyclic", self.group.n, self.d))

    def __repr__(self) -> str:
        return self.name


class Cyclic:
    """``C_n``: element ``k`` rotates by ``2 pi k / n`` and moves slot ``j`` to ``j + k``; memoised per ``n``.

    Parameters
    ----------
    n : int
        The number of root slots, in ``[1, MAX_N]``.

    Examples
    --------
    >>> G = Cyclic(4)
    >>> G is Cyclic(4), G.name, len(G), G.key
    (True, 'C_4', 4, {'family': 'cyclic', 'n': 4})
    >>> G.permutations([1])
    array([[1, 2, 3, 0]])
    """

    _cache: ClassVar[dict[int, Cyclic]] = {}
    n: int

    def __new__(cls, n: int) -> Cyclic:
        n = check_n(n)
        if n not in cls._cache:
            self = super().__new__(cls)
            self.n = n
            cls._cache[n] = self
        return cls._cache[n]

    def __repr__(self) -> str:
        return f"Cyclic({self.n})"

    @property
    def name(self) -> str:
        """``"C_n"``.

        Examples
        --------
        >>> Cyclic(3).name
        'C_3'
        """
        return f"C_{self.n}"

    @property
    def key(self) -> dict[str, Any]:
        """``{"family": "cyclic", "n": n}``, which :func:`~symdesign.groups.group_from_key` turns back into the group.

        Examples
        --------
        >>> Cyclic(3).key
        {'family': 'cyclic', 'n': 3}
        """
        return {"family": "cyclic", "n": self.n}

    @property
    def elements(self) -> tuple[int, ...]:
        """The rotation indices ``0, ..., n - 1`` (the identity first).

        Examples
        --------
        >>> Cyclic(3).elements
        (0, 1, 2)
        """
        return tuple(range(self.n))

    identity = 0

    def __len__(self) -> int:
        return self.n

    def matrices(self, dim: int = 2) -> np.ndarray:
        """``M(k) = R(2 pi k / n)`` for every element, shape ``(n, dim, dim)``; ``dim = 3`` is ``blockdiag(M, 1)``.

        Examples
        --------
        >>> Cyclic(4).matrices()[1].round(12) + 0.0
        array([[ 0., -1.],
               [ 1.,  0.]])
        """
        if dim not in (2, 3):
            raise ValueError(f"dim must be 2 or 3, got {dim!r}")
        a = 2 * np.pi * np.arange(self.n) / self.n
        M = np.zeros((self.n, dim, dim))
        M[:, 0, 0], M[:, 0, 1], M[:, 1, 0], M[:, 1, 1] = np.cos(a), -np.sin(a), np.sin(a), np.cos(a)
        if dim == 3:
            M[:, 2, 2] = 1.0
        return M

    def permutations(self, indices: object = None) -> np.ndarray:
        """``sigma_k(j) = j + k mod n`` for the elements at ``indices`` (default all), shape ``(len(indices), n)``.

        Examples
        --------
        >>> Cyclic(3).permutations()
        array([[0, 1, 2],
               [1, 2, 0],
               [2, 0, 1]])
        """
        k = np.arange(self.n) if indices is None else np.asarray(indices)
        return (k[:, None] + np.arange(self.n)[None, :]) % self.n

    def subgroups(self) -> tuple[CyclicSubgroup, ...]:
        """Every subgroup, by increasing order.

        Examples
        --------
        >>> Cyclic(4).subgroups()
        (R_4, R_2, R_1)
        """
        return tuple(CyclicSubgroup(self, d) for d in reversed(divisors(self.n)))

    def subgroup(self, name: str) -> CyclicSubgroup:
        """The subgroup called ``name`` (``"R_d"``).

        Examples
        --------
        >>> Cyclic(4).subgroup("R_2")
        R_2
        >>> Cyclic(4).subgroup("R_3")
        Traceback (most recent call last):
        ...
        ValueError: name 'R_3' is not a subgroup of C_4
        """
        for H in self.subgroups():
            if H.name == name:
                return H
        raise ValueError(f"name {name!r} is not a subgroup of {self.name}")

    @property
    def trivial(self) -> CyclicSubgroup:
        """``{e} = R_n``.

        Examples
        --------
        >>> Cyclic(5).trivial
        R_5
        """
        return CyclicSubgroup(self, self.n)

    @property
    def whole(self) -> CyclicSubgroup:
        """``C_n = R_1``.

        Examples
        --------
        >>> Cyclic(5).whole
        R_1
        """
        return CyclicSubgroup(self, 1)

    def covering_pairs(self) -> list[tuple[CyclicSubgroup, CyclicSubgroup]]:
        """Every covering pair ``(R_d, R_{d/p})`` for a prime ``p`` dividing ``d``.

        Examples
        --------
        >>> Cyclic(4).covering_pairs()
        [(R_4, R_2), (R_2, R_1)]
        """
        return [(H, CyclicSubgroup(self, H.d // p)) for H in self.subgroups() for p in prime_factors(H.d)]


register_group_family("cyclic", Cyclic)
register_subgroup_type(CyclicSubgroup)
