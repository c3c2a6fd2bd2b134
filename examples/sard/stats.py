"""Statistics for comparing two methods across seeds: Welch's t-test and the area under a learning curve.

A comparison of method A against method B on one task takes one number per seed and method (a run's final return,
or its :func:`curve_area`) and gives :func:`welch`: the difference of the means, its 95% interval and the two-sided
p-value of Welch's unequal-variance t-test (Welch-Satterthwaite degrees of freedom). :meth:`Comparison.verdict`
reads it plainly: ``"higher"`` or ``"lower"`` where ``p < alpha``, otherwise ``"cannot tell"``.

With 3 seeds a t-test has little power: a real difference of one standard deviation is found about one time in five.
"cannot tell" is what such a budget most often says, and the report prints it as that, not as a tie.

Examples
--------
>>> c = welch([10.0, 11.0, 12.0], [1.0, 2.0, 3.0])
>>> round(c.diff, 3), round(c.p, 4), c.verdict()
(9.0, 0.0004, 'higher')
>>> curve_area([0, 10, 20], [0.0, 1.0, 1.0])  # the mean return over training, in return units
0.75
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats as _scipy_stats

from symdesign.validation import check_real

__all__ = ["Comparison", "curve_area", "format_p", "hedges_g", "holm", "one_sided_p", "paired_t", "welch"]


@dataclass(frozen=True)
class Comparison:
    """Method A against method B: the means, the difference ``mean_a - mean_b`` with its ``confidence`` interval
    ``[low, high]``, Welch's ``t``, its degrees of freedom ``df`` and the two-sided ``p``; ``n_a``, ``n_b`` seeds.

    Where a side has fewer than 2 values, or a value is NaN (a diverged run, or a curve area over no common span),
    ``t``, ``df``, ``p`` and the interval are NaN and :meth:`verdict` says why it cannot tell.
    """

    mean_a: float
    mean_b: float
    diff: float
    low: float
    high: float
    t: float
    df: float
    p: float
    n_a: int
    n_b: int
    confidence: float = 0.95

    def verdict(self, alpha: float = 0.05) -> str:
        """``"higher"`` (A above B), ``"lower"`` or ``"cannot tell"`` at level ``alpha``; with the reason where no
        test was possible.

        Examples
        --------
        >>> welch([1.0, 2.0, 3.0], [1.5, 2.5, 2.0]).verdict()
        'cannot tell'
        >>> welch([1.0], [2.0, 3.0]).verdict()
        'cannot tell (fewer than 2 seeds)'
        """
        check_real(alpha, "alpha", low=0.0, high=1.0, low_open=True, high_open=True)
        if min(self.n_a, self.n_b) < 2:
            return "cannot tell (fewer than 2 seeds)"
        if math.isnan(self.p):
            return "cannot tell (a value is NaN)"
        if self.p >= alpha:
            return "cannot tell"
        return "higher" if self.diff > 0 else "lower"


def format_p(p: float) -> str:
    """A p-value for a table: three decimals, ``"< 0.001"`` where those would read 0.000, ``"–"`` for NaN (no
    test: fewer than two seeds a side, or no variance).

    >>> format_p(0.01234), format_p(0.0002), format_p(float("nan"))
    ('0.012', '< 0.001', '–')
    """
    if math.isnan(p):
        return "–"
    if not 0.0 <= p <= 1.0:
        raise ValueError(f"p must be a probability in [0, 1] or NaN, got {p}")
    return "< 0.001" if p < 0.0005 else f"{p:.3f}"


def welch(a: Sequence[float], b: Sequence[float], confidence: float = 0.95) -> Comparison:
    """Welch's two-sided t-test of ``mean(a) - mean(b)`` and its ``confidence`` interval (module docstring).

    Where both samples have zero variance the difference is exact: ``p`` is 0 if the means differ, else 1, and the
    interval is the point itself.

    Raises
    ------
    ValueError
        If ``a`` or ``b`` is empty, or ``confidence`` is not in (0, 1) (open).

    Examples
    --------
    >>> c = welch([3.0, 4.0, 5.0, 6.0], [1.0, 2.0, 3.0])
    >>> round(c.diff, 2), round(c.df, 3), round(c.low, 3), round(c.high, 3)
    (2.5, 4.959, 0.268, 4.732)
    >>> welch([], [1.0])
    Traceback (most recent call last):
    ...
    ValueError: welch: a must hold at least one value, got 0
    """
    check_real(confidence, "confidence", low=0.0, high=1.0, low_open=True, high_open=True)
    xs, ys = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    for name, v in (("a", xs), ("b", ys)):
        if v.ndim != 1 or v.size == 0:
            raise ValueError(f"welch: {name} must hold at least one value, got {v.size}")
    ma, mb = float(xs.mean()), float(ys.mean())
    nan = float("nan")
    if min(xs.size, ys.size) < 2 or not (np.isfinite(xs).all() and np.isfinite(ys).all()):
        return Comparison(ma, mb, ma - mb, nan, nan, nan, nan, nan, xs.size, ys.size, confidence)
    va, vb = xs.var(ddof=1) / xs.size, ys.var(ddof=1) / ys.size
    se = math.sqrt(va + vb)
    diff = ma - mb
    if se == 0.0:
        df = float(xs.size + ys.size - 2)
        return Comparison(ma, mb, diff, diff, diff, math.copysign(math.inf, diff) if diff else 0.0, df,
                          0.0 if diff else 1.0, xs.size, ys.size, confidence)
    ra, rb = va / max(va, vb), vb / max(va, vb)  # scaled so that tiny variances cannot underflow to 0 / 0
    df = (ra + rb) ** 2 / (ra**2 / (xs.size - 1) + rb**2 / (ys.size - 1))
    t = diff / se
    p = float(2.0 * _scipy_stats.t.sf(abs(t), df))
    half = float(_scipy_stats.t.ppf(0.5 + confidence / 2.0, df)) * se
    return Comparison(ma, mb, diff, diff - half, diff + half, t, float(df), p, xs.size, ys.size, confidence)


def one_sided_p(c: Comparison, direction: str = "greater") -> float:
    """The one-sided p-value of a :func:`welch` (or :func:`paired_t`) comparison: of ``mean_a > mean_b``
    (``direction="greater"``) or ``mean_a < mean_b`` (``"less"``); NaN where no test was possible.

    Examples
    --------
    >>> c = welch([3.0, 4.0, 5.0, 6.0], [1.0, 2.0, 3.0])
    >>> round(one_sided_p(c), 4), round(one_sided_p(c, "less"), 4), round(c.p / 2, 4)
    (0.0173, 0.9827, 0.0173)
    """
    if direction not in ("greater", "less"):
        raise ValueError(f"direction must be 'greater' or 'less', got {direction!r}")
    if math.isnan(c.t):
        return float("nan")
    t = c.t if direction == "greater" else -c.t
    if math.isinf(t):
        return 0.0 if t > 0 else 1.0
    if c.t == 0.0 and c.low == c.high:  # no variance and no difference
        return 1.0
    return float(_scipy_stats.t.sf(t, c.df))


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm's step-down adjustment of a family of p-values (each in [0, 1]), in their order: the ``k``-th smallest
    is multiplied by ``m - k + 1``, then made non-decreasing and capped at 1. A NaN p-value stays NaN and does not
    count in ``m``.

    Examples
    --------
    >>> holm([0.01, 0.04, 0.03])
    [0.03, 0.06, 0.06]
    >>> holm([0.2, float("nan")])
    [0.2, nan]
    """
    ps = [float(p) for p in pvalues]
    for i, p in enumerate(ps):
        if not math.isnan(p) and not 0.0 <= p <= 1.0:
            raise ValueError(f"pvalues[{i}] must be a probability in [0, 1] or NaN, got {p}")
    order = sorted((p, i) for i, p in enumerate(ps) if not math.isnan(p))
    m = len(order)
    out = list(ps)
    running = 0.0
    for k, (p, i) in enumerate(order):
        running = max(running, min(1.0, (m - k) * p))
        out[i] = round(running, 12)
    return out


def paired_t(a: Sequence[float], b: Sequence[float], confidence: float = 0.95) -> Comparison:
    """The paired t-test of ``a[i] - b[i]`` over matched seeds (equal lengths): a :class:`Comparison` whose ``t``,
    ``df = n - 1``, two-sided ``p`` and interval are those of the mean difference.

    Examples
    --------
    >>> c = paired_t([2.0, 4.0, 6.0], [1.0, 2.0, 4.0])
    >>> round(c.diff, 3), c.df, round(c.p, 4)
    (1.667, 2.0, 0.0377)
    """
    check_real(confidence, "confidence", low=0.0, high=1.0, low_open=True, high_open=True)
    xs, ys = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if xs.ndim != 1 or xs.shape != ys.shape or xs.size == 0:
        raise ValueError(f"paired_t: a and b must hold as many values (one per seed), got {xs.size} and {ys.size}")
    d = xs - ys
    ma, mb, diff = float(xs.mean()), float(ys.mean()), float(d.mean())
    nan = float("nan")
    if d.size < 2 or not np.isfinite(d).all():
        return Comparison(ma, mb, diff, nan, nan, nan, nan, nan, xs.size, ys.size, confidence)
    se = float(d.std(ddof=1)) / math.sqrt(d.size)
    df = float(d.size - 1)
    if se == 0.0:
        return Comparison(ma, mb, diff, diff, diff, math.copysign(math.inf, diff) if diff else 0.0, df,
                          0.0 if diff else 1.0, xs.size, ys.size, confidence)
    t = diff / se
    half = float(_scipy_stats.t.ppf(0.5 + confidence / 2.0, df)) * se
    return Comparison(ma, mb, diff, diff - half, diff + half, t, df, float(2.0 * _scipy_stats.t.sf(abs(t), df)),
                      xs.size, ys.size, confidence)


def hedges_g(a: Sequence[float], b: Sequence[float]) -> float:
    """Hedges' g: the difference of the means over the pooled standard deviation, bias-corrected
    (``J = 1 - 3 / (4 (n_a + n_b) - 9)``); NaN with fewer than 2 values a side or no variance.

    Examples
    --------
    >>> round(hedges_g([3.0, 4.0, 5.0, 6.0], [1.0, 2.0, 3.0]), 3)
    1.779
    """
    xs, ys = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    na, nb = xs.size, ys.size
    if min(na, nb) < 2:
        return float("nan")
    pooled = ((na - 1) * xs.var(ddof=1) + (nb - 1) * ys.var(ddof=1)) / (na + nb - 2)
    if pooled == 0.0:
        return float("nan")
    return float((xs.mean() - ys.mean()) / math.sqrt(pooled) * (1.0 - 3.0 / (4.0 * (na + nb) - 9.0)))


def curve_area(steps: Sequence[float], returns: Sequence[float], start: float | None = None,
               end: float | None = None) -> float:
    """The area under a learning curve divided by its span: the mean return over training (trapezoids between the
    logged iterations), from ``start`` (default the first logged step) to ``end`` (default the last). The curve is
    interpolated at both, so runs of one task compare over the same steps.

    Raises
    ------
    ValueError
        If the lengths differ, ``steps`` is empty or not increasing, or ``start <= end`` do not lie within the
        logged steps.

    Examples
    --------
    >>> curve_area([0, 10, 20], [0.0, 1.0, 1.0], end=10)
    0.5
    >>> curve_area([0, 10, 20], [0.0, 1.0, 1.0], start=10)
    1.0
    >>> curve_area([5], [2.0])
    2.0
    >>> curve_area([0, 10], [0.0, 1.0], end=11)
    Traceback (most recent call last):
    ...
    ValueError: curve_area: end must lie in [0.0, 10.0], got 11.0
    """
    x, y = np.asarray(steps, dtype=float), np.asarray(returns, dtype=float)
    if x.ndim != 1 or x.shape != y.shape or x.size == 0:
        raise ValueError(f"curve_area: steps and returns must be 1-D of one nonzero length, got {x.shape} and "
                         f"{y.shape}")
    if np.any(np.diff(x) <= 0):
        raise ValueError("curve_area: steps must be strictly increasing")
    start = check_real(x[0] if start is None else start, "start")
    end = check_real(x[-1] if end is None else end, "end")
    for name, v in (("start", start), ("end", end)):
        if not x[0] <= v <= x[-1]:
            raise ValueError(f"curve_area: {name} must lie in [{x[0]}, {x[-1]}], got {v!r}")
    if start > end:
        raise ValueError(f"curve_area: start ({start}) must not exceed end ({end})")
    if start == end:
        return float(np.interp(start, x, y))
    inner = (x > start) & (x < end)
    xs = np.concatenate([[start], x[inner], [end]])
    ys = np.concatenate([[np.interp(start, x, y)], y[inner], [np.interp(end, x, y)]])
    return float(np.sum((xs[1:] - xs[:-1]) * (ys[1:] + ys[:-1]) / 2.0) / (end - start))
