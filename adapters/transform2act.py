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
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np
import torch
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.distributions import SymmetricCategorical, SymmetricNormal, as_plain

__all__ = ["AsymmetricDesignError", "AttributeLayout", "DesignDistributions", "NodeMap", "Stage",
           "SymmetricAttributes", "SymmetricDesignPolicy", "apply_symmetric_skeleton", "check_symmetric", "from_t2a"]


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

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> b = sd.DesignBatch([sd.DesignGraph(2), sd.DesignGraph(2)], sd.Dihedral(2).trivial)
        >>> [t.tolist() for t in DesignDistributions(None, None, b).split(torch.arange(4))]
        [[0, 1], [2, 3]]
        """
        batch = self.batch if stage is None else getattr(self, stage).batch
        sizes = np.diff(batch.offsets).tolist()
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


# ------------------------------------------------------------------------------------------ node map
class NodeMap:
    """Where each design node sits among the policy's rows: ``rows[k]`` is the policy row of packed design node
    ``k`` (designs concatenated, each in ``DesignGraph.nodes`` order).

    Rows that are no design node (Transform2Act's torso, node 0 of every state) are left out of the symmetric
    distributions: they get a neutral action from :meth:`scatter` (skeleton: 0, NoChange; attributes: 0, an
    unchanged design for delta actions) and contribute nothing to log-probabilities and entropies (scatter those
    with ``fill=0``).

    Parameters
    ----------
    rows : sequence of int
        The policy row of every packed design node.
    num_rows : int
        The policy's number of rows (all states of the minibatch, torso rows included).

    Examples
    --------
    >>> import torch
    >>> nm = NodeMap([1, 3, 2], num_rows=4)              # row 0 is a torso; design node 1 sits in row 3
    >>> nm.gather(torch.tensor([10, 11, 12, 13]))
    tensor([11, 13, 12])
    >>> nm.scatter(torch.tensor([7, 8, 9]), fill=0)
    tensor([0, 7, 9, 8])
    """

    def __init__(self, rows: Sequence[int] | np.ndarray, num_rows: int) -> None:
        rows = np.asarray(rows, dtype=np.int64).reshape(-1)
        self.num_rows = sd.validation.check_int(num_rows, "num_rows", low=0)
        if len(rows) and (rows.min() < 0 or rows.max() >= num_rows):
            raise ValueError(f"rows must lie in [0, {num_rows}), got values from {rows.min()} to {rows.max()}")
        if len(np.unique(rows)) != len(rows):
            raise ValueError("rows must name each policy row at most once")
        self.rows = rows
        self._index: dict[str, torch.Tensor] = {}

    def __len__(self) -> int:
        return len(self.rows)

    def __repr__(self) -> str:
        return f"NodeMap({len(self)} design nodes in {self.num_rows} policy rows)"

    def index(self, device: torch.device | str = "cpu") -> torch.Tensor:
        """:attr:`rows` as a long tensor on ``device`` (cached).

        Examples
        --------
        >>> NodeMap([2, 0], 3).index()
        tensor([2, 0])
        """
        key = str(device)
        if key not in self._index:
            self._index[key] = torch.as_tensor(self.rows, device=device)
        return self._index[key]

    def gather(self, per_row: torch.Tensor) -> torch.Tensor:
        """The design nodes' entries of a per-row tensor (rows on axis 0), in design order.

        Examples
        --------
        >>> import torch
        >>> NodeMap([2, 0], 3).gather(torch.tensor([[0.0], [1.0], [2.0]]))[:, 0]
        tensor([2., 0.])
        """
        if per_row.shape[0] != self.num_rows:
            raise ValueError(f"per_row has {per_row.shape[0]} rows but the node map has {self.num_rows}")
        return per_row.index_select(0, self.index(per_row.device))

    def scatter(self, per_node: torch.Tensor, fill: float | int = 0) -> torch.Tensor:
        """A per-row tensor from a design-order one (nodes on axis 0): non-design rows (a torso) take ``fill``, the
        neutral action (0: NoChange, or a zero delta), or 0 for log-probabilities and entropies.

        Examples
        --------
        >>> import torch
        >>> NodeMap([2, 0], 3).scatter(torch.tensor([5, 6]), fill=-1)
        tensor([ 6, -1,  5])
        """
        if per_node.shape[0] != len(self):
            raise ValueError(f"per_node has {per_node.shape[0]} rows but the node map has {len(self)} design nodes")
        out = per_node.new_full((self.num_rows, *per_node.shape[1:]), fill)
        return out.index_copy(0, self.index(per_node.device), per_node)

    def base(self, dist: Categorical | Normal) -> Categorical | Normal:
        """A per-row distribution (any ``Categorical`` / ``Normal`` subclass, see
        :func:`symdesign.distributions.as_plain`) restricted to the design nodes, in design order.

        Examples
        --------
        >>> import torch
        >>> NodeMap([2, 0], 3).base(torch.distributions.Categorical(logits=torch.eye(3))).probs.argmax(-1)
        tensor([2, 0])
        """
        plain = as_plain(dist)
        if isinstance(plain, Categorical):
            return Categorical(logits=self.gather(plain.logits))
        return Normal(self.gather(plain.loc), self.gather(plain.scale))


def _address_from_name(name: str, state: int, body: int) -> tuple[int, ...]:
    """Transform2Act's body name to a design address: the last digit is the leg (1-based), each digit before it
    the 1-based child index one level further down (``"21"``: the second child of leg 1, address ``(0, 1)``)."""
    if not name or not name.isdigit() or "0" in name:
        raise ValueError(f"states[{state}] body {body} has name {name!r}, not a Transform2Act limb name (digits 1-9)")
    return tuple(int(c) - 1 for c in reversed(name))


def _names_from_index(body_ind: Sequence[int], base: int) -> list[str]:
    out = []
    for v in body_ind:
        digits, v = "", int(v)
        while v:
            v, d = divmod(v, base)
            digits = str(d) + digits
        out.append(digits or "0")
    return out


def _addresses_from_parents(parents: Sequence[int], state: int) -> list[tuple[int, ...]]:
    parents = [int(p) for p in parents]
    if not parents or parents[0] != -1:
        raise ValueError(f"states[{state}] must start with the torso (parent -1), got parents {parents[:3]}...")
    addr: list[tuple[int, ...]] = [()]
    count = [0] * len(parents)
    for i, p in enumerate(parents[1:], start=1):
        if not 0 <= p < i:
            raise ValueError(f"states[{state}] body {i} has parent {p}: parents must come before their children")
        addr.append(addr[p] + (count[p],))
        count[p] += 1
    return addr


def from_t2a(states: Sequence[Any], group: sd.Dihedral, *, kind: str = "names", index_base: int = 5,
             attributes: Sequence[Any] | None = None, layout: AttributeLayout | None = None,
             check: bool = True) -> tuple[list[sd.DesignGraph], NodeMap]:
    """Designs and the node map from Transform2Act's per-state body arrays.

    Parameters
    ----------
    states : sequence
        One entry per state of the minibatch, bodies in Transform2Act's order (``robot.bodies``: XML order, then
        creation order; body 0 the torso): body names (``kind="names"``: ``"0"``, ``"1"``, ``"21"``, ...), the
        ``body_ind`` array of the observation (``kind="body_ind"``: names read in base ``index_base``), or parent
        indices (``kind="parents"``: -1 for the torso, the order among siblings their child order).
    group : Dihedral
        The group of the designs: ``n`` is the number of legs; Transform2Act's Ant has its legs between the axes,
        ``sd.Dihedral(4, layout="cross")``.
    attributes : sequence of arrays, optional
        Per state, the ``(num_bodies, width)`` attribute rows (the design part of the observation, torso row
        included), read into the designs through ``layout``: then ``check=True`` in the wrapper catches a wrong
        layout or node order at the source.
    layout : AttributeLayout, optional
        The attribute columns (required with ``attributes``; a vector of width 2 or 3).
    check : bool
        Require the torso's children to be the ``n`` legs (Transform2Act renames legs after deleting one, and the
        slot of each is then lost).

    Returns
    -------
    designs : list of DesignGraph
    node_map : NodeMap
        Row ``rows[k]`` of the minibatch's stacked bodies holds packed design node ``k``.

    Examples
    --------
    >>> import symdesign as sd
    >>> G = sd.Dihedral(4, layout="cross")
    >>> designs, nm = from_t2a([["0", "1", "11", "21", "2", "3", "4"]], G)   # XML order: leg 1 and its children
    >>> designs[0].nodes
    ((0,), (1,), (2,), (3,), (0, 0), (0, 1))
    >>> nm.rows.tolist()                  # the policy row of each design node; row 0, the torso, is none
    [1, 4, 5, 6, 2, 3]
    >>> from_t2a([[-1, 0, 0, 0, 0, 1]], G, kind="parents")[0][0].nodes[-1]
    (0, 0)
    """
    if kind not in ("names", "body_ind", "parents"):
        raise ValueError(f"kind must be 'names', 'body_ind' or 'parents', got {kind!r}")
    if attributes is not None and (layout is None or len(attributes) != len(states)):
        raise ValueError("attributes needs a layout and one array per state")
    designs, rows, row0 = [], [], 0
    for i, state in enumerate(states):
        if kind == "parents":
            addrs = _addresses_from_parents(state, i)
        else:
            names = _names_from_index(state, index_base) if kind == "body_ind" else [str(x) for x in state]
            if names[0] != "0":
                raise ValueError(f"states[{i}] must start with the torso (body '0'), got {names[0]!r}")
            addrs = [()] + [_address_from_name(nm, i, b) for b, nm in enumerate(names[1:], start=1)]
        legs = sorted(a[0] for a in addrs if len(a) == 1)
        if check and legs != list(range(group.n)):
            raise ValueError(
                f"states[{i}] has legs {[j + 1 for j in legs]} but the group {group.name} has n = {group.n}: the "
                f"torso's children must be the n legs (Transform2Act renames legs after deleting one, losing their "
                f"slots: keep root slots, min_body_depth >= 1)"
            )
        D = sd.DesignGraph(group.n, scalar_dim=len(layout.scalars) if layout else 0,
                           vector_dim=len(layout.vector) if layout and layout.vector else 3)
        for a in sorted(addrs[1:], key=lambda a: (len(a), a)):  # breadth first: parents before children
            if len(a) > 1:
                if a[:-1] not in D or len(D.children(a[:-1])) != a[-1]:
                    raise ValueError(f"states[{i}]: body at address {a} has no parent or misses a sibling before it")
                D.add_child(a[:-1])
        where = {a: b for b, a in enumerate(addrs)}
        order = np.array([where[a] for a in D.nodes], dtype=np.int64)
        if attributes is not None:
            A = np.asarray(attributes[i], dtype=np.float64)[order]
            D.set_attributes(scalars=A[:, list(layout.scalars)] if layout.scalars else None,
                             vectors=A[:, list(layout.vector)] if layout.vector else None)
        designs.append(D)
        rows.append(order + row0)
        row0 += len(addrs)
    return designs, NodeMap(np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64), row0)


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
        images = sd.orbits(D, lo).images
        M = lo.group.matrices(D.vector_dim)[lo.element_indices]
        V, S = D.vectors, D.scalars
        for g, img in zip(range(len(M)), images):
            dv = np.abs(V[img] - V @ M[g].T).max(-1, initial=0.0)
            ds = np.abs(S[img] - S).max(-1, initial=0.0)
            bad = np.flatnonzero((dv > atol) | (ds > atol))
            if bad.size:
                v, w = int(bad[0]), int(img[bad[0]])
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
