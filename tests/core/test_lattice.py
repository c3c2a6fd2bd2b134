"""The K-midpoint symmetry space and Midpoint points (Core I)."""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
from symdesign.testing import strategies as sst


def test_midpoint():
    G = sd.Dihedral(4)
    m = sd.Midpoint(G.subgroup("H_4"), G.subgroup("K_0"), Fraction(2, 3))
    assert m.beta0 == Fraction(1, 2) and m.beta == Fraction(2, 3)
    assert m == sd.Midpoint(G.trivial, G.subgroup("K_0"), Fraction(2, 3)) and hash(m) == hash(m)
    assert m.paper_name == "1/3 H_4 + 2/3 K_0"
    assert isinstance(m.beta, Fraction) and m.group is G


@given(sst.groups(max_n=20), st.data())
def test_beta_endpoints_and_range(G, data):
    lo, hi = data.draw(sst.covering_pairs(G))
    K = data.draw(st.integers(2, 9))
    t = Fraction(data.draw(st.integers(1, K - 1)), K)
    m = sd.Midpoint(lo, hi, t)
    beta0 = Fraction(lo.order, hi.order)
    assert m.beta == 1 - t * (1 - beta0)
    assert beta0 < m.beta < 1


def test_midpoint_errors():
    G = sd.Dihedral(4)
    with pytest.raises(ValueError, match="covering pair"):
        sd.Midpoint(G.trivial, G.whole, Fraction(1, 2))
    with pytest.raises(ValueError, match="covering pair"):
        sd.Midpoint(G.subgroup("K_0"), G.trivial, Fraction(1, 2))
    with pytest.raises(TypeError, match="t must be a fractions.Fraction"):
        sd.Midpoint(G.trivial, G.subgroup("K_0"), 0.5)
    for bad in (Fraction(0), Fraction(1), Fraction(4, 3)):
        with pytest.raises(ValueError, match="t must lie strictly between 0 and 1"):
            sd.Midpoint(G.trivial, G.subgroup("K_0"), bad)
    with pytest.raises(TypeError, match="lower must be a Subgroup"):
        sd.Midpoint("H_4", G.subgroup("K_0"), Fraction(1, 2))
    with pytest.raises(ValueError, match="one group"):
        sd.Midpoint(sd.Dihedral(2).trivial, G.subgroup("K_0"), Fraction(1, 2))


def test_space_paper_example_K3():
    G = sd.Dihedral(4)
    S = sd.SymmetrySpace(G, K=3)
    K0, H4, H20 = G.subgroup("K_0"), G.subgroup("H_4"), G.subgroup("H_{2,0}")
    assert S.neighbors(K0) == {K0, sd.Midpoint(H4, K0, Fraction(2, 3)), sd.Midpoint(K0, H20, Fraction(1, 3))}


def test_space_K1_is_the_lattice():
    G = sd.Dihedral(6)
    S = sd.SymmetrySpace(G, K=1)
    assert set(S.points) == set(G.subgroups())
    for H in G.subgroups():
        assert S.neighbors(H) == sd.Lattice.of(G).neighbors(H)


@given(sst.groups(max_n=24), st.integers(1, 6), st.data())
def test_space_structure(G, K, data):
    S = sd.SymmetrySpace(G, K)
    edges = sd.Lattice.of(G).edges
    assert len(S.points) == len(G.subgroups()) + (K - 1) * len(edges)
    assert S.graph.number_of_edges() == K * len(edges)
    p = data.draw(st.sampled_from(S.points))
    nb = S.neighbors(p)
    assert p in nb
    assert nb == {p, *S.graph.predecessors(p), *S.graph.successors(p)}
    for q in nb:  # symmetric relation
        assert p in S.neighbors(q)
    if isinstance(p, sd.Midpoint):
        assert len(nb) == 3


def test_point_names_round_trip():
    S = sd.SymmetrySpace(sd.Dihedral(6), K=3)
    for p in S.points:
        assert S.point(p.name) == p


def test_renderings():
    S = sd.SymmetrySpace(sd.Dihedral(4), K=3)
    text = S.to_text()
    assert "15 covering pairs" in text and "t=1/3 (beta=5/6)" in text
    dot = S.to_dot()
    assert dot.startswith("digraph") and dot.count("->") == 45 and "H_{2,0}" in dot


def test_space_errors():
    G = sd.Dihedral(4)
    with pytest.raises(ValueError, match="K must be an int >= 1"):
        sd.SymmetrySpace(G, K=0)
    with pytest.raises(TypeError, match="K must be an int"):
        sd.SymmetrySpace(G, K=1.5)
    with pytest.raises(TypeError, match="group must be a Dihedral"):
        sd.SymmetrySpace(4)
    S = sd.SymmetrySpace(G, K=3)
    with pytest.raises(ValueError, match="not a multiple of 1/K"):
        S.neighbors(sd.Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 2)))
    with pytest.raises(ValueError, match="lives in Dihedral\\(2\\)"):
        S.neighbors(sd.Dihedral(2).trivial)
    with pytest.raises(TypeError, match="point must be a Subgroup or a Midpoint"):
        S.neighbors("K_0")
    with pytest.raises(ValueError, match="is not a subgroup"):
        S.point("K_9")
    with pytest.raises(ValueError, match="covering pair"):
        S.point("H_4->H_{1,0}@1/3")
