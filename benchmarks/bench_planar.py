"""Benchmark of Transform2Act's planar tasks (sard.planar): vectorised env steps per second of Swimmer,
Locomotion2D and GapCrosser against LocomotionFlat in the same run, and the control steps per second of a short
training run of each (sampling and PPO updates, the CPU preset).

Run from the repository root::

    PYTHONPATH=examples .venv/bin/python benchmarks/bench_planar.py [--steps 200] [--envs 32] [--train 8192]

The designs are random trees below ``n = 2`` root slots (up to 3 children per limb, limb depth 3: 2 to 26 limbs,
attributes in range), one per sub-environment, stepped with uniform random actions; an episode that ends is reset
at once (``NEXT_STEP`` autoreset). ``--train 0`` skips the training runs.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

import symdesign as sd
from sard import vec_env
from sard.config import TrainConfig
from sard.train import train

TASKS = ("LocomotionFlat", "Swimmer", "Locomotion2D", "GapCrosser")


def random_tree(n: int, seed: int, max_children: int = 3, max_depth: int = 3) -> sd.DesignGraph:
    """A random design below ``n`` root slots; offsets in the unit disc (in bounds under every group element)."""
    rng = np.random.default_rng(seed)
    D = sd.DesignGraph(n, scalar_dim=3, vector_dim=3)
    for _ in range(int(rng.integers(0, 12))):
        free = [a for a in D.nodes if len(a) < max_depth and len(D.children(a)) < max_children]
        D.add_child(free[rng.integers(len(free))])
    N = len(D)
    r, phi = np.sqrt(rng.uniform(0.1, 1.0, N)), rng.uniform(0, 2 * np.pi, N)
    D.set_attributes(scalars=rng.uniform(-1, 1, (N, 3)),
                     vectors=np.column_stack([r * np.cos(phi), r * np.sin(phi), np.zeros(N)]))
    return D


def env_rate(task: str, envs: int, steps: int, n: int = 2) -> tuple[float, float]:
    """``(env steps per second, mean limbs)`` of a vectorised env of ``envs`` random designs."""
    designs = [random_tree(n, seed) for seed in range(envs)]
    venv = vec_env.SardVectorEnv(task, designs, max_episode_steps=1000)
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (steps, *venv.action_space.shape)).astype(np.float32)
    start = time.perf_counter()
    for a in actions:
        venv.step(a)
    rate = steps * envs / (time.perf_counter() - start)
    venv.close()
    return rate, float(np.mean([len(D) for D in designs]))


def train_rate(task: str, timesteps: int) -> float:
    """Control steps per second of a SARD run of ``timesteps`` (the CPU preset, ``n = 2``, up to 3 children)."""
    cfg = TrainConfig(task=task, n=2, max_children=3, timesteps=timesteps, workers=1, threads=1)
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        records = train(cfg, Path(out), progress=False)
        return records[-1]["env_steps"] / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200, help="vectorised steps per task")
    parser.add_argument("--envs", type=int, default=32, help="sub-environments")
    parser.add_argument("--train", type=int, default=8192, help="timesteps of each training run (0: none)")
    args = parser.parse_args()
    print(f"{'task':16s} {'env steps/s':>12s} {'limbs':>6s} {'train steps/s':>14s}")
    for task in TASKS:
        rate, limbs = env_rate(task, args.envs, args.steps)
        trained = f"{train_rate(task, args.train):14.0f}" if args.train and task != "LocomotionFlat" else " " * 14
        print(f"{task:16s} {rate:12.0f} {limbs:6.1f} {trained}", flush=True)


if __name__ == "__main__":
    main()
