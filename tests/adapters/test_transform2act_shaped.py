"""A Transform2Act-shaped policy wrapped end to end: torso rows, XML node order, subclassed
distributions that sum log-probs over columns, positional outputs, mixed-stage minibatches, delta actions."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.adapters.transform2act import (
    AsymmetricDesignError,
    AttributeLayout,
    Stage,
    SymmetricDesignPolicy,
    apply_symmetric_skeleton,
    check_symmetric,
    from_t2a,
)

LAYOUT = AttributeLayout(scalars=(0,), vector=(1, 2))


class TCategorical(Categorical):
    """Like Transform2Act's: log_prob keeps a column, sample takes no shape, an optional uniform mixture."""

    def __init__(self, logits, uniform_prob=0.0):
        super().__init__(logits=logits)
        self.uniform_prob = uniform_prob

    def log_prob(self, value):
        lp = super().log_prob(value).unsqueeze(1)
        if self.uniform_prob:
            lp = lp * (1 - self.uniform_prob) + np.log(1 / self.logits.shape[-1]) * self.uniform_prob
        return lp

    def sample(self):
        return super().sample()

    def mean_sample(self):
        return self.probs.argmax(dim=1)


class TDiag(Normal):
    """Like Transform2Act's DiagGaussian: log_prob summed over columns."""

    def log_prob(self, value):
        return super().log_prob(value).sum(1, keepdim=True)


def t2a_names(design):
    """Transform2Act's body list for a design: torso first, then XML (depth-first) order; names as T2A's."""
    out = ["0"]

    def visit(addr):
        out.append("".join(str(c + 1) for c in reversed(addr)))
        for child in design.children(addr):
            visit(child)

    for slot in design.children(()):
        visit(slot)
    return out


class Policy(torch.nn.Module):
    """T2A-shaped: states ``(names, stage)``; per-row logits and means; positional output tuple."""

    def __init__(self, uniform_prob=0.0):
        super().__init__()
        self.net = torch.nn.Linear(3, 6)
        self.log_std = torch.nn.Parameter(torch.full((1, 3), -1.0))
        self.uniform_prob = uniform_prob

    def forward(self, states):
        rows = {0: [], 1: []}
        for names, stage in states:
            for name in names:
                rows[stage].append([len(name), float(name[-1]), 1.0])
        out = {}
        for stage, feats in rows.items():
            if feats:
                h = self.net(torch.tensor(feats))
                out[stage] = h
        skel = TCategorical(out[0][:, :3], self.uniform_prob) if 0 in out else None
        attr = TDiag(out[1][:, 3:], self.log_std.expand(len(rows[1]), 3).exp()) if 1 in out else None
        return None, attr, skel, "node_design_mask", "design_mask"


def extract(out):
    return out[2], out[1]


def grown(G):
    D = sd.symmetrize(sd.DesignGraph(G.n, scalar_dim=1, vector_dim=2), G.whole)
    return sd.apply_skeleton_actions(D, [1] * G.n)


@pytest.mark.parametrize("G", [sd.Dihedral(4), sd.Dihedral(4, layout="cross"), sd.Dihedral(3)],
                         ids=["Dih4-plus", "Dih4-cross", "Dih3"])
def test_symmetric_at_every_point(G):
    torch.manual_seed(0)
    policy = SymmetricDesignPolicy(Policy(), LAYOUT, extract=extract)
    for point in sd.SymmetrySpace(G, K=3).points:
        designs = [grown(G), sd.symmetrize(sd.DesignGraph(G.n, 1, 2), G.whole)]
        states = [(t2a_names(D), 0) for D in designs]
        _, nm = from_t2a([s[0] for s in states], G)
        d = policy(states, designs=designs, points=point, node_map=nm)
        a = d.skeleton.sample()
        rows = d.to_rows(a, "skeleton", fill=0)
        assert rows[0] == 0 and rows[len(states[0][0])] == 0  # torsos: NoChange
        for D, a_i in zip(designs, d.split(a)):
            new = apply_symmetric_skeleton(D, a_i, point)
            _, hi, _ = sd.point_endpoints(point)
            assert sd.is_symmetric(new, hi)
        # attribute stage: delta actions on symmetric designs stay symmetric
        states = [(t2a_names(D), 1) for D in designs]
        _, nm = from_t2a([s[0] for s in states], G)
        d = policy(states, designs=designs, points=point, node_map=nm)
        delta = d.attributes.sample()
        for D, part in zip(designs, d.split(delta)):
            D.set_attributes(scalars=D.scalars + part[:, :1].numpy(), vectors=D.vectors + part[:, 1:].numpy())
        check_symmetric(designs, point, atol=1e-5)


def per_state(lp_rows, sizes):
    return torch.stack([part.sum() for part in torch.split(lp_rows, sizes)])


def test_first_minibatch_ratio_is_one_and_mixed_stages_work():
    G = sd.Dihedral(4, layout="cross")
    point = G.subgroup("K_0")
    torch.manual_seed(1)
    policy = SymmetricDesignPolicy(Policy(), LAYOUT, extract=extract)
    skel_designs, attr_designs = [grown(G)], [grown(G), grown(G)]
    states = [(t2a_names(skel_designs[0]), 0)] + [(t2a_names(D), 1) for D in attr_designs]
    _, nm_s = from_t2a([states[0][0]], G)
    _, nm_a = from_t2a([s[0] for s in states[1:]], G)
    kw = dict(skeleton=Stage(skel_designs, point, nm_s), attributes=Stage(attr_designs, point, nm_a))
    d = policy(states, **kw)
    a, y = d.skeleton.sample(), d.attributes.sample()
    old = torch.cat([d.to_rows(d.skeleton.log_prob(a), "skeleton"),
                     d.to_rows(d.attributes.log_prob(y).sum(-1), "attributes")])
    d2 = policy(states, check=False, **kw)
    new = torch.cat([d2.to_rows(d2.skeleton.log_prob(a), "skeleton"),
                     d2.to_rows(d2.attributes.log_prob(y).sum(-1), "attributes")])
    sizes = [len(s[0]) for s in states]
    ratio = torch.exp(per_state(new, sizes) - per_state(old, sizes))
    assert torch.equal(ratio, torch.ones(3))
    m = d.attributes.mode()
    for D, part in zip(attr_designs, d.split(m, "attributes")):
        assert sd.is_symmetric(D, point, vectors=part[:, 1:].detach().numpy(), atol=1e-6)


def test_traps_give_clear_errors():
    G = sd.Dihedral(4, layout="cross")
    D = grown(G)
    names = t2a_names(D)
    policy = SymmetricDesignPolicy(Policy(), LAYOUT, extract=extract)
    with pytest.raises(ValueError, match="has 9 nodes but the designs have 8.*NodeMap"):
        policy([(names, 0)], designs=[D], points=G.whole)  # trap 1: the torso row
    with pytest.raises(ValueError, match="uniform_prob"):  # trap 3: a mixture cannot be trusted
        _, nm = from_t2a([names], G)
        SymmetricDesignPolicy(Policy(uniform_prob=0.1), LAYOUT, extract=extract)(
            [(names, 0)], designs=[D], points=G.whole, node_map=nm)
    # trap 6: attributes read with the wrong layout are caught at the source
    positions = np.array([[0.0, 0.0]] + [[np.cos(a), np.sin(a)] for a in np.pi / 4 + np.pi / 2 * np.arange(4)]
                         + [[0.0, 0.0]] * 4)
    rows = np.concatenate([np.zeros((9, 1)), positions], axis=1)
    order = [0] + [names.index(n) for n in ["1", "2", "3", "4", "11", "12", "13", "14"]]
    attrs = rows[np.argsort(order)]
    designs, nm = from_t2a([names], G, attributes=[attrs], layout=LAYOUT)
    check_symmetric(designs, G.whole)
    plain, _ = from_t2a([names], sd.Dihedral(4), attributes=[attrs], layout=LAYOUT)
    with pytest.raises(AsymmetricDesignError, match="layout='cross'"):
        policy([(names, 1)], designs=plain, points=sd.Dihedral(4).whole, node_map=nm)
    with pytest.raises(ValueError, match="legs"):  # a deleted leg: the slots are lost
        from_t2a([["0", "1", "2", "3"]], G)


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6])
def test_sin_normalisation_commutes_only_for_n_1_2_4(n):
    x = np.random.default_rng(n).uniform(-1, 1, size=(64, 2))
    commutes = all(np.allclose(np.sin(x @ M.T), np.sin(x) @ M.T) for M in sd.Dihedral(n).matrices(2))
    assert commutes == (n in (1, 2, 4))
