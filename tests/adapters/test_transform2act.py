"""The Transform2Act-like adapter and the design-only PPO example."""

from __future__ import annotations

import pickle
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign import testing
from symdesign.adapters.transform2act import (
    AttributeLayout,
    DesignDistributions,
    SymmetricAttributes,
    SymmetricDesignPolicy,
    apply_symmetric_skeleton,
    apply_symmetric_skeletons,
)
from symdesign.testing import strategies as sst


class PerNodePolicy(torch.nn.Module):
    """A stand-in Transform2Act-like policy: random per-node distributions over ``num_nodes`` packed nodes."""

    def __init__(self, width: int) -> None:
        super().__init__()
        self.width = width

    def forward(self, num_nodes: int, seed: int) -> tuple[Categorical, Normal]:
        g = torch.Generator().manual_seed(seed)
        logits = torch.randn(num_nodes, 3, generator=g)
        loc = torch.randn(num_nodes, self.width, generator=g)
        return Categorical(logits=logits), Normal(loc, 0.2 + torch.rand(num_nodes, self.width, generator=g))


@given(sst.groups(max_n=6), st.data())
def test_wrapped_policy_builds_symmetric_designs(G, data):
    S = sd.SymmetrySpace(G, K=3)
    point = data.draw(st.sampled_from(S.points))
    lower, upper, _ = sd.point_endpoints(point)
    layout = AttributeLayout(scalars=(0, 4), vector=(1, 2, 3))
    policy = SymmetricDesignPolicy(PerNodePolicy(5), layout, scalar_mode=data.draw(st.sampled_from(
        ["representative", "mean"])))
    designs = [sd.DesignGraph(G.n, scalar_dim=2, vector_dim=3) for _ in range(data.draw(st.integers(1, 3)))]
    seed = data.draw(st.integers(0, 2**31))
    for step in range(3):
        N = sum(len(D) for D in designs)
        dists = policy(N, seed + step, designs=designs, points=point)
        a = dists.skeleton.sample()
        designs = [apply_symmetric_skeleton(D, a_i, point, max_depth=3, max_children=2)
                   for D, a_i in zip(designs, dists.split(a))]
        for D in designs:
            testing.assert_g_symmetric(D, upper)
    N = sum(len(D) for D in designs)
    dists = policy(N, seed, designs=designs, points=point)
    x = dists.attributes.sample()
    assert torch.isfinite(dists.attributes.log_prob(x).sum())
    for D, xi in zip(designs, dists.split(x)):
        D.set_attributes(scalars=xi[:, [0, 4]], vectors=xi[:, 1:4])
        testing.assert_g_symmetric(D, lower, dtype=torch.float32)


def test_joint_attribute_log_prob_is_the_sum_of_its_parts():
    G = sd.Dihedral(4)
    D = sd.apply_skeleton_actions(sd.DesignGraph(4), [1, 1, 1, 1])
    batch = sd.DesignBatch([D], G.subgroup("H_{2,0}"))
    N = batch.num_nodes
    loc, scale = torch.randn(N, 4, dtype=torch.float64), torch.rand(N, 4, dtype=torch.float64) + 0.5
    joint = SymmetricAttributes(Normal(loc, scale), batch, AttributeLayout(scalars=(3,), vector=(0, 1, 2)))
    x = joint.sample()
    from symdesign.distributions import SymmetricNormal

    s = SymmetricNormal(Normal(loc[:, 3:], scale[:, 3:]), batch, kind="scalar", mode="representative")
    v = SymmetricNormal(Normal(loc[:, :3], scale[:, :3]), batch, kind="vector")
    torch.testing.assert_close(joint.log_prob(x).sum(), s.log_prob(x[:, 3:]).sum() + v.log_prob(x[:, :3]).sum())
    torch.testing.assert_close(joint.entropy().sum(), s.entropy().sum() + v.entropy().sum())


def test_extract_for_positional_outputs():
    G = sd.Dihedral(4)

    def t2a_like(n):  # Transform2Act's policy returns a positional tuple
        return None, Normal(torch.zeros(n, 2), 1.0), Categorical(logits=torch.zeros(n, 3)), "rest"

    policy = SymmetricDesignPolicy(t2a_like, AttributeLayout(vector=(0, 1)), extract=lambda out: (out[2], out[1]))
    dists = policy(4, designs=[sd.DesignGraph(4)], points=G.whole)
    assert dists.raw[3] == "rest"
    assert len(set(dists.skeleton.sample().tolist())) == 1


def test_adapter_errors():
    G = sd.Dihedral(4)
    policy = SymmetricDesignPolicy(PerNodePolicy(2), AttributeLayout(vector=(0, 1)))
    with pytest.raises(ValueError, match="base has 5 nodes but the designs have 4"):
        policy(5, 0, designs=[sd.DesignGraph(4)], points=G.whole)
    with pytest.raises(ValueError, match="points is required"):
        policy(4, 0, designs=[sd.DesignGraph(4)])
    with pytest.raises(ValueError, match="base has 2 attribute columns but layout has 3"):
        SymmetricDesignPolicy(PerNodePolicy(2), AttributeLayout(scalars=(0,), vector=(1, 2)))(
            4, 0, designs=[sd.DesignGraph(4)], points=G.whole)
    with pytest.raises(ValueError, match="cover the columns"):
        AttributeLayout(scalars=(0,), vector=(2, 3))
    with pytest.raises(ValueError, match="0, 2 or 3 columns"):
        AttributeLayout(vector=(0,))
    with pytest.raises(TypeError, match="cannot find the distributions"):
        SymmetricDesignPolicy(lambda: 3, AttributeLayout())(designs=[sd.DesignGraph(4)], points=G.whole)
    with pytest.raises(ValueError, match="actions must be symmetric at H_1"):
        apply_symmetric_skeleton(sd.DesignGraph(4), [1, 0, 0, 0], G.subgroup("H_1"))
    with pytest.raises(ValueError, match="vector_mode"):
        SymmetricDesignPolicy(PerNodePolicy(2), AttributeLayout(vector=(0, 1)), vector_mode="project")


def test_design_only_ppo_learns():
    """The wrapped learner improves on a design-only reward within seconds, every design symmetric."""
    sys.path.insert(0, str(Path(__file__).parents[2] / "examples"))
    import design_only_ppo

    hist = design_only_ppo.train(design_only_ppo.Config(iterations=25))
    first, last = hist["mean_reward"][0], np.mean(hist["mean_reward"][-5:])
    assert last > first + 0.5, (first, last)
    assert all(hist["symmetric"])


def test_check_symmetric():
    from symdesign.adapters.transform2act import check_symmetric

    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, 1, 2)
    D.set_attributes(vectors=[[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]], scalars=[[0.5]] * 4)
    for H in G.subgroups():  # the four arms alike and pointing outwards: symmetric at every subgroup
        check_symmetric([D, D], H)
    check_symmetric([D], sd.SymmetrySpace(G).point("H_4->K_0@1/3"))  # a midpoint: its lower group's symmetry


def test_check_symmetric_errors():
    from symdesign.adapters.transform2act import AsymmetricDesignError, check_symmetric

    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, 1, 2)
    E = D.copy()
    E.set_node((1,), vectors=[0.0, 1.0])
    check_symmetric([D, E], [G.whole, G.trivial])
    # the first design that fails, its first failing element (in the subgroup's order), then its first node
    with pytest.raises(AsymmetricDesignError, match=r"designs\[1\] is not symmetric at H_2: element rho\^2 maps "
                                                    r"node \(1,\) to \(3,\)"):
        check_symmetric([D, E], G.subgroup("H_2"))
    F = D.copy()
    F.set_node((2,), scalars=[0.25])
    with pytest.raises(AsymmetricDesignError, match=r"designs\[0\] is not symmetric at H_2: element rho\^2 maps "
                                                    r"node \(0,\) to \(2,\), but attributes \(scalars \[0.0"):
        check_symmetric([F], G.subgroup("H_2"))


def test_split():
    designs = [sd.DesignGraph(2) for _ in range(3)]
    designs[1].add_child((0,))
    batch = sd.DesignBatch(designs, sd.Dihedral(2).trivial)
    dists = DesignDistributions(None, None, batch)
    per_node = torch.arange(14.0).reshape(7, 2).requires_grad_()
    parts = dists.split(per_node)
    assert [p.tolist() for p in parts] == [per_node[a:b].tolist() for a, b in [(0, 2), (2, 5), (5, 7)]]
    # each part holds its own rows only: a part kept in a rollout buffer and pickled to another process carries
    # its rows, not the whole batch's tensor (a view pickles its whole storage)
    assert all(p.untyped_storage().nbytes() == p.numel() * p.element_size() for p in parts)
    assert len(pickle.dumps(parts[0].detach())) < len(pickle.dumps(per_node.detach()))
    parts[1].sum().backward()  # still differentiable with respect to per_node
    assert per_node.grad[:, 0].tolist() == [0, 0, 1, 1, 1, 0, 0]


def test_split_errors():
    batch = sd.DesignBatch([sd.DesignGraph(2), sd.DesignGraph(2)], sd.Dihedral(2).trivial)
    with pytest.raises(ValueError, match="per_node"):
        DesignDistributions(None, None, batch).split(torch.zeros(5))


def test_apply_symmetric_skeletons():
    G = sd.Dihedral(4)
    rng = np.random.default_rng(1)
    points = [G.subgroup(name) for name in ("H_4", "K_0", "H_{2,0}", "H_1")] + [sd.SymmetrySpace(G, K=3).point(
        "H_4->K_0@1/3")]
    designs = [sd.apply_skeleton_actions(sd.DesignGraph(4), [1, 1, 1, 1]) for _ in points]
    batch = sd.DesignBatch(designs, points)
    a = batch.symmetrize_skeleton(rng.integers(0, 3, size=batch.num_nodes))
    one_by_one = [apply_symmetric_skeleton(D, a[lo:hi], p, 3, 2)
                  for D, p, lo, hi in zip(designs, points, batch.offsets[:-1], batch.offsets[1:])]
    for at in (points, batch):
        out = apply_symmetric_skeletons(designs, torch.as_tensor(a), at, 3, 2)
        assert out == one_by_one and all(E.nodes == F.nodes for E, F in zip(out, one_by_one))
    assert all(len(D) == 8 for D in designs)  # the designs given are not edited


def test_apply_symmetric_skeletons_errors():
    G = sd.Dihedral(4)
    designs = [sd.DesignGraph(4), sd.DesignGraph(4)]
    with pytest.raises(ValueError, match=r"designs\[1\] node \(2,\) differs from its orbit representative"):
        apply_symmetric_skeletons(designs, [0, 0, 0, 0, 1, 0, 0, 0], G.subgroup("H_2"))
    with pytest.raises(ValueError, match="points is a DesignBatch of 1 designs"):
        apply_symmetric_skeletons(designs, [0] * 8, sd.DesignBatch(designs[:1], G.whole))
