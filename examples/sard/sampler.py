"""Collect one PPO batch of the design MDP: many environments stepped together, one batched forward per step.

Every episode (the paper's Algorithm 2): from the initial design (torso + ``n`` root slots, zero attributes),
``skeleton_steps`` skeleton steps and one attribute step, sampled from the symmetric design distributions at the
batch's symmetry point and applied with :func:`~symdesign.adapters.transform2act.apply_symmetric_skeletons` and
:func:`~sard.policies.squash_attributes`; then control steps in a :class:`~sard.vec_env.SardVectorEnv` until the
episode terminates or is truncated. Design steps give reward 0 and cost no physics. Control actions are sampled
from the Gaussian head and clipped to the action box ``[-1, 1]`` before the env step; PPO stores and scores the
unclipped sample (the clipping is part of the environment).

The sampler keeps ``num_envs`` episodes running. Each tick is one batched control forward over the running
environments' nodes and one vectorised env step; the environments whose episodes ended get their next design right
away and are reset with it, so no env step is spent on gymnasium's autoreset.

**Design pools.** Designs depend only on the policy and the point (both fixed during a batch), so they are made
many at a time, one batched forward per design step, and handed out in order as episodes start; a design's
transitions are stored when an episode gets it, and designs left over at the batch's end are dropped (unused
samples, no bias: which designs are used depends on the order alone, never on what they are). A pool's size is
the batch's own estimate of what its point will still hand out (:func:`pool_size`): the first one per point holds
one design per environment at the point, a later one the point's share of the transitions the batch still needs,
divided by the transitions per episode so far, at most ``cfg.design_pool``.

**Every episode that starts in a batch finishes in it** (Transform2Act's sampler rule, :func:`keeps_starting`):
episodes start while the batch holds fewer than ``batch_size`` transitions (control and design alike); after that,
an environment whose episode ends stays idle until the last running episode has ended. So a batch holds at least
``batch_size`` transitions (its real size is ``len(batch)``, all of which PPO uses), every episode in it is
complete, and the value of a point, the mean return of the batch's episodes, is a mean over complete episodes. Only
the time limit truncates (bootstrapped from the stored next state). The next batch starts fresh episodes, designed
under the next symmetry point.

**Mixed batches.** Given one point per environment (:meth:`Sampler.collect`, e.g. the search's
:meth:`~symdesign.search.SymmetrySearch.assign`), every environment's episodes are at its point, with designs from a
pool of that point; the environments still step together, to the one threshold, so a mixed batch overshoots it as a
one-point batch does. The batch is then grouped by point (:meth:`RolloutBatch.grouped`): one contiguous part per
point, recorded in :attr:`RolloutBatch.mix`.

**Control only.** With ``cfg.design`` set (:meth:`~sard.config.TrainConfig.fixed_robot`), there are no design
steps: every episode gets that one design (built with its own bounds and build config, e.g. the Ant's cross
layout), only control transitions are stored, and the design heads are never used. The slot-direction node features
stay :func:`~sard.policies.slot_directions`' (slot ``j`` at ``2 pi j / n``, whatever the layout), as the report's
controller computes them.

**Several n** (``cfg.n = (3, 4, 5)``, ``docs/multi-n.md``): the batch's point fixes ``n``, so its designs start
from ``n`` root slots and the maps take that ``Dih_n``'s point (:func:`local_point`); the policy sees
:func:`symdesign.multi_point_features` (:func:`point_input`), of one width for every ``n``. The environments are
made again when ``n`` changes between batches.

Each transition records the index of the next transition of its episode (``next_index``, ``-1`` at the end) and how
it ended: terminated (no bootstrap) or truncated / cut (bootstrapped from the value of the stored next state); see
:func:`sard.ppo.gae`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import torch

import symdesign as sd
from symdesign.adapters.transform2act import apply_symmetric_skeletons
from symdesign.validation import check_int

from .config import TrainConfig
from .env import TaskConfig
from .policies import (
    Agent,
    EpisodeStage,
    PolicyInput,
    control_states,
    design_states,
    slot_directions,
    squash_attributes,
)
from .vec_env import SardVectorEnv

__all__ = ["Episode", "RolloutBatch", "RolloutWorker", "Sampler", "initial_design", "keeps_starting", "local_point",
           "point_input", "points_message", "pool_size", "split", "worker_seeds"]


def initial_design(n: int) -> sd.DesignGraph:
    """The design every episode starts from: ``n`` root slots, every attribute 0 (the middle of its range).

    >>> initial_design(4).nodes
    ((0,), (1,), (2,), (3,))
    """
    return sd.DesignGraph(n, scalar_dim=3, vector_dim=3)


def local_point(point: sd.Point | sd.MultiPoint) -> sd.Point:
    """The point the maps take: a :class:`~symdesign.MultiPoint`'s :attr:`~symdesign.MultiPoint.local`, any other
    point itself (what travels to rollout workers, through :func:`symdesign.point_to_dict`).

    >>> local_point(sd.MultiSymmetrySpace((3, 4), K=1).point("Dih_4:K_0")), local_point(sd.Dihedral(4).trivial)
    (K_0, H_4)
    """
    return point.local if isinstance(point, sd.MultiPoint) else point


def point_input(point: sd.Point | sd.MultiPoint, space: sd.SymmetrySpace) -> tuple[sd.Point, torch.Tensor]:
    """``(local point, point features)`` of a point of ``space``: the point the maps take (:func:`local_point`) and
    the policy's point input, :func:`symdesign.point_features` (in torch, of torch's default dtype), or for a
    :class:`~symdesign.MultiSymmetrySpace` :func:`symdesign.multi_point_features` (then ``point`` may also be given
    as its local point, as rollout workers get it).

    >>> S = sd.MultiSymmetrySpace((3, 4, 5), K=3)
    >>> local, vec = point_input(S.spaces[4].point("K_0"), S); local, vec.shape
    (K_0, torch.Size([44]))
    >>> point_input(sd.Dihedral(4).trivial, sd.SymmetrySpace(sd.Dihedral(4), K=3))[1].shape
    torch.Size([21])
    """
    local = local_point(point)
    if isinstance(space, sd.MultiSymmetrySpace):
        return local, torch.from_numpy(sd.multi_point_features(sd.MultiPoint(local), space))
    return local, sd.point_features(local, dtype=torch.get_default_dtype())


def keeps_starting(stored: int, batch_size: int) -> bool:
    """The sampler's rule (module docstring): a new episode starts only while the batch holds fewer than
    ``batch_size`` transitions; the running ones always finish.

    >>> keeps_starting(8191, 8192), keeps_starting(8192, 8192)
    (True, False)
    """
    return stored < batch_size


def pool_size(envs: int, num_envs: int, stored: int, started: int, ended: int, threshold: int, most: int) -> int:
    """How many designs a new pool of a point makes (module docstring, "Design pools").

    ``envs`` of the ``num_envs`` environments are at the point; the batch holds ``stored`` transitions of
    ``started`` episodes, ``ended`` of which have ended; its threshold is ``threshold``; ``most`` caps the pool
    (``cfg.design_pool``). Before any episode has ended it is ``envs``: one design per environment. Afterwards it
    is the point's share (``envs / num_envs``) of the transitions the batch still needs, over the transitions per
    episode so far (each running episode counted as half done), rounded up, between 1 and ``most``.

    >>> pool_size(32, 32, 0, 0, 0, 8192, 128), pool_size(32, 32, 2400, 232, 200, 8192, 128)
    (32, 128)
    >>> pool_size(4, 32, 2400, 232, 200, 8192, 128), pool_size(32, 32, 8000, 432, 400, 8192, 128)
    (66, 10)
    """
    envs = check_int(envs, "envs", low=0)
    num_envs = check_int(num_envs, "num_envs", low=max(envs, 1))
    stored, started = check_int(stored, "stored", low=0), check_int(started, "started", low=0)
    ended = check_int(ended, "ended", low=0, high=started)
    threshold, most = check_int(threshold, "threshold", low=1), check_int(most, "most", low=1)
    if not ended:
        return max(1, min(envs, most))
    per_episode = stored / (ended + (started - ended) / 2)
    need = envs * max(threshold - stored, 0) / (num_envs * per_episode)
    return max(1, min(math.ceil(need), most))


def pack_tensors(tensors: dict[int, torch.Tensor]) -> tuple[np.ndarray, np.ndarray, list[torch.Tensor]]:
    """``tensors`` as a few arrays, to pickle fast (pickling one small tensor costs about 0.1 ms, a rollout batch
    holds thousands): the keys in order, each key's kind (its tensor's dtype and trailing shape, numbered in order of
    first appearance) and first-axis length, and per kind its tensors concatenated. :func:`unpack_tensors` inverts it.

    >>> packed = pack_tensors({4: torch.tensor([1, 2]), 7: torch.zeros(1, 6), 9: torch.tensor([3])})
    >>> [a.tolist() for a in packed[:2]], [tuple(t.shape) for t in packed[2]]
    ([[4, 7, 9], [[0, 2], [1, 1], [0, 1]]], [(3,), (1, 6)])
    >>> {k: v.tolist() for k, v in unpack_tensors(packed).items()}
    {4: [1, 2], 7: [[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]], 9: [3]}
    """
    number: dict[tuple, int] = {}
    members: list[list[torch.Tensor]] = []
    index = np.empty((len(tensors), 2), dtype=np.int64)
    for i, t in enumerate(tensors.values()):
        j = number.setdefault((t.dtype, tuple(t.shape[1:])), len(number))
        if j == len(members):
            members.append([])
        members[j].append(t)
        index[i] = j, len(t)
    return np.fromiter(tensors, dtype=np.int64, count=len(tensors)), index, [torch.cat(ts) for ts in members]


def unpack_tensors(packed: tuple[np.ndarray, np.ndarray, list[torch.Tensor]]) -> dict[int, torch.Tensor]:
    """The dict of tensors that :func:`pack_tensors` packed, in its order; each a view of its kind's tensor, so a
    batch unpacked holds one storage per kind."""
    keys, index, cats = packed
    parts = [iter(torch.split(cat, index[index[:, 0] == j, 1].tolist())) for j, cat in enumerate(cats)]
    return {k: next(parts[j]) for k, j in zip(keys.tolist(), index[:, 0].tolist())}


@dataclass
class Episode:
    """A finished episode: its return (the sum of control rewards), control steps, design and how it ended."""

    ret: float
    length: int
    design: sd.DesignGraph
    terminated: bool


@dataclass
class RolloutBatch:
    """One PPO batch, transitions in creation order (a transition's successor always comes after it).

    Attributes
    ----------
    states : PolicyInput
        ``N`` states; ``states.stage`` tells the kind of each transition.
    actions : Tensor ``(N, max_nodes)``
        Control actions as sampled (before clipping to ``[-1, 1]``); zero rows for design transitions.
    design_actions : dict of int to Tensor
        Per-node design actions of design transitions (skeleton ``(N_i,)``, attributes: the raw sample
        ``(N_i, 6)``).
    designs : dict of int to DesignGraph
        The design a design transition acted on.
    log_prob : Tensor ``(N,)``
        Log-probability of what was sampled, per transition (summed over the design's nodes).
    rewards : ndarray ``(N,)``
    next_index : ndarray ``(N,)``
        The episode's next transition, ``-1`` at the episode's (or the batch's) end.
    terminated : ndarray bool ``(N,)``
        Ended by termination: no bootstrap.
    bootstrap_index : ndarray ``(M,)`` and bootstrap_states : PolicyInput
        Transitions ended by truncation (the time limit), and the states to bootstrap them from.
    episodes : list of Episode
        The batch's episodes, every one complete.
    built : list of DesignGraph
        Every design built in the batch (one per episode).
    point : Point
        The batch's point, as the maps take it (:func:`local_point`); of a mixed batch, its first part's.
    env_steps, design_steps : int
    mix : tuple of (Point, int, int)
        A mixed batch (:meth:`grouped`): each part's point, transitions and episodes, in order; ``()`` when every
        transition is at :attr:`point`.
    """

    states: PolicyInput
    actions: torch.Tensor
    design_actions: dict[int, torch.Tensor]
    designs: dict[int, sd.DesignGraph]
    log_prob: torch.Tensor
    rewards: np.ndarray
    next_index: np.ndarray
    terminated: np.ndarray
    bootstrap_index: np.ndarray
    bootstrap_states: PolicyInput
    episodes: list[Episode]
    built: list[sd.DesignGraph]
    point: sd.Point
    env_steps: int
    design_steps: int
    mix: tuple[tuple[sd.Point, int, int], ...] = ()

    def __len__(self) -> int:
        return len(self.rewards)

    def __getstate__(self) -> dict:
        """Pickled (to and from rollout workers) with the points as :func:`symdesign.point_to_dict` and the design
        actions packed (:func:`pack_tensors`): pickling one small tensor costs about 0.1 ms, a batch holds thousands."""
        return {**self.__dict__, "point": sd.point_to_dict(self.point),
                "mix": [(sd.point_to_dict(p), n, e) for p, n, e in self.mix],
                "design_actions": pack_tensors(self.design_actions)}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update({**state, "point": sd.point_from_dict(state["point"]),
                              "mix": tuple((sd.point_from_dict(p), n, e) for p, n, e in state["mix"]),
                              "design_actions": unpack_tensors(state["design_actions"])})

    def transition_points(self) -> list[sd.Point]:
        """The point of each transition (the parts' points repeated; :attr:`point` throughout if not mixed)."""
        if not self.mix:
            return [self.point] * len(self)
        return [p for p, n, _ in self.mix for _ in range(n)]

    def episode_points(self) -> list[sd.Point]:
        """The point of each of :attr:`episodes`."""
        if not self.mix:
            return [self.point] * len(self.episodes)
        return [p for p, _, e in self.mix for _ in range(e)]

    @staticmethod
    def cat(parts: Sequence[RolloutBatch]) -> RolloutBatch:
        """One batch of several (e.g. the shares of rollout workers), in order: each part's transition indices
        shifted by the lengths of the parts before it. Parts under several points (or mixed parts) give a mixed
        batch, its transitions, episodes and designs grouped by point (:meth:`grouped`)."""
        if not parts:
            raise ValueError("parts must hold at least one RolloutBatch")
        if len(parts) == 1:
            return parts[0]
        offsets = np.cumsum([0] + [len(p) for p in parts[:-1]])
        designs, design_actions = {}, {}
        for p, o in zip(parts, offsets.tolist()):
            designs.update({i + o: D for i, D in p.designs.items()})
            design_actions.update({i + o: a for i, a in p.design_actions.items()})
        batch = RolloutBatch(
            states=PolicyInput.cat([p.states for p in parts]), actions=torch.cat([p.actions for p in parts]),
            design_actions=design_actions, designs=designs, log_prob=torch.cat([p.log_prob for p in parts]),
            rewards=np.concatenate([p.rewards for p in parts]),
            next_index=np.concatenate([np.where(p.next_index >= 0, p.next_index + o, -1)
                                       for p, o in zip(parts, offsets)]),
            terminated=np.concatenate([p.terminated for p in parts]),
            bootstrap_index=np.concatenate([p.bootstrap_index + o for p, o in zip(parts, offsets)]),
            bootstrap_states=PolicyInput.cat([p.bootstrap_states for p in parts]),
            episodes=[e for p in parts for e in p.episodes], built=[D for p in parts for D in p.built],
            point=parts[0].point, env_steps=sum(p.env_steps for p in parts),
            design_steps=sum(p.design_steps for p in parts))
        if all(not p.mix and p.point == parts[0].point for p in parts):
            return batch
        return batch.grouped([q for p in parts for q in p.transition_points()],
                             [q for p in parts for q in p.episode_points()],
                             [q for p in parts for q in p.episode_points()])  # a part's built designs: as its episodes

    def grouped(self, transition_points: Sequence[sd.Point], episode_points: Sequence[sd.Point],
                built_points: Sequence[sd.Point]) -> RolloutBatch:
        """This batch with its transitions, episodes and built designs reordered into one contiguous part per point
        (in order of first appearance in ``transition_points``), each part in its original order, and :attr:`mix`
        set; the arguments give each transition's, episode's and built design's point. One point gives the batch
        unmixed.

        An episode's transitions share its point, so a transition's successor still comes after it, and
        :attr:`next_index`, :attr:`bootstrap_index` and the keys of :attr:`designs` are renumbered to match.
        """
        for name, given, want in [("transition_points", transition_points, len(self)),
                                  ("episode_points", episode_points, len(self.episodes)),
                                  ("built_points", built_points, len(self.built))]:
            if len(given) != want:
                raise ValueError(f"{name} must give {want} points (one per item of the batch), got {len(given)}")
        order = list(dict.fromkeys(transition_points))
        if len(order) == 1:
            return replace(self, point=order[0], mix=())
        key = {p: i for i, p in enumerate(order)}
        t = np.array([key[p] for p in transition_points], dtype=np.int64)
        e = np.array([key[p] for p in episode_points], dtype=np.int64)
        perm = np.argsort(t, kind="stable")
        new = np.empty_like(perm)
        new[perm] = np.arange(len(perm))  # old index -> new index
        moved = self.next_index[perm]
        ep = np.argsort(e, kind="stable").tolist()
        bp = np.argsort([key[p] for p in built_points], kind="stable").tolist()
        index = torch.from_numpy(perm)
        return RolloutBatch(
            states=self.states[index], actions=self.actions[index],
            design_actions={int(new[i]): a for i, a in self.design_actions.items()},
            designs={int(new[i]): D for i, D in self.designs.items()}, log_prob=self.log_prob[index],
            rewards=self.rewards[perm], next_index=np.where(moved >= 0, new[np.maximum(moved, 0)], -1),
            terminated=self.terminated[perm], bootstrap_index=new[self.bootstrap_index],
            bootstrap_states=self.bootstrap_states, episodes=[self.episodes[i] for i in ep],
            built=[self.built[i] for i in bp], point=order[0], env_steps=self.env_steps,
            design_steps=self.design_steps,
            mix=tuple((p, int((t == j).sum()), int((e == j).sum())) for j, p in enumerate(order)))


@dataclass
class _TransitionBuffer:
    """The transitions of a batch being collected, appended in creation order (:meth:`Sampler._finish` packs them
    into a :class:`RolloutBatch`)."""

    states: list[PolicyInput] = field(default_factory=list)
    actions: list[torch.Tensor] = field(default_factory=list)
    log_prob: list[torch.Tensor] = field(default_factory=list)
    rewards: list[np.ndarray] = field(default_factory=list)
    design_actions: dict[int, torch.Tensor] = field(default_factory=dict)
    designs: dict[int, sd.DesignGraph] = field(default_factory=dict)
    links: list[np.ndarray] = field(default_factory=list)  # (k, 2) pairs (transition, its successor)
    terminated: list[int] = field(default_factory=list)
    bootstrap_index: list[int] = field(default_factory=list)
    bootstrap_states: list[PolicyInput] = field(default_factory=list)
    built: list[sd.DesignGraph] = field(default_factory=list)
    built_point: list[int] = field(default_factory=list)  # the point (of _EnvPoints.local) of each built design
    point: list[np.ndarray] = field(default_factory=list)  # the point of each transition, as appended
    count: int = 0

    def add(self, states: PolicyInput, actions: torch.Tensor, log_prob: torch.Tensor, rewards: np.ndarray,
            point: int | np.ndarray) -> np.ndarray:
        index = np.arange(self.count, self.count + len(states))
        self.point.append(np.broadcast_to(np.asarray(point, dtype=np.int64), index.shape))
        self.states.append(states)
        self.actions.append(actions)
        self.log_prob.append(log_prob)
        self.rewards.append(rewards)
        self.count += len(states)
        return index


@dataclass
class _DesignPool:
    """Designs made together: per design step, the states, log-probs, designs acted on and actions of all of them
    (step-major: row ``t * size + i`` is design ``i``'s step ``t``), and the finished designs."""

    size: int
    states: list[PolicyInput] = field(default_factory=list)
    log_prob: list[torch.Tensor] = field(default_factory=list)
    before: list[sd.DesignGraph] = field(default_factory=list)
    actions: list[torch.Tensor] = field(default_factory=list)
    final: list[sd.DesignGraph] = field(default_factory=list)
    all_states: PolicyInput | None = None
    all_log_prob: torch.Tensor | None = None
    next: int = 0


@dataclass
class _EnvPoints:
    """The points of a batch's environments: the distinct local points (:func:`local_point`, in order of first
    appearance), their policy inputs (:func:`point_input`), each environment's index into them, its input row, and
    how many environments each point has."""

    local: list[sd.Point]
    vec: list[torch.Tensor]
    env: np.ndarray
    env_vec: torch.Tensor
    counts: np.ndarray

    @staticmethod
    def of(point: sd.Point | sd.MultiPoint | Sequence[sd.Point | sd.MultiPoint], num_envs: int,
           space: sd.SymmetrySpace) -> _EnvPoints:
        given = [point] * num_envs if not isinstance(point, Sequence) else list(point)
        if len(given) != num_envs:
            raise ValueError(f"point must be one point or one per environment ({num_envs}), got {len(given)} points")
        inputs = {p: point_input(p, space) for p in dict.fromkeys(given)}  # once per distinct point
        local = dict(inputs.values())  # local point -> its features, in order of first appearance
        ns = sorted({sd.point_endpoints(p)[0].group.n for p in local})
        if len(ns) > 1:
            raise ValueError(f"the points of one batch must share one n (the environments are made for one), got "
                             f"n in {ns}; collect each n's points as a batch of its own")
        key = {p: j for j, p in enumerate(local)}
        env = np.array([key[inputs[p][0]] for p in given], dtype=np.int64)
        vec = list(local.values())
        env_vec = vec[0] if len(vec) == 1 else torch.stack([vec[j] for j in env.tolist()])
        return _EnvPoints(list(local), vec, env, env_vec, np.bincount(env, minlength=len(vec)))


class Sampler:
    """Runs the design MDP of ``cfg.task`` with ``agent`` on ``num_envs`` environments (module docstring).

    Parameters
    ----------
    cfg : TrainConfig
    agent : Agent
    num_envs, batch_size : int, optional
        Default ``cfg.num_envs`` and ``cfg.batch_size``; a rollout worker runs its slice and share
        (:mod:`sard.workers`).
    make_env : callable, optional
        ``make_env(designs, **kwargs)`` builds the vectorised env (default :class:`~sard.vec_env.SardVectorEnv` of
        ``cfg.task``; the keyword arguments are ``max_nodes``, ``max_episode_steps`` and, control only,
        ``config``). Its ``step`` takes ``active``, the environments to step.

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=60, minibatch_size=60, max_episode_steps=20)
    >>> sampler = Sampler(cfg, make_agent(cfg))
    >>> batch = sampler.collect(sd.Dihedral(4).trivial, seed=0); sampler.close()
    >>> len(batch) >= 60, len(batch) == batch.env_steps + batch.design_steps, len(batch.episodes) == len(batch.built)
    (True, True, True)
    """

    def __init__(self, cfg: TrainConfig, agent: Agent, num_envs: int | None = None, batch_size: int | None = None,
                 make_env: Callable[..., SardVectorEnv] | None = None) -> None:
        self.cfg, self.agent = cfg, agent
        self.num_envs = cfg.num_envs if num_envs is None else check_int(num_envs, "num_envs", low=1)
        self.batch_size = cfg.batch_size if batch_size is None else check_int(batch_size, "batch_size",
                                                                                            low=1)
        self.make_env = make_env
        self.space = cfg.space()
        self.venv: SardVectorEnv | None = None
        self._slots = np.zeros((self.num_envs, cfg.max_nodes + 1, 2), dtype=np.float32)
        self._designs: list[sd.DesignGraph] = []
        self._pools: dict[int, _DesignPool] = {}  # per point of the batch (_EnvPoints.local), its current pool
        self.fixed = cfg.fixed_robot()

    def _design_pool(self, point: sd.Point, point_vec: torch.Tensor, k: int) -> _DesignPool:
        """Design ``k`` robots at once (one batched forward per design step), to be handed out to episodes."""
        cfg, agent = self.cfg, self.agent
        designs = [initial_design(sd.point_endpoints(point)[0].group.n) for _ in range(k)]
        pool = _DesignPool(size=k)
        for t in range(cfg.skeleton_steps + 1):
            stage = EpisodeStage.SKELETON if t < cfg.skeleton_steps else EpisodeStage.ATTRIBUTE
            st = design_states(designs, stage, point_vec, cfg.max_nodes, agent.global_dim)
            if stage == EpisodeStage.SKELETON:
                mask = torch.from_numpy(np.concatenate(
                    [sd.skeleton_action_mask(D, cfg.max_depth, cfg.max_children) for D in designs]))
                dd = agent.design_distributions(st, designs, point, mask, check=False)
                action = dd.skeleton.sample()
                log_prob = dd.batch.sum_per_design(dd.skeleton.log_prob(action))
                applied = apply_symmetric_skeletons(designs, action, dd.skeleton.batch, cfg.max_depth,
                                                    cfg.max_children)
            else:
                dd = agent.design_distributions(st, designs, point, check=False)
                action = dd.attributes.sample()
                log_prob = dd.batch.sum_per_design(dd.attributes.log_prob(action))
                applied = []
                for D, attrs in zip(designs, dd.split(squash_attributes(dd.attributes.apply(action)))):
                    E = D.copy()
                    E.set_attributes(scalars=attrs[:, :3].double().numpy(), vectors=attrs[:, 3:].double().numpy())
                    applied.append(E)
            pool.states.append(st)
            pool.log_prob.append(log_prob)
            pool.before.extend(designs)
            pool.actions.extend(dd.split(action))
            designs = applied
        pool.final = designs
        pool.all_states = PolicyInput.cat(pool.states)
        pool.all_log_prob = torch.cat(pool.log_prob)
        return pool

    def _assign(self, envs: Sequence[int], points: _EnvPoints, buf: _TransitionBuffer, last: np.ndarray,
                ended: int, threshold: int) -> list[sd.DesignGraph]:
        """Give each of ``envs`` the next design of its point's pool (designing a new pool of that point when it runs
        out, :func:`pool_size`; ``ended``: the batch's episodes that have ended) and store that design's
        transitions; returns the designs."""
        out = []
        steps = self.cfg.skeleton_steps + 1
        for b in envs:
            j = int(points.env[b])
            if self.fixed is not None:  # control only: the given design, no design transitions
                D = self.fixed.design
                last[b] = -1
            else:
                pool = self._pools.get(j)
                if pool is None or pool.next == pool.size:
                    k = pool_size(int(points.counts[j]), self.num_envs, buf.count, len(buf.built), ended, threshold,
                                  self.cfg.design_pool)
                    pool = self._pools[j] = self._design_pool(points.local[j], points.vec[j], k)
                i = pool.next
                pool.next += 1
                rows = torch.arange(steps) * pool.size + i
                index = buf.add(pool.all_states[rows], torch.zeros(steps, self.cfg.max_nodes),
                                pool.all_log_prob[rows], np.zeros(steps), j)
                for t, r in zip(index.tolist(), rows.tolist()):
                    buf.designs[t], buf.design_actions[t] = pool.before[r], pool.actions[r]
                buf.links.append(np.stack([index[:-1], index[1:]], axis=1))
                last[b] = index[-1]
                D = pool.final[i]
            buf.built.append(D)
            buf.built_point.append(j)
            self._slots[b] = 0.0
            self._slots[b, : len(D) + 1] = slot_directions(D)
            out.append(D)
        return out

    def _make_venv(self) -> SardVectorEnv:
        cfg = self.cfg
        kwargs: dict = {"max_nodes": cfg.max_nodes, "max_episode_steps": cfg.max_episode_steps}
        if self.fixed is not None:
            kwargs["config"] = TaskConfig(bounds=self.fixed.bounds, build=self.fixed.config)
        if self.make_env is not None:
            return self.make_env(self._designs, **kwargs)
        return SardVectorEnv(cfg.task, self._designs, **kwargs)

    def collect(self, point: sd.Point | Sequence[sd.Point], seed: int | Sequence[int],
                batch_size: int | None = None) -> RolloutBatch:
        """Collect one batch under symmetry ``point`` (a point of ``cfg.space()``, :func:`point_input`), or under
        one point per environment (a sequence of ``num_envs`` points, all of one ``n``: a mixed batch, e.g. the
        search's :meth:`~symdesign.search.SymmetrySearch.assign`). ``seed`` seeds the environments' resets (with
        torch's global generator, seeded by the caller, it makes the batch reproducible). ``batch_size`` (default
        the sampler's) is the batch's transition threshold.

        An environment's episodes are all at its point, its designs made by the design policy at that point (a pool
        of ``num_envs`` designs per point). The environments step together and share the one threshold, so a mixed
        batch overshoots it as a one-point batch does, and each point's share of the transitions follows its share
        of the environments. A mixed batch comes back grouped by point (:meth:`RolloutBatch.grouped`); ``num_envs``
        copies of one point give exactly the batch of that point.

        Returns
        -------
        RolloutBatch
        """
        cfg = self.cfg
        B = self.num_envs
        threshold = self.batch_size if batch_size is None else check_int(batch_size, "batch_size", low=1)
        points = _EnvPoints.of(point, B, self.space)
        seeds = [int(s) for s in np.random.SeedSequence(seed).generate_state(B)]
        buf = _TransitionBuffer()
        last = np.full(B, -1, dtype=np.int64)  # each env's latest transition, whose successor comes next
        running = np.ones(B, dtype=bool)  # the environments whose episode has not ended yet
        episodes: list[Episode] = []
        episode_point: list[int] = []
        ep_ret, ep_len = np.zeros(B), np.zeros(B, dtype=np.int64)
        env_steps = 0
        point_vec = points.env_vec
        with torch.no_grad():
            self._pools = {}  # designs come from the current policy and point only
            previous, self._designs = self._designs, self._assign(range(B), points, buf, last, 0, threshold)
            if self.venv is not None and previous[0].n != self._designs[0].n:
                self.close()  # several n: this batch's designs have another n than the environments'
            if self.venv is None:
                self.venv = self._make_venv()
                obs, _ = self.venv.reset(seed=seeds)
            else:
                obs, _ = self.venv.reset(seed=seeds, options={"designs": self._designs})
            while running.any():
                rows = torch.from_numpy(running)
                st = control_states(obs, self._slots, point_vec)[rows]
                dist = self.agent.control(st)
                action = dist.sample()
                log_prob = (dist.log_prob(action) * st.mask[:, 1:]).sum(1)
                actions = np.zeros((B, cfg.max_nodes), dtype=np.float32)
                actions[running] = action.clamp(-1.0, 1.0).numpy()
                obs, reward, terminated, truncated, _ = self.venv.step(actions, active=running)
                live = np.flatnonzero(running)
                index = np.full(B, -1, dtype=np.int64)
                index[live] = buf.add(st, action, log_prob, reward[live].astype(np.float64), points.env[live])
                buf.links.append(np.stack([last[live], index[live]], axis=1))
                last[live] = index[live]
                env_steps += len(live)
                ep_ret[live] += reward[live]
                ep_len[live] += 1
                done = (terminated | truncated) & running
                if not done.any():
                    continue
                ended = np.flatnonzero(done)
                buf.terminated.extend(index[terminated & running].tolist())
                cut = truncated & ~terminated & running
                if cut.any():
                    buf.bootstrap_index.extend(index[cut].tolist())
                    buf.bootstrap_states.append(control_states(obs, self._slots, point_vec)[torch.from_numpy(cut)])
                for b in ended:
                    episodes.append(Episode(float(ep_ret[b]), int(ep_len[b]), self._designs[b], bool(terminated[b])))
                    episode_point.append(int(points.env[b]))
                ep_ret[ended], ep_len[ended] = 0.0, 0
                last[ended] = -1
                if not keeps_starting(buf.count, threshold):
                    running[ended] = False  # the rule: no new episode; the env idles until the batch ends
                    continue
                new = self._assign(ended.tolist(), points, buf, last, len(episodes), threshold)
                swap: list[sd.DesignGraph | None] = [None] * B
                reset = np.zeros(B, dtype=bool)
                reset[ended] = True
                for b, D in zip(ended, new):
                    self._designs[b] = swap[b] = D
                obs, _ = self.venv.reset(options={"designs": swap, "reset_mask": reset})
            buf.bootstrap_states.append(st[:0])  # the bootstrap states' layout where no episode was truncated
        batch = self._finish(buf, episodes, points.local[0], env_steps)
        if len(points.local) == 1:
            return batch
        at = points.local
        return batch.grouped([at[j] for j in np.concatenate(buf.point).tolist()], [at[j] for j in episode_point],
                             [at[j] for j in buf.built_point])

    def _finish(self, buf: _TransitionBuffer, episodes: list[Episode], point: sd.Point, env_steps: int,
                ) -> RolloutBatch:
        N = buf.count
        next_index = np.full(N, -1, dtype=np.int64)
        links = np.concatenate(buf.links)
        links = links[links[:, 0] >= 0]
        next_index[links[:, 0]] = links[:, 1]
        terminated = np.zeros(N, dtype=bool)
        terminated[buf.terminated] = True
        return RolloutBatch(
            states=PolicyInput.cat(buf.states), actions=torch.cat(buf.actions), design_actions=buf.design_actions,
            designs=buf.designs, log_prob=torch.cat(buf.log_prob), rewards=np.concatenate(buf.rewards),
            next_index=next_index, terminated=terminated, bootstrap_index=np.array(buf.bootstrap_index, dtype=np.int64),
            bootstrap_states=PolicyInput.cat(buf.bootstrap_states), episodes=episodes, built=buf.built, point=point,
            env_steps=env_steps, design_steps=N - env_steps,
        )

    def close(self) -> None:
        """Close the environments."""
        if self.venv is not None:
            self.venv.close()
            self.venv = None


def split(total: int, parts: int) -> list[int]:
    """``total`` in ``parts`` near-equal shares, the larger first.

    >>> split(32, 2), split(10, 3)
    ([16, 16], [4, 3, 3])
    """
    total, parts = check_int(total, "total", low=0), check_int(parts, "parts", low=1)
    q, r = divmod(total, parts)
    return [q + (i < r) for i in range(parts)]


def points_message(point: sd.Point | Sequence[sd.Point]) -> dict[str, object] | list[dict[str, object]]:
    """A batch's point, or its points one per environment, as they travel to rollout workers
    (:func:`symdesign.point_to_dict`; :meth:`RolloutWorker.collect` reads them back).

    >>> G = sd.Dihedral(4); points_message(G.trivial) == sd.point_to_dict(G.trivial)
    True
    >>> len(points_message([G.trivial, G.subgroup("K_0")]))
    2
    """
    if isinstance(point, Sequence):
        return [sd.point_to_dict(p) for p in point]
    return sd.point_to_dict(point)


def worker_seeds(seed: int, workers: int) -> list[tuple[int, int]]:
    """Per worker, the torch seed of its sampling and the seed of its environments' resets.

    >>> a = worker_seeds(7, 2); a == worker_seeds(7, 2), len(set(a))
    (True, 2)
    """
    states = [np.random.SeedSequence([check_int(seed, "seed", low=0), i, workers]).generate_state(2)
              for i in range(check_int(workers, "workers", low=1))]
    return [(int(s[0]), int(s[1])) for s in states]


class RolloutWorker:
    """Worker ``index`` of ``workers``: a :class:`~sard.sampler.Sampler` on its slice of the environments, with
    ``agent`` (its own copy, except in the learner's process).

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=40, minibatch_size=40, max_episode_steps=10)
    >>> w = RolloutWorker(cfg, make_agent(cfg), index=1, workers=2)
    >>> batch = w.collect(None, sd.point_to_dict(sd.Dihedral(4).trivial), seed=0); w.close()
    >>> len(batch) >= 20, w.sampler.num_envs
    (True, 1)
    """

    def __init__(self, cfg: TrainConfig, agent: Agent, index: int, workers: int) -> None:
        self.workers = check_int(workers, "workers", low=1)
        self.index = check_int(index, "index", low=0, high=self.workers - 1)
        if cfg.num_envs < self.workers:
            raise ValueError(f"workers ({self.workers}) must be <= num_envs ({cfg.num_envs}): each worker steps at "
                             f"least one environment")
        self.sampler = Sampler(cfg, agent, num_envs=split(cfg.num_envs, self.workers)[self.index],
                               batch_size=split(cfg.batch_size, self.workers)[self.index])

    def collect(self, weights: dict[str, torch.Tensor] | None, point: dict[str, object] | list[dict[str, object]],
                seed: int, batch_size: int | None = None) -> RolloutBatch:
        """Load ``weights`` (a state dict; ``None`` keeps the agent's) and collect this worker's share under
        ``point`` (a :func:`symdesign.point_to_dict`, or a list of one per environment of the whole sampler,
        ``cfg.num_envs``, of which this worker takes its slice: :func:`points_message`) for the iteration seed
        ``seed``; ``batch_size`` (default ``cfg.batch_size``) is the whole batch's, of which this worker collects its
        :func:`split` share. It samples with one torch thread wherever it runs (a worker process, a Ray actor or the
        learner's process), so that a worker's batch does not depend on the caller's thread count."""
        if weights is not None:
            self.sampler.agent.load_state_dict(weights)
        torch_seed, env_seed = worker_seeds(seed, self.workers)[self.index]
        if isinstance(point, dict):
            where: sd.Point | list[sd.Point] = sd.point_from_dict(point)
        else:
            if len(point) != self.sampler.cfg.num_envs:
                raise ValueError(f"point must be one point or one per environment (cfg.num_envs = "
                                 f"{self.sampler.cfg.num_envs}), got {len(point)}")
            start = sum(split(self.sampler.cfg.num_envs, self.workers)[:self.index])
            where = [sd.point_from_dict(p) for p in point[start:start + self.sampler.num_envs]]
        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            with torch.random.fork_rng(devices=[]):
                torch.manual_seed(torch_seed)
                share = None if batch_size is None else split(batch_size, self.workers)[self.index]
                return self.sampler.collect(where, env_seed, share)
        finally:
            torch.set_num_threads(threads)

    def close(self) -> None:
        """Close the environments."""
        self.sampler.close()
