"""Make a Transform2Act-like design policy symmetry-aware, with PPO code left unchanged.

A Transform2Act-like policy takes a batch of design graphs and returns per-node distributions: a ``Categorical``
over the skeleton actions (NoChange / AddJoint / DelJoint) and a diagonal ``Normal`` over the attribute actions.
:class:`SymmetricDesignPolicy` wraps it so that it returns the symmetric distributions of
:mod:`symdesign.distributions` at the current symmetry point: samples are G-symmetric, and ``log_prob`` /
``entropy`` are those of what was applied (each copied orbit counted once; projected vectors scored by the exact
push-forward density, or their pre-projection sample in ``vector_mode="raw"``).

The recipe for an existing code base (see ``docs/adapters.md`` and ``examples/wrap_sampler.py``)::

    import symdesign as sd
    from symdesign.adapters.transform2act import AttributeLayout, SymmetricDesignPolicy, apply_symmetric_skeleton
    search = sd.SymmetrySearch(sd.SymmetrySpace(sd.Dihedral(4), K=3), epsilon=0.01, seed=0)
    policy = SymmetricDesignPolicy(policy, AttributeLayout(scalars=(0,), vector=(1, 2, 3)))
    dists = policy(obs, designs=designs, points=search.current)        # where the sampler called policy(obs)
    a = dists.skeleton.sample(); logp = dists.skeleton.log_prob(a)     # unchanged PPO from here on
    designs = [apply_symmetric_skeleton(D, a_i, search.current) for D, a_i in zip(designs, dists.split(a))]
    search.report(search.current, mean_episode_reward); search.step()  # once per PPO batch

Examples
--------
>>> import torch, symdesign as sd
>>> class Toy(torch.nn.Module):            # any policy: per-node distributions over the packed nodes
...     def forward(self, num_nodes):
...         skel = torch.distributions.Categorical(logits=torch.zeros(num_nodes, 3))
...         attr = torch.distributions.Normal(torch.zeros(num_nodes, 3), torch.ones(num_nodes, 3))
...         return skel, attr
>>> G = sd.Dihedral(4)
>>> policy = SymmetricDesignPolicy(Toy(), AttributeLayout(scalars=(), vector=(0, 1, 2)))
>>> designs = [sd.DesignGraph(4), sd.DesignGraph(4)]
>>> dists = policy(8, designs=designs, points=G.subgroup("H_1"))
>>> a = dists.skeleton.sample()
>>> [len(set(part.tolist())) for part in dists.split(a)]     # H_1: all four slots act alike
[1, 1]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.distributions import SymmetricCategorical, SymmetricNormal

__all__ = ["AttributeLayout", "DesignDistributions", "SymmetricAttributes", "SymmetricDesignPolicy",
           "apply_symmetric_skeleton"]


@dataclass(frozen=True)
class AttributeLayout:
    """Which columns of the per-node attribute action are invariant scalars and which form the vector.

    Parameters
    ----------
    scalars : tuple of int
        Columns of scalar attributes (gear, radius, ...).
    vector : tuple of int
        The 2 or 3 columns ``(x, y[, z])`` of the vector attribute (the limb offset), or ``()``.

    Examples
    --------
    >>> AttributeLayout(scalars=(0, 1), vector=(2, 3, 4)).width
    5
    """

    scalars: tuple[int, ...] = ()
    vector: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        cols = list(self.scalars) + list(self.vector)
        if len(self.vector) not in (0, 2, 3):
            raise ValueError(f"vector must name 0, 2 or 3 columns (x, y[, z]), got {self.vector}")
        if sorted(cols) != list(range(len(cols))):
            raise ValueError(f"scalars and vector must cover the columns 0..{len(cols) - 1} once each, got {cols}")

    @property
    def width(self) -> int:
        """The number of attribute columns.

        Examples
        --------
        >>> AttributeLayout(vector=(0, 1)).width
        2
        """
        return len(self.scalars) + len(self.vector)


class SymmetricAttributes:
    """The joint attribute distribution: its scalar columns and its vector columns, each made symmetric.

    ``sample()``, ``log_prob()`` and ``entropy()`` have the base's shape ``(..., N, width)``; see the per-node
    convention of :mod:`symdesign.distributions`.

    Examples
    --------
    >>> import torch, symdesign as sd
    >>> batch = sd.DesignBatch([sd.DesignGraph(4)], sd.Dihedral(4).subgroup("K_0"))
    >>> base = torch.distributions.Normal(torch.zeros(4, 3), torch.ones(4, 3))
    >>> d = SymmetricAttributes(base, batch, AttributeLayout(scalars=(0,), vector=(1, 2)))
    >>> d.sample().shape, d.log_prob(d.sample()).shape
    (torch.Size([4, 3]), torch.Size([4, 3]))
    """

    def __init__(self, base: Normal, batch: sd.DesignBatch, layout: AttributeLayout,
                 scalar_mode: str = "representative", vector_mode: str = "pushforward") -> None:
        if not isinstance(base, Normal):
            raise TypeError(f"base must be a torch.distributions.Normal, got {type(base).__name__}")
        if base.batch_shape[-1] != layout.width:
            raise ValueError(f"base has {base.batch_shape[-1]} attribute columns but layout has {layout.width}")
        if scalar_mode not in ("representative", "mean"):
            raise ValueError(f"scalar_mode must be 'representative' or 'mean', got {scalar_mode!r}")
        self.base, self.batch, self.layout = base, batch, layout
        loc, scale = torch.broadcast_tensors(base.loc, base.scale)
        self._parts: list[tuple[list[int], SymmetricNormal]] = []
        if layout.scalars:
            cols = list(layout.scalars)
            mode = "representative" if scalar_mode == "representative" else "pushforward"
            self._parts.append((cols, SymmetricNormal(Normal(loc[..., cols], scale[..., cols]), batch,
                                                      kind="scalar", mode=mode)))
        if layout.vector:
            cols = list(layout.vector)
            self._parts.append((cols, SymmetricNormal(Normal(loc[..., cols], scale[..., cols]), batch,
                                                      kind="vector", mode=vector_mode)))

    def _join(self, pieces: list[torch.Tensor]) -> torch.Tensor:
        shape = (*pieces[0].shape[:-1], self.layout.width)
        out = pieces[0].new_empty(shape)
        for (cols, _), piece in zip(self._parts, pieces):
            out[..., cols] = piece
        return out

    def sample(self, sample_shape: torch.Size | tuple[int, ...] = ()) -> torch.Tensor:
        """A symmetric sample of every attribute column (``vector_mode="raw"``: the raw vector columns).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> d = SymmetricAttributes(torch.distributions.Normal(torch.zeros(2, 1), 1.0), b, AttributeLayout((0,)))
        >>> s = d.sample(); bool(s[0, 0] == s[1, 0])
        True
        """
        return self._join([d.sample(sample_shape) for _, d in self._parts])

    def rsample(self, sample_shape: torch.Size | tuple[int, ...] = ()) -> torch.Tensor:
        """A reparameterised :meth:`sample`.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricAttributes(torch.distributions.Normal(torch.zeros(2, 2), 1.0), b,
        ...                     AttributeLayout(vector=(0, 1))).rsample((3,)).shape
        torch.Size([3, 2, 2])
        """
        return self._join([d.rsample(sample_shape) for _, d in self._parts])

    def apply(self, value: torch.Tensor) -> torch.Tensor:
        """The attributes the design receives for a (sampled) ``value``: the identity except in raw vector mode.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> d = SymmetricAttributes(torch.distributions.Normal(torch.zeros(2, 2), 1.0), b,
        ...                         AttributeLayout(vector=(0, 1)), vector_mode="raw")
        >>> d.apply(torch.tensor([[1.0, 1.0], [0.0, 0.0]]))
        tensor([[ 0.5000,  0.0000],
                [-0.5000,  0.0000]])
        """
        return self._join([d.apply(value[..., cols]) if d.map_mode == "raw" else value[..., cols]
                           for cols, d in self._parts])

    def log_prob(self, value: torch.Tensor) -> torch.Tensor:
        """Per-entry log-probability (shape of ``value``); summed per design it is the design's log-probability.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> base = torch.distributions.Normal(torch.zeros(2, 2), 1.0)
        >>> d = SymmetricAttributes(base, b, AttributeLayout(scalars=(0, 1)))
        >>> bool(torch.allclose(d.log_prob(torch.ones(2, 2)), base.log_prob(torch.ones(2, 2))))
        True
        """
        return self._join([d.log_prob(value[..., cols]) for cols, d in self._parts])

    def entropy(self) -> torch.Tensor:
        """Per-entry entropy, summing per design to the design's entropy.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricAttributes(torch.distributions.Normal(torch.zeros(2, 1), 1.0), b,
        ...                     AttributeLayout((0,))).entropy()[1]
        tensor([0.])
        """
        return self._join([d.entropy() for _, d in self._parts])


@dataclass
class DesignDistributions:
    """What a wrapped policy returns: the symmetric distributions, the batch they live on, and the raw output.

    Attributes
    ----------
    skeleton : SymmetricCategorical or None
    attributes : SymmetricAttributes or None
    batch : DesignBatch
    raw : Any
        The wrapped policy's own output, unchanged (value estimates, control distributions, ...).
    """

    skeleton: SymmetricCategorical | None
    attributes: SymmetricAttributes | None
    batch: sd.DesignBatch
    raw: Any = None

    def split(self, per_node: torch.Tensor) -> list[torch.Tensor]:
        """Split a packed per-node tensor (nodes on axis 0) into one tensor per design.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2), sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> [t.tolist() for t in DesignDistributions(None, None, b).split(torch.arange(4))]
        [[0, 1], [2, 3]]
        """
        sizes = np.diff(self.batch.offsets).tolist()
        return list(torch.split(per_node, sizes, dim=0))


def _default_extract(out: Any) -> tuple[Categorical | None, Normal | None]:
    if isinstance(out, (tuple, list)) and len(out) == 2:
        return out[0], out[1]
    if hasattr(out, "skeleton") or hasattr(out, "attributes"):
        return getattr(out, "skeleton", None), getattr(out, "attributes", None)
    if isinstance(out, dict):
        return out.get("skeleton"), out.get("attributes")
    raise TypeError(
        "cannot find the distributions in the policy's output: return (skeleton, attributes), an object or dict "
        "with 'skeleton' / 'attributes', or pass extract=lambda out: (skeleton_dist, attribute_dist)"
    )


class SymmetricDesignPolicy(torch.nn.Module):
    """Wrap a design policy so that it returns symmetric distributions at the given symmetry points.

    Parameters
    ----------
    policy : torch.nn.Module or callable
        Called with the forward's positional and keyword arguments (except ``designs`` and ``points``); returns
        per-node distributions over the packed nodes of ``designs``, in :class:`~symdesign.DesignBatch` order.
    layout : AttributeLayout
        The attribute columns.
    scalar_mode : {"representative", "mean"}
    vector_mode : {"pushforward", "raw"}
    extract : callable, optional
        ``out -> (skeleton_dist, attribute_dist)`` for policies with another output (e.g. Transform2Act's
        positional tuple: ``lambda out: (out[2], out[1])``).

    Examples
    --------
    >>> import torch, symdesign as sd
    >>> class Toy(torch.nn.Module):
    ...     def forward(self, n):
    ...         return {"skeleton": torch.distributions.Categorical(logits=torch.zeros(n, 3))}
    >>> wrapped = SymmetricDesignPolicy(Toy(), AttributeLayout())
    >>> d = wrapped(4, designs=[sd.DesignGraph(4)], points=sd.Dihedral(4).whole)
    >>> d.skeleton.entropy().nonzero().tolist()        # one orbit: only slot 0 is scored
    [[0]]
    """

    def __init__(self, policy: Callable[..., Any], layout: AttributeLayout, scalar_mode: str = "representative",
                 vector_mode: str = "pushforward",
                 extract: Callable[[Any], tuple[Categorical | None, Normal | None]] | None = None) -> None:
        super().__init__()
        if not callable(policy):
            raise TypeError(f"policy must be callable, got {type(policy).__name__}")
        if not isinstance(layout, AttributeLayout):
            raise TypeError(f"layout must be an AttributeLayout, got {type(layout).__name__}")
        if scalar_mode not in ("representative", "mean"):
            raise ValueError(f"scalar_mode must be 'representative' or 'mean', got {scalar_mode!r}")
        if vector_mode not in ("pushforward", "raw"):
            raise ValueError(f"vector_mode must be 'pushforward' or 'raw', got {vector_mode!r}")
        self.policy = policy
        self.layout = layout
        self.scalar_mode, self.vector_mode = scalar_mode, vector_mode
        self.extract = extract or _default_extract

    def forward(self, *args: Any, designs: Sequence[sd.DesignGraph] | sd.DesignBatch,
                points: sd.Point | Sequence[sd.Point] | None = None, **kwargs: Any) -> DesignDistributions:
        """Run the policy and wrap its distributions (``designs`` may be a ready :class:`DesignBatch`)."""
        if isinstance(designs, sd.DesignBatch):
            if points is not None:
                raise ValueError("points must be None when designs is a DesignBatch (its points are fixed)")
            batch = designs
        else:
            if points is None:
                raise ValueError("points is required: the symmetry point (or one per design) to act under")
            batch = sd.DesignBatch(list(designs), points)
        out = self.policy(*args, **kwargs)
        skel, attr = self.extract(out)
        return DesignDistributions(
            skeleton=None if skel is None else SymmetricCategorical(skel, batch),
            attributes=None if attr is None else SymmetricAttributes(attr, batch, self.layout, self.scalar_mode,
                                                                     self.vector_mode),
            batch=batch,
            raw=out,
        )


def apply_symmetric_skeleton(design: sd.DesignGraph, actions: Any, point: sd.Point, max_depth: int | None = None,
                             max_children: int | None = None, delete_root_slots: bool = False) -> sd.DesignGraph:
    """Apply one step of skeleton actions that are symmetric at ``point`` (orbit-constant), keeping the design
    symmetric; raises if they are not (sample them from :class:`SymmetricCategorical`, or map them with
    :func:`symdesign.symmetrize_skeleton`).

    Depth and child limits are the same for every member of an orbit, so refused actions stay symmetric too.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> D = apply_symmetric_skeleton(sd.DesignGraph(4), [1, 0, 1, 0], G.subgroup("H_2"))
    >>> D.nodes[4:], sd.stabilizer(D).name
    (((0, 0), (2, 0)), 'H_{2,0}')
    """
    a = actions.detach().cpu().numpy() if isinstance(actions, torch.Tensor) else np.asarray(actions)
    mapped = sd.symmetrize_skeleton(design, point, a)
    if not np.array_equal(mapped, a):
        bad = np.flatnonzero(mapped != a)[:5]
        raise ValueError(
            f"actions must be symmetric at {getattr(point, 'name', point)}: nodes {[design.nodes[i] for i in bad]} "
            f"differ from their orbit representatives"
        )
    return sd.apply_skeleton_actions(design, a, max_depth=max_depth, max_children=max_children,
                                     delete_root_slots=delete_root_slots)
