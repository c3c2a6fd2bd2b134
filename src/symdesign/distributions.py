"""Symmetric action distributions for torch: drop-in wrappers that make PPO see what was actually applied.

A design policy outputs per-node distributions over a packed batch of designs (nodes concatenated in
:class:`~symdesign.DesignBatch` order). The wrappers here sample G-symmetric actions and score them exactly:

* :class:`SymmetricCategorical` (skeleton) and :class:`SymmetricNormal` with ``mode="representative"``
  (scalars copied from the representative): ``sample()`` copies each orbit representative's sample to its orbit;
  ``log_prob()`` and ``entropy()`` count each orbit once, at its representative, so the PPO ratio is that of what
  was sampled (the published code counted every copy, raising the ratio to the orbit size).
* :class:`SymmetricNormal` with ``mode="pushforward"`` (vectors by ``Pi``, or scalars by the orbit mean): the
  sample is the projection of a base sample, and ``log_prob()`` is the exact density of that applied action on the
  symmetric subspace: the push-forward Gaussian, in an orthonormal basis of the subspace, one block per orbit of the
  upper group.
* :class:`SymmetricNormal` with ``mode="raw"``: the documented alternative (``docs/concepts.md``, "Learning with
  the maps"): ``sample()`` returns the pre-projection sample, which is what PPO stores and scores (``log_prob`` is
  the base density); :meth:`SymmetricNormal.apply` maps it to the action the environment applies (the projection
  is then part of the environment, which is exact).

**Per-node convention.** ``log_prob(value)`` and ``entropy()`` have the base distribution's shape. Summed over a
design's nodes (and action dimensions; :meth:`DesignBatch.sum_per_design`) they give the design's log-probability
and entropy: the whole of an orbit's (or push-forward block's) term sits at its representative node (column 0 for
vectors), every other entry is 0. So PPO code that sums per-node log-probs per design works unchanged.

Examples
--------
>>> import torch, symdesign as sd
>>> from symdesign.distributions import SymmetricCategorical
>>> G = sd.Dihedral(4)
>>> batch = sd.DesignBatch([sd.DesignGraph(4)], G.subgroup("K_0"))
>>> dist = SymmetricCategorical(torch.distributions.Categorical(logits=torch.zeros(4, 3)), batch)
>>> a = dist.sample()
>>> bool(a[1] == a[3])
True
>>> float(dist.log_prob(a).sum()) == 3 * float(torch.log(torch.tensor(1 / 3)))   # three orbits, not four nodes
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
import torch
from torch.distributions import Categorical, Normal

from .maps import BatchEntry, DesignBatch

__all__ = ["SymmetricCategorical", "SymmetricNormal"]

_LOG_2PI = math.log(2 * math.pi)


def _check_batch(batch: object) -> DesignBatch:
    if not isinstance(batch, DesignBatch):
        raise TypeError(f"batch must be a symdesign.DesignBatch, got {type(batch).__name__}")
    return batch


def _check_nodes(n: int, batch: DesignBatch, name: str) -> None:
    if n != batch.num_nodes:
        raise ValueError(
            f"{name} has {n} nodes but the designs have {batch.num_nodes}: the policy's node order must be the "
            f"DesignBatch's (designs concatenated, each in DesignGraph.nodes order)"
        )


def _rep_tensors(batch: DesignBatch, device: torch.device) -> tuple[torch.Tensor, torch.Tensor]:
    """Representative index of every node (upper group's orbits) and the mask of representatives, on device."""
    def build() -> tuple[torch.Tensor, torch.Tensor]:
        rep = torch.as_tensor(batch.representatives, device=device)
        return rep, rep == torch.arange(len(rep), device=device)

    return batch.memo(("rep", str(device)), build)


# ------------------------------------------------------------------------------------------ skeleton
class SymmetricCategorical:
    """A per-node ``Categorical`` whose samples are orbit-constant; log-probs and entropy count each orbit once.

    Parameters
    ----------
    base : torch.distributions.Categorical
        Batch shape ``(..., N)`` over the packed nodes of ``batch``.
    batch : DesignBatch
        The designs and their points.

    Examples
    --------
    >>> import torch, symdesign as sd
    >>> G = sd.Dihedral(4); batch = sd.DesignBatch([sd.DesignGraph(4)], G.subgroup("H_1"))
    >>> d = SymmetricCategorical(torch.distributions.Categorical(logits=torch.randn(4, 3)), batch)
    >>> len(set(d.sample().tolist()))
    1
    >>> bool((d.entropy()[1:] == 0).all())
    True
    """

    def __init__(self, base: Categorical, batch: DesignBatch) -> None:
        if not isinstance(base, Categorical):
            raise TypeError(f"base must be a torch.distributions.Categorical, got {type(base).__name__}")
        self.batch = _check_batch(batch)
        if len(base.batch_shape) < 1:
            raise ValueError("base must have a batch shape (..., N) with one categorical per node")
        _check_nodes(base.batch_shape[-1], batch, "base")
        self.base = base
        self.rep, self.is_rep = _rep_tensors(batch, base.logits.device)

    def sample(self, sample_shape: torch.Size | tuple[int, ...] = ()) -> torch.Tensor:
        """An orbit-constant sample: every node takes its representative's draw.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricCategorical(torch.distributions.Categorical(logits=torch.randn(2, 3)), b).sample((5,)).shape
        torch.Size([5, 2])
        """
        return self.base.sample(torch.Size(sample_shape)).index_select(-1, self.rep)

    def log_prob(self, value: torch.Tensor) -> torch.Tensor:
        """Per-node log-probabilities with the representatives' terms only (0 elsewhere); ``-inf`` at a
        representative whose orbit does not act alike (such a value cannot be sampled).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> d = SymmetricCategorical(torch.distributions.Categorical(logits=torch.zeros(2, 2)), b)
        >>> d.log_prob(torch.tensor([1, 1])), d.log_prob(torch.tensor([1, 0]))[0]
        (tensor([-0.6931,  0.0000]), tensor(-inf))
        """
        value = torch.as_tensor(value, device=self.base.logits.device)
        lp = self.base.log_prob(value)
        consistent = value == value.index_select(-1, self.rep)
        bad = torch.zeros_like(lp).index_add(-1, self.rep, (~consistent).to(lp.dtype)) > 0
        lp = torch.where(self.is_rep, lp, torch.zeros_like(lp))
        return torch.where(bad & self.is_rep, torch.full_like(lp, -math.inf), lp)

    def entropy(self) -> torch.Tensor:
        """Per-node entropy, the representatives' only (an orbit's choice is one draw).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> SymmetricCategorical(torch.distributions.Categorical(logits=torch.zeros(2, 2)), b).entropy()
        tensor([0.6931, 0.6931])
        """
        ent = self.base.entropy()
        return torch.where(self.is_rep, ent, torch.zeros_like(ent))

    def mode(self) -> torch.Tensor:
        """The most likely orbit-constant action (each representative's arg-max, copied).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricCategorical(torch.distributions.Categorical(logits=torch.tensor([[0., 1.], [5., 0.]])), b).mode()
        tensor([1, 1])
        """
        return self.base.probs.argmax(-1).index_select(-1, self.rep)


# --------------------------------------------------------------------------------- push-forward data
@dataclass(frozen=True)
class _Blocks:
    """Per-block data of the push-forward Gaussian for one design (numpy), padded to ``(K, L)``.

    A block is one orbit of the upper group; its coordinates are those of the lower group's orbits inside it, in
    an orthonormal basis of the symmetric subspace: ``c_j = a_j . y_{r_j}`` for the applied action ``y`` and
    ``c_j = sum_u h_{j,u} . x_u`` for the base sample ``x``.
    """

    nodes: np.ndarray  # (nb, L) node index, -1 = padding
    H: np.ndarray  # (nb, K, L, d)
    coord_rep: np.ndarray  # (nb, K) node index whose applied value gives coordinate j (0 for padding)
    A: np.ndarray  # (nb, K, d)
    kmask: np.ndarray  # (nb, K) bool
    block_rep: np.ndarray  # (nb,) representative (smallest) node of the block


def _fixed_basis(P: np.ndarray) -> np.ndarray:
    """Orthonormal basis (columns) of the range of a symmetric projector ``P``."""
    w, V = np.linalg.eigh(P)
    return V[:, w > 0.5]


@lru_cache(maxsize=4096)
def _design_blocks(entry: BatchEntry, vector: bool) -> _Blocks:
    """Blocks for one design at one point; ``vector`` picks M (2-D vectors) or the trivial representation."""
    lo, t = entry.lower, entry.t
    Olo, Ohi = entry.lower_orbits(), entry.upper_orbits()
    d = 2 if vector else 1
    tf = float(t)
    if vector:
        M_lo = lo.group.matrices(2)[lo.element_indices]
        B_lo, B_hi, C_hi = Olo.B, Ohi.B, Ohi.C
    else:
        M_lo = np.ones((lo.order, 1, 1))
        B_lo = (1.0 / Olo.sizes[Olo.orbit_id])[:, None, None]
        B_hi = (1.0 / Ohi.sizes[Ohi.orbit_id])[:, None, None]
        C_hi = np.ones((len(Ohi.rep), 1, 1))
    blocks = []
    lo_members = Olo.members()
    for hi_members in Ohi.members():
        coords, rows = [], []
        lo_ids = sorted(set(Olo.orbit_id[hi_members].tolist()))
        for o in lo_ids:
            r = int(Olo.reps[o])
            stab = M_lo[Olo.images[:, r] == r]
            U = _fixed_basis(stab.mean(axis=0))
            size = len(lo_members[o])
            in_o = np.isin(hi_members, lo_members[o])
            for i in range(U.shape[1]):
                a = math.sqrt(size) * U[:, i]
                coeff = (1 - tf) * in_o[:, None, None] * B_lo[hi_members] + tf * C_hi[r] @ B_hi[hi_members]
                rows.append(np.einsum("a,lab->lb", a, coeff))
                coords.append((r, a))
        blocks.append((hi_members, coords, rows))
    K = max((len(c) for _, c, _ in blocks), default=1)
    L = max((len(m) for m, _, _ in blocks), default=1)
    nb = len(blocks)
    nodes = np.full((nb, L), -1, dtype=np.intp)
    H = np.zeros((nb, K, L, d))
    coord_rep = np.zeros((nb, K), dtype=np.intp)
    A = np.zeros((nb, K, d))
    kmask = np.zeros((nb, K), dtype=bool)
    block_rep = np.zeros(nb, dtype=np.intp)
    for b, (members, coords, rows) in enumerate(blocks):
        nodes[b, : len(members)] = members
        block_rep[b] = members.min()
        for j, ((r, a), row) in enumerate(zip(coords, rows)):
            H[b, j, : len(members)] = row
            coord_rep[b, j] = r
            A[b, j] = a
            kmask[b, j] = True
    return _Blocks(nodes, H, coord_rep, A, kmask, block_rep)


def _pad(a: np.ndarray, shape: tuple[int, ...], fill: Any) -> np.ndarray:
    out = np.full(shape, fill, dtype=a.dtype)
    out[tuple(slice(0, s) for s in a.shape)] = a
    return out


def _batch_blocks(batch: DesignBatch, vector: bool, device: torch.device, dtype: torch.dtype) -> list[dict[str, Any]]:
    """The packed blocks of every design of ``batch`` as tensors on ``device``, in groups of equal coordinate count
    (1, 2, or more: closed forms for the first two), each padded only to its own sizes; cached on the batch."""
    return batch.memo(("blocks", vector, str(device), dtype), lambda: _pack_blocks(batch, vector, device, dtype))


def _pack_blocks(batch: DesignBatch, vector: bool, device: torch.device, dtype: torch.dtype) -> list[dict[str, Any]]:
    parts = [_design_blocks(e, vector) for e in batch.entries]
    K = max(p.H.shape[1] for p in parts)
    L = max(p.H.shape[2] for p in parts)
    d = parts[0].H.shape[3]
    nodes, H, coord_rep, A, kmask, block_rep = [], [], [], [], [], []
    for p, off in zip(parts, batch.offsets[:-1]):
        nb = len(p.block_rep)
        padded = _pad(p.nodes, (nb, L), -1)
        nodes.append(np.where(padded >= 0, padded + off, -1))
        H.append(_pad(p.H, (nb, K, L, d), 0.0))
        coord_rep.append(_pad(p.coord_rep, (nb, K), 0) + off)
        A.append(_pad(p.A, (nb, K, d), 0.0))
        kmask.append(_pad(p.kmask, (nb, K), False))
        block_rep.append(p.block_rep + off)
    nodes_np, H_np, kmask_np = np.concatenate(nodes), np.concatenate(H), np.concatenate(kmask)
    coord_np, A_np, brep_np = np.concatenate(coord_rep), np.concatenate(A), np.concatenate(block_rep)
    k_all = kmask_np.sum(1)
    groups = []
    for rows in (np.flatnonzero(k_all == 1), np.flatnonzero(k_all == 2), np.flatnonzero(k_all > 2)):
        if not len(rows):
            continue
        Kg = int(k_all[rows].max())
        Lg = int((nodes_np[rows] >= 0).sum(1).max())
        g_nodes = nodes_np[rows, :Lg]
        g = {
            "nodes": torch.as_tensor(np.maximum(g_nodes, 0), device=device),
            "H_flat": torch.as_tensor(H_np[rows, :Kg, :Lg].reshape(len(rows), Kg, Lg * d), dtype=dtype,
                                      device=device),
            "lmask_flat": torch.as_tensor(np.repeat(g_nodes >= 0, d, axis=1), dtype=dtype, device=device),
            "coord_rep": torch.as_tensor(coord_np[rows, :Kg], device=device),
            "A": torch.as_tensor(A_np[rows, :Kg], dtype=dtype, device=device),
            "kmask": torch.as_tensor(kmask_np[rows, :Kg], device=device),
            "block_rep": torch.as_tensor(brep_np[rows], device=device),
            "k": torch.as_tensor(k_all[rows], dtype=dtype, device=device),
            "d": d,
        }
        g["pad_eye"] = torch.diag_embed((~g["kmask"]).to(dtype))
        groups.append(g)
    return groups


# -------------------------------------------------------------------------------------- continuous
class SymmetricNormal:
    """A per-node diagonal ``Normal`` over attributes, made symmetric.

    Parameters
    ----------
    base : torch.distributions.Normal
        Batch shape ``(..., N, D)`` over the packed nodes of ``batch``: ``D`` is 2 or 3 for vectors, any for
        scalars.
    batch : DesignBatch
    kind : {"vector", "scalar"}
        Vectors transform by ``M(g)`` (3-D: ``blockdiag(M, 1)``); scalars are invariant.
    mode : {"pushforward", "representative", "raw"}
        ``"pushforward"``: sample ``Pi(x)`` (vectors) or the orbit mean (scalars) of a base sample ``x``, scored by
        the exact push-forward density. ``"representative"`` (scalars only): copy each representative's draw,
        scored at the representatives. ``"raw"`` (vectors only): sample and score the base sample; the environment
        applies :meth:`apply` of it.
    validate_args : bool, optional
        Check in ``log_prob`` that a push-forward value lies in the symmetric subspace (``-inf`` where not). Like
        torch's own flag it defaults to ``torch.distributions.Distribution``'s global setting; turn it off in hot
        PPO loops whose values come from :meth:`sample`.

    Examples
    --------
    >>> import torch, symdesign as sd
    >>> G = sd.Dihedral(4); batch = sd.DesignBatch([sd.DesignGraph(4)], G.subgroup("K_0"))
    >>> base = torch.distributions.Normal(torch.zeros(4, 2), torch.ones(4, 2))
    >>> dist = SymmetricNormal(base, batch, kind="vector")
    >>> y = dist.sample()
    >>> sd.is_symmetric(sd.DesignGraph(4, vector_dim=2), G.subgroup("K_0"), vectors=y, atol=1e-6)
    True
    >>> dist.log_prob(y).shape
    torch.Size([4, 2])
    """

    def __init__(self, base: Normal, batch: DesignBatch, kind: str = "vector", mode: str = "pushforward",
                 validate_args: bool | None = None) -> None:
        if not isinstance(base, Normal):
            raise TypeError(f"base must be a torch.distributions.Normal, got {type(base).__name__}")
        self.batch = _check_batch(batch)
        if kind not in ("vector", "scalar"):
            raise ValueError(f"kind must be 'vector' or 'scalar', got {kind!r}")
        allowed = ("pushforward", "raw") if kind == "vector" else ("pushforward", "representative")
        if mode not in allowed:
            raise ValueError(f"mode must be one of {allowed} for kind={kind!r}, got {mode!r}")
        if len(base.batch_shape) < 2:
            raise ValueError("base must have a batch shape (..., N, D): one row of attributes per node")
        _check_nodes(base.batch_shape[-2], batch, "base")
        if kind == "vector" and base.batch_shape[-1] not in (2, 3):
            raise ValueError(f"vector attributes must have width 2 or 3, got {base.batch_shape[-1]}")
        self.base, self.kind, self.mode = base, kind, mode
        self.validate = torch.distributions.Distribution._validate_args if validate_args is None else validate_args
        self.rep, self.is_rep = _rep_tensors(batch, base.loc.device)

    # ---------------------------------------------------------------------------------------- maps
    def apply(self, x: torch.Tensor) -> torch.Tensor:
        """The action applied to the designs for a base sample ``x``: ``Pi(x)``, the orbit mean, or the copy.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> d = SymmetricNormal(torch.distributions.Normal(torch.zeros(2, 1), 1.0), b, kind="scalar")
        >>> d.apply(torch.tensor([[1.0], [3.0]]))
        tensor([[2.],
                [2.]])
        """
        if self.kind == "vector":
            return self.batch.project_vectors(x)
        if self.mode == "representative":
            return x.index_select(-2, self.rep)
        return self.batch.symmetrize_scalars(x, mode="mean")

    def sample(self, sample_shape: torch.Size | tuple[int, ...] = ()) -> torch.Tensor:
        """A symmetric sample (``mode="raw"``: the base sample; apply :meth:`apply` before the environment).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> d = SymmetricNormal(torch.distributions.Normal(torch.zeros(2, 3), 1.0), b)
        >>> d.sample((4,)).shape
        torch.Size([4, 2, 3])
        """
        with torch.no_grad():
            return self.rsample(sample_shape)

    def rsample(self, sample_shape: torch.Size | tuple[int, ...] = ()) -> torch.Tensor:
        """A reparameterised (differentiable) :meth:`sample`.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> mu = torch.zeros(2, 2, requires_grad=True)
        >>> SymmetricNormal(torch.distributions.Normal(mu, 1.0), b).rsample().sum().backward(); mu.grad.shape
        torch.Size([2, 2])
        """
        x = self.base.rsample(torch.Size(sample_shape))
        return x if self.mode == "raw" else self.apply(x)

    # ----------------------------------------------------------------------------------- densities
    def log_prob(self, value: torch.Tensor) -> torch.Tensor:
        """Per-entry log-density of ``value`` (see the module's per-node convention).

        ``"pushforward"``: the exact density of the applied action on the symmetric subspace (``-inf`` where
        ``value`` is not in it); ``"representative"``: the representatives' base terms; ``"raw"``: the base
        density of the pre-projection sample.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> d = SymmetricNormal(torch.distributions.Normal(torch.zeros(2, 1), 1.0), b, kind="scalar")
        >>> round(float(d.log_prob(torch.tensor([[0.0], [0.0]])).sum()), 5)   # sqrt(2) x N(0, 1/2) = N(0, 1)
        -0.91894
        """
        value = torch.as_tensor(value, dtype=self.base.loc.dtype, device=self.base.loc.device)
        if self.mode == "raw":
            return self.base.log_prob(value)
        if self.mode == "representative":
            lp = self.base.log_prob(value)
            consistent = (value == value.index_select(-2, self.rep)).all(-1)
            bad = torch.zeros_like(lp[..., 0]).index_add(-1, self.rep, (~consistent).to(lp.dtype)) > 0
            lp = torch.where(self.is_rep[:, None], lp, torch.zeros_like(lp))
            return torch.where((bad & self.is_rep)[..., None], torch.full_like(lp, -math.inf), lp)
        return self._pushforward(value, entropy=False)

    def entropy(self) -> torch.Tensor:
        """Per-entry entropy (differential entropy of the push-forward Gaussian, per block, at its representative).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> d = SymmetricNormal(torch.distributions.Normal(torch.zeros(2, 2), 1.0), b)
        >>> torch.allclose(d.entropy().sum(), d.base.entropy().sum())
        True
        """
        if self.mode == "raw":
            return self.base.entropy()
        if self.mode == "representative":
            ent = self.base.entropy()
            return torch.where(self.is_rep[:, None], ent, torch.zeros_like(ent))
        return self._pushforward(None, entropy=True)

    def _pushforward(self, value: torch.Tensor | None, entropy: bool) -> torch.Tensor:
        loc, scale = self.base.loc, self.base.scale
        loc, scale = torch.broadcast_tensors(loc, scale)
        D = loc.shape[-1]
        parts = []  # (columns, vector?) groups with one push-forward each
        if self.kind == "vector":
            parts.append((slice(0, 2), True))
            if D == 3:
                parts.append((slice(2, 3), False))
        else:
            parts.extend((slice(c, c + 1), False) for c in range(D))
        N = loc.shape[-2]
        total = None
        for cols, vector in parts:
            for blocks in _batch_blocks(self.batch, vector, loc.device, loc.dtype):
                lp = _block_log_prob(blocks, loc[..., cols], scale[..., cols],
                                     None if value is None else value[..., cols], entropy)
                if total is None:
                    total = lp.new_zeros((*lp.shape[:-1], N))
                total = total.index_add(total.ndim - 1, blocks["block_rep"], lp)
        shape = (*total.shape, D)
        if value is not None and self.validate:  # the applied action must lie in the symmetric subspace
            ref, v = self.batch.at_lower(), value.detach()
            back = ref.project_vectors(v) if self.kind == "vector" else ref.symmetrize_scalars(v, mode="mean")
            tol = 1e-4 if loc.dtype == torch.float32 else 1e-8
            bad = (back - v).abs().amax(-1) > tol * (1 + v.abs().amax(-1))
            off = torch.zeros_like(total).index_add(total.ndim - 1, self.rep, bad.to(total.dtype)) > 0
            total = torch.where(off & self.is_rep, torch.full_like(total, -math.inf), total)
        return torch.cat([total[..., None], total.new_zeros(shape)[..., 1:]], dim=-1)


def _block_log_prob(blocks: dict[str, Any], loc: torch.Tensor, scale: torch.Tensor, value: torch.Tensor | None,
                    entropy: bool) -> torch.Tensor:
    """Log-density (or entropy) of each block's coordinates ``c ~ N(H mu, H diag(sigma^2) H^T)``.

    Blocks of one or two coordinates (every block at a subgroup point) use closed forms; larger blocks (at
    midpoints) a batched Cholesky factorisation. Each block is computed in units of its largest scale, so tiny
    scales (float32 below 1e-19, whose squares underflow) stay finite as in torch's ``Normal``."""
    nodes, Hf, kmask, d = blocks["nodes"], blocks["H_flat"], blocks["kmask"], blocks["d"]
    nb, K = kmask.shape
    L = nodes.shape[1]
    flat = nodes.reshape(-1)
    sc = scale.index_select(-2, flat).reshape(*scale.shape[:-2], nb, L * d) * blocks["lmask_flat"]
    unit = sc.amax(-1, keepdim=True).clamp_min(torch.finfo(sc.dtype).tiny)  # (..., nb, 1)
    var = (sc / unit) ** 2
    cov = (Hf * var[..., None, :]) @ Hf.transpose(-1, -2) + blocks["pad_eye"]  # (..., nb, K, K), in units**2
    k = blocks["k"]
    log_units = 2 * k * torch.log(unit[..., 0])  # logdet(cov in true units) - logdet(cov in units)
    if K == 1:
        logdet = torch.log(cov[..., 0, 0])
    elif K == 2:
        a, b, c = cov[..., 0, 0], cov[..., 0, 1], cov[..., 1, 1]
        det = a * c - b * b
        logdet = torch.log(det)
    else:
        chol = torch.linalg.cholesky(cov)
        logdet = 2 * torch.log(torch.diagonal(chol, dim1=-2, dim2=-1)).sum(-1)
    logdet_true = logdet + log_units
    if entropy:
        return 0.5 * logdet_true + 0.5 * k * (1 + _LOG_2PI)
    mu = loc.index_select(-2, flat).reshape(*loc.shape[:-2], nb, L * d, 1)
    mean = (Hf @ mu)[..., 0]  # (..., nb, K)
    rep = blocks["coord_rep"]
    y = value.index_select(-2, rep.reshape(-1)).reshape(*value.shape[:-2], nb, K, d)
    diff = ((blocks["A"] * y).sum(-1) - mean) * kmask / unit
    if K == 1:
        quad = diff[..., 0] ** 2 / cov[..., 0, 0]
    elif K == 2:
        x0, x1 = diff[..., 0], diff[..., 1]
        quad = (c * x0 * x0 - 2 * b * x0 * x1 + a * x1 * x1) / det
    else:
        quad = (torch.linalg.solve_triangular(chol, diff[..., None], upper=False)[..., 0] ** 2).sum(-1)
    return -0.5 * quad - 0.5 * logdet_true - 0.5 * k * _LOG_2PI
