"""Replaying a run's best robot for the report: a still and a rollout of the run's trained controller (the mean
action) or, for a sard-nge run, of its best evolved open-loop sine gait (:class:`sard.gait.SineGait`).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

import numpy as np

import symdesign as sd
from symdesign.validation import check_int

from .env import TaskConfig
from .gait import SineGait
from .observations import pad_observation
from .report_runs import Run, checkpoint_agent_state
from .tasks import make_task

__all__ = ["render_best"]


def _controller(run: Run, design: Any, point_name: str) -> Callable[[dict[str, np.ndarray]], np.ndarray] | None:
    """The run's trained control policy (mean action) for ``design`` at ``point_name``; ``None`` without a
    checkpoint."""
    state = checkpoint_agent_state(run)
    if state is None:
        return None
    import torch

    from .policies import control_states, slot_directions
    from .sampler import point_input
    from .train import make_agent

    cfg = run.config
    agent = make_agent(cfg)
    agent.load_state_dict(state)
    agent.eval()
    space = cfg.space()
    point_vec = point_input(space.point(point_name), space)[1].unsqueeze(0)
    slots = np.zeros((1, cfg.max_nodes + 1, 2), dtype=np.float32)
    slots[0, :len(design) + 1] = slot_directions(design)

    def policy(obs: dict[str, np.ndarray]) -> np.ndarray:
        states = control_states(pad_observation(obs, cfg.max_nodes), slots, point_vec)
        with torch.no_grad():
            return agent.control(states).mean[0, :len(design)].clamp(-1.0, 1.0).numpy()

    return policy


def _gait(run: Run, env: Any) -> Callable[[Any], np.ndarray] | None:
    """The best individual's open-loop sine gait of a sard-nge run (``best_design.json``'s ``"gait"``), else
    ``None``."""
    gait = (run.best or {}).get("gait")
    if gait is None:
        return None
    return SineGait(np.array(gait["params"], dtype=np.float64), gait["frequency"], env.dt)


def render_best(run: Run, png: str | os.PathLike, gif: str | os.PathLike | None, steps: int = 80) -> int:
    """Render ``run``'s best design: a still to ``png`` and a rollout of ``steps`` control steps of the run's
    controller to ``gif`` (of a sard-nge run: its best evolved sine gait); returns the number of GIF frames (0, and
    no GIF, where ``gif`` is ``None`` or ``steps`` is 0). Raises :class:`sard.render.RenderUnavailable` where no GL
    backend works."""
    from .render import save_png, save_rollout

    check_int(steps, "steps", low=0)
    if run.best is None:
        raise ValueError(f"run {os.fspath(run.path)!r} has no best_design.json")
    design = sd.DesignGraph.from_dict(run.best["design"])
    fixed = run.config.fixed_robot()  # a control-only run (e.g. the Ant) is built with its own settings
    extra = {} if fixed is None else {"config": TaskConfig(bounds=fixed.bounds, build=fixed.config)}
    # a still alone steps no physics: its env needs some episode length all the same
    env = make_task(run.task, design, render_mode="rgb_array", max_episode_steps=steps or 1, **extra)
    try:
        save_png(env, png, seed=run.seed)
        if gif is None or steps == 0:
            return 0
        policy = _gait(run, env)
        if policy is None:
            policy = _controller(run, design, run.best["point"])
        return save_rollout(env, gif, steps=steps, seed=run.seed, policy=policy)
    finally:
        env.close()
