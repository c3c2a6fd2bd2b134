"""Draw the documentation's pictures: the Dih_4 subgroup lattice (K = 3 space) and a projected design.

Run by ``make docs``; writes ``docs/img/*.png`` with matplotlib's non-interactive Agg backend.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import symdesign as sd  # noqa: E402

OUT = Path(__file__).parent / "img"


def lattice_positions(G: sd.Dihedral) -> dict[sd.Subgroup, tuple[float, float]]:
    """Subgroups placed in rows by order, evenly spread within a row."""
    rows: dict[int, list[sd.Subgroup]] = {}
    for H in G.subgroups():
        rows.setdefault(H.order, []).append(H)
    pos = {}
    for level, order in enumerate(sorted(rows)):
        row = rows[order]
        for i, H in enumerate(row):
            pos[H] = (i - (len(row) - 1) / 2, float(level))
    return pos


def draw_lattice(path: Path) -> None:
    G = sd.Dihedral(4)
    S = sd.SymmetrySpace(G, K=3)
    pos = lattice_positions(G)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for lo, hi in sd.Lattice.of(G).edges:
        (x0, y0), (x1, y1) = pos[lo], pos[hi]
        ax.plot([x0, x1], [y0, y1], color="0.6", zorder=1)
        for k in range(1, S.K):
            t = k / S.K
            ax.scatter([x0 + t * (x1 - x0)], [y0 + t * (y1 - y0)], s=10, color="tab:orange", zorder=2)
    K0 = G.subgroup("K_0")
    for H, (x, y) in pos.items():
        color = "tab:blue" if H in sd.Lattice.of(G).neighbors(K0) else "white"
        ax.text(x, y, f"${H.name}$", ha="center", va="center", fontsize=11, zorder=3,
                bbox={"boxstyle": "round", "facecolor": color, "alpha": 0.35 if color != "white" else 1.0})
    ax.set_title("Dih_4 lattice, K = 3 midpoints (dots), Neighbor(K_0) shaded", fontsize=10)
    ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def draw_projection(path: Path) -> None:
    G = sd.Dihedral(4)
    rng = np.random.default_rng(3)
    D = sd.DesignGraph(4, vector_dim=2)
    for j in range(4):
        D.add_child((j,))
    D.set_attributes(vectors=G.slot_vectors().repeat(2, 0)[[0, 2, 4, 6, 1, 3, 5, 7]] * 0.6
                     + rng.normal(scale=0.25, size=(8, 2)))
    points = [G.trivial, G.subgroup("K_0"), sd.Midpoint(G.subgroup("K_0"), G.subgroup("H_{2,0}"), Fraction(1, 3)),
              G.subgroup("H_{2,0}"), G.whole]
    fig, axes = plt.subplots(1, len(points), figsize=(3 * len(points), 3.2))
    parents = D.parent_indices()
    for ax, p in zip(axes, points):
        z = sd.project_vectors(D, p, D.vectors)
        start = np.where(parents[:, None] >= 0, z[np.maximum(parents, 0)], 0.0)
        for v in range(len(D)):
            ax.plot([start[v, 0], start[v, 0] + z[v, 0]], [start[v, 1], start[v, 1] + z[v, 1]], lw=3,
                    color=f"C{sd.orbits(D, sd.point_endpoints(p)[1]).orbit_id[v] % 10}")
        ax.scatter([0], [0], s=120, color="k")
        ax.axhline(0, color="0.85", lw=0.8)
        ax.set_aspect("equal")
        ax.set_xlim(-1.6, 1.6)
        ax.set_ylim(-1.6, 1.6)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(p.name if isinstance(p, sd.Subgroup) else p.paper_name, fontsize=9)
    fig.suptitle("One random design (left) projected onto each symmetry; colours are upper-group orbits")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    OUT.mkdir(exist_ok=True)
    for name, draw in (("dih4-lattice.png", draw_lattice), ("projected-design.png", draw_projection)):
        draw(OUT / name)
        print("wrote", OUT / name)
