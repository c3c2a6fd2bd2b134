"""The one configuration of a training run (:class:`TrainConfig`), its two presets and its TOML file format.

:meth:`TrainConfig.paper` holds the paper's Table 5 values (a full run: 50M steps, batch 50,000, minibatch 2,048,
10 epochs, learning rates 5e-5 / 3e-4); :meth:`TrainConfig.cpu` (also the plain ``TrainConfig()``) is the small
default that trains SARD on a 2-core laptop CPU in about ten minutes: 600,000 steps, 32 environments, batches of
8,192 transitions, minibatches of 2,048, 2 epochs, episodes of 200 steps (so every environment's first episode
finishes inside a batch), gamma 0.99, learning rates 3e-4 / 1e-3; the networks are Table 5's in both presets.

A run saves its configuration as ``config.toml`` (:func:`save_toml`); :func:`load_toml` reads one back, and a
hand-written file may set any subset of the fields on top of a preset (``preset = "paper"`` or ``"cpu"``, default
``"cpu"``).

**Validation.** Every field is checked up front, when the configuration is built, with the validators of
:mod:`symdesign.validation`: a wrong type is a ``TypeError`` and a wrong value a ``ValueError``, each naming the
field (``TrainConfig.<field>``). Numbers are never bools (``gamma = true`` is refused); numpy integer and float
scalars are accepted and stored as Python numbers; ``symmetry = "fixed:<name>"`` is stored under the point's own
name (``"fixed: K_0"`` becomes ``"fixed:K_0"``). The design space is bounded before anything is allocated: ``n <=
64``, ``K <= 100``, ``max_depth`` and ``max_children <= 64``, and at most 1,024 nodes per design
(:attr:`TrainConfig.max_nodes`; observations are padded to it). ``seed`` is at most ``2**63 - 1`` (torch's
largest), the initial log standard deviations lie in ``[-20, 20]`` (their variances stay finite in float32), and
``worker_timeout`` in ``(0, 1e6]`` seconds. Files (a ``design`` JSON, a TOML file) are read only if they are regular
files of at most 16 MiB (a directory, a FIFO or ``/dev/zero`` is refused, naming the file), and every error of a
TOML file names it.

**Several n** (``docs/multi-n.md``): ``n = [3, 4, 5]`` (a tuple of distinct values; one value is stored as that
int) makes one search over :class:`symdesign.MultiSymmetrySpace` (:meth:`TrainConfig.space`), each of whose points
fixes its ``n``. ``symmetry = "fixed:<name>"`` then takes a point's full name (``"fixed:Dih_4:K_0"``: one point,
the multi-n policy input); ``"none"`` and ``design`` need one ``n`` and are refused.

Examples
--------
>>> cfg = TrainConfig(task="PointNav", seed=3)
>>> TrainConfig.from_dict(cfg.to_dict()) == cfg
True
>>> TrainConfig(batch_size=-1)
Traceback (most recent call last):
...
ValueError: TrainConfig.batch_size must be an int >= 1, got -1
"""

from __future__ import annotations

import dataclasses
import json
import os
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import symdesign as sd
from symdesign.io import write_text_atomic
from symdesign.search import CANDIDATES, DIRECTIONS, ESTIMATORS, PRESETS, SPELLINGS
from symdesign.validation import check_int, check_real

from . import robots, tasks
from .mjcf_import import ImportedRobot, import_ant
from .rundir import read_bounded

__all__ = ["RESUME_MAY_CHANGE", "TrainConfig", "config_differences", "load_toml", "save_toml"]

_POSITIVE_INTS = ("K", "max_depth", "max_children", "skeleton_steps", "max_episode_steps", "num_envs",
                  "design_pool", "batch_size", "minibatch_size", "epochs", "workers", "timesteps", "evaluate_every",
                  "evaluation_episodes")
#: Upper bounds of the design and symmetry spaces (checked before either is built).
_INT_HIGH = {"n": 64, "K": 100, "max_depth": 64, "max_children": 64}
_MAX_NODES = 1024
_MAX_WIDTH = 4096
_MAX_WORKER_TIMEOUT = 1e6  # seconds (11.6 days); a timer cannot wait arbitrarily long
_POSITIVE_FLOATS = ("lr_policy", "lr_value", "max_grad_norm")
_UNIT_FLOATS = ("gamma", "gae_lambda", "epsilon")
_LOG_STDS = ("control_log_std", "attribute_log_std")
#: Bounds of the initial log standard deviations: exp(20)^2 (a variance) stays finite in float32.
_LOG_STD_RANGE = (-20.0, 20.0)
_MAX_SEED = 2**63 - 1  # torch.manual_seed's largest signed seed
#: The largest design JSON (``design``) or configuration file read, in bytes.
_MAX_FILE_BYTES = 1 << 24


@dataclass(frozen=True)
class TrainConfig:
    """Everything a training run depends on.

    Attributes
    ----------
    task : str
        A task short name of :data:`sard.tasks.TASKS` (``"LocomotionFlat"``, ...).
    timesteps : int
        The step budget: the run stops after the first iteration that reaches it. Counted are *all* stored
        transitions, control steps (one MuJoCo env step each, frame skip 4) and design steps (6 per episode), see
        :mod:`sard.train`.
    seed : int
        Seeds the networks, the environments, the minibatch order and the symmetry search.
    symmetry : str
        ``"search"`` (SARD), ``"fixed:<point name>"`` (e.g. ``"fixed:H_{2,0}"``) or ``"none"`` (the trivial group
        throughout: Transform2Act-like).
    search : str
        The search's preset (:data:`symdesign.search.PRESETS`, ``docs/search.md``): ``"duel"`` (the default:
        points compared under the same policy in shared batches, a move on evidence), ``"paper"`` (section 4.2),
        ``"published"`` (the published code's evaluations, counted in the budget), ``"trend"`` (the committed
        comparison's rule) or ``"greedy"``: the epsilon-greedy rule with the settings ``epsilon``, ``estimator``,
        ``trend_window``, ``evaluate_every`` and ``evaluation_episodes`` below, which apply to it only. Left empty
        it is ``"greedy"`` if one of those settings is given (a configuration from before presets, e.g. the
        committed runs' ``config.toml``, means what it meant) and ``"duel"`` otherwise.
    search_direction : str
        ``"any"`` (the default) or ``"up"``: the ``"duel"`` rule's challengers only higher in the lattice (an
        ablation: a prior toward more symmetry, which the paper avoids).
    search_horizon : int
        The iterations the search plans for (``"duel"``'s schedule); ``0`` (the default) is
        ``timesteps // batch_size`` when the run starts. A run extended later (``--timesteps``) keeps the horizon
        it started with: set it to plan for the final budget from the start.
    K, epsilon
        The symmetry space (``K`` midpoints per lattice edge) and the greedy rule's exploration rate.
    estimator : str
        ``search = "greedy"``: how the search values a point (:data:`symdesign.search.ESTIMATORS`,
        docs/search.md); empty (the default) is ``"trend"``, and a name given selects ``search = "greedy"`` when
        ``search`` is empty. ``"trend"`` costs no extra env steps and compares points on the common training
        trend, so a point valued while the policy was worse is not left behind; ``"latest"`` and ``"ema"`` are the
        paper's text; ``"neighbours"`` evaluates every candidate with fresh episodes (:mod:`sard.evaluation`),
        counted in the budget.
    candidates : str
        What the search chooses from (:data:`symdesign.search.CANDIDATES`): ``"neighbours"`` (the lattice
        neighbourhood, SARD), ``"subgroups"`` (every subgroup: the paper's unstructured ablation) or ``"points"``
        (every point of the K-midpoint space). For both, ``"neighbors"`` is accepted and stored as
        ``"neighbours"`` (:data:`symdesign.search.SPELLINGS`), so one method's runs compare alike.
    trend_window : int
        ``"trend"``: how many recent reports the trend's slope is fitted to (``>= 2``).
    evaluate_every, evaluation_episodes : int
        ``"neighbours"``: the candidates are evaluated every ``evaluate_every`` iterations, each with
        ``evaluation_episodes`` complete episodes of the current policy.
    n : int or tuple of int
        The design space's ``Dih_n`` (``n`` root slots). Several distinct values, e.g. ``(3, 4, 5)``: one search
        over all of them (:meth:`space`, the module docstring), starting at ``Dih_{n[0]}``'s trivial group; one
        policy is trained across them. :attr:`ns` is always the tuple.
    max_depth, max_children
        Limb depth and children limits.
    skeleton_steps : int
        Skeleton design steps per episode (the attribute stage is always one step).
    max_episode_steps : int
        Control steps after which an episode is truncated (bootstrapped).
    num_envs : int
        Environments stepped together by the sampler (one batched forward per step).
    design_pool : int
        The most designs the sampler makes in one batched pass of design forwards, per point (:mod:`sard.sampler`,
        "Design pools"): a pool holds the designs its point is expected to hand out in the rest of the batch, at
        most this many. Larger pools amortise the forwards' per-call cost (at 32 designs a pool cost 3.1 ms per
        design, at 128 1.8 ms, at 384 1.75 ms); designs left over at the batch's end are dropped.
    batch_size, minibatch_size, epochs, gamma, gae_lambda, clip, lr_policy, lr_value, max_grad_norm
        PPO with GAE.
    gnn, jsmlp : tuple of int
        The GraphConv widths and the joint-specialised MLP widths of every tower.
    control_log_std, attribute_log_std : float
        Initial log standard deviations of the Gaussian heads (learned, state-independent).
    threads : int
        ``torch.set_num_threads`` of the learner (the PPO update); 0: one per CPU core.
    backend, workers, ray_address
        Where the batch is sampled (:mod:`sard.workers`): ``backend = "local"`` runs ``workers`` rollout workers,
        in the learner's process if 1, else in as many local processes; ``"ray"`` runs ``workers`` Ray actors
        (:mod:`sard.ray_backend`, needs the ``cluster`` extra) on the cluster at ``ray_address`` (``""``: a local
        cluster started by ``ray.init()``). Each worker steps a slice of the ``num_envs`` environments
        (``workers <= num_envs``). A run is reproducible for a given seed and worker count; the local and the Ray
        backend give the same run.
    worker_timeout : float
        Seconds a rollout worker (a local process or a Ray actor) may take to answer one request, its share of a
        batch above all; one that takes longer is taken as hung, killed and replaced, and its share is collected
        again (:mod:`sard.workers`, "Worker failure"). The default, 600, is many times a share of the paper
        preset's batch on one slow core; raise it for larger batches on slower machines (at most 1e6).
    design : str
        ``""`` (default): the design policy designs every episode's robot. Otherwise control only on one given
        design (:meth:`fixed_robot`): ``"ant"`` for gymnasium's Ant (:func:`sard.import_ant`, built in its
        ``"cross"`` layout with its torso and struts), or the path of a design JSON (a
        :meth:`symdesign.DesignGraph.to_dict`, or a ``best_design.json`` holding one under ``"design"``), built
        with the default bounds and layout. Every episode then uses that design, no design steps are taken, the
        design heads stay unused, and ``symmetry`` must be ``"none"``; the design must have ``n`` root slots and at
        most :attr:`max_nodes` nodes.
    """

    task: str = "LocomotionFlat"
    timesteps: int = 600_000
    seed: int = 0
    symmetry: str = "search"
    search: str = ""
    search_direction: str = "any"
    search_horizon: int = 0
    K: int = 3
    epsilon: float = 0.01
    estimator: str = ""
    candidates: str = "neighbours"
    trend_window: int = 100
    evaluate_every: int = 1
    evaluation_episodes: int = 8
    n: int | tuple[int, ...] = 4
    max_depth: int = 3
    max_children: int = 1
    skeleton_steps: int = 5
    max_episode_steps: int = 200
    num_envs: int = 32
    design_pool: int = 128
    batch_size: int = 8192
    minibatch_size: int = 2048
    epochs: int = 2
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip: float = 0.2
    lr_policy: float = 3e-4
    lr_value: float = 1e-3
    max_grad_norm: float = 0.5
    gnn: tuple[int, ...] = (64, 64, 64)
    jsmlp: tuple[int, ...] = (128, 128)
    control_log_std: float = -0.5
    attribute_log_std: float = -0.5
    threads: int = 0
    design: str = ""
    backend: str = "local"
    workers: int = 2
    ray_address: str = ""
    worker_timeout: float = 600.0

    def __post_init__(self) -> None:
        for name, value in _checked_fields(self).items():
            object.__setattr__(self, name, value)
        greedy = [name for name in GREEDY_FIELDS if getattr(self, name) != _DEFAULTS[name]]
        if not self.search:
            object.__setattr__(self, "search", "greedy" if greedy else "duel")
        if self.search not in PRESETS:
            raise ValueError(f"TrainConfig.search must be one of {sorted(PRESETS)} (or empty), got {self.search!r}")
        if self.search_direction != "any" and self.search != "duel":
            raise ValueError(f"TrainConfig.search_direction applies to search = 'duel', not {self.search!r}")
        if greedy and self.search != "greedy":
            raise ValueError(f"TrainConfig.{greedy[0]} applies to search = 'greedy' (the epsilon-greedy rule with "
                             f"these settings); search = {self.search!r} fixes its own")
        if self.minibatch_size > self.batch_size:
            raise ValueError(f"TrainConfig.minibatch_size ({self.minibatch_size}) must be <= batch_size "
                             f"({self.batch_size})")
        if self.max_nodes > _MAX_NODES:
            raise ValueError(f"TrainConfig: the design space (n = {self.n}, max_depth = {self.max_depth}, "
                             f"max_children = {self.max_children}) allows {self.max_nodes} nodes per design; at most "
                             f"{_MAX_NODES} are supported (observations are padded to max_nodes)")
        point = self.symmetry_point()  # validates symmetry against K and n
        if self.symmetry.startswith("fixed:"):
            object.__setattr__(self, "symmetry", f"fixed:{point.name}")
        if self.workers > self.num_envs:
            raise ValueError(f"TrainConfig.workers ({self.workers}) must be <= num_envs ({self.num_envs}): each "
                             f"worker steps at least one environment")
        if self.design:
            if self.symmetry != "none":
                raise ValueError(f"TrainConfig.design = {self.design!r} trains control only on a given design, which "
                                 f"needs symmetry = 'none', got {self.symmetry!r}")
            D = self.fixed_robot().design
            if D.n != self.n or len(D) > self.max_nodes:
                raise ValueError(f"TrainConfig.design {self.design!r} has n = {D.n} and {len(D)} nodes; it must fit "
                                 f"the design space (n = {self.n}, at most max_nodes = {self.max_nodes} nodes)")

    def fixed_robot(self) -> ImportedRobot | None:
        """The given design of a control-only run with its bounds and build config, ``None`` if ``design`` is empty.

        >>> r = TrainConfig(design="ant", symmetry="none").fixed_robot(); len(r.design), r.config.layout
        (8, 'cross')
        """
        if not self.design:
            return None
        if self.design == "ant":
            return import_ant()
        try:
            data = json.loads(read_bounded(self.design, _MAX_FILE_BYTES, "design file"))
        except FileNotFoundError:
            raise ValueError(f"TrainConfig.design must be '', 'ant' or the path of a design JSON file; "
                             f"{self.design!r} does not exist") from None
        except (OSError, ValueError, RecursionError) as exc:  # not a regular file, too large, not JSON, a NUL byte
            raise ValueError(f"TrainConfig.design: cannot read {self.design!r} as JSON ({type(exc).__name__}: "
                             f"{str(exc)[:200]})") from None
        if isinstance(data, dict) and isinstance(data.get("design"), dict):
            data = data["design"]
        try:
            design = sd.DesignGraph.from_dict(data)
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"TrainConfig.design: {self.design!r} holds no design graph ({type(exc).__name__}: "
                             f"{exc})") from None
        bounds, build = robots.AttributeBounds(), robots.BuildConfig()
        robots.limb_geometry(design, bounds, build)  # bounds check with named errors
        return ImportedRobot(design=design, bounds=bounds, config=build)

    @property
    def ns(self) -> tuple[int, ...]:
        """Every ``n`` of the design space: ``(n,)`` for one.

        >>> TrainConfig().ns, TrainConfig(n=[3, 4, 5]).ns
        ((4,), (3, 4, 5))
        """
        return (self.n,) if isinstance(self.n, int) else self.n

    def space(self) -> sd.SymmetrySpace:
        """The symmetry space ``(Dih_n, K)``; with several n, ``MultiSymmetrySpace(n, K)``.

        >>> TrainConfig().space(), TrainConfig(n=(3, 4, 5)).space()
        (SymmetrySpace(Dihedral(4), K=3), MultiSymmetrySpace(ns=(3, 4, 5), K=3))
        """
        if isinstance(self.n, int):
            return sd.SymmetrySpace(sd.Dihedral(self.n), K=self.K)
        return sd.MultiSymmetrySpace(self.n, K=self.K)

    def symmetry_point(self) -> sd.Point | None:
        """The fixed point of ``"fixed:<name>"`` / ``"none"`` (the trivial group), ``None`` for ``"search"``.

        >>> TrainConfig(symmetry="fixed:K_0").symmetry_point()
        K_0
        """
        if self.symmetry == "search":
            return None
        space = self.space()
        if self.symmetry == "none":
            if not isinstance(self.n, int):
                raise ValueError(f"TrainConfig.symmetry = 'none' is the trivial group of one n; with several n "
                                 f"(n = {self.n}) use 'search' or 'fixed:Dih_<n>:H_<n>'")
            return space.group.trivial
        if self.symmetry.startswith("fixed:"):
            name = self.symmetry[len("fixed:"):]
            try:
                return space.point(name)
            except (KeyError, ValueError, ZeroDivisionError) as exc:
                raise ValueError(f"TrainConfig.symmetry: unknown symmetry point {name!r} in {space.group.name} with "
                                 f"K = {self.K} ({exc})") from None
        raise ValueError(f"TrainConfig.symmetry must be 'search', 'fixed:<point name>' or 'none', got "
                         f"{self.symmetry!r}")

    @property
    def max_nodes(self) -> int:
        """The largest design the design space allows (the padding size of observations).

        >>> TrainConfig(n=4, max_depth=3, max_children=1).max_nodes, TrainConfig(n=(3, 5)).max_nodes
        (12, 15)
        """
        per_slot = sum(self.max_children ** d for d in range(self.max_depth))
        return max(self.ns) * per_slot

    @classmethod
    def paper(cls, **overrides: Any) -> TrainConfig:
        """The paper's Table 5 settings (a full run of 50M steps, episodes of 1,000 steps).

        >>> TrainConfig.paper().batch_size, TrainConfig.paper().lr_policy
        (50000, 5e-05)
        """
        values: dict[str, Any] = dict(timesteps=50_000_000, max_episode_steps=1000, num_envs=32, batch_size=50_000,
                                      minibatch_size=2048, epochs=10, gamma=0.995, gae_lambda=0.95, clip=0.2,
                                      lr_policy=5e-5, lr_value=3e-4, epsilon=0.01)
        values.update(overrides)
        return cls(**values)

    @classmethod
    def cpu(cls, **overrides: Any) -> TrainConfig:
        """The small CPU default (the plain ``TrainConfig()``). Its departures from the paper (:meth:`paper`), each
        for speed on a 2-core CPU (``docs/training.md``, "The CPU preset"): ``timesteps`` 600k (50M),
        ``max_episode_steps`` 200 (1,000: shorter episodes let every environment finish one inside a batch of
        8,192), ``batch_size`` 8,192 (50,000), ``epochs`` 2 (10), ``gamma`` 0.99 (0.995: matched to the shorter
        horizon), ``lr_policy`` / ``lr_value`` 3e-4 / 1e-3 (5e-5 / 3e-4: fewer, smaller updates). The task
        physics and episode rules are the paper's in both presets.

        >>> TrainConfig.cpu() == TrainConfig()
        True
        """
        departures: dict[str, Any] = dict(timesteps=600_000, max_episode_steps=200, batch_size=8192, epochs=2,
                                          gamma=0.99, lr_policy=3e-4, lr_value=1e-3)
        departures.update(overrides)
        return cls(**departures)

    def to_dict(self) -> dict[str, Any]:
        """The fields as a plain dict (tuples as lists), as saved in ``config.toml`` and checkpoints.

        >>> TrainConfig().to_dict()["gnn"]
        [64, 64, 64]
        """
        return {f.name: list(v) if isinstance(v := getattr(self, f.name), tuple) else v
                for f in dataclasses.fields(self)}

    @classmethod
    def from_dict(cls, data: dict[str, Any], preset: str = "cpu") -> TrainConfig:
        """A configuration from ``data`` (any subset of the fields) on top of a preset (``"cpu"`` or ``"paper"``).

        >>> TrainConfig.from_dict({"epochs": 3}, preset="paper").epochs
        3
        >>> TrainConfig.from_dict({"gamma": True})
        Traceback (most recent call last):
        ...
        TypeError: TrainConfig.gamma must be a real number, got True of type bool
        """
        if not isinstance(data, dict):
            raise TypeError(f"TrainConfig.from_dict: data must be a dict of fields, got {type(data).__name__}")
        names = {f.name for f in dataclasses.fields(cls)}
        bad_keys = [k for k in data if not isinstance(k, str)]
        if bad_keys:
            raise TypeError(f"TrainConfig.from_dict: the keys must be field names (str), got {bad_keys[:5]!r}")
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown configuration keys {unknown}; the keys are {sorted(names)}")
        values = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
        if "search" not in values and any(k in values for k in GREEDY_FIELDS):
            values["search"] = "greedy"  # a configuration from before presets (e.g. a committed run's)
        if preset == "paper":
            return cls.paper(**values)
        if preset == "cpu":
            return cls.cpu(**values)
        raise ValueError(f"preset must be 'cpu' or 'paper', got {preset!r}")


#: The settings of ``search = "greedy"`` (the epsilon-greedy rule); the named presets fix their own.
GREEDY_FIELDS = ("epsilon", "estimator", "trend_window", "evaluate_every", "evaluation_episodes")

_DEFAULTS = {f.name: f.default for f in dataclasses.fields(TrainConfig)}

#: The fields a resumed run may change: the budget, and where and how it runs (not what it computes).
RESUME_MAY_CHANGE = ("timesteps", "backend", "workers", "ray_address", "threads", "worker_timeout")

def config_differences(saved: TrainConfig, requested: TrainConfig, ignore: Sequence[str] = RESUME_MAY_CHANGE,
                       ) -> list[str]:
    """The fields where ``requested`` differs from ``saved``, each as ``"field: saved <value>, given <value>"``
    (``ignore``: the fields a resumed run may change).

    Examples
    --------
    >>> config_differences(TrainConfig(seed=1), TrainConfig(seed=2, timesteps=5))
    ['seed: saved 1, given 2']
    """
    return [f"{f.name}: saved {getattr(saved, f.name)!r}, given {getattr(requested, f.name)!r}"
            for f in dataclasses.fields(TrainConfig)
            if f.name not in ignore and getattr(saved, f.name) != getattr(requested, f.name)]


def _checked_fields(cfg: TrainConfig) -> dict[str, Any]:
    """Every field of ``cfg`` checked alone (type, range) and in its canonical Python type; raises naming the field."""
    out: dict[str, Any] = {}
    for name in ("task", "symmetry", "search", "search_direction", "estimator", "candidates", "design", "backend",
                 "ray_address"):
        if not isinstance(getattr(cfg, name), str):
            raise TypeError(f"TrainConfig.{name} must be a str, got {getattr(cfg, name)!r} of type "
                            f"{type(getattr(cfg, name)).__name__}")
    if cfg.task not in tasks.TASKS:
        raise ValueError(f"TrainConfig.task: unknown task {cfg.task!r}; the tasks are {sorted(tasks.TASKS)}")
    for name, choices in (("estimator", ESTIMATORS), ("candidates", CANDIDATES)):
        value = SPELLINGS.get(getattr(cfg, name), getattr(cfg, name))  # "neighbors" is "neighbours", stored so
        if name == "estimator" and value == "":  # not set: the greedy rule's default, "trend"
            out[name] = value
            continue
        if value not in choices:
            raise ValueError(f"TrainConfig.{name} must be one of {choices} ('neighbors' is accepted for "
                             f"'neighbours'), got {getattr(cfg, name)!r}")
        out[name] = value
    out["trend_window"] = check_int(cfg.trend_window, "TrainConfig.trend_window", low=2)
    if cfg.search_direction not in DIRECTIONS:
        raise ValueError(f"TrainConfig.search_direction must be one of {DIRECTIONS}, got {cfg.search_direction!r}")
    out["search_horizon"] = check_int(cfg.search_horizon, "TrainConfig.search_horizon (0: timesteps // batch_size)",
                                      low=0, high=10**9)
    if cfg.backend not in ("local", "ray"):
        raise ValueError(f"TrainConfig.backend must be 'local' or 'ray', got {cfg.backend!r}")
    out["threads"] = check_int(cfg.threads, "TrainConfig.threads (0: one per CPU core)", low=0)
    for name in _POSITIVE_INTS:
        out[name] = check_int(getattr(cfg, name), f"TrainConfig.{name}", low=1, high=_INT_HIGH.get(name))
    out["seed"] = check_int(cfg.seed, "TrainConfig.seed", low=0, high=_MAX_SEED)
    out["n"] = _checked_n(cfg.n)
    for name in _POSITIVE_FLOATS:
        out[name] = check_real(getattr(cfg, name), f"TrainConfig.{name}", low=0.0, low_open=True)
    for name in _UNIT_FLOATS:
        out[name] = check_real(getattr(cfg, name), f"TrainConfig.{name}", low=0.0, high=1.0)
    for name in _LOG_STDS:
        out[name] = check_real(getattr(cfg, name), f"TrainConfig.{name}", low=_LOG_STD_RANGE[0],
                               high=_LOG_STD_RANGE[1])
    out["worker_timeout"] = check_real(cfg.worker_timeout, "TrainConfig.worker_timeout (seconds)", low=0.0,
                                       high=_MAX_WORKER_TIMEOUT, low_open=True)
    out["clip"] = check_real(cfg.clip, "TrainConfig.clip", low=0.0, high=1.0, low_open=True, high_open=True)
    for name in ("gnn", "jsmlp"):
        widths = getattr(cfg, name)
        if not isinstance(widths, (tuple, list)) or not widths:
            raise TypeError(f"TrainConfig.{name} must be a non-empty tuple of ints >= 1, got {widths!r}")
        out[name] = tuple(check_int(w, f"TrainConfig.{name}[{k}]", low=1, high=_MAX_WIDTH)
                          for k, w in enumerate(widths))
    return out


def _checked_n(n: object) -> int | tuple[int, ...]:
    """``TrainConfig.n``: an int in ``[1, 64]``, or a non-empty tuple (or list) of distinct ones; one value as that
    int."""
    if isinstance(n, (tuple, list)):
        if not n:
            raise ValueError("TrainConfig.n must be an int or a non-empty tuple of distinct ints, got ()")
        ns = tuple(check_int(v, f"TrainConfig.n[{k}]", low=1, high=_INT_HIGH["n"]) for k, v in enumerate(n))
        if len(set(ns)) != len(ns):
            raise ValueError(f"TrainConfig.n must hold distinct values, got {ns}")
        return ns[0] if len(ns) == 1 else ns
    return check_int(n, "TrainConfig.n", low=1, high=_INT_HIGH["n"])


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {type(value).__name__} to TOML")


def save_toml(cfg: TrainConfig, path: str | os.PathLike) -> None:
    """Write ``cfg`` as a flat TOML file (every field, one ``key = value`` line each).

    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "c.toml"
    >>> save_toml(TrainConfig(symmetry="fixed:H_{2,0}"), p); load_toml(p).symmetry
    'fixed:H_{2,0}'
    """
    lines = [f"{k} = {_toml_value(v)}" for k, v in cfg.to_dict().items()]
    write_text_atomic(path, "\n".join(lines) + "\n")


def load_toml(path: str | os.PathLike) -> TrainConfig:
    """Read a configuration file: any subset of the fields, plus an optional ``preset = "cpu" | "paper"``.

    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "c.toml"
    >>> _ = p.write_text('preset = "paper"\\nepochs = 4\\n'); c = load_toml(p); c.batch_size, c.epochs
    (50000, 4)
    """
    name = os.fspath(path)
    try:
        data = tomllib.loads(read_bounded(path, _MAX_FILE_BYTES, "config file").decode("utf-8"))
    except FileNotFoundError:
        raise FileNotFoundError(f"config file {name!r} does not exist") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"config file {name!r} is not valid TOML: not UTF-8 text (byte {exc.start})") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"config file {name!r} is not valid TOML: {exc}") from None
    except RecursionError:
        raise ValueError(f"config file {name!r} is nested too deeply to read") from None
    except OSError as exc:  # read_bounded's ValueErrors (a directory, a FIFO, a device, too large) name the file
        raise ValueError(f"config file {name!r} cannot be read ({type(exc).__name__}: {exc.strerror})") from None
    preset = data.pop("preset", "cpu")
    try:
        return TrainConfig.from_dict(data, preset=preset)
    except (TypeError, ValueError) as exc:  # a wrong type in a file is a bad value of the file; both name it
        raise ValueError(f"config file {name!r}: {exc}") from None
