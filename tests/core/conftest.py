"""Fixtures of the core's tests: ``dtype``, the floating dtypes the numeric tests run under (as e3nn's
``float_tolerance`` fixture; the tolerance of each is ``symdesign.testing.float_tolerance(dtype)``)."""

from __future__ import annotations

import numpy as np
import pytest

from symdesign.testing import FLOAT_DTYPES


@pytest.fixture(scope="session", params=FLOAT_DTYPES)
def dtype(request: pytest.FixtureRequest) -> np.dtype:
    """Each of :data:`symdesign.testing.FLOAT_DTYPES` as a numpy dtype (``getattr(torch, dtype.name)`` for torch).

    Session-scoped, so that hypothesis tests may use it (it holds no state between examples).
    """
    return np.dtype(request.param)
