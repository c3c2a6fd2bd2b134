"""The general wrapper: a design policy's per-node distributions made symmetric at given symmetry points.

A Transform2Act-like policy takes a batch of design graphs and returns per-node distributions: a ``Categorical``
over the skeleton actions (NoChange / AddJoint / DelJoint) and a diagonal ``Normal`` over the attribute actions.
:class:`SymmetricDesignPolicy` wraps it so that it returns the symmetric distributions of
:mod:`symdesign.distributions` at the current symmetry point: samples are G-symmetric, and ``log_prob`` /
``entropy`` are those of what was applied (each copied orbit counted once; projected vectors scored by the exact
push-forward density, or their pre-projection sample in ``vector_mode="raw"``). For Transform2Act's and BodyGen's
own ``select_action`` / ``get_log_prob`` use :class:`~symdesign.adapters.transform2act.T2APolicy`, built on this.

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
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np
import torch
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.distributions import SymmetricCategorical, SymmetricNormal, as_plain

from .bodies import AttributeLayout, NodeMap

__all__ = ["AsymmetricDesignError", "DesignDistributions", "Stage", "SymmetricAttributes", "SymmetricDesignPolicy",
           "apply_symmetric_skeleton", "apply_symmetric_skeletons", "check_symmetric"]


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
        base = as_plain(base)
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

    def mode(self) -> torch.Tensor:
        """The symmetric mean attribute action (Transform2Act's ``mean_sample()``, made symmetric).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).whole)
        >>> SymmetricAttributes(torch.distributions.Normal(torch.tensor([[1.0], [3.0]]), 1.0), b,
        ...                     AttributeLayout((0,))).mode()[:, 0]
        tensor([1., 1.])
        """
        return self._join([d.mode() for _, d in self._parts])

    mean_sample = mode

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
        The batch of the first wrapped stage.
    raw : Any
        The wrapped policy's own output, unchanged (value estimates, control distributions, ...).
    node_maps : dict
        Each wrapped stage's :class:`NodeMap` (or None).
    """

    skeleton: SymmetricCategorical | None
    attributes: SymmetricAttributes | None
    batch: sd.DesignBatch
    raw: Any = None
    node_maps: dict[str, NodeMap | None] = field(default_factory=dict)

    def to_rows(self, per_node: torch.Tensor, stage: str = "skeleton", fill: float | int = 0) -> torch.Tensor:
        """A design-order tensor of ``stage`` back in the policy's row order (identity without a node map): torso
        rows take ``fill`` (the neutral action; 0 for log-probabilities).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> DesignDistributions(None, None, b, node_maps={"skeleton": NodeMap([1, 2], 3)}).to_rows(
        ...     torch.tensor([4, 5]))
        tensor([0, 4, 5])
        """
        node_map = self.node_maps.get(stage)
        return per_node if node_map is None else node_map.scatter(per_node, fill)

    def split(self, per_node: torch.Tensor, stage: str | None = None) -> list[torch.Tensor]:
        """Split a packed per-node tensor (nodes on axis 0) into one tensor per design (of ``stage``'s designs
        when the stages have their own, ``"skeleton"`` or ``"attributes"``).

        Each part is a tensor of its own (a copy, still differentiable with respect to ``per_node``), not a view:
        a view pickles its whole storage, so a part kept in a rollout buffer and sent to another process would carry
        every design's rows (about 8 KB per design action of a 128-design pool, 18 MB of a default batch).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2), sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> [t.tolist() for t in DesignDistributions(None, None, b).split(torch.arange(4))]
        [[0, 1], [2, 3]]
        """
        batch = self.batch if stage is None else getattr(self, stage).batch
        sizes = np.diff(batch.offsets).tolist()
        if not isinstance(per_node, torch.Tensor) or per_node.dim() == 0 or per_node.shape[0] != batch.offsets[-1]:
            shape = tuple(per_node.shape) if isinstance(per_node, torch.Tensor) else type(per_node).__name__
            raise ValueError(f"per_node must be a tensor with one row per node of the batch ({batch.offsets[-1]}), "
                             f"got {shape}")
        return [part.clone() for part in torch.split(per_node, sizes, dim=0)]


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


class AsymmetricDesignError(ValueError):
    """An input design is not symmetric at its point: a wrong layout, node order or delta action upstream."""


def check_symmetric(designs: Sequence[sd.DesignGraph], points: sd.Point | Sequence[sd.Point],
                    atol: float = 1e-6) -> None:
    """Raise :class:`AsymmetricDesignError` (or :class:`symdesign.SkeletonClosureError`) unless every design is
    symmetric at its point: skeleton closed under the upper group, attributes related by ``M(g)`` for every ``g`` of
    the lower group within ``atol``; the error names the first offending design, node and element.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4); D = sd.DesignGraph(4, vector_dim=2)
    >>> D.set_node((1,), vectors=[0.0, 1.0])
    >>> check_symmetric([D], G.trivial)
    >>> check_symmetric([D], G.subgroup("H_2"))  # doctest: +IGNORE_EXCEPTION_DETAIL
    Traceback (most recent call last):
    AsymmetricDesignError: designs[0] is not symmetric at H_2: element rho^2 maps node (1,) to (3,), but ...
    """
    points = list(points) if isinstance(points, (list, tuple)) else [points] * len(designs)
    for i, (D, p) in enumerate(zip(designs, points)):
        lo, hi, _ = sd.point_endpoints(p)
        sd.orbits(D, hi)
        img = sd.orbits(D, lo).images  # (element, node): the node each element maps it to
        M = lo.group.matrices(D.vector_dim)[lo.element_indices]
        V, S = D.vectors, D.scalars
        dv = np.abs(V[img] - np.einsum("gij,vj->gvi", M, V)).max(-1, initial=0.0)  # all elements at once
        ds = np.abs(S[img] - S).max(-1, initial=0.0)
        bad = np.argwhere((dv > atol) | (ds > atol))  # row-major: the first element, then its first node
        if bad.size:
            g, v = (int(x) for x in bad[0])
            w = int(img[g, v])
            raise AsymmetricDesignError(
                f"designs[{i}] is not symmetric at {getattr(p, 'name', p)}: element {lo.elements[g]!r} maps node "
                f"{D.nodes[v]} to {D.nodes[w]}, but attributes (scalars {S[v].tolist()}, vector "
                f"{V[v].round(6).tolist()} -> {(M[g] @ V[v]).round(6).tolist()}) differ from node {D.nodes[w]}'s "
                f"(scalars {S[w].tolist()}, vector {V[w].round(6).tolist()}): check the group's layout "
                f"(Transform2Act's Ant: layout='cross'), the node order (from_t2a) and that delta actions start "
                f"from a symmetric design"
            )


class Stage(NamedTuple):
    """The designs one stage's distribution covers (Transform2Act's skeleton and attribute distributions cover
    different states of a minibatch): pass ``skeleton=Stage(...)`` and ``attributes=Stage(...)``.

    Examples
    --------
    >>> import symdesign as sd
    >>> Stage([sd.DesignGraph(2)], sd.Dihedral(2).whole).node_map is None
    True
    """

    designs: Sequence[sd.DesignGraph] | sd.DesignBatch
    points: sd.Point | Sequence[sd.Point] | None = None
    node_map: NodeMap | None = None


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

    def forward(self, *args: Any, designs: Sequence[sd.DesignGraph] | sd.DesignBatch | None = None,
                points: sd.Point | Sequence[sd.Point] | None = None, node_map: NodeMap | None = None,
                skeleton: Stage | None = None, attributes: Stage | None = None, check: bool = True,
                **kwargs: Any) -> DesignDistributions:
        """Run the policy and wrap its distributions.

        ``designs`` (a list, or a ready :class:`DesignBatch` with ``points=None``) and ``points`` describe what
        both distributions cover; ``node_map`` says where the design nodes sit among the policy's rows (default:
        rows are the packed design nodes). For a mixed-stage minibatch give each stage its own
        ``skeleton=Stage(designs, points, node_map)`` / ``attributes=Stage(...)`` instead. ``check=True``
        (:func:`check_symmetric`) requires every input design to be symmetric at its point; turn it off in hot
        loops whose designs came from the wrapped distributions.
        """
        shared = None if designs is None else Stage(designs, points, node_map)
        out = self.policy(*args, **kwargs)
        skel, attr = self.extract(out)
        stages = {"skeleton": skeleton or shared, "attributes": attributes or shared}
        made: dict[str, Any] = {}
        batches: dict[int, sd.DesignBatch] = {}
        if skel is not None and attr is not None and skeleton is None and attributes is None and shared is not None:
            rows = {name: _rows(dist) for name, dist in (("skeleton", skel), ("attributes", attr))}
            if rows["skeleton"] != rows["attributes"]:
                raise ValueError(
                    f"the skeleton distribution has {rows['skeleton']} rows and the attribute distribution "
                    f"{rows['attributes']}: they cover different states (a mixed-stage minibatch), so one shared "
                    f"designs= cannot describe both; pass skeleton=Stage(designs, points, node_map) and "
                    f"attributes=Stage(designs, points, node_map), one per stage")
        for name, dist in (("skeleton", skel), ("attributes", attr)):
            stage = stages[name]
            if dist is None:
                continue
            if stage is None:
                raise ValueError(f"the policy returned a {name} distribution: pass designs=... or {name}=Stage(...)")
            if id(stage) not in batches:
                batches[id(stage)] = self._batch(stage, check)
            batch = batches[id(stage)]
            base = dist if stage.node_map is None else stage.node_map.base(dist)
            made[name] = (SymmetricCategorical(base, batch) if name == "skeleton" else
                          SymmetricAttributes(base, batch, self.layout, self.scalar_mode, self.vector_mode))
        if not made and shared is None:
            raise ValueError("designs is required (or skeleton=Stage(...) / attributes=Stage(...))")
        first = next(iter(made.values()), None)
        return DesignDistributions(skeleton=made.get("skeleton"), attributes=made.get("attributes"),
                                   batch=first.batch if first is not None else self._batch(shared, check), raw=out,
                                   node_maps={k: stages[k].node_map for k in made})

    @staticmethod
    def _batch(stage: Stage, check: bool) -> sd.DesignBatch:
        if isinstance(stage.designs, sd.DesignBatch):
            if stage.points is not None:
                raise ValueError("points must be None when designs is a DesignBatch (its points are fixed)")
            return stage.designs
        if stage.points is None:
            raise ValueError("points is required: the symmetry point (or one per design) to act under")
        designs = list(stage.designs)
        if check:
            check_symmetric(designs, stage.points)
        return sd.DesignBatch(designs, stage.points)


def _rows(dist: Any) -> int | None:
    """The number of rows (nodes) of a per-node distribution, or None when it has no batch shape."""
    shape = getattr(dist, "batch_shape", ())
    return int(shape[0]) if len(shape) else None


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


def apply_symmetric_skeletons(designs: Sequence[sd.DesignGraph], actions: Any, points: Any,
                              max_depth: int | None = None, max_children: int | None = None,
                              delete_root_slots: bool = False) -> list[sd.DesignGraph]:
    """:func:`apply_symmetric_skeleton` for a batch: ``actions`` packed over the designs' nodes (``DesignBatch``
    order, as a :class:`SymmetricCategorical` samples them), checked symmetric in one batched call, then applied
    design by design. ``points``: one point, one per design, or the :class:`~symdesign.DesignBatch` the actions were
    sampled on (``dists.skeleton.batch``; not built again: about half the cost of applying them one design at a time).

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4)
    >>> two = [sd.DesignGraph(4), sd.DesignGraph(4)]
    >>> out = apply_symmetric_skeletons(two, [1, 0, 1, 0, 0, 0, 0, 0], G.subgroup("H_2"))
    >>> [len(D) for D in out], out[0].nodes[4:]
    ([6, 4], ((0, 0), (2, 0)))
    """
    designs = list(designs)
    batch = points if isinstance(points, sd.DesignBatch) else sd.DesignBatch(designs, points)
    sizes = np.diff(batch.offsets)
    if len(sizes) != len(designs) or any(len(D) != k for D, k in zip(designs, sizes.tolist())):
        raise ValueError(f"points is a DesignBatch of {len(sizes)} designs with {sizes.tolist()} nodes, not the "
                         f"batch of designs ({[len(D) for D in designs]} nodes)")
    a = actions.detach().cpu().numpy() if isinstance(actions, torch.Tensor) else np.asarray(actions)
    mapped = batch.symmetrize_skeleton(a)
    if not np.array_equal(mapped, a):
        i = int(np.flatnonzero(mapped != a)[0])
        b = int(np.searchsorted(batch.offsets, i, side="right")) - 1
        raise ValueError(f"actions must be symmetric at each design's point: designs[{b}] node "
                         f"{designs[b].nodes[i - batch.offsets[b]]} differs from its orbit representative")
    return [sd.apply_skeleton_actions(D, a[lo:hi], max_depth=max_depth, max_children=max_children,
                                      delete_root_slots=delete_root_slots)
            for D, lo, hi in zip(designs, batch.offsets[:-1].tolist(), batch.offsets[1:].tolist())]
