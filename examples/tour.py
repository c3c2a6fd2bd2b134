"""A two-minute tour of symdesign: Dih_4's lattice, its K = 3 symmetry space, and an asymmetric robot made
symmetric.

Run with ``python examples/tour.py``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

import symdesign as sd


def main() -> None:
    G = sd.Dihedral(4)
    print(f"{G}: {len(G)} elements, {len(G.subgroups())} subgroups")
    for H in G.subgroups():
        print(f"  {H.name:<8} order {H.order}: {', '.join(map(repr, H.elements))}")

    S = sd.SymmetrySpace(G, K=3)
    print()
    print(S.to_text())
    K0 = G.subgroup("K_0")
    print(f"\nNeighbor(K_0) with K = 3: {sorted(p.name for p in S.neighbors(K0))}")

    # A random asymmetric robot: four limbs, two with a child, random offsets and gears.
    rng = np.random.default_rng(0)
    D = sd.DesignGraph(4, scalar_dim=1, vector_dim=3)
    D.add_child((0,))
    D.add_child((1,))
    D.set_attributes(scalars=rng.uniform(size=(len(D), 1)), vectors=rng.normal(scale=0.3, size=(len(D), 3)))
    print(f"\nA random design: {D!r}, stabilizer {sd.stabilizer(D).name}")

    H = G.subgroup("H_{2,0}")
    E = sd.symmetrize(D, H)
    print(f"symmetrize(D, {H.name}): {len(E)} nodes, stabilizer {sd.stabilizer(E).name}")
    print(E.summary())

    m = sd.Midpoint(K0, H, Fraction(1, 3))
    z = sd.project_vectors(E, m, rng.normal(size=(len(E), 3)))
    print(f"\nvectors projected at {m.paper_name} (beta = {m.beta}) are {m.lower.name}-symmetric:",
          sd.is_symmetric(E, m.lower, vectors=z))


if __name__ == "__main__":
    main()
