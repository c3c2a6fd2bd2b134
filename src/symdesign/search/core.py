""":class:`SymmetrySearch`: the epsilon-greedy walk over a symmetry space (paper section 4.2, Algorithm 2).

The search keeps each point's statistics and its history, and looks its rules up by name in
:mod:`symdesign.search.estimators` (values, candidates, the choice); the ``state_dict`` loaders are in
:mod:`symdesign.search.state`, the records in :mod:`symdesign.search.records`. See :mod:`symdesign.search` for the
rules.

Examples
--------
>>> from symdesign.groups import Dihedral
>>> from symdesign.lattice import SymmetrySpace
>>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), candidates="neighbors"); s.candidate_rule
'neighbours'
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..lattice import Midpoint, Point, SymmetrySpace
from ..multispace import space_from_key
from ..validation import check_flag, check_int, check_real, check_seed, rng_from_state, rng_state
from .batch import BatchRule
from .duel import (
    CHALLENGERS,
    DIRECTIONS,
    Duel,
    height,
)
from .estimators import (
    CANDIDATE_RULES,
    ESTIMATOR_REGISTRY,
    NEIGHBOURS,
    EvaluationStats,
    ReportStats,
    ValueContext,
    canonical_choice,
    ema_update,
    epsilon_greedy,
    trend_slope,
)
from .presets import PRESETS, preset_settings
from .records import SearchRecord, SearchSummary, check_reward, sorted_points, summarize
from .state import (
    FORMAT,
    LEGACY_FORMAT,
    load_evaluation,
    load_field,
    load_history,
    load_pending,
    load_stats,
    load_window,
)

__all__ = ["RULES", "UNVISITED", "SymmetrySearch"]

#: How a step chooses: epsilon-greedy on the values, or the duel of the current point and one challenger.
RULES = ("greedy", "duel")

#: What an unvisited candidate is worth to the greedy rule: more than any visited one, or 0 (the paper's start).
UNVISITED = ("optimistic", "zero")

_SETTING_ATTRIBUTES = ("preset", "rule", "epsilon", "estimator", "ema_decay", "fixed", "trend_window",
                       "evaluate_every", "evaluation_episodes", "unvisited", "bias_correction", "subgroups_until",
                       "horizon", "share", "explore_fraction", "z", "carryover", "max_duel", "min_episodes",
                       "direction", "challengers", "screen", "screen_reach")


class SymmetrySearch(BatchRule):
    """The search over a K-midpoint symmetry space (the paper's Algorithm 2, section 4.2), by a named preset: the
    default duel rule, or the epsilon-greedy rule of the paper, the published code and the committed runs.

    Parameters
    ----------
    space : SymmetrySpace
        The space searched; ``space.K`` is the K ablation (``K = 1`` is the plain subgroup lattice).
    epsilon : float
        Exploration rate in ``[0, 1]`` (the paper uses 0.01).
    seed : int or None
        Seed of the ``numpy.random.Generator`` that makes every random choice.
    start : Subgroup or Midpoint, optional
        The start point; ``None`` means the trivial group ``space.group.trivial`` (the paper's ``{e}``).
    estimator : {"latest", "ema", "trend", "neighbours"}
        How a point is valued, any name in :data:`~symdesign.search.estimators.ESTIMATORS` (``"neighbors"`` means
        ``"neighbours"``): the paper's latest return, a bias-corrected EMA, the trend-carried EMA (no extra env
        steps), or fresh evaluations of every candidate (the published code's rule).
    ema_decay : float
        ``d`` of the EMAs of ``"ema"``, ``"trend"`` and ``"neighbours"``, strictly between 0 and 1.
    candidates : {"neighbours", "subgroups", "points"}
        What :meth:`step` chooses from, any name in :data:`~symdesign.search.estimators.CANDIDATES` (``"neighbors"``
        means ``"neighbours"``): ``Neighbor(current)``, every subgroup of the group (the paper's unstructured
        ablation) or every point of the space.
    unstructured : bool
        Compatibility switch for ``candidates="subgroups"``.
    fixed : bool
        Ablation: no search; the candidates are ``(current,)`` and :meth:`step` keeps the start point.
    trend_window : int
        How many recent reports ``"trend"`` fits its slope to (``>= 2``).
    evaluate_every : int
        ``"neighbours"``: the candidates are evaluated, and the search moves, every this many iterations (``>= 1``).
    evaluation_episodes : int
        ``"neighbours"``: how many complete episodes of the current policy the learner runs per candidate (``>= 1``);
        the search only passes it on.
    preset : str, optional
        A name in :data:`~symdesign.search.presets.PRESETS` (``"duel"``, ``"paper"``, ``"published"``,
        ``"trend"``, ``"greedy"``): the settings start from it and the arguments given override them. ``None``:
        ``"duel"``, or ``"greedy"`` when a setting of the epsilon-greedy rule (``epsilon``, ``estimator``, ...) is
        given. Every setting below that is ``None`` comes from the preset.
    unvisited : {"optimistic", "zero"}
        The greedy rule: an unvisited candidate beats every visited one, or is worth 0 (the paper's start).
    bias_correction : bool
        The greedy rule: whether the EMAs are divided by ``1 - d ** count`` (the published code's are not).
    subgroups_until : int
        The greedy rule: before this iteration only whole subgroups (the lattice's neighbours) are candidates.
    horizon : int
        The duel rule: the iterations the run plans for; its phases are fractions of it.
    share, explore_fraction : float
        The duel rule: the challenger's share of a batch at iteration 0 (in ``[0, 1)``), falling linearly to 0 at
        ``explore_fraction * horizon``.
    z, carryover : float
        The duel rule: a move needs ``D - z se > 0`` for ``D = mean_B - carryover * mean_A``
        (:func:`~symdesign.search.duel.paired_difference`).
    max_duel, min_episodes : int
        The duel rule: a challenger undecided after ``max_duel`` iterations is dropped; no decision before each side
        has ``min_episodes`` returns.
    direction : {"any", "up"}
        The duel rule (and the candidates): any neighbour, or only those higher in the lattice (an ablation).
    challengers : {"neighbours", "skeletons"}
        The duel rule: the K-space neighbours, or the nearest point of each neighbouring skeleton group.
    screen, screen_reach : float, int
        The duel rule: screen every subgroup within lattice distance ``screen_reach`` of the start for the first
        ``screen * horizon`` iterations (``0`` for a :class:`~symdesign.MultiSymmetrySpace` unless given).

    Attributes
    ----------
    space : SymmetrySpace
    preset, rule, epsilon, estimator, ema_decay, candidate_rule, fixed, trend_window, evaluate_every, \
    evaluation_episodes, unvisited, bias_correction, subgroups_until, horizon, share, explore_fraction, z, \
    carryover, max_duel, min_episodes, direction, challengers, screen, screen_reach
        The settings above (``candidate_rule`` is the ``candidates`` argument; ``rule`` is ``"greedy"`` or
        ``"duel"``).

    Notes
    -----
    An unvisited candidate counts as better than any visited one in the greedy branch (see the module docstring);
    ties are broken uniformly at random. The start is recorded in :attr:`history` as iteration 0. A report belongs
    to the current :attr:`iteration` (the number of steps so far).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> G = Dihedral(4)
    >>> search = SymmetrySearch(SymmetrySpace(G, K=3), epsilon=0.01, seed=0)
    >>> search.current, search.iteration
    (H_4, 0)
    >>> [p.name for p in search.candidates()]
    ['H_4', 'H_4->H_2@1/3', 'H_4->K_0@1/3', 'H_4->K_1@1/3', 'H_4->K_2@1/3', 'H_4->K_3@1/3']
    >>> search.report(search.current, 1.0)
    >>> search.step() in search.space.neighbors(G.trivial)
    True
    """

    def __init__(
        self,
        space: SymmetrySpace,
        epsilon: float | None = None,
        seed: int | None = 0,
        start: Point | None = None,
        estimator: str | None = None,
        ema_decay: float | None = None,
        candidates: str = NEIGHBOURS,
        unstructured: bool = False,
        fixed: bool = False,
        trend_window: int | None = None,
        evaluate_every: int | None = None,
        evaluation_episodes: int | None = None,
        *,
        preset: str | None = None,
        unvisited: str | None = None,
        bias_correction: bool | None = None,
        subgroups_until: int | None = None,
        horizon: int | None = None,
        share: float | None = None,
        explore_fraction: float | None = None,
        z: float | None = None,
        carryover: float | None = None,
        max_duel: int | None = None,
        min_episodes: int | None = None,
        direction: str | None = None,
        challengers: str | None = None,
        screen: float | None = None,
        screen_reach: int | None = None,
    ) -> None:
        if not isinstance(space, SymmetrySpace):
            raise TypeError(f"space must be a SymmetrySpace, got {type(space).__name__}")
        self.space = space
        candidates = canonical_choice(candidates, "candidates", tuple(CANDIDATE_RULES))
        if check_flag(unstructured, "unstructured"):
            if candidates not in (NEIGHBOURS, "subgroups"):
                raise ValueError(f"unstructured=True means candidates='subgroups'; got candidates={candidates!r}")
            candidates = "subgroups"
        if screen is None and not hasattr(space, "lattice"):
            screen = 0.0  # a MultiSymmetrySpace has no one lattice to screen: the duel starts at once there
        name, settings = preset_settings(preset, {
            "epsilon": epsilon, "estimator": estimator, "ema_decay": ema_decay, "trend_window": trend_window,
            "evaluate_every": evaluate_every, "evaluation_episodes": evaluation_episodes, "unvisited": unvisited,
            "bias_correction": bias_correction, "subgroups_until": subgroups_until, "horizon": horizon,
            "share": share, "explore_fraction": explore_fraction, "z": z, "carryover": carryover, "max_duel": max_duel,
            "min_episodes": min_episodes, "direction": direction,
            "challengers": challengers, "screen": screen, "screen_reach": screen_reach})
        self._configure({**settings, "preset": name, "candidates": candidates, "fixed": fixed})
        self._rng = np.random.default_rng(check_seed(seed))
        start = space.group.trivial if start is None else space.check_point(start, "start")
        self._start: Point = start
        self._current: Point = start
        self._iteration = 0
        # training reports per point: (count, latest, uncorrected EMA of the return, uncorrected EMA of the iteration)
        self._stats: dict[Point, ReportStats] = {}
        # evaluations per point (an estimator that evaluates): (count, latest, uncorrected EMA, iteration of the latest)
        self._evaluations: dict[Point, EvaluationStats] = {}
        # the last trend_window training reports (iteration, point, return) and their trend slope
        self._window: list[tuple[int, Point, float]] = []
        self._slope = 0.0
        self._history: list[SearchRecord] = [SearchRecord(0, start, None)]
        # this iteration's batch: the points assign() gave out (None: only the current point) and the episode
        # returns reported per point, (count, sum, sum of squares); and the duel rule's state
        self._assigned: tuple[Point, ...] | None = None
        self._pending: dict[Point, tuple[int, float, float]] = {}
        self._duel = Duel()

    def _configure(self, settings: Mapping[str, object]) -> None:
        preset = settings["preset"]
        if preset not in PRESETS:
            raise ValueError(f"preset must be one of {sorted(PRESETS)}, got {preset!r}")
        rule = canonical_choice(settings["rule"], "rule", RULES)
        epsilon = check_real(settings["epsilon"], "epsilon", low=0, high=1)
        estimator = canonical_choice(settings["estimator"], "estimator", tuple(ESTIMATOR_REGISTRY))
        ema_decay = check_real(settings["ema_decay"], "ema_decay", low=0, high=1, low_open=True, high_open=True)
        candidates = canonical_choice(settings["candidates"], "candidates", tuple(CANDIDATE_RULES))
        fixed = check_flag(settings["fixed"], "fixed")
        trend_window = check_int(settings["trend_window"], "trend_window", low=2)
        evaluate_every = check_int(settings["evaluate_every"], "evaluate_every", low=1)
        evaluation_episodes = check_int(settings["evaluation_episodes"], "evaluation_episodes", low=1)
        unvisited = canonical_choice(settings["unvisited"], "unvisited", UNVISITED)
        bias_correction = check_flag(settings["bias_correction"], "bias_correction")
        subgroups_until = check_int(settings["subgroups_until"], "subgroups_until", low=0)
        horizon = check_int(settings["horizon"], "horizon", low=1)
        share = check_real(settings["share"], "share", low=0, high=1, high_open=True)
        explore_fraction = check_real(settings["explore_fraction"], "explore_fraction", low=0, high=1, low_open=True)
        z = check_real(settings["z"], "z", low=0, low_open=True)
        carryover = check_real(settings["carryover"], "carryover", low=0, high=1, low_open=True)
        max_duel = check_int(settings["max_duel"], "max_duel", low=1)
        min_episodes = check_int(settings["min_episodes"], "min_episodes", low=2)
        direction = canonical_choice(settings["direction"], "direction", DIRECTIONS)
        challengers = canonical_choice(settings["challengers"], "challengers", CHALLENGERS)
        screen = check_real(settings["screen"], "screen", low=0, high=1, high_open=True)
        screen_reach = check_int(settings["screen_reach"], "screen_reach", low=0)
        if (challengers == "skeletons" or (rule == "duel" and screen and screen_reach)) and \
                not hasattr(self.space, "lattice"):
            raise ValueError("challengers='skeletons' and screening (screen > 0) need a SymmetrySpace over one group "
                             "(with a lattice); pass screen=0 for a MultiSymmetrySpace")
        if candidates != NEIGHBOURS and fixed:
            raise ValueError(f"candidates={candidates!r} (unstructured) and fixed are exclusive ablations; "
                             "set at most one of them")
        if rule == "duel" and ESTIMATOR_REGISTRY[estimator].evaluates:
            raise ValueError(f"estimator={estimator!r} evaluates candidates outside the batches, which the duel rule "
                             "does inside them; use preset='published' for it")
        if subgroups_until and not hasattr(self.space, "lattice"):
            raise ValueError("subgroups_until needs a SymmetrySpace over one group (with a lattice)")
        self.preset, self.rule = preset, rule
        self.epsilon, self.estimator, self.ema_decay = epsilon, estimator, ema_decay
        self._rule = ESTIMATOR_REGISTRY[estimator]
        self.candidate_rule, self.fixed, self.trend_window = candidates, fixed, trend_window
        self.evaluate_every, self.evaluation_episodes = evaluate_every, evaluation_episodes
        self.unvisited, self.bias_correction, self.subgroups_until = unvisited, bias_correction, subgroups_until
        self.horizon, self.share, self.explore_fraction, self.z = horizon, share, explore_fraction, z
        self.carryover = carryover
        self.max_duel, self.min_episodes, self.direction = max_duel, min_episodes, direction
        self.challengers, self.screen, self.screen_reach = challengers, screen, screen_reach

    def _settings(self) -> dict[str, Any]:
        return {key: getattr(self, key) for key in _SETTING_ATTRIBUTES} | {"candidates": self.candidate_rule}

    def __repr__(self) -> str:
        return (
            f"SymmetrySearch({self.space!r}, current={self._current.name}, iteration={self._iteration}, "
            f"epsilon={self.epsilon}, estimator={self.estimator!r})"
        )

    @property
    def unstructured(self) -> bool:
        """Whether the candidates ignore the lattice (``candidates`` is ``"subgroups"`` or ``"points"``).

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), unstructured=True).candidate_rule
        'subgroups'
        """
        return self.candidate_rule != NEIGHBOURS

    @property
    def current(self) -> Point:
        """The current point: the one the learner should train on now.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)).current
        H_4
        """
        return self._current

    @property
    def start(self) -> Point:
        """The start point (iteration 0 of the history).

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4); SymmetrySearch(SymmetrySpace(G, K=1), start=G.subgroup("K_0")).start
        K_0
        """
        return self._start

    @property
    def iteration(self) -> int:
        """The number of :meth:`step` calls so far.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); _ = s.step(); s.iteration
        1
        """
        return self._iteration

    @property
    def history(self) -> list[SearchRecord]:
        """The point chosen at each step with its value when chosen; the start is iteration 0. A copy.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); s.history
        [SearchRecord(iteration=0, point=H_4, value=None)]
        """
        return list(self._history)

    def summary(self) -> SearchSummary:
        """:func:`summarize` of :attr:`history`: distinct points, iterations held per point, switches.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), fixed=True); _ = s.step(); s.summary().held
        ((H_4, 2),)
        """
        return summarize(self._history)

    def candidates(self) -> tuple[Point, ...]:
        """The points :meth:`step` chooses from, sorted by :attr:`name`.

        ``Neighbor(current)`` (the current point included); every subgroup for ``candidates="subgroups"``; every
        point of the space for ``candidates="points"``; ``(current,)`` when ``fixed``.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4)
        >>> SymmetrySearch(SymmetrySpace(G, K=1), start=G.subgroup("K_0")).candidates()
        (H_4, H_{2,0}, K_0)
        >>> len(SymmetrySearch(SymmetrySpace(G, K=3), candidates="subgroups").candidates())
        10
        >>> len(SymmetrySearch(SymmetrySpace(G, K=3), candidates="points").candidates())
        40
        """
        if self.fixed:
            return (self._current,)
        current = self._current
        if self._iteration < self.subgroups_until and self.candidate_rule == NEIGHBOURS and \
                not isinstance(current, Midpoint):
            points = self.space.lattice.neighbors(current)  # type: ignore[attr-defined]
        else:
            points = CANDIDATE_RULES[self.candidate_rule](self.space, current)
        if self.direction == "up":
            points = [p for p in points if p == current or height(p) > height(current)]
        return sorted_points(points)

    def report(self, point: Point, mean_reward: float) -> None:
        """Record the mean return of the complete episodes of a training batch collected under ``point``.

        Parameters
        ----------
        point : Subgroup or Midpoint
            A point of this search's space (usually :attr:`current`).
        mean_reward : float
            A finite real number.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1))
        >>> s.report(s.current, 2.5); s.report(s.current, 1.0); s.value(s.current)
        1.0
        """
        self._record(self.space.check_point(point, "point"), check_reward(mean_reward))

    def _record(self, point: Point, r: float) -> None:
        count, _, m, mt = self._stats.get(point, (0, 0.0, 0.0, 0.0))
        d = self.ema_decay
        self._stats[point] = (count + 1, r, ema_update(m, r, d), ema_update(mt, float(self._iteration), d))
        self._window = [*self._window, (self._iteration, point, r)][-self.trend_window:]
        self._slope = trend_slope(self._window)

    def evaluation_due(self) -> tuple[Point, ...]:
        """The candidates the learner must evaluate now (``"neighbours"``, an estimator that evaluates), before
        :meth:`step`.

        On an evaluation iteration (``iteration % evaluate_every == 0``) these are the candidates not yet evaluated
        in it; otherwise, and for the other estimators or ``fixed``, none. The learner runs
        :attr:`evaluation_episodes` complete episodes of its current policy under each, counts their steps in its
        budget, and passes each mean return to :meth:`report_evaluation`.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4)
        >>> s = SymmetrySearch(SymmetrySpace(G, K=1), estimator="neighbours", start=G.subgroup("K_0"))
        >>> s.evaluation_due()
        (H_4, H_{2,0}, K_0)
        >>> s.report_evaluation(G.trivial, 1.0); s.evaluation_due()
        (H_{2,0}, K_0)
        """
        if not self._rule.evaluates or self.fixed or self._iteration % self.evaluate_every:
            return ()
        return tuple(p for p in self.candidates() if self._evaluations.get(p, (0, 0.0, 0.0, -1))[3] != self._iteration)

    def report_evaluation(self, point: Point, mean_reward: float) -> None:
        """Record a fresh evaluation of ``point`` under the current policy (``estimator="neighbours"``).

        Parameters
        ----------
        point : Subgroup or Midpoint
            A point of this search's space (usually one of :meth:`evaluation_due`).
        mean_reward : float
            The mean return of :attr:`evaluation_episodes` complete episodes (or another fresh estimate of it).

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), estimator="neighbours")
        >>> s.report_evaluation(s.current, 3.0); s.value(s.current)
        3.0
        """
        if not self._rule.evaluates:
            evaluating = " or ".join(f"estimator={name!r}" for name, r in ESTIMATOR_REGISTRY.items() if r.evaluates)
            raise ValueError(f"report_evaluation needs {evaluating}, not {self.estimator!r}")
        point = self.space.check_point(point, "point")
        r = check_reward(mean_reward)
        count, _, m, _ = self._evaluations.get(point, (0, 0.0, 0.0, 0))
        self._evaluations[point] = (count + 1, r, ema_update(m, r, self.ema_decay), self._iteration)

    def value(self, point: Point) -> float | None:
        """The current value of ``point`` under the estimator, ``None`` if it was never valued.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), estimator="ema", ema_decay=0.5)
        >>> print(s.value(s.current))
        None
        >>> s.report(s.current, 4.0); s.value(s.current)
        4.0
        >>> s.report(s.current, 1.0); s.value(s.current)  # (0.5 * 0.5 * 4 + 0.5 * 1) / (1 - 0.25)
        2.0
        """
        point = self.space.check_point(point, "point")
        stats = (self._evaluations if self._rule.evaluates else self._stats).get(point)
        if stats is None:
            return None
        return self._rule.value(stats, ValueContext(self.ema_decay, self._slope, self._iteration,
                                                 self.bias_correction))

    def visit_count(self, point: Point) -> int:
        """How many training returns were reported for ``point``.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); s.report(s.current, 0.0); s.visit_count(s.current)
        1
        """
        point = self.space.check_point(point, "point")
        return self._stats.get(point, (0,))[0]

    def best(self) -> Point | None:
        """The valued point of highest value (first by name on ties), ``None`` before any value.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4); s = SymmetrySearch(SymmetrySpace(G, K=1))
        >>> s.report(G.trivial, 1.0); s.report(G.subgroup("K_0"), 3.0); s.best()
        K_0
        """
        valued = self._evaluations if self._rule.evaluates else self._stats
        visited = sorted_points(list(valued))
        if not visited:
            return None
        return max(visited, key=lambda p: self.value(p))  # max keeps the first of equal values

    def step(self) -> Point:
        """Choose the next point epsilon-greedily among :meth:`candidates`, make it current, record it and return it.

        With ``estimator="neighbours"`` every :meth:`evaluation_due` must be reported first (a ``RuntimeError``
        otherwise), and between evaluation iterations the step keeps the current point.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4)
        >>> s = SymmetrySearch(SymmetrySpace(G, K=1), epsilon=0.0, start=G.subgroup("K_0"))
        >>> for name, r in [("H_4", 1.0), ("K_0", 2.0), ("H_{2,0}", 0.5)]:
        ...     s.report(G.subgroup(name), r)
        >>> s.step(), s.history[-1]
        (K_0, SearchRecord(iteration=1, point=K_0, value=2.0))
        """
        due = self.evaluation_due()
        if due:
            raise RuntimeError(f"evaluations are due for {[p.name for p in due]}: report_evaluation them before step()")
        self._settle()
        if self.rule == "duel":
            nxt, value = self._duel_step()
        elif self._rule.evaluates and self._iteration % self.evaluate_every:
            nxt, value = self._current, self.value(self._current)
        else:
            candidates = self.candidates()
            values = [self.value(p) for p in candidates]
            if self.unvisited == "zero":
                values = [0.0 if v is None else v for v in values]
            index = epsilon_greedy(self._rng, values, self.epsilon)
            nxt, value = candidates[index], values[index]
        self._current = nxt
        self._iteration += 1
        self._history.append(SearchRecord(self._iteration, self._current, value))
        return self._current

    # ------------------------------------------------------------------------------------------------------------
    # checkpoints

    def state_dict(self) -> dict[str, Any]:
        """A JSON-serialisable snapshot of the whole search: settings, points by name, generator state, statistics.

        Returns
        -------
        dict
            Keys ``format``, ``space`` (``n``, ``layout``, ``K``), ``settings``, ``start``, ``current``,
            ``iteration``, ``rng`` (``bit_generator.state``), ``stats`` (per point name: ``count``, ``latest``,
            ``ema`` and ``ema_iteration``, the uncorrected averages of the return and of its iteration),
            ``evaluations`` (per point name: ``count``, ``latest``, ``ema``, ``iteration``), ``window``
            (``[iteration, name, return]`` rows of the trend) and ``history`` (``[iteration, name, value]`` rows).

        Examples
        --------
        >>> import json
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=3)); s.report(s.current, 1.0); _ = s.step()
        >>> d = json.loads(json.dumps(s.state_dict()))
        >>> d["space"], d["window"]
        ({'group': {'family': 'dihedral', 'n': 4, 'layout': 'plus'}, 'K': 3}, [[0, 'H_4', 1.0]])
        >>> d["stats"]
        {'H_4': {'count': 1, 'latest': 1.0, 'ema': 0.1, 'ema_iteration': 0.0}}
        """
        def by_name(stats: dict[Point, tuple]) -> list[tuple[Point, tuple]]:
            return sorted(stats.items(), key=lambda kv: kv[0].name)

        return {
            "format": FORMAT,
            "space": {"group": self.space.group.key, "K": self.space.K},
            "settings": self._settings(),
            "start": self._start.name,
            "current": self._current.name,
            "iteration": self._iteration,
            "rng": rng_state(self._rng),
            "stats": {p.name: {"count": c, "latest": latest, "ema": m, "ema_iteration": mt}
                      for p, (c, latest, m, mt) in by_name(self._stats)},
            "evaluations": {p.name: {"count": c, "latest": latest, "ema": m, "iteration": i}
                            for p, (c, latest, m, i) in by_name(self._evaluations)},
            "window": [[t, p.name, r] for t, p, r in self._window],
            "history": [[rec.iteration, rec.point.name, rec.value] for rec in self._history],
            "assigned": None if self._assigned is None else [p.name for p in self._assigned],
            "pending": {p.name: list(v) for p, v in by_name(self._pending)},
            "duel": self._duel.to_dict(),
        }

    @classmethod
    def from_state_dict(cls, state: dict[str, Any]) -> SymmetrySearch:
        """A search rebuilt from a :meth:`state_dict` alone: its space (the group key and ``K``) is read from the state.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> a = SymmetrySearch(SymmetrySpace(Dihedral(4, "cross"), K=3), epsilon=0.5, seed=1); _ = a.step()
        >>> b = SymmetrySearch.from_state_dict(a.state_dict())
        >>> b.space.group, [a.step() for _ in range(5)] == [b.step() for _ in range(5)]
        (Dihedral(4, layout='cross'), True)
        """
        if not isinstance(state, dict) or not isinstance(state.get("space"), dict):
            raise ValueError("state must be a dict from state_dict() with a 'space' entry")
        space = state["space"]
        try:
            search = cls(space_from_key(space["group"], space["K"], "state_dict['space']['group']"))
        except KeyError as err:
            raise ValueError(f"state_dict['space'] is missing the key {err.args[0]!r}") from err
        search.load_state_dict(state)
        return search

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore a :meth:`state_dict` exactly (settings included): the search then continues as if uninterrupted.

        The state must come from a search over an equal space (same group and ``K``); every field is
        validated (a ``ValueError`` names the bad one) and a failed load leaves the search unchanged.

        Examples
        --------
        >>> from symdesign.groups import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> S = SymmetrySpace(Dihedral(4), K=3)
        >>> a = SymmetrySearch(S, epsilon=0.5, seed=1); _ = a.step()
        >>> b = SymmetrySearch(S, seed=99); b.load_state_dict(a.state_dict())
        >>> [a.step() for _ in range(5)] == [b.step() for _ in range(5)]
        True
        """
        if not isinstance(state, dict):
            raise TypeError(f"state must be a dict from state_dict(), got {type(state).__name__}")
        try:
            legacy = state["format"] == LEGACY_FORMAT
            if state["format"] != FORMAT and not legacy:
                raise ValueError(f"state_dict format {state['format']!r} is not {FORMAT!r} (or {LEGACY_FORMAT!r})")
            for key, kind in (("space", dict), ("settings", dict), ("stats", dict), ("evaluations", dict),
                              ("history", list), ("window", list)):
                if not isinstance(state[key], kind):
                    raise TypeError(f"state_dict[{key!r}] must be a {kind.__name__}, got {type(state[key]).__name__}")
            space = state["space"]
            ours = {"group": self.space.group.key, "K": self.space.K}
            if dict(space) != ours:
                raise ValueError(f"state_dict is for the space {space}, not this search's {ours}")
            # a state from before presets holds the greedy rule's settings only
            saved = {**PRESETS["greedy"], "preset": "greedy", **state["settings"]} if legacy else state["settings"]
            settings = {key: saved[key] for key in self._settings()}
            parse = self.space.point
            start, current = load_field("start", parse, state["start"]), load_field("current", parse, state["current"])
            iteration = check_int(state["iteration"], "state_dict['iteration']", low=0)
            rng = rng_from_state(state["rng"], "state_dict['rng']")
            stats = load_field("stats", lambda d: {
                parse(name): load_stats(s, f"state_dict['stats'][{name!r}]", iteration) for name, s in d.items()},
                state["stats"])
            evaluations = load_field("evaluations", lambda d: {
                parse(name): load_evaluation(s, f"state_dict['evaluations'][{name!r}]", iteration)
                for name, s in d.items()}, state["evaluations"])
            history = load_field("history", load_history, state["history"], parse, start, current, iteration)
            window = load_field("window", load_window, state["window"], parse, iteration)
            if legacy:
                assigned, pending, duel = None, {}, Duel()
            else:
                assigned = load_field("assigned", lambda a: None if a is None else tuple(parse(name) for name in a),
                                  state["assigned"])
                pending = load_field("pending", load_pending, state["pending"], parse)
                duel = load_field("duel", Duel.from_dict, state["duel"], parse)
                allowed = assigned if assigned is not None else (current,)
                if assigned is not None and current not in assigned:
                    raise ValueError("state_dict['assigned'] must hold state_dict['current']")
                if any(p not in allowed for p in pending):
                    raise ValueError("state_dict['pending'] holds a point that state_dict['assigned'] does not")
            probe = SymmetrySearch(self.space)
            load_field("settings", probe._configure, settings)
            if len(window) > probe.trend_window:
                raise ValueError(f"state_dict['window'] holds {len(window)} rows, more than trend_window = "
                                 f"{probe.trend_window}")
        except KeyError as err:
            raise ValueError(f"state_dict is missing the key {err.args[0]!r}") from err
        self._configure(settings)
        self._rng = rng
        self._start, self._current, self._iteration = start, current, iteration
        self._stats, self._evaluations, self._history = stats, evaluations, history
        self._window, self._slope = window, trend_slope(window)
        self._assigned, self._pending, self._duel = assigned, pending, duel
