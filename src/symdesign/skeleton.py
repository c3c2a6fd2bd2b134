"""Skeleton actions: one step of the skeleton MDP on a :class:`~symdesign.design.DesignGraph` (paper section 3).

Every node acts at once with one of :class:`SkeletonAction` (NoChange, AddJoint, DelJoint);
:func:`skeleton_action_mask` says which actions are legal where, and :func:`apply_skeleton_actions` applies a step.

Examples
--------
>>> from symdesign.design import DesignGraph
>>> apply_skeleton_actions(DesignGraph(2), [1, 0]).nodes
((0,), (1,), (0, 0))
"""

from __future__ import annotations

from enum import IntEnum
from functools import lru_cache

import numpy as np

from .design import MAX_DEPTH, DesignGraph
from .validation import check_flag, check_int

__all__ = ["SkeletonAction", "apply_skeleton_actions", "skeleton_action_mask"]


class SkeletonAction(IntEnum):
    """The skeleton design actions of the paper (Transform2Act's coding).

    Examples
    --------
    >>> SkeletonAction(1), int(SkeletonAction.DEL_JOINT)
    (<SkeletonAction.ADD_JOINT: 1>, 2)
    """

    NO_CHANGE = 0
    ADD_JOINT = 1
    DEL_JOINT = 2


_ADD_JOINT, _DEL_JOINT = int(SkeletonAction.ADD_JOINT), int(SkeletonAction.DEL_JOINT)


def _check_actions(design: DesignGraph, actions: object) -> np.ndarray:
    """The actions as an int array, one per node, each 0, 1 or 2 (a tensor or integral floats are accepted).

    Examples
    --------
    >>> from symdesign.design import DesignGraph
    >>> _check_actions(DesignGraph(2), [1.0, 0.0])
    array([1, 0])
    """
    a = np.asarray(actions.detach().cpu().numpy() if hasattr(actions, "detach") else actions)  # type: ignore
    if a.dtype.kind not in "iuf":
        raise TypeError(f"actions must be integers 0 (NoChange), 1 (AddJoint) or 2 (DelJoint), got dtype {a.dtype}")
    if a.shape != (len(design),):
        raise ValueError(f"actions must have shape ({len(design)},) (one per node), got {a.shape}")
    if not np.issubdtype(a.dtype, np.integer):
        if not np.all(np.isfinite(a)) or not np.all(a == np.round(a)):
            raise TypeError(f"actions must be integers 0 (NoChange), 1 (AddJoint) or 2 (DelJoint), got {a}")
        a = a.astype(np.int64)
    bad = (a < 0) | (a > 2)
    if bad.any():
        raise ValueError(f"actions must be 0, 1 or 2; got {a[bad][:5]} at nodes {np.flatnonzero(bad)[:5]}")
    return a


def skeleton_action_mask(
    design: DesignGraph, max_depth: int | None = None, max_children: int | None = None, delete_root_slots: bool = False
) -> np.ndarray:
    """Which actions are legal at each node: a bool array ``(len(nodes), 3)`` (NoChange, AddJoint, DelJoint).

    AddJoint needs depth < ``max_depth`` (and < :data:`MAX_DEPTH`) and fewer than ``max_children`` children;
    DelJoint needs a leaf (and,
    unless ``delete_root_slots``, not a root slot). NoChange is always legal.

    Examples
    --------
    >>> from symdesign.design import DesignGraph
    >>> D = DesignGraph(2); skeleton_action_mask(D, max_depth=1).astype(int)
    array([[1, 0, 0],
           [1, 0, 0]])
    >>> skeleton_action_mask(D, max_depth="3")
    Traceback (most recent call last):
    ...
    TypeError: max_depth must be an int, got '3' of type str
    """
    if not isinstance(design, DesignGraph):
        raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
    max_depth = None if max_depth is None else check_int(max_depth, "max_depth", low=0)
    max_children = None if max_children is None else check_int(max_children, "max_children", low=0)
    check_flag(delete_root_slots, "delete_root_slots")
    return _mask_of_skeleton(design.skeleton_key, max_depth, max_children, bool(delete_root_slots)).copy()


@lru_cache(maxsize=8192)
def _mask_of_skeleton(key: tuple, max_depth: int | None, max_children: int | None, delete_root_slots: bool,
                      ) -> np.ndarray:
    """:func:`skeleton_action_mask` of the skeleton ``key`` (:attr:`DesignGraph.skeleton_key`: ``n``, then the
    addresses in node order), read-only: it depends on the skeleton alone, so designs and steps share it.

    Examples
    --------
    >>> _mask_of_skeleton((2, (0,), (1,), (0, 0)), 3, 1, False).astype(int)
    array([[1, 0, 0],
           [1, 1, 0],
           [1, 1, 1]])
    """
    nodes = key[1:]
    children = dict.fromkeys(nodes, 0)
    for a in nodes:
        if len(a) > 1:
            children[a[:-1]] += 1
    depth_limit = MAX_DEPTH if max_depth is None else min(MAX_DEPTH, max_depth)
    mask = np.ones((len(nodes), 3), dtype=bool)
    for i, a in enumerate(nodes):
        mask[i, 1] = len(a) < depth_limit and (max_children is None or children[a] < max_children)
        mask[i, 2] = children[a] == 0 and (delete_root_slots or len(a) > 1)
    mask.setflags(write=False)
    return mask


def apply_skeleton_actions(
    design: DesignGraph,
    actions: object,
    max_depth: int | None = None,
    max_children: int | None = None,
    delete_root_slots: bool = False,
) -> DesignGraph:
    """Apply one skeleton step: every node acts at once on the current design; returns a new design.

    AddJoint appends a child with zero attributes; DelJoint removes a leaf; illegal actions (see
    :func:`skeleton_action_mask`) leave the node unchanged, which is the MDP's rule, so a policy should mask them.
    Nodes in one orbit acting alike keep a G-symmetric design G-symmetric (children are appended and compacted the
    same way everywhere).

    Examples
    --------
    >>> from symdesign.design import DesignGraph
    >>> D = DesignGraph(2)
    >>> E = apply_skeleton_actions(D, [SkeletonAction.ADD_JOINT, SkeletonAction.NO_CHANGE])
    >>> E.nodes
    ((0,), (1,), (0, 0))
    >>> apply_skeleton_actions(E, [0, 0, 2]).nodes
    ((0,), (1,))
    """
    if not isinstance(design, DesignGraph):
        raise TypeError(f"design must be a DesignGraph, got {type(design).__name__}")
    a = _check_actions(design, actions)
    mask = skeleton_action_mask(design, max_depth, max_children, delete_root_slots)
    out = design.copy()
    walk = out._walk()
    parents = {id(ch): node for _, node in walk for ch in node.children}
    legal = mask[np.arange(len(a)), a].tolist()
    for (addr, node), act, ok in zip(walk, a.tolist(), legal):  # plain ints: no enum lookup per node
        if not ok:
            continue
        if act == _ADD_JOINT:
            node.children.append(out._new_node())
        elif act == _DEL_JOINT:
            if len(addr) == 1:
                out._slots[addr[0]] = None
            else:
                parent = parents[id(node)]
                parent.children = [c for c in parent.children if c is not node]
    out._touch()
    return out

