"""Rollout workers: one PPO batch collected by several samplers at once, each a slice of the environments with its
own copy of the policy.

Worker ``i`` of ``W`` (a :class:`~sard.sampler.RolloutWorker`) runs a :class:`~sard.sampler.Sampler` on
``split(num_envs, W)[i]`` environments and collects ``split(batch_size, W)[i]`` transitions under the sampler's rule
(every episode it starts finishes, so its share holds at least that many). Its randomness depends only on the
iteration's seed and ``(i, W)`` (:func:`~sard.sampler.worker_seeds`): torch's generator is seeded for the worker's
sampling and restored afterwards, so the learner's own generator (the minibatch order) is untouched, and a batch is
the same whether the worker runs in this process, in a local worker process or as a Ray actor
(:mod:`sard.ray_backend`). The learner concatenates the shares in worker order
(:meth:`~sard.sampler.RolloutBatch.cat`). With a fixed seed and the same worker count a run is reproducible; a
different worker count gives a different (equally valid) batch.

Backends (:func:`make_sampler`, from :attr:`~sard.config.TrainConfig.backend` and ``workers``):

- ``"local"`` with one worker: the sampler runs in the learner's process on the learner's agent;
- ``"local"`` with ``W > 1``: ``W`` spawned worker processes (:class:`ProcessSampler`); the weights are pickled once
  per iteration and sent to every worker. The processes stay alive between runs of one interpreter (a grid's or a
  test session's runs reuse them) and exit with it;
- ``"ray"``: ``W`` Ray actors (:class:`sard.ray_backend.RaySampler`), imported only then.

Every sampler has ``collect(point, seed)``, ``close()`` and ``replaced`` (the workers replaced during the last
``collect``, for the metrics).
"""

from __future__ import annotations

import atexit
import multiprocessing
import os
import pickle
from multiprocessing.connection import Connection
from typing import Any, Protocol

import torch

import symdesign as sd
from symdesign.validation import check_int

from .config import TrainConfig
from .policies import Agent
from .sampler import RolloutBatch, RolloutWorker

__all__ = ["BatchSampler", "LocalSampler", "ProcessSampler", "learner_threads", "make_sampler"]


def learner_threads(cfg: TrainConfig) -> int:
    """The learner's torch threads: ``cfg.threads``, or one per CPU core where it is 0.

    >>> learner_threads(TrainConfig(threads=3)), learner_threads(TrainConfig(threads=0)) == (os.cpu_count() or 1)
    (3, True)
    """
    return cfg.threads or os.cpu_count() or 1


class BatchSampler(Protocol):
    """What the training loop needs of a sampler backend."""

    replaced: list[int]

    def collect(self, point: sd.Point, seed: int) -> RolloutBatch: ...

    def close(self) -> None: ...


class LocalSampler:
    """One worker in the learner's process, on the learner's agent (``workers = 1``).

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=40, minibatch_size=40, max_episode_steps=10)
    >>> s = LocalSampler(cfg, make_agent(cfg)); batch = s.collect(sd.Dihedral(4).trivial, seed=0); s.close()
    >>> len(batch) >= 40, s.replaced
    (True, [])
    """

    def __init__(self, cfg: TrainConfig, agent: Agent) -> None:
        self.worker = RolloutWorker(cfg, agent, 0, 1)
        self.replaced: list[int] = []

    def collect(self, point: sd.Point, seed: int) -> RolloutBatch:
        """The iteration's batch (module docstring), sampled with one torch thread as every worker's is (the
        learner's threads are for the update; on small per-tick batches more threads only contend)."""
        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            return self.worker.collect(None, sd.point_to_dict(point), seed)
        finally:
            torch.set_num_threads(threads)

    def close(self) -> None:
        """Close the environments."""
        self.worker.close()


def _serve(conn: Connection) -> None:
    """A worker process's loop: ``("init", cfg, agent, index, workers)``, ``("collect", weights, point, seed)``
    (pickled bytes), ``("close",)`` and ``("exit",)``; answers ``("ok", result)`` or ``("error", text)``."""
    torch.set_num_threads(1)
    worker: RolloutWorker | None = None
    while True:
        message = pickle.loads(conn.recv_bytes())
        try:
            if message[0] == "init":
                cfg, agent, index, workers = message[1:]
                worker = RolloutWorker(TrainConfig.from_dict(cfg), agent, index, workers)
                result: Any = None
            elif message[0] == "collect":
                result = worker.collect(*message[1:])
            else:
                if worker is not None:
                    worker.close()
                    worker = None
                result = None
            conn.send_bytes(pickle.dumps(("ok", result)))
        except Exception as exc:  # reported to the learner, which raises it
            conn.send_bytes(pickle.dumps(("error", f"{type(exc).__name__}: {exc}")))
        if message[0] == "exit":
            return


class _Process:
    def __init__(self) -> None:
        ctx = multiprocessing.get_context("spawn")  # torch and MuJoCo are not fork-safe once initialised
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_serve, args=(child,), daemon=True, name="sard-rollout-worker")
        self.process.start()
        child.close()

    def send(self, payload: bytes) -> None:
        self.conn.send_bytes(payload)

    def receive(self, index: int) -> Any:
        try:
            status, result = pickle.loads(self.conn.recv_bytes())
        except EOFError:
            raise RuntimeError(f"rollout worker {index} (process {self.process.pid}) died") from None
        if status != "ok":
            raise RuntimeError(f"rollout worker {index} failed: {result}")
        return result


_IDLE: list[_Process] = []  # started worker processes not held by a sampler, reused by the next


def _acquire(n: int) -> list[_Process]:
    alive = [p for p in _IDLE if p.process.is_alive()]
    _IDLE.clear()
    held, rest = alive[:n], alive[n:]
    _IDLE.extend(rest)
    return held + [_Process() for _ in range(n - len(held))]


@atexit.register
def _shutdown() -> None:
    for p in _IDLE:
        try:
            p.send(pickle.dumps(("exit",)))
            p.receive(-1)
        except (OSError, RuntimeError):
            pass
        p.process.join(timeout=5)
    _IDLE.clear()


class ProcessSampler:
    """``workers`` local worker processes, each a :class:`RolloutWorker` with its own agent copy (module docstring).

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=40, minibatch_size=40, max_episode_steps=10)
    >>> s = ProcessSampler(cfg, make_agent(cfg), workers=2)
    >>> batch = s.collect(sd.Dihedral(4).trivial, seed=0); s.close()
    >>> len(batch) >= 40, len(batch.episodes) >= 2
    (True, True)
    """

    def __init__(self, cfg: TrainConfig, agent: Agent, workers: int) -> None:
        self.workers = check_int(workers, "workers", low=1, high=cfg.num_envs)
        self.agent = agent
        self.replaced: list[int] = []
        self.processes = _acquire(self.workers)
        for i, p in enumerate(self.processes):
            p.send(pickle.dumps(("init", cfg.to_dict(), agent, i, self.workers)))
        for i, p in enumerate(self.processes):
            p.receive(i)

    def collect(self, point: sd.Point, seed: int) -> RolloutBatch:
        """The iteration's batch: the weights pickled once and sent to every worker, the shares concatenated."""
        payload = pickle.dumps(("collect", self.agent.state_dict(), sd.point_to_dict(point), seed))
        for p in self.processes:
            p.send(payload)
        return RolloutBatch.cat([p.receive(i) for i, p in enumerate(self.processes)])

    def close(self) -> None:
        """Close the workers' environments and hand the processes back for reuse."""
        close = pickle.dumps(("close",))
        for i, p in enumerate(self.processes):
            if p.process.is_alive():
                p.send(close)
                p.receive(i)
                _IDLE.append(p)
        self.processes = []


def make_sampler(cfg: TrainConfig, agent: Agent) -> BatchSampler:
    """The sampler backend of ``cfg`` (module docstring): in process, local worker processes or Ray actors.

    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(workers=1)
    >>> type(make_sampler(cfg, make_agent(cfg))).__name__
    'LocalSampler'
    """
    if cfg.backend == "ray":
        from .ray_backend import RaySampler

        return RaySampler(cfg, agent)
    if cfg.workers == 1:
        return LocalSampler(cfg, agent)
    return ProcessSampler(cfg, agent, cfg.workers)
