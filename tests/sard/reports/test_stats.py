"""sard.stats: Welch's t-test against scipy's own, its interval, and the area under a learning curve."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy import stats as scipy_stats

from sard.stats import curve_area, format_p, welch

samples = st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=2, max_size=8)


@settings(max_examples=100, deadline=None)
@given(samples, samples)
@example([0.0, 115.0], [115.0, 1.9403818446157198e-07])  # equal spreads: df is n_a + n_b - 2 up to one rounding
def test_welch(a, b):
    c = welch(a, b)
    assert c.diff == pytest.approx(np.mean(a) - np.mean(b), abs=1e-9)
    # Welch-Satterthwaite's df lies in [min(n) - 1, n_a + n_b - 2]; at the top the float sum may round one ulp over
    assert (c.n_a, c.n_b) == (len(a), len(b)) and 0.0 <= c.p <= 1.0
    assert 1.0 <= c.df <= (len(a) + len(b) - 2) * (1 + 1e-12)
    if min(np.std(a), np.std(b)) > 1e-3:  # scipy itself loses precision on nearly constant samples
        ref = scipy_stats.ttest_ind(a, b, equal_var=False)
        assert c.t == pytest.approx(ref.statistic, rel=1e-6, abs=1e-9)
        assert c.p == pytest.approx(ref.pvalue, rel=1e-6, abs=1e-12)
        # the interval is the one the test inverts: it excludes 0 exactly when p < 0.05
        assert c.low <= c.diff <= c.high
        if abs(c.p - 0.05) > 1e-9:
            assert (c.low > 0 or c.high < 0) == (c.p < 0.05)
        assert c.verdict() == ("cannot tell" if c.p >= 0.05 else "higher" if c.diff > 0 else "lower")


def test_welch_interval_by_hand():
    # a = 3..6, b = 1..3: se^2 = 5/12 + 1/3, df = 0.5625 / ((5/12)^2 / 3 + (1/3)^2 / 2)
    c = welch([3.0, 4.0, 5.0, 6.0], [1.0, 2.0, 3.0])
    se = math.sqrt(5 / 12 + 1 / 3)
    df = 0.5625 / ((5 / 12) ** 2 / 3 + (1 / 3) ** 2 / 2)
    assert c.df == pytest.approx(df) and c.t == pytest.approx(2.5 / se)
    half = scipy_stats.t.ppf(0.975, df) * se
    assert (c.low, c.high) == (pytest.approx(2.5 - half), pytest.approx(2.5 + half))
    wider = welch([3.0, 4.0, 5.0, 6.0], [1.0, 2.0, 3.0], confidence=0.99)
    assert wider.low < c.low and wider.high > c.high and wider.p == c.p


def test_welch_degenerate_cases_say_why():
    assert welch([1.0], [2.0, 3.0]).verdict() == "cannot tell (fewer than 2 seeds)"
    diverged = welch([1.0, float("nan")], [2.0, 3.0])
    assert math.isnan(diverged.p) and diverged.verdict() == "cannot tell (a value is NaN)"
    exact = welch([2.0, 2.0], [1.0, 1.0])
    assert (exact.p, exact.low, exact.high, exact.verdict()) == (0.0, 1.0, 1.0, "higher")
    assert welch([1.0, 1.0], [1.0, 1.0]).p == 1.0


def test_welch_errors():
    with pytest.raises(ValueError, match="welch: a must hold at least one value"):
        welch([], [1.0])
    with pytest.raises(ValueError, match="welch: b must hold"):
        welch([1.0], [[1.0, 2.0]])
    with pytest.raises(ValueError, match="confidence"):
        welch([1.0], [2.0], confidence=1.0)
    with pytest.raises(ValueError, match="alpha"):
        welch([1.0, 2.0], [2.0, 3.0]).verdict(alpha=0.0)


def test_curve_area():
    steps, returns = [0, 10, 30], [0.0, 2.0, 2.0]
    assert curve_area(steps, returns) == pytest.approx((10 * 1.0 + 20 * 2.0) / 30)
    assert curve_area(steps, returns, end=20) == pytest.approx((10 * 1.0 + 10 * 2.0) / 20)
    assert curve_area(steps, returns, end=5) == pytest.approx(0.5)  # interpolated at the end
    assert curve_area([4, 8], [3.0, 3.0]) == 3.0  # a flat curve's area is its value
    assert curve_area(steps, returns, start=5, end=20) == pytest.approx((5 * 1.5 + 10 * 2.0) / 15)
    assert curve_area(steps, returns, start=5, end=5) == pytest.approx(1.0)


def test_curve_area_errors():
    with pytest.raises(ValueError, match="one nonzero length"):
        curve_area([0, 1], [1.0])
    with pytest.raises(ValueError, match="strictly increasing"):
        curve_area([0, 0], [1.0, 2.0])
    with pytest.raises(ValueError, match="end must lie in"):
        curve_area([0, 10], [0.0, 1.0], end=-1)
    with pytest.raises(ValueError, match="start must lie in"):
        curve_area([0, 10], [0.0, 1.0], start=11)
    with pytest.raises(ValueError, match=r"start \(6.0\) must not exceed end \(5.0\)"):
        curve_area([0, 10], [0.0, 1.0], start=6, end=5)


def test_format_p():
    assert [format_p(p) for p in (0.0123, 0.05, 0.0005, 0.00049, 0.0, 1.0)] == \
        ["0.012", "0.050", "0.001", "< 0.001", "< 0.001", "1.000"]
    assert format_p(math.nan) == "–"


def test_format_p_errors():
    with pytest.raises(ValueError, match="p must be a probability in \\[0, 1\\] or NaN, got 1.5"):
        format_p(1.5)


def test_one_sided_p_holm_paired_t_and_hedges_g_against_scipy():
    """The tests stage 3 pre-registered (docs/results.md): one-sided Welch, Holm, the paired t-test, Hedges' g."""
    import numpy as np
    from scipy import stats as scipy_stats

    from sard.stats import hedges_g, holm, one_sided_p, paired_t, welch

    rng = np.random.default_rng(0)
    for _ in range(20):
        a, b = rng.normal(1.0, 1.0, 5), rng.normal(0.0, 2.0, 7)
        ref = scipy_stats.ttest_ind(a, b, equal_var=False, alternative="greater")
        assert abs(one_sided_p(welch(a, b)) - ref.pvalue) < 1e-12
        assert abs(one_sided_p(welch(a, b), "less") - (1 - ref.pvalue)) < 1e-12
        c, d = rng.normal(0.5, 1.0, 6), rng.normal(0.0, 1.0, 6)
        ref = scipy_stats.ttest_rel(c, d)
        got = paired_t(c, d)
        assert abs(got.t - ref.statistic) < 1e-12 and abs(got.p - ref.pvalue) < 1e-12
    assert holm([0.01, 0.04, 0.03]) == [0.03, 0.06, 0.06]
    assert holm([0.5, 0.6]) == [1.0, 1.0]
    assert np.isnan(hedges_g([1.0], [2.0, 3.0])) and np.isnan(one_sided_p(welch([1.0], [2.0])))


def test_one_sided_p_holm_paired_t_errors():
    import pytest

    from sard.stats import holm, one_sided_p, paired_t, welch

    with pytest.raises(ValueError, match="direction must be 'greater' or 'less'"):
        one_sided_p(welch([1.0, 2.0], [3.0, 4.0]), "up")
    with pytest.raises(ValueError, match=r"pvalues\[1\] must be a probability"):
        holm([0.1, 1.5])
    with pytest.raises(ValueError, match="paired_t: a and b must hold as many values"):
        paired_t([1.0, 2.0], [1.0])
