"""The subgroup lattice and the K-midpoint symmetry space (paper section 4.2; ``docs/concepts.md``, "The lattice
and Neighbor" and "The K-midpoint symmetry space").

A *point* of the symmetry space is a subgroup (:class:`~symdesign.groups.Subgroup`, or any
:class:`~symdesign.groups.FiniteSubgroup`) or a :class:`Midpoint` ``(G, G', t)`` on a covering pair ``G < G'``,
``t`` in ``{1/K, ..., (K-1)/K}``. Its mixing weight is ``beta = 1 - t (1 - |G| / |G'|)``. Everything here uses
the group only through the :class:`~symdesign.groups.FiniteGroup` interface.
"""

from __future__ import annotations

import numbers
import re
from fractions import Fraction
from functools import cache, cached_property

import networkx as nx

from .groups import Dihedral, FiniteGroup, FiniteSubgroup, check_n, divisors, group_from_key, is_subgroup, prime_factors
from .validation import check_int

__all__ = [
    "MAX_K",
    "MAX_POINTS",
    "Lattice",
    "Midpoint",
    "Point",
    "SymmetrySpace",
    "check_K",
    "check_points",
    "dihedral_space_size",
    "effective_order",
    "point_endpoints",
    "point_from_dict",
    "point_to_dict",
]

#: The largest number of steps ``K`` per covering pair of a :class:`SymmetrySpace` (the search moves one step per
#: iteration, so a larger ``K`` only slows it down; the library's own runs use ``K <= 5``). A larger ``K`` is refused
#: up front with a ``ValueError`` naming ``K`` and this bound.
MAX_K = 2**10

#: The most points a :class:`SymmetrySpace` (or a :class:`~symdesign.MultiSymmetrySpace`, over all its ``n``) may
#: have: ``len(subgroups) + (K - 1) * len(covering pairs)``. Every ``n <= MAX_N`` fits at ``K = 3`` (the largest,
#: ``Dih_65520``, has 3,265,640 points); a larger space is refused up front (before any point is built) with a
#: ``ValueError`` naming ``K`` (or ``ns``), the count and this bound.
MAX_POINTS = 2**22


def check_K(K: object, name: str = "K") -> int:
    """``K`` as an int in ``[1, MAX_K]`` (steps per covering pair).

    Examples
    --------
    >>> check_K(3)
    3
    >>> check_K(10**9)
    Traceback (most recent call last):
    ...
    ValueError: K must be an int <= 1024 (symdesign.lattice.MAX_K), got 1000000000
    """
    K = check_int(K, name, low=1)
    if K > MAX_K:
        raise ValueError(f"{name} must be an int <= {MAX_K} (symdesign.lattice.MAX_K), got {K}")
    return K


def check_points(count: int, what: str) -> int:
    """``count`` if a space of that many points is within :data:`MAX_POINTS`, else a ``ValueError`` that says
    ``what`` gives it.

    Examples
    --------
    >>> check_points(40, "K = 3")
    40
    >>> check_points(2**23, "K = 1000")
    Traceback (most recent call last):
    ...
    ValueError: K = 1000 gives a space of 8388608 points, beyond symdesign.lattice.MAX_POINTS = 4194304
    """
    if count > MAX_POINTS:
        raise ValueError(f"{what} gives a space of {count} points, beyond symdesign.lattice.MAX_POINTS = {MAX_POINTS}")
    return count


def dihedral_space_size(n: int, K: int) -> int:
    """The number of points of ``SymmetrySpace(Dihedral(n), K)``, in closed form, without building it:
    ``sum_{d | n} (1 + d)`` subgroups plus ``K - 1`` points on each of the ``sum_{d | n} (w(d) (1 + d) + d)``
    covering pairs (``w(d)`` the number of distinct primes of ``d``; :meth:`~symdesign.Dihedral.covering_pairs`).

    Examples
    --------
    >>> dihedral_space_size(4, 3) == len(SymmetrySpace(Dihedral(4), K=3).points)
    True
    >>> dihedral_space_size(65520, 3)
    3265640
    """
    n, K = check_n(n), check_K(K)
    subgroups = pairs = 0
    for d in divisors(n):
        w = len(prime_factors(d))
        subgroups += 1 + d
        pairs += w * (1 + d) + d
    return subgroups + (K - 1) * pairs


class Lattice:
    """The Hasse diagram of subgroup inclusion (covering pairs only) of a :class:`~symdesign.groups.FiniteGroup`.

    The covering pairs are the group's own (:meth:`~symdesign.groups.FiniteGroup.covering_pairs`; closed form for
    ``Dih_n``). Use :meth:`Lattice.of` to get the memoised instance: the lattice is built from a group here, and no
    group module imports this one.

    Attributes
    ----------
    graph : networkx.DiGraph
        Nodes are the subgroups; an edge ``lower -> upper`` for every covering pair, with the
        index ``|upper| / |lower|`` as the edge attribute ``"index"``.

    Examples
    --------
    >>> G = Dihedral(4)
    >>> L = Lattice.of(G)
    >>> sorted(H.name for H in L.neighbors(G.subgroup("K_0")))
    ['H_4', 'H_{2,0}', 'K_0']
    >>> L.graph.edges[G.subgroup("K_0"), G.subgroup("H_{2,0}")]["index"]
    2
    """

    def __init__(self, group: FiniteGroup) -> None:
        self.group = _check_group(group)
        self._up: dict[FiniteSubgroup, list[FiniteSubgroup]] = {}
        self._down: dict[FiniteSubgroup, list[FiniteSubgroup]] = {}
        for H in group.subgroups():
            self._up[H] = []
            self._down[H] = []
        for lo, hi in group.covering_pairs():
            self._up[lo].append(hi)
            self._down[hi].append(lo)

    @staticmethod
    def of(group: FiniteGroup) -> Lattice:
        """The memoised lattice of ``group``.

        Examples
        --------
        >>> Lattice.of(Dihedral(4)) is Lattice.of(Dihedral(4))
        True
        """
        return _lattice(_check_group(group))

    @cached_property
    def graph(self) -> nx.DiGraph:
        """The covering pairs as a ``networkx.DiGraph`` from smaller to larger, ``index`` on each edge.

        Examples
        --------
        >>> Lattice.of(Dihedral(2)).graph.number_of_nodes()
        5
        """
        g = nx.DiGraph()
        g.add_nodes_from(self.group.subgroups())
        g.add_edges_from(
            (lo, hi, {"index": hi.order // lo.order}) for lo, ups in self._up.items() for hi in ups
        )
        return g

    @property
    def edges(self) -> list[tuple[FiniteSubgroup, FiniteSubgroup]]:
        """All covering pairs ``(lower, upper)``.

        Examples
        --------
        >>> len(Lattice.of(Dihedral(4)).edges)
        15
        """
        return [(lo, hi) for lo, ups in self._up.items() for hi in ups]

    def _check(self, H: object, name: str = "H") -> FiniteSubgroup:
        if not is_subgroup(H):
            raise TypeError(f"{name} must be a Subgroup (a FiniteSubgroup), got {type(H).__name__}")
        if H.group is not self.group:
            raise ValueError(f"{name} is a subgroup of {H.group!r}, not of {self.group!r}")
        return H

    def upper_covers(self, H: FiniteSubgroup) -> tuple[FiniteSubgroup, ...]:
        """The subgroups that cover ``H`` (minimal strictly larger).

        Examples
        --------
        >>> G = Dihedral(4); Lattice.of(G).upper_covers(G.trivial)
        (H_2, K_0, K_1, K_2, K_3)
        """
        return tuple(self._up[self._check(H)])

    def lower_covers(self, H: FiniteSubgroup) -> tuple[FiniteSubgroup, ...]:
        """The subgroups that ``H`` covers (maximal strictly smaller).

        Examples
        --------
        >>> G = Dihedral(4); Lattice.of(G).lower_covers(G.whole)
        (H_1, H_{2,0}, H_{2,1})
        """
        return tuple(self._down[self._check(H)])

    def neighbors(self, H: FiniteSubgroup) -> frozenset[FiniteSubgroup]:
        """The paper's ``Neighbor(H)``: ``H`` itself, the groups it covers and the groups that cover it.

        Examples
        --------
        >>> G = Dihedral(4)
        >>> sorted(x.name for x in Lattice.of(G).neighbors(G.subgroup("H_{2,0}")))
        ['H_2', 'H_{1,0}', 'H_{2,0}', 'K_0', 'K_2']
        """
        H = self._check(H)
        return frozenset([H, *self._up[H], *self._down[H]])


class Midpoint:
    """A point ``(G, G', t)`` strictly inside a covering pair ``G < G'`` of the symmetry space.

    Parameters
    ----------
    lower, upper : FiniteSubgroup
        A covering pair: ``upper`` covers ``lower``.
    t : fractions.Fraction
        The fraction of the way from ``lower`` to ``upper``, strictly between 0 and 1.

    Examples
    --------
    >>> from fractions import Fraction
    >>> G = Dihedral(4)
    >>> m = Midpoint(G.subgroup("H_4"), G.subgroup("K_0"), Fraction(2, 3))
    >>> m, m.beta, m.paper_name
    (Midpoint(H_4, K_0, 2/3), Fraction(2, 3), '1/3 H_4 + 2/3 K_0')
    """

    __slots__ = ("lower", "upper", "t", "_hash")

    def __init__(self, lower: FiniteSubgroup, upper: FiniteSubgroup, t: Fraction | int) -> None:
        for name, H in (("lower", lower), ("upper", upper)):
            if not is_subgroup(H):
                raise TypeError(f"{name} must be a Subgroup (a FiniteSubgroup), got {type(H).__name__}")
        if lower.group is not upper.group:
            raise ValueError(f"lower and upper must be subgroups of one group, got {lower.group!r} and {upper.group!r}")
        if not upper.covers(lower):
            raise ValueError(f"lower < upper must be a covering pair; {lower.name} < {upper.name} is not")
        if isinstance(t, bool) or not isinstance(t, numbers.Rational):
            raise TypeError(f"t must be a fractions.Fraction strictly between 0 and 1, got {t!r}")
        t = Fraction(t)
        if not 0 < t < 1:
            raise ValueError(f"t must lie strictly between 0 and 1 (use the subgroup itself at an end), got {t}")
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "_hash", hash((lower, upper, t)))

    @classmethod
    def _unchecked(cls, lower: FiniteSubgroup, upper: FiniteSubgroup, t: Fraction) -> Midpoint:
        """Construct without validation, for pairs already known to be covering (the space's own edges)."""
        self = cls.__new__(cls)
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "_hash", hash((lower, upper, t)))
        return self

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Midpoint is immutable")

    def __reduce__(self) -> tuple:
        return (Midpoint, (self.lower, self.upper, self.t))

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Midpoint)
            and (other.lower, other.upper, other.t) == (self.lower, self.upper, self.t)
        )

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return f"Midpoint({self.lower.name}, {self.upper.name}, {self.t})"

    @property
    def group(self) -> FiniteGroup:
        """The group the point lives in.

        Examples
        --------
        >>> from fractions import Fraction
        >>> G = Dihedral(4); Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 2)).group
        Dihedral(4)
        """
        return self.lower.group

    @property
    def beta0(self) -> Fraction:
        """``|G| / |G'|``: the weight at which the mix equals ``Pi_{G'}``.

        Examples
        --------
        >>> from fractions import Fraction
        >>> G = Dihedral(4); Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 2)).beta0
        Fraction(1, 2)
        """
        return Fraction(self.lower.order, self.upper.order)

    @property
    def beta(self) -> Fraction:
        """The paper's mixing weight ``beta = 1 - t (1 - beta0)``, in ``(beta0, 1)``.

        Examples
        --------
        >>> from fractions import Fraction
        >>> G = Dihedral(4); Midpoint(G.subgroup("K_0"), G.subgroup("H_{2,0}"), Fraction(1, 3)).beta
        Fraction(5, 6)
        """
        return 1 - self.t * (1 - self.beta0)

    @property
    def name(self) -> str:
        """A compact, parseable key: ``"lower->upper@t"``.

        Examples
        --------
        >>> from fractions import Fraction
        >>> G = Dihedral(4); Midpoint(G.trivial, G.subgroup("K_0"), Fraction(2, 3)).name
        'H_4->K_0@2/3'
        """
        return f"{self.lower.name}->{self.upper.name}@{self.t}"

    @property
    def paper_name(self) -> str:
        """The paper's notation ``"(1-t) G + t G'"``.

        Examples
        --------
        >>> from fractions import Fraction
        >>> G = Dihedral(4); Midpoint(G.subgroup("K_0"), G.subgroup("H_{2,0}"), Fraction(1, 3)).paper_name
        '2/3 K_0 + 1/3 H_{2,0}'
        """
        return f"{1 - self.t} {self.lower.name} + {self.t} {self.upper.name}"


Point = FiniteSubgroup | Midpoint


def point_endpoints(point: Point) -> tuple[FiniteSubgroup, FiniteSubgroup, Fraction]:
    """``(G, G', t)`` for any point; a subgroup ``H`` is ``(H, H, 0)``.

    Examples
    --------
    >>> G = Dihedral(4)
    >>> point_endpoints(G.subgroup("K_0"))
    (K_0, K_0, Fraction(0, 1))
    """
    if isinstance(point, Midpoint):
        return point.lower, point.upper, point.t
    if is_subgroup(point):
        return point, point, Fraction(0)
    raise TypeError(f"point must be a Subgroup or a Midpoint, got {type(point).__name__}")


def effective_order(point: Point) -> float:
    """``(1 - t) |G| + t |G'|``: a point's place between its endpoints' orders (a subgroup's own order), for plots
    and reports.

    Examples
    --------
    >>> from fractions import Fraction
    >>> G = Dihedral(4)
    >>> effective_order(G.subgroup("K_0")), effective_order(Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 2)))
    (2.0, 1.5)
    """
    lo, hi, t = point_endpoints(point)
    return float((1 - t) * lo.order + t * hi.order)


def point_to_dict(point: Point) -> dict[str, object]:
    """The one serialisation of a point outside its space: its group's key and its name (JSON-able).

    :func:`point_from_dict` inverts it. Inside a :class:`SymmetrySpace`, the name alone identifies a point
    (:meth:`SymmetrySpace.point`).

    Examples
    --------
    >>> point_to_dict(Dihedral(4).subgroup("K_0"))
    {'group': {'family': 'dihedral', 'n': 4, 'layout': 'plus'}, 'name': 'K_0'}
    """
    lo, _, _ = point_endpoints(point)
    return {"group": lo.group.key, "name": point.name}


def point_from_dict(data: object, name: str = "point") -> Point:
    """The point that :func:`point_to_dict` wrote.

    Examples
    --------
    >>> G = Dihedral(4, "cross")
    >>> m = Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 3))
    >>> point_from_dict(point_to_dict(m)) == m
    True
    >>> point_from_dict({"n": 4, "name": "K_0"})
    Traceback (most recent call last):
    ...
    ValueError: point must be a dict with keys ['group', 'name'], got ['n', 'name']
    """
    keys = ["group", "name"]
    if not isinstance(data, dict) or sorted(data) != keys:
        got = sorted(data) if isinstance(data, dict) else type(data).__name__
        raise ValueError(f"{name} must be a dict with keys {keys}, got {got}")
    group = group_from_key(data["group"], f"{name}['group']")
    text = data["name"]
    if not isinstance(text, str):
        raise TypeError(f"{name}['name'] must be a str, got {type(text).__name__}")
    return _parse_point(group, text, f"{name}['name']")


def _parse_point(group: FiniteGroup, text: str, name: str) -> Point:
    """The point of ``group`` named ``text``: a subgroup's paper name or ``"lower->upper@t"``."""
    m = re.fullmatch(r"\s*(.+?)\s*->\s*(.+?)\s*@\s*(\d+)\s*/\s*(\d+)\s*", text)
    if not m:
        return group.subgroup(text)
    if int(m[4]) == 0:
        raise ValueError(f"{name} {text!r} has a zero denominator in its t")
    return Midpoint(group.subgroup(m[1]), group.subgroup(m[2]), Fraction(int(m[3]), int(m[4])))


class SymmetrySpace:
    """The K-midpoint symmetry space: every covering pair of the lattice cut into ``K`` equal steps.

    Parameters
    ----------
    group : FiniteGroup
        The group (``Dih_n``, or another :class:`~symdesign.groups.FiniteGroup`).
    K : int
        Steps per covering pair, in ``[1, MAX_K]``; ``K = 1`` is the plain lattice. The space may have at most
        :data:`MAX_POINTS` points.

    Examples
    --------
    >>> G = Dihedral(4)
    >>> S = SymmetrySpace(G, K=3)
    >>> sorted(p.name for p in S.neighbors(G.subgroup("K_0")))
    ['H_4->K_0@2/3', 'K_0', 'K_0->H_{2,0}@1/3']
    >>> len(S.points)
    40
    """

    def __init__(self, group: FiniteGroup, K: int = 3) -> None:
        self.group = _check_group(group)
        self.K = check_K(K)
        if isinstance(group, Dihedral):  # in closed form, before the lattice is built
            check_points(dihedral_space_size(group.n, self.K), f"K = {self.K} on {group.name}")
        self.lattice = Lattice.of(group)
        if not isinstance(group, Dihedral):
            count = len(group.subgroups()) + (self.K - 1) * len(self.lattice.edges)
            check_points(count, f"K = {self.K} on {group.name}")

    def __repr__(self) -> str:
        return f"SymmetrySpace({self.group!r}, K={self.K})"

    @cached_property
    def points(self) -> tuple[Point, ...]:
        """All points: the subgroups, then the midpoints of each covering pair in increasing ``t``.

        Examples
        --------
        >>> len(SymmetrySpace(Dihedral(4), K=1).points)
        10
        """
        return (*self.group.subgroups(), *(m for lo, hi in self.lattice.edges for m in self._chain(lo, hi)[1:-1]))

    @cached_property
    def graph(self) -> nx.DiGraph:
        """The subdivided lattice: an edge between consecutive points of each covering pair, towards the upper group.

        Examples
        --------
        >>> SymmetrySpace(Dihedral(4), K=3).graph.number_of_edges()
        45
        """
        g = nx.DiGraph()
        g.add_nodes_from(self.points)
        for lo, hi in self.lattice.edges:
            chain = self._chain(lo, hi)
            g.add_edges_from(zip(chain[:-1], chain[1:]))
        return g

    def _chain(self, lo: FiniteSubgroup, hi: FiniteSubgroup) -> list[Point]:
        return [lo, *(Midpoint._unchecked(lo, hi, Fraction(k, self.K)) for k in range(1, self.K)), hi]

    def _at(self, lo: FiniteSubgroup, hi: FiniteSubgroup, t: Fraction) -> Point:
        if t == 0:
            return lo
        if t == 1:
            return hi
        return Midpoint._unchecked(lo, hi, t)

    def check_point(self, point: object, name: str = "point") -> Point:
        """Return ``point`` if it belongs to this space, else raise a ``ValueError``/``TypeError`` naming it.

        Examples
        --------
        >>> S = SymmetrySpace(Dihedral(4), K=3)
        >>> S.check_point(Dihedral(4).subgroup("K_1"))
        K_1
        """
        if not (isinstance(point, Midpoint) or is_subgroup(point)):
            raise TypeError(f"{name} must be a Subgroup or a Midpoint, got {type(point).__name__}")
        lo, _, t = point_endpoints(point)
        if lo.group is not self.group:
            raise ValueError(f"{name} lives in {lo.group!r}, not in this space's {self.group!r}")
        if (t * self.K).denominator != 1:
            raise ValueError(f"{name} has t = {t}, which is not a multiple of 1/K = 1/{self.K}")
        return point  # type: ignore[return-value]

    def neighbors(self, point: Point) -> frozenset[Point]:
        """The adjacent points along the subdivided edges, plus the point itself.

        Examples
        --------
        >>> G = Dihedral(4); S = SymmetrySpace(G, K=3)
        >>> m = Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 3))
        >>> sorted(map(str, (p.name for p in S.neighbors(m))))
        ['H_4', 'H_4->K_0@1/3', 'H_4->K_0@2/3']
        """
        point = self.check_point(point)
        if isinstance(point, Midpoint):
            step = Fraction(1, self.K)
            lo, hi, t = point.lower, point.upper, point.t
            return frozenset([point, self._at(lo, hi, t - step), self._at(lo, hi, t + step)])
        step = Fraction(1, self.K)
        out: list[Point] = [point]
        out.extend(self._at(point, hi, step) for hi in self.lattice.upper_covers(point))
        out.extend(self._at(lo, point, 1 - step) for lo in self.lattice.lower_covers(point))
        return frozenset(out)

    def point(self, name: str) -> Point:
        """Parse a point from its name: a paper subgroup name, or ``"lower->upper@t"`` (see :attr:`Midpoint.name`).

        Examples
        --------
        >>> S = SymmetrySpace(Dihedral(4), K=3)
        >>> S.point("H_4->K_0@2/3")
        Midpoint(H_4, K_0, 2/3)
        """
        if not isinstance(name, str):
            raise TypeError(f"name must be a str, got {type(name).__name__}")
        point = _parse_point(self.group, name, "name")
        return self.check_point(point, "name")

    def to_text(self) -> str:
        """A plain-text rendering: one line per covering pair, with its midpoints and beta values.

        Examples
        --------
        >>> print(SymmetrySpace(Dihedral(2), K=2).to_text().splitlines()[1])
          H_2 -> H_1    index 2: t=1/2 (beta=3/4)
        """
        lines = [f"{self!r}: {len(self.group.subgroups())} subgroups, {len(self.lattice.edges)} covering pairs"]
        width = max(len(H.name) for H in self.group.subgroups())
        for lo, hi in self.lattice.edges:
            mids = [Midpoint(lo, hi, Fraction(k, self.K)) for k in range(1, self.K)]
            desc = ", ".join(f"t={m.t} (beta={m.beta})" for m in mids) or "no midpoints"
            lines.append(f"  {lo.name:<{width}} -> {hi.name:<{width}} index {hi.order // lo.order}: {desc}")
        return "\n".join(lines)

    def to_dot(self) -> str:
        """A Graphviz DOT rendering: subgroups as boxes ranked by order, midpoints as small dots.

        Examples
        --------
        >>> print(SymmetrySpace(Dihedral(1), K=2).to_dot().splitlines()[0])
        digraph symmetry_space {
        """
        ids = {p: f"p{i}" for i, p in enumerate(self.points)}
        lines = ["digraph symmetry_space {", "  rankdir=BT;", '  node [fontname="Helvetica"];']
        by_order: dict[int, list[FiniteSubgroup]] = {}
        for H in self.group.subgroups():
            by_order.setdefault(H.order, []).append(H)
            label = f"{H.name}\\n|G|={H.order}"
            lines.append(f'  {ids[H]} [shape=box, label="{label}"];')
        for group in by_order.values():
            lines.append("  { rank=same; " + " ".join(ids[H] for H in group) + " }")
        for p in self.points:
            if isinstance(p, Midpoint):
                lines.append(f'  {ids[p]} [shape=point, width=0.08, xlabel="{p.t}"];')
        for a, b in self.graph.edges:
            lines.append(f"  {ids[a]} -> {ids[b]} [arrowhead=none];")
        lines.append("}")
        return "\n".join(lines)


def _check_group(group: object, name: str = "group") -> FiniteGroup:
    if not (isinstance(group, Dihedral) or isinstance(group, FiniteGroup)):
        raise TypeError(f"{name} must be a Dihedral (or another symdesign.FiniteGroup), got {type(group).__name__}")
    return group


@cache
def _lattice(group: FiniteGroup) -> Lattice:
    return Lattice(group)
