"""Policies, an environment and agents of our own in Transform2Act's and BodyGen's exact shapes, for the tests and
the benchmark (written for them; no code of either project is copied, and nothing here needs the network).

* the state: ``[obs, edges, stage, num_nodes, body_ind]`` (Transform2Act; ``tensorfy`` leaves entries 2 and up as
  numpy) or BodyGen's nine entries (``body_ind`` a tensor, plus depths, heights, distances and a position code);
* ``obs`` rows: one per body, torso first, bodies in creation order, columns ``attr_fixed | sim | design`` with
  Transform2Act's Ant's 5 design columns (offset x, y, size, ext_start, gear);
* the networks return Transform2Act's positional tuple (BodyGen's ``reconfig`` variant: 12 entries, a fourth
  stage with a Bernoulli per joint) with khrylib-style ``Categorical`` / ``DiagGaussian`` distributions, and have
  Transform2Act's ``select_action`` / ``get_log_prob`` (control term and per-state cumulative sums);
* the agents: Transform2Act's ``optimize`` -> ``optimize_policy`` -> ``sample`` / ``update_params`` (PPO with
  ``batch_design`` minibatches); BodyGen's normalises the whole observation (``uni_obs_norm``) before the policy.

:func:`install` registers them under the two projects' module names (``design_opt.agents.transform2act_agent``,
``design_opt.agents.genesis_agent``, ...), so that ``docs/transform2act.md`` runs verbatim.
"""

from __future__ import annotations

import sys
import types
from collections import defaultdict
from types import SimpleNamespace

import numpy as np
import torch
from torch import nn
from torch.distributions import Bernoulli, Normal

DESIGN_DIM, MAX_DEPTH, MAX_CHILDREN = 5, 4, 2


# ------------------------------------------------------------------------------------- khrylib-style pieces
class Categorical(torch.distributions.Categorical):
    """khrylib's: ``log_prob`` keeps a column, ``sample()`` takes no shape, an optional uniform mixture."""

    def __init__(self, probs=None, logits=None, uniform_prob=0.0):
        super().__init__(probs, logits)
        self.uniform_prob = uniform_prob

    def log_prob(self, value):
        lp = super().log_prob(value).unsqueeze(1)
        if self.uniform_prob:
            lp = lp * (1 - self.uniform_prob) + np.log(1 / self.logits.shape[-1]) * self.uniform_prob
        return lp

    def sample(self):
        return super().sample()

    def mean_sample(self):
        return self.probs.argmax(dim=1)


class DiagGaussian(Normal):
    """khrylib's: ``log_prob`` summed over the columns to ``(N, 1)``."""

    def log_prob(self, value):
        return super().log_prob(value).sum(1, keepdim=True)

    def mean_sample(self):
        return self.loc


class RunningNorm(nn.Module):
    """``(x - mean) / std`` with running estimates, clipped; updated in training mode."""

    def __init__(self, dim, clip=10.0):
        super().__init__()
        self.clip = clip
        self.register_buffer("n", torch.tensor(0))
        self.register_buffer("mean", torch.zeros(dim))
        self.register_buffer("var", torch.ones(dim))

    def forward(self, x):
        if self.training:
            with torch.no_grad():
                var, mean = torch.var_mean(x, dim=0, unbiased=False)
                w = self.n / (self.n + len(x))
                self.var[:] = w * self.var + (1 - w) * var + w * (1 - w) * (mean - self.mean) ** 2
                self.mean[:] = w * self.mean + (1 - w) * mean
                self.n += len(x)
        if self.n > 0:
            x = ((x - self.mean) / (self.var.sqrt() + 1e-8)).clamp(-self.clip, self.clip)
        return x


class GraphTower(nn.Module):
    """Transform2Act's tower: ``graph_conv`` layers (own row plus the sum over neighbours), then an MLP."""

    def __init__(self, in_dim, gnn=(64, 64, 64), mlp=(128, 128)):
        super().__init__()
        dims = [in_dim, *gnn]
        self.own = nn.ModuleList(nn.Linear(a, b) for a, b in zip(dims[:-1], dims[1:]))
        self.nbr = nn.ModuleList(nn.Linear(a, b, bias=False) for a, b in zip(dims[:-1], dims[1:]))
        layers, d = [], dims[-1]
        for h in mlp:
            layers += [nn.Linear(d, h), nn.Tanh()]
            d = h
        self.mlp, self.out_dim = nn.Sequential(*layers), d

    def forward(self, x, edges):
        for own, nbr in zip(self.own, self.nbr):
            agg = torch.zeros_like(x).index_add_(0, edges[1], x[edges[0]])
            x = torch.tanh(own(x) + nbr(agg))
        return self.mlp(x)


def _per_state(lp_nodes, num_nodes_cum):
    """Transform2Act's per-state sums: a cumulative sum read at each state's last row, differenced."""
    cum = torch.cumsum(lp_nodes, dim=0)[torch.LongTensor(num_nodes_cum) - 1]
    return torch.cat([cum[[0]], cum[1:] - cum[:-1]])


# ------------------------------------------------------------------------------------- Transform2Act's policy
class Transform2ActPolicy(nn.Module):
    """Transform2Act's ``Transform2ActPolicy`` in shape: three towers, the positional output tuple, its
    ``select_action`` and ``get_log_prob``."""

    STAGES = ("skel_trans", "attr_trans", "execution")

    def __init__(self, cfg, agent):
        super().__init__()
        self.cfg, self.agent = cfg, agent
        self.attr_fixed_dim, self.sim_obs_dim = agent.attr_fixed_dim, agent.sim_obs_dim
        self.attr_design_dim = agent.attr_design_dim
        self.control_action_dim = agent.control_action_dim
        self.action_dim = self.control_action_dim + self.attr_design_dim + 1
        self.skel_uniform_prob = cfg.get("skel_uniform_prob", 0.0)
        design_in = self.attr_fixed_dim + self.attr_design_dim
        gnn, mlp = cfg.get("gnn", (64, 64, 64)), cfg.get("mlp", (128, 128))
        self.skel_norm, self.attr_norm = RunningNorm(design_in), RunningNorm(design_in)
        self.control_norm = RunningNorm(self.attr_fixed_dim + self.sim_obs_dim + self.attr_design_dim)
        self.skel_tower, self.attr_tower = GraphTower(design_in, gnn, mlp), GraphTower(design_in, gnn, mlp)
        self.control_tower = GraphTower(self.control_norm.mean.numel(), gnn, mlp)
        self.skel_logits = nn.Linear(mlp[-1], 3)
        self.attr_mean = nn.Linear(mlp[-1], self.attr_design_dim)
        self.control_mean = nn.Linear(mlp[-1], self.control_action_dim)
        self.attr_log_std = nn.Parameter(torch.full((1, self.attr_design_dim), cfg.get("attr_log_std", -2.3)))
        self.control_log_std = nn.Parameter(torch.full((1, self.control_action_dim), cfg.get("control_log_std", 0.0)))

    def batch_data(self, x):
        obs, edges, _, num_nodes, _ = zip(*x)
        obs = torch.cat(obs)
        num_nodes = np.concatenate(num_nodes)
        num_nodes_cum = np.cumsum(num_nodes)
        offsets = np.repeat(np.concatenate([[0], num_nodes_cum[:-1]]), [e.shape[1] for e in edges])
        edges = torch.cat(edges, dim=1) + torch.as_tensor(offsets)
        return obs, edges, num_nodes_cum

    def _design_obs(self, obs):
        return torch.cat((obs[:, :self.attr_fixed_dim], obs[:, -self.attr_design_dim:]), dim=-1)

    def _masks(self, x, stages):
        x_dict, node_mask, state_mask = defaultdict(list), defaultdict(list), defaultdict(list)
        total = 0
        for x_i in x:
            num, cur = x_i[3].item(), stages[int(x_i[2].item())]
            x_dict[cur].append(x_i)
            for s in stages:
                node_mask[s] += [cur == s] * num
                state_mask[s].append(cur == s)
            total += num
        return (x_dict, {s: torch.BoolTensor(node_mask[s]) for s in stages},
                {s: torch.BoolTensor(state_mask[s]) for s in stages}, total)

    def forward(self, x):
        x_dict, node_mask, state_mask, total = self._masks(x, self.STAGES)
        control_dist = attr_dist = skel_dist = cum_c = cum_a = cum_s = None
        if x_dict["execution"]:
            obs, edges, cum_c = self.batch_data(x_dict["execution"])
            mean = self.control_mean(self.control_tower(self.control_norm(obs), edges))
            control_dist = DiagGaussian(mean, self.control_log_std.expand_as(mean).exp())
        if x_dict["attr_trans"]:
            obs, edges, cum_a = self.batch_data(x_dict["attr_trans"])
            mean = self.attr_mean(self.attr_tower(self.attr_norm(self._design_obs(obs)), edges))
            attr_dist = DiagGaussian(mean, self.attr_log_std.expand_as(mean).exp())
        if x_dict["skel_trans"]:
            obs, edges, cum_s = self.batch_data(x_dict["skel_trans"])
            logits = self.skel_logits(self.skel_tower(self.skel_norm(self._design_obs(obs)), edges))
            skel_dist = Categorical(logits=logits, uniform_prob=self.skel_uniform_prob)
        return (control_dist, attr_dist, skel_dist, node_mask, state_mask, total, cum_c, cum_a, cum_s,
                x[0][0].device)

    def select_action(self, x, mean_action=False):
        control_dist, attr_dist, skel_dist, node_mask, _, total, _, _, _, device = self.forward(x)
        action = torch.zeros(total, self.action_dim).to(device)
        if control_dist is not None:
            a = control_dist.mean_sample() if mean_action else control_dist.sample()
            action[node_mask["execution"], :self.control_action_dim] = a
        if attr_dist is not None:
            a = attr_dist.mean_sample() if mean_action else attr_dist.sample()
            action[node_mask["attr_trans"], self.control_action_dim:-1] = a
        if skel_dist is not None:
            a = skel_dist.mean_sample() if mean_action else skel_dist.sample()
            action[node_mask["skel_trans"], [-1]] = a.double()
        return action

    def get_log_prob(self, x, action):
        action = torch.cat(action)
        control_dist, attr_dist, skel_dist, node_mask, state_mask, _, cum_c, cum_a, cum_s, device = self.forward(x)
        log_prob = torch.zeros(state_mask["execution"].shape[0], 1).to(device)
        if control_dist is not None:
            lp = control_dist.log_prob(action[node_mask["execution"], :self.control_action_dim])
            log_prob[state_mask["execution"]] = _per_state(lp, cum_c)
        if attr_dist is not None:
            lp = attr_dist.log_prob(action[node_mask["attr_trans"], self.control_action_dim:-1])
            log_prob[state_mask["attr_trans"]] = _per_state(lp, cum_a)
        if skel_dist is not None:
            lp = skel_dist.log_prob(action[node_mask["skel_trans"], [-1]])
            log_prob[state_mask["skel_trans"]] = _per_state(lp, cum_s)
        return log_prob


class Transform2ActValue(nn.Module):
    """Transform2Act's value network in shape: the stage one-hot appended, a tower, the torso row's value."""

    def __init__(self, cfg, agent):
        super().__init__()
        self.norm = RunningNorm(agent.state_dim + 3)
        self.tower = GraphTower(agent.state_dim + 3, cfg.get("gnn", (64, 64, 64)), cfg.get("mlp", (128, 128)))
        self.head = nn.Linear(self.tower.out_dim, 1)

    def forward(self, x):
        obs, edges, stage, num_nodes = (list(z) for z in list(zip(*x))[:4])
        num_nodes = np.concatenate(num_nodes)
        cum = np.cumsum(num_nodes)
        offsets = np.repeat(np.concatenate([[0], cum[:-1]]), [e.shape[1] for e in edges])
        flag = torch.nn.functional.one_hot(torch.as_tensor(np.repeat(np.concatenate(stage), num_nodes)) % 3, 3)
        h = torch.cat([torch.cat(obs), flag.to(obs[0].dtype)], dim=1)
        h = self.head(self.tower(self.norm(h), torch.cat(edges, dim=1) + torch.as_tensor(offsets)))
        return h[torch.as_tensor(np.concatenate([[0], cum[:-1]]))]


# ------------------------------------------------------------------------------------- BodyGen's policies
def _bodygen_batch(x):
    """BodyGen's ``batch_data``: nine entries per state, padded per state and unpadded back to packed rows."""
    obs, edges, _, num_nodes, body_ind, depths, heights, distances, lap = zip(*x)
    num_nodes = np.concatenate(num_nodes)
    lengths = torch.as_tensor(num_nodes)
    padded = nn.utils.rnn.pad_sequence(list(obs), batch_first=True)
    mask = torch.arange(padded.shape[1])[None, :] < lengths[:, None]
    return padded, mask, torch.cat(body_ind), np.cumsum(num_nodes)


class SetTower(nn.Module):
    """A stand-in for BodyGen's transformer: per-row MLP plus the mean over the state's rows, on padded states."""

    def __init__(self, in_dim, hidden=64):
        super().__init__()
        self.inp, self.out = nn.Linear(in_dim, hidden), nn.Linear(2 * hidden, hidden)
        self.out_dim = hidden

    def forward(self, padded, mask):
        h = torch.tanh(self.inp(padded))
        m = mask.unsqueeze(-1).to(h.dtype)
        ctx = (h * m).sum(1, keepdim=True) / m.sum(1, keepdim=True)
        return torch.tanh(self.out(torch.cat([h, ctx.expand_as(h)], dim=-1)))[mask]   # unpadded: packed rows


class BodyGenPolicy(Transform2ActPolicy):
    """BodyGen's ``BodyGenPolicy`` in shape: nine-entry states, a padded tower unpadded to Transform2Act's rows,
    Transform2Act's output tuple and methods (inherited); ``reconfig=True``: the 12-entry tuple with a fourth
    stage (a Bernoulli per joint, columns ``cad:2 cad``)."""

    def __init__(self, cfg, agent):
        super().__init__(cfg, agent)
        self.reconfig = cfg.get("reconfig", False)
        self.STAGES = ("skel_trans", "attr_trans", "reconfig", "execution") if self.reconfig else self.STAGES
        cad = self.control_action_dim
        self.action_dim = (2 if self.reconfig else 1) * cad + self.attr_design_dim + 1
        design_in = self.attr_fixed_dim + self.attr_design_dim
        full = self.control_norm.mean.numel()
        self.skel_set, self.attr_set, self.control_set = SetTower(design_in), SetTower(design_in), SetTower(full)
        self.reconfig_set = SetTower(full)
        self.skel_logits, self.attr_mean = nn.Linear(64, 3), nn.Linear(64, self.attr_design_dim)
        self.control_mean, self.reconfig_logits = nn.Linear(64, cad), nn.Linear(64, cad)

    def forward(self, x):
        x_dict, node_mask, state_mask, total = self._masks(x, self.STAGES)
        dists, cums = {}, {}
        for stage in self.STAGES:
            if not x_dict[stage]:
                dists[stage] = cums[stage] = None
                continue
            padded, mask, _, cums[stage] = _bodygen_batch(x_dict[stage])
            if stage in ("skel_trans", "attr_trans"):
                padded = torch.cat((padded[..., :self.attr_fixed_dim], padded[..., -self.attr_design_dim:]), -1)
            if stage == "skel_trans":
                dists[stage] = Categorical(logits=self.skel_logits(self.skel_set(padded, mask)))
            elif stage == "attr_trans":
                mean = self.attr_mean(self.attr_set(padded, mask))
                dists[stage] = DiagGaussian(mean, self.attr_log_std.expand_as(mean).exp())
            elif stage == "reconfig":
                dists[stage] = Bernoulli(logits=self.reconfig_logits(self.reconfig_set(padded, mask)))
            else:
                mean = self.control_mean(self.control_set(padded, mask))
                dists[stage] = DiagGaussian(mean, self.control_log_std.expand_as(mean).exp())
        device = x[0][0].device
        if self.reconfig:
            return (dists["execution"], dists["reconfig"], dists["attr_trans"], dists["skel_trans"], node_mask,
                    state_mask, total, cums["execution"], cums["reconfig"], cums["attr_trans"], cums["skel_trans"],
                    device)
        return (dists["execution"], dists["attr_trans"], dists["skel_trans"], node_mask, state_mask, total,
                cums["execution"], cums["attr_trans"], cums["skel_trans"], device)

    def select_action(self, x, mean_action=False):
        if not self.reconfig:
            return super().select_action(x, mean_action)
        control, reconfig, attr, skel, node_mask, _, total, *_, device = self.forward(x)
        cad, action = self.control_action_dim, torch.zeros(total, self.action_dim).to(device)
        if control is not None:
            action[node_mask["execution"], :cad] = control.mean_sample() if mean_action else control.sample()
        if reconfig is not None:
            a = torch.round(reconfig.mean) if mean_action else reconfig.sample()
            action[node_mask["reconfig"], cad:2 * cad] = a
        if attr is not None:
            action[node_mask["attr_trans"], 2 * cad:-1] = attr.mean_sample() if mean_action else attr.sample()
        if skel is not None:
            action[node_mask["skel_trans"], [-1]] = (skel.mean_sample() if mean_action else skel.sample()).double()
        return action

    def get_log_prob(self, x, action):
        if not self.reconfig:
            return super().get_log_prob(x, action)
        action = torch.cat(action)
        control, reconfig, attr, skel, node_mask, state_mask, _, cc, cr, ca, cs, device = self.forward(x)
        cad, log_prob = self.control_action_dim, torch.zeros(state_mask["execution"].shape[0], 1).to(device)
        for dist, stage, cols, cum in ((control, "execution", slice(0, cad), cc),
                                       (reconfig, "reconfig", slice(cad, 2 * cad), cr),
                                       (attr, "attr_trans", slice(2 * cad, -1), ca)):
            if dist is not None:
                log_prob[state_mask[stage]] = _per_state(dist.log_prob(action[node_mask[stage], cols]), cum)
        if skel is not None:
            lp = skel.log_prob(action[node_mask["skel_trans"], [-1]])
            log_prob[state_mask["skel_trans"]] = _per_state(lp, cs)
        return log_prob


# ------------------------------------------------------------------------------------- the environment
class AntDesignEnv:
    """Transform2Act's Ant task in shape (no physics): skeleton steps, one attribute step, execution steps.

    Bodies are kept in Transform2Act's order (torso, the XML's legs, then creation order); a new body is named
    ``f"{k}{parent}"`` (its 1-based child index, then the parent's name) and starts with its parent's design; a
    leaf below depth 1 may be removed if it is its parent's last child. Attribute actions are deltas. Each
    episode's final design (names and design rows) is recorded in :attr:`designs`.
    """

    def __init__(self, cfg, bodygen=False):
        self.cfg, self.bodygen, self.reconfig = cfg, bodygen, cfg.get("reconfig", False)
        self.control_action_dim, self.attr_design_dim, self.sim_obs_dim = 1, DESIGN_DIM, 3
        self.attr_fixed_dim, self.index_base = MAX_DEPTH, 5
        self.rng = np.random.default_rng(cfg.seed)
        self.designs = []
        self.reset()

    def reset(self):
        legs = ["1", "2", "3", "4"]
        self.names, self.parent = ["0", *legs], {leg: "0" for leg in legs}
        self.children = {"0": legs, **{leg: [] for leg in legs}}
        u = np.sqrt(0.5) * 0.4
        self.design = {"0": np.zeros(DESIGN_DIM)}
        for leg, (x, y) in zip(legs, [(u, u), (-u, u), (-u, -u), (u, -u)]):  # legs between the axes: "cross"
            self.design[leg] = np.array([x, y, 0.08, 0.1, 150.0])
        self.stage, self.t = 0, 0
        return self._obs()

    def depth(self, name):
        return len(name) if name != "0" else 0

    def _obs(self):
        attr_fixed = np.eye(MAX_DEPTH)[[self.depth(b) for b in self.names]]
        sim = np.stack([np.array([np.sin(self.t + i), np.cos(self.t), 0.1 * i]) for i in range(len(self.names))])
        obs = np.concatenate([attr_fixed, sim, np.stack([self.design[b] for b in self.names])], axis=1)
        idx = {b: i for i, b in enumerate(self.names)}
        pairs = [(idx[self.parent[b]], idx[b]) for b in self.names[1:]]
        edges = np.array([[p for p, c in pairs] + [c for p, c in pairs], [c for p, c in pairs] + [p for p, c in pairs]])
        body_ind = np.array([int(b, self.index_base) for b in self.names])
        state = [obs, edges.astype(np.int64).reshape(2, -1), np.array([self.stage]), np.array([len(self.names)]),
                 body_ind]
        if self.bodygen:
            depth = np.array([self.depth(b) for b in self.names])
            state += [depth, depth.copy(), np.zeros((len(self.names), len(self.names))),
                      np.zeros((len(self.names), 4))]
        return state

    @property
    def design_cur_params(self):
        """The current design rows (Transform2Act's name): the design part of the observation, unnormalised."""
        return np.stack([self.design[b] for b in self.names])

    def _skeleton(self, actions):
        for body, a in zip(list(self.names), actions):
            kids = self.children[body]
            if a == 1 and 1 <= self.depth(body) < MAX_DEPTH - 1 and len(kids) < MAX_CHILDREN:
                child = f"{len(kids) + 1}{body}"
                self.names.append(child)
                self.parent[child], self.children[child] = body, []
                kids.append(child)
                self.design[child] = self.design[body].copy()
            elif a == 2 and self.depth(body) >= 2 and not kids and self.children[self.parent[body]][-1] == body:
                self.names.remove(body)
                self.children[self.parent[body]].remove(body)

    def step(self, action):
        cad, design_cols = self.control_action_dim, slice((2 if self.reconfig else 1) * self.control_action_dim, -1)
        if self.stage == 0:
            self._skeleton(np.round(action[:, -1]).astype(int))
            self.t += 1
            if self.t >= self.cfg.skel_transform_nsteps:
                self.stage = 1
            return self._obs(), 0.0, False, {"stage": "skeleton_transform"}
        if self.stage == 1:
            for b, delta in zip(self.names, action[:, design_cols]):
                self.design[b] = self.design[b] + delta
            self.designs.append((list(self.names), self.design_cur_params))
            self.stage, self.t = 2, 0
            return self._obs(), 0.0, False, {"stage": "attribute_transform"}
        execution = 3 if self.reconfig else 2
        if self.stage == 2 and self.reconfig:
            self.locks = action[:, cad:2 * cad]
            self.stage = execution
            return self._obs(), 0.0, False, {"stage": "reconfig"}
        self.t += 1
        gear = np.stack([self.design[b] for b in self.names])[:, 4] / 150.0
        reward = float(np.tanh(action[:, :cad]).ravel() @ gear) / len(self.names)
        done = self.t >= self.cfg.exec_steps
        return self._obs(), reward, done, {"stage": "execution"}


# ------------------------------------------------------------------------------------- the agents
CPU = torch.device("cpu")


def tensorfy(np_list, device=CPU):
    """Transform2Act's: the observation and edges become tensors, the rest stays numpy."""
    return [[torch.tensor(x).to(device) if i < 2 else x for i, x in enumerate(y)] for y in np_list]


def tensorfy_bodygen(np_list, device=CPU):
    """BodyGen's: entries 0, 1, 4 (body_ind) and 7 and up become tensors."""
    return [[torch.tensor(x).to(device) if i <= 1 or i == 4 or i >= 7 else x for i, x in enumerate(y)]
            for y in np_list]


class Config(SimpleNamespace):
    """Transform2Act's ``Config(cfg_id, tmp)``: small batches for tests."""

    def __init__(self, cfg_id, tmp=False, create_dirs=True):
        super().__init__(
            id=cfg_id, seed=0, min_batch_size=120, eval_batch_size=30, mini_batch_size=40, num_optim_epoch=2,
            skel_transform_nsteps=2, exec_steps=8, gamma=0.99, tau=0.95, clip_epsilon=0.2, policy_lr=1e-4,
            value_lr=3e-4, uni_obs_norm=cfg_id.startswith("crawler"),
            policy_specs={"gnn": (16, 16), "mlp": (32, 32), "reconfig": cfg_id.endswith("reconfig")},
            value_specs={"gnn": (16, 16), "mlp": (32, 32)}, reconfig=cfg_id.endswith("reconfig"))

    def get(self, key, default=None):
        return getattr(self, key, default)


class Transform2ActAgent:
    """Transform2Act's ``Transform2ActAgent`` in shape; records, for the tests, each sampled design with the point
    in force (``self.sampled``) and the largest ``|ratio - 1|`` of each update's first minibatch."""

    policy_cls, value_cls, tensorfy, bodygen = Transform2ActPolicy, Transform2ActValue, staticmethod(tensorfy), False

    def __init__(self, cfg, dtype, device, seed, num_threads, training=True, checkpoint=0):
        self.cfg, self.dtype, self.device = cfg, dtype, device
        self.sampled, self.first_ratio_error, self.rewards = [], [], []
        self.setup_env()
        torch.manual_seed(seed)
        self.setup_policy()
        self.setup_value()
        self.setup_optimizer()
        self.policy_net.eval()  # running norms frozen (fresh: the identity), so the first PPO ratio is exactly 1
        self.value_net.eval()

    def setup_env(self):
        self.env = AntDesignEnv(self.cfg, bodygen=self.bodygen)
        self.attr_fixed_dim, self.sim_obs_dim = self.env.attr_fixed_dim, self.env.sim_obs_dim
        self.attr_design_dim, self.control_action_dim = self.env.attr_design_dim, self.env.control_action_dim
        self.state_dim = self.attr_fixed_dim + self.sim_obs_dim + self.attr_design_dim

    def setup_policy(self):
        self.policy_net = self.policy_cls(self.cfg.policy_specs, self)

    def setup_value(self):
        self.value_net = self.value_cls(self.cfg.value_specs, self)

    def setup_optimizer(self):
        self.optimizer_policy = torch.optim.Adam(self.policy_net.parameters(), lr=self.cfg.policy_lr)
        self.optimizer_value = torch.optim.Adam(self.value_net.parameters(), lr=self.cfg.value_lr)

    def trans_policy(self, states):
        return states

    trans_value = trans_policy

    def prepare(self, state_var):
        return state_var

    def sample(self, min_batch_size, mean_action=False):
        memory, episode_rewards = defaultdict(list), []
        with torch.no_grad():
            while len(memory["states"]) < min_batch_size:
                state, total, done = self.env.reset(), 0.0, False
                while not done:
                    state_var = self.prepare(self.tensorfy([state]))
                    action = self.policy_net.select_action(state_var, mean_action).numpy().astype(np.float64)
                    next_state, reward, done, info = self.env.step(action)
                    if info["stage"] == "attribute_transform":
                        names, rows = self.env.designs[-1]
                        self.sampled.append((names, rows, getattr(self.policy_net, "point", None)))
                    for key, value in (("states", state), ("actions", action), ("rewards", reward),
                                       ("masks", 0.0 if done else 1.0)):
                        memory[key].append(value)
                    state, total = next_state, total + reward
                episode_rewards.append(total)
        batch = SimpleNamespace(**{k: (v if k in ("states", "actions") else np.array(v)) for k, v in memory.items()})
        return batch, SimpleNamespace(avg_episode_reward=float(np.mean(episode_rewards)), num_steps=len(batch.states))

    def update_params(self, batch):
        states, actions = self.prepare(self.tensorfy(batch.states)), [torch.tensor(a) for a in batch.actions]
        rewards, masks = torch.as_tensor(batch.rewards), torch.as_tensor(batch.masks)
        with torch.no_grad():
            values = self.value_net(self.trans_value(states)).squeeze(-1)
            fixed_log_probs = self.policy_net.get_log_prob(self.trans_policy(states), actions)
        advantages, returns, gae, nxt = torch.zeros_like(rewards), torch.zeros_like(rewards), 0.0, 0.0
        for t in reversed(range(len(rewards))):
            delta = rewards[t] + self.cfg.gamma * nxt * masks[t] - values[t]
            gae = delta + self.cfg.gamma * self.cfg.tau * masks[t] * gae
            advantages[t], nxt = gae, values[t]
        returns = (advantages + values).unsqueeze(1)
        advantages = ((advantages - advantages.mean()) / (advantages.std() + 1e-8)).unsqueeze(1)
        for epoch in range(self.cfg.num_optim_epoch):
            perm = np.random.default_rng(epoch).permutation(len(states))
            by_stage = sorted(perm, key=lambda i: int(states[i][2][0]))  # batch_design: design stages first
            for k, start in enumerate(range(0, len(states), self.cfg.mini_batch_size)):
                ind = by_stage[start:start + self.cfg.mini_batch_size]
                s, a = [states[i] for i in ind], [actions[i] for i in ind]
                value_loss = (self.value_net(self.trans_value(s)) - returns[ind]).pow(2).mean()
                self.optimizer_value.zero_grad()
                value_loss.backward()
                self.optimizer_value.step()
                ratio = torch.exp(self.policy_net.get_log_prob(self.trans_policy(s), a) - fixed_log_probs[ind])
                if epoch == 0 and k == 0:
                    self.first_ratio_error.append(float((ratio - 1).abs().max().detach()))
                eps = self.cfg.clip_epsilon
                loss = -torch.min(ratio * advantages[ind], ratio.clamp(1 - eps, 1 + eps) * advantages[ind]).mean()
                self.optimizer_policy.zero_grad()
                loss.backward()
                self.optimizer_policy.step()

    def optimize_policy(self, epoch):
        batch, log = self.sample(self.cfg.min_batch_size)
        self.update_params(batch)
        _, log_eval = self.sample(self.cfg.eval_batch_size, mean_action=True)
        return {"log": log, "log_eval": log_eval}

    def optimize(self, epoch):
        info = self.optimize_policy(epoch)
        self.rewards.append(info["log"].avg_episode_reward)


class BodyGenAgent(Transform2ActAgent):
    """BodyGen's ``BodyGenAgent`` in shape: nine-entry states and the whole observation normalised before the
    policy (``uni_obs_norm``), in sampling and in the update."""

    policy_cls, tensorfy, bodygen = BodyGenPolicy, staticmethod(tensorfy_bodygen), True

    def setup_env(self):
        super().setup_env()
        self.obs_norm = RunningNorm(self.state_dim).eval()  # fitted, frozen: the design columns the policy sees
        self.obs_norm.n += 1                                 # are not the design
        self.obs_norm.mean += 0.5
        self.obs_norm.var *= 4.0

    def prepare(self, x):
        obs = self.obs_norm(torch.cat([x_i[0] for x_i in x]))
        parts = torch.split(obs, [int(x_i[3][0]) for x_i in x])
        return [[part, *x_i[1:]] for part, x_i in zip(parts, x)]

    def setup_value(self):
        self.value_net = Transform2ActValue(self.cfg.value_specs, self)


def install(monkeypatch) -> None:
    """Register these classes under Transform2Act's and BodyGen's module names (for the docs' programs)."""
    mods = {
        "design_opt": {}, "design_opt.agents": {}, "design_opt.models": {}, "design_opt.utils": {},
        "design_opt.agents.transform2act_agent": {"Transform2ActAgent": Transform2ActAgent},
        "design_opt.agents.genesis_agent": {"BodyGenAgent": BodyGenAgent},
        "design_opt.models.transform2act_policy": {"Transform2ActPolicy": Transform2ActPolicy},
        "design_opt.models.transform2act_critic": {"Transform2ActValue": Transform2ActValue},
        "design_opt.utils.config": {"Config": Config},
    }
    for name, attrs in mods.items():
        module = types.ModuleType(name)
        module.__dict__.update(attrs)
        monkeypatch.setitem(sys.modules, name, module)
