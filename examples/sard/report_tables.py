"""The report's tables: the final return per method and task (mean +- std across seeds, laid out like the paper's
tables), SARD against each baseline (Welch's t-test on the final return and on the area under the learning curve,
:mod:`sard.stats`), the same at several step budgets, and each searching run's symmetry search. Built from
:class:`sard.report_runs.Run`; the page blocks are :mod:`sard.page`'s.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import symdesign as sd
from symdesign.search import SearchRecord, SearchSummary, skeleton_group, summarize

from .methods import NGE_METHODS
from .page import Block, Bold, Code, Paragraph, Table, to_markdown
from .report_runs import Run, at_budget, final_return, methods_and_tasks, relative_path
from .stats import Comparison, curve_area, format_p, welch

__all__ = ["TableCell", "budget_blocks", "comparison_blocks", "comparisons", "curve_areas", "point_skeleton",
           "search_summary",
           "search_table", "skeleton_budget", "summary_table", "table_blocks", "table_markdown"]


@dataclass(frozen=True)
class TableCell:
    """The final returns of one method on one task across seeds, and their mean and std."""

    returns: tuple[float, ...]

    @property
    def mean(self) -> float:
        return float(np.mean(self.returns))

    @property
    def std(self) -> float:
        return float(np.std(self.returns, ddof=1)) if len(self.returns) > 1 else 0.0


def summary_table(runs: Sequence[Run]) -> dict[tuple[str, str], TableCell]:
    """``{(method, task): TableCell}`` of the final returns.

    >>> cell = TableCell((1.0, 3.0)); cell.mean, round(cell.std, 4)
    (2.0, 1.4142)
    """
    groups: dict[tuple[str, str], list[float]] = {}
    for r in runs:
        groups.setdefault((r.method, r.task), []).append(final_return(r))
    return {k: TableCell(tuple(v)) for k, v in groups.items()}

def table_blocks(runs: Sequence[Run]) -> list[Block]:
    """The table laid out like the paper's tables: one row per task, one column per method, ``mean ± std`` over the
    seeds (their number in the header; where a method has more seeds on some tasks, ``n = 3/5`` there and each cell's
    own ``(n = k)``); the best mean of each row in bold. A sard-nge column is marked ``†`` and a
    footnote says that its number is the best evolved open-loop gait return."""
    table = summary_table(runs)
    methods, tasks = methods_and_tasks(runs)
    seeds = {m: sorted({len(c.returns) for (mm, _), c in table.items() if mm == m}) for m in methods}
    header = ("Task", *(f"{m}{'†' * (m in NGE_METHODS)} (n = {'/'.join(str(k) for k in seeds[m])})"
                        for m in methods))
    rows = []
    for t in tasks:
        # the bold best compares like with like: the PPO methods' mean returns (NGE's gait returns only alone)
        alike = [m for m in methods if (m, t) in table and m not in NGE_METHODS] or \
            [m for m in methods if (m, t) in table]
        best = max(table[m, t].mean for m in alike)
        cells: list[Any] = [t]
        for m in methods:
            if (m, t) not in table:
                cells.append("–")
                continue
            c = table[m, t]
            text = f"{c.mean:.2f} ± {c.std:.2f}" + (f" (n = {len(c.returns)})" if len(seeds[m]) > 1 else "")
            cells.append(Bold(text) if c.mean == best and m in alike else text)
        rows.append(tuple(cells))
    blocks: list[Block] = [Table(header, tuple(rows))]
    if any(m in NGE_METHODS for m in methods):
        blocks.append(Paragraph(("† SARD + NGE: the best evolved open-loop sine gait's episode return (the best "
                                 "fitness of the last population), a different quantity from the PPO methods' mean "
                                 "episode return.",)))
    return blocks


def table_markdown(runs: Sequence[Run]) -> str:
    """:func:`table_blocks` as Markdown (``table.md``)."""
    return to_markdown(table_blocks(runs))


def curve_areas(runs: Sequence[Run]) -> dict[Path, float]:
    """Each run's area under its learning curve (:func:`sard.stats.curve_area`: the mean return over training),
    keyed by its path, over the steps every run of its task has logged (from the latest first iteration to the
    earliest last one), so the runs of one task compare over the same span. Where the curves of a task share no
    span (a run ends before another begins: only tiny runs do), its areas are NaN and the comparison cannot tell.

    >>> curve_areas([])
    {}
    """
    areas: dict[Path, float] = {}
    for task in sorted({r.task for r in runs}):
        group = [r for r in runs if r.task == task]
        start = max(r.metrics[0]["total_steps"] for r in group)
        end = min(r.metrics[-1]["total_steps"] for r in group)
        for r in group:
            steps = [m["total_steps"] for m in r.metrics]
            returns = [m["mean_return"] for m in r.metrics]
            areas[r.path] = curve_area(steps, returns, start=start, end=end) if start <= end else math.nan
    return areas


def comparisons(runs: Sequence[Run], reference: str = "sard") -> list[tuple[str, str, Comparison, Comparison]]:
    """``(task, baseline, final, area)`` for every task and every other method run on it beside ``reference``:
    Welch's test (:func:`sard.stats.welch`) of ``reference`` minus the baseline on the final return and on the area
    under the learning curve (:func:`curve_areas`), across seeds. Empty where ``reference`` has no runs.

    >>> comparisons([])
    []
    """
    methods, tasks = methods_and_tasks(runs)
    areas = curve_areas(runs)
    out = []
    for task in tasks:
        ref = [r for r in runs if r.task == task and r.method == reference]
        if not ref:
            continue
        for method in methods:
            other = [r for r in runs if r.task == task and r.method == method]
            if method == reference or not other:
                continue
            out.append((task, method, welch([final_return(r) for r in ref], [final_return(r) for r in other]),
                        welch([areas[r.path] for r in ref], [areas[r.path] for r in other])))
    return out


def _difference(c: Comparison) -> str:
    """``diff (low to high)``, or the difference alone where no interval exists."""
    if math.isnan(c.p):
        return f"{c.diff:+.2f}"
    return f"{c.diff:+.2f} ({c.low:+.2f} to {c.high:+.2f})"


def comparison_blocks(runs: Sequence[Run], reference: str = "sard") -> list[Block]:
    """The table of :func:`comparisons`: per task and baseline, ``reference`` minus the baseline on the final return
    and on the area under the curve, each with its 95% interval and Welch's two-sided p, and the verdict of each
    (``higher``, ``lower`` or ``cannot tell`` at p < 0.05). Empty where ``reference`` has no runs."""
    rows = tuple((task, method, _difference(final), format_p(final.p), final.verdict(), _difference(area),
                  format_p(area.p), area.verdict())
                 for task, method, final, area in comparisons(runs, reference))
    if not rows:
        return []
    return [Table(("Task", f"{reference} against", "Final return: difference (95% CI)", "p", "Final return",
                   "Curve area: difference (95% CI)", "p", "Curve area"), rows)]


def budget_blocks(runs: Sequence[Run], budgets: Sequence[int], reference: str = "sard") -> list[Block]:
    """The runs read at each of ``budgets`` (:func:`at_budget`; e.g. the earlier stages of a grid extended in
    stages), as two tables with a ``Steps`` column after the task: the final return per method (as
    :func:`table_blocks`) and ``reference`` against each baseline (as :func:`comparison_blocks`), each task's rows
    in the order of ``budgets``.

    >>> budget_blocks([], [100])
    []

    Raises
    ------
    TypeError
        If a budget is not an int.
    ValueError
        If a budget is below 1, or a run has not reached it.
    """
    if not runs:
        return []
    finals: list[Table] = []
    tests: list[Table] = []
    for steps in budgets:
        read = [at_budget(r, steps) for r in runs]
        finals.append(next(b for b in table_blocks(read) if isinstance(b, Table)))
        tests += [b for b in comparison_blocks(read, reference) if isinstance(b, Table)]
    _, tasks = methods_and_tasks(runs)
    blocks: list[Block] = []
    for tables in (finals, tests):
        if not tables:
            continue
        rows = tuple((row[0], f"{steps:,}", *row[1:]) for task in tasks for steps, table in zip(budgets, tables)
                     for row in table.rows if row[0] == task)
        blocks.append(Table((tables[0].header[0], "Steps", *tables[0].header[1:]), rows))
    return blocks


def search_summary(run: Run) -> SearchSummary:
    """What the run's symmetry search did, from its metrics (one iteration per line, trained at its ``point``):
    :func:`symdesign.search.summarize` of the points trained on, so ``settled_at`` is a metrics iteration.

    >>> from sard.config import TrainConfig
    >>> metrics = tuple({"iteration": i + 1, "point": p} for i, p in enumerate(["H_4", "K_0", "K_0"]))
    >>> s = search_summary(Run(Path("."), "sard", "LocomotionFlat", 0, TrainConfig(), metrics, None))
    >>> s.points, s.held, s.settled_at
    (2, ((H_4, 1), (K_0, 2)), 2)
    """
    space = run.config.space()
    return summarize([SearchRecord(int(m["iteration"]), space.point(m["point"]), None) for m in run.metrics])


def point_skeleton(point: Any) -> Any:
    """The skeleton group of a point of a run's space (a :class:`~symdesign.MultiPoint`'s local point's): the group
    whose orbits its skeleton uses (:func:`symdesign.search.skeleton_group`).

    >>> import symdesign as sd
    >>> space = sd.SymmetrySpace(sd.Dihedral(4))
    >>> point_skeleton(space.point("H_4")).name, point_skeleton(space.point("H_4->K_0@1/3")).name
    ('H_4', 'K_0')
    """
    return skeleton_group(point.local if isinstance(point, sd.MultiPoint) else point)


def skeleton_budget(run: Run) -> dict[int, float]:
    """The share of a run's steps spent at each skeleton-group order (the order of the group whose orbits a point's
    skeleton uses: a strict midpoint's upper group). A mixed batch's parts count at their own points (the metrics'
    ``points``); a run's evaluation steps count at the iteration's point. A run whose metrics count no steps (NGE's)
    is shared by iterations.

    >>> from sard.config import TrainConfig
    >>> m = [{"point": "H_4", "batch_env_steps": 30, "batch_design_steps": 10, "evaluation_steps": 0},
    ...      {"point": "H_4->K_0@1/3", "batch_env_steps": 50, "batch_design_steps": 10, "evaluation_steps": 0,
    ...       "points": {"H_4->K_0@1/3": [40, 4, 1.0], "H_4": [20, 2, 0.5]}}]
    >>> skeleton_budget(Run(Path("."), "sard", "LocomotionFlat", 0, TrainConfig(), tuple(m), None))
    {1: 0.6, 2: 0.4}
    """
    space = run.config.space()
    steps: dict[int, float] = {}
    for m in run.metrics:
        own = m["batch_env_steps"] + m["batch_design_steps"] if "batch_env_steps" in m else 1  # NGE: iterations
        parts = m.get("points") or {m["point"]: [own, 0, None]}
        parts = {**parts}
        first = next(iter(parts))
        parts[first] = [parts[first][0] + m.get("evaluation_steps", 0), *parts[first][1:]]
        for name, (n, *_rest) in parts.items():
            order = point_skeleton(space.point(name)).order
            steps[order] = steps.get(order, 0) + n
    total = sum(steps.values())
    return {o: steps[o] / total for o in sorted(steps)}


def search_table(runs: Sequence[Run], root: Path) -> Table:
    """Per searching run (``symmetry = "search"``): its search (preset, or the estimator of the greedy rule), points
    tried, iterations held per point (in the order of first visit), switches, the iteration it settled at, its final
    point and that point's skeleton group, and the share of its steps at each skeleton-group order
    (:func:`skeleton_budget`); run paths relative to ``root``."""
    rows = []
    for r in runs:
        if r.config.symmetry != "search":
            continue
        s = search_summary(r)
        held: list[Any] = []
        for k, (point, count) in enumerate(s.held):
            held += [", "] * (k > 0) + [Code(point.name), f" × {count}"]
        rule = (r.config.estimator or "trend") if r.config.search == "greedy" else r.config.search
        budget = ", ".join(f"{o}: {100 * v:.0f}%" for o, v in skeleton_budget(r).items())
        rows.append((r.task, r.method, str(r.seed), Code(rule), str(s.points), tuple(held),
                     str(s.switches), str(s.settled_at), Code(s.final.name),
                     Code(point_skeleton(s.final).name), budget, Code(relative_path(r.path, root))))
    return Table(("Task", "Method", "Seed", "Search", "Points tried", "Iterations held", "Switches",
                  "Settled at iteration", "Final point", "Its skeleton group", "Steps by skeleton order", "Run"),
                 tuple(rows))
