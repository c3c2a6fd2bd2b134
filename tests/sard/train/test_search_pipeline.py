"""The symmetry search in the training loop: estimators and candidates from the config, evaluation steps in the
budget, resume that restores the estimator exactly, a resume command that repeats the starting one, one progress
bar across calls."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from sard.config import TrainConfig, save_toml
from sard.methods import method_overrides
from sard.progress import Progress
from sard.train import _TIMING_KEYS, load_checkpoint, main, make_search, train

TINY = dict(num_envs=4, batch_size=240, minibatch_size=80, max_episode_steps=30, epochs=1, gnn=(16,), jsmlp=(16,))


def tiny(**overrides: object) -> TrainConfig:
    return TrainConfig(**{**TINY, **overrides})


def _strip(records: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in _TIMING_KEYS} for r in records]


def test_the_config_sets_the_search() -> None:
    assert TrainConfig().estimator == "" and TrainConfig().search == "duel"  # "": the greedy rule's "trend"
    assert TrainConfig(estimator="trend").search == "greedy"  # naming an estimator selects the greedy rule
    search = make_search(tiny(estimator="neighbours", evaluate_every=2, evaluation_episodes=3, trend_window=7))
    assert (search.estimator, search.evaluate_every, search.evaluation_episodes, search.trend_window) == \
        ("neighbours", 2, 3, 7)
    assert len(make_search(TrainConfig(**method_overrides("sard-unstructured"))).candidates()) == 10
    assert len(make_search(TrainConfig(**method_overrides("sard-unstructured-points"))).candidates()) == 40
    for field, value, message in [("estimator", "best", "estimator must be one of"),
                                  ("candidates", "all", "candidates must be one of"),
                                  ("trend_window", 1, "trend_window must be an int >= 2"),
                                  ("evaluation_episodes", 0, "evaluation_episodes must be an int >= 1")]:
        with pytest.raises(ValueError, match=message):
            tiny(**{field: value})


def test_neighbours_evaluations_count_in_the_budget_and_resume_exactly(tmp_path: Path) -> None:
    cfg = tiny(estimator="neighbours", evaluation_episodes=2, evaluate_every=1, K=1, timesteps=3000)
    full = train(cfg, tmp_path / "full", progress=False)
    evaluated = [r["evaluation_steps"] for r in full]
    assert all(e > 0 for e in evaluated)
    total = 0
    for r in full:
        total += r["batch_env_steps"] + r["batch_design_steps"] + r["evaluation_steps"]
        assert r["total_steps"] == total == r["env_steps"] + r["design_steps"] + r["total_evaluation_steps"]
    assert full[-1]["total_steps"] >= cfg.timesteps > full[-2]["total_steps"]
    # killed after the first iteration (its checkpoint written), then resumed: the same future
    cut = train(tiny(**{**cfg.to_dict(), "timesteps": full[0]["total_steps"]}), tmp_path / "cut", progress=False)
    assert _strip(cut) == _strip(full[:1])
    resumed = train(cfg, tmp_path / "cut", resume=True, progress=False)
    assert _strip(resumed) == _strip(full[1:])
    a, b = (load_checkpoint(tmp_path / d / "checkpoint.pt") for d in ("full", "cut"))
    assert a["search"] == b["search"] and a["evaluation_steps"] == b["evaluation_steps"]
    assert a["search"]["evaluations"]


def test_trend_resume_restores_the_estimator_exactly(tmp_path: Path) -> None:
    cfg = tiny(estimator="trend", timesteps=1200)
    full = train(cfg, tmp_path / "full", progress=False)
    train(tiny(**{**cfg.to_dict(), "timesteps": 480}), tmp_path / "cut", progress=False)
    resumed = train(cfg, tmp_path / "cut", resume=True, progress=False)
    assert _strip(resumed) == _strip(full[-len(resumed):]) and len(resumed) >= 2
    a, b = (load_checkpoint(tmp_path / d / "checkpoint.pt")["search"] for d in ("full", "cut"))
    assert a == b and a["window"]
    assert all(r["evaluation_steps"] == 0 for r in full)


def test_resume_accepts_the_starting_command_and_names_a_real_difference(tmp_path: Path,
                                                                         capsys: pytest.CaptureFixture[str]) -> None:
    conf = tmp_path / "tiny.toml"
    save_toml(tiny(timesteps=240), conf)
    out = tmp_path / "run"
    start = ["--config", str(conf), "--task", "LocomotionFlat", "--symmetry", "search", "--out", str(out),
             "--no-progress"]
    assert main(start) == 0
    assert main([*start, "--resume"]) == 0  # the same command, budget reached: nothing to do, no error
    assert main([*start, "--resume", "--timesteps", "480"]) == 0
    assert [json.loads(ln)["iteration"] for ln in (out / "metrics.jsonl").read_text().splitlines()] == [1, 2]
    capsys.readouterr()
    assert main([*start, "--resume", "--seed", "7"]) == 2
    err = capsys.readouterr().err
    assert "seed: saved 0, given 7" in err and "may change" in err
    assert main(["--out", str(out), "--resume", "--search", "paper", "--no-progress"]) == 2
    assert "search: saved 'duel', given 'paper'" in capsys.readouterr().err
    assert main(["--out", str(out), "--resume", "--estimator", "latest", "--no-progress"]) == 2  # not the duel's
    assert "TrainConfig.estimator applies to search = 'greedy'" in capsys.readouterr().err
    assert main(["--out", str(out), "--resume", "--preset", "paper", "--no-progress"]) == 2
    assert "batch_size: saved 240, given 50000" in capsys.readouterr().err


def test_one_progress_bar_across_calls(tmp_path: Path) -> None:
    cfg = tiny(timesteps=720)
    bar = Progress(cfg.timesteps, 0, enabled=False)
    first = train(tiny(timesteps=240), tmp_path, progress=bar)
    second = train(cfg, tmp_path, resume=True, progress=bar)
    assert bar.total == 720 and bar.done == second[-1]["total_steps"] > first[-1]["total_steps"]
