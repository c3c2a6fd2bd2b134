"""docs/results.md and docs/planar.md show what the committed grids produced: their tables are those of the committed
run files."""

from __future__ import annotations

from pathlib import Path

import pytest

from sard.page import to_markdown
from sard.report import comparison_blocks, comparisons, load_runs, search_summary, table_markdown

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "benchmarks" / "paper" / "comparison"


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


def test_the_written_conclusions_are_those_of_the_committed_runs():
    """The hand-written part of docs/results.md (and the README's sentence) states verdicts, p bounds and the search's
    behaviour at a stage; this pins them to the committed runs, so that a new collection fails here until the prose
    is rewritten for it."""
    runs = load_runs([RESULTS / "runs"])
    doc, readme = (ROOT / "docs" / "results.md").read_text(), (ROOT / "README.md").read_text()
    assert {r.config.timesteps for r in runs} == {262_144} and len(runs) == 24
    assert "stage 1 (262,144 steps per run) is complete, three seeds of every cell" in doc
    assert "262,144 steps per run and three seeds, SARD beats none of them" in readme
    tests = {(task, baseline): (final, area) for task, baseline, final, area in comparisons(runs)}
    for baseline in ("transform2act", "handcrafted-ant", "fixed:H_{2,0}"):  # LocomotionFlat: below all three
        final, area = tests["LocomotionFlat", baseline]
        assert final.verdict() == area.verdict() == "lower" and max(final.p, area.p) < 0.01
    for baseline in ("transform2act", "fixed:H_{2,0}"):  # PointNav: cannot tell
        final, area = tests["PointNav", baseline]
        assert final.verdict() == area.verdict() == "cannot tell" and min(final.p, area.p) >= 0.42
    final, area = tests["PointNav", "handcrafted-ant"]
    assert final.verdict() == area.verdict() == "lower" and max(final.p, area.p) < 0.025
    assert "p < 0.01" in doc and "p ≥ 0.42" in doc and "p < 0.025" in doc
    searches = [search_summary(r) for r in runs if r.method == "sard"]
    assert min(s.points for s in searches) == 20 and max(s.points for s in searches) == 25
    assert min(s.switches for s in searches) == 22 and max(s.switches for s in searches) == 26
    assert len(list(runs[0].config.space().points)) == 40
    assert "tried 20 to 25 of the 40 points of the K = 3 space and switched 22 to 26 times" in doc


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
