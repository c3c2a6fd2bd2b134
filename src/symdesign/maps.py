"""The symmetry maps of the paper (eqs. 1-4), in index form, for numpy arrays and torch tensors.

For a point with lower group ``G``, upper group ``G'`` and fraction ``t`` (a subgroup ``H`` is ``(H, H, 0)``):

* skeleton (eq. 1): every node takes its orbit representative's action, ``a_v <- a_{rep(v)}``;
* scalars (eq. 2): the representative's value (``mode="representative"``) or the orbit mean (``mode="mean"``);
* vectors (eqs. 3-4): ``Pi_{G,G',beta} = (1 - t) Pi_G + t Pi_{G'}`` with
  ``Pi_G(z)_v = (1/|G|) sum_{g in G} M(g) z_{alpha_g^-1(v)}``.

At a strict midpoint the skeleton and representative maps use the orbits of ``G'``, and every map needs a skeleton
closed under ``G'`` (``docs/concepts.md``, "Maps at a midpoint").

``Pi_G`` is computed without dense ``|V| x |V|`` matrices. For each node ``u`` with representative ``r``,
``B_u = (1/|G|) sum_{g : g u = r} M(g)``; ``y_r = sum_{u in orbit(r)} B_u z_u`` is one scatter-add over orbits and
``Pi_G(z)_v = M(c_v) y_{rep(v)}`` (``c_v r = v``) one gather: ``O(|V|)`` work whatever ``|G|`` is.

The orbits come from :mod:`symdesign.skeleton_orbits` and a batch's layout from :mod:`symdesign.orbit_plan`; their
public names are re-exported here.

Examples
--------
>>> import numpy as np, symdesign as sd
>>> D = sd.DesignGraph(2)
>>> project_vectors(D, sd.Dihedral(2).whole, np.array([[1.0, 2.0], [0.0, 0.0]]))
array([[ 0.5,  0. ],
       [-0.5,  0. ]])
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence
from fractions import Fraction
from functools import lru_cache
from typing import Any

import numpy as np

from .design import DesignGraph
from .groups import is_subgroup
from .lattice import Midpoint, Point, point_endpoints
from .orbit_plan import BatchEntry, OrbitPlan, OrbitTable
from .skeleton_orbits import Orbits, SkeletonClosureError, check_design, image_table, orbits, orbits_of_skeleton

__all__ = [
    "BatchEntry",
    "DesignBatch",
    "OrbitTable",
    "Orbits",
    "image_table",
    "SkeletonClosureError",
    "orbits",
    "orbits_of_skeleton",
    "project_vectors",
    "symmetrize_scalars",
    "symmetrize_skeleton",
]


class DesignBatch:
    """A packed batch of designs, each with its own skeleton and point, for one call of each map.

    Per-node arrays of the batch are the designs' arrays concatenated along the node axis, in the given order
    (``offsets[i]:offsets[i+1]`` are design ``i``'s nodes). No value crosses from one design to another.

    Parameters
    ----------
    designs : sequence of DesignGraph
    points : a point, or a sequence of points (one per design)

    Attributes
    ----------
    entries : tuple of BatchEntry
        Each design's skeleton key and point (lower group, upper group, ``t``), in batch order.
    offsets : ndarray
        ``offsets[i]:offsets[i+1]`` are design ``i``'s nodes; ``num_nodes = offsets[-1]``.
    representatives : ndarray
        The (upper group's) orbit representative of every packed node, as a packed node index.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> D1 = sd.DesignGraph(4); D2 = sd.DesignGraph(4); _ = D2.add_child((0,))
    >>> batch = DesignBatch([D1, D2], [G.subgroup("K_0"), G.trivial])
    >>> batch.offsets
    array([0, 4, 9])
    >>> z = np.random.default_rng(0).normal(size=(9, 2))
    >>> out = batch.project_vectors(z)
    >>> np.allclose(out[:4], sd.project_vectors(D1, G.subgroup("K_0"), z[:4])), np.allclose(out[4:], z[4:])
    (True, True)
    """

    def __init__(self, designs: Sequence[DesignGraph], points: Point | Sequence[Point]) -> None:
        if isinstance(designs, DesignGraph) or not isinstance(designs, Sequence):
            raise TypeError("designs must be a sequence of DesignGraph (use the map functions for one design)")
        if not designs:
            raise ValueError("designs must hold at least one design")
        if isinstance(points, Midpoint) or is_subgroup(points):
            points = [points] * len(designs)
        if isinstance(points, (str, bytes)) or not isinstance(points, Sequence):
            raise TypeError(f"points must be a point (a Subgroup or a Midpoint) or a sequence of points, one per "
                            f"design, got {points!r} of type {type(points).__name__}")
        points = list(points)
        if len(points) != len(designs):
            raise ValueError(f"points must hold one point per design: {len(points)} points for {len(designs)} designs")
        entries = []
        for i, (d, p) in enumerate(zip(designs, points)):
            if not (isinstance(p, Midpoint) or is_subgroup(p)):
                raise TypeError(f"points[{i}] must be a Subgroup or a Midpoint, got {type(p).__name__}")
            lo, hi, t = point_endpoints(p)
            check_design(d, lo.group, f"designs[{i}]")
            entries.append(BatchEntry(d.skeleton_key, lo, hi, t))
        self._init(entries)

    @classmethod
    def from_entries(cls, entries: Sequence[BatchEntry]) -> DesignBatch:
        """A batch from :class:`BatchEntry` values (another batch's :attr:`entries`, changed or not), unchecked.

        Examples
        --------
        >>> import symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> DesignBatch.from_entries(b.entries).offsets
        array([0, 2])
        """
        self = cls.__new__(cls)
        self._init([BatchEntry(*e) for e in entries])
        return self

    def _init(self, entries: list[BatchEntry]) -> None:
        self.entries = tuple(entries)
        sizes = [len(e.skeleton_key) - 1 for e in entries]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.intp)
        self.num_nodes = int(self.offsets[-1])
        self.lower = OrbitPlan(entries, self.offsets, upper=False)
        self.has_midpoints = any(e.t != 0 for e in entries)
        if self.has_midpoints:
            self.upper = OrbitPlan(entries, self.offsets, upper=True)
            self.t = np.repeat(np.array([float(e.t) for e in entries]), sizes)
        else:
            self.upper = self.lower
            self.t = np.zeros(self.num_nodes)
        self._memo: dict[Any, Any] = {}

    @property
    def representatives(self) -> np.ndarray:
        """The orbit representative of every packed node under its design's upper group (packed indices).

        Examples
        --------
        >>> import symdesign as sd
        >>> DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("K_0")).representatives
        array([0, 1, 2, 1])
        """
        return self.upper.rep

    def at_lower(self) -> DesignBatch:
        """The same designs at the lower groups of their points (memoised): a midpoint's output is symmetric
        under its lower group, and this batch's maps test that.

        Examples
        --------
        >>> from fractions import Fraction
        >>> import symdesign as sd
        >>> G = sd.Dihedral(2); m = sd.Midpoint(G.trivial, G.subgroup("K_0"), Fraction(1, 2))
        >>> DesignBatch([sd.DesignGraph(2)], m).at_lower().has_midpoints
        False
        """
        return self.memo("at_lower", lambda: DesignBatch.from_entries(
            [BatchEntry(e.skeleton_key, e.lower, e.lower, Fraction(0)) for e in self.entries]))

    def memo(self, key: Hashable, build: Callable[[], Any]) -> Any:
        """``build()``, computed once per ``key`` and kept with the batch: for data derived from it (index
        tensors on a device, packed blocks) by code that maps over the same batch many times.

        Examples
        --------
        >>> import symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> b.memo("twice", lambda: 2 * b.num_nodes), b.memo("twice", lambda: 0)
        (4, 4)
        """
        if key not in self._memo:
            self._memo[key] = build()
        return self._memo[key]

    def __len__(self) -> int:
        return len(self.entries)

    def __repr__(self) -> str:
        return f"DesignBatch({len(self)} designs, {self.num_nodes} nodes, midpoints={self.has_midpoints})"

    def _t_for(self, z: Any) -> Any:
        def build() -> Any:
            if _kind(z) == "torch":
                import torch

                return torch.as_tensor(self.t, dtype=z.dtype, device=z.device)
            return self.t.astype(z.dtype)

        return self.memo(("t", _kind(z), str(getattr(z, "device", None)), z.dtype), build)

    def sum_per_design(self, x: Any) -> Any:
        """Sum a packed per-node array (nodes on axis 0, any trailing axes) per design: shape ``(len(batch),)``.

        This is how per-node log-probabilities and entropies (see :mod:`symdesign.distributions`) become each
        design's; numpy in, numpy out; torch in, torch out (differentiable, same device).

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2), sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> b.sum_per_design(np.arange(8.0).reshape(4, 2))
        array([ 6., 22.])
        """
        if x.shape[0] != self.num_nodes:
            raise ValueError(f"x must have one row per node on axis 0 ({self.num_nodes}), got shape {tuple(x.shape)}")
        flat = x.reshape(self.num_nodes, -1).sum(-1)
        owner = np.repeat(np.arange(len(self)), np.diff(self.offsets))  # the design of every node
        if _kind(x) == "numpy":
            return np.bincount(owner, weights=flat, minlength=len(self)).astype(flat.dtype, copy=False)
        import torch

        index = self.memo(("owner", str(x.device)), lambda: torch.as_tensor(owner, device=x.device))
        return flat.new_zeros(len(self)).index_add(0, index, flat)

    # ---------------------------------------------------------------------------------- per orbit
    def orbit_table(self, upper: bool = False) -> OrbitTable:
        """The orbits of the lower (or ``upper``) groups of the designs' points, in :meth:`orbit_sums` order.

        Examples
        --------
        >>> import symdesign as sd
        >>> DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).whole).orbit_table().sizes
        array([4])
        """
        return (self.upper if upper else self.lower).table

    def orbit_sums(self, z: Any, upper: bool = False, kind: str = "vector", variance: bool = False) -> Any:
        """Per orbit, the symmetrised value at its representative: ``y_r = sum_u B_u z_u`` for vectors ``z`` of
        shape ``(..., num_nodes, 2 or 3)`` (the third coordinate: the orbit mean), or the orbit mean of every
        column for ``kind="scalar"``; shape ``(..., n_orbits, width)``, orbits in :meth:`orbit_table` order.

        ``variance=True`` takes ``z`` as the variances of independent coordinates and returns the covariance of
        ``y_r``: entries ``(S00, S01, S11[, Szz])`` for vectors, one variance per column for scalars. This is what
        a density of symmetric actions needs (:mod:`symdesign.distributions`). numpy or torch, like the maps.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> b.orbit_sums(np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 1.0]]))       # Pi(z) at the representative
        array([[0.5, 0. , 2. ]])
        >>> b.orbit_sums(np.ones((2, 1)), kind="scalar", variance=True)     # the mean of two: variance 1/2
        array([[0.5]])
        """
        if kind not in ("vector", "scalar"):
            raise ValueError(f"kind must be 'vector' or 'scalar', got {kind!r}")
        z = _check_values(z, self.num_nodes, "z", check_finite=False)
        side = self.upper if upper else self.lower
        lead, width = z.shape[:-2], z.shape[-1]
        numpy = _kind(z) == "numpy"
        if kind == "vector":
            if width not in (2, 3):
                raise ValueError(f"z must have vectors of width 2 or 3 in its last axis, got width {width}")
            mats = side.matrices(width, "numpy", dtype=z.dtype) if numpy else side.matrices(
                width, "torch", z.device, z.dtype)
        zs = np.take(z, side.perm, axis=-2) if numpy else z.index_select(z.ndim - 2, side.index("perm", z.device))
        parts = []
        for i, b in enumerate(side.blocks):
            seg = zs[..., b.start:b.stop, :]
            if kind == "vector":
                parts.append(seg.reshape(*lead, -1, b.m * width) @ mats[i][2 if variance else 0])
            else:
                mean = seg.reshape(*lead, -1, b.m, width).sum(-2) / b.m
                parts.append(mean / b.m if variance else mean)
        if not parts:
            return z[..., :0, :]
        return np.concatenate(parts, axis=-2) if numpy else _cat(parts, z.ndim - 2)

    # ------------------------------------------------------------------------------------------ maps
    def project_vectors(self, z: Any, check_finite: bool = True) -> Any:
        """``Pi`` of every design on packed vectors ``z`` of shape ``(..., num_nodes, 2 or 3)``; same kind back.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> G = sd.Dihedral(2); b = DesignBatch([sd.DesignGraph(2)], G.whole)
        >>> b.project_vectors(np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 1.0]]))
        array([[ 0.5,  0. ,  2. ],
               [-0.5,  0. ,  2. ]])
        """
        z = _check_values(z, self.num_nodes, "z", check_finite)
        if z.shape[-1] not in (2, 3):
            raise ValueError(f"z must have vectors of width 2 or 3 in its last axis, got width {z.shape[-1]}")
        return self._mix(_project_side, z)

    def symmetrize_scalars(self, s: Any, mode: str = "representative", check_finite: bool = True) -> Any:
        """The scalar map on packed ``s`` of shape ``(..., num_nodes, m)``: ``"representative"`` or ``"mean"``.

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> b.symmetrize_scalars(np.array([[1.0], [3.0]]), mode="mean")[:, 0]
        array([2., 2.])
        """
        s = _check_values(s, self.num_nodes, "s", check_finite)
        if mode == "representative":
            return _take(s, self.upper.rep, axis=-2, side=self.upper)
        if mode == "mean":
            return self._mix(_mean_side, s)
        raise ValueError(f"mode must be 'representative' or 'mean', got {mode!r}")

    def symmetrize_skeleton(self, a: Any, num_actions: int | None = 3) -> Any:
        """The skeleton map on packed integer actions ``a`` of shape ``(..., num_nodes)``.

        ``num_actions`` bounds the action values (``None`` skips the range check).

        Examples
        --------
        >>> import numpy as np, symdesign as sd
        >>> b = DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("H_2"))
        >>> b.symmetrize_skeleton(np.array([1, 2, 0, 0]))
        array([1, 2, 1, 2])
        """
        a = _check_actions(a, self.num_nodes, num_actions)
        return _take(a, self.upper.rep, axis=-1, side=self.upper)

    # ------------------------------------------------------------------------------------ kernels
    def _mix(self, kernel: Any, x: Any) -> Any:
        """``kernel`` on the lower side, mixed with the upper side as ``(1 - t) lo + t hi`` where there are
        midpoints."""
        lo = kernel(self.lower, x)
        if not self.has_midpoints:
            return lo
        hi = kernel(self.upper, x)
        return lo + self._t_for(x)[:, None] * (hi - lo)


def _kind(x: Any) -> str:
    return "torch" if type(x).__module__.startswith("torch") else "numpy"


def _check_values(x: Any, num_nodes: int, name: str, check_finite: bool) -> Any:
    if (x.is_complex() if _kind(x) == "torch" else np.iscomplexobj(x)):
        raise TypeError(f"{name} must hold real numbers, got complex values")
    if _kind(x) == "numpy":
        x = np.asarray(x)
        if not np.issubdtype(x.dtype, np.floating):
            try:
                x = x.astype(np.float64)
            except (TypeError, ValueError) as err:
                raise TypeError(f"{name} must be an array of real numbers, got dtype {x.dtype} ({err})") from None
    elif not x.is_floating_point():
        x = x.double()
    if x.ndim < 2 or x.shape[-2] != num_nodes:
        raise ValueError(
            f"{name} must have shape (..., {num_nodes}, width) with one row per node, got {tuple(x.shape)}"
        )
    if check_finite and not _sum_is_finite(x):  # one cheap reduction; the exact test only when it fails
        bad = ~np.isfinite(x) if _kind(x) == "numpy" else ~x.isfinite()
        if bad.any():
            raise ValueError(f"{name} holds NaN or inf values (e.g. at index {tuple(int(i) for i in _argwhere(bad))})")
    return x


def _sum_is_finite(x: Any) -> bool:
    """NaN and inf propagate through a sum; a finite sum proves every entry finite (an overflowing sum of finite
    values only costs the exact test)."""
    with np.errstate(over="ignore", invalid="ignore"):
        return bool(np.isfinite(x.sum() if _kind(x) == "numpy" else float(x.detach().sum())))


def _numel(x: Any) -> int:
    return int(x.size) if _kind(x) == "numpy" else int(x.numel())


def _argwhere(mask: Any) -> Any:
    if _kind(mask) == "numpy":
        return np.argwhere(mask)[0]
    return mask.nonzero()[0].tolist()


def _check_actions(a: Any, num_nodes: int, num_actions: int | None) -> Any:
    if _kind(a) == "numpy":
        a = np.asarray(a)
        is_int = np.issubdtype(a.dtype, np.integer)
    else:
        import torch

        is_int = not (a.is_floating_point() or a.is_complex() or a.dtype == torch.bool)
    if not is_int:
        raise TypeError(f"a must hold integer actions, got dtype {a.dtype}")
    if a.ndim < 1 or a.shape[-1] != num_nodes:
        raise ValueError(f"a must have shape (..., {num_nodes}) with one action per node, got {tuple(a.shape)}")
    if num_actions is not None:
        bad = (a < 0) | (a >= num_actions)
        if bad.any():
            raise ValueError(f"a must hold actions in [0, {num_actions}); got values {a[bad][:5].tolist()}")
    return a


def _take(x: Any, index: np.ndarray, axis: int, side: OrbitPlan) -> Any:
    if _kind(x) == "numpy":
        return np.take(x, index, axis=axis)
    return x.index_select(x.ndim + axis, side.index("rep", x.device))


def _project_side(side: OrbitPlan, z: Any) -> Any:
    """``Pi_G`` of one side: per block of orbits of one shape, ``out = (z_orbit @ Bm) @ Cm`` on the orbit's
    members laid side by side (``y = z_orbit @ Bm`` is ``sum_u B_u z_u``)."""
    if _numel(z) == 0:
        return z * 1
    width = z.shape[-1]
    lead = z.shape[:-2]
    if _kind(z) == "numpy":
        zs = np.take(z, side.perm, axis=-2, out=side.scratch(z.shape, z.dtype))  # in plan order, then in place
        for b, (Bm, Cm, _) in zip(side.blocks, side.matrices(width, "numpy", dtype=z.dtype)):
            seg = zs[..., b.start:b.stop, :].reshape(*lead, -1, b.m * width)  # a view: written in place
            np.matmul(seg @ Bm, Cm, out=seg)
        return np.take(zs, side.inv, axis=-2)
    parts = []
    zs = z.index_select(z.ndim - 2, side.index("perm", z.device))
    for b, (Bm, Cm, _) in zip(side.blocks, side.matrices(width, "torch", z.device, z.dtype)):
        seg = zs[..., b.start:b.stop, :].reshape(*lead, -1, b.m * width)
        parts.append(((seg @ Bm) @ Cm).reshape(*lead, -1, width))
    return _cat(parts, z.ndim - 2).index_select(z.ndim - 2, side.index("inv", z.device))


def _cat(parts: list[Any], dim: int) -> Any:
    import torch

    return parts[0] if len(parts) == 1 else torch.cat(parts, dim=dim)


def _mean_side(side: OrbitPlan, s: Any) -> Any:
    """The orbit mean of one side, for every column of ``s``."""
    if _numel(s) == 0:
        return s * 1
    lead, width = s.shape[:-2], s.shape[-1]
    numpy = _kind(s) == "numpy"
    ss = np.take(s, side.perm, axis=-2) if numpy else s.index_select(s.ndim - 2, side.index("perm", s.device))
    parts = []
    for b in side.blocks:
        seg = ss[..., b.start:b.stop, :].reshape(*lead, -1, b.m, width)
        mean = seg.mean(axis=-2, keepdims=True) if numpy else seg.mean(dim=-2, keepdim=True)
        parts.append(mean.repeat(b.m, axis=-2) if numpy else mean.expand(seg.shape))
    if numpy:
        out = np.concatenate([p.reshape(*lead, -1, width) for p in parts], axis=-2)
        return np.take(out, side.inv, axis=-2)
    out = _cat([p.reshape(*lead, -1, width) for p in parts], s.ndim - 2)
    return out.index_select(s.ndim - 2, side.index("inv", s.device))


# ------------------------------------------------------------------------------------ public maps
@lru_cache(maxsize=4096)
def _single(entry: BatchEntry) -> DesignBatch:
    return DesignBatch.from_entries([entry])


def _batch_for(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Any) -> DesignBatch:
    if isinstance(design, DesignBatch):
        if point is not None:
            raise ValueError("point must be None when design is a DesignBatch (its points are fixed)")
        return design
    if isinstance(design, DesignGraph):
        lo, hi, t = point_endpoints(point)
        check_design(design, lo.group)
        return _single(BatchEntry(design.skeleton_key, lo, hi, t))
    return DesignBatch(design, point)


def project_vectors(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Point | None, z: Any,
                    check_finite: bool = True) -> Any:
    """``Pi_G(z)`` (eq. 3) or ``Pi_{G,G',beta}(z)`` (eq. 4) on node vectors ``z`` of shape ``(..., N, 2 or 3)``.

    3-D vectors transform by ``blockdiag(M, 1)``: the z-coordinate is averaged over each orbit. ``design`` may
    be one design, a sequence of designs (``z`` packed along the node axis, ``point`` one or one per design), or
    a :class:`DesignBatch` (``point=None``). numpy in, numpy out; torch in, torch out (differentiable).

    Examples
    --------
    The appendix's worked example, ``Pi_{K_0}`` on four root slots:

    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> c = np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 6.0], [7.0, 8.0]])   # rows (x_j, y_j)
    >>> project_vectors(sd.DesignGraph(4), G.subgroup("K_0"), c)
    array([[ 1.,  0.],
           [ 5., -2.],
           [ 5.,  0.],
           [ 5.,  2.]])
    """
    return _batch_for(design, point).project_vectors(z, check_finite)


def symmetrize_scalars(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Point | None, s: Any,
                       mode: str = "representative", check_finite: bool = True) -> Any:
    """The scalar map (eq. 2) on ``s`` of shape ``(..., N, m)``: copy the representative, or the orbit mean.

    At a midpoint, ``"representative"`` uses the orbits of the upper group; ``"mean"`` mixes the two orbit means
    with the same ``t`` as the vectors.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4)
    >>> s = np.array([[1.0], [2.0], [3.0], [4.0]])
    >>> symmetrize_scalars(D, G.subgroup("K_0"), s)[:, 0]
    array([1., 2., 3., 2.])
    >>> symmetrize_scalars(D, G.subgroup("K_0"), s, mode="mean")[:, 0]
    array([1., 3., 3., 3.])
    """
    return _batch_for(design, point).symmetrize_scalars(s, mode, check_finite)


def symmetrize_skeleton(design: DesignGraph | DesignBatch | Sequence[DesignGraph], point: Point | None, a: Any,
                        num_actions: int | None = 3) -> Any:
    """The skeleton map (eq. 1): every node takes its orbit representative's action; ``a`` is ``(..., N)``.

    Examples
    --------
    >>> import numpy as np, symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> symmetrize_skeleton(sd.DesignGraph(4), G.subgroup("K_0"), np.array([0, 1, 2, 0]))
    array([0, 1, 2, 1])
    """
    return _batch_for(design, point).symmetrize_skeleton(a, num_actions)
