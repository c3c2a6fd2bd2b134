"""The symmetry maps: Theorems 1 and 3, the paper formula, torch, batches and errors (Core II)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
from symdesign import testing
from symdesign.testing import strategies as sst


@st.composite
def design_and_subgroup(draw, max_n=8, **kw):
    G = draw(sst.groups(max_n=max_n))
    H = draw(sst.subgroups(G))
    D = draw(sst.symmetric_designs(G.whole, **kw))  # closed under everything, attributes replaced below
    return G, H, D


def _rand(shape, seed, dtype=np.float64):
    return np.random.default_rng(seed).normal(size=shape).astype(dtype)


def at_least(atol, dtype):
    """A test's own absolute tolerance, or the dtype's (``testing.float_tolerance``) where that is looser: float64
    runs keep the test's tolerance, float32 runs get float32's."""
    return max(atol, testing.float_tolerance(dtype)[1])


# ------------------------------------------------------------------------------------------ Theorem 1
@given(design_and_subgroup(), st.integers(0, 2**31), st.sampled_from([2, 3]))
def test_theorem1_projection(dtype, args, seed, width):
    G, H, D = args
    z = _rand((len(D), width), seed, dtype)
    out = sd.project_vectors(D, H, z)
    assert out.dtype == dtype
    testing.assert_g_symmetric(D, H, vectors=out, scalars=np.zeros((len(D), 0)), dtype=dtype)
    for g in H.generators:  # the generators suffice, and they agree with the full check above
        assert sd.is_symmetric(D, G.subgroup_generated([g]), vectors=out, atol=at_least(1e-9, dtype))
    testing.assert_allclose(sd.project_vectors(D, H, out), out)  # idempotent
    y = _rand((len(D), width), seed + 1, dtype)
    rtol, atol = testing.float_tolerance(dtype)  # a sum of products: ten times the dtype's tolerance, at least
    assert np.isclose(np.sum(sd.project_vectors(D, H, y) * z), np.sum(y * out),  # self-adjoint
                      rtol=max(1e-5, 10 * rtol), atol=max(1e-8, 10 * atol))
    testing.assert_allclose(out, testing.reference_project(D, H, z), dtype=dtype)  # the paper's formula, literally


@given(sst.groups(max_n=8), st.data())
def test_theorem1_fixes_symmetric_inputs(dtype, G, data):
    H = data.draw(sst.subgroups(G))
    D = data.draw(sst.symmetric_designs(H))
    z, s = D.vectors.astype(dtype), D.scalars.astype(dtype)
    testing.assert_allclose(sd.project_vectors(D, H, z), z)
    testing.assert_allclose(sd.symmetrize_scalars(D, H, s), s)
    testing.assert_allclose(sd.symmetrize_scalars(D, H, s, mode="mean"), s)


def test_appendix_worked_example():
    """Pi_{K_0} on four root slots: exactly the printed matrix."""
    G = sd.Dihedral(4)
    x, y = np.array([1.0, 2.0, 3.0, 4.0]), np.array([10.0, 20.0, 30.0, 40.0])
    out = sd.project_vectors(sd.DesignGraph(4, vector_dim=2), G.subgroup("K_0"), np.stack([x, y], -1)).T
    printed = np.array([
        [x[0], (x[1] + x[3]) / 2, x[2], (x[1] + x[3]) / 2],
        [0, (y[1] - y[3]) / 2, 0, (y[3] - y[1]) / 2],
    ])
    np.testing.assert_array_equal(out, printed)


# ------------------------------------------------------------------------------------------ Theorem 3
@st.composite
def midpoint_case(draw, max_n=8):
    G = draw(sst.groups(max_n=max_n))
    lo, hi = draw(sst.covering_pairs(G))
    K = draw(st.integers(2, 6))
    m = sd.Midpoint(lo, hi, Fraction(draw(st.integers(1, K - 1)), K))
    D = draw(sst.symmetric_designs(hi))
    return G, m, D


@given(midpoint_case(), st.integers(0, 2**31))
def test_theorem3_midpoint(dtype, case, seed):
    G, m, D = case
    lo, hi = m.lower, m.upper
    z = _rand(D.vectors.shape, seed, dtype)
    out = sd.project_vectors(D, m, z)
    assert out.dtype == dtype
    testing.assert_g_symmetric(D, lo, vectors=out, scalars=np.zeros((len(D), 0)), dtype=dtype)
    testing.assert_allclose(out, testing.reference_midpoint(D, m, z), dtype=dtype)  # eq. 4 with the coset sum
    # it returns z when z is G'-symmetric
    testing.assert_allclose(sd.project_vectors(D, m, D.vectors.astype(dtype)), D.vectors, dtype=dtype)
    # the straight line between the endpoints
    p_lo, p_hi = sd.project_vectors(D, lo, z), sd.project_vectors(D, hi, z)
    testing.assert_allclose(out, (1 - float(m.t)) * p_lo + float(m.t) * p_hi, dtype=dtype)
    # beta = beta0 gives Pi_{G'}, beta = 1 gives Pi_G; Pi_{G'} = beta0 Pi_G + (1 - beta0) Pi_{G' \ G}
    rest = [g for g in hi.elements if g not in lo]
    c = z.T
    pi_rest = sum(g.matrix_nd(c.shape[0]) @ c @ testing.dense_permutation(D, ~g) for g in rest).T / len(rest)
    beta0 = lo.order / hi.order
    testing.assert_allclose(p_hi, beta0 * p_lo + (1 - beta0) * pi_rest, dtype=dtype)
    testing.assert_allclose(p_lo, 1.0 * p_lo + 0.0 * pi_rest, dtype=dtype)


def test_midpoint_needs_upper_closure():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4)
    D.add_child((0,))
    D.add_child((2,))  # closed under H_{2,0} but not under H_{1,0}
    lo, hi = G.subgroup("H_{2,0}"), G.whole
    sd.project_vectors(D, lo, np.zeros((len(D), 3)))
    with pytest.raises(sd.SkeletonClosureError, match="not closed under H_\\{1,0\\}"):
        sd.project_vectors(D, sd.Midpoint(lo, hi, Fraction(1, 3)), np.zeros((len(D), 3)))
    with pytest.raises(sd.SkeletonClosureError):
        sd.symmetrize_skeleton(D, sd.Midpoint(lo, hi, Fraction(1, 3)), np.zeros(len(D), dtype=int))


@given(midpoint_case(), st.integers(0, 2**31))
def test_midpoint_scalars_and_skeleton(dtype, case, seed):
    G, m, D = case
    s = _rand(D.scalars.shape, seed, dtype)
    mean = sd.symmetrize_scalars(D, m, s, mode="mean")
    lo_mean = sd.symmetrize_scalars(D, m.lower, s, mode="mean")
    hi_mean = sd.symmetrize_scalars(D, m.upper, s, mode="mean")
    testing.assert_allclose(mean, (1 - float(m.t)) * lo_mean + float(m.t) * hi_mean, dtype=dtype)
    testing.assert_g_symmetric(D, m.lower, vectors=np.zeros((len(D), 2)), scalars=mean, dtype=dtype)
    rep = sd.symmetrize_scalars(D, m, s)
    testing.assert_g_symmetric(D, m.upper, vectors=np.zeros((len(D), 2)), scalars=rep, dtype=dtype)  # upper orbits
    a = np.random.default_rng(seed).integers(0, 3, size=len(D))
    np.testing.assert_array_equal(sd.symmetrize_skeleton(D, m, a), sd.symmetrize_skeleton(D, m.upper, a))


# --------------------------------------------------------------------------------- scalars, skeleton
@given(design_and_subgroup(), st.integers(0, 2**31))
def test_scalar_and_skeleton_maps(dtype, args, seed):
    G, H, D = args
    s = _rand((len(D), 3), seed, dtype)
    orb = sd.orbits(D, H)
    rep = sd.symmetrize_scalars(D, H, s)
    np.testing.assert_array_equal(rep, s[orb.rep])
    mean = sd.symmetrize_scalars(D, H, s, mode="mean")
    assert mean.dtype == dtype
    for members in orb.members():
        testing.assert_allclose(mean[members], np.broadcast_to(s[members].mean(0), (len(members), 3)))
        assert orb.rep[members].min() == members.min() == orb.rep[members[0]]  # smallest index represents
    a = np.random.default_rng(seed).integers(0, 3, size=(5, len(D)))
    out = sd.symmetrize_skeleton(D, H, a)
    np.testing.assert_array_equal(out, a[:, orb.rep])
    np.testing.assert_array_equal(sd.symmetrize_skeleton(D, H, out), out)


# ------------------------------------------------------------------------------- numpy, torch, dtypes
@given(design_and_subgroup(max_n=6), st.integers(0, 2**31))
def test_torch_equals_numpy(dtype, args, seed):
    G, H, D = args
    z = _rand((4, len(D), 3), seed)
    s = _rand((4, len(D), 2), seed + 1)
    torch_dtype = getattr(torch, dtype.name)
    zt, st_ = torch.tensor(z, dtype=torch_dtype), torch.tensor(s, dtype=torch_dtype)
    out = sd.project_vectors(D, H, zt)
    assert isinstance(out, torch.Tensor) and out.dtype == torch_dtype and out.shape == zt.shape
    testing.assert_allclose(out, sd.project_vectors(D, H, z), dtype=dtype)
    testing.assert_allclose(sd.symmetrize_scalars(D, H, st_, mode="mean"),
                            sd.symmetrize_scalars(D, H, s, mode="mean"), dtype=dtype)
    testing.assert_allclose(sd.symmetrize_scalars(D, H, st_), sd.symmetrize_scalars(D, H, s), dtype=dtype)
    a = np.random.default_rng(seed).integers(0, 3, size=(2, len(D)))
    np.testing.assert_array_equal(sd.symmetrize_skeleton(D, H, torch.tensor(a)).numpy(),
                                  sd.symmetrize_skeleton(D, H, a))


def test_numpy_dtypes_preserved(dtype):
    G = sd.Dihedral(6)
    D = sd.symmetrize(sd.DesignGraph(6), G.whole)
    z = _rand((3, len(D), 2), 0).astype(dtype)
    out = sd.project_vectors(D, G.subgroup("H_{2,1}"), z)
    assert out.dtype == dtype
    testing.assert_allclose(out, sd.project_vectors(D, G.subgroup("H_{2,1}"), z.astype(np.float64)), dtype=dtype)


def test_gradcheck():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4)
    for j in range(4):
        D.add_child((j,))
    m = sd.Midpoint(G.subgroup("K_0"), G.subgroup("H_{2,0}"), Fraction(1, 3))
    for point in (G.subgroup("H_1"), m):
        z = torch.randn(2, len(D), 3, dtype=torch.float64, requires_grad=True)
        assert torch.autograd.gradcheck(lambda x, p=point: sd.project_vectors(D, p, x), (z,))
        s = torch.randn(len(D), 2, dtype=torch.float64, requires_grad=True)
        assert torch.autograd.gradcheck(lambda x, p=point: sd.symmetrize_scalars(D, p, x, mode="mean"), (s,))
        assert torch.autograd.gradcheck(lambda x, p=point: sd.symmetrize_scalars(D, p, x), (s,))


def test_empty_batches_and_small_designs():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4)
    out = sd.project_vectors(D, G.whole, np.zeros((0, 4, 3)))
    assert out.shape == (0, 4, 3)
    assert sd.project_vectors(D, G.whole, torch.zeros(0, 4, 2)).shape == (0, 4, 2)
    one = sd.DesignGraph(1)
    H = sd.Dihedral(1).whole
    testing.assert_allclose(sd.project_vectors(one, H, np.array([[1.0, 2.0, 3.0]])), [[1.0, 0.0, 3.0]])
    empty = sd.DesignGraph(2)
    empty.remove((0,))
    empty.remove((1,))
    assert sd.project_vectors(empty, sd.Dihedral(2).whole, np.zeros((0, 2))).shape == (0, 2)
    assert sd.symmetrize_skeleton(empty, sd.Dihedral(2).whole, np.zeros(0, dtype=int)).shape == (0,)


# ------------------------------------------------------------------------------------ ragged batches
@given(st.lists(st.tuples(sst.subgroups(sd.Dihedral(4)), st.integers(0, 2**31)), min_size=1, max_size=6),
       st.data())
def test_packed_batch_equals_each_alone(items, data):
    G = sd.Dihedral(4)
    S = sd.SymmetrySpace(G, K=3)
    designs, points = [], []
    for H, _ in items:
        designs.append(data.draw(sst.symmetric_designs(G.whole, max_depth=2)))
        points.append(data.draw(st.sampled_from(sorted(S.neighbors(H), key=lambda p: p.name))))
    batch = sd.DesignBatch(designs, points)
    z = _rand((2, batch.num_nodes, 3), items[0][1])
    s = _rand((batch.num_nodes, 2), items[0][1] + 1)
    a = np.random.default_rng(items[0][1]).integers(0, 3, size=batch.num_nodes)
    out_z, out_s = batch.project_vectors(z), batch.symmetrize_scalars(s, mode="mean")
    out_a, out_t = batch.symmetrize_skeleton(a), batch.project_vectors(torch.tensor(z))
    for i, (D, p) in enumerate(zip(designs, points)):
        sl = slice(batch.offsets[i], batch.offsets[i + 1])
        testing.assert_allclose(out_z[:, sl], sd.project_vectors(D, p, z[:, sl]))
        testing.assert_allclose(out_t[:, sl], sd.project_vectors(D, p, z[:, sl]))
        testing.assert_allclose(out_s[sl], sd.symmetrize_scalars(D, p, s[sl], mode="mean"))
        np.testing.assert_array_equal(out_a[sl], sd.symmetrize_skeleton(D, p, a[sl]))
    testing.assert_allclose(sd.project_vectors(designs, points, z), out_z)


def test_no_value_crosses_designs():
    G = sd.Dihedral(4)
    designs = [sd.symmetrize(sd.DesignGraph(4), G.whole) for _ in range(3)]
    batch = sd.DesignBatch(designs, G.whole)
    z = np.zeros((batch.num_nodes, 2))
    z[batch.offsets[1]:batch.offsets[2]] = 1.0  # only design 1 is non-zero
    out = batch.project_vectors(z)
    assert not out[: batch.offsets[1]].any() and not out[batch.offsets[2]:].any()


# --------------------------------------------------------------------------------------------- errors
def test_map_errors():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4)
    with pytest.raises(ValueError, match="design has n = 4 root slots but the point lives in Dih_6"):
        sd.project_vectors(D, sd.Dihedral(6).whole, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="z must have shape \\(\\.\\.\\., 4, width\\)"):
        sd.project_vectors(D, G.whole, np.zeros((5, 2)))
    with pytest.raises(ValueError, match="width 2 or 3"):
        sd.project_vectors(D, G.whole, np.zeros((4, 4)))
    with pytest.raises(ValueError, match="z holds NaN or inf"):
        sd.project_vectors(D, G.whole, np.full((4, 2), np.nan))
    with pytest.raises(ValueError, match="s holds NaN or inf"):
        sd.symmetrize_scalars(D, G.whole, torch.full((4, 1), float("inf")))
    with pytest.raises(ValueError, match="mode must be"):
        sd.symmetrize_scalars(D, G.whole, np.zeros((4, 1)), mode="median")
    with pytest.raises(ValueError, match="a must hold actions in \\[0, 3\\)"):
        sd.symmetrize_skeleton(D, G.whole, np.array([0, 1, 3, 0]))
    with pytest.raises(TypeError, match="a must hold integer actions"):
        sd.symmetrize_skeleton(D, G.whole, np.array([0.0, 1.0, 2.0, 0.0]))
    with pytest.raises(ValueError, match="a must have shape \\(\\.\\.\\., 4\\)"):
        sd.symmetrize_skeleton(D, G.whole, np.zeros(3, dtype=int))
    with pytest.raises(TypeError, match="point must be a Subgroup or a Midpoint"):
        sd.project_vectors(D, "K_0", np.zeros((4, 2)))
    D.add_child((0,))
    with pytest.raises(sd.SkeletonClosureError, match="maps node \\(0, 0\\) to \\(1, 0\\)"):
        sd.project_vectors(D, G.subgroup("H_1"), np.zeros((5, 2)))
    with pytest.raises(ValueError, match="at least one design"):
        sd.DesignBatch([], G.trivial)
    with pytest.raises(ValueError, match="one point per design"):
        sd.DesignBatch([D, D], [G.trivial])
    with pytest.raises(ValueError, match="designs\\[1\\] has n = 3"):
        sd.DesignBatch([D, sd.DesignGraph(3)], G.trivial)


def test_sum_per_design():
    G = sd.Dihedral(2)
    empty = sd.DesignGraph(2)
    empty.remove((0,))
    empty.remove((1,))
    designs = [sd.DesignGraph(2), empty, sd.apply_skeleton_actions(sd.DesignGraph(2), [1, 0])]
    batch = sd.DesignBatch(designs, G.trivial)
    x = np.arange(batch.num_nodes * 2, dtype=np.float32).reshape(-1, 2)
    expected = [x[0:2].sum(), 0.0, x[2:5].sum()]
    np.testing.assert_allclose(batch.sum_per_design(x), expected)
    assert batch.sum_per_design(x).dtype == np.float32
    xt = torch.tensor(x, requires_grad=True)
    out = batch.sum_per_design(xt)
    np.testing.assert_allclose(out.detach().numpy(), expected)
    out.sum().backward()
    assert (xt.grad == 1).all()
    with pytest.raises(ValueError, match="one row per node"):
        batch.sum_per_design(np.zeros(3))


def test_alpha_acts_by_sigma_not_its_inverse():
    """Erratum 7: eq. 3's output is symmetric when alpha_g moves slot j to sigma_g(j), not to sigma_g^-1(j)."""
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, vector_dim=2)
    H = G.subgroup("H_1")
    z = testing.reference_project(D, H, np.random.default_rng(0).normal(size=(4, 2)))
    by_sigma = all(np.allclose(z[list(g.permutation)], z @ g.matrix.T) for g in H.elements)
    by_inverse = all(np.allclose(z[np.argsort(g.permutation)], z @ g.matrix.T) for g in H.elements)
    assert by_sigma and not by_inverse
