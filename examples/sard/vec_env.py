"""A vectorised environment: many designs of one task stepped in one call, observations assembled in one batch.

Each sub-environment is a task environment of :mod:`sard.tasks` with its own design and ``MjData``; a step runs
every sub-environment's physics and reward, gathers the raw MuJoCo arrays into padded buffers and computes all
frame changes as batched numpy. Designs may differ in size: observations are padded to ``max_nodes`` limbs.

Observation (a ``Dict``, batched on axis 0): ``"nodes"`` ``(B, max_nodes + 1, NODE_DIM)`` and ``"global"`` as in
:mod:`sard.observations` (padding rows zero), ``"node_mask"`` ``(B, max_nodes + 1)`` (1 for the torso and real limbs),
``"edge_index"`` ``(B, 2, max_nodes)`` (padding columns ``-1``). Actions ``(B, max_nodes)``: entries beyond a
design's limbs are ignored.

Autoreset: ``NEXT_STEP`` (gymnasium's default): the step after an episode ends resets that sub-environment and
returns its first observation with reward 0 and ``terminated = truncated = False``.

``step(actions, active=mask)`` steps only the sub-environments where ``mask`` is true (the sampler's idle
environments, whose episode ended once the batch was full, cost nothing); the others keep their state and return
reward 0, ``terminated = truncated = False`` and their last observation.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

import symdesign as sd
from symdesign.validation import check_real_array

from . import tasks
from .observations import NODE_DIM, OBS_LIMIT, ObservationBuffers, edge_index

__all__ = ["SardVectorEnv"]


class SardVectorEnv(gymnasium.vector.VectorEnv):
    """Step ``len(designs)`` environments of task ``task`` (a key of :data:`sard.tasks.TASKS`) in one call.

    Parameters
    ----------
    task : str
        Task short name, e.g. ``"LocomotionFlat"``.
    designs : sequence of symdesign.DesignGraph
        One design per sub-environment (all with the same ``n``).
    max_nodes : int, optional
        Padding size; default the largest design. Designs swapped in later (``reset(options={"designs": ...})``)
        must fit.
    **env_kwargs
        Passed to every task environment (``config``, ``max_episode_steps``, ``params``, ``cache``).

    Examples
    --------
    >>> import symdesign as sd
    >>> D = sd.DesignGraph(2, 3); D.set_attributes(vectors=[[0.6, 0, -0.4], [-0.6, 0, -0.4]])
    >>> E = D.copy(); _ = E.add_child((0,)); E.set_node((0, 0), vectors=[0.0, 0.0, -0.8])
    >>> venv = SardVectorEnv("LocomotionFlat", [D, E], max_episode_steps=3)
    >>> obs, info = venv.reset(seed=0)
    >>> obs["nodes"].shape, obs["node_mask"].sum(axis=1)
    ((2, 4, 17), array([3, 4]))
    >>> obs, reward, terminated, truncated, info = venv.step(venv.action_space.sample())
    >>> reward.shape
    (2,)
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, task: str, designs: Sequence[sd.DesignGraph], max_nodes: int | None = None,
                 **env_kwargs: Any) -> None:
        if task not in tasks.TASKS:
            raise ValueError(f"unknown task {task!r}; the tasks are {sorted(tasks.TASKS)}")
        designs = list(designs)
        if not designs:
            raise ValueError("designs must hold at least one design")
        ns = {D.n for D in designs if isinstance(D, sd.DesignGraph)}
        if len(ns) > 1:
            raise ValueError(f"all designs must have the same n, got n in {sorted(ns)}")
        self.max_nodes = max(len(D) for D in designs) if max_nodes is None else int(max_nodes)
        self._check_fits(designs)
        self.envs = [tasks.make_task(task, D, **env_kwargs) for D in designs]
        self.num_envs = len(self.envs)
        first = self.envs[0]
        P = self.max_nodes + 1
        gdim = first.observation_space["global"].shape[0]
        self.single_observation_space = spaces.Dict({
            "nodes": spaces.Box(-OBS_LIMIT, OBS_LIMIT, (P, NODE_DIM), np.float32),
            "global": spaces.Box(-OBS_LIMIT, OBS_LIMIT, (gdim,), np.float32),
            "node_mask": spaces.Box(0, 1, (P,), np.int8),
            "edge_index": spaces.Box(-1, self.max_nodes, (2, self.max_nodes), np.int64),
        })
        self.single_action_space = spaces.Box(-1.0, 1.0, (self.max_nodes,), np.float32)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None
        self._buffers = ObservationBuffers(self.num_envs, self.max_nodes)
        self._edges = np.full((self.num_envs, 2, self.max_nodes), -1, dtype=np.int64)
        self._global = np.zeros((self.num_envs, gdim))
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._gathered = np.zeros(self.num_envs, dtype=bool)  # whether an env's rows in the buffers are filled
        for b in range(self.num_envs):
            self._load(b)

    def _check_fits(self, designs: Sequence[sd.DesignGraph | None]) -> None:
        for b, D in enumerate(designs):
            if isinstance(D, sd.DesignGraph) and len(D) > self.max_nodes:
                raise ValueError(f"designs[{b}] has {len(D)} limbs, more than max_nodes = {self.max_nodes}")

    def _load(self, b: int) -> None:
        env = self.envs[b]
        self._buffers.set_design(b, env.robot, env.design)
        N = len(env.design)
        self._edges[b] = -1
        self._edges[b, :, :N] = edge_index(env.design)

    def reset(self, *, seed: int | Sequence[int] | None = None,
              options: dict[str, Any] | None = None) -> tuple[dict, dict]:
        """Reset sub-environments. ``seed``: an int (sub-environment ``b`` gets ``seed + b``) or one per env;
        ``options``: ``"designs"`` (one design per env, or ``None`` to keep it) and ``"reset_mask"`` (bool per env,
        which to reset; default all). Only the reset sub-environments are observed again; the others' rows
        repeat their last observation (their state has not changed since)."""
        options = {} if options is None else dict(options)
        mask = np.asarray(options.pop("reset_mask", np.ones(self.num_envs, dtype=bool)), dtype=bool)
        designs = options.pop("designs", [None] * self.num_envs)
        if options:
            raise ValueError(f"unknown reset options {sorted(options)}; use 'designs' and 'reset_mask'")
        if mask.shape != (self.num_envs,) or len(designs) != self.num_envs:
            raise ValueError(f"reset_mask and designs must have one entry per env ({self.num_envs})")
        self._check_fits(designs)
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None if seed is None else int(seed) + b for b in range(self.num_envs)]
        else:
            seeds = list(seed)
        if len(seeds) != self.num_envs:
            raise ValueError(f"seed must be an int or one seed per env ({self.num_envs}), got {len(seeds)}")
        for b in np.flatnonzero(mask):
            env = self.envs[b]
            if seeds[b] is not None:
                gymnasium.Env.reset(env, seed=seeds[b])
            env.reset_state(None if designs[b] is None else {"design": designs[b]})
            if designs[b] is not None:
                self._load(b)
            self._autoreset[b] = False
        # only the reset ones are gathered again: the others' state is as their last gathered rows hold it
        return self._observe(mask | ~self._gathered), {}

    def step(self, actions: Any, active: np.ndarray | None = None,
             ) -> tuple[dict, np.ndarray, np.ndarray, np.ndarray, dict]:
        """Step the sub-environments (those where ``active`` is true, default all; see the module docstring)."""
        actions = check_real_array(actions, "actions")  # complex, bool, text: a TypeError, never cast silently
        if actions.shape != self.action_space.shape:
            raise ValueError(f"actions must have shape {self.action_space.shape}, got {actions.shape}")
        active = np.ones(self.num_envs, dtype=bool) if active is None else np.asarray(active, dtype=bool)
        if active.shape != (self.num_envs,):
            raise ValueError(f"active must be a bool mask of shape ({self.num_envs},), got shape {active.shape}")
        rewards = np.zeros(self.num_envs)
        terminated = np.zeros(self.num_envs, dtype=bool)
        truncated = np.zeros(self.num_envs, dtype=bool)
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for b in np.flatnonzero(active).tolist():
            env = self.envs[b]
            if self._autoreset[b]:
                env.reset_state()
                self._autoreset[b] = False
                continue
            rewards[b], terminated[b], truncated[b], infos[b] = env._advance(actions[b, : env.action_space.shape[0]])
            self._autoreset[b] = terminated[b] or truncated[b]
        return self._observe(active), rewards, terminated, truncated, self._merge(infos)

    def _merge(self, infos: list[dict[str, Any]]) -> dict[str, np.ndarray]:
        """Gymnasium's vector info: per key the values (0 where absent) and ``"_key"``, where it is present."""
        given = [(b, info) for b, info in enumerate(infos) if info]
        keys = list(dict.fromkeys(k for _, info in given for k in info))
        out: dict[str, np.ndarray] = {}
        for key in keys:
            rows = [(b, info[key]) for b, info in given if key in info]
            values = np.array([v for _, v in rows])
            full = np.zeros((len(infos), *values.shape[1:]), dtype=values.dtype)
            present = np.zeros(len(infos), dtype=bool)
            index = [b for b, _ in rows]
            full[index], present[index] = values, True
            out[key], out[f"_{key}"] = full, present
        return out

    def _observe(self, active: np.ndarray | None = None) -> dict[str, np.ndarray]:
        buffers = self._buffers
        envs = range(self.num_envs) if active is None else np.flatnonzero(active).tolist()
        self._gathered[envs] = True
        for b in envs:
            buffers.gather(b, self.envs[b].robot, self.envs[b].data)
        nodes, torso = buffers.assemble()
        for b in envs:
            self._global[b] = self.envs[b].global_features(torso[b])
        return {
            "nodes": np.clip(nodes, -OBS_LIMIT, OBS_LIMIT).astype(np.float32),
            "global": np.clip(self._global, -OBS_LIMIT, OBS_LIMIT).astype(np.float32),
            "node_mask": buffers.mask.astype(np.int8),
            "edge_index": self._edges.copy(),
        }

    def close_extras(self, **kwargs: Any) -> None:
        for env in self.envs:
            env.close()
