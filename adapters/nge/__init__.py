"""An NGE-like evolutionary designer made symmetry-aware: symmetric mutations, a loop, and SARD's symmetry search.

NGE (Wang et al., 2019) evolves a population of design graphs with three mutations, add limb / delete limb /
perturb attributes (mix 0.2 / 0.2 / 0.6), and culls the worst half each generation. Here every mutation acts on
one *orbit* of the point's group (of the upper group ``G'`` at a midpoint ``(G, G', t)``) and every child then
passes through the symmetry maps (:func:`symdesign.project_vectors`, :func:`symdesign.symmetrize_scalars`), so
each child is symmetric under the point in force; depth, child-count and attribute bounds are kept. SARD + NGE
chooses that point each generation with :class:`symdesign.search.SymmetrySearch` from the children's mean fitness.

The package has one module per job; every public name is importable from ``symdesign.adapters.nge`` itself:

* ``mutation``: the adapter proper: :class:`MutationConfig`, :func:`mutate_population` (and :func:`mutate` for one
  design), the :class:`Mutation` record, :func:`inherit` (controller parameters, node by node),
  :func:`feasible_mutations`, :func:`random_population` and :func:`check_population`.
* ``selection``: :func:`cull_and_refill` (NGE's), :func:`tournament` and the :func:`ranking` they share.
* ``evolution``: :class:`Evolution`, the loop: evaluation through any ``concurrent.futures.Executor`` (a process
  pool, a Dask ``distributed.Client`` or its ``get_executor()``; :class:`SerialExecutor` by default), failures and
  timeouts recorded, atomic JSON checkpoints (:mod:`symdesign.io`) that resume exactly; :class:`EvolutionConfig`.
* ``history``: the JSON-lines history (:func:`read_history`, :func:`write_history`, :func:`append_record`) and
  :func:`plot_history` (matplotlib, imported when called).
* ``fitness``: :class:`TargetFitness`, a fast analytic fitness (minus the distance to a target design) for tests,
  examples and benchmarks.

Every random draw comes from seeded ``numpy.random.Generator`` objects held by the loop and the search, made in the
calling process in a fixed order: serial, process-pool and Dask runs with one seed give the same history.

Examples
--------
>>> import symdesign as sd
>>> from symdesign.search import SymmetrySearch
>>> G = sd.Dihedral(4)
>>> fitness = TargetFitness.radial(G, depth=2)                 # its optimum is G-symmetric
>>> population = random_population(G, 8, seed=0)
>>> search = SymmetrySearch(sd.SymmetrySpace(G, K=1), seed=0)
>>> evo = Evolution(fitness, population, EvolutionConfig(generations=3), search=search)
>>> records = evo.run()
>>> [r["generation"] for r in records], records[-1]["evaluations"]
([0, 1, 2, 3], 20)
"""

from __future__ import annotations

from .evolution import Evolution, EvolutionConfig, SerialExecutor
from .fitness import TargetFitness
from .history import append_record, plot_history, read_history, write_history
from .mutation import (
    MUTATIONS,
    Mutation,
    MutationConfig,
    check_population,
    feasible_mutations,
    inherit,
    mutate,
    mutate_population,
    random_population,
)
from .pool import WorkerDied, WorkerPool
from .selection import cull_and_refill, ranking, tournament

__all__ = [
    "MUTATIONS",
    "Evolution",
    "EvolutionConfig",
    "Mutation",
    "MutationConfig",
    "SerialExecutor",
    "TargetFitness",
    "WorkerDied",
    "WorkerPool",
    "append_record",
    "check_population",
    "cull_and_refill",
    "feasible_mutations",
    "inherit",
    "mutate",
    "mutate_population",
    "plot_history",
    "random_population",
    "ranking",
    "read_history",
    "tournament",
    "write_history",
]
