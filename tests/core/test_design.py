"""DesignGraph: structure, attributes, conversions and skeleton actions (Core II)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import symdesign as sd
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
