"""The batch API of :class:`~symdesign.search.SymmetrySearch` and the duel rule's steps, as the mixin
:class:`BatchRule`: :meth:`~BatchRule.assign` gives each of a batch's episodes its point,
:meth:`~BatchRule.report_episodes` takes their returns, and the search's ``step`` settles them (the duel's screening,
duels and moves are here; its statistics are in :mod:`symdesign.search.duel`).

Examples
--------
>>> from symdesign.groups import Dihedral
>>> from symdesign.lattice import SymmetrySpace
>>> from symdesign.search import SymmetrySearch
>>> issubclass(SymmetrySearch, BatchRule)
True
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..validation import check_int
from .duel import (
    duel_decision,
    duel_share,
    height,
    paired_difference,
    screen_points,
    skeleton_challengers,
    split_assignment,
)
from .records import check_reward, sorted_points

if TYPE_CHECKING:
    from ..lattice import Point

__all__ = ["BatchRule"]


class BatchRule:
    """The part of :class:`~symdesign.search.SymmetrySearch` that deals with a batch of many points: the batch API
    and the duel rule's steps. It holds no state of its own (the search's attributes are used).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> from symdesign.search import SymmetrySearch
    >>> SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), preset="trend").assign(2)
    [H_4, H_4]
    """

    def assign(self, n: int) -> list[Point]:
        """The point of each of the next batch's ``n`` episodes (or environments), in order.

        The greedy rule, and the duel rule once its share is 0 (late in the run, or ``fixed``), give every slot the
        current point. While the duel rule screens, the slots go in turn to the current point and each screened point
        (equal shares when ``n`` is at least their number; else the current point gets the first slot and the others
        take turns over the iterations). While it duels, ``round(share * n)`` slots, spread evenly, go to the
        challenger: a neighbour of the current point, the least tried so far (uniformly at random among ties), kept
        until its duel is decided. Calling it again in one iteration gives the same points. Each finished episode's
        return is then :meth:`report_episodes` ed with its point.

        Parameters
        ----------
        n : int
            How many episodes or environments, ``>= 1``.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> from symdesign.search import SymmetrySearch
        >>> S = SymmetrySpace(Dihedral(4), K=1)
        >>> s = SymmetrySearch(S, seed=0, screen_reach=1)      # the "duel" preset screens first
        >>> [p.name for p in s.assign(6)]
        ['H_4', 'H_2', 'K_0', 'K_1', 'K_2', 'K_3']
        >>> s = SymmetrySearch(S, seed=0, screen=0)            # no screening: a duel from the start
        >>> [p.name for p in s.assign(10)]
        ['H_4', 'H_4', 'H_4', 'H_4', 'K_3', 'H_4', 'H_4', 'H_4', 'H_4', 'K_3']
        >>> SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), preset="trend").assign(3)
        [H_4, H_4, H_4]
        """
        n = check_int(n, "n", low=1)
        if self._screening():
            pool, others = [self._current, *self._duel.screen], list(self._duel.screen)
            if n >= len(pool):  # every screened point with the current one in every batch, in equal shares
                slots = [pool[i % len(pool)] for i in range(n)]
            else:  # fewer slots than points: the current point and the others in turn
                slots = [self._current, *(others[(self._iteration * (n - 1) + j) % len(others)] for j in range(n - 1))]
            self._assigned = tuple(dict.fromkeys(slots))
            return slots
        k = 0
        if self.rule == "duel" and not self.fixed:
            k = int(math.floor(duel_share(self._iteration, self.horizon, self.share, self.explore_fraction) * n + 0.5))
            k = min(k, n - 1)
            if k == 0:
                if self._duel.challenger is not None:
                    self._duel.drop()
            elif self._duel.challenger is None:
                if self._duel.pick(self._challengers(), self._rng) is None:
                    k = 0
        challenger = self._duel.challenger
        slots = [challenger if taken else self._current for taken in split_assignment(n, k)]
        self._assigned = tuple(dict.fromkeys([self._current, *([challenger] if k else [])]))
        return slots  # type: ignore[return-value]

    def _screen_end(self) -> int:
        """The first iteration after the screening phase (0: no screening)."""
        if self.rule != "duel" or self.fixed or not self.screen_reach:
            return 0
        return int(math.floor(self.screen * self.horizon + 0.5))

    def _screening(self) -> bool:
        """Whether this iteration screens (the duel rule's first ``screen * horizon`` iterations); the first call
        of a run fills the screen."""
        if self._iteration >= self._screen_end():
            return False
        if self._iteration == 0 and not self._duel.screen:
            self._duel.screen = {p: [] for p in screen_points(self.space, self._current, self.screen_reach)}
        return bool(self._duel.screen)

    def _challengers(self) -> list[Point]:
        """The duel's possible challengers now (see ``challengers`` and ``direction``), sorted by name."""
        if self.challengers == "neighbours":
            return [p for p in self.candidates() if p != self._current]
        points = skeleton_challengers(self.space, self._current)
        if self.direction == "up":
            points = [p for p in points if height(p) > height(self._current)]
        return list(sorted_points(points))

    def report_episodes(self, points: Sequence[Point], returns: Sequence[float]) -> None:
        """Record the returns of finished episodes, each with the point it was assigned (:meth:`assign`).

        May be called several times in an iteration (e.g. once per worker); :meth:`step` settles them: each point's
        mean return is recorded as :meth:`report` would, and the duel rule compares the two sides. Without a call of
        :meth:`assign` in this iteration only the current point may be reported.

        Parameters
        ----------
        points : sequence of Subgroup or Midpoint
            Each episode's point; every one must have been assigned in this iteration.
        returns : sequence of float
            Each episode's return, finite, as many as ``points``.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> from symdesign.search import SymmetrySearch
        >>> G = Dihedral(4); s = SymmetrySearch(SymmetrySpace(G, K=1), preset="paper")
        >>> s.report_episodes([G.trivial, G.trivial], [1.0, 2.0]); _ = s.step(); s.value(G.trivial)
        1.5
        >>> s.report_episodes([G.subgroup("K_0")], [1.0])
        Traceback (most recent call last):
        ...
        ValueError: points[0] = K_0 was not assigned in iteration 1 (assigned: H_4); report the points assign() gave
        """
        if isinstance(points, (str, bytes)) or not isinstance(points, (Sequence, np.ndarray)):
            raise TypeError(f"points must be a sequence of points, got {type(points).__name__}")
        if isinstance(returns, (str, bytes)) or not hasattr(returns, "__len__"):
            raise TypeError(f"returns must be a sequence of numbers, got {type(returns).__name__}")
        if len(points) != len(returns):
            raise ValueError(f"points and returns must have one entry per episode; got {len(points)} points and "
                             f"{len(returns)} returns")
        assigned = self._assigned if self._assigned is not None else (self._current,)
        values = np.asarray(returns) if not isinstance(returns, np.ndarray) else returns
        if values.dtype.kind not in "iuf" or values.shape != (len(points),):  # bools, strings, objects: one by one
            values = np.array([check_reward(r, f"returns[{i}]") for i, r in enumerate(returns)], dtype=float)
        values = values.astype(float)
        bad = np.flatnonzero(~np.isfinite(values))
        if len(bad):
            raise ValueError(f"returns[{bad[0]}] must be finite, got {values[bad[0]]}")
        index = {p: k for k, p in enumerate(assigned)}
        side = np.empty(len(points), dtype=np.int64)
        for i, p in enumerate(points):
            k = index.get(p) if isinstance(p, Hashable) else None
            if k is None:
                p = self.space.check_point(p, f"points[{i}]")
                raise ValueError(f"points[{i}] = {p.name} was not assigned in iteration {self._iteration} (assigned: "
                                 f"{', '.join(q.name for q in assigned)}); report the points assign() gave")
            side[i] = k
        for k, p in enumerate(assigned):
            r = values[side == k]
            if len(r):
                n, total, squares = self._pending.get(p, (0, 0.0, 0.0))
                self._pending[p] = (n + len(r), total + float(r.sum()), squares + float(r @ r))

    def _settle(self) -> None:
        """Record this iteration's episode reports: each point's mean return, and the duel's row."""
        for p in sorted_points(list(self._pending)):
            n, total, _ = self._pending[p]
            self._record(p, total / n)
        challenger = self._duel.challenger
        empty = (0, 0.0, 0.0)
        if self.rule == "duel" and challenger is not None:
            self._duel.add(*self._pending.get(self._current, empty), *self._pending.get(challenger, empty))
        if self._duel.screen and self._iteration < self._screen_end():
            for p, rows in self._duel.screen.items():
                rows.append((*self._pending.get(self._current, empty), *self._pending.get(p, empty)))
        self._pending, self._assigned = {}, None

    def _duel_step(self) -> tuple[Point, float | None]:
        """The duel rule's step: move to the challenger, drop it, or go on (see :mod:`symdesign.search.duel`)."""
        duel = self._duel
        if duel.screen and self._iteration + 1 >= self._screen_end():
            return self._screen_step()
        if duel.challenger is None:
            return self._current, self.value(self._current)
        difference = paired_difference(duel.rows, self.carryover)
        enough = min(sum(r[0] for r in duel.rows), sum(r[3] for r in duel.rows)) >= self.min_episodes
        decision = duel_decision(difference if enough else None, self.z, len(duel.rows), self.max_duel)
        if decision == "move":
            winner = duel.challenger
            duel.reset()
            return winner, difference[0]  # type: ignore[index]
        if decision == "drop":
            duel.drop()
        return self._current, self.value(self._current)

    def _screen_step(self) -> tuple[Point, float | None]:
        """The end of screening: move to the screened point of the highest lower confidence bound over the current
        point in the screen's second half, if that bound is above 0."""
        best: tuple[float, float, Point] | None = None
        for p in sorted_points(list(self._duel.screen)):
            rows = self._duel.screen[p]
            difference = paired_difference(rows[len(rows) // 2:], self.carryover)
            if difference is not None and (best is None or difference[0] - self.z * difference[1] > best[0]):
                best = (difference[0] - self.z * difference[1], difference[0], p)
        self._duel.reset()
        if best is not None and best[0] > 0:
            return best[2], best[1]
        return self._current, self.value(self._current)

