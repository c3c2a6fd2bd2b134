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

**Worker failure** (local processes, as Ray actors, :mod:`sard.ray_backend`). Every request to a worker process
carries a request id and every reply names the request it answers, so a reply left over from an earlier request (of a
worker whose answer was never read) is dropped, never taken for another. A worker that dies (``kill -9``, a crash,
the kernel's OOM killer: its pipe reports ``EOFError`` or ``ConnectionResetError``) or sends no reply within
:attr:`~sard.config.TrainConfig.worker_timeout` seconds (hung or stopped: it is then killed) is replaced by a new
process with the same index, which collects the lost share again with the same weights and seed; the batch is the one
the lost worker would have returned. The run goes on; the replacement is logged (logger ``sard.workers``, warning)
and listed in the iteration's ``workers_replaced`` metric. A worker lost :attr:`ProcessSampler.MAX_REPLACEMENTS` + 1
times in one batch is an error (a failure that persists is raised, not retried forever). An error raised *inside* a
worker (a bug, a bad configuration) is raised in the learner, naming the worker. :meth:`ProcessSampler.close` hands
back to the pool only the workers that acknowledged it; a dead or silent one is killed.
"""

from __future__ import annotations

import atexit
import logging
import multiprocessing
import os
import pickle
import threading
from collections.abc import Sequence
from multiprocessing.connection import Connection
from typing import Any, Protocol

import torch

import symdesign as sd
from symdesign.validation import check_int

from .config import TrainConfig
from .policies import Agent
from .sampler import RolloutBatch, RolloutWorker, points_message

__all__ = ["BatchSampler", "LocalSampler", "ProcessSampler", "learner_threads", "make_sampler"]

log = logging.getLogger(__name__)

#: The longest wait, in seconds, for a worker to acknowledge ``close`` (closing environments is quick), whatever
#: :attr:`~sard.config.TrainConfig.worker_timeout` is.
_CLOSE_TIMEOUT = 30.0


def learner_threads(cfg: TrainConfig) -> int:
    """The learner's torch threads for the update: ``cfg.threads``, or where it is 0 one per core this process may
    run on (``os.sched_getaffinity``: a ``taskset`` or a container's CPU set counts, not the machine's total).

    Sampling and the update take turns: while the workers sample (one torch thread each) the learner waits, and
    during the update the workers wait, so the update's threads and the workers' each have the cores to
    themselves. Waiting OpenMP threads sleep rather than spin: ``sard`` sets ``OMP_WAIT_POLICY=PASSIVE`` when it is
    imported before torch (``python -m sard.train`` and the other commands; a caller's own ``OMP_WAIT_POLICY``
    wins, and worker processes inherit it). A spinning wait made a two-thread update on a loaded 2-core machine
    cost four times the CPU time of one thread (issue 31).

    >>> learner_threads(TrainConfig(threads=3)), learner_threads(TrainConfig(threads=0)) == len(os.sched_getaffinity(0))
    (3, True)
    """
    return cfg.threads or len(os.sched_getaffinity(0)) or 1


class BatchSampler(Protocol):
    """What the training loop needs of a sampler backend."""

    replaced: list[int]

    def collect(self, point: sd.Point | Sequence[sd.Point], seed: int, batch_size: int | None = None,
                ) -> RolloutBatch: ...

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

    def collect(self, point: sd.Point | Sequence[sd.Point], seed: int, batch_size: int | None = None,
                ) -> RolloutBatch:
        """The iteration's batch (module docstring; ``point`` one point or one per environment), sampled with one
        torch thread as every worker's is (:meth:`~sard.sampler.RolloutWorker.collect`; the learner's threads are for
        the update, and on small per-tick batches more threads only contend); ``batch_size`` defaults to
        ``cfg.batch_size``."""
        return self.worker.collect(None, points_message(point), seed, batch_size)

    def close(self) -> None:
        """Close the environments."""
        self.worker.close()


def _serve(conn: Connection) -> None:
    """A worker process's loop. A request is ``(request id, body)``, ``body`` the pickled message:
    ``("init", cfg, agent, index, workers)``, ``("collect", weights, point, seed, batch_size)``, ``("close",)`` or
    ``("exit",)``; the reply is ``(request id, "ok", result)`` or ``(request id, "error", text)``. Ends when the
    learner's end of the pipe closes."""
    torch.set_num_threads(1)
    worker: RolloutWorker | None = None
    while True:
        try:
            request_id, body = pickle.loads(conn.recv_bytes())
        except (EOFError, OSError):  # the learner is gone
            return
        try:
            message = pickle.loads(body)
            if message[0] == "init":
                cfg, agent, index, workers = message[1:]
                worker = RolloutWorker(TrainConfig.from_dict(cfg), agent, index, workers)
                result: Any = None
            elif message[0] == "collect":
                if worker is None:
                    raise RuntimeError("collect before init")
                result = worker.collect(*message[1:])
            else:
                if worker is not None:
                    worker.close()
                    worker = None
                result = None
            reply = pickle.dumps((request_id, "ok", result))
        except Exception as exc:  # reported to the learner, which raises it
            reply = pickle.dumps((request_id, "error", f"{type(exc).__name__}: {exc}"))
        conn.send_bytes(reply)
        if body == _EXIT:
            return


_EXIT = pickle.dumps(("exit",))
_CLOSE = pickle.dumps(("close",))


class _Lost(Exception):
    """A worker process that died or did not answer in time (the text says which); it is replaced."""


class _Process:
    """One worker process and the learner's end of its pipe. Every transfer runs under a deadline: a worker that
    has not taken a request or sent its reply when it expires is killed, which ends the blocked transfer."""

    def __init__(self) -> None:
        ctx = multiprocessing.get_context("spawn")  # torch and MuJoCo are not fork-safe once initialised
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_serve, args=(child,), daemon=True, name="sard-rollout-worker")
        self.process.start()
        child.close()
        self.last_id = 0

    def _guarded(self, timeout: float, what: str, transfer: Any) -> Any:
        """``transfer()`` with the process killed if it is still blocked after ``timeout`` seconds; a broken pipe
        or a kill is :class:`_Lost`."""
        expired = threading.Event()

        def expire() -> None:
            expired.set()
            self.process.kill()

        timer = threading.Timer(timeout, expire)
        timer.daemon = True
        timer.start()
        try:
            return transfer()
        except (EOFError, OSError) as exc:  # ConnectionResetError and BrokenPipeError are OSErrors
            if expired.is_set():
                raise _Lost(f"{what} within {timeout:g} s (TrainConfig.worker_timeout): hung or stopped, so it was "
                            f"killed") from None
            self.process.join(timeout=1.0)
            raise _Lost(f"died ({type(exc).__name__}, exit code {self.process.exitcode})") from None
        finally:
            timer.cancel()

    def send(self, body: bytes, timeout: float) -> int:
        """Send the pickled message ``body`` as a new request; its request id."""
        self.last_id += 1
        payload = pickle.dumps((self.last_id, body))
        self._guarded(timeout, "took no request", lambda: self.conn.send_bytes(payload))
        return self.last_id

    def receive(self, request_id: int, timeout: float, index: int) -> Any:
        """The result of request ``request_id``; replies to earlier requests are dropped."""
        def read() -> Any:
            while True:
                reply_id, status, result = pickle.loads(self.conn.recv_bytes())
                if reply_id == request_id:
                    return status, result
                if reply_id > request_id:  # the worker answers in order: a later reply means a broken protocol
                    raise _Lost(f"answered request {reply_id} while request {request_id} was awaited")
                # a reply to an earlier request nobody read (a stale batch): never taken for this one

        status, result = self._guarded(timeout, "sent no reply", read)
        if status != "ok":
            raise RuntimeError(f"rollout worker {index} (process {self.process.pid}) failed: {result}")
        return result

    def kill(self) -> None:
        """End the process (a stopped one too) and close the pipe."""
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5.0)
        self.conn.close()


_IDLE: list[_Process] = []  # started worker processes not held by a sampler, reused by the next


def _acquire(n: int) -> list[_Process]:
    alive = [p for p in _IDLE if p.process.is_alive()]
    for p in _IDLE:
        if p not in alive:
            p.kill()
    _IDLE.clear()
    held, rest = alive[:n], alive[n:]
    _IDLE.extend(rest)
    return held + [_Process() for _ in range(n - len(held))]


@atexit.register
def _shutdown() -> None:
    for p in _IDLE:
        try:
            p.receive(p.send(_EXIT, 5.0), 5.0, -1)
        except (_Lost, RuntimeError):
            pass
        p.kill()
    _IDLE.clear()


class ProcessSampler:
    """``workers`` local worker processes, each a :class:`RolloutWorker` with its own agent copy; a worker that dies
    or hangs is replaced and its share collected again (module docstring, "Worker failure").

    Attributes
    ----------
    processes : list
        The worker processes, by worker index (``processes[i].process`` is its ``multiprocessing.Process``).
    timeout : float
        :attr:`~sard.config.TrainConfig.worker_timeout`: the seconds a worker may take to answer a request.
    replaced : list of int
        The workers replaced during the last :meth:`collect` (or :meth:`gather`).

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=40, minibatch_size=40, max_episode_steps=10)
    >>> s = ProcessSampler(cfg, make_agent(cfg), workers=2)
    >>> batch = s.collect(sd.Dihedral(4).trivial, seed=0); s.close()
    >>> len(batch) >= 40, len(batch.episodes) >= 2, s.replaced
    (True, True, [])
    """

    #: Losses of one worker within one batch before the batch gives up (a failure that persists, e.g. a machine out
    #: of memory, is raised rather than retried forever).
    MAX_REPLACEMENTS = 3

    def __init__(self, cfg: TrainConfig, agent: Agent, workers: int) -> None:
        self.workers = check_int(workers, "workers", low=1, high=cfg.num_envs)
        self.cfg, self.agent, self.timeout = cfg, agent, cfg.worker_timeout
        self.replaced: list[int] = []
        self.processes = _acquire(self.workers)
        self._init = [pickle.dumps(("init", cfg.to_dict(), agent, i, self.workers)) for i in range(self.workers)]
        try:
            pending = [self._send(i, self._init[i]) for i in range(self.workers)]
            for i in range(self.workers):
                self._wait(i, None, pending[i])
        except BaseException:
            self._kill_all()
            raise
        self.replaced = []

    def _send(self, i: int, body: bytes) -> int | _Lost:
        """Send ``body`` to worker ``i``: the request id, or the :class:`_Lost` that prevented it."""
        try:
            return self.processes[i].send(body, self.timeout)
        except _Lost as lost:
            return lost

    def _wait(self, i: int, body: bytes | None, pending: int | _Lost) -> Any:
        """Worker ``i``'s answer to its pending request (``body``; ``None``: its init); a lost worker is replaced (a
        new process, initialised) and the request sent again, at most :attr:`MAX_REPLACEMENTS` times."""
        while True:
            try:
                if isinstance(pending, _Lost):
                    raise pending
                return self.processes[i].receive(pending, self.timeout, i)
            except _Lost as lost:
                old = self.processes[i]
                if self.replaced.count(i) == self.MAX_REPLACEMENTS:
                    old.kill()
                    raise RuntimeError(f"rollout worker {i} was lost {self.MAX_REPLACEMENTS + 1} times in one batch "
                                       f"(last: process {old.process.pid} {lost}); giving up") from None
                log.warning("rollout worker %d (process %s) %s; replaced it and resampled its share", i,
                            old.process.pid, lost)
                self.replaced.append(i)
                old.kill()
                self.processes[i] = _Process()
                pending = self._send(i, self._init[i])
                if body is not None and not isinstance(pending, _Lost):
                    try:
                        self.processes[i].receive(pending, self.timeout, i)
                    except _Lost as again:
                        pending = again
                        continue
                    pending = self._send(i, body)

    def dispatch(self, point: sd.Point | Sequence[sd.Point], seed: int, batch_size: int | None = None,
                 ) -> tuple[bytes, list[int | _Lost]]:
        """Pickle the weights once and send every worker its request (``point`` one point or one per environment);
        returns what :meth:`gather` needs."""
        body = pickle.dumps(("collect", self.agent.state_dict(), points_message(point), seed, batch_size))
        return body, [self._send(i, body) for i in range(self.workers)]

    def gather(self, body: bytes, pending: list[int | _Lost]) -> RolloutBatch:
        """The shares in worker order; a lost worker is replaced and its share collected again (module docstring)."""
        self.replaced = []
        return RolloutBatch.cat([self._wait(i, body, p) for i, p in enumerate(pending)])

    def collect(self, point: sd.Point | Sequence[sd.Point], seed: int, batch_size: int | None = None,
                ) -> RolloutBatch:
        """The iteration's batch (:meth:`dispatch` then :meth:`gather`)."""
        return self.gather(*self.dispatch(point, seed, batch_size))

    def close(self) -> None:
        """Close the workers' environments and hand the processes that acknowledged it back for reuse; a worker that
        is dead, fails or does not answer within ``min(worker_timeout, 30 s)`` is killed instead."""
        timeout = min(self.timeout, _CLOSE_TIMEOUT)
        pending = [self._send(i, _CLOSE) if self.processes[i].process.is_alive() else None
                   for i in range(len(self.processes))]
        for i, (p, request) in enumerate(zip(self.processes, pending)):
            try:
                if not isinstance(request, int):
                    raise _Lost("is gone")
                p.receive(request, timeout, i)
            except (_Lost, RuntimeError):
                p.kill()
                continue
            _IDLE.append(p)
        self.processes = []

    def _kill_all(self) -> None:
        for p in self.processes:
            p.kill()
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
