"""Threads that do not fight (issue 31): the learner's update threads fill the cores this process may use, waiting
OpenMP threads sleep (``OMP_WAIT_POLICY=PASSIVE``, set by ``import sard`` unless the caller chose), and worker
processes inherit it."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import symdesign as sd
from sard.config import TrainConfig
from sard.train import make_agent
from sard.workers import ProcessSampler, learner_threads

TINY = dict(num_envs=2, batch_size=40, minibatch_size=40, max_episode_steps=10, gnn=(8,), jsmlp=(8,))


def test_learner_threads_fill_the_usable_cores_unless_set() -> None:
    assert learner_threads(TrainConfig(threads=0)) == len(os.sched_getaffinity(0))
    assert learner_threads(TrainConfig(threads=3)) == 3


def _wait_policy(env: dict[str, str]) -> str:
    code = "import sard.train, os, torch; print(os.environ['OMP_WAIT_POLICY'])"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    return out.stdout.strip()


def test_importing_sard_before_torch_makes_waiting_threads_sleep() -> None:
    env = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    assert _wait_policy(env) == "PASSIVE"
    assert _wait_policy({**env, "OMP_WAIT_POLICY": "ACTIVE"}) == "ACTIVE"  # the caller's choice wins


def test_worker_processes_inherit_the_wait_policy() -> None:
    cfg = TrainConfig(**TINY)
    sampler = ProcessSampler(cfg, make_agent(cfg), workers=2)
    try:
        batch = sampler.collect(sd.Dihedral(4).trivial, seed=0)
        for p in sampler.processes:
            environ = Path(f"/proc/{p.process.pid}/environ").read_bytes().split(b"\0")
            assert f"OMP_WAIT_POLICY={os.environ['OMP_WAIT_POLICY']}".encode() in environ
    finally:
        sampler.close()
    assert len(batch) >= cfg.batch_size
