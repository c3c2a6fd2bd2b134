"""The SARD loop of :mod:`sard.train` end to end on every task, kill-and-resume, and bad input."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import torch

import symdesign as sd
from sard import tasks
from sard.config import TrainConfig, load_toml, save_toml
from sard.train import _TIMING_KEYS, load_checkpoint, main, save_checkpoint, train

TINY = dict(num_envs=4, batch_size=240, minibatch_size=80, max_episode_steps=30, epochs=2, timesteps=480)


def tiny(**overrides: object) -> TrainConfig:
    return TrainConfig(**{**TINY, **overrides})


def read_metrics(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "metrics.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("task", sorted(tasks.TASKS))
def test_tiny_run_end_to_end(task: str, tmp_path: Path) -> None:
    cfg = tiny(task=task, seed=1)
    records = train(cfg, tmp_path, progress=False)
    assert [r["iteration"] for r in records] == [1, 2]
    assert read_metrics(tmp_path) == json.loads(json.dumps(records))
    for r in records:
        assert r["designs_symmetric"]
        assert all(math.isfinite(r[k]) for k in ("policy_loss", "value_loss", "mean_return", "approx_kl"))
        assert r["first_ratio_error"] < 1e-5
    assert records[-1]["total_steps"] == records[-1]["env_steps"] + records[-1]["design_steps"] >= cfg.timesteps
    assert load_toml(tmp_path / "config.toml") == cfg
    state = load_checkpoint(tmp_path / "checkpoint.pt")
    assert state["iteration"] == 2 and state["env_steps"] == records[-1]["env_steps"]
    best = json.loads((tmp_path / "best_design.json").read_text())
    assert best["return"] == records[-1]["best_return"]
    assert "<mujoco" in (tmp_path / "best_design.xml").read_text()
    sd.DesignGraph.from_dict(best["design"])


def test_search_moves_and_fixed_points_stay(tmp_path: Path) -> None:
    search = train(tiny(), tmp_path / "search", progress=False)
    assert search[0]["point"] == "H_4" and search[1]["point"] == search[0]["next_point"]
    fixed = train(tiny(symmetry="fixed:H_{2,0}", K=1), tmp_path / "fixed", progress=False)
    assert {r["point"] for r in fixed} == {"H_{2,0}"}
    none = train(tiny(symmetry="none", timesteps=240), tmp_path / "none", progress=False)
    assert none[0]["point"] == "H_4" == none[0]["next_point"]


def _strip(record: dict) -> dict:
    return {k: v for k, v in record.items() if k not in _TIMING_KEYS}


def test_resume_repeats_the_uninterrupted_run(tmp_path: Path) -> None:
    full = train(tiny(), tmp_path / "full", progress=False)
    first = train(tiny(timesteps=240, search_horizon=2), tmp_path / "cut", progress=False)  # the full run's horizon
    assert len(first) == 1 and _strip(first[0]) == _strip(full[0])
    after_cut = load_checkpoint(tmp_path / "cut" / "checkpoint.pt")
    resumed = train(tiny(search_horizon=2), tmp_path / "cut", resume=True, progress=False)
    assert [r["iteration"] for r in resumed] == [2]
    assert _strip(resumed[0]) == _strip(full[1])
    assert [r["iteration"] for r in read_metrics(tmp_path / "cut")] == [1, 2]
    a = load_checkpoint(tmp_path / "full" / "checkpoint.pt")
    b = load_checkpoint(tmp_path / "cut" / "checkpoint.pt")
    assert a["search"] == b["search"] and a["env_steps"] == b["env_steps"] and a["design_steps"] == b["design_steps"]
    for k in a["agent"]:
        torch.testing.assert_close(a["agent"][k], b["agent"][k], rtol=0, atol=0)
    torch.testing.assert_close(a["optimiser"]["state"], b["optimiser"]["state"], rtol=0, atol=0)
    assert after_cut["iteration"] == 1 and b["iteration"] == 2


def test_cli_runs_and_resumes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    conf = tmp_path / "tiny.toml"
    save_toml(tiny(timesteps=240), conf)
    out = tmp_path / "run"
    assert main(["--config", str(conf), "--out", str(out), "--no-progress", "--symmetry", "none"]) == 0
    assert main(["--out", str(out), "--resume", "--timesteps", "480", "--no-progress"]) == 0
    assert [r["iteration"] for r in read_metrics(out)] == [1, 2]
    assert "done:" in capsys.readouterr().out


@pytest.mark.parametrize(("args", "message"), [
    (["--task", "Swimming"], "invalid choice"),
    (["--symmetry", "fixed:H_9"], "unknown symmetry point"),
    (["--symmetry", "mirror"], "must be 'search'"),
    (["--timesteps", "-5"], "timesteps must be an int >= 1"),
])
def test_cli_rejects_bad_input(args: list[str], message: str, tmp_path: Path,
                               capsys: pytest.CaptureFixture[str]) -> None:
    try:
        code = main([*args, "--out", str(tmp_path / "run"), "--no-progress"])
    except SystemExit as exc:  # argparse's own errors
        code = exc.code
    assert code == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "run" / "checkpoint.pt").exists()


def test_the_cli_takes_both_spellings_of_neighbours() -> None:
    from sard.train import _config_from_args, _parser

    cfg = _config_from_args(_parser().parse_args(["--estimator", "neighbors", "--candidates", "neighbors"]))
    assert (cfg.estimator, cfg.candidates) == ("neighbours", "neighbours")


def test_bad_configuration_files(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("batch_size = -1\n")
    with pytest.raises(ValueError, match="batch_size must be an int >= 1, got -1"):
        load_toml(bad)
    bad.write_text("batch_sise = 10\n")
    with pytest.raises(ValueError, match="unknown configuration keys \\['batch_sise'\\]"):
        load_toml(bad)
    bad.write_text("batch_size = [\n")
    with pytest.raises(ValueError, match="not valid TOML"):
        load_toml(bad)
    with pytest.raises(ValueError, match="unknown task 'Swimming'"):
        TrainConfig(task="Swimming")
    with pytest.raises(ValueError, match="minibatch_size"):
        TrainConfig(batch_size=10, minibatch_size=20)


def test_resume_from_missing_or_corrupt_checkpoint(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="no checkpoint"):
        train(tiny(), tmp_path / "nothing", resume=True, progress=False)
    out = tmp_path / "run"
    train(tiny(timesteps=240), out, progress=False)
    with pytest.raises(FileExistsError, match="--resume"):
        train(tiny(), out, progress=False)
    with pytest.raises(ValueError, match="different configuration"):
        train(tiny(seed=5), out, resume=True, progress=False)
    ckpt = out / "checkpoint.pt"
    good = ckpt.read_bytes()
    ckpt.write_bytes(good[: len(good) // 2])
    corrupt = ckpt.read_bytes()
    with pytest.raises(ValueError, match="corrupt"):
        train(tiny(), out, resume=True, progress=False)
    assert ckpt.read_bytes() == corrupt  # a failed resume writes nothing over it
    assert main(["--out", str(out), "--resume", "--no-progress"]) == 2


def test_a_failed_checkpoint_write_keeps_the_good_one(tmp_path: Path) -> None:
    path = tmp_path / "checkpoint.pt"
    save_checkpoint(path, {"format": "sard.train/1", "iteration": 1})
    good = path.read_bytes()
    with pytest.raises(Exception):  # noqa: B017 - whatever torch.save raises for an unpicklable object
        save_checkpoint(path, {"format": "sard.train/1", "iteration": 2, "bad": lambda: None})
    assert path.read_bytes() == good
    assert load_checkpoint(path)["iteration"] == 1


def test_control_only_on_the_ant_keeps_its_design(tmp_path: Path) -> None:
    from sard import robots
    from sard.mjcf_import import import_ant
    from sard.policies import EpisodeStage
    from sard.sampler import Sampler
    from sard.train import make_agent

    ant = import_ant()
    cfg = tiny(design="ant", symmetry="none")
    records = train(cfg, tmp_path, progress=False)
    assert [r["iteration"] for r in records] == [1, 2]
    assert read_metrics(tmp_path) == json.loads(json.dumps(records))
    for r in records:
        assert r["design_steps"] == 0 and r["total_steps"] == r["env_steps"] and r["point"] == "H_4"
        assert r["mean_design_nodes"] == len(ant.design) == 8
        assert math.isfinite(r["mean_return"]) and r["first_ratio_error"] < 1e-5
    best = json.loads((tmp_path / "best_design.json").read_text())
    assert best["design"] == ant.design.to_dict()
    assert (tmp_path / "best_design.xml").read_text() == robots.to_mjcf(ant.design, ant.bounds, ant.config)
    assert load_toml(tmp_path / "config.toml") == cfg
    sampler = Sampler(cfg, make_agent(cfg))
    try:
        rollout = sampler.collect(sd.Dihedral(4).trivial, seed=0)
    finally:
        sampler.close()
    assert rollout.design_steps == 0 and bool((rollout.states.stage == EpisodeStage.CONTROL).all())
    assert rollout.episodes and all(D.to_dict() == ant.design.to_dict() for D in rollout.built)
    assert all(e.design.to_dict() == ant.design.to_dict() for e in rollout.episodes)
    # a design JSON (here the run's best_design.json) works the same way
    path = tmp_path / "best_design.json"
    assert TrainConfig(design=str(path), symmetry="none").fixed_robot().design.to_dict() == best["design"]


def test_control_only_needs_no_symmetry_and_a_fitting_design(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="needs symmetry = 'none', got 'search'"):
        TrainConfig(design="ant")
    with pytest.raises(ValueError, match=r"needs symmetry = 'none', got 'fixed:H_\{2,0\}'"):
        TrainConfig(design="ant", symmetry="fixed:H_{2,0}")
    with pytest.raises(ValueError, match="does not exist"):
        TrainConfig(design=str(tmp_path / "nothing.json"), symmetry="none")
    with pytest.raises(ValueError, match="n = 4 and 8 nodes"):
        TrainConfig(design="ant", symmetry="none", n=3)
    with pytest.raises(ValueError, match="n = 4 and 8 nodes"):
        TrainConfig(design="ant", symmetry="none", max_depth=1)
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(ValueError, match="cannot read"):
        TrainConfig(design=str(tmp_path / "bad.json"), symmetry="none")
