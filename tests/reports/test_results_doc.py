"""docs/results.md shows what the committed grid produced: its tables are those of the committed run files."""

from __future__ import annotations

from pathlib import Path

from sard.page import to_markdown
from sard.report import comparison_blocks, load_runs, table_markdown

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "benchmarks" / "paper" / "comparison"


def test_the_results_page_tables_are_the_committed_grid():
    runs = load_runs([RESULTS / "runs"])
    assert runs, "no committed runs under benchmarks/paper/comparison/runs"
    doc = (ROOT / "docs" / "results.md").read_text()
    table = table_markdown(runs)
    assert (RESULTS / "report" / "table.md").read_text() == table  # the report was written from these runs
    assert table in doc
    tests = to_markdown(comparison_blocks(runs))
    if tests:
        assert (RESULTS / "report" / "comparison.md").read_text() == tests and tests in doc
    assert (RESULTS / "status.md").read_text() in doc
    for run in runs:  # every committed run is at the grid's budget, with no checkpoint beside it
        assert run.metrics[-1]["total_steps"] >= run.config.timesteps
        assert not any(run.path.glob("checkpoint*"))
