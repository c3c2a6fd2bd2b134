"""TrainConfig's validation: every field checked up front, with errors naming it."""

from __future__ import annotations

import dataclasses
import math
import os
import re
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from sard.config import TrainConfig, load_toml, save_toml

FIELDS = [f.name for f in dataclasses.fields(TrainConfig)]


@pytest.mark.parametrize(("fields", "error", "message"), [
    ({"epsilon": True}, TypeError, "TrainConfig.epsilon must be a real number, got True"),
    ({"candidates": True}, TypeError, "TrainConfig.candidates must be a str, got True"),
    ({"candidates": "all"}, ValueError, "TrainConfig.candidates must be one of"),
    ({"trend_window": True}, TypeError, "TrainConfig.trend_window must be an int"),
    ({"control_log_std": math.nan}, ValueError, "TrainConfig.control_log_std must be a finite real number"),
    ({"attribute_log_std": math.inf}, ValueError, "TrainConfig.attribute_log_std must be a finite real number"),
    ({"task": [[1]]}, TypeError, "TrainConfig.task must be a str"),
    ({"symmetry": "fixed:H_4->K_0@1/0"}, ValueError, "TrainConfig.symmetry: .*zero denominator"),
    ({"symmetry": 3}, TypeError, "TrainConfig.symmetry must be a str"),
    ({"max_depth": 12, "max_children": 4}, ValueError, "allows 22369620 nodes per design; at most 1024"),
    ({"max_children": 10**9, "max_depth": 10**9}, ValueError, "TrainConfig.max_depth must be an int in \\[1, 64\\]"),
    ({"n": 2**61}, ValueError, "TrainConfig.n must be an int in \\[1, 64\\]"),
    ({"K": 10**6}, ValueError, "TrainConfig.K must be an int in \\[1, 100\\]"),
    ({"gamma": True}, TypeError, "TrainConfig.gamma must be a real number, got True"),
    ({"lr_policy": True}, TypeError, "TrainConfig.lr_policy must be a real number, got True"),
    ({"gamma": 1 + 0j}, TypeError, "TrainConfig.gamma must be a real number"),
    ({"epochs": 2.0}, TypeError, "TrainConfig.epochs must be an int"),
    ({"gnn": (64, True)}, TypeError, "TrainConfig.gnn\\[1\\] must be an int"),
    ({"jsmlp": ()}, TypeError, "TrainConfig.jsmlp must be a non-empty tuple"),
    ({"estimator": "best"}, ValueError, "TrainConfig.estimator must be one of"),
    ({"design": 0}, TypeError, "TrainConfig.design must be a str"),
    ({"design": "a\0b", "symmetry": "none"}, ValueError, "TrainConfig.design: cannot read"),
    ({"seed": 2**70}, ValueError, "TrainConfig.seed must be an int in \\[0, 9223372036854775807\\]"),
    ({"attribute_log_std": 1e308}, ValueError, "TrainConfig.attribute_log_std must lie in \\[-20.0, 20.0\\]"),
    ({"control_log_std": -1e3}, ValueError, "TrainConfig.control_log_std must lie in \\[-20.0, 20.0\\]"),
    ({"design": "/dev/zero", "symmetry": "none"}, ValueError,
     "TrainConfig.design: cannot read '/dev/zero' as JSON .*not a regular file but a character device"),
    ({"worker_timeout": math.inf}, ValueError, "TrainConfig.worker_timeout \\(seconds\\) must be a finite"),
])
def test_bad_fields_are_refused_naming_them(fields: dict, error: type, message: str) -> None:
    with pytest.raises(error, match=message):
        TrainConfig(**fields)
    with pytest.raises(error, match=message):
        TrainConfig.from_dict(fields)


def test_numpy_scalars_are_accepted_as_python_numbers_and_names_canonical() -> None:
    cfg = TrainConfig(n=np.int64(4), K=np.int32(3), gamma=np.float32(0.5), lr_policy=np.float64(1e-3),
                      trend_window=np.int64(50), gnn=[np.int64(8)])
    assert (type(cfg.n), type(cfg.K), type(cfg.gamma), type(cfg.trend_window), cfg.gnn) == (int, int, float, int,
                                                                                           (8,))
    assert TrainConfig(symmetry="fixed: K_0").symmetry == "fixed:K_0"
    assert TrainConfig(symmetry="fixed:H_2,0") == TrainConfig(symmetry="fixed:H_{2,0}")


def test_both_spellings_of_neighbours_name_one_rule() -> None:
    """``"neighbors"`` (as in ``SymmetrySpace.neighbors``) is accepted for ``"neighbours"`` and stored canonically,
    so the two spellings give one configuration, one method name and one saved file."""
    from sard.methods import method_of

    us, uk = TrainConfig(estimator="neighbors", candidates="neighbors"), TrainConfig(estimator="neighbours")
    assert (us.estimator, us.candidates) == ("neighbours", "neighbours") and us == uk
    assert method_of(us) == method_of(uk) == "search-K3-greedy"  # naming an estimator selects the greedy rule
    assert TrainConfig.from_dict({"candidates": "neighbors"}).candidates == "neighbours"


def test_the_huge_design_space_is_refused_before_anything_is_allocated() -> None:
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match="max_depth = 12, max_children = 4"):
        TrainConfig(max_depth=12, max_children=4)
    assert time.perf_counter() - t0 < 1.0


def test_config_files_nested_or_of_the_wrong_type(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_text("gnn = " + "[" * 100_000 + "]" * 100_000 + "\n")
    with pytest.raises(ValueError, match="nested too deeply|not valid TOML"):
        load_toml(path)
    path.write_text("[gamma]\nvalue = 0.9\n")
    with pytest.raises(ValueError, match="c.toml'.*TrainConfig.gamma must be a real number"):
        load_toml(path)
    path.write_text("gamma = true\n")
    with pytest.raises(ValueError, match="TrainConfig.gamma must be a real number, got True"):
        load_toml(path)
    save_toml(TrainConfig(gamma=np.float64(0.9), seed=np.int64(2)), path)
    assert load_toml(path) == TrainConfig(gamma=0.9, seed=2)


def test_config_and_design_files_that_are_not_text_files_name_the_file(tmp_path: Path) -> None:
    path = tmp_path / "c.toml"
    path.write_bytes(b"seed = 1\n\xff\xfe\x00binary")
    with pytest.raises(ValueError, match="config file '.*c.toml' is not valid TOML: not UTF-8 text"):
        load_toml(path)
    (tmp_path / "conf").mkdir()
    with pytest.raises(ValueError, match="config file '.*conf' is not a regular file but a directory"):
        load_toml(tmp_path / "conf")
    path.write_text(f"seed = {2**70}\n")
    with pytest.raises(ValueError, match="config file '.*c.toml': TrainConfig.seed must be an int in"):
        load_toml(path)
    path.write_text("attribute_log_std = 1e308\n")
    with pytest.raises(ValueError, match="config file '.*c.toml': TrainConfig.attribute_log_std must lie in"):
        load_toml(path)
    fifo = tmp_path / "design.json"
    os.mkfifo(fifo)  # reading it would block until a writer came
    with pytest.raises(ValueError, match="TrainConfig.design: cannot read .*design.json.*regular file but a FIFO"):
        TrainConfig(design=str(fifo), symmetry="none")
    with pytest.raises(ValueError, match="config file .*design.json' is not a regular file but a FIFO"):
        load_toml(fifo)


def test_the_largest_seed_trains() -> None:
    from sard.train import make_agent, make_search

    cfg = TrainConfig(seed=2**63 - 1)
    make_agent(cfg)
    assert make_search(cfg).current.name == "H_4"


def test_from_dict_refuses_what_is_not_a_dict_of_fields() -> None:
    with pytest.raises(TypeError, match="data must be a dict"):
        TrainConfig.from_dict([("epochs", 3)])
    with pytest.raises(TypeError, match="keys must be field names"):
        TrainConfig.from_dict({1: 2, "epochs": 3})


# ------------------------------------------------------------------------------------------------ hypothesis

_scalars = st.one_of(
    st.none(), st.booleans(), st.integers(-5, 70), st.integers(), st.floats(allow_nan=True, allow_infinity=True),
    st.floats(0, 1), st.complex_numbers(max_magnitude=2), st.text(max_size=12),
    st.sampled_from(["search", "none", "fixed:K_0", "fixed: H_{2,0}", "fixed:H_4->K_0@1/3", "fixed:H_4->K_0@1/0",
                     "fixed:H_9", "ant", "latest", "ema", "PointNav", "", "fixed:"]),
    st.sampled_from([np.int64(3), np.float32(0.5), np.bool_(True), np.float64(np.nan)]),
)
_values = st.recursive(_scalars, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                         st.dictionaries(st.text(max_size=3), inner, max_size=2)),
                       max_leaves=6)
_keys = st.one_of(st.sampled_from(FIELDS), st.text(max_size=8))


@given(data=st.dictionaries(_keys, _values, max_size=5), preset=st.sampled_from(["cpu", "paper", "cpu", "gpu"]))
def test_from_dict_only_succeeds_or_names_the_field(data: dict, preset: str) -> None:
    data = {k: v for k, v in data.items() if k != "design" or v in ("", "ant")}  # no arbitrary files
    try:
        cfg = TrainConfig.from_dict(data, preset=preset)
    except (ValueError, TypeError) as exc:
        text = str(exc)
        named = [k for k in [*FIELDS, "preset"] if re.search(rf"\b{k}\b", text)]
        assert named or "unknown configuration keys" in text or "keys must be field names" in text, text
        return
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg  # what is accepted round-trips, in canonical types
    for name in ("gamma", "epsilon", "lr_policy", "lr_value", "control_log_std"):
        assert type(getattr(cfg, name)) is float and math.isfinite(getattr(cfg, name))
    assert cfg.max_nodes <= 1024
