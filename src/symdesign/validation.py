"""Argument validators and RNG state: one place for the core, the adapters and the pipeline.

Each validator takes the value and the argument's name and returns the value in its canonical Python type, or
raises a ``TypeError`` (wrong type) or ``ValueError`` (wrong range) whose message names the argument and says what
was expected. Bools are never numbers here; numpy integer and float scalars are accepted; complex numbers are
refused.

Examples
--------
>>> check_int(3, "K", low=1)
3
>>> check_real(0.5, "epsilon", low=0.0, high=1.0)
0.5
>>> check_int(True, "K")
Traceback (most recent call last):
...
TypeError: K must be an int, got True of type bool
"""

from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np

__all__ = [
    "BIT_GENERATORS",
    "check_flag",
    "check_int",
    "check_real",
    "check_real_array",
    "check_seed",
    "rng_from_state",
    "rng_state",
]

#: The numpy bit generators a saved RNG state may name (an allowlist: a state never names an arbitrary attribute).
BIT_GENERATORS = ("PCG64", "PCG64DXSM", "MT19937", "Philox", "SFC64")


def check_int(x: object, name: str, *, low: int | None = None, high: int | None = None) -> int:
    """``int(x)`` for an integer (Python or numpy, not a bool) in ``[low, high]``.

    Examples
    --------
    >>> check_int(np.int64(3), "K", low=1)
    3
    >>> check_int(0, "K", low=1)
    Traceback (most recent call last):
    ...
    ValueError: K must be an int >= 1, got 0
    """
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Integral):
        raise TypeError(f"{name} must be an int, got {x!r} of type {type(x).__name__}")
    value = int(x)
    if low is not None and value < low:
        bound = f">= {low}" if high is None else f"in [{low}, {high}]"
        raise ValueError(f"{name} must be an int {bound}, got {value}")
    if high is not None and value > high:
        bound = f"<= {high}" if low is None else f"in [{low}, {high}]"
        raise ValueError(f"{name} must be an int {bound}, got {value}")
    return value


def check_real(x: object, name: str, *, low: float | None = None, high: float | None = None,
               finite: bool = True, low_open: bool = False, high_open: bool = False) -> float:
    """``float(x)`` for a real number (Python or numpy, not a bool, not complex) in the given range.

    Parameters
    ----------
    x : object
        The value.
    name : str
        The argument's name, for the message.
    low, high : float, optional
        Bounds, closed unless ``low_open`` / ``high_open``.
    finite : bool
        Refuse NaN and infinities (default).

    Examples
    --------
    >>> check_real(np.float32(0.25), "atol", low=0.0)
    0.25
    >>> check_real(1.0, "ema_decay", low=0.0, high=1.0, low_open=True, high_open=True)
    Traceback (most recent call last):
    ...
    ValueError: ema_decay must lie in (0.0, 1.0), got 1.0
    >>> check_real(-1, "atol", low=0.0)
    Traceback (most recent call last):
    ...
    ValueError: atol must lie in [0.0, inf), got -1.0
    """
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {x!r} of type {type(x).__name__}")
    value = float(x)
    if math.isnan(value) or (finite and not math.isfinite(value)):
        raise ValueError(f"{name} must be a finite real number, got {value}")
    too_low = low is not None and (value <= low if low_open else value < low)
    too_high = high is not None and (value >= high if high_open else value > high)
    if too_low or too_high:
        left = "(" if low_open or low is None else "["
        right = ")" if high_open or high is None else "]"
        lo = "-inf" if low is None else low
        hi = "inf" if high is None else high
        raise ValueError(f"{name} must lie in {left}{lo}, {hi}{right}, got {value}")
    return value


def check_real_array(values: object, name: str) -> np.ndarray:
    """``values`` (array-like or a torch tensor) as a float64 numpy array of real numbers; complex, bool and text
    values are a ``TypeError`` naming ``name`` (never cast silently).

    Examples
    --------
    >>> check_real_array([1, 2.5], "scalars")
    array([1. , 2.5])
    >>> check_real_array(np.zeros(2, dtype=complex), "vectors")
    Traceback (most recent call last):
    ...
    TypeError: vectors must hold real numbers, got complex values of dtype complex128
    """
    if hasattr(values, "detach"):
        if values.is_complex() or str(values.dtype) == "torch.bool":  # type: ignore[union-attr]
            raise TypeError(f"{name} must hold real numbers, got a {values.dtype} tensor")  # type: ignore[union-attr]
        values = values.detach().cpu().numpy()  # type: ignore[union-attr]
    try:
        arr = np.asarray(values)
    except (TypeError, ValueError) as err:
        raise TypeError(f"{name} must be an array of real numbers ({err})") from None
    if arr.dtype.kind not in "iuf":
        what = {"c": "complex", "b": "bool"}.get(arr.dtype.kind, "non-numeric")
        raise TypeError(f"{name} must hold real numbers, got {what} values of dtype {arr.dtype}")
    return arr.astype(np.float64)


def check_flag(flag: object, name: str) -> bool:
    """``bool(flag)`` for a Python or numpy bool; a ``TypeError`` naming ``name`` for anything else.

    Examples
    --------
    >>> check_flag(np.bool_(True), "fixed")
    True
    >>> check_flag("yes", "unstructured")
    Traceback (most recent call last):
    ...
    TypeError: unstructured must be a bool, got 'yes' of type str
    """
    if not isinstance(flag, (bool, np.bool_)):
        raise TypeError(f"{name} must be a bool, got {flag!r} of type {type(flag).__name__}")
    return bool(flag)


def check_seed(seed: object, name: str = "seed") -> int | None:
    """A seed: ``None`` (fresh OS entropy) or an int ``>= 0``.

    Examples
    --------
    >>> check_seed(3), check_seed(None)
    (3, None)
    """
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"{name} must be None or an int >= 0, got {seed!r} of type {type(seed).__name__}")
    if seed < 0:
        raise ValueError(f"{name} must be None or an int >= 0, got {seed}")
    return int(seed)


def rng_state(rng: np.random.Generator) -> dict[str, Any]:
    """The JSON-able state of a numpy ``Generator`` (its ``bit_generator.state``), for :func:`rng_from_state`.

    Examples
    --------
    >>> rng_state(np.random.default_rng(0))["bit_generator"]
    'PCG64'
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    return rng.bit_generator.state


def rng_from_state(state: object, name: str = "rng") -> np.random.Generator:
    """A ``Generator`` restored from :func:`rng_state`'s dict; the bit generator must be one of
    :data:`BIT_GENERATORS`.

    Examples
    --------
    >>> g = np.random.default_rng(1)
    >>> s = rng_state(g)
    >>> rng_from_state(s).random() == g.random()
    True
    >>> rng_from_state({"bit_generator": "seed"})
    Traceback (most recent call last):
    ...
    ValueError: rng names the bit generator 'seed'; expected one of ('PCG64', 'PCG64DXSM', 'MT19937', 'Philox', 'SFC64')
    """
    if not isinstance(state, dict) or not isinstance(state.get("bit_generator"), str):
        raise ValueError(f"{name} must be a numpy bit_generator.state dict with a 'bit_generator' name")
    kind = state["bit_generator"]
    if kind not in BIT_GENERATORS:
        raise ValueError(f"{name} names the bit generator {kind!r}; expected one of {BIT_GENERATORS}")
    bit_generator = getattr(np.random, kind)()
    try:
        bit_generator.state = state
    except (TypeError, ValueError, KeyError, OverflowError) as exc:
        raise ValueError(f"{name} is not a valid {kind} state ({type(exc).__name__}: {exc})") from None
    return np.random.Generator(bit_generator)
