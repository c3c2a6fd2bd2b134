"""Symmetric evolutionary design with a MuJoCo fitness: SARD + NGE on one of the paper's tasks.

Each evaluation builds the design's robot (:func:`sard.tasks.make_task`, compiled once per distinct design) and
trains a tiny open-loop controller for it by a few steps of hill climbing: node ``i``'s motor follows
``amplitude_i * sin(2 pi f t + phase_i)``. The fitness is the best episode return found; the controller's per-node
``(amplitude, phase)`` rows are returned as the parameters to inherit, so a child starts from its parent's gait
(a new limb from the gait of the limb it hangs from) instead of from scratch: NGE's controller inheritance.

Designs use the builder's conventions (:mod:`sard.robots`): ``scalar_dim = 3`` (gear, radius, ext_start) and
offsets, all normalised to ``[-1, 1]``; the mutation bounds keep them there (a norm bound of 1 on offsets).

Run: ``python examples/nge_mujoco.py [--task LocomotionFlat] [--generations 6] [--population 8] [--workers 2]
[--out DIR]``; ``--workers`` > 0 evaluates through a process pool. A run of the defaults takes well under a minute.
"""

from __future__ import annotations

import argparse
import tempfile
import zlib
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import symdesign as sd
from sard.tasks import TASKS, make_task
from symdesign.adapters.nge import Evolution, EvolutionConfig, plot_history, random_population
from symdesign.search import SymmetrySearch


class SineGait:
    """The open-loop controller: node ``i``'s motor follows ``amplitude_i * sin(2 pi f t + phase_i)``.

    ``params`` holds one ``(amplitude, phase)`` row per node (amplitudes clipped to ``[-1, 1]``); ``dt`` is the
    env's control step. :meth:`action` gives the action of control step ``k``; calling the object as
    ``policy(obs)`` (as :func:`sard.render.save_rollout` does) returns the actions of steps 0, 1, 2, ... in turn,
    ignoring the observation.

    >>> gait = SineGait(np.array([[0.5, 0.0], [2.0, np.pi / 2]]), frequency=1.0, dt=0.25)
    >>> gait.action(0).round(3).tolist(), gait(None).round(3).tolist(), gait(None).round(3).tolist()
    ([0.0, 1.0], [0.0, 1.0], [0.5, 0.0])
    """

    def __init__(self, params: np.ndarray, frequency: float, dt: float) -> None:
        params = np.asarray(params, dtype=np.float64)
        self.amplitude, self.phase = np.clip(params[:, 0], -1.0, 1.0), params[:, 1]
        self.frequency, self.dt, self.k = float(frequency), float(dt), 0

    def action(self, k: int) -> np.ndarray:
        return self.amplitude * np.sin(2 * np.pi * self.frequency * k * self.dt + self.phase)

    def __call__(self, obs: Any = None) -> np.ndarray:
        action = self.action(self.k)
        self.k += 1
        return action


@dataclass(frozen=True)
class GaitFitness:
    """Episode return of a design after a short hill climb over an open-loop sine gait (picklable, deterministic).

    Parameters
    ----------
    task : str
        A key of :data:`sard.tasks.TASKS`.
    steps : int
        Steps per episode.
    iterations : int
        Hill-climbing steps (each one episode) after the episode of the starting gait.
    frequency : float
        Gait frequency in Hz.
    sigma : float
        Standard deviation of a hill-climbing step on every ``(amplitude, phase)``.
    seed : int
        Mixed with the design's content into the seed of the climb and of the episodes' reset noise.

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(4, scalar_dim=3, vector_dim=3)
    >>> D.set_attributes(vectors=0.6 * np.column_stack([sd.Dihedral(4).slot_vectors(), -np.ones(4)]))
    >>> fitness, params = GaitFitness(steps=20, iterations=1)(D, None)
    >>> params.shape
    (4, 2)
    """

    task: str = "LocomotionFlat"
    steps: int = 150
    iterations: int = 4
    frequency: float = 2.0
    sigma: float = 0.3
    seed: int = 0

    def rollout(self, env: Any, params: np.ndarray, seed: int) -> tuple[float, int]:
        """The return of one episode with the gait ``params`` (rows ``(amplitude, phase)``) and its env steps."""
        env.reset(seed=seed)
        gait = SineGait(params, self.frequency, env.dt)
        total, k = 0.0, 0
        while k < self.steps:
            reward, terminated, truncated, _ = env.advance(gait.action(k))
            total += reward
            k += 1
            if terminated or truncated:
                break
        return total, k

    def episode(self, env: Any, params: np.ndarray, seed: int) -> float:
        """The return of one episode with the gait ``params`` (rows ``(amplitude, phase)``)."""
        return self.rollout(env, params, seed)[0]

    def __call__(self, design: sd.DesignGraph, inherited: np.ndarray | None) -> tuple[float, np.ndarray]:
        seed = zlib.crc32(design.to_json().encode()) ^ self.seed
        rng = np.random.default_rng(seed)
        env = make_task(self.task, design, max_episode_steps=self.steps)
        params = (np.column_stack([np.full(len(design), 0.5), rng.uniform(0, 2 * np.pi, len(design))])
                  if inherited is None else np.array(inherited, dtype=np.float64))
        best = self.episode(env, params, seed)
        for _ in range(self.iterations):
            candidate = params + rng.normal(scale=self.sigma, size=params.shape)
            value = self.episode(env, candidate, seed)
            if value > best:
                best, params = value, candidate
        env.close()
        return best, params


def evolve(task: str = "LocomotionFlat", generations: int = 6, population: int = 8, seed: int = 0,
           executor: object = None, out: Path | None = None) -> list[dict]:
    """SARD + NGE on ``task`` for designs with four root slots (``Dih_4``); returns the history records.

    Examples
    --------
    >>> records = evolve(generations=1, population=2, seed=0)
    >>> [r["evaluations"] for r in records]
    [2, 3]
    """
    G = sd.Dihedral(4)
    files = {} if out is None else {"checkpoint": out / "checkpoint.json", "history": out / "history.jsonl"}
    evo = Evolution(GaitFitness(task, seed=seed), random_population(G, population, seed=seed, scalar_dim=3),
                    EvolutionConfig(generations=generations, seed=seed),
                    search=SymmetrySearch(sd.SymmetrySpace(G, K=1), epsilon=0.1, seed=seed),
                    executor=executor, **files)
    return evo.run()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", default="LocomotionFlat", choices=sorted(TASKS))
    parser.add_argument("--generations", type=int, default=6)
    parser.add_argument("--population", type=int, default=8)
    parser.add_argument("--workers", type=int, default=0, help="processes for the evaluations (0: serial)")
    parser.add_argument("--out", type=Path, default=None, help="folder for history, checkpoint and plot")
    args = parser.parse_args()
    out = Path(tempfile.mkdtemp(prefix="nge_mujoco_")) if args.out is None else args.out
    out.mkdir(parents=True, exist_ok=True)
    for name in ("history.jsonl", "checkpoint.json"):
        (out / name).unlink(missing_ok=True)
    pool = ProcessPoolExecutor(args.workers) if args.workers > 0 else None
    try:
        records = evolve(args.task, args.generations, args.population, executor=pool, out=out)
    finally:
        if pool is not None:
            pool.shutdown()
    for r in records:
        mean = "failed" if r["mean"] is None else f"{r['mean']:9.2f}"
        print(f"generation {r['generation']:3d}  point {r['point']:<8} best {r['best']:9.2f}  mean {mean}  "
              f"errors {len(r['errors'])}")
    plot = plot_history(records, out / "history.png", title=f"SARD + NGE on {args.task}")
    print(f"history, checkpoint and plot: {out / 'history.jsonl'}, {out / 'checkpoint.json'}, {plot}")


if __name__ == "__main__":
    main()
