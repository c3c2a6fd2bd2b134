"""The report: its table is computed from the run files, its plots are valid PNGs, its renders degrade clearly."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest
from PIL import Image

from sard import render
from sard.config import TrainConfig
from sard.page import Table
from sard.report import (
    at_budget,
    budget_blocks,
    comparison_blocks,
    final_return,
    load_runs,
    summary_table,
    table_blocks,
    table_markdown,
    write_report,
)
from sard.train import _TIMING_KEYS, train

EXAMPLES = str(Path(__file__).resolve().parents[3] / "examples")
TINY = dict(timesteps=600, batch_size=300, minibatch_size=100, num_envs=4, max_episode_steps=50, gnn=(16,),
            jsmlp=(16,))
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def runs_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Four real tiny runs made with sard.train directly (no grid): two methods x two seeds."""
    root = tmp_path_factory.mktemp("runs")
    for symmetry in ("search", "fixed:H_{2,0}"):
        for seed in (0, 1):
            out = root / f"{symmetry.split(':')[0]}-{seed}"
            train(TrainConfig(symmetry=symmetry, seed=seed, **TINY), out, progress=False)
    return root


@pytest.fixture(scope="module")
def report(runs_dir: Path) -> Path:
    return write_report([runs_dir], runs_dir / "report", gif_steps=5)


def _final_returns_from_files(runs_dir: Path) -> dict[str, list[float]]:
    out: dict[str, list[float]] = {}
    for metrics in sorted(runs_dir.glob("*/metrics.jsonl")):
        symmetry = next(ln for ln in (metrics.parent / "config.toml").read_text().splitlines()
                        if ln.startswith("symmetry"))
        method = "sard" if '"search"' in symmetry else "fixed:H_{2,0}"
        last = json.loads(metrics.read_text().splitlines()[-1])
        out.setdefault(method, []).append(last["mean_return"])
    return out


def test_the_table_numbers_equal_the_metrics_in_the_run_files(runs_dir, report):
    expected = _final_returns_from_files(runs_dir)
    assert sorted(expected) == ["fixed:H_{2,0}", "sard"] and all(len(v) == 2 for v in expected.values())
    table = summary_table(load_runs([runs_dir]))
    header, _, row = (line.strip("|").split("|") for line in (report.parent / "table.md").read_text().splitlines())
    assert [h.strip() for h in header] == ["Task", "sard (n = 2)", "fixed:H_{2,0} (n = 2)"]
    assert row[0].strip() == "LocomotionFlat"
    cells = {h.strip().split(" (n")[0]: c.strip().strip("*") for h, c in zip(header[1:], row[1:])}
    for method, returns in expected.items():
        cell = table[method, "LocomotionFlat"]
        assert cell.returns == pytest.approx(returns)
        assert cell.mean == pytest.approx(np.mean(returns)) and cell.std == pytest.approx(np.std(returns, ddof=1))
        assert cells[method] == f"{np.mean(returns):.2f} ± {np.std(returns, ddof=1):.2f}"
    assert (report.parent / "table.md").read_text() in report.read_text()


def test_a_method_with_more_seeds_on_one_task_counts_each_cell(runs_dir):
    """A grid's [[more_seeds]] gives a method more seeds on some tasks: its header lists the counts and each of its
    cells its own, where a method with one count keeps the plain header and cells."""
    runs = load_runs([runs_dir])
    sard = [r for r in runs if r.method == "sard"]
    runs += [replace(sard[0], task="PointNav")]  # the same run files, read as a second task's single seed
    (table,) = [b for b in table_blocks(runs) if isinstance(b, Table)]
    assert table.header == ("Task", "sard (n = 1/2)", "fixed:H_{2,0} (n = 2)")
    cells = summary_table(runs)
    flat, nav = ([getattr(c, "text", c) for c in row] for row in table.rows)
    assert flat[0] == "LocomotionFlat" and flat[1].endswith(" (n = 2)") and "(n" not in flat[2]
    assert nav[0] == "PointNav" and nav[1] == f"{cells['sard', 'PointNav'].mean:.2f} ± 0.00 (n = 1)" and nav[2] == "–"


def test_final_return_is_the_last_iterations_mean_return(runs_dir):
    for run in load_runs([runs_dir]):
        last = json.loads((run.path / "metrics.jsonl").read_text().splitlines()[-1])
        assert final_return(run) == last["mean_return"]


def test_plots_are_valid_png_and_svg(report):
    pngs = sorted(report.parent.glob("*.png"))
    assert {p.stem.split("-")[0] for p in pngs} == {"curves", "lattice", "symmetry", "best", "overview"}
    for png in pngs:
        assert png.read_bytes()[:8] == PNG_SIGNATURE, png.name
        image = matplotlib.image.imread(png)
        assert image.ndim == 3 and image.shape[0] > 100 and image.shape[1] > 100 and np.ptp(image) > 0, png.name
    for svg in report.parent.glob("*.svg"):
        assert "<svg" in svg.read_text()[:2000], svg.name
    for gif in report.parent.glob("*.gif"):
        with Image.open(gif) as im:
            assert im.format == "GIF" and im.n_frames > 1, gif.name


def test_the_plots_are_the_same_bytes_when_written_again(runs_dir, tmp_path):
    """Re-rendering a committed report changes a plot file only where its data changed (no dates, no random ids)."""
    first = write_report([runs_dir], tmp_path / "a", render=False)
    second = write_report([runs_dir], tmp_path / "b", render=False)
    plots = sorted(p.name for p in first.parent.iterdir() if p.suffix in (".svg", ".png"))
    assert plots and plots == sorted(p.name for p in second.parent.iterdir() if p.suffix in (".svg", ".png"))
    for name in plots:
        assert (first.parent / name).read_bytes() == (second.parent / name).read_bytes(), name


def test_the_best_robot_files_come_from_the_best_run(runs_dir, report):
    best = max((json.loads(p.read_text()) for p in runs_dir.glob("search-*/best_design.json")),
               key=lambda b: b["return"])
    page = report.read_text()
    assert f"| sard | {best['return']:.2f} | `{best['point']}` |" in page
    xml = (report.parent / "best-LocomotionFlat-sard.xml").read_text()
    assert xml in {(p.parent / "best_design.xml").read_text() for p in runs_dir.glob("search-*/best_design.json")}


def test_render_degrades_to_a_clear_message_without_gl(runs_dir, tmp_path, monkeypatch):
    monkeypatch.setattr(render, "gl_status", lambda: (False, "no OpenGL backend here (forced by the test)"))
    index = write_report([runs_dir], tmp_path / "report")
    page = index.read_text()
    assert "**Rendering unavailable:** no OpenGL backend here (forced by the test)" in page
    assert not list(index.parent.glob("best-*.png")) and not list(index.parent.glob("best-*.gif"))
    assert (index.parent / "best-LocomotionFlat-sard.xml").is_file()
    assert (index.parent / "curves-LocomotionFlat.png").read_bytes()[:8] == PNG_SIGNATURE


def test_the_command_line_without_gl_says_why(runs_dir, tmp_path):
    env = {**os.environ, "MUJOCO_GL": "disable", "PYTHONPATH": EXAMPLES + os.pathsep + os.environ.get("PYTHONPATH", "")}
    run = subprocess.run([sys.executable, "-m", "sard.report", str(runs_dir), "--out", str(tmp_path / "r")],
                         capture_output=True, text=True, env=env, timeout=120)
    assert run.returncode == 0, run.stderr
    page = (tmp_path / "r" / "index.md").read_text()
    assert "**Rendering unavailable:**" in page and "MUJOCO_GL" in page
    assert run.stdout.strip().endswith("index.md")


def test_a_missing_path_and_an_empty_folder_are_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="does not exist"):
        load_runs([tmp_path / "nope"])
    with pytest.raises(ValueError, match="no runs"):
        write_report([tmp_path], tmp_path / "report")


def test_the_comparison_table_is_welch_on_the_run_files(runs_dir, report):
    from scipy import stats as scipy_stats

    finals = _final_returns_from_files(runs_dir)
    curves = {}
    for metrics in sorted(runs_dir.glob("*/metrics.jsonl")):
        records = [json.loads(ln) for ln in metrics.read_text().splitlines()]
        method = "sard" if metrics.parent.name.startswith("search") else "fixed:H_{2,0}"
        curves.setdefault(method, []).append(([r["total_steps"] for r in records], [r["mean_return"] for r in records]))
    start = max(steps[0] for runs in curves.values() for steps, _ in runs)
    end = min(steps[-1] for runs in curves.values() for steps, _ in runs)

    def area(steps, returns):  # independently: a fine grid between the common start and end
        grid = np.linspace(start, end, 200_001)
        return float(np.mean(np.interp(grid, steps, returns)))

    areas = {m: [area(*c) for c in runs] for m, runs in curves.items()}
    rows = [ln.strip("|").split("|") for ln in (report.parent / "comparison.md").read_text().splitlines()[2:]]
    assert len(rows) == 1
    task, baseline, final_diff, final_p, final_verdict, area_diff, area_p, area_verdict = (c.strip() for c in rows[0])
    assert (task, baseline) == ("LocomotionFlat", "fixed:H_{2,0}")
    for values, diff, p, verdict in ((finals, final_diff, final_p, final_verdict),
                                     (areas, area_diff, area_p, area_verdict)):
        ref = scipy_stats.ttest_ind(values["sard"], values["fixed:H_{2,0}"], equal_var=False)
        assert diff.startswith(f"{np.mean(values['sard']) - np.mean(values['fixed:H_{2,0}']):+.2f} (")
        assert p == (f"{ref.pvalue:.3f}" if ref.pvalue >= 0.0005 else "< 0.001")
        assert verdict == ("cannot tell" if ref.pvalue >= 0.05 else "higher" if ref.statistic > 0 else "lower")
    assert "Welch" in report.read_text() and (report.parent / "comparison.md").read_text() in report.read_text()


# ------------------------------------------------------------------------------------------------ earlier budgets


def _strip(records):
    return [{k: v for k, v in r.items() if k not in _TIMING_KEYS} for r in records]


@pytest.fixture(scope="module")
def staged(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A run trained to 300 steps, and the same run trained to 300 and then extended to 900 (as a grid's stages)."""
    root = tmp_path_factory.mktemp("staged")
    train(TrainConfig(**{**TINY, "timesteps": 300}), root / "short", progress=False)
    train(TrainConfig(**{**TINY, "timesteps": 300}), root / "long", progress=False)
    train(TrainConfig(**{**TINY, "timesteps": 900}), root / "long", resume=True, progress=False)
    return {"short": root / "short", "long": root / "long"}


def test_at_budget(staged):
    (short,), (long,) = load_runs([staged["short"]]), load_runs([staged["long"]])
    assert len(long.metrics) > len(short.metrics)
    early = at_budget(long, 300)
    assert _strip(early.metrics) == _strip(short.metrics)  # where the shorter budget stopped, record for record
    assert final_return(early) == final_return(short)
    assert load_runs([staged["long"]], until=300) == [early]
    assert at_budget(long, long.metrics[-1]["total_steps"]) == long  # its whole budget: the run itself
    found = long.best["iteration"]  # the best design travels only if it was found by the budget's last iteration
    for steps in {300, long.metrics[found - 1]["total_steps"], long.metrics[-1]["total_steps"]}:
        kept = at_budget(long, steps)
        assert kept.best == (long.best if found <= kept.metrics[-1]["iteration"] else None)
    later = replace(long, best={**long.best, "iteration": len(long.metrics)})
    assert at_budget(later, 300).best is None


def test_at_budget_errors(staged):
    (long,) = load_runs([staged["long"]])
    with pytest.raises(ValueError, match="steps"):
        at_budget(long, 0)
    with pytest.raises(TypeError, match="steps must be an int"):
        at_budget(long, 300.0)
    end = long.metrics[-1]["total_steps"]
    with pytest.raises(ValueError, match=rf"has not reached steps = 10,000: it stops at {end:,}"):
        at_budget(long, 10_000)
    with pytest.raises(ValueError, match="long"):  # load_runs names the run that falls short
        load_runs([staged["long"]], until=10_000)


def test_budget_blocks(runs_dir):
    runs = load_runs([runs_dir])
    finals, tests = budget_blocks(runs, [300, 600])
    assert finals.header[:2] == ("Task", "Steps") and tests.header[:2] == ("Task", "Steps")
    for steps, final_row, test_row in zip((300, 600), finals.rows, tests.rows):
        read = load_runs([runs_dir], until=steps)
        (alone,) = [b for b in table_blocks(read) if isinstance(b, Table)]
        (compared,) = comparison_blocks(read)
        assert final_row == (alone.rows[0][0], f"{steps:,}", *alone.rows[0][1:])
        assert test_row == (compared.rows[0][0], f"{steps:,}", *compared.rows[0][1:])
    assert len(finals.rows) == len(tests.rows) == 2
    assert budget_blocks([], [300]) == []
    with pytest.raises(ValueError, match="has not reached steps = 100,000"):
        budget_blocks(runs, [100_000])


def test_the_command_line_reads_an_earlier_budget(staged, tmp_path, capsys):
    from sard.report import main

    assert main([str(staged["long"]), "--out", str(tmp_path / "r"), "--no-render", "--until", "300"]) == 0
    assert (tmp_path / "r" / "table.md").read_text() == table_markdown(load_runs([staged["short"]]))
    assert "every run read as it stood at 300 steps" in (tmp_path / "r" / "index.md").read_text()
    assert main([str(staged["long"]), "--out", str(tmp_path / "r2"), "--no-render", "--until", "10000"]) == 2
    assert "has not reached steps = 10,000" in capsys.readouterr().err
