"""Rendering: a PNG and a GIF where a GL backend works; a clear error, never a crash, where none does."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("mujoco")
pytest.importorskip("gymnasium")

from sard import render, tasks  # noqa: E402

EXAMPLES = str(Path(__file__).resolve().parents[2] / "examples")


def test_png_and_gif(tmp_path, quad_design):
    ok, message = render.gl_status()
    if not ok:
        pytest.skip(message)
    iio = pytest.importorskip("imageio.v3")
    env = tasks.LocomotionVariableEnv(quad_design, render_mode="rgb_array", max_episode_steps=5)
    frame = render.save_png(env, tmp_path / "robot.png")
    assert frame.shape == (360, 480, 3) and frame.std() > 1.0
    assert iio.imread(tmp_path / "robot.png").shape == frame.shape
    assert render.save_rollout(env, tmp_path / "rollout.gif", steps=4) == 5
    assert iio.imread(tmp_path / "rollout.gif").shape[0] == 5
    env.close()


def test_without_gl_render_raises_a_clear_error():
    code = (
        "import symdesign as sd\n"
        "from sard import render, tasks\n"
        "D = sd.DesignGraph(2, 3); D.set_attributes(vectors=[[0.6, 0, -0.4], [-0.6, 0, -0.4]])\n"
        "env = tasks.LocomotionFlatEnv(D, render_mode='rgb_array')\n"
        "env.reset(seed=0)\n"
        "print(render.gl_status()[0])\n"
        "try:\n"
        "    env.render()\n"
        "except render.RenderUnavailable as err:\n"
        "    print('RenderUnavailable:', err)\n"
        "env.step(env.action_space.sample())\n"
        "print('still running')\n"
    )
    env = {**os.environ, "MUJOCO_GL": "disable", "PYTHONPATH": EXAMPLES + os.pathsep + os.environ.get("PYTHONPATH", "")}
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0] == "False"
    assert lines[1].startswith("RenderUnavailable:") and "MUJOCO_GL" in lines[1] and "egl" in lines[1]
    assert lines[2] == "still running"
