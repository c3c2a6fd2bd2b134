"""Finite groups acting on root slots: the interface the library needs, its registry, and the group families.

A module per job, as escnn lays out its groups (a family is a file):

* :mod:`~symdesign.groups.protocols`: :class:`FiniteGroup` / :class:`FiniteSubgroup` (``typing.Protocol``), all
  that the lattice, the maps and detection use of a group, and the registry of families
  (:func:`register_group_family`, :func:`group_from_key`, :func:`is_subgroup`);
* :mod:`~symdesign.groups.number_theory`: ``MAX_N``, :func:`divisors`, :func:`prime_factors`;
* :mod:`~symdesign.groups.dihedral`: the paper's family ``Dih_n`` (:class:`Dihedral`, :class:`GroupElement`,
  :class:`Subgroup`);
* :mod:`~symdesign.groups.cyclic`: the cyclic family ``C_n`` (:class:`Cyclic`), the example of a family written
  against the interface alone.

Adding a family is one new module here plus its tests (``docs/concepts.md``, "Adding a group family").

Examples
--------
>>> from symdesign.groups import Cyclic, Dihedral, group_from_key
>>> group_from_key(Dihedral(4).key) is Dihedral(4), group_from_key(Cyclic(4).key) is Cyclic(4)
(True, True)
"""

from __future__ import annotations

from .cyclic import Cyclic, CyclicSubgroup
from .dihedral import MAX_PERMUTATION_TABLE, Dihedral, GroupElement, Layout, Subgroup
from .number_theory import MAX_N, check_n, divisors, prime_factors
from .protocols import (
    FiniteGroup,
    FiniteSubgroup,
    group_from_key,
    is_subgroup,
    register_group_family,
    register_subgroup_type,
)

__all__ = [
    "MAX_N",
    "MAX_PERMUTATION_TABLE",
    "Cyclic",
    "CyclicSubgroup",
    "Dihedral",
    "FiniteGroup",
    "FiniteSubgroup",
    "GroupElement",
    "Layout",
    "Subgroup",
    "check_n",
    "divisors",
    "group_from_key",
    "is_subgroup",
    "prime_factors",
    "register_group_family",
    "register_subgroup_type",
]
