"""The search issue's pilot (issue 27): the new default search (``sard``, the ``"duel"`` preset) against the
committed ``"trend"`` runs, Transform2Act and the fixed ``H_{2,0}`` on LocomotionFlat, CPU preset, 1,179,648
steps.

The pilot's runs are stage 3's D seeds 0-4, trained on commit ``2819db9``. Their small files are copied into
``benchmarks/paper/pilot27/runs`` (``--collect``, from the grid's ``runs/paper-stage3``, once all five are at the
budget). They are compared with the committed stage-2c runs in ``benchmarks/paper/comparison/runs``: the
``"trend"`` search's seeds 0-4, Transform2Act's 0-2 and the fixed ``H_{2,0}``'s 0-4. Those were trained in stages on
earlier code, which stage 3's reuse check found does not reproduce. So this is a pilot, not a test of the plan:
stage 3 (``stage3.py``) tests D against its own reruns of A and C.

Every run is read at the budget (:func:`sard.report_runs.at_budget`). The curve area spans what every run read has
logged (:func:`sard.report_tables.curve_areas`).

The report (``benchmarks/paper/pilot27/report.md``) has, per run, the final point, its skeleton group, the share of
the steps at each skeleton-group order, the curve area and the mean of the last 5 iterations. It then has one-sided
Welch tests of D against each other group, unadjusted (a pilot), with Hedges' g.

Run from the repository root::

    .venv/bin/python benchmarks/paper/pilot27.py --collect   # copy D's runs from runs/paper-stage3, then report
    .venv/bin/python benchmarks/paper/pilot27.py             # report from the committed copies
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from sard.report import load_runs
from sard.report_plan import last_mean
from sard.report_tables import curve_areas, point_skeleton, skeleton_budget
from sard.stats import format_p, hedges_g, one_sided_p, welch
from symdesign.io import write_text_atomic

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
BUDGET = 1_179_648
SEEDS = range(5)
GRID = ROOT / "runs" / "paper-stage3" / "LocomotionFlat" / "sard"
PILOT = HERE / "pilot27" / "runs" / "LocomotionFlat" / "sard"
COMMITTED = HERE / "comparison" / "runs" / "LocomotionFlat"
#: The groups compared, by label: (folder of seed<k> runs, seeds).
GROUPS = {
    "D: sard (duel), pilot": (PILOT, SEEDS),
    "C: sard (trend), stage 2c": (COMMITTED / "sard", range(5)),
    "A: transform2act, stage 2c": (COMMITTED / "transform2act", range(3)),
    "B: fixed H_{2,0}, stage 2c": (COMMITTED / "fixed-H_2_0", range(5)),
}


def collect() -> None:
    """Copy the small files of D seeds 0-4 from the grid's folders into the pilot's (each must be at the budget)."""
    from run import SMALL_FILES  # benchmarks/paper/run.py, beside this script

    for s in SEEDS:
        src, dest = GRID / f"seed{s}", PILOT / f"seed{s}"
        (run,) = load_runs([src])
        if run.metrics[-1]["total_steps"] < BUDGET:
            raise ValueError(f"{src} has {run.metrics[-1]['total_steps']:,} steps, short of the budget {BUDGET:,}")
        dest.mkdir(parents=True, exist_ok=True)
        for name in SMALL_FILES:
            if (src / name).exists():
                shutil.copyfile(src / name, dest / name)


def report() -> str:
    """The pilot's tables (module docstring), as markdown."""
    runs = []
    for label, (folder, seeds) in GROUPS.items():
        for s in seeds:
            (run,) = load_runs([folder / f"seed{s}"], until=BUDGET)
            runs.append(dataclasses.replace(run, method=label))
    areas = curve_areas(runs)
    lines = ["| group | seed | final point | skeleton group | steps by skeleton-group order | curve area | last 5 |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in runs:
        name = r.metrics[-1]["point"]
        skeleton = point_skeleton(r.config.space().point(name)).name
        shares = ", ".join(f"{order}: {share:.0%}" for order, share in skeleton_budget(r).items())
        lines.append(f"| {r.method} | {r.seed} | `{name}` | `{skeleton}` | {shares} | {areas[r.path]:.2f} | "
                     f"{last_mean(r):.2f} |")
    pilot = [r for r in runs if r.method == next(iter(GROUPS))]
    lines += ["", "| D minus | seeds | curve area: difference (95% CI) | one-sided p | Hedges' g | last 5: difference "
              "(95% CI) | one-sided p |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for label in list(GROUPS)[1:]:
        other = [r for r in runs if r.method == label]
        a = welch([areas[r.path] for r in pilot], [areas[r.path] for r in other])
        b = welch([last_mean(r) for r in pilot], [last_mean(r) for r in other])
        g = hedges_g([areas[r.path] for r in pilot], [areas[r.path] for r in other])
        lines.append(f"| {label} | {len(pilot)} vs {len(other)} | {a.diff:+.2f} ({a.low:+.2f} to {a.high:+.2f}) | "
                     f"{format_p(one_sided_p(a))} | {g:+.2f} | {b.diff:+.2f} ({b.low:+.2f} to {b.high:+.2f}) | "
                     f"{format_p(one_sided_p(b))} |")
    mean = {label: float(np.mean([areas[r.path] for r in runs if r.method == label])) for label in GROUPS}
    d, c, a, b = (mean[label] for label in GROUPS)
    se = np.std([areas[r.path] for r in pilot], ddof=1) / math.sqrt(len(pilot))
    kept = {"D": (d - a) / (b - a), "C": (c - a) / (b - a)}
    lines += ["", f"Mean curve areas: D {d:.2f} (SE {se:.2f}), C {c:.2f}, A {a:.2f}, B {b:.2f}. The share of the "
              f"fixed H_{{2,0}}'s gain over Transform2Act that a search keeps, (X - A) / (B - A): "
              f"D {kept['D']:.2f}, C {kept['C']:.2f}."]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Write the pilot's report (and with ``--collect`` copy D's runs first); returns the exit status."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--collect", action="store_true", help="copy D seeds 0-4 from runs/paper-stage3 first")
    args = p.parse_args(argv)
    try:
        if args.collect:
            collect()
        text = report()
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    write_text_atomic(HERE / "pilot27" / "report.md", "# Issue 27's pilot\n\nWritten by "
                      "`benchmarks/paper/pilot27.py` (its docstring says what is compared).\n\n" + text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
