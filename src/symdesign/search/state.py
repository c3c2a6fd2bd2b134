"""Loading a :meth:`~symdesign.search.SymmetrySearch.state_dict`: each helper validates one field and names it.

:data:`FORMAT` is the format tag every state carries; a malformed field is a ``ValueError`` or ``TypeError`` that
names it (``state_dict['history'][3] ...``).

Examples
--------
>>> load_stats({"count": 2, "latest": 1.0, "ema": 0.19, "ema_iteration": 0.1}, "s", 1)
(2, 1.0, 0.19, 0.1)
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from ..validation import check_int, check_real
from .estimators import EvaluationStats, ReportStats
from .records import SearchRecord

if TYPE_CHECKING:
    from ..lattice import Point

__all__ = ["FORMAT", "LEGACY_FORMAT", "load_evaluation", "load_field", "load_history", "load_pending", "load_stats",
           "load_window"]

#: The format tag of a search's ``state_dict``.
FORMAT = "symdesign.SymmetrySearch/3"

#: The format before presets and the batch API (loaded as the ``"greedy"`` preset with those settings).
LEGACY_FORMAT = "symdesign.SymmetrySearch/2"


def load_field(key: str, load: Any, *args: Any) -> Any:
    """``load(*args)`` for the field ``state_dict[key]``: any malformed value is a ``ValueError`` or ``TypeError``
    naming the field (a missing key inside it too).

    Examples
    --------
    >>> load_field("iteration", int, "x")
    Traceback (most recent call last):
    ...
    ValueError: state_dict['iteration'] is malformed: invalid literal for int() with base 10: 'x'
    """
    try:
        return load(*args)
    except (ValueError, TypeError) as err:
        if key in str(err):
            raise
        raise type(err)(f"state_dict[{key!r}] is malformed: {err}") from None
    except (KeyError, IndexError, AttributeError) as err:
        raise ValueError(f"state_dict[{key!r}] is malformed: {type(err).__name__}: {err}") from None


def load_stats(s: Mapping[str, Any], name: str, iteration: int) -> ReportStats:
    """One point's training statistics from a state dict.

    Examples
    --------
    >>> load_stats({"count": 1, "latest": 2.0, "ema": 0.2, "ema_iteration": 0.0}, "s", 0)
    (1, 2.0, 0.2, 0.0)
    """
    return (check_int(s["count"], f"{name}['count']", low=1), check_real(s["latest"], f"{name}['latest']"),
            check_real(s["ema"], f"{name}['ema']"),
            check_real(s["ema_iteration"], f"{name}['ema_iteration']", low=0, high=iteration))


def load_evaluation(s: Mapping[str, Any], name: str, iteration: int) -> EvaluationStats:
    """One point's evaluation statistics from a state dict.

    Examples
    --------
    >>> load_evaluation({"count": 1, "latest": 2.0, "ema": 0.2, "iteration": 0}, "e", 0)
    (1, 2.0, 0.2, 0)
    """
    return (check_int(s["count"], f"{name}['count']", low=1), check_real(s["latest"], f"{name}['latest']"),
            check_real(s["ema"], f"{name}['ema']"), check_int(s["iteration"], f"{name}['iteration']", low=0,
                                                              high=iteration))


def load_history(rows: Sequence[Sequence[Any]], parse: Any, start: Point, current: Point,
                  iteration: int) -> list[SearchRecord]:
    """The history from its state-dict rows: iterations ``0, 1, ..., iteration``, from ``start`` to ``current``.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> S = SymmetrySpace(Dihedral(4), K=1); H = S.group.trivial
    >>> load_history([[0, "H_4", None]], S.point, H, H, 0)
    [SearchRecord(iteration=0, point=H_4, value=None)]
    """
    if not isinstance(rows, (list, tuple)) or not rows:
        raise ValueError("state_dict['history'] must be a non-empty list of [iteration, name, value] rows")
    history = []
    for i, row in enumerate(rows):
        if not isinstance(row, (list, tuple)) or len(row) != 3:
            raise ValueError(f"state_dict['history'][{i}] must be an [iteration, name, value] row, got {row!r}")
        it, name, value = row
        if check_int(it, f"state_dict['history'][{i}] iteration") != i:
            raise ValueError(f"state_dict['history'][{i}] has iteration {it}; the history's iterations must be "
                             f"0, 1, 2, ...")
        value = None if value is None else check_real(value, f"state_dict['history'][{i}] value")
        history.append(SearchRecord(i, parse(name), value))
    if len(history) != iteration + 1:
        raise ValueError(f"state_dict['history'] has {len(history)} rows; iteration = {iteration} needs "
                         f"{iteration + 1}")
    if history[0].point != start or history[-1].point != current:
        raise ValueError("state_dict['history'] must run from state_dict['start'] to state_dict['current']")
    return history


def load_window(rows: Sequence[Sequence[Any]], parse: Any, iteration: int) -> list[tuple[int, Point, float]]:
    """The trend window from its state-dict rows: iterations non-decreasing, none after ``iteration``.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> load_window([[0, "H_4", 1.5]], SymmetrySpace(Dihedral(4), K=1).point, 0)
    [(0, H_4, 1.5)]
    """
    if not isinstance(rows, (list, tuple)):
        raise ValueError("state_dict['window'] must be a list of [iteration, name, return] rows")
    window = []
    for i, row in enumerate(rows):
        if not isinstance(row, (list, tuple)) or len(row) != 3:
            raise ValueError(f"state_dict['window'][{i}] must be an [iteration, name, return] row, got {row!r}")
        low = window[-1][0] if window else 0
        t = check_int(row[0], f"state_dict['window'][{i}] iteration", low=low, high=iteration)
        window.append((t, parse(row[1]), check_real(row[2], f"state_dict['window'][{i}] return")))
    return window


def load_pending(data: Mapping[str, Any], parse: Any) -> dict[Point, tuple[int, float, float]]:
    """This iteration's episode reports per point, ``[count, sum, sum of squares]``, from a state dict.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> load_pending({"H_4": [2, 3.0, 5.0]}, SymmetrySpace(Dihedral(4), K=1).point)
    {H_4: (2, 3.0, 5.0)}
    """
    if not isinstance(data, Mapping):
        raise TypeError(f"state_dict['pending'] must be a dict, got {type(data).__name__}")
    out = {}
    for name, row in data.items():
        if not isinstance(row, (list, tuple)) or len(row) != 3:
            raise ValueError(f"state_dict['pending'][{name!r}] must be [count, sum, sum of squares], got {row!r}")
        label = f"state_dict['pending'][{name!r}]"
        out[parse(name)] = (check_int(row[0], f"{label}[0]", low=1), check_real(row[1], f"{label}[1]"),
                            check_real(row[2], f"{label}[2]", low=0))
    return out
