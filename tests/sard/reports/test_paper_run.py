"""benchmarks/paper/run.py: the grid's finished runs are collected (small files only) and reported; the unfinished
ones are listed with how far they got."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from grid_files import load_script, write_grid

from sard.page import to_markdown
from sard.report import budget_blocks, load_runs

RUN = Path(__file__).resolve().parents[3] / "benchmarks" / "paper" / "run.py"


def _load():
    return load_script(RUN)


def _grid(folder: Path, timesteps: int) -> Path:
    return write_grid(folder, ["sard", "transform2act"], {"timesteps": timesteps, "workers": 1}, seeds=(0, 1))


def test_the_paper_run_collects_finished_runs_and_reports(tmp_path, capsys):
    paper = _load()
    results = tmp_path / "grid"
    doc = tmp_path / "results.md"
    doc.write_text("# Results\n\n" + "".join(f"<!-- grid:{k} -->\nold\n<!-- /grid:{k} -->\n\nprose\n\n"
                                           for k in ("status", "table", "comparison")))
    assert paper.main(["--grid", str(_grid(tmp_path, 300)), "--doc", str(doc)]) == 0  # results: beside grid.toml
    assert results == tmp_path / "grid" and results.is_dir()
    report = {p.name for p in (results / "report").iterdir()}
    assert {"best-LocomotionFlat-sard.png", "best-LocomotionFlat-transform2act.png"} <= report
    assert not any(name.endswith(".gif") for name in report)  # stills only, by default
    assert ".gif" not in (results / "report" / "index.md").read_text()
    page = doc.read_text()
    assert "old" not in page and page.count("prose") == 3
    for name in ("status.md", "report/table.md", "report/comparison.md"):
        assert (results / name).read_text() in page
    copied = sorted(p.relative_to(results / "runs").as_posix() for p in (results / "runs").glob("*/*/*"))
    assert copied == ["LocomotionFlat/sard/seed0", "LocomotionFlat/sard/seed1", "LocomotionFlat/transform2act/seed0",
                      "LocomotionFlat/transform2act/seed1"]
    for run in copied:
        names = {p.name for p in (results / "runs" / run).iterdir()}
        assert names == set(paper.SMALL_FILES)  # no checkpoint travels
        assert (results / "runs" / run / "metrics.jsonl").read_text() == \
            (tmp_path / "runs" / run / "metrics.jsonl").read_text()
    for name in ("index.md", "table.md", "comparison.md"):
        assert (results / "report" / name).is_file()
    links = set(re.findall(r"`(\.\./runs/[^`]+)`", (results / "report" / "index.md").read_text()))
    assert links == {f"../runs/{run}" for run in copied}  # the report reads the copies: its links resolve in git
    assert (results / "status.md").read_text().count("| done |") == 4
    assert "Welch" in (results / "report" / "index.md").read_text()
    assert "4 of 4 runs at the budget" in capsys.readouterr().out

    # the runs read at an earlier budget, from the same copies: report/budgets.md and the page's budgets section
    doc.write_text(page + "<!-- grid:budgets -->\nold\n<!-- /grid:budgets -->\n")
    assert paper.main(["--grid", str(tmp_path / "grid.toml"), "--no-train", "--no-render", "--budgets", "1,300",
                       "--doc", str(doc)]) == 0
    budgets = (results / "report" / "budgets.md").read_text()
    assert budgets == to_markdown(budget_blocks(load_runs([results / "runs"]), [1, 300])) and budgets in doc.read_text()
    assert "| LocomotionFlat | 1 |" in budgets and "| LocomotionFlat | 300 |" in budgets
    assert paper.main(["--grid", str(tmp_path / "grid.toml"), "--no-train", "--no-render"]) == 0
    assert not (results / "report" / "budgets.md").exists()  # a call without --budgets leaves no stale tables
    capsys.readouterr()

    # a larger budget (the next stage's), not trained: nothing is at it, every run is partial and the copies are gone
    assert paper.main(["--grid", str(tmp_path / "grid.toml"), "--timesteps", str(10**6), "--results", str(results),
                       "--no-train"]) == 1
    status = (results / "status.md").read_text()
    assert status.count("| partial |") == 4 and "of 1,000,000 |" in status
    assert not (results / "runs").exists()
    assert "no run has reached the budget of 1,000,000 steps" in capsys.readouterr().err


def test_update_doc_names_a_missing_marker():
    paper = _load()
    assert paper.update_doc("a\n<!-- grid:x -->\nold\n<!-- /grid:x -->\nb", {"x": "new"}) == \
        "a\n<!-- grid:x -->\nnew\n<!-- /grid:x -->\nb"
    with pytest.raises(ValueError, match="no section <!-- grid:table -->"):
        paper.update_doc("no markers", {"table": "t"})


def test_the_paper_run_names_a_bad_grid(tmp_path, capsys):
    bad = tmp_path / "grid.toml"
    bad.write_text('out = "runs"\nmethods = ["nope"]\ntasks = ["LocomotionFlat"]\nseeds = [0]\n')
    assert _load().main(["--grid", str(bad), "--results", str(tmp_path / "r"), "--no-train"]) == 2
    assert "nope" in capsys.readouterr().err
    assert _load().main(["--grid", str(RUN.parent / "comparison.toml"), "--timesteps", "0", "--no-train"]) == 2
    assert "--timesteps must be an int >= 1, got 0" in capsys.readouterr().err
    for bad in ("1,x", "0"):
        with pytest.raises(SystemExit):
            _load().main(["--grid", str(RUN.parent / "comparison.toml"), "--no-train", "--budgets", bad])
        assert "--budgets" in capsys.readouterr().err


@pytest.mark.parametrize(("name", "runs"), [("comparison.toml", 24 + 4 + 4), ("planar.toml", 18)])
def test_the_committed_grids_load_with_one_budget(name, runs):
    from sard.experiments import load_grid

    grid = load_grid(RUN.parent / name)
    assert {s.config.timesteps for s in grid.runs()} == {grid.runs()[0].config.timesteps} and len(grid.runs()) == runs
