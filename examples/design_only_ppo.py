"""A design-only learning problem with PPO and the wrapped (symmetric) sampler; no simulator.

An episode designs one robot: ``skeleton_steps`` skeleton steps from the initial design (torso + n root slots),
then one attribute step; its reward is computed from the design alone (:func:`design_reward`). The best design is
known and Dih_n-symmetric: one child below every root slot, limbs pointing radially outwards (0.4 m, then 0.3 m),
every scalar at 0.5. The policy is a per-node MLP; the adapter makes its skeleton and attribute distributions
symmetric at ``Config.point``, so every sampled design is symmetric and PPO scores what was applied.

Run: ``python examples/design_only_ppo.py`` (about ten seconds on a laptop CPU).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import torch
from torch import nn

import symdesign as sd
from symdesign.adapters.transform2act import AttributeLayout, SymmetricDesignPolicy, apply_symmetric_skeleton


@dataclass
class Config:
    """Everything the run depends on."""

    n: int = 4
    point: str = "H_{2,0}"
    skeleton_steps: int = 2
    max_depth: int = 2
    max_children: int = 1
    episodes: int = 64  # per PPO batch
    iterations: int = 30
    epochs: int = 4
    lr: float = 3e-3
    clip: float = 0.2
    hidden: int = 64
    seed: int = 0
    threads: int = 1  # tiny networks: one thread is faster than several
    layout: AttributeLayout = field(default_factory=lambda: AttributeLayout(scalars=(0,), vector=(1, 2, 3)))


def target_vectors(design: sd.DesignGraph, group: sd.Dihedral) -> np.ndarray:
    """The optimal offset of every node: radially outwards from its slot, 0.4 m at depth 1 and 0.3 m below."""
    u = group.slot_vectors()[[a[0] for a in design.nodes]]
    length = np.where(design.depths() == 1, 0.4, 0.3)[:, None]
    return np.concatenate([u * length, np.zeros((len(design), 1))], axis=1)


def design_reward(design: sd.DesignGraph, group: sd.Dihedral) -> float:
    """0 at the optimum; minus the missing/extra limbs (per slot), the offset error and the scalar error."""
    count = -abs(len(design) - 2 * design.n) / design.n
    if len(design) == 0:
        return count - 1.0
    offset = -float(np.mean(np.sum((design.vectors - target_vectors(design, group)) ** 2, axis=1)))
    scalar = -float(np.mean((design.scalars - 0.5) ** 2))
    return count + offset + scalar


def node_features(designs: list[sd.DesignGraph], group: sd.Dihedral, stage: int) -> torch.Tensor:
    """Per-node inputs, packed: slot direction, depth, child count, stage (0 skeleton, 1 attributes)."""
    rows = []
    angles = group.slot_angles()
    for D in designs:
        for a in D.nodes:
            rows.append([np.cos(angles[a[0]]), np.sin(angles[a[0]]), len(a) / 2, len(D.children(a)), stage])
    return torch.tensor(rows, dtype=torch.float32)


class DesignPolicy(nn.Module):
    """A Transform2Act-like design policy (an MLP per node, no graph layers): features in, per-node
    distributions out, skeleton logits masked to the legal actions."""

    def __init__(self, width: int, hidden: int) -> None:
        super().__init__()
        self.body = nn.Sequential(nn.Linear(5, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh())
        self.skeleton_head = nn.Linear(hidden, 3)
        self.attribute_head = nn.Linear(hidden, width)
        self.log_std = nn.Parameter(torch.full((width,), -1.0))

    def forward(self, feats: torch.Tensor, mask: torch.Tensor) -> tuple[torch.distributions.Distribution, ...]:
        h = self.body(feats)
        logits = self.skeleton_head(h).masked_fill(~mask, -1e9)
        mean = self.attribute_head(h)
        return torch.distributions.Categorical(logits=logits), torch.distributions.Normal(mean, self.log_std.exp())


@dataclass
class Step:
    """One design step of a batch of episodes, as PPO needs it again."""

    feats: torch.Tensor
    mask: torch.Tensor
    batch: sd.DesignBatch
    action: torch.Tensor
    log_prob: torch.Tensor  # per episode
    stage: int


def rollout(cfg: Config, policy: SymmetricDesignPolicy, group: sd.Dihedral, point: sd.Point,
            ) -> tuple[list[Step], torch.Tensor, list[sd.DesignGraph]]:
    """Design ``cfg.episodes`` robots; return the steps, the rewards and the designs."""
    designs = [sd.DesignGraph(cfg.n, scalar_dim=1, vector_dim=3) for _ in range(cfg.episodes)]
    steps = []
    with torch.no_grad():
        for t in range(cfg.skeleton_steps + 1):
            stage = int(t == cfg.skeleton_steps)
            feats = node_features(designs, group, stage)
            mask = torch.as_tensor(np.concatenate(
                [sd.skeleton_action_mask(D, cfg.max_depth, cfg.max_children) for D in designs]))
            dists = policy(feats, mask, designs=designs, points=point)
            if stage == 0:
                action = dists.skeleton.sample()
                lp = dists.batch.sum_per_design(dists.skeleton.log_prob(action))
                designs = [apply_symmetric_skeleton(D, a, point, cfg.max_depth, cfg.max_children)
                           for D, a in zip(designs, dists.split(action))]
            else:
                action = dists.attributes.sample()
                lp = dists.batch.sum_per_design(dists.attributes.log_prob(action))
                for D, attrs in zip(designs, dists.split(action)):
                    D.set_attributes(scalars=attrs[:, list(cfg.layout.scalars)],
                                     vectors=attrs[:, list(cfg.layout.vector)])
            steps.append(Step(feats, mask, dists.batch, action, lp, stage))
    rewards = torch.tensor([design_reward(D, group) for D in designs])
    return steps, rewards, designs


def ppo_update(cfg: Config, policy: SymmetricDesignPolicy, optimiser: torch.optim.Optimizer, steps: list[Step],
               rewards: torch.Tensor) -> float:
    """Clipped PPO on every design step, with the batch-mean reward as baseline (gamma = 1, one final reward)."""
    adv = (rewards - rewards.mean()) / (rewards.std() + 1e-8)
    loss_value = 0.0
    for _ in range(cfg.epochs):
        loss = torch.zeros(())
        for st in steps:
            dists = policy(st.feats, st.mask, designs=st.batch)
            dist = dists.skeleton if st.stage == 0 else dists.attributes
            lp = st.batch.sum_per_design(dist.log_prob(st.action))
            ratio = torch.exp(lp - st.log_prob)
            loss = loss - torch.min(ratio * adv, ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * adv).mean()
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        loss_value = float(loss.detach())
    return loss_value


def train(cfg: Config) -> dict[str, list[float]]:
    """Run the design-only PPO loop; returns the mean reward per iteration and whether all designs were symmetric."""
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    group = sd.Dihedral(cfg.n)
    point = sd.SymmetrySpace(group, K=3).point(cfg.point)
    policy = SymmetricDesignPolicy(DesignPolicy(cfg.layout.width, cfg.hidden), cfg.layout)
    optimiser = torch.optim.Adam(policy.parameters(), lr=cfg.lr)
    history: dict[str, list[float]] = {"mean_reward": [], "symmetric": []}
    lower = sd.point_endpoints(point)[0]
    for _ in range(cfg.iterations):
        steps, rewards, designs = rollout(cfg, policy, group, point)
        history["mean_reward"].append(float(rewards.mean()))
        history["symmetric"].append(float(all(sd.is_symmetric(D, lower, atol=1e-5) for D in designs)))
        ppo_update(cfg, policy, optimiser, steps, rewards)
    return history


if __name__ == "__main__":
    hist = train(Config())
    for i in range(0, len(hist["mean_reward"]), 5):
        print(f"iteration {i:3d}: mean reward {hist['mean_reward'][i]:+.3f}")
    print(f"final mean reward {hist['mean_reward'][-1]:+.3f}; every design symmetric: {all(hist['symmetric'])}")
