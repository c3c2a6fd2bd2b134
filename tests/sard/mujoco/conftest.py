"""Shared fixtures of the MuJoCo tests: random designs with in-bound attributes."""

from __future__ import annotations

import os
from collections.abc import Callable

import numpy as np
import pytest

import symdesign as sd

os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering; must precede mujoco's first import


def _random_design(n: int, seed: int, max_nodes: int = 12, max_depth: int = 3) -> sd.DesignGraph:
    """A random tree below ``n`` root slots; scalars uniform in [-1, 1], offsets with the horizontal part in the
    unit disc (so every group element keeps them in bounds) and limbs at least 0.1 m long."""
    rng = np.random.default_rng(seed)
    D = sd.DesignGraph(n, scalar_dim=3, vector_dim=3)
    while len(D) < max_nodes:
        candidates = [a for a in D.nodes if len(a) < max_depth]
        D.add_child(candidates[rng.integers(len(candidates))])
        if rng.random() < 0.2:
            break
    N = len(D)
    r = np.sqrt(rng.uniform(0.04, 1.0, N))
    phi = rng.uniform(0, 2 * np.pi, N)
    vectors = np.column_stack([r * np.cos(phi), r * np.sin(phi), rng.uniform(-1, 1, N)])
    D.set_attributes(scalars=rng.uniform(-1, 1, (N, 3)), vectors=vectors)
    return D


@pytest.fixture
def random_design() -> Callable[..., sd.DesignGraph]:
    """A factory ``random_design(n, seed, max_nodes=12, max_depth=3)``."""
    return _random_design


@pytest.fixture
def quad_design() -> sd.DesignGraph:
    """A 4-slot, 8-limb walker (hip and shin per leg), D4-symmetric in the plus layout."""
    D = sd.DesignGraph(4, scalar_dim=3, vector_dim=3)
    for j in range(4):
        D.add_child((j,))
    G = sd.Dihedral(4)
    hip, shin = np.array([0.5, 0.0, 0.0]), np.array([0.3, 0.0, -0.6])
    vectors = np.array([M @ v for v in (hip, shin) for M in G.matrices(3)[:4]])
    D.set_attributes(scalars=np.tile([0.0, 0.0, -1.0], (8, 1)), vectors=vectors)
    return D


def _symmetric_controls(D: sd.DesignGraph, H: sd.Subgroup, steps: int, mirror_sign: float, seed: int) -> np.ndarray:
    """Controls ``(steps, N)`` with ``u[alpha_g(v)] = s(g) u[v]`` for every ``g`` in ``H``, ``s(g) = 1`` for a
    rotation and ``mirror_sign`` for a mirror: ``u_v = mean_g s(g) f_{alpha_g^-1(v)}`` of random sinusoids ``f``."""
    rng = np.random.default_rng(seed)
    t = np.arange(steps)[:, None] * 0.04
    f = 0.8 * np.sin(2 * np.pi * rng.uniform(0.5, 2.0, len(D)) * t + rng.uniform(0, 2 * np.pi, len(D)))
    index = {a: i for i, a in enumerate(D.nodes)}
    u = np.zeros_like(f)
    for g in H.elements:
        s = mirror_sign if g.s else 1.0
        inverse = np.argsort(g.permutation)
        for i, a in enumerate(D.nodes):
            u[:, i] += s * f[:, index[(int(inverse[a[0]]), *a[1:])]]
    return u / len(H.elements)


@pytest.fixture
def symmetric_controls() -> Callable[..., np.ndarray]:
    """A factory ``symmetric_controls(D, H, steps, mirror_sign, seed)`` of controls that a symmetry ``g`` of ``H``
    maps onto themselves times ``mirror_sign`` for a mirror (1 for a rotation)."""
    return _symmetric_controls

