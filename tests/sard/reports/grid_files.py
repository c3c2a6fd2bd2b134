"""Shared by the grid tests (imported as `grid_files`: pytest puts this folder on the path): one writer of tiny grid
files, one loader of the benchmarks' scripts."""

from __future__ import annotations

import importlib.util
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any


def load_script(path: Path) -> Any:
    """The script at ``path`` (e.g. ``benchmarks/paper/run.py``) imported as a module named after its file, its
    folder put on ``sys.path`` first (the scripts import the ones beside them)."""
    if str(path.parent) not in sys.path:
        sys.path.insert(0, str(path.parent))
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


#: A tiny real training configuration (real MuJoCo, real PPO; a few seconds a run).
TINY = {"timesteps": 600, "batch_size": 300, "minibatch_size": 100, "num_envs": 4, "max_episode_steps": 50,
        "gnn": [16], "jsmlp": [16]}


def write_grid(folder: Path, methods: Sequence[str], config: dict[str, Any], seeds: Sequence[int] = (0,),
               workers: int = 1, nge: dict[str, Any] | None = None) -> Path:
    """``folder/grid.toml``: ``methods`` on LocomotionFlat over ``seeds``, ``[config]`` = ``TINY`` updated by
    ``config``, an optional ``[nge]`` table."""
    lines = ['out = "runs"', f"methods = {json.dumps(list(methods))}", 'tasks = ["LocomotionFlat"]',
             f"seeds = {json.dumps(list(seeds))}", f"workers = {workers}", "", "[config]"]
    lines += [f"{k} = {json.dumps(v)}" for k, v in {**TINY, **config}.items()]
    if nge:
        lines += ["", "[nge]", *(f"{k} = {json.dumps(v)}" for k, v in nge.items())]
    path = folder / "grid.toml"
    path.write_text("\n".join(lines) + "\n")
    return path
