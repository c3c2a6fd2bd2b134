"""Dih_n algebra, representations and subgroups (Core I)."""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
from symdesign import testing
from symdesign.testing import strategies as sst


# ------------------------------------------------------------------------------------ group axioms
@given(sst.groups(max_n=12))
def test_group_axioms(G):
    testing.assert_group_axioms(G)


@given(st.data())
def test_associativity_large_n(data):
    G = sd.Dihedral(data.draw(st.integers(1, 500)), data.draw(st.sampled_from(["plus", "cross"])))
    a, b, c = (data.draw(sst.elements(G)) for _ in range(3))
    assert (a @ b) @ c == a @ (b @ c)
    assert a @ ~a == G.identity == ~a @ a
    assert a @ G.identity == a


@given(sst.groups(max_n=16))
def test_representations_are_homomorphisms(G):
    testing.assert_representations(G)


@given(sst.groups(max_n=16))
def test_equivariance_of_slots(G):
    testing.assert_equivariant_slots(G)


def test_generators_closure_reaches_group_order():
    for n in range(1, 25):
        G = sd.Dihedral(n)
        assert len(testing.closure([G.rotation(1), G.reflection(0)], G)) == len(G) == 2 * n


def test_element_api():
    G = sd.Dihedral(4)
    r, p = G.rotation(1), G.reflection(0)
    assert (r.k, r.s, p.k, p.s) == (1, 0, 0, 1)
    assert repr(r) == "rho^1" and repr(p) == "pi_0" and repr(G.identity) == "e"
    assert r @ p == G.reflection(1)  # rho pi = pi_1
    assert p @ r == G.reflection(3)  # pi rho = rho^-1 pi
    assert ~r == G.rotation(3) and ~p == p
    assert r.order == 4 and p.order == 2 and G.rotation(2).order == 2 and G.identity.order == 1
    assert len(G) == 8 and len(set(G.elements)) == 8
    assert hash(sd.Dihedral(4).rotation(1)) == hash(r) and sd.Dihedral(4) is G
    assert r.permutation == (1, 2, 3, 0)
    assert r.matrix.shape == (2, 2) and not r.matrix.flags.writeable
    with pytest.raises(AttributeError):
        r.k = 2


def test_product_formula_matches_spec():
    n = 7
    G = sd.Dihedral(n)
    for a in G.elements:
        for b in G.elements:
            c = a @ b
            assert c.k == (a.k + (-1) ** a.s * b.k) % n and c.s == a.s ^ b.s


def test_cross_layout_permutation():
    G = sd.Dihedral(4, layout="cross")
    assert G.reflection(0).permutation == (3, 2, 1, 0)  # sigma(k,1)(j) = k - 1 - j
    np.testing.assert_allclose(G.slot_angles(), np.pi / 4 + np.pi / 2 * np.arange(4))


def test_appendix_matrices_dih4():
    """The appendix's P_g and M_g for Dih_4 (P_{rho_3} is printed as P_{rho_1}: its transpose is tested)."""
    G = sd.Dihedral(4)
    P = {
        "rho1": [[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]],
        "pi0": [[1, 0, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0], [0, 1, 0, 0]],
        "pi1": [[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1], [0, 0, 1, 0]],
        "pi2": [[0, 0, 1, 0], [0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]],
        "pi3": [[0, 0, 0, 1], [0, 0, 1, 0], [0, 1, 0, 0], [1, 0, 0, 0]],
    }
    M = {
        "rho1": [[0, -1], [1, 0]], "rho2": [[-1, 0], [0, -1]], "rho3": [[0, 1], [-1, 0]],
        "pi0": [[1, 0], [0, -1]], "pi1": [[0, 1], [1, 0]], "pi2": [[-1, 0], [0, 1]], "pi3": [[0, -1], [-1, 0]],
    }
    el = {"rho1": G.rotation(1), "rho2": G.rotation(2), "rho3": G.rotation(3)}
    el.update({f"pi{k}": G.reflection(k) for k in range(4)})
    for key, mat in P.items():
        np.testing.assert_array_equal(el[key].permutation_matrix(), mat, err_msg=key)
    np.testing.assert_array_equal(G.rotation(3).permutation_matrix(), np.array(P["rho1"]).T)
    np.testing.assert_array_equal(G.rotation(2).permutation_matrix(),
                                  [[0, 0, 1, 0], [0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0]])
    for key, mat in M.items():
        np.testing.assert_allclose(el[key].matrix, mat, atol=1e-15, err_msg=key)


def test_dihedral_errors():
    for bad in (0, -3):
        with pytest.raises(ValueError, match="n must be"):
            sd.Dihedral(bad)
    for bad in (2.0, "4", True):
        with pytest.raises(TypeError, match="n must be"):
            sd.Dihedral(bad)
    with pytest.raises(ValueError, match="layout"):
        sd.Dihedral(4, layout="diagonal")
    G, H = sd.Dihedral(4), sd.Dihedral(5)
    with pytest.raises(ValueError, match="other belongs to Dihedral\\(5\\)"):
        G.rotation(1) @ H.rotation(1)
    with pytest.raises(ValueError, match="not to Dihedral\\(4\\)"):
        G.index(sd.Dihedral(4, layout="cross").identity)
    with pytest.raises(TypeError, match="other must be a GroupElement"):
        G.rotation(1) @ 3
    with pytest.raises(ValueError, match="s must be 0 or 1"):
        G.element(0, 2)
    with pytest.raises(ValueError, match="dim must be 2 or 3"):
        G.matrices(4)


# -------------------------------------------------------------------------------------- subgroups
def test_subgroup_count_formula():
    for n in range(1, 61):
        expected = sum(1 + w for w in sd.divisors(n))
        assert len(sd.Dihedral(n).subgroups()) == expected, n
        assert len(set(sd.Dihedral(n).subgroups())) == expected


@pytest.mark.parametrize("n", range(1, 17))
def test_subgroups_equal_brute_force(n):
    G = sd.Dihedral(n)
    brute = testing.brute_force_subgroups(G)
    ours = {frozenset(H.elements) for H in G.subgroups()}
    assert ours == brute


@pytest.mark.parametrize("n", range(3, 17))
def test_subgroups_against_sympy(n):
    """sympy's DihedralGroup(n) is an independent oracle: our slot action generates it, and each subgroup's order
    agrees with sympy's order of the permutation group its generators make."""
    from sympy.combinatorics import Permutation, PermutationGroup
    from sympy.combinatorics.named_groups import DihedralGroup

    G = sd.Dihedral(n)
    ours = PermutationGroup([Permutation(list(g.permutation)) for g in G.elements])
    assert ours.equals(DihedralGroup(n))
    for H in G.subgroups():
        gens = [Permutation(list(g.permutation)) for g in H.generators] or [Permutation(list(range(n)))]
        assert PermutationGroup(gens).order() == H.order, H.name


@given(sst.groups(max_n=20))
def test_every_subgroup_closed(G):
    for H in G.subgroups():
        testing.assert_subgroup_closed(H)


def test_dih4_subgroups_from_the_appendix():
    G = sd.Dihedral(4)
    r = {k: G.rotation(k) for k in range(4)}
    p = {k: G.reflection(k) for k in range(4)}
    expected = {
        "H_1": {r[0], r[1], r[2], r[3]},
        "H_2": {r[0], r[2]},
        "H_4": {r[0]},
        "K_0": {r[0], p[0]},
        "K_1": {r[0], p[1]},
        "K_2": {r[0], p[2]},
        "K_3": {r[0], p[3]},
        "H_{1,0}": set(G.elements),
        "H_{2,0}": {r[0], r[2], p[0], p[2]},
        "H_{2,1}": {r[0], r[2], p[1], p[3]},
    }
    assert {H.name for H in G.subgroups()} == set(expected)
    for name, els in expected.items():
        assert set(G.subgroup(name).elements) == els, name


def test_subgroup_names_and_generators():
    G = sd.Dihedral(6)
    assert G.subgroup("H_6") == G.trivial and G.trivial.order == 1 and G.trivial.generators == ()
    assert G.subgroup("H_1").order == 6
    assert G.subgroup("H_{1,0}") == G.whole and G.whole.order == 12
    assert G.subgroup("H_{3,2}").generators == (G.rotation(3), G.reflection(2))
    assert G.subgroup("H_{ 3, 2 }") == G.subgroup("H_3,2") == G.subgroup("H_{3,2}")
    assert G.subgroup("K_5").elements == (G.identity, G.reflection(5))
    assert sd.Dihedral(1).whole.name == "K_0" and len(sd.Dihedral(1).subgroups()) == 2
    assert [H.name for H in sd.Dihedral(2).subgroups()] == ["H_2", "H_1", "K_0", "K_1", "H_{1,0}"]


def test_subgroup_errors():
    G = sd.Dihedral(4)
    for bad in ("H_3", "K_4", "H_{4,0}", "H_{2,2}", "G_1", "H_{3,0}", ""):
        with pytest.raises(ValueError, match="is not a subgroup of Dihedral\\(4\\)"):
            G.subgroup(bad)
    with pytest.raises(TypeError, match="name must be a str"):
        G.subgroup(2)
    with pytest.raises(ValueError, match="d must divide n"):
        G.cyclic(3)
    with pytest.raises(ValueError, match="i must be an int with 0 <= i < d"):
        G.dihedral(2, 2)
    with pytest.raises(ValueError, match="not of Dihedral\\(4\\)"):
        _ = G.trivial <= sd.Dihedral(8).trivial


@given(sst.groups(max_n=24), st.data())
def test_inclusion_closed_form_matches_element_sets(G, data):
    A = data.draw(sst.subgroups(G))
    B = data.draw(sst.subgroups(G))
    assert (A <= B) == set(A.elements).issubset(B.elements)
    assert (A < B) == (set(A.elements) < set(B.elements))
    assert (A >= B) == (B <= A)
    g = data.draw(sst.elements(G))
    assert (g in A) == (g in set(A.elements))


def test_subgroup_generated():
    G = sd.Dihedral(12)
    for H in G.subgroups():
        assert G.subgroup_generated(H.elements) == H
        assert G.subgroup_generated(H.generators) == H
    assert G.subgroup_generated([G.rotation(8), G.rotation(6)]) == G.cyclic(2)


def test_divisors_and_primes():
    assert sd.divisors(1) == (1,) and sd.divisors(360)[-1] == 360 and len(sd.divisors(360)) == 24
    assert sd.prime_factors(5040) == (2, 3, 5, 7)
    assert all(math.prod(sd.divisors(n)) > 0 for n in range(1, 30))
    with pytest.raises(ValueError, match="n must be"):
        sd.divisors(0)


# ---------------------------------------------------------------------------------------- lattice
@pytest.mark.parametrize("n", range(1, 31))
def test_covering_pairs_equal_transitive_reduction(n):
    G = sd.Dihedral(n)
    by_set = {frozenset(H.elements): H for H in G.subgroups()}
    sets = list(testing.brute_force_subgroups(G)) if n <= 16 else list(by_set)
    inclusion = nx.DiGraph()
    inclusion.add_nodes_from(sets)
    inclusion.add_edges_from((a, b) for a in sets for b in sets if a < b)
    reduced = {(by_set[a], by_set[b]) for a, b in nx.transitive_reduction(inclusion).edges}
    L = sd.Lattice.of(G)
    assert set(L.graph.edges) == reduced
    for lo, hi in L.graph.edges:
        assert L.graph.edges[lo, hi]["index"] == hi.order // lo.order
        assert hi.covers(lo)


def test_neighbors_paper_example():
    G = sd.Dihedral(4)
    L = sd.Lattice.of(G)
    assert L.neighbors(G.subgroup("K_0")) == {G.subgroup("H_4"), G.subgroup("K_0"), G.subgroup("H_{2,0}")}
    assert G.trivial in L.neighbors(G.trivial)


@given(sst.groups(max_n=30), st.data())
def test_neighbors_definition(G, data):
    """Neighbor(H) = H plus every G' comparable with H with nothing strictly between (appendix A.6)."""
    H = data.draw(sst.subgroups(G))
    subs = G.subgroups()
    expected = {H}
    for K in subs:
        if K < H and not any(K < X < H for X in subs):
            expected.add(K)
        if H < K and not any(H < X < K for X in subs):
            expected.add(K)
    assert sd.Lattice.of(G).neighbors(H) == expected


def test_lattice_errors():
    with pytest.raises(TypeError, match="H must be a Subgroup"):
        sd.Lattice.of(sd.Dihedral(4)).neighbors("K_0")
    with pytest.raises(ValueError, match="not of Dihedral\\(4\\)"):
        sd.Lattice.of(sd.Dihedral(4)).neighbors(sd.Dihedral(3).trivial)


def test_pickle_round_trips_keep_identity():
    """Groups, elements, subgroups and midpoints travel to worker processes (process pools, Dask) intact."""
    import pickle
    from fractions import Fraction

    G = sd.Dihedral(6, layout="cross")
    H = G.subgroup("H_{3,1}")
    m = sd.Midpoint(G.subgroup("K_1"), H, Fraction(1, 3))
    assert pickle.loads(pickle.dumps(G)) is G
    assert pickle.loads(pickle.dumps(H)) is H
    g = pickle.loads(pickle.dumps(G.reflection(4)))
    assert g == G.reflection(4) and g.group is G and hash(g) == hash(G.reflection(4))
    assert pickle.loads(pickle.dumps(m)) == m
