"""The symmetry search of SARD (paper section 4.2, Algorithm 2; SPEC.md sections 2 and 6).

:class:`SymmetrySearch` walks a :class:`~symdesign.lattice.SymmetrySpace`: it starts at the trivial group (no prior
on the symmetry), the learner trains on the current point for one iteration and :meth:`~SymmetrySearch.report` s
the mean episode reward of that batch, and :meth:`~SymmetrySearch.step` picks the next point epsilon-greedily among
``Neighbor(current)`` (the current point included) on the values ``V``.

Rules (documented, seedable, explicit):

* **Values.** ``estimator="latest"`` is the paper's ``V(G)``: the latest mean episode reward reported for ``G``.
  ``estimator="ema"`` is an exponential moving average with bias correction, like Adam:
  ``m <- d m + (1 - d) r`` from ``m = 0``, and ``V = m / (1 - d ** count)``, so the first value is the first reward
  (the published code averaged from a zero start with no correction, which biases unvisited-looking points low).
* **Unvisited candidates** (never reported) are *optimistic*: in the greedy branch an unvisited candidate counts as
  better than any visited one, so every neighbour is tried once before the search exploits. There is no
  accidental zero: a value is ``None`` until a reward is reported.
* **Choice.** With probability ``epsilon`` the step explores: a candidate uniformly at random. Otherwise it is
  greedy: uniformly at random among the unvisited candidates if there are any, else among those of maximal value.
  Every random draw comes from one seeded ``numpy.random.Generator``; ``epsilon = 0`` is pure greedy and
  ``epsilon = 1`` uniform.
* **Ablations** (paper section 5), each one argument: ``unstructured=True`` (the candidates are every point of the
  space), ``K = 1, 3, 5`` (via :class:`~symdesign.lattice.SymmetrySpace`), ``fixed=True`` (no search: the start
  point is kept).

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
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .group import Dihedral
from .lattice import Point, SymmetrySpace

__all__ = ["ESTIMATORS", "SearchRecord", "SymmetrySearch", "ema_update", "ema_value", "epsilon_greedy", "greedy_pool"]

#: The value estimators accepted by :class:`SymmetrySearch`.
ESTIMATORS = ("latest", "ema")

_FORMAT = "symdesign.SymmetrySearch/1"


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
        Its value at the moment it was chosen (``None`` if it had never been reported).

    Examples
    --------
    >>> from symdesign.group import Dihedral
    >>> SearchRecord(0, Dihedral(4).trivial, None)
    SearchRecord(iteration=0, point=H_4, value=None)
    """

    iteration: int
    point: Point
    value: float | None


# ----------------------------------------------------------------------------------------------------------------
# small pure helpers


def _check_real(x: object, name: str) -> float:
    """``float(x)`` for a real number (not a bool); a ``TypeError`` naming ``name`` otherwise.

    >>> _check_real(0.5, "epsilon")
    0.5
    """
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {x!r} of type {type(x).__name__}")
    return float(x)


def _check_epsilon(epsilon: object) -> float:
    """Validate the exploration rate, a number in ``[0, 1]``.

    >>> _check_epsilon(0.01)
    0.01
    """
    eps = _check_real(epsilon, "epsilon")
    if not 0.0 <= eps <= 1.0:
        raise ValueError(f"epsilon must lie in [0, 1], got {eps}")
    return eps


def _check_decay(ema_decay: object) -> float:
    """Validate the EMA decay, a number strictly between 0 and 1.

    >>> _check_decay(0.9)
    0.9
    """
    d = _check_real(ema_decay, "ema_decay")
    if not 0.0 < d < 1.0:
        raise ValueError(f"ema_decay must lie strictly between 0 and 1, got {d}")
    return d


def _check_estimator(estimator: object) -> str:
    """Validate the value estimator's name.

    >>> _check_estimator("ema")
    'ema'
    """
    if not isinstance(estimator, str) or estimator not in ESTIMATORS:
        raise ValueError(f"estimator must be one of {ESTIMATORS}, got {estimator!r}")
    return estimator


def _check_flag(flag: object, name: str) -> bool:
    """Validate a boolean switch.

    >>> _check_flag(np.bool_(True), "fixed")
    True
    """
    if not isinstance(flag, (bool, np.bool_)):
        raise TypeError(f"{name} must be a bool, got {flag!r} of type {type(flag).__name__}")
    return bool(flag)


def _check_seed(seed: object) -> int | None:
    """Validate the seed: ``None`` (fresh OS entropy) or an int ``>= 0``.

    >>> _check_seed(3)
    3
    """
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed must be None or an int >= 0, got {seed!r} of type {type(seed).__name__}")
    if seed < 0:
        raise ValueError(f"seed must be None or an int >= 0, got {seed}")
    return int(seed)


def _check_reward(mean_reward: object) -> float:
    """Validate a reported mean reward: a finite real number (a 0-d array or tensor is accepted).

    >>> _check_reward(np.float32(1.5))
    1.5
    """
    if isinstance(mean_reward, (bool, np.bool_, str, bytes)):
        raise TypeError(f"mean_reward must be a real number, got {mean_reward!r}")
    if not isinstance(mean_reward, numbers.Real) and tuple(getattr(mean_reward, "shape", (None,))) != ():
        raise TypeError(f"mean_reward must be a real number, got {type(mean_reward).__name__}")
    try:
        r = float(mean_reward)  # type: ignore[arg-type]
    except (TypeError, ValueError) as err:
        raise TypeError(f"mean_reward must be a real number, got {type(mean_reward).__name__}") from err
    if not math.isfinite(r):
        raise ValueError(f"mean_reward must be finite, got {r}")
    return r


def _sorted_points(points: Sequence[Point] | frozenset[Point]) -> tuple[Point, ...]:
    """The points in the deterministic candidate order: by :attr:`name`.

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


def _rng_from_state(state: dict[str, Any]) -> np.random.Generator:
    """A ``Generator`` whose bit generator is restored from ``state`` (``bit_generator.state``).

    >>> g = np.random.default_rng(1); s = g.bit_generator.state
    >>> _rng_from_state(s).random() == g.random()
    True
    """
    if not isinstance(state, dict) or not isinstance(state.get("bit_generator"), str):
        raise ValueError("state_dict['rng'] must be a numpy bit_generator.state dict")
    cls = getattr(np.random, state["bit_generator"], None)
    if not (isinstance(cls, type) and issubclass(cls, np.random.BitGenerator)):
        raise ValueError(f"state_dict['rng'] names an unknown bit generator {state['bit_generator']!r}")
    bit_generator = cls()
    bit_generator.state = state
    return np.random.Generator(bit_generator)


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
    estimator : {"latest", "ema"}
        ``"latest"``: the latest mean reward reported for a point (the paper). ``"ema"``: exponential moving average
        with Adam-style bias correction.
    ema_decay : float
        ``d`` of the ``"ema"`` estimator, strictly between 0 and 1.
    unstructured : bool
        Ablation: the candidates are every point of the space instead of ``Neighbor(current)``.
    fixed : bool
        Ablation: no search; the candidates are ``(current,)`` and :meth:`step` keeps the start point.

    Attributes
    ----------
    space : SymmetrySpace
    epsilon, estimator, ema_decay, unstructured, fixed
        The settings above.

    Notes
    -----
    An unvisited candidate counts as better than any visited one in the greedy branch (see the module docstring);
    ties are broken uniformly at random. The start is recorded in :attr:`history` as iteration 0.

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
        unstructured: bool = False,
        fixed: bool = False,
    ) -> None:
        if not isinstance(space, SymmetrySpace):
            raise TypeError(f"space must be a SymmetrySpace, got {type(space).__name__}")
        self.space = space
        self._configure(epsilon, estimator, ema_decay, unstructured, fixed)
        self._rng = np.random.default_rng(_check_seed(seed))
        start = space.group.trivial if start is None else space.check_point(start, "start")
        self._start: Point = start
        self._current: Point = start
        self._iteration = 0
        # per point: [count, latest reward, uncorrected EMA]
        self._stats: dict[Point, tuple[int, float, float]] = {}
        self._history: list[SearchRecord] = [SearchRecord(0, start, None)]

    def _configure(self, epsilon: object, estimator: object, ema_decay: object, unstructured: object,
                   fixed: object) -> None:
        epsilon = _check_epsilon(epsilon)
        estimator = _check_estimator(estimator)
        ema_decay = _check_decay(ema_decay)
        unstructured = _check_flag(unstructured, "unstructured")
        fixed = _check_flag(fixed, "fixed")
        if unstructured and fixed:
            raise ValueError("unstructured and fixed are exclusive ablations; set at most one of them")
        self.epsilon, self.estimator, self.ema_decay = epsilon, estimator, ema_decay
        self.unstructured, self.fixed = unstructured, fixed

    def __repr__(self) -> str:
        return (
            f"SymmetrySearch({self.space!r}, current={self._current.name}, iteration={self._iteration}, "
            f"epsilon={self.epsilon}, estimator={self.estimator!r})"
        )

    @property
    def current(self) -> Point:
        """The current point: the one the learner should train on now.

        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)).current
        H_4
        """
        return self._current

    @property
    def start(self) -> Point:
        """The start point (iteration 0 of the history).

        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4); SymmetrySearch(SymmetrySpace(G, K=1), start=G.subgroup("K_0")).start
        K_0
        """
        return self._start

    @property
    def iteration(self) -> int:
        """The number of :meth:`step` calls so far.

        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); _ = s.step(); s.iteration
        1
        """
        return self._iteration

    @property
    def history(self) -> list[SearchRecord]:
        """The point chosen at each step with its value when chosen; the start is iteration 0. A copy.

        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); s.history
        [SearchRecord(iteration=0, point=H_4, value=None)]
        """
        return list(self._history)

    def candidates(self) -> tuple[Point, ...]:
        """The points :meth:`step` chooses from, sorted by :attr:`name`.

        ``Neighbor(current)`` (the current point included); every point of the space when ``unstructured``;
        ``(current,)`` when ``fixed``.

        Examples
        --------
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4)
        >>> SymmetrySearch(SymmetrySpace(G, K=1), start=G.subgroup("K_0")).candidates()
        (H_4, H_{2,0}, K_0)
        >>> len(SymmetrySearch(SymmetrySpace(G, K=3), unstructured=True).candidates())
        40
        """
        if self.fixed:
            return (self._current,)
        if self.unstructured:
            return _sorted_points(self.space.points)
        return _sorted_points(self.space.neighbors(self._current))

    def report(self, point: Point, mean_reward: float) -> None:
        """Update the value of ``point`` with the mean episode reward of a batch collected under it.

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
        count, _, m = self._stats.get(point, (0, 0.0, 0.0))
        self._stats[point] = (count + 1, r, ema_update(m, r, self.ema_decay))

    def value(self, point: Point) -> float | None:
        """The current value of ``point`` under the estimator, ``None`` if it was never reported.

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
        stats = self._stats.get(point)
        if stats is None:
            return None
        count, latest, m = stats
        return latest if self.estimator == "latest" else ema_value(m, count, self.ema_decay)

    def visit_count(self, point: Point) -> int:
        """How many rewards were reported for ``point``.

        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=1)); s.report(s.current, 0.0); s.visit_count(s.current)
        1
        """
        point = self.space.check_point(point, "point")
        return self._stats.get(point, (0, 0.0, 0.0))[0]

    def best(self) -> Point | None:
        """The reported point of highest value (first by name on ties), ``None`` before any report.

        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> G = Dihedral(4); s = SymmetrySearch(SymmetrySpace(G, K=1))
        >>> s.report(G.trivial, 1.0); s.report(G.subgroup("K_0"), 3.0); s.best()
        K_0
        """
        visited = _sorted_points(list(self._stats))
        if not visited:
            return None
        return max(visited, key=lambda p: self.value(p))  # max keeps the first of equal values

    def step(self) -> Point:
        """Choose the next point epsilon-greedily among :meth:`candidates`, make it current, record it and return it.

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
            ``ema``, the uncorrected average) and ``history`` (``[iteration, name, value]`` rows).

        Examples
        --------
        >>> import json
        >>> from symdesign.group import Dihedral
        >>> from symdesign.lattice import SymmetrySpace
        >>> s = SymmetrySearch(SymmetrySpace(Dihedral(4), K=3)); s.report(s.current, 1.0); _ = s.step()
        >>> d = json.loads(json.dumps(s.state_dict()))
        >>> d["space"], d["stats"]
        ({'n': 4, 'layout': 'plus', 'K': 3}, {'H_4': {'count': 1, 'latest': 1.0, 'ema': 0.1}})
        """
        return {
            "format": _FORMAT,
            "space": {"n": self.space.group.n, "layout": self.space.group.layout, "K": self.space.K},
            "settings": {
                "epsilon": self.epsilon,
                "estimator": self.estimator,
                "ema_decay": self.ema_decay,
                "unstructured": self.unstructured,
                "fixed": self.fixed,
            },
            "start": self._start.name,
            "current": self._current.name,
            "iteration": self._iteration,
            "rng": self._rng.bit_generator.state,
            "stats": {
                p.name: {"count": c, "latest": latest, "ema": m}
                for p, (c, latest, m) in sorted(self._stats.items(), key=lambda kv: kv[0].name)
            },
            "history": [[rec.iteration, rec.point.name, rec.value] for rec in self._history],
        }

    @classmethod
    def from_state_dict(cls, state: dict[str, Any]) -> SymmetrySearch:
        """A search rebuilt from a :meth:`state_dict` alone: its space (``n``, layout, ``K``) is read from the state.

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
            group = Dihedral(space["n"], space["layout"])
            search = cls(SymmetrySpace(group, space["K"]))
        except KeyError as err:
            raise ValueError(f"state_dict['space'] is missing the key {err.args[0]!r}") from err
        search.load_state_dict(state)
        return search

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore a :meth:`state_dict` exactly (settings included): the search then continues as if uninterrupted.

        The state must come from a search over an equal space (same ``n``, layout and ``K``).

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
            space = state["space"]
            ours = {"n": self.space.group.n, "layout": self.space.group.layout, "K": self.space.K}
            if dict(space) != ours:
                raise ValueError(f"state_dict is for the space {space}, not this search's {ours}")
            settings = state["settings"]
            parse = self.space.point
            start, current = parse(state["start"]), parse(state["current"])
            iteration = state["iteration"]
            if isinstance(iteration, bool) or not isinstance(iteration, int) or iteration < 0:
                raise ValueError(f"state_dict['iteration'] must be an int >= 0, got {iteration!r}")
            rng = _rng_from_state(state["rng"])
            stats = {}
            for name, s in state["stats"].items():
                count = s["count"]
                if isinstance(count, bool) or not isinstance(count, int) or count < 1:
                    raise ValueError(f"state_dict['stats'][{name!r}]['count'] must be an int >= 1, got {count!r}")
                stats[parse(name)] = (count, _check_reward(s["latest"]), _check_reward(s["ema"]))
            history = [SearchRecord(int(i), parse(name), None if v is None else float(v))
                       for i, name, v in state["history"]]
            self._configure(settings["epsilon"], settings["estimator"], settings["ema_decay"],
                            settings["unstructured"], settings["fixed"])
        except KeyError as err:
            raise ValueError(f"state_dict is missing the key {err.args[0]!r}") from err
        self._rng = rng
        self._start, self._current, self._iteration = start, current, iteration
        self._stats, self._history = stats, history
