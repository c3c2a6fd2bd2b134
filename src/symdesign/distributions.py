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
from fractions import Fraction
from typing import Any

import numpy as np
import torch
from torch.distributions import Categorical, Normal

from .maps import BatchEntry, DesignBatch

__all__ = ["SymmetricCategorical", "SymmetricNormal", "as_plain"]

_LOG_2PI = math.log(2 * math.pi)


def _check_batch(batch: object) -> DesignBatch:
    if not isinstance(batch, DesignBatch):
        raise TypeError(f"batch must be a symdesign.DesignBatch, got {type(batch).__name__}")
    return batch


def _check_nodes(n: int, batch: DesignBatch, name: str) -> None:
    if n != batch.num_nodes:
        raise ValueError(
            f"{name} has {n} nodes but the designs have {batch.num_nodes}: the policy's node order must be the "
            f"DesignBatch's (designs concatenated, each in DesignGraph.nodes order); for a policy with other rows (a "
            f"torso) or another order, map its rows with symdesign.adapters.transform2act.NodeMap (from_t2a)"
        )


def _rep_tensors(batch: DesignBatch, device: torch.device) -> tuple[torch.Tensor, torch.Tensor]:
    """Representative index of every node (upper group's orbits) and the mask of representatives, on device."""
    def build() -> tuple[torch.Tensor, torch.Tensor]:
        rep = torch.as_tensor(batch.representatives, device=device)
        return rep, rep == torch.arange(len(rep), device=device)

    return batch.memo(("rep", str(device)), build)


def as_plain(base: Categorical | Normal) -> Categorical | Normal:
    """``base`` as a plain torch ``Categorical`` (from its logits) or ``Normal`` (from loc and scale).

    A subclass (Transform2Act's ``Categorical`` and ``DiagGaussian``) is rebuilt from its parameters, after a
    check that its ``log_prob`` at the mode is the rebuilt one's, per node or summed over the last axis (with or
    without a kept axis). A subclass that fails (a mixture, a clipped or tempered density) is refused with a
    ``ValueError`` that says so: the symmetric wrappers score with the rebuilt base and would be wrong.

    Examples
    --------
    >>> import torch
    >>> class Summed(torch.distributions.Normal):          # Transform2Act's DiagGaussian: sums over columns
    ...     def log_prob(self, value):
    ...         return super().log_prob(value).sum(1, keepdim=True)
    >>> type(as_plain(Summed(torch.zeros(3, 2), torch.ones(3, 2)))).__name__
    'Normal'
    >>> class Tempered(torch.distributions.Categorical):
    ...     def log_prob(self, value):
    ...         return 0.5 * super().log_prob(value)
    >>> as_plain(Tempered(logits=torch.randn(3, 3)))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: base is a Tempered, a Categorical subclass whose log_prob is not that of Categorical(logits=...) ...
    """
    if isinstance(base, Categorical):
        cls, plain = Categorical, (lambda: Categorical(logits=base.logits))
    elif isinstance(base, Normal):
        cls, plain = Normal, (lambda: Normal(*torch.broadcast_tensors(base.loc, base.scale)))
    else:
        raise TypeError(f"base must be a torch.distributions.Categorical or Normal, got {type(base).__name__}")
    if type(base) is cls:
        return base
    rebuilt = plain()
    with torch.no_grad():
        probe = rebuilt.probs.argmax(-1) if cls is Categorical else rebuilt.loc
        ours, theirs = rebuilt.log_prob(probe), base.log_prob(probe)
        candidates = [ours, ours.unsqueeze(-1)] if cls is Categorical else [ours, ours.sum(-1), ours.sum(-1, True)]
        ok = any(c.shape == theirs.shape and torch.allclose(c, theirs, atol=1e-6) for c in candidates)
    if not ok:
        params = "logits=..." if cls is Categorical else "loc, scale"
        raise ValueError(
            f"base is a {type(base).__name__}, a {cls.__name__} subclass whose log_prob is not that of "
            f"{cls.__name__}({params}) (per node, or summed over columns): it may mix in another distribution "
            f"(e.g. Transform2Act's uniform_prob > 0) or change the density, and the symmetric wrapper, which "
            f"samples and scores the rebuilt {cls.__name__}, would be wrong; pass a plain {cls.__name__}"
        )
    return rebuilt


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
        base = as_plain(base)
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

    def mean_sample(self) -> torch.Tensor:
        """:meth:`mode` under Transform2Act's name (its evaluation calls ``mean_sample()``).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricCategorical(torch.distributions.Categorical(logits=torch.zeros(2, 3)), b).mean_sample()
        tensor([0, 0])
        """
        return self.mode()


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
        applies :meth:`apply` of it. The choice is kept as ``map_mode`` (``mode()`` is the mean action).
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
        base = as_plain(base)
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
        self.base, self.kind, self.map_mode = base, kind, mode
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
        if self.map_mode == "representative":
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
        return x if self.map_mode == "raw" else self.apply(x)

    def mode(self) -> torch.Tensor:
        """The symmetric mean action (the mode of the applied action's density): ``Pi(loc)`` or the orbit mean of
        ``loc`` (push-forward), each representative's ``loc`` copied (representative), ``loc`` itself (raw: apply
        :meth:`apply` before the environment, as for samples).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricNormal(torch.distributions.Normal(torch.tensor([[1.0], [3.0]]), 1.0), b, kind="scalar").mode()
        tensor([[2.],
                [2.]])
        """
        loc = torch.broadcast_tensors(self.base.loc, self.base.scale)[0]
        return loc if self.map_mode == "raw" else self.apply(loc)

    def mean_sample(self) -> torch.Tensor:
        """:meth:`mode` under Transform2Act's name.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricNormal(torch.distributions.Normal(torch.ones(2, 2), 1.0), b).mean_sample().shape
        torch.Size([2, 2])
        """
        return self.mode()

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
        if self.map_mode == "raw":
            return self.base.log_prob(value)
        if self.map_mode == "representative":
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
        if self.map_mode == "raw":
            return self.base.entropy()
        if self.map_mode == "representative":
            ent = self.base.entropy()
            return torch.where(self.is_rep[:, None], ent, torch.zeros_like(ent))
        return self._pushforward(None, entropy=True)

    def _pushforward(self, value: torch.Tensor | None, entropy: bool) -> torch.Tensor:
        """Exact log-density (or entropy) of the applied action, per orbit of the lower group, at its
        representative.

        At a subgroup point each orbit's symmetric coordinates ``c = sqrt(m) U^T y_r`` are Gaussian with the
        mean and covariance of the orbit sum ``y_r`` (:meth:`DesignBatch.orbit_sums`); orbits are independent.
        At a midpoint the applied map is ``Q P_lo`` with ``Q = (1 - t) I + t P_hi`` on the range of ``P_lo``, so
        ``log p(y) = log p_lo(Q^-1 y) - (k_lo - k_hi) log(1 - t)``, ``Q^-1 y = (y - t P_hi y) / (1 - t)``, with
        ``k`` the dimensions of the symmetric subspaces (the entropy gains ``(k_lo - k_hi) log(1 - t)``).
        """
        batch = self.batch
        loc, scale = torch.broadcast_tensors(self.base.loc, self.base.scale)
        kind = self.kind
        N, D = loc.shape[-2], loc.shape[-1]
        lo = _orbit_tensors(batch, False, kind, D, loc)
        # in units of the batch's largest scale, so that tiny scales (float32 below 1e-19, whose squares
        # underflow) stay finite as in torch's Normal; logdet and quad are corrected back to true units
        unit = scale.detach().amax(dim=(-2, -1), keepdim=True).clamp_min(torch.finfo(scale.dtype).tiny)
        cov = batch.orbit_sums((scale / unit) ** 2, kind=kind, variance=True)
        log_m, k_lo, two, one = lo["log_m"], lo["k"], lo["two"], lo["one"]
        if kind == "vector":
            s00, s01, s11 = cov[..., 0], cov[..., 1], cov[..., 2]
            det = torch.where(two, s00 * s11 - s01 * s01, torch.ones_like(s00))
            tr = torch.where(two | one, s00 + s11, torch.ones_like(s00))
            logdet = torch.where(two, 2 * log_m + torch.log(det), torch.where(one, log_m + torch.log(tr),
                                                                                  torch.zeros_like(s00)))
            scalar_cov = cov[..., 3:]
        else:
            logdet = torch.zeros_like(cov[..., 0])
            scalar_cov = cov
        logdet = logdet + (log_m[..., None] + torch.log(scalar_cov)).sum(-1) + 2 * k_lo * torch.log(unit[..., 0])
        if entropy:
            orbit_terms = 0.5 * logdet + 0.5 * k_lo * (1 + _LOG_2PI)
        else:
            u = value
            if batch.has_midpoints:
                t = self._t(loc)
                u = (value - t * _upper_map(batch, value, kind)) / (1 - t)
            diff = (u.index_select(-2, lo["reps"]) - batch.orbit_sums(loc, kind=kind)) / unit
            if kind == "vector":
                d0, d1 = diff[..., 0], diff[..., 1]
                quad = torch.where(two, (s11 * d0 * d0 - 2 * s01 * d0 * d1 + s00 * d1 * d1) / det,
                                   torch.where(one, (d0 * d0 + d1 * d1) / tr, torch.zeros_like(d0)))
                scalar_diff = diff[..., 2:]
            else:
                quad, scalar_diff = torch.zeros_like(diff[..., 0]), diff
            quad = quad + (scalar_diff * scalar_diff / scalar_cov).sum(-1)
            orbit_terms = -0.5 * (quad + logdet + k_lo * _LOG_2PI)
        lead = orbit_terms.shape[:-1]
        total = orbit_terms.new_zeros((*lead, N)).index_add(-1, lo["reps"], orbit_terms)
        if batch.has_midpoints:  # the Jacobian of Q: -(k_lo - k_hi) log(1 - t), per orbit on each side
            hi = _orbit_tensors(batch, True, kind, D, loc)
            sign = 1.0 if entropy else -1.0
            total = total.index_add(-1, lo["reps"], (sign * lo["k_log1mt"]).expand(*lead, -1))
            total = total.index_add(-1, hi["reps"], (-sign * hi["k_log1mt"]).expand(*lead, -1))
        if value is not None and self.validate:  # the applied action must lie in the symmetric subspace
            ref, v = batch.at_lower(), value.detach()
            back = ref.project_vectors(v) if kind == "vector" else ref.symmetrize_scalars(v, mode="mean")
            tol = 1e-4 if loc.dtype == torch.float32 else 1e-8
            bad = (back - v).abs().amax(-1) > tol * (1 + v.abs().amax(-1))
            off = torch.zeros_like(total).index_add(total.ndim - 1, self.rep, bad.to(total.dtype)) > 0
            total = torch.where(off & self.is_rep, torch.full_like(total, -math.inf), total)
        return torch.cat([total[..., None], total.new_zeros((*total.shape, D - 1))], dim=-1)

    def _t(self, like: torch.Tensor) -> torch.Tensor:
        """The fraction ``t`` of every node's point, shape ``(N, 1)``."""
        return self.batch.memo(("t_col", str(like.device), like.dtype), lambda: torch.as_tensor(
            self.batch.t, dtype=like.dtype, device=like.device)[:, None])


def _orbit_tensors(batch: DesignBatch, upper: bool, kind: str, width: int, like: torch.Tensor) -> dict[str, Any]:
    """Per orbit of one side, on ``like``'s device (memoised on the batch): representatives, ``log m``, masks of
    fixed-plane dimension 2 and 1, the number ``k`` of free coordinates (the fixed plane's dimension, plus one
    for a 3-D vector's third coordinate, or one per scalar column) and ``k log(1 - t)``."""
    def build() -> dict[str, Any]:
        table = batch.orbit_table(upper)
        k = table.fixed_dims + (width - 2) if kind == "vector" else np.full(len(table.reps), width)
        t = np.array([float(e.t) for e in batch.entries])[table.design]

        def real(a: np.ndarray) -> torch.Tensor:
            return torch.as_tensor(np.array(a, dtype=np.float64), dtype=like.dtype, device=like.device)

        return {"reps": torch.as_tensor(np.array(table.reps), device=like.device),
                "log_m": real(np.log(table.sizes)), "k": real(k), "k_log1mt": real(k * np.log1p(-t)),
                "two": torch.as_tensor(table.fixed_dims == 2, device=like.device),
                "one": torch.as_tensor(table.fixed_dims == 1, device=like.device)}

    return batch.memo(("orbit_tensors", upper, kind, width, str(like.device), like.dtype), build)


def _upper_map(batch: DesignBatch, value: torch.Tensor, kind: str) -> torch.Tensor:
    """``P_hi(value)``: the map of the upper groups alone."""
    hi = batch.memo("at_upper", lambda: DesignBatch.from_entries(
        [BatchEntry(e.skeleton_key, e.upper, e.upper, Fraction(0)) for e in batch.entries]))
    return hi.project_vectors(value, check_finite=False) if kind == "vector" else hi.symmetrize_scalars(
        value, mode="mean", check_finite=False)
