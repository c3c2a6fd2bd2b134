"""A second group family through the FiniteGroup interface: the cyclic groups C_n, rotations only.

This file is the whole of the family (the "one file to write" of docs/concepts.md, "Adding a group family"); the
tests check that the lattice, the symmetry space, the maps, detection and point serialisation take it unchanged.
"""

from __future__ import annotations

import json
import math
from fractions import Fraction
from functools import cached_property

import numpy as np
import pytest

import symdesign as sd
from symdesign import testing
from symdesign.testing import strategies as sst


class Rot:
    """The subgroup ``<r^d>`` of ``C_n`` for a divisor ``d`` of ``n``, named ``"R_d"``."""

    def __init__(self, group: Cyclic, d: int) -> None:
        self.group, self.d = group, d

    @property
    def name(self) -> str:
        return f"R_{self.d}"

    @property
    def order(self) -> int:
        return self.group.n // self.d

    @cached_property
    def element_indices(self) -> np.ndarray:
        return np.arange(0, self.group.n, self.d)

    @property
    def elements(self) -> tuple[int, ...]:
        return tuple(int(k) for k in self.element_indices)

    def __le__(self, other: Rot) -> bool:
        return self.d % other.d == 0

    def __lt__(self, other: Rot) -> bool:
        return self <= other and self != other

    def covers(self, other: Rot) -> bool:
        ratio = other.d // self.d if other.d % self.d == 0 else 0
        return ratio > 1 and all(ratio % q for q in range(2, math.isqrt(ratio) + 1))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Rot) and other.group is self.group and other.d == self.d

    def __hash__(self) -> int:
        return hash(("cyclic", self.group.n, self.d))

    def __repr__(self) -> str:
        return self.name


class Cyclic:
    """``C_n``: element ``k`` rotates by ``2 pi k / n`` and moves slot ``j`` to ``j + k``."""

    _cache: dict[int, Cyclic] = {}

    def __new__(cls, n: int) -> Cyclic:
        if n not in cls._cache:
            self = super().__new__(cls)
            self.n = n
            cls._cache[n] = self
        return cls._cache[n]

    name = property(lambda self: f"C_{self.n}")
    key = property(lambda self: {"family": "cyclic", "n": self.n})
    elements = property(lambda self: tuple(range(self.n)))
    identity = 0

    def __len__(self) -> int:
        return self.n

    def matrices(self, dim: int = 2) -> np.ndarray:
        a = 2 * np.pi * np.arange(self.n) / self.n
        M = np.zeros((self.n, dim, dim))
        M[:, 0, 0], M[:, 0, 1], M[:, 1, 0], M[:, 1, 1] = np.cos(a), -np.sin(a), np.sin(a), np.cos(a)
        if dim == 3:
            M[:, 2, 2] = 1.0
        return M

    def permutations(self, indices: object = None) -> np.ndarray:
        k = np.arange(self.n) if indices is None else np.asarray(indices)
        return (k[:, None] + np.arange(self.n)[None, :]) % self.n

    def subgroups(self) -> tuple[Rot, ...]:
        return tuple(Rot(self, d) for d in reversed(sd.divisors(self.n)))  # by increasing order

    def subgroup(self, name: str) -> Rot:
        for H in self.subgroups():
            if H.name == name:
                return H
        raise ValueError(f"name {name!r} is not a subgroup of {self.name}")

    trivial = property(lambda self: Rot(self, self.n))
    whole = property(lambda self: Rot(self, 1))

    def covering_pairs(self) -> list[tuple[Rot, Rot]]:
        return [(H, Rot(self, H.d // p)) for H in self.subgroups() for p in sd.prime_factors(H.d)]


sd.register_group_family("cyclic", Cyclic)


def test_cyclic_satisfies_the_interface():
    G = Cyclic(6)
    assert isinstance(G, sd.FiniteGroup) and isinstance(G.whole, sd.FiniteSubgroup)
    assert sd.group_from_key(json.loads(json.dumps(G.key))) is G


def test_lattice_and_space():
    G = Cyclic(12)
    L = sd.Lattice.of(G)
    assert L is sd.Lattice.of(G)
    assert {H.name for H in L.upper_covers(G.trivial)} == {"R_6", "R_4"}
    assert {H.name for H in L.neighbors(G.subgroup("R_2"))} == {"R_2", "R_4", "R_6", "R_1"}
    S = sd.SymmetrySpace(G, K=2)
    assert len(S.points) == 6 + len(L.edges)
    m = S.point("R_4->R_2@1/2")
    assert m == sd.Midpoint(G.subgroup("R_4"), G.subgroup("R_2"), Fraction(1, 2)) and m.beta == Fraction(3, 4)
    assert sd.point_from_dict(json.loads(json.dumps(sd.point_to_dict(m)))) == m


def test_maps_detection_and_equivariance():
    G = Cyclic(4)
    D = sd.DesignGraph(4, scalar_dim=1, vector_dim=3)
    D.add_child((0,)), D.add_child((1,)), D.add_child((2,)), D.add_child((3,))
    z = np.random.default_rng(0).normal(size=(len(D), 3))
    for H in G.subgroups():
        out = sd.project_vectors(D, H, z)
        assert sd.is_symmetric(D, H, vectors=out, scalars=np.zeros((len(D), 1)))
        np.testing.assert_allclose(sd.project_vectors(D, H, out), out, atol=1e-12)
        testing.assert_equivariant(lambda v, s, H=H: (sd.project_vectors(D, H, v), None), D, H)
    E = sd.symmetrize(D, G.subgroup("R_2"), scalar_mode="mean")
    assert sd.stabilizer(E, group=G) >= G.subgroup("R_2")
    assert sd.symmetric_elements(sd.DesignGraph(4), group=G) == (0, 1, 2, 3)
    m = sd.Midpoint(G.trivial, G.subgroup("R_2"), Fraction(1, 3))
    testing.assert_g_symmetric(D, m, vectors=sd.project_vectors(D, m, z), scalars=np.zeros((len(D), 1)))


def test_dihedral_and_cyclic_agree_on_rotations():
    G, C = sd.Dihedral(6), Cyclic(6)
    D = sst.designs(n=6, drop_slots=False).example()
    D = sd.symmetrize(D, G.cyclic(1))
    z = np.random.default_rng(1).normal(size=(len(D), D.vector_dim))
    for d in sd.divisors(6):
        np.testing.assert_allclose(sd.project_vectors(D, C.subgroup(f"R_{d}"), z),
                                   sd.project_vectors(D, G.cyclic(d), z), atol=1e-12)


def test_detect_rejects_group_and_layout_together():
    with pytest.raises(ValueError, match="layout must be left at its default"):
        sd.stabilizer(sd.DesignGraph(4), layout="cross", group=Cyclic(4))
    with pytest.raises(TypeError, match="group must be a Dihedral"):
        sd.stabilizer(sd.DesignGraph(4), group="C_4")
