"""The interface the library needs of a group, and the registry of group families.

:class:`FiniteGroup` and :class:`FiniteSubgroup` (``typing.Protocol``) are all that the lattice, the maps and
detection use of a group. A family (one module of :mod:`symdesign.groups`, as :mod:`~symdesign.groups.dihedral` and
:mod:`~symdesign.groups.cyclic` are) registers its factory with :func:`register_group_family`, so that
:func:`group_from_key` rebuilds its groups from their ``key``.

Examples
--------
>>> from symdesign.groups import Dihedral
>>> group_from_key({"family": "dihedral", "n": 4, "layout": "plus"}) is Dihedral(4)
True
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from typing import Any, Protocol, runtime_checkable

import numpy as np

__all__ = [
    "FiniteGroup",
    "FiniteSubgroup",
    "group_from_key",
    "is_subgroup",
    "register_group_family",
    "register_subgroup_type",
]


@runtime_checkable
class FiniteSubgroup(Protocol):
    """A subgroup of a :class:`FiniteGroup`, as the lattice, the maps and detection use it.

    Members must be hashable, compare equal exactly when they are the same subgroup of the same group, and order
    by inclusion (``<=``, ``<``).

    Attributes
    ----------
    group : FiniteGroup
        The group it is a subgroup of.
    name : str
        A name unique within the group, that ``group.subgroup(name)`` parses back; it must not contain ``->``
        or ``@`` (a midpoint's name joins two subgroup names with them).
    order : int
        The number of elements.
    elements : sequence of hashable
        Its elements (the identity first).
    element_indices : ndarray
        Their positions in ``group.elements``: the rows of ``group.matrices`` and ``group.permutations`` that
        belong to it.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> isinstance(Dihedral(4).subgroup("K_0"), FiniteSubgroup)
    True
    """

    group: Any
    name: str
    order: int
    elements: Sequence[Hashable]
    element_indices: np.ndarray

    def covers(self, other: Any) -> bool:
        """Whether ``other < self`` with no subgroup strictly between."""

    def __le__(self, other: Any) -> bool: ...

    def __lt__(self, other: Any) -> bool: ...

    def __hash__(self) -> int: ...


@runtime_checkable
class FiniteGroup(Protocol):
    """A finite group acting on ``n`` root slots (by permutations) and on vectors (by orthogonal matrices).

    This is all the lattice (:class:`~symdesign.Lattice`, :class:`~symdesign.SymmetrySpace`), the maps
    (:func:`~symdesign.project_vectors` and its siblings, :class:`~symdesign.DesignBatch`) and detection
    (:func:`~symdesign.is_symmetric`, :func:`~symdesign.stabilizer`, :func:`~symdesign.symmetrize`) need of a
    group. :class:`~symdesign.groups.Dihedral` satisfies it; ``docs/concepts.md`` ("Adding a group family") says
    what each member must satisfy.

    Attributes
    ----------
    n : int
        The number of root slots the group permutes (a design for it has ``n`` root slots).
    name : str
        A short display name for messages (``"Dih_4"``).
    key : dict
        A JSON-able dict with a ``"family"`` entry that :func:`group_from_key` turns back into an equal group.
    elements : sequence of hashable
        All elements, the identity first; their positions index :meth:`matrices` and :meth:`permutations`.
    identity : hashable
        ``elements[0]``.
    trivial, whole : FiniteSubgroup
        The subgroups ``{e}`` and the whole group.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> isinstance(Dihedral(4), FiniteGroup)
    True
    """

    n: int
    name: str
    key: dict[str, Any]
    elements: Sequence[Hashable]
    identity: Hashable
    trivial: Any
    whole: Any

    def __len__(self) -> int: ...

    def matrices(self, dim: int = 2) -> np.ndarray:
        """``M(g)`` for every element, shape ``(len(G), dim, dim)``, dim 2 or 3 (``blockdiag(M, 1)``)."""

    def permutations(self, indices: Any = None) -> np.ndarray:
        """``sigma_g`` for the elements at ``indices`` (default: every element), shape ``(len(indices), n)``: row
        ``g`` maps slot ``j`` to ``sigma_g(j)``."""

    def subgroups(self) -> Sequence[Any]:
        """All subgroups, by increasing order (the trivial first, the whole group last)."""

    def subgroup(self, name: str) -> Any:
        """The subgroup called ``name``; a ``ValueError`` naming ``name`` for anything else."""

    def covering_pairs(self) -> Sequence[tuple[Any, Any]]:
        """Every covering pair ``(lower, upper)`` of the subgroup lattice, each once."""


_FAMILIES: dict[str, Callable[..., FiniteGroup]] = {}

# the subgroup classes :func:`is_subgroup` accepts without the protocol check (:func:`register_subgroup_type`)
_SUBGROUP_TYPES: tuple[type, ...] = ()


def register_group_family(family: str, factory: Callable[..., FiniteGroup]) -> None:
    """Let :func:`group_from_key` rebuild groups whose ``key["family"]`` is ``family``: ``factory(**rest)``
    gets the key's other entries.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> register_group_family("dihedral", Dihedral)   # the dihedral family is registered already
    >>> group_from_key({"family": "dihedral", "n": 3, "layout": "plus"})
    Dihedral(3)
    """
    if not isinstance(family, str) or not family:
        raise TypeError(f"family must be a non-empty str, got {family!r}")
    if not callable(factory):
        raise TypeError(f"factory must be callable, got {type(factory).__name__}")
    _FAMILIES[family] = factory


def group_from_key(key: object, name: str = "key") -> FiniteGroup:
    """The group whose :attr:`FiniteGroup.key` is ``key`` (its family registered by
    :func:`register_group_family`).

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> group_from_key(Dihedral(4, "cross").key) is Dihedral(4, "cross")
    True
    >>> group_from_key({"n": 4})
    Traceback (most recent call last):
    ...
    ValueError: key must be a dict with a 'family' entry, got {'n': 4}
    """
    if not isinstance(key, dict) or "family" not in key:
        raise ValueError(f"{name} must be a dict with a 'family' entry, got {key!r}")
    rest = dict(key)
    family = rest.pop("family")
    if not isinstance(family, str) or family not in _FAMILIES:
        raise ValueError(f"{name}['family'] must be one of {sorted(_FAMILIES)}, got {family!r}")
    if not all(isinstance(k, str) for k in rest):
        raise TypeError(f"{name} must have str keys, got {sorted(map(repr, rest))}")
    try:
        return _FAMILIES[family](**rest)
    except (TypeError, ValueError) as err:
        raise type(err)(f"{name} does not name a {family} group: {err}") from None


def is_subgroup(obj: object) -> bool:
    """Whether ``obj`` is a subgroup: an instance of a family's subgroup class or any :class:`FiniteSubgroup`.

    Examples
    --------
    >>> from symdesign.groups import Dihedral
    >>> is_subgroup(Dihedral(4).trivial), is_subgroup("H_4")
    (True, False)
    """
    return isinstance(obj, _SUBGROUP_TYPES) or isinstance(obj, FiniteSubgroup)


def register_subgroup_type(cls: type) -> None:
    """Let :func:`is_subgroup` recognise instances of ``cls`` without the slower protocol check.

    The protocol check reads every member (a lazily computed ``elements`` included), so a family whose subgroups
    are tested often registers its subgroup class here; :func:`is_subgroup` answers the same either way.

    Examples
    --------
    >>> from symdesign.groups import Subgroup
    >>> register_subgroup_type(Subgroup)  # the dihedral family's, registered already
    """
    global _SUBGROUP_TYPES
    if not isinstance(cls, type):
        raise TypeError(f"cls must be a class, got {type(cls).__name__}")
    if cls not in _SUBGROUP_TYPES:
        _SUBGROUP_TYPES = (*_SUBGROUP_TYPES, cls)
