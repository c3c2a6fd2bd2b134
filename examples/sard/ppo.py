"""PPO with GAE over a :class:`~sard.sampler.RolloutBatch` of the design MDP (design and control transitions alike).

Advantages (:func:`gae`) follow each episode's chain of transitions: ``delta_i = r_i + gamma V(s'_i) - V(s_i)``
with ``V(s'_i)`` the value of the next transition's state, of the stored bootstrap state where the episode was
truncated (time limit, or the batch's end), and 0 where it terminated; ``A_i = delta_i + gamma lambda A_next``.
Advantages are normalised over the batch. Each epoch shuffles all transitions into minibatches; a minibatch runs
the value network once over all its states and each policy tower once over the states of its stage, and takes one
Adam step on the clipped surrogate plus half the squared value error (policy and value parameters have their own
learning rates and gradient-norm clips). :attr:`UpdateStats.first_ratio_error` is ``max |ratio - 1|`` on the first
minibatch before any gradient step: 0 up to float error, since the stored log-probabilities are those of what was
sampled.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import torch

import symdesign as sd

from .config import TrainConfig
from .policies import Agent, EpisodeStage, PolicyInput
from .sampler import RolloutBatch

__all__ = ["UpdateStats", "gae", "make_optimiser", "minibatch_log_prob", "ppo_update", "rollout_values"]


@dataclass
class UpdateStats:
    """What one PPO update reports (means over its minibatches, but ``first_ratio_error``)."""

    policy_loss: float
    value_loss: float
    approx_kl: float
    clip_fraction: float
    first_ratio_error: float
    minibatches: int
    seconds: float


def make_optimiser(agent: Agent, cfg: TrainConfig) -> torch.optim.Adam:
    """Adam with two parameter groups: the policy (``lr_policy``) and the value network (``lr_value``).

    >>> from sard.policies import NODE_INPUT_DIM
    >>> opt = make_optimiser(Agent(NODE_INPUT_DIM, 4, 3, 2), TrainConfig())
    >>> [g["lr"] for g in opt.param_groups]
    [0.0003, 0.001]
    """
    return torch.optim.Adam([{"params": agent.policy_parameters(), "lr": cfg.lr_policy},
                             {"params": agent.value_parameters(), "lr": cfg.lr_value}])


def _values(agent: Agent, states: PolicyInput, chunk: int) -> np.ndarray:
    with torch.no_grad():
        return np.concatenate([np.zeros(0)] + [agent.value(states[i:i + chunk]).double().numpy()
                                               for i in range(0, len(states), chunk)])


def rollout_values(agent: Agent, rollout: RolloutBatch, chunk: int = 4096) -> tuple[np.ndarray, np.ndarray]:
    """The value of every state and of every bootstrap state, batched in chunks of ``chunk`` states."""
    return _values(agent, rollout.states, chunk), _values(agent, rollout.bootstrap_states, chunk)


def gae(rewards: np.ndarray, values: np.ndarray, next_index: np.ndarray, terminated: np.ndarray,
        bootstrap_index: np.ndarray, bootstrap_values: np.ndarray, gamma: float, lam: float,
        ) -> tuple[np.ndarray, np.ndarray]:
    """Generalised advantage estimation over episode chains (see the module docstring).

    Transitions must be in an order where each one's successor ``next_index[i]`` comes after it; ``-1`` ends an
    episode, by termination where ``terminated[i]``, else by truncation with the value ``bootstrap_values[k]`` for
    ``i = bootstrap_index[k]``.

    Returns
    -------
    advantages, returns : ndarray

    Examples
    --------
    >>> import numpy as np
    >>> adv, ret = gae(np.array([0.0, 1.0]), np.array([0.5, 0.5]), np.array([1, -1]), np.array([False, True]),
    ...                np.zeros(0, int), np.zeros(0), gamma=1.0, lam=1.0)
    >>> adv.tolist(), ret.tolist()
    ([0.5, 0.5], [1.0, 1.0])
    """
    N = len(rewards)
    next_value = np.zeros(N)
    has_next = next_index >= 0
    next_value[has_next] = values[next_index[has_next]]
    next_value[bootstrap_index] = bootstrap_values
    if np.any(terminated & has_next) or np.any(terminated[bootstrap_index]):
        raise ValueError("a terminated transition cannot have a successor or a bootstrap value")
    delta = rewards + gamma * next_value - values
    adv = np.zeros(N)
    nxt = next_index.tolist()
    d = delta.tolist()
    out = [0.0] * N
    for i in range(N - 1, -1, -1):
        j = nxt[i]
        out[i] = d[i] + (gamma * lam * out[j] if j >= 0 else 0.0)
    adv[:] = out
    return adv, adv + values


def minibatch_log_prob(agent: Agent, rollout: RolloutBatch, index: torch.Tensor, cfg: TrainConfig) -> torch.Tensor:
    """The current log-probability of the stored actions of transitions ``index`` (one forward per stage)."""
    states = rollout.states[index]
    points = rollout.transition_points() if rollout.mix else None  # a mixed batch: each design at its own point
    out = torch.zeros(len(index))
    for stage in (EpisodeStage.CONTROL, EpisodeStage.SKELETON, EpisodeStage.ATTRIBUTE):
        pos = torch.nonzero(states.stage == stage).squeeze(1)
        if len(pos) == 0:
            continue
        st = states[pos]
        if stage == EpisodeStage.CONTROL:
            dist = agent.control(st)
            out[pos] = (dist.log_prob(rollout.actions[index[pos]]) * st.mask[:, 1:]).sum(1)
            continue
        ids = index[pos].tolist()
        designs = [rollout.designs[i] for i in ids]
        action = torch.cat([rollout.design_actions[i] for i in ids])
        batch = sd.DesignBatch(designs, [points[i] for i in ids] if rollout.mix else rollout.point)
        if stage == EpisodeStage.SKELETON:
            mask = torch.from_numpy(np.concatenate(
                [sd.skeleton_action_mask(D, cfg.max_depth, cfg.max_children) for D in designs]))
            out[pos] = batch.sum_per_design(agent.design_distributions(st, batch, None, mask).skeleton.log_prob(action))
        else:
            dist = agent.design_distributions(st, batch, None).attributes
            out[pos] = batch.sum_per_design(dist.log_prob(action))
    return out


def ppo_update(agent: Agent, optimiser: torch.optim.Optimizer, rollout: RolloutBatch, advantages: np.ndarray,
               returns: np.ndarray, cfg: TrainConfig) -> UpdateStats:
    """``cfg.epochs`` epochs of clipped PPO over ``rollout`` in minibatches of ``cfg.minibatch_size``; the
    minibatch order comes from torch's global generator."""
    start = time.perf_counter()
    adv = torch.as_tensor(advantages, dtype=torch.float32)
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    ret = torch.as_tensor(returns, dtype=torch.float32)
    old = rollout.log_prob
    policy_params, value_params = agent.policy_parameters(), agent.value_parameters()
    sums = np.zeros(4)
    first_ratio_error = float("nan")
    count = 0
    for _ in range(cfg.epochs):
        perm = torch.randperm(len(rollout))
        for k in range(0, len(perm), cfg.minibatch_size):
            index = perm[k:k + cfg.minibatch_size]
            log_prob = minibatch_log_prob(agent, rollout, index, cfg)
            value = agent.value(rollout.states[index])
            log_ratio = log_prob - old[index]
            ratio = log_ratio.exp()
            a = adv[index]
            policy_loss = -torch.min(ratio * a, ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * a).mean()
            value_loss = 0.5 * (value - ret[index]).pow(2).mean()
            optimiser.zero_grad()
            (policy_loss + value_loss).backward()
            torch.nn.utils.clip_grad_norm_(policy_params, cfg.max_grad_norm)
            torch.nn.utils.clip_grad_norm_(value_params, cfg.max_grad_norm)
            optimiser.step()
            with torch.no_grad():
                policy_loss, value_loss = policy_loss.detach(), value_loss.detach()
                if count == 0:
                    first_ratio_error = float((ratio - 1).abs().max())
                kl = float(((ratio - 1) - log_ratio).mean())
                clipped = float(((ratio - 1).abs() > cfg.clip).float().mean())
            sums += [policy_loss.item(), value_loss.item(), kl, clipped]
            count += 1
    means = sums / max(count, 1)
    return UpdateStats(policy_loss=means[0], value_loss=means[1], approx_kl=means[2], clip_fraction=means[3],
                       first_ratio_error=first_ratio_error, minibatches=count, seconds=time.perf_counter() - start)
