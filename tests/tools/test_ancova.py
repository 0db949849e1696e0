"""tools/stats.py's F distribution against the printed tables and its closed form, and the
analysis of covariance (compare_lines) on small data sets worked by hand."""
import math

import numpy as np
import pytest

from stats import compare_lines, f_survival, student_t_cdf

# Upper 5% and 1% points of F(dof1, dof2), as printed in the usual tables (four figures).
F_TABLE = [(0.05, 1, 10, 4.965), (0.05, 2, 20, 3.493), (0.05, 3, 12, 3.490),
           (0.05, 4, 30, 2.690), (0.05, 1, 3, 10.13), (0.01, 2, 10, 7.559),
           (0.01, 5, 20, 4.103), (0.05, 10, 10, 2.978)]


@pytest.mark.parametrize("tail, dof1, dof2, value", F_TABLE)
def test_f_survival_matches_the_table(tail, dof1, dof2, value):
    assert f_survival(value, dof1, dof2) == pytest.approx(tail, rel=2e-3)


def test_f_survival_closed_forms():
    # F(2, 2): P(F > f) = 1 / (1 + f); F(1, d) = t(d)^2: P(F > f) = 2 P(t > sqrt f).
    for f in (0.1, 1.0, 3.0, 28.125, 400.0):
        assert f_survival(f, 2, 2) == pytest.approx(1.0 / (1.0 + f), rel=1e-10)
        for dof in (3, 8):
            assert f_survival(f, 1, dof) == pytest.approx(
                2.0 * (1.0 - student_t_cdf(math.sqrt(f), dof)), rel=1e-9)
    assert f_survival(0.0, 3, 4) == 1.0


# Two groups of three points whose own lines have slope 1, A through (0, 1/15) and B one
# above it: residuals -1/15, 2/15, -1/15 in each, RSS_own = 12/225 (2 dof). The common line
# y = 17/30 + x leaves residuals (-17, -11, -17, 13, 19, 13)/30: RSS_common = 1398/900. So
# F(2, 2) = ((1398/900 - 48/900)/2) / ((48/900)/2) = 28.125, p = 1/29.125; parallel lines
# (one slope, RSS = RSS_own) against the own: F = 0, p = 1; one line against parallel ones:
# F(1, 3) = (1350/900) / ((48/900)/3) = 84.375.
X = [0.0, 1.0, 2.0, 0.0, 1.0, 2.0]
Y = [0.0, 1.2, 2.0, 1.0, 2.2, 3.0]
GROUPS = ["A", "A", "A", "B", "B", "B"]


def test_lines_by_hand():
    out = compare_lines(X, Y, GROUPS)
    assert out["groups"] == ["A", "B"]
    lines, slopes, intercepts = out["lines"], out["slopes"], out["intercepts"]
    assert lines["rss_full"] == pytest.approx(48 / 900, rel=1e-12)
    assert lines["rss_reduced"] == pytest.approx(1398 / 900, rel=1e-12)
    assert (lines["dof1"], lines["dof2"]) == (2, 2)
    assert lines["F"] == pytest.approx(28.125, rel=1e-10)
    assert lines["p_value"] == pytest.approx(1.0 / 29.125, rel=1e-9)
    assert slopes["F"] == pytest.approx(0.0, abs=1e-9) and slopes["p_value"] == pytest.approx(1)
    assert (intercepts["dof1"], intercepts["dof2"]) == (1, 3)
    assert intercepts["F"] == pytest.approx(84.375, rel=1e-10)


def test_lines_through_the_origin_by_hand():
    # A: q = (1, 2, 3.3) at p = (1, 2, 3): sum pq 14.9, sum p^2 14, RSS = 15.89 - 14.9^2/14;
    # B: q = 0.8 p exactly. Common: sum pq 26.1, sum p^2 28, sum q^2 24.85.
    p = [1.0, 2.0, 3.0, 1.0, 2.0, 3.0]
    q = [1.0, 2.0, 3.3, 0.8, 1.6, 2.4]
    out = compare_lines(p, q, GROUPS, through_origin=True)["lines"]
    rss_own = 15.89 - 14.9 ** 2 / 14.0
    rss_common = 24.85 - 26.1 ** 2 / 28.0
    assert out["rss_full"] == pytest.approx(rss_own, rel=1e-9)
    assert out["rss_reduced"] == pytest.approx(rss_common, rel=1e-9)
    assert (out["dof1"], out["dof2"]) == (1, 4)
    assert out["F"] == pytest.approx((rss_common - rss_own) / (rss_own / 4.0), rel=1e-9)


def test_groups_on_one_line_are_not_told_apart_and_lines_apart_are():
    rng = np.random.default_rng(3)
    x = np.tile(np.linspace(5.0, 7.5, 8), 3)
    groups = ["drained"] * 8 + ["constant_volume"] * 8 + ["cylinder"] * 8
    noise = rng.normal(0.0, 0.004, len(x))
    same = compare_lines(x, 0.7 - 0.05 * x + noise, groups)["lines"]
    assert same["p_value"] > 0.05
    shifted = 0.7 - 0.05 * x + noise + np.where(np.array(groups) == "cylinder", 0.02, 0.0)
    apart = compare_lines(x, shifted, groups)
    assert apart["lines"]["p_value"] < 1e-6
    assert apart["intercepts"]["p_value"] < 1e-6 and apart["slopes"]["p_value"] > 0.01


def test_too_few_members_are_said_so():
    out = compare_lines([1.0, 2.0, 3.0], [1.0, 2.0, 2.9], ["a", "a", "b"])["lines"]
    assert out["F"] is None and "too few" in out["note"]
    with pytest.raises(ValueError):
        compare_lines([1.0, 2.0], [1.0, 2.0], ["a", "a"])
