#!/usr/bin/env bash
# Stage 3's two queues (docs/results.md, "Stage 3 log", 2026-12-25), each from a worktree of its pinned commit:
# lane U on 2da7c6a (A transform2act, B fixed:H_{2,0}, C sard-trend, E sard-paper), lane M on 2819db9 (D sard,
# F sard-up). Each trains one run at a time, the primary arms first; lane M then helps lane U from the end of its
# order, on lane U's code. Runs train into runs/paper-stage3/ of this checkout.
#
#   benchmarks/paper/stage3_lanes.sh DEADLINE [RUN_MINUTES]
#
# DEADLINE: a Unix time (e.g. $(date -d '+150 min' +%s)); no run starts that would not finish by then, since a run
# still training when the session ends is lost. RUN_MINUTES: what a run takes (default 40, two at a time). Logs:
# runs/lane-u.log and runs/lane-m.log. Missing worktrees are made (git worktree add, make install: minutes).
# Before the session ends: benchmarks/paper/stage3_queue.py ... --collect benchmarks/paper/stage3-progress/runs
# (see its docstring), then commit that folder.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
DEADLINE="${1:?usage: stage3_lanes.sh DEADLINE [RUN_MINUTES]}"
MINUTES="${2:-40}"
P="$ROOT/benchmarks/paper"
U="$ROOT/../stage3" M="$ROOT/../stage3-mixed"
for pair in "$U 2da7c6a" "$M 2819db9"; do
  set -- $pair
  if [ ! -d "$1" ]; then git -C "$ROOT" worktree add -f "$1" "$2"; fi
  make -C "$1" install > "$1.install.log" 2>&1
done
mkdir -p "$ROOT/runs"
q() {  # q WORKTREE ORDER... [options]: one queue call with the worktree's interpreter
  local tree="$1"; shift
  (cd "$tree" && nice -n 19 .venv/bin/python -B "$P/stage3_queue.py" "$@" \
     --committed "$P/stage3-progress/runs" --committed "$P/pilot27/runs" \
     --deadline "$DEADLINE" --run-minutes "$MINUTES")
}
lane_u() {
  q "$U" "$P/stage3-locomotion-unmixed.toml" --method transform2act --method 'fixed:H_{2,0}' --method sard-trend
  q "$U" "$P/stage3-locomotion-unmixed.toml"
  q "$U" "$P/stage3-pointnav-unmixed.toml"
}
lane_m() {
  q "$M" "$P/stage3-locomotion-mixed.toml" --method sard
  q "$M" "$P/stage3-locomotion-mixed.toml"
  q "$M" "$P/stage3-pointnav-mixed.toml"
  q "$U" "$P/stage3-locomotion-unmixed.toml" "$P/stage3-pointnav-unmixed.toml" --reverse
}
lane_u > "$ROOT/runs/lane-u.log" 2>&1 &
lane_m > "$ROOT/runs/lane-m.log" 2>&1 &
wait
