"""A symmetry point as a fixed-size vector, for a policy or value network conditioned on the point.

Examples
--------
>>> import symdesign as sd
>>> G = sd.Dihedral(4)
>>> point_features(G.subgroup("K_0")).shape == (point_feature_dim(G),)
True
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .groups import FiniteGroup
from .lattice import Point, point_endpoints

__all__ = ["point_feature_dim", "point_features"]


def point_feature_dim(group: FiniteGroup) -> int:
    """The length of :func:`point_features` for points of ``group``: twice its number of subgroups, plus one.

    Examples
    --------
    >>> import symdesign as sd
    >>> point_feature_dim(sd.Dihedral(4))      # Dih_4 has 10 subgroups
    21
    >>> point_feature_dim(4)
    Traceback (most recent call last):
    ...
    TypeError: group must be a Dihedral (or another symdesign.FiniteGroup), got 4 of type int
    """
    if not isinstance(group, FiniteGroup):
        raise TypeError(f"group must be a Dihedral (or another symdesign.FiniteGroup), got {group!r} of type "
                        f"{type(group).__name__}")
    return 2 * len(group.subgroups()) + 1


def point_features(point: Point, dtype: Any = None) -> Any:
    """``point`` as a float vector of length :func:`point_feature_dim`: a one-hot of its lower subgroup, a one-hot
    of its upper subgroup (the same one at a subgroup point), and its fraction ``t``.

    Subgroups are numbered in ``group.subgroups()`` order, so the layout is fixed per group and every point of
    a :class:`~symdesign.SymmetrySpace` gets its own vector.

    Parameters
    ----------
    point : Point
        A subgroup or a midpoint ``(G, G', t)``.
    dtype : numpy or torch floating dtype, optional
        ``None`` (default): a float64 numpy array. A numpy floating dtype: a numpy array of it. A torch floating
        dtype (e.g. ``torch.float32``): a torch tensor of it, built in torch (torch is imported only then), so a
        policy's point input is this function's output with no copy or cast; ``t`` is rounded once, to ``dtype``.

    Returns
    -------
    numpy.ndarray or torch.Tensor
        Shape ``(point_feature_dim(group),)``.

    Raises
    ------
    TypeError
        If ``dtype`` is not a floating numpy or torch dtype (naming it).

    Examples
    --------
    >>> from fractions import Fraction
    >>> import symdesign as sd
    >>> G = sd.Dihedral(2)
    >>> point_features(G.whole)
    array([0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0.])
    >>> float(point_features(sd.Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 3)))[-1])
    0.3333333333333333
    >>> point_features(G.whole, dtype=np.float32).dtype
    dtype('float32')
    """
    lower, upper, t = point_endpoints(point)
    subgroups = list(lower.group.subgroups())
    width = 2 * len(subgroups) + 1
    if type(dtype).__module__ == "torch":
        import torch

        if not (isinstance(dtype, torch.dtype) and dtype.is_floating_point):
            raise TypeError(f"dtype must be a floating numpy or torch dtype, got {dtype!r}")
        out = torch.zeros(width, dtype=dtype)
    else:
        try:
            kind = np.dtype(np.float64 if dtype is None else dtype)
        except TypeError as exc:
            raise TypeError(f"dtype must be a floating numpy or torch dtype, got {dtype!r}") from exc
        if not np.issubdtype(kind, np.floating):
            raise TypeError(f"dtype must be a floating numpy or torch dtype, got {dtype!r}")
        out = np.zeros(width, dtype=kind)
    out[subgroups.index(lower)] = 1.0
    out[len(subgroups) + subgroups.index(upper)] = 1.0
    out[-1] = float(t)
    return out
