"""The estimators beside the paper's: trend, neighbours; candidates; summaries; exact resume."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from symdesign.groups import Dihedral
from symdesign.lattice import SymmetrySpace
from symdesign.search import (
    CANDIDATES,
    ESTIMATOR_REGISTRY,
    ESTIMATORS,
    Estimator,
    SymmetrySearch,
    canonical_choice,
    summarize,
    trend_slope,
    trend_value,
)

G4 = Dihedral(4)
S1, S3 = SymmetrySpace(G4, K=1), SymmetrySpace(G4, K=3)


def drive(search: SymmetrySearch, rng: np.random.Generator, steps: int) -> list:
    """The pipeline's loop: report the batch, report every due evaluation, step; the points chosen."""
    out = []
    for _ in range(steps):
        search.report(search.current, float(rng.normal(search.iteration * 0.1, 1.0)))
        for p in search.evaluation_due():
            search.report_evaluation(p, float(rng.normal(search.iteration * 0.1, 1.0)))
        out.append(search.step())
    return out


@pytest.mark.parametrize("estimator", ESTIMATORS)
@pytest.mark.parametrize("candidates", CANDIDATES)
def test_resume_identical_future(estimator, candidates):
    a = SymmetrySearch(S3, epsilon=0.3, seed=4, estimator=estimator, candidates=candidates, trend_window=7,
                       evaluate_every=3)
    drive(a, np.random.default_rng(0), 25)
    b = SymmetrySearch.from_state_dict(json.loads(json.dumps(a.state_dict())))
    assert b.state_dict() == a.state_dict()
    assert all(a.value(p) == b.value(p) for p in S3.points)
    assert drive(a, np.random.default_rng(1), 40) == drive(b, np.random.default_rng(1), 40)
    assert a.history == b.history and a.state_dict() == b.state_dict()


def test_resume_mid_evaluation_round():
    a = SymmetrySearch(S1, seed=2, estimator="neighbours")
    a.report(a.current, 1.0)
    first = a.evaluation_due()
    a.report_evaluation(first[0], 2.0)
    b = SymmetrySearch.from_state_dict(json.loads(json.dumps(a.state_dict())))
    assert b.evaluation_due() == a.evaluation_due() == first[1:]
    with pytest.raises(RuntimeError, match="evaluations are due"):
        b.step()


def test_neighbours_moves_only_on_evaluation_iterations():
    s = SymmetrySearch(S1, epsilon=0.0, seed=0, estimator="neighbours", evaluate_every=4)
    rng = np.random.default_rng(3)
    points = drive(s, rng, 12)
    assert all(points[i] == points[i - 1] for i in range(1, 12) if i % 4)
    assert s.evaluation_due() == () or s.iteration % 4 == 0
    # the values are the evaluations: a training report alone does not value a point
    t = SymmetrySearch(S1, estimator="neighbours")
    t.report(t.current, 5.0)
    assert t.value(t.current) is None and t.visit_count(t.current) == 1 and t.best() is None
    with pytest.raises(ValueError, match="report_evaluation needs estimator='neighbours'"):
        SymmetrySearch(S1).report_evaluation(G4.trivial, 1.0)
    assert SymmetrySearch(S1, estimator="neighbours", fixed=True).evaluation_due() == ()
    assert SymmetrySearch(S1, estimator="trend").evaluation_due() == ()


def test_neighbours_values_are_bias_corrected_emas():
    s = SymmetrySearch(S1, epsilon=0.0, estimator="neighbours", ema_decay=0.5)
    for p in s.evaluation_due():
        s.report_evaluation(p, 4.0 if p == G4.subgroup("K_2") else 1.0)
    assert s.step() == G4.subgroup("K_2") and s.history[-1].value == 4.0
    s.report_evaluation(G4.subgroup("K_2"), 1.0)
    assert s.value(G4.subgroup("K_2")) == pytest.approx(2.0)


def test_trend_slope_and_value():
    a, b = G4.trivial, G4.subgroup("K_0")
    # two points of different quality, both rising 0.5 per iteration: the slope ignores the quality gap
    window = [(t, a, 0.5 * t) for t in range(5)] + [(t, b, 10.0 + 0.5 * t) for t in range(5, 9)]
    assert trend_slope(window) == pytest.approx(0.5)
    assert trend_slope([]) == 0.0 and trend_slope([(3, a, 1.0), (3, b, 2.0)]) == 0.0
    assert trend_value(1.0, 2.0, 0.5, 6) == 3.0


def test_trend_compares_old_and_fresh_returns_fairly():
    # K_0 is better than the trivial group by 1 but was measured at iteration 0; the trivial group's return has
    # risen 2 per iteration since. The trend carries K_0's old return forward; "latest" compares it as it was.
    K0 = G4.subgroup("K_0")
    s = SymmetrySearch(S1, estimator="trend", fixed=True)
    s.report(K0, 1.0)
    for t in range(1, 11):
        s.step()
        s.report(G4.trivial, 2.0 * t)
    assert s.iteration == 10
    assert s.value(K0) == pytest.approx(21.0) and s.value(G4.trivial) == pytest.approx(20.0)
    state = s.state_dict()
    latest = SymmetrySearch.from_state_dict({**state, "settings": {**state["settings"], "estimator": "latest"}})
    assert latest.value(K0) == 1.0 and latest.value(G4.trivial) == 20.0


def test_candidates_subgroups():
    for space in (S1, S3, SymmetrySpace(G4, K=5)):
        s = SymmetrySearch(space, unstructured=True)
        assert s.candidate_rule == "subgroups" and s.unstructured
        assert len(s.candidates()) == 10 and set(s.candidates()) == set(G4.subgroups())
        assert SymmetrySearch(space, candidates="subgroups").candidates() == s.candidates()
    assert len(SymmetrySearch(S3, candidates="points").candidates()) == 40
    assert not SymmetrySearch(S3).unstructured
    with pytest.raises(ValueError, match="unstructured=True means candidates='subgroups'"):
        SymmetrySearch(S3, unstructured=True, candidates="points")
    with pytest.raises(ValueError, match="candidates must be one of"):
        SymmetrySearch(S3, candidates="all")
    with pytest.raises(ValueError, match="exclusive"):
        SymmetrySearch(S3, candidates="points", fixed=True)


def test_summary():
    s = SymmetrySearch(S1, epsilon=0.5, seed=1)
    drive(s, np.random.default_rng(0), 30)
    summary = s.summary()
    assert summary.points == len({rec.point for rec in s.history})
    assert sum(n for _, n in summary.held) == 31 and summary.final == s.current
    assert summary.switches == sum(a.point != b.point for a, b in zip(s.history, s.history[1:]))
    assert all(rec.point == s.current for rec in s.history[summary.settled_at:])
    assert s.history[summary.settled_at - 1].point != s.current
    with pytest.raises(ValueError, match="history must be non-empty"):
        summarize([])


def test_settings_errors():
    for key, bad, error in [("trend_window", 1, ValueError), ("evaluate_every", 0, ValueError),
                            ("evaluation_episodes", 2.5, TypeError), ("estimator", "mean", ValueError)]:
        with pytest.raises(error, match=key):
            SymmetrySearch(S1, **{key: bad})


def test_load_state_dict_validates_every_field():
    a = SymmetrySearch(S1, seed=0, estimator="neighbours")
    drive(a, np.random.default_rng(0), 5)
    good = json.loads(json.dumps(a.state_dict()))
    name = next(iter(good["stats"]))
    evaluated = next(iter(good["evaluations"]))
    bad_states = {
        r"state_dict\['history'\] must be a non-empty list": {**good, "history": []},
        r"state_dict\['history'\]\[1\] value must be a finite": {
            **good, "history": [good["history"][0], [1, good["history"][1][1], math.nan], *good["history"][2:]]},
        r"state_dict\['history'\]\[2\] has iteration 7": {
            **good, "history": [*good["history"][:2], [7, *good["history"][2][1:]], *good["history"][3:]]},
        r"state_dict\['history'\] has 6 rows; iteration = 4": {**good, "iteration": 4},
        r"state_dict\['history'\] must run from": {**good, "current": "H_{1,0}"},
        rf"state_dict\['stats'\]\['{name}'\]\['latest'\] must be a finite": {
            **good, "stats": {**good["stats"], name: {**good["stats"][name], "latest": math.nan}}},
        rf"state_dict\['stats'\]\['{name}'\]\['count'\] must be an int >= 1": {
            **good, "stats": {**good["stats"], name: {**good["stats"][name], "count": 0}}},
        rf"state_dict\['evaluations'\]\['{evaluated}'\]\['iteration'\]": {
            **good, "evaluations": {**good["evaluations"],
                                    evaluated: {**good["evaluations"][evaluated], "iteration": 99}}},
        r"state_dict\['window'\]\[1\] iteration must be an int in \[": {
            **good, "window": [good["window"][1], good["window"][0], *good["window"][2:]]},
        r"state_dict\['window'\]\[0\] return must be a finite": {
            **good, "window": [[0, "H_4", math.inf], *good["window"][1:]]},
        "more than trend_window": {**good, "settings": {**good["settings"], "trend_window": 2}},
        "missing the key 'evaluations'": {k: v for k, v in good.items() if k != "evaluations"},
        "missing the key 'trend_window'": {**good, "settings": {k: v for k, v in good["settings"].items()
                                                                 if k != "trend_window"}},
        r"state_dict\['iteration'\] must be an int": {**good, "iteration": -1},
    }
    for message, state in bad_states.items():
        with pytest.raises(ValueError, match=message):
            a.load_state_dict(state)
    assert a.state_dict() == good  # failed loads leave the search unchanged


@pytest.mark.parametrize("spelling", ["neighbours", "neighbors"])
def test_both_spellings_of_neighbours_name_one_rule(spelling):
    s = SymmetrySearch(S1, estimator=spelling, candidates=spelling, start=G4.subgroup("K_0"))
    assert (s.estimator, s.candidate_rule) == ("neighbours", "neighbours")
    assert s.candidates() == SymmetrySearch(S1, start=G4.subgroup("K_0")).candidates()
    assert s.evaluation_due() == s.candidates()
    state = json.loads(json.dumps(s.state_dict()))
    assert (state["settings"]["estimator"], state["settings"]["candidates"]) == ("neighbours", "neighbours")
    other = {**state, "settings": {**state["settings"], "estimator": spelling, "candidates": spelling}}
    loaded = SymmetrySearch.from_state_dict(other)  # a state written with either spelling loads, normalised
    assert loaded.state_dict() == state
    assert canonical_choice(spelling, "estimator", ESTIMATORS) == "neighbours"
    with pytest.raises(ValueError, match="candidates must be one of"):
        SymmetrySearch(S1, candidates="Neighbours")


def test_a_new_estimator_is_one_registry_entry(monkeypatch):
    """The search looks its estimator up by name: an entry in the registry is enough, SymmetrySearch is not edited."""
    monkeypatch.setitem(ESTIMATOR_REGISTRY, "worst", Estimator(lambda stats, context: -stats[1]))
    s = SymmetrySearch(S1, epsilon=0.0, estimator="worst", start=G4.subgroup("K_0"))
    for name, r in [("H_4", 1.0), ("K_0", 2.0), ("H_{2,0}", 0.5)]:
        s.report(G4.subgroup(name), r)
    assert s.value(G4.subgroup("K_0")) == -2.0
    assert s.step() == G4.subgroup("H_{2,0}")  # the lowest return is now the best value
    assert s.state_dict()["settings"]["estimator"] == "worst"
    with pytest.raises(ValueError, match="report_evaluation needs estimator='neighbours', not 'worst'"):
        s.report_evaluation(s.current, 1.0)
