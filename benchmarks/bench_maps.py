"""Benchmark: the index-form symmetry maps against the paper's formula computed with dense matrices.

Run: ``python benchmarks/bench_maps.py``. Every ratio is against a baseline measured in the same run; asserts
nothing. Threads are pinned to 1 and times are CPU time of this process, so that other load on the machine
barely moves the numbers.
"""

from __future__ import annotations

import numpy as np
import torch
from _timing import timeit

import symdesign as sd
from symdesign import testing

torch.set_num_threads(1)


def design_64() -> sd.DesignGraph:
    """A Dih_8-symmetric design of 64 nodes: 8 nodes in a tree of depth 3 below each of the 8 root slots."""
    D = sd.DesignGraph(8, vector_dim=3)
    for j in range(8):
        for _ in range(3):
            D.add_child((j,))
        for c in range(2):
            D.add_child((j, c))
            D.add_child((j, c))
    assert len(D) == 64
    return D


def dense_baseline(D: sd.DesignGraph, H: sd.Subgroup, lib):
    """The literal formula computed well: one pair of dense matrix products per group element, batched."""
    Ms = [g.matrix_nd(3) for g in H.elements]
    Ps = [testing.dense_permutation(D, ~g) for g in H.elements]
    if lib is torch:
        Ms = [torch.tensor(M) for M in Ms]
        Ps = [torch.tensor(P) for P in Ps]

    def run(c):  # c: (B, 3, |V|)
        out = 0
        for M, P in zip(Ms, Ps):
            out = out + M @ c @ P
        return out / len(Ms)

    return run


def main() -> None:
    G = sd.Dihedral(8)
    H = G.whole
    D = design_64()
    N = len(D)
    rng = np.random.default_rng(0)
    z = rng.normal(size=(1024, N, 3))
    c = np.ascontiguousarray(z.transpose(0, 2, 1))
    zt, ct = torch.tensor(z), torch.tensor(c)

    dense_np, dense_t = dense_baseline(D, H, np), dense_baseline(D, H, torch)
    np.testing.assert_allclose(dense_np(c).transpose(0, 2, 1), sd.project_vectors(D, H, z), atol=1e-10)
    t_dense_np = timeit(lambda: dense_np(c))
    t_ours_np = timeit(lambda: sd.project_vectors(D, H, z))
    t_dense_t = timeit(lambda: dense_t(ct))
    t_ours_t = timeit(lambda: sd.project_vectors(D, H, zt))
    print(f"Pi_G, G = Dih_8 (|G| = 16), 1024 designs x {N} nodes x 3-D:")
    print(f"  numpy: dense formula {t_dense_np * 1e3:7.2f} ms, index form {t_ours_np * 1e3:7.2f} ms "
          f"-> {t_dense_np / t_ours_np:5.1f}x faster")
    print(f"  torch: dense formula {t_dense_t * 1e3:7.2f} ms, index form {t_ours_t * 1e3:7.2f} ms "
          f"-> {t_dense_t / t_ours_t:5.1f}x faster")

    # A ragged batch: 4096 Dih_4-symmetric designs of 8..40 nodes, each its own skeleton.
    G4 = sd.Dihedral(4)
    shapes = []
    for k in range(1, 10):  # k nodes below each of the 4 slots: 4 (k + 1) nodes, 8..40
        E = sd.DesignGraph(4, vector_dim=3)
        parent = (0,)
        for _ in range(k):
            parent = E.add_child(parent) if rng.random() < 0.5 else E.add_child((0,))
        shapes.append(sd.symmetrize(E, G4.whole))  # slot 0's tree copied to all four slots
    designs = [shapes[i] for i in rng.integers(0, len(shapes), size=4096)]
    points = [G4.subgroup(name) for name in rng.choice(["H_{1,0}", "H_{2,0}", "K_0", "H_1", "H_4"], size=4096)]
    batch = sd.DesignBatch(designs, points)
    zr = rng.normal(size=(batch.num_nodes, 3))
    zrt = torch.tensor(zr)
    idx = batch.representatives
    idxt = torch.as_tensor(idx)
    t_gather_np = timeit(lambda: np.take(zr, idx, axis=0))
    t_ragged_np = timeit(lambda: batch.project_vectors(zr))
    t_gather_t = timeit(lambda: zrt.index_select(0, idxt))
    t_ragged_t = timeit(lambda: batch.project_vectors(zrt))
    print(f"ragged batch: 4096 designs of 8-40 nodes ({batch.num_nodes} nodes) under Dih_4 subgroups:")
    print(f"  numpy: one gather {t_gather_np * 1e3:6.2f} ms, Pi {t_ragged_np * 1e3:6.2f} ms "
          f"-> {t_ragged_np / t_gather_np:4.1f}x the gather")
    print(f"  torch: one gather {t_gather_t * 1e3:6.2f} ms, Pi {t_ragged_t * 1e3:6.2f} ms "
          f"-> {t_ragged_t / t_gather_t:4.1f}x the gather")
    t_pack = timeit(lambda: sd.DesignBatch(designs, points), repeat=3, number=1)
    print(f"  packing the batch (orbits cached): {t_pack * 1e3:.1f} ms")

    key = D.skeleton_key
    t_pre = timeit(lambda: sd.maps.orbits_of_skeleton(key, H))
    t_hit = timeit(lambda: sd.orbits(D, H), number=100)
    print(f"orbits precomputation, {N} nodes, Dih_8: {t_pre * 1e3:.3f} ms uncached, {t_hit * 1e6:.1f} us cached")


if __name__ == "__main__":
    main()
