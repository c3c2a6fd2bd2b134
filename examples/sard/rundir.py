"""The run directory of a training run: one writer, checked checkpoints, a metrics log read tolerantly.

**One writer.** :meth:`RunDir.open` takes the directory's lock file ``run.lock`` before anything is written into the
directory and holds it until :meth:`RunDir.close` (the end of the run): an exclusive ``flock`` on the file, which
records the holder's pid, host and start time. A second run on the same directory (a second ``--out``, a second
``--resume``, two grid workers) fails at once with :class:`RunLockedError` naming the holder.

**Stale locks.** The kernel drops an ``flock`` when its holder dies, so the lock file of a killed run (``kill -9``,
a crash, a lost machine) is free again: the next run on the same host takes it over with a :class:`RunDirWarning`
naming the dead holder. A free lock file that names *another* host is not taken over (whether that run is gone
cannot be checked from here, and some network file systems do not share ``flock`` between hosts): the error says
so; delete ``run.lock`` by hand once that run is known to be gone. A run that ends normally empties the file.

**Temporary files** are unique per writer (:mod:`symdesign.io` names them ``.<file>.<random>.tmp``); the holder of
the lock removes any left by a killed writer when it opens the directory and when it closes it.

**Checkpoints** (:func:`save_checkpoint`, :func:`load_checkpoint`): a magic line, a JSON header line with the
SHA-256 and size of the payload, the SHA-256 of the run's configuration and the run's id, then the payload
(``torch.save`` of the state, read back with ``weights_only=True``). Every load verifies the checksum, the size, the
configuration's hash, the run id and the format: a flipped bit anywhere in the file is a
:class:`CorruptCheckpointError` naming the file. A load reads only a regular file (a directory, a FIFO or a device
such as ``/dev/zero``, also behind a symlink, is refused without reading it) of at most
:data:`MAX_CHECKPOINT_BYTES`, and a header line of at most 4,096 bytes. Each save is atomic (written to a temporary
file, read back and verified, then renamed over ``checkpoint.pt``) and first renames the current ``checkpoint.pt``,
if it verifies, to ``checkpoint.prev`` (a directory in its place is moved aside, with a warning);
:meth:`RunDir.load_checkpoint` falls back to ``checkpoint.prev`` (one iteration older, with a warning) when
``checkpoint.pt`` is missing, corrupt or not a file.

**A checkpoint names its run.** A new run gets a random id (:meth:`RunDir.new_run`), recorded in ``run.json`` and in
the header and state of every checkpoint it writes. A checkpoint whose id is not the directory's (one copied from
another run) is a :class:`ForeignCheckpointError`, never resumed from, even as the fallback. A copy of a whole run
directory is the same run (its ``run.json`` travels with it). A run directory from before run ids (no ``run.json``)
adopts its checkpoint's id, or a new one.

**Metrics** (``metrics.jsonl``, one JSON object per iteration): :meth:`RunDir.append_metrics` appends a line with
one write, fsyncs it before the checkpoint of the same iteration is written, and truncates a partial line away if
the write fails. On resume :meth:`RunDir.truncate_metrics` reads the file tolerantly (:func:`read_metrics`): a torn
*last* line (a run killed mid-write) is dropped with a warning; any other unreadable line is a
:class:`CorruptMetricsError` naming the file and the line; the lines are then rewritten to hold exactly iterations
``1 .. k`` of the checkpoint's iteration ``k``.

**A full disk** (``ENOSPC`` / ``EDQUOT`` anywhere inside ``with RunDir.open(...)``) ends the run with a
:class:`DiskFullError` saying so: no temporary file is left behind, ``metrics.jsonl`` holds no partial line, and the
last checkpoint is intact, so the run resumes once there is space.

Examples
--------
>>> import tempfile
>>> folder = Path(tempfile.mkdtemp()) / "run"
>>> with RunDir.open(folder) as run:
...     run.reset_metrics()
...     run.append_metrics({"iteration": 1, "mean_return": 0.5})
...     run.save_checkpoint({"format": CHECKPOINT_FORMAT, "iteration": 1, "config": {"seed": 0}})
...     run.load_checkpoint()["iteration"]
1
>>> [r["iteration"] for r in read_metrics(folder / "metrics.jsonl")]
[1]
"""

from __future__ import annotations

import errno
import fcntl
import hashlib
import io
import json
import os
import re
import socket
import stat
import time
import uuid
import warnings
from pathlib import Path
from types import TracebackType
from typing import Any

from symdesign.io import write_bytes_atomic, write_text_atomic

__all__ = ["CHECKPOINT_FORMAT", "MAX_CHECKPOINT_BYTES", "MAX_METRICS_BYTES", "CorruptCheckpointError",
           "CorruptMetricsError", "DiskFullError", "ForeignCheckpointError", "RunDir", "RunDirWarning",
           "RunLockedError", "config_hash", "latest_checkpoint", "load_checkpoint", "read_bounded", "read_metrics",
           "run_id", "save_checkpoint"]

#: The ``format`` entry of a training checkpoint's state.
CHECKPOINT_FORMAT = "sard.train/1"
_MAGIC = b"SARD-CHECKPOINT 1\n"
_LOCK, _CHECKPOINT, _PREVIOUS, _METRICS, _RUN = "run.lock", "checkpoint.pt", "checkpoint.prev", "metrics.jsonl", \
    "run.json"
_FULL = (errno.ENOSPC, errno.EDQUOT)
#: The largest checkpoint file read (bytes); a paper-preset run's checkpoint is a few MB.
MAX_CHECKPOINT_BYTES = 1 << 31
#: The largest ``metrics.jsonl`` read (bytes); a 50M-step paper run writes about 1,000 lines of 2 kB.
MAX_METRICS_BYTES = 1 << 28
_MAX_HEADER = 4096
_RUN_ID = re.compile(r"[0-9a-f]{32}")


class RunLockedError(FileExistsError):
    """Another run holds the run directory (the message names its pid, host and start time)."""


class CorruptCheckpointError(ValueError):
    """A checkpoint file fails its checksum, size, configuration hash or format check (the message names it)."""


class CorruptMetricsError(ValueError):
    """``metrics.jsonl`` holds an unreadable line before its last one, or iterations that do not match the
    checkpoint (the message names the file and the line)."""


class ForeignCheckpointError(ValueError):
    """A checkpoint whose run id is not its run directory's: copied from another run (the message names both)."""


class DiskFullError(OSError):
    """The disk filled up during a run; the run directory is left resumable."""


class RunDirWarning(UserWarning):
    """Something in a run directory was repaired: a stale lock taken over, a torn metrics line dropped, a corrupt
    checkpoint replaced by the previous one."""


def config_hash(config: dict[str, Any]) -> str:
    """The SHA-256 of a configuration dict (its canonical JSON: sorted keys, no spaces).

    Examples
    --------
    >>> config_hash({"b": 1, "a": [2]}) == config_hash({"a": [2], "b": 1})
    True
    """
    text = json.dumps(config, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def read_bounded(path: str | os.PathLike, limit: int, what: str = "file") -> bytes:
    """The bytes of the regular file at ``path`` (a symlink is followed), of at most ``limit`` bytes, read without
    blocking on or draining anything that is not a regular file.

    Raises
    ------
    FileNotFoundError
        If nothing is at ``path``.
    ValueError
        Naming ``what`` and the file, if it is a directory, a FIFO, a device or a socket, or holds more than
        ``limit`` bytes.
    OSError
        If it cannot be opened or read otherwise (e.g. a ``PermissionError``).

    Examples
    --------
    >>> read_bounded("/dev/zero", 100, "design file")
    Traceback (most recent call last):
    ...
    ValueError: design file '/dev/zero' is not a regular file but a character device
    """
    name = os.fspath(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)  # O_NONBLOCK: a FIFO does not block the open
    except OSError as exc:
        if exc.errno == errno.ENXIO:  # a socket
            raise ValueError(f"{what} {name!r} is not a regular file but a socket") from None
        raise
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            kind = next((k for test, k in _KINDS if test(mode)), "not a file")
            raise ValueError(f"{what} {name!r} is not a regular file but {kind}")
        chunks, size = [], 0
        while chunk := os.read(fd, min(1 << 24, limit + 1 - size)):
            chunks.append(chunk)
            size += len(chunk)
            if size > limit:
                raise ValueError(f"{what} {name!r} is larger than {limit} bytes")
        return b"".join(chunks)
    finally:
        os.close(fd)


def save_checkpoint(path: str | os.PathLike, state: dict[str, Any]) -> None:
    """Write ``state`` (a dict; its ``"config"`` dict, if any, is hashed into the header, its ``"run_id"``, if any,
    copied there) to ``path`` atomically, with a checksum, and verify the written file before it replaces ``path`` (a
    failed or corrupt write never replaces a good checkpoint). A current ``path`` that verifies becomes
    ``checkpoint.prev`` beside it; a directory at ``path`` is moved aside to ``checkpoint.pt.moved-<ns>`` with a
    :class:`RunDirWarning`.

    Examples
    --------
    >>> import tempfile; path = Path(tempfile.mkdtemp()) / "checkpoint.pt"
    >>> save_checkpoint(path, {"format": CHECKPOINT_FORMAT, "iteration": 3}); load_checkpoint(path)["iteration"]
    3
    """
    import torch

    if not isinstance(state, dict):
        raise TypeError(f"state must be a dict, got {type(state).__name__}")
    buffer = io.BytesIO()
    torch.save(state, buffer)
    payload = buffer.getvalue()
    config = state.get("config")
    header = {"sha256": hashlib.sha256(payload).hexdigest(), "bytes": len(payload),
              "config_sha256": config_hash(config) if isinstance(config, dict) else None,
              "run_id": state.get("run_id")}
    path = Path(path)

    def verify_then_keep_previous(tmp: Path) -> None:
        load_checkpoint(tmp)
        _keep_previous(path)

    write_bytes_atomic(path, _MAGIC + json.dumps(header).encode() + b"\n" + payload, check=verify_then_keep_previous)


def _keep_previous(path: Path) -> None:
    """Rename ``path`` to ``checkpoint.prev`` beside it if it is a good checkpoint (a bad one is left to be
    replaced, so the previous good one stays; a directory, which no file can replace, is moved aside)."""
    if path.is_dir() and not path.is_symlink():
        aside = path.with_name(f"{path.name}.moved-{time.time_ns()}")
        os.replace(path, aside)
        warnings.warn(f"{os.fspath(path)!r} was a directory, not a checkpoint; moved it to {os.fspath(aside)!r}",
                      RunDirWarning, stacklevel=4)
        return
    try:
        load_checkpoint(path)
    except (FileNotFoundError, CorruptCheckpointError):
        return
    os.replace(path, path.with_name(_PREVIOUS))


def load_checkpoint(path: str | os.PathLike) -> dict[str, Any]:
    """Read and verify a checkpoint written by :func:`save_checkpoint`.

    Raises
    ------
    FileNotFoundError
        If there is no file at ``path``.
    CorruptCheckpointError
        (a ``ValueError``) naming the file, if its checksum, size, configuration hash, run id or format is wrong, or
        it is not a regular file (a directory, a FIFO, a device), is larger than :data:`MAX_CHECKPOINT_BYTES` or
        cannot be read.

    Examples
    --------
    >>> import tempfile; path = Path(tempfile.mkdtemp()) / "checkpoint.pt"
    >>> _ = path.write_bytes(b"not a checkpoint")
    >>> load_checkpoint(path)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    sard.rundir.CorruptCheckpointError: checkpoint '...checkpoint.pt' is corrupt or not a checkpoint: ...
    """
    import torch

    name = os.fspath(path)

    def corrupt(why: str) -> CorruptCheckpointError:
        return CorruptCheckpointError(f"checkpoint {name!r} is corrupt or not a checkpoint: {why}")

    try:
        data = read_bounded(path, MAX_CHECKPOINT_BYTES, "checkpoint")
    except FileNotFoundError:
        raise FileNotFoundError(f"no checkpoint at {name!r}: nothing to resume") from None
    except ValueError as exc:
        raise corrupt(str(exc)) from None
    except OSError as exc:
        raise corrupt(f"it cannot be read ({type(exc).__name__}: {exc.strerror or exc})") from None

    if not data.startswith(_MAGIC):
        raise corrupt(f"it does not start with {_MAGIC.decode().strip()!r} (a torn file, or one written by an "
                      f"older version without a checksum)")
    line, _, payload = data[len(_MAGIC):].partition(b"\n")
    if len(line) > _MAX_HEADER:
        raise corrupt(f"its header line is longer than {_MAX_HEADER} bytes")
    try:
        header = json.loads(line)
        digest, size, config_digest = header["sha256"], header["bytes"], header["config_sha256"]
        run_id = header.get("run_id")
    except (ValueError, TypeError, KeyError, AttributeError, RecursionError):
        raise corrupt("its header line is unreadable") from None
    if size != len(payload) or digest != hashlib.sha256(payload).hexdigest():
        raise corrupt(f"its checksum does not match its content ({len(payload)} bytes, {size} recorded): a flipped "
                      f"bit or a torn write")
    try:
        state = torch.load(io.BytesIO(payload), weights_only=True)
    except Exception as exc:  # whatever the unpickler raises for a payload it refuses
        raise corrupt(f"its payload does not load ({type(exc).__name__}: {str(exc)[:200]})") from None
    if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
        raise CorruptCheckpointError(f"checkpoint {name!r} is not a {CHECKPOINT_FORMAT} checkpoint")
    config = state.get("config")
    if config_digest != (config_hash(config) if isinstance(config, dict) else None):
        raise corrupt("its configuration does not match the configuration hash in its header")
    if run_id != state.get("run_id"):
        raise corrupt("its run id does not match the run id in its header")
    return state


def run_id(folder: str | os.PathLike) -> str | None:
    """The run id recorded in a run directory's ``run.json`` (:meth:`RunDir.new_run`), ``None`` if it has none (a
    run from before run ids).

    Raises
    ------
    ValueError
        Naming the file, if ``run.json`` is not a small regular file holding ``{"run_id": <32 hex digits>}``.

    Examples
    --------
    >>> import tempfile; run_id(tempfile.mkdtemp()) is None
    True
    """
    path = Path(folder) / _RUN
    try:
        data = read_bounded(path, 4096, "run file")
    except FileNotFoundError:
        return None
    except OSError as exc:
        raise ValueError(f"run file {os.fspath(path)!r} cannot be read ({type(exc).__name__}: {exc.strerror})") \
            from None
    try:
        value = json.loads(data)["run_id"]
    except (ValueError, TypeError, KeyError, RecursionError):
        value = None
    if not isinstance(value, str) or not _RUN_ID.fullmatch(value):
        raise ValueError(f"run file {os.fspath(path)!r} is not a run record (a JSON object with a 'run_id' of 32 hex "
                         f"digits)")
    return value


def _check_run(folder: Path, own: str | None, state: dict[str, Any], name: str) -> None:
    """Refuse a checkpoint of another run than the directory's (``own``: its ``run.json`` id, ``None``: no record)."""
    theirs = state.get("run_id")
    if own is not None and theirs != own:
        raise ForeignCheckpointError(
            f"checkpoint {os.fspath(folder / name)!r} belongs to {'run ' + repr(theirs) if theirs else 'no run'}, not "
            f"to the run of {os.fspath(folder)!r} (run {own!r}, {_RUN}): it was copied from another run; it is not "
            f"resumed from. Restore this run's own checkpoint, or start a new run in another directory")


def latest_checkpoint(folder: str | os.PathLike) -> tuple[dict[str, Any], Exception | None]:
    """The newest good checkpoint of a run directory and why ``checkpoint.pt`` was passed over (``None`` if it was
    not): ``checkpoint.prev`` when ``checkpoint.pt`` is missing, corrupt or not a file and ``checkpoint.prev``
    verifies. Either must belong to the directory's run (:func:`run_id`).

    Raises
    ------
    FileNotFoundError, CorruptCheckpointError
        The error of ``checkpoint.pt`` if there is no ``checkpoint.prev``; a :class:`CorruptCheckpointError`
        naming both files if neither verifies.
    ForeignCheckpointError
        If the checkpoint to resume from names another run than the directory's ``run.json``.

    Examples
    --------
    >>> import tempfile; folder = Path(tempfile.mkdtemp())
    >>> save_checkpoint(folder / "checkpoint.pt", {"format": CHECKPOINT_FORMAT, "iteration": 1})
    >>> save_checkpoint(folder / "checkpoint.pt", {"format": CHECKPOINT_FORMAT, "iteration": 2})
    >>> _ = (folder / "checkpoint.pt").write_bytes(b"torn")
    >>> state, problem = latest_checkpoint(folder); state["iteration"], type(problem).__name__
    (1, 'CorruptCheckpointError')
    """
    folder = Path(folder)
    own = run_id(folder)
    try:
        state, problem, name = load_checkpoint(folder / _CHECKPOINT), None, _CHECKPOINT
    except (FileNotFoundError, CorruptCheckpointError) as exc:
        if not (folder / _PREVIOUS).exists():
            raise
        try:
            state, problem, name = load_checkpoint(folder / _PREVIOUS), exc, _PREVIOUS
        except CorruptCheckpointError as second:
            raise CorruptCheckpointError(f"{exc}; and {second}") from None
    _check_run(folder, own, state, name)
    return state, problem


def read_metrics(path: str | os.PathLike) -> list[dict[str, Any]]:
    """The records of a ``metrics.jsonl`` (blank lines skipped), read tolerantly: a torn last line is dropped with a
    :class:`RunDirWarning`; an unreadable line before it, or a line that is not a JSON object with an int
    ``iteration``, is a :class:`CorruptMetricsError` naming the file and the line, and so is a file that is not a
    regular file or holds more than :data:`MAX_METRICS_BYTES`.

    Examples
    --------
    >>> import tempfile; path = Path(tempfile.mkdtemp()) / "metrics.jsonl"
    >>> _ = path.write_text('{"iteration": 1}\\n{"iteration": 2}\\n{"itera')
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     [r["iteration"] for r in read_metrics(path)]
    [1, 2]
    >>> str(caught[0].message).endswith("metrics.jsonl' line 3 is torn (a run stopped while writing it); dropped")
    True
    """
    return [record for _, _, record in _metric_lines(Path(path))]


def _metric_lines(path: Path) -> list[tuple[int, str, dict[str, Any]]]:
    """``(line number, text, record)`` of every non-blank line of ``path`` (see :func:`read_metrics`)."""
    try:
        lines = read_bounded(path, MAX_METRICS_BYTES, "metrics file").decode("utf-8", errors="replace").split("\n")
    except FileNotFoundError:
        return []
    except ValueError as exc:  # a directory, a FIFO, a device, too large
        raise CorruptMetricsError(str(exc)) from None
    numbered = [(k, text) for k, text in enumerate(lines, 1) if text.strip()]
    out = []
    for k, text in numbered:
        try:
            record = json.loads(text)
        except ValueError:
            if k == numbered[-1][0]:
                warnings.warn(f"{os.fspath(path)!r} line {k} is torn (a run stopped while writing it); dropped",
                              RunDirWarning, stacklevel=3)
                break
            raise CorruptMetricsError(f"{os.fspath(path)!r} line {k} is not valid JSON: {text[:80]!r}") from None
        iteration = record.get("iteration") if isinstance(record, dict) else None
        if isinstance(iteration, bool) or not isinstance(iteration, int):
            raise CorruptMetricsError(f"{os.fspath(path)!r} line {k} is not a metrics record (a JSON object with an "
                                      f"int 'iteration'): {text[:80]!r}")
        out.append((k, text, record))
    return out


def _holder_text(holder: dict[str, Any]) -> str:
    since = holder.get("since")
    when = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(since)) if isinstance(since, (int, float)) else "?"
    return f"pid {holder.get('pid')} on host {holder.get('host')!r} (since {when})"


def _read_holder(fd: int) -> dict[str, Any] | None:
    """The holder recorded in an open lock file, ``None`` if it is empty (or unreadable: a torn record)."""
    os.lseek(fd, 0, os.SEEK_SET)
    text = os.read(fd, 4096).decode("utf-8", errors="replace").strip()
    if not text:
        return None
    try:
        holder = json.loads(text)
    except ValueError:
        return {"pid": None, "host": None, "since": None}
    return holder if isinstance(holder, dict) else {"pid": None, "host": None, "since": None}


def _pid_alive(pid: object) -> bool:
    if isinstance(pid, bool) or not isinstance(pid, int) or pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class RunDir:
    """A run directory held by this process (the lock taken); build it with :meth:`open`.

    Attributes
    ----------
    path : Path
        The directory.
    iteration : int or None
        The iteration of the last checkpoint saved or loaded through this object.
    run_id : str or None
        The run's id (module docstring), once :meth:`new_run`, :meth:`load_checkpoint` or :meth:`save_checkpoint`
        has set it.
    """

    def __init__(self, path: Path, fd: int) -> None:
        self.path = path
        self._fd: int | None = fd
        self.iteration: int | None = None
        self.run_id: str | None = None

    @classmethod
    def open(cls, path: str | os.PathLike, *, create: bool = True) -> RunDir:
        """Take the lock of the run directory ``path`` (created if ``create``) and remove stale temporary files.

        Raises
        ------
        RunLockedError
            (a ``FileExistsError``) if another run holds it, naming the holder.
        FileNotFoundError
            If ``path`` does not exist and ``create`` is false.

        Examples
        --------
        >>> import tempfile; folder = Path(tempfile.mkdtemp())
        >>> first = RunDir.open(folder)
        >>> RunDir.open(folder)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        sard.rundir.RunLockedError: run directory '...' is in use by pid ... on host ... (since ...): ...
        >>> first.close(); RunDir.open(folder).close()
        """
        path = Path(path)
        lock = path / _LOCK
        created = False
        try:
            if create:
                path.mkdir(parents=True, exist_ok=True)
            elif not path.is_dir():
                raise FileNotFoundError(f"no checkpoint at {os.fspath(path / _CHECKPOINT)!r} (no such run directory): "
                                        f"nothing to resume")
            try:
                fd = os.open(lock, os.O_RDWR | os.O_CREAT | os.O_EXCL, 0o644)
                created = True
            except FileExistsError:
                fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                _take_lock(fd, path)
            except BaseException as exc:
                if created and isinstance(exc, OSError) and exc.errno in _FULL:  # held by us: no empty run.lock stays
                    lock.unlink(missing_ok=True)
                os.close(fd)
                raise
        except OSError as exc:
            if exc.errno not in _FULL:
                raise
            raise DiskFullError(exc.errno, f"no space left on the device of run directory {os.fspath(path)!r} "
                                f"(taking its lock {os.fspath(lock)!r}); nothing was written: free some space, then "
                                f"start the run again") from exc
        run = cls(path, fd)
        run._remove_temporaries()
        return run

    def close(self) -> None:
        """Remove temporary files, empty the lock file and release the lock (idempotent)."""
        if self._fd is None:
            return
        fd, self._fd = self._fd, None
        try:
            self._remove_temporaries()
            os.ftruncate(fd, 0)
        finally:
            os.close(fd)

    def __enter__(self) -> RunDir:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        self.close()
        if isinstance(exc, OSError) and not isinstance(exc, DiskFullError) and exc.errno in _FULL:
            where = f" (writing {os.fspath(exc.filename)!r})" if exc.filename else ""
            state = (f"its checkpoint of iteration {self.iteration} is intact: free some space, then resume the run "
                     f"(--resume)") if self.iteration is not None else \
                "no checkpoint was written yet: free some space, then start the run again"
            raise DiskFullError(exc.errno, f"no space left on the device of run directory {os.fspath(self.path)!r}"
                                f"{where}; the run stopped and {state}") from exc

    def _remove_temporaries(self) -> None:
        for tmp in self.path.glob(".*.tmp"):
            tmp.unlink(missing_ok=True)

    @property
    def checkpoint_path(self) -> Path:
        """``checkpoint.pt`` of the run directory."""
        return self.path / _CHECKPOINT

    def has_checkpoint(self) -> bool:
        """Whether the directory holds a run (``checkpoint.pt`` or ``checkpoint.prev``)."""
        return self.checkpoint_path.exists() or (self.path / _PREVIOUS).exists()

    def new_run(self) -> str:
        """Give the directory a new run: a fresh random id, written to ``run.json`` (replacing any earlier one, e.g.
        of a start that wrote no checkpoint); returns it."""
        self._record_run(uuid.uuid4().hex)
        return self.run_id

    def _record_run(self, value: str) -> None:
        write_text_atomic(self.path / _RUN, json.dumps({"run_id": value}) + "\n")
        self.run_id = value

    def save_checkpoint(self, state: dict[str, Any]) -> None:
        """:func:`save_checkpoint` to ``checkpoint.pt`` (the previous one kept as ``checkpoint.prev``), the state
        stamped with the run's id (``run.json``'s; a directory without one gets a new one)."""
        if self.run_id is None:
            known = run_id(self.path)
            self._record_run(known or uuid.uuid4().hex)
        save_checkpoint(self.checkpoint_path, {**state, "run_id": self.run_id})
        self.iteration = state.get("iteration")

    def load_checkpoint(self) -> dict[str, Any]:
        """The run's checkpoint (:func:`latest_checkpoint`: of this run only); a :class:`RunDirWarning` when it is
        ``checkpoint.prev``. A directory without ``run.json`` (from before run ids) records the checkpoint's id,
        or a new one."""
        state, problem = latest_checkpoint(self.path)
        if problem is not None:
            warnings.warn(f"{problem}; resuming from the previous checkpoint {os.fspath(self.path / _PREVIOUS)!r} "
                          f"(iteration {state.get('iteration')})", RunDirWarning, stacklevel=2)
        self.iteration = state.get("iteration")
        own = run_id(self.path)
        if own is None:
            theirs = state.get("run_id")
            self._record_run(theirs if isinstance(theirs, str) and _RUN_ID.fullmatch(theirs) else uuid.uuid4().hex)
        else:
            self.run_id = own
        return state

    def reset_metrics(self) -> None:
        """Start ``metrics.jsonl`` empty (a new run)."""
        write_text_atomic(self.path / _METRICS, "")

    def append_metrics(self, record: dict[str, Any]) -> None:
        """Append ``record`` as one line of ``metrics.jsonl`` and fsync it; a failed write leaves no partial line."""
        data = (json.dumps(record) + "\n").encode()
        fd = os.open(self.path / _METRICS, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            size = os.fstat(fd).st_size
            try:
                view = memoryview(data)
                while view:
                    view = view[os.write(fd, view):]
                os.fsync(fd)
            except BaseException:
                os.ftruncate(fd, size)
                raise
        finally:
            os.close(fd)

    def truncate_metrics(self, iteration: int) -> list[dict[str, Any]]:
        """Rewrite ``metrics.jsonl`` to hold exactly iterations ``1 .. iteration`` (those of the checkpoint), dropping
        later ones (a run stopped between the two writes) and a torn last line; returns the kept records.

        Raises
        ------
        CorruptMetricsError
            Naming the file and the line, if a line before the last is unreadable or the iterations up to
            ``iteration`` are not ``1, 2, ...`` in order (missing, repeated or mixed from two runs).
        """
        path = self.path / _METRICS
        kept = [(k, text, r) for k, text, r in _metric_lines(path) if r["iteration"] <= iteration]
        for expected, (k, _, record) in enumerate(kept, 1):
            if record["iteration"] != expected:
                raise CorruptMetricsError(f"{os.fspath(path)!r} line {k} holds iteration {record['iteration']}, "
                                          f"expected {expected}: the file does not match the checkpoint")
        if len(kept) != iteration:
            raise CorruptMetricsError(f"{os.fspath(path)!r} holds {len(kept)} iterations but the checkpoint is at "
                                      f"iteration {iteration}")
        write_text_atomic(path, "".join(text + "\n" for _, text, _ in kept))
        return [r for _, _, r in kept]


def _take_lock(fd: int, path: Path) -> None:
    """``flock`` the open lock file ``fd`` of run directory ``path`` and record this process in it."""
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = _read_holder(fd) or {}
        raise RunLockedError(f"run directory {os.fspath(path)!r} is in use by {_holder_text(holder)}: wait for that "
                             f"run to end, or choose another --out") from None
    host = socket.gethostname()
    holder = _read_holder(fd)
    if holder is not None:
        if holder.get("host") not in (host, None):
            fcntl.flock(fd, fcntl.LOCK_UN)
            raise RunLockedError(f"run directory {os.fspath(path)!r} is marked in use by {_holder_text(holder)}, "
                                 f"another host, which this host cannot check; if that run is gone, delete "
                                 f"{os.fspath(path / _LOCK)!r}")
        alive = "no longer running" if not _pid_alive(holder.get("pid")) else "not holding the lock"
        warnings.warn(f"run directory {os.fspath(path)!r}: taking over the stale lock of {_holder_text(holder)} "
                      f"({alive})", RunDirWarning, stacklevel=3)
    record = json.dumps({"pid": os.getpid(), "host": host, "since": time.time()}).encode()
    os.ftruncate(fd, 0)
    written = 0
    while written < len(record):  # a short write (a filling disk) is continued, and then raises ENOSPC
        n = os.pwrite(fd, record[written:], written)
        if n <= 0:
            raise OSError(errno.ENOSPC, "No space left on device (the lock record could not be written)")
        written += n
    os.fsync(fd)
