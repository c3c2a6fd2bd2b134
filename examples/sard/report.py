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

The report is built in four modules, one per job, whose public names this module re-exports:
:mod:`sard.report_runs` reads the run files (the only module that does: metrics, configuration, best design, its
MJCF, the checkpoint) and a run at a budget, :mod:`sard.report_tables` makes the tables and Welch's tests,
:mod:`sard.report_plots` draws the plots and :mod:`sard.report_replay` replays the best robots; this module assembles
the page and holds the command line.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from symdesign.io import write_text_atomic
from symdesign.validation import check_int

from .methods import NGE_METHODS, slug
from .page import Block, Bold, Code, Heading, Image, Link, Paragraph, Table, to_html, to_markdown
from .report_plots import plot_curves, plot_overview, plot_symmetry
from .report_replay import render_best
from .report_runs import Run, at_budget, copy_best_mjcf, final_return, load_runs, methods_and_tasks, relative_path
from .report_tables import (
    TableCell,
    budget_blocks,
    comparison_blocks,
    comparisons,
    curve_areas,
    search_summary,
    search_table,
    summary_table,
    table_blocks,
    table_markdown,
)

__all__ = ["Run", "TableCell", "at_budget", "budget_blocks", "comparison_blocks", "comparisons", "curve_areas",
           "final_return", "load_runs", "plot_curves", "plot_overview", "plot_symmetry", "render_best",
           "search_summary", "search_table", "summary_table", "table_blocks", "table_markdown", "write_report"]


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
    methods, tasks = methods_and_tasks(runs)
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
    page[1:1] = [Paragraph((Image("overview", relative_path(overview, out)),))]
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
                     f"{final_return(r):.2f}", best_ret, Code(relative_path(r.path, out))))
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
    png, svg = (lambda p: Link("PNG", relative_path(p, out))), (lambda p: Link("SVG", relative_path(p, out)))
    blocks: list[Block] = [
        Heading(2, task), Paragraph((Image("learning curves", relative_path(curves[0], out)),)),
        Paragraph(("Learning curves: ", png(curves[0]), ", ", svg(curves[1]))),
        Paragraph((Image("symmetry on the lattice", relative_path(sym[0], out)),)),
        Paragraph((Image("symmetry over iterations", relative_path(sym[2], out)),)),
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
        copy_best_mjcf(best, stem.with_suffix(".xml"))
        still, gif = relative_path(stem.with_suffix(".png"), out), relative_path(stem.with_suffix(".gif"), out)
        files: list[Any] = [Link("MJCF", relative_path(stem.with_suffix(".xml"), out))]
        if render and gl_message is None:
            render_best(best, stem.with_suffix(".png"), stem.with_suffix(".gif") if gif_steps else None, gif_steps)
            files += [" ", Link("PNG", still)] + ([" ", Link("GIF", gif)] if gif_steps else [])
            renders.append(Paragraph((Image(method, still),) + ((" ", Image(f"{method} rollout", gif)) if gif_steps
                                                                else ())))
            if top is None or best.best["return"] > top[0]:
                top = (best.best["return"], stem.with_suffix(".png"))
        rows.append((method, f"{best.best['return']:.2f}", Code(str(best.best["point"])), str(best.best["iteration"]),
                     Code(relative_path(best.path, out)), tuple(files)))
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
