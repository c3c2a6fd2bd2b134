"""The pre-registered analysis (sard.report_plan, sard.report_plots.plot_plan) over the committed stage-2c runs, and
stage 3's script (benchmarks/paper/stage3.py) against its committed plan."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest
from grid_files import load_script

from sard.experiments import load_grid
from sard.page import to_markdown
from sard.report import load_runs
from sard.report_plan import (
    PlannedTest,
    arm_budget_table,
    identical_runs,
    last_mean,
    measure_values,
    plan_blocks,
    planned_results,
)
from sard.report_plots import plot_plan
from sard.report_tables import curve_areas, point_skeleton, skeleton_budget
from sard.stats import holm, one_sided_p, paired_t, welch

ROOT = Path(__file__).resolve().parents[3]
PAPER = ROOT / "benchmarks" / "paper"
LOCO = "LocomotionFlat"


@pytest.fixture(scope="module")
def runs():
    return load_runs([PAPER / "comparison" / "runs"])  # stage 2c's; their searching arm is named "sard" there


def _values(runs, method, measure):
    chosen = sorted((r for r in runs if r.task == LOCO and r.method == method), key=lambda r: r.seed)
    if measure == "area":
        areas = curve_areas([r for r in runs if r.task == LOCO])
        return {r.seed: areas[r.path] for r in chosen}
    return {r.seed: sum(m["mean_return"] for m in r.metrics[-5:]) / 5 for r in chosen}


def test_planned_results(runs):
    tests = [PlannedTest(LOCO, "fixed:H_{2,0}", "transform2act", primary=True),
             PlannedTest(LOCO, "sard", "transform2act", primary=True),
             PlannedTest(LOCO, "sard", "fixed:H_{2,0}", measure="last5")]
    results = planned_results(runs, tests)
    ps = []
    for res, t in zip(results, tests):
        a, b = _values(runs, t.a, t.measure), _values(runs, t.b, t.measure)
        c = welch(list(a.values()), list(b.values()))
        assert res.welch == c and res.p == one_sided_p(c)
        common = sorted(set(a) & set(b))
        assert res.paired == paired_t([a[s] for s in common], [b[s] for s in common])
        ps.append(res.p)
    assert [r.p_holm for r in results[:2]] == holm(ps[:2]) and math.isnan(results[2].p_holm)
    assert results[2].verdict() == "exploratory"
    assert results[0].verdict() in ("fixed:H_{2,0} > transform2act", "not shown")
    assert results[0].welch.n_a == 5 and results[0].welch.n_b == 3  # the committed stage-2c seeds


def test_planned_results_errors(runs):
    with pytest.raises(ValueError, match="arm 'sard-paper' has no run there"):
        planned_results(runs, [PlannedTest(LOCO, "sard-paper", "transform2act")])
    with pytest.raises(ValueError, match="PlannedTest.measure must be one of"):
        PlannedTest(LOCO, "sard", "transform2act", measure="final")
    with pytest.raises(ValueError, match="k must be >= 1"):
        last_mean(runs[0], 0)
    with pytest.raises(ValueError, match="measure must be one of"):
        measure_values(runs, LOCO, "sard", "best")


def test_arm_budget_table_averages_the_runs_skeleton_budgets(runs):
    table = arm_budget_table(runs)
    search = [r for r in runs if r.task == LOCO and r.method == "sard"]
    row = next(row for row in table.rows if row[:2] == (LOCO, "sard"))
    assert row[2] == str(len(search))
    orders = sorted({o for r in search for o in skeleton_budget(r)})
    means = [sum(skeleton_budget(r).get(o, 0.0) for r in search) / len(search) for o in orders]
    assert row[4] == ", ".join(f"{o}: {100 * v:.0f}%" for o, v in zip(orders, means))
    finals = [point_skeleton(r.config.space().point(r.metrics[-1]["point"])).name for r in search]
    assert sum(int(part.rsplit("× ", 1)[1]) for part in row[3].split(", ")) == len(finals)


def test_identical_runs(runs):
    sard = [r for r in runs if r.method == "sard" and r.task == LOCO]
    twin = dataclasses.replace(sard[0], method="sard-up", path=Path("twin"))  # the same run under another arm
    assert [(a.method, b.method, a.seed) for a, b in identical_runs([*runs, twin])] == [("sard", "sard-up",
                                                                                          sard[0].seed)]
    assert identical_runs(runs) == []  # the committed arms differ on every seed
    moved = dataclasses.replace(twin, metrics=(*twin.metrics[:-1], {**twin.metrics[-1], "mean_return": 0.0}))
    assert identical_runs([*runs, moved]) == []
    text = to_markdown(plan_blocks([*runs, twin], []))
    assert "Identical runs (the same points and batch returns at every iteration" in text
    assert f"{LOCO} seed {sard[0].seed}: `sard` and `sard-up`" in text


def test_plan_blocks_and_plot_plan_write_the_tables_and_the_figure(runs, tmp_path):
    text = to_markdown(plan_blocks(runs, [PlannedTest(LOCO, "fixed:H_{2,0}", "transform2act", primary=True)]))
    assert "`fixed:H_{2,0} > transform2act`" in text and "Mean share of steps by skeleton order" in text
    paths = plot_plan(runs, LOCO, tmp_path / "plan")
    assert [p.suffix for p in paths] == [".png", ".svg"]
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and b"<svg" in paths[1].read_bytes()[:400]


def _stage3():
    return load_script(PAPER / "stage3.py")


def test_the_stage3_script_tests_the_plan_on_the_committed_grids():
    stage3 = _stage3()
    primary = [(t.task, t.a, t.b, t.measure) for t in stage3.TESTS if t.primary]
    A, B, C, D = (stage3.ARMS[k] for k in "ABCD")
    assert primary == [(LOCO, B, A, "area"), (LOCO, D, A, "area"), (LOCO, D, C, "area")]  # B > A, D > A, D > C
    runs = {(s.task, s.method) for path in stage3.GRIDS for s in load_grid(path).runs()}
    assert {stage3.ARMS[k] for k in "ABCDEF"} == {m for _, m in runs}
    for t in stage3.TESTS:  # every planned test compares two arms that the grids run
        assert {(t.task, t.a), (t.task, t.b)} <= runs, t
    assert len(set(stage3.TESTS)) == len(stage3.TESTS)


def test_the_stage3_script_refuses_an_incomplete_stage(tmp_path, capsys, monkeypatch):
    stage3 = _stage3()
    monkeypatch.setattr(stage3, "unfinished", lambda grids: ["LocomotionFlat sard 9"])
    assert stage3.main(["--out", str(tmp_path / "out")]) == 1
    assert "stage 3 is not complete" in capsys.readouterr().err and not (tmp_path / "out").exists()
    assert stage3.main(["--partial", str(tmp_path), "--doc", "docs/results.md"]) == 2


@pytest.mark.parametrize("task", ["locomotion", "pointnav"])
def test_the_two_order_files_run_the_plans_runs_once_each_unchanged(task):
    plan = {(s.task, s.method, s.seed): s for s in load_grid(PAPER / f"stage3-{task}.toml").runs()}
    files = [load_grid(PAPER / f"stage3-{task}-{part}.toml").runs() for part in ("unmixed", "mixed")]
    keys = [(s.task, s.method, s.seed) for runs in files for s in runs]
    assert sorted(keys) == sorted(plan)  # every run of the plan, once, in one file or the other
    for spec in files[0] + files[1]:  # the same folder and configuration: one run, whichever file trains it
        assert (spec.out, spec.config) == (plan[spec.task, spec.method, spec.seed].out,
                                           plan[spec.task, spec.method, spec.seed].config), spec
    mixed = {"sard", "sard-up"}  # the arms that train mixed batches
    assert {s.method for s in files[1]} <= mixed and not {s.method for s in files[0]} & mixed


def test_the_pilot_report_is_that_of_the_committed_runs():
    """Issue 27's pilot (benchmarks/paper/pilot27.py): its committed report is what the committed runs give, and D's
    five runs are at the budget."""
    pilot = load_script(PAPER / "pilot27.py")
    body = pilot.report()
    assert body in (PAPER / "pilot27" / "report.md").read_text()
    assert body.count("| D: sard (duel), pilot |") == 5
    finals = []
    for s in pilot.SEEDS:
        (run,) = load_runs([pilot.PILOT / f"seed{s}"])
        assert run.method == "sard" and run.config.search == "duel" and run.config.search_direction == "any"
        assert run.metrics[-1]["total_steps"] >= pilot.BUDGET
        finals.append(run.metrics[-1]["point"])
    # docs/search.md, "The pilot on the real pipeline": what it says, from these runs
    doc = " ".join((ROOT / "docs" / "search.md").read_text().split())  # its sentences, line breaks as spaces
    assert finals.count("H_4") == 4 and "in 4 of the 5 seeds" in doc
    for row, said in [("| C: sard (trend), stage 2c | 5 vs 5 | +7.71 (+0.47 to +14.94) | 0.020 |",
                       "+7.7 (95% CI +0.5 to +14.9), one-sided Welch p = 0.020"),
                      ("| A: transform2act, stage 2c | 5 vs 3 | +2.64 (-4.94 to +10.22) | 0.211 |",
                       "+2.6 (-4.9 to +10.2), p = 0.21"),
                      ("| B: fixed H_{2,0}, stage 2c | 5 vs 5 | -16.90 (-28.69 to -5.11) |", "-16.9 (-28.7 to -5.1)")]:
        assert row in body and said in doc, row
    assert "(X - A) / (B - A): D 0.13, C -0.26." in body and "keeps 0.13 of the fixed point's gain" in doc
    assert "the `\"trend\"` runs keep -0.26" in doc
