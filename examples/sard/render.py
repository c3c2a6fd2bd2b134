"""Off-screen rendering: frames, a PNG of a robot, a GIF/MP4 of a rollout.

MuJoCo picks its OpenGL backend from ``MUJOCO_GL`` when it is first imported; importing :mod:`sard` sets a default
of ``egl`` (headless; Mesa's software EGL works without a GPU) unless the variable is already set; ``osmesa`` is
the other headless choice. Whether a backend works is probed once per process in a subprocess (so a broken GL
driver cannot crash the caller); where none works every function here raises :class:`RenderUnavailable` with the
reason and the fix, and :func:`gl_status` returns it without raising.
"""

from __future__ import annotations

import functools
import math
import os
import subprocess
import sys
import warnings
from typing import Any

import mujoco
import numpy as np

__all__ = ["NEAR", "SHADOW_HALF_WIDTH", "RenderUnavailable", "Renderer", "clip_planes", "gl_status", "save_png",
           "save_rollout", "shadow_box"]

_PROBE = """
import mujoco
m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom type="sphere" size=".1"/></worldbody></mujoco>')
r = mujoco.Renderer(m, 16, 16)
d = mujoco.MjData(m)
mujoco.mj_forward(m, d)
r.update_scene(d)
assert r.render().shape == (16, 16, 3)
"""


class RenderUnavailable(RuntimeError):
    """No OpenGL backend can render off-screen here; the message says why and what to set."""


@functools.lru_cache(maxsize=1)
def gl_status() -> tuple[bool, str]:
    """``(ok, message)``: whether off-screen rendering works in this process.

    First a subprocess renders a tiny scene (a broken driver cannot crash the caller), then this process does (it
    may use another backend: ``MUJOCO_GL`` counts only before mujoco's first import).

    >>> ok, message = gl_status(); isinstance(ok, bool) and isinstance(message, str)
    True
    """
    backend = os.environ.get("MUJOCO_GL", "")
    fix = (
        "Set MUJOCO_GL=egl (needs libEGL, e.g. apt-get install libegl1 libgl1-mesa-dri) or MUJOCO_GL=osmesa "
        "(apt-get install libosmesa6) before mujoco is first imported."
    )
    try:
        run = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=60,
                             env=os.environ.copy())
    except subprocess.TimeoutExpired:
        return False, f"the OpenGL probe (MUJOCO_GL={backend!r}) timed out. {fix}"
    if run.returncode != 0:
        reason = (run.stderr.strip().splitlines() or [f"exit code {run.returncode}"])[-1]
        return False, f"no OpenGL backend for off-screen rendering (MUJOCO_GL={backend!r}): {reason}. {fix}"
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            exec(_PROBE, {})  # the fixed probe above, in this process
    except Exception as err:  # any GL failure: report it, never crash
        return False, f"off-screen rendering fails in this process: {err!r}. {fix}"
    return True, f"off-screen rendering works (MUJOCO_GL={backend!r})"


#: The near clipping plane's distance from the camera, in metres.
NEAR = 0.05


def clip_planes(model: mujoco.MjModel, near: float = NEAR) -> None:
    """Set the model's clipping planes to ``near`` metres and twice the model's extent. MuJoCo's default near plane
    is 1% of the extent, 3 m in a 150 m arena: a camera 3 m from the robot would clip the robot away.

    >>> m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="1" pos="50 0 0"/></worldbody></mujoco>')
    >>> clip_planes(m); round(float(m.vis.map.znear * m.stat.extent), 3)
    0.05
    """
    if isinstance(near, bool) or not isinstance(near, (int, float)) or not math.isfinite(near) or near <= 0:
        raise ValueError(f"near must be a finite float > 0 (metres), got {near!r}")
    model.vis.map.znear = near / model.stat.extent
    model.vis.map.zfar = 2.0


#: Half the width, in metres, of the box in which a directional light casts shadows (:func:`shadow_box`).
SHADOW_HALF_WIDTH = 4.0


def shadow_box(model: mujoco.MjModel, half_width: float = SHADOW_HALF_WIDTH) -> None:
    """Make the box in which a directional light casts shadows ``half_width`` metres wide on each side of the
    light. MuJoCo sizes it by the model's extent, 150 m in the 150 m arena, so a 4,096-texel shadow map has 7 cm
    per texel, a limb's width, and the shadows come out jagged. :class:`Renderer` centres the light over the body
    it tracks, so the small box holds the robot's shadow.

    >>> m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size="1" pos="50 0 0"/></worldbody></mujoco>')
    >>> shadow_box(m); round(float(m.vis.map.shadowclip * m.stat.extent), 3)
    4.0
    """
    if isinstance(half_width, bool) or not isinstance(half_width, (int, float)) or not math.isfinite(half_width) \
            or half_width <= 0:
        raise ValueError(f"half_width must be a finite float > 0 (metres), got {half_width!r}")
    model.vis.map.shadowclip = half_width / model.stat.extent


class Renderer:
    """An off-screen renderer with a camera tracking one body.

    Raises
    ------
    RenderUnavailable
        Where :func:`gl_status` reports no working backend, or creating the context fails.
    """

    def __init__(self, model: mujoco.MjModel, width: int = 480, height: int = 360, distance: float = 3.0) -> None:
        ok, message = gl_status()
        if not ok:
            raise RenderUnavailable(message)
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        clip_planes(model)
        shadow_box(model)  # read when the GL context is made
        try:
            self._renderer = mujoco.Renderer(model, height, width)
        except Exception as err:  # any GL failure becomes one clear error
            raise RenderUnavailable(f"creating the OpenGL context failed: {err}") from err
        self.model = model
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        self.camera.distance = distance
        self.camera.elevation = -25.0
        self.camera.azimuth = 135.0

    def upload_hfield(self, hfield_id: int) -> None:
        """Send a heightfield written into ``model.hfield_data`` to the GPU."""
        ctx = self._renderer._gl_context  # the renderer's context must be current for the upload
        if ctx is not None:
            ctx.make_current()
        mujoco.mjr_uploadHField(self.model, self._renderer._mjr_context, hfield_id)

    def render(self, data: mujoco.MjData, track_body: int = 1) -> np.ndarray:
        """An ``(height, width, 3)`` uint8 frame of ``data``: the camera tracks ``track_body``, and every
        directional light is moved over it in the scene (not in ``data``), so that its shadow box
        (:func:`shadow_box`) holds the body's shadow."""
        self.camera.trackbodyid = track_body
        self._renderer.update_scene(data, self.camera)
        scene = self._renderer.scene
        for light in scene.lights[: scene.nlight]:
            if light.type == mujoco.mjtLightType.mjLIGHT_DIRECTIONAL:
                light.pos[:2] = data.xpos[track_body, :2]
        return self._renderer.render()

    def close(self) -> None:
        """Free the GL context."""
        self._renderer.close()


def save_png(env: Any, path: str | os.PathLike, seed: int = 0) -> np.ndarray:
    """Reset a task environment made with ``render_mode="rgb_array"`` and save its first frame as PNG.

    Raises :class:`RenderUnavailable` where rendering cannot work.
    """
    import imageio.v3 as iio

    env.reset(seed=seed)
    frame = env.render()
    iio.imwrite(path, frame)
    return frame


def save_rollout(
    env: Any, path: str | os.PathLike, steps: int = 100, seed: int = 0, policy: Any = None, fps: int | None = None
) -> int:
    """Roll out ``policy(obs) -> action`` (default: uniform random actions) and save the frames as a GIF (or MP4,
    which needs ``imageio-ffmpeg``); returns the number of frames. Raises :class:`RenderUnavailable` where
    rendering cannot work."""
    import imageio.v3 as iio

    obs, _ = env.reset(seed=seed)
    env.action_space.seed(seed)
    frames = [env.render()]
    for _ in range(steps):
        action = env.action_space.sample() if policy is None else policy(obs)
        obs, _, terminated, truncated, _ = env.step(action)
        frames.append(env.render())
        if terminated or truncated:
            break
    fps = env.metadata.get("render_fps", 30) if fps is None else fps
    if str(path).endswith(".gif"):
        iio.imwrite(path, np.stack(frames), duration=1000.0 / fps, loop=0)
    else:
        iio.imwrite(path, np.stack(frames), fps=fps)
    return len(frames)
