"""Tests of the NGE-like adapter: symmetric mutations, the loop, executors, checkpoints, SARD vs NGE."""

from __future__ import annotations

import json
import multiprocessing
import threading
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

import symdesign as sd
from symdesign.adapters.nge import (
    MUTATIONS,
    Evolution,
    EvolutionConfig,
    MutationConfig,
    SerialExecutor,
    TargetFitness,
    cull_and_refill,
    feasible_mutations,
    inherit,
    mutate,
    mutate_population,
    plot_history,
    random_population,
    read_history,
    tournament,
)
from symdesign.search import SymmetrySearch
from symdesign.testing.strategies import designs, groups, points

G4 = sd.Dihedral(4)
FIT = TargetFitness.radial(G4, depth=2)
ONE_HOT = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (0.2, 0.2, 0.6)]


def assert_within_bounds(D: sd.DesignGraph, config: MutationConfig) -> None:
    parents = D.parent_indices()
    assert D.depths().max() <= config.max_depth
    assert np.bincount(parents[parents >= 0], minlength=1).max() <= config.max_children
    if D.scalar_dim:
        assert D.scalars.min() >= config.scalar_bounds[0] and D.scalars.max() <= config.scalar_bounds[1]
    assert np.linalg.norm(D.vectors, axis=1).max() <= config.max_vector_norm * (1 + 1e-12)


def assert_symmetric_under(D: sd.DesignGraph, point: sd.Point) -> None:
    _, upper, _ = sd.point_endpoints(point)
    sd.orbits(D, upper)  # the skeleton is closed under the upper group (raises otherwise)
    assert sd.is_symmetric(D, point, atol=1e-9), f"child not symmetric under {point.name}"


# ----------------------------------------------------------------------------------------------- mutations
@st.composite
def point_and_parents(draw: st.DrawFn) -> tuple[sd.Point, list[sd.DesignGraph], MutationConfig]:
    G = draw(groups(1, 6))
    point = draw(points(G, max_K=3))
    vector_dim = draw(st.sampled_from([2, 3]))
    parents = draw(st.lists(designs(n=G.n, max_depth=3, max_children=2, scalar_dim=2, vector_dim=vector_dim),
                            min_size=1, max_size=3))
    assume(all(len(sd.symmetrize(D, point)) for D in parents))  # closing a skeleton may empty it
    config = MutationConfig(probabilities=draw(st.sampled_from(ONE_HOT)), max_depth=3, max_children=2,
                            scalar_bounds=(-0.5, 0.5), max_vector_norm=0.8, sigma=draw(st.sampled_from([0.0, 0.3])),
                            scalar_mode=draw(st.sampled_from(["representative", "mean"])))
    return point, parents, config


@given(point_and_parents(), st.integers(0, 2**32 - 1))
def test_every_child_is_symmetric_and_within_bounds(case, seed):
    point, parents, config = case
    before = [D.to_dict() for D in parents]
    out = mutate_population(parents, point, np.random.default_rng(seed), config)
    assert [D.to_dict() for D in parents] == before  # parents untouched
    for child, record in out:
        assert_symmetric_under(child, point)
        assert_within_bounds(child, config)
        assert record.kind in MUTATIONS and len(record.parent_index) == len(child)


@given(designs(n=4, max_depth=3, max_children=2, scalar_dim=1, vector_dim=3), st.integers(0, 2**32 - 1),
       st.sampled_from(ONE_HOT[:2]))
def test_skeleton_mutations_map_nodes_to_their_parent_nodes(parent, seed, mix):
    assume(len(parent))
    config = MutationConfig(probabilities=mix, max_vector_norm=100.0, scalar_bounds=(-100.0, 100.0), sigma=0.0)
    child, record = mutate(parent, G4.trivial, np.random.default_rng(seed), config)  # trivial group: maps = id
    kept = record.parent_index >= 0
    np.testing.assert_array_equal(child.vectors[kept], parent.vectors[record.parent_index[kept]])
    if record.kind == "add_limb":
        assert (~kept).sum() == 1 and child.nodes[int(np.flatnonzero(~kept)[0])][:-1] == record.orbit[0]
    if record.kind == "delete_limb":
        assert kept.all() and len(child) == len(parent) - 1 and record.orbit[0] not in child.nodes[len(child):]
    tags = np.arange(len(parent), dtype=np.float64)[:, None]
    inherited = inherit(tags, record, child)
    np.testing.assert_array_equal(inherited[kept, 0], record.parent_index[kept])


def test_nodes_copied_by_the_closure_inherit_from_their_source():
    parent = sd.DesignGraph(4, 1, 3)
    parent.add_child((0,))
    child, record = mutate(parent, G4.subgroup("H_1"), np.random.default_rng(0), MutationConfig((0.0, 0.0, 1.0)))
    assert child.nodes[4:] == ((0, 0), (1, 0), (2, 0), (3, 0))
    assert record.parent_index.tolist() == [0, 1, 2, 3, 4, 4, 4, 4]
    np.testing.assert_array_equal(inherit(np.arange(5.0), record, child), [0, 1, 2, 3, 4, 4, 4, 4])


def test_orbit_wise_add_on_a_midpoint_uses_the_upper_group():
    m = sd.Midpoint(G4.trivial, G4.subgroup("K_0"), Fraction(1, 3))
    child, record = mutate(sd.DesignGraph(4), m, np.random.default_rng(3), MutationConfig((1.0, 0.0, 0.0)))
    assert len(record.orbit) in (1, 2) and len(child) == 4 + len(record.orbit)
    assert_symmetric_under(child, m)


def chi_square(counts: np.ndarray, probabilities: tuple[float, ...]) -> float:
    expected = counts.sum() * np.asarray(probabilities)
    return float(((counts - expected) ** 2 / expected).sum())


CHI2_DF2_P001 = 13.816  # the 0.999 quantile of chi-square with 2 degrees of freedom


@pytest.mark.parametrize("mix", [(0.2, 0.2, 0.6), (0.5, 0.3, 0.2)])
def test_mutation_frequencies_match_the_mix(mix):
    parent = sd.DesignGraph(4, 1, 3)
    parent.add_child((0,))  # every kind is feasible at the trivial group: add anywhere, delete (0, 0), perturb
    assert feasible_mutations(parent, G4.trivial).all()
    out = mutate_population([parent] * 4000, G4.trivial, np.random.default_rng(0), MutationConfig(mix))
    counts = np.array([sum(r.kind == k for _, r in out) for k in MUTATIONS])
    assert chi_square(counts, mix) < CHI2_DF2_P001
    assert chi_square(counts, (1 / 3, 1 / 3, 1 / 3)) > CHI2_DF2_P001  # the test has power against a wrong mix


def test_a_design_emptied_by_its_closure_is_an_error():
    D = sd.DesignGraph(3)
    D.remove((0,))
    D.remove((1,))  # slot 2 alone; under K_0 its orbit {1, 2} takes the empty slot 1's subtree
    with pytest.raises(ValueError, match=r"designs\[0\] has no nodes once its skeleton is closed under K_0"):
        mutate(D, sd.Dihedral(3).subgroup("K_0"), np.random.default_rng(0))


def test_infeasible_kinds_are_renormalised_away():
    config = MutationConfig(max_depth=1)  # no limb can be added, no leaf below a root slot to delete
    out = mutate_population([sd.DesignGraph(4)] * 50, G4.whole, np.random.default_rng(0), config)
    assert {r.kind for _, r in out} == {"perturb"}


def test_bounds_hold_over_a_long_run():
    config = MutationConfig(max_depth=2, max_children=1, scalar_bounds=(0.0, 0.3), max_vector_norm=0.5, sigma=0.5)
    population = random_population(G4, 8, seed=1, config=config)
    search = SymmetrySearch(sd.SymmetrySpace(G4, K=3), epsilon=0.3, seed=1)
    evo = Evolution(FIT, population, EvolutionConfig(generations=15), config, search=search)
    for _ in range(16):
        evo.step()
        for D in evo.population:
            assert_within_bounds(D, config)


# ---------------------------------------------------------------------------------------------------- loop
def test_every_child_of_every_generation_is_symmetric_under_the_point_in_force():
    search = SymmetrySearch(sd.SymmetrySpace(G4, K=3), epsilon=0.5, seed=2)
    evo = Evolution(FIT, random_population(G4, 10, seed=2), EvolutionConfig(generations=12, seed=2), search=search)
    evo.step()
    points = set()
    for _ in range(12):
        point = evo.point
        record = evo.step()
        assert record["point"] == point.name
        points.add(point)
        population = evo.population
        for i in record["children"]:
            assert_symmetric_under(population[i], point)
    assert len(points) > 2


@st.composite
def fixed_point_loops(draw: st.DrawFn) -> tuple[sd.Point, list[sd.DesignGraph]]:
    G = draw(groups(1, 5))
    point = draw(points(G, max_K=3))
    population = draw(st.lists(designs(n=G.n, max_depth=3, max_children=2, scalar_dim=1, vector_dim=3),
                               min_size=2, max_size=4))
    assume(all(len(sd.symmetrize(D, point)) for D in population))
    return point, population


@given(fixed_point_loops(), st.integers(0, 2**16), st.sampled_from(["cull", "tournament"]))
def test_loop_children_are_symmetric_for_any_point_and_parents(case, seed, selection):
    point, population = case
    evo = Evolution(lambda D, p: -float(len(D)), population, EvolutionConfig(seed=seed, selection=selection),
                    point=point)
    evo.step()
    for _ in range(2):
        record = evo.step()
        for i in record["children"]:
            assert_symmetric_under(evo.population[i], point)
            assert_within_bounds(evo.population[i], evo.mutation)


@pytest.mark.parametrize("selection", ["cull", "tournament"])
def test_selection_keeps_the_best(selection):
    config = EvolutionConfig(generations=8, selection=selection, elite=2)
    records = Evolution(FIT, random_population(G4, 8, seed=0), config).run()
    best = [r["best"] for r in records]
    assert best == sorted(best) and records[-1]["evaluations"] == 8 + 8 * (4 if selection == "cull" else 6)


def test_selection_functions():
    rng = np.random.default_rng(0)
    kept, parents = cull_and_refill([3.0, 1.0, 2.0, 0.0, -np.inf, 5.0], rng, cull_fraction=0.5)
    assert kept.tolist() == [5, 0, 2] and set(parents) <= {5, 0, 2} and len(parents) == 3
    elites, parents = tournament([3.0, 1.0, 2.0, 0.0], rng, size=2, elite=1)
    assert elites.tolist() == [0] and len(parents) == 3
    elites, parents = tournament([3.0, 1.0, 2.0, 0.0], rng, size=50, elite=0)
    assert parents.tolist() == [0, 0, 0, 0]


def test_sard_nge_beats_plain_nge_on_a_symmetric_optimum():
    """The analytic fitness rewards a symmetric optimum (the radial target is Dih_4-symmetric): searching the
    symmetry space (SARD + NGE) reaches a better best fitness than plain NGE at the same number of evaluations."""
    sard, plain = [], []
    for seed in range(5):
        population = random_population(G4, 16, seed=seed)
        config = EvolutionConfig(generations=20, seed=seed)
        search = SymmetrySearch(sd.SymmetrySpace(G4, K=1), epsilon=0.1, seed=seed)
        a = Evolution(FIT, population, config, search=search).run()[-1]
        b = Evolution(FIT, population, config).run()[-1]
        assert a["evaluations"] == b["evaluations"] == 16 + 20 * 8
        sard.append(a["best"])
        plain.append(b["best"])
    assert np.mean(sard) > np.mean(plain) + 1.0, (sard, plain)


# ----------------------------------------------------------------------------------------------- executors
def sard_run(executor: object, generations: int = 3) -> list[dict]:
    search = SymmetrySearch(sd.SymmetrySpace(G4, K=3), epsilon=0.5, seed=7)
    evo = Evolution(FIT, random_population(G4, 8, seed=7), EvolutionConfig(generations=generations, seed=7),
                    search=search, executor=executor)
    return evo.run()


def test_serial_dask_and_process_pool_runs_give_the_same_history():
    distributed = pytest.importorskip("distributed")  # dask[distributed]: a real LocalCluster, not a stand-in
    Client, LocalCluster = distributed.Client, distributed.LocalCluster
    serial = sard_run(None)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            assert sard_run(client) == serial
            assert sard_run(client.get_executor()) == serial
    # spawn: forking a process that runs threads (torch's, Dask's) is unsafe and warns on Python >= 3.12
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        assert sard_run(pool) == serial
    assert sard_run(SerialExecutor()) == serial


class FailSometimes:
    """Raises for designs whose first node's first scalar exceeds 0.5 (about a quarter of a random population)."""

    def __call__(self, design: sd.DesignGraph, inherited: object) -> float:
        if design.scalars[0, 0] > 0.5:
            raise RuntimeError("simulation diverged")
        return FIT(design)


class HangOnce:
    """Hangs on its first call until released (a stuck simulation), the fitness otherwise."""

    def __init__(self) -> None:
        self.release = threading.Event()
        self.lock = threading.Lock()
        self.calls = 0

    def __call__(self, design: sd.DesignGraph, inherited: object) -> float:
        with self.lock:
            self.calls += 1
            first = self.calls == 1
        if first:
            self.release.wait(10.0)
        return FIT(design)


def test_a_failing_evaluation_is_recorded_and_the_run_goes_on():
    evo = Evolution(FailSometimes(), random_population(G4, 8, seed=0), EvolutionConfig(generations=10))
    records = evo.run()
    errors = [e for r in records for e in r["errors"]]
    assert errors and all(e["error"] == "RuntimeError: simulation diverged" for e in errors)
    assert len(records) == 11
    for r in records:
        for e in r["errors"]:
            assert r["fitness"][e["index"]] is None


def test_a_hanging_evaluation_times_out_and_the_run_goes_on():
    evaluate = HangOnce()
    with ThreadPoolExecutor(max_workers=4) as pool:
        evo = Evolution(evaluate, random_population(G4, 6, seed=0), EvolutionConfig(generations=2, timeout=0.3),
                        executor=pool)
        records = evo.run()
        evaluate.release.set()
    assert records[0]["errors"] == [{"index": 0, "error": "TimeoutError: no result within timeout = 0.3 s"}]
    assert records[0]["fitness"][0] is None and len(records) == 3 and not records[2]["errors"]


# --------------------------------------------------------------------------------------------- checkpoints
class WithController:
    """A fitness with per-node controller parameters: each child inherits and improves its parent's."""

    def __call__(self, design: sd.DesignGraph, inherited: np.ndarray | None) -> tuple[float, np.ndarray]:
        params = np.zeros((len(design), 2)) if inherited is None else inherited + 0.1
        return FIT(design) + float(np.tanh(params.mean())), params


def make_loop(tmp: Path, sard: bool) -> Evolution:
    search = SymmetrySearch(sd.SymmetrySpace(G4, K=3), epsilon=0.3, seed=4) if sard else None
    point = None if sard else G4.subgroup("K_0")
    return Evolution(WithController(), random_population(G4, 8, seed=4, point=G4.subgroup("K_0")),
                     EvolutionConfig(generations=6, seed=4, selection="tournament"), search=search, point=point,
                     checkpoint=tmp / "ck.json", history=tmp / "history.jsonl")


@pytest.mark.parametrize("sard", [True, False])
def test_kill_and_resume_equals_the_uninterrupted_run(tmp_path, sard):
    for name in "ab":
        (tmp_path / name).mkdir()
    full = make_loop(tmp_path / "a", sard)
    full.run()
    part = make_loop(tmp_path / "b", sard)
    part.run(until=2)
    with open(tmp_path / "b" / "history.jsonl", "a") as fh:  # a line the killed run wrote after its checkpoint
        fh.write(json.dumps({"generation": 99}) + "\n")
    del part
    resumed = Evolution.resume(tmp_path / "b" / "ck.json", WithController(), history=tmp_path / "b" / "history.jsonl")
    assert resumed.generation == 2
    resumed.run()
    assert resumed.history == full.history
    assert [D.to_dict() for D in resumed.population] == [D.to_dict() for D in full.population]
    assert resumed.fitness == full.fitness
    assert all(np.array_equal(p, q) for p, q in zip(resumed.params, full.params))
    assert read_history(tmp_path / "b" / "history.jsonl") == full.history
    assert read_history(tmp_path / "a" / "history.jsonl") == full.history
    assert json.loads((tmp_path / "b" / "ck.json").read_text()) == json.loads(json.dumps(full.state_dict()))
    assert sorted(p.name for p in (tmp_path / "b").iterdir()) == ["ck.json", "history.jsonl"]  # no temp files left


def test_a_checkpoint_is_refused_unless_its_format_and_bit_generator_are_known(tmp_path):
    path = tmp_path / "ck.json"
    m = sd.Midpoint(G4.trivial, G4.subgroup("K_0"), Fraction(1, 3))
    Evolution(FIT, random_population(G4, 4, point=m), point=m, checkpoint=path).step()
    state = json.loads(path.read_text())
    assert state["format"].endswith("/2") and sd.point_from_dict(state["point"]) == m
    assert Evolution.resume(path, FIT).point == m
    state["rng"]["bit_generator"] = "seed"  # not a numpy bit generator: never looked up by name
    path.write_text(json.dumps(state))
    with pytest.raises(ValueError, match=r"state\['rng'\] names the bit generator 'seed'; expected one of"):
        Evolution.resume(path, FIT)
    with pytest.raises(ValueError, match="names the bit generator 'seed'"):
        Evolution(FIT, random_population(G4, 4, point=m), point=m).load_state_dict(state)
    path.write_text(json.dumps({**state, "format": "symdesign.adapters.nge.Evolution/1"}))
    with pytest.raises(ValueError, match="is not an Evolution checkpoint"):
        Evolution.resume(path, FIT)


def test_children_inherit_controllers_node_by_node():
    evo = Evolution(WithController(), random_population(G4, 6, seed=0), EvolutionConfig(generations=3))
    evo.run()
    for D, p in zip(evo.population, evo.params):
        assert p.shape == (len(D), 2)
    assert max(float(p.max()) for p in evo.params) > 0.0  # inherited and improved at least once


def test_plot_history(tmp_path):
    pytest.importorskip("matplotlib")
    search = SymmetrySearch(sd.SymmetrySpace(G4, K=3), epsilon=0.3, seed=0)
    evo = Evolution(FIT, random_population(G4, 6), EvolutionConfig(generations=5), search=search,
                    history=tmp_path / "h.jsonl")
    evo.run()
    for source in (evo.history, tmp_path / "h.jsonl"):
        out = plot_history(source, tmp_path / "h.png", title="test")
        assert out.stat().st_size > 1000


# ------------------------------------------------------------------------------------------------ bad input
def test_bad_input_gives_clear_errors():
    with pytest.raises(ValueError, match="population must hold at least one design"):
        Evolution(FIT, [])
    with pytest.raises(ValueError, match="probabilities must sum to one"):
        MutationConfig(probabilities=(0.3, 0.3, 0.3))
    with pytest.raises(ValueError, match="probabilities must be non-negative"):
        MutationConfig(probabilities=(1.2, -0.2, 0.0))
    RAISE = EvolutionConfig(on_invalid="raise")  # the default, "fail", records these as failed evaluations
    with pytest.raises(ValueError, match="evaluate returned a non-finite fitness nan"):
        Evolution(lambda D, p: float("nan"), random_population(G4, 2), RAISE).step()
    with pytest.raises(ValueError, match="leading axis must be the nodes"):
        Evolution(lambda D, p: (1.0, np.zeros(1)), random_population(G4, 2), RAISE).step()
    with pytest.raises(TypeError, match="evaluate must return a real fitness"):
        Evolution(lambda D, p: "good", random_population(G4, 2), RAISE).step()
    with pytest.raises(ValueError, match="Dih_4"):
        Evolution(FIT, random_population(sd.Dihedral(3), 2), point=G4.trivial)
    with pytest.raises(ValueError, match="max_depth"):
        Evolution(FIT, random_population(G4, 2, mutations=8), mutation=MutationConfig(max_depth=1))
    with pytest.raises(ValueError, match="at least 2 designs"):
        Evolution(FIT, random_population(G4, 1))
    with pytest.raises(ValueError, match="elite"):
        Evolution(FIT, random_population(G4, 2), EvolutionConfig(selection="tournament", elite=2))
    with pytest.raises(ValueError, match="selection"):
        EvolutionConfig(selection="roulette")
    with pytest.raises(ValueError, match="either search"):
        Evolution(FIT, random_population(G4, 2), search=SymmetrySearch(sd.SymmetrySpace(G4, 1)), point=G4.whole)
    with pytest.raises(TypeError, match="rng must be a numpy.random.Generator"):
        mutate(sd.DesignGraph(4), G4.whole, 0)
    with pytest.raises(TypeError, match="config must be EvolutionConfig or None"):
        Evolution(FIT, random_population(G4, 2), config={"generations": 3})
    with pytest.raises(TypeError, match="executor"):
        Evolution(FIT, random_population(G4, 2), executor=object())
    with pytest.raises(ValueError, match=r"sigma must lie in \[0.0, .*got -1.0"):
        MutationConfig(sigma=-1.0)
    with pytest.raises(TypeError, match="probabilities\\[1\\] must be a real number"):
        MutationConfig(probabilities=(0.5, "0.5", 0.0))
    with pytest.raises(TypeError, match="generations must be an int, got True"):
        EvolutionConfig(generations=True)
    with pytest.raises(ValueError, match=r"cull_fraction must lie in \(0.0, 1.0\), got 1.0"):
        EvolutionConfig(cull_fraction=1.0)
    with pytest.raises(ValueError, match="until must be an int >= 0"):
        Evolution(FIT, random_population(G4, 2)).run(until=-1)


def test_annotate_adds_fields_to_every_record(tmp_path):
    counter = [0]

    def fitness(design, inherited):
        counter[0] += 1
        return FIT(design, inherited)

    evo = Evolution(fitness, random_population(G4, 4, seed=0), EvolutionConfig(generations=2, seed=0),
                    checkpoint=tmp_path / "ck.json", annotate=lambda: {"calls": counter[0]})
    records = evo.run()
    assert [r["calls"] for r in records] == [r["evaluations"] for r in records]
    resumed = Evolution.resume(tmp_path / "ck.json", fitness, annotate=lambda: {"calls": -1})
    assert resumed.history[-1]["calls"] == records[-1]["calls"]
    with pytest.raises(TypeError, match="annotate must be callable"):
        Evolution(fitness, random_population(G4, 4, seed=0), annotate=3)
