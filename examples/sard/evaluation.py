"""Fresh evaluations of symmetry points for the ``"neighbours"`` estimator: complete episodes of the current policy.

:class:`Evaluator` runs ``episodes`` environments side by side through the pipeline's own
:class:`~sard.sampler.Sampler`, one episode each, designed and controlled by the current policy at the point under
evaluation. The sampler finishes every episode it starts and starts new ones only while its batch is short of
``batch_size`` transitions (:func:`~sard.sampler.keeps_starting`); with ``batch_size = 1`` each environment runs
exactly one complete episode, so the value is the mean return of ``episodes`` independent complete episodes, and
every transition collected for them, design steps included, is its cost in the step budget.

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
from .sampler import Sampler

__all__ = ["Evaluation", "Evaluator"]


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


class Evaluator:
    """Evaluates points with ``episodes`` complete episodes of ``agent``'s current policy (module docstring).

    Parameters
    ----------
    cfg : TrainConfig
        The run's configuration (its task, design space and episode length).
    agent : Agent
        The policy being trained (read, never updated).
    episodes : int
        Environments run side by side, one counted episode each.

    Examples
    --------
    >>> from sard.train import make_agent
    >>> cfg = TrainConfig(num_envs=2, batch_size=60, minibatch_size=60, max_episode_steps=10, gnn=(8,), jsmlp=(8,))
    >>> Evaluator(cfg, make_agent(cfg), episodes=3).episodes
    3
    """

    def __init__(self, cfg: TrainConfig, agent: Agent, episodes: int) -> None:
        episodes = check_int(episodes, "episodes", low=1)
        self.episodes = episodes
        self.sampler = Sampler(cfg, agent, num_envs=episodes, batch_size=1)  # one complete episode per env

    def evaluate(self, point: sd.Point, seed: int | Sequence[int]) -> Evaluation:
        """Run the episodes under ``point`` (``seed`` seeds the environments; torch's global generator, seeded by
        the caller, the policy's samples) and return their mean return and cost.

        Raises
        ------
        RuntimeError
            If the sampler did not return exactly one complete episode per environment.
        """
        batch = self.sampler.collect(point, seed=seed)
        if len(batch.episodes) != self.episodes:
            raise RuntimeError(f"the evaluation of {point.name} returned {len(batch.episodes)} episodes; expected "
                               f"{self.episodes}, one complete episode per environment")
        return Evaluation(float(np.mean([e.ret for e in batch.episodes])), len(batch.episodes), batch.env_steps,
                          batch.design_steps)

    def close(self) -> None:
        """Close the evaluation's environments."""
        self.sampler.close()
