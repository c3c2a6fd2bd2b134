"""Stage 3's reuse check (docs/results.md, "Stage 3: the plan"): rerun the first iterations of committed runs on
today's code and compare them with the committed metrics.

A committed run is reused by stage 3 only if its first ``--iterations`` iterations, trained again from its own
``config.toml`` on the code that trains the new runs, give the same transitions, returns and search path: every
integer field equal, every return within a relative ``1e-5`` (float32 rounding across processes). It prints one
line per run and exits 1 if any run does not reproduce.

Run from the repository root::

    .venv/bin/python benchmarks/paper/reuse_check.py benchmarks/paper/comparison/runs/LocomotionFlat/sard/seed0 ...
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

from sard.config import load_toml
from sard.train import train

EXACT = ("iteration", "point", "next_point", "total_steps", "env_steps", "design_steps", "batch_transitions",
         "episodes")
CLOSE = ("mean_return", "max_return")


def check(run: Path, iterations: int, rtol: float = 1e-5) -> list[str]:
    """The differences between a committed run's first ``iterations`` metrics lines and a rerun's (empty: it
    reproduces)."""
    committed = [json.loads(line) for line in (run / "metrics.jsonl").read_text().splitlines() if line.strip()]
    committed = committed[:iterations]
    cfg = load_toml(run / "config.toml")
    cfg = type(cfg).from_dict({**cfg.to_dict(), "timesteps": committed[-1]["total_steps"]})
    with tempfile.TemporaryDirectory() as tmp:
        again = train(cfg, Path(tmp) / "run", progress=False)
    diffs = []
    if len(again) != len(committed):
        diffs.append(f"{len(again)} iterations, committed {len(committed)}")
    for a, b in zip(again, committed):
        for key in EXACT:
            if a.get(key) != b.get(key):
                diffs.append(f"iteration {b['iteration']} {key}: {a.get(key)!r} != {b.get(key)!r}")
        for key in CLOSE:
            x, y = a.get(key), b.get(key)
            if x is None or y is None or not math.isclose(x, y, rel_tol=rtol, abs_tol=1e-12):
                diffs.append(f"iteration {b['iteration']} {key}: {x!r} != {y!r}")
    return diffs


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("runs", type=Path, nargs="+", help="committed run directories")
    p.add_argument("--iterations", type=int, default=3)
    args = p.parse_args()
    failed = False
    for run in args.runs:
        diffs = check(run, args.iterations)
        failed |= bool(diffs)
        print(f"{run}: {'reproduces' if not diffs else 'DIFFERS: ' + '; '.join(diffs[:4])}", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
