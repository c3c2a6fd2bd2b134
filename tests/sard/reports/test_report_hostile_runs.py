"""A report over someone else's runs never reads outside their files and never hangs: run files that are symlinks
leading out of the run, FIFOs or devices are refused unread, method names are checked (type, length, characters)
before they name a file, and an experiment.json without a method leaves its run out; each with a ReportWarning
naming the file. The runs are real (one tiny training run, copied and tampered with)."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from sard.config import TrainConfig
from sard.report import load_runs, write_report
from sard.report_runs import ReportWarning, checkpoint_agent_state, copy_best_mjcf, run_file
from sard.train import train

TINY = dict(timesteps=600, batch_size=300, minibatch_size=100, num_envs=4, max_episode_steps=50, gnn=(16,),
            jsmlp=(16,))


def _experiment(method: object) -> str:
    return json.dumps({"method": method, "task": "LocomotionFlat", "seed": 0})


#: name -> (how the copy of a good run is tampered with, what the warning says, whether the run stays in)
CASES = {
    "xml-link": (lambda d: _relink(d / "best_design.xml", "/etc/hostname"), "leads out of its run directory", True),
    "best-fifo": (lambda d: _fifo(d / "best_design.json"), "best_design.json' is not a regular file", True),
    "best-bad": (lambda d: (d / "best_design.json").write_text('{"return": "high"}'), "is not a best design", True),
    "method-int": (lambda d: (d / "experiment.json").write_text(_experiment(12345)), "of type int", False),
    "method-300": (lambda d: (d / "experiment.json").write_text(_experiment("m" * 300)), "of 300 characters", False),
    "method-1e6": (lambda d: (d / "experiment.json").write_text(_experiment("m" * 10**6)), "of 1000000 characters",
                   False),
    "method-surrogate": (lambda d: (d / "experiment.json").write_text('{"method": "a\\ud800"}'), "printable", False),
    "no-method": (lambda d: (d / "experiment.json").write_text('{"task": "LocomotionFlat"}'), "names no method",
                  False),
    "experiment-list": (lambda d: (d / "experiment.json").write_text("[1]"), "names no method", False),
    "metrics-zero": (lambda d: _relink(d / "metrics.jsonl", "/dev/zero"), "leads out of its run directory", False),
    "metrics-fifo": (lambda d: _fifo(d / "metrics.jsonl"), "metrics.jsonl' is not a regular file", False),
    "experiment-zero": (lambda d: _relink(d / "experiment.json", "/dev/zero"), "leads out of its run directory",
                        False),
    "config-outside": (lambda d: _relink(d / "config.toml", d.parent / "good" / "config.toml"),
                       "leads out of its run directory", False),
}


def _relink(path: Path, target: str | Path) -> None:
    path.unlink(missing_ok=True)
    path.symlink_to(target)


def _fifo(path: Path) -> None:
    path.unlink(missing_ok=True)
    os.mkfifo(path)  # a reader that opened it would block until a writer came


@pytest.fixture(scope="module")
def root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("hostile")
    train(TrainConfig(**TINY), root / "good", progress=False)
    (root / "good" / "experiment.json").write_text(_experiment("sard"))
    for name, (tamper, _, _) in CASES.items():
        shutil.copytree(root / "good", root / name)
        tamper(root / name)
    return root


def test_hostile_run_files_are_refused_naming_them(root: Path) -> None:
    with pytest.warns(ReportWarning) as caught:
        runs = load_runs([root])
    said = [str(w.message) for w in caught]
    for name, (_, why, _) in CASES.items():
        mine = [s for s in said if f"{os.sep}{name}{os.sep}" in s or s.startswith(f"run {os.fspath(root / name)!r}")]
        assert len(mine) == 1 and why in mine[0], (name, mine)
        assert all(len(s) < 1000 for s in mine)  # a 10^6-character method is not echoed
    kept = {r.path.name: r for r in runs}
    assert set(kept) == {"good"} | {name for name, (_, _, stays) in CASES.items() if stays}
    assert kept["good"].best is not None and all(kept[n].best is None for n in kept if n != "good")


def test_the_report_over_hostile_runs_copies_nothing_from_outside(root: Path, tmp_path: Path) -> None:
    with pytest.warns(ReportWarning):
        index = write_report([root], tmp_path / "report", render=False)
    hostname = Path("/etc/hostname").read_bytes() if Path("/etc/hostname").is_file() else None
    copied = [p for p in index.parent.iterdir() if p.suffix == ".xml"]
    assert [p.name for p in copied] == ["best-LocomotionFlat-sard.xml"]
    assert copied[0].read_bytes() == (root / "good" / "best_design.xml").read_bytes() != hostname


def test_the_readers_refuse_links_out_of_the_run(root: Path, tmp_path: Path) -> None:
    with pytest.warns(ReportWarning):
        good = next(r for r in load_runs([root]) if r.path.name == "good")
    bad = good.__class__(**{**good.__dict__, "path": root / "xml-link"})
    with pytest.raises(ValueError, match="best_design.xml' leads out of its run directory"):
        copy_best_mjcf(bad, tmp_path / "copy.xml")
    assert not (tmp_path / "copy.xml").exists()
    (root / "xml-link" / "checkpoint.pt").unlink()
    (root / "xml-link" / "checkpoint.pt").symlink_to("/dev/zero")
    with pytest.raises(ValueError, match="checkpoint.pt' leads out of its run directory"):
        checkpoint_agent_state(bad)
    assert run_file(root / "good", "no-such-file") is None
    weights = checkpoint_agent_state(good)  # the run's own checkpoint loads
    assert weights and all(hasattr(w, "shape") for w in weights.values())
