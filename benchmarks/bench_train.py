"""The training pipeline (examples/sard) against the speed of its own physics (issue 31's yardstick).

One run of ``train`` (the CPU default: LocomotionFlat, 32 envs, batch 8,192, 2 epochs; ``--workers`` rollout
workers, 3 iterations) records the designs and the episode lengths of every batch it trains. The same run then
replays them through a bare ``mj_step`` loop (the paper's physics: the task's model, frame skip 4, Gaussian
controls clipped to [-1, 1], nothing else: no policy, no observation, no reward) in one and in two processes, and
prints

- sampling / physics: the batches' env steps per second of sampling against the two-process physics, and per CPU
  second of the rollout workers against the one-process physics per CPU second;
- update / sampling: the PPO update's seconds against the sampling's, per batch;
- end to end / physics: the run's env steps per wall second (first iteration to last, updates, metrics and
  checkpoints included) against the two-process physics;
- the top costs of one batch (``cProfile`` of an in-process batch, one worker, after a warm-up batch).

Run from the repository root::

    .venv/bin/python benchmarks/bench_train.py [--workers 2] [--iterations 3] [--before REV] [--scaling]

``--before REV`` measures the pipeline of git revision ``REV`` too (its ``src``, ``adapters`` and ``examples``
exported to a temporary folder and run by this script in a subprocess), in the same run, and prints the
before/after table; ``--after REV`` measures that revision, exported the same way, instead of the working tree.
``--scaling`` adds a run with one worker (sampling with 1 and 2 workers). The machine may be shared: the load
average is printed with every figure.
"""

from __future__ import annotations

# first, as ``python -m sard.train`` imports it: sard's own environment defaults (OMP_WAIT_POLICY) precede torch
import sard  # noqa: F401

# isort: split
import argparse
import cProfile
import io
import json
import multiprocessing
import os
import pstats
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import torch

import sard.train as train_module
import symdesign as sd
from sard import tasks
from sard.config import TrainConfig
from sard.sampler import Sampler
from sard.train import make_agent, train

ROOT = Path(__file__).resolve().parents[1]
CONTROL_STD = float(np.exp(-0.5))  # the control head's initial standard deviation (TrainConfig.control_log_std)


def load() -> str:
    return "load " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def _cpu_seconds(pids: list[int]) -> float:
    """User + system CPU seconds of the processes ``pids`` so far (Linux ``/proc``)."""
    tick = os.sysconf("SC_CLK_TCK")
    total = 0
    for pid in pids:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        total += int(fields[11]) + int(fields[12])
    return total / tick


class Recorder:
    """A sampler backend that records each batch's episodes (design, length), its wall and CPU seconds."""

    def __init__(self, inner: Any, log: dict[str, list]) -> None:
        self.inner, self.log = inner, log

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    def collect(self, point: sd.Point, seed: int, batch_size: int | None = None) -> Any:
        procs = getattr(self.inner, "processes", None)
        pids = [p.process.pid for p in procs] if procs else None
        cpu0 = _cpu_seconds(pids) if pids else time.process_time()
        t0 = time.perf_counter()
        batch = self.inner.collect(point, seed, batch_size=batch_size)
        self.log["sample_wall"].append(time.perf_counter() - t0)
        self.log["sample_cpu"].append((_cpu_seconds(pids) if pids else time.process_time()) - cpu0)
        self.log["episodes"].append([(e.design, e.length) for e in batch.episodes])
        return batch


def run_training(cfg: TrainConfig) -> dict[str, Any]:
    """``train(cfg)`` in a temporary folder with the sampler recorded: per iteration the sampling's wall and CPU
    seconds, the update's seconds, env steps; the run's env steps per wall second; every episode (design,
    length)."""
    log: dict[str, list] = {"sample_wall": [], "sample_cpu": [], "episodes": []}
    original, mixed = train_module.make_sampler, getattr(train_module, "collect_mixed", None)  # None: before #27

    def collect_mixed(sampler: Any, points: Any, cfg: TrainConfig, seed: int) -> Any:
        # a mixed batch of several n is one sampler call per n: its calls are folded into one entry per batch
        first = len(log["sample_wall"])
        batch = mixed(sampler, points, cfg, seed)
        for key in log:
            log[key][first:] = [sum(log[key][first:], [] if key == "episodes" else 0.0)]
        return batch

    train_module.make_sampler = lambda c, agent: Recorder(original(c, agent), log)
    if mixed is not None:
        train_module.collect_mixed = collect_mixed
    try:
        with tempfile.TemporaryDirectory() as out:
            records = train(cfg, out, progress=False)
    finally:
        train_module.make_sampler = original
        if mixed is not None:
            train_module.collect_mixed = mixed
    env_steps = [r["batch_env_steps"] for r in records]
    return {
        "workers": cfg.workers, "iterations": len(records), "env_steps": env_steps,
        "sample_wall": log["sample_wall"], "sample_cpu": log["sample_cpu"],
        "update": [r["update_seconds"] for r in records],
        "end_to_end": records[-1]["env_steps"] / records[-1]["wall_seconds"],
        "episodes": [ep for batch in log["episodes"] for ep in batch], "load": os.getloadavg(),
    }


def _replay(job: tuple[str, list[tuple[sd.DesignGraph, int]], int]) -> tuple[int, float, float]:
    """A bare ``mj_step`` loop over ``episodes`` (each design reset as the task does, not timed; then ``length``
    control steps of ``frame_skip`` physics steps, timed): ``(env steps, wall seconds, CPU seconds)``."""
    task, episodes, seed = job
    rng = np.random.default_rng(seed)
    env = tasks.make_task(task, episodes[0][0])
    skip = env.config.frame_skip
    steps, wall, cpu = 0, 0.0, 0.0
    for i, (design, length) in enumerate(episodes):
        env.reset(seed=seed + i, options={"design": design})
        m, d = env.model, env.data
        controls = np.clip(rng.normal(0.0, CONTROL_STD, (length, m.nu)), -1.0, 1.0)
        t0, c0 = time.perf_counter(), time.process_time()
        for u in controls:
            d.ctrl[:] = u
            mujoco.mj_step(m, d, skip)
        wall += time.perf_counter() - t0
        cpu += time.process_time() - c0
        steps += length
    return steps, wall, cpu


def physics(task: str, episodes: list[tuple[sd.DesignGraph, int]], processes: int) -> dict[str, float]:
    """The bare physics of ``episodes`` in ``processes`` spawned processes (episodes dealt round-robin): env steps
    per wall second (total steps over the slowest process's stepping time) and per CPU second."""
    jobs = [(task, episodes[k::processes], 1000 * k) for k in range(processes)]
    with multiprocessing.get_context("spawn").Pool(processes) as pool:
        parts = pool.map(_replay, jobs)
    steps = sum(p[0] for p in parts)
    return {"steps": steps, "rate": steps / max(p[1] for p in parts), "cpu_rate": steps / sum(p[2] for p in parts)}


def top_costs(cfg: TrainConfig, rows: int = 14) -> str:
    """A ``cProfile`` of one in-process batch (one worker, one torch thread, after a warm-up batch): the functions
    with the most own time, and the pipeline's functions (examples/sard) with the most cumulative time."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    sampler = Sampler(cfg, make_agent(cfg))
    point = sd.Dihedral(cfg.n).trivial
    try:
        sampler.collect(point, seed=0)
        profile = cProfile.Profile()
        profile.enable()
        batch = sampler.collect(point, seed=1)
        profile.disable()
    finally:
        sampler.close()
        torch.set_num_threads(threads)
    stats = pstats.Stats(profile)
    total = stats.total_tt
    entries = stats.stats  # (file, line, name) -> (calls, primitive calls, own time, cumulative time, callers)

    def name(key: tuple) -> str:
        file, line, func = key
        if file == "~":
            return func
        return f"{Path(file).parent.name}/{Path(file).name}:{line}({func})"

    own = sorted(entries.items(), key=lambda kv: -kv[1][2])[:rows]
    ours = sorted(((k, v) for k, v in entries.items() if f"{os.sep}sard{os.sep}" in k[0]),
                  key=lambda kv: -kv[1][3])[:rows]
    out = io.StringIO()
    out.write(f"[top costs] one batch in process: {len(batch)} transitions, {batch.env_steps} env steps, "
              f"{len(batch.episodes)} episodes, {total:.2f} s under the profiler\n")
    out.write("  own time:\n")
    for k, v in own:
        out.write(f"    {v[2] / total:6.1%}  {v[2]:6.2f} s  {v[0]:>8,} calls  {name(k)}\n")
    out.write("  cumulative, examples/sard:\n")
    for k, v in ours:
        out.write(f"    {v[3] / total:6.1%}  {v[3]:6.2f} s  {v[0]:>8,} calls  {name(k)}\n")
    return out.getvalue()


def measure(workers: int, iterations: int, profile: bool) -> dict[str, Any]:
    """One run with the yardstick: training, its physics in one and two processes, optionally the top costs."""
    cfg = TrainConfig(workers=workers)
    cfg = TrainConfig(**{**cfg.to_dict(), "timesteps": iterations * cfg.batch_size})
    run = run_training(cfg)
    episodes = run.pop("episodes")
    run["episode_count"] = len(episodes)
    run["mean_length"] = float(np.mean([n for _, n in episodes]))
    run["mean_limbs"] = float(np.mean([len(D) for D, _ in episodes]))
    run["physics1"] = physics(cfg.task, episodes, 1)
    run["physics2"] = physics(cfg.task, episodes, 2)
    run["load_after"] = os.getloadavg()
    if profile:
        run["top_costs"] = top_costs(cfg)
    return run


def ratios(run: dict[str, Any]) -> dict[str, float]:
    """The yardstick's ratios of one measured run (module docstring)."""
    steps = sum(run["env_steps"])
    p1, p2 = run["physics1"], run["physics2"]
    return {
        "sampling": steps / sum(run["sample_wall"]),
        "sampling_cpu": steps / sum(run["sample_cpu"]),
        "update": sum(run["update"]) / len(run["update"]),
        "sample_seconds": sum(run["sample_wall"]) / len(run["sample_wall"]),
        "end_to_end": run["end_to_end"],
        "physics1": p1["rate"], "physics1_cpu": p1["cpu_rate"], "physics2": p2["rate"],
        "sampling/physics": steps / sum(run["sample_wall"]) / p2["rate"],
        "sampling_cpu/physics_cpu": steps / sum(run["sample_cpu"]) / p1["cpu_rate"],
        "update/sampling": sum(run["update"]) / sum(run["sample_wall"]),
        "end_to_end/physics": run["end_to_end"] / p2["rate"],
    }


def report(run: dict[str, Any], label: str) -> None:
    r = ratios(run)
    loads = ", ".join(f"{x:.2f}" for x in run["load"])
    print(f"[{label}] {run['workers']} worker(s), {run['iterations']} iterations, {run['episode_count']:,} episodes "
          f"(mean {run['mean_length']:.1f} control steps, {run['mean_limbs']:.1f} limbs); load at the run's end "
          f"{loads}", flush=True)
    print(f"  physics (bare mj_step over the same designs and lengths): 1 process {r['physics1']:,.0f} env steps/s "
          f"({r['physics1_cpu']:,.0f} per CPU s), 2 processes {r['physics2']:,.0f} env steps/s")
    print(f"  sampling {r['sampling']:,.0f} env steps/s ({r['sampling_cpu']:,.0f} per worker CPU s), "
          f"{r['sample_seconds']:.2f} s per batch; update {r['update']:.2f} s per batch; end to end "
          f"{r['end_to_end']:,.0f} env steps/s")
    print(f"  sampling / physics {r['sampling/physics']:.3f} (per CPU s: {r['sampling_cpu/physics_cpu']:.3f}, "
          f"target >= 0.5), update / sampling {r['update/sampling']:.2f} (target <= 1), end to end / physics "
          f"{r['end_to_end/physics']:.3f} (target >= 0.15, goal 0.5)", flush=True)
    if "top_costs" in run:
        print(run["top_costs"], end="", flush=True)


def export_revision(rev: str, folder: Path, repo: Path = ROOT) -> None:
    """``git archive`` of ``rev``'s ``src``, ``adapters`` and ``examples`` (of the repository ``repo``) into
    ``folder``, the adapters placed under ``src/symdesign`` (so the exported tree imports without the editable
    install's mapping)."""
    archive = subprocess.run(["git", "-C", str(repo), "archive", "--format=tar", rev, "src", "adapters", "examples"],
                             check=True, capture_output=True).stdout
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        tar.extractall(folder, filter="data")
    (folder / "adapters").rename(folder / "src" / "symdesign" / "adapters")


def measure_revision(rev: str, workers: int, iterations: int, profile: bool, repo: Path = ROOT) -> dict[str, Any]:
    """:func:`measure` of the pipeline at git revision ``rev``, in a subprocess running this script."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        export_revision(rev, folder, repo)
        out = folder / "run.json"
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(folder / "src"), str(folder / "examples")])}
        args = [sys.executable, __file__, "--workers", str(workers), "--iterations", str(iterations),
                "--json", str(out)] + ([] if profile else ["--no-profile"])
        subprocess.run(args, check=True, env=env, cwd=tmp)
        return json.loads(out.read_text())


def table(before: dict[str, Any], after: dict[str, Any], rev: str) -> None:
    b, a = ratios(before), ratios(after)
    rows = [("physics, 1 process, env steps/s", "physics1", ",.0f"),
            ("physics, 2 processes, env steps/s", "physics2", ",.0f"),
            ("sampling, env steps/s", "sampling", ",.0f"),
            ("sampling, env steps per worker CPU s", "sampling_cpu", ",.0f"),
            ("update, s per batch", "update", ".2f"),
            ("sampling, s per batch", "sample_seconds", ".2f"),
            ("end to end, env steps/s", "end_to_end", ",.0f"),
            ("sampling / physics (2 processes)", "sampling/physics", ".3f"),
            ("sampling / physics, per CPU s", "sampling_cpu/physics_cpu", ".3f"),
            ("update / sampling", "update/sampling", ".2f"),
            ("end to end / physics (2 processes)", "end_to_end/physics", ".3f")]
    print(f"\n| {after['workers']} workers, {after['iterations']} iterations | before ({rev}) | after | after / before "
          "|")
    print("| --- | --- | --- | --- |")
    for label, key, fmt in rows:
        print(f"| {label} | {format(b[key], fmt)} | {format(a[key], fmt)} | {a[key] / b[key]:.2f} |")
    print(f"\nload average: before run {', '.join(f'{x:.2f}' for x in before['load'])}, after run "
          f"{', '.join(f'{x:.2f}' for x in after['load'])}; {os.cpu_count()} CPUs", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--workers", type=int, default=TrainConfig().workers, help="rollout workers (default 2)")
    parser.add_argument("--iterations", type=int, default=3, help="training iterations of the run")
    parser.add_argument("--before", metavar="REV", help="also measure git revision REV, in the same run")
    parser.add_argument("--after", metavar="REV", help="measure git revision REV instead of the working tree (both "
                        "exported, so edits made while the benchmark runs do not change what it measures)")
    parser.add_argument("--repo", type=Path, default=ROOT, help="the git repository of --before and --after")
    parser.add_argument("--scaling", action="store_true", help="also a run with one worker")
    parser.add_argument("--no-profile", action="store_true", help="skip the top costs")
    parser.add_argument("--json", help=argparse.SUPPRESS)  # used by --before's subprocess
    args = parser.parse_args()
    if args.json:
        Path(args.json).write_text(json.dumps(measure(args.workers, args.iterations, not args.no_profile)))
        return
    cfg = TrainConfig()
    print(f"CPU default: {cfg.task}, {cfg.num_envs} envs, batch {cfg.batch_size}, {cfg.epochs} epochs; "
          f"{os.cpu_count()} CPUs, {load()}", flush=True)
    before = None
    profile = not args.no_profile
    if args.before:
        before = measure_revision(args.before, args.workers, args.iterations, profile, args.repo)
        report(before, f"before: {args.before}")
    if args.after:
        after = measure_revision(args.after, args.workers, args.iterations, profile, args.repo)
    else:
        after = measure(args.workers, args.iterations, profile)
    report(after, f"after: {args.after or 'working tree'}" if before else "run")
    if before is not None:
        table(before, after, args.before)
    if args.scaling:
        def again(workers: int) -> dict[str, Any]:
            if args.after:
                return measure_revision(args.after, workers, args.iterations, False, args.repo)
            return measure(workers, args.iterations, False)

        one = again(1) if args.workers != 1 else after
        two = after if args.workers == 2 else again(2)
        for run in (one, two):
            report(run, f"scaling: {run['workers']} worker(s)")
        s1, s2 = ratios(one)["sampling"], ratios(two)["sampling"]
        print(f"[scaling] sampling 1 worker {s1:,.0f} env steps/s, 2 workers {s2:,.0f}: efficiency "
              f"{s2 / (2 * s1):.2f}; end to end {one['end_to_end']:,.0f} and {two['end_to_end']:,.0f} env steps/s "
              f"({load()})", flush=True)


if __name__ == "__main__":
    main()
