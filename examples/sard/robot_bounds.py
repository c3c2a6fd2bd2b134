"""The design attributes' physical ranges: a design's normalised attributes (in ``[-1, 1]``) to physical units and
back (:mod:`sard.robots` states the conventions).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["SCALAR_NAMES", "AttributeBounds"]

#: The scalar attributes' order: ``scalars = (gear, radius, ext_start)``.
SCALAR_NAMES = ("gear", "radius", "ext_start")


@dataclass(frozen=True)
class AttributeBounds:
    """Physical ranges of the normalised attributes (Transform2Act's defaults). ``-1`` maps to ``lo``, ``1`` to ``hi``.

    Examples
    --------
    >>> b = AttributeBounds()
    >>> b.scalars_to_physical([[-1.0, 1.0, 0.0]])
    array([[20. ,  0.1,  0.1]])
    >>> b.vectors_to_physical([[1.0, -1.0, 0.5]])
    array([[ 0.5 , -0.5 ,  0.25]])
    """

    offset: tuple[float, float] = (-0.5, 0.5)
    gear: tuple[float, float] = (20.0, 400.0)
    radius: tuple[float, float] = (0.03, 0.10)
    ext_start: tuple[float, float] = (0.0, 0.2)

    def __post_init__(self) -> None:
        for name in ("offset", *SCALAR_NAMES):
            lo, hi = getattr(self, name)
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                raise ValueError(f"AttributeBounds.{name} must be finite (lo, hi) with lo < hi, got {(lo, hi)}")
        if self.offset[0] != -self.offset[1]:
            raise ValueError(f"AttributeBounds.offset must be symmetric about 0 (so M(g) commutes), got {self.offset}")
        if self.radius[0] <= 0 or self.gear[0] < 0 or self.ext_start[0] < 0:
            raise ValueError("AttributeBounds: radius must be > 0, gear and ext_start >= 0")

    def scalars_to_physical(self, scalars: Any) -> np.ndarray:
        """Normalised ``(N, 3)`` scalars ``(gear, radius, ext_start)`` to physical units (no checking)."""
        s = np.asarray(scalars, dtype=np.float64)
        lo = np.array([getattr(self, k)[0] for k in SCALAR_NAMES])
        hi = np.array([getattr(self, k)[1] for k in SCALAR_NAMES])
        return lo + (s + 1.0) * 0.5 * (hi - lo)

    def scalars_from_physical(self, values: Any) -> np.ndarray:
        """Inverse of :meth:`scalars_to_physical`.

        >>> AttributeBounds().scalars_from_physical([[150.0, 0.08, 0.0]]).round(4)
        array([[-0.3158,  0.4286, -1.    ]])
        """
        v = np.asarray(values, dtype=np.float64)
        lo = np.array([getattr(self, k)[0] for k in SCALAR_NAMES])
        hi = np.array([getattr(self, k)[1] for k in SCALAR_NAMES])
        return 2.0 * (v - lo) / (hi - lo) - 1.0

    def vectors_to_physical(self, vectors: Any) -> np.ndarray:
        """Normalised offsets ``(N, 2 or 3)`` to metres ``(N, 3)`` (a 2-D offset gets ``z = 0``)."""
        z = np.asarray(vectors, dtype=np.float64)
        if z.shape[-1] == 2:
            z = np.concatenate([z, np.zeros(z.shape[:-1] + (1,))], axis=-1)
        return z * self.offset[1]

    def vectors_from_physical(self, offsets: Any) -> np.ndarray:
        """Inverse of :meth:`vectors_to_physical` for 3-D offsets.

        >>> AttributeBounds().vectors_from_physical([[0.2, 0.2, 0.0]])
        array([[0.4, 0.4, 0. ]])
        """
        return np.asarray(offsets, dtype=np.float64) / self.offset[1]
