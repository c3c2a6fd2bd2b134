"""Design graphs: a torso, ``n`` root slots and trees of any depth and branching below them (``docs/concepts.md``,
"Design graphs and node order"). The skeleton actions that grow and prune them are in :mod:`symdesign.skeleton`.

A node's address is ``(j, c1, ..., cm)``: root slot ``j``, then the child index at each level. The library's one
node order (used by every per-node array) is breadth-first: by depth, then by address; so the root slots come
first, in slot order. :meth:`DesignGraph.permutation_from` gives the permutation to any other order.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .groups import check_n
from .validation import check_int, check_real_array

__all__ = [
    "MAX_ATTRIBUTE_DIM",
    "MAX_DEPTH",
    "Address",
    "DesignGraph",
    "DesignNode",
]

Address = tuple[int, ...]

#: The deepest node a design may hold (root slots have depth 1): checked on load (:meth:`DesignGraph.from_dict`,
#: :meth:`DesignGraph.from_json`) and on growth (:meth:`DesignGraph.add_child`, :meth:`DesignGraph.set_subtree`,
#: :func:`~symdesign.skeleton.apply_skeleton_actions`); every walk over a tree iterates, so any design within it works
#: everywhere.
MAX_DEPTH = 1024

#: The widest ``scalar_dim`` a design may have.
MAX_ATTRIBUTE_DIM = 4096

_KEYS = ("n", "scalar_dim", "vector_dim", "nodes")
_NODE_KEYS = ("address", "scalars", "vectors")


def _frozen(arr: np.ndarray) -> np.ndarray:
    """``arr`` made read-only: a node's attribute arrays are replaced, never written in place, so copies of a design
    share them (and the stacked caches of :attr:`DesignGraph.scalars` and ``vectors`` hold them)."""
    arr.setflags(write=False)
    return arr


class _Node:
    __slots__ = ("scalars", "vectors", "children")

    def __init__(self, scalars: np.ndarray, vectors: np.ndarray) -> None:
        self.scalars = scalars  # read-only (_frozen), shared by copies
        self.vectors = vectors
        self.children: list[_Node] = []

    def copy(self) -> _Node:
        out = _Node(self.scalars, self.vectors)
        stack = [(self, out)]
        while stack:
            src, dst = stack.pop()
            dst.children = [_Node(c.scalars, c.vectors) for c in src.children]
            stack.extend(zip(src.children, dst.children))
        return out


def _height(children: Sequence[Any]) -> int:
    """The number of levels below a node with these children (0 for a leaf), iteratively."""
    height, level = 0, list(children)
    while level:
        height += 1
        level = [c for node in level for c in node.children]
    return height


def _rebuild(root: Any, make: Any) -> Any:
    """``make(node, children)`` applied bottom-up over a tree of objects with ``.children``, without recursion."""
    order, stack = [], [root]
    while stack:
        node = stack.pop()
        order.append(node)
        stack.extend(node.children)
    built: dict[int, Any] = {}
    for node in reversed(order):
        built[id(node)] = make(node, [built.pop(id(c)) for c in node.children])
    return built[id(root)]


@dataclass(frozen=True, eq=False)
class DesignNode:
    """A detached subtree: one node's attributes and its children, for building designs
    (:meth:`DesignGraph.subtree`, :meth:`DesignGraph.set_subtree`).

    Parameters
    ----------
    scalars, vectors : array_like
        The node's attributes (stored as float64 arrays).
    children : sequence of DesignNode
        Its children, in child-index order.

    Examples
    --------
    >>> leaf = DesignNode([], [1.0, 0.0])
    >>> tree = DesignNode([], [0.0, 1.0], (leaf,))
    >>> tree.moved(np.array([[0.0, -1.0], [1.0, 0.0]])).children[0].vectors
    array([0., 1.])
    >>> tree.size
    2
    """

    scalars: np.ndarray
    vectors: np.ndarray
    children: tuple[DesignNode, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "scalars", check_real_array(self.scalars, "scalars"))
        object.__setattr__(self, "vectors", check_real_array(self.vectors, "vectors"))
        object.__setattr__(self, "children", tuple(self.children))
        for i, c in enumerate(self.children):
            if not isinstance(c, DesignNode):
                raise TypeError(f"children[{i}] must be a DesignNode, got {type(c).__name__}")

    def moved(self, M: np.ndarray) -> DesignNode:
        """The subtree with every vector attribute ``v`` replaced by ``M v`` (scalars unchanged).

        Examples
        --------
        >>> DesignNode([2.0], [1.0, 2.0]).moved(np.diag([1.0, -1.0])).vectors
        array([ 1., -2.])
        """
        return _rebuild(self, lambda node, kids: DesignNode(node.scalars.copy(), M @ node.vectors, tuple(kids)))

    @property
    def size(self) -> int:
        """The number of nodes in the subtree, this one included.

        Examples
        --------
        >>> DesignNode([], [0.0, 0.0]).size
        1
        """
        size, level = 0, [self]
        while level:
            size += len(level)
            level = [c for node in level for c in node.children]
        return size


def _check_address(address: object, name: str = "address") -> Address:
    if not isinstance(address, (tuple, list)):
        raise TypeError(f"{name} must be a tuple of ints such as (0, 1), got {type(address).__name__}")
    out = []
    for a in address:
        if isinstance(a, bool) or not isinstance(a, (int, np.integer)) or a < 0:
            raise ValueError(f"{name} must hold non-negative ints, got {tuple(address)!r}")
        out.append(int(a))
    return tuple(out)


def _check_vector_dim(vector_dim: object, name: str) -> int:
    value = check_int(vector_dim, name)
    if value not in (2, 3):
        raise ValueError(f"{name} must be 2 or 3, got {value}")
    return value


def _as_attr(values: object, width: int, name: str) -> np.ndarray:
    arr = check_real_array(values, name)
    if arr.shape != (width,):
        raise ValueError(f"{name} must have shape ({width},), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr}")
    return _frozen(arr)  # check_real_array's own float64 copy


class DesignGraph:
    """A robot design: torso, ``n`` root slots, trees below them, and per-node attributes.

    Parameters
    ----------
    n : int
        Number of root slots (the ``n`` of ``Dih_n``); all ``n`` slots start present.
    scalar_dim : int
        Number of scalar attributes per node (gear, radius, ...), invariant under the group.
    vector_dim : int
        Width of the vector attribute per node (limb offset): 2 or 3. Attributes start at zero.

    Attributes
    ----------
    group : FiniteGroup or None
        The design's group (its slot layout) when known, else None; ``stabilizer`` and ``is_symmetric`` act with it
        (``from_t2a`` sets it, copies keep it).

    Examples
    --------
    >>> D = DesignGraph(4, scalar_dim=1)
    >>> D.add_child((0,))
    (0, 0)
    >>> D.add_child((0,))
    (0, 1)
    >>> D.nodes
    ((0,), (1,), (2,), (3,), (0, 0), (0, 1))
    >>> D.remove((0, 0)); D.nodes[-1]
    (0, 0)
    """

    def __init__(self, n: int, scalar_dim: int = 0, vector_dim: int = 3) -> None:
        self.n = check_n(n)
        self.scalar_dim = check_int(scalar_dim, "scalar_dim", low=0, high=MAX_ATTRIBUTE_DIM)
        self.vector_dim = _check_vector_dim(vector_dim, "vector_dim")
        self._zeros = (_frozen(np.zeros(self.scalar_dim)), _frozen(np.zeros(self.vector_dim)))  # of new nodes
        self._slots: list[_Node | None] = [self._new_node() for _ in range(self.n)]
        self._order: tuple[tuple[Address, _Node], ...] | None = None
        self._nodes: tuple[Address, ...] | None = None
        self._indices: dict[Address, int] | None = None
        self._stacked: dict[str, np.ndarray] = {}  # "scalars" / "vectors" of every node, read-only
        self.group: Any = None

    # ----------------------------------------------------------------- structure
    def _new_node(self) -> _Node:
        return _Node(*self._zeros)

    def _touch(self) -> None:
        """Forget every cache of the structure and the attributes (after any change of the skeleton)."""
        self._order = self._nodes = self._indices = None
        self._stacked = {}

    def _walk(self) -> tuple[tuple[Address, _Node], ...]:
        if self._order is None:
            level: list[tuple[Address, _Node]] = [((j,), s) for j, s in enumerate(self._slots) if s is not None]
            out: list[tuple[Address, _Node]] = []
            while level:
                out.extend(level)
                level = [(a + (c,), ch) for a, node in level for c, ch in enumerate(node.children)]
            self._order = tuple(out)
        return self._order

    @property
    def nodes(self) -> tuple[Address, ...]:
        """The node addresses in the library's order (breadth-first, by address), torso excluded.

        Examples
        --------
        >>> DesignGraph(3).nodes
        ((0,), (1,), (2,))
        """
        if self._nodes is None:
            self._nodes = tuple(a for a, _ in self._walk())
        return self._nodes

    def __len__(self) -> int:
        return len(self._walk())

    def __contains__(self, address: object) -> bool:
        try:
            self._find(_check_address(address))
        except (KeyError, ValueError, TypeError):
            return False
        return True

    def _find(self, address: Address) -> _Node:
        if not address:
            raise KeyError("the torso () has no attributes and is not a node of D.nodes")
        if address[0] >= self.n or self._slots[address[0]] is None:
            raise KeyError(f"address {address} is not in the design")
        node = self._slots[address[0]]
        for c in address[1:]:
            if c >= len(node.children):  # type: ignore[union-attr]
                raise KeyError(f"address {address} is not in the design")
            node = node.children[c]  # type: ignore[union-attr]
        return node  # type: ignore[return-value]

    def _get(self, address: object, name: str = "address") -> _Node:
        addr = _check_address(address, name)
        try:
            return self._find(addr)
        except KeyError as err:
            raise ValueError(f"{name} {addr} is not a node of this design") from err

    def index(self, address: Address) -> int:
        """The position of ``address`` in :attr:`nodes`.

        Examples
        --------
        >>> D = DesignGraph(2); D.add_child((1,)); D.index((1, 0))
        (1, 0)
        2
        """
        addr = _check_address(address)
        try:
            return self._index_map()[addr]
        except KeyError as err:
            raise ValueError(f"address {addr} is not a node of this design") from err

    def _index_map(self) -> dict[Address, int]:
        if self._indices is None:
            self._indices = {a: i for i, a in enumerate(self.nodes)}
        return self._indices

    def children(self, address: Address) -> tuple[Address, ...]:
        """The child addresses of a node (``()`` is the torso, whose children are the present root slots).

        Examples
        --------
        >>> D = DesignGraph(2); D.children(())
        ((0,), (1,))
        """
        addr = _check_address(address)
        if not addr:
            return tuple((j,) for j, s in enumerate(self._slots) if s is not None)
        return tuple(addr + (c,) for c in range(len(self._get(addr).children)))

    def parent_indices(self) -> np.ndarray:
        """For each node in :attr:`nodes`, the index of its parent, or -1 for a root slot (its parent is the torso).

        Examples
        --------
        >>> D = DesignGraph(2); D.add_child((1,)); D.parent_indices()
        (1, 0)
        array([-1, -1,  1])
        """
        idx = self._index_map()
        return np.array([idx[a[:-1]] if len(a) > 1 else -1 for a in self.nodes], dtype=np.intp)

    def depths(self) -> np.ndarray:
        """The depth of each node: 1 for root slots.

        Examples
        --------
        >>> D = DesignGraph(1); D.add_child((0,)); D.depths()
        (0, 0)
        array([1, 2])
        """
        return np.array([len(a) for a in self.nodes], dtype=np.intp)

    def add_child(self, address: Address) -> Address:
        """Append a child (zero attributes) to the node at ``address`` and return the child's address.

        Examples
        --------
        >>> D = DesignGraph(2); D.add_child((1,))
        (1, 0)
        """
        addr = _check_address(address)
        if not addr:
            raise ValueError("address () is the torso: its children are the n fixed root slots; use add_slot(j)")
        node = self._get(addr)
        if len(addr) >= MAX_DEPTH:
            raise ValueError(f"address {addr} is at depth {len(addr)} = MAX_DEPTH: a child would exceed it")
        node.children.append(self._new_node())
        self._touch()
        return addr + (len(node.children) - 1,)

    def add_slot(self, j: int) -> Address:
        """Put back root slot ``j`` after it was removed.

        Examples
        --------
        >>> D = DesignGraph(2); D.remove((1,)); D.add_slot(1)
        (1,)
        """
        if isinstance(j, bool) or not isinstance(j, (int, np.integer)) or not 0 <= j < self.n:
            raise ValueError(f"j must be a slot index in [0, {self.n}), got {j!r}")
        if self._slots[j] is not None:
            raise ValueError(f"root slot j = {j} is already present")
        self._slots[j] = self._new_node()
        self._touch()
        return (int(j),)

    def remove(self, address: Address) -> None:
        """Remove the node at ``address`` with its whole subtree; later siblings' child indices are compacted.

        Root slots keep their index (a slot is a fixed position on the torso), so removing ``(j,)`` leaves
        slot ``j`` empty.

        Examples
        --------
        >>> D = DesignGraph(1); D.add_child((0,)); D.add_child((0,)); D.remove((0, 0)); D.nodes
        (0, 0)
        (0, 1)
        ((0,), (0, 0))
        """
        addr = _check_address(address)
        node = self._get(addr)
        if len(addr) == 1:
            self._slots[addr[0]] = None
        else:
            parent = self._find(addr[:-1])
            parent.children = [c for c in parent.children if c is not node]
        self._touch()

    # ---------------------------------------------------------------- attributes
    def _stack(self, field: str) -> np.ndarray:
        """Every node's ``field`` stacked in node order, cached (read-only) until the next edit."""
        out = self._stacked.get(field)
        if out is None:
            walk = self._walk()
            width = self.scalar_dim if field == "scalars" else self.vector_dim
            out = np.stack([getattr(node, field) for _, node in walk]) if walk else np.zeros((0, width))
            self._stacked[field] = out = _frozen(out)
        return out

    @property
    def scalars(self) -> np.ndarray:
        """A copy of the scalar attributes, shape ``(len(nodes), scalar_dim)``, in node order.

        Examples
        --------
        >>> DesignGraph(2, scalar_dim=1).scalars
        array([[0.],
               [0.]])
        """
        return self._stack("scalars").copy()

    @property
    def vectors(self) -> np.ndarray:
        """A copy of the vector attributes, shape ``(len(nodes), vector_dim)``, in node order.

        Examples
        --------
        >>> DesignGraph(2, vector_dim=2).vectors.shape
        (2, 2)
        """
        return self._stack("vectors").copy()

    def set_attributes(self, scalars: object = None, vectors: object = None) -> None:
        """Set the attributes of every node from arrays in node order (numpy or torch; copied, finite only).

        Examples
        --------
        >>> D = DesignGraph(2, scalar_dim=1, vector_dim=2)
        >>> D.set_attributes(scalars=[[1.0], [2.0]], vectors=[[1.0, 0.0], [-1.0, 0.0]])
        >>> D.scalars[:, 0]
        array([1., 2.])
        """
        walk = self._walk()
        for values, width, name, field in (
            (scalars, self.scalar_dim, "scalars", "scalars"),
            (vectors, self.vector_dim, "vectors", "vectors"),
        ):
            if values is None:
                continue
            arr = check_real_array(values, name)
            if arr.shape != (len(walk), width):
                raise ValueError(f"{name} must have shape ({len(walk)}, {width}) (nodes x width), got {arr.shape}")
            if not np.all(np.isfinite(arr)):
                bad = np.argwhere(~np.isfinite(arr))[:, 0]
                raise ValueError(f"{name} must be finite; got NaN or inf at nodes {bad}")
            stacked = _frozen(arr)  # check_real_array's own float64 copy: the caller's array is not kept
            for (_, node), row in zip(walk, stacked):
                setattr(node, field, row)  # read-only views of the new stacked cache
            self._stacked[field] = stacked

    def set_node(self, address: Address, scalars: object = None, vectors: object = None) -> None:
        """Set the attributes of one node.

        Examples
        --------
        >>> D = DesignGraph(2, vector_dim=2); D.set_node((1,), vectors=[-1.0, 0.0]); D.vectors[1]
        array([-1.,  0.])
        """
        node = self._get(address)
        if scalars is not None:
            node.scalars = _as_attr(scalars, self.scalar_dim, "scalars")
            self._stacked.pop("scalars", None)
        if vectors is not None:
            node.vectors = _as_attr(vectors, self.vector_dim, "vectors")
            self._stacked.pop("vectors", None)

    def subtree(self, address: Address) -> DesignNode:
        """A detached copy of the node at ``address`` with all its descendants.

        Examples
        --------
        >>> D = DesignGraph(2, vector_dim=2); D.add_child((0,))
        (0, 0)
        >>> D.subtree((0,)).size, D.subtree((0,)).children[0].vectors
        (2, array([0., 0.]))
        """
        return _detach(self._get(address))

    def set_subtree(self, address: Address, tree: DesignNode | None) -> None:
        """Graft ``tree`` at ``address``, replacing the subtree there: ``address`` is a node of the design, an empty
        root slot ``(j,)``, or the next child of a node (``(*parent, len(children))``). ``None`` removes the
        subtree (as :meth:`remove`; an absent address is then left alone).

        Examples
        --------
        >>> D = DesignGraph(2, vector_dim=2)
        >>> D.set_subtree((1,), DesignNode([], [0.0, 1.0], (DesignNode([], [0.0, 2.0]),)))
        >>> D.nodes, D.vectors[2]
        (((0,), (1,), (1, 0)), array([0., 2.]))
        >>> D.set_subtree((0,), None); D.nodes
        ((1,), (1, 0))
        """
        addr = _check_address(address)
        if not addr:
            raise ValueError("address () is the torso: graft subtrees at root slots (j,) or below")
        if tree is None:
            if addr in self:
                self.remove(addr)
            return
        if not isinstance(tree, DesignNode):
            raise TypeError(f"tree must be a DesignNode or None, got {type(tree).__name__}")
        if len(addr) + _height(tree.children) > MAX_DEPTH:
            raise ValueError(f"tree at {addr} reaches depth {len(addr) + _height(tree.children)}, beyond "
                             f"MAX_DEPTH = {MAX_DEPTH}")
        node = self._attach(tree, f"tree at {addr}")
        if len(addr) == 1:
            if addr[0] >= self.n:
                raise ValueError(f"address {addr} names root slot {addr[0]}, out of range for n = {self.n}")
            self._slots[addr[0]] = node
        else:
            parent = self._get(addr[:-1], "address[:-1]")
            if addr[-1] > len(parent.children):
                raise ValueError(f"address {addr} is neither a node nor the next child of {addr[:-1]}")
            if addr[-1] == len(parent.children):
                parent.children.append(node)
            else:
                parent.children[addr[-1]] = node
        self._touch()

    def _attach(self, tree: DesignNode, name: str) -> _Node:
        def make(t: DesignNode, kids: list[_Node]) -> _Node:
            node = _Node(_as_attr(t.scalars, self.scalar_dim, f"scalars of the {name}"),
                         _as_attr(t.vectors, self.vector_dim, f"vectors of the {name}"))
            node.children = kids
            return node

        return _rebuild(tree, make)

    def node_attributes(self, address: Address) -> tuple[np.ndarray, np.ndarray]:
        """``(scalars, vectors)`` of one node (copies).

        Examples
        --------
        >>> DesignGraph(1, scalar_dim=2).node_attributes((0,))[0]
        array([0., 0.])
        """
        node = self._get(address)
        return node.scalars.copy(), node.vectors.copy()

    # ------------------------------------------------------------------ identity
    @property
    def skeleton_key(self) -> tuple[Address, ...]:
        """A hashable key of the skeleton alone (the address tuple with ``n``), for caches.

        Examples
        --------
        >>> DesignGraph(2).skeleton_key
        (2, (0,), (1,))
        """
        return (self.n, *self.nodes)  # type: ignore[return-value]

    def copy(self) -> DesignGraph:
        """A deep copy.

        Examples
        --------
        >>> D = DesignGraph(2); E = D.copy(); E.add_child((0,)); len(D), len(E)
        (0, 0)
        (2, 3)
        """
        out = DesignGraph.__new__(DesignGraph)
        out.n, out.scalar_dim, out.vector_dim, out._zeros = self.n, self.scalar_dim, self.vector_dim, self._zeros
        out._slots = [None if s is None else s.copy() for s in self._slots]
        out._order = None
        out._nodes, out._indices = self._nodes, self._indices  # the same structure; both are never mutated
        out._stacked = dict(self._stacked)  # read-only arrays of the same attributes
        out.group = self.group
        return out

    def __getstate__(self) -> dict[str, Any]:
        """Pickled compactly (rollout batches travel between processes): the node addresses and two stacked
        arrays instead of two arrays per node; caches are rebuilt on demand."""
        return {"n": self.n, "scalar_dim": self.scalar_dim, "vector_dim": self.vector_dim, "group": self.group,
                "nodes": self.nodes, "scalars": self._stack("scalars"), "vectors": self._stack("vectors")}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.n, self.scalar_dim, self.vector_dim = state["n"], state["scalar_dim"], state["vector_dim"]
        self.group = state["group"]
        self._zeros = (_frozen(np.zeros(self.scalar_dim)), _frozen(np.zeros(self.vector_dim)))
        scalars, vectors = _frozen(state["scalars"]), _frozen(state["vectors"])
        self._slots = [None] * self.n
        built: dict[Address, _Node] = {}
        for addr, s, v in zip(state["nodes"], scalars, vectors):  # node order: every parent before its children
            built[addr] = node = _Node(s, v)
            if len(addr) == 1:
                self._slots[addr[0]] = node
            else:
                built[addr[:-1]].children.append(node)  # children in child-index order
        self._order = self._indices = None
        self._nodes = tuple(state["nodes"])
        self._stacked = {"scalars": scalars, "vectors": vectors}

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, DesignGraph):
            return NotImplemented
        return (
            (self.n, self.scalar_dim, self.vector_dim) == (other.n, other.scalar_dim, other.vector_dim)
            and self.nodes == other.nodes
            and np.array_equal(self._stack("scalars"), other._stack("scalars"))
            and np.array_equal(self._stack("vectors"), other._stack("vectors"))
        )

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __repr__(self) -> str:
        depth = max((len(a) for a in self.nodes), default=0)
        return (
            f"DesignGraph(n={self.n}, nodes={len(self)}, depth={depth}, "
            f"scalar_dim={self.scalar_dim}, vector_dim={self.vector_dim})"
        )

    def summary(self) -> str:
        """A readable multi-line listing: one line per node with its attributes.

        Examples
        --------
        >>> print(DesignGraph(1, vector_dim=2).summary())
        DesignGraph(n=1, nodes=1, depth=1, scalar_dim=0, vector_dim=2)
          (0,)  s=[]  z=[0. 0.]
        """
        lines = [repr(self)]
        for a, node in sorted(self._walk(), key=lambda x: x[0]):
            pad = "  " * (len(a) - 1)
            lines.append(f"  {pad}{a}  s={np.round(node.scalars, 4) + 0.0}  z={np.round(node.vectors, 4) + 0.0}")
        return "\n".join(lines)

    def permutation_from(self, addresses: Sequence[Address]) -> np.ndarray:
        """The index array ``p`` with ``x_lib = x_caller[p]`` for a caller's node order ``addresses``.

        Its inverse order is ``np.argsort(p)`` (``x_caller = x_lib[np.argsort(p)]``).

        Examples
        --------
        >>> D = DesignGraph(2); D.add_child((0,))
        (0, 0)
        >>> D.permutation_from([(0, 0), (1,), (0,)])
        array([2, 1, 0])
        """
        pos = {}
        for i, a in enumerate(addresses):
            pos[_check_address(a, "addresses[i]")] = i
        if set(pos) != set(self.nodes) or len(pos) != len(addresses):
            raise ValueError("addresses must list every node of the design exactly once")
        return np.array([pos[a] for a in self.nodes], dtype=np.intp)

    # ------------------------------------------------------------- conversions
    def to_dict(self) -> dict[str, Any]:
        """A plain dict (JSON-ready) that round-trips exactly through :meth:`from_dict`.

        Examples
        --------
        >>> D = DesignGraph(2, scalar_dim=1); DesignGraph.from_dict(D.to_dict()) == D
        True
        """
        return {
            "n": self.n,
            "scalar_dim": self.scalar_dim,
            "vector_dim": self.vector_dim,
            "nodes": [
                {"address": list(a), "scalars": node.scalars.tolist(), "vectors": node.vectors.tolist()}
                for a, node in self._walk()
            ],
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> DesignGraph:
        """Rebuild a design from :meth:`to_dict` output (nodes in any order; parents must be present).

        Examples
        --------
        >>> DesignGraph.from_dict({"n": 2, "scalar_dim": 0, "vector_dim": 2, "nodes": [
        ...     {"address": [1], "scalars": [], "vectors": [0.0, 1.0]}]}).nodes
        ((1,),)
        """
        if not isinstance(data, dict):
            raise TypeError(f"data must be a dict, got {type(data).__name__}")
        unknown = sorted(map(str, set(data) - set(_KEYS)))
        if unknown:
            raise ValueError(f"data has unknown keys {unknown}; expected {list(_KEYS)}")
        for key in ("n", "nodes"):
            if key not in data:
                raise ValueError(f"data is missing the key {key!r}")
        out = cls(check_n(data["n"], "data['n']"),
                  check_int(data.get("scalar_dim", 0), "data['scalar_dim']", low=0, high=MAX_ATTRIBUTE_DIM),
                  _check_vector_dim(data.get("vector_dim", 3), "data['vector_dim']"))
        out._slots = [None] * out.n
        for addr, e in _node_entries(data["nodes"]):
            where = f"data['nodes'] entry {addr}"
            node = _Node(
                _as_attr(e.get("scalars", [0.0] * out.scalar_dim), out.scalar_dim, f"scalars of {where}"),
                _as_attr(e.get("vectors", [0.0] * out.vector_dim), out.vector_dim, f"vectors of {where}"),
            )
            if len(addr) == 1:
                if addr[0] >= out.n:
                    raise ValueError(f"{where}: root slot {addr[0]} is out of range for n = {out.n}")
                out._slots[addr[0]] = node
            else:
                try:
                    parent = out._find(addr[:-1])
                except KeyError as err:
                    raise ValueError(f"{where} is listed but its parent {addr[:-1]} is not") from err
                if addr[-1] != len(parent.children):
                    raise ValueError(
                        f"child indices must be compact: {where} listed after {len(parent.children)} siblings"
                    )
                parent.children.append(node)
        out._touch()
        return out

    def to_json(self) -> str:
        """JSON text of :meth:`to_dict`; floats round-trip exactly.

        Examples
        --------
        >>> D = DesignGraph(1); D.set_node((0,), vectors=[0.1, 0.2, 0.3]); DesignGraph.from_json(D.to_json()) == D
        True
        """
        return json.dumps(self.to_dict())

    @classmethod
    def from_json(cls, text: str) -> DesignGraph:
        """Parse :meth:`to_json` output.

        Examples
        --------
        >>> DesignGraph.from_json(DesignGraph(3).to_json()).n
        3
        """
        if not isinstance(text, str):
            raise TypeError(f"text must be a str of JSON, got {type(text).__name__}")
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise ValueError(f"text is not valid JSON: {err}") from None
        except RecursionError:
            raise ValueError("text nests JSON too deeply to be a design") from None
        return cls.from_dict(data)

    def to_networkx(self) -> Any:
        """A ``networkx.DiGraph`` with the torso ``()`` as root, edges parent -> child, attributes on nodes.

        Examples
        --------
        >>> g = DesignGraph(2).to_networkx(); sorted(g.successors(()))
        [(0,), (1,)]
        """
        import networkx as nx

        g = nx.DiGraph(n=self.n, scalar_dim=self.scalar_dim, vector_dim=self.vector_dim)
        g.add_node(())
        for a, node in self._walk():
            g.add_node(a, scalars=node.scalars.copy(), vectors=node.vectors.copy())
            g.add_edge(a[:-1], a)
        return g

    @classmethod
    def from_networkx(cls, graph: Any) -> DesignGraph:
        """Rebuild a design from :meth:`to_networkx` output.

        Examples
        --------
        >>> D = DesignGraph(2); D.add_child((0,)); DesignGraph.from_networkx(D.to_networkx()) == D
        (0, 0)
        True
        """
        meta = graph.graph
        if "n" not in meta:
            raise ValueError("graph must carry the graph attribute 'n' (as made by DesignGraph.to_networkx)")
        nodes = [
            {"address": list(a), "scalars": list(d.get("scalars", [])), "vectors": list(d.get("vectors", []))}
            for a, d in graph.nodes(data=True)
            if a != ()
        ]
        sd, vd = meta.get("scalar_dim", 0), meta.get("vector_dim", 3)
        for e in nodes:
            e["scalars"] = e["scalars"] or [0.0] * sd
            e["vectors"] = e["vectors"] or [0.0] * vd
        return cls.from_dict({"n": meta["n"], "scalar_dim": sd, "vector_dim": vd, "nodes": nodes})


def _node_entries(nodes: object) -> list[tuple[Address, dict[str, Any]]]:
    """The validated ``data['nodes']`` entries ``(address, entry)``, parents first (by depth, then address)."""
    if not isinstance(nodes, list):
        raise TypeError(f"data['nodes'] must be a list of node dicts, got {type(nodes).__name__}")
    seen: dict[Address, dict[str, Any]] = {}
    for i, e in enumerate(nodes):
        name = f"data['nodes'][{i}]"
        if not isinstance(e, dict):
            raise TypeError(f"{name} must be a dict with an 'address', got {type(e).__name__}")
        unknown = sorted(map(str, set(e) - set(_NODE_KEYS)))
        if unknown:
            raise ValueError(f"{name} has unknown keys {unknown}; expected {list(_NODE_KEYS)}")
        if "address" not in e:
            raise ValueError(f"{name} is missing the key 'address'")
        addr = _check_address(e["address"], f"{name}['address']")
        if not addr:
            raise ValueError(f"{name}['address'] must not be the torso ()")
        if len(addr) > MAX_DEPTH:
            raise ValueError(f"{name}['address'] has depth {len(addr)}, beyond MAX_DEPTH = {MAX_DEPTH}")
        if addr in seen:
            raise ValueError(f"{name}['address'] {addr} is listed twice")
        seen[addr] = e
    return sorted(seen.items(), key=lambda x: (len(x[0]), x[0]))


def _detach(node: _Node) -> DesignNode:
    return _rebuild(node, lambda x, kids: DesignNode(x.scalars.copy(), x.vectors.copy(), tuple(kids)))
