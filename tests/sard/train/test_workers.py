"""Rollout workers (sard.workers): worker processes give the in-process workers' batch, runs are reproducible for a
seed and a worker count, a killed (SIGKILL) or stopped (SIGSTOP) worker process is replaced and its share resampled,
and the experiment grid runs on any Executor (a Dask LocalCluster here)."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

import symdesign as sd
from sard.config import TrainConfig
from sard.experiments import Grid, run_grid
from sard.sampler import (
    RolloutBatch,
    RolloutWorker,
    pack_tensors,
    points_message,
    split,
    unpack_tensors,
    worker_seeds,
)
from sard.train import _TIMING_KEYS, load_checkpoint, make_agent, train
from sard.workers import _IDLE, ProcessSampler

TINY = dict(num_envs=4, batch_size=240, minibatch_size=80, max_episode_steps=30, epochs=2, timesteps=480,
            gnn=(16,), jsmlp=(16,))


def assert_same_batch(a: RolloutBatch, b: RolloutBatch) -> None:
    assert len(a) == len(b) and a.env_steps == b.env_steps and a.design_steps == b.design_steps
    for name in ("nodes", "global_features", "mask", "edges", "stage", "point"):
        assert torch.equal(getattr(a.states, name), getattr(b.states, name)), name
    assert torch.equal(a.actions, b.actions) and torch.equal(a.log_prob, b.log_prob)
    for name in ("rewards", "next_index", "terminated", "bootstrap_index"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert [(e.ret, e.length, e.terminated) for e in a.episodes] == [(e.ret, e.length, e.terminated)
                                                                     for e in b.episodes]
    assert sorted(a.design_actions) == sorted(b.design_actions)
    assert all(torch.equal(a.design_actions[k], b.design_actions[k]) for k in a.design_actions)


def strip(records: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in _TIMING_KEYS} for r in records]


def test_shares_and_seeds() -> None:
    assert split(240, 2) == [120, 120] and sum(split(8193, 3)) == 8193
    assert worker_seeds(0, 2) != worker_seeds(1, 2) and worker_seeds(0, 2)[0] != worker_seeds(0, 3)[0]
    with pytest.raises(ValueError, match="workers"):
        TrainConfig(num_envs=2, batch_size=60, minibatch_size=60, workers=3)
    with pytest.raises(ValueError, match="backend"):
        TrainConfig(backend="spark")


def test_pack_tensors() -> None:
    tensors = {9: torch.tensor([1, 2, 3]), 2: torch.randn(2, 6), 5: torch.tensor([4]), 0: torch.randn(1, 6),
               7: torch.zeros(0, dtype=torch.int64), 3: torch.randn(3, 6, dtype=torch.float64)}
    keys, index, cats = pack_tensors(tensors)
    assert keys.tolist() == [9, 2, 5, 0, 7, 3] and len(cats) == 3  # int64 (n,), float32 (n, 6), float64 (n, 6)
    back = unpack_tensors((keys, index, cats))
    assert list(back) == list(tensors)
    assert all(back[k].dtype == t.dtype and torch.equal(back[k], t) for k, t in tensors.items())
    assert unpack_tensors(pack_tensors({})) == {}


def process_batch(cfg: TrainConfig, agent: object, point: sd.Point | list[sd.Point], seed: int) -> RolloutBatch:
    """The batch of two local worker processes (``point`` one point or one per environment)."""
    sampler = ProcessSampler(cfg, agent, workers=2)
    try:
        return sampler.collect(point, seed=seed)
    finally:
        sampler.close()


def test_worker_processes_give_the_batch_of_in_process_workers() -> None:
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    point = sd.Dihedral(4).subgroup("K_0")
    remote = process_batch(cfg, agent, point, 3)
    parts = [RolloutWorker(cfg, agent, i, 2) for i in range(2)]
    batches = [w.collect(None, sd.point_to_dict(point), seed=3) for w in parts]
    for w in parts:
        w.close()
    assert_same_batch(remote, RolloutBatch.cat(batches))
    assert remote.point == point and len(remote) >= cfg.batch_size
    assert all(len(p) >= 120 for p in batches) and len(remote.built) == len(remote.episodes)
    # a design action is stored with its own rows only, not its design pool's whole tensor (a view would pickle it)
    assert all(a.untyped_storage().nbytes() == a.numel() * a.element_size()
               for b in batches for a in b.design_actions.values())
    # and travels packed: per worker's share, one tensor per kind (skeleton, attribute actions), not one per design
    # transition
    assert len({a.untyped_storage().data_ptr() for a in remote.design_actions.values()}) == 2 * 2


def test_worker_processes_give_the_mixed_batch_of_in_process_workers() -> None:
    """One point per environment: each worker runs its slice of the slots, and the shares are grouped by point."""
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    G = sd.Dihedral(4)
    points = [G.trivial, G.trivial, G.trivial, G.subgroup("K_0")]  # worker 1's slice holds both points
    remote = process_batch(cfg, agent, points, 3)
    batches = []
    for i in range(2):
        worker = RolloutWorker(cfg, agent, i, 2)
        batches.append(worker.collect(None, points_message(points), seed=3))
        worker.close()
    assert batches[0].mix == () and [p for p, _, _ in batches[1].mix] == [G.trivial, G.subgroup("K_0")]
    local = RolloutBatch.cat(batches)
    assert_same_batch(remote, local)
    assert remote.mix == local.mix and [p for p, _, _ in remote.mix] == [G.trivial, G.subgroup("K_0")]
    assert remote.mix[1][1] == batches[1].mix[1][1]  # K_0's transitions: all from worker 1


def in_process_batch(cfg: TrainConfig, agent: object, point: sd.Point, seed: int) -> RolloutBatch:
    """The batch of two workers run in this process, one after the other."""
    parts = []
    for i in range(2):
        worker = RolloutWorker(cfg, agent, i, 2)
        parts.append(worker.collect(None, sd.point_to_dict(point), seed=seed))
        worker.close()
    return RolloutBatch.cat(parts)


def test_a_killed_worker_process_is_replaced_and_its_share_resampled(caplog) -> None:
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    point = sd.Dihedral(4).subgroup("K_0")
    expected = in_process_batch(cfg, agent, point, 3)
    sampler = ProcessSampler(cfg, agent, workers=2)
    try:
        body, pending = sampler.dispatch(point, seed=3)
        dead = sampler.processes[0].process
        os.kill(dead.pid, signal.SIGKILL)  # mid-iteration: its share is in flight
        with caplog.at_level("WARNING", logger="sard.workers"):
            assert_same_batch(sampler.gather(body, pending), expected)  # resampled: the batch is complete
        assert sampler.replaced == [0] and sampler.processes[0].process.pid != dead.pid
        assert f"rollout worker 0 (process {dead.pid}) died" in caplog.text
        assert_same_batch(sampler.collect(point, seed=3), expected)  # the replacement goes on serving
        assert sampler.replaced == []
    finally:
        sampler.close()


def test_a_stopped_worker_process_is_killed_after_worker_timeout_and_replaced(caplog) -> None:
    cfg = TrainConfig(**TINY, worker_timeout=10.0)
    agent = make_agent(cfg)
    point = sd.Dihedral(4).subgroup("K_0")
    expected = in_process_batch(cfg, agent, point, 5)
    sampler = ProcessSampler(cfg, agent, workers=2)
    try:
        hung = sampler.processes[1].process
        os.kill(hung.pid, signal.SIGSTOP)  # it takes the request but never answers
        with caplog.at_level("WARNING", logger="sard.workers"):
            assert_same_batch(sampler.collect(point, seed=5), expected)
        assert sampler.replaced == [1]
        hung.join(timeout=5)
        assert hung.exitcode == -signal.SIGKILL  # killed, not left stopped
        assert "rollout worker 1" in caplog.text and "sent no reply within 10 s (TrainConfig.worker_timeout)" in \
            caplog.text
    finally:
        sampler.close()


def test_close_after_a_death_leaves_no_stale_reply_for_the_next_sampler() -> None:
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    point = sd.Dihedral(4).subgroup("K_0")
    first = ProcessSampler(cfg, agent, workers=2)
    dead, survivor = (p.process for p in first.processes)
    first.dispatch(point, seed=3)  # both workers take a request whose reply nobody reads
    os.kill(dead.pid, signal.SIGKILL)
    first.close()  # the survivor's pending batch must not be taken for its close acknowledgement
    assert first.processes == [] and dead not in [p.process for p in _IDLE]
    second = ProcessSampler(cfg, agent, workers=2)
    try:
        assert survivor in [p.process for p in second.processes]  # reused from the pool
        assert_same_batch(second.collect(point, seed=3), in_process_batch(cfg, agent, point, 3))
        with torch.no_grad():
            for w in agent.parameters():
                w.add_(0.01)  # new weights: a stale batch would be the old policy's
        assert_same_batch(second.collect(point, seed=4), in_process_batch(cfg, agent, point, 4))
        assert second.replaced == []
    finally:
        second.close()


def test_a_worker_lost_again_and_again_is_an_error_not_a_retry_loop() -> None:
    cfg = TrainConfig(**TINY, worker_timeout=0.001)  # no new worker can answer in a millisecond
    # either worker may be the one lost four times first: a process reused from an earlier test can answer its init
    # in time, so which index gives up is a race (both are the same error)
    with pytest.raises(RuntimeError, match=r"rollout worker [01] was lost 4 times in one batch .*"
                                           r"TrainConfig.worker_timeout.*giving up"):
        ProcessSampler(cfg, make_agent(cfg), workers=2)
    with pytest.raises(ValueError, match=r"TrainConfig.worker_timeout \(seconds\) must lie in \(0.0, 1000000.0\]"):
        TrainConfig(worker_timeout=0)


def test_a_run_survives_a_killed_worker_process_and_logs_it(tmp_path: Path, monkeypatch, caplog) -> None:
    one_point = dict(TINY, workers=2, search="trend")  # one dispatch per iteration: the second is iteration 2's
    local = train(TrainConfig(**one_point), tmp_path / "plain", progress=False)
    dispatch, calls = ProcessSampler.dispatch, []

    def kill_in_the_second_iteration(self, point, seed, batch_size=None):
        out = dispatch(self, point, seed, batch_size)
        calls.append(seed)
        if len(calls) == 2:
            os.kill(self.processes[1].process.pid, signal.SIGKILL)
        return out

    monkeypatch.setattr(ProcessSampler, "dispatch", kill_in_the_second_iteration)
    with caplog.at_level("WARNING", logger="sard.workers"):
        killed = train(TrainConfig(**one_point), tmp_path / "killed", progress=False)
    assert [r["workers_replaced"] for r in killed] == [[], [1]]
    assert "rollout worker 1" in caplog.text and "replaced it and resampled its share" in caplog.text
    assert strip([{**r, "workers_replaced": []} for r in killed]) == strip(local)  # the same run


def test_a_run_is_reproducible_for_a_seed_and_a_worker_count(tmp_path: Path) -> None:
    cfg = TrainConfig(**TINY, workers=2)
    a = train(cfg, tmp_path / "a", progress=False)
    b = train(cfg, tmp_path / "b", progress=False)
    assert len(a) == 2 and strip(a) == strip(b)
    wa, wb = (load_checkpoint(tmp_path / x / "checkpoint.pt")["agent"] for x in ("a", "b"))
    assert all(torch.equal(wa[k], wb[k]) for k in wa)
    one = train(TrainConfig(**TINY, workers=1), tmp_path / "one", progress=False)
    assert strip(one) != strip(a)  # another worker count: another (equally valid) run


def grid(out: Path) -> Grid:
    return Grid(("sard",), ("LocomotionFlat",), (0, 1), out, config={**TINY, "gnn": [16], "jsmlp": [16]})


def run_files(root: Path) -> dict[str, object]:
    """Every run file of a grid, the timing fields of the metrics and the checkpoints' bytes left out (their
    weights compared), and of ``run.json`` (a random run id) only that it is there."""
    out: dict[str, object] = {}
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root).as_posix()
        if path.is_dir() or "tensorboard" in rel:
            continue
        if path.name == "run.json":
            out[rel] = "a run id"
        elif path.name == "metrics.jsonl":
            out[rel] = strip([json.loads(ln) for ln in path.read_text().splitlines()])
        elif path.name in ("checkpoint.pt", "checkpoint.prev"):
            out[rel] = {k: v.tolist() for k, v in load_checkpoint(path)["agent"].items()}
        else:
            out[rel] = path.read_bytes()
    return out


@pytest.fixture(scope="module")
def serial_grid(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    root = tmp_path_factory.mktemp("serial")
    run_grid(grid(root), progress=False)
    return run_files(root)


def test_the_grid_on_a_dask_cluster_writes_the_serial_grid_files(serial_grid, tmp_path: Path) -> None:
    distributed = pytest.importorskip("distributed")
    # one thread: runs sharing a process must not run at once (torch's global generator is per process)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        results = run_grid(grid(tmp_path), progress=False, executor=client.get_executor())
    assert [r["action"] for r in results] == ["trained", "trained"]
    assert run_files(tmp_path) == serial_grid


# ----------------------------------------------------------------------------------------------- Ray
@pytest.fixture(scope="module")
def ray_cluster():
    ray = pytest.importorskip("ray")  # the cluster extra
    from sard import ray_backend

    ray_backend.init(num_cpus=2)  # a local cluster, as ray.init() starts where no address is given
    yield ray
    ray.shutdown()


def test_ray_actors_give_the_local_batch_and_a_killed_actor_is_replaced(ray_cluster) -> None:
    from sard.ray_backend import RaySampler

    cfg = TrainConfig(**TINY, workers=2)
    agent = make_agent(cfg)
    point = sd.Dihedral(4).subgroup("K_0")
    expected = process_batch(cfg, agent, point, 3)
    sampler = RaySampler(TrainConfig(**TINY, workers=2, backend="ray"), agent)
    try:
        assert_same_batch(sampler.collect(point, seed=3), expected)
        assert sampler.replaced == []
        weights, where, refs = sampler.dispatch(point, seed=3)
        ray_cluster.kill(sampler.actors[0])  # mid-iteration: its share is in flight
        assert_same_batch(sampler.gather(weights, where, 3, refs), expected)  # resampled: the batch is complete
        assert sampler.replaced == [0]
    finally:
        sampler.close()


def test_a_stopped_ray_actor_is_killed_after_worker_timeout_and_replaced(ray_cluster, caplog) -> None:
    from sard.ray_backend import RaySampler

    cfg = TrainConfig(**TINY, workers=2, backend="ray", worker_timeout=20.0)
    agent = make_agent(cfg)
    point = sd.Dihedral(4).subgroup("K_0")
    expected = in_process_batch(TrainConfig(**TINY), agent, point, 3)
    sampler = RaySampler(cfg, agent)
    pid = ray_cluster.get([a.__ray_call__.remote(lambda self: os.getpid()) for a in sampler.actors])[1]  # both up
    try:
        os.kill(pid, signal.SIGSTOP)  # it takes its share but never answers
        with caplog.at_level("WARNING", logger="sard.ray_backend"):
            assert_same_batch(sampler.collect(point, seed=3), expected)
        assert sampler.replaced == [1]
        assert "rollout worker 1 sent no share within 20 s (TrainConfig.worker_timeout); killed it" in caplog.text
    finally:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        sampler.close()


def test_a_bad_or_absent_ray_address_is_a_clear_error(tmp_path: Path) -> None:
    from sard.ray_backend import check_address

    for bad in ("head node", "10.0.0.1", "ray://:6379", "host:99999"):
        with pytest.raises(ValueError, match="TrainConfig.ray_address .*must be 'auto', '<host>:<port>'"):
            check_address(bad)
    with socket.socket() as s:  # a port with nothing listening: bound, never listened on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        with pytest.raises(ValueError, match=f"ray_address .*'127.0.0.1:{port}': no Ray cluster answers there"):
            check_address(f"127.0.0.1:{port}")
        done = subprocess.run([sys.executable, "-m", "sard.train", "--backend", "ray", "--ray-address",
                               f"127.0.0.1:{port}", "--timesteps", "10", "--out", str(tmp_path / "run"),
                               "--no-progress"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert f"error: TrainConfig.ray_address (--ray-address) '127.0.0.1:{port}': no Ray cluster answers" in done.stderr


def test_a_ray_run_equals_the_local_run_and_survives_a_killed_actor(ray_cluster, tmp_path: Path, monkeypatch,
                                                                    caplog) -> None:
    from sard.ray_backend import RaySampler

    one_point = dict(TINY, workers=2, search="trend")  # one dispatch per iteration: the second is iteration 2's
    local = train(TrainConfig(**one_point), tmp_path / "local", progress=False)
    dispatch, calls = RaySampler.dispatch, []

    def kill_in_the_second_iteration(self, point, seed, batch_size=None):
        out = dispatch(self, point, seed, batch_size)
        calls.append(seed)
        if len(calls) == 2:
            ray_cluster.kill(self.actors[1])
        return out

    monkeypatch.setattr(RaySampler, "dispatch", kill_in_the_second_iteration)
    with caplog.at_level("WARNING", logger="sard.ray_backend"):
        remote = train(TrainConfig(**one_point, backend="ray"), tmp_path / "ray", progress=False)
    assert [r["workers_replaced"] for r in remote] == [[], [1]]
    assert "rollout worker 1 died" in caplog.text
    assert remote[-1]["total_steps"] >= TINY["timesteps"]
    assert strip([{**r, "workers_replaced": []} for r in remote]) == strip(local)


def test_the_grid_on_a_ray_cluster_writes_the_serial_grid_files(ray_cluster, serial_grid, tmp_path: Path) -> None:
    from sard.ray_backend import RayExecutor

    results = run_grid(grid(tmp_path), progress=False, executor=RayExecutor())
    assert [r["action"] for r in results] == ["trained", "trained"]
    assert run_files(tmp_path) == serial_grid


def test_a_workers_batch_does_not_depend_on_the_callers_thread_count() -> None:
    cfg = TrainConfig(**TINY)
    agent = make_agent(cfg)
    point = sd.point_to_dict(sd.Dihedral(4).subgroup("K_0"))
    threads = torch.get_num_threads()
    batches = []
    try:
        for k in (2, 1):  # the learner's threads (after a PPO update) and a worker process's
            torch.set_num_threads(k)
            worker = RolloutWorker(cfg, agent, 0, 2)
            batches.append(worker.collect(None, point, seed=5))
            worker.close()
            assert torch.get_num_threads() == k  # the caller's count is given back
    finally:
        torch.set_num_threads(threads)
    assert_same_batch(*batches)
