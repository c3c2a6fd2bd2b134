"""Rollout workers as Ray actors, and a ``concurrent.futures.Executor`` on Ray for experiment grids (the
``cluster`` extra: ``pip install "symdesign[cluster]"``). Only ``backend = "ray"`` and :class:`RayExecutor` import
this module, so the core and the default pipeline never import Ray.

:class:`RaySampler` starts ``workers`` actors, each a :class:`~sard.sampler.RolloutWorker` (a vectorised env on its
slice of the environments and a policy copy). Each iteration the learner puts its weights in the object store once
(``ray.put``), every actor collects its share with them, and the learner gathers the shares and concatenates them
in worker order: the same batch as the local backend with as many workers (:mod:`sard.workers`).

**Worker failure.** An actor that dies (its node lost, its process killed, by Ray's memory monitor too) is
replaced by a new actor with the same index, which collects the dead one's share again with the same weights and
seed; the batch is the one the dead actor would have returned. The run goes on; the replacement is logged (logger
``sard.ray_backend``, warning) and listed in the iteration's ``workers_replaced`` metric.

:func:`init` connects to the cluster at an address, or starts a local one (``ray.init()``) where none is given, and
ships the ``sard`` package to the workers (``runtime_env`` ``py_modules``); ``symdesign`` must be installed on
every node.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable
from concurrent.futures import Executor, Future
from pathlib import Path
from typing import Any

import ray
import torch
from ray.exceptions import OutOfMemoryError, RayActorError

import symdesign as sd

from .config import TrainConfig
from .policies import Agent
from .sampler import RolloutBatch, RolloutWorker

__all__ = ["RayExecutor", "RaySampler", "init"]

log = logging.getLogger(__name__)


def init(address: str = "", num_cpus: int | None = None) -> None:
    """Connect to the Ray cluster at ``address`` (``""``: start a local one with ``num_cpus`` CPUs, default all);
    nothing if Ray is already initialised."""
    if ray.is_initialized():
        return
    runtime_env = {"py_modules": [os.fspath(Path(__file__).parent)]}
    if address:
        ray.init(address=address, runtime_env=runtime_env, log_to_driver=False)
    else:
        ray.init(num_cpus=num_cpus, runtime_env=runtime_env, include_dashboard=False, log_to_driver=False)


@ray.remote(num_cpus=1)
class _Actor(RolloutWorker):
    """A :class:`~sard.sampler.RolloutWorker` as a Ray actor, one torch thread."""

    def __init__(self, cfg: dict[str, Any], agent: Agent, index: int, workers: int) -> None:
        torch.set_num_threads(1)
        super().__init__(TrainConfig.from_dict(cfg), agent, index, workers)


class RaySampler:
    """``cfg.workers`` rollout actors on the cluster at ``cfg.ray_address`` (module docstring).

    Attributes
    ----------
    actors : list
        The actor handles, by worker index.
    replaced : list of int
        The workers replaced during the last :meth:`collect`.
    """

    #: Replacements of one worker within one batch before :meth:`gather` gives up (a failure that persists, e.g.
    #: a node out of memory, is raised rather than retried forever).
    MAX_REPLACEMENTS = 3

    def __init__(self, cfg: TrainConfig, agent: Agent) -> None:
        init(cfg.ray_address)
        self.cfg, self.agent, self.workers = cfg, agent, cfg.workers
        self.replaced: list[int] = []
        self._agent_ref = ray.put(agent)
        self.actors = [self._start(i) for i in range(self.workers)]

    def _start(self, index: int) -> Any:
        return _Actor.remote(self.cfg.to_dict(), self._agent_ref, index, self.workers)

    def dispatch(self, point: sd.Point, seed: int) -> tuple[Any, dict[str, object], list[Any]]:
        """Put the weights in the object store once and start every actor's share; returns what :meth:`gather`
        needs."""
        weights = ray.put(self.agent.state_dict())
        where = sd.point_to_dict(point)
        return weights, where, [a.collect.remote(weights, where, seed) for a in self.actors]

    def gather(self, weights: Any, point: dict[str, object], seed: int, refs: list[Any]) -> RolloutBatch:
        """The shares in worker order; a dead actor is replaced and its share collected again (at most
        :attr:`MAX_REPLACEMENTS` times per worker and batch, then the error is raised)."""
        self.replaced = []
        parts = []
        for i, ref in enumerate(refs):
            while True:
                try:
                    parts.append(ray.get(ref))
                    break
                except (RayActorError, OutOfMemoryError) as exc:  # the actor or its process died
                    if self.replaced.count(i) == self.MAX_REPLACEMENTS:
                        raise RuntimeError(f"rollout worker {i} died {self.MAX_REPLACEMENTS + 1} times in one "
                                           f"batch ({type(exc).__name__}); giving up") from exc
                    log.warning("rollout worker %d died (%s); replaced it and resampled its share", i,
                                type(exc).__name__)
                    self.replaced.append(i)
                    self.actors[i] = self._start(i)
                    ref = self.actors[i].collect.remote(weights, point, seed)
        return RolloutBatch.cat(parts)

    def collect(self, point: sd.Point, seed: int) -> RolloutBatch:
        """The iteration's batch (:meth:`dispatch` then :meth:`gather`)."""
        weights, where, refs = self.dispatch(point, seed)
        return self.gather(weights, where, seed, refs)

    def close(self) -> None:
        """End the actors (Ray itself stays up for the next run of this process)."""
        for a in self.actors:
            ray.kill(a)
        self.actors = []


class RayExecutor(Executor):
    """A ``concurrent.futures.Executor`` that runs each call as a Ray task (one CPU each) on the cluster at
    ``address`` (``""``: a local one), e.g. for :func:`sard.experiments.run_grid`.

    Examples
    --------
    >>> RayExecutor.__mro__[1].__name__
    'Executor'
    """

    def __init__(self, address: str = "", num_cpus: int | None = None) -> None:
        init(address, num_cpus)

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        """Run ``fn(*args, **kwargs)`` as a Ray task; its future."""
        return ray.remote(num_cpus=1)(fn).remote(*args, **kwargs).future()
