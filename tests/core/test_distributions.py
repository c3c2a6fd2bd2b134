"""Symmetric action distributions: symmetric samples, exact log-probabilities, PPO ratios."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign import testing
from symdesign.distributions import SymmetricCategorical, SymmetricNormal
from symdesign.testing import strategies as sst


@pytest.fixture(autouse=True)
def float64_default():
    """These tests compare densities to 1e-7: float64 by default here, restored afterwards for other modules."""
    old = torch.get_default_dtype()
    torch.set_default_dtype(torch.float64)
    yield
    torch.set_default_dtype(old)


@st.composite
def batches(draw, max_n=6, max_designs=3):
    """A packed batch of designs closed under the whole group, each at a random point (midpoints included)."""
    G = draw(sst.groups(max_n=max_n))
    S = sd.SymmetrySpace(G, K=3)
    k = draw(st.integers(1, max_designs))
    nonempty = sst.symmetric_designs(G.whole, max_depth=2, max_children=2).filter(len)  # torch needs a node
    designs = [draw(nonempty) for _ in range(k)]
    points = [draw(st.sampled_from(S.points)) for _ in range(k)]
    return G, designs, points, sd.DesignBatch(designs, points)


def _gen(seed):
    return torch.Generator().manual_seed(seed)


def _normal(N, D, seed, requires_grad=False, dtype=None):
    g = _gen(seed)
    loc = torch.randn(N, D, generator=g, dtype=dtype).requires_grad_(requires_grad)
    scale = (0.3 + torch.rand(N, D, generator=g, dtype=dtype)).requires_grad_(requires_grad)
    return Normal(loc, scale)


def _each(batch, designs, points, x):
    for i, (D, p) in enumerate(zip(designs, points)):
        yield D, p, x[..., batch.offsets[i]:batch.offsets[i + 1], :] if x.ndim >= 2 else x


# ------------------------------------------------------------------------------------------ samples
@given(batches(), st.integers(0, 2**31))
def test_samples_are_symmetric(dtype, case, seed):
    G, designs, points, batch = case
    torch.manual_seed(seed)
    N, tdtype = batch.num_nodes, getattr(torch, dtype.name)
    a = SymmetricCategorical(Categorical(logits=torch.randn(N, 3, dtype=tdtype)), batch).sample()
    v = SymmetricNormal(_normal(N, 3, seed, dtype=tdtype), batch, kind="vector").sample()
    s_rep = SymmetricNormal(_normal(N, 2, seed, dtype=tdtype), batch, kind="scalar", mode="representative").sample()
    s_mean = SymmetricNormal(_normal(N, 2, seed, dtype=tdtype), batch, kind="scalar", mode="pushforward").sample()
    assert v.dtype == s_rep.dtype == s_mean.dtype == tdtype
    for i, (D, p) in enumerate(zip(designs, points)):
        sl = slice(batch.offsets[i], batch.offsets[i + 1])
        lo, hi, _ = sd.point_endpoints(p)
        testing.assert_g_symmetric(D, lo, vectors=v[sl], scalars=s_mean[sl], dtype=dtype)
        testing.assert_g_symmetric(D, hi, vectors=np.zeros((len(D), 2)), scalars=s_rep[sl], dtype=dtype)
        np.testing.assert_array_equal(a[sl].numpy(), sd.symmetrize_skeleton(D, hi, a[sl].numpy()))


# --------------------------------------------------------------------------------------- log-probs
@given(batches(), st.integers(0, 2**31))
def test_skeleton_log_prob_counts_representatives(dtype, case, seed):
    G, designs, points, batch = case
    torch.manual_seed(seed)
    base = Categorical(logits=torch.randn(batch.num_nodes, 3, dtype=getattr(torch, dtype.name)))
    dist = SymmetricCategorical(base, batch)
    a = dist.sample()
    rep = torch.as_tensor(batch.upper.rep)
    is_rep = rep == torch.arange(batch.num_nodes)
    lp = dist.log_prob(a)
    torch.testing.assert_close(lp.sum(), base.log_prob(a)[is_rep].sum())
    torch.testing.assert_close(dist.entropy().sum(), base.entropy()[is_rep].sum())
    assert (lp[~is_rep] == 0).all()


def test_copied_action_ratio_is_not_raised_to_the_orbit_size():
    """Regression for the published code: one orbit of 4 copies; the PPO ratio is p_new / p_old of the one draw."""
    G = sd.Dihedral(4)
    batch = sd.DesignBatch([sd.DesignGraph(4)], G.subgroup("H_1"))  # one orbit of four root slots
    old = SymmetricCategorical(Categorical(probs=torch.tensor([[0.5, 0.25, 0.25]] * 4)), batch)
    new = SymmetricCategorical(Categorical(probs=torch.tensor([[0.6, 0.2, 0.2]] * 4)), batch)
    a = torch.zeros(4, dtype=torch.long)
    ratio = torch.exp(new.log_prob(a).sum() - old.log_prob(a).sum())
    torch.testing.assert_close(ratio, torch.tensor(0.6 / 0.5))
    published = torch.exp(new.base.log_prob(a).sum() - old.base.log_prob(a).sum())
    torch.testing.assert_close(published, torch.tensor((0.6 / 0.5) ** 4))  # what summing over copies gives
    s_old = SymmetricNormal(Normal(torch.zeros(4, 1), 1.0), batch, kind="scalar", mode="representative")
    s_new = SymmetricNormal(Normal(torch.full((4, 1), 0.5), 1.0), batch, kind="scalar", mode="representative")
    x = torch.full((4, 1), 0.3)
    one = Normal(0.5, 1.0).log_prob(torch.tensor(0.3)) - Normal(0.0, 1.0).log_prob(torch.tensor(0.3))
    torch.testing.assert_close(s_new.log_prob(x).sum() - s_old.log_prob(x).sum(), one)


def test_non_symmetric_values_have_zero_probability():
    G = sd.Dihedral(4)
    batch = sd.DesignBatch([sd.DesignGraph(4)], G.subgroup("K_0"))
    d = SymmetricCategorical(Categorical(logits=torch.zeros(4, 3)), batch)
    assert d.log_prob(torch.tensor([0, 1, 0, 2])).sum() == -math.inf
    v = SymmetricNormal(Normal(torch.zeros(4, 2), 1.0), batch)
    assert v.log_prob(torch.randn(4, 2)).sum() == -math.inf
    assert torch.isfinite(v.log_prob(v.sample()).sum())


def _dense_pushforward(batch, loc, scale, y, vector):
    """The push-forward density with a dense orthonormal basis of the applied map's range (slow reference)."""
    N, D = loc.shape
    n = N * D
    E = torch.eye(n).reshape(n, N, D)
    if vector:
        P = batch.project_vectors(E).reshape(n, n).T
    else:
        P = batch.symmetrize_scalars(E, mode="mean").reshape(n, n).T
    U, S, _ = torch.linalg.svd(P)
    Q = U[:, S > 1e-9]
    mean = Q.T @ P @ loc.reshape(-1)
    cov = Q.T @ P @ torch.diag(scale.reshape(-1) ** 2) @ P.T @ Q
    mvn = torch.distributions.MultivariateNormal(mean, covariance_matrix=cov)
    return mvn.log_prob(Q.T @ y.reshape(-1)), mvn.entropy()


@given(batches(max_n=5, max_designs=2), st.integers(0, 2**31), st.sampled_from([2, 3]))
def test_pushforward_equals_dense_computation(dtype, case, seed, width):
    """float64 to 1e-7; in float32 the density is compared with the float64 dense reference at float32's tolerance
    times the number of terms summed."""
    G, designs, points, batch = case
    tdtype = getattr(torch, dtype.name)
    tol = 1e-7 if dtype == np.float64 else batch.num_nodes * width * testing.float_tolerance(dtype)[1]
    base = _normal(batch.num_nodes, width, seed, dtype=tdtype)
    dist = SymmetricNormal(base, batch, kind="vector")
    y = dist.sample()
    ref_lp, ref_ent = _dense_pushforward(batch, base.loc.double(), base.scale.double(), y.double(), vector=True)
    assert dist.log_prob(y).dtype == tdtype
    torch.testing.assert_close(dist.log_prob(y).sum().double(), ref_lp, rtol=tol, atol=tol)
    torch.testing.assert_close(dist.entropy().sum().double(), ref_ent, rtol=tol, atol=tol)
    sdist = SymmetricNormal(_normal(batch.num_nodes, 2, seed + 1, dtype=tdtype), batch, kind="scalar")
    s = sdist.sample()
    ref_lp, ref_ent = _dense_pushforward(batch, sdist.base.loc.double(), sdist.base.scale.double(), s.double(),
                                         vector=False)
    torch.testing.assert_close(sdist.log_prob(s).sum().double(), ref_lp, rtol=tol, atol=tol)
    torch.testing.assert_close(sdist.entropy().sum().double(), ref_ent, rtol=tol, atol=tol)


def _integrate(dist, basis, lim=8.0, steps=401):
    """Integrate exp(log_prob) over the symmetric subspace spanned by the orthonormal ``basis`` columns."""
    grid = torch.linspace(-lim, lim, steps)
    h = grid[1] - grid[0]
    axes = torch.meshgrid(*[grid] * basis.shape[1], indexing="ij")
    coords = torch.stack([a.reshape(-1) for a in axes], -1)  # (M, k)
    y = (coords @ basis.T).reshape(len(coords), *dist.base.loc.shape)
    dens = torch.exp(dist.log_prob(y).sum((-1, -2)))
    return float(dens.sum() * h ** basis.shape[1])


def test_pushforward_integrates_to_one():
    G = sd.Dihedral(2)
    # 2-D vectors under the whole Dih_2: one free coordinate (slot 0 on the x-axis, slot 1 its mirror)
    batch = sd.DesignBatch([sd.DesignGraph(2)], G.whole)
    dist = SymmetricNormal(Normal(torch.tensor([[0.3, -0.2], [0.5, 0.1]]), torch.tensor([[0.7, 1.1], [0.4, 0.9]])),
                           batch)
    basis = torch.tensor([[1.0, 0.0, -1.0, 0.0]]).T / math.sqrt(2)
    assert abs(_integrate(dist, basis) - 1) < 1e-6
    # at a midpoint: K_0 -> whole, two coordinates (slot 0 on the x-axis, slot 1 on the x-axis)
    m = sd.Midpoint(G.subgroup("K_0"), G.whole, Fraction(1, 2))
    dist = SymmetricNormal(Normal(torch.tensor([[0.3, -0.2], [0.5, 0.1]]), torch.tensor([[0.7, 1.1], [0.4, 0.9]])),
                           sd.DesignBatch([sd.DesignGraph(2)], m))
    basis = torch.tensor([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]).T
    assert abs(_integrate(dist, basis, steps=301) - 1) < 1e-5


@pytest.mark.parametrize("point_name", ["H_{2,0}", "K_0->H_{2,0}@1/3"])
def test_mean_ppo_ratio_is_one(point_name):
    """Monte Carlo: E_old[p_new / p_old] = 1 for skeleton and vector actions (the ratio of what was sampled)."""
    G = sd.Dihedral(4)
    S = sd.SymmetrySpace(G, K=3)
    D = sd.symmetrize(sd.DesignGraph(4), G.whole)
    D = sd.apply_skeleton_actions(D, [1, 1, 1, 1])
    batch = sd.DesignBatch([D], S.point(point_name))
    N = batch.num_nodes
    torch.manual_seed(0)
    logits = torch.randn(N, 3)
    old_c = SymmetricCategorical(Categorical(logits=logits), batch)
    new_c = SymmetricCategorical(Categorical(logits=logits + 0.3 * torch.randn(N, 3)), batch)
    a = old_c.sample((20000,))
    r = torch.exp(new_c.log_prob(a).sum(-1) - old_c.log_prob(a).sum(-1))
    assert abs(float(r.mean()) - 1) < 4 * float(r.std()) / math.sqrt(len(r)) + 1e-3
    loc, scale = torch.randn(N, 3), 0.5 + torch.rand(N, 3)
    old_v = SymmetricNormal(Normal(loc, scale), batch)
    new_v = SymmetricNormal(Normal(loc + 0.1 * torch.randn(N, 3), scale * 1.1), batch)
    y = old_v.sample((20000,))
    r = torch.exp(new_v.log_prob(y).sum((-1, -2)) - old_v.log_prob(y).sum((-1, -2)))
    assert abs(float(r.mean()) - 1) < 4 * float(r.std()) / math.sqrt(len(r)) + 1e-3


def test_raw_mode_scores_the_pre_projection_sample():
    G = sd.Dihedral(4)
    batch = sd.DesignBatch([sd.DesignGraph(4)], G.subgroup("K_0"))
    base = Normal(torch.zeros(4, 2), 1.0)
    dist = SymmetricNormal(base, batch, mode="raw")
    x = dist.sample()
    torch.testing.assert_close(dist.log_prob(x), base.log_prob(x))
    torch.testing.assert_close(dist.apply(x), batch.project_vectors(x))


def test_differentiable_in_parameters():
    G = sd.Dihedral(4)
    S = sd.SymmetrySpace(G, K=3)
    D = sd.apply_skeleton_actions(sd.DesignGraph(4), [1, 1, 1, 1])
    batch = sd.DesignBatch([D, D], [G.subgroup("K_0"), S.point("K_0->H_{2,0}@2/3")])
    base = _normal(batch.num_nodes, 3, 0, requires_grad=True)
    dist = SymmetricNormal(base, batch)
    y = dist.sample()
    (dist.log_prob(y).sum() + dist.entropy().sum()).backward()
    assert torch.isfinite(base.loc.grad).all() and base.loc.grad.abs().sum() > 0
    logits = torch.randn(batch.num_nodes, 3, requires_grad=True)
    c = SymmetricCategorical(Categorical(logits=logits), batch)
    c.log_prob(c.sample()).sum().backward()
    assert torch.isfinite(logits.grad).all()
    rs = dist.rsample()
    assert rs.requires_grad


def test_distribution_errors():
    G = sd.Dihedral(4)
    batch = sd.DesignBatch([sd.DesignGraph(4)], G.whole)
    with pytest.raises(ValueError, match="base has 5 nodes but the designs have 4"):
        SymmetricCategorical(Categorical(logits=torch.zeros(5, 3)), batch)
    with pytest.raises(ValueError, match="base has 3 nodes but the designs have 4"):
        SymmetricNormal(Normal(torch.zeros(3, 2), 1.0), batch)
    with pytest.raises(TypeError, match="base must be a torch.distributions.Categorical"):
        SymmetricCategorical(Normal(torch.zeros(4), 1.0), batch)
    with pytest.raises(TypeError, match="batch must be a symdesign.DesignBatch"):
        SymmetricNormal(Normal(torch.zeros(4, 2), 1.0), sd.DesignGraph(4))
    with pytest.raises(ValueError, match="mode must be one of"):
        SymmetricNormal(Normal(torch.zeros(4, 2), 1.0), batch, kind="vector", mode="representative")
    with pytest.raises(ValueError, match="width 2 or 3"):
        SymmetricNormal(Normal(torch.zeros(4, 4), 1.0), batch, kind="vector")
    with pytest.raises(ValueError, match="kind must be"):
        SymmetricNormal(Normal(torch.zeros(4, 2), 1.0), batch, kind="tensor")
