"""The search's rules, one registry entry each: value estimators, candidate rules and the epsilon-greedy choice.

This module is the extension point of :mod:`symdesign.search`. :class:`~symdesign.search.SymmetrySearch` looks every
rule up by name and never names one itself, so a new rule is its functions here plus one registry entry:

* an **estimator** is an :class:`Estimator` in :data:`ESTIMATOR_REGISTRY`: a function from one point's statistics
  (its training reports, or its fresh evaluations when ``evaluates``) and a :class:`ValueContext` to its value;
* a **candidate rule** is a function ``(space, current) -> points`` in :data:`CANDIDATE_RULES`.

The estimators (the cost is in env steps beyond the training batches):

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
  iterations): the published code's rule. The search names the candidates to evaluate with the current policy, the
  learner counts those steps and reports each mean return; ``V`` is the bias-corrected EMA of a point's evaluations
  and the search moves only on an evaluation iteration, once every due evaluation is in.

The candidate rules: ``"neighbours"`` (``Neighbor(current)`` in the K-midpoint space, SARD), ``"subgroups"`` (every
subgroup, the paper's unstructured ablation) and ``"points"`` (every point of the space).

Names are spelt once: :data:`SPELLINGS` maps the other spelling (``"neighbors"``, as in
:meth:`~symdesign.lattice.SymmetrySpace.neighbors`) to the canonical ``"neighbours"``, which
:func:`canonical_choice` returns and every ``state_dict`` stores.

Examples
--------
>>> ESTIMATORS, CANDIDATES
(('latest', 'ema', 'trend', 'neighbours'), ('neighbours', 'subgroups', 'points'))
>>> canonical_choice("neighbors", "estimator", ESTIMATORS)
'neighbours'
>>> ESTIMATOR_REGISTRY["ema"].value((2, 1.0, 1.5, 0.5), ValueContext(ema_decay=0.5, slope=0.0, iteration=2))
2.0
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..validation import check_real

if TYPE_CHECKING:
    from ..lattice import Point, SymmetrySpace

__all__ = [
    "CANDIDATES",
    "CANDIDATE_RULES",
    "ESTIMATORS",
    "ESTIMATOR_REGISTRY",
    "NEIGHBOURS",
    "SPELLINGS",
    "Estimator",
    "EvaluationStats",
    "ReportStats",
    "ValueContext",
    "canonical_choice",
    "ema_estimate",
    "ema_update",
    "ema_value",
    "epsilon_greedy",
    "evaluation_estimate",
    "greedy_pool",
    "latest_estimate",
    "trend_estimate",
    "trend_slope",
    "trend_value",
]

#: One point's training reports: ``(count, latest return, uncorrected EMA of the return, uncorrected EMA of the
#: iteration)``.
ReportStats = tuple[int, float, float, float]

#: One point's fresh evaluations: ``(count, latest, uncorrected EMA, iteration of the latest)``.
EvaluationStats = tuple[int, float, float, int]

#: The canonical name of the lattice's neighbours, as an estimator and as a candidate rule.
NEIGHBOURS = "neighbours"

#: Other spellings accepted wherever a string names a rule, and the canonical name each one means.
SPELLINGS: dict[str, str] = {"neighbors": NEIGHBOURS}


# ----------------------------------------------------------------------------------------------------------------
# the moving averages and the trend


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
    >>> from symdesign.groups import Dihedral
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


# ----------------------------------------------------------------------------------------------------------------
# the estimators: one value function each, and the registry


@dataclass(frozen=True)
class ValueContext:
    """What an estimator may read besides the point's own statistics: the search's settings and trend, now.

    Parameters
    ----------
    ema_decay : float
        ``d`` of the EMAs, in ``(0, 1)``.
    slope : float
        The current :func:`trend_slope` of the search's window.
    iteration : int
        The search's current iteration.
    bias_correction : bool
        Whether an EMA is divided by ``1 - d ** count`` (Adam's correction); without it an EMA starts from 0, as the
        published code's does.

    Examples
    --------
    >>> ValueContext(ema_decay=0.9, slope=0.0, iteration=3).iteration
    3
    """

    ema_decay: float
    slope: float
    iteration: int
    bias_correction: bool = True


def _ema(m: float, count: int, context: ValueContext) -> float:
    """An EMA's value under the context: bias-corrected (:func:`ema_value`) or from 0 as it stands.

    Examples
    --------
    >>> _ema(0.25, 1, ValueContext(0.75, 0.0, 0)), _ema(0.25, 1, ValueContext(0.75, 0.0, 0, bias_correction=False))
    (1.0, 0.25)
    """
    return ema_value(m, count, context.ema_decay) if context.bias_correction else m


def latest_estimate(stats: ReportStats, context: ValueContext) -> float:
    """``"latest"``: the latest return reported for the point (the paper's ``V(G)``).

    Examples
    --------
    >>> latest_estimate((2, 1.5, 0.3, 0.1), ValueContext(0.9, 0.0, 2))
    1.5
    """
    return stats[1]


def ema_estimate(stats: ReportStats, context: ValueContext) -> float:
    """``"ema"``: the bias-corrected EMA of the point's reported returns (:func:`ema_value`).

    Examples
    --------
    >>> ema_estimate((1, 4.0, 2.0, 0.0), ValueContext(0.5, 0.0, 1))
    4.0
    """
    return _ema(stats[2], stats[0], context)


def trend_estimate(stats: ReportStats, context: ValueContext) -> float:
    """``"trend"``: the EMA of the point's returns carried forward to now along the trend (:func:`trend_value`).

    Examples
    --------
    >>> trend_estimate((1, 4.0, 2.0, 1.0), ValueContext(0.5, slope=1.0, iteration=5))  # reported at iteration 2
    7.0
    """
    count, _, m, mt = stats
    d = context.ema_decay
    return trend_value(_ema(m, count, context), ema_value(mt, count, d), context.slope, context.iteration)


def evaluation_estimate(evaluation: EvaluationStats, context: ValueContext) -> float:
    """``"neighbours"``: the bias-corrected EMA of the point's fresh evaluations.

    Examples
    --------
    >>> evaluation_estimate((1, 3.0, 0.3, 0), ValueContext(0.9, 0.0, 0))
    3.0
    """
    return _ema(evaluation[2], evaluation[0], context)


@dataclass(frozen=True)
class Estimator:
    """A value estimator of the search: how a point's statistics become its value.

    Parameters
    ----------
    value : callable
        ``value(stats, context) -> float`` for a point with statistics: its :data:`ReportStats`, or its
        :data:`EvaluationStats` when ``evaluates``; a point without them has the value ``None`` (unvisited).
    evaluates : bool
        Whether the estimator values fresh evaluations: the search then asks the learner to evaluate every candidate
        each ``evaluate_every`` iterations (``evaluation_due``) and moves only on those iterations.

    Examples
    --------
    >>> ESTIMATOR_REGISTRY["neighbours"].evaluates, ESTIMATOR_REGISTRY["trend"].evaluates
    (True, False)
    """

    value: Callable[..., float]
    evaluates: bool = False


#: Every estimator by its canonical name (see the module docstring for their rules and costs). A new estimator is its
#: value function above and one entry here.
ESTIMATOR_REGISTRY: dict[str, Estimator] = {
    "latest": Estimator(latest_estimate),
    "ema": Estimator(ema_estimate),
    "trend": Estimator(trend_estimate),
    NEIGHBOURS: Estimator(evaluation_estimate, evaluates=True),
}

#: The value estimators accepted by :class:`~symdesign.search.SymmetrySearch`, by canonical name.
ESTIMATORS: tuple[str, ...] = tuple(ESTIMATOR_REGISTRY)


# ----------------------------------------------------------------------------------------------------------------
# the candidate rules


def _neighbours(space: SymmetrySpace, current: Point) -> Iterable[Point]:
    """``Neighbor(current)`` in the K-midpoint space, ``current`` included (SARD).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> G = Dihedral(4); sorted(p.name for p in _neighbours(SymmetrySpace(G, K=1), G.subgroup("K_0")))
    ['H_4', 'H_{2,0}', 'K_0']
    """
    return space.neighbors(current)


def _subgroups(space: SymmetrySpace, current: Point) -> Iterable[Point]:
    """Every subgroup of the group (the paper's unstructured ablation).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> S = SymmetrySpace(Dihedral(4), K=3); len(tuple(_subgroups(S, S.group.trivial)))
    10
    """
    return space.group.subgroups()


def _points(space: SymmetrySpace, current: Point) -> Iterable[Point]:
    """Every point of the K-midpoint space.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> from symdesign.lattice import SymmetrySpace
    >>> S = SymmetrySpace(Dihedral(4), K=3); len(tuple(_points(S, S.group.trivial)))
    40
    """
    return space.points


#: Every candidate rule by its canonical name: ``rule(space, current)`` gives the points a step chooses from (in any
#: order; the search sorts them by name). A new rule is its function above and one entry here.
CANDIDATE_RULES: dict[str, Callable[[SymmetrySpace, Point], Iterable[Point]]] = {
    NEIGHBOURS: _neighbours,
    "subgroups": _subgroups,
    "points": _points,
}

#: The candidate rules accepted by :class:`~symdesign.search.SymmetrySearch`: ``Neighbor(current)``, every subgroup,
#: every point.
CANDIDATES: tuple[str, ...] = tuple(CANDIDATE_RULES)


def canonical_choice(value: object, name: str, choices: Sequence[str]) -> str:
    """The canonical name of the rule ``value`` among ``choices``, any spelling of :data:`SPELLINGS` accepted.

    Parameters
    ----------
    value : str
        A rule's name as given (``"neighbors"`` and ``"neighbours"`` name the same rule).
    name : str
        The argument's name, for the error.
    choices : sequence of str
        The canonical names accepted, e.g. :data:`ESTIMATORS` or :data:`CANDIDATES`.

    Returns
    -------
    str
        The canonical name.

    Raises
    ------
    ValueError
        If ``value`` is not a string naming one of ``choices``.

    Examples
    --------
    >>> canonical_choice("neighbors", "candidates", CANDIDATES), canonical_choice("ema", "estimator", ESTIMATORS)
    ('neighbours', 'ema')
    >>> canonical_choice("best", "estimator", ESTIMATORS)
    Traceback (most recent call last):
    ...
    ValueError: estimator must be one of ('latest', 'ema', 'trend', 'neighbours'), got 'best'
    """
    canonical = SPELLINGS.get(value, value) if isinstance(value, str) else None
    if canonical not in choices:
        raise ValueError(f"{name} must be one of {tuple(choices)}, got {value!r}")
    return canonical  # type: ignore[return-value]


# ----------------------------------------------------------------------------------------------------------------
# the choice rule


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
    >>> epsilon_greedy(np.random.default_rng(0), [float("nan"), 1.0], epsilon=0.0)
    Traceback (most recent call last):
    ...
    ValueError: values[0] must be a finite real number, got nan
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    if isinstance(values, (str, bytes)) or not isinstance(values, Sequence):
        raise TypeError(f"values must be a list or tuple of numbers or None, got {type(values).__name__}")
    if not values:
        raise ValueError("values must be non-empty")
    for i, v in enumerate(values):
        if v is not None:
            check_real(v, f"values[{i}]", finite=False)  # -inf and inf order; NaN would empty the greedy pool
    epsilon = check_real(epsilon, "epsilon", low=0.0, high=1.0)
    explore = rng.random() < epsilon
    pool = tuple(range(len(values))) if explore else greedy_pool(values)
    return pool[int(rng.integers(len(pool)))]
