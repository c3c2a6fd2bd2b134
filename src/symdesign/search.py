"""The symmetry search of SARD (paper section 4.2, Algorithm 2; docs/search.md and docs/concepts.md).

:class:`SymmetrySearch` walks a :class:`~symdesign.lattice.SymmetrySpace`: it starts at the trivial group (no prior
on the symmetry), the learner trains on the current point for one iteration and :meth:`~SymmetrySearch.report` s
the mean return of the complete episodes of that batch, and :meth:`~SymmetrySearch.step` picks the next point
epsilon-greedily among the candidates (``Neighbor(current)``, the current point included) on the values ``V``.

Rules (documented, seedable, explicit):

* **Values** (``estimator``; the cost is in env steps beyond the training batches):

  - ``"latest"`` (cost 0): the paper's ``V(G)``, the latest mean return reported for ``G``. It goes stale while
    training raises every return.
  - ``"ema"`` (cost 0): an exponential moving average of the reports of ``G`` with bias correction, like Adam:
    ``m <- d m + (1 - d) r`` from ``m = 0`` and ``V = m / (1 - d ** count)``, so the first value is the first return.
  - ``"trend"`` (cost 0): the returns of ``G`` carried forward along the common training trend. The trend's slope
    ``b`` is the within-point least-squares slope of the last ``trend_window`` reports (how fast the return of one
    point rises with the iteration, pooled over points, :func:`trend_slope`); ``V(G)`` is the EMA of ``G``'s returns
    plus ``b`` times the iterations elapsed since them (:func:`trend_value`), so a value measured when the policy was
    worse is compared with a fresh one on the same footing.
  - ``"neighbours"`` (cost: ``evaluation_episodes`` complete episodes per candidate every ``evaluate_every``
    iterations): the published code's rule. :meth:`~SymmetrySearch.evaluation_due` names the candidates to evaluate
    with the current policy, the learner counts those steps and :meth:`~SymmetrySearch.report_evaluation` s each
    mean return; ``V`` is the bias-corrected EMA of a point's evaluations and the search moves only on an
    evaluation iteration, once every due evaluation is in. Any fresh estimate of a point's return under the current
    policy may be reported there (e.g. the critic's value at the initial state, which costs no env steps).

* **Unvisited candidates** (never valued) are *optimistic*: in the greedy branch an unvisited candidate counts as
  better than any visited one, so every neighbour is tried once before the search exploits. There is no
  accidental zero: a value is ``None`` until a return is reported.
* **Choice.** With probability ``epsilon`` the step explores: a candidate uniformly at random. Otherwise it is
  greedy: uniformly at random among the unvisited candidates if there are any, else among those of maximal value.
  Every random draw comes from one seeded ``numpy.random.Generator``; ``epsilon = 0`` is pure greedy and
  ``epsilon = 1`` uniform.
* **Ablations** (paper section 5), each one argument: ``candidates="subgroups"`` (the paper's unstructured
  ablation: every subgroup is a candidate, 10 for Dih_4; ``unstructured=True`` means the same),
  ``candidates="points"`` (every point of the K-midpoint space), ``K = 1, 3, 5`` (via
  :class:`~symdesign.lattice.SymmetrySpace`), ``fixed=True`` (no search: the start point is kept).

Examples
--------
>>> from symdesign.group import Dihedral
>>> from symdesign.lattice import SymmetrySpace
>>> G = Dihedral(4)
>>> search = SymmetrySearch(SymmetrySpace(G, K=1), epsilon=0.0, seed=0)
>>> reward = {"H_4": 0.0, "H_2": 1.0, "K_0": 2.0, "K_1": 0.5, "K_2": 0.5, "K_3": 0.5, "H_{2,0}": 3.0}
>>> for _ in range(12):
...     search.report(search.current, reward.get(search.current.name, -1.0))
...     _ = search.step()
>>> search.current
H_{2,0}
>>> search.summary().final, search.summary().points
(H_{2,0}, 9)
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .lattice import Point, SymmetrySpace
from .multispace import space_from_key
from .validation import check_flag, check_int, check_real, check_seed, rng_from_state, rng_state

__all__ = [
    "CANDIDATES",
    "ESTIMATORS",
    "SearchRecord",
    "SearchSummary",
    "SymmetrySearch",
    "ema_update",
    "ema_value",
    "epsilon_greedy",
    "greedy_pool",
    "summarize",
    "trend_slope",
    "trend_value",
]

#: The value estimators accepted by :class:`SymmetrySearch` (see the module docstring for their rules and costs).
ESTIMATORS = ("latest", "ema", "trend", "neighbours")

#: The candidate rules accepted by :class:`SymmetrySearch`: ``Neighbor(current)``, every subgroup, every point.
CANDIDATES = ("neighbours", "subgroups", "points")

_FORMAT = "symdesign.SymmetrySearch/2"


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
    >>> from symdesign.group import Dihedral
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
    >>> from symdesign.group import Dihedral
    >>> H = Dihedral(4).trivial
    >>> SearchSummary(1, ((H, 3),), 0, 0, H).held
    ((H_4, 3),)
    """

    points: int
    held: tuple[tuple[Point, int], ...]
    switches: int
    settled_at: int
    final: Point


# ----------------------------------------------------------------------------------------------------------------
# small pure helpers


def _check_choice(value: object, name: str, choices: tuple[str, ...]) -> str:
    """Validate a name among ``choices``.

    Examples
    --------
    >>> _check_choice("ema", "estimator", ESTIMATORS)
    'ema'
    """
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {choices}, got {value!r}")
    return value


def _check_reward(mean_reward: object, name: str = "mean_reward") -> float:
    """Validate a reported mean return: a finite real number (a 0-d array or tensor is accepted).

    Examples
    --------
    >>> _check_reward(np.float32(1.5))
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


def _sorted_points(points: Sequence[Point] | frozenset[Point]) -> tuple[Point, ...]:
    """The points in the deterministic candidate order: by :attr:`name`.

    Examples
    --------
    >>> from symdesign.group import Dihedral
    >>> G = Dihedral(2)
    >>> _sorted_points([G.whole, G.trivial])
    (H_2, H_{1,0})
    """
    return tuple(sorted(points, key=lambda p: p.name))


def ema_update(m: float, reward: float, decay: float) -> float:
    """One step of the exponential moving average from a zero start: ``decay * m + (1 - decay) * reward``.

    Parameters
    ----------
    m : float
        The uncorrected average so far (``0.0`` before any reward).
    reward : float
        The new reward.
    decay : float
        ``d`` in ``(0, 1)``.

    Returns
    -------
    float

    Examples
    --------
    >>> ema_update(0.0, 2.0, 0.9)
    0.2
    """
    return decay * m + (1.0 - decay) * reward


def ema_value(m: float, count: int, decay: float) -> float:
    """The bias-corrected average ``m / (1 - decay ** count)`` (like Adam); ``count >= 1`` rewards seen.

    Examples
    --------
    >>> ema_value(ema_update(0.0, 2.0, 0.9), 1, 0.9)
    2.0
    """
    return m / (1.0 - decay**count)


def trend_slope(window: Sequence[tuple[int, Point, float]]) -> float:
    """The common training trend: the least-squares slope of the return against the iteration, within points.

    Each point's returns are centred on their own means (the point's quality drops out), and one slope is fitted to
    all points together: ``b = sum (t - mean_p t)(r - mean_p r) / sum (t - mean_p t) ** 2``. If no point has two
    reports at different iterations, the slope of all the returns together is used; ``0.0`` if that is undefined too.

    Parameters
    ----------
    window : sequence of (iteration, point, return)
        The recent reports.

    Returns
    -------
    float

    Examples
    --------
    >>> from symdesign.group import Dihedral
    >>> G = Dihedral(4); a, b = G.trivial, G.subgroup("K_0")
    >>> trend_slope([(0, a, 0.0), (1, a, 1.0), (2, b, 10.0), (3, b, 11.0)])  # each point rises 1 per iteration
    1.0
    >>> trend_slope([(0, a, 0.0), (1, b, 2.0)]), trend_slope([(0, a, 5.0)])  # pooled, then undefined
    (2.0, 0.0)
    """
    if len(window) < 2:
        return 0.0
    groups: dict[Point, list[tuple[float, float]]] = {}
    for t, p, r in window:
        groups.setdefault(p, []).append((float(t), r))
    within = [np.asarray(rows) for rows in groups.values()]
    slope = _centred_slope([rows[:, 0] - rows[:, 0].mean() for rows in within],
                           [rows[:, 1] - rows[:, 1].mean() for rows in within])
    if slope is not None:
        return slope
    pooled = np.asarray([(float(t), r) for t, _, r in window])
    slope = _centred_slope([pooled[:, 0] - pooled[:, 0].mean()], [pooled[:, 1] - pooled[:, 1].mean()])
    return 0.0 if slope is None else slope


def _centred_slope(ts: Sequence[np.ndarray], rs: Sequence[np.ndarray]) -> float | None:
    """``sum t r / sum t ** 2`` over centred iterations ``ts`` and returns ``rs``; ``None`` if ``sum t ** 2 == 0``.

    Examples
    --------
    >>> _centred_slope([np.array([-1.0, 1.0])], [np.array([-2.0, 2.0])])
    2.0
    """
    den = sum(float(t @ t) for t in ts)
    return None if den == 0.0 else sum(float(t @ r) for t, r in zip(ts, rs)) / den


def trend_value(mean_return: float, mean_iteration: float, slope: float, iteration: int) -> float:
    """A point's return carried forward to ``iteration`` along the trend: ``mean_return + slope (iteration -
    mean_iteration)``.

    Examples
    --------
    >>> trend_value(10.0, 4.0, 0.5, 10)  # measured around iteration 4, the trend has risen 3 since
    13.0
    """
    return mean_return + slope * (iteration - mean_iteration)


def greedy_pool(values: Sequence[float | None]) -> tuple[int, ...]:
    """The indices the greedy branch picks from: the unvisited (``None``) ones if any, else those of maximal value.

    This is the explicit unvisited rule: an unvisited candidate counts as better than any visited one.

    Examples
    --------
    >>> greedy_pool([1.0, None, 3.0, None])
    (1, 3)
    >>> greedy_pool([1.0, 3.0, 3.0])
    (1, 2)
    """
    unvisited = tuple(i for i, v in enumerate(values) if v is None)
    if unvisited:
        return unvisited
    best = max(values)  # type: ignore[type-var]
    return tuple(i for i, v in enumerate(values) if v == best)


def epsilon_greedy(rng: np.random.Generator, values: Sequence[float | None], epsilon: float) -> int:
    """The index of the chosen candidate: uniform with probability ``epsilon``, else uniform over :func:`greedy_pool`.

    It always draws one uniform for the branch and one integer for the pick, so the generator advances the same way
    whatever the values.

    Examples
    --------
    >>> epsilon_greedy(np.random.default_rng(0), [1.0, 5.0, 2.0], epsilon=0.0)
    1
    """
    if not values:
        raise ValueError("values must be non-empty")
    explore = rng.random() < epsilon
    pool = tuple(range(len(values))) if explore else greedy_pool(values)
    return pool[int(rng.integers(len(pool)))]


def summarize(history: Sequence[SearchRecord]) -> SearchSummary:
    """Search statistics of a :attr:`SymmetrySearch.history`: distinct points, iterations held per point, switches.

    Every record counts as one iteration held (the last one is the point being trained on now).

    Examples
    --------
    >>> from symdesign.group import Dihedral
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


# ----------------------------------------------------------------------------------------------------------------


class SymmetrySearch:
    """Epsilon-greedy local search over a K-midpoint symmetry space (the paper's Algorithm 2, section 4.2).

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
        How a point is valued (see the module docstring): the paper's latest return, a bias-corrected EMA, the
        trend-carried EMA (no extra env steps), or fresh evaluations of every candidate (the published code's rule).
    ema_decay : float
        ``d`` of the EMAs of ``"ema"``, ``"trend"`` and ``"neighbours"``, strictly between 0 and 1.
    candidates : {"neighbours", "subgroups", "points"}
        What :meth:`step` chooses from: ``Neighbor(current)``, every subgroup of the group (the paper's unstructured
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

    Attributes
    ----------
    space : SymmetrySpace
    epsilon, estimator, ema_decay, candidate_rule, fixed, trend_window, evaluate_every, evaluation_episodes
        The settings above (``candidate_rule`` is the ``candidates`` argument).

    Notes
    -----
    An unvisited candidate counts as better than any visited one in the greedy branch (see the module docstring);
    ties are broken uniformly at random. The start is recorded in :attr:`history` as iteration 0. A report belongs
    to the current :attr:`iteration` (the number of steps so far).

    Examples
    --------
    >>> from symdesign.group import Dihedral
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
        epsilon: float = 0.01,
        seed: int | None = 0,
        start: Point | None = None,
        estimator: str = "latest",
        ema_decay: float = 0.9,
        candidates: str = "neighbours",
        unstructured: bool = False,
        fixed: bool = False,
        trend_window: int = 100,
        evaluate_every: int = 1,
        evaluation_episodes: int = 20,
    ) -> None:
        if not isinstance(space, SymmetrySpace):
            raise TypeError(f"space must be a SymmetrySpace, got {type(space).__name__}")
        self.space = space
        candidates = _check_choice(candidates, "candidates", CANDIDATES)
        if check_flag(unstructured, "unstructured"):
            if candidates not in ("neighbours", "subgroups"):
                raise ValueError(f"unstructured=True means candidates='subgroups'; got candidates={candidates!r}")
            candidates = "subgroups"
        self._configure({"epsilon": epsilon, "estimator": estimator, "ema_decay": ema_decay, "candidates": candidates,
                         "fixed": fixed, "trend_window": trend_window, "evaluate_every": evaluate_every,
                         "evaluation_episodes": evaluation_episodes})
        self._rng = np.random.default_rng(check_seed(seed))
        start = space.group.trivial if start is None else space.check_point(start, "start")
        self._start: Point = start
        self._current: Point = start
        self._iteration = 0
        # training reports per point: (count, latest, uncorrected EMA of the return, uncorrected EMA of the iteration)
        self._stats: dict[Point, tuple[int, float, float, float]] = {}
        # evaluations per point ("neighbours"): (count, latest, uncorrected EMA, iteration of the latest)
        self._evaluations: dict[Point, tuple[int, float, float, int]] = {}
        # the last trend_window training reports (iteration, point, return) and their trend slope
        self._window: list[tuple[int, Point, float]] = []
        self._slope = 0.0
        self._history: list[SearchRecord] = [SearchRecord(0, start, None)]

    def _configure(self, settings: Mapping[str, object]) -> None:
        epsilon = check_real(settings["epsilon"], "epsilon", low=0, high=1)
        estimator = _check_choice(settings["estimator"], "estimator", ESTIMATORS)
        ema_decay = check_real(settings["ema_decay"], "ema_decay", low=0, high=1, low_open=True, high_open=True)
        candidates = _check_choice(settings["candidates"], "candidates", CANDIDATES)
        fixed = check_flag(settings["fixed"], "fixed")
        trend_window = check_int(settings["trend_window"], "trend_window", low=2)
        evaluate_every = check_int(settings["evaluate_every"], "evaluate_every", low=1)
        evaluation_episodes = check_int(settings["evaluation_episodes"], "evaluation_episodes", low=1)
        if candidates != "neighbours" and fixed:
            raise ValueError(f"candidates={candidates!r} (unstructured) and fixed are exclusive ablations; "
                             "set at most one of them")
        self.epsilon, self.estimator, self.ema_decay = epsilon, estimator, ema_decay
        self.candidate_rule, self.fixed, self.trend_window = candidates, fixed, trend_window
        self.evaluate_every, self.evaluation_episodes = evaluate_every, evaluation_episodes

    def _settings(self) -> dict[str, Any]:
        return {
            "epsilon": self.epsilon,
            "estimator": self.estimator,
            "ema_decay": self.ema_decay,
            "candidates": self.candidate_rule,
            "fixed": self.fixed,
            "trend_window": self.trend_window,
            "evaluate_every": self.evaluate_every,
            "evaluation_episodes": self.evaluation_episodes,
        }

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
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), unstructured=True).candidate_rule
        'subgroups'
        """
        return self.candidate_rule != "neighbours"

    @property
    def current(self) -> Point:
        """The current point: the one the learner should train on now.

        Examples
        --------
        >>> from symdesign.group import Dihedral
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
        >>> from symdesign.group import Dihedral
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
        >>> from symdesign.group import Dihedral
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
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); s.history
        [SearchRecord(iteration=0, point=H_4, value=None)]
        """
        return list(self._history)

    def summary(self) -> SearchSummary:
        """:func:`summarize` of :attr:`history`: distinct points, iterations held per point, switches.

        Examples
        --------
        >>> from symdesign.group import Dihedral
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
        >>> from symdesign.group import Dihedral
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
        if self.candidate_rule == "subgroups":
            return _sorted_points(self.space.group.subgroups())
        if self.candidate_rule == "points":
            return _sorted_points(self.space.points)
        return _sorted_points(self.space.neighbors(self._current))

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
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1))
        >>> s.report(s.current, 2.5); s.report(s.current, 1.0); s.value(s.current)
        1.0
        """
        point = self.space.check_point(point, "point")
        r = _check_reward(mean_reward)
        count, _, m, mt = self._stats.get(point, (0, 0.0, 0.0, 0.0))
        d = self.ema_decay
        self._stats[point] = (count + 1, r, ema_update(m, r, d), ema_update(mt, float(self._iteration), d))
        self._window = [*self._window, (self._iteration, point, r)][-self.trend_window:]
        self._slope = trend_slope(self._window)

    def evaluation_due(self) -> tuple[Point, ...]:
        """The candidates the learner must evaluate now (``"neighbours"`` only), before :meth:`step`.

        On an evaluation iteration (``iteration % evaluate_every == 0``) these are the candidates not yet evaluated
        in it; otherwise, and for the other estimators or ``fixed``, none. The learner runs
        :attr:`evaluation_episodes` complete episodes of its current policy under each, counts their steps in its
        budget, and passes each mean return to :meth:`report_evaluation`.

        Examples
        --------
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4)
        >>> s = SymmetrySearch(SymmetrySpace(G, K=1), estimator="neighbours", start=G.subgroup("K_0"))
        >>> s.evaluation_due()
        (H_4, H_{2,0}, K_0)
        >>> s.report_evaluation(G.trivial, 1.0); s.evaluation_due()
        (H_{2,0}, K_0)
        """
        if self.estimator != "neighbours" or self.fixed or self._iteration % self.evaluate_every:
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
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1), estimator="neighbours")
        >>> s.report_evaluation(s.current, 3.0); s.value(s.current)
        3.0
        """
        if self.estimator != "neighbours":
            raise ValueError(f"report_evaluation needs estimator='neighbours', not {self.estimator!r}")
        point = self.space.check_point(point, "point")
        r = _check_reward(mean_reward)
        count, _, m, _ = self._evaluations.get(point, (0, 0.0, 0.0, 0))
        self._evaluations[point] = (count + 1, r, ema_update(m, r, self.ema_decay), self._iteration)

    def value(self, point: Point) -> float | None:
        """The current value of ``point`` under the estimator, ``None`` if it was never valued.

        Examples
        --------
        >>> from symdesign.group import Dihedral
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
        if self.estimator == "neighbours":
            evaluation = self._evaluations.get(point)
            return None if evaluation is None else ema_value(evaluation[2], evaluation[0], self.ema_decay)
        stats = self._stats.get(point)
        if stats is None:
            return None
        count, latest, m, mt = stats
        if self.estimator == "latest":
            return latest
        mean = ema_value(m, count, self.ema_decay)
        if self.estimator == "ema":
            return mean
        return trend_value(mean, ema_value(mt, count, self.ema_decay), self._slope, self._iteration)

    def visit_count(self, point: Point) -> int:
        """How many training returns were reported for ``point``.

        Examples
        --------
        >>> from symdesign.group import Dihedral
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
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4); s = SymmetrySearch(SymmetrySpace(G, K=1))
        >>> s.report(G.trivial, 1.0); s.report(G.subgroup("K_0"), 3.0); s.best()
        K_0
        """
        valued = self._evaluations if self.estimator == "neighbours" else self._stats
        visited = _sorted_points(list(valued))
        if not visited:
            return None
        return max(visited, key=lambda p: self.value(p))  # max keeps the first of equal values

    def step(self) -> Point:
        """Choose the next point epsilon-greedily among :meth:`candidates`, make it current, record it and return it.

        With ``estimator="neighbours"`` every :meth:`evaluation_due` must be reported first (a ``RuntimeError``
        otherwise), and between evaluation iterations the step keeps the current point.

        Examples
        --------
        >>> from symdesign.group import Dihedral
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
        if self.estimator == "neighbours" and self._iteration % self.evaluate_every:
            candidates: tuple[Point, ...] = (self._current,)
            values = [self.value(self._current)]
            index = 0
        else:
            candidates = self.candidates()
            values = [self.value(p) for p in candidates]
            index = epsilon_greedy(self._rng, values, self.epsilon)
        self._current = candidates[index]
        self._iteration += 1
        self._history.append(SearchRecord(self._iteration, self._current, values[index]))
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
        >>> from symdesign.group import Dihedral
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
            "format": _FORMAT,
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
        }

    @classmethod
    def from_state_dict(cls, state: dict[str, Any]) -> SymmetrySearch:
        """A search rebuilt from a :meth:`state_dict` alone: its space (the group key and ``K``) is read from the state.

        Examples
        --------
        >>> from symdesign.group import Dihedral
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
        >>> from symdesign.group import Dihedral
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
            if state["format"] != _FORMAT:
                raise ValueError(f"state_dict format {state['format']!r} is not {_FORMAT!r}")
            for key, kind in (("space", dict), ("settings", dict), ("stats", dict), ("evaluations", dict),
                              ("history", list), ("window", list)):
                if not isinstance(state[key], kind):
                    raise TypeError(f"state_dict[{key!r}] must be a {kind.__name__}, got {type(state[key]).__name__}")
            space = state["space"]
            ours = {"group": self.space.group.key, "K": self.space.K}
            if dict(space) != ours:
                raise ValueError(f"state_dict is for the space {space}, not this search's {ours}")
            settings = {key: state["settings"][key] for key in self._settings()}
            parse = self.space.point
            start, current = _field("start", parse, state["start"]), _field("current", parse, state["current"])
            iteration = check_int(state["iteration"], "state_dict['iteration']", low=0)
            rng = rng_from_state(state["rng"], "state_dict['rng']")
            stats = _field("stats", lambda d: {parse(name): _load_stats(s, f"state_dict['stats'][{name!r}]", iteration)
                                               for name, s in d.items()}, state["stats"])
            evaluations = _field("evaluations", lambda d: {
                parse(name): _load_evaluation(s, f"state_dict['evaluations'][{name!r}]", iteration)
                for name, s in d.items()}, state["evaluations"])
            history = _field("history", _load_history, state["history"], parse, start, current, iteration)
            window = _field("window", _load_window, state["window"], parse, iteration)
            probe = SymmetrySearch(self.space)
            _field("settings", probe._configure, settings)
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


# ----------------------------------------------------------------------------------------------------------------
# loading a state_dict: each helper validates one field and names it


def _field(key: str, load: Any, *args: Any) -> Any:
    """``load(*args)`` for the field ``state_dict[key]``: any malformed value is a ``ValueError`` or ``TypeError``
    naming the field (a missing key inside it too).

    Examples
    --------
    >>> _field("iteration", int, "x")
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


def _load_stats(s: Mapping[str, Any], name: str, iteration: int) -> tuple[int, float, float, float]:
    """One point's training statistics from a state dict.

    Examples
    --------
    >>> _load_stats({"count": 1, "latest": 2.0, "ema": 0.2, "ema_iteration": 0.0}, "s", 0)
    (1, 2.0, 0.2, 0.0)
    """
    return (check_int(s["count"], f"{name}['count']", low=1), check_real(s["latest"], f"{name}['latest']"),
            check_real(s["ema"], f"{name}['ema']"),
            check_real(s["ema_iteration"], f"{name}['ema_iteration']", low=0, high=iteration))


def _load_evaluation(s: Mapping[str, Any], name: str, iteration: int) -> tuple[int, float, float, int]:
    """One point's evaluation statistics from a state dict.

    Examples
    --------
    >>> _load_evaluation({"count": 1, "latest": 2.0, "ema": 0.2, "iteration": 0}, "e", 0)
    (1, 2.0, 0.2, 0)
    """
    return (check_int(s["count"], f"{name}['count']", low=1), check_real(s["latest"], f"{name}['latest']"),
            check_real(s["ema"], f"{name}['ema']"), check_int(s["iteration"], f"{name}['iteration']", low=0,
                                                              high=iteration))


def _load_history(rows: Sequence[Sequence[Any]], parse: Any, start: Point, current: Point,
                  iteration: int) -> list[SearchRecord]:
    """The history from its state-dict rows: iterations ``0, 1, ..., iteration``, from ``start`` to ``current``.

    Examples
    --------
    >>> from symdesign.group import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> S = SymmetrySpace(Dihedral(4), K=1); H = S.group.trivial
    >>> _load_history([[0, "H_4", None]], S.point, H, H, 0)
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


def _load_window(rows: Sequence[Sequence[Any]], parse: Any, iteration: int) -> list[tuple[int, Point, float]]:
    """The trend window from its state-dict rows: iterations non-decreasing, none after ``iteration``.

    Examples
    --------
    >>> from symdesign.group import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> _load_window([[0, "H_4", 1.5]], SymmetrySpace(Dihedral(4), K=1).point, 0)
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
