"""symdesign: symmetry-aware robot design (SARD, Dong et al., ICML 2023) as a plug-and-play library.

The core needs only numpy and networkx; functions given torch tensors compute in torch.

Examples
--------
>>> import symdesign as sd
>>> G = sd.Dihedral(4)
>>> [H.name for H in G.lattice().neighbors(G.subgroup("K_0"))] != []
True
"""

from __future__ import annotations

from .group import Dihedral, GroupElement, Subgroup, divisors, prime_factors
from .lattice import Lattice, Midpoint, Point, SymmetrySpace, point_endpoints

__version__ = "0.1.0"

__all__ = [
    "Dihedral",
    "GroupElement",
    "Lattice",
    "Midpoint",
    "Point",
    "Subgroup",
    "SymmetrySpace",
    "divisors",
    "point_endpoints",
    "prime_factors",
]
