"""docs/results.md and docs/planar.md show what the committed grids produced: their tables are those of the committed
run files."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest

import symdesign as sd
from sard.page import to_markdown
from sard.report import (
    at_budget,
    budget_blocks,
    comparison_blocks,
    comparisons,
    load_runs,
    search_summary,
    summary_table,
    table_markdown,
)

ROOT = Path(__file__).resolve().parents[3]
RESULTS = ROOT / "benchmarks" / "paper" / "comparison"
#: The comparison's stages so far (docs/results.md, "By budget"): the last is the committed runs' own budget.
STAGES = (262_144, 524_288, 1_048_576, 1_179_648)
#: The folders that keep an earlier stage's tables as committed then: that stage's budget and the seeds it had.
COMMITTED_STAGES = {"stage1": (262_144, (0, 1, 2)), "stage2a": (524_288, (0, 1, 2)),
                    "stage2b": (1_048_576, (0, 1, 2, 3, 4))}


@pytest.mark.parametrize(("page", "results"), [("results.md", RESULTS), ("planar.md", RESULTS.parent / "planar")])
def test_the_results_page_tables_are_the_committed_grid(page, results):
    runs = load_runs([results / "runs"])
    assert runs, f"no committed runs under {results / 'runs'}"
    doc = (ROOT / "docs" / page).read_text()
    table = table_markdown(runs)
    assert (results / "report" / "table.md").read_text() == table  # the report was written from these runs
    assert table in doc
    tests = to_markdown(comparison_blocks(runs))
    if tests:
        assert (results / "report" / "comparison.md").read_text() == tests and tests in doc
    assert (results / "status.md").read_text() in doc
    for run in runs:  # every committed run is at the grid's budget, with no checkpoint beside it
        assert run.metrics[-1]["total_steps"] >= run.config.timesteps
        assert not any(run.path.glob("checkpoint*"))


def test_every_stage_is_read_from_the_same_runs():
    """docs/results.md's "By budget" tables are the committed runs read at each stage's budget; read at an earlier
    stage's, the seeds it had give the tables it committed (kept in stage1/, stage2a/ and stage2b/), and at the last
    stage's they are the runs themselves."""
    runs = load_runs([RESULTS / "runs"])
    assert {r.config.timesteps for r in runs} == {STAGES[-1]}
    budgets = to_markdown(budget_blocks(runs, STAGES))
    assert (RESULTS / "report" / "budgets.md").read_text() == budgets
    assert budgets in (ROOT / "docs" / "results.md").read_text()
    assert all(at_budget(r, STAGES[-1]) == r for r in runs)
    for folder, (steps, had) in COMMITTED_STAGES.items():  # the earlier stages' seeds, read at their budgets
        earlier = [r for r in load_runs([RESULTS / "runs"], until=steps) if r.seed in had]
        assert table_markdown(earlier) == (RESULTS / folder / "table.md").read_text(), folder
        assert to_markdown(comparison_blocks(earlier)) == (RESULTS / folder / "comparison.md").read_text(), folder


def _tests(runs: list) -> dict:
    """SARD against each baseline, keyed by ``(task, baseline)``: ``(final return, curve area)`` comparisons."""
    return {(task, baseline): (final, area) for task, baseline, final, area in comparisons(runs)}


def test_the_written_conclusions_are_those_of_the_committed_runs():
    """The hand-written part of docs/results.md (and the README's sentence) states verdicts, p values and the search's
    behaviour at a stage; this pins them to the committed runs, so that a new collection fails here until the prose
    is rewritten for it. Phrases are matched with their line breaks read as spaces."""
    s1, s2a, s2b, s2c = STAGES
    runs = load_runs([RESULTS / "runs"])
    staged = {steps: load_runs([RESULTS / "runs"], until=steps) for steps in STAGES}  # each stage read once
    doc = " ".join((ROOT / "docs" / "results.md").read_text().split())
    readme = " ".join((ROOT / "README.md").read_text().split())
    assert {r.config.timesteps for r in runs} == {s2c} and len(runs) == 32
    five = {("sard", "PointNav"), ("transform2act", "PointNav"), ("sard", "LocomotionFlat"),
            ("fixed:H_{2,0}", "LocomotionFlat")}
    seeds = {(m, t): sorted(r.seed for r in runs if (r.method, r.task) == (m, t)) for m, t in summary_table(runs)}
    assert all(v == ([0, 1, 2, 3, 4] if (m, t) in five else [0, 1, 2]) for (m, t), v in seeds.items())
    assert ("stage 2c (1,179,648 steps per run) is complete, three seeds of every cell and five of PointNav's SARD "
            "and Transform2Act and of LocomotionFlat's SARD and fixed `H_{2,0}`") in doc
    designed = [r.metrics[-1]["env_steps"] for r in runs if r.method != "handcrafted-ant"]
    assert min(designed) >= 1_000_000 and (round(min(designed) / 1e6, 2), round(max(designed) / 1e6, 2)) == (1.06, 1.12)
    assert all(r.metrics[-1]["design_steps"] == 0 for r in runs if r.method == "handcrafted-ant")
    at2b = [r for r in staged[s2b] if r.method != "handcrafted-ant"]
    assert max(r.metrics[-1]["env_steps"] for r in at2b) < 1_000_000
    assert "every run has at least 1M control steps (1.06M to 1.12M of a designed robot's" in doc
    assert ("at 1,179,648 steps per run (2.4% of the paper's budget), SARD beats no baseline. It cannot be told from "
            "Transform2Act on either task (its lead on PointNav's final return, p = 0.047 one stage earlier, did not "
            "last), the fixed `H_{2,0}` prior is ahead of it on LocomotionFlat (p = 0.005, five seeds)") in readme
    tests = _tests(runs)
    verdicts = {key: (final.verdict(), area.verdict()) for key, (final, area) in tests.items()}
    assert verdicts == {
        ("LocomotionFlat", "transform2act"): ("cannot tell", "cannot tell"),
        ("LocomotionFlat", "handcrafted-ant"): ("lower", "lower"),
        ("LocomotionFlat", "fixed:H_{2,0}"): ("lower", "lower"),
        ("PointNav", "transform2act"): ("cannot tell", "cannot tell"),
        ("PointNav", "handcrafted-ant"): ("lower", "lower"),
        ("PointNav", "fixed:H_{2,0}"): ("cannot tell", "cannot tell")}
    counts = [sum(v.count(word) for v in verdicts.values()) for word in ("higher", "lower", "cannot tell")]
    assert counts == [0, 6, 6]
    assert "Of the twelve tests at this stage, none says higher, six lower and six cannot tell" in doc
    p = {key: (round(final.p, 3), round(area.p, 3)) for key, (final, area) in tests.items()}
    assert p["PointNav", "transform2act"] == (0.601, 0.104)
    assert "cannot be told apart (p = 0.60 on the final return, 0.10 on the curve area)" in doc
    before = _tests(staged[s2b])
    f2b, a2b = before["PointNav", "transform2act"]
    assert (round(f2b.p, 3), f2b.verdict(), round(a2b.p, 3)) == (0.047, "higher", 0.098)
    assert sum(f.verdict() == "higher" or a.verdict() == "higher" for f, a in before.values()) == 1
    assert "Transform2Act's at p = 0.047, the only \"higher\" this grid has produced" in doc
    assert "the curve area moves less (p = 0.098 at stage 2b)" in doc
    assert round(s2c - s2b) == 131_072 and "did not last the next 131,072 steps" in doc
    pn2b = {r.seed: r.metrics[-1]["mean_return"] for r in staged[s2b]
            if (r.method, r.task) == ("sard", "PointNav")}
    pn2c = {r.seed: r.metrics[-1]["mean_return"] for r in runs if (r.method, r.task) == ("sard", "PointNav")}
    assert (round(pn2b[2], 1), round(pn2c[2], 1)) == (157.0, 49.4) and "(seed 2) dropped from 157.0 to 49.4" in doc
    first3 = _tests([r for r in staged[s2b] if r.seed in (0, 1, 2)])
    assert round(first3["PointNav", "transform2act"][0].p, 3) == 0.307
    assert "(with their first three seeds, p = 0.307)" in doc
    lf3 = first3["LocomotionFlat", "fixed:H_{2,0}"]
    assert (round(lf3[0].p, 3), round(lf3[1].p, 3)) == (0.128, 0.055)
    assert "With three seeds, at stage 2b, the test could not tell (p = 0.128 and 0.055)" in doc
    assert "curve areas then differed at p = 0.055 (their final returns at p = 0.128)" in doc
    assert (round(p["PointNav", "fixed:H_{2,0}"][0], 2), round(p["PointNav", "fixed:H_{2,0}"][1], 2)) == (0.22, 0.21)
    assert "the test cannot tell (p = 0.22 and 0.21)" in doc
    assert p["LocomotionFlat", "fixed:H_{2,0}"] == (0.005, 0.002)
    assert "SARD is lower on both measures (p = 0.005 and 0.002)" in doc
    assert round(tests["LocomotionFlat", "fixed:H_{2,0}"][0].diff) == -45 and "by 45 on the final return" in doc
    every = [c for steps in STAGES for c in _tests(staged[steps])["LocomotionFlat", "fixed:H_{2,0}"]]
    assert all(c.verdict() == "lower" for c in every) and round(max(c.p for c in every), 3) == 0.012
    assert "(SARD lower on both measures, p ≤ 0.012)" in doc
    assert p["LocomotionFlat", "transform2act"] == (0.741, 0.145)
    assert "(p = 0.741 on the final return, 0.145 on the curve area)" in doc
    assert max(p["LocomotionFlat", "handcrafted-ant"] + p["PointNav", "handcrafted-ant"]) < 0.01
    assert "(p < 0.01 on both measures)" in doc
    earlier = {steps: _tests(staged[steps]) for steps in (s1, s2a)}
    assert round(earlier[s1]["LocomotionFlat", "transform2act"][0].p, 3) == 0.009
    assert earlier[s1]["LocomotionFlat", "transform2act"][1].verdict() == "lower"
    assert round(earlier[s2a]["LocomotionFlat", "transform2act"][1].p, 3) == 0.001
    assert "(p = 0.009 on the final return), and at stage 2a still on the curve area (p = 0.001)" in doc
    searches = [(r, search_summary(r)) for r in runs if r.method == "sard"]
    assert (min(len(r.metrics) for r, _ in searches), max(len(r.metrics) for r, _ in searches)) == (111, 118)
    assert (min(s.switches for _, s in searches), max(s.switches for _, s in searches)) == (28, 61)
    assert len(searches) == 10 and "In 111 to 118 iterations the ten SARD runs switched 28 to 61 times" in doc
    assert len(list(runs[0].config.space().points)) == 40
    assert (min(s.points for _, s in searches), max(s.points for _, s in searches)) == (25, 40)
    assert sum(s.points == 40 for _, s in searches) == 3 and "tried 25 to 40 of the 40 points" in doc
    assert "(three of them all 40)" in doc
    held = [max(count for _, count in s.held) for _, s in searches]
    assert (min(held), max(held)) == (30, 90) and "Each held one point for 30 to 90 iterations" in doc
    finals = [s.final.name for _, s in searches]
    assert "H_4" not in finals and "H_{2,0}" not in finals and len(set(finals)) == 8
    assert "the ten runs ended on eight distinct points" in doc
    toward = sorted(f for f in finals if f.split("@")[0].endswith("->H_{2,0}"))
    assert toward == ["H_2->H_{2,0}@1/3", "K_0->H_{2,0}@1/3"] + ["K_2->H_{2,0}@1/3"] * 3
    assert ("five ended on a midpoint of an edge that ends there, a third of the way from the smaller group "
            "(`K_2->H_{2,0}@1/3` three times, `K_0->H_{2,0}@1/3` and `H_2->H_{2,0}@1/3` once each)") in doc
    nearest = {}  # the paper's count (its section on the learned symmetry): a midpoint as its nearer subgroup
    for r, s in searches:
        lower, upper, t = sd.point_endpoints(s.final)
        nearest[r.task, r.seed] = (lower if t < Fraction(1, 2) else upper).name
    assert sorted(k for k, v in nearest.items() if v == "H_{1,0}") == [("PointNav", 0)]
    assert "H_{2,0}" not in nearest.values()
    assert ("none ended at `H_{2,0}` and one, on PointNav, at `H_{1,0}`; the paper's runs ended at `H_{2,0}` in "
            "45.83% and at `H_{1,0}` in 29.17% of its experiments") in doc
    cells = {(m, t, steps): c for steps in STAGES for (m, t), c in summary_table(staged[steps]).items()}
    for method in ("sard", "transform2act", "fixed:H_{2,0}"):  # the means the prose cites, and the gains
        for task in ("LocomotionFlat", "PointNav"):
            last, mid, early = (cells[method, task, x] for x in (s2c, s2b, s2a))
            assert f"({last.mean:.1f} ± {last.std:.1f}" in doc, (method, task)
            assert f"{early.mean:.1f} to {mid.mean:.1f}" in doc, (method, task)
    assert "SARD's mean fell from 120.9 to 104.8 while Transform2Act's rose from 73.9 to 87.4" in doc
    gains = {(m, t): cells[m, t, s2b].mean / cells[m, t, s2a].mean
             for m in ("sard", "transform2act", "fixed:H_{2,0}", "handcrafted-ant") for t in ("LocomotionFlat",
                                                                                              "PointNav")}
    assert all(1.8 < g < 2.7 for g in gains.values()) and "every method roughly doubled its final return" in doc
    assert [f"{gains[m, t]:.1f}" for m in ("sard", "transform2act", "fixed:H_{2,0}")
            for t in ("LocomotionFlat", "PointNav")] == ["2.0", "2.5", "1.9", "2.7", "1.9", "2.2"]
    assert "SARD's rose 2.0 times on LocomotionFlat" in doc and "2.5 times on PointNav" in doc
    assert "Transform2Act's 1.9 and 2.7 times" in doc and "`H_{2,0}`'s 1.9 and 2.2 times" in doc
    catch_up = [cells["sard", t, s2a].mean / cells["sard", t, s1].mean for t in ("LocomotionFlat", "PointNav")]
    assert [round(g) for g in catch_up] == [4, 3] and "three- to fourfold catch-up" in doc
    assert all(f"{cells['sard', t, s1].mean:.1f} to {cells['sard', t, s2a].mean:.1f}" in doc
               for t in ("LocomotionFlat", "PointNav"))
    last_gains = {k: cells[(*k, s2c)].mean / cells[(*k, s2b)].mean
                  for k in summary_table(runs)}
    rest = [g for k, g in last_gains.items() if k != ("sard", "PointNav")]
    assert (f"{min(rest):.2f}", f"{max(rest):.2f}", f"{last_gains['sard', 'PointNav']:.2f}") == ("1.07", "1.18", "0.87")
    assert ("every final return rose 1.07 to 1.18 times but SARD's on PointNav, which fell to 0.87 of its value"
            in doc)
    ratio = cells["sard", "PointNav", s2c].mean / cells["transform2act", "PointNav", s2c].mean
    assert f"{ratio:.2f}" == "1.20" and "the paper's ratio of means there is 2.63, this grid's 1.20" in doc
    for task in ("PointNav", "LocomotionFlat"):  # beside the paper: SARD's mean over Transform2Act's
        ratio = cells["sard", task, s2c].mean / cells["transform2act", task, s2c].mean
        final = tests[task, "transform2act"][0]
        assert f"| {ratio:.2f} (p = {final.p:.2f}) |" in doc
    assert "this grid's 1,179,648 steps per run are 2.4% of the paper's 50M" in doc
    assert round(50_000_000 / s2c) == 42 and "measured at 42 times this budget" in doc


def test_the_planar_conclusions_are_those_of_the_committed_runs():
    """The hand-written part of docs/planar.md, pinned to the committed planar runs (as above)."""
    runs = load_runs([RESULTS.parent / "planar" / "runs"])
    doc = (ROOT / "docs" / "planar.md").read_text()
    assert len(runs) == 18 and "All 18 runs reached the budget" in doc
    tests = comparisons(runs)
    assert len(tests) == 3 and all(f.verdict() == a.verdict() == "cannot tell" for _, _, f, a in tests)
    assert min(min(f.p, a.p) for _, _, f, a in tests) >= 0.07 and "p ≥ 0.07 on both measures" in doc
    searches = {(r.task, r.seed): search_summary(r) for r in runs if r.method == "sard"}
    assert len(list(runs[0].config.space().points)) == 17
    whole = [s for s in searches.values() if s.points == 17]
    assert len(whole) == 6 and {min(s.switches for s in whole), max(s.switches for s in whole)} == {17, 20}
    held = {k: s for k, s in searches.items() if s.points < 17}
    assert set(held) == {("Locomotion2D", 1), ("Locomotion2D", 2), ("Swimmer", 1)}
    assert all(s.points == 12 and s.final.name == "H_2->K_0@1/3" and 12 <= s.settled_at <= 14 for s in held.values())
    assert "six\nof the nine SARD runs visited all 17, switching 17 to 20 times" in doc


def test_the_skeleton_groups_the_search_runs_trained():
    """docs/results.md: by skeleton group the ten final points are H_{2,0} five times, H_{1,0} twice, K_3 twice and
    H_1 once; 2-3% of each run's steps on a trivial skeleton, 13% to 90% on order 4 or 8."""
    from collections import Counter

    from sard.report_tables import skeleton_budget
    from symdesign.search import skeleton_group

    searching = [r for r in load_runs([RESULTS / "runs"]) if r.config.symmetry == "search"]
    assert len(searching) == 10
    finals = Counter(skeleton_group(search_summary(r).final).name for r in searching)
    assert finals == {"H_{2,0}": 5, "H_{1,0}": 2, "K_3": 2, "H_1": 1}
    budgets = [skeleton_budget(r) for r in searching]
    assert all(abs(sum(b.values()) - 1) < 1e-12 for b in budgets)
    assert all(0.015 <= b[1] < 0.035 for b in budgets)
    high = [b.get(4, 0) + b.get(8, 0) for b in budgets]
    assert round(min(high), 2) == 0.13 and round(max(high), 2) == 0.90
    doc = (ROOT / "docs" / "results.md").read_text()
    assert "`H_{2,0}` five times, `H_{1,0}` twice, `K_3` twice and `H_1` once" in doc


def test_the_stage3_plan_is_the_grid_files():
    """docs/results.md's pre-registered stage 3: its arms and seeds are the two grid files'."""
    from sard.experiments import load_grid

    cells = {}
    for name in ("stage3-locomotion.toml", "stage3-pointnav.toml"):
        for run in load_grid(ROOT / "benchmarks" / "paper" / name).runs():
            cells.setdefault((run.task, run.method), set()).add(run.seed)
            assert run.config.timesteps == 1_179_648
    ten, five = set(range(10)), set(range(5))
    assert cells == {("LocomotionFlat", "transform2act"): ten, ("LocomotionFlat", "fixed:H_{2,0}"): ten,
                     ("LocomotionFlat", "sard-trend"): five, ("LocomotionFlat", "sard"): ten,
                     ("LocomotionFlat", "sard-paper"): five, ("LocomotionFlat", "sard-up"): five,
                     ("PointNav", "transform2act"): five, ("PointNav", "fixed:H_{2,0}"): five,
                     ("PointNav", "sard"): five}
    doc = (ROOT / "docs" / "results.md").read_text()
    assert "## Stage 3: the plan (pre-registered)" in doc and "B > A, D > A and D > C" in doc
