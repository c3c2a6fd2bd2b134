"""Named presets of :class:`~symdesign.search.SymmetrySearch`: each a complete set of settings, with its source and
its cost in env steps beyond the training batches.

=============  =========================================================================  ==========================
preset         rule                                                                        extra env steps
=============  =========================================================================  ==========================
``"duel"``     the default (:mod:`symdesign.search.duel`): the first 15% of ``horizon``     0 (the other points'
               screen every subgroup near the start in shared batches; then a share of     episodes are training
               each batch goes to one neighbour (the challenger), so both are measured     data in the batch)
               under the same policy in the same batches; a move needs the lower
               confidence bound of the paired difference above 0. The share falls to 0
               at half the ``horizon``: the rest of a run trains one point. Designed for
               budgets of about 100 iterations (``benchmarks/search_landscape.py``).
``"paper"``    section 4.2 as printed: every value starts at 0 (an unvisited neighbour     0
               is worth 0), ``V(G)`` is the latest batch mean, epsilon-greedy with
               ``epsilon = 0.01`` over ``Neighbor(current)``.
``"published"``  the published code's rule (SARD's ``transform2act_agent.py``): after       ``evaluation_episodes`` (20)
               each update the current point and every neighbour are evaluated with       complete episodes per
               fresh episodes of the current policy, ``V`` is an EMA of weight 0.2 from    candidate, every iteration,
               0 with no bias correction, the step is an argmax (``epsilon = 0``), and     counted (the published
               only whole subgroups are candidates for the first 19 iterations.            code did not count them)
``"trend"``    the committed comparison's rule: the trend-carried EMA (``"trend"``),        0
               epsilon-greedy with ``epsilon = 0.01``, an unvisited candidate preferred.
``"greedy"``   the search's settings before presets existed: the latest return,            0
               epsilon-greedy with ``epsilon = 0.01``, an unvisited candidate preferred.
=============  =========================================================================  ==========================

``SymmetrySearch(space, preset=name, **overrides)`` starts from the preset and applies the overrides, e.g.
``preset="duel", direction="up"`` (the ablation that moves only up the lattice). With ``preset=None`` the search is
``"duel"``, unless a setting of the epsilon-greedy rule is given (``epsilon``, ``estimator``, ``ema_decay``, ...):
then it starts from ``"greedy"``, so code written before presets keeps its meaning.

Examples
--------
>>> sorted(PRESETS)
['duel', 'greedy', 'paper', 'published', 'trend']
>>> PRESETS["paper"]["unvisited"], PRESETS["published"]["ema_decay"], PRESETS["duel"]["rule"]
('zero', 0.8, 'duel')
"""

from __future__ import annotations

from typing import Any

__all__ = ["DEFAULT_PRESET", "GREEDY_SETTINGS", "PRESETS", "preset_settings"]

#: The preset of ``SymmetrySearch(space)``.
DEFAULT_PRESET = "duel"

#: The settings of the epsilon-greedy rule: giving any of them with ``preset=None`` selects ``"greedy"``.
GREEDY_SETTINGS = ("epsilon", "estimator", "ema_decay", "trend_window", "evaluate_every", "evaluation_episodes",
                   "unvisited", "bias_correction", "subgroups_until")

_BASE: dict[str, Any] = {
    "rule": "greedy",
    # the epsilon-greedy rule
    "epsilon": 0.01,
    "estimator": "latest",
    "ema_decay": 0.9,
    "trend_window": 100,
    "evaluate_every": 1,
    "evaluation_episodes": 20,
    "unvisited": "optimistic",
    "bias_correction": True,
    "subgroups_until": 0,
    # the duel rule
    "horizon": 100,
    "share": 0.2,
    "explore_fraction": 0.5,
    "z": 2.0,
    "carryover": 1.0,
    "max_duel": 6,
    "min_episodes": 8,
    "direction": "any",
    "challengers": "neighbours",
    "screen": 0.15,
    "screen_reach": 3,
}

#: Every preset's complete settings (see the module docstring for their rules, sources and costs).
PRESETS: dict[str, dict[str, Any]] = {
    "duel": {**_BASE, "rule": "duel", "epsilon": 0.0},
    "paper": {**_BASE, "unvisited": "zero"},
    "published": {**_BASE, "estimator": "neighbours", "ema_decay": 0.8, "bias_correction": False, "epsilon": 0.0,
                  "evaluation_episodes": 20, "subgroups_until": 19, "unvisited": "zero"},
    "trend": {**_BASE, "estimator": "trend"},
    "greedy": dict(_BASE),
}


def preset_settings(preset: str | None, overrides: dict[str, Any]) -> tuple[str, dict[str, Any]]:
    """The preset's name and its settings with ``overrides`` (the arguments that are not ``None``) applied.

    Parameters
    ----------
    preset : str or None
        A name in :data:`PRESETS`; ``None`` picks :data:`DEFAULT_PRESET`, or ``"greedy"`` when ``overrides`` names
        a setting of the epsilon-greedy rule (:data:`GREEDY_SETTINGS`).
    overrides : dict
        Settings to change; ``None`` values are ignored.

    Returns
    -------
    (str, dict)

    Examples
    --------
    >>> preset_settings(None, {})[0], preset_settings(None, {"estimator": "ema"})[0]
    ('duel', 'greedy')
    >>> name, s = preset_settings("duel", {"direction": "up", "z": None}); name, s["direction"], s["z"]
    ('duel', 'up', 2.0)
    >>> preset_settings("papers", {})
    Traceback (most recent call last):
    ...
    ValueError: preset must be one of ['duel', 'greedy', 'paper', 'published', 'trend'], got 'papers'
    """
    given = {k: v for k, v in overrides.items() if v is not None}
    if preset is None:
        preset = "greedy" if any(k in GREEDY_SETTINGS for k in given) else DEFAULT_PRESET
    if not isinstance(preset, str) or preset not in PRESETS:
        raise ValueError(f"preset must be one of {sorted(PRESETS)}, got {preset!r}")
    unknown = sorted(set(given) - set(_BASE))
    if unknown:
        raise ValueError(f"unknown search settings {unknown}; the settings are {sorted(_BASE)}")
    return preset, {**PRESETS[preset], **given}
