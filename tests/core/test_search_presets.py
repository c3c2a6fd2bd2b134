"""The search's named presets (symdesign.search.presets), each pinned by a small hand-made trace: which point it
moves to, and when."""

from __future__ import annotations

import pytest

import symdesign as sd
from symdesign.search import PRESETS, preset_settings

G4 = sd.Dihedral(4)
K1 = sd.SymmetrySpace(G4, K=1)
K3 = sd.SymmetrySpace(G4, K=3)
H4, K0, H20 = G4.trivial, G4.subgroup("K_0"), G4.subgroup("H_{2,0}")


def test_preset_settings():
    assert preset_settings(None, {})[0] == "duel"
    assert preset_settings(None, {"epsilon": 0.5})[0] == "greedy"  # a greedy setting keeps pre-preset code's meaning
    assert preset_settings("paper", {"epsilon": None})[1]["epsilon"] == 0.01
    assert set(PRESETS) == {"duel", "paper", "published", "trend", "greedy"}
    assert all(set(p) == set(PRESETS["greedy"]) for p in PRESETS.values())  # every preset is complete


def test_preset_settings_errors():
    with pytest.raises(ValueError, match="preset must be one of"):
        preset_settings("latest", {})
    with pytest.raises(ValueError, match=r"unknown search settings \['epsilonn'\]"):
        preset_settings("duel", {"epsilonn": 0.1})
    with pytest.raises(ValueError, match="preset must be one of"):
        sd.SymmetrySearch(K1, preset="Paper")
    with pytest.raises(ValueError, match="estimator='neighbours' evaluates candidates outside the batches"):
        sd.SymmetrySearch(K1, preset="duel", estimator="neighbours")


def test_paper_values_start_at_zero():
    """Section 4.2: a positive return keeps the search where it is (an unvisited neighbour is worth 0), a negative
    one sends it to a neighbour; the pre-preset rule leaves for an unvisited neighbour either way."""
    paper = sd.SymmetrySearch(K1, preset="paper", epsilon=0.0, seed=0)
    paper.report(H4, 1.0)
    assert paper.step() == H4
    paper.report(H4, -1.0)
    assert paper.step() in K1.neighbors(H4) - {H4}
    greedy = sd.SymmetrySearch(K1, preset="greedy", epsilon=0.0, seed=0)
    greedy.report(H4, 1.0)
    assert greedy.step() != H4  # optimism: every unvisited neighbour counts as better
    assert (paper.estimator, PRESETS["paper"]["epsilon"], paper.candidate_rule) == ("latest", 0.01, "neighbours")


def test_published_evaluates_whole_subgroups_first_with_an_ema_from_zero():
    s = sd.SymmetrySearch(K3, preset="published", seed=0)
    assert s.evaluation_due() == tuple(sorted(K1.neighbors(H4), key=lambda p: p.name))  # whole subgroups only
    for p in s.evaluation_due():
        s.report_evaluation(p, 10.0 if p == K0 else 5.0)
    assert s.value(K0) == pytest.approx(2.0)  # 0.2 * 10 from 0, no bias correction
    assert s.step() == K0  # argmax (epsilon = 0)
    for _ in range(18):  # iterations 1..18 still whole subgroups
        assert all(not isinstance(p, sd.Midpoint) for p in s.evaluation_due())
        for p in s.evaluation_due():
            s.report_evaluation(p, 10.0 if p == K0 else 5.0)
        assert s.step() == K0
    assert s.iteration == 19
    assert any(isinstance(p, sd.Midpoint) for p in s.evaluation_due())  # from iteration 19 on: Neighbor in K = 3


def test_trend_is_the_committed_runs_rule():
    trend = sd.SymmetrySearch(K3, preset="trend")
    legacy = sd.SymmetrySearch(K3, estimator="trend")
    assert trend.state_dict()["settings"] == {**legacy.state_dict()["settings"], "preset": "trend"}
    for r in (1.0, 2.0, 0.5):
        for s in (trend, legacy):
            s.report(s.current, r)
        assert trend.step() == legacy.step()


def _feed(search: sd.SymmetrySearch, mean: dict, n: int = 40, spread: float = 0.1) -> None:
    """One iteration: assign ``n`` episodes, report returns ``mean[point] +- spread`` (deterministic), step."""
    points = search.assign(n)
    returns = [mean.get(p.name, 0.0) + spread * (-1) ** i for i, p in enumerate(points)]
    search.report_episodes(points, returns)
    search.step()


def test_duel_moves_when_the_challenger_is_better():
    s = sd.SymmetrySearch(K1, seed=0, screen=0, horizon=100)
    challenger = s.assign(40)[-1]
    assert challenger in K1.neighbors(H4) - {H4}
    _feed(s, {"H_4": 1.0, challenger.name: 2.0})  # 8 episodes at the challenger (share 0.2), 32 at H_4
    assert s.current == challenger and s.history[-1].value == pytest.approx(1.0)


def test_duel_drops_a_worse_challenger_and_tries_the_least_tried_next():
    s = sd.SymmetrySearch(K1, seed=0, screen=0, horizon=100)
    first = s.assign(40)[-1]
    _feed(s, {"H_4": 1.0, first.name: 0.0})
    assert s.current == H4
    second = s.assign(40)[-1]
    assert second != first and second in K1.neighbors(H4)


def test_duel_drops_an_undecided_challenger_after_max_duel():
    s = sd.SymmetrySearch(K1, seed=0, screen=0, horizon=100, max_duel=3)
    first = s.assign(40)[-1]
    for _ in range(3):
        _feed(s, {}, spread=1.0)  # equal means: undecided
    assert s.current == H4 and s._duel.challenger is None and s._duel.tried == {first: 1}


def test_duel_share_falls_to_zero_and_the_end_trains_one_point():
    s = sd.SymmetrySearch(K1, seed=0, screen=0, horizon=10, share=0.5, explore_fraction=0.5)
    counts = []
    for _ in range(8):
        points = s.assign(20)
        counts.append(sum(p != s.current for p in points))
        s.report_episodes(points, [0.0] * len(points))
        s.step()
    assert counts == [10, 8, 6, 4, 2, 0, 0, 0]


def test_duel_screening_moves_to_the_best_screened_point():
    s = sd.SymmetrySearch(K3, seed=0, horizon=20)  # screening for round(0.15 * 20) = 3 iterations
    screened = set(s.assign(50))
    assert screened == {H4, *G4.subgroups()}  # reach 3: every subgroup of Dih_4
    s.step()  # nothing reported in iteration 0
    for _ in range(2):
        _feed(s, {"H_{2,0}": 3.0, "K_0": 2.0}, n=50)
    assert s.iteration == 3 and s.current == H20


def test_duel_screening_stays_without_evidence():
    s = sd.SymmetrySearch(K3, seed=0, horizon=20)
    for _ in range(3):
        _feed(s, {}, n=50, spread=1.0)
    assert s.current == H4


def test_duel_direction_up():
    s = sd.SymmetrySearch(K3, seed=0, screen=0, direction="up", start=H20)
    assert all(sd.point_endpoints(p)[1].order >= 4 for p in s.candidates())
    challengers = {s.assign(10)[-1]}
    assert all(sd.search.duel.height(p) > 4 for p in challengers)
