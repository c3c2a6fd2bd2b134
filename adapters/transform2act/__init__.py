"""Make a Transform2Act-like design policy symmetry-aware, with PPO code left unchanged.

* :class:`T2APolicy` (:mod:`.policy`): the drop-in for Transform2Act (``Khrylx/Transform2Act``) and BodyGen
  (``Megumi-X/BodyGen``): their ``select_action(x, mean_action)`` / ``get_log_prob(x, action)``, design stages
  symmetric at a settable ``.point``, optional point conditioning (:func:`conditioned_dim`,
  :class:`ConditionedValue`), a general list of stages (:class:`T2AStage`). See ``docs/transform2act.md``.
* :class:`SymmetricDesignPolicy` (:mod:`.wrapper`): the general wrapper of any policy returning per-node
  ``Categorical`` / ``Normal`` distributions over packed designs; see ``docs/adapters.md``.
* :func:`from_t2a`, :class:`NodeMap`, :class:`AttributeLayout` (:mod:`.bodies`): Transform2Act's body rows as
  designs, and which row holds each design node.

Examples
--------
>>> import symdesign as sd
>>> from symdesign.adapters.transform2act import AttributeLayout, T2APolicy
>>> AttributeLayout(scalars=(2, 3, 4), vector=(0, 1)).width        # Transform2Act's Ant: 5 design columns
5
"""

from __future__ import annotations

from .bodies import AttributeLayout, NodeMap, from_t2a
from .policy import ConditionedValue, T2APolicy, T2AStage, conditioned_dim, t2a_stages
from .wrapper import (
    AsymmetricDesignError,
    DesignDistributions,
    Stage,
    SymmetricAttributes,
    SymmetricDesignPolicy,
    apply_symmetric_skeleton,
    apply_symmetric_skeletons,
    check_symmetric,
)

__all__ = ["AsymmetricDesignError", "AttributeLayout", "ConditionedValue", "DesignDistributions", "NodeMap", "Stage",
           "SymmetricAttributes", "SymmetricDesignPolicy", "T2APolicy", "T2AStage", "apply_symmetric_skeleton",
           "apply_symmetric_skeletons", "check_symmetric", "conditioned_dim", "from_t2a", "t2a_stages"]
