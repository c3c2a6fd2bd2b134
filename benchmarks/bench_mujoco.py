"""Benchmark of the MuJoCo side (examples/sard): env steps per second against a bare ``mj_step`` loop measured in
the same run, reset time with a cached design, first-compile time of a new design.

Run from the repository root::

    .venv/bin/python benchmarks/bench_mujoco.py [--steps 2000] [--envs 32]

The design is a 4-slot, 12-limb walker (hip, thigh and shin per leg, D4-symmetric) on flat terrain, frame skip 4,
uniform random actions. Targets (issue 6): vectorised env >= 50% of the bare loop's env-steps/s; a reset with a
cached design < 2 ms; a first compile < 30 ms.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

import symdesign as sd
from sard import robots, tasks, vec_env


def walker(seed: int = 0) -> sd.DesignGraph:
    """The benchmark design; ``seed`` jitters the attributes (a different content, so a cache miss)."""
    rng = np.random.default_rng(seed)
    D = sd.DesignGraph(4, scalar_dim=3, vector_dim=3)
    for j in range(4):
        D.add_child(D.add_child((j,)))
    G = sd.Dihedral(4)
    legs = [np.array([0.8, 0.0, 0.0]), np.array([0.5, 0.0, -0.4]), np.array([0.1, 0.0, -0.9])]
    legs = [v + rng.uniform(-0.05, 0.05, 3) * (seed > 0) for v in legs]
    D.set_attributes(
        scalars=np.tile([-0.3, 0.0, -1.0], (12, 1)),
        vectors=np.array([M @ v for v in legs for M in G.matrices(3)[:4]]),
    )
    return D


def bare_loop(model: mujoco.MjModel, n_data: int, steps: int, frame_skip: int, seed: int) -> float:
    """Env-steps per second of ``mj_step(model, data, frame_skip)`` with random controls over ``n_data`` datas."""
    rng = np.random.default_rng(seed)
    datas = [mujoco.MjData(model) for _ in range(n_data)]
    ctrl = rng.uniform(-1, 1, (steps, n_data, model.nu))
    start = time.perf_counter()
    for t in range(steps):
        for b, d in enumerate(datas):
            d.ctrl[:] = ctrl[t, b]
            mujoco.mj_step(model, d, frame_skip)
    return steps * n_data / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="env steps per single-env measurement")
    parser.add_argument("--envs", type=int, default=32, help="sub-environments of the vectorised env")
    args = parser.parse_args()
    D = walker()
    cache = robots.ModelCache()
    env = tasks.LocomotionFlatEnv(D, cache=cache)
    model, skip = env.model, env.config.frame_skip
    rng = np.random.default_rng(0)

    bare1 = bare_loop(model, 1, args.steps, skip, 0)
    env.reset(seed=0)
    actions = rng.uniform(-1, 1, (args.steps, len(D))).astype(np.float32)
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    single = args.steps / (time.perf_counter() - start)

    vsteps = max(args.steps // args.envs, 20)
    bareB = bare_loop(model, args.envs, vsteps, skip, 1)
    venv = vec_env.SardVectorEnv("LocomotionFlat", [D] * args.envs, cache=cache)
    venv.reset(seed=0)
    vactions = rng.uniform(-1, 1, (vsteps, args.envs, len(D))).astype(np.float32)
    start = time.perf_counter()
    for a in vactions:
        venv.step(a)
    vec = vsteps * args.envs / (time.perf_counter() - start)

    other = walker(seed=1)
    cache.get(other, env.config.bounds, env.config.build, env.arena)
    reps = 200
    start = time.perf_counter()
    for _ in range(reps):
        env.reset()
    reset_same = (time.perf_counter() - start) / reps
    start = time.perf_counter()
    for i in range(reps):
        env.reset(options={"design": other if i % 2 == 0 else D})
    reset_swap = (time.perf_counter() - start) / reps

    compiles = []
    for seed in range(2, 12):
        new = walker(seed)
        start = time.perf_counter()
        cache.get(new, env.config.bounds, env.config.build, env.arena)
        compiles.append(time.perf_counter() - start)

    print(f"design: 4 slots, {len(D)} limbs, flat terrain, frame skip {skip}, random actions; numbers from one run")
    print(f"bare mj_step loop, 1 data:          {bare1:10.0f} env-steps/s")
    print(f"single env (obs + reward):          {single:10.0f} env-steps/s   ratio {single / bare1:5.2f}")
    print(f"bare mj_step loop, {args.envs} datas:        {bareB:10.0f} env-steps/s")
    print(f"vectorised env, {args.envs} envs:           {vec:10.0f} env-steps/s   ratio {vec / bareB:5.2f}"
          "  (target >= 0.50)")
    print(f"reset, cached design (same):        {reset_same * 1e3:10.3f} ms  (target < 2 ms)")
    print(f"reset, switching cached designs:    {reset_swap * 1e3:10.3f} ms  (target < 2 ms)")
    print(f"first compile of a new design:      {np.median(compiles) * 1e3:10.3f} ms median, "
          f"{max(compiles) * 1e3:.3f} ms max  (target < 30 ms)")


if __name__ == "__main__":
    main()
