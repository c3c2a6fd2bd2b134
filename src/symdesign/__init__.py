"""symdesign: symmetry-aware robot design (SARD, Dong et al., ICML 2023) as a plug-and-play library.

The core needs only numpy and networkx; functions given torch tensors compute in torch.

Examples
--------
>>> import symdesign as sd
>>> G = sd.Dihedral(4)
>>> [H.name for H in sd.Lattice.of(G).neighbors(G.subgroup("K_0"))] != []
True
"""

from __future__ import annotations

from .design import DesignGraph, DesignNode
from .detect import is_symmetric, stabilizer, symmetric_elements, symmetrize
from .features import point_feature_dim, point_features
from .groups import (
    Cyclic,
    Dihedral,
    FiniteGroup,
    FiniteSubgroup,
    GroupElement,
    Subgroup,
    divisors,
    group_from_key,
    is_subgroup,
    prime_factors,
    register_group_family,
)
from .lattice import (
    Lattice,
    Midpoint,
    Point,
    SymmetrySpace,
    effective_order,
    point_endpoints,
    point_from_dict,
    point_to_dict,
)
from .maps import (
    BatchEntry,
    DesignBatch,
    Orbits,
    OrbitTable,
    SkeletonClosureError,
    orbits,
    project_vectors,
    symmetrize_scalars,
    symmetrize_skeleton,
)
from .multispace import MultiPoint, MultiSymmetrySpace, multi_point_features
from .search import SearchRecord, SymmetrySearch
from .skeleton import SkeletonAction, apply_skeleton_actions, skeleton_action_mask

__version__ = "0.1.0"

__all__ = [
    "BatchEntry",
    "DesignBatch",
    "DesignGraph",
    "Cyclic",
    "DesignNode",
    "Dihedral",
    "FiniteGroup",
    "FiniteSubgroup",
    "GroupElement",
    "Lattice",
    "Midpoint",
    "MultiPoint",
    "MultiSymmetrySpace",
    "OrbitTable",
    "Orbits",
    "Point",
    "SearchRecord",
    "SkeletonAction",
    "SkeletonClosureError",
    "Subgroup",
    "SymmetrySearch",
    "SymmetrySpace",
    "apply_skeleton_actions",
    "divisors",
    "effective_order",
    "group_from_key",
    "is_subgroup",
    "is_symmetric",
    "multi_point_features",
    "orbits",
    "point_endpoints",
    "point_feature_dim",
    "point_features",
    "point_from_dict",
    "point_to_dict",
    "prime_factors",
    "project_vectors",
    "register_group_family",
    "skeleton_action_mask",
    "stabilizer",
    "symmetric_elements",
    "symmetrize",
    "symmetrize_scalars",
    "symmetrize_skeleton",
]
