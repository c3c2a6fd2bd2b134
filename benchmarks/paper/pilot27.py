"""The search issue's pilot (issue 27): the new default search (``sard``, the ``"duel"`` preset) against the
committed ``"trend"`` runs and Transform2Act on LocomotionFlat, CPU preset, 1,179,648 steps.

The pilot's runs are stage 3's D seeds 0-4 (``runs/paper-stage3/LocomotionFlat/sard/seed0..4``, trained on commit
``2819db9``). They are compared with the committed stage-2c runs (``benchmarks/paper/comparison/runs``: the
``"trend"`` search's seeds 0-4, Transform2Act's 0-2; trained in stages on earlier code, which stage 3's reuse check
found not to reproduce, so this is a pilot, not a test of the plan) and with the stage-3 runs of the other arms
finished so far (same code generation as D's, one-point batches on ``2da7c6a``). Every group is read at the budget
(:func:`sard.report_runs.at_budget`); the curve area spans what every run read has logged
(:func:`sard.report_tables.curve_areas`). Prints per run the final point, its skeleton group, the curve area and
the mean of the last 5 iterations, then one-sided Welch tests of D against each other group (unadjusted: a pilot).

Run from the repository root (it reads the grid's run folders, which are not committed)::

    .venv/bin/python benchmarks/paper/pilot27.py
"""

from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np

from sard.report import load_runs
from sard.report_tables import curve_areas, point_skeleton, skeleton_budget
from sard.stats import format_p, hedges_g, one_sided_p, welch

ROOT = Path(__file__).resolve().parents[2]
BUDGET = 1_179_648
STAGE3 = ROOT / "runs" / "paper-stage3" / "LocomotionFlat"
COMMITTED = ROOT / "benchmarks" / "paper" / "comparison" / "runs" / "LocomotionFlat"
#: label -> (folder, seeds)
GROUPS = {
    "D sard (duel), stage 3": (STAGE3 / "sard", range(5)),
    "C trend, committed 2c": (COMMITTED / "sard", range(5)),
    "A transform2act, committed 2c": (COMMITTED / "transform2act", range(3)),
    "A transform2act, stage 3": (STAGE3 / "transform2act", range(10)),
    "B fixed H_{2,0}, committed 2c": (COMMITTED / "fixed-H_2_0", range(5)),
    "B fixed H_{2,0}, stage 3": (STAGE3 / "fixed-H_2_0", range(10)),
    "C trend, stage 3": (STAGE3 / "sard-trend", range(5)),
    "F sard-up, stage 3": (STAGE3 / "sard-up", range(5)),
}


def last5(run) -> float:
    return float(np.mean([m["mean_return"] for m in run.metrics[-5:]]))


def main() -> int:
    runs, labels = [], {}
    for label, (folder, seeds) in GROUPS.items():
        for s in seeds:
            path = folder / f"seed{s}"
            if not (path / "metrics.jsonl").exists():
                continue
            (run,) = load_runs([path])
            if run.metrics[-1]["total_steps"] < BUDGET:
                continue  # not at the budget yet
            (run,) = load_runs([path], until=BUDGET)
            run = dataclasses.replace(run, method=label)
            runs.append(run)
            labels[run.path] = label
    pilot = [r for r in runs if r.method.startswith("D ")]
    if len(pilot) < 5:
        print(f"the pilot needs D seeds 0-4 at the budget; {len(pilot)} are", file=sys.stderr)
        return 1
    areas = curve_areas(runs)
    print("| group | seed | final point | skeleton group | curve area | last 5 | budget by skeleton order |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in runs:
        point = r.metrics[-1]["point"]
        skel = point_skeleton(r.config.space().point(point)).name
        budget = skeleton_budget(r)
        shares = ", ".join(f"{k}: {v:.0%}" for k, v in sorted(budget.items())) or "-"
        print(f"| {r.method} | {r.seed} | {point} | {skel} | {areas[r.path]:.2f} | {last5(r):.2f} | {shares} |")
    d_area = [areas[r.path] for r in pilot]
    d_last = [last5(r) for r in pilot]
    print("\n| D minus | n | curve area: diff (95% CI) | one-sided p | g | last 5: diff (95% CI) | one-sided p |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for label in GROUPS:
        other = [r for r in runs if r.method == label]
        if label.startswith("D ") or len(other) < 2:
            continue
        a = welch(d_area, [areas[r.path] for r in other])
        b = welch(d_last, [last5(r) for r in other])
        g = hedges_g(d_area, [areas[r.path] for r in other])
        print(f"| {label} | {len(other)} | {a.diff:+.2f} ({a.low:+.2f} to {a.high:+.2f}) | "
              f"{format_p(one_sided_p(a))} | {g:+.2f} | {b.diff:+.2f} ({b.low:+.2f} to {b.high:+.2f}) | "
              f"{format_p(one_sided_p(b))} |")
    print(f"\nD: curve area {np.mean(d_area):.2f} +- {np.std(d_area, ddof=1) / math.sqrt(len(d_area)):.2f} (SE), "
          f"last 5 {np.mean(d_last):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
