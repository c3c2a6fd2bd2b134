"""Selection policies: NGE's cull-and-refill and tournament selection with elitism.

Both take the population's fitness (failed evaluations as ``-inf``) and a generator and return the indices kept
and one parent index per child to make.

Examples
--------
>>> import numpy as np
>>> ranking(np.array([1.0, 3.0, -np.inf, 3.0]))
array([1, 3, 0, 2])
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from symdesign.validation import check_int, check_real

__all__ = ["cull_and_refill", "ranking", "tournament"]


def ranking(fitness: np.ndarray) -> np.ndarray:
    """Indices from best to worst (failed evaluations, ``-inf``, last); ties by index.

    Examples
    --------
    >>> ranking(np.array([0.5, 2.0, 0.5]))
    array([1, 0, 2])
    """
    return np.argsort(-fitness, kind="stable")


def cull_and_refill(fitness: Sequence[float], rng: np.random.Generator,
                    cull_fraction: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """NGE's selection: cull the worst ``cull_fraction`` and refill with children of uniformly drawn survivors.

    Returns ``(survivors, parents)``: indices of the individuals kept (best first) and one parent per child.
    Failed evaluations (``-inf``) are culled first; ties go to the lower index.

    Examples
    --------
    >>> import numpy as np
    >>> kept, parents = cull_and_refill([1.0, 4.0, 3.0, -np.inf], np.random.default_rng(0))
    >>> kept, sorted(set(parents) - set(kept))
    (array([1, 2]), [])
    """
    cull_fraction = check_real(cull_fraction, "cull_fraction", low=0.0, high=1.0, low_open=True, high_open=True)
    f = np.asarray(fitness, dtype=np.float64)
    n_cull = min(max(int(round(cull_fraction * len(f))), 1), len(f) - 1)
    if n_cull < 1:
        raise ValueError(f"fitness must hold at least 2 individuals for cull-and-refill, got {len(f)}")
    survivors = ranking(f)[: len(f) - n_cull]
    return survivors, survivors[rng.integers(len(survivors), size=n_cull)]


def tournament(fitness: Sequence[float], rng: np.random.Generator, size: int = 3,
               elite: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Tournament selection with elitism: keep the ``elite`` best, and each other place goes to the child of the
    best of ``size`` contestants drawn uniformly with replacement.

    Returns ``(elites, parents)``.

    Examples
    --------
    >>> import numpy as np
    >>> elites, parents = tournament([1.0, 4.0, 3.0, 0.0], np.random.default_rng(0), size=4, elite=1)
    >>> elites, len(parents)
    (array([1]), 3)
    """
    size = check_int(size, "size", low=1)
    elite = check_int(elite, "elite", low=0)
    f = np.asarray(fitness, dtype=np.float64)
    if not 0 <= elite < len(f):
        raise ValueError(f"elite must lie in [0, {len(f)}) for a population of {len(f)}, got {elite}")
    contestants = rng.integers(len(f), size=(len(f) - elite, size))
    winners = contestants[np.arange(len(contestants)), np.argmax(f[contestants], axis=1)]
    return ranking(f)[:elite], winners
