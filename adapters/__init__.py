"""Adapters that make existing design learners symmetry-aware (installed as ``symdesign.adapters``)."""

from __future__ import annotations
