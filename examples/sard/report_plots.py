"""The report's plots: learning curves with 95% intervals, the symmetry points visited on the subgroup lattice's
Hasse diagram and over iterations, and the one-picture overview (:mod:`sard.report` describes each file). Each figure
is written so that re-rendering it gives the same bytes (no date in the metadata, fixed SVG ids).
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from scipy import stats as scipy_stats

import symdesign as sd

from .config import TrainConfig
from .report_runs import Run, methods_and_tasks
from .report_tables import point_skeleton

__all__ = ["plot_curves", "plot_overview", "plot_plan", "plot_symmetry"]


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
    for method in methods_and_tasks(runs)[0]:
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
        for H in sd.Lattice.of(G).graph.nodes:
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
    for lo, hi in (edge for G in groups for edge in sd.Lattice.of(G).edges):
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
    methods = methods_and_tasks(runs)[0]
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
    methods, tasks = methods_and_tasks(runs)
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


def _order_colours(orders: Sequence[int]) -> dict[int, Any]:
    import matplotlib

    cmap = matplotlib.colormaps["plasma"]
    ranked = sorted(set(orders))
    return {o: cmap(k / max(len(ranked) - 1, 1)) for k, o in enumerate(ranked)}


def plot_plan(runs: Sequence[Run], task: str, stem: str | os.PathLike, points: int = 60) -> list[Path]:
    """The plan's figure for ``task`` to ``<stem>.png`` and ``<stem>.svg``: left, per arm the curve mean with its
    95% band (:func:`sard.report_plots.plot_curves`' curves); right, each searching run's learning curve, every
    iteration's segment coloured by the order of the skeleton group it trained at (a mixed batch at its first
    point, the one the search holds)."""
    from matplotlib.collections import LineCollection

    chosen = _task_runs(runs, task)
    fig, axes = _figure(ncols=2)
    _draw_curves(axes[0, 0], chosen, points)
    axes[0, 0].set_title(f"{task}: mean across seeds, 95% interval")
    ax = axes[0, 1]
    search = [r for r in chosen if r.config.symmetry == "search"]
    orders = {id(r): [point_skeleton(r.config.space().point(m["point"])).order for m in r.metrics] for r in search}
    colours = _order_colours([o for v in orders.values() for o in v] or [1])
    for r in search:
        x = np.array([m["total_steps"] for m in r.metrics], dtype=float)
        y = np.array([m["mean_return"] for m in r.metrics], dtype=float)
        segments = np.stack([np.c_[x[:-1], y[:-1]], np.c_[x[1:], y[1:]]], axis=1)
        ax.add_collection(LineCollection(segments, colors=[colours[o] for o in orders[id(r)][1:]], linewidths=1.0))
    for order, colour in colours.items():
        ax.plot([], [], color=colour, label=f"skeleton group order {order}")
    if search:
        ax.autoscale()
        ax.legend(fontsize=8)
    ax.set_title(f"{task}: each searching run, coloured by skeleton-group order")
    ax.set_xlabel("steps (control + design)")
    ax.set_ylabel("mean episode return")
    return _save(fig, Path(stem))
