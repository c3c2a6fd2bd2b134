"""docs/results.md and docs/planar.md show what the committed grids produced: their tables are those of the committed
run files."""

from __future__ import annotations

from pathlib import Path

import pytest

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

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "benchmarks" / "paper" / "comparison"
#: The comparison's stages so far (docs/results.md, "By budget"): the last is the committed runs' own budget.
STAGES = (262_144, 524_288)
#: The folders that keep an earlier stage's tables as committed then (seeds 0 to 2), and that stage's budget.
COMMITTED_STAGES = {"stage1": 262_144, "stage2a": 524_288}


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
    stage's, the seeds it had give the tables it committed (kept in stage1/ and stage2a/), and at the last stage's
    they are the runs themselves."""
    runs = load_runs([RESULTS / "runs"])
    assert {r.config.timesteps for r in runs} == {STAGES[-1]}
    budgets = to_markdown(budget_blocks(runs, STAGES))
    assert (RESULTS / "report" / "budgets.md").read_text() == budgets
    assert budgets in (ROOT / "docs" / "results.md").read_text()
    assert all(at_budget(r, STAGES[-1]) == r for r in runs)
    for folder, steps in COMMITTED_STAGES.items():  # the earlier stages' seeds, read at their budgets
        earlier = [r for r in load_runs([RESULTS / "runs"], until=steps) if r.seed in (0, 1, 2)]
        assert table_markdown(earlier) == (RESULTS / folder / "table.md").read_text(), folder
        assert to_markdown(comparison_blocks(earlier)) == (RESULTS / folder / "comparison.md").read_text(), folder


def test_the_written_conclusions_are_those_of_the_committed_runs():
    """The hand-written part of docs/results.md (and the README's sentence) states verdicts, p values and the search's
    behaviour at a stage; this pins them to the committed runs, so that a new collection fails here until the prose
    is rewritten for it."""
    runs = load_runs([RESULTS / "runs"])
    doc, readme = (ROOT / "docs" / "results.md").read_text(), (ROOT / "README.md").read_text()
    assert {r.config.timesteps for r in runs} == {524_288} and len(runs) == 24
    assert "stage 2a (524,288 steps per run) is complete, three seeds of every cell" in doc
    assert "at 524,288\nsteps per run and three seeds, SARD beats none of them" in readme
    tests = {(task, baseline): (final, area) for task, baseline, final, area in comparisons(runs)}
    verdicts = {key: (final.verdict(), area.verdict()) for key, (final, area) in tests.items()}
    assert verdicts == {
        ("LocomotionFlat", "transform2act"): ("cannot tell", "lower"),
        ("LocomotionFlat", "handcrafted-ant"): ("lower", "lower"),
        ("LocomotionFlat", "fixed:H_{2,0}"): ("cannot tell", "cannot tell"),
        ("PointNav", "transform2act"): ("cannot tell", "cannot tell"),
        ("PointNav", "handcrafted-ant"): ("lower", "lower"),
        ("PointNav", "fixed:H_{2,0}"): ("cannot tell", "cannot tell")}
    p = {key: (round(final.p, 3), round(area.p, 3)) for key, (final, area) in tests.items()}
    assert p["LocomotionFlat", "transform2act"] == (0.616, 0.003) and "p = 0.62" in doc and "(p = 0.003)" in doc
    assert p["LocomotionFlat", "fixed:H_{2,0}"] == (0.070, 0.065) and "(p = 0.070 and 0.065)" in doc
    assert p["PointNav", "transform2act"] == (0.135, 0.079) and "p = 0.135 on the final return, 0.079" in doc
    assert min(p["PointNav", "fixed:H_{2,0}"]) >= 0.16 and "p ≥ 0.16 on both measures" in doc
    assert max(p["LocomotionFlat", "handcrafted-ant"] + p["PointNav", "handcrafted-ant"]) < 0.02
    stage1 = {(t, b): f for t, b, f, _ in comparisons(load_runs([RESULTS / "runs"], until=STAGES[0]))}
    assert round(stage1["LocomotionFlat", "transform2act"].p, 3) == 0.007 and "it was below it at p = 0.007" in doc
    searches = [search_summary(r) for r in runs if r.method == "sard"]
    assert {min(len(r.metrics) for r in runs if r.method == "sard"), max(len(r.metrics) for r in runs
                                                                          if r.method == "sard")} == {53, 55}
    assert (min(s.points for s in searches), max(s.points for s in searches)) == (25, 31)
    assert (min(s.switches for s in searches), max(s.switches for s in searches)) == (26, 32)
    held = [max(count for _, count in s.held) for s in searches]
    assert (min(held), max(held)) == (12, 26)
    assert len(list(runs[0].config.space().points)) == 40
    assert "In 53 to 55 iterations each SARD run tried 25 to 31 of the 40 points" in doc
    assert "switched 26 to 32 times, but each held one point for 12 to 26 iterations" in doc
    finals = [s.final.name for s in searches]
    assert len(set(finals)) == 6 and "H_4" not in finals and "H_{2,0}" not in finals
    cells = {(m, t, steps): c for steps in STAGES
             for (m, t), c in summary_table(load_runs([RESULTS / "runs"], until=steps)).items()}
    for method in ("sard", "transform2act", "fixed:H_{2,0}"):  # the means the prose cites
        assert f"({cells[method, 'LocomotionFlat', STAGES[-1]].mean:.1f} ± " in doc
        assert f"({cells[method, 'PointNav', STAGES[-1]].mean:.1f} ± " in doc
        assert f"{cells[method, 'LocomotionFlat', STAGES[0]].mean:.1f} to " in doc
        assert f"{cells[method, 'PointNav', STAGES[0]].mean:.1f} to " in doc
    for task in ("PointNav", "LocomotionFlat"):  # SARD's relative gain is the largest, its absolute one is not
        gain = {m: (cells[m, task, STAGES[-1]].mean, cells[m, task, STAGES[0]].mean) for m in
                ("sard", "transform2act", "fixed:H_{2,0}", "handcrafted-ant")}
        assert max(gain, key=lambda m: gain[m][0] / gain[m][1]) == "sard"
        assert all(gain[m][0] - gain[m][1] >= gain["sard"][0] - gain["sard"][1] for m in ("fixed:H_{2,0}",
                                                                                          "handcrafted-ant"))
    assert "SARD gained the most relative to where it started" in doc and "did not shrink" in doc
    for task in ("PointNav", "LocomotionFlat"):  # beside the paper: SARD's mean over Transform2Act's
        ratio = cells["sard", task, STAGES[-1]].mean / cells["transform2act", task, STAGES[-1]].mean
        assert f"| {ratio:.2f} (p = " in doc
    early = [search_summary(r) for r in load_runs([RESULTS / "runs"], until=STAGES[0]) if r.method == "sard"]
    assert max(count for s in early for _, count in s.held) == 5 and "more than 5 iterations" in doc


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
