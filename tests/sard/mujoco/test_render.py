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

EXAMPLES = str(Path(__file__).resolve().parents[3] / "examples")


@pytest.fixture
def gl():
    """Skip a test that draws where no GL backend starts; the error path without one is tested below."""
    ok, message = render.gl_status()
    if not ok:
        pytest.skip(message)


def test_png_and_gif(gl, tmp_path, quad_design):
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


def test_clip_planes(quad_design):
    env = tasks.make_task("LocomotionFlat", quad_design)  # a 150 m corridor: MuJoCo's default near plane is 3 m away
    m = env.model
    render.clip_planes(m)
    assert m.vis.map.znear * m.stat.extent == pytest.approx(render.NEAR)
    assert m.vis.map.zfar * m.stat.extent == pytest.approx(2 * m.stat.extent)
    env.close()


def test_clip_planes_errors(quad_design):
    m = tasks.make_task("PointNav", quad_design).model
    with pytest.raises(ValueError, match="near must be a finite float > 0"):
        render.clip_planes(m, near=0.0)


@pytest.mark.parametrize("task", ["LocomotionFlat", "PointNav", "EscapeBowl"])
def test_the_camera_sees_the_tracked_torso(gl, task, quad_design):
    """The frame's centre, where the tracking camera looks, shows a geom of the robot (not the floor behind a near
    plane that clipped the robot away)."""
    import mujoco

    env = tasks.make_task(task, quad_design, render_mode="rgb_array", max_episode_steps=1)
    env.reset(seed=0)
    env.render()
    r = env._renderer._renderer
    r.enable_segmentation_rendering()
    r.update_scene(env.data, env._renderer.camera)
    seg = r.render()
    obj, kind = seg[seg.shape[0] // 2, seg.shape[1] // 2]
    assert kind == mujoco.mjtObj.mjOBJ_GEOM and env.model.geom_bodyid[obj] != 0
    env.close()


def test_shadow_box(quad_design):
    m = tasks.make_task("LocomotionFlat", quad_design).model  # a 150 m extent: MuJoCo's box would be 150 m wide
    render.shadow_box(m)
    assert m.vis.map.shadowclip * m.stat.extent == pytest.approx(render.SHADOW_HALF_WIDTH)
    render.shadow_box(m, half_width=2.5)
    assert m.vis.map.shadowclip * m.stat.extent == pytest.approx(2.5)


def test_shadow_box_errors(quad_design):
    m = tasks.make_task("PointNav", quad_design).model
    for bad in (0.0, -1.0, float("nan"), True, "4"):
        with pytest.raises(ValueError, match="half_width must be a finite float > 0"):
            render.shadow_box(m, half_width=bad)


def test_the_light_follows_the_tracked_torso(gl, quad_design):
    """Wherever the robot has gone, the directional light is centred over its torso in the drawn scene (so the small
    shadow box holds its shadow), and the env's own data keep the light where the model puts it."""
    import mujoco
    import numpy as np

    env = tasks.make_task("LocomotionFlat", quad_design, render_mode="rgb_array", max_episode_steps=1)
    env.reset(seed=0)
    env.data.qpos[:2] += (20.0, -3.0)
    mujoco.mj_forward(env.model, env.data)
    lights = env.data.light_xpos.copy()
    env.render()
    scene = env._renderer._renderer.scene
    directional = [light for light in scene.lights[: scene.nlight]
                   if light.type == mujoco.mjtLightType.mjLIGHT_DIRECTIONAL]
    assert directional
    torso = env.data.xpos[env.robot.torso_body]
    assert torso[0] > 15.0
    for light in directional:
        np.testing.assert_allclose(light.pos[:2], torso[:2])
    np.testing.assert_array_equal(env.data.light_xpos, lights)
    assert env.model.vis.map.shadowclip * env.model.stat.extent == pytest.approx(render.SHADOW_HALF_WIDTH)
    env.close()
