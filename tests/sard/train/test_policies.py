"""The GNN towers, the joint-specialised MLP and the symmetric design heads of :mod:`sard.policies`."""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest
import torch

import symdesign as sd
from sard.policies import (
    NODE_INPUT_DIM,
    Agent,
    EpisodeStage,
    JointMLP,
    design_states,
    squash_attributes,
)
from sard.sampler import initial_design, point_input

G = sd.Dihedral(4)
SPACE = sd.SymmetrySpace(G, K=3)


def make_agent(max_nodes: int = 12) -> Agent:
    torch.manual_seed(0)
    return Agent(NODE_INPUT_DIM, 16, len(sd.point_features(G.trivial, dtype=torch.float32)), max_nodes)


def _deleted_pipeline_point_features(point: sd.Point, group: sd.Dihedral) -> torch.Tensor:
    """The pipeline's own encoding before it used the core's (``sard.policies.point_features``, deleted), verbatim:
    the reference the committed runs were trained with."""
    subgroups = group.subgroups()
    lower, upper, t = sd.point_endpoints(point)
    out = torch.zeros(2 * len(subgroups) + 1)
    out[subgroups.index(lower)] = 1.0
    out[len(subgroups) + subgroups.index(upper)] = 1.0
    out[-1] = float(t)
    return out


@pytest.mark.parametrize("layout", ["plus", "cross"])
@pytest.mark.parametrize("n", [1, 2, 3, 4, 6, 12])
def test_the_point_input_is_bitwise_the_deleted_pipeline_encoding(n: int, layout: str) -> None:
    """One point encoding (the core's :func:`symdesign.point_features`, built in torch): the policy's point input
    is bit for bit what the pipeline computed before, so committed runs reproduce."""
    for K in (1, 3, 4):
        space = sd.SymmetrySpace(sd.Dihedral(n, layout), K=K)
        for point in space.points:
            new, old = point_input(point, space)[1], _deleted_pipeline_point_features(point, space.group)
            assert new.dtype == old.dtype == torch.float32 and new.shape == old.shape
            assert torch.equal(new.view(torch.int32), old.view(torch.int32)), (n, K, point)
            numpy64 = torch.from_numpy(sd.point_features(point)).to(torch.float32)  # t rounded once either way
            assert torch.equal(numpy64.view(torch.int32), new.view(torch.int32))


def test_point_features_refuses_a_non_floating_dtype() -> None:
    for bad in (torch.int64, torch.bool, "int32", np.complex64):
        with pytest.raises(TypeError, match="dtype must be a floating numpy or torch dtype"):
            sd.point_features(G.trivial, dtype=bad)
    assert sd.point_features(G.trivial, dtype=torch.float64).dtype == torch.float64


def test_joint_mlp_is_one_mlp_per_node_index() -> None:
    torch.manual_seed(0)
    mlp = JointMLP(5, (7, 3), num_index=4)
    x = torch.randn(6, 4, 5)
    out = mlp(x)
    for p in range(4):
        h = x[:, p]
        for w, b in zip(mlp.weights, mlp.biases):
            h = torch.tanh(h @ w[p] + b[p])
        torch.testing.assert_close(out[:, p], h)


def test_padding_rows_do_not_change_real_outputs() -> None:
    agent = make_agent()
    D = initial_design(4)
    D = sd.apply_skeleton_actions(D, [1, 0, 0, 0])
    point = sd.point_features(G.trivial, dtype=torch.float32)
    small = design_states([D], EpisodeStage.SKELETON, point, max_nodes=12, global_dim=16)
    other = initial_design(4)
    both = design_states([D, sd.apply_skeleton_actions(other, [1, 1, 1, 1])], EpisodeStage.SKELETON, point, 12, 16)
    torch.testing.assert_close(agent.value(small), agent.value(both)[:1])


@pytest.mark.parametrize("name", ["H_4", "K_0", "H_{2,0}", "H_1", "H_4->K_0@1/3", "K_0->H_{2,0}@2/3"])
def test_design_heads_build_symmetric_in_range_designs(name: str) -> None:
    agent = make_agent()
    point = SPACE.point(name)
    vec = sd.point_features(point, dtype=torch.float32)
    torch.manual_seed(1)
    designs = [initial_design(4) for _ in range(6)]
    with torch.no_grad():
        for _ in range(3):
            st = design_states(designs, EpisodeStage.SKELETON, vec, 12, 16)
            mask = torch.from_numpy(np.concatenate([sd.skeleton_action_mask(D, 3, 1) for D in designs]))
            dd = agent.design_distributions(st, designs, point, mask)
            a = dd.skeleton.sample()
            assert bool(mask[torch.arange(len(a)), a].all())
            designs = [sd.apply_skeleton_actions(D, x, 3, 1) for D, x in zip(designs, dd.split(a))]
        st = design_states(designs, EpisodeStage.ATTRIBUTE, vec, 12, 16)
        dd = agent.design_distributions(st, designs, point)
        attrs = squash_attributes(dd.attributes.apply(dd.attributes.sample()))
    lower = sd.point_endpoints(point)[0]
    for D, x in zip(designs, dd.split(attrs)):
        assert x.abs().max() <= 1 and bool((x[:, 3:5].norm(dim=1) < 1).all())
        D.set_attributes(scalars=x[:, :3].double().numpy(), vectors=x[:, 3:].double().numpy())
        assert sd.is_symmetric(D, lower, atol=1e-6)


def test_design_log_prob_counts_each_orbit_once() -> None:
    agent = make_agent()
    point = G.whole  # one orbit of root slots: one categorical term per design
    designs = [initial_design(4)]
    st = design_states(designs, EpisodeStage.SKELETON, sd.point_features(point, dtype=torch.float32), 12, 16)
    dd = agent.design_distributions(st, designs, point)
    a = dd.skeleton.sample()
    total = dd.batch.sum_per_design(dd.skeleton.log_prob(a))
    h = agent.features(agent.skeleton_tower, st)[st.limb_rows()]
    base = torch.distributions.Categorical(logits=agent.skeleton_head(h))
    torch.testing.assert_close(total, base.log_prob(a)[:1])


def test_squash_commutes_with_the_group() -> None:
    rng = np.random.default_rng(0)
    z = torch.as_tensor(rng.normal(size=(50, 6)) * 3, dtype=torch.float64)
    for g in G.elements:
        M = torch.tensor(np.array(g.matrix), dtype=torch.float64)
        Q = torch.eye(6, dtype=torch.float64)
        Q[3:5, 3:5] = M
        torch.testing.assert_close(squash_attributes(z @ Q.T), squash_attributes(z) @ Q.T)


def _every_row_adjacency(states):
    """The adjacency over all ``B * P`` rows of the dense layout, padding included (the towers' input before they
    left padding out): the reference of the test below."""
    import warnings

    B, P = states.mask.shape
    N, e = B * P, states.edges
    valid = e[:, 0] >= 0
    offset = (torch.arange(B) * P).unsqueeze(1)
    src, dst = (e[:, 0] + offset)[valid], (e[:, 1] + offset)[valid]
    row, col = torch.cat([src, dst]), torch.cat([dst, src])
    order = torch.argsort(row * N + col)
    crow = torch.zeros(N + 1, dtype=torch.int64)
    crow[1:] = torch.cumsum(torch.bincount(row, minlength=N), 0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return torch.sparse_csr_tensor(crow, col[order], torch.ones(len(row)), size=(N, N), check_invariants=False)


def test_the_towers_compute_real_rows_only_and_each_is_bit_for_bit_the_same():
    from sard.config import TrainConfig
    from sard.sampler import Sampler
    from sard.train import make_agent as make_train_agent

    cfg = TrainConfig(num_envs=6, batch_size=300, minibatch_size=300, max_episode_steps=15)
    torch.manual_seed(0)
    agent = make_train_agent(cfg)
    sampler = Sampler(cfg, agent)
    batch = sampler.collect(SPACE.point("H_{2,0}"), seed=0)
    sampler.close()
    states = batch.states  # control and design states of designs of several sizes, as PPO reads them
    assert set(states.stage.tolist()) == {0, 1, 2} and not bool(states.mask.all())
    with torch.no_grad():
        for tower in (agent.skeleton_tower, agent.attribute_tower, agent.control_tower, agent.value_tower):
            fast = agent.features(tower, states)
            every = tower(agent.inputs(states), _every_row_adjacency(states))
            assert torch.equal(fast[states.mask], every[states.mask])
    grads = []
    for out in (agent.features(agent.value_tower, states),
                agent.value_tower(agent.inputs(states), _every_row_adjacency(states))):
        agent.zero_grad()
        out[states.mask].sum().backward()
        grads.append([p.grad.clone() for p in agent.value_tower.parameters()])
    for a, b in zip(*grads):  # the gradients agree to float32 rounding (sums over fewer rows, in other blocks)
        torch.testing.assert_close(a, b, rtol=1e-4, atol=1e-4)


def test_graph_conv_is_torch_geometrics_bit_for_bit(monkeypatch):
    """The towers' own GraphConv against torch_geometric's (a dev dependency, for this test only): a seeded agent
    has the same parameters, and gives the same outputs and gradients on a sampled batch, bit for bit."""
    import warnings

    from sard import policies
    from sard.config import TrainConfig
    from sard.sampler import Sampler
    from sard.train import make_agent as make_train_agent

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from torch_geometric.nn import GraphConv as TorchGeometricGraphConv
    cfg = TrainConfig(num_envs=4, batch_size=200, minibatch_size=200, max_episode_steps=15)
    torch.manual_seed(0)
    ours = make_train_agent(cfg)
    after_ours = torch.rand(1)
    with monkeypatch.context() as m:
        m.setattr(policies, "GraphConv", TorchGeometricGraphConv)
        torch.manual_seed(0)
        theirs = make_train_agent(cfg)
        after_theirs = torch.rand(1)
    assert torch.equal(after_ours, after_theirs)  # the same draws from torch's generator
    assert isinstance(theirs.value_tower.convs[0], TorchGeometricGraphConv)
    assert ours.state_dict().keys() == theirs.state_dict().keys()
    assert all(torch.equal(v, theirs.state_dict()[k]) for k, v in ours.state_dict().items())
    sampler = Sampler(cfg, ours)
    batch = sampler.collect(SPACE.point("K_0"), seed=0)
    sampler.close()
    states = batch.states
    grads = []
    for agent in (ours, theirs):
        agent.zero_grad()
        outs = [agent.features(t, states) for t in (agent.skeleton_tower, agent.attribute_tower,
                                                      agent.control_tower, agent.value_tower)]
        sum(o[states.mask].sum() for o in outs).backward()
        grads.append(([o.detach() for o in outs], [p.grad for p in agent.parameters() if p.grad is not None]))
    (out_a, grad_a), (out_b, grad_b) = grads
    assert all(torch.equal(a, b) for a, b in zip(out_a, out_b))
    assert len(grad_a) == len(grad_b) > 0 and all(torch.equal(a, b) for a, b in zip(grad_a, grad_b))


def test_graph_conv_edge_index_and_adjacency_agree():
    from sard.policies import GraphConv

    torch.manual_seed(0)
    conv = GraphConv(3, 4)
    h = torch.randn(3, 3)
    edges = torch.tensor([[0, 1, 0, 2], [1, 0, 2, 0]])  # torso 0 with children 1 and 2, both ways
    adj = torch.sparse_coo_tensor(edges, torch.ones(4), (3, 3), check_invariants=True).to_sparse_csr()
    torch.testing.assert_close(conv(h, edges), conv(h, adj))
    torch.testing.assert_close(conv(h, edges)[1], conv.lin_rel(h[0]) + conv.lin_root(h[1]))


def test_the_graph_of_a_batch_is_reused_only_while_it_is_the_same():
    from sard.policies import adjacency, real_rows

    agent = make_agent(max_nodes=6)
    designs = [initial_design(4) for _ in range(3)]
    designs[1].add_child((0,))

    def states_of(ds: list[sd.DesignGraph]):
        return design_states(ds, EpisodeStage.SKELETON, torch.zeros(1), max_nodes=6, global_dim=16)

    states = states_of(designs)
    first = agent.graph(states)
    again = agent.graph(states_of(designs))  # equal tensors, other objects
    assert again[0] is first[0] and again[1] is first[1]  # nothing rebuilt
    other = states_of([designs[1], designs[0], designs[2]])  # the same shapes, other graphs
    adj, rows = agent.graph(other)
    assert torch.equal(adj.to_dense(), adjacency(other).to_dense()) and torch.equal(rows, real_rows(other))
    assert not torch.equal(rows, first[1])
    other.edges[:] = -1  # a caller's in-place edit of the tensors it passed is seen: never a stale graph
    other.mask[:, 1:] = False
    adj, rows = agent.graph(other)
    assert torch.equal(rows, real_rows(other)) and adj.to_dense().shape == (3, 3)
    assert torch.equal(adj.to_dense(), torch.zeros(3, 3))
    fresh = make_agent(max_nodes=6)
    assert "_graph_cache" not in vars(fresh)  # a class default: agents pickled before it unpickle without one
    assert torch.equal(pickle.loads(pickle.dumps(fresh)).graph(states)[1], first[1])
    # an agent that holds a graph (a sparse CSR tensor, which neither pickles nor deep-copies) still travels to
    # worker processes and copies, without it
    for twin in (pickle.loads(pickle.dumps(agent)), copy.deepcopy(agent)):
        assert "_graph_cache" not in vars(twin) and torch.equal(twin.graph(states)[1], first[1])
    assert "_graph_cache" in vars(agent)


def test_design_states() -> None:
    """The batched build equals, bit for bit, each design's rows built on their own from the observation module's
    per-design functions (static columns, slot directions, edges), padding rows zero and edges -1."""
    from sard.observations import NODE_DIM, edge_index, static_node_features
    from sard.policies import slot_directions

    rng = np.random.default_rng(0)
    designs = []
    for n in (4, 4, 3, 4, 2):
        D = initial_design(n)
        for _ in range(int(rng.integers(0, 6))):
            D.add_child(D.nodes[int(rng.integers(len(D)))])
        D.set_attributes(scalars=rng.normal(size=(len(D), 3)), vectors=rng.normal(size=(len(D), 3)))
        designs.append(D)
    designs[2].remove((1,))  # a root slot left empty
    point = torch.arange(3.0)
    st = design_states(designs, EpisodeStage.ATTRIBUTE, point, max_nodes=10, global_dim=5)
    assert st.nodes.dtype == torch.float32 and st.nodes.shape == (5, 11, NODE_INPUT_DIM)
    for b, D in enumerate(designs):
        N = len(D)
        want = np.zeros((11, NODE_INPUT_DIM), dtype=np.float32)
        want[:N + 1, :NODE_DIM] = static_node_features(D)
        want[:N + 1, NODE_DIM:] = slot_directions(D)
        assert np.array_equal(st.nodes[b].numpy(), want)
        assert st.mask[b].tolist() == [True] * (N + 1) + [False] * (10 - N)
        edges = np.full((2, 10), -1)
        edges[:, :N] = edge_index(D)
        assert np.array_equal(st.edges[b].numpy(), edges)
    assert st.stage.tolist() == [EpisodeStage.ATTRIBUTE] * 5 and torch.equal(st.point, point.expand(5, -1))
    assert torch.equal(st.global_features, torch.zeros(5, 5))
    assert design_states([], EpisodeStage.SKELETON, point, 10, 5).nodes.shape == (0, 11, NODE_INPUT_DIM)


def test_design_states_errors() -> None:
    big = initial_design(4)
    for _ in range(3):
        big.add_child((0,))
    with pytest.raises(ValueError, match=r"designs\[1\] has 7 nodes, more than max_nodes = 6"):
        design_states([initial_design(4), big], EpisodeStage.SKELETON, torch.zeros(1), 6, 1)
    with pytest.raises(ValueError, match="designs must share their attribute dimensions"):
        design_states([initial_design(4), sd.DesignGraph(4, 3, 2)], EpisodeStage.SKELETON, torch.zeros(1), 6, 1)
