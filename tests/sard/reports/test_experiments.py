"""The experiment runner: a grid of tiny real training runs, skipped when finished, resumed when not."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from grid_files import TINY, write_grid

from sard.config import TrainConfig
from sard.experiments import Grid, MoreSeeds, load_grid, run_grid, run_state
from sard.methods import METHODS, UNAVAILABLE, method_of, method_overrides, slug
from sard.report import write_report
from sard.rundir import RunDirWarning


def _grid_file(folder: Path, timesteps: int = 600, workers: int = 1) -> Path:
    return write_grid(folder, ["sard", "transform2act"], {"timesteps": timesteps}, workers=workers)


@pytest.fixture(scope="module")
def grid_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Grid, list[dict], Path]:
    folder = tmp_path_factory.mktemp("grid")
    grid = load_grid(_grid_file(folder, workers=2))
    results = run_grid(grid, progress=False)  # two spawned worker processes
    index = write_report([grid.out], grid.out / "report", gif_steps=10)
    return grid, results, index


def test_the_grid_trains_both_runs_in_parallel_processes(grid_run):
    grid, results, _ = grid_run
    assert [(r["method"], r["action"]) for r in results] == [("sard", "trained"), ("transform2act", "trained")]
    for spec in grid.runs():
        lines = (spec.out / "metrics.jsonl").read_text().splitlines()
        assert json.loads(lines[-1])["total_steps"] >= 600
        for name in ("config.toml", "checkpoint.pt", "best_design.json", "best_design.xml", "experiment.json"):
            assert (spec.out / name).is_file(), name
    points = {json.loads(ln)["point"] for ln in (grid.runs()[1].out / "metrics.jsonl").read_text().splitlines()}
    assert points == {"H_4"}  # transform2act: the trivial group throughout


def test_the_report_has_every_file_and_the_page_links_them(grid_run):
    _, _, index = grid_run
    out = index.parent
    expected = {"index.md", "index.html", "table.md", "comparison.md", "overview.png"}
    for kind in ("curves", "lattice", "symmetry"):
        expected |= {f"{kind}-LocomotionFlat.png", f"{kind}-LocomotionFlat.svg"}
    for method in ("sard", "transform2act"):
        expected |= {f"best-LocomotionFlat-{method}.{ext}" for ext in ("png", "gif", "xml")}
    assert {p.name for p in out.iterdir()} == expected
    assert "cannot tell (fewer than 2 seeds)" in (out / "comparison.md").read_text()  # one seed per method
    page = index.read_text()
    for name in expected - {"index.md", "index.html"}:
        assert f"]({name})" in page, name


def test_a_second_invocation_skips_the_finished_runs(grid_run):
    grid, _, _ = grid_run
    before = {s.out: (s.out / "metrics.jsonl").read_text() for s in grid.runs()}
    again = run_grid(grid, workers=1, progress=False)
    assert [r["action"] for r in again] == ["skipped", "skipped"]
    assert {s.out: (s.out / "metrics.jsonl").read_text() for s in grid.runs()} == before


def test_an_unfinished_run_resumes_to_the_larger_budget(tmp_path):
    small = load_grid(_grid_file(tmp_path, timesteps=300))
    grid = Grid(("sard",), small.tasks, small.seeds, small.out, small.config, workers=1)
    assert [r["action"] for r in run_grid(grid, progress=False)] == ["trained"]
    out = grid.runs()[0].out
    first = (out / "metrics.jsonl").read_text().splitlines()
    with (out / "metrics.jsonl").open("a") as f:  # a run killed while writing its metrics leaves a torn line
        f.write('{"iteration": 99, "total')
    with pytest.warns(RunDirWarning, match="torn"):
        assert run_state(out, 300) == "done" and run_state(out, 900) == "partial"
    longer = Grid(("sard",), grid.tasks, grid.seeds, grid.out, {**grid.config, "timesteps": 900})
    with pytest.warns(RunDirWarning, match="torn"):
        assert [r["action"] for r in run_grid(longer, progress=False)] == ["resumed"]
    lines = (out / "metrics.jsonl").read_text().splitlines()
    assert lines[:len(first)] == first and len(lines) > len(first)
    assert [json.loads(ln)["iteration"] for ln in lines] == list(range(1, len(lines) + 1))
    assert json.loads(lines[-1])["total_steps"] >= 900
    other = Grid(("sard",), grid.tasks, grid.seeds, grid.out, {**grid.config, "timesteps": 900, "epochs": 3})
    with pytest.raises(ValueError, match="another configuration.*epochs"):
        run_grid(other, progress=False)


def test_every_method_maps_to_a_valid_config_and_back():
    for name in [*METHODS, "fixed:H_{2,0}", "fixed:H_{1,0}", "fixed:K_0"]:
        cfg = TrainConfig(**method_overrides(name))
        assert method_of(cfg) == name
    assert TrainConfig(**method_overrides("sard-unstructured")).candidates == "subgroups"
    assert TrainConfig(**method_overrides("sard-unstructured-points")).candidates == "points"
    assert slug("fixed:H_{1,0}") == "fixed-H_1_0"


def test_bad_methods_and_grids_are_named():
    with pytest.raises(ValueError, match="unknown method 'sardd'"):
        method_overrides("sardd")
    for name in UNAVAILABLE:
        with pytest.raises(ValueError, match=f"method '{name}' is not available"):
            method_overrides(name)
    with pytest.raises(ValueError, match="unknown symmetry point 'H_9'"):
        Grid(("fixed:H_9",), ("LocomotionFlat",), (0,), Path("x"))
    with pytest.raises(ValueError, match=r"Grid.config must not set \['seed'\]"):
        Grid(("sard",), ("LocomotionFlat",), (0,), Path("x"), {"seed": 3})
    with pytest.raises(ValueError, match="unknown task 'Walk'"):
        Grid(("sard",), ("Walk",), (0,), Path("x"))


def test_load_grid_names_bad_keys(tmp_path):
    path = tmp_path / "g.toml"
    path.write_text('out = "r"\nmethods = ["sard"]\ntasks = ["PointNav"]\nseeds = [0]\nworker = 2\n')
    with pytest.raises(ValueError, match=r"unknown keys \['worker'\]"):
        load_grid(path)
    path.write_text('methods = ["sard"]\n')
    with pytest.raises(ValueError, match=r"missing keys \['out', 'seeds', 'tasks'\]"):
        load_grid(path)


def test_more_seeds(tmp_path):
    path = tmp_path / "g.toml"
    path.write_text('out = "r"\nmethods = ["sard", "transform2act", "fixed: H_{2,0}"]\n'
                    'tasks = ["LocomotionFlat", "PointNav"]\nseeds = [0, 1, 2]\n'
                    '[[more_seeds]]\ntasks = ["PointNav"]\nmethods = ["transform2act", "sard"]\nseeds = [3, 4]\n'
                    '[[more_seeds]]\ntasks = ["LocomotionFlat"]\nmethods = ["fixed:H_{2,0}"]\nseeds = [3]\n')
    grid = load_grid(path)
    assert grid.more_seeds == (MoreSeeds(("PointNav",), ("transform2act", "sard"), (3, 4)),
                               MoreSeeds(("LocomotionFlat",), ("fixed:H_{2,0}",), (3,)))
    runs = grid.runs()
    assert len(runs) == 2 * 3 * 3 + 4 + 1
    assert runs[:18] == Grid(grid.methods, grid.tasks, grid.seeds, grid.out).runs()  # the grid's own come first
    assert [(s.task, s.method, s.seed) for s in runs[18:]] == [
        ("PointNav", "sard", 3), ("PointNav", "transform2act", 3), ("PointNav", "sard", 4),
        ("PointNav", "transform2act", 4), ("LocomotionFlat", "fixed:H_{2,0}", 3)]  # in the grid's order
    assert runs[-1].out == grid.out / "LocomotionFlat" / "fixed-H_2_0" / "seed3" and runs[-1].config.seed == 3
    assert len({s.out for s in runs}) == len(runs)


def test_the_grid_file_in_the_docs_loads(tmp_path):
    """docs/training.md's example grid file is a valid grid, and its [[more_seeds]] adds four runs."""
    text = (Path(__file__).resolve().parents[3] / "docs" / "training.md").read_text()
    block = text.split("```toml\n# grid.toml\n", 1)[1].split("```", 1)[0]
    (tmp_path / "grid.toml").write_text(block)
    grid = load_grid(tmp_path / "grid.toml")
    assert len(grid.runs()) == len(grid.methods) * len(grid.tasks) * len(grid.seeds) + 4
    assert [(s.method, s.seed) for s in grid.runs()[-4:]] == [("sard", 3), ("transform2act", 3), ("sard", 4),
                                                             ("transform2act", 4)]


def test_more_seeds_errors():
    def grid(*more):
        return Grid(("sard", "transform2act"), ("PointNav",), (0, 1), Path("x"), more_seeds=more)

    with pytest.raises(ValueError, match=r"tasks \['Patrol'\] are not the grid's; its tasks are \['PointNav'\]"):
        grid({"tasks": ["Patrol"], "methods": ["sard"], "seeds": [2]})
    with pytest.raises(ValueError, match=r"methods \['fixed:K_0'\] are not the grid's"):
        grid({"tasks": ["PointNav"], "methods": ["fixed: K_0"], "seeds": [2]})
    with pytest.raises(ValueError, match=r"seed 1 of \('PointNav', 'sard'\) is already run"):
        grid({"tasks": ["PointNav"], "methods": ["sard"], "seeds": [1, 2]})
    with pytest.raises(ValueError, match=r"seed 2 of \('PointNav', 'sard'\) is already run"):
        grid({"tasks": ["PointNav"], "methods": ["sard"], "seeds": [2]}, MoreSeeds(("PointNav",), ("sard",), (2,)))
    with pytest.raises(ValueError, match=r"MoreSeeds.seeds must hold ints >= 0, got -1"):
        grid({"tasks": ["PointNav"], "methods": ["sard"], "seeds": [-1]})
    with pytest.raises(ValueError, match=r"MoreSeeds.seeds must be a non-empty list, got \(\)"):
        grid({"tasks": ["PointNav"], "methods": ["sard"], "seeds": []})
    with pytest.raises(ValueError, match=r"MoreSeeds.tasks has duplicates"):
        grid({"tasks": ["PointNav", "PointNav"], "methods": ["sard"], "seeds": [2]})
    with pytest.raises(ValueError, match=r"Grid.more_seeds: .*'seed'.*the fields are \['methods', 'seeds', 'tasks'\]"):
        grid({"tasks": ["PointNav"], "methods": ["sard"], "seed": [2]})
    with pytest.raises(ValueError, match=r"Grid.more_seeds must hold MoreSeeds or dicts, got 3"):
        grid(3)


def test_the_handcrafted_ant_runs_in_a_grid_and_reports(tmp_path):
    assert method_overrides("handcrafted-ant") == {"symmetry": "none", "design": "ant"}
    assert "sard-nge" not in UNAVAILABLE and "handcrafted-ant" not in UNAVAILABLE
    with pytest.raises(ValueError, match=r"Grid.config must not set \['design'\]"):
        Grid(("sard",), ("LocomotionFlat",), (0,), Path("x"), {"design": "ant"})
    grid = Grid(("handcrafted-ant",), ("LocomotionFlat",), (0,), tmp_path / "runs",
                {k: tuple(v) if isinstance(v, list) else v for k, v in TINY.items()})
    results = run_grid(grid, progress=False)
    assert [(r["method"], r["action"]) for r in results] == [("handcrafted-ant", "trained")]
    out = grid.runs()[0].out
    lines = [json.loads(ln) for ln in (out / "metrics.jsonl").read_text().splitlines()]
    assert lines[-1]["total_steps"] >= 600 and {m["design_steps"] for m in lines} == {0}
    assert json.loads((out / "experiment.json").read_text())["method"] == "handcrafted-ant"
    assert [r["action"] for r in run_grid(grid, progress=False)] == ["skipped"]
    index = write_report([grid.out], grid.out / "report", gif_steps=5)
    assert "handcrafted-ant" in (grid.out / "report" / "table.md").read_text()
    assert (index.parent / "best-LocomotionFlat-handcrafted-ant.xml").is_file()


def _nge_grid(folder: Path, timesteps: int) -> Path:
    return write_grid(folder, ["sard", "sard-nge"], {"timesteps": timesteps}, nge={"population": 4, "iterations": 1})


def test_sard_nge_runs_in_a_grid_reports_and_is_skipped_then_resumed(tmp_path):
    from sard.methods import NGE_METHODS
    from sard.report import load_runs, table_markdown

    assert method_overrides("sard-nge") == NGE_METHODS["sard-nge"] == {"symmetry": "search", "K": 3}
    grid = load_grid(_nge_grid(tmp_path, 600))
    assert grid.nge.population == 4 and grid.nge.iterations == 1
    results = run_grid(grid, progress=False)
    assert [(r["method"], r["action"]) for r in results] == [("sard", "trained"), ("sard-nge", "trained")]
    out = grid.runs()[1].out
    for name in ("config.toml", "checkpoint.json", "history.jsonl", "metrics.jsonl", "best_design.json",
                 "best_design.xml", "experiment.json"):
        assert (out / name).is_file(), name
    assert not (out / "checkpoint.pt").exists()
    lines = [json.loads(ln) for ln in (out / "metrics.jsonl").read_text().splitlines()]
    history = [json.loads(ln) for ln in (out / "history.jsonl").read_text().splitlines()]
    assert [m["iteration"] for m in lines] == [r["generation"] for r in history] == list(range(len(lines)))
    # the budget counts the fitness evaluations' env steps: generation 0 alone spends at most 4 x 2 x 50
    assert lines[-1]["total_steps"] >= 600 > lines[-2]["total_steps"] and len(lines) >= 2
    assert lines[0]["total_steps"] <= 4 * 2 * 50 and {m["design_steps"] for m in lines} == {0}
    assert [m["mean_return"] for m in lines] == [r["best"] for r in history]
    best = json.loads((out / "best_design.json").read_text())
    assert best["return"] == max(m["mean_return"] for m in lines)
    assert len(best["gait"]["params"]) == len(best["design"]["nodes"])
    assert json.loads((out / "experiment.json").read_text())["method"] == "sard-nge"
    assert run_state(out, 600, "sard-nge") == "done" and run_state(out, 10**6, "sard-nge") == "partial"

    before = (out / "metrics.jsonl").read_text()
    assert [r["action"] for r in run_grid(grid, progress=False)] == ["skipped", "skipped"]
    assert (out / "metrics.jsonl").read_text() == before

    index = write_report([grid.out], grid.out / "report", gif_steps=5)
    report = index.parent
    for ext in ("png", "gif", "xml"):
        assert (report / f"best-LocomotionFlat-sard-nge.{ext}").is_file(), ext
    page, table = index.read_text(), (report / "table.md").read_text()
    assert "sard-nge† (n = 1)" in table and "open-loop" in table and "different quantity" in page
    runs = load_runs([grid.out])
    assert [r.method for r in runs] == ["sard", "sard-nge"]
    assert f"{lines[-1]['mean_return']:.2f} ± 0.00" in table_markdown(runs)

    # a larger budget resumes from NGE's checkpoint, exactly as an uninterrupted run
    longer = Grid(("sard-nge",), grid.tasks, grid.seeds, grid.out, {**grid.config, "timesteps": 900}, nge=grid.nge)
    assert [r["action"] for r in run_grid(longer, progress=False)] == ["resumed"]
    resumed = (out / "metrics.jsonl").read_text()
    assert resumed.startswith(before) and json.loads(resumed.splitlines()[-1])["total_steps"] >= 900
    fresh = Grid(longer.methods, longer.tasks, longer.seeds, tmp_path / "fresh", longer.config, nge=grid.nge)
    run_grid(fresh, progress=False)
    assert (fresh.runs()[0].out / "metrics.jsonl").read_text() == resumed
    other = Grid(longer.methods, longer.tasks, longer.seeds, grid.out, longer.config, nge={"population": 6})
    with pytest.raises(ValueError, match="another configuration.*nge"):
        run_grid(other, progress=False)
    with pytest.raises(ValueError, match="NGESettings.population must be an int >= 2"):
        Grid(("sard-nge",), ("LocomotionFlat",), (0,), Path("x"), nge={"population": 1})


def test_sard_nge_with_several_n_is_refused_naming_n(tmp_path):
    path = write_grid(tmp_path, ["sard-nge"], {"n": [3, 4]}, nge={"population": 4, "iterations": 1})
    with pytest.raises(ValueError, match=r"sard-nge evolves designs of one n; got n = \(3, 4\)"):
        run_grid(load_grid(path), progress=False)
    assert not (tmp_path / "runs").exists()


def test_a_finished_run_without_its_checkpoint_stays_done(grid_run, tmp_path):
    # the committed copies of runs hold their small files only (benchmarks/paper/stage3_queue.py)
    grid, _, _ = grid_run
    copies = Grid(grid.methods, grid.tasks, grid.seeds, tmp_path / "copies", grid.config, workers=1)
    shutil.copytree(grid.out, copies.out, ignore=shutil.ignore_patterns("checkpoint.*", "report"))
    spec = copies.runs()[0]
    before = (spec.out / "metrics.jsonl").read_text()
    assert not list(copies.out.rglob("checkpoint.*"))
    assert run_state(spec.out, spec.config.timesteps) == "done"
    assert run_state(spec.out, 10 * spec.config.timesteps) == "new"  # nothing to resume from
    assert [r["action"] for r in run_grid(copies, progress=False)] == ["skipped", "skipped"]
    assert (spec.out / "metrics.jsonl").read_text() == before
    other = Grid(grid.methods, grid.tasks, grid.seeds, copies.out, {**grid.config, "epochs": 3}, workers=1)
    with pytest.raises(ValueError, match="another configuration.*epochs"):
        run_grid(other, progress=False)
