"""The symmetry search: epsilon-greedy over Neighbor(current), estimators, checkpoints, ablations."""

from __future__ import annotations

import json
import math
from collections import Counter
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from symdesign.groups import Dihedral
from symdesign.lattice import Lattice, Midpoint, SymmetrySpace, point_endpoints
from symdesign.search import SearchRecord, SymmetrySearch, ema_update, ema_value, epsilon_greedy, greedy_pool
from symdesign.testing import strategies as sst

G4 = Dihedral(4)
SPACES = {K: SymmetrySpace(G4, K) for K in (1, 3, 5)}

# chi-square critical values at alpha = 0.001 (df -> value), so a correct sampler fails about once in a thousand seeds
# and these tests use fixed seeds: they are deterministic.
CHI2_CRIT_001 = {1: 10.828, 2: 13.816, 5: 20.515}

finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)


def chi_square(counts: Counter, probs: dict) -> float:
    """Pearson's statistic of observed ``counts`` against expected probabilities ``probs`` (keys: categories)."""
    n = sum(counts.values())
    assert set(counts) <= set(probs)
    return sum((counts.get(k, 0) - n * p) ** 2 / (n * p) for k, p in probs.items())


def reward_table(space: SymmetrySpace, target_name: str) -> dict:
    """A reward per point, best at the subgroup ``target_name``: on subgroups ``-(lattice distance to the target)``
    plus ``0.01 |H|`` (no flat covering pair), linearly interpolated in ``t`` on the midpoints; no other local
    maximum, so an epsilon-greedy local search must find it."""
    G = space.group
    target = G.subgroup(target_name)
    dist = nx.single_source_shortest_path_length(Lattice.of(G).graph.to_undirected(), target)
    sub = {H: -dist[H] + 0.01 * H.order for H in G.subgroups()}

    def reward(p):
        lo, hi, t = point_endpoints(p)
        return float((1 - t) * sub[lo] + t * sub[hi])

    return {p: reward(p) for p in space.points}


def run(search: SymmetrySearch, table: dict, steps: int) -> list:
    """Algorithm 2's outer loop: report the current point's reward, then step; the visited points, start first."""
    for _ in range(steps):
        search.report(search.current, table[search.current])
        search.step()
    return [rec.point for rec in search.history]


# ----------------------------------------------------------------------------------------------------------------
# finding the best point


# 12 (K, target) cells: 50 examples (of the profile's 200) give every cell several seeds at a quarter of the time
@settings(max_examples=50)
@given(st.integers(0, 2**32 - 1), st.sampled_from([1, 3, 5]), st.sampled_from(["H_{2,0}", "H_{1,0}", "K_1", "H_2"]))
def test_search_finds_best(seed, K, target_name):
    space = SPACES[K]
    table = reward_table(space, target_name)
    target = G4.subgroup(target_name)
    assert max(table, key=table.get) == target
    P = len(space.points)
    # pure greedy: found within 2|P| steps, then it stays there for good (settled by 3|P|)
    greedy = SymmetrySearch(space, epsilon=0.0, seed=seed)
    visited = run(greedy, table, 4 * P)
    assert target in visited[: 2 * P + 1]
    assert all(p == target for p in visited[3 * P:])
    assert greedy.best() == target
    # the paper's epsilon = 0.01: found within 2|P| steps too
    search = SymmetrySearch(space, epsilon=0.01, seed=seed)
    visited = run(search, table, 2 * P)
    assert target in visited
    assert search.best() == target
    assert all(b in space.neighbors(a) for a, b in zip(visited, visited[1:]))


def test_search_paper_example():
    # Dih_4, K = 1: a hand-written table best at H_{2,0}; the path H_4 -> K_0 -> H_{2,0} climbs
    table = dict.fromkeys(SPACES[1].points, -1.0)
    table.update({G4.subgroup(k): v for k, v in {"H_4": 0.0, "K_0": 1.0, "K_2": 1.0, "H_{2,0}": 3.0}.items()})
    for seed in range(20):
        s = SymmetrySearch(SPACES[1], epsilon=0.0, seed=seed)
        assert run(s, table, 30)[-1] == G4.subgroup("H_{2,0}")


# ----------------------------------------------------------------------------------------------------------------
# the choice rule


@given(st.data(), st.integers(0, 2**32 - 1), st.sampled_from([1, 3]))
def test_step(data, seed, K):
    space = SPACES[K]
    start = data.draw(st.sampled_from(space.points))
    s = SymmetrySearch(space, epsilon=0.0, seed=seed, start=start)
    cands = s.candidates()
    values = data.draw(st.lists(finite, min_size=len(cands), max_size=len(cands), unique=True))
    unvisited = data.draw(st.sets(st.sampled_from(cands)))
    for p, v in zip(cands, values):
        if p not in unvisited:
            s.report(p, v)
    chosen = s.step()
    if unvisited:  # optimistic: an unvisited candidate beats any visited one
        assert chosen in unvisited
        assert s.history[-1] == SearchRecord(1, chosen, None)
    else:  # greedy: the argmax
        assert chosen == cands[int(np.argmax(values))]
        assert s.history[-1] == SearchRecord(1, chosen, max(values))
    assert s.current == chosen and s.iteration == 1


def test_step_greedy_ties_uniform():
    # epsilon = 0 from the start, every candidate unvisited: uniform over the 6 neighbours of the trivial group
    for K in (1, 3):
        cands = SymmetrySearch(SPACES[K]).candidates()
        counts = Counter(SymmetrySearch(SPACES[K], epsilon=0.0, seed=i).step() for i in range(3000))
        assert chi_square(counts, dict.fromkeys(cands, 1 / len(cands))) < CHI2_CRIT_001[len(cands) - 1]
    # two visited candidates tied at the top: each half the time, nothing else ever
    tied = (G4.subgroup("K_0"), G4.subgroup("K_2"))
    counts = Counter()
    for i in range(2000):
        s = SymmetrySearch(SPACES[1], epsilon=0.0, seed=i)
        for p in s.candidates():
            s.report(p, 5.0 if p in tied else 1.0)
        counts[s.step()] += 1
    assert chi_square(counts, dict.fromkeys(tied, 0.5)) < CHI2_CRIT_001[1]


def test_step_uniform_when_epsilon_one():
    # epsilon = 1: uniform over the candidates whatever the values (chi-square, df = 5)
    for K in (1, 3):
        cands = SymmetrySearch(SPACES[K]).candidates()
        counts = Counter()
        for i in range(3000):
            s = SymmetrySearch(SPACES[K], epsilon=1.0, seed=i)
            for j, p in enumerate(cands):
                s.report(p, float(j))
            counts[s.step()] += 1
        assert set(counts) == set(cands)
        assert chi_square(counts, dict.fromkeys(cands, 1 / len(cands))) < CHI2_CRIT_001[len(cands) - 1]


def test_step_epsilon_mixture():
    # epsilon = 0.25: the best gets 1 - eps + eps / m, each other candidate eps / m
    eps, cands = 0.25, SymmetrySearch(SPACES[1]).candidates()
    m = len(cands)
    best = cands[2]
    counts = Counter()
    for i in range(4000):
        s = SymmetrySearch(SPACES[1], epsilon=eps, seed=i)
        for p in cands:
            s.report(p, 10.0 if p == best else 0.0)
        counts[s.step()] += 1
    probs = {p: (1 - eps + eps / m) if p == best else eps / m for p in cands}
    assert chi_square(counts, probs) < CHI2_CRIT_001[m - 1]


def test_greedy_pool():
    assert greedy_pool([None]) == (0,)
    assert greedy_pool([2.0, -1.0, 2.0]) == (0, 2)
    assert greedy_pool([5.0, None, 7.0]) == (1,)


def test_epsilon_greedy():
    rng = np.random.default_rng(0)
    assert {epsilon_greedy(rng, [0.0, 1.0, None], 0.0) for _ in range(50)} == {2}
    assert {epsilon_greedy(rng, [0.0, 1.0, 3.0], 1.0) for _ in range(200)} == {0, 1, 2}


def test_epsilon_greedy_errors():
    with pytest.raises(ValueError, match="values must be non-empty"):
        epsilon_greedy(np.random.default_rng(0), [], 0.5)


# ----------------------------------------------------------------------------------------------------------------
# seeds and checkpoints


def trajectory(search: SymmetrySearch, rewards: list) -> list:
    out = []
    for r in rewards:
        search.report(search.current, r)
        out.append(search.step())
    return out


@given(st.integers(0, 2**32 - 1), st.sampled_from([1, 3]), st.floats(0, 1), st.lists(finite, max_size=30))
def test_seed(seed, K, epsilon, rewards):
    a = SymmetrySearch(SPACES[K], epsilon=epsilon, seed=seed)
    b = SymmetrySearch(SPACES[K], epsilon=epsilon, seed=seed)
    assert trajectory(a, rewards) == trajectory(b, rewards)
    assert a.history == b.history and a.state_dict() == b.state_dict()


def test_seed_differs():
    trajs = {tuple(trajectory(SymmetrySearch(SPACES[3], epsilon=0.5, seed=s), [0.0] * 20)) for s in range(10)}
    assert len(trajs) > 1


@given(
    st.integers(0, 2**32 - 1),
    st.sampled_from([1, 3, 5]),
    st.sampled_from(["latest", "ema"]),
    st.floats(0, 1),
    st.lists(finite, max_size=20),
    st.lists(finite, min_size=1, max_size=20),
)
def test_state_dict(seed, K, estimator, epsilon, before, after):
    space = SPACES[K]
    a = SymmetrySearch(space, epsilon=epsilon, seed=seed, estimator=estimator, ema_decay=0.7)
    trajectory(a, before)
    state = json.loads(json.dumps(a.state_dict()))
    b = SymmetrySearch(space, seed=seed + 1)  # different seed and settings: all overwritten
    b.load_state_dict(state)
    assert b.state_dict() == a.state_dict()
    assert (b.current, b.iteration, b.history) == (a.current, a.iteration, a.history)
    assert all(a.value(p) == b.value(p) for p in space.points)
    assert trajectory(a, after) == trajectory(b, after)
    assert a.history == b.history


def test_state_dict_midpoint_start():
    m = Midpoint(G4.trivial, G4.subgroup("K_0"), Fraction(2, 3))
    a = SymmetrySearch(SPACES[3], start=m, seed=5, fixed=True)
    b = SymmetrySearch(SPACES[3])
    b.load_state_dict(json.loads(json.dumps(a.state_dict())))
    assert b.start == m and b.current == m and b.fixed


def test_load_state_dict_errors():
    a = SymmetrySearch(SPACES[3], seed=0)
    good = json.loads(json.dumps(a.state_dict()))
    with pytest.raises(ValueError, match="state_dict is for the space"):
        SymmetrySearch(SPACES[1]).load_state_dict(good)
    with pytest.raises(ValueError, match="missing the key 'rng'"):
        a.load_state_dict({k: v for k, v in good.items() if k != "rng"})
    with pytest.raises(ValueError, match="format"):
        a.load_state_dict({**good, "format": "other"})
    with pytest.raises(ValueError, match="not a subgroup"):
        a.load_state_dict({**good, "current": "H_9"})
    with pytest.raises(ValueError, match="multiple of 1/K"):
        a.load_state_dict({**good, "current": "H_4->K_0@1/2"})
    with pytest.raises(ValueError, match="epsilon"):
        a.load_state_dict({**good, "settings": {**good["settings"], "epsilon": 2.0}})
    with pytest.raises(ValueError, match=r"state_dict\['rng'\] names the bit generator 'Nope'"):
        a.load_state_dict({**good, "rng": {**good["rng"], "bit_generator": "Nope"}})
    with pytest.raises(TypeError, match="state must be a dict"):
        a.load_state_dict([1, 2])
    assert a.state_dict() == good  # failed loads leave the search unchanged


# ----------------------------------------------------------------------------------------------------------------
# values


@given(st.lists(finite, min_size=1, max_size=30))
def test_value(rewards):
    s = SymmetrySearch(SPACES[1])
    p = G4.subgroup("K_1")
    assert s.value(p) is None and s.visit_count(p) == 0
    for r in rewards:
        s.report(p, r)
    assert s.value(p) == rewards[-1]  # the paper's estimator: the latest mean reward
    assert s.visit_count(p) == len(rewards)


@given(st.lists(finite, min_size=1, max_size=30), st.floats(0.01, 0.99))
def test_value_ema(rewards, d):
    s = SymmetrySearch(SPACES[1], estimator="ema", ema_decay=d)
    p = G4.trivial
    s.report(p, rewards[0])
    assert s.value(p) == pytest.approx(rewards[0], rel=1e-12, abs=1e-9)  # bias corrected: the first reward
    for r in rewards[1:]:
        s.report(p, r)
    n = len(rewards)
    expected = sum((1 - d) * d ** (n - 1 - i) * r for i, r in enumerate(rewards)) / (1 - d**n)
    assert s.value(p) == pytest.approx(expected, rel=1e-9, abs=1e-6)
    lo, hi = min(rewards), max(rewards)
    assert lo - 1e-6 <= s.value(p) <= hi + 1e-6  # a weighted average of the rewards


@given(finite, st.integers(1, 40), st.floats(0.01, 0.99))
def test_value_ema_constant(r, n, d):
    s = SymmetrySearch(SPACES[1], estimator="ema", ema_decay=d)
    for _ in range(n):
        s.report(G4.trivial, r)
    assert s.value(G4.trivial) == pytest.approx(r, rel=1e-9, abs=1e-9)  # no pull towards zero


def test_ema_update():
    assert ema_update(0.0, 1.0, 0.9) == pytest.approx(0.1)
    assert ema_value(ema_update(ema_update(0.0, 1.0, 0.5), 1.0, 0.5), 2, 0.5) == pytest.approx(1.0)


def test_report_errors():
    s = SymmetrySearch(SPACES[3])
    for bad in (math.nan, math.inf, -math.inf, np.float64("nan")):
        with pytest.raises(ValueError, match="mean_reward must be finite"):
            s.report(s.current, bad)
    for bad in ("1.0", True, None, [1.0], np.array([1.0, 2.0])):
        with pytest.raises(TypeError, match="mean_reward must be a real number"):
            s.report(s.current, bad)
    with pytest.raises(ValueError, match="point lives in"):
        s.report(Dihedral(3).trivial, 1.0)
    with pytest.raises(ValueError, match="point lives in"):
        s.report(Dihedral(4, layout="cross").trivial, 1.0)
    with pytest.raises(ValueError, match="multiple of 1/K"):
        s.report(Midpoint(G4.trivial, G4.subgroup("K_0"), Fraction(1, 2)), 1.0)
    with pytest.raises(TypeError, match="point must be a Subgroup or a Midpoint"):
        s.report("H_4", 1.0)
    s.report(s.current, np.array(2.0))  # a 0-d array is a number
    assert s.value(s.current) == 2.0 and s.visit_count(s.current) == 1


def test_value_errors():
    s = SymmetrySearch(SPACES[1])
    with pytest.raises(ValueError, match="point lives in"):
        s.value(Dihedral(6).trivial)
    with pytest.raises(ValueError, match="multiple of 1/K"):
        s.value(Midpoint(G4.trivial, G4.subgroup("K_0"), Fraction(1, 3)))


# ----------------------------------------------------------------------------------------------------------------
# candidates and the ablations


@given(sst.groups(max_n=12), st.integers(1, 5), st.data())
def test_candidates(G, K, data):
    space = SymmetrySpace(G, K)
    start = data.draw(st.sampled_from(space.points))
    s = SymmetrySearch(space, start=start)
    cands = s.candidates()
    assert set(cands) == space.neighbors(start) and len(cands) == len(set(cands))
    assert [p.name for p in cands] == sorted(p.name for p in cands)
    assert start in cands and s.candidates() == cands
    assert SymmetrySearch(space, start=start, fixed=True).candidates() == (start,)


def test_candidates_paper():
    # SPEC section 2: with K = 3, Neighbor(K_0) = {K_0, (H_4, K_0, 2/3), (K_0, H_{2,0}, 1/3)}
    s = SymmetrySearch(SPACES[3], start=G4.subgroup("K_0"))
    assert [p.name for p in s.candidates()] == ["H_4->K_0@2/3", "K_0", "K_0->H_{2,0}@1/3"]
    # K = 5: the trivial group's neighbours are the 1/5 points
    assert {p.t for p in SymmetrySearch(SPACES[5]).candidates() if isinstance(p, Midpoint)} == {Fraction(1, 5)}


@given(st.sampled_from([1, 3, 5]), st.integers(0, 2**32 - 1), st.floats(0, 1))
def test_candidates_points(K, seed, epsilon):
    space = SPACES[K]
    s = SymmetrySearch(space, epsilon=epsilon, seed=seed, candidates="points")
    everything = tuple(sorted(space.points, key=lambda p: p.name))
    for _ in range(5):
        assert s.candidates() == everything
        s.report(s.current, 0.0)
        s.step()


def test_candidates_points_jumps():
    # with every point a candidate the search can leave the neighbourhood in one step
    s = SymmetrySearch(SPACES[3], epsilon=1.0, seed=0, candidates="points")
    visited = trajectory(s, [0.0] * 200)
    assert any(p not in SPACES[3].neighbors(G4.trivial) for p in visited[:5])
    assert len(set(visited)) > 30


@given(st.sampled_from([1, 3]), st.integers(0, 2**32 - 1), st.floats(0, 1), st.lists(finite, max_size=20))
def test_fixed(K, seed, epsilon, rewards):
    start = G4.subgroup("K_0")
    s = SymmetrySearch(SPACES[K], epsilon=epsilon, seed=seed, start=start, fixed=True)
    assert all(p == start for p in trajectory(s, rewards))
    assert [rec.point for rec in s.history] == [start] * (len(rewards) + 1)
    assert s.iteration == len(rewards)


def test_history():
    s = SymmetrySearch(SPACES[1], epsilon=0.0, seed=3)
    assert s.history == [SearchRecord(0, G4.trivial, None)]
    s.report(G4.trivial, 1.0)
    first = s.step()  # an unvisited neighbour (optimistic rule)
    assert first != G4.trivial and s.history[1] == SearchRecord(1, first, None)
    s.report(first, 0.5)
    for p in s.candidates():
        if s.value(p) is None:
            s.report(p, 0.0)
    second = s.step()
    assert s.history[2] == SearchRecord(2, second, s.value(second))
    assert [rec.iteration for rec in s.history] == [0, 1, 2]
    s.history.clear()  # a copy: the search keeps its own
    assert len(s.history) == 3


def test_history_record_frozen():
    rec = SearchRecord(0, G4.trivial, None)
    with pytest.raises(AttributeError):
        rec.value = 1.0  # type: ignore[misc]


def test_symmetry_search_errors():
    S = SPACES[3]
    with pytest.raises(TypeError, match="space must be a SymmetrySpace"):
        SymmetrySearch(G4)
    for bad in (-0.1, 1.5):
        with pytest.raises(ValueError, match=r"epsilon must lie in \[0, 1\]"):
            SymmetrySearch(S, epsilon=bad)
    with pytest.raises(ValueError, match="epsilon must be a finite real number"):
        SymmetrySearch(S, epsilon=math.nan)
    with pytest.raises(TypeError, match="epsilon must be a real number"):
        SymmetrySearch(S, epsilon="0.1")
    with pytest.raises(ValueError, match="estimator must be one of"):
        SymmetrySearch(S, estimator="mean")
    for bad in (0.0, 1.0, -0.5, 2.0):
        with pytest.raises(ValueError, match=r"ema_decay must lie in \(0, 1\)"):
            SymmetrySearch(S, ema_decay=bad)
    with pytest.raises(ValueError, match="ema_decay must be a finite real number"):
        SymmetrySearch(S, ema_decay=math.nan)
    with pytest.raises(ValueError, match="start lives in"):
        SymmetrySearch(S, start=Dihedral(5).trivial)
    with pytest.raises(ValueError, match="start has t = 1/2"):
        SymmetrySearch(S, start=Midpoint(G4.trivial, G4.subgroup("K_0"), Fraction(1, 2)))
    with pytest.raises(TypeError, match="start must be a Subgroup or a Midpoint"):
        SymmetrySearch(S, start="H_4")
    with pytest.raises(TypeError, match="unstructured must be a bool"):
        SymmetrySearch(S, unstructured=1)
    with pytest.raises(TypeError, match="fixed must be a bool"):
        SymmetrySearch(S, fixed="yes")
    with pytest.raises(ValueError, match=r"candidates='subgroups' \(unstructured\) and fixed are exclusive"):
        SymmetrySearch(S, unstructured=True, fixed=True)
    with pytest.raises(ValueError, match="seed must be None or an int >= 0"):
        SymmetrySearch(S, seed=-1)
    with pytest.raises(TypeError, match="seed must be None or an int >= 0"):
        SymmetrySearch(S, seed=1.5)


def test_symmetry_search():
    s = SymmetrySearch(SPACES[3])
    assert (s.space, s.current, s.start, s.iteration) == (SPACES[3], G4.trivial, G4.trivial, 0)
    assert (s.preset, s.rule, s.epsilon, s.unstructured, s.fixed) == ("duel", "duel", 0.0, False, False)
    g = SymmetrySearch(SPACES[3], preset="greedy")  # the defaults before presets
    assert (g.epsilon, g.estimator, g.ema_decay, g.unstructured, g.fixed) == (0.01, "latest", 0.9, False, False)
    assert (s.candidate_rule, s.trend_window, s.evaluate_every, s.evaluation_episodes) == ("neighbours", 100, 1, 20)
    assert "SymmetrySearch(SymmetrySpace(Dihedral(4), K=3), current=H_4" in repr(s)
    assert s.best() is None
    assert SymmetrySearch(SPACES[1], seed=None).current == G4.trivial
