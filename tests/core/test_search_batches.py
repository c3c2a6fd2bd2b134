"""The search's batch API for any learner: ``assign(n)``, ``report_episodes(points, returns)``, ``step()``, and its
``state_dict`` mid-iteration (kill + resume gives the identical future path)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import symdesign as sd

G4 = sd.Dihedral(4)
K3 = sd.SymmetrySpace(G4, K=3)
QUALITY = {H: 1.0 + 0.2 * H.order for H in G4.subgroups()}


def _returns(points, rng, t):
    """Episode returns that rise with the iteration and the skeleton group's order, plus noise."""
    return [QUALITY[sd.search.skeleton_group(p)] * t + rng.normal() for p in points]


@pytest.mark.parametrize("preset", ["duel", "paper", "trend", "greedy"])
def test_assign(preset):
    s = sd.SymmetrySearch(K3, preset=preset, seed=1, horizon=40)
    rng = np.random.default_rng(0)
    for t in range(40):
        n = int(rng.integers(1, 60))
        points = s.assign(n)
        assert len(points) == n  # the shares add up
        assert points == s.assign(n)  # the same points when asked again in one iteration
        allowed = set(K3.points) if t < round(0.15 * 40) and preset == "duel" else set(s.candidates())
        assert set(points) <= allowed  # every assigned point is a candidate (or screened)
        assert points[0] == s.current
        s.report_episodes(points, _returns(points, rng, t))
        s.step()
    if preset != "duel":
        assert all(p == s.current for p in s.assign(7))  # one point per batch


def test_assign_errors():
    s = sd.SymmetrySearch(K3)
    for bad in (0, -1, 1.5, True):
        with pytest.raises((ValueError, TypeError), match="n"):
            s.assign(bad)


def test_report_episodes():
    s = sd.SymmetrySearch(K3, preset="paper")
    s.report_episodes([G4.trivial] * 3, [1.0, 2.0, np.float32(3.0)])
    s.report_episodes(np.array([G4.trivial], dtype=object), np.array([6.0]))  # several calls in one iteration add up
    s.step()
    assert s.value(G4.trivial) == 3.0 and s.visit_count(G4.trivial) == 1


def test_report_episodes_errors():
    s = sd.SymmetrySearch(K3, seed=0, screen=0)
    points = s.assign(10)
    challenger = points[-1]
    other = next(p for p in K3.neighbors(G4.trivial) if p not in points)
    with pytest.raises(ValueError, match=rf"points\[1\] = {other.name} was not assigned in iteration 0"):
        s.report_episodes([G4.trivial, other], [1.0, 2.0])
    with pytest.raises(ValueError, match="2 points and 1 returns"):
        s.report_episodes([G4.trivial, challenger], [1.0])
    with pytest.raises(ValueError, match=r"returns\[1\] must be finite"):
        s.report_episodes([G4.trivial, challenger], [1.0, math.nan])
    with pytest.raises(TypeError, match=r"returns\[0\] must be a real number"):
        s.report_episodes([G4.trivial], [True])
    with pytest.raises(TypeError, match="points must be a sequence"):
        s.report_episodes(G4.trivial, [1.0])
    with pytest.raises(TypeError, match=r"points\[0\]"):
        s.report_episodes(["H_4"], [1.0])
    s.report_episodes([challenger], [1.0])  # what was refused left nothing behind
    assert s._pending == {challenger: (1, 1.0, 1.0)}
    s.step()
    with pytest.raises(ValueError, match="was not assigned"):  # a new iteration: assign() again first
        s.report_episodes([challenger], [1.0])


@pytest.mark.parametrize("preset", ["duel", "paper", "published", "trend"])
def test_kill_and_resume_gives_the_identical_future_path(preset):
    """A state_dict taken mid-iteration (after assign and part of the reports), through JSON, resumes exactly."""
    def run(until: int, search: sd.SymmetrySearch, rng: np.random.Generator, kill_at: int | None = None):
        while search.iteration < until:
            t = search.iteration
            points = search.assign(30)
            returns = _returns(points, rng, t)
            search.report_episodes(points[:10], returns[:10])
            if t == kill_at:
                return json.loads(json.dumps(search.state_dict())), returns[10:], rng.bit_generator.state
            search.report_episodes(points[10:], returns[10:])
            for p in search.evaluation_due():
                search.report_evaluation(p, QUALITY[sd.search.skeleton_group(p)] * t)
            search.step()
        return None

    a = sd.SymmetrySearch(K3, preset=preset, seed=3, horizon=60)
    run(60, a, np.random.default_rng(5))
    b = sd.SymmetrySearch(K3, preset=preset, seed=3, horizon=60)
    state, unreported, rng_state = run(60, b, np.random.default_rng(5), kill_at=23)
    c = sd.SymmetrySearch.from_state_dict(state)
    rng = np.random.default_rng()
    rng.bit_generator.state = rng_state
    points = c.assign(30)
    c.report_episodes(points[10:], unreported)  # the rest of the killed iteration
    for p in c.evaluation_due():
        c.report_evaluation(p, QUALITY[sd.search.skeleton_group(p)] * c.iteration)
    c.step()
    run(60, c, rng)
    assert c.history == a.history and c.state_dict() == a.state_dict()


def test_a_legacy_state_loads_as_the_greedy_rule():
    s = sd.SymmetrySearch(K3, estimator="trend", seed=2)
    for r in (1.0, 3.0, 2.0):
        s.report(s.current, r)
        s.step()
    state = s.state_dict()
    legacy = {key: value for key, value in state.items() if key not in ("assigned", "pending", "duel")}
    legacy["format"] = "symdesign.SymmetrySearch/2"
    legacy["settings"] = {k: state["settings"][k] for k in ("epsilon", "estimator", "ema_decay", "candidates",
                                                             "fixed", "trend_window", "evaluate_every",
                                                             "evaluation_episodes")}
    t = sd.SymmetrySearch.from_state_dict(legacy)
    assert t.preset == "greedy" and t.estimator == "trend"
    assert [t.step() for _ in range(5)] == [s.step() for _ in range(5)]
