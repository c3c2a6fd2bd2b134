"""The symmetry search of SARD (paper section 4.2, Algorithm 2; docs/search.md and docs/concepts.md).

:class:`SymmetrySearch` walks a :class:`~symdesign.lattice.SymmetrySpace` from the trivial group (no prior on the
symmetry). Each iteration the learner asks :meth:`~SymmetrySearch.assign` for the point of each of its batch's
episodes, trains on the batch, :meth:`~SymmetrySearch.report_episodes` each finished episode's return with its point,
and :meth:`~SymmetrySearch.step` chooses the point of the next iteration. How it chooses is a named preset
(:mod:`~symdesign.search.presets`): the default ``"duel"`` compares points under the same policy in the same batches
and moves on evidence (:mod:`~symdesign.search.duel`); ``"paper"``, ``"published"`` and ``"trend"`` are the paper's
rule, the published code's and the committed comparison's, epsilon-greedy on values ``V``. A learner that trains one
point per batch may call :meth:`~SymmetrySearch.report` with the batch's mean return instead (the greedy presets).

The package, a module per job:

* :mod:`~symdesign.search.presets`: the named presets, each a complete set of settings with its source and cost.
* :mod:`~symdesign.search.duel`: the duel rule (screening, duels, exploitation) and its statistics.

* :mod:`~symdesign.search.estimators`: the rules, one registry entry each: the value estimators
  (:data:`ESTIMATORS`), the candidate rules (:data:`CANDIDATES`) and the epsilon-greedy choice. A new rule goes
  there and :class:`SymmetrySearch` is not edited.
* :mod:`~symdesign.search.core`: :class:`SymmetrySearch`, the statistics it keeps and its ``state_dict``.
* :mod:`~symdesign.search.records`: :class:`SearchRecord`, :class:`SearchSummary`, :func:`summarize`.
* :mod:`~symdesign.search.state`: loading a ``state_dict``, field by field.

The greedy presets' rules (documented, seedable, explicit):

* **Values** (``estimator``): ``"latest"``, ``"ema"``, ``"trend"`` (no extra env steps) and ``"neighbours"``
  (fresh evaluations of every candidate, the published code's rule: :meth:`~SymmetrySearch.evaluation_due` names
  the candidates to evaluate with the current policy and :meth:`~SymmetrySearch.report_evaluation` takes each mean
  return; any fresh estimate of a point's return under the current policy may be reported there, e.g. the critic's
  value at the initial state, which costs no env steps). Their rules and costs are in
  :mod:`symdesign.search.estimators`. ``"neighbors"`` is accepted for ``"neighbours"`` wherever a string names a
  rule, and normalised to ``"neighbours"``.
* **Unvisited candidates** (never valued) are *optimistic*: in the greedy branch an unvisited candidate counts as
  better than any visited one, so every neighbour is tried once before the search exploits. There is no
  accidental zero: a value is ``None`` until a return is reported.
* **Choice.** With probability ``epsilon`` the step explores: a candidate uniformly at random. Otherwise it is
  greedy: uniformly at random among the unvisited candidates if there are any, else among those of maximal value.
  Every random draw comes from one seeded ``numpy.random.Generator``; ``epsilon = 0`` is pure greedy and
  ``epsilon = 1`` uniform.
* **Ablations** (paper section 5), each one argument: ``candidates="subgroups"`` (the paper's unstructured
  ablation: every subgroup is a candidate, 10 for Dih_4; ``unstructured=True`` means the same),
  ``candidates="points"`` (every point of the K-midpoint space), ``K = 1, 3, 5`` (via
  :class:`~symdesign.lattice.SymmetrySpace`), ``fixed=True`` (no search: the start point is kept).

Examples
--------
>>> from symdesign.groups import Dihedral
>>> from symdesign.lattice import SymmetrySpace
>>> G = Dihedral(4)
>>> search = SymmetrySearch(SymmetrySpace(G, K=1), epsilon=0.0, seed=0)
>>> reward = {"H_4": 0.0, "H_2": 1.0, "K_0": 2.0, "K_1": 0.5, "K_2": 0.5, "K_3": 0.5, "H_{2,0}": 3.0}
>>> for _ in range(12):
...     search.report(search.current, reward.get(search.current.name, -1.0))
...     _ = search.step()
>>> search.current
H_{2,0}
>>> search.summary().final, search.summary().points
(H_{2,0}, 9)
"""

from __future__ import annotations

from .core import RULES, UNVISITED, SymmetrySearch
from .duel import CHALLENGERS, DIRECTIONS, paired_difference, screen_points, skeleton_group
from .estimators import (
    CANDIDATE_RULES,
    CANDIDATES,
    ESTIMATOR_REGISTRY,
    ESTIMATORS,
    SPELLINGS,
    Estimator,
    ValueContext,
    canonical_choice,
    ema_update,
    ema_value,
    epsilon_greedy,
    greedy_pool,
    trend_slope,
    trend_value,
)
from .presets import DEFAULT_PRESET, PRESETS, preset_settings
from .records import SearchRecord, SearchSummary, summarize

__all__ = [
    "CANDIDATES",
    "CHALLENGERS",
    "DEFAULT_PRESET",
    "DIRECTIONS",
    "PRESETS",
    "RULES",
    "UNVISITED",
    "CANDIDATE_RULES",
    "ESTIMATORS",
    "ESTIMATOR_REGISTRY",
    "SPELLINGS",
    "Estimator",
    "SearchRecord",
    "SearchSummary",
    "SymmetrySearch",
    "ValueContext",
    "canonical_choice",
    "ema_update",
    "ema_value",
    "epsilon_greedy",
    "greedy_pool",
    "paired_difference",
    "preset_settings",
    "screen_points",
    "skeleton_group",
    "summarize",
    "trend_slope",
    "trend_value",
]
