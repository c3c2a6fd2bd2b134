"""MultiSymmetrySpace: Dih_n for several n in one search, joined where subgroups act by the same matrices."""

from __future__ import annotations

import itertools
import json
import pickle

import networkx as nx
import numpy as np
import pytest

import symdesign as sd
from symdesign.multispace import DihedralUnion, matrix_set_key, space_from_key

NS = [(2, 4), (3, 6), (3, 4, 5)]


def brute_matrix_set(H: sd.Subgroup) -> frozenset:
    """The subgroup's 2x2 matrices, rounded, as a set."""
    mats = H.group.matrices()[H.element_indices]
    return frozenset(tuple(np.round(m, 9).ravel() + 0.0) for m in mats)


def brute_joins(ns: tuple[int, ...], layout: str) -> set[frozenset[str]]:
    """Every pair of subgroups of different n with equal matrix sets, by point name."""
    subs = [(n, H) for n in ns for H in sd.Dihedral(n, layout).subgroups()]
    return {frozenset((f"Dih_{a}:{H.name}", f"Dih_{b}:{J.name}"))
            for (a, H), (b, J) in itertools.combinations(subs, 2)
            if a != b and brute_matrix_set(H) == brute_matrix_set(J)}


@pytest.mark.parametrize("layout", ["plus", "cross"])
@pytest.mark.parametrize("ns", NS, ids=str)
def test_joins_match_brute_force_matrix_sets(ns, layout):
    S = sd.MultiSymmetrySpace(ns, K=2, layout=layout)
    joins = {frozenset((a.name, b.name)) for a, b, j in S.graph.edges(data="join") if j}
    assert joins == brute_joins(ns, layout)
    for H in S.group.subgroups():
        assert {frozenset((H.name, J.name)) for J in S.joined(H)} == {p for p in joins if H.name in p}


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 6, 12])
def test_matrix_set_key_is_faithful_within_one_group(n):
    subs = sd.Dihedral(n).subgroups()
    keys = [matrix_set_key(H) for H in subs]
    sets = [brute_matrix_set(H) for H in subs]
    assert len(set(keys)) == len(set(sets)) == len(subs)


def test_expected_joins():
    assert len(sd.MultiSymmetrySpace((2, 4), K=1).joins) == 5  # Dih_2 sits inside Dih_4 geometrically
    assert len(sd.MultiSymmetrySpace((3, 6), K=1).joins) == 6  # and Dih_3 inside Dih_6
    S = sd.MultiSymmetrySpace((3, 4, 5), K=1)
    assert [[p.name for p in c] for c in S.joins] == [["Dih_3:H_3", "Dih_4:H_4", "Dih_5:H_5"],
                                                      ["Dih_3:K_0", "Dih_4:K_0", "Dih_5:K_0"]]
    for n in (3, 4, 5):  # the whole group matches no other n
        assert S.joined(S.point(f"Dih_{n}:H_{{1,0}}")) == ()


@pytest.mark.parametrize("K", [1, 3])
def test_neighbours_are_own_space_plus_joins_and_symmetric(K):
    S = sd.MultiSymmetrySpace((3, 4, 5), K=K)
    undirected = S.graph.to_undirected()
    for p in S.points:
        nb = S.neighbors(p)
        assert p in nb
        assert nb == {p, *undirected.neighbors(p)}
        assert {q.local for q in nb if q.n == p.n} == S.spaces[p.n].neighbors(p.local)
        assert {q for q in nb if q.n != p.n} == set(S.joined(p))
        assert all(p in S.neighbors(q) for q in nb)
    assert nx.is_connected(undirected)


def test_points_and_names_are_unique_and_parse_back():
    S = sd.MultiSymmetrySpace((3, 4, 5), K=3, layout="cross")
    names = [p.name for p in S.points]
    assert len(set(names)) == len(names) == sum(len(s.points) for s in S.spaces.values())
    assert all(S.point(name) == p for name, p in zip(names, S.points))
    assert S.point(" Dih_4 : H_4 -> K_0 @ 2/3 ") == S.point("Dih_4:H_4->K_0@2/3")
    assert S.group.trivial == S.point("Dih_3:H_3") and S.group.subgroup("Dih_5:K_0") == S.point("Dih_5:K_0")


def test_multipoint_carries_its_group_and_pickles():
    S = sd.MultiSymmetrySpace((3, 4), K=3)
    p = S.point("Dih_4:K_0->H_{2,0}@1/3")
    assert (p.n, p.group, sd.effective_order(p.local)) == (4, sd.Dihedral(4), 2 + 2 / 3)
    assert pickle.loads(pickle.dumps(p)) == p
    assert pickle.loads(pickle.dumps(S.group)) is S.group is DihedralUnion([3, 4])
    assert p != p.local and hash(sd.MultiPoint(p.local)) == hash(p)
    with pytest.raises(AttributeError, match="immutable"):
        p.local = p.local


def landscape(S: sd.MultiSymmetrySpace, target: sd.MultiPoint):
    """A reward that rises towards ``target``: minus the number of space steps to it."""
    dist = nx.single_source_shortest_path_length(S.graph.to_undirected(), target)
    return lambda p: -float(dist[p])


@pytest.mark.parametrize("estimator", ["latest", "trend"])
def test_search_from_dih3_reaches_the_best_point_in_another_lattice(estimator):
    S = sd.MultiSymmetrySpace((3, 4, 5), K=3)
    target = S.point("Dih_4:H_{2,0}")  # exists only in Dih_4
    reward = landscape(S, target)
    search = sd.SymmetrySearch(S, epsilon=0.05, seed=0, estimator=estimator)
    assert search.current == S.point("Dih_3:H_3")
    for _ in range(200):
        search.report(search.current, reward(search.current))
        search.step()
    assert search.current == target and search.best() == target
    assert {rec.point.n for rec in search.history} >= {3, 4}


@pytest.mark.parametrize("candidates", ["subgroups", "points"])
def test_unstructured_candidates_cover_every_n(candidates):
    S = sd.MultiSymmetrySpace((3, 4, 5), K=3)
    search = sd.SymmetrySearch(S, candidates=candidates)
    expected = S.group.subgroups() if candidates == "subgroups" else S.points
    assert set(search.candidates()) == set(expected)


@pytest.mark.parametrize("estimator", ["latest", "neighbours"])
def test_state_round_trip(estimator):
    S = sd.MultiSymmetrySpace((3, 4, 5), K=3, layout="cross")
    reward = landscape(S, S.point("Dih_5:H_1"))
    a = sd.SymmetrySearch(S, epsilon=0.3, seed=1, estimator=estimator)

    def advance(s: sd.SymmetrySearch, steps: int) -> list:
        out = []
        for _ in range(steps):
            s.report(s.current, reward(s.current))
            for p in s.evaluation_due():
                s.report_evaluation(p, reward(p))
            out.append(s.step())
        return out

    advance(a, 15)
    state = json.loads(json.dumps(a.state_dict()))
    assert state["space"] == {"group": {"family": "dihedral_union", "ns": [3, 4, 5], "layout": "cross"}, "K": 3}
    b = sd.SymmetrySearch.from_state_dict(state)
    assert isinstance(b.space, sd.MultiSymmetrySpace) and (b.space.ns, b.space.K, b.space.layout) == (
        S.ns, S.K, S.layout)
    assert b.history == a.history and b.current == a.current
    assert advance(a, 20) == advance(b, 20)
    c = sd.SymmetrySearch(S, seed=7)
    c.load_state_dict(state)
    assert c.state_dict() == state
    with pytest.raises(ValueError, match="not this search's"):
        sd.SymmetrySearch(sd.MultiSymmetrySpace((3, 4), K=3, layout="cross")).load_state_dict(state)


def test_space_from_key():
    assert repr(space_from_key(sd.Dihedral(4).key, 2)) == "SymmetrySpace(Dihedral(4), K=2)"
    with pytest.raises(ValueError, match=r"key must have the keys \['family', 'layout', 'ns'\]"):
        space_from_key({"family": "dihedral_union", "ns": [3, 4]}, 2)


def test_features_fixed_size_distinct_and_shared_across_joins():
    S = sd.MultiSymmetrySpace((3, 4, 5), K=3)
    feats = np.stack([sd.multi_point_features(p, S) for p in S.points])
    assert feats.shape == (len(S.points), len(S.ns) + 2 * len(S.matrix_sets) + 1) and feats.dtype == np.float32
    assert len({row.tobytes() for row in feats}) == len(S.points)
    for p, row in zip(S.points, feats):
        assert row[:3].tolist() == [float(n == p.n) for n in S.ns]
        assert row[3:-1].sum() == 2 and row[-1] == pytest.approx(float(sd.point_endpoints(p.local)[2]))
    for members in S.joins:
        rows = [sd.multi_point_features(p, S) for p in members]
        assert all((r[3:] == rows[0][3:]).all() for r in rows)
    with pytest.raises(TypeError, match="space must be a MultiSymmetrySpace"):
        sd.multi_point_features(S.points[0], sd.SymmetrySpace(sd.Dihedral(3)))


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"ns": ()}, ValueError, "ns must name at least one n"),
    ({"ns": (3, 4, 3)}, ValueError, r"ns must not repeat an n, got \[3, 4, 3\] \(repeated: \[3\]\)"),
    ({"ns": (3, 4.0)}, TypeError, r"ns\[1\]"),
    ({"ns": (3, True)}, TypeError, r"ns\[1\]"),
    ({"ns": (0, 3)}, ValueError, r"ns\[0\]"),
    ({"ns": "345"}, TypeError, "ns must be a tuple or list"),
    ({"ns": 4}, TypeError, "ns must be a tuple or list"),
    ({"K": 0}, ValueError, "K"),
    ({"K": 1.5}, TypeError, "K"),
    ({"layout": "diagonal"}, ValueError, "layout must be one of"),
])
def test_bad_arguments(kwargs, error, match):
    with pytest.raises(error, match=match):
        sd.MultiSymmetrySpace(**kwargs)


@pytest.mark.parametrize(("name", "error", "match"), [
    ("K_0", ValueError, "name must be '<group>:<point>'"),
    ("Dih_6:K_0", ValueError, r"names Dih_6, which is not in this space's ns = \(3, 4, 5\)"),
    ("Dih_4:K_7", ValueError, "is not a subgroup of Dihedral"),
    ("Dih_4:H_4->K_0@1/2", ValueError, "not a multiple of 1/K = 1/3"),
    ("Dih_4:H_4->H_1@1/3", ValueError, "covering pair"),
    (4, TypeError, "name must be a str"),
])
def test_bad_names(name, error, match):
    with pytest.raises(error, match=match):
        sd.MultiSymmetrySpace((3, 4, 5), K=3).point(name)


def test_check_point_rejects_foreign_points():
    S = sd.MultiSymmetrySpace((3, 4), K=3)
    with pytest.raises(TypeError, match="must be a MultiPoint"):
        S.check_point(sd.Dihedral(4).subgroup("K_0"))
    with pytest.raises(ValueError, match="lives in Dihedral\\(4, layout='cross'\\)"):
        S.check_point(sd.MultiPoint(sd.Dihedral(4, "cross").trivial))
    with pytest.raises(TypeError, match="start must be a MultiPoint"):
        sd.SymmetrySearch(S, start=sd.Dihedral(3).trivial)
    with pytest.raises(TypeError, match="local must be a Subgroup or a Midpoint"):
        sd.MultiPoint("K_0")


def test_renderings_show_the_joins():
    S = sd.MultiSymmetrySpace((3, 4, 5), K=2)
    text = S.to_text()
    assert "Dih_3:K_0 = Dih_4:K_0 = Dih_5:K_0" in text and text.count("SymmetrySpace(Dihedral(") == 3
    dot = S.to_dot()
    assert dot.count("subgraph cluster_") == 3 and dot.count("style=dashed") == 6
    assert dot.count(" -> ") == S.graph.number_of_edges()


@pytest.mark.parametrize(("n", "m"), [(2, 4), (3, 6), (4, 6), (6, 9), (4, 8), (5, 7), (12, 8)])
def test_joins_between_two_n_are_the_subgroups_of_dih_gcd(n, m):
    S = sd.MultiSymmetrySpace((n, m), K=1)
    assert len(S.joins) == len(sd.Dihedral(np.gcd(n, m)).subgroups())
