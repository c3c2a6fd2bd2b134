"""A drop-in symmetric policy for Transform2Act and BodyGen: their own ``select_action`` / ``get_log_prob``.

:class:`T2APolicy` wraps a Transform2Act-shaped policy network (``Khrylx/Transform2Act``'s
``Transform2ActPolicy``, or BodyGen's, its fork) and stands in for it in the agent: the same
``select_action(x, mean_action)`` returning the ``(num_rows, action_dim)`` action and ``get_log_prob(x, action)``
returning the per-state ``(num_states, 1)`` log-probabilities, control term included. The design stages' actions
are sampled symmetric at the settable :attr:`T2APolicy.point` and scored once per orbit; the execution stage (and
any other control stage) is the network's own, and a batch with no design state is handed to the network's own
methods untouched.

States are Transform2Act's: a sequence per state whose positions (``obs``, ``stage``, ``num_nodes``,
``body_ind``) are arguments with Transform2Act's defaults (0, 2, 3, 4; BodyGen keeps them). The stages are a
list of :class:`T2AStage` (:func:`t2a_stages` gives Transform2Act's three; BodyGen's ``reconfig`` variant adds a
fourth).

Examples
--------
>>> import torch, symdesign as sd
>>> class Net(torch.nn.Module):          # Transform2Act's output tuple: (control, attribute, skeleton, ...)
...     control_action_dim, action_dim = 1, 1 + 2 + 1
...     def forward(self, x):
...         rows = sum(int(x_i[3][0]) for x_i in x)
...         skel = torch.distributions.Categorical(logits=torch.zeros(rows, 3))
...         return None, None, skel
>>> G = sd.Dihedral(4, layout="cross")
>>> policy = T2APolicy(Net(), G, AttributeLayout(vector=(0, 1)), point=G.subgroup("H_1"))
>>> state = [torch.zeros(5, 2), None, [0], [5], [0, 1, 2, 3, 4]]     # a skeleton-stage state: torso and 4 legs
>>> a = policy.select_action([state])
>>> a.shape, len(set(a[1:, -1].tolist()))                            # H_1: the four legs act alike
(torch.Size([5, 4]), 1)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

import numpy as np
import torch
from torch.distributions import Categorical

import symdesign as sd
from symdesign.distributions import SymmetricCategorical
from symdesign.maps import BatchEntry

from .bodies import AttributeLayout, MalformedBodies, NodeMap, Parsed, int_array, parse_bodies
from .wrapper import AsymmetricDesignError, SymmetricAttributes, check_symmetric

__all__ = ["ConditionedValue", "T2APolicy", "T2AStage", "conditioned_dim", "t2a_stages"]

_KINDS = ("skeleton", "attributes", "control")


class T2AStage(NamedTuple):
    """One stage of a Transform2Act-like policy: which states are in it, what the network returns for them and
    where their actions go.

    Attributes
    ----------
    name : str
        A name for messages (Transform2Act's: ``"skel_trans"``, ``"attr_trans"``, ``"execution"``).
    code : int
        The value of a state's stage entry (``x_i[stage]``) that puts it in this stage.
    kind : {"skeleton", "attributes", "control"}
        ``"skeleton"``: a per-row ``Categorical``, sampled orbit-constant at the point; ``"attributes"``: a per-row
        ``Normal`` over the layout's columns, made symmetric; ``"control"``: any per-row distribution, the
        network's own (sampled and scored as Transform2Act does).
    dist : int
        The position of the stage's distribution in the network's output tuple.
    columns : slice
        The action columns of the stage.
    layout : AttributeLayout, optional
        An ``"attributes"`` stage's own layout (default: the policy's).
    mean : callable, optional
        ``dist -> action`` for ``mean_action`` in a control stage (default: ``dist.mean_sample()``, else ``.mean``).

    Examples
    --------
    >>> T2AStage("reconfig", 2, "control", dist=1, columns=slice(1, 2)).kind
    'control'
    """

    name: str
    code: int
    kind: str
    dist: int
    columns: slice
    layout: AttributeLayout | None = None
    mean: Callable[[Any], torch.Tensor] | None = None


def t2a_stages(control_dim: int) -> tuple[T2AStage, ...]:
    """Transform2Act's three stages (BodyGen's too): skeleton (code 0, output 2, the last column), attributes (code
    1, output 1, the columns between control and skeleton) and execution (code 2, output 0, the first
    ``control_dim`` columns).

    Examples
    --------
    >>> [(s.name, s.code, s.dist, s.columns) for s in t2a_stages(1)][1:]
    [('attr_trans', 1, 1, slice(1, -1, None)), ('execution', 2, 0, slice(0, 1, None))]
    """
    control_dim = sd.validation.check_int(control_dim, "control_dim", low=0)
    return (T2AStage("skel_trans", 0, "skeleton", 2, slice(-1, None)),
            T2AStage("attr_trans", 1, "attributes", 1, slice(control_dim, -1)),
            T2AStage("execution", 2, "control", 0, slice(0, control_dim)))


def conditioned_dim(width: int, group: sd.FiniteGroup) -> int:
    """The input width a network needs under ``condition=True``: its own ``width`` plus the point features
    (:func:`symdesign.point_feature_dim`) prepended to every row; the same for the policy and the value network.

    Examples
    --------
    >>> import symdesign as sd
    >>> conditioned_dim(30, sd.Dihedral(4, layout="cross"))       # Dih_4: 21 point features
    51
    """
    width = sd.validation.check_int(width, "width", low=0)
    if not isinstance(group, sd.FiniteGroup):
        raise TypeError(f"group must be a Dihedral (or another symdesign.FiniteGroup), got {type(group).__name__}")
    return width + sd.point_feature_dim(group)


def _item(value: Any, name: str) -> int:
    """A state's one-element stage or node-count entry as an int (array, tensor, list or int)."""
    if isinstance(value, (np.ndarray, torch.Tensor)):
        if (value.numel() if isinstance(value, torch.Tensor) else value.size) != 1:
            raise ValueError(f"{name} must hold one value, got shape {tuple(value.shape)}")
        value = value.reshape(-1)[0].item()
    elif isinstance(value, (list, tuple)):
        if len(value) != 1:
            raise ValueError(f"{name} must hold one value, got {len(value)}")
        value = value[0]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    return int(value)


class _Designs(NamedTuple):
    """One design stage's states as a batch: the node map into the stage's rows and each node's state."""

    batch: sd.DesignBatch
    node_map: NodeMap
    node_state: torch.Tensor  # (num_design_nodes,) the stage-local state of each design node
    parsed: list[Parsed]


class T2APolicy(torch.nn.Module):
    """Transform2Act's (or BodyGen's) policy network, made symmetric at :attr:`point`, as a drop-in.

    Parameters
    ----------
    net : torch.nn.Module
        The policy network: ``net(x)`` returns Transform2Act's positional tuple (``(control_dist, attr_dist,
        skel_dist, ...)``; see ``stages`` for other positions). Its own ``select_action`` / ``get_log_prob`` take
        the batches with no design state. Attributes the wrapper lacks are looked up on it (``action_dim``, ...).
    group : Dihedral
        The designs' group (Transform2Act's Ant: ``sd.Dihedral(4, layout="cross")``).
    layout : AttributeLayout
        The attribute action's columns (the Ant: offset x, y and size, ext_start, gear:
        ``AttributeLayout(scalars=(2, 3, 4), vector=(0, 1))``).
    check : bool
        In :meth:`select_action` (where designs enter), require every design state to be symmetric at the point:
        skeleton closed, attributes related by ``M(g)`` within ``atol`` (:class:`AsymmetricDesignError` names the
        state, node and element). :meth:`get_log_prob` scores stored states and does not check.
    condition : bool
        Prepend the point's features (:func:`symdesign.point_features`) to every row of the observation, for a
        network built :func:`conditioned_dim` wide; :class:`ConditionedValue` does the same for the value network.
    point : Point, optional
        The symmetry point to act under (set :attr:`point` before each batch: ``search.current``).
    stages : sequence of T2AStage, optional
        The stages (default :func:`t2a_stages` of ``control_dim``).
    control_dim, action_dim : int, optional
        The control and total action widths (default: the network's ``control_action_dim`` and ``action_dim``).
    obs, stage, num_nodes, body_ind : int
        The positions in a state of the observation, the stage code, the number of bodies and ``body_ind``
        (Transform2Act's and BodyGen's: 0, 2, 3, 4).
    index_base : int
        The base of ``body_ind`` (Transform2Act's 5).
    attributes : "obs", callable or None
        Where the check reads a state's current design: ``"obs"``, the last ``layout.width`` columns of the
        observation (Transform2Act's ``design_obs``); a callable ``x_i -> (num_bodies, width) array`` (BodyGen
        normalises the whole observation: read the raw design elsewhere, or undo the normalisation); ``None``:
        check the skeleton only.
    scalar_mode : {"representative", "mean"}
    atol : float
        The check's tolerance.

    Examples
    --------
    >>> import torch, symdesign as sd
    >>> class Net(torch.nn.Module):
    ...     control_action_dim, action_dim = 1, 4
    ...     def forward(self, x):
    ...         rows = sum(int(x_i[3][0]) for x_i in x)
    ...         return None, None, torch.distributions.Categorical(logits=torch.randn(rows, 3))
    >>> G = sd.Dihedral(4, layout="cross")
    >>> policy = T2APolicy(Net(), G, AttributeLayout(vector=(0, 1)))
    >>> policy.point = G.subgroup("K_0")
    >>> x = [[torch.zeros(5, 2), None, [0], [5], [0, 1, 2, 3, 4]]] * 2
    >>> action = policy.select_action(x)
    >>> policy.get_log_prob(x, [action[:5], action[5:]]).shape      # one log-probability per state
    torch.Size([2, 1])
    """

    def __init__(self, net: torch.nn.Module, group: sd.FiniteGroup, layout: AttributeLayout, *, check: bool = True,
                 condition: bool = False, point: sd.Point | None = None, stages: Sequence[T2AStage] | None = None,
                 control_dim: int | None = None, action_dim: int | None = None, obs: int = 0, stage: int = 2,
                 num_nodes: int = 3, body_ind: int = 4, index_base: int = 5,
                 attributes: str | Callable[[Any], Any] | None = "obs", scalar_mode: str = "representative",
                 atol: float = 1e-6) -> None:
        super().__init__()
        if not callable(net):
            raise TypeError(f"net must be a callable policy network, got {type(net).__name__}")
        if not isinstance(group, sd.FiniteGroup):
            raise TypeError(f"group must be a Dihedral (or another symdesign.FiniteGroup), got {type(group).__name__}")
        if not isinstance(layout, AttributeLayout):
            raise TypeError(f"layout must be an AttributeLayout, got {type(layout).__name__}")
        for name, flag in (("check", check), ("condition", condition)):
            sd.validation.check_flag(flag, name)
        if scalar_mode not in ("representative", "mean"):
            raise ValueError(f"scalar_mode must be 'representative' or 'mean', got {scalar_mode!r}")
        if not (attributes is None or attributes == "obs" or callable(attributes)):
            raise ValueError(f"attributes must be 'obs', a callable x_i -> array, or None, got {attributes!r}")
        self.net = net
        self.group, self.layout = group, layout
        self.check, self.condition = bool(check), bool(condition)
        self.scalar_mode, self.attributes = scalar_mode, attributes
        self.atol = sd.validation.check_real(atol, "atol", low=0.0)
        pos = {k: sd.validation.check_int(v, k, low=0) for k, v in
               (("obs", obs), ("stage", stage), ("num_nodes", num_nodes), ("body_ind", body_ind))}
        self.positions = pos
        self.index_base = sd.validation.check_int(index_base, "index_base", low=2, high=10)
        self.action_dim = sd.validation.check_int(
            action_dim if action_dim is not None else _net_attr(net, "action_dim"), "action_dim", low=1)
        if stages is None:
            stages = t2a_stages(control_dim if control_dim is not None else _net_attr(net, "control_action_dim"))
        self.stages = stages
        self._parsed: dict[bytes, Parsed] = {}
        self._batches: dict[BatchEntry, sd.DesignBatch] = {}
        self._features: dict[Any, torch.Tensor] = {}
        self._point: sd.Point | None = None
        if point is not None:
            self.point = point

    def __getattr__(self, name: str) -> Any:
        try:
            return super().__getattr__(name)
        except AttributeError:
            net = self.__dict__.get("_modules", {}).get("net", self.__dict__.get("net"))
            if name.startswith("_") or net is None:
                raise
            return getattr(net, name)

    @property
    def stages(self) -> tuple[T2AStage, ...]:
        """The stages (settable: BodyGen's ``reconfig`` variant sets four)."""
        return self._stages

    @stages.setter
    def stages(self, stages: Sequence[T2AStage]) -> None:
        self._stages = _check_stages(stages)
        self._by_code = {s.code: s for s in self._stages}
        self._design_codes = [s.code for s in self._stages if s.kind != "control"]

    # ------------------------------------------------------------------------------------- the point
    @property
    def point(self) -> sd.Point | None:
        """The symmetry point the design stages act under (set it to ``search.current`` before each batch)."""
        return self._point

    @point.setter
    def point(self, point: sd.Point) -> None:
        try:
            lo, _, _ = sd.point_endpoints(point)
        except (TypeError, ValueError, AttributeError):
            raise TypeError(f"point must be a subgroup or midpoint of {self.group.name} (search.current), got "
                            f"{point!r}") from None
        if lo.group != self.group:
            raise ValueError(f"point must be a point of {self.group.name} (the policy's group), got one of "
                             f"{lo.group.name}")
        self._point = point

    def _need_point(self) -> sd.Point:
        if self._point is None:
            raise ValueError("the policy has no point: set policy.point = search.current before sampling")
        return self._point

    # ------------------------------------------------------------------------------------- conditioning
    def condition_states(self, x: Sequence[Any]) -> list[Any]:
        """``x`` with the point's features prepended to every row of each observation (new lists; ``x`` itself is
        left as it was); ``x`` unchanged without ``condition=True``.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> class Net(torch.nn.Module):
        ...     control_action_dim, action_dim = 1, 4
        >>> G = sd.Dihedral(4)
        >>> p = T2APolicy(Net(), G, AttributeLayout(vector=(0, 1)), condition=True, point=G.whole)
        >>> p.condition_states([[torch.zeros(5, 7), None, [2], [5], [0, 1, 2, 3, 4]]])[0][0].shape
        torch.Size([5, 28])
        """
        if not self.condition:
            return list(x)
        point, o = self._need_point(), self.positions["obs"]
        out = []
        for x_i in x:
            obs = x_i[o]
            key = (point, obs.dtype, str(obs.device))
            feat = self._features.get(key)
            if feat is None:
                feat = self._features[key] = torch.as_tensor(sd.point_features(point), dtype=obs.dtype,
                                                             device=obs.device)
            y = list(x_i)
            y[o] = torch.cat([feat.expand(obs.shape[0], -1), obs], dim=1)
            out.append(y)
        return out

    def forward(self, x: Sequence[Any]) -> Any:
        """The network's own output for ``x`` (conditioned when ``condition=True``).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> class Net(torch.nn.Module):
        ...     control_action_dim, action_dim = 1, 4
        ...     def forward(self, x):
        ...         return "raw"
        >>> T2APolicy(Net(), sd.Dihedral(2), AttributeLayout(vector=(0, 1)))([])
        'raw'
        """
        return self.net(self.condition_states(x))

    # ------------------------------------------------------------------------------------- reading states
    def _read(self, x: Sequence[Any]) -> tuple[np.ndarray, np.ndarray]:
        """Each state's stage code and number of rows."""
        if isinstance(x, (str, bytes)) or not isinstance(x, Sequence) or not len(x):
            raise TypeError(f"x must be a non-empty list of Transform2Act states, got {type(x).__name__}")
        s, m = self.positions["stage"], self.positions["num_nodes"]
        codes, sizes = self._column(x, s, "the stage"), self._column(x, m, "num_nodes")
        known = np.isin(codes, list(self._by_code))
        if not known.all():
            i = int(np.flatnonzero(~known)[0])
            raise ValueError(f"x[{i}] is in stage {codes[i]}, which no stage describes (stages have codes "
                             f"{sorted(self._by_code)}): pass stages=[T2AStage(...), ...]")
        if (sizes < 1).any():
            i = int(np.flatnonzero(sizes < 1)[0])
            raise ValueError(f"x[{i}] has num_nodes {sizes[i]}: a state has at least its torso")
        return codes, sizes

    @staticmethod
    def _column(x: Sequence[Any], pos: int, what: str) -> np.ndarray:
        """Entry ``pos`` of every state as int64: one numpy call for Transform2Act's one-element arrays, else
        value by value with errors naming the state."""
        try:
            values = [x_i[pos] for x_i in x]
        except (IndexError, TypeError, KeyError):
            values = None
        if values is not None and not isinstance(values[0], torch.Tensor):
            try:
                arr = np.asarray(values)
            except (TypeError, ValueError):
                arr = None
            if arr is not None and arr.dtype.kind in "iu" and arr.size == len(x):
                return arr.reshape(-1).astype(np.int64, copy=False)
        out = np.empty(len(x), dtype=np.int64)
        for i, x_i in enumerate(x):
            if not hasattr(x_i, "__len__") or len(x_i) <= pos:
                raise ValueError(f"x[{i}] has no entry {pos} ({what}): set T2APolicy's positions (stage=..., "
                                 f"num_nodes=..., body_ind=...) to the states' layout")
            out[i] = _item(x_i[pos], f"x[{i}][{pos}] ({what})")
        return out

    def _parse(self, x_i: Any, i: int, size: int) -> Parsed:
        b = self.positions["body_ind"]
        if len(x_i) <= b:
            raise ValueError(f"x[{i}] has {len(x_i)} entries, no body_ind at position {b} (Transform2Act's "
                             f"use_body_ind: true, or T2APolicy(body_ind=...))")
        v = x_i[b]
        if isinstance(v, torch.Tensor):
            v = v.detach().cpu().numpy()
        key = v.dtype.char.encode() + v.tobytes() if isinstance(v, np.ndarray) and v.dtype.kind in "iu" else None
        p = self._parsed.get(key) if key is not None else None
        if p is None:
            name = f"x[{i}][{b}] (body_ind)"
            try:
                p = parse_bodies("body_ind", tuple(int_array(v, name).tolist()), self.index_base, self.group.n, True)
            except MalformedBodies as err:
                raise ValueError(f"{name} {err}") from None
            if key is not None:
                if len(self._parsed) > 65536:
                    self._parsed.clear()
                self._parsed[key] = p
        if len(p.order) + 1 != size:
            raise ValueError(f"x[{i}] has num_nodes {size} but {len(p.order) + 1} bodies in body_ind")
        return p

    def _designs(self, x: Sequence[Any], which: np.ndarray, sizes: np.ndarray) -> _Designs:
        point = self._need_point()
        lo, hi, t = sd.point_endpoints(point)
        parsed = [self._parse(x[i], int(i), int(sizes[i])) for i in which]
        starts = np.concatenate([[0], np.cumsum(sizes[which])[:-1]])
        rows = np.concatenate([p.order + s for p, s in zip(parsed, starts)])
        counts = [len(p.order) for p in parsed]
        entries = [BatchEntry(p.skeleton_key, lo, hi, t) for p in parsed]
        try:
            batch = self._single_batch(entries[0]) if len(entries) == 1 else sd.DesignBatch.from_entries(entries)
        except sd.SkeletonClosureError:
            for i, e in zip(which, entries):
                try:
                    e.upper_orbits()
                except sd.SkeletonClosureError as err:
                    raise AsymmetricDesignError(f"x[{i}] is not symmetric at {getattr(point, 'name', point)}: "
                                                f"{err}") from None
            raise
        node_state = torch.from_numpy(np.repeat(np.arange(len(which)), counts))
        return _Designs(batch, NodeMap._trusted(rows, int(sizes[which].sum())), node_state, parsed)

    def _single_batch(self, entry: BatchEntry) -> sd.DesignBatch:
        """A one-state batch, kept per (skeleton, point) with its tensors: the sampler's design steps repeat them."""
        batch = self._batches.get(entry)
        if batch is None:
            if len(self._batches) > 4096:
                self._batches.clear()
            batch = self._batches[entry] = sd.DesignBatch.from_entries([entry])
        return batch

    def _check_states(self, x: Sequence[Any], which: np.ndarray, designs: _Designs, stage: T2AStage) -> None:
        if self.attributes is None:
            return
        point = self._need_point()
        lo, _, _ = sd.point_endpoints(point)
        layout = stage.layout or self.layout
        o = self.positions["obs"]
        for i, p in zip(which, designs.parsed):
            name = f"x[{i}]'s design attributes"
            raw = x[i][o][:, -layout.width:] if self.attributes == "obs" else self.attributes(x[i])
            A = sd.validation.check_real_array(raw, name)
            if A.shape != (len(p.order) + 1, layout.width):
                raise ValueError(f"{name} must have shape ({len(p.order) + 1}, {layout.width}), got {A.shape}")
            if not np.all(np.isfinite(A)):
                raise ValueError(f"{name} hold NaN or inf values")
            A = A[p.order]
            V = A[:, list(layout.vector)] if layout.vector else np.zeros((len(A), 2))
            S = A[:, list(layout.scalars)]
            orb = BatchEntry(p.skeleton_key, lo, lo, 0).lower_orbits()
            M = lo.group.matrices(V.shape[1])[lo.element_indices]
            dv = np.abs(V[orb.images] - np.einsum("hab,nb->hna", M, V)).max(initial=0.0)
            ds = np.abs(S[orb.images] - S[None]).max(initial=0.0)
            if dv > self.atol or ds > self.atol:
                D = sd.DesignGraph(self.group.n, len(layout.scalars), V.shape[1])
                for j in sorted(set(range(self.group.n)) - {a[0] for a in p.skeleton_key[1:]}, reverse=True):
                    D.remove((j,))
                for a in p.skeleton_key[1:]:
                    if len(a) > 1:
                        D.add_child(a[:-1])
                D.set_attributes(scalars=S if layout.scalars else None, vectors=V)
                try:
                    check_symmetric([D], point, atol=self.atol)
                except AsymmetricDesignError as err:
                    raise AsymmetricDesignError(f"x[{i}] ({stage.name}): {str(err).replace('designs[0] ', '', 1)}"
                                                ) from None

    def _symmetric(self, stage: T2AStage, dist: Any, designs: _Designs) -> Any:
        if dist is None:
            raise ValueError(f"the network returned no distribution at position {stage.dist} for the {stage.name} "
                             f"states: check T2AStage.dist")
        base = designs.node_map.base(dist)
        if stage.kind == "skeleton":
            return SymmetricCategorical(base, designs.batch)
        return SymmetricAttributes(base, designs.batch, stage.layout or self.layout, self.scalar_mode)

    # ------------------------------------------------------------------------------------- the drop-in
    def select_action(self, x: Sequence[Any], mean_action: bool = False) -> torch.Tensor:
        """Transform2Act's ``select_action``: the ``(num_rows, action_dim)`` action of every state's rows, design
        stages symmetric at :attr:`point` (torso rows: NoChange and a zero attribute delta).

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> class Net(torch.nn.Module):
        ...     control_action_dim, action_dim = 1, 4
        ...     def select_action(self, x, mean_action=False):
        ...         return "the network's own"
        >>> T2APolicy(Net(), sd.Dihedral(4), AttributeLayout(vector=(0, 1))).select_action(
        ...     [[torch.zeros(5, 2), None, [2], [5], [0, 1, 2, 3, 4]]])             # execution only: untouched
        "the network's own"
        """
        codes, sizes = self._read(x)
        xin = self.condition_states(x)
        design = np.isin(codes, self._design_codes)
        if not design.any() and hasattr(self.net, "select_action"):
            return self.net.select_action(xin, mean_action)
        out = self.net(xin)
        device = x[0][self.positions["obs"]].device
        action = torch.zeros(int(sizes.sum()), self.action_dim, device=device)
        for stage in self.stages:
            which = np.flatnonzero(codes == stage.code)
            if not len(which):
                continue
            rows = torch.from_numpy(np.repeat(codes == stage.code, sizes)).to(device)
            dist = out[stage.dist]
            if stage.kind == "control":
                if dist is None:
                    raise ValueError(f"the network returned no distribution at position {stage.dist} for the "
                                     f"{stage.name} states: check T2AStage.dist")
                a = (stage.mean(dist) if stage.mean else dist.mean_sample() if hasattr(dist, "mean_sample")
                     else dist.mean) if mean_action else dist.sample()
            else:
                designs = self._designs(x, which, sizes)
                if self.check:
                    self._check_states(x, which, designs, stage)
                d = self._symmetric(stage, dist, designs)
                a = designs.node_map.scatter(d.mode() if mean_action else d.sample(), 0)
            action[rows, stage.columns] = a.reshape(int(rows.sum()), -1).to(action.dtype)
        return action

    def get_log_prob(self, x: Sequence[Any], action: Sequence[torch.Tensor] | torch.Tensor) -> torch.Tensor:
        """Transform2Act's ``get_log_prob``: the ``(num_states, 1)`` log-probability of each state's action (the
        list of per-state actions, or them concatenated), design stages scored once per orbit.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> class Net(torch.nn.Module):
        ...     control_action_dim, action_dim = 1, 4
        ...     def forward(self, x):
        ...         return None, None, torch.distributions.Categorical(logits=torch.zeros(10, 3))
        >>> G = sd.Dihedral(4)
        >>> p = T2APolicy(Net(), G, AttributeLayout(vector=(0, 1)), point=G.subgroup("H_1"))
        >>> x = [[torch.zeros(5, 2), None, [0], [5], [0, 1, 2, 3, 4]]] * 2
        >>> p.get_log_prob(x, torch.zeros(10, 4))[:, 0]              # one orbit of 4 legs: log(1/3) per state
        tensor([-1.0986, -1.0986])
        """
        codes, sizes = self._read(x)
        xin = self.condition_states(x)
        design = np.isin(codes, self._design_codes)
        if not design.any() and hasattr(self.net, "get_log_prob"):
            return self.net.get_log_prob(xin, action)
        flat = torch.cat(list(action)) if isinstance(action, (list, tuple)) else action
        if flat.shape[0] != int(sizes.sum()):
            raise ValueError(f"action has {flat.shape[0]} rows but the states have {int(sizes.sum())}")
        out = self.net(xin)
        device = flat.device
        log_prob = torch.zeros(len(x), 1, device=device)
        for stage in self.stages:
            which = np.flatnonzero(codes == stage.code)
            if not len(which):
                continue
            rows = torch.from_numpy(np.repeat(codes == stage.code, sizes)).to(device)
            a = flat[rows][:, stage.columns]
            dist = out[stage.dist]
            if stage.kind == "control":
                if dist is None:
                    raise ValueError(f"the network returned no distribution at position {stage.dist} for the "
                                     f"{stage.name} states: check T2AStage.dist")
                lp = dist.log_prob(a.squeeze(-1) if isinstance(dist, Categorical) else a)
                lp = lp.reshape(len(a), -1).sum(1)
                owner = torch.from_numpy(np.repeat(np.arange(len(which)), sizes[which])).to(device)
            else:
                designs = self._designs(x, which, sizes)
                d = self._symmetric(stage, dist, designs)
                y = a.index_select(0, designs.node_map.index(device))
                lp = d.log_prob(y[:, 0].long()) if stage.kind == "skeleton" else d.log_prob(y).sum(-1)
                owner = designs.node_state.to(device)
            per_state = torch.zeros(len(which), device=device, dtype=log_prob.dtype).index_add_(
                0, owner, lp.to(log_prob.dtype))
            log_prob[torch.from_numpy(which).to(device), 0] = per_state
        return log_prob

    def stage_distributions(self, x: Sequence[Any]) -> dict[str, Any]:
        """The distribution of each stage present in ``x``, by stage name: symmetric ones (in design order, over the
        stage's states) for the design stages, the network's own for control stages; for entropies and KLs.

        Examples
        --------
        >>> import torch, symdesign as sd
        >>> class Net(torch.nn.Module):
        ...     control_action_dim, action_dim = 1, 4
        ...     def forward(self, x):
        ...         return None, None, torch.distributions.Categorical(logits=torch.zeros(5, 3))
        >>> G = sd.Dihedral(4)
        >>> p = T2APolicy(Net(), G, AttributeLayout(vector=(0, 1)), point=G.whole)
        >>> d = p.stage_distributions([[torch.zeros(5, 2), None, [0], [5], [0, 1, 2, 3, 4]]])["skel_trans"]
        >>> round(float(d.entropy().sum()), 4)                     # one orbit: one draw of 3 actions
        1.0986
        """
        codes, sizes = self._read(x)
        out = self.net(self.condition_states(x))
        dists = {}
        for stage in self.stages:
            which = np.flatnonzero(codes == stage.code)
            if len(which):
                dists[stage.name] = out[stage.dist] if stage.kind == "control" else self._symmetric(
                    stage, out[stage.dist], self._designs(x, which, sizes))
        return dists


def _net_attr(net: Any, name: str) -> Any:
    if not hasattr(net, name):
        raise ValueError(f"net has no {name}: pass {name}=... (Transform2Act's policy has it)"
                         if name == "action_dim" else f"net has no {name}: pass control_dim=... or stages=...")
    return getattr(net, name)


def _check_stages(stages: Any) -> tuple[T2AStage, ...]:
    if isinstance(stages, (str, bytes)) or not isinstance(stages, Sequence) or not stages:
        raise TypeError(f"stages must be a non-empty sequence of T2AStage, got {type(stages).__name__}")
    out = []
    for i, s in enumerate(stages):
        if not isinstance(s, T2AStage):
            raise TypeError(f"stages[{i}] must be a T2AStage, got {type(s).__name__}")
        if s.kind not in _KINDS:
            raise ValueError(f"stages[{i}].kind must be 'skeleton', 'attributes' or 'control', got {s.kind!r}")
        sd.validation.check_int(s.code, f"stages[{i}].code")
        sd.validation.check_int(s.dist, f"stages[{i}].dist", low=0)
        if not isinstance(s.columns, slice):
            raise TypeError(f"stages[{i}].columns must be a slice, got {type(s.columns).__name__}")
        if s.layout is not None and not isinstance(s.layout, AttributeLayout):
            raise TypeError(f"stages[{i}].layout must be an AttributeLayout or None, got {type(s.layout).__name__}")
        out.append(s)
    codes = [s.code for s in out]
    if len(set(codes)) != len(codes):
        raise ValueError(f"stages must have distinct codes, got {codes}")
    return tuple(out)


class ConditionedValue(torch.nn.Module):
    """A value network fed the policy's conditioned states (the point's features prepended to every row), for a
    value network built :func:`conditioned_dim` wide; its parameters are the value network's alone.

    Examples
    --------
    >>> import torch, symdesign as sd
    >>> class Net(torch.nn.Module):
    ...     control_action_dim, action_dim = 1, 4
    >>> G = sd.Dihedral(4)
    >>> policy = T2APolicy(Net(), G, AttributeLayout(vector=(0, 1)), condition=True, point=G.whole)
    >>> value = ConditionedValue(lambda x: x[0][0].shape, policy)
    >>> value([[torch.zeros(5, 7), None, [2], [5], [0, 1, 2, 3, 4]]])
    torch.Size([5, 28])
    """

    def __init__(self, value_net: Callable[[Any], torch.Tensor], policy: T2APolicy) -> None:
        super().__init__()
        if not isinstance(policy, T2APolicy):
            raise TypeError(f"policy must be the T2APolicy whose point conditions the states, got "
                            f"{type(policy).__name__}")
        if not callable(value_net):
            raise TypeError(f"value_net must be callable, got {type(value_net).__name__}")
        if isinstance(value_net, torch.nn.Module):
            self.value_net = value_net
        else:
            object.__setattr__(self, "value_net", value_net)
        object.__setattr__(self, "_policy", policy)  # not a submodule: its parameters stay the policy's

    def forward(self, x: Sequence[Any]) -> torch.Tensor:
        """The value network on ``x`` conditioned by the policy's point."""
        return self.value_net(self._policy.condition_states(x))
