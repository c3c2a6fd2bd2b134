"""The run directory: one writer, checked checkpoints, a tolerant metrics log, a full disk.

The two-runs race, the bit flip, the torn line and the full disk run for real: ``python -m sard.train`` in
subprocesses (the full disk on a small tmpfs where user namespaces allow mounting one, and with ``ENOSPC`` injected
at the file layer everywhere).
"""

from __future__ import annotations

import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import torch

from sard.config import TrainConfig, save_toml
from sard.methods import canonical_methods
from sard.rundir import (
    CorruptCheckpointError,
    CorruptMetricsError,
    ForeignCheckpointError,
    RunDir,
    RunDirWarning,
    RunLockedError,
    latest_checkpoint,
    load_checkpoint,
    run_id,
)
from sard.train import _TIMING_KEYS, train

EXAMPLES = str(Path(__file__).resolve().parents[3] / "examples")
#: Two iterations of tiny networks: small checkpoints, quick subprocesses.
# search_horizon fixed: the runs extended here (--timesteps) plan the search as the longer run they are compared with
SMALL = dict(num_envs=2, batch_size=120, minibatch_size=60, max_episode_steps=30, epochs=1, timesteps=240, gnn=(8,),
             jsmlp=(8,), search_horizon=4)


def small(**overrides: object) -> TrainConfig:
    return TrainConfig(**{**SMALL, **overrides})


def cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "sard.train", *args, "--no-progress"]


def sub_env(**extra: str) -> dict[str, str]:
    path = EXAMPLES + os.pathsep + os.environ.get("PYTHONPATH", "")
    return {**os.environ, "MUJOCO_GL": "disable", "PYTHONPATH": path, **extra}


def run(args: list[str], cwd: Path, **extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(args, cwd=cwd, env=sub_env(**extra), capture_output=True, text=True, timeout=300)


def race(args: list[str], cwd: Path) -> list[tuple[int, str]]:
    """Start ``args`` twice at once; the exit codes and standard errors."""
    pair = [subprocess.Popen(args, cwd=cwd, env=sub_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for _ in range(2)]
    return [_finish(p) for p in pair]


def _finish(p: subprocess.Popen[str]) -> tuple[int, str]:
    _, err = p.communicate(timeout=300)
    return p.returncode, err


def iterations(out: Path) -> list[int]:
    return [json.loads(line)["iteration"] for line in (out / "metrics.jsonl").read_text().splitlines()]


def strip(records: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in _TIMING_KEYS} for r in records]


def metrics(out: Path) -> list[dict]:
    return strip([json.loads(line) for line in (out / "metrics.jsonl").read_text().splitlines()])


#: Float tolerances of :func:`same_run`: a run resumed by another process agrees with the uninterrupted run to float32
#: rounding, not always to the last bit (CI saw one such run: its first update's losses 2e-7 apart, relatively).
RTOL, ATOL = 1e-5, 1e-6


def _same_value(g: object, w: object) -> bool:
    if isinstance(g, float) and isinstance(w, float):
        return math.isclose(g, w, rel_tol=RTOL, abs_tol=ATOL)
    if isinstance(g, list) and isinstance(w, list):
        return len(g) == len(w) and all(_same_value(x, y) for x, y in zip(g, w))
    if isinstance(g, dict) and isinstance(w, dict):
        return g.keys() == w.keys() and all(_same_value(g[k], w[k]) for k in g)
    return g == w


def same_run(got: list[dict], want: list[dict]) -> None:
    """Assert that two runs' records are the same run: equal iterations, points, step counts and every other
    non-float field, floats equal to :data:`RTOL` / :data:`ATOL`. On failure, name each differing iteration and key
    with both values (pytest's truncated diff of two lists of dicts hides them)."""
    diffs = []
    for g, w in zip(got, want):
        bad = [f"{k}: {g.get(k)!r} != {w.get(k)!r}" for k in sorted(set(g) | set(w))
               if not _same_value(g.get(k), w.get(k))]
        if bad:
            diffs.append(f"iteration {w.get('iteration')}: " + ", ".join(bad))
    assert len(got) == len(want) and not diffs, f"{len(got)} records against {len(want)}; " + "; ".join(diffs)


def test_same_run() -> None:
    record = {"iteration": 1, "point": "H_4", "total_steps": 138, "policy_loss": 0.0973866228, "kl": 1.19e-07,
              "values": [1.0, 2.0]}
    same_run([record], [record])
    same_run([{**record, "policy_loss": 0.0973866408, "kl": 4.77e-07}], [record])  # what CI saw: float32 rounding
    for change in ({"point": "K_1"}, {"total_steps": 139}, {"policy_loss": 0.0974}, {"values": [1.0, 2.1]}):
        with pytest.raises(AssertionError, match=f"iteration 1: {next(iter(change))}: "):
            same_run([{**record, **change}], [record])
    with pytest.raises(AssertionError, match="1 records against 2"):
        same_run([record], [record, {**record, "iteration": 2}])


@pytest.fixture(scope="module")
def base(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    """A finished two-iteration run, a three-iteration run to compare resumes with, and the config file."""
    root = tmp_path_factory.mktemp("base")
    conf = root / "small.toml"
    save_toml(small(), conf)
    train(small(), root / "two", progress=False)
    three = train(small(timesteps=360), root / "three", progress=False)
    return {"root": root, "conf": conf, "two": root / "two", "three": strip(three)}


def copy_run(base: dict[str, object], tmp_path: Path) -> Path:
    out = tmp_path / "run"
    shutil.copytree(base["two"], out)
    return out


# ------------------------------------------------------------------------------------------------ one writer


def test_two_runs_on_one_directory_race_for_real(base: dict[str, object], tmp_path: Path) -> None:
    out = tmp_path / "run"
    args = cli("--config", str(base["conf"]), "--out", str(out))
    results = race(args, tmp_path)
    codes = sorted(code for code, _ in results)
    assert codes == [0, 2], results
    loser = next(err for code, err in results if code == 2)
    assert "in use by pid" in loser or "already holds a run" in loser
    assert iterations(out) == [1, 2]
    # two concurrent resumes: while one holds the run the other fails at once (if the first has already finished,
    # the second finds the budget reached and exits 0); either way no line is duplicated
    args = cli("--out", str(out), "--resume", "--timesteps", "360")
    results = race(args, tmp_path)
    assert sorted(code for code, _ in results) in ([0, 2], [0, 0]), results
    assert all("in use by pid" in err for code, err in results if code == 2), results
    assert iterations(out) == [1, 2, 3]


HOLD = textwrap.dedent("""
    import sys, time
    from sard.rundir import RunDir
    run = RunDir.open(sys.argv[1])
    print("held", flush=True)
    time.sleep(600)
""")


def test_a_held_directory_fails_at_once_naming_the_holder(base: dict[str, object], tmp_path: Path) -> None:
    out = tmp_path / "run"
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(out)], env=sub_env(), stdout=subprocess.PIPE, text=True)
    with holder:
        try:
            assert holder.stdout.readline().strip() == "held"
            done = run(cli("--config", str(base["conf"]), "--out", str(out)), tmp_path)
            assert done.returncode == 2
            assert f"is in use by pid {holder.pid} on host" in done.stderr
            assert not (out / "config.toml").exists() and not (out / "metrics.jsonl").exists()  # nothing written
            # a holder killed with -9 leaves a stale lock: the next run takes it over with a warning naming it
            holder.send_signal(signal.SIGKILL)
            holder.wait(timeout=30)
            with pytest.warns(RunDirWarning, match=f"stale lock of pid {holder.pid} .*no longer running"):
                train(small(), out, progress=False)
            assert iterations(out) == [1, 2]
            assert (out / "run.lock").read_text() == ""  # a run that ends empties the lock file
        finally:
            holder.kill()


def test_lock_of_another_host_and_in_process_second_writer(tmp_path: Path) -> None:
    run_dir = RunDir.open(tmp_path)
    with pytest.raises(RunLockedError, match=f"in use by pid {os.getpid()}"):
        RunDir.open(tmp_path)
    run_dir.close()
    (tmp_path / "run.lock").write_text(json.dumps({"pid": 1, "host": "elsewhere", "since": 0}))
    with pytest.raises(RunLockedError, match="another host.*delete"):
        RunDir.open(tmp_path)
    (tmp_path / "run.lock").write_text("")
    RunDir.open(tmp_path).close()


def test_methods_that_canonicalise_alike_share_no_directory() -> None:
    assert canonical_methods(("fixed:K_0", "fixed:H_2,0")) == ("fixed:K_0", "fixed:H_{2,0}")
    for pair in (("fixed:K_0", "fixed: K_0"), ("fixed:H_{2,0}", "fixed:H_2, 0")):
        with pytest.raises(ValueError, match="are one method"):
            canonical_methods(pair)
    from sard.experiments import Grid

    with pytest.raises(ValueError, match="'fixed:K_0' and 'fixed: K_0' are one method"):
        Grid(("fixed:K_0", "fixed: K_0"), ("LocomotionFlat",), (0,), Path("runs"))
    assert Grid(("fixed: K_0",), ("LocomotionFlat",), (0,), Path("runs")).runs()[0].out.parts[-2] == "fixed-K_0"


# ------------------------------------------------------------------------------------------------ checkpoints


def test_every_flipped_bit_is_caught_naming_the_file(base: dict[str, object], tmp_path: Path) -> None:
    good = (base["two"] / "checkpoint.pt").read_bytes()
    path = tmp_path / "checkpoint.pt"
    rng = random.Random(0)
    positions = [0, 5, 20, 40, 60, 100] + rng.sample(range(len(good) * 8), 200)
    for bit in positions:
        flipped = bytearray(good)
        flipped[bit // 8] ^= 1 << (bit % 8)
        path.write_bytes(bytes(flipped))
        with pytest.raises(CorruptCheckpointError, match="checkpoint '.*checkpoint.pt' is corrupt"):
            load_checkpoint(path)
    path.write_bytes(good)
    assert load_checkpoint(path)["iteration"] == 2


def test_a_flipped_bit_resumes_from_the_previous_checkpoint_for_real(base: dict[str, object], tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    assert load_checkpoint(out / "checkpoint.prev")["iteration"] == 1
    data = bytearray((out / "checkpoint.pt").read_bytes())
    data[len(data) // 2] ^= 0x10
    (out / "checkpoint.pt").write_bytes(bytes(data))
    done = run(cli("--out", str(out), "--resume", "--timesteps", "360"), tmp_path)
    assert done.returncode == 0, done.stderr
    assert "checkpoint.pt' is corrupt" in done.stderr and "resuming from the previous checkpoint" in done.stderr
    same_run(metrics(out), base["three"])  # iteration 2 retrained from iteration 1's checkpoint: the same run
    a, b = load_checkpoint(out / "checkpoint.pt"), load_checkpoint(base["root"] / "three" / "checkpoint.pt")
    for k in a["agent"]:
        torch.testing.assert_close(a["agent"][k], b["agent"][k], rtol=RTOL, atol=ATOL)


def test_both_checkpoints_corrupt_is_an_error_naming_both(base: dict[str, object], tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    for name in ("checkpoint.pt", "checkpoint.prev"):
        (out / name).write_bytes((out / name).read_bytes()[:-10])
    done = run(cli("--out", str(out), "--resume"), tmp_path)
    assert done.returncode == 2
    assert "checkpoint.pt' is corrupt" in done.stderr and "checkpoint.prev' is corrupt" in done.stderr


@pytest.mark.parametrize("kind", ["a symlink to /dev/zero", "a directory"])
def test_a_checkpoint_that_is_not_a_file_resumes_from_the_previous_one(kind: str, base: dict[str, object],
                                                                        tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    (out / "checkpoint.pt").unlink()
    if kind == "a directory":
        (out / "checkpoint.pt").mkdir()
    else:
        (out / "checkpoint.pt").symlink_to("/dev/zero")
    why = "a character device" if "zero" in kind else "a directory"
    with pytest.warns(RunDirWarning) as caught:
        train(small(timesteps=360), out, resume=True, progress=False)
    said = " | ".join(str(w.message) for w in caught)
    assert re.search(f"checkpoint.pt' is not a regular file but {why}.*resuming from the previous checkpoint", said)
    assert ("was a directory, not a checkpoint; moved it to" in said) == (kind == "a directory"), said
    same_run(metrics(out), base["three"])
    assert load_checkpoint(out / "checkpoint.pt")["iteration"] == 3 and not (out / "checkpoint.pt").is_symlink()
    assert [p.is_dir() for p in out.glob("checkpoint.pt.moved-*")] == ([True] if kind == "a directory" else [])


def test_hostile_checkpoint_files_are_refused_without_reading_them(base: dict[str, object], tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    path = out / "checkpoint.pt"
    cases = {"nested": b"SARD-CHECKPOINT 1\n" + b"[" * 100_000 + b"\n", "fifo": None,
             "huge header": b"SARD-CHECKPOINT 1\n" + b" " * 10_000 + b"{}\n"}
    for name, data in cases.items():
        path.unlink()
        if data is None:
            os.mkfifo(path)  # opening it for reading would block until a writer came
        else:
            path.write_bytes(data)
        with pytest.raises(CorruptCheckpointError, match="checkpoint.pt' is corrupt or not a checkpoint"):
            load_checkpoint(path)
        state, problem = latest_checkpoint(out)  # the fallback to checkpoint.prev
        assert state["iteration"] == 1 and isinstance(problem, CorruptCheckpointError), name
    assert "not a regular file but a FIFO" in str(problem) or "header" in str(problem)


def test_a_checkpoint_of_another_run_is_refused_for_real(base: dict[str, object], tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)  # a copy of a whole run directory is the same run
    other = base["root"] / "three"
    assert run_id(out) == load_checkpoint(out / "checkpoint.pt")["run_id"] != run_id(other)
    before = {name: (out / name).read_bytes() for name in ("config.toml", "metrics.jsonl")}
    (out / "checkpoint.pt").unlink()
    shutil.copy(other / "checkpoint.prev", out / "checkpoint.prev")  # the other run's iteration 2
    done = run(cli("--out", str(out), "--resume", "--timesteps", "480"), tmp_path)
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert "checkpoint.prev' belongs to run" in done.stderr and "copied from another run" in done.stderr
    assert {name: (out / name).read_bytes() for name in before} == before  # nothing rewritten
    shutil.copy(other / "checkpoint.pt", out / "checkpoint.pt")  # as checkpoint.pt: refused too, not a fallback
    with pytest.raises(ForeignCheckpointError, match="checkpoint.pt' belongs to run"):
        train(small(timesteps=480), out, resume=True, progress=False)
    assert {name: (out / name).read_bytes() for name in before} == before


def test_a_resume_to_a_budget_already_reached_says_so_and_rewrites_nothing(base: dict[str, object],
                                                                          tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    done = run(cli("--out", str(out), "--resume", "--timesteps", "10"), tmp_path)
    assert done.returncode == 0, done.stderr
    assert "nothing to run:" in done.stderr and "already at or past the budget of 10 steps" in done.stderr
    assert "config.toml is unchanged" in done.stderr
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before


def test_a_grid_run_onto_a_held_directory_touches_nothing(tmp_path: Path) -> None:
    from sard.experiments import Grid, run_one

    spec = Grid(("sard",), ("LocomotionFlat",), (0,), tmp_path / "grid", config=dict(SMALL)).runs()[0]
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(spec.out)], env=sub_env(), stdout=subprocess.PIPE,
                              text=True)
    with holder:
        try:
            assert holder.stdout.readline().strip() == "held"
            with pytest.raises(RunLockedError, match=f"in use by pid {holder.pid}"):
                run_one(spec)
            assert sorted(p.name for p in spec.out.iterdir()) == ["run.lock"]  # no experiment.json written
        finally:
            holder.kill()


# ------------------------------------------------------------------------------------------------ metrics


def test_a_torn_last_line_is_dropped_for_real(base: dict[str, object], tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    with open(out / "metrics.jsonl", "a") as f:
        f.write('{"iteration": 3, "point": "K_')  # killed while appending iteration 3
    done = run(cli("--out", str(out), "--resume", "--timesteps", "360"), tmp_path)
    assert done.returncode == 0, done.stderr
    assert "metrics.jsonl' line 3 is torn" in done.stderr
    same_run(metrics(out), base["three"])


def test_a_torn_inner_line_or_a_gap_is_an_error_naming_file_and_line(base: dict[str, object], tmp_path: Path) -> None:
    out = copy_run(base, tmp_path)
    lines = (out / "metrics.jsonl").read_text().splitlines()
    (out / "metrics.jsonl").write_text(lines[0][:30] + "\n" + lines[1] + "\n")
    done = run(cli("--out", str(out), "--resume", "--timesteps", "360"), tmp_path)
    assert done.returncode == 2
    assert "metrics.jsonl' line 1 is not valid JSON" in done.stderr
    for text, message in ((lines[1] + "\n", "line 1 holds iteration 2, expected 1"),
                          (lines[0] + "\n" + lines[0] + "\n" + lines[1] + "\n", "line 2 holds iteration 1, expected 2"),
                          (lines[0] + "\n", "holds 1 iterations but the checkpoint is at iteration 2"),
                          ("[1, 2]\n" + lines[1] + "\n", "line 1 is not a metrics record")):
        (out / "metrics.jsonl").write_text(text)
        with pytest.raises(CorruptMetricsError, match=message):
            train(small(timesteps=360), out, resume=True, progress=False)


# ------------------------------------------------------------------------------------------------ full disk

INJECT = textwrap.dedent("""
    # ENOSPC injected at the file layer: the FAIL_AT-th write to a file whose name matches FAIL_NAME writes half its
    # bytes (a short write, as a filling disk gives) and the next write to it raises ENOSPC.
    import errno, os, re, runpy, sys
    pattern, fail_at = re.compile(os.environ["FAIL_NAME"]), int(os.environ["FAIL_AT"])
    names, count, full = {}, [0], set()
    real_open, real_write, real_pwrite, real_fdopen = os.open, os.write, os.pwrite, os.fdopen

    def charge(fd, data):
        if fd in full:
            raise OSError(errno.ENOSPC, "No space left on device (injected)")
        if not pattern.fullmatch(os.path.basename(names.get(fd, ""))):
            return None
        count[0] += 1
        if count[0] < fail_at:
            return None
        full.add(fd)
        return len(data) // 2

    def open_(path, flags, mode=0o777, *, dir_fd=None):
        fd = real_open(path, flags, mode, dir_fd=dir_fd)
        names[fd] = os.fspath(path)
        return fd

    def write(fd, data):
        cut = charge(fd, data)
        return real_write(fd, data if cut is None else bytes(data)[:cut])

    def pwrite(fd, data, offset):
        cut = charge(fd, data)
        return real_pwrite(fd, data if cut is None else bytes(data)[:cut], offset)

    class Limited:
        def __init__(self, f, fd):
            self.f, self.fd = f, fd
        def write(self, data):
            cut = charge(self.fd, data)
            if cut is None:
                return self.f.write(data)
            self.f.write(bytes(data)[:cut]); self.f.flush()
            raise OSError(errno.ENOSPC, "No space left on device (injected)")
        def __getattr__(self, name):
            return getattr(self.f, name)
        def __enter__(self):
            return self
        def __exit__(self, *exc):
            self.f.close()

    os.open, os.write, os.pwrite = open_, write, pwrite
    os.fdopen = lambda fd, *a, **k: Limited(real_fdopen(fd, *a, **k), fd)
    sys.argv = ["sard.train", *sys.argv[1:]]
    runpy.run_module("sard.train", run_name="__main__")
""")


@pytest.mark.parametrize(("name", "fail_at"), [("metrics\\.jsonl", 2), ("\\.checkpoint\\.pt\\..*\\.tmp", 2),
                                               ("\\.best_design\\.json\\..*\\.tmp", 1)])
def test_a_full_disk_injected_ends_the_run_resumably(name: str, fail_at: int, base: dict[str, object],
                                                      tmp_path: Path) -> None:
    out = tmp_path / "run"
    done = run([sys.executable, "-c", INJECT, "--config", str(base["conf"]), "--out", str(out), "--no-progress"],
               tmp_path, FAIL_NAME=name, FAIL_AT=str(fail_at))
    assert done.returncode == 2, done.stderr
    assert "no space left on the device of run directory" in done.stderr and "Traceback" not in done.stderr
    assert not list(out.glob(".*.tmp"))
    assert all(line.endswith("}") for line in (out / "metrics.jsonl").read_text().split("\n")[:-1])
    train(small(timesteps=360), out, resume=True, progress=False)
    same_run(metrics(out), base["three"])


MOUNT = 'mount -t tmpfs -o size="$1" tmpfs "$2" && "$3" -m sard.train --config "$4" --out "$2/run" --timesteps 1200 ' \
        '--no-progress; rc=$?; ls -a "$2/run"; cp -a "$2/run" "$5"; exit $rc'


def test_a_really_full_disk_ends_the_run_resumably(base: dict[str, object], tmp_path: Path) -> None:
    if shutil.which("unshare") is None or subprocess.run(["unshare", "-rm", "true"], capture_output=True).returncode:
        pytest.skip("no user namespaces to mount a small tmpfs in")
    size = (base["two"] / "checkpoint.pt").stat().st_size
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    done = subprocess.run(["unshare", "-rm", "sh", "-c", MOUNT, "sh", str(int(size * 2.5) + 65536), str(mnt),
                           sys.executable, str(base["conf"]), str(tmp_path / "copy")], env=sub_env(),
                          capture_output=True, text=True, timeout=300)
    if "mount:" in done.stderr and "run.lock" not in done.stdout:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.strip()[:200]}")
    assert done.returncode == 2, done.stderr
    assert "no space left on the device of run directory" in done.stderr and "Traceback" not in done.stderr
    assert ".tmp" not in done.stdout  # the listing of the full directory
    out = tmp_path / "copy"
    train(small(timesteps=360), out, resume=True, progress=False)
    same_run(metrics(out), base["three"])


FULL_AT_START = 'mount -t tmpfs -o size=65536 tmpfs "$1" && { dd if=/dev/zero of="$1/fill" bs=4096 2>/dev/null; ' \
                '"$2" -m sard.train --config "$3" --out "$1/run" --no-progress; rc=$?; ls -a "$1/run"; exit $rc; }'


def test_starting_on_a_full_disk_is_a_clear_error_and_leaves_no_lock_file(base: dict[str, object],
                                                                          tmp_path: Path) -> None:
    # injected: the lock record's write fails half-way (a short write, then ENOSPC)
    out = tmp_path / "run"
    done = run([sys.executable, "-c", INJECT, "--config", str(base["conf"]), "--out", str(out), "--no-progress"],
               tmp_path, FAIL_NAME="run\\.lock", FAIL_AT="1")
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert "no space left on the device of run directory" in done.stderr and "nothing was written" in done.stderr
    assert list(out.iterdir()) == []  # no empty run.lock left behind
    train(small(), out, progress=False)  # once there is space, the run starts
    assert iterations(out) == [1, 2]
    # for real: a tmpfs with no byte left
    if shutil.which("unshare") is None or subprocess.run(["unshare", "-rm", "true"], capture_output=True).returncode:
        pytest.skip("no user namespaces to mount a small tmpfs in (the injected case above ran)")
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    done = subprocess.run(["unshare", "-rm", "sh", "-c", FULL_AT_START, "sh", str(mnt), sys.executable,
                           str(base["conf"])], env=sub_env(), capture_output=True, text=True, timeout=300)
    if "mount:" in done.stderr:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.strip()[:200]} (the injected case above ran)")
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert "no space left on the device of run directory" in done.stderr and "taking its lock" in done.stderr
    assert done.stdout.split() == [".", ".."]  # the listing of the run directory: no run.lock
