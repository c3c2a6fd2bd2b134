"""A pre-registered comparison read from its runs: the planned tests, what each searching arm used, and the figure.

A plan fixes, before its runs, which pairs of arms are compared, on which measure and in which direction
(:class:`PlannedTest`); the primary tests form one family, Holm-adjusted (:func:`sard.stats.holm`), everything else
is exploratory and reported with its effect size and interval, never with a verdict. Each test gives
(:func:`planned_results`):

- the one-sided Welch t-test of ``a > b`` over all seeds of both arms (:func:`sard.stats.welch`,
  :func:`sard.stats.one_sided_p`), and for a primary test its Holm-adjusted p;
- beside it, not instead of it, the paired t-test over the seeds both arms have (:func:`sard.stats.paired_t`);
- the difference of the means with its 95% Welch interval and Hedges' g (:func:`sard.stats.hedges_g`).

The plan's figure is :func:`sard.report_plots.plot_plan`.

Measures (:data:`MEASURES`): ``"area"``, the curve area of :func:`sard.report_tables.curve_areas` (the mean return
over training, over the span every run of the task has logged), and ``"last5"``, the mean return of the last five
iterations (:func:`last_mean`).

Examples
--------
>>> from pathlib import Path
>>> from sard.config import TrainConfig
>>> def run(method, seed, returns):
...     metrics = tuple({"iteration": i + 1, "total_steps": 100 * (i + 1), "mean_return": r}
...                     for i, r in enumerate(returns))
...     return Run(Path(f"{method}/{seed}"), method, "LocomotionFlat", seed, TrainConfig(), metrics, None)
>>> runs = [run("fixed", s, [1.0, 2.0 + s, 3.0 + s]) for s in range(3)] + [run("t2a", s, [1.0, 1.0, 1.5 + s / 2])
...                                                                       for s in range(3)]
>>> [res] = planned_results(runs, [PlannedTest("LocomotionFlat", "fixed", "t2a", primary=True)])
>>> round(res.welch.diff, 3), round(res.p, 4), round(res.p_holm, 4), res.verdict()
(1.5, 0.0352, 0.0352, 'fixed > t2a')
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .page import Block, Code, Inline, Paragraph, Table
from .report_runs import Run
from .report_tables import curve_areas, point_skeleton, search_summary, skeleton_budget
from .stats import Comparison, format_p, hedges_g, holm, one_sided_p, paired_t, welch

__all__ = ["MEASURES", "PlannedResult", "PlannedTest", "arm_budget_table", "identical_runs", "last_mean",
           "measure_values", "plan_blocks", "plan_table", "planned_results"]

#: The measures a planned test may use, and how the tables name them.
MEASURES = {"area": "curve area", "last5": "mean of the last 5 iterations"}


@dataclass(frozen=True)
class PlannedTest:
    """One planned comparison: on ``task``, is arm ``a`` (a method name) above arm ``b`` on ``measure``
    (a key of :data:`MEASURES`)? ``primary``: a member of the Holm-adjusted family; otherwise exploratory.

    >>> PlannedTest("PointNav", "sard", "transform2act", measure="last5").label
    'sard > transform2act'
    >>> PlannedTest("PointNav", "sard", "sard")
    Traceback (most recent call last):
    ...
    ValueError: PlannedTest: a and b must be two different arms, got 'sard' twice
    """

    task: str
    a: str
    b: str
    measure: str = "area"
    primary: bool = False

    def __post_init__(self) -> None:
        if self.measure not in MEASURES:
            raise ValueError(f"PlannedTest.measure must be one of {sorted(MEASURES)}, got {self.measure!r}")
        if self.a == self.b:
            raise ValueError(f"PlannedTest: a and b must be two different arms, got {self.a!r} twice")

    @property
    def label(self) -> str:
        return f"{self.a} > {self.b}"


@dataclass(frozen=True)
class PlannedResult:
    """A :class:`PlannedTest`'s outcome: ``welch`` (``a`` minus ``b`` over all seeds), its one-sided ``p``,
    ``p_holm`` (primary tests; NaN for exploratory ones), ``paired`` (over the common seeds, ``None`` where fewer
    than two are shared) with its one-sided ``p_paired``, and Hedges' ``g``."""

    test: PlannedTest
    welch: Comparison
    p: float
    p_holm: float
    paired: Comparison | None
    p_paired: float
    g: float

    def verdict(self, alpha: float = 0.05) -> str:
        """A primary test's reading at level ``alpha`` of its Holm-adjusted p: ``"a > b"``, or ``"not shown"``;
        an exploratory test has none (``"exploratory"``)."""
        if not self.test.primary:
            return "exploratory"
        if math.isnan(self.p_holm):
            return "cannot tell (fewer than 2 seeds)"
        return self.test.label if self.p_holm < alpha else "not shown"


def last_mean(run: Run, k: int = 5) -> float:
    """The mean of the run's last ``k`` batch mean returns (all of them where it has fewer).

    >>> from sard.config import TrainConfig
    >>> m = tuple({"mean_return": float(r)} for r in range(10))
    >>> last_mean(Run(Path("."), "sard", "LocomotionFlat", 0, TrainConfig(), m, None))
    7.0
    """
    if k < 1:
        raise ValueError(f"last_mean: k must be >= 1, got {k}")
    return float(np.mean([m["mean_return"] for m in run.metrics[-k:]]))


def measure_values(runs: Sequence[Run], task: str, method: str, measure: str,
                   areas: dict[Path, float] | None = None) -> dict[int, float]:
    """``{seed: value}`` of ``measure`` for ``method``'s runs on ``task`` (``areas``: :func:`curve_areas` of all
    of the task's runs, computed if not given).

    >>> measure_values([], "PointNav", "sard", "last5")
    {}
    """
    if measure not in MEASURES:
        raise ValueError(f"measure must be one of {sorted(MEASURES)}, got {measure!r}")
    chosen = [r for r in runs if r.task == task and r.method == method]
    if measure == "last5":
        return {r.seed: last_mean(r) for r in chosen}
    if areas is None:
        areas = curve_areas([r for r in runs if r.task == task])
    return {r.seed: areas[r.path] for r in chosen}


def planned_results(runs: Sequence[Run], tests: Sequence[PlannedTest]) -> list[PlannedResult]:
    """Every test of ``tests`` over ``runs`` (module docstring), in order; the primary ones Holm-adjusted as one
    family.

    Raises
    ------
    ValueError
        If an arm of a test has no run on its task (a plan names only arms that were run).
    """
    areas = curve_areas(runs)
    out: list[dict[str, Any]] = []
    for test in tests:
        a = measure_values(runs, test.task, test.a, test.measure, areas)
        b = measure_values(runs, test.task, test.b, test.measure, areas)
        for arm, values in ((test.a, a), (test.b, b)):
            if not values:
                raise ValueError(f"planned test {test.label} on {test.task}: arm {arm!r} has no run there")
        xa, xb = [a[s] for s in sorted(a)], [b[s] for s in sorted(b)]
        common = sorted(set(a) & set(b))
        paired = paired_t([a[s] for s in common], [b[s] for s in common]) if len(common) >= 2 else None
        c = welch(xa, xb)
        out.append(dict(test=test, welch=c, p=one_sided_p(c), paired=paired,
                        p_paired=math.nan if paired is None else one_sided_p(paired), g=hedges_g(xa, xb)))
    primary = [k for k, r in enumerate(out) if r["test"].primary]
    adjusted = dict(zip(primary, holm([out[k]["p"] for k in primary])))
    return [PlannedResult(p_holm=adjusted.get(k, math.nan), **r) for k, r in enumerate(out)]


def _interval(c: Comparison) -> str:
    if math.isnan(c.low):
        return f"{c.diff:+.2f}"
    return f"{c.diff:+.2f} ({c.low:+.2f} to {c.high:+.2f})"


def plan_table(results: Sequence[PlannedResult], alpha: float = 0.05) -> Table:
    """The planned tests as one table, the primary family first (as given), then the exploratory tests: arms and
    seeds, means, the difference with its 95% interval, Hedges' g, the one-sided Welch p (Holm-adjusted for the
    primary family), the paired test over the common seeds, and a primary test's verdict at ``alpha``."""
    rows = []
    for r in sorted(results, key=lambda r: not r.test.primary):
        t, c = r.test, r.welch
        paired = "–" if r.paired is None else f"{_interval(r.paired)}, n = {r.paired.n_a}, p = {format_p(r.p_paired)}"
        rows.append(("primary" if t.primary else "exploratory", t.task, Code(t.label), MEASURES[t.measure],
                     f"{c.n_a} / {c.n_b}", f"{c.mean_a:.2f} / {c.mean_b:.2f}", _interval(c),
                     "–" if math.isnan(r.g) else f"{r.g:+.2f}", format_p(r.p),
                     format_p(r.p_holm) if t.primary else "–", paired, r.verdict(alpha)))
    return Table(("Family", "Task", "Test", "Measure", "Seeds", "Means", "Difference (95% CI)", "Hedges' g",
                  "Welch p (one-sided)", "Holm p", "Paired: difference (95% CI), seeds, p", "Verdict"), tuple(rows))


def arm_budget_table(runs: Sequence[Run]) -> Table:
    """Per searching arm (method and task): its runs, the final points' skeleton groups (how many runs ended on
    each) and the mean share of its steps at each skeleton-group order (:func:`skeleton_budget`, averaged over the
    arm's runs)."""
    arms: dict[tuple[str, str], list[Run]] = {}
    for r in runs:
        if r.config.symmetry == "search":
            arms.setdefault((r.task, r.method), []).append(r)
    rows = []
    for (task, method), group in sorted(arms.items()):
        finals: dict[str, int] = {}
        for r in group:
            name = point_skeleton(search_summary(r).final).name
            finals[name] = finals.get(name, 0) + 1
        budgets = [skeleton_budget(r) for r in group]
        orders = sorted({o for b in budgets for o in b})
        shares = {o: [b.get(o, 0.0) for b in budgets] for o in orders}
        rows.append((task, method, str(len(group)),
                     ", ".join(f"{name} × {k}" for name, k in sorted(finals.items())),
                     ", ".join(f"{o}: {100 * float(np.mean(v)):.0f}%" for o, v in sorted(shares.items()))))
    return Table(("Task", "Arm", "Runs", "Final skeleton groups", "Mean share of steps by skeleton order"),
                 tuple(rows))


def identical_runs(runs: Sequence[Run]) -> list[tuple[Run, Run]]:
    """Pairs ``(a, b)`` of runs of one task and seed, of two methods, that trained the same points with the same
    batch returns at every iteration: two arms whose rules did not differ on that seed (e.g. a search and its
    ``direction="up"`` ablation, where the search never left the bottom of the lattice, from which every
    neighbour is up). ``a`` is the run of the method that sorts first.

    >>> from pathlib import Path
    >>> from sard.config import TrainConfig
    >>> def run(method, returns):
    ...     metrics = tuple({"point": "H_4", "mean_return": r} for r in returns)
    ...     return Run(Path(method), method, "LocomotionFlat", 0, TrainConfig(), metrics, None)
    >>> [(a.method, b.method) for a, b in identical_runs([run("sard", [1.0, 2.0]), run("sard-up", [1.0, 2.0]),
    ...                                                   run("t2a", [1.0, 2.5])])]
    [('sard', 'sard-up')]
    """
    groups: dict[tuple, list[Run]] = {}  # runs by task, seed and trace (the points and returns they trained)
    for r in sorted(runs, key=lambda r: (r.task, r.seed, r.method)):
        trace = tuple((m.get("point"), m["mean_return"]) for m in r.metrics)
        groups.setdefault((r.task, r.seed, trace), []).append(r)
    return [(a, b) for group in groups.values() for i, a in enumerate(group) for b in group[i + 1:]
            if a.method != b.method]


def plan_blocks(runs: Sequence[Run], tests: Sequence[PlannedTest], alpha: float = 0.05) -> list[Block]:
    """The planned tests' table, a searching arms' table (:func:`plan_table`, :func:`arm_budget_table`) and, where
    two arms gave the same run on a seed, which (:func:`identical_runs`)."""
    blocks: list[Block] = [
        plan_table(planned_results(runs, tests), alpha),
        Paragraph((f"Primary: one family, Holm-adjusted, verdict at alpha = {alpha}. Exploratory: estimates and "
                   "unadjusted p-values only.",)),
        arm_budget_table(runs)]
    same = identical_runs(runs)
    if same:
        parts: list[Inline] = ["Identical runs (the same points and batch returns at every iteration, so the two "
                               "arms' rules did not differ on that seed): "]
        for k, (a, b) in enumerate(same):
            parts += ["; " if k else "", f"{a.task} seed {a.seed}: ", Code(a.method), " and ", Code(b.method)]
        blocks.append(Paragraph((*parts, ".")))
    return blocks
