"""Transform2Act-style GNN policies for the three stages of an episode, and a value network.

Every state, design or control, is one graph in a *dense* layout: ``P = max_nodes + 1`` rows, row 0 the torso and
row ``i + 1`` the design's node ``i`` (breadth-first order, as in :mod:`sard.observations`), padding rows masked
out (:class:`PolicyInput`). A node's input is its row of the task's ``"nodes"`` observation (17 columns; in the
design stages only the static columns: depth, attributes, is-torso, :func:`sard.observations.static_node_features`),
its slot direction ``(cos, sin)``, the ``"global"`` observation, the stage (one-hot over :class:`EpisodeStage`) and the
current symmetry point (:func:`symdesign.point_features`). :func:`design_states` and :func:`control_states` build these
inputs, the only two places that do.

A :class:`Tower` is a linear embedding, :class:`GraphConv` layers (parent-child edges both ways) and a
joint-specialised MLP: one MLP per node index, computed for all index groups at once as a batched matmul over the
dense layout (never a weight matrix gathered per node). The embedding and the GraphConv layers compute the real rows
only (:func:`real_rows`; padding is about a third of a typical batch's rows), each real row's output bit for bit what
it is with every row computed. :class:`Agent` holds four towers (skeleton, attribute,
control, value) and their heads: a 3-way categorical over :class:`~symdesign.SkeletonAction`, a diagonal Gaussian
over the six attributes ``(gear, radius, ext_start, x, y, z)``, a Gaussian over each limb's control, and the value
(the mean over a graph's nodes). :meth:`Agent.design` wraps the design heads with the adapter
:class:`~symdesign.adapters.transform2act.SymmetricDesignPolicy` (scalars copied from orbit representatives,
vectors in ``"raw"`` mode: PPO scores the pre-projection sample and the projection belongs to the environment).

Squashing (:func:`squash_attributes`): the builder needs every normalised attribute in ``[-1, 1]``. The applied
attributes are a deterministic map of the (projected) sample, so they also belong to the environment and PPO's
log-probability stays exact: scalars and the vertical offset by ``tanh``; the horizontal offset ``h`` by
``h tanh(|h|) / |h|`` into the open unit disc; an offset shorter than :data:`MIN_OFFSET` (normalised; the builder
rejects limbs under 1 mm) is stretched to that length along its direction (straight down if it is zero). All maps
commute with every ``M(g)`` (elementwise on invariant
columns; radial on the vector), so a symmetric sample stays symmetric, and horizontal offsets in the unit disc stay
within the builder's per-axis box under every group element.

Examples
--------
>>> import torch, symdesign as sd
>>> agent = Agent(node_dim=NODE_INPUT_DIM, global_dim=16, point_dim=3, max_nodes=4)
>>> states = design_states([sd.DesignGraph(2, 3, 3)], EpisodeStage.SKELETON, torch.zeros(3), max_nodes=4, global_dim=16)
>>> agent.value(states).shape
torch.Size([1])
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from enum import IntEnum

import numpy as np
import torch
from torch import nn
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.adapters.transform2act import AttributeLayout, DesignDistributions, SymmetricDesignPolicy

from .observations import DEPTH, IS_TORSO, NODE_DIM, OFFSET, SCALARS

__all__ = ["LAYOUT", "MIN_OFFSET", "NODE_INPUT_DIM", "Agent", "EpisodeStage", "GraphConv", "JointMLP", "PolicyInput",
           "Tower",
           "adjacency", "control_states", "design_states", "real_rows", "slot_directions", "squash_attributes"]


class EpisodeStage(IntEnum):
    """The three stages of an episode (the stage one-hot's index; the value of :attr:`PolicyInput.stage`). Not to be
    confused with the adapter's ``symdesign.adapters.transform2act`` stage records (designs, points, node map).

    >>> [s.name for s in EpisodeStage]
    ['SKELETON', 'ATTRIBUTE', 'CONTROL']
    """

    SKELETON = 0
    ATTRIBUTE = 1
    CONTROL = 2


#: The attribute columns: scalars ``(gear, radius, ext_start)``, then the offset vector ``(x, y, z)``.
LAYOUT = AttributeLayout(scalars=(0, 1, 2), vector=(3, 4, 5))
#: The shortest applied offset (normalised units: 5 mm with the default offset bound of 0.5 m).
MIN_OFFSET = 0.01
#: Per-node observation columns fed to the towers: the task's 17 plus the slot direction (cos, sin).
NODE_INPUT_DIM = NODE_DIM + 2


@dataclass
class PolicyInput:
    """A batch of graphs in the dense layout, the input of every tower (see the module docstring); every field has
    the batch on axis 0.

    Attributes
    ----------
    nodes : Tensor ``(B, P, NODE_INPUT_DIM)``
    global_features : Tensor ``(B, global_dim)``
        The ``"global"`` observation (zero in the design stages).
    mask : Tensor bool ``(B, P)``
        Real rows (the torso and the design's limbs).
    edges : Tensor int64 ``(B, 2, P - 1)``
        Parent and child rows of every limb, ``-1`` padding.
    stage : Tensor int64 ``(B,)``
        A :class:`EpisodeStage` per graph.
    point : Tensor ``(B, point_dim)``

    Examples
    --------
    >>> s = design_states([sd.DesignGraph(2, 3, 3)] * 3, EpisodeStage.ATTRIBUTE, torch.zeros(1), max_nodes=2,
    ...                   global_dim=4)
    >>> len(s), len(PolicyInput.cat([s, s[:1]])), s.limb_rows().sum().item()
    (3, 4, 6)
    """

    nodes: torch.Tensor
    global_features: torch.Tensor
    mask: torch.Tensor
    edges: torch.Tensor
    stage: torch.Tensor
    point: torch.Tensor

    def __len__(self) -> int:
        return self.nodes.shape[0]

    def __getitem__(self, index: torch.Tensor | slice) -> PolicyInput:
        return PolicyInput(self.nodes[index], self.global_features[index], self.mask[index], self.edges[index],
                           self.stage[index], self.point[index])

    @staticmethod
    def cat(parts: Sequence[PolicyInput]) -> PolicyInput:
        """Concatenate batches along axis 0."""
        return PolicyInput(*(torch.cat([getattr(p, f.name) for p in parts]) for f in dataclasses.fields(PolicyInput)))

    def limb_rows(self) -> torch.Tensor:
        """Bool ``(B, P)``: the design's nodes (real rows but the torso), in :class:`~symdesign.DesignBatch` order
        when flattened."""
        rows = self.mask.clone()
        rows[:, 0] = False
        return rows


def slot_directions(design: sd.DesignGraph) -> np.ndarray:
    """``(len(design) + 1, 2)``: each node's root-slot direction ``(cos, sin)`` (the torso row zero).

    >>> import symdesign as sd
    >>> slot_directions(sd.DesignGraph(2)).round(6).tolist()
    [[0.0, 0.0], [1.0, 0.0], [-1.0, 0.0]]
    """
    angles = 2 * np.pi * np.array([a[0] for a in design.nodes]) / design.n
    out = np.zeros((len(design) + 1, 2))
    out[1:, 0], out[1:, 1] = np.cos(angles), np.sin(angles)
    return out


def design_states(designs: Sequence[sd.DesignGraph], stage: EpisodeStage, point: torch.Tensor, max_nodes: int,
                  global_dim: int) -> PolicyInput:
    """The design-stage inputs of ``designs``: static node columns only, the global observation zero.

    >>> import torch, symdesign as sd
    >>> s = design_states([sd.DesignGraph(2, 3, 3)], EpisodeStage.ATTRIBUTE, torch.zeros(1), max_nodes=3, global_dim=5)
    >>> s.nodes.shape, s.mask.tolist(), s.edges.tolist()
    (torch.Size([1, 4, 19]), [[True, True, True, False]], [[[0, 0, -1], [1, 2, -1]]])
    """
    B, P = len(designs), max_nodes + 1
    nodes = np.zeros((B, P, NODE_INPUT_DIM), dtype=np.float32)
    mask = np.zeros((B, P), dtype=bool)
    edges = np.full((B, 2, max_nodes), -1, dtype=np.int64)
    # every design's rows at once, as sard.observations.static_node_features, slot_directions and edge_index
    # build them one design at a time (the same values, bit for bit: tested)
    sizes = np.array([len(D) for D in designs], dtype=np.int64)
    if B and sizes.max() > max_nodes:
        b = int(np.argmax(sizes > max_nodes))
        raise ValueError(f"designs[{b}] has {sizes[b]} nodes, more than max_nodes = {max_nodes}")
    design = np.repeat(np.arange(B), sizes)
    row = np.arange(int(sizes.sum())) - np.repeat(np.cumsum(sizes) - sizes, sizes) + 1  # each node's row, torso 0
    mask[:, 0] = True
    nodes[:, 0, IS_TORSO] = 1.0
    if len(row):
        dims = {(D.scalar_dim, D.vector_dim) for D in designs}
        if len(dims) > 1:
            raise ValueError(f"designs must share their attribute dimensions (scalar_dim, vector_dim), got {dims}")
        width = OFFSET.start + designs[0].vector_dim
        mask[design, row] = True
        nodes[design, row, DEPTH] = np.concatenate([D.depths() for D in designs])
        nodes[design, row, SCALARS] = np.concatenate([D.scalars for D in designs])
        nodes[design, row, OFFSET.start:width] = np.concatenate([D.vectors for D in designs])
        slot = np.array([a[0] for D in designs for a in D.nodes])
        angles = 2 * np.pi * slot / np.repeat([D.n for D in designs], sizes)
        nodes[design, row, NODE_DIM], nodes[design, row, NODE_DIM + 1] = np.cos(angles), np.sin(angles)
        edges[design, 0, row - 1] = np.concatenate([D.parent_indices() for D in designs]) + 1
        edges[design, 1, row - 1] = row
    return PolicyInput(torch.from_numpy(nodes), torch.zeros(B, global_dim), torch.from_numpy(mask),
                       torch.from_numpy(edges), torch.full((B,), stage, dtype=torch.int64), point.expand(B, -1).clone())


def control_states(obs: dict[str, np.ndarray], slots: np.ndarray, point: torch.Tensor) -> PolicyInput:
    """The control-stage inputs of a batch of observations in the vectorised env's layout (:mod:`sard.vec_env`,
    or :func:`sard.observations.pad_observation` for one env): the ``"nodes"`` columns and each row's slot direction
    ``slots`` ``(B, P, 2)``, the ``"global"`` observation, ``"node_mask"`` and ``"edge_index"``.

    >>> import symdesign as sd
    >>> from sard.observations import pad_observation
    >>> o = pad_observation({"nodes": np.zeros((3, NODE_DIM), np.float32), "global": np.zeros(16, np.float32),
    ...                      "edge_index": np.array([[0, 0], [1, 2]])}, max_nodes=3)
    >>> slots = np.zeros((1, 4, 2)); slots[0, :3] = slot_directions(sd.DesignGraph(2))
    >>> s = control_states(o, slots, torch.zeros(5)); s.nodes.shape, s.stage.tolist(), s.mask.tolist()
    (torch.Size([1, 4, 19]), [2], [[True, True, True, False]])
    """
    nodes = np.concatenate([obs["nodes"], slots], axis=2).astype(np.float32, copy=False)
    B = nodes.shape[0]
    return PolicyInput(torch.from_numpy(nodes), torch.from_numpy(obs["global"]),
                       torch.from_numpy(obs["node_mask"].astype(bool)), torch.from_numpy(obs["edge_index"]),
                       torch.full((B,), EpisodeStage.CONTROL, dtype=torch.int64), point.expand(B, -1).clone())


def squash_attributes(applied: torch.Tensor) -> torch.Tensor:
    """Map (projected) attribute samples ``(..., 6)`` into the builder's range, equivariantly (module docstring).

    >>> out = squash_attributes(torch.tensor([[10.0, 0.0, -10.0, 3.0, 4.0, 0.5]]))
    >>> bool(out.abs().max() <= 1), round(float(out[0, 3:5].norm()), 4)
    (True, 1.0)
    >>> squash_attributes(torch.zeros(1, 6))[0, 3:].tolist()
    [0.0, 0.0, -0.01]
    """
    scalars = torch.tanh(applied[..., :3])
    h = applied[..., 3:5]
    r = h.norm(dim=-1, keepdim=True)
    gain = torch.where(r > 1e-12, torch.tanh(r) / r.clamp_min(1e-12), torch.ones_like(r))
    v = torch.cat([h * gain, torch.tanh(applied[..., 5:6])], dim=-1)
    length = v.norm(dim=-1, keepdim=True)
    down = torch.zeros_like(v)
    down[..., 2] = -MIN_OFFSET
    v = torch.where(length >= MIN_OFFSET, v, torch.where(length > 0, v * MIN_OFFSET / length.clamp_min(1e-30), down))
    return torch.cat([scalars, v], dim=-1)


class JointMLP(nn.Module):
    """A joint-specialised MLP: one tanh MLP per node index ``0 .. P - 1``, applied to ``(B, P, in)`` as batched
    matmuls over the index groups.

    >>> JointMLP(5, (8, 8), num_index=3)(torch.zeros(2, 3, 5)).shape
    torch.Size([2, 3, 8])
    """

    def __init__(self, in_dim: int, sizes: Sequence[int], num_index: int) -> None:
        super().__init__()
        self.weights = nn.ParameterList()
        self.biases = nn.ParameterList()
        for width in sizes:
            bound = 1.0 / math.sqrt(in_dim)
            self.weights.append(nn.Parameter(torch.empty(num_index, in_dim, width).uniform_(-bound, bound)))
            self.biases.append(nn.Parameter(torch.empty(num_index, 1, width).uniform_(-bound, bound)))
            in_dim = width
        self.out_dim = in_dim

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = x.transpose(0, 1)  # (P, B, in): one group per node index
        for w, b in zip(self.weights, self.biases):
            h = torch.tanh(torch.baddbmm(b, h, w))
        return h.transpose(0, 1)


class _Linear(nn.Module):
    """``torch_geometric.nn.Linear`` of a known input size: ``F.linear``, initialised when made (:meth:`reset`)."""

    def __init__(self, in_dim: int, out_dim: int, bias: bool) -> None:
        super().__init__()
        self.weight = nn.Parameter(torch.empty(out_dim, in_dim))
        self.bias = nn.Parameter(torch.empty(out_dim)) if bias else None
        self.reset()

    @torch.no_grad()
    def reset(self) -> None:
        """torch_geometric's defaults: kaiming-uniform weight (``a = sqrt(5)``), bias uniform in
        ``+-1 / sqrt(fan_in)``."""
        fan, a = self.weight.shape[1], math.sqrt(5)
        bound = math.sqrt(6 / ((1 + a**2) * fan))
        self.weight.uniform_(-bound, bound)
        if self.bias is not None:
            bound = 1.0 / math.sqrt(fan)
            self.bias.uniform_(-bound, bound)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return nn.functional.linear(x, self.weight, self.bias)


class GraphConv(nn.Module):
    """The graph convolution of Morris et al. (2019) with sum aggregation, as ``torch_geometric.nn.GraphConv``
    computes it: ``out_i = W_rel (sum of h_j over the neighbours j of i) + b + W_root h_i``.

    The same parameters (``lin_rel`` with a bias, ``lin_root`` without, so checkpoints of either load into the
    other), the same initialisation draw for draw (torch_geometric's Linear initialises at construction and
    GraphConv once more, each weight uniform in ``+-sqrt(6 / ((1 + a^2) fan_in))`` with ``a = sqrt(5)``, each bias
    in ``+-1 / sqrt(fan_in)``) and the same operations in the same order, so a seeded agent and its outputs and
    gradients are bit for bit torch_geometric's (tested), without its import (about 2.4 s per process: every worker,
    every run).

    >>> conv = GraphConv(2, 3)
    >>> adj = torch.tensor([[0.0, 1.0], [1.0, 0.0]]).to_sparse_csr()
    >>> conv(torch.ones(2, 2), adj).shape
    torch.Size([2, 3])
    """

    def __init__(self, in_dim: int, out_dim: int) -> None:
        super().__init__()
        self.lin_rel = _Linear(in_dim, out_dim, bias=True)
        self.lin_root = _Linear(in_dim, out_dim, bias=False)
        self.lin_rel.reset(), self.lin_root.reset()  # torch_geometric's GraphConv draws both once more

    def forward(self, h: torch.Tensor, adj: torch.Tensor) -> torch.Tensor:
        """``h`` ``(N, in)``; ``adj`` the symmetric ``(N, N)`` sparse adjacency (:func:`adjacency`) or a ``(2, E)``
        edge index (messages from ``adj[0]`` to ``adj[1]``)."""
        if adj.is_sparse_csr or adj.is_sparse:
            out = torch.sparse.mm(adj, h)
        else:
            out = h.new_zeros(h.shape).index_add_(0, adj[1], h[adj[0]])
        return self.lin_rel(out) + self.lin_root(h)


class Tower(nn.Module):
    """Linear embedding, GraphConv layers (tanh) and a :class:`JointMLP`; ``(B, P, in)`` to ``(B, P, out)``.

    >>> t = Tower(4, (8, 8), (16,), num_index=3)
    >>> x = torch.zeros(1, 3, 4); e = torch.tensor([[0, 0, 1, 2], [1, 2, 0, 0]])   # or a sparse adjacency
    >>> t(x, e).shape
    torch.Size([1, 3, 16])
    """

    def __init__(self, in_dim: int, gnn: Sequence[int], jsmlp: Sequence[int], num_index: int) -> None:
        super().__init__()
        self.embed = nn.Linear(in_dim, gnn[0])
        self.convs = nn.ModuleList(GraphConv(a, b) for a, b in zip(gnn, gnn))
        self.mlp = JointMLP(gnn[-1], jsmlp, num_index)
        self.out_dim = self.mlp.out_dim

    def forward(self, x: torch.Tensor, adj: torch.Tensor, rows: torch.Tensor | None = None) -> torch.Tensor:
        """``x`` ``(B, P, in)``; ``rows``: the flattened batch's real rows (:func:`real_rows`), the only ones the
        embedding and the GraphConv layers compute (``None``: all ``B * P``); ``adj``: the adjacency of those rows
        (:func:`adjacency`, or a ``(2, E)`` edge index). Padding rows enter the joint-specialised MLP as zeros: their
        outputs mean nothing, and a real row's output is the same as with every row computed."""
        B, P, _ = x.shape
        flat = x.reshape(B * P, -1)
        h = torch.tanh(self.embed(flat if rows is None else flat[rows]))
        for conv in self.convs:
            h = torch.tanh(conv(h, adj))
        if rows is not None:
            h = h.new_zeros(B * P, h.shape[1]).index_copy(0, rows, h)
        return self.mlp(h.reshape(B, P, -1))


def real_rows(states: PolicyInput) -> torch.Tensor:
    """The flat indices (into the ``B * P`` rows of the dense layout) of the real rows, in order.

    >>> import symdesign as sd
    >>> s = design_states([sd.DesignGraph(1, 3, 3), sd.DesignGraph(2, 3, 3)], EpisodeStage.SKELETON, torch.zeros(1),
    ...                   max_nodes=2, global_dim=1)
    >>> real_rows(s).tolist()
    [0, 1, 3, 4, 5]
    """
    return torch.nonzero(states.mask.reshape(-1)).squeeze(1)


def adjacency(states: PolicyInput) -> torch.Tensor:
    """The adjacency of the batch's real rows (:func:`real_rows`, numbered in that order; parent-child edges both
    ways) as a sparse CSR matrix, the form in which GraphConv aggregates fastest (about 1.6x faster than an
    edge-index list, forward and backward). Padding rows are left out: about a third of the rows of a typical batch,
    which the towers then do not compute.

    >>> import symdesign as sd
    >>> s = design_states([sd.DesignGraph(1, 3, 3)], EpisodeStage.SKELETON, torch.zeros(1), max_nodes=2, global_dim=1)
    >>> adjacency(s).to_dense().tolist()
    [[0.0, 1.0], [1.0, 0.0]]
    """
    B, P = states.mask.shape
    flat = states.mask.reshape(-1)
    N = int(flat.sum())
    number = torch.cumsum(flat, 0) - 1  # a real row's index among the real rows
    e = states.edges
    valid = e[:, 0] >= 0
    offset = (torch.arange(B) * P).unsqueeze(1)
    src, dst = number[(e[:, 0] + offset)[valid]], number[(e[:, 1] + offset)[valid]]
    row, col = torch.cat([src, dst]), torch.cat([dst, src])
    order = torch.argsort(row * N + col)
    crow = torch.zeros(N + 1, dtype=torch.int64)
    crow[1:] = torch.cumsum(torch.bincount(row, minlength=N), 0)
    with warnings.catch_warnings():  # "sparse CSR support is in beta"
        warnings.simplefilter("ignore")
        return torch.sparse_csr_tensor(crow, col[order], torch.ones(len(row)), size=(N, N), check_invariants=False)


class _DesignHeads:
    """The design towers and heads as a plain per-node policy for the adapter (a callable, not a submodule, so the
    agent's module tree has no cycle)."""

    def __init__(self, agent: Agent) -> None:
        self.agent = agent

    def __call__(self, states: PolicyInput, skeleton_mask: torch.Tensor | None = None,
                 ) -> dict[str, Categorical | Normal]:
        a = self.agent
        rows = states.limb_rows()
        stage = int(states.stage[0])
        if stage == EpisodeStage.SKELETON:
            h = a.features(a.skeleton_tower, states)[rows]
            logits = a.skeleton_head(h)
            if skeleton_mask is not None:
                logits = logits.masked_fill(~skeleton_mask, -1e9)
            return {"skeleton": Categorical(logits=logits)}
        h = a.features(a.attribute_tower, states)[rows]
        return {"attributes": Normal(a.attribute_head(h), a.attribute_log_std.exp().expand(h.shape[0], -1))}


class Agent(nn.Module):
    """The four towers (skeleton, attribute, control, value) and their heads.

    Parameters
    ----------
    node_dim, global_dim, point_dim : int
        Input widths: :data:`NODE_INPUT_DIM`, the task's global observation, :func:`symdesign.point_features`.
    max_nodes : int
        The largest design (``P = max_nodes + 1`` node indices for the joint-specialised MLPs).
    gnn, jsmlp : sequence of int
        Tower widths (Table 5: ``(64, 64, 64)`` and ``(128, 128)``).
    control_log_std, attribute_log_std : float
        Initial log standard deviations.
    """

    def __init__(self, node_dim: int, global_dim: int, point_dim: int, max_nodes: int,
                 gnn: Sequence[int] = (64, 64, 64), jsmlp: Sequence[int] = (128, 128), control_log_std: float = -0.5,
                 attribute_log_std: float = -0.5) -> None:
        super().__init__()
        self.max_nodes, self.global_dim = max_nodes, global_dim
        in_dim = node_dim + global_dim + 3 + point_dim
        P = max_nodes + 1

        def tower() -> Tower:
            return Tower(in_dim, gnn, jsmlp, P)

        self.skeleton_tower, self.attribute_tower, self.control_tower, self.value_tower = (tower() for _ in range(4))
        out = self.value_tower.out_dim
        self.skeleton_head = nn.Linear(out, 3)
        self.attribute_head = nn.Linear(out, LAYOUT.width)
        self.attribute_log_std = nn.Parameter(torch.full((LAYOUT.width,), float(attribute_log_std)))
        self.control_head = nn.Linear(out, 1)
        self.control_log_std = nn.Parameter(torch.tensor(float(control_log_std)))
        self.value_head = nn.Linear(out, 1)
        self.design = SymmetricDesignPolicy(_DesignHeads(self), LAYOUT, vector_mode="raw")

    def policy_parameters(self) -> list[nn.Parameter]:
        """Every parameter but the value network's."""
        value = {id(p) for m in (self.value_tower, self.value_head) for p in m.parameters()}
        return [p for p in self.parameters() if id(p) not in value]

    def value_parameters(self) -> list[nn.Parameter]:
        """The value network's parameters."""
        return [*self.value_tower.parameters(), *self.value_head.parameters()]

    def inputs(self, states: PolicyInput) -> torch.Tensor:
        """The tower input ``(B, P, in)``: node columns, then global, stage one-hot and point, broadcast."""
        B, P, _ = states.nodes.shape
        g = states.global_features
        per_graph = torch.cat([g, nn.functional.one_hot(states.stage, 3).to(g.dtype), states.point], dim=1)
        return torch.cat([states.nodes, per_graph.unsqueeze(1).expand(B, P, -1)], dim=2)

    #: (edges, mask, adjacency, rows) of the last :meth:`graph` call; a class default, so that an agent pickled
    #: before it existed (a worker's, a Ray actor's) unpickles with none
    _graph_cache: tuple[torch.Tensor, ...] | None = None

    def __getstate__(self) -> dict:
        """Pickled and deep-copied without the cached graph (its sparse tensor does neither)."""
        state = self.__dict__.copy()
        state.pop("_graph_cache", None)
        return state

    def graph(self, states: PolicyInput) -> tuple[torch.Tensor, torch.Tensor]:
        """The adjacency and the real rows of ``states`` (:func:`adjacency`, :func:`real_rows`), reused while a call
        gives the same edges and mask as the last one: a sampler's ticks between two design swaps, the towers of
        one minibatch. Both are functions of those two tensors only, so a reused graph is the one a new call would
        build (about 0.3 ms a tick; comparing the tensors costs under 10 µs).

        >>> import symdesign as sd
        >>> agent = Agent(NODE_INPUT_DIM, 1, 1, max_nodes=2)
        >>> s = design_states([sd.DesignGraph(2, 3, 3)], EpisodeStage.SKELETON, torch.zeros(1), 2, 1)
        >>> adj, rows = agent.graph(s); agent.graph(s)[0] is adj, rows.tolist()
        (True, [0, 1, 2])
        """
        cached = self._graph_cache
        if (cached is not None and cached[0].shape == states.edges.shape and cached[1].shape == states.mask.shape
                and torch.equal(cached[0], states.edges) and torch.equal(cached[1], states.mask)):
            return cached[2], cached[3]
        adj, rows = adjacency(states), real_rows(states)
        self._graph_cache = (states.edges.clone(), states.mask.clone(), adj, rows)  # clones: the caller may edit
        return adj, rows

    def features(self, tower: Tower, states: PolicyInput) -> torch.Tensor:
        """``tower``'s output ``(B, P, out)`` for ``states``: computed on the real rows only (:meth:`Tower.forward`),
        so that a padding row's output means nothing; every head reads real rows only."""
        return tower(self.inputs(states), *self.graph(states))

    def value(self, states: PolicyInput) -> torch.Tensor:
        """``(B,)``: the mean over each graph's real rows of the per-node value."""
        h = self.value_head(self.features(self.value_tower, states)).squeeze(-1)
        m = states.mask.to(h.dtype)
        return (h * m).sum(1) / m.sum(1)

    def control(self, states: PolicyInput) -> Normal:
        """The control distribution, ``(B, max_nodes)`` (padding columns are to be masked by the caller)."""
        h = self.features(self.control_tower, states)[:, 1:]
        mean = self.control_head(h).squeeze(-1)
        return Normal(mean, self.control_log_std.exp().expand_as(mean))

    def design_distributions(self, states: PolicyInput, designs: Sequence[sd.DesignGraph] | sd.DesignBatch,
                             point: sd.Point | None, skeleton_mask: torch.Tensor | None = None, check: bool = True,
                             ) -> DesignDistributions:
        """The symmetric design distributions of a batch of one design stage (``states.stage`` all equal).

        ``designs`` is a list (then ``point`` is required) or a ready :class:`~symdesign.DesignBatch`. ``check``
        (a list only): require every design to be symmetric at ``point``
        (:func:`symdesign.adapters.transform2act.check_symmetric`); the sampler turns it off for the designs it
        makes itself, each symmetric by construction
        (:func:`~symdesign.adapters.transform2act.apply_symmetric_skeletons` raises otherwise).
        """
        if isinstance(designs, sd.DesignBatch):
            return self.design(states, skeleton_mask, designs=designs)
        return self.design(states, skeleton_mask, designs=designs, points=point, check=check)
