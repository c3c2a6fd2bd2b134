"""Symmetry detection, symmetrize, and Theorem 2 (Core II)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
from symdesign import testing
from symdesign.testing import strategies as sst


@given(sst.groups(max_n=8), st.data())
def test_stabilizer_of_symmetrized_design(G, data):
    H = data.draw(sst.subgroups(G))
    D = data.draw(sst.designs(n=G.n))
    E = sd.symmetrize(D, H)
    testing.assert_g_symmetric(E, H)
    stab = sd.stabilizer(E, layout=G.layout, atol=1e-9)
    assert H <= stab
    # generic attributes (random Gaussians, projected) have no symmetry beyond H, unless the skeleton
    # is empty (then nothing can tell the elements apart)
    if len(E):
        assert stab == H


@given(sst.groups(max_n=8), st.data())
def test_symmetrize_fixes_symmetric_designs(G, data):
    H = data.draw(sst.subgroups(G))
    D = data.draw(sst.symmetric_designs(H))
    E = sd.symmetrize(D, H)
    assert E.nodes == D.nodes
    testing.assert_allclose(E.vectors, D.vectors)
    testing.assert_allclose(E.scalars, D.scalars)
    assert sd.is_symmetric(D, H, atol=1e-9)
    assert H <= sd.stabilizer(D, layout=G.layout, atol=1e-9)


@given(sst.groups(max_n=8), st.data())
def test_symmetrize_at_midpoint(G, data):
    lo, hi = data.draw(sst.covering_pairs(G))
    m = sd.Midpoint(lo, hi, Fraction(1, 3))
    D = data.draw(sst.designs(n=G.n))
    E = sd.symmetrize(D, m, scalar_mode=data.draw(st.sampled_from(["representative", "mean"])))
    testing.assert_g_symmetric(E, lo)
    assert len(sd.orbits(E, hi).rep) == len(E)  # skeleton closed under the upper group


def test_stabilizer_examples():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, vector_dim=2)
    assert sd.stabilizer(D) == G.whole
    D.set_attributes(vectors=G.slot_vectors())  # limbs pointing outwards: all of Dih_4
    assert sd.stabilizer(D) == G.whole
    D.set_node((1,), vectors=[0.0, 2.0])  # a longer limb on +y: the mirror across the y-axis remains
    assert sd.stabilizer(D) == G.subgroup("K_2")
    D.add_child((3,))  # slot 3 is on the mirror axis: still K_2
    assert sd.stabilizer(D) == G.subgroup("K_2")
    D.add_child((0,))  # slot 0 is not: nothing but the identity is left
    assert sd.stabilizer(D) == G.trivial
    assert sd.symmetric_elements(D) == (G.identity,)
    assert not sd.is_symmetric(D, G.subgroup("K_2"))


def test_stabilizer_tolerance():
    G = sd.Dihedral(4)
    D = sd.symmetrize(sd.DesignGraph(4, scalar_dim=1, vector_dim=2), G.whole)
    D.set_attributes(vectors=G.slot_vectors() * (1 + 1e-7 * np.arange(4))[:, None])
    assert sd.stabilizer(D, atol=1e-9) != G.whole
    assert sd.stabilizer(D, atol=1e-5) == G.whole


def test_detect_errors():
    D = sd.DesignGraph(4)
    with pytest.raises(ValueError, match="vectors must have shape \\(4, width\\)"):
        sd.stabilizer(D, vectors=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="vectors holds NaN"):
        sd.stabilizer(D, vectors=np.full((4, 2), np.nan))
    with pytest.raises(ValueError, match="design has n = 4 root slots but the group is Dih_3"):
        sd.is_symmetric(D, sd.Dihedral(3).whole)
    with pytest.raises(ValueError, match="atol must be"):
        sd.stabilizer(D, atol=-1.0)
    with pytest.raises(TypeError, match="design must be a DesignGraph"):
        sd.symmetrize("D", sd.Dihedral(4).whole)
    with pytest.raises(ValueError, match="layout"):
        sd.stabilizer(D, layout="diag")


# ------------------------------------------------------------------------------------------ Theorem 2
def _building_actions(current: sd.DesignGraph, target: sd.DesignGraph) -> np.ndarray:
    """One skeleton step towards ``target`` (grown by AddJoint from the root slots; absent slots deleted)."""
    a = np.zeros(len(current), dtype=np.int64)
    for i, addr in enumerate(current.nodes):
        if addr not in target:
            a[i] = sd.SkeletonAction.DEL_JOINT
        elif len(current.children(addr)) < len(target.children(addr)):
            a[i] = sd.SkeletonAction.ADD_JOINT
    return a


@given(sst.groups(max_n=8), st.data())
def test_theorem2_maps_output_is_symmetric(G, data):
    """Whatever the policy samples, the mapped actions build a G-symmetric design."""
    H = data.draw(sst.subgroups(G))
    rng = np.random.default_rng(data.draw(st.integers(0, 2**31)))
    D = sd.DesignGraph(G.n, scalar_dim=2, vector_dim=3)
    for _ in range(4):
        a = sd.symmetrize_skeleton(D, H, rng.integers(0, 3, size=len(D)))
        D = sd.apply_skeleton_actions(D, a, max_depth=4, max_children=2, delete_root_slots=True)
        testing.assert_g_symmetric(D, H)
    D.set_attributes(
        scalars=sd.symmetrize_scalars(D, H, rng.normal(size=(len(D), 2))),
        vectors=sd.project_vectors(D, H, rng.normal(size=(len(D), 3))),
    )
    testing.assert_g_symmetric(D, H)


@given(sst.groups(max_n=8), st.data())
def test_theorem2_symmetric_designs_pass_through(G, data):
    """The actions that build any G-symmetric design pass through the maps unchanged (completeness)."""
    H = data.draw(sst.subgroups(G))
    target = data.draw(sst.symmetric_designs(H, max_depth=3, max_children=3))
    D = sd.DesignGraph(G.n, target.scalar_dim, target.vector_dim)
    for _ in range(10):
        a = _building_actions(D, target)
        np.testing.assert_array_equal(sd.symmetrize_skeleton(D, H, a), a)
        D = sd.apply_skeleton_actions(D, a, delete_root_slots=True)
    assert D.nodes == target.nodes
    np.testing.assert_array_equal(sd.symmetrize_scalars(D, H, target.scalars), target.scalars)
    testing.assert_allclose(sd.project_vectors(D, H, target.vectors), target.vectors)
