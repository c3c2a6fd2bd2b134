"""T2APolicy, the drop-in: wrapped around a network in Transform2Act's exact shape (``t2a_shapes``), at every point
of SymmetrySpace(Dih_4 cross, K=3)."""

from __future__ import annotations

import numpy as np
import pytest
import t2a_shapes
import torch

import symdesign as sd
from symdesign.adapters.transform2act import (
    AsymmetricDesignError,
    AttributeLayout,
    ConditionedValue,
    Stage,
    SymmetricDesignPolicy,
    T2APolicy,
    T2AStage,
    check_symmetric,
    conditioned_dim,
    from_t2a,
)

G = sd.Dihedral(4, layout="cross")
LAYOUT = AttributeLayout((2, 3, 4), (0, 1))
SPACE = sd.SymmetrySpace(G, K=3)


@pytest.fixture
def agent():
    torch.set_default_dtype(torch.float64)
    torch.manual_seed(0)
    cfg = t2a_shapes.Config("ant")
    cfg.skel_transform_nsteps = 3
    yield t2a_shapes.Transform2ActAgent(cfg, torch.float64, torch.device("cpu"), 0, 1)
    torch.set_default_dtype(torch.float32)


def episode(env, policy, x_of=t2a_shapes.tensorfy):
    """One design episode: (state, action) of every skeleton and attribute step, and the first control step."""
    out, state = [], env.reset()
    with torch.no_grad():
        while True:
            x = x_of([state])
            action = policy.select_action(x)
            out.append((x[0], action))
            if int(state[2][0]) == 2:
                return out
            state, *_ = env.step(action.numpy().astype(np.float64))


def test_execution_only_batches_pass_through_untouched(agent):
    net = agent.policy_net
    policy = T2APolicy(net, G, LAYOUT, point=G.whole)
    steps = episode(agent.env, policy)
    x, a = steps[-1]
    assert int(x[2][0]) == 2
    torch.manual_seed(5)
    mine = policy.select_action([x])
    torch.manual_seed(5)
    assert torch.equal(mine, net.select_action([x]))
    assert torch.equal(policy.get_log_prob([x, x], [a, a]), net.get_log_prob([x, x], [a, a]))
    assert policy.action_dim == net.action_dim and policy.control_action_dim == net.control_action_dim


def reference_log_prob(net, x, a, point):
    """An independent per-state log-probability from the network's own distributions: skeleton, the per-row terms
    summed over one node per orbit of the upper group (sd.orbits), the torso left out; attributes at the trivial
    group, every design row's plain Gaussian term."""
    with torch.no_grad():
        control, attr, skel, *_ = net([x])
    (D,), nm = from_t2a([x[4]], G, kind="body_ind")
    _, hi, _ = sd.point_endpoints(point)
    if skel is not None:
        lp = torch.log_softmax(skel.logits, -1)[torch.arange(len(a)), a[:, -1].long()]
        return float(lp[nm.rows[sd.orbits(D, hi).reps]].sum())
    assert point == G.trivial
    return float(torch.distributions.Normal(attr.loc, attr.scale).log_prob(a[:, 1:-1])[nm.rows].sum())


def lower_level_log_prob(net, x, a, point):
    """The same state scored by the lower-level pieces (from_t2a, NodeMap, SymmetricAttributes)."""
    from symdesign.adapters.transform2act import SymmetricAttributes

    with torch.no_grad():
        attr = net([x])[1]
    designs, nm = from_t2a([x[4]], G, kind="body_ind", attributes=[x[0][:, -5:].numpy()], layout=LAYOUT)
    d = SymmetricAttributes(nm.base(attr), sd.DesignBatch(designs, point), LAYOUT)
    return float(d.log_prob(a[nm.rows, 1:-1]).sum())


@pytest.mark.parametrize("kind", ["skeleton", "attributes"])
def test_every_point_symmetric_and_scored_once_per_orbit(agent, kind):
    net = agent.policy_net
    policy = T2APolicy(net, G, LAYOUT)
    for point in SPACE.points:
        policy.point = point
        lo, hi, _ = sd.point_endpoints(point)
        steps = episode(agent.env, policy)
        names, rows = agent.env.names, agent.env.design_cur_params
        designs, _ = from_t2a([names], G, attributes=[rows], layout=LAYOUT)
        check_symmetric(designs, point)                        # the episode's design, after every design step
        for x, a in steps:
            code = int(x[2][0])
            if kind == "skeleton" and code == 0:
                (D,), nm = from_t2a([x[4]], G, kind="body_ind")
                acts = a[nm.rows, -1].numpy()
                assert np.array_equal(acts, acts[sd.orbits(D, hi).rep])   # orbit-constant
                assert a[0, -1] == 0                                     # the torso: NoChange
                got = float(policy.get_log_prob([x], [a]).detach())
                assert got == pytest.approx(reference_log_prob(net, x, a, point), abs=1e-9)
            if kind == "attributes" and code == 1:
                assert torch.all(a[0, 1:-1] == 0)                        # the torso: a zero delta
                got = float(policy.get_log_prob([x], [a]).detach())
                assert got == pytest.approx(lower_level_log_prob(net, x, a, point), abs=1e-9)
                if point == G.trivial:
                    assert got == pytest.approx(reference_log_prob(net, x, a, point), abs=1e-9)


def test_mixed_minibatch_is_the_sum_of_its_stages_and_ratio_one(agent):
    policy = T2APolicy(agent.policy_net, G, LAYOUT, point=SPACE.points[7])
    steps = [s for _ in range(3) for s in episode(agent.env, policy)]
    x, a = [s for s, _ in steps], [act for _, act in steps]
    mixed = policy.get_log_prob(x, a)
    alone = torch.cat([policy.get_log_prob([s], [act]) for s, act in steps])
    torch.testing.assert_close(mixed, alone, rtol=0, atol=1e-10)
    assert torch.isfinite(mixed).all() and mixed.shape == (len(steps), 1)
    ratio = torch.exp(policy.get_log_prob(x[::-1], a[::-1]).flip(0) - mixed)
    torch.testing.assert_close(ratio, torch.ones_like(ratio), rtol=0, atol=1e-12)


def test_bodygen_shapes_body_ind_tensor_normalised_obs_and_a_fourth_stage():
    torch.set_default_dtype(torch.float64)
    try:
        cfg = t2a_shapes.Config("crawler_reconfig")
        agent = t2a_shapes.BodyGenAgent(cfg, torch.float64, torch.device("cpu"), 0, 1)
        net, c = agent.policy_net, agent.policy_net.control_action_dim
        stages = [T2AStage("skel_trans", 0, "skeleton", 3, slice(-1, None)),
                  T2AStage("attr_trans", 1, "attributes", 2, slice(2 * c, -1)),
                  T2AStage("reconfig", 2, "control", 1, slice(c, 2 * c), mean=lambda d: torch.round(d.mean)),
                  T2AStage("execution", 3, "control", 0, slice(0, c))]
        policy = T2APolicy(net, G, LAYOUT, stages=stages, point=SPACE.points[3],
                           attributes=lambda x_i: agent.env.design_cur_params)
        with pytest.raises(AsymmetricDesignError):  # the obs is normalised: read as the design, it is not symmetric
            T2APolicy(net, G, LAYOUT, stages=stages, point=G.whole).select_action(
                agent.prepare(agent.tensorfy([agent.env.reset()])))
        state, seen = agent.env.reset(), set()
        with torch.no_grad():
            for _ in range(12):
                x = agent.prepare(agent.tensorfy([state]))
                assert isinstance(x[0][4], torch.Tensor)
                a = policy.select_action(x, mean_action=len(seen) % 2 == 1)
                seen.add(int(x[0][2][0]))
                assert float(policy.get_log_prob(x, [a]).detach()) > -np.inf
                state, _, done, _ = agent.env.step(a.numpy().astype(np.float64))
        assert seen == {0, 1, 2, 3}
        designs, _ = from_t2a([agent.env.names], G, attributes=[agent.env.design_cur_params], layout=LAYOUT)
        check_symmetric(designs, policy.point)
    finally:
        torch.set_default_dtype(torch.float32)


def test_condition_prepends_the_point_and_the_value_network_keeps_its_parameters(agent):
    width = conditioned_dim(agent.state_dim, G)
    assert width == agent.state_dim + sd.point_feature_dim(G)
    policy = T2APolicy(agent.policy_net, G, LAYOUT, condition=True, point=G.subgroup("H_{1,0}"))
    x = [episode(agent.env, T2APolicy(agent.policy_net, G, LAYOUT, point=G.whole))[0][0]]
    y = policy.condition_states(x)
    assert y[0][0].shape == (x[0][0].shape[0], width) and x[0][0].shape[1] == agent.state_dim
    assert torch.equal(y[0][0][:, :sd.point_feature_dim(G)][0], torch.as_tensor(sd.point_features(policy.point)))
    seen = []
    value = ConditionedValue(lambda s: seen.append(s[0][0].shape) or torch.zeros(1), policy)
    value(x)
    assert seen == [(x[0][0].shape[0], width)]
    wrapped_value = ConditionedValue(agent.value_net, policy)
    assert {id(p) for p in wrapped_value.parameters()} == {id(p) for p in agent.value_net.parameters()}


def test_errors_name_what_to_fix(agent):
    net = agent.policy_net
    x = [episode(agent.env, T2APolicy(net, G, LAYOUT, point=G.whole))[0][0]]
    with pytest.raises(ValueError, match="set policy.point = search.current"):
        T2APolicy(net, G, LAYOUT).select_action(x)
    with pytest.raises(ValueError, match=r"point must be a point of Dih_4"):
        T2APolicy(net, G, LAYOUT, point=sd.Dihedral(3).whole)
    with pytest.raises(TypeError, match="point must be a subgroup or midpoint"):
        T2APolicy(net, G, LAYOUT, point="H_1")
    with pytest.raises(ValueError, match=r"x\[0\] is in stage 0, which no stage describes"):
        T2APolicy(net, G, LAYOUT, point=G.whole, stages=[T2AStage("execution", 2, "control", 0, slice(0, 1))]
                  ).select_action(x)
    bad = [list(x[0])]
    bad[0][3] = np.array([len(x[0][4]) + 1])
    with pytest.raises(ValueError, match=r"x\[0\] has num_nodes"):
        T2APolicy(net, G, LAYOUT, point=G.whole).select_action(bad)
    asym = [list(x[0])]
    asym[0][0] = x[0][0].clone()
    asym[0][0][1, -5] += 0.3                                  # leg 1's offset x: no longer symmetric
    with pytest.raises(AsymmetricDesignError, match=r"x\[0\] \(skel_trans\): is not symmetric at H_\{1,0\}"):
        T2APolicy(net, G, LAYOUT, point=G.whole).select_action(asym)
    T2APolicy(net, G, LAYOUT, point=G.whole, check=False).select_action(asym)  # check off: trusted
    with pytest.raises(ValueError, match="stages must have distinct codes"):
        T2APolicy(net, G, LAYOUT, stages=[T2AStage("a", 0, "control", 0, slice(0, 1))] * 2)
    with pytest.raises(ValueError, match=r"stages\[0\].kind must be"):
        T2APolicy(net, G, LAYOUT, stages=[T2AStage("a", 0, "design", 0, slice(0, 1))])
    with pytest.raises(ValueError, match="net has no action_dim"):
        T2APolicy(torch.nn.Linear(1, 1), G, LAYOUT)


def test_mixed_stages_given_one_designs_name_stage():
    """SymmetricDesignPolicy on a mixed-stage batch with one shared designs=: the error says to use Stage."""
    def mixed(states):
        return (None, torch.distributions.Normal(torch.zeros(5, 2), 1.0),
                torch.distributions.Categorical(logits=torch.zeros(18, 3)))

    policy = SymmetricDesignPolicy(mixed, AttributeLayout(vector=(0, 1)), extract=lambda o: (o[2], o[1]))
    designs, nm = from_t2a([["0", "1", "2", "3", "4"]], G)
    with pytest.raises(ValueError, match=r"skeleton=Stage\(designs, points, node_map\)"):
        policy(None, designs=designs, points=G.whole, node_map=nm)
    assert Stage(designs, G.whole, nm).node_map is nm
