"""SARD's training loop (the paper's Algorithm 2) on the MuJoCo tasks, and its command line.

Each iteration:

1. seed torch and the environments from ``(seed, iteration)`` (so a resumed run repeats an uninterrupted one);
2. collect one batch under the points the search assigns (:meth:`~symdesign.search.SymmetrySearch.assign`, one
   per environment slot; :func:`collect_mixed`): every environment runs its slot's point, all of them together to
   the one batch threshold (:class:`~sard.sampler.Sampler`), so every episode's design is built by the symmetric
   design policy at the episode's point and the points share the batch as the slots do. The greedy presets and the
   end of a ``"duel"`` run assign one point: the batch is then exactly a one-point batch;
3. update the policies and the value network with PPO (:func:`~sard.ppo.ppo_update`), every design's log-prob at
   its own point;
4. report every episode's return with its point to the search
   (:meth:`~symdesign.search.SymmetrySearch.report_episodes`); with ``search = "published"`` (or the greedy
   ``estimator = "neighbours"``), run the evaluations the search asks for
   (:meth:`~symdesign.search.SymmetrySearch.evaluation_due`, each ``evaluation_episodes`` complete episodes of the
   updated policy, :mod:`sard.evaluation`) and report them; step the search to the next point;
5. append a metrics line, write the checkpoint atomically, export the best design so far.

**Step accounting.** ``total_steps`` (the budget) counts every stored transition: control steps (one env step
each) and design steps (``skeleton_steps + 1`` per episode, no physics) of the training batches, plus every step
of the ``"neighbours"`` evaluations. The other rules value a candidate by the training episodes it gets (the
``"duel"`` default: a share of each batch), so they cost no extra steps: every step spent trying candidates is a
training step. The metrics give ``env_steps`` and
``design_steps`` of training, and ``evaluation_steps`` (this iteration's) and ``total_evaluation_steps`` of the
evaluations.

**The search's value of a batch** is the mean return of its episodes, every one complete (the sampler's rule, see
:mod:`sard.sampler`); the metrics give the batch's real size (``batch_transitions``) and the rollout workers
replaced during it (``workers_replaced``, :mod:`sard.workers`).

**A run directory** (``--out``, :mod:`sard.rundir`) has one writer, which holds its lock file ``run.lock`` for the
run's life (a second run on it fails at once, naming the holder). It holds ``run.json`` (the run's id, which every
checkpoint names: a checkpoint copied from another run is refused), ``config.toml``, ``metrics.jsonl`` (one
JSON object per iteration, appended and fsynced before the iteration's checkpoint; read tolerantly on resume),
``checkpoint.pt`` (checksummed, verified on every load, replaced atomically) and ``checkpoint.prev`` (the one
before, which a resume falls back to if ``checkpoint.pt`` is corrupt), ``best_design.json`` and
``best_design.xml`` (the best finished episode's design and its MJCF, built with the task's bounds and build
config, :func:`sard.tasks.task_config`), and ``tensorboard/`` when TensorBoard is
installed. A full disk ends the run with a clear error and leaves it resumable.

**Control only** (``design = "ant"`` or a design JSON path, with ``symmetry = "none"``): every episode uses that
design, there are no design steps (``design_steps`` stays 0), and PPO trains the control policy and the value
network only; ``best_design.xml`` is built with the design's own bounds and build config (the Ant's cross layout).

Command line::

    python -m sard.train --task LocomotionFlat --timesteps 600000 --seed 0 --symmetry search --out runs/demo
    python -m sard.train --task LocomotionFlat --timesteps 1000000 --seed 0 --symmetry search --out runs/demo --resume
    python -m sard.train --task LocomotionFlat --estimator neighbours --candidates subgroups --out runs/ablation
    python -m sard.train --preset paper --task PointNav --symmetry fixed:H_{2,0} --out runs/paper
    python -m sard.train --design ant --symmetry none --out runs/ant
    python -m sard.train --n 3,4,5 --symmetry search --out runs/multi-n

**Several n** (``--n 3,4,5``, :attr:`TrainConfig.n <sard.config.TrainConfig>` a tuple; ``docs/multi-n.md``): the
search walks :class:`symdesign.MultiSymmetrySpace`, each iteration's point fixes ``n`` (the batch's designs have
``point.n`` root slots, the maps take ``point.local``), and one policy and value network, conditioned on
:func:`symdesign.multi_point_features`, is trained across all of them. The metrics' points are named with their
group, ``"Dih_4:K_0"``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

import symdesign as sd
from symdesign.io import write_text_atomic
from symdesign.search import CANDIDATES, ESTIMATORS, PRESETS, SPELLINGS, SymmetrySearch, skeleton_group

from . import robots, rundir, tasks
from .config import GREEDY_FIELDS, RESUME_MAY_CHANGE, TrainConfig, config_differences, load_toml, save_toml
from .evaluation import Evaluator
from .policies import NODE_INPUT_DIM, Agent
from .ppo import gae, make_optimiser, ppo_update, rollout_values
from .progress import Progress
from .rundir import CHECKPOINT_FORMAT, load_checkpoint, save_checkpoint
from .sampler import RolloutBatch, local_point, point_input
from .workers import BatchSampler, learner_threads, make_sampler

__all__ = ["CHECKPOINT_FORMAT", "Best", "config_differences", "load_checkpoint", "main", "make_agent", "make_search",
           "parse_n", "resume_config", "save_checkpoint", "steps_done", "task_global_dim", "train"]

_TIMING_KEYS = ("sample_seconds", "update_seconds", "evaluation_seconds", "steps_per_second", "wall_seconds")


@dataclass
class Best:
    """The best finished episode so far: its return, design, symmetry point and iteration."""

    ret: float
    design: sd.DesignGraph
    point: str
    iteration: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (the design as :meth:`~symdesign.DesignGraph.to_dict`)."""
        return {"return": self.ret, "point": self.point, "iteration": self.iteration, "design": self.design.to_dict()}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Best:
        """The inverse of :meth:`to_dict`."""
        return cls(float(data["return"]), sd.DesignGraph.from_dict(data["design"]), str(data["point"]),
                   int(data["iteration"]))


def task_global_dim(task: str) -> int:
    """The width of a task's ``"global"`` observation.

    >>> task_global_dim("LocomotionFlat"), task_global_dim("PointNav")
    (16, 19)
    """
    D = sd.DesignGraph(1, 3, 3)
    D.set_node((0,), vectors=[0.5, 0.0, -0.5])
    env = tasks.make_task(task, D)
    try:
        return int(env.observation_space["global"].shape[0])
    finally:
        env.close()


def make_agent(cfg: TrainConfig) -> Agent:
    """The networks of a run (seeded from ``cfg.seed``); the point input is :func:`~sard.sampler.point_input`'s, of
    one width for every point of ``cfg.space()``."""
    torch.manual_seed(cfg.seed)
    space = cfg.space()
    return Agent(NODE_INPUT_DIM, task_global_dim(cfg.task), len(point_input(space.group.trivial, space)[1]),
                 cfg.max_nodes, cfg.gnn, cfg.jsmlp, cfg.control_log_std, cfg.attribute_log_std)


def make_search(cfg: TrainConfig) -> SymmetrySearch:
    """The symmetry search of ``cfg.symmetry``: SARD's search with the preset ``cfg.search`` (the greedy rule's
    settings from ``cfg`` when ``search = "greedy"``), or a fixed point (``"fixed:<name>"``, ``"none"``). It plans
    for ``cfg.search_horizon`` iterations, ``cfg.timesteps // cfg.batch_size`` when that is 0.

    >>> make_search(TrainConfig(symmetry="fixed:K_0")).candidates()
    (K_0,)
    >>> s = make_search(TrainConfig(candidates="subgroups", estimator="trend", search="greedy"))
    >>> s.estimator, len(s.candidates())
    ('trend', 10)
    >>> make_search(TrainConfig(timesteps=81920)).preset, make_search(TrainConfig(timesteps=81920)).horizon
    ('duel', 10)
    """
    fixed = cfg.symmetry_point()
    greedy = {name: getattr(cfg, name) for name in GREEDY_FIELDS} if cfg.search == "greedy" else {}
    if greedy:
        greedy["estimator"] = cfg.estimator or "trend"  # the greedy rule's default estimator
    return SymmetrySearch(cfg.space(), seed=cfg.seed, start=fixed, preset=cfg.search,
                          candidates="neighbours" if fixed is not None else cfg.candidates, fixed=fixed is not None,
                          horizon=(cfg.search_horizon or max(1, cfg.timesteps // cfg.batch_size))
                          if cfg.search == "duel" else None,  # only the duel rule has a schedule
                          direction=cfg.search_direction if cfg.search == "duel" else None, **greedy)


def collect_mixed(sampler: BatchSampler, points: Sequence[sd.Point], cfg: TrainConfig, seed: int) -> RolloutBatch:
    """One batch under the points of ``cfg.num_envs`` environment slots
    (:meth:`~symdesign.search.SymmetrySearch.assign`): each environment runs its slot's point, all of them together
    in one pass to the one threshold ``cfg.batch_size`` (:meth:`sard.sampler.Sampler.collect`), so a mixed batch
    overshoots it as a one-point batch does; it comes back grouped by point (:attr:`RolloutBatch.mix`). One point is
    one ordinary batch, seeded by ``seed``.

    The environments are made for one ``n``: points of several ``n`` (a :class:`~symdesign.MultiSymmetrySpace`'s
    duel across ``n``) are collected one ``n`` at a time, each with all the environments spread over its slots'
    points, to its slots' share of the threshold, part ``j`` seeded by ``seed + j``.

    >>> from sard.train import make_agent
    >>> from sard.workers import make_sampler
    >>> cfg = TrainConfig(num_envs=4, batch_size=80, minibatch_size=80, max_episode_steps=10, workers=1)
    >>> G = sd.Dihedral(4); s = make_sampler(cfg, make_agent(cfg))
    >>> batch = collect_mixed(s, [G.trivial, G.trivial, G.trivial, G.subgroup("K_0")], cfg, seed=0); s.close()
    >>> [p.name for p, _, _ in batch.mix], len(batch) >= 80
    (['H_4', 'K_0'], True)
    """
    if len(points) != cfg.num_envs:
        raise ValueError(f"points must give one point per environment slot (cfg.num_envs = {cfg.num_envs}), got "
                         f"{len(points)}")
    points = [local_point(p) for p in points]  # as the maps take them, and as they travel to the workers
    if len(set(points)) == 1:
        return sampler.collect(points[0], seed=seed)
    by_n: dict[int, list[sd.Point]] = {}
    for p in points:
        by_n.setdefault(sd.point_endpoints(p)[0].group.n, []).append(p)
    if len(by_n) == 1:
        return sampler.collect(points, seed=seed)
    parts, replaced = [], []
    for j, slots in enumerate(by_n.values()):
        spread = [slots[i % len(slots)] for i in range(cfg.num_envs)]
        share = max(1, round(cfg.batch_size * len(slots) / len(points)))
        parts.append(sampler.collect(spread[0] if len(set(spread)) == 1 else spread, seed=seed + j, batch_size=share))
        replaced += sampler.replaced
    sampler.replaced = replaced  # the workers replaced during the whole (mixed) batch, as the metrics report them
    return RolloutBatch.cat(parts)


def _point_shares(rollout: RolloutBatch, returns: Sequence[float]) -> dict[str, list[float]] | None:
    """A mixed batch's parts: per point name, ``[transitions, episodes, mean return]``; ``None`` for one point."""
    if not rollout.mix:
        return None
    out, start = {}, 0
    for p, n, e in rollout.mix:
        out[p.name] = [n, e, float(np.mean(returns[start:start + e])) if e else None]
        start += e
    return out


def _seed(cfg: TrainConfig, iteration: int, stream: int) -> int:
    return int(np.random.SeedSequence([cfg.seed, iteration, stream]).generate_state(1)[0])


def _open_tensorboard(out: Path) -> Any:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        return None
    return SummaryWriter(str(out / "tensorboard"))


def _prepare_out(cfg: TrainConfig, run: rundir.RunDir, resume: bool) -> dict[str, Any] | None:
    """Check the run directory (held by this process); return the checkpoint to resume from (``None`` for a new
    run)."""
    out = run.path
    if not resume:
        if run.has_checkpoint():
            raise FileExistsError(f"{os.fspath(out)!r} already holds a run (checkpoint.pt); pass --resume to continue "
                                  f"it or choose another --out")
        run.new_run()
        save_toml(cfg, out / "config.toml")
        run.reset_metrics()
        return None
    state = run.load_checkpoint()  # only this run's: a checkpoint copied from another run is refused
    saved = TrainConfig.from_dict(state["config"])
    diff = config_differences(saved, cfg)
    if diff:
        raise ValueError(f"cannot resume {os.fspath(out)!r} with a different configuration (only "
                         f"{', '.join(RESUME_MAY_CHANGE)} may change): {'; '.join(diff)}")
    if steps_done(state) < cfg.timesteps:  # a budget already reached runs nothing and leaves config.toml as it is
        save_toml(cfg, out / "config.toml")
    run.truncate_metrics(state["iteration"])  # drops iterations after the checkpoint (a run killed between writes)
    return state


def steps_done(state: dict[str, Any]) -> int:
    """The steps a checkpoint's run has taken (what the budget counts: control, design and evaluation steps).

    >>> steps_done({"env_steps": 400, "design_steps": 60, "evaluation_steps": 0})
    460
    """
    return state["env_steps"] + state["design_steps"] + state["evaluation_steps"]


def _evaluate_due(search: SymmetrySearch, evaluator: Evaluator | None, cfg: TrainConfig, iteration: int,
                  ) -> tuple[int, int]:
    """Run and report every evaluation the search asks for now (``"neighbours"``); returns their env and design
    steps. Each evaluation is seeded from ``(seed, iteration, candidate index)`` (torch and the environments)."""
    env_steps = design_steps = 0
    for k, point in enumerate(search.evaluation_due()):
        torch.manual_seed(_seed(cfg, iteration, 2 + 2 * k))
        result = evaluator.evaluate(point, seed=_seed(cfg, iteration, 3 + 2 * k))
        search.report_evaluation(point, result.mean_return)
        env_steps += result.env_steps
        design_steps += result.design_steps
    return env_steps, design_steps


def train(cfg: TrainConfig, out: str | os.PathLike | rundir.RunDir, resume: bool = False,
          progress: bool | Progress = True) -> list[dict[str, Any]]:
    """Run (or resume) SARD on ``cfg`` in the run directory ``out`` until ``cfg.timesteps``.

    Parameters
    ----------
    cfg : TrainConfig
    out : path or RunDir
        The run directory (created; must not hold a run unless ``resume``), or one already held by the caller
        (:meth:`sard.rundir.RunDir.open`, e.g. :func:`sard.experiments.run_one`, which writes its files under the
        lock first), which the caller closes.
    resume : bool
        Continue the run in ``out`` from its checkpoint; ``cfg`` must equal the saved configuration except
        ``timesteps``.
    progress : bool or Progress
        Show a progress bar (tqdm if installed, else a line per iteration); a :class:`~sard.progress.Progress`
        is advanced and left open, so a caller that trains one run in several calls shows one bar for all of them.

    Returns
    -------
    list of dict
        The metrics of the iterations run by this call (as appended to ``metrics.jsonl``); empty when a resumed
        run has already reached ``cfg.timesteps`` (then ``config.toml`` is left as it is).

    Raises
    ------
    sard.rundir.RunLockedError
        If another run holds ``out``.
    sard.rundir.ForeignCheckpointError
        If ``resume`` finds a checkpoint of another run (copied into ``out``).
    sard.rundir.DiskFullError
        If the disk fills up (``out`` stays resumable).
    """
    if not isinstance(cfg, TrainConfig):
        raise TypeError(f"cfg must be a TrainConfig, got {type(cfg).__name__}")
    if isinstance(out, rundir.RunDir):
        return _train_in(cfg, out, resume, progress)
    with rundir.RunDir.open(out, create=not resume) as run:
        return _train_in(cfg, run, resume, progress)


def _train_in(cfg: TrainConfig, run: rundir.RunDir, resume: bool, progress: bool | Progress,
              ) -> list[dict[str, Any]]:
    """:func:`train` in the run directory ``run``, held by this process."""
    out = run.path
    state = _prepare_out(cfg, run, resume)
    torch.set_num_threads(learner_threads(cfg))
    agent = make_agent(cfg)
    optimiser = make_optimiser(agent, cfg)
    search = make_search(cfg)
    fixed = cfg.fixed_robot()
    iteration, env_steps, design_steps, evaluation_steps, best = 0, 0, 0, 0, None
    if state is not None:
        agent.load_state_dict(state["agent"])
        optimiser.load_state_dict(state["optimiser"])
        search.load_state_dict(state["search"])
        iteration, env_steps, design_steps = state["iteration"], state["env_steps"], state["design_steps"]
        evaluation_steps = state["evaluation_steps"]
        best = None if state["best"] is None else Best.from_dict(state["best"])
    sampler = make_sampler(cfg, agent)
    evaluator = Evaluator(cfg, agent, search.evaluation_episodes) if search.estimator == "neighbours" and \
        not search.fixed else None
    writer = _open_tensorboard(out)
    own_bar = not isinstance(progress, Progress)
    bar = Progress(cfg.timesteps, env_steps + design_steps + evaluation_steps, progress) if own_bar else progress
    records = []
    start = time.perf_counter()
    try:
        while env_steps + design_steps + evaluation_steps < cfg.timesteps:
            iteration += 1
            torch.manual_seed(_seed(cfg, iteration, 0))
            point = search.current
            t0 = time.perf_counter()
            assigned = search.assign(cfg.num_envs)
            rollout = collect_mixed(sampler, assigned, cfg, _seed(cfg, iteration, 1))
            t1 = time.perf_counter()
            values, boot = rollout_values(agent, rollout)
            adv, ret = gae(rollout.rewards, values, rollout.next_index, rollout.terminated, rollout.bootstrap_index,
                           boot, cfg.gamma, cfg.gae_lambda)
            stats = ppo_update(agent, optimiser, rollout, adv, ret, cfg)
            t2 = time.perf_counter()
            returns = [e.ret for e in rollout.episodes]
            local_points = rollout.episode_points()  # as the maps take them; the search's own points below
            by_local = {local_point(p): p for p in assigned}
            episode_points = [by_local[p] for p in local_points]
            mean_return = float(np.mean(returns))
            search.report_episodes(episode_points, returns)
            eval_env, eval_design = _evaluate_due(search, evaluator, cfg, iteration)
            t3 = time.perf_counter()
            next_point = search.step()
            env_steps += rollout.env_steps
            design_steps += rollout.design_steps
            evaluation_steps += eval_env + eval_design
            for e, p in zip(rollout.episodes, episode_points):
                if best is None or e.ret > best.ret:
                    best = Best(e.ret, e.design, p.name, iteration)
            record = {
                "iteration": iteration, "point": point.name, "next_point": next_point.name,
                "skeleton_group": skeleton_group(local_point(point)).name,
                "points": _point_shares(rollout, returns),
                "total_steps": env_steps + design_steps + evaluation_steps, "env_steps": env_steps,
                "design_steps": design_steps, "batch_env_steps": rollout.env_steps,
                "batch_design_steps": rollout.design_steps, "evaluation_steps": eval_env + eval_design,
                "evaluation_env_steps": eval_env, "total_evaluation_steps": evaluation_steps,
                "batch_transitions": len(rollout), "workers_replaced": list(sampler.replaced),
                "episodes": len(rollout.episodes), "mean_return": mean_return,
                "max_return": float(max(returns)), "mean_length": float(np.mean([e.length for e in rollout.episodes]))
                if rollout.episodes else None,
                "terminated_fraction": float(np.mean([e.terminated for e in rollout.episodes]))
                if rollout.episodes else None,
                "mean_design_nodes": float(np.mean([len(D) for D in rollout.built])),
                "designs_symmetric": all(sd.is_symmetric(D, sd.point_endpoints(p)[0], atol=1e-6)
                                         for D, p in zip(rollout.built, local_points)),
                "best_return": None if best is None else best.ret,
                "policy_loss": stats.policy_loss, "value_loss": stats.value_loss, "approx_kl": stats.approx_kl,
                "clip_fraction": stats.clip_fraction, "first_ratio_error": stats.first_ratio_error,
                "minibatches": stats.minibatches,
                "sample_seconds": t1 - t0, "update_seconds": t2 - t1, "evaluation_seconds": t3 - t2,
                "steps_per_second": (len(rollout) + eval_env + eval_design) / (t3 - t0),
                "wall_seconds": time.perf_counter() - start,
            }
            run.append_metrics(record)
            run.save_checkpoint({
                "format": CHECKPOINT_FORMAT, "config": cfg.to_dict(), "iteration": iteration, "env_steps": env_steps,
                "design_steps": design_steps, "evaluation_steps": evaluation_steps, "agent": agent.state_dict(),
                "optimiser": optimiser.state_dict(),
                "search": search.state_dict(), "best": None if best is None else best.to_dict(),
            })
            if best is not None and best.iteration == iteration:
                write_text_atomic(out / "best_design.json", json.dumps(best.to_dict(), indent=1))
                c = tasks.task_config(cfg.task, best.design.n)
                write_text_atomic(out / "best_design.xml", robots.to_mjcf(best.design, c.bounds, c.build)
                                  if fixed is None else robots.to_mjcf(best.design, fixed.bounds, fixed.config))
            if writer is not None:
                for key, value in record.items():
                    if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
                        writer.add_scalar(key, value, record["total_steps"])
            records.append(record)
            bar.update(len(rollout) + eval_env + eval_design, record)
    finally:
        if own_bar:
            bar.close()
        sampler.close()
        if evaluator is not None:
            evaluator.close()
        if writer is not None:
            writer.close()
    return records


def parse_n(text: str) -> int | tuple[int, ...]:
    """The ``--n`` flag: one int, or several separated by commas (:attr:`TrainConfig.n <sard.config.TrainConfig>`
    checks the values).

    >>> parse_n("4"), parse_n("3, 4,5")
    (4, (3, 4, 5))
    >>> parse_n("3,four")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: --n must be an int or ints separated by commas such as 3,4,5, got '3,four'
    """
    try:
        ns = tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--n must be an int or ints separated by commas such as 3,4,5, got "
                                         f"{text!r}") from None
    return ns[0] if len(ns) == 1 else ns


def _spellings(choices: Sequence[str]) -> tuple[str, ...]:
    """``choices`` and the other spellings that name one of them (``"neighbors"``, :data:`symdesign.search.SPELLINGS`);
    :class:`~sard.config.TrainConfig` stores the canonical name."""
    return (*choices, *(other for other, name in SPELLINGS.items() if name in choices))


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m sard.train", description=__doc__.split("\n")[0])
    p.add_argument("--task", choices=sorted(tasks.TASKS), help="the task (default: the config's)")
    p.add_argument("--timesteps", type=int, help="step budget, design steps included")
    p.add_argument("--seed", type=int)
    p.add_argument("--symmetry", help="search | fixed:<point name> | none")
    p.add_argument("--n", type=parse_n, help="the design space's n (root slots), or several: 3,4,5 (one search "
                                          "and one policy across them)")
    p.add_argument("--K", type=int, help="midpoints per lattice edge (1, 3, 5)")
    p.add_argument("--search", choices=sorted(PRESETS),
                   help="the search's preset (default duel; docs/search.md); greedy takes --estimator")
    p.add_argument("--estimator", choices=_spellings(ESTIMATORS),
                   help="search greedy: how the search values a point (neighbors means neighbours)")
    p.add_argument("--candidates", choices=_spellings(CANDIDATES),
                   help="what the search chooses from: neighbours (SARD; or neighbors), subgroups (the unstructured "
                        "ablation), points")
    p.add_argument("--design", help="control only on a given design: ant | <design JSON path> (needs --symmetry "
                                    "none)")
    p.add_argument("--config", type=Path, help="a TOML file with any TrainConfig fields (and preset)")
    p.add_argument("--preset", choices=("cpu", "paper"), help="base settings when --config gives none")
    p.add_argument("--out", type=Path, help="run directory (default runs/<task>-<symmetry>-s<seed>)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its checkpoint")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--backend", choices=("local", "ray"), help="where rollout workers run (sard.workers)")
    p.add_argument("--workers", type=int, help="rollout workers (processes or Ray actors)")
    p.add_argument("--ray-address", dest="ray_address", help="an existing Ray cluster (default: start a local one)")
    return p


#: The TrainConfig fields the command line sets with a flag of the same name.
_FLAG_FIELDS = ("task", "timesteps", "seed", "symmetry", "search", "n", "K", "estimator", "candidates", "design",
                "backend", "workers", "ray_address")


def resume_config(saved: TrainConfig, requested: TrainConfig, timesteps: int | None) -> TrainConfig:
    """The configuration to resume a run with: ``saved`` with a new budget ``timesteps`` (``None``: the saved one)
    and ``requested``'s execution settings (backend, workers, Ray address, threads: a run may move to a cluster).

    ``requested`` is what the resuming command asks for (the command the run was started with is accepted as it
    is); any other field that differs from ``saved`` is an error naming it and both values.

    >>> resume_config(TrainConfig(seed=1), TrainConfig(seed=1, timesteps=5), None).timesteps
    600000
    >>> resume_config(TrainConfig(seed=1), TrainConfig(seed=1, workers=1), None).workers
    1
    >>> resume_config(TrainConfig(seed=1), TrainConfig(seed=2), 10)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: cannot resume with a different configuration (only timesteps, ... may change): seed: saved 1, given 2
    """
    diff = config_differences(saved, requested)
    if diff:
        raise ValueError(f"cannot resume with a different configuration (only {', '.join(RESUME_MAY_CHANGE)} may "
                         f"change): {'; '.join(diff)}")
    moved = {name: getattr(requested, name) for name in RESUME_MAY_CHANGE if name != "timesteps"}
    return TrainConfig.from_dict({**saved.to_dict(), **moved,
                                  "timesteps": saved.timesteps if timesteps is None else timesteps})


def _config_from_args(args: argparse.Namespace) -> TrainConfig:
    overrides = {k: getattr(args, k) for k in _FLAG_FIELDS if getattr(args, k) is not None}
    if not args.resume:
        return _new_config(args, overrides)
    if args.out is None:
        raise ValueError("--resume needs --out, the run directory to continue")
    saved = TrainConfig.from_dict(rundir.latest_checkpoint(args.out)[0]["config"])
    # with --config or --preset the whole configuration is compared, else only the fields the flags set
    requested = _new_config(args, overrides) if args.config is not None or args.preset is not None else \
        TrainConfig.from_dict({**saved.to_dict(), **overrides})
    return resume_config(saved, requested, overrides.get("timesteps"))


def _new_config(args: argparse.Namespace, overrides: dict[str, Any]) -> TrainConfig:
    if args.config is not None:
        base = load_toml(args.config).to_dict()
        return TrainConfig.from_dict({**base, **overrides})
    return TrainConfig.from_dict(overrides, preset=args.preset or "cpu")


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (see the module docstring); returns the exit status (2 on bad input)."""
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        cfg = _config_from_args(args)
        several = "" if isinstance(cfg.n, int) else "-n" + "-".join(map(str, cfg.ns))
        out = args.out or Path("runs") / f"{cfg.task}-{cfg.symmetry.replace(':', '_')}{several}-s{cfg.seed}"
        records = train(cfg, out, resume=args.resume, progress=not args.no_progress)
    except (ValueError, FileNotFoundError, FileExistsError, rundir.DiskFullError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if records:
        last = records[-1]
        print(f"done: {last['total_steps']} steps, iteration {last['iteration']}, mean return "
              f"{last['mean_return']:.3f}, symmetry {last['point']}; run directory {os.fspath(out)}")
    elif args.resume:
        state, _ = rundir.latest_checkpoint(out)
        print(f"nothing to run: {os.fspath(out)!r} is at {steps_done(state)} steps (iteration {state['iteration']}), "
              f"already at or past the budget of {cfg.timesteps} steps (--timesteps); config.toml is unchanged. Give a "
              f"larger --timesteps to extend the run", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
