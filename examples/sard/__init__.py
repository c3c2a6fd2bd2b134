"""The SARD reference pipeline on MuJoCo: designs to simulated robots, the paper's six tasks, training, experiment
grids and their report. Its own package, ``symdesign-examples`` (``examples/pyproject.toml``, installed editable by
``make install``: ``python -m sard.train`` and the scripts ``sard-train``, ``sard-experiments``, ``sard-report`` and
``sard-demo`` work from any directory); the core wheel does not contain it.

The modules, in the order data flows (a design in, a report out):

* :mod:`sard.robots`: the builder's conventions and its public names, from four modules: :mod:`sard.robot_bounds`
  (attribute bounds), :mod:`sard.robot_builder` (``DesignGraph -> MjSpec``), :mod:`sard.robot_cache` (the
  content-keyed compile cache, ``MjModel``) and :mod:`sard.robot_export` (MJCF export, the model's symmetry check).
* :mod:`sard.mjcf_import`: existing MJCF robots as designs (gymnasium's Ant, the "Handcrafted Robot").
* :mod:`sard.arenas`: the worlds (floor plane, heightfield, goal marker, box; the planar tasks' floors and fluid) and
  the terrain generators.
* :mod:`sard.observations`: the observation layout (named node-feature columns, spaces, edge list) and the buffers
  that assemble many robots' observations at once; shared by the envs and the policies.
* :mod:`sard.env`: the base environment :class:`~sard.env.SardEnv` and the settings common to all tasks.
* :mod:`sard.tasks`: the six tasks of the paper's appendix as gymnasium 1.x environments (``symdesign/...``).
* :mod:`sard.planar`: Transform2Act's three planar tasks of the paper's Table 7 (Swimmer, 2D Locomotion, Gap Crosser).
* :mod:`sard.vec_env`: a vectorised environment stepping many designs in one call.
* :mod:`sard.config`: :class:`~sard.config.TrainConfig`, one run's settings (the paper's and a CPU preset).
* :mod:`sard.policies`: the GNN towers of the skeleton, attribute and control stages
  (:class:`~sard.policies.EpisodeStage`) and the value network, over :class:`~sard.policies.PolicyInput`.
* :mod:`sard.sampler`: one PPO batch of the design MDP (:class:`~sard.sampler.RolloutBatch`).
* :mod:`sard.ppo`: GAE and the clipped PPO update.
* :mod:`sard.train`: the training loop (Algorithm 2) with the symmetry search, checkpoints and its command line.
* :mod:`sard.gait`: the open-loop sine gait and its hill-climbing fitness (SARD + NGE's controller).
* :mod:`sard.methods`: the methods of the paper's comparisons (names to config fields) and the run spec.
* :mod:`sard.experiments`: grids of methods x tasks x seeds from one TOML file, run or resumed.
* :mod:`sard.report`: the report page and its command line, from :mod:`sard.report_runs` (reading the run files),
  :mod:`sard.report_tables` (tables, Welch's tests), :mod:`sard.report_plots` (curves, symmetry trajectories) and
  :mod:`sard.report_replay` (the best robots' renders).
* :mod:`sard.render`: off-screen rendering (PNG, GIF/MP4) with a clear message where no GL backend exists.
* :mod:`sard.demo`: the first thing to run (``make demo``): train on LocomotionFlat within ten minutes, then report.

Needs ``mujoco>=4.0.1``, ``gymnasium>=1.0`` (and ``imageio`` to write images/videos); the training modules need
``torch``.
"""

from __future__ import annotations

import os

# MuJoCo reads MUJOCO_GL once, at its first import: default to headless EGL unless the caller chose a backend.
os.environ.setdefault("MUJOCO_GL", "egl")
# OpenMP (torch's libgomp) reads OMP_WAIT_POLICY once, when torch is first imported: waiting threads sleep instead of
# spinning, so an update's idle threads do not take cores from its working ones (sard.workers.learner_threads).
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
