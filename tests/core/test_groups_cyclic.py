"""symdesign.groups.cyclic, the second group family through the FiniteGroup interface (C_n, rotations only).

The family is one file, src/symdesign/groups/cyclic.py (docs/concepts.md, "Adding a group family"); these tests check
that the lattice, the symmetry space, the maps, detection and point serialisation take it unchanged.
"""

from __future__ import annotations

import json
from fractions import Fraction

import numpy as np
import pytest

import symdesign as sd
from symdesign import testing
from symdesign.groups import Cyclic
from symdesign.testing import strategies as sst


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
