"""DesignGraph: structure, attributes, conversions and skeleton actions (Core II)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
from symdesign.design import MAX_DEPTH
from symdesign.testing import strategies as sst


def test_design_graph():
    D = sd.DesignGraph(3, scalar_dim=2, vector_dim=3)
    assert D.nodes == ((0,), (1,), (2,)) and len(D) == 3
    assert D.add_child((1,)) == (1, 0)
    assert D.add_child((1, 0)) == (1, 0, 0)
    assert D.add_child((1,)) == (1, 1)
    assert D.add_child((0,)) == (0, 0)
    assert D.nodes == ((0,), (1,), (2,), (0, 0), (1, 0), (1, 1), (1, 0, 0))
    assert D.parent_indices().tolist() == [-1, -1, -1, 0, 1, 1, 4]
    assert D.depths().tolist() == [1, 1, 1, 2, 2, 2, 3]
    assert D.children((1,)) == ((1, 0), (1, 1))
    D.set_node((1, 1), scalars=[1.0, 2.0], vectors=[3.0, 4.0, 5.0])
    D.remove((1, 0))  # removes its subtree; (1, 1) becomes (1, 0)
    assert D.nodes == ((0,), (1,), (2,), (0, 0), (1, 0))
    np.testing.assert_array_equal(D.node_attributes((1, 0))[1], [3.0, 4.0, 5.0])
    D.remove((2,))  # root slots keep their index
    assert D.nodes == ((0,), (1,), (0, 0), (1, 0)) and (2,) not in D and (1, 0) in D
    assert D.add_slot(2) == (2,)
    assert "DesignGraph(n=3" in repr(D) and "(1, 0)" in D.summary()


def test_design_graph_errors():
    with pytest.raises(ValueError, match="n must be an int >= 1"):
        sd.DesignGraph(0)
    with pytest.raises(ValueError, match="vector_dim must be 2 or 3"):
        sd.DesignGraph(4, vector_dim=4)
    with pytest.raises(ValueError, match="scalar_dim"):
        sd.DesignGraph(4, scalar_dim=-1)
    D = sd.DesignGraph(2, scalar_dim=1, vector_dim=2)
    with pytest.raises(ValueError, match="torso"):
        D.add_child(())
    with pytest.raises(ValueError, match="address \\(0, 3\\) is not a node"):
        D.add_child((0, 3))
    with pytest.raises(TypeError, match="address must be a tuple"):
        D.remove(0)
    with pytest.raises(ValueError, match="already present"):
        D.add_slot(0)
    with pytest.raises(ValueError, match="j must be a slot index"):
        D.add_slot(5)
    with pytest.raises(ValueError, match="vectors must have shape \\(2, 2\\)"):
        D.set_attributes(vectors=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="scalars must be finite"):
        D.set_attributes(scalars=np.array([[np.nan], [0.0]]))
    with pytest.raises(ValueError, match="vectors must be finite"):
        D.set_node((0,), vectors=[np.inf, 0.0])
    with pytest.raises(ValueError, match="vectors must have shape \\(2,\\)"):
        D.set_node((0,), vectors=[0.0, 0.0, 0.0])


@given(sst.designs(n=st.integers(1, 7)))
def test_round_trips(D):
    assert sd.DesignGraph.from_dict(D.to_dict()) == D
    assert sd.DesignGraph.from_json(D.to_json()) == D
    assert sd.DesignGraph.from_dict(json.loads(json.dumps(D.to_dict()))) == D
    assert sd.DesignGraph.from_networkx(D.to_networkx()) == D
    assert D.copy() == D
    g = D.to_networkx()
    assert g.number_of_nodes() == len(D) + 1 and g.number_of_edges() == len(D)


@given(sst.designs(n=st.integers(1, 5)), st.lists(st.tuples(st.sampled_from(["add", "remove", "slot"]),
                                                           st.integers(0, 30)), max_size=12))
def test_structure_caches_follow_edits(D, edits):
    """``nodes``, ``index`` and ``parent_indices`` are cached; every edit of ``D`` or of its copy renews them and
    leaves the other's alone."""
    def fresh(G):  # the structure recomputed from scratch
        return sd.DesignGraph.from_dict(G.to_dict())

    E = D.copy()
    before = D.nodes
    for kind, k in edits:
        _ = E.nodes, E.parent_indices()  # fill the caches before each edit
        if kind == "slot":
            missing = [j for j in range(E.n) if (j,) not in E]
            if missing:
                E.add_slot(missing[k % len(missing)])
        elif len(E):
            a = E.nodes[k % len(E)]
            E.add_child(a) if kind == "add" else E.remove(a)
        F = fresh(E)
        assert E.nodes == F.nodes and len(E) == len(F)
        assert E.parent_indices().tolist() == F.parent_indices().tolist()
        assert [E.index(a) for a in E.nodes] == list(range(len(E)))
    assert D.nodes == before == fresh(D).nodes


def _stacked(G):
    """``(scalars, vectors)`` of every node from :meth:`node_attributes`, stacked in node order (the uncached way)."""
    rows = [G.node_attributes(a) for a in G.nodes]
    return (np.array([s for s, _ in rows]).reshape(len(G), G.scalar_dim),
            np.array([v for _, v in rows]).reshape(len(G), G.vector_dim))


def _check_attributes(G):
    s, v = _stacked(G)
    assert np.array_equal(G.scalars, s) and np.array_equal(G.vectors, v)
    assert G.scalars.dtype == G.vectors.dtype == np.float64
    out = G.scalars
    out += 1.0  # a copy: writing it leaves the design alone
    G.vectors[...] = 7.0
    assert np.array_equal(G.scalars, s) and np.array_equal(G.vectors, v)


@given(sst.designs(n=st.integers(1, 5), scalar_dim=2, vector_dim=3),
       st.lists(st.tuples(st.sampled_from(["add", "remove", "slot", "node", "all", "graft", "prune", "copy", "step",
                                           "dict", "pickle"]), st.integers(0, 30)), max_size=14))
def test_attribute_caches_follow_every_edit(D, edits):
    """``scalars`` and ``vectors`` are cached: after every mutator (and in copies, results of skeleton steps and
    round trips) they equal the nodes' attributes stacked afresh, and a caller writing them changes nothing."""
    import pickle

    rng = np.random.default_rng(len(edits))
    _ = D.scalars, D.vectors
    E, original = D.copy(), sd.DesignGraph.from_dict(D.to_dict())  # E shares D's filled caches
    for kind, k in edits:
        _ = E.scalars, E.vectors  # fill the caches before each edit
        nodes = E.nodes
        if kind == "slot":
            missing = [j for j in range(E.n) if (j,) not in E]
            if missing:
                E.add_slot(missing[k % len(missing)])
        elif kind == "node" and nodes:
            E.set_node(nodes[k % len(nodes)], scalars=rng.normal(size=2) if k % 3 else None, vectors=rng.normal(size=3))
        elif kind == "all":
            E.set_attributes(scalars=rng.normal(size=(len(E), 2)),
                             vectors=None if k % 2 else rng.normal(size=(len(E), 3)))
        elif kind == "graft":
            E.set_subtree((k % E.n,), sd.DesignNode(rng.normal(size=2), rng.normal(size=3),
                                                    (sd.DesignNode(rng.normal(size=2), rng.normal(size=3)),)))
        elif kind == "prune" and nodes:
            E.set_subtree(nodes[k % len(nodes)], None)
        elif kind == "copy":
            F = E.copy()
            F.set_attributes(scalars=np.zeros((len(F), 2)), vectors=np.zeros((len(F), 3)))  # the copy's own
            _check_attributes(F)
        elif kind == "step":
            E = sd.apply_skeleton_actions(E, rng.integers(0, 3, size=len(E)), max_depth=4, max_children=2)
        elif kind == "dict":
            E = sd.DesignGraph.from_dict(E.to_dict())
        elif kind == "pickle":
            F = pickle.loads(pickle.dumps(E))
            assert F == E and F.nodes == E.nodes and F.group is E.group
            _check_attributes(F)
            if len(F):
                F.set_node(F.nodes[0], vectors=[9.0, 9.0, 9.0])
                assert not np.array_equal(F.vectors, E.vectors)
        elif nodes:
            a = nodes[k % len(nodes)]
            E.add_child(a) if kind == "add" else E.remove(a)
        _check_attributes(E)
    assert D == original  # edits of the copy never reach D
    _check_attributes(D)


def test_from_dict_errors():
    with pytest.raises(ValueError, match="parent \\(0,\\) is not"):
        sd.DesignGraph.from_dict({"n": 2, "nodes": [{"address": [0, 0]}]})
    with pytest.raises(ValueError, match="compact"):
        sd.DesignGraph.from_dict({"n": 2, "nodes": [{"address": [0]}, {"address": [0, 1]}]})
    with pytest.raises(ValueError, match="out of range"):
        sd.DesignGraph.from_dict({"n": 2, "nodes": [{"address": [3]}]})
    with pytest.raises(ValueError, match="missing the key 'nodes'"):
        sd.DesignGraph.from_dict({"n": 2})


@given(sst.designs(n=st.integers(1, 6)), st.data())
def test_node_order_and_permutation(D, data):
    nodes = D.nodes
    assert list(nodes) == sorted(nodes, key=lambda a: (len(a), a))
    caller = data.draw(st.permutations(nodes))
    p = D.permutation_from(caller)
    x_caller = np.arange(len(caller))  # any per-node data in the caller's order
    x_lib = x_caller[p]
    assert [caller[i] for i in x_lib] == list(nodes)
    assert (x_lib[np.argsort(p)] == x_caller).all()


def test_skeleton_actions():
    A, N, Dl = sd.SkeletonAction.ADD_JOINT, sd.SkeletonAction.NO_CHANGE, sd.SkeletonAction.DEL_JOINT
    D = sd.DesignGraph(2)
    D = sd.apply_skeleton_actions(D, [A, A])
    D = sd.apply_skeleton_actions(D, [A, N, N, A])  # (0,) gets a 2nd child, (1, 0) a child
    assert D.nodes == ((0,), (1,), (0, 0), (0, 1), (1, 0), (1, 0, 0))
    D2 = sd.apply_skeleton_actions(D, [Dl, N, Dl, N, Dl, Dl])  # only leaves go; root slots stay
    assert D2.nodes == ((0,), (1,), (0, 0), (1, 0))
    D3 = sd.apply_skeleton_actions(D2, [N, N, Dl, Dl], delete_root_slots=True)
    assert D3.nodes == ((0,), (1,))
    assert sd.apply_skeleton_actions(D3, [Dl, N], delete_root_slots=True).nodes == ((1,),)
    limited = sd.apply_skeleton_actions(D, [A] * 6, max_depth=2, max_children=2)
    assert limited.nodes == ((0,), (1,), (0, 0), (0, 1), (1, 0), (1, 1), (1, 0, 0))
    mask = sd.skeleton_action_mask(D, max_depth=3, max_children=2)
    assert mask[:, 1].tolist() == [False, True, True, True, True, False]
    assert mask[:, 2].tolist() == [False, False, True, True, False, True]


def _mask_by_loop(D, max_depth, max_children, delete_root_slots):
    """The action mask by the definition, node by node (the reference for the memoised one)."""
    out = np.ones((len(D), 3), dtype=bool)
    for i, a in enumerate(D.nodes):
        kids = len(D.children(a))
        depth_ok = len(a) < min(MAX_DEPTH, MAX_DEPTH if max_depth is None else max_depth)
        out[i, 1] = depth_ok and (max_children is None or kids < max_children)
        out[i, 2] = kids == 0 and (delete_root_slots or len(a) > 1)
    return out


@given(sst.designs(n=st.integers(1, 6), max_depth=4, max_children=3), st.sampled_from([None, 0, 1, 2, 3, 5]),
       st.sampled_from([None, 0, 1, 2, 4]), st.booleans())
def test_skeleton_action_mask_is_the_definition(D, max_depth, max_children, delete_root_slots):
    """The mask (memoised per skeleton and limits) equals the node-by-node definition, for the design and for a
    copy and a rebuild of it; every call returns a fresh array, so a caller writing it changes no later call."""
    ref = _mask_by_loop(D, max_depth, max_children, delete_root_slots)
    for G in (D, D.copy(), sd.DesignGraph.from_dict(D.to_dict())):
        mask = sd.skeleton_action_mask(G, max_depth, max_children, delete_root_slots)
        assert mask.dtype == bool and mask.shape == (len(D), 3) and np.array_equal(mask, ref)
        mask[...] = False
    assert np.array_equal(sd.skeleton_action_mask(D, max_depth, max_children, delete_root_slots), ref)
    if len(D):
        E = D.copy()
        E.add_child(E.nodes[-1])  # another skeleton: its own mask
        assert np.array_equal(sd.skeleton_action_mask(E, max_depth, max_children, delete_root_slots),
                              _mask_by_loop(E, max_depth, max_children, delete_root_slots))


def test_skeleton_actions_errors():
    D = sd.DesignGraph(2)
    with pytest.raises(ValueError, match="actions must have shape \\(2,\\)"):
        sd.apply_skeleton_actions(D, [0, 0, 0])
    with pytest.raises(ValueError, match="actions must be 0, 1 or 2"):
        sd.apply_skeleton_actions(D, [0, 3])
    with pytest.raises(TypeError, match="actions must be integers"):
        sd.apply_skeleton_actions(D, [0.5, 0])
    with pytest.raises(TypeError, match="design must be a DesignGraph"):
        sd.apply_skeleton_actions("D", [0, 0])
