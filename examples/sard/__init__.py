"""The SARD reference pipeline's MuJoCo side: designs to simulated robots, and the paper's six tasks.

* :mod:`sard.robots`: attribute bounds, the builder ``DesignGraph -> MjSpec -> MjModel`` with a content-keyed
  compile cache, MJCF export, and the importer of gymnasium's Ant.
* :mod:`sard.tasks`: the six tasks of the paper's appendix as gymnasium 1.x environments (``symdesign/...``).
* :mod:`sard.vec_env`: a vectorised environment stepping many designs in one call.
* :mod:`sard.render`: off-screen rendering (PNG, GIF/MP4) with a clear message where no GL backend exists.

Needs ``mujoco>=4.0.1``, ``gymnasium>=1.0`` (and ``imageio`` to write images/videos).
"""

from __future__ import annotations

import os

# MuJoCo reads MUJOCO_GL once, at its first import: default to headless EGL unless the caller chose a backend.
os.environ.setdefault("MUJOCO_GL", "egl")
