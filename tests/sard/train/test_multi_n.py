"""One policy across n in {3, 4, 5}: ``TrainConfig.n = (3, 4, 5)`` and ``--n 3,4,5`` train one
policy over :class:`symdesign.MultiSymmetrySpace`, every batch's designs have the point's n root slots and its
symmetry, a resume repeats the uninterrupted run, and the report draws the joined lattices."""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import torch

import symdesign as sd
from sard import render
from sard import train as train_module
from sard.config import TrainConfig, config_differences, load_toml, save_toml
from sard.evaluation import Evaluator
from sard.methods import method_of
from sard.report import load_runs, write_report
from sard.sampler import point_input
from sard.train import _TIMING_KEYS, load_checkpoint, main, make_agent, make_search, train

NS = (3, 4, 5)
# Two environments (one per rollout worker) and episodes of at most 10 control and 6 design steps: a batch holds
# [66, 66 + 2 * 16) transitions, so two batches stay under 197 and three reach it: exactly three iterations.
TINY = dict(num_envs=2, batch_size=66, minibatch_size=33, max_episode_steps=10, epochs=1, gnn=(16,), jsmlp=(16,),
            workers=2)
THREE = 2 * (66 + 2 * 16) + 1
# epsilon = 1: the search picks uniformly among every point of the space with its own generator, whatever the
# returns, so seed 4 visits Dih_3:H_3, then Dih_5:K_1, then Dih_4:H_{2,1}->H_{1,0}@1/3: the three n in three batches.
VISITED = ("Dih_3:H_3", "Dih_5:K_1", "Dih_4:H_{2,1}->H_{1,0}@1/3")


def multi(**overrides: object) -> TrainConfig:
    return TrainConfig(**{**TINY, "n": NS, "candidates": "points", "epsilon": 1.0, "seed": 4, "timesteps": THREE,
                          **overrides})


def _strip(records: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in _TIMING_KEYS} for r in records]


def symmetric_by_hand(D: sd.DesignGraph, H: sd.Subgroup, atol: float = 1e-6) -> bool:
    """Every element g of H maps node (slot, path) to (sigma_g(slot), path), whose vector is M(g) times the node's
    and whose scalars are the node's (the definition, without symdesign.detect)."""
    index = {a: k for k, a in enumerate(D.nodes)}
    for g in H.elements:
        perm, M = g.permutation, g.matrix_nd(3)
        for a, k in index.items():
            j = index.get((perm[a[0]], *a[1:]))
            if j is None or not np.allclose(D.vectors[j], M @ D.vectors[k], atol=atol) or \
                    not np.allclose(D.scalars[j], D.scalars[k], atol=atol):
                return False
    return True


@pytest.fixture(scope="module")
def multi_run(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Path, list[dict], list]]:
    """The three-iteration run over n in {3, 4, 5}, with the point each batch was collected under and its designs."""
    out = tmp_path_factory.mktemp("multi") / "run"
    batches: list = []
    real = train_module.make_sampler

    def recording(cfg: TrainConfig, agent: object) -> object:
        sampler = real(cfg, agent)
        collect = sampler.collect

        def collect_and_record(point: sd.Point, seed: int) -> object:
            batch = collect(point, seed)
            batches.append((point, batch.built))
            return batch

        sampler.collect = collect_and_record
        return sampler

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(train_module, "make_sampler", recording)
        records = train(multi(), out, progress=False)
    yield out, records, batches


def test_one_policy_trains_across_three_n_with_symmetric_designs(multi_run) -> None:
    out, records, batches = multi_run
    space = multi().space()
    assert [r["iteration"] for r in records] == [1, 2, 3]
    assert tuple(r["point"] for r in records) == VISITED
    assert [r["next_point"] for r in records[:-1]] == [r["point"] for r in records[1:]]
    points = [space.point(r["point"]) for r in records]
    assert sorted(p.n for p in points) == sorted(NS)
    for r, point, (local, built) in zip(records, points, batches):
        assert local == point.local and r["designs_symmetric"] and r["first_ratio_error"] < 1e-5
        lower = sd.point_endpoints(point.local)[0]
        assert built and all(D.n == point.n for D in built)  # the initial design had point.n root slots
        assert all(symmetric_by_hand(D, lower) and sd.is_symmetric(D, lower, atol=1e-6) for D in built)
    assert any(len(D) > D.n for _, built in batches for D in built)  # limbs were grown, not only root slots
    # one network, its point input of one width for every n, saved and reloaded whole
    assert {len(point_input(p, space)[1]) for p in points} == {len(NS) + 2 * len(space.matrix_sets) + 1} == {44}
    make_agent(multi()).load_state_dict(load_checkpoint(out / "checkpoint.pt")["agent"])
    best = json.loads((out / "best_design.json").read_text())
    D, point = sd.DesignGraph.from_dict(best["design"]), space.point(best["point"])
    assert D.n == point.n and symmetric_by_hand(D, sd.point_endpoints(point.local)[0])


def test_a_resumed_multi_n_run_repeats_the_uninterrupted_one(multi_run, tmp_path: Path) -> None:
    full_dir, full, _ = multi_run
    cut = train(multi(timesteps=1), tmp_path / "cut", progress=False)
    assert _strip(cut) == _strip(full[:1])
    resumed = train(multi(), tmp_path / "cut", resume=True, progress=False)
    assert _strip(resumed) == _strip(full[1:])
    a, b = (load_checkpoint(d / "checkpoint.pt") for d in (full_dir, tmp_path / "cut"))
    assert a["search"] == b["search"] and a["search"]["space"]["group"]["family"] == "dihedral_union"
    assert sd.SymmetrySearch.from_state_dict(b["search"]).current == multi().space().point(full[-1]["next_point"])
    for k in a["agent"]:
        torch.testing.assert_close(a["agent"][k], b["agent"][k], rtol=0, atol=0)


def test_a_fixed_point_of_the_multi_space_stays_and_evaluations_take_multi_points(tmp_path: Path) -> None:
    cfg = multi(symmetry="fixed: Dih_4 : K_0", timesteps=1)
    assert cfg.symmetry == "fixed:Dih_4:K_0" and make_search(cfg).candidates() == (cfg.space().point("Dih_4:K_0"),)
    (record,) = train(cfg, tmp_path / "fixed", progress=False)
    assert record["point"] == record["next_point"] == "Dih_4:K_0" and record["designs_symmetric"]
    evaluator = Evaluator(multi(), make_agent(multi()), episodes=2)
    try:
        torch.manual_seed(0)
        assert evaluator.evaluate(multi().space().point("Dih_5:H_5->K_1@1/3"), seed=0).episodes == 2
    finally:
        evaluator.close()


def test_one_n_is_stored_as_before_and_several_round_trip(tmp_path: Path) -> None:
    assert TrainConfig(n=(4,)) == TrainConfig(n=[4]) == TrainConfig() and TrainConfig(n=(4,)).to_dict()["n"] == 4
    assert TrainConfig().ns == (4,)
    cfg = TrainConfig(n=[3, 4, 5])
    assert cfg.n == cfg.ns == NS and cfg.max_nodes == 15 and isinstance(cfg.space(), sd.MultiSymmetrySpace)
    save_toml(cfg, tmp_path / "c.toml")
    assert "n = [3, 4, 5]" in (tmp_path / "c.toml").read_text().splitlines()
    assert load_toml(tmp_path / "c.toml") == cfg == TrainConfig.from_dict(cfg.to_dict())
    assert config_differences(TrainConfig(), cfg) == ["n: saved 4, given (3, 4, 5)"]


@pytest.mark.parametrize(("fields", "error", "message"), [
    ({"n": (3, 3)}, ValueError, "TrainConfig.n must hold distinct values, got \\(3, 3\\)"),
    ({"n": ()}, ValueError, "TrainConfig.n must be an int or a non-empty tuple"),
    ({"n": (3, 0)}, ValueError, "TrainConfig.n\\[1\\] must be an int in \\[1, 64\\], got 0"),
    ({"n": (3, 65)}, ValueError, "TrainConfig.n\\[1\\] must be an int in \\[1, 64\\], got 65"),
    ({"n": (3, "4")}, TypeError, "TrainConfig.n\\[1\\] must be an int, got '4'"),
    ({"n": (3, 4.0)}, TypeError, "TrainConfig.n\\[1\\] must be an int, got 4.0"),
    ({"n": "3,4"}, TypeError, "TrainConfig.n must be an int, got '3,4'"),
    ({"n": NS, "symmetry": "none"}, ValueError, "symmetry = 'none' is the trivial group of one n"),
    ({"n": NS, "symmetry": "none", "design": "ant"}, ValueError, "symmetry = 'none' is the trivial group of one n"),
    ({"n": NS, "symmetry": "fixed:K_0"}, ValueError, "unknown symmetry point 'K_0' in Dih_\\{3,4,5\\}.*'Dih_4:K_0'"),
    ({"n": NS, "symmetry": "fixed:Dih_6:K_0"}, ValueError, "names Dih_6, which is not in this space's ns"),
    ({"n": (3, 64), "max_depth": 5, "max_children": 2}, ValueError, "n = \\(3, 64\\).*allows 1984 nodes"),
])
def test_bad_n_are_refused_naming_the_field(fields: dict, error: type, message: str) -> None:
    with pytest.raises(error, match=message):
        TrainConfig(**fields)
    with pytest.raises(error, match=message):
        TrainConfig.from_dict({k: list(v) if isinstance(v, tuple) else v for k, v in fields.items()})


def test_the_cli_trains_and_resumes_with_several_n(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    conf, out = tmp_path / "tiny.toml", tmp_path / "run"
    save_toml(TrainConfig(**{**TINY, "timesteps": 1}), conf)
    assert main(["--config", str(conf), "--n", "3,4,5", "--out", str(out), "--no-progress"]) == 0
    assert load_toml(out / "config.toml").n == NS
    after_one = json.loads((out / "metrics.jsonl").read_text())["total_steps"]
    assert main(["--n", "3, 4,5", "--out", str(out), "--resume", "--timesteps", str(after_one + 1), "--no-progress"]) \
        == 0
    points = [json.loads(line)["point"] for line in (out / "metrics.jsonl").read_text().splitlines()]
    assert len(points) == 2 and points[0] == "Dih_3:H_3" and "done:" in capsys.readouterr().out
    with pytest.raises(SystemExit) as exc:
        main(["--n", "3,x", "--out", str(tmp_path / "bad"), "--no-progress"])
    assert exc.value.code == 2 and "--n must be an int or ints separated by commas such as 3,4,5, got '3,x'" in \
        capsys.readouterr().err
    assert main(["--n", "3,3", "--out", str(tmp_path / "bad"), "--no-progress"]) == 2
    assert "TrainConfig.n must hold distinct values" in capsys.readouterr().err
    assert main(["--n", "4", "--out", str(out), "--resume", "--no-progress"]) == 2
    assert "n: saved (3, 4, 5), given 4" in capsys.readouterr().err


def test_the_report_draws_the_joined_lattices(multi_run, tmp_path: Path) -> None:
    out, records, _ = multi_run
    index = write_report([out], tmp_path / "report", gif_steps=3)
    page = index.read_text()
    assert all(name in page for name in VISITED)
    svg = (tmp_path / "report" / "lattice-LocomotionFlat.svg").read_text()
    labels = re.findall(r"<!-- (.*?) -->", svg)
    assert {"Dih_3", "Dih_4", "Dih_5", "join (same matrices)"} <= set(labels)
    subgroups = [H.local.name for H in multi().space().group.subgroups()]
    assert sorted(label for label in labels if label in subgroups) == sorted(subgroups)  # each n's lattice, whole
    for name in ("lattice", "symmetry"):
        assert (tmp_path / "report" / f"{name}-LocomotionFlat.png").read_bytes()[:4] == b"\x89PNG"
    if render.gl_status()[0]:  # the best robot's rollout ran the multi-n controller
        assert list((tmp_path / "report").glob("best-LocomotionFlat-*.gif"))
    else:
        assert "Rendering unavailable" in page


def test_a_report_over_single_and_multi_n_runs_keeps_them_apart(multi_run, tmp_path: Path) -> None:
    """Both runs have one method name by their configs; a report over both names each by its groups, so that
    the tables never pool two spaces' seeds and each lattice panel holds only its own space's points."""
    out, _, _ = multi_run
    single = tmp_path / "single"
    train(multi(n=4, timesteps=1), single, progress=False)
    name = method_of(multi())
    runs = load_runs([out, single])
    assert sorted(r.method for r in runs) == [f"{name} (Dih_3, Dih_4, Dih_5)", f"{name} (Dih_4)"]
    page = write_report([out, single], tmp_path / "report", render=False).read_text()
    assert f"{name} (Dih_3, Dih_4, Dih_5)" in page and f"{name} (Dih_4)" in page
    assert load_runs([out])[0].method == name  # alone, a run keeps its plain name
