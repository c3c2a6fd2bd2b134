"""The observation layout of the tasks, in one place: named node-feature columns, the spaces, the edge list, the
static (design-only) node features and the buffers that assemble many robots' observations at once.

Observation (a ``Dict`` space, float32 but ``edge_index``; fixed per design; values clipped to ``+-OBS_LIMIT``):

* ``"nodes"`` ``(N + 1, NODE_DIM)``: row 0 the torso, row ``i + 1`` node ``D.nodes[i]``. Columns
  (:data:`NODE_FEATURES`, addressed by the names below): joint angle (:data:`JOINT_ANGLE`), joint velocity
  (:data:`JOINT_VELOCITY`), body position (joint anchor) in the torso frame (:data:`POSITION`, 3), body linear
  velocity in the torso frame (:data:`VELOCITY`, 3), touch force (:data:`TOUCH`), depth (:data:`DEPTH`),
  normalised scalars ``(gear, radius, ext_start)`` (:data:`SCALARS`, 3), normalised offset (:data:`OFFSET`, 3),
  is-torso flag (:data:`IS_TORSO`). The torso row holds its own velocity and zeros elsewhere. The *static* columns
  (depth, attributes, is-torso: :func:`static_node_features`) depend on the design only; the policies' design
  stages see only those.
* ``"global"`` ``(GLOBAL_DIM + task_dim,)``: torso height above the ground below it, torso orientation (rotation
  matrix, row-major, 9), torso linear and angular velocity in the torso frame (3 + 3), then the task inputs: the
  goal relative to the torso (PointNav, Patrol: 3) or the box's 12 values (ManipulateBox), in the torso frame, and,
  where terrain matters (LocomotionVariable, EscapeBowl), the published egocentric heightfield crop
  (:func:`crop_offsets`: 1 m behind, 4 m ahead, 4 m to each side on a 30 x 47 grid, dense near the torso, rotated
  by its yaw; heights relative to the terrain cell under the torso; row-major, x fastest: 1,410 values).
* ``"edge_index"`` ``(2, N)`` int64: parent row (0 the torso) and child row of every limb, in node order.

The vectorised env (:mod:`sard.vec_env`) pads these to ``max_nodes`` limbs and adds ``"node_mask"``
(:func:`pad_observation` does the same for one observation).
"""

from __future__ import annotations

import mujoco
import numpy as np
from gymnasium import spaces

import symdesign as sd

from .robots import RobotModel

__all__ = [
    "DEPTH",
    "GLOBAL_DIM",
    "IS_TORSO",
    "JOINT_ANGLE",
    "JOINT_VELOCITY",
    "NODE_DIM",
    "NODE_FEATURES",
    "OBS_LIMIT",
    "OFFSET",
    "POSITION",
    "SCALARS",
    "TOUCH",
    "VELOCITY",
    "ObservationBuffers",
    "edge_index",
    "feature_columns",
    "observation_space",
    "pad_observation",
    "crop_offsets",
    "static_node_features",
]

NODE_FEATURES = (
    "joint_angle", "joint_velocity", "pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z", "touch", "depth",
    "gear", "radius", "ext_start", "offset_x", "offset_y", "offset_z", "is_torso",
)
NODE_DIM = len(NODE_FEATURES)
GLOBAL_DIM = 16
OBS_LIMIT = 1e6


def feature_columns(first: str, last: str) -> slice:
    """The ``"nodes"`` columns from feature ``first`` to feature ``last`` (both included) as a slice.

    >>> feature_columns("pos_x", "pos_z")
    slice(2, 5, None)
    """
    return slice(NODE_FEATURES.index(first), NODE_FEATURES.index(last) + 1)


JOINT_ANGLE = NODE_FEATURES.index("joint_angle")
JOINT_VELOCITY = NODE_FEATURES.index("joint_velocity")
POSITION = feature_columns("pos_x", "pos_z")
VELOCITY = feature_columns("vel_x", "vel_z")
TOUCH = NODE_FEATURES.index("touch")
DEPTH = NODE_FEATURES.index("depth")
SCALARS = feature_columns("gear", "ext_start")
OFFSET = feature_columns("offset_x", "offset_z")
IS_TORSO = NODE_FEATURES.index("is_torso")


def _non_uniform(end: int) -> np.ndarray:
    """Integers in ``[0, end)`` with density falling off like ``-log(1 - u)`` (inverse transform sampling)."""
    u = np.arange(end) / end
    p = -np.log(1.0 - u)
    return np.unique((p / p[-1] * end).astype(int))


def crop_offsets(behind: float = 1.0, ahead: float = 4.0, side: float = 4.0, resolution: float = 0.1) -> np.ndarray:
    """The heightfield crop's points ``(K, 2)`` in the torso's heading frame (x ahead), metres: the published
    non-uniform grid (DERL ``wrappers/hfield.py::HfieldObs2D``), in cells of ``resolution``, dense near the torso.

    >>> p = crop_offsets(); p.shape, sorted(set(p[:, 0].round(1).tolist()))[:4], float(p[:, 1].max())
    ((1410, 2), [-1.0, -0.6, -0.5, -0.3], 4.0)
    """
    def axis(lo: float, hi: float) -> np.ndarray:
        lo_c, hi_c = int(round(lo / resolution)), int(round(hi / resolution))
        neg = -_non_uniform(lo_c)[::-1] if lo_c > 0 else np.zeros(0, dtype=int)
        return np.unique(np.concatenate([neg, _non_uniform(hi_c)])) * resolution

    x, y = axis(behind, ahead), axis(side, side)
    gx, gy = np.meshgrid(x, y)
    return np.stack([gx.ravel(), gy.ravel()], axis=1)


def observation_space(n_nodes: int, task_dim: int) -> spaces.Dict:
    """The observation space of a design with ``n_nodes`` limbs and ``task_dim`` task inputs.

    >>> observation_space(3, 0)["nodes"].shape, observation_space(3, 0)["edge_index"].shape
    ((4, 17), (2, 3))
    """
    return spaces.Dict({
        "nodes": spaces.Box(-OBS_LIMIT, OBS_LIMIT, (n_nodes + 1, NODE_DIM), np.float32),
        "global": spaces.Box(-OBS_LIMIT, OBS_LIMIT, (GLOBAL_DIM + task_dim,), np.float32),
        "edge_index": spaces.Box(0, n_nodes, (2, n_nodes), np.int64),
    })


def static_node_features(design: sd.DesignGraph) -> np.ndarray:
    """The static columns of ``"nodes"`` (depth, attributes, is-torso), ``(len(design) + 1, NODE_DIM)``; the
    dynamic columns zero.

    >>> D = sd.DesignGraph(2, 3); _ = D.add_child((1,))
    >>> f = static_node_features(D); f[:, DEPTH].tolist(), f[:, IS_TORSO].tolist()
    ([0.0, 1.0, 1.0, 2.0], [1.0, 0.0, 0.0, 0.0])
    """
    out = np.zeros((len(design) + 1, NODE_DIM))
    z = design.vectors
    out[1:, DEPTH] = design.depths()
    out[1:, SCALARS] = design.scalars
    out[1:, OFFSET.start:OFFSET.start + z.shape[1]] = z
    out[0, IS_TORSO] = 1.0
    return out


def edge_index(design: sd.DesignGraph) -> np.ndarray:
    """``(2, N)`` parent/child rows with the torso as node 0.

    >>> D = sd.DesignGraph(2); _ = D.add_child((1,)); edge_index(D)
    array([[0, 0, 2],
           [1, 2, 3]])
    """
    return np.stack([design.parent_indices() + 1, np.arange(1, len(design) + 1)]).astype(np.int64)


def pad_observation(obs: dict[str, np.ndarray], max_nodes: int) -> dict[str, np.ndarray]:
    """One env's observation in the vectorised env's layout: a batch of one, padded to ``max_nodes`` limbs
    (padding rows zero, ``"node_mask"`` 1 on real rows, padding edge columns ``-1``).

    >>> o = {"nodes": np.ones((3, NODE_DIM), np.float32), "global": np.zeros(16, np.float32),
    ...      "edge_index": np.array([[0, 0], [1, 2]])}
    >>> p = pad_observation(o, 4); p["nodes"].shape, p["node_mask"].tolist(), p["edge_index"][0].tolist()
    ((1, 5, 17), [[1, 1, 1, 0, 0]], [[0, 0, -1, -1], [1, 2, -1, -1]])
    """
    n1 = obs["nodes"].shape[0]
    if n1 - 1 > max_nodes:
        raise ValueError(f"the observation has {n1 - 1} limbs, more than max_nodes = {max_nodes}")
    nodes = np.zeros((1, max_nodes + 1, obs["nodes"].shape[1]), dtype=np.float32)
    nodes[0, :n1] = obs["nodes"]
    mask = np.zeros((1, max_nodes + 1), dtype=np.int8)
    mask[0, :n1] = 1
    edges = np.full((1, 2, max_nodes), -1, dtype=np.int64)
    edges[0, :, :n1 - 1] = obs["edge_index"]
    return {"nodes": nodes, "global": obs["global"][None].astype(np.float32), "node_mask": mask, "edge_index": edges}


class ObservationBuffers:
    """Padded buffers that assemble the observations of many (robot, data) pairs at once.

    Each slot ``b`` holds one environment's design (``set_design``); :meth:`gather` copies the raw MuJoCo arrays
    of every slot, then :meth:`assemble` runs all frame changes as batched numpy over the padded arrays.

    Examples
    --------
    >>> buffers = ObservationBuffers(size=2, max_nodes=3)
    >>> buffers.nodes.shape, buffers.mask.shape
    ((2, 4, 17), (2, 4))
    """

    def __init__(self, size: int, max_nodes: int) -> None:
        self.size, self.max_nodes = size, max_nodes
        P = max_nodes + 1
        self.static = np.zeros((size, P, NODE_DIM))
        self.mask = np.zeros((size, P), dtype=bool)
        self.rows = np.zeros((size, P), dtype=np.intp)  # body ids: torso, limbs, padding -> torso
        self.qpos = np.zeros((size, P))
        self.qvel = np.zeros((size, P))
        self.touch = np.zeros((size, P))
        self.xpos = np.zeros((size, P, 3))
        self.cvel = np.zeros((size, P, 6))
        self.com = np.zeros((size, 3))
        self.R = np.zeros((size, 3, 3))
        self.nodes = np.zeros((size, P, NODE_DIM))

    def set_design(self, b: int, robot: RobotModel, design: sd.DesignGraph) -> None:
        """Load slot ``b`` with a design of at most ``max_nodes`` limbs (checked by the caller)."""
        N = len(design)
        self.static[b] = 0.0
        self.static[b, : N + 1] = static_node_features(design)
        self.mask[b] = False
        self.mask[b, : N + 1] = True
        self.rows[b] = robot.torso_body
        self.rows[b, 1 : N + 1] = robot.limb_body
        self.qpos[b] = self.qvel[b] = self.touch[b] = 0.0

    def gather(self, b: int, robot: RobotModel, data: mujoco.MjData) -> None:
        """Copy slot ``b``'s state (positions and velocities up to date: kinematics and com velocities rerun)."""
        m = robot.model
        mujoco.mj_kinematics(m, data)
        mujoco.mj_comPos(m, data)
        mujoco.mj_comVel(m, data)
        N = len(robot.limb_body)
        self.qpos[b, 1 : N + 1] = data.qpos[robot.qpos_adr]
        self.qvel[b, 1 : N + 1] = data.qvel[robot.dof_adr]
        self.touch[b, 1 : N + 1] = data.sensordata[robot.touch_adr]
        rows = self.rows[b]
        self.xpos[b] = data.xpos[rows]
        self.cvel[b] = data.cvel[rows]
        self.com[b] = data.subtree_com[robot.torso_body]
        self.R[b] = data.xmat[robot.torso_body].reshape(3, 3)

    def assemble(self) -> tuple[np.ndarray, np.ndarray]:
        """``(nodes (B, P, NODE_DIM), torso (B, 15))``: node features and the global robot part after the height
        (orientation 9, linear and angular velocity in the torso frame)."""
        R = self.R
        rel = self.xpos - self.xpos[:, :1]
        w, r = self.cvel[..., :3], self.xpos - self.com[:, None]
        v = self.cvel[..., 3:].copy()  # + w x r, written out (np.cross is slow on small arrays)
        v[..., 0] += w[..., 1] * r[..., 2] - w[..., 2] * r[..., 1]
        v[..., 1] += w[..., 2] * r[..., 0] - w[..., 0] * r[..., 2]
        v[..., 2] += w[..., 0] * r[..., 1] - w[..., 1] * r[..., 0]
        out = self.nodes
        out[:] = self.static
        out[..., JOINT_ANGLE] = self.qpos
        out[..., JOINT_VELOCITY] = self.qvel
        out[..., POSITION] = np.einsum("bji,bnj->bni", R, rel)
        out[..., VELOCITY] = np.einsum("bji,bnj->bni", R, v)
        out[..., TOUCH] = self.touch
        out[~self.mask] = 0.0
        omega = np.einsum("bji,bj->bi", R, self.cvel[:, 0, :3])
        torso = np.concatenate([R.reshape(-1, 9), out[:, 0, VELOCITY], omega], axis=1)
        return out, torso
