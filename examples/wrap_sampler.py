"""The recipe: make an existing Transform2Act-like design sampler symmetric in a few lines.

``ToyTransform2ActPolicy`` stands in for your policy: a batch of design graphs in, per-node distributions out
(here a positional tuple, like Transform2Act's ``(control_dist, attr_dist, skel_dist, ...)``). The lines marked
``# symdesign`` are all that changes in the sampler; PPO code stays as it is.

Run: ``python examples/wrap_sampler.py``.
"""

from __future__ import annotations

import torch

import symdesign as sd
from symdesign.adapters.transform2act import AttributeLayout, SymmetricDesignPolicy, apply_symmetric_skeleton


class ToyTransform2ActPolicy(torch.nn.Module):
    """Per-node features in; (control, attribute, skeleton) distributions out, over the packed nodes."""

    def __init__(self) -> None:
        super().__init__()
        self.net = torch.nn.Linear(3, 3 + 4)

    def forward(self, feats: torch.Tensor) -> tuple:
        out = self.net(feats)
        skel = torch.distributions.Categorical(logits=out[:, :3])
        attr = torch.distributions.Normal(out[:, 3:], 0.3 * torch.ones_like(out[:, 3:]))
        return None, attr, skel


def features(designs: list[sd.DesignGraph], group: sd.Dihedral) -> torch.Tensor:
    u = group.slot_vectors()
    return torch.tensor([[*u[a[0]], len(a)] for D in designs for a in D.nodes], dtype=torch.float32)


def main() -> None:
    group = sd.Dihedral(4)
    designs = [sd.DesignGraph(4, scalar_dim=1, vector_dim=3) for _ in range(8)]
    policy = ToyTransform2ActPolicy()

    search = sd.SymmetrySearch(sd.SymmetrySpace(group, K=3), epsilon=0.1, seed=0)        # symdesign
    policy = SymmetricDesignPolicy(policy, AttributeLayout(scalars=(0,), vector=(1, 2, 3)),  # symdesign
                                   extract=lambda out: (out[2], out[1]))                   # symdesign
    for _ in range(3):  # skeleton steps
        dists = policy(features(designs, group), designs=designs, points=search.current)  # symdesign
        actions = dists.skeleton.sample()
        log_prob = dists.skeleton.log_prob(actions)  # what PPO stores: each orbit counted once
        designs = [apply_symmetric_skeleton(D, a, search.current, max_depth=3, max_children=2)  # symdesign
                   for D, a in zip(designs, dists.split(actions))]
    dists = policy(features(designs, group), designs=designs, points=search.current)
    attrs = dists.attributes.sample()  # scalars copied per orbit, vectors projected by Pi
    for D, a in zip(designs, dists.split(attrs)):
        D.set_attributes(scalars=a[:, :1], vectors=a[:, 1:])
    print(f"point {search.current.name}: {[len(D) for D in designs]} nodes, "
          f"stabilizers {[sd.stabilizer(D, atol=1e-5).name for D in designs]}, "
          f"log-prob of the last skeleton step {float(log_prob.detach().sum()):.2f}")
    search.report(search.current, mean_reward=0.0)                                        # symdesign
    print("next point:", search.step().name)                                             # symdesign


if __name__ == "__main__":
    main()
