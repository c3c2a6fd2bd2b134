"""The methods of the paper's comparisons: each a name that maps to :class:`~sard.config.TrainConfig` fields, and
the run spec (method, task, seed, configuration, directory) that the runner (:mod:`sard.experiments`) trains and
the report (:mod:`sard.report`) groups by.

A *method* is a name that maps to :class:`~sard.config.TrainConfig` fields (:data:`METHODS`, plus
``"fixed:<point name>"`` for any point of the symmetry space):

============================  ====================================================================================
``sard``                      SARD: the symmetry search over the space with ``K = 3`` midpoints per edge, with
                              the default search (``"duel"``, docs/search.md)
``sard-trend``                SARD with the committed comparison's search (``search = "trend"``)
``sard-paper``                SARD with section 4.2's rule as printed (``search = "paper"``)
``sard-published``            SARD with the published code's rule, its evaluations counted (``"published"``)
``sard-up``                   SARD with the default search moving only up the lattice (``search_direction =
                              "up"``, an ablation)
``sard-k1``                   SARD with ``K = 1`` (subgroups only)
``sard-k5``                   SARD with ``K = 5``
``sard-unstructured``         the paper's unstructured ablation: every subgroup is a candidate at every step
                              (``candidates = "subgroups"``, 10 for Dih_4; no lattice neighbourhoods)
``sard-unstructured-points``  every point of the ``K = 3`` space is a candidate at every step
                              (``candidates = "points"``, 40 for Dih_4)
``transform2act``             Transform2Act-like: the trivial group throughout (``symmetry = "none"``)
``handcrafted-ant``           the Handcrafted Ant: gymnasium's Ant imported (:func:`sard.robots.import_ant`),
                              control training only on that one design (``design = "ant"``, ``symmetry = "none"``)
``fixed:<name>``              one fixed point, e.g. ``fixed:H_{2,0}``, ``fixed:H_{1,0}``, ``fixed:K_0``
``sard-nge``                  SARD + NGE (:data:`NGE_METHODS`): no PPO; the NGE adapter's evolutionary loop
                              (:class:`symdesign.adapters.nge.Evolution`) with SARD's symmetry search over the same
                              space (``K = 3``), each evaluation hill-climbing an open-loop sine gait
                              (:class:`sard.gait.GaitFitness`)
============================  ====================================================================================

The other search methods use the configuration's ``search`` (default ``"duel"``, docs/search.md). The committed
comparison's ``sard`` runs (stages 1 to 2c) were trained before presets, with the rule ``"sard-trend"`` names: their
``config.toml`` reads as ``search = "greedy"`` with ``estimator = "trend"``, the same settings.

Examples
--------
>>> method_overrides("sard-k5")
{'symmetry': 'search', 'K': 5}
>>> method_overrides("fixed:H_{2,0}")
{'symmetry': 'fixed:H_{2,0}'}
>>> slug("fixed:H_{2,0}")
'fixed-H_2_0'

Method names are canonicalised (:func:`canonical_method`) before they become directory names: ``"fixed: K_0"``
and ``"fixed:K_0"`` are one method, and a grid refuses to hold both (:func:`canonical_methods`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .config import TrainConfig

__all__ = ["METHODS", "NGE_METHODS", "UNAVAILABLE", "NGESettings", "RunSpec", "canonical_method", "canonical_methods",
           "method_of", "method_overrides", "slug"]

#: The named methods and the TrainConfig fields each sets (``fixed:<name>`` is accepted on top of these).
METHODS: dict[str, dict[str, Any]] = {
    "sard": {"symmetry": "search", "K": 3},
    "sard-trend": {"symmetry": "search", "K": 3, "search": "trend"},
    "sard-paper": {"symmetry": "search", "K": 3, "search": "paper"},
    "sard-published": {"symmetry": "search", "K": 3, "search": "published"},
    "sard-up": {"symmetry": "search", "K": 3, "search": "duel", "search_direction": "up"},
    "sard-k1": {"symmetry": "search", "K": 1},
    "sard-k5": {"symmetry": "search", "K": 5},
    "sard-unstructured": {"symmetry": "search", "K": 3, "candidates": "subgroups"},
    "sard-unstructured-points": {"symmetry": "search", "K": 3, "candidates": "points"},
    "transform2act": {"symmetry": "none"},
    "handcrafted-ant": {"symmetry": "none", "design": "ant"},
}

#: The methods run by the NGE adapter's evolutionary loop instead of PPO (module docstring), and the TrainConfig
#: fields each sets (saved in its ``config.toml``: the symmetry space the search runs over).
NGE_METHODS: dict[str, dict[str, Any]] = {
    "sard-nge": {"symmetry": "search", "K": 3},
}

#: Methods of the paper this runner cannot express, and why (none at present).
UNAVAILABLE: dict[str, str] = {}


@dataclass(frozen=True)
class NGESettings:
    """The evolution and gait-climb settings of a ``sard-nge`` run (the grid's ``[nge]`` table).

    Attributes
    ----------
    population : int
        Designs in the population (cull-and-refill replaces half of them each generation).
    iterations : int
        Hill-climbing episodes per evaluation after the one of the starting (inherited) gait.
    frequency, sigma : float
        The gait frequency (Hz) and the climb's step size (:class:`sard.gait.GaitFitness`).
    """

    population: int = 8
    iterations: int = 4
    frequency: float = 2.0
    sigma: float = 0.3

    def __post_init__(self) -> None:
        for name, low in (("population", 2), ("iterations", 0)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < low:
                raise ValueError(f"NGESettings.{name} must be an int >= {low}, got {v!r}")
        for name in ("frequency", "sigma"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0 or v == float("inf"):
                raise ValueError(f"NGESettings.{name} must be a finite number > 0, got {v!r}")


def method_overrides(method: str) -> dict[str, Any]:
    """The :class:`~sard.config.TrainConfig` fields that define ``method``.

    Raises
    ------
    ValueError
        For an unknown or unavailable method (the message lists the known ones).
    """
    if not isinstance(method, str):
        raise TypeError(f"method must be a str, got {type(method).__name__}")
    if method in METHODS:
        return dict(METHODS[method])
    if method in NGE_METHODS:
        return dict(NGE_METHODS[method])
    if method.startswith("fixed:") and len(method) > len("fixed:"):
        return {"symmetry": method}
    if method in UNAVAILABLE:
        raise ValueError(f"method {method!r} is not available: {UNAVAILABLE[method]}")
    raise ValueError(f"unknown method {method!r}; the methods are {sorted([*METHODS, *NGE_METHODS])} and "
                     f"'fixed:<point name>'")


def canonical_method(method: str, n: int = 4) -> str:
    """The one spelling of ``method``: a named method as it is, ``"fixed:<name>"`` under the point's own name in the
    symmetry space of ``Dih_n`` (whitespace, braces and fractions normalised as :class:`~sard.config.TrainConfig`
    stores them).

    Examples
    --------
    >>> canonical_method("fixed: K_0"), canonical_method("fixed:H_2,0"), canonical_method("sard")
    ('fixed:K_0', 'fixed:H_{2,0}', 'sard')
    >>> canonical_method("fixed:H_4 -> K_0 @ 2/6")
    'fixed:H_4->K_0@1/3'
    """
    method_overrides(method)  # validates the name
    if not method.startswith("fixed:"):
        return method
    return TrainConfig(symmetry=method, n=n).symmetry


def canonical_methods(methods: tuple[str, ...], n: int = 4) -> tuple[str, ...]:
    """``methods`` canonicalised (:func:`canonical_method`); a ``ValueError`` if two of them are one method or would
    share a run directory (:func:`slug`).

    Examples
    --------
    >>> canonical_methods(("sard", "fixed: K_0"))
    ('sard', 'fixed:K_0')
    >>> canonical_methods(("fixed:K_0", "fixed: K_0"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: methods 'fixed:K_0' and 'fixed: K_0' are one method ('fixed:K_0', run directory 'fixed-K_0'); ...
    """
    out: tuple[str, ...] = ()
    for method in methods:
        name = canonical_method(method, n)
        for other, seen in zip(methods, out):
            if slug(seen) == slug(name):
                same = "one method" if seen == name else "different methods with one run directory"
                raise ValueError(f"methods {other!r} and {method!r} are {same} ({seen!r}, run directory "
                                 f"{slug(seen)!r}); give it once")
        out += (name,)
    return out


def method_of(cfg: TrainConfig) -> str:
    """The method name of a configuration (the inverse of :func:`method_overrides`, for runs made without a grid).

    >>> method_of(TrainConfig(symmetry="none")), method_of(TrainConfig(K=5))
    ('transform2act', 'sard-k5')
    >>> method_of(TrainConfig(symmetry="none", design="ant")), method_of(TrainConfig(candidates="subgroups"))
    ('handcrafted-ant', 'sard-unstructured')
    >>> method_of(TrainConfig.from_dict({"estimator": "trend"}))  # a committed run of stages 1 to 2c
    'sard-trend'
    """
    if cfg.design == "ant":
        return "handcrafted-ant"
    if cfg.design:
        return "fixed-design"
    if cfg.symmetry.startswith("fixed:"):
        return cfg.symmetry
    if cfg.symmetry == "none":
        return "transform2act"
    search = cfg.search
    if search == "greedy" and cfg.estimator in ("", "trend") and cfg.epsilon == 0.01 and cfg.trend_window == 100:
        search = "trend"  # a configuration from before presets with the "trend" preset's settings
    for name, fields in METHODS.items():
        if fields["symmetry"] == "search" and fields["K"] == cfg.K and \
                fields.get("candidates", "neighbours") == cfg.candidates and fields.get("search", "duel") == search \
                and fields.get("search_direction", "any") == cfg.search_direction:
            return name
    return f"search-K{cfg.K}" + ("" if cfg.candidates == "neighbours" else f"-{cfg.candidates}") + \
        ("" if search == "duel" else f"-{search}")


def slug(method: str) -> str:
    """A directory name for a method: runs of anything but letters, digits, ``_``, ``.`` and ``-`` become ``-`` or
    ``_`` (braces and commas of point names become ``_``)."""
    s = re.sub(r"[{},]+", "_", method).strip("_")
    s = re.sub(r"_+", "_", s)
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", s)


@dataclass(frozen=True)
class RunSpec:
    """One run of a grid: its method, task, seed, full configuration and directory (and, for a ``sard-nge`` run,
    its :class:`NGESettings`)."""

    method: str
    task: str
    seed: int
    config: TrainConfig
    out: Path
    nge: NGESettings = field(default_factory=NGESettings)
