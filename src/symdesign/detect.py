"""Symmetry detection and symmetrisation of whole designs.

* :func:`symmetric_elements`, :func:`is_symmetric`: is a design (skeleton and attributes, to a tolerance)
  G-symmetric, i.e. ``s_{alpha_g v} = s_v`` and ``z_{alpha_g v} = M(g) z_v`` for every ``g``?
* :func:`stabilizer`: the largest subgroup under which it is symmetric ("what is this robot's symmetry?").
* :func:`symmetrize`: make a design symmetric at a point: the skeleton by the representatives (each root-slot
  orbit takes its representative slot's subtree), then the attributes by the maps.

Everything here uses the group only through the :class:`~symdesign.group.FiniteGroup` interface; the functions
that take a design alone act with ``Dihedral(design.n, layout)`` unless given ``group``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .design import DesignGraph, DesignNode, _to_numpy
from .group import Dihedral, FiniteGroup, FiniteSubgroup
from .lattice import Point, point_endpoints
from .maps import image_table, project_vectors, symmetrize_scalars

__all__ = ["is_symmetric", "stabilizer", "symmetric_elements", "symmetrize"]


def _attrs(design: DesignGraph, values: Any, default: np.ndarray, name: str) -> np.ndarray:
    arr = default if values is None else _to_numpy(values)
    if arr.ndim != 2 or arr.shape[0] != len(design):
        raise ValueError(f"{name} must have shape ({len(design)}, width) with one row per node, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds NaN or inf values")
    return arr


def _group_for(design: DesignGraph, group: FiniteGroup | None, layout: str) -> FiniteGroup:
    """``group``, or ``Dihedral(design.n, layout)`` when it is None."""
    if group is None:
        if not isinstance(design, DesignGraph):
            raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
        return Dihedral(design.n, layout)  # type: ignore[arg-type]
    if layout != "plus":
        raise ValueError(f"layout must be left at its default when group is given (the group has its own), "
                         f"got layout={layout!r}")
    if not isinstance(group, FiniteGroup):
        raise TypeError(f"group must be a Dihedral (or another symdesign.FiniteGroup), got {type(group).__name__}")
    return group


def _symmetric_mask(
    design: DesignGraph, group: FiniteGroup, vectors: Any, scalars: Any, atol: float
) -> np.ndarray:
    if not isinstance(design, DesignGraph):
        raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
    if design.n != group.n:
        raise ValueError(f"design has n = {design.n} root slots but the group is {group.name}")
    if not (isinstance(atol, (int, float)) and atol >= 0):
        raise ValueError(f"atol must be a float >= 0, got {atol!r}")
    z = _attrs(design, vectors, design.vectors, "vectors")
    s = _attrs(design, scalars, design.scalars, "scalars")
    if z.shape[1] not in (2, 3):
        raise ValueError(f"vectors must have width 2 or 3, got {z.shape[1]}")
    images = image_table(design.skeleton_key, group.permutations())  # (2n, N)
    ok = (images >= 0).all(axis=1)
    if len(design) == 0:
        return ok
    idx = np.where(images >= 0, images, 0)
    M = group.matrices(z.shape[1])
    moved = np.einsum("gab,vb->gva", M, z)  # M(g) z_v
    ok &= (np.abs(z[idx] - moved) <= atol).all(axis=(1, 2))
    ok &= (np.abs(s[idx] - s[None]) <= atol).all(axis=(1, 2)) if s.shape[1] else True
    return ok


def symmetric_elements(
    design: DesignGraph, vectors: Any = None, scalars: Any = None, atol: float = 1e-9, layout: str = "plus",
    group: FiniteGroup | None = None,
) -> tuple[Any, ...]:
    """The elements ``g`` of ``group`` (default ``Dihedral(design.n, layout)``) under which the design is symmetric
    (``vectors``/``scalars`` default to the design's own attributes).

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(4, vector_dim=2)
    >>> D.set_node((0,), vectors=[1.0, 0.0])
    >>> symmetric_elements(D)
    (e, pi_0)
    """
    group = _group_for(design, group, layout)
    mask = _symmetric_mask(design, group, vectors, scalars, atol)
    return tuple(g for g, m in zip(group.elements, mask) if m)


def is_symmetric(
    design: DesignGraph, H: Point, vectors: Any = None, scalars: Any = None, atol: float = 1e-9
) -> bool:
    """Whether the design is ``H``-symmetric: skeleton closed under ``H`` and attributes related by ``M``.

    For a midpoint ``(G, G', t)`` this asks for ``G``-symmetry, which Theorem 3 guarantees.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4, vector_dim=2)
    >>> z = sd.project_vectors(D, G.subgroup("H_2"), np.random.default_rng(0).normal(size=(4, 2)))
    >>> is_symmetric(D, G.subgroup("H_2"), vectors=z), is_symmetric(D, G.subgroup("H_1"), vectors=z)
    (True, False)
    """
    lo, _, _ = point_endpoints(H)
    mask = _symmetric_mask(design, lo.group, vectors, scalars, atol)
    return bool(mask[lo.element_indices].all())


def stabilizer(
    design: DesignGraph, vectors: Any = None, scalars: Any = None, atol: float = 1e-9, layout: str = "plus",
    group: FiniteGroup | None = None,
) -> FiniteSubgroup:
    """The largest subgroup ``H`` of ``group`` (default ``Dihedral(design.n, layout)``) under which the design is
    symmetric.

    The symmetric elements of an exactly symmetric design form a subgroup, which is returned. With a tolerance
    they may not (approximate equality is not transitive); then the largest subgroup all of whose elements pass
    is returned (ties: the first in ``group.subgroups()`` order, reversed). Both are the first subgroup, from the
    largest down, all of whose elements pass.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4)
    >>> stabilizer(D).name
    'H_{1,0}'
    >>> _ = D.add_child((0,)); _ = D.add_child((2,))
    >>> stabilizer(D).name
    'H_{2,0}'
    """
    group = _group_for(design, group, layout)
    mask = _symmetric_mask(design, group, vectors, scalars, atol)
    for K in reversed(group.subgroups()):
        if mask[K.element_indices].all():
            return K
    raise AssertionError("unreachable: the trivial subgroup always passes")


def symmetrize(design: DesignGraph, point: Point, scalar_mode: str = "representative") -> DesignGraph:
    """A symmetric copy of ``design`` at ``point``.

    The skeleton is made closed under the point's upper group ``G'`` by the representatives: each root-slot
    orbit takes the subtree of its representative slot (the smallest), nodes keeping their own attributes where
    they exist and taking the representative's (moved by ``M``) where they are new. Then the attribute maps are
    applied: :func:`~symdesign.project_vectors` and :func:`~symdesign.symmetrize_scalars` (``scalar_mode``).
    A design that is already symmetric comes back unchanged.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4, vector_dim=2)
    >>> _ = D.add_child((0,)); D.set_node((0, 0), vectors=[1.0, 0.5])
    >>> E = symmetrize(D, G.subgroup("H_1"))
    >>> E.nodes
    ((0,), (1,), (2,), (3,), (0, 0), (1, 0), (2, 0), (3, 0))
    >>> np.round(E.vectors[4:], 6) + 0.0
    array([[ 1. ,  0.5],
           [-0.5,  1. ],
           [-1. , -0.5],
           [ 0.5, -1. ]])
    >>> stabilizer(E).name
    'H_1'
    """
    if not isinstance(design, DesignGraph):
        raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
    _, hi, _ = point_endpoints(point)
    group = hi.group
    if design.n != group.n:
        raise ValueError(f"design has n = {design.n} root slots but the point lives in {group.name}")
    perms = group.permutations()[hi.element_indices]
    M = group.matrices(design.vector_dim)[hi.element_indices]
    out = design.copy()
    for j in range(design.n):
        r = int(perms[:, j].min())  # the representative slot of j's orbit
        if r == j:
            continue
        g = int(np.argmax(perms[:, r] == j))  # an element with sigma_g(r) = j
        out.set_subtree((j,), _merge(_slot_tree(design, r), _slot_tree(design, j), M[g]))
    vectors = project_vectors(out, point, out.vectors)
    scalars = symmetrize_scalars(out, point, out.scalars, mode=scalar_mode) if out.scalar_dim else None
    out.set_attributes(scalars=scalars, vectors=vectors)
    return out


def _slot_tree(design: DesignGraph, j: int) -> DesignNode | None:
    return design.subtree((j,)) if (j,) in design else None


def _merge(rep: DesignNode | None, own: DesignNode | None, M: np.ndarray) -> DesignNode | None:
    """The representative's subtree moved by ``M``, keeping ``own``'s attributes where ``own`` has the node."""
    if rep is None:
        return None
    if own is None:
        return rep.moved(M)
    children = tuple(_merge(c, own.children[i] if i < len(own.children) else None, M)
                     for i, c in enumerate(rep.children))
    return DesignNode(own.scalars, own.vectors, children)  # type: ignore[arg-type]
