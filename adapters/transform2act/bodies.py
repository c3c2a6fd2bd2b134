"""Transform2Act's bodies as designs: the attribute layout, the node map and :func:`from_t2a`.

Transform2Act (and its fork BodyGen) packs one row per body, torso first, in ``robot.bodies`` order (XML order,
then creation order), and names a body by its path (``"21"``: the second child of leg 1; ``body_ind`` is the
name read in base ``index_base``). :func:`from_t2a` turns those rows into :class:`~symdesign.DesignGraph` values
in the library's order and a :class:`NodeMap` saying which policy row holds each design node. Parsing is cached
per distinct body list (a minibatch repeats a few skeletons many times), and every malformed input is refused with
an error naming the argument.

Examples
--------
>>> import symdesign as sd
>>> designs, nm = from_t2a([[0, 1, 2, 3, 4, 6]], sd.Dihedral(4, layout="cross"), kind="body_ind")  # 6: "11"
>>> designs[0].nodes, nm.rows.tolist()
(((0,), (1,), (2,), (3,), (0, 0)), [1, 2, 3, 4, 5])
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np
import torch
from torch.distributions import Categorical, Normal

import symdesign as sd
from symdesign.distributions import as_plain
from symdesign.validation import check_int

__all__ = ["AttributeLayout", "MalformedBodies", "NodeMap", "Parsed", "from_t2a", "int_array", "parse_bodies"]

_KINDS = ("names", "body_ind", "parents")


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
    >>> AttributeLayout(scalars=(2, 3, 4), vector=(0, 1)).width     # Transform2Act's Ant: offset x, y, then 3
    5
    """

    scalars: tuple[int, ...] = ()
    vector: tuple[int, ...] = ()

    def __post_init__(self) -> None:
        for name in ("scalars", "vector"):
            cols = getattr(self, name)
            if not isinstance(cols, (tuple, list)) or not all(
                    isinstance(c, numbers.Integral) and not isinstance(c, (bool, np.bool_)) for c in cols):
                raise TypeError(f"{name} must be a tuple of int column indices, got {cols!r}")
            object.__setattr__(self, name, tuple(int(c) for c in cols))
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


def int_array(values: Any, name: str) -> np.ndarray:
    """``values`` as a 1-D int64 array: integers, or floats with integral finite values; anything else (bools,
    text, complex, 1.9, NaN) raises naming ``name``.

    Examples
    --------
    >>> int_array([0, 1.0, 2], "body_ind").tolist()
    [0, 1, 2]
    """
    if isinstance(values, torch.Tensor):
        values = values.detach().cpu().numpy()
    if isinstance(values, (str, bytes)):
        raise TypeError(f"{name} must be a sequence of integers, got a {type(values).__name__}")
    if isinstance(values, (list, tuple)):  # numpy would read True as 1 and mixed text as text silently
        for j, v in enumerate(values):
            if isinstance(v, (bool, np.bool_, str, bytes)):
                raise TypeError(f"{name}[{j}] is a {type(v).__name__} ({v!r}), not an integer")
    try:
        arr = np.asarray(values)
    except (TypeError, ValueError) as err:
        raise TypeError(f"{name} must be a sequence of integers ({err})") from None
    if arr.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {arr.shape}")
    if arr.dtype.kind in "iu":
        return arr.astype(np.int64)
    if arr.dtype.kind == "f" and arr.size and not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must hold integers, got NaN or inf")
    if arr.dtype.kind == "f" and np.all(arr == np.round(arr)) and np.all(np.abs(arr) < 2**53):
        return arr.astype(np.int64)
    if arr.dtype.kind == "f":
        bad = arr[arr != np.round(arr)]
        raise ValueError(f"{name} must hold integers, got {float(bad[0])}" if bad.size else f"{name} is too large")
    what = {"b": "bool", "c": "complex", "U": "text", "S": "text", "O": "non-numeric"}.get(arr.dtype.kind, "")
    raise TypeError(f"{name} must hold integers, got {what or arr.dtype} values")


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
        self.num_rows = check_int(num_rows, "num_rows", low=0)
        rows = int_array(rows, "rows")
        if len(rows) and (rows.min() < 0 or rows.max() >= self.num_rows):
            raise ValueError(f"rows must lie in [0, {self.num_rows}), got values from {rows.min()} to {rows.max()}")
        if len(np.unique(rows)) != len(rows):
            raise ValueError("rows must name each policy row at most once")
        self._set(rows)

    @classmethod
    def _trusted(cls, rows: np.ndarray, num_rows: int) -> NodeMap:
        """A node map from rows built by this module (in range, distinct), unchecked."""
        self = cls.__new__(cls)
        self.num_rows = num_rows
        self._set(rows)
        return self

    def _set(self, rows: np.ndarray) -> None:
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
            self._index[key] = torch.tensor(self.rows, device=device)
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
            raise ValueError(
                f"per_row has {per_row.shape[0]} rows but the node map has {self.num_rows}: the distribution covers "
                f"other states than the node map (a mixed-stage minibatch needs one Stage(designs, points, node_map) "
                f"per stage: skeleton=Stage(...), attributes=Stage(...))")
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


# ------------------------------------------------------------------------------------------ parsing
class MalformedBodies(Exception):
    """A malformed body list; the caller prefixes the state's index and raises a ``ValueError``.

    Examples
    --------
    >>> str(MalformedBodies("has no bodies"))
    'has no bodies'
    """


class Parsed(NamedTuple):
    """One state's bodies read as a design: its skeleton key and ``order[k]``, the body row of design node ``k``."""

    skeleton_key: tuple
    order: np.ndarray


def _address_from_name(name: str, body: int, n: int) -> tuple[int, ...]:
    """Transform2Act's body name to a design address: the last digit is the leg (1-based), each digit before it
    the 1-based child index one level further down (``"21"``: the second child of leg 1, address ``(0, 1)``)."""
    if not name or not name.isdigit() or not name.isascii() or "0" in name:
        raise MalformedBodies(f"body {body} has name {name!r}, not a Transform2Act limb name (digits 1-9)")
    if int(name[-1]) > n:
        raise MalformedBodies(f"body {body} ({name!r}) is on leg {name[-1]} but the group has n = {n} legs")
    return tuple(int(c) - 1 for c in reversed(name))


def _name_of_index(v: int, base: int, body: int) -> str:
    if v < 0:
        raise MalformedBodies(f"has body_ind {v} at body {body}: body_ind values must be >= 0 (strip padding such as "
                              f"-1: pass the first num_nodes entries)")
    digits = ""
    while v:
        v, d = divmod(v, base)
        digits = str(d) + digits
    return digits or "0"


def _addresses_from_parents(parents: tuple[int, ...]) -> list[tuple[int, ...]]:
    if parents[0] != -1:
        raise MalformedBodies(f"must start with the torso (parent -1), got parents {list(parents[:3])}...")
    addr: list[tuple[int, ...]] = [()]
    count = [0] * len(parents)
    for i, p in enumerate(parents[1:], start=1):
        if not 0 <= p < i:
            raise MalformedBodies(f"body {i} has parent {p}: parents must come before their children")
        addr.append(addr[p] + (count[p],))
        count[p] += 1
    return addr


@lru_cache(maxsize=16384)
def parse_bodies(kind: str, key: tuple, index_base: int, n: int, check: bool) -> Parsed:
    """The design of one body list (a tuple of names or ints), cached: minibatches repeat a few skeletons.

    Examples
    --------
    >>> parse_bodies("names", ("0", "1", "2", "3", "4"), 10, 4, True).order.tolist()
    [1, 2, 3, 4]
    """
    if not key:
        raise MalformedBodies("has no bodies (body 0, the torso, comes first)")
    if kind == "parents":
        addrs = _addresses_from_parents(key)
    else:
        names = [_name_of_index(v, index_base, b) for b, v in enumerate(key)] if kind == "body_ind" else list(key)
        if names[0] != "0":
            raise MalformedBodies(f"must start with the torso (body '0'), got {names[0]!r}")
        addrs = [()] + [_address_from_name(nm, b, n) for b, nm in enumerate(names[1:], start=1)]
    where: dict[tuple[int, ...], int] = {}
    for b, a in enumerate(addrs):
        if a in where:
            raise MalformedBodies(f"has two bodies at address {a} (bodies {where[a]} and {b}): duplicate names")
        where[a] = b
    legs = sorted(a[0] for a in addrs if len(a) == 1)
    if any(a[0] >= n for a in addrs[1:]):
        raise MalformedBodies(f"has {max(legs) + 1} legs but the group has n = {n}")
    if check and legs != list(range(n)):
        raise MalformedBodies(
            f"has legs {[j + 1 for j in legs]} but the group has n = {n}: the torso's children must be the n legs "
            f"(Transform2Act renames legs after deleting one, losing their slots: keep root slots, "
            f"min_body_depth >= 1)")
    D = sd.DesignGraph(n)
    for j in sorted(set(range(n)) - set(legs), reverse=True):
        D.remove((j,))
    for a in sorted(addrs[1:], key=lambda a: (len(a), a)):  # breadth first: parents before children
        if len(a) > 1:
            if a[:-1] not in D or len(D.children(a[:-1])) != a[-1]:
                raise MalformedBodies(f"has a body at address {a} with no parent or a missing sibling before it")
            D.add_child(a[:-1])
    order = np.array([where[a] for a in D.nodes], dtype=np.int64)
    order.flags.writeable = False
    return Parsed(D.skeleton_key, order)


def _state_key(state: Any, kind: str, name: str) -> tuple:
    """A state's body list as a hashable tuple, validated: names are strings; body_ind and parents integers."""
    if kind == "names":
        if isinstance(state, (str, bytes)) or not isinstance(state, (Sequence, np.ndarray)):
            raise TypeError(f"{name} must be a sequence of body names (str), got {type(state).__name__}")
        key = tuple(state)
        bad = [s for s in key if not isinstance(s, str)]
        if bad:
            raise TypeError(f"{name} must hold body names as str ('0', '1', '21', ...), got {bad[0]!r}")
        return key
    return tuple(int_array(state, name).tolist())


def parse_states(states: Sequence[Any], group: sd.FiniteGroup, kind: str = "names", index_base: int = 5,
                 check: bool = True, name: str = "states") -> list[Parsed]:
    """Each state's skeleton key and node order (see :func:`from_t2a` for the arguments), validated and cached.

    Examples
    --------
    >>> import symdesign as sd
    >>> p = parse_states([["0", "2", "1"]], sd.Dihedral(2))[0]
    >>> p.skeleton_key, p.order.tolist()
    ((2, (0,), (1,)), [2, 1])
    """
    if not isinstance(group, sd.FiniteGroup):
        raise TypeError(f"group must be a Dihedral (or another symdesign.FiniteGroup), got {type(group).__name__}")
    if kind not in _KINDS:
        raise ValueError(f"kind must be 'names', 'body_ind' or 'parents', got {kind!r}")
    index_base = check_int(index_base, "index_base", low=2, high=10)
    if not isinstance(check, (bool, np.bool_)):
        raise TypeError(f"check must be a bool, got {check!r}")
    if isinstance(states, (str, bytes)) or not isinstance(states, (Sequence, np.ndarray)):
        raise TypeError(f"{name} must be a sequence with one body list per state, got {type(states).__name__}")
    out = []
    for i, state in enumerate(states):
        key = _state_key(state, kind, f"{name}[{i}]")
        try:
            out.append(parse_bodies(kind, key, index_base, group.n, bool(check)))
        except MalformedBodies as err:
            raise ValueError(f"{name}[{i}] {err}") from None
    return out


def _attribute_rows(values: Any, num_bodies: int, width: int, name: str) -> np.ndarray:
    arr = sd.validation.check_real_array(values, name)
    if arr.shape != (num_bodies, width):
        raise ValueError(f"{name} must have shape ({num_bodies}, {width}): one row per body (torso included) and "
                         f"the layout's {width} columns, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds NaN or inf values")
    return arr


def from_t2a(states: Sequence[Any], group: sd.FiniteGroup, *, kind: str = "names", index_base: int = 5,
             attributes: Sequence[Any] | None = None, layout: AttributeLayout | None = None,
             check: bool = True) -> tuple[list[sd.DesignGraph], NodeMap]:
    """Designs and the node map from Transform2Act's per-state body arrays.

    Parameters
    ----------
    states : sequence
        One entry per state of the minibatch, bodies in Transform2Act's order (``robot.bodies``: XML order, then
        creation order; body 0 the torso): body names (``kind="names"``: ``"0"``, ``"1"``, ``"21"``, ...), the
        ``body_ind`` array of the observation (``kind="body_ind"``: names read in base ``index_base``; a numpy
        array or a torch tensor, as BodyGen passes it), or parent indices (``kind="parents"``: -1 for the torso,
        the order among siblings their child order).
    group : Dihedral
        The group of the designs: ``n`` is the number of legs; Transform2Act's Ant has its legs between the axes,
        ``sd.Dihedral(4, layout="cross")``.
    index_base : int
        The base of ``body_ind``, 2 to 10 (Transform2Act's 5).
    attributes : sequence of arrays, optional
        Per state, the ``(num_bodies, layout.width)`` attribute rows (the design part of the observation, torso row
        included), read into the designs through ``layout``: then ``check=True`` in the wrapper catches a wrong
        layout or node order at the source.
    layout : AttributeLayout, optional
        The attribute columns (required with ``attributes``; a vector of width 2 or 3).
    check : bool
        Require the torso's children to be the ``n`` legs (Transform2Act renames legs after deleting one, and the
        slot of each is then lost); with ``False`` a missing leg's slot is left out of the design.

    Returns
    -------
    designs : list of DesignGraph
        Each carrying ``group`` (``design.group``), which ``sd.stabilizer`` and ``sd.is_symmetric`` use.
    node_map : NodeMap
        Row ``rows[k]`` of the minibatch's stacked bodies holds packed design node ``k``.

    Raises
    ------
    TypeError, ValueError
        For any malformed input, naming the argument (and the state and body): a negative or fractional
        ``body_ind``, duplicate names, bool or text parents, attribute rows of the wrong shape, NaN or complex
        attributes, ``index_base`` outside 2..10, a ``group`` that is not a group.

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
    >>> from_t2a([[0, 1, 2, 3, -1]], G, kind="body_ind")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: states[0] has body_ind -1 at body 4: body_ind values must be >= 0 (strip padding such as -1: ...
    """
    parsed = parse_states(states, group, kind, index_base, check)
    if layout is not None and not isinstance(layout, AttributeLayout):
        raise TypeError(f"layout must be an AttributeLayout, got {type(layout).__name__}")
    if attributes is not None:
        if layout is None:
            raise ValueError("attributes needs a layout (layout=AttributeLayout(...))")
        if isinstance(attributes, (str, bytes)) or not hasattr(attributes, "__len__"):
            raise TypeError(f"attributes must be a sequence of arrays, one per state, got {type(attributes).__name__}")
        if len(attributes) != len(states):
            raise ValueError(f"attributes must hold one array per state: {len(attributes)} for {len(states)} states")
    scalar_dim = len(layout.scalars) if layout else 0
    vector_dim = len(layout.vector) if layout and layout.vector else 3
    designs, rows, row0 = [], [], 0
    for i, p in enumerate(parsed):
        D = sd.DesignGraph(group.n, scalar_dim=scalar_dim, vector_dim=vector_dim)
        D.group = group
        present = {a[0] for a in p.skeleton_key[1:]}
        for j in sorted(set(range(group.n)) - present, reverse=True):
            D.remove((j,))
        for a in p.skeleton_key[1:]:
            if len(a) > 1:
                D.add_child(a[:-1])
        num_bodies = len(p.order) + 1
        if attributes is not None:
            A = _attribute_rows(attributes[i], num_bodies, layout.width, f"attributes[{i}]")[p.order]
            D.set_attributes(scalars=A[:, list(layout.scalars)] if layout.scalars else None,
                             vectors=A[:, list(layout.vector)] if layout.vector else None)
        designs.append(D)
        rows.append(p.order + row0)
        row0 += num_bodies
    return designs, NodeMap._trusted(np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64), row0)
