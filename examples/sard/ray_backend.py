"""Rollout workers as Ray actors, and a ``concurrent.futures.Executor`` on Ray for experiment grids (the
``cluster`` extra: ``pip install "symdesign[cluster]"``). Only ``backend = "ray"`` and :class:`RayExecutor` import
this module, so the core and the default pipeline never import Ray.

:class:`RaySampler` starts ``workers`` actors, each a :class:`~sard.sampler.RolloutWorker` (a vectorised env on its
slice of the environments and a policy copy). Each iteration the learner puts its weights in the object store once
(``ray.put``), every actor collects its share with them, and the learner gathers the shares and concatenates them
in worker order: the same batch as the local backend with as many workers (:mod:`sard.workers`).

**Worker failure.** An actor that dies (its node lost, its process killed, by Ray's memory monitor too), or sends
no share within :attr:`~sard.config.TrainConfig.worker_timeout` seconds (hung: it is then killed), is replaced by a
new actor with the same index, which collects the lost one's share again with the same weights and seed; the batch
is the one the lost actor would have returned. The run goes on; the replacement is logged (logger
``sard.ray_backend``, warning) and listed in the iteration's ``workers_replaced`` metric.

:func:`init` connects to the cluster at an address, or starts a local one (``ray.init()``) where none is given, and
ships the ``sard`` package to the workers (``runtime_env`` ``py_modules``); ``symdesign`` must be installed on
every node. An address is ``"auto"``, ``"<host>:<port>"`` or ``"ray://<host>:<port>"``; anything else, or one where
nothing answers within :data:`CONNECT_TIMEOUT` seconds, is a ``ValueError`` naming it, raised before Ray's own
connection attempts (which retry for half a minute); a failed ``ray.init`` is one too.
"""

from __future__ import annotations

import logging
import os
import re
import socket
from collections.abc import Callable, Sequence
from concurrent.futures import Executor, Future
from pathlib import Path
from typing import Any

import ray
import torch
from ray.exceptions import GetTimeoutError, OutOfMemoryError, RayActorError

import symdesign as sd

from .config import TrainConfig
from .policies import Agent
from .sampler import RolloutBatch, RolloutWorker, points_message

__all__ = ["CONNECT_TIMEOUT", "RayExecutor", "RaySampler", "check_address", "init"]

log = logging.getLogger(__name__)

#: Seconds :func:`check_address` waits for the cluster's port to answer.
CONNECT_TIMEOUT = 5.0
_ADDRESS = re.compile(r"(?:ray://)?(?P<host>\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9._-]+):(?P<port>[0-9]{1,5})")


def check_address(address: str) -> None:
    """Check a Ray cluster address before connecting: ``"auto"`` (Ray finds the cluster), or ``"<host>:<port>"``
    / ``"ray://<host>:<port>"`` whose port accepts a TCP connection within :data:`CONNECT_TIMEOUT` seconds.

    Raises
    ------
    ValueError
        Naming ``TrainConfig.ray_address`` and the address: a malformed one, or one where nothing answers.

    Examples
    --------
    >>> check_address("auto")
    >>> check_address("head node")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: TrainConfig.ray_address (--ray-address) must be 'auto', '<host>:<port>' or ..., got 'head node'
    """
    if address == "auto":
        return
    match = _ADDRESS.fullmatch(address) if isinstance(address, str) else None
    if match is None or not 0 < int(match["port"]) < 65536:
        raise ValueError(f"TrainConfig.ray_address (--ray-address) must be 'auto', '<host>:<port>' or "
                         f"'ray://<host>:<port>', got {address!r}")
    host = match["host"].strip("[]")
    try:
        with socket.create_connection((host, int(match["port"])), timeout=CONNECT_TIMEOUT):
            pass
    except OSError as exc:
        why = "no answer" if isinstance(exc, TimeoutError) else exc.strerror or type(exc).__name__
        raise ValueError(f"TrainConfig.ray_address (--ray-address) {address!r}: no Ray cluster answers there ({why} "
                         f"within {CONNECT_TIMEOUT:g} s); start one (ray start --head) or leave the address empty for "
                         f"a local cluster") from None


def init(address: str = "", num_cpus: int | None = None) -> None:
    """Connect to the Ray cluster at ``address`` (``""``: start a local one with ``num_cpus`` CPUs, default all);
    nothing if Ray is already initialised. A bad address is a ``ValueError`` naming it (module docstring)."""
    if ray.is_initialized():
        return
    runtime_env = {"py_modules": [os.fspath(Path(__file__).parent)]}
    if not address:
        ray.init(num_cpus=num_cpus, runtime_env=runtime_env, include_dashboard=False, log_to_driver=False)
        return
    check_address(address)
    try:
        ray.init(address=address, runtime_env=runtime_env, log_to_driver=False)
    except (ConnectionError, ValueError, RuntimeError) as exc:
        raise ValueError(f"TrainConfig.ray_address (--ray-address) {address!r}: cannot connect to the Ray cluster "
                         f"there ({type(exc).__name__}: {str(exc)[:300]})") from None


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
        self._batch_size: int | None = None  # the batch size of the last dispatch (a replacement collects the same)
        self._agent_ref = ray.put(agent)
        self.actors = [self._start(i) for i in range(self.workers)]

    def _start(self, index: int) -> Any:
        return _Actor.remote(self.cfg.to_dict(), self._agent_ref, index, self.workers)

    def dispatch(self, point: sd.Point | Sequence[sd.Point], seed: int, batch_size: int | None = None,
                 ) -> tuple[Any, dict[str, object] | list[dict[str, object]], list[Any]]:
        """Put the weights in the object store once and start every actor's share; returns what :meth:`gather`
        needs."""
        weights = ray.put(self.agent.state_dict())
        where = points_message(point)
        self._batch_size = batch_size
        return weights, where, [a.collect.remote(weights, where, seed, batch_size) for a in self.actors]

    def gather(self, weights: Any, point: dict[str, object] | list[dict[str, object]], seed: int, refs: list[Any],
               ) -> RolloutBatch:
        """The shares in worker order; a dead actor, or one that sends no share within ``worker_timeout`` seconds
        (then killed), is replaced and its share collected again (at most :attr:`MAX_REPLACEMENTS` times per worker
        and batch, then the error is raised)."""
        self.replaced = []
        parts = []
        timeout = self.cfg.worker_timeout
        for i, ref in enumerate(refs):
            while True:
                try:
                    parts.append(ray.get(ref, timeout=timeout))
                    break
                except (RayActorError, OutOfMemoryError, GetTimeoutError) as exc:  # died, or hung
                    if isinstance(exc, GetTimeoutError):
                        ray.kill(self.actors[i])
                        what = f"sent no share within {timeout:g} s (TrainConfig.worker_timeout); killed it"
                    else:
                        what = f"died ({type(exc).__name__})"
                    if self.replaced.count(i) == self.MAX_REPLACEMENTS:
                        raise RuntimeError(f"rollout worker {i} was lost {self.MAX_REPLACEMENTS + 1} times in one "
                                           f"batch (last: it {what}); giving up") from exc
                    log.warning("rollout worker %d %s; replaced it and resampled its share", i, what)
                    self.replaced.append(i)
                    self.actors[i] = self._start(i)
                    ready = self.actors[i].__ray_ready__.remote()  # started (and the lost one's CPU freed) first,
                    ref = self.actors[i].collect.remote(weights, point, seed,  # so the timeout is the share's alone
                                                        self._batch_size)
                    try:
                        ray.get(ready, timeout=timeout)
                    except (RayActorError, OutOfMemoryError, GetTimeoutError):
                        pass  # the share's ray.get raises it again, counted as another loss
        return RolloutBatch.cat(parts)

    def collect(self, point: sd.Point | Sequence[sd.Point], seed: int, batch_size: int | None = None,
                ) -> RolloutBatch:
        """The iteration's batch (:meth:`dispatch` then :meth:`gather`); ``batch_size`` defaults to
        ``cfg.batch_size``."""
        weights, where, refs = self.dispatch(point, seed, batch_size)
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
