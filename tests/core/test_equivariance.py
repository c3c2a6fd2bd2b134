"""symdesign.testing.equivariance_error and assert_equivariant on users' maps and policies."""

from __future__ import annotations

import numpy as np
import pytest

import symdesign as sd
from symdesign import testing

torch = pytest.importorskip("torch")


def _design():
    D = sd.DesignGraph(4, scalar_dim=2, vector_dim=3)
    for j in range(4):
        D.add_child((j,))
    return D


@pytest.mark.parametrize("name", ["H_1", "K_0", "H_{1,0}", "H_{2,1}"])
def test_the_maps_are_equivariant(name):
    G, D = sd.Dihedral(4), _design()
    H = G.subgroup(name)

    def maps(z, s):
        return sd.project_vectors(D, H, z), sd.symmetrize_scalars(D, H, s, mode="mean")

    assert testing.equivariance_error(maps, D, H) < 1e-12
    testing.assert_equivariant(maps, D, H)


def test_a_per_node_torch_policy_in_float32():
    G, D = sd.Dihedral(4), _design()
    lin = torch.nn.Linear(2, 2)

    def policy(z, s):  # scalars by an MLP, vectors scaled by an invariant: equivariant under every g
        return z * s[:, :1].pow(2), lin(s)

    z, s = torch.randn(len(D), 3), torch.randn(len(D), 2)
    with torch.no_grad():
        testing.assert_equivariant(policy, D, G.whole, vectors=z, scalars=s)
        out = policy(z, s)
    assert out[0].dtype == torch.float32


def test_non_equivariant_maps_fail_with_a_clear_message():
    G, D = sd.Dihedral(4), _design()
    shifted = np.zeros((len(D), 3))
    shifted[0, 1] = 1.0

    def translate(z, s):
        return z + shifted, None

    assert testing.equivariance_error(translate, D, G.subgroup("H_1")) == pytest.approx(1.0)
    with pytest.raises(AssertionError, match=r"not equivariant under H_1: max error 1 at rho\^"):
        testing.assert_equivariant(translate, D, G.subgroup("H_1"))
    with pytest.raises(AssertionError, match="not equivariant under K_0"):
        testing.assert_equivariant(lambda z, s: (None, s[::-1].copy()), D, G.subgroup("K_0"))


def test_errors():
    G, D = sd.Dihedral(4), _design()
    D.remove((1, 0))
    with pytest.raises(AssertionError, match="not closed under"):
        testing.assert_equivariant(lambda z, s: (z, s), D, G.whole)
    with pytest.raises(TypeError, match="fn must return a pair"):
        testing.assert_equivariant(lambda z, s: z, _design(), G.whole)
    with pytest.raises(ValueError, match="the point lives in Dih_3"):
        testing.equivariance_error(lambda z, s: (z, s), _design(), sd.Dihedral(3).whole)
