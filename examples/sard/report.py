"""The report over one or many run directories: curves, symmetry trajectories, a Table-4-like table, best robots.

:func:`write_report` finds every run under the given paths (a folder with ``metrics.jsonl``, ``config.toml``) and
writes into one output folder:

* ``curves-<task>.png`` / ``.svg``: mean episode return against steps, one line per method, the mean across seeds
  with a 95% interval (Student's t over the seeds; each seed's curve interpolated onto a common step grid that ends
  at the shortest run's last step);
* ``lattice-<task>.png`` / ``.svg``: the symmetry points each run visited, drawn on the Hasse diagram of
  ``Dih_n``'s subgroup lattice (a midpoint ``(G, G', t)`` at ``(1 - t) G + t G'``), one panel per method; a run
  over several n (``docs/multi-n.md``) gets one diagram per n side by side, the joins between them dashed;
* ``symmetry-<task>.png`` / ``.svg``: the point over iterations as its effective order ``(1 - t)|G| + t|G'|``;
* ``table.md``: mean +- std (sample std, ``ddof = 1``; 0 for one seed) of the *final return* per method and task,
  where a run's final return is the ``mean_return`` of its last iteration in ``metrics.jsonl`` (the mean return of
  the episodes that finished in the last batch). **A sard-nge run's number is a different quantity:** its
  ``mean_return`` is the best fitness of its last population, the episode return of the best evolved open-loop
  sine gait (after the hill climb), not the mean return of a stochastic policy's batch (:mod:`sard.experiments`);
  the curves and the table show it on the same axis all the same, and the page says so;
* ``best-<task>-<method>.png`` / ``.gif`` / ``.xml``: the best design of each method and task (the best finished
  episode over its seeds, from ``best_design.json``), a still and a rollout of the run's trained controller (the
  mean action; for a sard-nge run, the best individual's inherited sine gait, ``best_design.json``'s ``"gait"``,
  played by :class:`sard.gait.SineGait`), and its MJCF. Where no OpenGL backend works, the page says so with the
  reason instead;
* ``overview.png``: one picture of it all, one row per task: the curves, the symmetry search on the lattice, the
  best robot;
* ``comparison.md``: SARD against each baseline on each task (:func:`comparison_blocks`): the difference of the
  means of the final return and of the area under the learning curve, each with its 95% interval and the p-value
  of Welch's t-test across seeds (:mod:`sard.stats`), and a plain verdict (higher, lower, cannot tell);
* a table of each searching run's symmetry search (:func:`search_summary`): how many distinct points it trained on,
  how many iterations it held each, its switches, the iteration it settled at and its final point;
* ``index.md`` and ``index.html``: one page linking and showing all of it, as Markdown and as a self-contained
  HTML page (the pictures beside it, the tables as HTML, the style inline). Every text read from the run files
  (method names, point names, paths) is escaped on both (:mod:`sard.page`), so it shows as itself.

Command line::

    python -m sard.report runs/grid [more run dirs...] --out runs/grid/report [--until STEPS]

``--until STEPS`` reads every run as it stood when it first reached ``STEPS`` steps (:func:`at_budget`), so a grid
extended in stages reports any earlier stage from its latest run files.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from scipy import stats as scipy_stats

import symdesign as sd
from symdesign.io import write_text_atomic
from symdesign.search import SearchRecord, SearchSummary, summarize
from symdesign.validation import check_int

from .config import TrainConfig, load_toml
from .env import TaskConfig
from .gait import SineGait
from .methods import METHODS, NGE_METHODS, method_of, slug
from .observations import pad_observation
from .page import Block, Bold, Code, Heading, Image, Link, Paragraph, Table, to_html, to_markdown
from .rundir import read_metrics
from .stats import Comparison, curve_area, format_p, welch
from .tasks import make_task

__all__ = ["Run", "TableCell", "at_budget", "budget_blocks", "comparison_blocks", "comparisons", "curve_areas",
           "final_return", "load_runs", "plot_curves", "plot_overview", "plot_symmetry", "render_best",
           "search_summary", "search_table", "summary_table", "table_blocks", "table_markdown", "write_report"]



@dataclass(frozen=True)
class Run:
    """One run directory, read: its method, task, seed, configuration, metrics and best design (or ``None``)."""

    path: Path
    method: str
    task: str
    seed: int
    config: TrainConfig
    metrics: tuple[dict[str, Any], ...]
    best: dict[str, Any] | None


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


def _read_run(path: Path) -> Run | None:
    metrics = read_metrics(path / "metrics.jsonl")  # a torn last line (a run being written, or killed) is dropped
    if not metrics:
        return None
    cfg = load_toml(path / "config.toml")
    exp_file = path / "experiment.json"
    method = json.loads(exp_file.read_text())["method"] if exp_file.exists() else method_of(cfg)
    best_file = path / "best_design.json"
    best = json.loads(best_file.read_text()) if best_file.exists() else None
    return Run(path, method, cfg.task, cfg.seed, cfg, tuple(metrics), best)


def at_budget(run: Run, steps: int) -> Run:
    """``run`` as it stood when it first reached ``steps`` total steps: its iterations up to and including the first
    whose ``total_steps`` reaches ``steps``, which is where a run trained with ``timesteps = steps`` stops. So a run
    extended in stages, read at an earlier stage's budget, gives that stage's numbers. Its best design is kept only
    if it was found by then (``None`` otherwise: the run files do not say which design was best at that point).

    Examples
    --------
    >>> metrics = tuple({"iteration": i, "total_steps": 100 * i, "mean_return": float(i)} for i in (1, 2, 3))
    >>> run = Run(Path("."), "sard", "LocomotionFlat", 0, TrainConfig(), metrics, {"iteration": 3, "return": 9.0})
    >>> early = at_budget(run, 150)
    >>> [m["iteration"] for m in early.metrics], final_return(early), early.best
    ([1, 2], 2.0, None)
    >>> at_budget(run, 300).best
    {'iteration': 3, 'return': 9.0}

    Raises
    ------
    TypeError
        If ``steps`` is not an int.
    ValueError
        If ``steps`` is below 1, or the run has not reached it (naming the run and how far it got).
    """
    check_int(steps, "steps", low=1)
    for k, record in enumerate(run.metrics):
        if record["total_steps"] >= steps:
            metrics = run.metrics[: k + 1]
            best = run.best if run.best is None or run.best["iteration"] <= record["iteration"] else None
            return replace(run, metrics=metrics, best=best)
    raise ValueError(f"run {os.fspath(run.path)!r} has not reached steps = {steps:,}: it stops at "
                     f"{run.metrics[-1]['total_steps']:,}")


def load_runs(paths: Iterable[str | os.PathLike], until: int | None = None) -> list[Run]:
    """Every run (a folder holding ``metrics.jsonl`` and ``config.toml``) at or under ``paths``, sorted by task,
    method and seed; runs with no finished iteration yet are left out. With ``until``, each run is read as it stood
    at that many steps (:func:`at_budget`).

    Raises
    ------
    FileNotFoundError
        If a path does not exist.
    ValueError
        If a run has not reached ``until`` steps.
    """
    found: dict[Path, None] = {}
    for p in paths:
        p = Path(p)
        if not p.exists():
            raise FileNotFoundError(f"run path {os.fspath(p)!r} does not exist")
        candidates = [p] if (p / "metrics.jsonl").exists() else [m.parent for m in sorted(p.rglob("metrics.jsonl"))]
        for c in candidates:
            if (c / "config.toml").exists():
                found[c.resolve()] = None
    runs = _name_spaces([r for r in (_read_run(c) for c in found) if r is not None])
    if until is not None:
        runs = [at_budget(r, until) for r in runs]
    return sorted(runs, key=lambda r: (r.task, r.method, r.seed, os.fspath(r.path)))


def _name_spaces(runs: list[Run]) -> list[Run]:
    """Where one method's runs search different spaces (different n), each run's method gains its groups, e.g.
    ``"sard (Dih_3, Dih_4, Dih_5)"`` beside ``"sard (Dih_4)"``: their seeds are two experiments, never one table
    cell (whose ``(n = k)`` counts seeds)."""
    spaces: dict[str, set[tuple[int, ...]]] = {}
    for r in runs:
        spaces.setdefault(r.method, set()).add(r.config.ns)
    return [replace(r, method=f"{r.method} ({', '.join(f'Dih_{n}' for n in r.config.ns)})")
            if len(spaces[r.method]) > 1 else r for r in runs]


def final_return(run: Run) -> float:
    """The ``mean_return`` of the run's last iteration (see the module docstring)."""
    return float(run.metrics[-1]["mean_return"])


def summary_table(runs: Sequence[Run]) -> dict[tuple[str, str], TableCell]:
    """``{(method, task): TableCell}`` of the final returns.

    >>> cell = TableCell((1.0, 3.0)); cell.mean, round(cell.std, 4)
    (2.0, 1.4142)
    """
    groups: dict[tuple[str, str], list[float]] = {}
    for r in runs:
        groups.setdefault((r.method, r.task), []).append(final_return(r))
    return {k: TableCell(tuple(v)) for k, v in groups.items()}


def _methods_tasks(runs: Sequence[Run]) -> tuple[list[str], list[str]]:
    """The methods (SARD and its variants first, in :data:`~sard.methods.METHODS` order, then the rest
    alphabetically) and the tasks (alphabetically) of ``runs``."""
    order = [*METHODS, *NGE_METHODS]
    methods = sorted({r.method for r in runs}, key=lambda m: (order.index(m) if m in order else len(order), m))
    return methods, sorted({r.task for r in runs})


def table_blocks(runs: Sequence[Run]) -> list[Block]:
    """The table laid out like the paper's tables: one row per task, one column per method, ``mean ± std`` over the
    seeds (their number in the header; where a method has more seeds on some tasks, ``n = 3/5`` there and each cell's
    own ``(n = k)``); the best mean of each row in bold. A sard-nge column is marked ``†`` and a
    footnote says that its number is the best evolved open-loop gait return."""
    table = summary_table(runs)
    methods, tasks = _methods_tasks(runs)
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
    methods, tasks = _methods_tasks(runs)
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
    _, tasks = _methods_tasks(runs)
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

    >>> from symdesign.group import Dihedral
    >>> metrics = tuple({"iteration": i + 1, "point": p} for i, p in enumerate(["H_4", "K_0", "K_0"]))
    >>> s = search_summary(Run(Path("."), "sard", "LocomotionFlat", 0, TrainConfig(), metrics, None))
    >>> s.points, s.held, s.settled_at
    (2, ((H_4, 1), (K_0, 2)), 2)
    """
    space = run.config.space()
    return summarize([SearchRecord(int(m["iteration"]), space.point(m["point"]), None) for m in run.metrics])


def search_table(runs: Sequence[Run], root: Path) -> Table:
    """Per searching run (``symmetry = "search"``): its estimator, points tried, iterations held per point (in
    the order of first visit), switches, the iteration it settled at and its final point; run paths relative to
    ``root``."""
    rows = []
    for r in runs:
        if r.config.symmetry != "search":
            continue
        s = search_summary(r)
        held: list[Any] = []
        for k, (point, count) in enumerate(s.held):
            held += [", "] * (k > 0) + [Code(point.name), f" × {count}"]
        rows.append((r.task, r.method, str(r.seed), Code(r.config.estimator), str(s.points), tuple(held),
                     str(s.switches), str(s.settled_at), Code(s.final.name), Code(_rel(r.path, root))))
    return Table(("Task", "Method", "Seed", "Estimator", "Points tried", "Iterations held", "Switches",
                  "Settled at iteration", "Final point", "Run"), tuple(rows))


def _figure(ncols: int = 1, nrows: int = 1, size: tuple[float, float] = (7.0, 4.5)) -> tuple[Any, Any]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(size[0] * ncols, size[1] * nrows), layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, squeeze=False)


def _savefig(fig: Any, path: Path, dpi: int) -> None:
    """Write ``fig`` so that the same figure gives the same bytes: no date in the metadata, fixed SVG ids."""
    from matplotlib import rc_context

    with rc_context({"svg.hashsalt": "symdesign"}):
        fig.savefig(path, dpi=dpi, metadata={"Date": None} if path.suffix == ".svg" else None)


def _save(fig: Any, stem: Path) -> list[Path]:
    paths = [stem.with_suffix(".png"), stem.with_suffix(".svg")]
    for p in paths:
        _savefig(fig, p, dpi=110)
    return paths


def _draw_curves(ax: Any, runs: Sequence[Run], points: int = 60) -> None:
    """One line per method (the mean across seeds) with its 95% interval band."""
    for method in _methods_tasks(runs)[0]:
        group = [r for r in runs if r.method == method]
        end = min(r.metrics[-1]["total_steps"] for r in group)
        start = max(r.metrics[0]["total_steps"] for r in group)
        grid = np.linspace(min(start, end), end, points)
        ys = np.array([np.interp(grid, [m["total_steps"] for m in r.metrics], [m["mean_return"] for m in r.metrics])
                       for r in group])
        mean = ys.mean(0)
        (line,) = ax.plot(grid, mean, label=f"{method} (n = {len(group)})")
        if len(group) > 1:
            t = float(scipy_stats.t.ppf(0.975, len(group) - 1))
            half = t * ys.std(0, ddof=1) / math.sqrt(len(group))
            ax.fill_between(grid, mean - half, mean + half, color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("steps (control + design)")
    ax.set_ylabel("mean episode return")
    ax.legend(fontsize=8)


def _task_runs(runs: Sequence[Run], task: str) -> list[Run]:
    chosen = [r for r in runs if r.task == task]
    if not chosen:
        raise ValueError(f"no runs of task {task!r}")
    return chosen


def plot_curves(runs: Sequence[Run], task: str, stem: str | os.PathLike, points: int = 60) -> list[Path]:
    """Learning curves of ``task`` (module docstring) to ``<stem>.png`` and ``<stem>.svg``."""
    fig, axes = _figure()
    _draw_curves(axes[0, 0], _task_runs(runs, task), points)
    axes[0, 0].set_title(f"{task}: mean across seeds, 95% interval")
    return _save(fig, Path(stem))


def _groups(cfg: TrainConfig) -> list[Any]:
    """The groups whose lattices the run's space joins: ``Dih_n`` for each of its n."""
    space = cfg.space()
    return [s.group for s in space.spaces.values()] if isinstance(space, sd.MultiSymmetrySpace) else [space.group]


def _lattice_layout(cfg: TrainConfig) -> dict[Any, tuple[float, float]]:
    """The Hasse diagrams' node positions: height log2 |H|, subgroups of one order side by side; with several n, one
    diagram per n from left to right, one column apart."""
    pos: dict[Any, tuple[float, float]] = {}
    centre, width = 0.0, None
    for G in _groups(cfg):
        levels: dict[int, list[Any]] = {}
        for H in G.lattice().graph.nodes:
            levels.setdefault(H.order, []).append(H)
        own = max(len(hs) for hs in levels.values())
        centre += 0.0 if width is None else (width + own) / 2 + 1
        width = own
        for order, hs in levels.items():
            hs.sort(key=lambda H: H.name)
            for i, H in enumerate(hs):
                pos[H] = (centre + i - (len(hs) - 1) / 2, math.log2(order))
    return pos


def _point_xy(point: Any, pos: dict[Any, tuple[float, float]]) -> tuple[float, float]:
    lo, hi, t = sd.point_endpoints(point)
    t = float(t)
    return ((1 - t) * pos[lo][0] + t * pos[hi][0], (1 - t) * pos[lo][1] + t * pos[hi][1])


def _points(run: Run) -> list[Any]:
    """The run's points per iteration, as its group's points (a multi-n point's ``local``)."""
    space = run.config.space()
    points = [space.point(m["point"]) for m in run.metrics]
    return [p.local for p in points] if isinstance(space, sd.MultiSymmetrySpace) else points


def _draw_lattice(ax: Any, group: Sequence[Run]) -> None:
    """The subgroup lattice (with several n: the lattices, named, and their joins dashed) and each run's visited
    points (coloured by iteration, a star at the last)."""
    cfg = group[0].config
    pos = _lattice_layout(cfg)
    groups = _groups(cfg)
    for lo, hi in (edge for G in groups for edge in G.lattice().edges):
        ax.plot([pos[lo][0], pos[hi][0]], [pos[lo][1], pos[hi][1]], color="0.8", zorder=0)
    space = cfg.space()
    pairs = [(a, b) for c in space.joins for a, b in zip(c, c[1:])] if isinstance(space, sd.MultiSymmetrySpace) else []
    s = np.linspace(0.0, 1.0, 25)
    for k, (a, b) in enumerate(pairs):  # an arc below the row, so that it does not run through the nodes between
        (x0, y0), (x1, y1) = pos[a.local], pos[b.local]
        ax.plot(x0 + s * (x1 - x0), y0 + s * (y1 - y0) - 1.2 * s * (1 - s), color="tab:red", linestyle="--",
                linewidth=1, alpha=0.6, zorder=0, label="join (same matrices)" if k == 0 else None)
    for G in groups if len(groups) > 1 else ():
        xs = [x for H, (x, _) in pos.items() if H.group is G]
        ax.annotate(G.name, (sum(xs) / len(xs), -0.3), xytext=(0, -4), textcoords="offset points", ha="center",
                    va="top", fontsize=9, weight="bold")
    for H, (x, y) in pos.items():
        ax.scatter([x], [y], s=30, color="0.5", zorder=1)
        ax.annotate(H.name, (x, y), xytext=(0, 7), textcoords="offset points", ha="center", va="bottom",
                    fontsize=8 if len(groups) == 1 else 6,
                    bbox=dict(boxstyle="round", fc="white", ec="0.6", alpha=0.8), zorder=1)
    for k, r in enumerate(group):
        xy = np.array([_point_xy(p, pos) for p in _points(r)]) + 0.06 * (k - (len(group) - 1) / 2)
        (line,) = ax.plot(xy[:, 0], xy[:, 1], alpha=0.6, zorder=2, label=f"seed {r.seed}")
        ax.scatter(xy[:, 0], xy[:, 1], c=np.arange(len(xy)), cmap="viridis", s=14, zorder=3)
        ax.scatter(*xy[-1], marker="*", s=140, color=line.get_color(), edgecolor="k", zorder=4)
    ax.set_ylabel("log2 |G|")
    ax.margins(y=0.12)
    ax.set_xticks([])
    ax.legend(fontsize=7, loc="lower right" if len(groups) == 1 else "upper left")


def _draw_orders(ax: Any, group: Sequence[Run]) -> None:
    """Each run's effective order per iteration."""
    for r in group:
        ax.step([m["iteration"] for m in r.metrics], [sd.effective_order(p) for p in _points(r)], where="post",
                label=f"seed {r.seed}")
    ax.set_yscale("log", base=2)
    ax.set_xlabel("iteration")
    ax.set_ylabel("effective |G| = (1-t)|G| + t|G'|")
    ax.legend(fontsize=7)


def plot_symmetry(runs: Sequence[Run], task: str, lattice_stem: str | os.PathLike,
                  trajectory_stem: str | os.PathLike) -> list[Path]:
    """The symmetry trajectories of ``task``'s runs, on the lattice and over iterations (module docstring)."""
    runs = _task_runs(runs, task)
    methods = _methods_tasks(runs)[0]
    figl, axl = _figure(ncols=len(methods), size=(4.5 * max(len(_groups(r.config)) for r in runs), 4.5))
    figt, axt = _figure(ncols=len(methods), size=(4.5, 3.5))
    for j, method in enumerate(methods):
        group = [r for r in runs if r.method == method]
        _draw_lattice(axl[0, j], group)
        axl[0, j].set_title(f"{method}: points visited (star: last)", fontsize=9)
        _draw_orders(axt[0, j], group)
        axt[0, j].set_title(method, fontsize=9)
    figl.suptitle(f"{task}: symmetry search on the subgroup lattice")
    figt.suptitle(f"{task}: symmetry over iterations")
    return _save(figl, Path(lattice_stem)) + _save(figt, Path(trajectory_stem))


def plot_overview(runs: Sequence[Run], path: str | os.PathLike, stills: dict[str, Path] | None = None) -> Path:
    """One PNG summing the report up, one row per task: the learning curves, the lattice with the symmetry
    trajectories of the first searching method (SARD where present), and the still of that task's best robot
    (``stills[task]``, where given)."""
    import matplotlib.image

    stills = {} if stills is None else stills
    methods, tasks = _methods_tasks(runs)
    fig, axes = _figure(ncols=3, nrows=len(tasks), size=(4.8, 4.0))
    for i, task in enumerate(tasks):
        task_runs = _task_runs(runs, task)
        _draw_curves(axes[i, 0], task_runs)
        axes[i, 0].set_title(f"{task}: return (mean, 95% interval)", fontsize=9)
        searching = [m for m in methods if any(r.method == m and len({x["point"] for x in r.metrics}) > 1
                                               for r in task_runs)]
        shown = searching[0] if searching else methods[0]
        _draw_lattice(axes[i, 1], [r for r in task_runs if r.method == shown])
        axes[i, 1].set_title(f"{shown}: symmetry points visited", fontsize=9)
        axes[i, 2].axis("off")
        if task in stills:
            axes[i, 2].imshow(matplotlib.image.imread(stills[task]))
            axes[i, 2].set_title(f"best robot ({stills[task].stem.split('-', 2)[-1]})", fontsize=9)
        else:
            axes[i, 2].text(0.5, 0.5, "no render", ha="center", va="center")
    _savefig(fig, Path(path), dpi=100)
    return Path(path)


def _controller(run: Run, design: Any, point_name: str) -> Callable[[dict[str, np.ndarray]], np.ndarray] | None:
    """The run's trained control policy (mean action) for ``design`` at ``point_name``; ``None`` without a
    checkpoint."""
    if not (run.path / "checkpoint.pt").exists():
        return None
    import torch

    from .policies import control_states, slot_directions
    from .sampler import point_input
    from .train import load_checkpoint, make_agent

    cfg = run.config
    agent = make_agent(cfg)
    agent.load_state_dict(load_checkpoint(run.path / "checkpoint.pt")["agent"])
    agent.eval()
    space = cfg.space()
    point_vec = point_input(space.point(point_name), space)[1].unsqueeze(0)
    slots = np.zeros((1, cfg.max_nodes + 1, 2), dtype=np.float32)
    slots[0, :len(design) + 1] = slot_directions(design)

    def policy(obs: dict[str, np.ndarray]) -> np.ndarray:
        states = control_states(pad_observation(obs, cfg.max_nodes), slots, point_vec)
        with torch.no_grad():
            return agent.control(states).mean[0, :len(design)].clamp(-1.0, 1.0).numpy()

    return policy


def _gait(run: Run, env: Any) -> Callable[[Any], np.ndarray] | None:
    """The best individual's open-loop sine gait of a sard-nge run (``best_design.json``'s ``"gait"``), else
    ``None``."""
    gait = (run.best or {}).get("gait")
    if gait is None:
        return None
    return SineGait(np.array(gait["params"], dtype=np.float64), gait["frequency"], env.dt)


def render_best(run: Run, png: str | os.PathLike, gif: str | os.PathLike | None, steps: int = 80) -> int:
    """Render ``run``'s best design: a still to ``png`` and a rollout of ``steps`` control steps of the run's
    controller to ``gif`` (of a sard-nge run: its best evolved sine gait); returns the number of GIF frames (0, and
    no GIF, where ``gif`` is ``None`` or ``steps`` is 0). Raises :class:`sard.render.RenderUnavailable` where no GL
    backend works."""
    from .render import save_png, save_rollout

    check_int(steps, "steps", low=0)
    if run.best is None:
        raise ValueError(f"run {os.fspath(run.path)!r} has no best_design.json")
    design = sd.DesignGraph.from_dict(run.best["design"])
    fixed = run.config.fixed_robot()  # a control-only run (e.g. the Ant) is built with its own settings
    extra = {} if fixed is None else {"config": TaskConfig(bounds=fixed.bounds, build=fixed.config)}
    # a still alone steps no physics: its env needs some episode length all the same
    env = make_task(run.task, design, render_mode="rgb_array", max_episode_steps=steps or 1, **extra)
    try:
        save_png(env, png, seed=run.seed)
        if gif is None or steps == 0:
            return 0
        policy = _gait(run, env)
        if policy is None:
            policy = _controller(run, design, run.best["point"])
        return save_rollout(env, gif, steps=steps, seed=run.seed, policy=policy)
    finally:
        env.close()


def _rel(path: Path, root: Path) -> str:
    return os.path.relpath(path, root).replace(os.sep, "/")


def write_report(paths: Iterable[str | os.PathLike], out: str | os.PathLike, render: bool = True,
                 gif_steps: int = 80, until: int | None = None) -> Path:
    """Write the report of every run under ``paths`` into ``out`` (module docstring); returns ``out/index.md``
    (``out/index.html`` lies beside it).

    Parameters
    ----------
    paths : iterable of path
        Run directories or folders holding them.
    out : path
        The report folder (created).
    render : bool
        Render the best robots (a PNG and a GIF each); without GL the page says why instead.
    gif_steps : int
        Control steps in each GIF; 0 renders the stills only (no GIF, e.g. for results kept in git).
    until : int, optional
        Read every run as it stood at this many steps (:func:`at_budget`): an earlier stage of runs that went on.
        A best robot found later is left out (the run files do not say which was best then), and a rollout plays
        the run's latest checkpoint, not the policy of that stage.

    Raises
    ------
    ValueError
        If no run with at least one finished iteration is found, or a run has not reached ``until``.
    """
    check_int(gif_steps, "gif_steps", low=0)
    paths = [Path(p) for p in paths]
    runs = load_runs(paths, until)
    if not runs:
        raise ValueError(f"no runs (folders with metrics.jsonl, config.toml and at least one iteration) under "
                         f"{[os.fspath(p) for p in paths]}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    methods, tasks = _methods_tasks(runs)
    page: list[Block] = [Heading(1, "SARD report"), Paragraph((
        f"{len(runs)} run{'s' * (len(runs) != 1)}: methods {', '.join(methods)}; tasks {', '.join(tasks)}; seeds "
        f"{', '.join(str(s) for s in sorted({r.seed for r in runs}))}"
        f"{'' if until is None else f'; every run read as it stood at {until:,} steps'}.",)),
        Heading(2, "Final return (mean ± std across seeds)"),
        Paragraph(("A run's final return is the mean return of the episodes finished in its last iteration (",
                   Code("mean_return"), " of the last line of ", Code("metrics.jsonl"),
                   "); std is the sample std across seeds.",))]
    nge = [m for m in methods if m in NGE_METHODS]
    if nge:
        page.append(Paragraph((Bold(f"{', '.join(nge)}: a different quantity."), (
            " These runs evolve designs with NGE instead of training a policy with PPO: their number is the best "
            "fitness of the last population, the episode return of the best evolved open-loop sine gait, not a mean "
            "return of a policy's batch; their steps are the env steps the fitness evaluations spent, and their "
            "robots' rollouts play that gait."))))
    write_text_atomic(out / "table.md", table_markdown(runs))
    page += [*table_blocks(runs), Paragraph((Link("table.md", "table.md"),))]
    tests = comparison_blocks(runs)
    if tests:
        write_text_atomic(out / "comparison.md", to_markdown(tests))
        page += [Heading(2, "SARD against each baseline (Welch's t-test across seeds)"), Paragraph((
            "SARD's mean minus the baseline's, with the 95% interval of the difference and the two-sided p-value of "
            "Welch's unequal-variance t-test, on the final return and on the area under the learning curve (the "
            "mean return over the steps every run of the task logged). The verdict is higher or lower where p < "
            "0.05, otherwise cannot tell: with few seeds a t-test has little power, so cannot tell is not a tie.",)),
            *tests, Paragraph((Link("comparison.md", "comparison.md"),))]
    gl_message = None
    stills: dict[str, Path] = {}
    if render:
        from .render import gl_status

        ok, message = gl_status()
        gl_message = None if ok else message
    for task in tasks:
        page += _task_section(runs, task, methods, out, render, gl_message, gif_steps, stills)
    overview = plot_overview(runs, out / "overview.png", stills)
    page[1:1] = [Paragraph((Image("overview", _rel(overview, out)),))]
    searched = search_table(runs, out)
    if searched.rows:
        page += [Heading(2, "Symmetry search"), Paragraph((
            "Per searching run: the distinct points it trained on, how many iterations it held each (in the order "
            "of first visit), how often it switched, the iteration from which it stayed on its final point.",)),
            searched]
    rows = []
    for r in runs:
        last = r.metrics[-1]
        best_ret = "–" if r.best is None else f"{r.best['return']:.2f}"
        rows.append((r.task, r.method, str(r.seed), str(last["iteration"]), str(last["total_steps"]),
                     f"{final_return(r):.2f}", best_ret, Code(_rel(r.path, out))))
    page += [Heading(2, "Runs"), Table(("Task", "Method", "Seed", "Iterations", "Steps", "Final return",
                                        "Best return", "Run"), tuple(rows))]
    write_text_atomic(out / "index.html", to_html(page, "SARD report"))
    index = out / "index.md"
    write_text_atomic(index, to_markdown(page))
    return index


def _task_section(runs: Sequence[Run], task: str, methods: Sequence[str], out: Path, render: bool,
                  gl_message: str | None, gif_steps: int, stills: dict[str, Path]) -> list[Block]:
    """The report's section of one task: its plots, its best robots (rendered where GL works; the task's best
    still goes into ``stills`` for the overview)."""
    curves = plot_curves(runs, task, out / f"curves-{task}")
    sym = plot_symmetry(runs, task, out / f"lattice-{task}", out / f"symmetry-{task}")
    png, svg = (lambda p: Link("PNG", _rel(p, out))), (lambda p: Link("SVG", _rel(p, out)))
    blocks: list[Block] = [
        Heading(2, task), Paragraph((Image("learning curves", _rel(curves[0], out)),)),
        Paragraph(("Learning curves: ", png(curves[0]), ", ", svg(curves[1]))),
        Paragraph((Image("symmetry on the lattice", _rel(sym[0], out)),)),
        Paragraph((Image("symmetry over iterations", _rel(sym[2], out)),)),
        Paragraph(("Symmetry trajectory: lattice ", png(sym[0]), " / ", svg(sym[1]), ", over iterations ",
                   png(sym[2]), " / ", svg(sym[3]))),
        Heading(3, "Best robots")]
    rows, renders = [], []
    top: tuple[float, Path] | None = None  # the task's best robot over the methods, for the overview
    for method in methods:
        group = [r for r in runs if r.task == task and r.method == method and r.best is not None]
        if not group:
            continue
        best = max(group, key=lambda r: r.best["return"])
        stem = out / f"best-{task}-{slug(method)}"
        shutil.copyfile(best.path / "best_design.xml", stem.with_suffix(".xml"))
        still, gif = _rel(stem.with_suffix(".png"), out), _rel(stem.with_suffix(".gif"), out)
        files: list[Any] = [Link("MJCF", _rel(stem.with_suffix(".xml"), out))]
        if render and gl_message is None:
            render_best(best, stem.with_suffix(".png"), stem.with_suffix(".gif") if gif_steps else None, gif_steps)
            files += [" ", Link("PNG", still)] + ([" ", Link("GIF", gif)] if gif_steps else [])
            renders.append(Paragraph((Image(method, still),) + ((" ", Image(f"{method} rollout", gif)) if gif_steps
                                                                else ())))
            if top is None or best.best["return"] > top[0]:
                top = (best.best["return"], stem.with_suffix(".png"))
        rows.append((method, f"{best.best['return']:.2f}", Code(str(best.best["point"])), str(best.best["iteration"]),
                     Code(_rel(best.path, out)), tuple(files)))
    blocks.append(Table(("Method", "Return", "Point", "Iteration", "Run", "Files"), tuple(rows)))
    if not render:
        blocks.append(Paragraph(("Rendering was switched off for this report.",)))
    elif gl_message is not None:
        blocks.append(Paragraph((Bold("Rendering unavailable:"), f" {gl_message}")))
    blocks += renders
    if top is not None:
        stills[task] = top[1]
    return blocks


def main(argv: Sequence[str] | None = None) -> int:
    """The command line (module docstring); returns the exit status (2 on bad input)."""
    p = argparse.ArgumentParser(prog="python -m sard.report", description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", type=Path, help="run directories or folders holding them")
    p.add_argument("--out", type=Path, required=True, help="the report folder")
    p.add_argument("--no-render", action="store_true", help="skip the robot renders")
    p.add_argument("--until", type=int, help="read every run as it stood at this many steps (an earlier stage)")
    args = p.parse_args(argv)
    try:
        index = write_report(args.runs, args.out, render=not args.no_render, until=args.until)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"report: {os.fspath(index.with_suffix('.html'))} and {os.fspath(index)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
