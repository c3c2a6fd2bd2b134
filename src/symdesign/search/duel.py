"""The ``"duel"`` rule: points are compared under the same policy, in the same batches, and the search moves on
evidence.

A run has three phases, set by the planned number of iterations ``horizon``:

1. **Screening** (the first ``screen * horizon`` iterations, 15% by default): each batch's episodes are shared
   equally between the current point (the start) and every subgroup within lattice distance ``screen_reach`` of it
   (:func:`screen_points`; 3 reaches all ten subgroups of ``Dih_4``). Every screened point is trained and measured
   by the same policies, so their returns can be compared level for level. At the end the search moves to the
   screened point whose lower confidence bound over the current point, over the screen's second half, is highest,
   if that bound is above 0. A local rule cannot cross a plateau (in the committed runs, the order-2 subgroups are
   no better than the trivial group, the order-4 ones much better), and early iterations are cheap: returns are
   small and little progress is lost by training several points.
2. **Duels** (until ``explore_fraction * horizon``): each batch gives a share of its episodes (:func:`duel_share`,
   from ``share`` falling linearly to 0) to one challenger from ``Neighbor(current)``. Both sides' returns are kept
   per iteration and compared within each iteration (:func:`paired_difference`). The search moves when the lower
   confidence bound of the difference is above 0 (:func:`duel_decision`); a challenger whose upper bound falls below
   0, or that is undecided after ``max_duel`` iterations, is dropped and the least-tried neighbour is next.
3. **Exploitation** (the rest): every episode trains the current point.

No value is carried from one iteration to another, and no point is preferred for being unvisited. The episodes
given to other points are training data of the batch, so the rule costs no env steps beyond the budget.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Any

import numpy as np

from ..validation import check_int, check_real

if TYPE_CHECKING:
    from ..lattice import Point

__all__ = ["CHALLENGERS", "DIRECTIONS", "Duel", "DuelRow", "duel_decision", "duel_share", "height", "paired_difference",
           "screen_points", "skeleton_challengers", "skeleton_group", "split_assignment"]

#: One iteration of a duel: ``(nA, sumA, squaresA, nB, sumB, squaresB)``, the count, sum and sum of squares of the
#: episode returns of the current point (A) and of the challenger (B) in that iteration.
DuelRow = tuple[int, float, float, int, float, float]

#: ``challengers`` of the duel rule: the neighbours of the current point in the K-midpoint space, or for each
#: neighbour of its skeleton group in the subgroup lattice the nearest point with that skeleton group.
CHALLENGERS = ("neighbours", "skeletons")

#: ``direction`` of the duel rule: any neighbour, or only neighbours higher in the lattice (an ablation).
DIRECTIONS = ("any", "up")


def duel_share(iteration: int, horizon: int, share: float, explore_fraction: float) -> float:
    """The challenger's share of a batch at ``iteration``: ``share`` falling linearly to 0 at
    ``explore_fraction * horizon``.

    Parameters
    ----------
    iteration : int
        The search's iteration (steps so far), ``>= 0``.
    horizon : int
        The planned number of iterations of the run, ``>= 1``.
    share : float
        The share at iteration 0, in ``[0, 1)``.
    explore_fraction : float
        The fraction of the horizon after which every episode trains the current point, in ``(0, 1]``.

    Returns
    -------
    float

    Examples
    --------
    >>> duel_share(0, 100, 0.25, 0.6), duel_share(30, 100, 0.25, 0.6), duel_share(60, 100, 0.25, 0.6)
    (0.25, 0.125, 0.0)
    """
    end = explore_fraction * horizon
    return share * max(0.0, 1.0 - iteration / end)


def split_assignment(n: int, k: int) -> list[bool]:
    """Which of ``n`` slots go to the challenger when ``k`` of them do: spread evenly, the first slot never.

    Examples
    --------
    >>> split_assignment(8, 2)
    [False, False, False, True, False, False, False, True]
    >>> split_assignment(3, 0)
    [False, False, False]
    """
    return [(i + 1) * k // n > i * k // n for i in range(n)]


def paired_difference(rows: Sequence[Sequence[float]], carryover: float = 1.0) -> tuple[float, float] | None:
    """The challenger's mean return minus the current point's, compared within iterations, and its standard error.

    Parameters
    ----------
    rows : sequence of (nA, sumA, squaresA, nB, sumB, squaresB)
        Per iteration of the duel: the count, sum and sum of squares of the current point's (A) and the
        challenger's (B) episode returns.
    carryover : float
        The factor ``kappa`` on the current point's side: the difference is ``mean_B - kappa mean_A``. The challenger
        is measured under a policy trained mostly at the current point; ``kappa < 1`` credits it with the progress a
        lattice step does not carry over (``kappa = 1``: the plain difference).

    Returns
    -------
    (float, float) or None
        ``(D, se)``: ``D = sum_i w_i (mean_B,i - kappa mean_A,i) / sum_i w_i`` over the iterations with both sides,
        ``w_i = 1 / (1/nA_i + 1/nB_i)``, and its standard error from each side's within-iteration variance pooled
        over the iterations. ``None`` while a side has fewer than 2 returns in some iteration's pool (no variance).

    Examples
    --------
    >>> rows = [(3, 3.0, 5.0, 2, 4.0, 8.5)]   # A: 0, 1, 2 (mean 1, var 1); B: 1.5, 2.5 (mean 2, var 0.5)
    >>> D, se = paired_difference(rows); round(D, 6), round(se, 6)
    (1.0, 0.763763)
    >>> D, se = paired_difference(rows, carryover=0.5); round(D, 6), round(se, 6)
    (1.5, 0.57735)
    >>> print(paired_difference([(1, 1.0, 1.0, 1, 2.0, 4.0)]))
    None
    """
    ssa = ssb = 0.0
    dfa = dfb = 0
    used = []
    for na, sa, qa, nb, sb, qb in rows:
        if na > 0:
            ssa += max(qa - sa * sa / na, 0.0)  # the clamp only removes a rounding residue below 0
            dfa += int(na) - 1
        if nb > 0:
            ssb += max(qb - sb * sb / nb, 0.0)
            dfb += int(nb) - 1
        if na > 0 and nb > 0:
            used.append((na, sa / na, nb, sb / nb))
    if not used or dfa < 1 or dfb < 1:
        return None
    va, vb = ssa / dfa, ssb / dfb
    weights = [1.0 / (1.0 / na + 1.0 / nb) for na, _, nb, _ in used]
    total = sum(weights)
    k = carryover
    D = sum(w * (mb - k * ma) for w, (_, ma, _, mb) in zip(weights, used)) / total
    var = sum(w * w * (vb / nb + k * k * va / na) for w, (na, _, nb, _) in zip(weights, used)) / (total * total)
    return D, math.sqrt(var)


def duel_decision(difference: tuple[float, float] | None, z: float, iterations: int, max_duel: int) -> str:
    """``"move"`` (lower bound ``D - z se > 0``), ``"drop"`` (upper bound below 0, or ``max_duel`` iterations
    without a decision) or ``"continue"``.

    Examples
    --------
    >>> duel_decision((3.0, 1.0), 2.0, 1, 6), duel_decision((-3.0, 1.0), 2.0, 1, 6)
    ('move', 'drop')
    >>> duel_decision((1.0, 1.0), 2.0, 2, 6), duel_decision((1.0, 1.0), 2.0, 6, 6), duel_decision(None, 2.0, 1, 6)
    ('continue', 'drop', 'continue')
    """
    if difference is not None:
        D, se = difference
        if D - z * se > 0:
            return "move"
        if D + z * se < 0:
            return "drop"
    return "drop" if iterations >= max_duel else "continue"


def height(point: object) -> float:
    """A point's place in the lattice for ``direction="up"``: a subgroup's order, a midpoint ``(G, G', t)``'s
    ``(1 - t)|G| + t|G'|``.

    Examples
    --------
    >>> from fractions import Fraction
    >>> from symdesign import Dihedral, Midpoint
    >>> G = Dihedral(4)
    >>> height(G.subgroup("K_0")), height(Midpoint(G.subgroup("K_0"), G.subgroup("H_{2,0}"), Fraction(1, 2)))
    (2.0, 3.0)
    """
    lower = getattr(point, "lower", None)
    if lower is None:
        return float(point.order)  # type: ignore[attr-defined]
    t = float(point.t)  # type: ignore[attr-defined]
    return (1 - t) * lower.order + t * point.upper.order  # type: ignore[attr-defined]


@dataclass
class Duel:
    """The state of the duel rule between steps: the challenger, its rows, and how often each neighbour was tried.

    Attributes
    ----------
    challenger : Point or None
        The neighbour that gets the challenger's share of the batches now (``None``: no duel is running).
    rows : list of DuelRow
        The duel's iterations so far.
    screen : dict
        During the screening phase: per screened point, its rows against the current point.
    tried : dict
        How many duels each neighbour of the current point has lost (or left undecided) since the search came there.

    Examples
    --------
    >>> from symdesign import Dihedral
    >>> G = Dihedral(4)
    >>> duel = Duel(); duel.pick([G.subgroup("K_0"), G.subgroup("H_2")], np.random.default_rng(0)) is not None
    True
    >>> duel.add(10, 10.0, 20.0, 10, 30.0, 100.0); duel.rows
    [(10, 10.0, 20.0, 10, 30.0, 100.0)]
    """

    challenger: Point | None = None
    rows: list[DuelRow] = field(default_factory=list)
    tried: dict[Point, int] = field(default_factory=dict)
    screen: dict[Point, list[DuelRow]] = field(default_factory=dict)

    def pick(self, challengers: Sequence[Point], rng: np.random.Generator) -> Point | None:
        """Make the least-tried of ``challengers`` (uniformly at random among ties) the challenger; ``None`` if
        there are none.

        Examples
        --------
        >>> from symdesign import Dihedral
        >>> G = Dihedral(4); K0, H2 = G.subgroup("K_0"), G.subgroup("H_2")
        >>> duel = Duel(tried={K0: 1}); duel.pick([K0, H2], np.random.default_rng(0))
        H_2
        """
        if not challengers:
            self.challenger = None
            return None
        fewest = min(self.tried.get(p, 0) for p in challengers)
        pool = [p for p in challengers if self.tried.get(p, 0) == fewest]
        self.challenger = pool[int(rng.integers(len(pool)))] if len(pool) > 1 else pool[0]
        self.rows = []
        return self.challenger

    def add(self, na: int, sa: float, qa: float, nb: int, sb: float, qb: float) -> None:
        """Append one iteration's row (see :data:`DuelRow`).

        Examples
        --------
        >>> duel = Duel(); duel.add(2, 1.0, 0.5, 1, 2.0, 4.0); duel.rows
        [(2, 1.0, 0.5, 1, 2.0, 4.0)]
        """
        self.rows.append((int(na), float(sa), float(qa), int(nb), float(sb), float(qb)))

    def drop(self) -> None:
        """End the duel without a move: the challenger counts as tried once more.

        Examples
        --------
        >>> from symdesign import Dihedral
        >>> K0 = Dihedral(4).subgroup("K_0"); duel = Duel(challenger=K0); duel.drop(); duel.tried, duel.challenger
        ({K_0: 1}, None)
        """
        if self.challenger is not None:
            self.tried[self.challenger] = self.tried.get(self.challenger, 0) + 1
        self.challenger, self.rows = None, []

    def reset(self) -> None:
        """Forget everything (the search moved: its neighbours are new).

        Examples
        --------
        >>> duel = Duel(rows=[(1, 1.0, 1.0, 1, 1.0, 1.0)]); duel.reset(); duel
        Duel(challenger=None, rows=[], tried={}, screen={})
        """
        self.challenger, self.rows, self.tried, self.screen = None, [], {}, {}

    def to_dict(self) -> dict[str, Any]:
        """A JSON-serialisable form, points by name.

        Examples
        --------
        >>> from symdesign import Dihedral
        >>> K0 = Dihedral(4).subgroup("K_0")
        >>> Duel(challenger=K0, rows=[(2, 1.0, 0.5, 2, 3.0, 4.5)], tried={K0: 1}).to_dict()
        {'challenger': 'K_0', 'rows': [[2, 1.0, 0.5, 2, 3.0, 4.5]], 'tried': {'K_0': 1}, 'screen': {}}
        """
        return {"challenger": None if self.challenger is None else self.challenger.name,
                "rows": [list(r) for r in self.rows],
                "tried": {p.name: k for p, k in sorted(self.tried.items(), key=lambda kv: kv[0].name)},
                "screen": {p.name: [list(r) for r in rows]
                           for p, rows in sorted(self.screen.items(), key=lambda kv: kv[0].name)}}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], parse: Any, name: str = "state_dict['duel']") -> Duel:
        """The inverse of :meth:`to_dict`; ``parse`` turns a point name into a point. Every field is validated.

        Examples
        --------
        >>> from symdesign import Dihedral, SymmetrySpace
        >>> S = SymmetrySpace(Dihedral(4), K=1)
        >>> Duel.from_dict({"challenger": "K_0", "rows": [], "tried": {}, "screen": {}}, S.point).challenger
        K_0
        >>> Duel.from_dict({"challenger": None, "rows": [[0, 0, 0, 1, 1.0, 1.0]], "tried": {}, "screen": {}}, S.point)
        Traceback (most recent call last):
        ...
        ValueError: state_dict['duel']['rows'] needs a challenger
        """
        if not isinstance(data, Mapping):
            raise TypeError(f"{name} must be a dict, got {type(data).__name__}")
        challenger = None if data["challenger"] is None else parse(data["challenger"])
        rows = _load_rows(data["rows"], f"{name}['rows']")
        if rows and challenger is None:
            raise ValueError(f"{name}['rows'] needs a challenger")
        screen = data["screen"]
        if not isinstance(screen, Mapping):
            raise TypeError(f"{name}['screen'] must be a dict, got {type(screen).__name__}")
        screened = {parse(p): _load_rows(r, f"{name}['screen'][{p!r}]") for p, r in screen.items()}
        tried = data["tried"]
        if not isinstance(tried, Mapping):
            raise TypeError(f"{name}['tried'] must be a dict, got {type(tried).__name__}")
        return cls(challenger, rows, {parse(p): check_int(k, f"{name}['tried'][{p!r}]", low=1)
                                      for p, k in tried.items()}, screened)


def _load_rows(rows: object, name: str) -> list[DuelRow]:
    """Duel rows from a state dict, each validated (counts >= 0, sums of squares >= 0).

    Examples
    --------
    >>> _load_rows([[1, 2.0, 4.0, 0, 0.0, 0.0]], "rows")
    [(1, 2.0, 4.0, 0, 0.0, 0.0)]
    """
    if not isinstance(rows, (list, tuple)):
        raise TypeError(f"{name} must be a list, got {type(rows).__name__}")
    parsed = []
    for i, row in enumerate(rows):
        if not isinstance(row, (list, tuple)) or len(row) != 6:
            raise ValueError(f"{name}[{i}] must be a row of 6 numbers, got {row!r}")
        na, nb = (check_int(row[k], f"{name}[{i}][{k}]", low=0) for k in (0, 3))
        sa, qa, sb, qb = (check_real(row[k], f"{name}[{i}][{k}]") for k in (1, 2, 4, 5))
        if qa < 0 or qb < 0:
            raise ValueError(f"{name}[{i}] has a negative sum of squares")
        parsed.append((na, sa, qa, nb, sb, qb))
    return parsed


def skeleton_group(point: Point) -> Any:
    """The group whose orbits a point's skeleton uses: the subgroup itself, or a strict midpoint's upper group.

    Examples
    --------
    >>> from fractions import Fraction
    >>> from symdesign import Dihedral, Midpoint
    >>> G = Dihedral(4)
    >>> skeleton_group(G.subgroup("K_0")), skeleton_group(Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 3)))
    (K_0, K_0)
    """
    upper = getattr(point, "upper", None)
    return point if upper is None else upper


def skeleton_challengers(space: Any, current: Point) -> list[Point]:
    """For each neighbour ``H`` of the current skeleton group ``S`` in the subgroup lattice, the nearest point of
    ``space`` whose skeleton group is ``H``: ``(S, H, 1/K)`` for a cover ``H`` of ``S`` (``H`` itself when
    ``K = 1``), ``H`` itself for a group that ``S`` covers.

    Examples
    --------
    >>> from fractions import Fraction
    >>> from symdesign import Dihedral, Midpoint, SymmetrySpace
    >>> G = Dihedral(4); S = SymmetrySpace(G, K=3)
    >>> [p.name for p in skeleton_challengers(S, Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 3)))]
    ['K_0->H_{2,0}@1/3', 'H_4']
    """
    from ..lattice import Midpoint

    S = skeleton_group(current)
    lattice = space.lattice
    up = [H if space.K == 1 else Midpoint(S, H, Fraction(1, space.K)) for H in lattice.upper_covers(S)]
    return [*up, *lattice.lower_covers(S)]


def screen_points(space: Any, current: Point, reach: int) -> list[Point]:
    """The points screened at the start of a run: every subgroup within lattice distance ``reach`` of the current
    point's skeleton group (the current point itself excluded), sorted by name.

    Examples
    --------
    >>> from symdesign import Dihedral, SymmetrySpace
    >>> G = Dihedral(4); S = SymmetrySpace(G, K=3)
    >>> [p.name for p in screen_points(S, G.trivial, 1)]
    ['H_2', 'K_0', 'K_1', 'K_2', 'K_3']
    >>> len(screen_points(S, G.trivial, 2)), len(screen_points(S, G.trivial, 0))
    (8, 0)
    """
    lattice = space.lattice
    seen = {skeleton_group(current): 0}
    frontier = [skeleton_group(current)]
    for d in range(1, reach + 1):
        nxt = []
        for H in frontier:
            for J in (*lattice.upper_covers(H), *lattice.lower_covers(H)):
                if J not in seen:
                    seen[J] = d
                    nxt.append(J)
        frontier = nxt
    return sorted((H for H in seen if H != current), key=lambda p: p.name)
