"""Fresh evaluations of symmetry points for the ``"neighbours"`` estimator: complete episodes of the current policy.

:class:`Evaluator` runs ``episodes`` environments side by side through the pipeline's own
:class:`~sard.sampler.Sampler` (its public ``collect``), one episode each, designed and controlled by the current
policy at the point under evaluation. The value is the mean return of each environment's *first* episode (an
independent draw per environment, whatever its length, so short episodes are not over-represented); every
transition the sampler collected for it, design steps included, is its cost in the step budget.

The sampler's batch is sized so that those first episodes fit: ``episodes * (skeleton_steps + 1 +
max_episode_steps)`` transitions, the most they can take. A sampler that finishes every episode it starts
(:mod:`sard.sampler`) then returns all of them complete; one that cuts the running episodes at the batch's end may
cut a first episode when other environments restarted early, and that episode is left out
(:attr:`Evaluation.episodes` says how many counted).

Examples
--------
>>> import torch
>>> from sard.config import TrainConfig
>>> from sard.train import make_agent
>>> cfg = TrainConfig(num_envs=2, batch_size=60, minibatch_size=60, max_episode_steps=10, gnn=(8,), jsmlp=(8,))
>>> evaluator = Evaluator(cfg, make_agent(cfg), episodes=2)
>>> _ = torch.manual_seed(0); e = evaluator.evaluate(cfg.space().group.trivial, seed=0); evaluator.close()
>>> e.episodes, e.steps == e.env_steps + e.design_steps > 0
(2, True)
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

import symdesign as sd
from symdesign.validation import check_int

from .config import TrainConfig
from .policies import Agent
from .sampler import Episode, RolloutBatch, Sampler

__all__ = ["Evaluation", "Evaluator", "first_episodes"]


@dataclass(frozen=True)
class Evaluation:
    """The result of one evaluation of a point.

    Attributes
    ----------
    mean_return : float
        The mean return of the counted episodes.
    episodes : int
        How many episodes counted (one per environment that finished its first episode).
    env_steps, design_steps : int
        What the evaluation cost: every control and design transition collected for it.

    Examples
    --------
    >>> Evaluation(1.5, 2, 40, 12).steps
    52
    """

    mean_return: float
    episodes: int
    env_steps: int
    design_steps: int

    @property
    def steps(self) -> int:
        """The evaluation's cost in the step budget: ``env_steps + design_steps``."""
        return self.env_steps + self.design_steps


def first_episodes(batch: RolloutBatch, envs: int) -> list[Episode]:
    """Each environment's first episode of ``batch`` that finished in it: the episodes whose design is one of the
    first ``envs`` designs built (the sampler hands them to environments ``0, ..., envs - 1`` at the start).

    Examples
    --------
    >>> import symdesign as sd
    >>> from types import SimpleNamespace
    >>> a, b, c = (sd.DesignGraph(4) for _ in range(3))
    >>> batch = SimpleNamespace(built=[a, b, c], episodes=[Episode(1.0, 3, c, True), Episode(2.0, 5, a, False)])
    >>> [e.ret for e in first_episodes(batch, 2)]
    [2.0]
    """
    first = {id(D) for D in batch.built[:envs]}
    return [e for e in batch.episodes if id(e.design) in first]


class Evaluator:
    """Evaluates points with ``episodes`` complete episodes of ``agent``'s current policy (module docstring).

    Parameters
    ----------
    cfg : TrainConfig
        The run's configuration (its task, design space and episode length; ``num_envs`` and ``batch_size`` are
        replaced by the evaluation's own).
    agent : Agent
        The policy being trained (read, never updated).
    episodes : int
        Environments run side by side, one counted episode each.

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=60, minibatch_size=60, max_episode_steps=10, gnn=(8,), jsmlp=(8,))
    >>> Evaluator(cfg, make_agent(cfg), episodes=3).batch_size
    48
    """

    def __init__(self, cfg: TrainConfig, agent: Agent, episodes: int) -> None:
        episodes = check_int(episodes, "episodes", low=1)
        self.episodes = episodes
        self.batch_size = episodes * (cfg.skeleton_steps + 1 + cfg.max_episode_steps)
        own = TrainConfig.from_dict({**cfg.to_dict(), "num_envs": episodes, "batch_size": self.batch_size,
                                     "minibatch_size": 1})
        self.sampler = Sampler(own, agent)

    def evaluate(self, point: sd.Point, seed: int | Sequence[int]) -> Evaluation:
        """Run the episodes under ``point`` (``seed`` seeds the environments; torch's global generator, seeded by
        the caller, the policy's samples) and return their mean return and cost.

        Raises
        ------
        RuntimeError
            If no environment finished its first episode (cannot happen with a sampler that finishes every
            episode it starts).
        """
        batch = self.sampler.collect(point, seed=seed)
        counted = first_episodes(batch, self.episodes)
        if not counted:
            raise RuntimeError(f"the evaluation of {point.name} finished no episode in {len(batch)} transitions")
        return Evaluation(float(np.mean([e.ret for e in counted])), len(counted), batch.env_steps,
                          batch.design_steps)

    def close(self) -> None:
        """Close the evaluation's environments."""
        self.sampler.close()
