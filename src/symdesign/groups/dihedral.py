"""The dihedral family ``Dih_n`` of the paper: :class:`Dihedral`, its elements and its subgroups in closed form.

Conventions (``docs/concepts.md``, "The group Dih_n" and "Slot layouts"):

* an element is ``(k, s)`` meaning ``rho^k pi^s``; the paper's ``pi_k`` is ``(k, 1)``;
* ``(k1, s1)(k2, s2) = (k1 + (-1)^s1 k2 mod n, s1 xor s2)``;
* ``M(k, 0) = R(2 pi k / n)`` and ``M(k, 1) = R(2 pi k / n) diag(1, -1)``;
* root slot ``j`` sits at angle ``theta0 + 2 pi j / n`` with ``theta0 = 0`` (layout ``"plus"``) or
  ``theta0 = pi / n`` (layout ``"cross"``); the slot permutation ``sigma_g`` is defined by
  ``M(g) u_j = u_{sigma_g(j)}``.

Subgroups are enumerated in closed form: ``C(d) = <rho^d>`` for every divisor ``d`` of ``n`` and
``D(d, i) = <rho^d, rho^i pi>`` for ``0 <= i < d``. The family satisfies :class:`~symdesign.groups.FiniteGroup` and
is registered as ``"dihedral"``.

Examples
--------
>>> G = Dihedral(4)
>>> G.name, len(G.subgroups()), G.subgroup("K_0").order
('Dih_4', 10, 2)
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Iterator
from functools import cached_property
from typing import Any, Literal

import numpy as np

from ..validation import check_int
from .number_theory import check_n, divisors, is_prime, prime_factors
from .protocols import register_group_family, register_subgroup_type

__all__ = ["MAX_PERMUTATION_TABLE", "Dihedral", "GroupElement", "Layout", "Subgroup"]

Layout = Literal["plus", "cross"]
_LAYOUTS = ("plus", "cross")

#: The most entries (``len(G) x n``) :meth:`Dihedral.permutations` builds as one table; beyond it, ask for the rows of
#: the elements needed (``permutations(indices)``), which is what the library does.
MAX_PERMUTATION_TABLE = 2**27


class GroupElement:
    """An element ``rho^k pi^s`` of a :class:`Dihedral` group.

    Elements are immutable and hashable; ``a @ b`` is the product and ``~a`` the inverse.

    Examples
    --------
    >>> G = Dihedral(4)
    >>> r, p = G.rotation(1), G.reflection(0)
    >>> r @ p
    pi_1
    >>> ~r
    rho^3
    >>> (r @ p).order
    2
    """

    __slots__ = ("group", "k", "s", "_hash")

    def __init__(self, group: Dihedral, k: int, s: int) -> None:
        if not isinstance(group, Dihedral):
            raise TypeError(f"group must be a Dihedral, got {type(group).__name__}")
        s = check_int(s, "s")
        if s not in (0, 1):
            raise ValueError(f"s must be 0 or 1, got {s}")
        self.group = group
        self.k = check_int(k, "k") % group.n
        self.s = s
        self._hash = hash((group.n, group.layout, self.k, self.s))

    def __setattr__(self, name: str, value: object) -> None:
        if hasattr(self, "_hash"):
            raise AttributeError("GroupElement is immutable")
        object.__setattr__(self, name, value)

    def _check_same_group(self, other: object, name: str) -> GroupElement:
        if not isinstance(other, GroupElement):
            raise TypeError(f"{name} must be a GroupElement, got {type(other).__name__}")
        if other.group is not self.group:
            raise ValueError(f"{name} belongs to {other.group!r}, not to {self.group!r}")
        return other

    def __matmul__(self, other: GroupElement) -> GroupElement:
        other = self._check_same_group(other, "other")
        sign = -1 if self.s else 1
        return GroupElement(self.group, self.k + sign * other.k, self.s ^ other.s)

    def __invert__(self) -> GroupElement:
        return GroupElement(self.group, -self.k if self.s == 0 else self.k, self.s)

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, GroupElement)
            and other.group is self.group
            and other.k == self.k
            and other.s == self.s
        )

    def __hash__(self) -> int:
        return self._hash

    def __repr__(self) -> str:
        if self.s:
            return f"pi_{self.k}"
        return "e" if self.k == 0 else f"rho^{self.k}"

    @property
    def is_identity(self) -> bool:
        """Whether this is the identity ``e = rho^0``.

        Examples
        --------
        >>> Dihedral(3).identity.is_identity
        True
        """
        return self.k == 0 and self.s == 0

    @property
    def order(self) -> int:
        """The order of the element: 2 for reflections, ``n / gcd(k, n)`` for rotations.

        Examples
        --------
        >>> Dihedral(6).rotation(4).order
        3
        """
        if self.s:
            return 2
        return self.group.n // math.gcd(self.k, self.group.n)

    @property
    def matrix(self) -> np.ndarray:
        """The 2x2 orthogonal matrix ``M(g)`` (read-only).

        Examples
        --------
        >>> Dihedral(4).rotation(1).matrix.round(12) + 0.0
        array([[ 0., -1.],
               [ 1.,  0.]])
        """
        return self.group.matrices(2)[self.group.index(self)]

    def matrix_nd(self, dim: int) -> np.ndarray:
        """``M(g)`` for vectors of width ``dim`` (2, or 3 as ``blockdiag(M, 1)``: z is untouched).

        Examples
        --------
        >>> Dihedral(4).reflection(0).matrix_nd(3)
        array([[ 1.,  0.,  0.],
               [ 0., -1.,  0.],
               [ 0.,  0.,  1.]])
        """
        return self.group.matrices(dim)[self.group.index(self)]

    @property
    def permutation(self) -> tuple[int, ...]:
        """The slot permutation ``sigma_g`` as a tuple: slot ``j`` goes to ``permutation[j]``.

        Examples
        --------
        >>> Dihedral(4).rotation(1).permutation
        (1, 2, 3, 0)
        >>> Dihedral(4, layout="cross").reflection(0).permutation
        (3, 2, 1, 0)
        """
        return tuple(int(x) for x in self.group.permutations([self.group.index(self)])[0])

    def permutation_matrix(self) -> np.ndarray:
        """The n x n matrix ``P_g`` with ``P_g e_j = e_{sigma_g(j)}`` (the appendix's convention).

        Examples
        --------
        >>> Dihedral(4).rotation(1).permutation_matrix().astype(int)[0]
        array([0, 0, 0, 1])
        """
        n = self.group.n
        P = np.zeros((n, n))
        P[list(self.permutation), np.arange(n)] = 1.0
        return P


_GROUPS: dict[tuple[int, str], Dihedral] = {}


class Dihedral:
    """The dihedral group ``Dih_n`` of order ``2n`` acting on ``n`` root slots.

    Instances are memoised: ``Dihedral(4) is Dihedral(4)``.

    Parameters
    ----------
    n : int
        The number of root slots, ``n >= 1``.
    layout : {"plus", "cross"}
        ``"plus"`` puts slot 0 on +x (``theta0 = 0``, the paper's figures); ``"cross"`` puts the slots between the
        axes (``theta0 = pi / n``, like the gymnasium Ant).

    Examples
    --------
    >>> G = Dihedral(4)
    >>> len(G), G.identity, G.elements[:3]
    (8, e, (e, rho^1, rho^2))
    >>> len(G.subgroups())
    10
    >>> G.subgroup("H_{2,0}").elements
    (e, rho^2, pi_0, pi_2)
    """

    n: int
    layout: Layout

    def __new__(cls, n: int, layout: Layout = "plus") -> Dihedral:
        n = check_n(n)
        if layout not in _LAYOUTS:
            raise ValueError(f"layout must be one of {_LAYOUTS}, got {layout!r}")
        key = (n, layout)
        if key not in _GROUPS:
            self = super().__new__(cls)
            self.n = n
            self.layout = layout
            self._subgroups = None
            self._made: dict[tuple[str, int, int], Subgroup] = {}
            _GROUPS[key] = self
        return _GROUPS[key]

    def __reduce__(self) -> tuple[type, tuple[int, str]]:
        return (Dihedral, (self.n, self.layout))

    def __repr__(self) -> str:
        return f"Dihedral({self.n})" if self.layout == "plus" else f"Dihedral({self.n}, layout='cross')"

    def __len__(self) -> int:
        return 2 * self.n

    @property
    def name(self) -> str:
        """``"Dih_n"``, for messages.

        Examples
        --------
        >>> Dihedral(6).name
        'Dih_6'
        """
        return f"Dih_{self.n}"

    @property
    def key(self) -> dict[str, Any]:
        """The JSON-able key that :func:`group_from_key` turns back into this group.

        Examples
        --------
        >>> Dihedral(4).key
        {'family': 'dihedral', 'n': 4, 'layout': 'plus'}
        """
        return {"family": "dihedral", "n": self.n, "layout": self.layout}

    def __iter__(self) -> Iterator[GroupElement]:
        return iter(self.elements)

    def __contains__(self, g: object) -> bool:
        return isinstance(g, GroupElement) and g.group is self

    # ------------------------------------------------------------------ elements
    @property
    def theta0(self) -> float:
        """The angle of root slot 0: 0 for ``"plus"``, ``pi / n`` for ``"cross"``.

        Examples
        --------
        >>> Dihedral(4, layout="cross").theta0 == math.pi / 4
        True
        """
        return 0.0 if self.layout == "plus" else math.pi / self.n

    @cached_property
    def elements(self) -> tuple[GroupElement, ...]:
        """All 2n elements: rotations ``rho^0..rho^{n-1}``, then reflections ``pi_0..pi_{n-1}``.

        Examples
        --------
        >>> Dihedral(2).elements
        (e, rho^1, pi_0, pi_1)
        """
        return tuple(GroupElement(self, k, s) for s in (0, 1) for k in range(self.n))

    def index(self, g: GroupElement) -> int:
        """The position of ``g`` in :attr:`elements` (``k + n s``).

        Examples
        --------
        >>> G = Dihedral(3); G.index(G.reflection(1))
        4
        """
        if not isinstance(g, GroupElement):
            raise TypeError(f"g must be a GroupElement, got {type(g).__name__}")
        if g.group is not self:
            raise ValueError(f"g belongs to {g.group!r}, not to {self!r}")
        return g.k + self.n * g.s

    @property
    def identity(self) -> GroupElement:
        """The identity element ``e``.

        Examples
        --------
        >>> Dihedral(5).identity
        e
        """
        return self.element(0, 0)

    def element(self, k: int, s: int) -> GroupElement:
        """The element ``rho^k pi^s``.

        Examples
        --------
        >>> Dihedral(4).element(3, 1)
        pi_3
        """
        return GroupElement(self, k, s)

    def rotation(self, k: int) -> GroupElement:
        """``rho^k``, the counter-clockwise rotation by ``2 pi k / n``.

        Examples
        --------
        >>> Dihedral(4).rotation(5)
        rho^1
        """
        return self.element(k, 0)

    def reflection(self, k: int) -> GroupElement:
        """``pi_k = rho^k pi``, where ``pi`` mirrors across the x-axis.

        Examples
        --------
        >>> Dihedral(4).reflection(2).matrix.round(12) + 0.0
        array([[-1.,  0.],
               [ 0.,  1.]])
        """
        return self.element(k, 1)

    # ----------------------------------------------------------- representations
    def matrices(self, dim: int = 2) -> np.ndarray:
        """All representation matrices stacked in :attr:`elements` order, shape ``(2n, dim, dim)`` (read-only).

        ``dim`` is 2, or 3 for ``blockdiag(M, 1)``.

        Examples
        --------
        >>> Dihedral(3).matrices(3).shape
        (6, 3, 3)
        """
        if dim not in (2, 3):
            raise ValueError(f"dim must be 2 or 3 (vector width), got {dim!r}")
        cache = self.__dict__.setdefault("_matrices", {})
        if dim not in cache:
            n = self.n
            ang = 2 * np.pi * np.arange(n) / n
            c, s = np.cos(ang), np.sin(ang)
            R = np.zeros((n, 2, 2))
            R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1] = c, -s, s, c
            # exact values where the angle is a multiple of pi/2, so symmetric inputs stay exactly symmetric
            R = np.where(np.abs(R) < 1e-15, 0.0, R)
            Mref = R * np.array([1.0, -1.0])  # R diag(1, -1): negate the second column
            M2 = np.concatenate([R, Mref])
            M = np.zeros((2 * n, dim, dim))
            M[:, :2, :2] = M2
            if dim == 3:
                M[:, 2, 2] = 1.0
            M.flags.writeable = False
            cache[dim] = M
        return cache[dim]

    def permutations(self, indices: Any = None) -> np.ndarray:
        """Slot permutations in :attr:`elements` order, shape ``(len(indices), n)``: row ``g`` maps
        ``j -> sigma_g(j)``; ``indices`` (positions in :attr:`elements`) default to every element.

        Rows are computed on demand, ``O(n)`` each; the whole table (``2n x n``) is built only up to
        :data:`MAX_PERMUTATION_TABLE` entries.

        Examples
        --------
        >>> Dihedral(3).permutations()
        array([[0, 1, 2],
               [1, 2, 0],
               [2, 0, 1],
               [0, 2, 1],
               [1, 0, 2],
               [2, 1, 0]])
        >>> Dihedral(20000).permutations([1])[0, :4]
        array([1, 2, 3, 4])
        """
        n = self.n
        if indices is None:
            if 2 * n * n > MAX_PERMUTATION_TABLE:
                raise ValueError(f"permutations() of {self!r} would be a {2 * n} x {n} table, beyond "
                                 f"MAX_PERMUTATION_TABLE = {MAX_PERMUTATION_TABLE} entries; ask for the rows needed: "
                                 f"permutations(indices)")
            if "_perms" not in self.__dict__:
                P = self.permutations(np.arange(2 * n))
                P.flags.writeable = False
                self.__dict__["_perms"] = P
            return self.__dict__["_perms"]
        idx = np.asarray(indices)
        if idx.ndim != 1 or not (np.issubdtype(idx.dtype, np.integer) or idx.size == 0):
            raise TypeError(f"indices must be a 1-d sequence of element positions, got shape {idx.shape} of "
                            f"dtype {idx.dtype}")
        if idx.size and (idx.min() < 0 or idx.max() >= 2 * n):
            raise ValueError(f"indices must lie in [0, {2 * n}) (positions in elements), got {idx.min()}..{idx.max()}")
        k, s = (idx % n)[:, None], (idx // n)[:, None]
        j = np.arange(n)[None, :]
        shift = 0 if self.layout == "plus" else 1
        return np.where(s == 0, (j + k) % n, (k - shift - j) % n).astype(np.intp)

    def slot_angles(self) -> np.ndarray:
        """The angle of each root slot, ``theta0 + 2 pi j / n``.

        Examples
        --------
        >>> Dihedral(4).slot_angles() / np.pi
        array([0. , 0.5, 1. , 1.5])
        """
        return self.theta0 + 2 * np.pi * np.arange(self.n) / self.n

    def slot_vectors(self) -> np.ndarray:
        """The unit vectors ``u_j`` pointing at each root slot, shape ``(n, 2)``.

        Examples
        --------
        >>> Dihedral(2).slot_vectors().round(12) + 0.0
        array([[ 1.,  0.],
               [-1.,  0.]])
        """
        a = self.slot_angles()
        return np.stack([np.cos(a), np.sin(a)], axis=-1)

    # ---------------------------------------------------------------- subgroups
    def subgroups(self) -> tuple[Subgroup, ...]:
        """All ``sum_{w | n} (1 + w)`` subgroups, in closed form, ordered by order then family.

        Examples
        --------
        >>> [H.name for H in Dihedral(4).subgroups()]
        ['H_4', 'H_2', 'K_0', 'K_1', 'K_2', 'K_3', 'H_1', 'H_{2,0}', 'H_{2,1}', 'H_{1,0}']
        """
        if self._subgroups is None:
            subs = []
            for d in reversed(divisors(self.n)):  # order n/d increasing
                subs.append(self._lookup("cyclic", d, 0))
                subs.extend(self._lookup("dihedral", d, i) for i in range(d))
            subs.sort(key=lambda H: (H.order, H.kind != "cyclic"))
            self._subgroups = tuple(subs)
        return self._subgroups

    def cyclic(self, d: int) -> Subgroup:
        """``C(d) = <rho^d>`` for a divisor ``d`` of ``n`` (paper name ``H_d``).

        Examples
        --------
        >>> Dihedral(6).cyclic(2).elements
        (e, rho^2, rho^4)
        """
        d = check_int(d, "d", low=1)
        if self.n % d:
            raise ValueError(f"d must divide n = {self.n}, got d = {d}")
        return self._lookup("cyclic", d, 0)

    def dihedral(self, d: int, i: int) -> Subgroup:
        """``D(d, i) = <rho^d, rho^i pi>`` for ``d | n`` and ``0 <= i < d``.

        Examples
        --------
        >>> Dihedral(4).dihedral(2, 1).name
        'H_{2,1}'
        """
        d = check_int(d, "d", low=1)
        if self.n % d:
            raise ValueError(f"d must divide n = {self.n}, got d = {d}")
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not 0 <= i < d:
            raise ValueError(f"i must be an int with 0 <= i < d = {d}, got {i!r}")
        return self._lookup("dihedral", d, int(i))

    def _lookup(self, kind: str, d: int, i: int) -> Subgroup:
        """The subgroup ``(kind, d, i)`` (already validated), made once: single lookups never enumerate."""
        key = (kind, d, i)
        if key not in self._made:
            self._made[key] = Subgroup(self, kind, d, i)
        return self._made[key]

    def subgroup(self, name: str) -> Subgroup:
        """Look a subgroup up by its paper name: ``"H_d"``, ``"K_i"`` or ``"H_{d,i}"``.

        Examples
        --------
        >>> G = Dihedral(4)
        >>> G.subgroup("K_0").elements
        (e, pi_0)
        >>> G.subgroup("H_4").order
        1
        """
        if not isinstance(name, str):
            raise TypeError(f"name must be a str such as 'H_4', 'K_0' or 'H_{{2,0}}', got {type(name).__name__}")
        key = _parse_name(re.sub(r"\s+", "", name)[:64], self.n)
        if key is None:
            few = ", ".join(H.name for H in self.subgroups()[:12]) if self.n <= 64 else "H_d, K_i, H_{d,i}"
            raise ValueError(f"name {name[:80]!r} is not a subgroup of {self!r}; its subgroups are {few}"
                             + (", ..." if self.n > 4 else ""))
        return self._lookup(*key)

    @property
    def trivial(self) -> Subgroup:
        """The trivial subgroup ``{e}`` (paper name ``H_n``).

        Examples
        --------
        >>> Dihedral(4).trivial.name
        'H_4'
        """
        return self.cyclic(self.n)

    @property
    def whole(self) -> Subgroup:
        """The whole group as a subgroup, ``D(1, 0)`` (paper name ``H_{1,0}``; ``K_0`` when n = 1).

        Examples
        --------
        >>> Dihedral(4).whole.name
        'H_{1,0}'
        """
        return self.dihedral(1, 0)

    def subgroup_generated(self, elements: object) -> Subgroup:
        """The smallest subgroup containing the given elements, in closed form.

        Examples
        --------
        >>> G = Dihedral(6)
        >>> G.subgroup_generated([G.rotation(2), G.reflection(1)]).name
        'H_{2,1}'
        >>> G.subgroup_generated(5)
        Traceback (most recent call last):
        ...
        TypeError: elements must be an iterable of GroupElements of Dihedral(6), got 5 of type int
        """
        if isinstance(elements, (str, bytes)) or not isinstance(elements, Iterable):
            raise TypeError(f"elements must be an iterable of GroupElements of {self!r}, got {elements!r} of type "
                            f"{type(elements).__name__}")
        d = self.n
        refl = None
        for j, g in enumerate(elements):
            if not isinstance(g, GroupElement):
                raise TypeError(f"elements[{j}] must be a GroupElement of {self!r}, got {g!r} of type "
                                f"{type(g).__name__}")
            if g.group is not self:
                raise ValueError(f"elements[{j}] belongs to {g.group!r}, not to {self!r}")
            if g.s == 0:
                d = math.gcd(d, g.k)
            elif refl is None:
                refl = g.k
            else:
                d = math.gcd(d, g.k - refl)
        if refl is None:
            return self.cyclic(d)
        return self.dihedral(d, refl % d)

    def covering_pairs(self) -> list[tuple[Subgroup, Subgroup]]:
        """Every covering pair ``(lower, upper)``, in closed form: ``C(d)`` is covered by ``C(d/p)`` for each prime
        ``p | d`` and by every ``D(d, i)``; ``D(d, i)`` by ``D(d/p, i mod d/p)``.

        Examples
        --------
        >>> Dihedral(2).covering_pairs()[:3]
        [(H_2, H_1), (H_2, K_0), (H_2, K_1)]
        """
        keys = self._made
        primes = {d: prime_factors(d) for d in {H.d for H in self.subgroups()}}
        pairs = []
        for H in self.subgroups():
            d = H.d
            if H.kind == "cyclic":
                pairs.extend((H, keys[("cyclic", d // p, 0)]) for p in primes[d])
                pairs.extend((H, keys[("dihedral", d, i)]) for i in range(d))
            else:
                pairs.extend((H, keys[("dihedral", d // p, H.i % (d // p))]) for p in primes[d])
        return pairs


class Subgroup:
    """A subgroup of ``Dih_n`` in closed form: cyclic ``C(d)`` or dihedral ``D(d, i)``.

    Obtain subgroups from :meth:`Dihedral.subgroups`, :meth:`Dihedral.subgroup` (by paper name),
    :meth:`Dihedral.cyclic` or :meth:`Dihedral.dihedral`. Comparison operators are inclusion.

    Examples
    --------
    >>> G = Dihedral(4)
    >>> K0, H20 = G.subgroup("K_0"), G.subgroup("H_{2,0}")
    >>> K0 < H20, H20 <= K0, K0.order, H20.generators
    (True, False, 2, (rho^2, pi_0))
    >>> G.reflection(2) in H20
    True
    """

    __slots__ = ("group", "kind", "d", "i", "_hash", "__dict__")

    def __init__(self, group: Dihedral, kind: str, d: int, i: int) -> None:
        self.group = group
        self.kind = kind
        self.d = d
        self.i = i
        self._hash = hash((group.n, group.layout, kind, d, i))

    def __reduce__(self) -> tuple:
        return (_subgroup_from_key, (self.group, self.kind, self.d, self.i))

    @property
    def name(self) -> str:
        """The paper's name: ``H_d`` (cyclic), ``K_i`` (``D(n, i)``) or ``H_{d,i}`` (``D(d, i)``, d < n).

        Examples
        --------
        >>> Dihedral(6).dihedral(3, 2).name
        'H_{3,2}'
        """
        if self.kind == "cyclic":
            return f"H_{self.d}"
        if self.d == self.group.n:
            return f"K_{self.i}"
        return f"H_{{{self.d},{self.i}}}"

    def __repr__(self) -> str:
        return self.name

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Subgroup)
            and other.group is self.group
            and (other.kind, other.d, other.i) == (self.kind, self.d, self.i)
        )

    @property
    def order(self) -> int:
        """``|H|``: ``n / d`` for ``C(d)``, ``2n / d`` for ``D(d, i)``.

        Examples
        --------
        >>> Dihedral(4).subgroup("H_{2,1}").order
        4
        """
        return (self.group.n // self.d) * (2 if self.kind == "dihedral" else 1)

    def __len__(self) -> int:
        return self.order

    @property
    def generators(self) -> tuple[GroupElement, ...]:
        """The generators ``(rho^d,)`` or ``(rho^d, pi_i)``; the identity is left out (trivial: ``()``).

        Examples
        --------
        >>> Dihedral(4).subgroup("K_1").generators
        (pi_1,)
        """
        G = self.group
        gens = [] if self.d == G.n else [G.rotation(self.d)]
        if self.kind == "dihedral":
            gens.append(G.reflection(self.i))
        return tuple(gens)

    @cached_property
    def elements(self) -> tuple[GroupElement, ...]:
        """The elements, rotations first, each family by increasing ``k``.

        Examples
        --------
        >>> Dihedral(4).subgroup("H_1").elements
        (e, rho^1, rho^2, rho^3)
        """
        G = self.group
        rots = [G.rotation(k) for k in range(0, G.n, self.d)]
        if self.kind == "cyclic":
            return tuple(rots)
        return tuple(rots) + tuple(G.reflection(k) for k in range(self.i, G.n, self.d))

    @cached_property
    def element_indices(self) -> np.ndarray:
        """Indices of :attr:`elements` into ``group.elements`` (read-only array).

        Examples
        --------
        >>> Dihedral(4).subgroup("K_0").element_indices
        array([0, 4])
        """
        n = self.group.n
        idx = np.arange(0, n, self.d)
        if self.kind == "dihedral":
            idx = np.concatenate([idx, n + np.arange(self.i, n, self.d)])
        idx.flags.writeable = False
        return idx

    def __contains__(self, g: object) -> bool:
        if not isinstance(g, GroupElement) or g.group is not self.group:
            return False
        if g.s == 0:
            return g.k % self.d == 0
        return self.kind == "dihedral" and g.k % self.d == self.i

    def __iter__(self) -> Iterator[GroupElement]:
        return iter(self.elements)

    def _check_other(self, other: object) -> Subgroup:
        if not isinstance(other, Subgroup):
            return NotImplemented  # type: ignore[return-value]
        if other.group is not self.group:
            raise ValueError(f"other is a subgroup of {other.group!r}, not of {self.group!r}")
        return other

    def __le__(self, other: Subgroup) -> bool:
        o = self._check_other(other)
        if o is NotImplemented:
            return NotImplemented
        if self.d % o.d:
            return False
        if self.kind == "cyclic":
            return True
        return o.kind == "dihedral" and self.i % o.d == o.i

    def __lt__(self, other: Subgroup) -> bool:
        r = self.__le__(other)
        return r if r is NotImplemented else (r and self != other)

    def __ge__(self, other: Subgroup) -> bool:
        o = self._check_other(other)
        return NotImplemented if o is NotImplemented else o.__le__(self)

    def __gt__(self, other: Subgroup) -> bool:
        o = self._check_other(other)
        return NotImplemented if o is NotImplemented else o.__lt__(self)

    def covers(self, other: Subgroup) -> bool:
        """Whether ``other < self`` with no subgroup strictly between (a covering pair).

        Examples
        --------
        >>> G = Dihedral(4)
        >>> G.subgroup("H_{2,0}").covers(G.subgroup("K_0")), G.whole.covers(G.trivial)
        (True, False)
        """
        o = self._check_other(other)
        if o is NotImplemented:
            raise TypeError(f"other must be a Subgroup, got {type(other).__name__}")
        if not o < self:
            return False
        ratio = self.order // o.order
        if o.kind == self.kind:
            return is_prime(ratio)  # C(d) < C(d/p) or D(d, i) < D(d/p, i mod d/p), p prime
        return ratio == 2  # cyclic C(d) below dihedral D(d, i)

    @property
    def index(self) -> int:
        """``[Dih_n : H] = 2n / |H|``.

        Examples
        --------
        >>> Dihedral(4).subgroup("K_0").index
        4
        """
        return 2 * self.group.n // self.order


register_group_family("dihedral", Dihedral)
register_subgroup_type(Subgroup)


def _parse_name(key: str, n: int) -> tuple[str, int, int] | None:
    """``(kind, d, i)`` of the subgroup of ``Dih_n`` named ``key`` (``H_d``, ``K_i``, ``H_{d,i}``), else None."""
    m = re.fullmatch(r"H_\{?(\d+),(\d+)\}?", key)
    if m:
        d, i = int(m[1]), int(m[2])
        return ("dihedral", d, i) if d < n and n % d == 0 and i < d else None
    m = re.fullmatch(r"([HK])_\{?(\d+)\}?", key)
    if not m:
        return None
    x = int(m[2])
    if m[1] == "K":
        return ("dihedral", n, x) if x < n else None
    return ("cyclic", x, 0) if 1 <= x <= n and n % x == 0 else None


def _subgroup_from_key(group: Dihedral, kind: str, d: int, i: int) -> Subgroup:
    return group._lookup(kind, d, i)
