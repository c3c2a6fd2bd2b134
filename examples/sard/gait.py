"""The open-loop sine gait and its fitness: the controller that SARD + NGE evolves with each design.

Each evaluation builds the design's robot (:func:`sard.tasks.make_task`, compiled once per distinct design) and
trains a tiny open-loop controller for it by a few steps of hill climbing: node ``i``'s motor follows
``amplitude_i * sin(2 pi f t + phase_i)`` (:class:`SineGait`). The fitness (:class:`GaitFitness`) is the best
episode return found; the controller's per-node ``(amplitude, phase)`` rows are returned as the parameters to
inherit, so a child starts from its parent's gait (a new limb from the gait of the limb it hangs from) instead of
from scratch: NGE's controller inheritance. :class:`CountingGaitFitness` also counts the env steps it spends (the
step budget of the runner's ``sard-nge`` runs, :mod:`sard.experiments`).

Used by ``examples/nge_mujoco.py``, the runner's ``sard-nge`` method and the report's rollouts of its gaits.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import symdesign as sd

from .tasks import make_task

__all__ = ["CountingGaitFitness", "GaitFitness", "SineGait"]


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
        """The action of control step ``k``."""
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


@dataclass(frozen=True)
class CountingGaitFitness(GaitFitness):
    """:class:`GaitFitness` that adds every episode's env steps to ``counter[0]`` (for serial evaluation: a process
    pool would count in its workers' copies).

    Examples
    --------
    >>> D = sd.DesignGraph(4, scalar_dim=3, vector_dim=3)
    >>> for j in range(4): _ = D.add_child(D.add_child((j,)))  # legs long enough to stand (no early termination)
    >>> out = np.column_stack([sd.Dihedral(4).slot_vectors(), np.zeros(4)])
    >>> D.set_attributes(vectors=np.vstack([0.3 * out, out, out]))
    >>> fitness = CountingGaitFitness(steps=10, iterations=1)
    >>> _ = fitness(D, None); fitness.counter
    [20]
    """

    counter: list = field(default_factory=lambda: [0], compare=False)

    def episode(self, env: Any, params: np.ndarray, seed: int) -> float:
        """The return of one episode with the gait ``params``; its env steps are added to ``counter[0]``."""
        ret, steps = self.rollout(env, params, seed)
        self.counter[0] += steps
        return ret
