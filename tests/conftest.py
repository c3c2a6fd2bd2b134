"""Hypothesis profiles: ``ci`` (the default, 200 examples a property) and ``dev`` (quick, 30)."""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

settings.register_profile("ci", max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow],
                          print_blob=True)
settings.register_profile("dev", max_examples=30, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

try:  # tiny networks and a 2-core machine: one torch thread is faster and avoids oversubscription
    import torch

    torch.set_num_threads(1)
except ImportError:  # the core's tests run without torch
    pass
