"""Atomic file writes: one implementation for the search, the adapters and the training pipeline.

Every writer here writes to a temporary file beside the target (a unique name per writer, so two writers never
share one), flushes and fsyncs it, optionally reads it back to check it, then ``os.replace`` s the target and fsyncs
the folder. A reader sees the old file or the new one, never a torn one; a failed write (a full disk, a check that
fails, an interrupt) leaves the old file and no temporary file behind.

Examples
--------
>>> import json, tempfile
>>> from pathlib import Path
>>> path = Path(tempfile.mkdtemp()) / "state.json"
>>> write_json_atomic(path, {"a": 1})
>>> json.loads(path.read_text())
{'a': 1}
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["write_bytes_atomic", "write_json_atomic", "write_text_atomic"]


def _fsync_dir(folder: Path) -> None:
    """fsync a folder so that a rename inside it survives a crash (a no-op where folders cannot be opened)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_bytes_atomic(path: str | os.PathLike, data: bytes, *, check: Callable[[Path], Any] | None = None) -> None:
    """Write ``data`` to ``path`` atomically.

    Parameters
    ----------
    path : str or os.PathLike
        The target; its folder must exist.
    data : bytes
        The whole content.
    check : callable, optional
        Called with the temporary file's path after it is written and fsynced and before it replaces ``path``; an
        exception it raises aborts the write (the old file stays, the temporary file is removed). Use it to read a
        checkpoint back before trusting it.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "blob.bin"
    >>> write_bytes_atomic(path, b"abc", check=lambda tmp: tmp.read_bytes() == b"abc" or 1 / 0)
    >>> path.read_bytes()
    b'abc'
    """
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise TypeError(f"data must be bytes, got {type(data).__name__}")
    path = Path(path)
    fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    tmp = Path(tmp_name)
    try:
        os.fchmod(fd, path.stat().st_mode & 0o777 if path.exists() else 0o644)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        if check is not None:
            check(tmp)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    _fsync_dir(path.parent)


def write_text_atomic(path: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``path`` atomically (see :func:`write_bytes_atomic`).

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "notes.txt"
    >>> write_text_atomic(path, "hello\\n")
    >>> path.read_text()
    'hello\\n'
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    write_bytes_atomic(path, text.encode(encoding))


def write_json_atomic(path: str | os.PathLike, obj: Any, *, indent: int | None = None) -> None:
    """Write ``obj`` as strict JSON (no NaN or infinity) to ``path`` atomically.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "state.json"
    >>> write_json_atomic(path, {"b": [1, 2]})
    >>> path.read_text()
    '{"b": [1, 2]}'
    >>> write_json_atomic(path, {"x": float("nan")})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: Out of range float values are not JSON compliant...
    """
    text = json.dumps(obj, allow_nan=False, indent=indent)  # one shot: the C encoder
    write_text_atomic(path, text)
