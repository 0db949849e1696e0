"""Least-squares lines with R^2 and Student-t confidence intervals, on numpy alone.

The t quantile is computed here (SciPy may be absent): the t distribution's CDF through the
regularised incomplete beta function,
    P(T <= t) = 1 - I_x(dof/2, 1/2) / 2,  x = dof / (dof + t^2),  t >= 0,
with I_x by its continued fraction (modified Lentz), inverted by bisection.
"""
import functools
import math

import numpy as np


def _beta_continued_fraction(a, b, x):
    """The continued fraction of I_x(a, b) (converges fast for x < (a + 1) / (a + b + 2))."""
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        for numerator in (m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                          -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))):
            d = 1.0 + numerator * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + numerator / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def regularized_incomplete_beta(a, b, x):
    """I_x(a, b) for a, b > 0 and 0 <= x <= 1."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    log_front = (math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) +
                 b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(log_front) * _beta_continued_fraction(a, b, x) / a
    return 1.0 - math.exp(log_front) * _beta_continued_fraction(b, a, 1.0 - x) / b


def student_t_cdf(t, dof):
    """P(T <= t) for Student's t with dof > 0 degrees of freedom (dof = inf: the normal)."""
    if math.isinf(dof):
        return 0.5 * math.erfc(-t / math.sqrt(2.0))
    tail = 0.5 * regularized_incomplete_beta(dof / 2.0, 0.5, dof / (dof + t * t))
    return 1.0 - tail if t >= 0 else tail


@functools.lru_cache(maxsize=256)
def student_t_quantile(probability, dof):
    """t such that P(T <= t) = probability, by bisection on the CDF (to 1e-12 relative)."""
    if not 0.0 < probability < 1.0:
        raise ValueError("probability must be in (0, 1)")
    if not dof > 0:
        raise ValueError("degrees of freedom must be positive")
    if probability < 0.5:
        return -student_t_quantile(1.0 - probability, dof)
    lo, hi = 0.0, 1.0
    while student_t_cdf(hi, dof) < probability:
        lo, hi = hi, 2.0 * hi
    while hi - lo > 1e-12 * hi:
        mid = 0.5 * (lo + hi)
        if student_t_cdf(mid, dof) < probability:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _r_squared(y, residual):
    """Centred R^2 = 1 - SS_res / SS_tot, SS_tot about the mean of y (None if y is constant)."""
    total = float(np.sum((y - np.mean(y)) ** 2))
    if total == 0.0:
        return None
    return 1.0 - float(np.sum(residual ** 2)) / total


def _half_width(variance_of_estimate, dof, confidence):
    if dof < 1:
        return None
    return student_t_quantile(0.5 + confidence / 2.0, dof) * math.sqrt(variance_of_estimate)


def fit_through_origin(x, y, confidence=0.95):
    """y = m x by least squares. Returns dict slope, slope_ci (half-width), r2, n.

    m = sum(x y) / sum(x^2); var(m) = s^2 / sum(x^2), s^2 = SS_res / (n - 1). R^2 is centred
    (it compares with the mean of y, so a line through the origin can score below 0)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = len(x)
    if n < 1 or not np.any(x):
        raise ValueError("a fit through the origin needs a point with x != 0")
    sxx = float(np.sum(x * x))
    slope = float(np.sum(x * y)) / sxx
    residual = y - slope * x
    dof = n - 1
    s2 = float(np.sum(residual ** 2)) / dof if dof > 0 else 0.0
    return {"slope": slope, "slope_ci": _half_width(s2 / sxx, dof, confidence),
            "r2": _r_squared(y, residual), "n": n}


def fit_line(x, y, confidence=0.95):
    """y = a + b x by least squares. Returns dict intercept, slope, their CI half-widths, r2, n.

    b = Sxy / Sxx, a = mean(y) - b mean(x); var(b) = s^2 / Sxx, var(a) = s^2 (1/n + mean(x)^2 /
    Sxx), s^2 = SS_res / (n - 2). With two points the line is exact and has no interval."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = len(x)
    if n < 2 or np.ptp(x) == 0.0:
        raise ValueError("a line fit needs two points with different x")
    xm, ym = float(np.mean(x)), float(np.mean(y))
    sxx = float(np.sum((x - xm) ** 2))
    slope = float(np.sum((x - xm) * (y - ym))) / sxx
    intercept = ym - slope * xm
    residual = y - intercept - slope * x
    dof = n - 2
    s2 = float(np.sum(residual ** 2)) / dof if dof > 0 else 0.0
    return {"intercept": intercept, "slope": slope,
            "intercept_ci": _half_width(s2 * (1.0 / n + xm * xm / sxx), dof, confidence),
            "slope_ci": _half_width(s2 / sxx, dof, confidence),
            "r2": _r_squared(y, residual), "n": n}


def f_survival(f, dof1, dof2):
    """P(F > f) for Fisher's F with (dof1, dof2) degrees of freedom:
    I_x(dof2/2, dof1/2) with x = dof2 / (dof2 + dof1 f)."""
    if not (dof1 > 0 and dof2 > 0):
        raise ValueError("degrees of freedom must be positive")
    if f <= 0.0:
        return 1.0
    if math.isinf(f):
        return 0.0
    return regularized_incomplete_beta(dof2 / 2.0, dof1 / 2.0, dof2 / (dof2 + dof1 * f))


def _residual_sum(design, y):
    """Least-squares residual sum of squares of y on the columns of design, and the design's
    rank (a group with a single x value adds a slope the data cannot fix)."""
    coefficients, _, rank, _ = np.linalg.lstsq(design, y, rcond=None)
    residual = y - design @ coefficients
    return float(residual @ residual), int(rank)


def _nested_f_test(reduced, full, y):
    """F test of a reduced linear model against the full one it is nested in."""
    rss_reduced, rank_reduced = _residual_sum(reduced, y)
    rss_full, rank_full = _residual_sum(full, y)
    dof1, dof2 = rank_full - rank_reduced, len(y) - rank_full
    out = {"rss_reduced": rss_reduced, "rss_full": rss_full, "dof1": dof1, "dof2": dof2}
    if dof1 < 1 or dof2 < 1:
        out.update(F=None, p_value=None, note="too few members for the test")
        return out
    if rss_full <= 0.0:
        out.update(F=math.inf, p_value=0.0 if rss_reduced > 0.0 else 1.0)
        return out
    f = (max(rss_reduced - rss_full, 0.0) / dof1) / (rss_full / dof2)
    out.update(F=f, p_value=f_survival(f, dof1, dof2))
    return out


def compare_lines(x, y, groups, through_origin=False):
    """Analysis of covariance: do the groups share one line y = a + b x (or y = b x)?

    Fits the groups' own lines (own slope and, unless through_origin, own intercept) and one
    common line, and returns the F test of the common line against the groups' own:
    F = ((RSS_common - RSS_own) / (k_own - k_common)) / (RSS_own / (n - k_own)), k the number
    of coefficients, with its p-value P(F' > F). Without through_origin it also tests parallel
    lines (one slope, own intercepts) against the own lines ("slopes"), and one line against the
    parallel ones ("intercepts", given the common slope). A dict of those tests (each F, p_value,
    dof1, dof2, rss_reduced, rss_full; F and p_value None with a note when the data cannot
    resolve the test) and the groups' names in order."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    labels = list(groups)
    if not len(x) == len(y) == len(labels):
        raise ValueError("x, y and groups must have the same length")
    names = sorted(set(labels), key=labels.index)
    if len(names) < 2:
        raise ValueError("a comparison of lines needs two groups")
    indicator = np.array([[1.0 if g == name else 0.0 for name in names] for g in labels])
    ones = np.ones((len(x), 1))
    if through_origin:
        common, own = x[:, None], indicator * x[:, None]
        return {"groups": names, "lines": _nested_f_test(common, own, y)}
    common = np.hstack([ones, x[:, None]])
    parallel = np.hstack([indicator, x[:, None]])
    own = np.hstack([indicator, indicator * x[:, None]])
    return {"groups": names, "lines": _nested_f_test(common, own, y),
            "slopes": _nested_f_test(parallel, own, y),
            "intercepts": _nested_f_test(common, parallel, y)}
