"""What a search did: one :class:`SearchRecord` per step, and a run's :class:`SearchSummary` (:func:`summarize`).

Examples
--------
>>> from symdesign.groups import Dihedral
>>> H = Dihedral(4).trivial
>>> summarize([SearchRecord(0, H, None), SearchRecord(1, H, 2.0)]).held
((H_4, 2),)
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..lattice import Point

__all__ = ["SearchRecord", "SearchSummary", "check_reward", "sorted_points", "summarize"]


@dataclass(frozen=True)
class SearchRecord:
    """One entry of :attr:`SymmetrySearch.history`: the point chosen at a step and its value when chosen.

    Parameters
    ----------
    iteration : int
        The step that chose the point; ``0`` is the start point.
    point : Subgroup or Midpoint
        The point chosen.
    value : float or None
        Its value at the moment it was chosen (``None`` if it had never been valued).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> SearchRecord(0, Dihedral(4).trivial, None)
    SearchRecord(iteration=0, point=H_4, value=None)
    """

    iteration: int
    point: Point
    value: float | None


@dataclass(frozen=True)
class SearchSummary:
    """What a run's search did, for a report: see :func:`summarize`.

    Parameters
    ----------
    points : int
        How many distinct points were held.
    held : tuple of (point, int)
        Each point held and for how many iterations, in the order of first visit.
    switches : int
        How many steps changed the point.
    settled_at : int
        The first iteration of the final stretch on :attr:`final`.
    final : Subgroup or Midpoint
        The point held last.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> H = Dihedral(4).trivial
    >>> SearchSummary(1, ((H, 3),), 0, 0, H).held
    ((H_4, 3),)
    """

    points: int
    held: tuple[tuple[Point, int], ...]
    switches: int
    settled_at: int
    final: Point


def summarize(history: Sequence[SearchRecord]) -> SearchSummary:
    """Search statistics of a :attr:`SymmetrySearch.history`: distinct points, iterations held per point, switches.

    Every record counts as one iteration held (the last one is the point being trained on now).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> G = Dihedral(4); a, b = G.trivial, G.subgroup("K_0")
    >>> s = summarize([SearchRecord(i, p, None) for i, p in enumerate([a, b, a, b, b, b])])
    >>> s.points, s.held, s.switches, s.settled_at, s.final
    (2, ((H_4, 2), (K_0, 4)), 3, 3, K_0)
    """
    if not history:
        raise ValueError("history must be non-empty")
    held: dict[Point, int] = {}
    for rec in history:
        held[rec.point] = held.get(rec.point, 0) + 1
    points = [rec.point for rec in history]
    changes = [i for i in range(1, len(points)) if points[i] != points[i - 1]]
    settled = history[changes[-1]].iteration if changes else history[0].iteration
    return SearchSummary(len(held), tuple(held.items()), len(changes), settled, points[-1])


def check_reward(mean_reward: object, name: str = "mean_reward") -> float:
    """Validate a reported mean return: a finite real number (a 0-d array or tensor is accepted).

    Examples
    --------
    >>> check_reward(np.float32(1.5))
    1.5
    """
    if isinstance(mean_reward, (bool, np.bool_, str, bytes)):
        raise TypeError(f"{name} must be a real number, got {mean_reward!r}")
    if not isinstance(mean_reward, numbers.Real) and tuple(getattr(mean_reward, "shape", (None,))) != ():
        raise TypeError(f"{name} must be a real number, got {type(mean_reward).__name__}")
    try:
        r = float(mean_reward)  # type: ignore[arg-type]
    except (TypeError, ValueError) as err:
        raise TypeError(f"{name} must be a real number, got {type(mean_reward).__name__}") from err
    if not math.isfinite(r):
        raise ValueError(f"{name} must be finite, got {r}")
    return r


def sorted_points(points: Sequence[Point] | frozenset[Point]) -> tuple[Point, ...]:
    """The points in the deterministic candidate order: by :attr:`name`.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> G = Dihedral(2)
    >>> sorted_points([G.whole, G.trivial])
    (H_2, H_{1,0})
    """
    return tuple(sorted(points, key=lambda p: p.name))
