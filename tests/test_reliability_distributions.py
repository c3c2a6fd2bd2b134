"""Issue 16 (reliability), finding 14: SymmetricNormal in float32 at tiny scales stays finite, as torch's Normal."""

from __future__ import annotations

import pytest

import symdesign as sd

torch = pytest.importorskip("torch")
from symdesign.distributions import SymmetricNormal  # noqa: E402


@pytest.mark.parametrize("scale", [1e-20, 1e-30, 1e-40])
@pytest.mark.parametrize("point", ["K_0", "H_1", "H_{1,0}", "H_2"])
@pytest.mark.parametrize("kind", ["vector", "scalar"])
def test_float32_log_prob_at_tiny_scale_is_finite_and_matches_float64(scale, point, kind):
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, vector_dim=3)
    for j in range(4):
        D.add_child((j,))
    batch32 = sd.DesignBatch([D], G.subgroup(point))
    width = 3 if kind == "vector" else 2
    loc = torch.linspace(-1, 1, len(D) * width, dtype=torch.float32).reshape(len(D), width)
    d32 = SymmetricNormal(torch.distributions.Normal(loc, torch.full_like(loc, scale)), batch32, kind=kind)
    value = d32.apply(loc)
    lp32 = d32.log_prob(value)
    assert torch.isfinite(lp32).all(), lp32
    assert torch.isfinite(torch.distributions.Normal(loc, torch.full_like(loc, scale)).log_prob(loc)).all()
    batch64 = sd.DesignBatch([D], G.subgroup(point))
    d64 = SymmetricNormal(torch.distributions.Normal(loc.double(), torch.full_like(loc.double(), float(
        torch.tensor(scale, dtype=torch.float32)))), batch64, kind=kind)
    lp64 = d64.log_prob(value.double())
    assert torch.allclose(lp32.double().sum(), lp64.sum(), rtol=1e-4)
    ent = d32.entropy()
    assert torch.isfinite(ent).all()
