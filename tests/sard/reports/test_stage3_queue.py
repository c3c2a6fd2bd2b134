"""benchmarks/paper/stage3_queue.py: a queue trains the runs no committed folder holds at the budget, and collects
the finished ones' small files (no checkpoints) so that a later session's queue passes over them."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from grid_files import load_script, write_grid

QUEUE = Path(__file__).resolve().parents[3] / "benchmarks" / "paper" / "stage3_queue.py"


def _load():
    return load_script(QUEUE)


def test_the_queue_trains_collects_and_passes_over_committed_runs(tmp_path, capsys):
    q = _load()
    order = write_grid(tmp_path, ["sard", "transform2act"], {"timesteps": 300, "workers": 1}, seeds=(0, 1))
    assert q.main([str(order), "--list"]) == 0
    assert capsys.readouterr().out.splitlines()[1:] == [
        "4 runs to train", "sard on LocomotionFlat, seed 0", "transform2act on LocomotionFlat, seed 0",
        "sard on LocomotionFlat, seed 1", "transform2act on LocomotionFlat, seed 1"]
    assert q.main([str(order), "--list", "--reverse", "--method", "transform2act"]) == 0
    assert capsys.readouterr().out.splitlines()[1:] == [
        "2 runs to train", "transform2act on LocomotionFlat, seed 1", "transform2act on LocomotionFlat, seed 0"]

    assert q.main([str(order), "--method", "sard"]) == 0  # trains the two sard runs only
    assert capsys.readouterr().out.count("[trained]") == 2
    committed = tmp_path / "committed"
    assert q.main([str(order), "--collect", str(committed)]) == 0
    assert "2 runs at the budget copied" in capsys.readouterr().out
    small = load_script(QUEUE.parent / "run.py").SMALL_FILES
    assert sorted(p.name for p in (committed / "LocomotionFlat" / "sard" / "seed0").iterdir()) == sorted(small)
    assert not list(committed.rglob("checkpoint.*"))

    shutil.rmtree(tmp_path / "runs")  # a new session's checkout: only the committed copies are left
    assert q.main([str(order), "--list", "--committed", str(committed)]) == 0
    assert capsys.readouterr().out.splitlines()[1:] == [
        "2 runs to train", "transform2act on LocomotionFlat, seed 0", "transform2act on LocomotionFlat, seed 1"]


def test_the_queue_errors(tmp_path):
    q = _load()
    order = write_grid(tmp_path, ["sard"], {"timesteps": 300, "workers": 1})
    assert q.main([str(order)]) == 0
    committed = tmp_path / "committed"
    q.main([str(order), "--collect", str(committed)])
    (tmp_path / "other").mkdir()
    other = write_grid(tmp_path / "other", ["sard"], {"timesteps": 300, "workers": 1, "epochs": 3})
    with pytest.raises(ValueError, match="committed run folder .* another configuration.*epochs"):
        q.main([str(other), "--list", "--committed", str(committed)])


def test_the_queue_starts_no_run_that_would_not_finish_by_the_deadline(tmp_path, capsys):
    import time

    q = _load()
    order = write_grid(tmp_path, ["sard"], {"timesteps": 300, "workers": 1})
    assert q.main([str(order), "--deadline", str(time.time() + 600), "--run-minutes", "20"]) == 0
    out = capsys.readouterr().out
    assert "[deadline] sard on LocomotionFlat, seed 0 would not finish" in out and "[trained]" not in out
    assert not (tmp_path / "runs").exists()
    assert q.main([str(order), "--deadline", str(time.time() + 600), "--run-minutes", "1"]) == 0
    assert "[trained] sard on LocomotionFlat, seed 0" in capsys.readouterr().out
