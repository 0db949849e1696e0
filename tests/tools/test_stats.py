"""tools/stats.py: the Student t quantile against tables and closed forms; the line fits and
their intervals against matrix least squares and by their coverage."""
import math

import numpy as np
import pytest

from stats import (fit_line, fit_through_origin, regularized_incomplete_beta, student_t_cdf,
                   student_t_quantile)

# Two-sided 95%, one-sided 95% and two-sided 99% critical values of Student's t, as printed in
# the usual tables (three decimals).
TABLE = {
    0.975: {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
            9: 2.262, 10: 2.228, 12: 2.179, 15: 2.131, 20: 2.086, 25: 2.060, 30: 2.042,
            40: 2.021, 60: 2.000, 120: 1.980, math.inf: 1.960},
    0.95: {1: 6.314, 2: 2.920, 3: 2.353, 5: 2.015, 10: 1.812, 20: 1.725, 30: 1.697,
           math.inf: 1.645},
    0.995: {1: 63.657, 2: 9.925, 3: 5.841, 5: 4.032, 10: 3.169, 30: 2.750, math.inf: 2.576},
}


@pytest.mark.parametrize("p,dof,value", [(p, d, v) for p, row in TABLE.items()
                                         for d, v in row.items()])
def test_t_quantile_matches_the_table(p, dof, value):
    assert student_t_quantile(p, dof) == pytest.approx(value, abs=5.01e-4)


@pytest.mark.parametrize("p", [0.6, 0.75, 0.9, 0.975, 0.999])
def test_t_quantile_closed_forms(p):
    # dof = 1 is the Cauchy distribution: t = tan(pi (p - 1/2)); dof = 2: t = (2p - 1) /
    # sqrt(2 p (1 - p)).
    assert student_t_quantile(p, 1) == pytest.approx(math.tan(math.pi * (p - 0.5)), rel=1e-10)
    assert student_t_quantile(p, 2) == pytest.approx((2 * p - 1) / math.sqrt(2 * p * (1 - p)),
                                                     rel=1e-10)


def test_t_quantile_symmetry_inverse_and_normal_limit():
    for dof in (1, 3, 7.5, 40):
        for p in (0.55, 0.8, 0.99):
            t = student_t_quantile(p, dof)
            assert student_t_quantile(1 - p, dof) == pytest.approx(-t, rel=1e-10)
            assert student_t_cdf(t, dof) == pytest.approx(p, abs=1e-12)
    assert student_t_quantile(0.975, 1e7) == pytest.approx(1.959963985, abs=1e-6)
    assert student_t_quantile(0.975, math.inf) == pytest.approx(1.959963985, abs=1e-9)
    with pytest.raises(ValueError):
        student_t_quantile(1.0, 5)
    with pytest.raises(ValueError):
        student_t_quantile(0.9, 0)


def test_incomplete_beta_closed_forms():
    # I_x(a, 1) = x^a, I_x(1, b) = 1 - (1 - x)^b, I_x(a, b) = 1 - I_{1-x}(b, a).
    for x in (0.01, 0.3, 0.5, 0.77, 0.99):
        assert regularized_incomplete_beta(2.5, 1.0, x) == pytest.approx(x ** 2.5, rel=1e-12)
        assert regularized_incomplete_beta(1.0, 3.0, x) == pytest.approx(1 - (1 - x) ** 3,
                                                                         rel=1e-12)
        assert regularized_incomplete_beta(4.0, 0.5, x) == pytest.approx(
            1 - regularized_incomplete_beta(0.5, 4.0, 1 - x), abs=1e-14)


def test_line_fit_exact_data():
    x = np.log([200.0, 400.0, 800.0, 1600.0])
    fit = fit_line(x, 0.3 - 0.02 * x)
    assert fit["slope"] == pytest.approx(-0.02, abs=1e-14)
    assert fit["intercept"] == pytest.approx(0.3, abs=1e-13)
    assert fit["r2"] == pytest.approx(1.0, abs=1e-12)
    assert fit["slope_ci"] == pytest.approx(0.0, abs=1e-12)
    origin = fit_through_origin([100.0, 250.0, 700.0], [90.0, 225.0, 630.0])
    assert origin["slope"] == pytest.approx(0.9, rel=1e-14) and origin["r2"] == pytest.approx(1.0)


def test_line_fit_against_matrix_least_squares():
    # Coefficients and standard errors from the normal equations, s^2 (X^T X)^-1.
    rng = np.random.default_rng(5)
    x = rng.uniform(4, 8, 9)
    y = 0.3 - 0.02 * x + rng.normal(0, 0.004, 9)
    X = np.column_stack([np.ones_like(x), x])
    beta, res, _, _ = np.linalg.lstsq(X, y, rcond=None)
    cov = res[0] / (len(x) - 2) * np.linalg.inv(X.T @ X)
    t = student_t_quantile(0.975, len(x) - 2)
    fit = fit_line(x, y)
    assert fit["intercept"] == pytest.approx(beta[0], rel=1e-10)
    assert fit["slope"] == pytest.approx(beta[1], rel=1e-10)
    assert fit["intercept_ci"] == pytest.approx(t * math.sqrt(cov[0, 0]), rel=1e-9)
    assert fit["slope_ci"] == pytest.approx(t * math.sqrt(cov[1, 1]), rel=1e-9)
    r2 = 1 - np.sum((y - X @ beta) ** 2) / np.sum((y - y.mean()) ** 2)
    assert fit["r2"] == pytest.approx(r2, rel=1e-10)
    q = 0.9 * x + rng.normal(0, 0.1, 9)
    m, res, _, _ = np.linalg.lstsq(x[:, None], q, rcond=None)
    origin = fit_through_origin(x, q)
    assert origin["slope"] == pytest.approx(m[0], rel=1e-12)
    se = math.sqrt(res[0] / (len(x) - 1) / np.sum(x * x))
    assert origin["slope_ci"] == pytest.approx(student_t_quantile(0.975, 8) * se, rel=1e-9)


@pytest.mark.parametrize("through_origin", [False, True])
def test_interval_coverage_is_95_percent(through_origin):
    # 4000 samples of 5 points: the 95% interval must hold the true slope in 95% of them
    # (binomial spread +- 0.0035; with the normal 1.96 instead of t(3) = 3.18 it would be ~86%).
    rng = np.random.default_rng(11)
    x = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    hits = 0
    for _ in range(4000):
        y = (0.0 if through_origin else 2.0) + 0.9 * x + rng.normal(0, 0.5, len(x))
        fit = fit_through_origin(x, y) if through_origin else fit_line(x, y)
        hits += abs(fit["slope"] - 0.9) <= fit["slope_ci"]
    assert 0.94 <= hits / 4000 <= 0.96


def test_too_few_points():
    assert fit_line([1.0, 2.0], [3.0, 5.0])["slope_ci"] is None  # exact, no interval
    assert fit_through_origin([2.0], [1.8])["slope_ci"] is None
    with pytest.raises(ValueError):
        fit_line([1.0, 1.0, 1.0], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError):
        fit_through_origin([0.0, 0.0], [1.0, 2.0])
