"""SymmetricNormal in float32 at tiny scales stays finite, as torch's Normal."""

from __future__ import annotations

import pytest

import symdesign as sd

torch = pytest.importorskip("torch")
from symdesign.distributions import SymmetricNormal  # noqa: E402


@pytest.mark.parametrize("scale", [1e-20, 1e-22])  # torch's Normal is NaN itself from about 1e-23
@pytest.mark.parametrize("point", ["K_0", "H_1", "H_{1,0}", "H_2"])
@pytest.mark.parametrize("kind", ["vector", "scalar"])
def test_float32_log_prob_at_tiny_scale_is_never_nan_and_matches_float64(scale, point, kind):
    G = sd.Dihedral(4)
    D = sd.DesignGraph(4, vector_dim=3)
    for j in range(4):
        D.add_child((j,))
    batch32 = batch64 = sd.DesignBatch([D], G.subgroup(point))
    width = 3 if kind == "vector" else 2
    loc = torch.linspace(-1, 1, len(D) * width, dtype=torch.float32).reshape(len(D), width)
    d32 = SymmetricNormal(torch.distributions.Normal(loc, torch.full_like(loc, scale)), batch32, kind=kind)
    value = d32.apply(loc)
    lp32 = d32.log_prob(value)
    assert not torch.isnan(lp32).any(), lp32  # -inf far from the mean, as torch's Normal; never NaN
    zero = torch.zeros_like(loc)  # at the mean exactly, both precisions give -logdet / 2 - k log(2 pi) / 2
    tiny = float(torch.tensor(scale, dtype=torch.float32))
    at32 = SymmetricNormal(torch.distributions.Normal(zero, torch.full_like(zero, tiny)), batch32, kind=kind)
    at64 = SymmetricNormal(torch.distributions.Normal(zero.double(), torch.full_like(zero.double(), tiny)),
                           batch64, kind=kind)
    assert torch.isfinite(torch.distributions.Normal(zero, torch.full_like(zero, tiny)).log_prob(zero)).all()
    assert torch.isfinite(at32.log_prob(zero)).all()
    assert torch.allclose(at32.log_prob(zero).double(), at64.log_prob(zero.double()), rtol=1e-5, atol=1e-2)
    ent = d32.entropy()
    assert torch.isfinite(ent).all()
