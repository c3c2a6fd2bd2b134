"""The core's input validation across modules: bounded inputs, deep designs, numbers that are not bools, complex
inputs, search checkpoints, plus a hypothesis suite over ``DesignGraph.from_dict`` and
``SymmetrySearch.load_state_dict`` whose only allowed outcomes are success or a ValueError / TypeError naming the
field."""

from __future__ import annotations

import copy
import json
import math
import time
import tracemalloc

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import symdesign as sd
from symdesign.design import MAX_ATTRIBUTE_DIM, MAX_DEPTH
from symdesign.detect import MAX_CHECKS
from symdesign.groups import MAX_N
from symdesign.lattice import MAX_K, MAX_POINTS, dihedral_space_size
from symdesign.multispace import MAX_NS


def _chain(depth: int, n: int = 2, vector_dim: int = 2) -> sd.DesignGraph:
    """A design whose slot 0 carries a chain reaching ``depth``, built without recursion (from_dict)."""
    nodes = [{"address": [j], "scalars": [], "vectors": [0.0] * vector_dim} for j in range(n)]
    nodes += [{"address": [0] + [0] * (d - 1), "scalars": [], "vectors": [0.1 * d] * vector_dim}
              for d in range(2, depth + 1)]
    return sd.DesignGraph.from_dict({"n": n, "scalar_dim": 0, "vector_dim": vector_dim, "nodes": nodes})


# ------------------------------------------------------------------------------------------ 5. large n
@pytest.mark.parametrize("call", [
    lambda: sd.Dihedral(2**61),
    lambda: sd.Dihedral(2**61).trivial,
    lambda: sd.divisors(2**61),
    lambda: sd.prime_factors(2**61 - 1),
    lambda: sd.DesignGraph(2**61),
    lambda: sd.SymmetrySearch(sd.SymmetrySpace(sd.Dihedral(2305843009213693952))),
])
def test_huge_n_is_refused_at_once_naming_n_and_the_bound(call):
    start = time.perf_counter()
    with pytest.raises(ValueError, match=rf"n must be an int <= {MAX_N}"):
        call()
    assert time.perf_counter() - start < 1.0


def test_the_largest_supported_group_answers_single_lookups_without_enumerating():
    start = time.perf_counter()
    G = sd.Dihedral(MAX_N - 1)  # 65535 = 3 * 5 * 17 * 257
    assert G.trivial.order == 1 and G.whole.order == 2 * G.n
    assert G.subgroup("K_3").order == 2 and G.subgroup("H_{5,2}").order == 2 * G.n // 5
    assert G.element(3, 1) == G.reflection(3) and G.identity.is_identity
    assert time.perf_counter() - start < 0.5


def test_permutations_of_a_large_group_are_computed_on_demand():
    G = sd.Dihedral(20000)
    with pytest.raises(ValueError, match="permutations"):
        G.permutations()
    rows = G.permutations(np.array([1, G.n + 3]))
    np.testing.assert_array_equal(rows[0, :3], [1, 2, 3])
    np.testing.assert_array_equal(rows[1, :3], [3, 2, 1])
    small = sd.Dihedral(6)
    np.testing.assert_array_equal(small.permutations(np.arange(12)), small.permutations())
    assert G.rotation(7).permutation[:2] == (7, 8)


def test_stabilizer_of_a_design_with_many_slots_does_not_allocate_n_squared():
    D = sd.DesignGraph(3000, vector_dim=2)  # O(|G| N) time, O(N + n) memory
    tracemalloc.start()
    try:
        H = sd.stabilizer(D)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert H == sd.Dihedral(3000).whole
    assert peak < 48 * 2**20  # the 2n x n permutation table alone is 144 MB


def test_stabilizer_is_unchanged_on_small_designs():
    G = sd.Dihedral(6)
    D = sd.DesignGraph(6, vector_dim=2)
    for j in (0, 2, 4):
        D.add_child((j,))
    assert sd.stabilizer(D) == G.subgroup("H_{2,0}")
    D.set_node((0, 0), vectors=[0.3, 0.1])
    assert sd.stabilizer(D).order == 1 or sd.stabilizer(D) <= G.subgroup("H_{2,0}")
    E = sd.symmetrize(D, G.subgroup("H_2"))
    assert sd.stabilizer(E) >= G.subgroup("H_2")


# ------------------------------------------------------------------------- issue 29: bounded spaces and checks
def _state_with_space(space: sd.SymmetrySpace, **edit: object) -> dict:
    state = sd.SymmetrySearch(space, screen=0).state_dict()
    state["space"] = {**state["space"], **edit}
    return state


@pytest.mark.parametrize("call, match", [
    (lambda: sd.SymmetrySpace(sd.Dihedral(4), K=10**9).points, rf"K must be an int <= {MAX_K} .*MAX_K"),
    (lambda: sd.SymmetrySpace(sd.Dihedral(4), K=MAX_K + 1), rf"K must be an int <= {MAX_K}"),
    (lambda: sd.SymmetrySpace(sd.Dihedral(65520), K=MAX_K), rf"K = {MAX_K} on Dih_65520 .*MAX_POINTS = {MAX_POINTS}"),
    (lambda: sd.MultiSymmetrySpace(list(range(1, 2001))), rf"ns must name at most {MAX_NS} groups .*got 2000"),
    (lambda: sd.MultiSymmetrySpace(list(range(MAX_N - MAX_NS + 1, MAX_N + 1))), r"ns = \[.*\] \(64 groups\) at K = 3 "
     rf"gives a space of \d+ points, beyond symdesign.lattice.MAX_POINTS = {MAX_POINTS}"),
    (lambda: sd.MultiSymmetrySpace((3, 4, 2**61)), rf"ns\[2\] must be an int <= {MAX_N}"),
    (lambda: sd.MultiSymmetrySpace((3, 4), K=10**9), rf"K must be an int <= {MAX_K}"),
    (lambda: sd.SymmetrySearch.from_state_dict(_state_with_space(sd.SymmetrySpace(sd.Dihedral(4)), K=10**9)),
     rf"K must be an int <= {MAX_K}"),
    (lambda: sd.SymmetrySearch(sd.SymmetrySpace(sd.Dihedral(4))).load_state_dict(
        _state_with_space(sd.SymmetrySpace(sd.Dihedral(4)), K=10**9)), "not this search's"),
    (lambda: sd.SymmetrySearch.from_state_dict(_state_with_space(
        sd.MultiSymmetrySpace((3, 4, 5)), group={"family": "dihedral_union", "ns": list(range(1, 2001)),
                                                 "layout": "plus"})), rf"ns must name at most {MAX_NS}"),
    (lambda: sd.stabilizer(sd.DesignGraph(20000)), r"design has 20000 nodes .*40000 elements of Dih_20000.*MAX_CHECKS"),
    (lambda: sd.symmetric_elements(sd.DesignGraph(20000)), rf"800000000 \(element, node\) pairs.*= {MAX_CHECKS}"),
    (lambda: sd.is_symmetric(sd.DesignGraph(20000), sd.Dihedral(20000).whole), "design has 20000 nodes"),
    (lambda: sd.symmetrize(sd.DesignGraph(20000), sd.Dihedral(20000).whole), "design has 20000 nodes"),
])
def test_unbounded_spaces_and_checks_are_refused_up_front_naming_the_bound(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_the_bounds_keep_every_supported_n_at_the_default_K_and_small_checks():
    assert max(dihedral_space_size(n, 3) for n in (65520, 65536, 55440, 60060)) <= MAX_POINTS
    for n in (1, 2, 3, 4, 6, 12, 30, 360):
        for K in (1, 2, 3, 5):
            assert dihedral_space_size(n, K) == len(sd.SymmetrySpace(sd.Dihedral(n), K).points)
    assert len(sd.SymmetrySpace(sd.Dihedral(4), K=MAX_K).points) == dihedral_space_size(4, MAX_K)
    S = sd.MultiSymmetrySpace(tuple(range(1, MAX_NS + 1)), K=1)
    assert len(S.points) == sum(dihedral_space_size(n, 1) for n in S.ns)
    D = sd.DesignGraph(20000)  # a subgroup of a large group is still checked (2 x 20000 pairs)
    assert sd.is_symmetric(D, sd.Dihedral(20000).subgroup("K_0"))
    C = sd.Cyclic(5)  # another FiniteGroup: counted from its own lattice
    assert len(sd.SymmetrySpace(C, K=3).points) == len(C.subgroups()) + 2 * len(sd.Lattice.of(C).edges)


# --------------------------------------------------------------------------------------- 6. deep designs
def test_designs_at_the_depth_limit_work_everywhere_without_recursion():
    D = _chain(MAX_DEPTH)
    G = sd.Dihedral(2)
    assert int(D.depths().max()) == MAX_DEPTH
    E = D.copy()
    assert E == D
    assert sd.DesignGraph.from_json(D.to_json()) == D
    tree = D.subtree((0,))
    assert tree.size == MAX_DEPTH
    assert tree.moved(np.eye(2)).size == MAX_DEPTH
    F = sd.DesignGraph(2, vector_dim=2)
    F.set_subtree((1,), tree)
    assert len(F) == MAX_DEPTH + 1
    S = sd.symmetrize(D, G.whole)
    assert len(S) == 2 * MAX_DEPTH and sd.is_symmetric(S, G.whole)
    A = sd.apply_skeleton_actions(D, np.zeros(len(D), dtype=int))
    assert A == D
    assert sd.orbits(S, G.whole).n_orbits == MAX_DEPTH


def test_nge_mutate_works_at_the_depth_limit():
    from symdesign.adapters.nge import MutationConfig, mutate

    D = _chain(MAX_DEPTH)
    child, record = mutate(D, sd.Dihedral(2).trivial, np.random.default_rng(0),
                           MutationConfig(max_depth=MAX_DEPTH, probabilities=(0.0, 0.0, 1.0)))
    assert child.nodes == D.nodes and record.kind == "perturb"


def test_growth_and_loading_beyond_the_depth_limit_are_refused():
    D = _chain(MAX_DEPTH)
    deepest = D.nodes[-1]
    with pytest.raises(ValueError, match="depth"):
        D.add_child(deepest)
    mask = sd.skeleton_action_mask(D)
    assert not mask[D.index(deepest), 1]
    E = sd.apply_skeleton_actions(D, [1 if a == deepest else 0 for a in D.nodes])
    assert E == D  # AddJoint at the limit is illegal, as every illegal action: the node is unchanged
    data = D.to_dict()
    data["nodes"].append({"address": list(deepest) + [0], "scalars": [], "vectors": [0.0, 0.0]})
    with pytest.raises(ValueError, match=rf"depth .*{MAX_DEPTH}"):
        sd.DesignGraph.from_dict(data)
    tree = sd.DesignNode([], [0.0, 0.0])
    for _ in range(MAX_DEPTH):
        tree = sd.DesignNode([], [0.0, 0.0], (tree,))
    with pytest.raises(ValueError, match="depth"):
        sd.DesignGraph(2, vector_dim=2).set_subtree((0,), tree)


# ---------------------------------------------------------------------------------- 7. hostile design files
@pytest.mark.parametrize("text, field", [
    ('{"n": 1000000000, "nodes": []}', "n"),
    ('{"n": 2, "scalar_dim": 10000000000000, "nodes": []}', "scalar_dim"),
    ('{"n": 2, "scalar_dim": 1e400, "nodes": []}', "scalar_dim"),
    ('{"n": 2, "nodes": ' + "[" * 100000 + "]" * 100000 + "}", "JSON"),
    ('{"n": 2, "scalr_dim": 1, "nodes": []}', "scalr_dim"),
    ('{"n": 2, "nodes": [{"address": [0], "vectors": [0, 0, 0], "colour": 1}]}', "colour"),
    ('{"n": 2, "nodes": [{"address": [0]}, {"address": [0]}]}', "address"),
    ('{"n": 2, "nodes": [{"vectors": [0, 0, 0]}]}', "address"),
    ('{"n": 2, "nodes": [{"address": 0}]}', "address"),
    ('{"n": 2, "nodes": [{"address": [0], "vectors": "xyz"}]}', "vectors"),
    ('{"n": 2, "nodes": [{"address": [0], "vectors": [1, 2]}]}', "vectors"),
    ('{"n": 2, "nodes": [{"address": [0], "scalars": {"a": 1}}]}', "scalars"),
    ('{"n": 2, "nodes": [[0]]}', "nodes"),
    ('{"n": 2, "nodes": {"address": [0]}}', "nodes"),
    ('{"n": "2", "nodes": []}', "n"),
    ('{"n": true, "nodes": []}', "n"),
    ('{"n": 2, "vector_dim": 2.0, "nodes": []}', "vector_dim"),
    ('[1, 2]', "data"),
    ('{"n": 2, "nodes": []', "JSON"),
])
def test_hostile_design_files_give_a_clear_error_naming_the_field(text, field):
    with pytest.raises((ValueError, TypeError), match=field):
        sd.DesignGraph.from_json(text)


def test_from_json_takes_only_text():
    with pytest.raises(TypeError, match="text"):
        sd.DesignGraph.from_json(b"{}")  # type: ignore[arg-type]


def test_attribute_widths_are_bounded():
    with pytest.raises(ValueError, match="scalar_dim"):
        sd.DesignGraph(2, scalar_dim=MAX_ATTRIBUTE_DIM + 1)
    assert sd.DesignGraph(2, scalar_dim=MAX_ATTRIBUTE_DIM).scalar_dim == MAX_ATTRIBUTE_DIM


# ------------------------------------------------------------------------------ 11. bools are not numbers
@pytest.mark.parametrize("fn", [sd.stabilizer, sd.symmetric_elements,
                                lambda D, atol: sd.is_symmetric(D, sd.Dihedral(4).whole, atol=atol)])
def test_atol_refuses_bools_and_accepts_numpy_floats(fn):
    D = sd.DesignGraph(4, vector_dim=2)
    with pytest.raises(TypeError, match="atol"):
        fn(D, atol=True)
    fn(D, atol=np.float32(1e-6))
    fn(D, atol=np.int64(0))


def test_group_elements_are_built_valid_only():
    G = sd.Dihedral(4)
    with pytest.raises(ValueError, match="s must be 0 or 1"):
        sd.GroupElement(G, 1, 5)
    with pytest.raises(TypeError, match="k"):
        sd.GroupElement(G, True, 0)
    with pytest.raises(TypeError, match="s"):
        G.element(1, True)
    with pytest.raises(TypeError, match="group"):
        sd.GroupElement("Dih_4", 1, 0)  # type: ignore[arg-type]
    assert sd.GroupElement(G, np.int64(5), np.int64(1)) == G.reflection(1)


def test_bool_actions_are_refused_numpy_ints_accepted():
    D = sd.DesignGraph(2)
    with pytest.raises(TypeError, match="actions"):
        sd.apply_skeleton_actions(D, np.array([True, False]))
    with pytest.raises(TypeError, match="actions"):
        sd.apply_skeleton_actions(D, [True, False])
    assert len(sd.apply_skeleton_actions(D, np.array([1, 0], dtype=np.int8))) == 3


def test_numpy_integers_are_accepted_as_counts():
    S = sd.SymmetrySpace(sd.Dihedral(np.int64(4)), K=np.int64(3))
    assert S.K == 3 and isinstance(S.K, int)
    D = sd.DesignGraph(np.int32(3), scalar_dim=np.int64(1), vector_dim=np.int64(2))
    assert (D.n, D.scalar_dim, D.vector_dim) == (3, 1, 2)
    with pytest.raises(TypeError, match="vector_dim"):
        sd.DesignGraph(3, vector_dim=True)


# ------------------------------------------------------------------------------------- 12. complex inputs
def test_complex_attributes_are_refused_naming_the_argument():
    D = sd.DesignGraph(2, scalar_dim=1, vector_dim=2)
    with pytest.raises(TypeError, match="vectors"):
        D.set_attributes(vectors=np.ones((2, 2)) * 1j)
    with pytest.raises(TypeError, match="scalars"):
        D.set_attributes(scalars=np.ones((2, 1), dtype=complex))
    with pytest.raises(TypeError, match="vectors"):
        D.set_node((0,), vectors=[1 + 1j, 0])
    with pytest.raises(TypeError, match="vectors"):
        sd.DesignNode([0.0], [1j, 0.0])
    assert np.array_equal(D.vectors, np.zeros((2, 2)))


def test_project_vectors_refuses_complex_values():
    D = sd.DesignGraph(2, vector_dim=2)
    with pytest.raises(TypeError, match="vectors|z"):
        sd.project_vectors(D, sd.Dihedral(2).whole, np.ones((2, 2)) * (1 + 1j))


# --------------------------------------------------------------------------- 13. search checkpoints load strictly
def _search_state() -> dict:
    S = sd.SymmetrySpace(sd.Dihedral(4), K=2)
    search = sd.SymmetrySearch(S, epsilon=0.5, seed=1)
    for _ in range(4):
        search.report(search.current, 1.0)
        search.step()
    return search.state_dict()


@pytest.mark.parametrize("edit, field", [
    (lambda s: s.update(history=[]), "history"),
    (lambda s: s["history"][0].__setitem__(2, float("nan")), "history"),
    (lambda s: s.update(iteration=s["iteration"] + 3), "iteration|history"),
    (lambda s: s.update(iteration=-1), "iteration"),
    (lambda s: s.update(iteration=True), "iteration"),
    (lambda s: next(iter(s["stats"].values())).__setitem__("latest", float("nan")), "latest"),
    (lambda s: next(iter(s["stats"].values())).__setitem__("ema_iteration", 10**6), "ema_iteration"),
    (lambda s: s["rng"].__setitem__("bit_generator", "seed"), "rng"),
])
def test_search_load_state_dict_refuses_inconsistent_states(edit, field):
    state = _search_state()
    edit(state)
    search = sd.SymmetrySearch(sd.SymmetrySpace(sd.Dihedral(4), K=2), seed=7)
    before = search.state_dict()
    with pytest.raises((ValueError, TypeError), match=field):
        search.load_state_dict(state)
    assert search.state_dict() == before


# ------------------------------------------------------------------------------------ hypothesis suites
def _mutations(value: object) -> st.SearchStrategy:
    """Values that replace a field: wrong types, edge numbers, nested junk."""
    junk = st.recursive(
        st.none() | st.booleans() | st.integers(-3, 10**12) | st.floats(allow_nan=True) | st.text(max_size=4),
        lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=3), inner, max_size=3),
        max_leaves=6,
    )
    return junk


def _paths(obj: object, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(obj, dict):
        for k, v in obj.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            out += _paths(v, prefix + (i,))
    return out


def _set(obj: object, path: tuple, value: object) -> object:
    if not path:
        return value
    parent = obj
    for key in path[:-1]:
        parent = parent[key]
    parent[path[-1]] = value
    return obj


def _names_a_field(err: Exception, path: tuple) -> bool:
    text = str(err)
    keys = [str(k) for k in path if isinstance(k, str)]
    return bool(text) and (not keys or any(k in text for k in keys) or "data" in text or "state" in text)


def _fuzz(data, base: dict, load) -> None:
    state = copy.deepcopy(base)
    for _ in range(data.draw(st.integers(1, 3))):
        paths = _paths(state)
        path = data.draw(st.sampled_from(paths))
        action = data.draw(st.sampled_from(["replace", "delete", "add"]))
        if action == "delete" and path and isinstance(_get(state, path[:-1]), (dict, list)):
            parent = _get(state, path[:-1])
            del parent[path[-1]]
        elif action == "add" and isinstance(_get(state, path), dict):
            _get(state, path)[data.draw(st.text(max_size=5))] = data.draw(_mutations(None))
        else:
            state = _set(state, path, data.draw(_mutations(None)))
    try:
        load(state)
    except (ValueError, TypeError) as err:
        assert _names_a_field(err, path), f"{type(err).__name__}: {err} does not name a field of {path}"


def _get(obj: object, path: tuple) -> object:
    for key in path:
        obj = obj[key]
    return obj


def _design_dict() -> dict:
    D = sd.DesignGraph(3, scalar_dim=1, vector_dim=2)
    D.add_child((0,))
    D.add_child((0, 0))
    D.set_node((0, 0), scalars=[0.5], vectors=[0.1, 0.2])
    return D.to_dict()


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_hypothesis_design_from_dict_succeeds_or_names_the_field(data):
    _fuzz(data, _design_dict(), sd.DesignGraph.from_dict)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_hypothesis_search_load_state_dict_succeeds_or_names_the_field(data):
    base = _search_state()
    search = sd.SymmetrySearch(sd.SymmetrySpace(sd.Dihedral(4), K=2), seed=7)
    before = search.state_dict()

    def load(state: dict) -> None:
        try:
            search.load_state_dict(state)
        except (ValueError, TypeError):
            assert search.state_dict() == before, "a failed load changed the search"
            raise
        search.load_state_dict(before)

    _fuzz(data, base, load)


def test_json_floats_that_overflow_are_refused():
    text = json.dumps({"n": 2, "nodes": [{"address": [0], "vectors": [1e308, 0, 0]}]}).replace("1e+308", "1e999")
    with pytest.raises(ValueError, match="vectors"):
        sd.DesignGraph.from_json(text)
    assert math.isfinite(sd.DesignGraph.from_json(sd.DesignGraph(1).to_json()).vectors.sum())


def test_rng_from_state_errors():
    """A state whose numbers do not fit the bit generator's C integers is named, not an OverflowError (found by the
    fuzz test above: ``inc`` = 3.4e38)."""
    from symdesign.validation import rng_from_state, rng_state

    state = rng_state(np.random.default_rng(0))
    state["state"]["inc"] = 3.402823669209385e38
    with pytest.raises(ValueError, match=r"rng is not a valid PCG64 state \(OverflowError"):
        rng_from_state(state)


# ------------------------------------------------------------- issue 29: core errors name the argument
def test_subgroup_generated_errors():
    G = sd.Dihedral(6)
    for bad in (5, None, 1.5, "rho"):
        with pytest.raises(TypeError, match="elements must be an iterable of GroupElements of Dihedral\\(6\\)"):
            G.subgroup_generated(bad)
    with pytest.raises(TypeError, match=r"elements\[1\] must be a GroupElement"):
        G.subgroup_generated([G.rotation(2), float("nan")])
    with pytest.raises(ValueError, match=r"elements\[0\] belongs to Dihedral\(4\)"):
        G.subgroup_generated([sd.Dihedral(4).rotation(1)])
    assert G.subgroup_generated(iter([G.rotation(2), G.reflection(1)])).name == "H_{2,1}"
    assert G.subgroup_generated([]) == G.trivial


def test_epsilon_greedy_errors():
    from symdesign.search.estimators import epsilon_greedy

    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match=r"values\[0\] must be a finite real number, got nan"):
        epsilon_greedy(rng, [math.nan, 1.0], 0.1)
    with pytest.raises(ValueError, match=r"values\[1\] must be a finite"):
        epsilon_greedy(rng, [1.0, math.nan], 0.1)
    with pytest.raises(TypeError, match=r"values\[0\] must be a real number, got True"):
        epsilon_greedy(rng, [True, 1.0], 0.1)
    for bad in (5, 1.5, "ab"):
        with pytest.raises(TypeError, match="values must be a list or tuple"):
            epsilon_greedy(rng, bad, 0.1)
    with pytest.raises(ValueError, match="values must be non-empty"):
        epsilon_greedy(rng, [], 0.1)
    with pytest.raises(TypeError, match="rng must be a numpy.random.Generator, got int"):
        epsilon_greedy(5, [1.0], 0.1)
    for bad, kind in (("x", TypeError), (None, TypeError), (1.5, ValueError), (-0.1, ValueError)):
        with pytest.raises(kind, match="epsilon must"):
            epsilon_greedy(rng, [1.0], bad)
    a, b = np.random.default_rng(3), np.random.default_rng(3)  # valid inputs: the same picks as the greedy rule
    from symdesign.search.estimators import greedy_pool
    for values in ([1.0, None, 2.0], [-math.inf, 3.0, 3.0], (np.float64(2.0), 1.0)):
        explore = b.random() < 0.3
        pool = tuple(range(len(values))) if explore else greedy_pool(values)
        assert epsilon_greedy(a, values, 0.3) == pool[int(b.integers(len(pool)))]


def test_point_feature_dim_errors():
    for bad in (4, None, [], "Dih_4"):
        with pytest.raises(TypeError, match="group must be a Dihedral"):
            sd.point_feature_dim(bad)
    assert sd.point_feature_dim(sd.Dihedral(4)) == 21


def test_skeleton_action_mask_errors():
    D = sd.DesignGraph(2)
    with pytest.raises(TypeError, match="design must be a DesignGraph, got int"):
        sd.skeleton_action_mask(5)
    for bad in ("3", [], True, 1.5):
        with pytest.raises(TypeError, match="max_depth must be an int"):
            sd.skeleton_action_mask(D, max_depth=bad)
        with pytest.raises(TypeError, match="max_children must be an int"):
            sd.skeleton_action_mask(D, max_children=bad)
    with pytest.raises(ValueError, match="max_depth must be an int >= 0, got -1"):
        sd.skeleton_action_mask(D, max_depth=-1)
    with pytest.raises(TypeError, match="delete_root_slots must be a bool"):
        sd.skeleton_action_mask(D, delete_root_slots="yes")
    with pytest.raises(TypeError, match="max_depth must be an int"):
        sd.apply_skeleton_actions(D, [0, 0], max_depth="3")
    assert sd.skeleton_action_mask(D, max_depth=np.int64(2), max_children=0)[:, 1].tolist() == [False, False]


def test_is_symmetric_errors():
    D = sd.DesignGraph(4)
    for bad in (5, None, "K_0", [sd.Dihedral(4).whole]):
        with pytest.raises(TypeError, match="H must be a Subgroup or a Midpoint"):
            sd.is_symmetric(D, bad)


def test_symmetrize_errors():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4)  # no scalars: a bad scalar_mode is refused all the same
    for bad in ("median", 5, None):
        with pytest.raises(ValueError, match="scalar_mode must be one of \\('representative', 'mean'\\)"):
            sd.symmetrize(D, G.whole, scalar_mode=bad)
    assert sd.symmetrize(D, G.whole, scalar_mode="mean") == D


def test_design_batch_errors():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4)
    for bad in (5, None, 1.5, "K_0"):
        with pytest.raises(TypeError, match="points must be a point .* or a sequence of points"):
            sd.DesignBatch([D], bad)
    with pytest.raises(TypeError, match=r"points\[1\] must be a Subgroup or a Midpoint, got str"):
        sd.DesignBatch([D, D], (G.whole, "K_0"))


def test_project_vectors_errors():
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, vector_dim=2)
    for bad in ("x", {}, [["a", "b"]] * 4):
        with pytest.raises(TypeError, match="z must be an array of real numbers"):
            sd.project_vectors(D, G.whole, bad)
    with pytest.raises(TypeError, match="s must be an array of real numbers"):
        sd.symmetrize_scalars(sd.DesignGraph(4, scalar_dim=1), G.whole, [["a"]] * 4)
