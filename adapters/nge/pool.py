"""A process pool whose evaluations can be cancelled: a worker that times out or dies is replaced.

``concurrent.futures.ProcessPoolExecutor`` cannot stop a running call (a timed-out evaluation keeps its worker
busy) and breaks as a whole when one worker dies (every pending call fails, every later submit raises).
:class:`WorkerPool` runs each call in a worker process of its own choosing, one call per worker at a time:
``future.cancel()`` on a running call kills its worker, a worker that dies fails only the call it was running
(with :class:`WorkerDied`), and either way a fresh worker takes its place. Workers are daemonic, so a hung one
never keeps the interpreter alive.

Examples
--------
>>> with WorkerPool(2) as pool:
...     [f.result(timeout=60) for f in [pool.submit(pow, 2, k) for k in range(4)]]
[1, 2, 4, 8]
"""

from __future__ import annotations

import multiprocessing as mp
import threading
from collections import deque
from collections.abc import Callable
from concurrent.futures import Executor, Future
from concurrent.futures import wait as wait_futures
from multiprocessing.connection import Connection, wait
from typing import Any

from symdesign.validation import check_int

__all__ = ["WorkerDied", "WorkerPool"]


class WorkerDied(RuntimeError):
    """The worker process running a call died (killed, crashed or ``os._exit``) before returning."""


def _serve(conn: Connection) -> None:
    """A worker's loop: run each ``(fn, args, kwargs)`` received and send back ``(ok, value or exception)``."""
    while True:
        try:
            task = conn.recv()
        except EOFError:
            return
        fn, args, kwargs = task
        try:
            reply = (True, fn(*args, **kwargs))
        except BaseException as err:  # sent back to the caller, as a pool would
            reply = (False, err)
        try:
            conn.send(reply)
        except Exception as err:  # an unpicklable result
            conn.send((False, TypeError(f"the result could not be sent back: {err}")))


class _Worker:
    def __init__(self, ctx: Any) -> None:
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_serve, args=(child,), daemon=True)
        self.process.start()
        child.close()
        self.task: tuple[_PoolFuture, Callable[..., Any], tuple, dict] | None = None

    def stop(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5)
        self.conn.close()


class _PoolFuture(Future):
    """A future whose ``cancel()`` also stops a running call (by killing its worker)."""

    def __init__(self, pool: WorkerPool) -> None:
        super().__init__()
        self._pool = pool

    def cancel(self) -> bool:
        if super().cancel():
            return True
        return self._pool._kill(self)


class WorkerPool(Executor):
    """An executor of ``max_workers`` worker processes in which a call can be cancelled while it runs.

    Parameters
    ----------
    max_workers : int
        Worker processes (each runs one call at a time).
    mp_context : str, optional
        The ``multiprocessing`` start method (``"spawn"`` by default: safe with threads and torch).

    Attributes
    ----------
    replaced : int
        Workers replaced so far (killed on cancel or found dead); a cancel counts here by the time it returns.

    Examples
    --------
    >>> with WorkerPool(1) as pool:
    ...     pool.submit(divmod, 7, 2).result(timeout=60)
    (3, 1)
    """

    def __init__(self, max_workers: int, mp_context: str = "spawn") -> None:
        self.max_workers = check_int(max_workers, "max_workers", low=1)
        self._ctx = mp.get_context(mp_context)
        self._lock = threading.Lock()
        self._queue: deque[tuple[_PoolFuture, Callable[..., Any], tuple, dict]] = deque()
        self._workers = [_Worker(self._ctx) for _ in range(self.max_workers)]
        self._wake_r, self._wake_w = self._ctx.Pipe(duplex=False)
        self._closed = False
        self.replaced = 0
        self._thread = threading.Thread(target=self._manage, daemon=True, name="WorkerPool")
        self._thread.start()

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> Future:
        with self._lock:
            if self._closed:
                raise RuntimeError("cannot submit to a WorkerPool after it was shut down")
            future = _PoolFuture(self)
            self._queue.append((future, fn, args, kwargs))
        self._wake()
        return future

    def _wake(self) -> None:
        try:
            self._wake_w.send(None)
        except OSError:  # shut down meanwhile
            pass

    def _kill(self, future: _PoolFuture) -> bool:
        with self._lock:
            worker = next((w for w in self._workers if w.task is not None and w.task[0] is future), None)
            if worker is None:
                return False
            worker.process.kill()  # the manager sees it die, fails the call and replaces the worker
        wait_futures([future], timeout=30)  # done once it has, so that `replaced` counts it when cancel returns
        return True

    def _manage(self) -> None:
        while True:
            with self._lock:
                if self._closed:
                    return
                self._dispatch()
                busy = {w.conn: w for w in self._workers if w.task is not None}
                dead = {w.process.sentinel: w for w in busy.values()}
            ready = wait([self._wake_r, *busy, *dead])
            with self._lock:
                if self._closed:
                    return
                for r in ready:
                    if r is self._wake_r:
                        self._wake_r.recv()
                    elif r in busy and busy[r].task is not None:
                        self._receive(busy[r])
                for r in ready:
                    if r in dead and dead[r].task is not None and not dead[r].process.is_alive():
                        self._fail(dead[r])

    def _dispatch(self) -> None:
        for w in self._workers:
            while w.task is None and self._queue:
                task = self._queue.popleft()
                if not task[0].set_running_or_notify_cancel():
                    continue
                try:
                    w.conn.send(task[1:])
                except Exception as err:  # unpicklable call
                    task[0].set_exception(TypeError(f"the call could not be sent to a worker: {err}"))
                    continue
                w.task = task

    def _receive(self, w: _Worker) -> None:
        try:
            ok, value = w.conn.recv()
        except (EOFError, OSError):
            return  # the worker died: its sentinel is ready too
        future, w.task = w.task[0], None  # type: ignore[index]
        future.set_result(value) if ok else future.set_exception(value)

    def _fail(self, w: _Worker) -> None:
        future, w.task = w.task[0], None  # type: ignore[index]
        code = w.process.exitcode
        w.stop()
        self._workers[self._workers.index(w)] = _Worker(self._ctx)
        self.replaced += 1
        future.set_exception(WorkerDied(f"the worker process died (exit code {code}) while running the call"))

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        """Stop the workers (a running call is failed with :class:`WorkerDied`); pending calls are cancelled.

        Examples
        --------
        >>> pool = WorkerPool(1); pool.shutdown(); pool.replaced
        0
        """
        with self._lock:
            if self._closed:
                return
            self._closed = True
            pending = list(self._queue)
            self._queue.clear()
            running = [w.task[0] for w in self._workers if w.task is not None]
        self._wake()
        self._thread.join(timeout=10)
        for w in self._workers:
            w.stop()
        for future, *_ in pending:
            future.cancel()
        for future in running:
            if not future.done():
                future.set_exception(WorkerDied("the pool was shut down while the call ran"))
        self._wake_w.close()
        self._wake_r.close()
