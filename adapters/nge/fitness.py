"""An analytic fitness for tests, examples and benchmarks: minus the distance to a target design.

Examples
--------
>>> import symdesign as sd
>>> f = TargetFitness.radial(sd.Dihedral(2), depth=1)
>>> f(f.target)
0.0
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

import symdesign as sd
from symdesign.design import MAX_DEPTH, Address
from symdesign.validation import check_int, check_real

__all__ = ["TargetFitness"]


@dataclass(frozen=True, eq=False)
class TargetFitness:
    """An analytic fitness: minus the distance of a design to a target design (0 at the target, higher is better).

    ``-(sum over shared nodes of |s - s*|^2 + |z - z*|^2) - node_penalty * (nodes in one design only)``. It costs
    microseconds, is deterministic and picklable, and returns the fitness alone (no controller parameters).
    With :meth:`radial` the target, hence the optimum, is symmetric under the whole ``Dih_n``: this is the
    fitness on which SARD + NGE should beat plain NGE.

    Examples
    --------
    >>> import symdesign as sd
    >>> f = TargetFitness.radial(sd.Dihedral(4), depth=2)
    >>> f(f.target, None), f(sd.DesignGraph(4, 1, 3), None) < 0
    (0.0, True)
    """

    target: sd.DesignGraph
    node_penalty: float = 1.0

    def __post_init__(self) -> None:
        if not isinstance(self.target, sd.DesignGraph):
            raise TypeError(f"target must be a DesignGraph, got {type(self.target).__name__}")
        object.__setattr__(self, "node_penalty", check_real(self.node_penalty, "node_penalty", low=0.0))

    @classmethod
    def radial(cls, group: sd.Dihedral, depth: int = 2, scalar_dim: int = 1, vector_dim: int = 3,
               radius: float = 0.6, drop: float = 0.3, scalar: float = 0.5) -> TargetFitness:
        """The target: every root slot carries a chain of ``depth`` nodes whose vectors point radially out
        (``radius`` along the slot's direction, ``-drop`` per level in z) with scalars ``scalar``: symmetric under
        the whole group, inside the default bounds.

        Examples
        --------
        >>> import symdesign as sd
        >>> sd.stabilizer(TargetFitness.radial(sd.Dihedral(4)).target).name
        'H_{1,0}'
        """
        depth = check_int(depth, "depth", low=1, high=MAX_DEPTH)
        radius, drop, scalar = (check_real(x, name) for x, name in ((radius, "radius"), (drop, "drop"),
                                                                     (scalar, "scalar")))
        D = sd.DesignGraph(group.n, scalar_dim, vector_dim)
        for j in range(group.n):
            address: Address = (j,)
            for _ in range(depth - 1):
                address = D.add_child(address)
        u = group.slot_vectors()
        z = np.array([[*(radius * u[a[0]]), -drop * (len(a) - 1)][:vector_dim] for a in D.nodes])
        D.set_attributes(scalars=np.full((len(D), scalar_dim), scalar), vectors=z)
        return cls(D)

    def __call__(self, design: sd.DesignGraph, inherited: Any = None) -> float:
        target = {a: i for i, a in enumerate(self.target.nodes)}
        mine = design.nodes
        shared = [(i, target[a]) for i, a in enumerate(mine) if a in target]
        err = 0.0
        if shared:
            i, j = np.array(shared).T
            err = float(((design.scalars[i] - self.target.scalars[j]) ** 2).sum()
                        + ((design.vectors[i] - self.target.vectors[j]) ** 2).sum())
        unmatched = len(mine) + len(target) - 2 * len(shared)
        return -err - self.node_penalty * unmatched
