"""One symmetry space over several dihedral groups at once (the paper's appendix, "Different Dihedral Groups";
``docs/multi-n.md``).

The paper runs SARD(n in {3, 4, 5}) "by regarding group elements with the same matrix representations as
neighbours". :class:`MultiSymmetrySpace` is that space: the K-midpoint spaces of ``Dih_n`` for every ``n`` in ``ns``
side by side, plus a *join* between every two subgroups of different ``n`` whose sets of matrices ``{M(g) : g in H}``
are equal (:func:`matrix_set_key`). A join is one step of the search, with no midpoints on it: a point fixes ``n``
(a design under it has ``n`` root slots), and there is nothing between ``n = 3`` and ``n = 4`` to interpolate.

Its points are :class:`MultiPoint` objects: a point of one ``Dih_n``'s space (:attr:`MultiPoint.local`, what the
maps, :func:`~symdesign.point_endpoints` and :func:`~symdesign.effective_order` take) under a name unique across
``n``, ``"Dih_4:K_0"``, which :meth:`MultiSymmetrySpace.point` parses back. :class:`~symdesign.SymmetrySearch`
walks the space unchanged; :func:`multi_point_features` is a fixed-size encoding of a point, ``n`` included.

Layout rule: one slot layout for every ``n`` (``"plus"``: slot 0 on +x for every ``n``; ``"cross"``: slot 0 at
``pi / n``). ``M(g)`` does not depend on the layout, so the joins are the same under both; the layout only decides
where each ``n``'s slots sit. With either, the bilateral mirror ``K_0`` (reflection across the x-axis) is the same
matrix set ``{I, diag(1, -1)}`` in every ``Dih_n``, while the whole group ``H_{1,0}`` of ``Dih_n`` has ``2n``
matrices and matches no other ``n``.

Examples
--------
>>> S = MultiSymmetrySpace(ns=(3, 4, 5), K=1)
>>> sorted(p.name for p in S.neighbors(S.point("Dih_3:K_0")))
['Dih_3:H_3', 'Dih_3:H_{1,0}', 'Dih_3:K_0', 'Dih_4:K_0', 'Dih_5:K_0']
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Sequence
from fractions import Fraction
from functools import cached_property
from typing import Any

import networkx as nx
import numpy as np

from .groups import Dihedral, Layout, Subgroup, check_n, group_from_key, is_subgroup
from .lattice import Midpoint, Point, SymmetrySpace, check_K, check_points, dihedral_space_size, point_endpoints
from .validation import check_int

__all__ = [
    "MAX_NS",
    "UNION_FAMILY",
    "DihedralUnion",
    "MultiPoint",
    "MultiSymmetrySpace",
    "matrix_set_key",
    "multi_point_features",
    "space_from_key",
]

#: The ``"family"`` of a :attr:`DihedralUnion.key`: what :func:`space_from_key` recognises.
UNION_FAMILY = "dihedral_union"

MatrixSetKey = tuple[str, int, Fraction]

#: The most groups ``Dih_n`` one :class:`MultiSymmetrySpace` (or :class:`DihedralUnion`) joins (the paper joins 3).
#: Longer ``ns`` are refused up front with a ``ValueError`` naming ``ns`` and this bound; the space's total number of
#: points is bounded too (:data:`symdesign.lattice.MAX_POINTS`).
MAX_NS = 64


def matrix_set_key(H: Subgroup) -> MatrixSetKey:
    """An exact signature of the matrix set ``{M(g) : g in H}`` of a subgroup of ``Dih_n``: equal keys, equal sets.

    ``C(d)`` acts by the rotations of order ``r = n / d``: ``("C", r, 0)``. ``D(d, i)`` adds the reflections across
    the axes at angles ``pi i / n + pi j / r``: ``("D", r, i / n)``, the smallest axis angle over ``pi``, in
    ``[0, 1 / r)``. ``M`` is faithful, so within one ``Dih_n`` distinct subgroups have distinct keys; the layout
    does not enter.

    Parameters
    ----------
    H : Subgroup
        A subgroup of a :class:`~symdesign.Dihedral`.

    Returns
    -------
    tuple of (str, int, fractions.Fraction)
        ``(kind, rotation order, first reflection axis / pi)``.

    Examples
    --------
    >>> matrix_set_key(Dihedral(3).subgroup("K_0")) == matrix_set_key(Dihedral(5).subgroup("K_0"))
    True
    >>> matrix_set_key(Dihedral(2).subgroup("K_1")), matrix_set_key(Dihedral(4).subgroup("K_2"))
    (('D', 1, Fraction(1, 2)), ('D', 1, Fraction(1, 2)))
    """
    if not isinstance(H, Subgroup):
        raise TypeError(f"H must be a Subgroup of a Dihedral group, got {type(H).__name__}")
    r = H.group.n // H.d
    if H.kind == "cyclic":
        return ("C", r, Fraction(0))
    return ("D", r, Fraction(H.i, H.group.n))


class MultiPoint:
    """A point of one ``Dih_n``'s K-midpoint space as a point of a :class:`MultiSymmetrySpace`.

    Parameters
    ----------
    local : Subgroup or Midpoint
        The point in its own group's space (a subgroup of a :class:`~symdesign.Dihedral`, or a midpoint of two).

    Attributes
    ----------
    local : Subgroup or Midpoint
        What the maps, :func:`~symdesign.point_endpoints` and :func:`~symdesign.effective_order` take.

    Examples
    --------
    >>> p = MultiPoint(Dihedral(4).subgroup("K_0"))
    >>> p, p.n, p.group, p.local
    (Dih_4:K_0, 4, Dihedral(4), K_0)
    """

    __slots__ = ("local", "_hash")

    def __init__(self, local: Point) -> None:
        if not (isinstance(local, Midpoint) or is_subgroup(local)):
            raise TypeError(f"local must be a Subgroup or a Midpoint, got {type(local).__name__}")
        group = point_endpoints(local)[0].group
        if not isinstance(group, Dihedral):
            raise TypeError(f"local must be a point of a Dihedral group, got one of {group!r}")
        object.__setattr__(self, "local", local)
        object.__setattr__(self, "_hash", hash((MultiPoint, local)))

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("MultiPoint is immutable")

    def __reduce__(self) -> tuple:
        return (MultiPoint, (self.local,))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, MultiPoint) and other.local == self.local

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        return self.name

    @property
    def group(self) -> Dihedral:
        """The point's own ``Dih_n``: a design under the point has ``group.n`` root slots.

        Examples
        --------
        >>> MultiPoint(Dihedral(5, "cross").trivial).group
        Dihedral(5, layout='cross')
        """
        return point_endpoints(self.local)[0].group

    @property
    def n(self) -> int:
        """``group.n``, the number of root slots.

        Examples
        --------
        >>> MultiPoint(Dihedral(3).whole).n
        3
        """
        return self.group.n

    @property
    def name(self) -> str:
        """``"<group name>:<local name>"``, unique across ``n``: ``"Dih_4:K_0"``, ``"Dih_4:H_4->K_0@1/3"``.

        Examples
        --------
        >>> G = Dihedral(4); MultiPoint(Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 3))).name
        'Dih_4:H_4->K_0@1/3'
        """
        return f"{self.group.name}:{self.local.name}"


def _check_ns(ns: object) -> tuple[int, ...]:
    """Validate ``ns``: a non-empty list or tuple of at most :data:`MAX_NS` distinct ints in ``[1, MAX_N]``."""
    if not isinstance(ns, (list, tuple)):
        raise TypeError(f"ns must be a tuple or list of ints such as (3, 4, 5), got {type(ns).__name__}")
    if not ns:
        raise ValueError("ns must name at least one n, got an empty sequence")
    if len(ns) > MAX_NS:
        raise ValueError(f"ns must name at most {MAX_NS} groups (symdesign.multispace.MAX_NS), got {len(ns)}")
    out = tuple(check_n(n, f"ns[{i}]") for i, n in enumerate(ns))
    repeated = sorted(n for n, count in Counter(out).items() if count > 1)
    if repeated:
        raise ValueError(f"ns must not repeat an n, got {list(ns)} (repeated: {repeated})")
    return out


_UNIONS: dict[tuple[tuple[int, ...], str], DihedralUnion] = {}


class DihedralUnion:
    """The groups ``Dih_n``, ``n`` in ``ns``, side by side: what :class:`~symdesign.SymmetrySearch` reads from
    ``space.group`` of a :class:`MultiSymmetrySpace`.

    It is not a group (nothing multiplies a ``Dih_3`` element by a ``Dih_4`` one) and not a
    :class:`~symdesign.FiniteGroup`: it offers the subgroups of all its groups as :class:`MultiPoint` objects,
    :attr:`trivial` (that of ``ns[0]``: the search's default start), and a :attr:`key`. Instances are memoised.

    Parameters
    ----------
    ns : tuple of int
        Distinct ``n >= 1``, in the order the points list them.
    layout : {"plus", "cross"}
        The slot layout of every group.

    Examples
    --------
    >>> U = DihedralUnion((3, 4))
    >>> U.name, U.trivial, len(U.subgroups()), U.groups
    ('Dih_{3,4}', Dih_3:H_3, 16, (Dihedral(3), Dihedral(4)))
    """

    ns: tuple[int, ...]
    layout: Layout
    groups: tuple[Dihedral, ...]

    def __new__(cls, ns: Sequence[int], layout: Layout = "plus") -> DihedralUnion:
        ns = _check_ns(ns)
        groups = tuple(Dihedral(n, layout) for n in ns)  # validates layout
        if (ns, layout) not in _UNIONS:
            self = super().__new__(cls)
            self.ns, self.layout, self.groups = ns, layout, groups
            _UNIONS[(ns, layout)] = self
        return _UNIONS[(ns, layout)]

    def __reduce__(self) -> tuple:
        return (DihedralUnion, (self.ns, self.layout))

    def __repr__(self) -> str:
        layout = "" if self.layout == "plus" else ", layout='cross'"
        return f"DihedralUnion({self.ns}{layout})"

    @property
    def name(self) -> str:
        """``"Dih_{3,4,5}"``, for messages.

        Examples
        --------
        >>> DihedralUnion((3, 4, 5)).name
        'Dih_{3,4,5}'
        """
        return "Dih_{" + ",".join(map(str, self.ns)) + "}"

    @property
    def key(self) -> dict[str, Any]:
        """The JSON-able key that :func:`space_from_key` reads: ``family`` :data:`UNION_FAMILY`, ``ns``, ``layout``.

        Examples
        --------
        >>> DihedralUnion((3, 4)).key
        {'family': 'dihedral_union', 'ns': [3, 4], 'layout': 'plus'}
        """
        return {"family": UNION_FAMILY, "ns": list(self.ns), "layout": self.layout}

    @property
    def trivial(self) -> MultiPoint:
        """The trivial group of ``Dih_{ns[0]}`` (joined to every other ``n``'s trivial group).

        Examples
        --------
        >>> DihedralUnion((5, 3)).trivial
        Dih_5:H_5
        """
        return MultiPoint(self.groups[0].trivial)

    def group(self, n: int) -> Dihedral:
        """``Dih_n`` for an ``n`` in :attr:`ns`; a ``ValueError`` naming ``n`` otherwise.

        Examples
        --------
        >>> DihedralUnion((3, 4)).group(4)
        Dihedral(4)
        """
        n = check_int(n, "n", low=1)
        if n not in self.ns:
            raise ValueError(f"n must be one of ns = {self.ns}, got {n}")
        return self.groups[self.ns.index(n)]

    def subgroups(self) -> tuple[MultiPoint, ...]:
        """Every subgroup of every group, ``ns`` in order, each group's by increasing order.

        Examples
        --------
        >>> [H.name for H in DihedralUnion((1, 2)).subgroups()]
        ['Dih_1:H_1', 'Dih_1:K_0', 'Dih_2:H_2', 'Dih_2:H_1', 'Dih_2:K_0', 'Dih_2:K_1', 'Dih_2:H_{1,0}']
        """
        return tuple(MultiPoint(H) for G in self.groups for H in G.subgroups())

    def split(self, name: object, arg: str = "name") -> tuple[Dihedral, str]:
        """``(Dih_n, local name)`` of a point name ``"Dih_<n>:<local name>"``; a ``ValueError`` naming ``arg``.

        Examples
        --------
        >>> DihedralUnion((3, 4)).split("Dih_4:H_4->K_0@1/3")
        (Dihedral(4), 'H_4->K_0@1/3')
        """
        if not isinstance(name, str):
            raise TypeError(f"{arg} must be a str such as 'Dih_4:K_0', got {type(name).__name__}")
        m = re.fullmatch(r"\s*Dih_(\d+)\s*:\s*(.+?)\s*", name)
        if m is None:
            raise ValueError(f"{arg} must be '<group>:<point>' such as 'Dih_4:K_0' or 'Dih_4:H_4->K_0@1/3', "
                             f"got {name!r}")
        n = int(m[1])
        if n not in self.ns:
            raise ValueError(f"{arg} {name!r} names Dih_{n}, which is not in this space's ns = {self.ns}")
        return self.group(n), m[2]

    def subgroup(self, name: str) -> MultiPoint:
        """The subgroup called ``"Dih_<n>:<paper name>"``.

        Examples
        --------
        >>> DihedralUnion((3, 4)).subgroup("Dih_4:H_{2,0}")
        Dih_4:H_{2,0}
        """
        group, local = self.split(name)
        return MultiPoint(group.subgroup(local))


class MultiSymmetrySpace(SymmetrySpace):
    """The K-midpoint spaces of ``Dih_n`` for every ``n`` in ``ns``, joined where two subgroups of different ``n``
    act by the same set of matrices.

    A :class:`~symdesign.SymmetrySpace` in interface (a subclass, so that :class:`~symdesign.SymmetrySearch` takes
    it unchanged): :attr:`points`, :attr:`graph`, :meth:`check_point`, :meth:`neighbors`, :meth:`point`,
    :meth:`to_text`, :meth:`to_dot`; its :attr:`group` is a :class:`DihedralUnion`. ``Neighbor(p)`` is the
    neighbourhood of ``p`` in its own ``Dih_n``'s space, plus, for a subgroup, every subgroup of another ``n`` with
    the same matrix set (:meth:`joined`). A midpoint has no joins. There is no single ``lattice``: each ``n``'s is
    ``spaces[n].lattice``.

    Parameters
    ----------
    ns : tuple of int
        Distinct ``n >= 1`` (default ``(3, 4, 5)``, the paper's); the search starts at ``Dih_{ns[0]}``'s trivial group.
    K : int
        Steps per covering pair inside each lattice, in ``[1, MAX_K]``; all ``n`` together may have at most
        :data:`~symdesign.lattice.MAX_POINTS` points (checked in closed form before any lattice is built).
    layout : {"plus", "cross"}
        The slot layout of every ``n`` (the module docstring's layout rule).

    Attributes
    ----------
    group : DihedralUnion
        The groups side by side.
    spaces : dict of int to SymmetrySpace
        Each ``n``'s own K-midpoint space.

    Examples
    --------
    >>> S = MultiSymmetrySpace(ns=(3, 4, 5), K=3)
    >>> S, len(S.points), sum(len(s.points) for s in S.spaces.values())
    (MultiSymmetrySpace(ns=(3, 4, 5), K=3), 94, 94)
    >>> S.joined(S.point("Dih_4:K_0"))
    (Dih_3:K_0, Dih_5:K_0)
    >>> from symdesign import SymmetrySearch
    >>> SymmetrySearch(S).current
    Dih_3:H_3
    """

    def __init__(self, ns: Sequence[int] = (3, 4, 5), K: int = 3, layout: Layout = "plus") -> None:
        self.group = DihedralUnion(ns, layout)
        self.K = check_K(K)
        check_points(sum(dihedral_space_size(n, self.K) for n in self.group.ns), f"ns = {_short(self.group.ns)} "
                     f"at K = {self.K}")
        self.spaces = {G.n: SymmetrySpace(G, self.K) for G in self.group.groups}

    @property
    def ns(self) -> tuple[int, ...]:
        """The ``n`` of each lattice, in order.

        Examples
        --------
        >>> MultiSymmetrySpace((4, 2), K=1).ns
        (4, 2)
        """
        return self.group.ns

    @property
    def layout(self) -> Layout:
        """The slot layout of every group.

        Examples
        --------
        >>> MultiSymmetrySpace(layout="cross").layout
        'cross'
        """
        return self.group.layout

    def __repr__(self) -> str:
        layout = "" if self.layout == "plus" else ", layout='cross'"
        return f"MultiSymmetrySpace(ns={self.ns}, K={self.K}{layout})"

    @cached_property
    def points(self) -> tuple[MultiPoint, ...]:
        """Every point: each ``n``'s points (its subgroups, then its midpoints), ``ns`` in order.

        Examples
        --------
        >>> len(MultiSymmetrySpace((3, 4, 5), K=1).points)
        24
        """
        return tuple(MultiPoint(p) for s in self.spaces.values() for p in s.points)

    @cached_property
    def _classes(self) -> dict[MatrixSetKey, tuple[MultiPoint, ...]]:
        """The subgroups grouped by matrix set, in order of first appearance."""
        out: dict[MatrixSetKey, list[MultiPoint]] = {}
        for H in self.group.subgroups():
            out.setdefault(matrix_set_key(H.local), []).append(H)
        return {key: tuple(members) for key, members in out.items()}

    @property
    def matrix_sets(self) -> tuple[MatrixSetKey, ...]:
        """The distinct matrix sets of the subgroups (:func:`matrix_set_key`), in order of first appearance.

        Examples
        --------
        >>> len(MultiSymmetrySpace((3, 4, 5), K=1).matrix_sets)  # 24 subgroups, two of them shared by all three n
        20
        """
        return tuple(self._classes)

    @property
    def joins(self) -> tuple[tuple[MultiPoint, ...], ...]:
        """The joined classes: the subgroups of two or more ``n`` that share one matrix set.

        Examples
        --------
        >>> MultiSymmetrySpace((3, 4, 5), K=1).joins
        ((Dih_3:H_3, Dih_4:H_4, Dih_5:H_5), (Dih_3:K_0, Dih_4:K_0, Dih_5:K_0))
        """
        return tuple(members for members in self._classes.values() if len(members) > 1)

    def joined(self, point: MultiPoint) -> tuple[MultiPoint, ...]:
        """The subgroups of the other ``n`` with the same matrix set as ``point`` (none for a midpoint).

        Examples
        --------
        >>> S = MultiSymmetrySpace((2, 4), K=1); S.joined(S.point("Dih_2:H_1"))
        (Dih_4:H_2,)
        """
        point = self.check_point(point)
        if isinstance(point.local, Midpoint):
            return ()
        return tuple(H for H in self._classes[matrix_set_key(point.local)] if H != point)

    @cached_property
    def graph(self) -> nx.DiGraph:
        """Each ``n``'s subdivided lattice (edges towards the upper group, ``join=False``) plus one edge per joined
        pair, from the smaller ``n`` to the larger (``join=True``).

        Examples
        --------
        >>> g = MultiSymmetrySpace((3, 4, 5), K=1).graph
        >>> g.number_of_edges(), sum(j for _, _, j in g.edges(data="join"))
        (41, 6)
        """
        g = nx.DiGraph()
        g.add_nodes_from(self.points)
        for s in self.spaces.values():
            g.add_edges_from((MultiPoint(a), MultiPoint(b), {"join": False}) for a, b in s.graph.edges)
        for members in self.joins:
            g.add_edges_from((a, b, {"join": True}) for i, a in enumerate(members) for b in members[i + 1:])
        return g

    def check_point(self, point: object, name: str = "point") -> MultiPoint:
        """Return ``point`` if it belongs to this space, else raise a ``ValueError``/``TypeError`` naming it.

        Examples
        --------
        >>> S = MultiSymmetrySpace((3, 4), K=1)
        >>> S.check_point(MultiPoint(Dihedral(5).trivial))
        Traceback (most recent call last):
        ...
        ValueError: point lives in Dihedral(5), not in any of this space's Dih_{3,4}
        """
        if not isinstance(point, MultiPoint):
            raise TypeError(f"{name} must be a MultiPoint (a point of a MultiSymmetrySpace, e.g. from "
                            f"space.point('Dih_4:K_0')), got {type(point).__name__}")
        if point.group not in self.group.groups:
            raise ValueError(f"{name} lives in {point.group!r}, not in any of this space's {self.group.name}")
        self.spaces[point.n].check_point(point.local, name)
        return point

    def neighbors(self, point: MultiPoint) -> frozenset[MultiPoint]:
        """``Neighbor(point)`` in its own ``Dih_n``'s space, plus :meth:`joined`.

        Examples
        --------
        >>> S = MultiSymmetrySpace((3, 4, 5), K=3)
        >>> sorted(p.name for p in S.neighbors(S.group.trivial))  # doctest: +NORMALIZE_WHITESPACE
        ['Dih_3:H_3', 'Dih_3:H_3->H_1@1/3', 'Dih_3:H_3->K_0@1/3', 'Dih_3:H_3->K_1@1/3', 'Dih_3:H_3->K_2@1/3',
         'Dih_4:H_4', 'Dih_5:H_5']
        """
        point = self.check_point(point)
        local = self.spaces[point.n].neighbors(point.local)
        return frozenset([*map(MultiPoint, local), *self.joined(point)])

    def point(self, name: str) -> MultiPoint:
        """Parse a point from its :attr:`MultiPoint.name`: ``"Dih_<n>:<subgroup>"`` or ``"Dih_<n>:lower->upper@t"``.

        Examples
        --------
        >>> S = MultiSymmetrySpace((3, 4, 5), K=3)
        >>> S.point("Dih_5:H_5->K_0@2/3").local
        Midpoint(H_5, K_0, 2/3)
        >>> S.point("K_0")
        Traceback (most recent call last):
        ...
        ValueError: name must be '<group>:<point>' such as 'Dih_4:K_0' or 'Dih_4:H_4->K_0@1/3', got 'K_0'
        """
        group, local = self.group.split(name)
        return MultiPoint(self.spaces[group.n].point(local))

    def to_text(self) -> str:
        """A plain-text rendering: each ``n``'s :meth:`SymmetrySpace.to_text`, then one line per joined class.

        Examples
        --------
        >>> print(MultiSymmetrySpace((3, 4, 5), K=1).to_text().splitlines()[-1])
          Dih_3:K_0 = Dih_4:K_0 = Dih_5:K_0    matrices {I, diag(1, -1)}
        """
        lines = [f"{self!r}: {len(self.points)} points, {len(self.joins)} joined classes"]
        for s in self.spaces.values():
            lines.extend("  " + line for line in s.to_text().splitlines())
        lines.append("  joins (same matrix set, one step, no midpoints):")
        width = max((len(" = ".join(p.name for p in c)) for c in self.joins), default=0)
        lines.extend(f"  {' = '.join(p.name for p in c):<{width}}    matrices {_describe(matrix_set_key(c[0].local))}"
                     for c in self.joins)
        return "\n".join(lines)

    def to_dot(self) -> str:
        """A Graphviz DOT rendering: one cluster per ``n`` (subgroups as boxes, midpoints as dots), joins dashed.

        Examples
        --------
        >>> dot = MultiSymmetrySpace((3, 4), K=1).to_dot()
        >>> dot.splitlines()[0], dot.count("style=dashed")
        ('digraph multi_symmetry_space {', 2)
        """
        ids = {p: f"p{i}" for i, p in enumerate(self.points)}
        lines = ["digraph multi_symmetry_space {", "  rankdir=BT;", '  node [fontname="Helvetica"];']
        for n, s in self.spaces.items():
            lines.append(f'  subgraph cluster_{n} {{ label="{s.group.name}";')
            for p in s.points:
                q = MultiPoint(p)
                if isinstance(p, Midpoint):
                    lines.append(f'    {ids[q]} [shape=point, width=0.08, xlabel="{p.t}"];')
                else:
                    lines.append(f'    {ids[q]} [shape=box, label="{p.name}\\n|G|={p.order}"];')
            lines.append("  }")
        for a, b, join in self.graph.edges(data="join"):
            style = "style=dashed, dir=none, constraint=false" if join else "arrowhead=none"
            lines.append(f"  {ids[a]} -> {ids[b]} [{style}];")
        lines.append("}")
        return "\n".join(lines)


def _short(ns: tuple[int, ...]) -> str:
    """``ns`` for a message, elided past 8 entries."""
    return str(list(ns)) if len(ns) <= 8 else f"[{', '.join(map(str, ns[:4]))}, ..., {ns[-1]}] ({len(ns)} groups)"


def _describe(key: MatrixSetKey) -> str:
    """A short text of a matrix set: ``{I, diag(1, -1)}``, ``rotations of order 2``, ... (for :meth:`to_text`)."""
    kind, r, axis = key
    if kind == "C":
        return "{I}" if r == 1 else f"rotations of order {r}"
    if (r, axis) == (1, 0):
        return "{I, diag(1, -1)}"
    return f"{r} rotations, reflection axes from {axis} pi"


def multi_point_features(point: MultiPoint, space: MultiSymmetrySpace) -> np.ndarray:
    """A point of ``space`` as a fixed-size vector: one-hot of its ``n``, one-hot of its lower and of its upper
    subgroup's matrix set (:attr:`MultiSymmetrySpace.matrix_sets`), and ``t``.

    Joined subgroups (the same matrices in two ``n``) differ only in the ``n`` block, so a policy sees what they share.
    ``n`` and the matrix set fix the subgroup, so nothing is lost. Length ``len(ns) + 2 * len(matrix_sets) + 1``.

    Parameters
    ----------
    point : MultiPoint
        A point of ``space``.
    space : MultiSymmetrySpace
        The space.

    Returns
    -------
    numpy.ndarray
        ``float32``, shape ``(len(space.ns) + 2 * len(space.matrix_sets) + 1,)``.

    Examples
    --------
    >>> S = MultiSymmetrySpace((3, 4, 5), K=3)
    >>> f = multi_point_features(S.point("Dih_4:H_4->K_0@2/3"), S)
    >>> f.shape, f[:3].tolist(), f[-1].round(4)
    ((44,), [0.0, 1.0, 0.0], np.float32(0.6667))
    >>> a, b = (multi_point_features(S.point(f"Dih_{n}:K_0"), S) for n in (3, 5))
    >>> bool((a[3:] == b[3:]).all())
    True
    """
    if not isinstance(space, MultiSymmetrySpace):
        raise TypeError(f"space must be a MultiSymmetrySpace, got {type(space).__name__}")
    point = space.check_point(point)
    sets = space.matrix_sets
    lower, upper, t = point_endpoints(point.local)
    out = np.zeros(len(space.ns) + 2 * len(sets) + 1, dtype=np.float32)
    out[space.ns.index(point.n)] = 1.0
    out[len(space.ns) + sets.index(matrix_set_key(lower))] = 1.0
    out[len(space.ns) + len(sets) + sets.index(matrix_set_key(upper))] = 1.0
    out[-1] = float(t)
    return out


def space_from_key(key: object, K: int, name: str = "key") -> SymmetrySpace:
    """The space that a group key and ``K`` name: a :class:`MultiSymmetrySpace` for a :attr:`DihedralUnion.key`,
    else ``SymmetrySpace(group_from_key(key), K)`` (what :meth:`SymmetrySearch.from_state_dict` rebuilds).

    Examples
    --------
    >>> space_from_key(MultiSymmetrySpace((3, 4), K=2).group.key, 2)
    MultiSymmetrySpace(ns=(3, 4), K=2)
    >>> space_from_key(Dihedral(4).key, 3)
    SymmetrySpace(Dihedral(4), K=3)
    """
    if isinstance(key, dict) and key.get("family") == UNION_FAMILY:
        if sorted(key) != ["family", "layout", "ns"]:
            raise ValueError(f"{name} must have the keys ['family', 'layout', 'ns'], got {sorted(key)}")
        return MultiSymmetrySpace(key["ns"], K, key["layout"])
    return SymmetrySpace(group_from_key(key, name), K)
