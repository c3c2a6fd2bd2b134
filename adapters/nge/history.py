"""The loop's history: one JSON record per generation, as a JSON-lines file, and its plot.

:class:`~symdesign.adapters.nge.Evolution` appends one line per generation (:func:`append_record`) and, on
resume, rewrites the file atomically from its checkpoint's records (:func:`write_history`, through
:func:`symdesign.io.write_text_atomic`). :func:`plot_history` draws a history (records or a file); it lives here
because a history is its only input, and it imports matplotlib when called, so this module needs none.

Examples
--------
>>> import tempfile
>>> from pathlib import Path
>>> path = Path(tempfile.mkdtemp()) / "history.jsonl"
>>> write_history(path, [{"generation": 0}]); append_record(path, {"generation": 1})
>>> read_history(path)
[{'generation': 0}, {'generation': 1}]
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from symdesign.io import write_text_atomic

__all__ = ["append_record", "plot_history", "read_history", "write_history"]


def _line(record: dict[str, Any]) -> str:
    """One record as a line of strict JSON (no NaN or infinity)."""
    return json.dumps(record, allow_nan=False) + "\n"


def write_history(path: str | os.PathLike, records: Sequence[dict[str, Any]]) -> None:
    """Write ``records`` as a JSON-lines history, replacing ``path`` atomically (an empty list empties it).

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "history.jsonl"
    >>> write_history(path, [{"generation": 0, "best": -1.5}]); path.read_text()
    '{"generation": 0, "best": -1.5}\\n'
    """
    write_text_atomic(path, "".join(_line(r) for r in records))


def append_record(path: str | os.PathLike, record: dict[str, Any]) -> None:
    """Append one record to a JSON-lines history.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "history.jsonl"
    >>> append_record(path, {"generation": 0}); append_record(path, {"generation": 1}); len(read_history(path))
    2
    """
    with open(path, "a") as fh:
        fh.write(_line(record))


def read_history(path: str | os.PathLike) -> list[dict[str, Any]]:
    """The records of a JSON-lines history file, one dict per generation.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "history.jsonl"
    >>> _ = path.write_text('{"generation": 0}\\n')
    >>> read_history(path)
    [{'generation': 0}]
    """
    with open(path) as fh:
        return [json.loads(line) for line in fh if line.strip()]




def plot_history(history: Sequence[dict[str, Any]] | str | os.PathLike, path: str | os.PathLike,
                 title: str = "") -> Path:
    """Plot best and mean fitness and the symmetry trajectory per generation to an image file (matplotlib's Agg
    canvas; pyplot and the global backend are left alone).

    The trajectory's height is the point's effective order ``(1 - t)|G| + t|G'|`` (log scale), labelled with the
    point's name wherever it changes.

    Examples
    --------
    >>> import os, tempfile
    >>> records = [{"generation": g, "best": -1.0 / (g + 1), "mean": -2.0 / (g + 1), "point": "H_4", "order": 1.0}
    ...            for g in range(3)]
    >>> plot_history(records, os.path.join(tempfile.mkdtemp(), "h.png")).suffix
    '.png'
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    records = read_history(history) if isinstance(history, (str, os.PathLike)) else list(history)
    if not records:
        raise ValueError("history must hold at least one record")
    gens = [r["generation"] for r in records]

    def series(key: str) -> list[float]:
        return [np.nan if r[key] is None else r[key] for r in records]

    fig = Figure(figsize=(7, 5), layout="constrained")
    FigureCanvasAgg(fig)
    top, bottom = fig.subplots(2, 1, sharex=True)
    top.plot(gens, series("best"), label="best")
    top.plot(gens, series("mean"), label="mean")
    top.set_ylabel("fitness")
    top.legend()
    top.set_title(title)
    bottom.step(gens, [r["order"] for r in records], where="post")
    bottom.set_yscale("log", base=2)
    bottom.set_ylabel("symmetry (effective |G|)")
    bottom.set_xlabel("generation")
    for i, r in enumerate(records):
        if i == 0 or r["point"] != records[i - 1]["point"]:
            bottom.annotate(r["point"], (r["generation"], r["order"]), fontsize=7, rotation=30)
    fig.savefig(path)
    return Path(path)
