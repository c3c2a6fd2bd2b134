"""SARD's training loop (the paper's Algorithm 2) on the MuJoCo tasks, and its command line.

Each iteration:

1. seed torch and the environments from ``(seed, iteration)`` (so a resumed run repeats an uninterrupted one);
2. collect one batch under the search's current point (:class:`~sard.sampler.Sampler`): every episode's design is
   built by the symmetric design policy at that point;
3. update the policies and the value network with PPO (:func:`~sard.ppo.ppo_update`);
4. report the batch's mean episode return to the search for that point and step the search to the next point;
5. append a metrics line, write the checkpoint atomically, export the best design so far.

**Step accounting.** ``total_steps`` counts every stored transition: control steps (one env step each) and design
steps (``skeleton_steps + 1`` per episode, no physics). The symmetry search evaluates a candidate by training on it
for one iteration: its value is the mean return of that iteration's own batch, so there is no extra evaluation
rollout, and every step spent evaluating candidates (the exploration of unvisited neighbours included) is a
training step counted in ``total_steps``. The metrics give ``env_steps`` and ``design_steps`` separately.

**The search's value of a batch** is the mean return of its episodes, every one complete (the sampler's rule, see
:mod:`sard.sampler`); the metrics give the batch's real size (``batch_transitions``) and the rollout workers
replaced during it (``workers_replaced``, :mod:`sard.workers`).

**A run directory** (``--out``) holds ``config.toml``, ``metrics.jsonl`` (one JSON object per iteration),
``checkpoint.pt`` (replaced atomically: written to a temporary file, loaded back, then ``os.replace``; every file
of the run directory but the appended ``metrics.jsonl`` is written through :mod:`symdesign.io`),
``best_design.json`` and ``best_design.xml`` (the best finished episode's design and its MJCF), and ``tensorboard/``
when TensorBoard is installed.

**Control only** (``design = "ant"`` or a design JSON path, with ``symmetry = "none"``): every episode uses that
design, there are no design steps (``design_steps`` stays 0), and PPO trains the control policy and the value
network only; ``best_design.xml`` is built with the design's own bounds and build config (the Ant's cross layout).

Command line::

    python -m sard.train --task LocomotionFlat --timesteps 600000 --seed 0 --symmetry search --out runs/demo
    python -m sard.train --out runs/demo --resume --timesteps 1000000
    python -m sard.train --preset paper --task PointNav --symmetry fixed:H_{2,0} --out runs/paper
    python -m sard.train --design ant --symmetry none --out runs/ant
"""

from __future__ import annotations

import argparse
import dataclasses
import io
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
from symdesign.io import write_bytes_atomic, write_text_atomic
from symdesign.search import SymmetrySearch

from . import robots, tasks
from .config import TrainConfig, load_toml, save_toml
from .policies import NODE_INPUT_DIM, Agent, point_features
from .ppo import gae, make_optimiser, ppo_update, rollout_values
from .workers import learner_threads, make_sampler

__all__ = ["CHECKPOINT_FORMAT", "Best", "load_checkpoint", "main", "make_agent", "make_search", "save_checkpoint",
           "task_global_dim", "train"]

CHECKPOINT_FORMAT = "sard.train/1"
_TIMING_KEYS = ("sample_seconds", "update_seconds", "steps_per_second", "wall_seconds")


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
    """The networks of a run (seeded from ``cfg.seed``)."""
    torch.manual_seed(cfg.seed)
    G = sd.Dihedral(cfg.n)
    return Agent(NODE_INPUT_DIM, task_global_dim(cfg.task), len(point_features(G.trivial, G)), cfg.max_nodes,
                 cfg.gnn, cfg.jsmlp, cfg.control_log_std, cfg.attribute_log_std)


def make_search(cfg: TrainConfig) -> SymmetrySearch:
    """The symmetry search of ``cfg.symmetry``: SARD's search, or a fixed point (``"fixed:<name>"``, ``"none"``).

    >>> make_search(TrainConfig(symmetry="fixed:K_0")).candidates()
    (K_0,)
    """
    fixed = cfg.symmetry_point()
    return SymmetrySearch(cfg.space(), epsilon=cfg.epsilon, seed=cfg.seed, start=fixed, estimator=cfg.estimator,
                          unstructured=cfg.unstructured, fixed=fixed is not None)


def _seed(cfg: TrainConfig, iteration: int, stream: int) -> int:
    return int(np.random.SeedSequence([cfg.seed, iteration, stream]).generate_state(1)[0])


def save_checkpoint(path: str | os.PathLike, state: dict[str, Any]) -> None:
    """Write ``state`` to ``path`` atomically (:func:`symdesign.io.write_bytes_atomic`): serialised in memory, written
    to a temporary file, loaded back to check it, then ``os.replace`` d over ``path`` (a failed or corrupt write never
    replaces a good checkpoint).

    >>> import tempfile; path = Path(tempfile.mkdtemp()) / "checkpoint.pt"
    >>> save_checkpoint(path, {"format": CHECKPOINT_FORMAT, "iteration": 3}); load_checkpoint(path)["iteration"]
    3
    """
    buffer = io.BytesIO()
    torch.save(state, buffer)
    write_bytes_atomic(path, buffer.getvalue(), check=_read_checkpoint)


def _read_checkpoint(path: Path) -> dict[str, Any]:
    try:
        state = torch.load(path, weights_only=True)
    except FileNotFoundError:
        raise FileNotFoundError(f"no checkpoint at {os.fspath(path)!r}: nothing to resume") from None
    except Exception as exc:
        raise ValueError(f"checkpoint {os.fspath(path)!r} is corrupt or unreadable ({type(exc).__name__}: "
                         f"{str(exc)[:200]})") from None
    if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(f"checkpoint {os.fspath(path)!r} is not a {CHECKPOINT_FORMAT} checkpoint")
    return state


def load_checkpoint(path: str | os.PathLike) -> dict[str, Any]:
    """Read a checkpoint; raises ``FileNotFoundError`` if missing and ``ValueError`` if corrupt or foreign."""
    return _read_checkpoint(Path(path))


def _open_tensorboard(out: Path) -> Any:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        return None
    return SummaryWriter(str(out / "tensorboard"))


class _Progress:
    """A tqdm bar if tqdm is installed, else a plain line per iteration; nothing when disabled."""

    def __init__(self, total: int, initial: int, enabled: bool) -> None:
        self.bar = None
        self.enabled = enabled
        if enabled:
            try:
                from tqdm import tqdm
            except ImportError:
                return
            self.bar = tqdm(total=total, initial=initial, unit="step", dynamic_ncols=True)

    def update(self, steps: int, record: dict[str, Any]) -> None:
        text = (f"it {record['iteration']} | {record['steps_per_second']:.0f} steps/s | "
                f"return {record['mean_return']:.2f} | symmetry {record['point']}")
        if self.bar is not None:
            self.bar.update(steps)
            self.bar.set_postfix_str(text)
        elif self.enabled:
            print(f"{record['total_steps']} steps | {text}", flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _prepare_out(cfg: TrainConfig, out: Path, resume: bool) -> dict[str, Any] | None:
    """Check the run directory; return the checkpoint to resume from (``None`` for a new run)."""
    ckpt = out / "checkpoint.pt"
    if not resume:
        if ckpt.exists():
            raise FileExistsError(f"{os.fspath(out)!r} already holds a run (checkpoint.pt); pass --resume to continue "
                                  f"it or choose another --out")
        out.mkdir(parents=True, exist_ok=True)
        save_toml(cfg, out / "config.toml")
        (out / "metrics.jsonl").write_text("")
        return None
    state = load_checkpoint(ckpt)
    saved = TrainConfig.from_dict(state["config"])
    diff = [f.name for f in dataclasses.fields(cfg) if f.name != "timesteps" and getattr(cfg, f.name) !=
            getattr(saved, f.name)]
    if diff:
        raise ValueError(f"cannot resume {os.fspath(out)!r} with a different configuration: fields {diff} differ "
                         f"(only timesteps may change)")
    save_toml(cfg, out / "config.toml")
    # drop metrics of iterations after the checkpoint (a run killed between the two writes)
    metrics = out / "metrics.jsonl"
    lines = metrics.read_text().splitlines() if metrics.exists() else []
    kept = [ln for ln in lines if ln.strip() and json.loads(ln)["iteration"] <= state["iteration"]]
    write_text_atomic(metrics, "".join(ln + "\n" for ln in kept))
    return state


def train(cfg: TrainConfig, out: str | os.PathLike, resume: bool = False, progress: bool = True,
          ) -> list[dict[str, Any]]:
    """Run (or resume) SARD on ``cfg`` in the run directory ``out`` until ``cfg.timesteps``.

    Parameters
    ----------
    cfg : TrainConfig
    out : path
        The run directory (created; must not hold a run unless ``resume``).
    resume : bool
        Continue the run in ``out`` from its checkpoint; ``cfg`` must equal the saved configuration except
        ``timesteps``.
    progress : bool
        Show a progress bar (tqdm if installed, else a line per iteration).

    Returns
    -------
    list of dict
        The metrics of the iterations run by this call (as appended to ``metrics.jsonl``).
    """
    if not isinstance(cfg, TrainConfig):
        raise TypeError(f"cfg must be a TrainConfig, got {type(cfg).__name__}")
    out = Path(out)
    state = _prepare_out(cfg, out, resume)
    torch.set_num_threads(learner_threads(cfg))
    agent = make_agent(cfg)
    optimiser = make_optimiser(agent, cfg)
    search = make_search(cfg)
    fixed = cfg.fixed_robot()
    iteration, env_steps, design_steps, best = 0, 0, 0, None
    if state is not None:
        agent.load_state_dict(state["agent"])
        optimiser.load_state_dict(state["optimiser"])
        search.load_state_dict(state["search"])
        iteration, env_steps, design_steps = state["iteration"], state["env_steps"], state["design_steps"]
        best = None if state["best"] is None else Best.from_dict(state["best"])
    sampler = make_sampler(cfg, agent)
    writer = _open_tensorboard(out)
    bar = _Progress(cfg.timesteps, env_steps + design_steps, progress)
    records = []
    start = time.perf_counter()
    try:
        while env_steps + design_steps < cfg.timesteps:
            iteration += 1
            torch.manual_seed(_seed(cfg, iteration, 0))
            point = search.current
            t0 = time.perf_counter()
            rollout = sampler.collect(point, seed=_seed(cfg, iteration, 1))
            t1 = time.perf_counter()
            values, boot = rollout_values(agent, rollout)
            adv, ret = gae(rollout.rewards, values, rollout.next_index, rollout.terminated, rollout.bootstrap_index,
                           boot, cfg.gamma, cfg.gae_lambda)
            stats = ppo_update(agent, optimiser, rollout, adv, ret, cfg)
            t2 = time.perf_counter()
            returns = [e.ret for e in rollout.episodes]
            mean_return = float(np.mean(returns))
            search.report(point, mean_return)
            next_point = search.step()
            env_steps += rollout.env_steps
            design_steps += rollout.design_steps
            for e in rollout.episodes:
                if best is None or e.ret > best.ret:
                    best = Best(e.ret, e.design, point.name, iteration)
            lower = sd.point_endpoints(point)[0]
            record = {
                "iteration": iteration, "point": point.name, "next_point": next_point.name,
                "total_steps": env_steps + design_steps, "env_steps": env_steps, "design_steps": design_steps,
                "batch_env_steps": rollout.env_steps, "batch_design_steps": rollout.design_steps,
                "batch_transitions": len(rollout), "workers_replaced": list(sampler.replaced),
                "episodes": len(rollout.episodes), "mean_return": mean_return,
                "max_return": float(max(returns)), "mean_length": float(np.mean([e.length for e in rollout.episodes]))
                if rollout.episodes else None,
                "terminated_fraction": float(np.mean([e.terminated for e in rollout.episodes]))
                if rollout.episodes else None,
                "mean_design_nodes": float(np.mean([len(D) for D in rollout.built])),
                "designs_symmetric": all(sd.is_symmetric(D, lower, atol=1e-6) for D in rollout.built),
                "best_return": None if best is None else best.ret,
                "policy_loss": stats.policy_loss, "value_loss": stats.value_loss, "approx_kl": stats.approx_kl,
                "clip_fraction": stats.clip_fraction, "first_ratio_error": stats.first_ratio_error,
                "minibatches": stats.minibatches,
                "sample_seconds": t1 - t0, "update_seconds": t2 - t1,
                "steps_per_second": len(rollout) / (t2 - t0), "wall_seconds": time.perf_counter() - start,
            }
            with open(out / "metrics.jsonl", "a") as f:
                f.write(json.dumps(record) + "\n")
            save_checkpoint(out / "checkpoint.pt", {
                "format": CHECKPOINT_FORMAT, "config": cfg.to_dict(), "iteration": iteration, "env_steps": env_steps,
                "design_steps": design_steps, "agent": agent.state_dict(), "optimiser": optimiser.state_dict(),
                "search": search.state_dict(), "best": None if best is None else best.to_dict(),
            })
            if best is not None and best.iteration == iteration:
                write_text_atomic(out / "best_design.json", json.dumps(best.to_dict(), indent=1))
                write_text_atomic(out / "best_design.xml", robots.to_mjcf(best.design) if fixed is None else
                            robots.to_mjcf(best.design, fixed.bounds, fixed.config))
            if writer is not None:
                for key, value in record.items():
                    if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
                        writer.add_scalar(key, value, env_steps + design_steps)
            records.append(record)
            bar.update(len(rollout), record)
    finally:
        bar.close()
        sampler.close()
        if writer is not None:
            writer.close()
    return records


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m sard.train", description=__doc__.split("\n")[0])
    p.add_argument("--task", choices=sorted(tasks.TASKS), help="the task (default: the config's)")
    p.add_argument("--timesteps", type=int, help="step budget, design steps included")
    p.add_argument("--seed", type=int)
    p.add_argument("--symmetry", help="search | fixed:<point name> | none")
    p.add_argument("--K", type=int, help="midpoints per lattice edge (1, 3, 5)")
    p.add_argument("--unstructured", action="store_true", default=None, help="search over every point")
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


def _config_from_args(args: argparse.Namespace) -> TrainConfig:
    overrides = {k: getattr(args, k) for k in ("task", "timesteps", "seed", "symmetry", "K", "unstructured", "design",
                                               "backend", "workers", "ray_address") if getattr(args, k) is not None}
    if args.resume:
        if args.out is None:
            raise ValueError("--resume needs --out, the run directory to continue")
        other = sorted(k for k in overrides if k != "timesteps")
        if other or args.config is not None or args.preset is not None:
            raise ValueError(f"--resume takes the run's saved configuration; only --timesteps may change (got "
                             f"{other + (['config'] if args.config else []) + (['preset'] if args.preset else [])})")
        saved = load_checkpoint(args.out / "checkpoint.pt")["config"]
        return TrainConfig.from_dict({**saved, **overrides})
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
        out = args.out or Path("runs") / f"{cfg.task}-{cfg.symmetry.replace(':', '_')}-s{cfg.seed}"
        records = train(cfg, out, resume=args.resume, progress=not args.no_progress)
    except (ValueError, FileNotFoundError, FileExistsError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if records:
        last = records[-1]
        print(f"done: {last['total_steps']} steps, iteration {last['iteration']}, mean return "
              f"{last['mean_return']:.3f}, symmetry {last['point']}; run directory {os.fspath(out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
