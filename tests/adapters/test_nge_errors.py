"""The NGE adapter's bad inputs and faults: strict atomic checkpoints (4), evaluations that cannot stall a
run (8, hung and dying workers tested for real, in subprocesses), validated settings (15), and a hypothesis suite
over ``Evolution.load_state_dict``."""

from __future__ import annotations

import copy
import os
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import symdesign as sd
from symdesign.adapters.nge import (
    Evolution,
    EvolutionConfig,
    MutationConfig,
    TargetFitness,
    cull_and_refill,
    mutate,
    random_population,
    tournament,
)

G = sd.Dihedral(2)
FIT = TargetFitness.radial(G)


def _evo(**kw) -> Evolution:
    return Evolution(FIT, random_population(G, 4), **kw)


# ------------------------------------------------------------------------------------------ 4. checkpoints
def _state() -> dict:
    evo = _evo()
    evo.run(until=2)
    return evo.state_dict()


@pytest.mark.parametrize("edit, field", [
    (lambda s: s["rng"].__setitem__("bit_generator", "seed"), "rng"),
    (lambda s: s.update(fitness=s["fitness"][:-1]), "fitness"),
    (lambda s: s.update(params=s["params"][:-1]), "params"),
    (lambda s: s.update(generation=7), "generation|history"),
    (lambda s: s.update(generation=True), "generation"),
    (lambda s: s.update(evaluations=-1), "evaluations"),
    (lambda s: s["fitness"].__setitem__(0, float("nan")), "fitness"),
    (lambda s: s["fitness"].__setitem__(0, "high"), "fitness"),
    (lambda s: s["population"][1].update(n=3), "population"),
    (lambda s: s["config"].update(cull_fraction=5), "cull_fraction"),
    (lambda s: s["config"].update(colour=1), "colour"),
    (lambda s: s["mutation"].update(sigma=-1), "sigma"),
    (lambda s: s.pop("history"), "history"),
    (lambda s: s.update(point={"kind": "subgroup", "group": {"family": "dihedral", "n": 3, "layout": "plus"},
                               "name": "H_3"}), "point"),
])
def test_evolution_load_state_dict_is_strict_and_atomic(edit, field):
    state = _state()
    edit(state)
    evo = _evo(config=EvolutionConfig(seed=3), mutation=MutationConfig(sigma=0.05))
    before = evo.state_dict()
    with pytest.raises((ValueError, TypeError), match=field):
        evo.load_state_dict(state)
    assert evo.state_dict() == before
    assert evo.config == EvolutionConfig(seed=3) and evo.mutation == MutationConfig(sigma=0.05)


def test_a_failed_search_load_leaves_the_loop_unchanged():
    S = sd.SymmetrySpace(G, K=1)
    a = Evolution(FIT, random_population(G, 4), search=sd.SymmetrySearch(S, seed=0))
    a.run(until=2)
    state = a.state_dict()
    state["population"][0]["n"] = "x"
    b = Evolution(FIT, random_population(G, 4), EvolutionConfig(seed=9), search=sd.SymmetrySearch(S, seed=5))
    before = b.state_dict()
    with pytest.raises((ValueError, TypeError), match="population"):
        b.load_state_dict(state)
    assert b.state_dict() == before


# ----------------------------------------------------------------------------- 8. evaluations: invalid fitness
class _Flaky:
    """NaN for every second call, a string once, else the target fitness."""

    def __init__(self) -> None:
        self.calls = 0

    def __call__(self, design, inherited):
        self.calls += 1
        if self.calls == 3:
            return "high"
        return float("nan") if self.calls % 2 == 0 else FIT(design, inherited)


def test_invalid_fitness_is_a_failed_evaluation_by_default(tmp_path):
    ck = tmp_path / "ck.json"
    evo = Evolution(_Flaky(), random_population(G, 4), EvolutionConfig(generations=3), checkpoint=ck)
    records = evo.run()
    errors = [e["error"] for r in records for e in r["errors"]]
    assert any("nan" in e.lower() for e in errors) and any("high" in e for e in errors)
    assert all(f is None or np.isfinite(f) for f in evo.fitness)
    resumed = Evolution.resume(ck, _Flaky())  # never a dead end on resume
    assert resumed.generation == 3
    resumed.config = EvolutionConfig(generations=5)
    assert len(resumed.run()) == 2


def test_invalid_fitness_raises_when_asked():
    with pytest.raises(ValueError, match="on_invalid"):
        EvolutionConfig(on_invalid="ignore")
    evo = Evolution(_Flaky(), random_population(G, 4), EvolutionConfig(on_invalid="raise"))
    with pytest.raises((ValueError, TypeError), match="fitness"):
        evo.run(until=1)


# ----------------------------------------------------------------------- 8. hung and dying workers, for real
_SCRIPT = """
import os, sys, time
import numpy as np
import symdesign as sd
from symdesign.adapters.nge import Evolution, EvolutionConfig, WorkerPool, random_population

def evaluate(design, inherited):
    x = float(design.vectors[0, 0])
    if MODE == "hang" and x > 0.2:
        time.sleep(60)
    if MODE == "die" and x > 0.2:
        os._exit(3)
    return -abs(x)

MODE = sys.argv[1]
if __name__ == "__main__":
    G = sd.Dihedral(2)
    pop = random_population(G, 6, seed=1)
    pool = WorkerPool(2)
    # "hang": a short timeout kills the hung evaluations; "die": a long one, so that on a loaded machine a healthy
    # evaluation (or a replacement worker's start) never times out and every error is a death
    timeout = 1.5 if MODE == "hang" else 30.0
    evo = Evolution(evaluate, pop, EvolutionConfig(generations=3, timeout=timeout), executor=pool)
    records = evo.run()
    errors = [e["error"] for r in records for e in r["errors"]]
    failed = sum(len(r["errors"]) for r in records)
    print("ERRORS", failed, "|".join(sorted(set(e.split(":")[0] for e in errors))))
    print("OK", sum(f is not None for f in evo.fitness), len(evo.fitness))
    print("REPLACED", pool.replaced)
"""


def _run_script(tmp_path, mode: str) -> tuple[str, float]:
    path = tmp_path / "evo_script.py"
    path.write_text(textwrap.dedent(_SCRIPT).replace('MODE = sys.argv[1]', f'MODE = {mode!r}'))
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, str(path), mode], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout, time.perf_counter() - start


def _field(out: str, key: str) -> list[str]:
    line = next(ln for ln in out.splitlines() if ln.startswith(key))
    return line.split()[1:]


def test_hung_workers_are_replaced_and_the_process_exits(tmp_path):
    out, seconds = _run_script(tmp_path, "hang")
    failed, kinds = _field(out, "ERRORS")
    assert int(failed) >= 1 and kinds == "TimeoutError"
    ok, total = map(int, _field(out, "OK"))
    assert ok >= 1
    assert int(_field(out, "REPLACED")[0]) == int(failed)
    assert seconds < 60  # the hung evaluations were killed, not waited for (each sleeps 60 s)


def test_dying_workers_fail_only_their_own_evaluation(tmp_path):
    out, _ = _run_script(tmp_path, "die")
    failed, kinds = _field(out, "ERRORS")
    assert kinds == "WorkerDied"
    assert int(_field(out, "REPLACED")[0]) == int(failed)
    ok, total = map(int, _field(out, "OK"))
    assert ok >= 1


def test_worker_pool_runs_calls_and_reports_errors():
    from symdesign.adapters.nge import WorkerPool

    with WorkerPool(2) as pool:
        futures = [pool.submit(pow, 2, k) for k in range(5)]
        assert [f.result(timeout=30) for f in futures] == [1, 2, 4, 8, 16]
        with pytest.raises(ZeroDivisionError):
            pool.submit(divmod, 1, 0).result(timeout=30)
    with pytest.raises(RuntimeError, match="shut down"):
        pool.submit(pow, 2, 2)
    with pytest.raises(ValueError, match="max_workers"):
        WorkerPool(0)


def test_a_cancelled_running_call_is_counted_replaced_when_cancel_returns():
    """``cancel()`` of a running call kills its worker and returns once the pool has failed the call and replaced
    the worker, so ``replaced`` already counts it (the manager thread did this after ``cancel`` returned, and a
    caller reading ``replaced`` at once could miss the last one: the hung-workers test saw 1 of 2)."""
    from concurrent.futures import wait

    from symdesign.adapters.nge import WorkerDied, WorkerPool

    with WorkerPool(1) as pool:
        for k in range(1, 4):
            future = pool.submit(time.sleep, 60)
            deadline = time.perf_counter() + 60
            while not future.running() and time.perf_counter() < deadline:
                time.sleep(0.01)
            assert future.running() and future.cancel()
            assert pool.replaced == k and future.done()
            with pytest.raises(WorkerDied):
                future.result(timeout=0)
        assert pool.submit(pow, 2, 3).result(timeout=60) == 8  # the replacement serves
        assert not wait([pool.submit(pow, 2, 4)], timeout=60).not_done


def test_a_broken_process_pool_is_a_clear_error_not_six_failures():
    from concurrent.futures import ProcessPoolExecutor

    class Broken(ProcessPoolExecutor):
        def submit(self, fn, /, *args, **kwargs):
            from concurrent.futures.process import BrokenProcessPool

            raise BrokenProcessPool("a child process terminated abruptly")

    with Broken(1) as pool:
        evo = Evolution(FIT, random_population(G, 4), executor=pool)
        with pytest.raises(RuntimeError, match="WorkerPool"):
            evo.run(until=1)


# ------------------------------------------------------------------------------------------ 15. settings
@pytest.mark.parametrize("make, field", [
    (lambda: MutationConfig(sigma=1e300), "sigma"),
    (lambda: MutationConfig(sigma=True), "sigma"),
    (lambda: MutationConfig(max_vector_norm=1e300), "max_vector_norm"),
    (lambda: MutationConfig(max_depth=10**9), "max_depth"),
    (lambda: cull_and_refill([1.0, 2.0, 3.0], np.random.default_rng(0), cull_fraction=5), "cull_fraction"),
    (lambda: cull_and_refill([1.0, 2.0, 3.0], np.random.default_rng(0), cull_fraction=True), "cull_fraction"),
    (lambda: tournament([1.0, 2.0, 3.0], np.random.default_rng(0), elite=True), "elite"),
    (lambda: tournament([1.0, 2.0, 3.0], np.random.default_rng(0), size=0), "size"),
    (lambda: TargetFitness.radial(G, depth=-5), "depth"),
    (lambda: TargetFitness.radial(G, depth=True), "depth"),
    (lambda: TargetFitness.radial(G, radius=float("nan")), "radius"),
    (lambda: TargetFitness(FIT.target, node_penalty=float("inf")), "node_penalty"),
    (lambda: EvolutionConfig(elite=True), "elite"),
    (lambda: EvolutionConfig(cull_fraction=5), "cull_fraction"),
])
def test_settings_out_of_range_are_refused(make, field):
    with pytest.raises((ValueError, TypeError), match=field):
        make()


def test_large_sigma_within_range_keeps_vectors_nonzero():
    D = FIT.target
    child, _ = mutate(D, G.trivial, np.random.default_rng(0),
                      MutationConfig(sigma=1e6, probabilities=(0.0, 0.0, 1.0), max_depth=3))
    assert np.linalg.norm(child.vectors, axis=1).max() > 0.5
    assert np.isfinite(child.vectors).all()


# ------------------------------------------------------------------------------------------ hypothesis suite
def _paths(obj, prefix=()):
    out = [prefix]
    if isinstance(obj, dict):
        for k, v in obj.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj[:3]):
            out += _paths(v, prefix + (i,))
    return out


def _get(obj, path):
    for key in path:
        obj = obj[key]
    return obj


_JUNK = st.recursive(
    st.none() | st.booleans() | st.integers(-3, 10**12) | st.floats(allow_nan=True) | st.text(max_size=4),
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=3), inner, max_size=3),
    max_leaves=6,
)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_hypothesis_evolution_load_state_dict_succeeds_or_names_the_field(data):
    base = _BASE
    state = copy.deepcopy(base)
    path = data.draw(st.sampled_from(_paths(state)))
    if path and data.draw(st.booleans()) and isinstance(_get(state, path[:-1]), dict):
        del _get(state, path[:-1])[path[-1]]
    elif path:
        _get(state, path[:-1])[path[-1]] = data.draw(_JUNK)
    evo = _EVO
    before = evo.state_dict()
    try:
        evo.load_state_dict(state)
    except (ValueError, TypeError) as err:
        keys = [str(k) for k in path if isinstance(k, str)]
        assert str(err) and (not keys or any(k in str(err) for k in keys) or "state" in str(err)), str(err)
        assert evo.state_dict() == before
    else:
        evo.load_state_dict(before)


_BASE = _state()
_EVO = _evo()
