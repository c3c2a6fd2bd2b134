"""Benchmark: subgroups, lattice and K = 3 space for large n, against brute force at n = 24 (same run).

Run: ``python benchmarks/bench_lattice.py``. Prints seconds and ratios; asserts nothing.
"""

from __future__ import annotations

import time

import networkx as nx

import symdesign as sd
from symdesign import testing
from symdesign.groups import dihedral as dihedral_module


def build(n: int, K: int = 3) -> tuple[float, int, int, int]:
    """Seconds to enumerate the subgroups, build the lattice graph and the K-space (points and graph) from scratch."""
    dihedral_module._GROUPS.pop((n, "plus"), None)  # forget the memoised group
    t0 = time.process_time()
    G = sd.Dihedral(n)
    subs = G.subgroups()
    L = sd.Lattice.of(G)
    L.graph  # noqa: B018  (build the networkx graph)
    S = sd.SymmetrySpace(G, K)
    S.points  # noqa: B018
    S.graph  # noqa: B018
    return time.process_time() - t0, len(subs), L.graph.number_of_edges(), len(S.points)


def brute(n: int) -> float:
    """Seconds for brute force: closures of all pairs, inclusion of all pairs, transitive reduction."""
    t0 = time.process_time()
    G = sd.Dihedral(n)
    sets = list(testing.brute_force_subgroups(G))
    inc = nx.DiGraph()
    inc.add_nodes_from(sets)
    inc.add_edges_from((a, b) for a in sets for b in sets if a < b)
    nx.transitive_reduction(inc)
    return time.process_time() - t0


def best_of(fn, *args, repeat: int = 3):
    runs = [fn(*args) for _ in range(repeat)]
    return min(runs, key=lambda r: r[0] if isinstance(r, tuple) else r)


def main() -> None:
    for n in (24, 360, 5040):
        secs, subs, edges, points = best_of(build, n, repeat=3 if n < 5040 else 1)
        print(f"n = {n:>5}: {subs:>6} subgroups, {edges:>6} covering pairs, {points:>6} K=3 points: {secs:8.4f} s")
    ours = best_of(build, 24)[0]
    bf = best_of(brute, 24)
    print(f"n = 24 brute force (closures of pairs + inclusion + transitive reduction): {bf:.4f} s; "
          f"closed form is {bf / ours:.1f}x faster")


if __name__ == "__main__":
    main()
