"""tools/fluctuations.py: the size and correlation of fluctuations, and the slopes they give,
against white and AR(1) noise of known statistics."""
import math

import numpy as np
import pytest

import fluctuations
from run_tool import run_tool
from test_critical_state import shear_table
from thermo_table import ThermoError


def noisy_run(rng, sd, correlation_strain, row_strain=0.002, end=0.4):
    ea = np.arange(0.0, end + row_strain / 2, row_strain)
    phi = math.exp(-row_strain / correlation_strain) if correlation_strain > 0 else 0.0
    out = []
    for _ in range(3):
        x = np.empty(ea.size)
        x[0] = rng.normal(0, sd)
        kicks = rng.normal(0, sd * math.sqrt(1 - phi * phi), ea.size)
        for i in range(1, ea.size):
            x[i] = phi * x[i - 1] + kicks[i]
        out.append(x)
    return shear_table(ea, q=500e3 * (1 + out[0]), p=550e3 * (1 + out[1]),
                       e=0.2 * (1 + out[2]))


def test_white_noise_gives_the_slope_percentile_of_least_squares():
    # Uncorrelated noise sd s over a window of n rows: the fitted slope is normal with standard
    # deviation s / sqrt(Sxx), so its |95th percentile| is 1.96 s / sqrt(Sxx).
    rng = np.random.default_rng(4)
    stats, row = fluctuations.analyse(noisy_run(rng, 0.05, 0.0), windows=(0.2,), block=0.002)
    ea = np.arange(int(round(0.2 / row)) + 1) * row
    expected = 1.96 * 0.05 / math.sqrt(np.sum((ea - ea.mean()) ** 2))
    for name in ("q", "p", "e"):
        assert stats[name]["sd"] == pytest.approx(0.05, rel=0.1)
        assert abs(stats[name]["r_half"]) < 0.15
        assert stats[name]["p95"][0.2] == pytest.approx(expected, rel=0.15)


def test_autocorrelation_of_ar1_noise():
    # AR(1) with row-to-row correlation phi: autocorrelation phi^lag (20000 rows: within 0.03).
    rng = np.random.default_rng(8)
    phi = math.exp(-1 / 7)
    x = np.empty(20000)
    x[0] = 0.0
    kicks = rng.normal(0, 1, x.size)
    for i in range(1, x.size):
        x[i] = phi * x[i - 1] + kicks[i]
    for lag in (1, 5, 10):
        assert fluctuations.autocorrelation(x, lag) == pytest.approx(phi ** lag, abs=0.03)
    assert math.isnan(fluctuations.autocorrelation(x, 0))


def test_correlated_noise_widens_the_slopes():
    # The same 5% noise, correlated over 0.7% of strain (7 rows) or not: correlated
    # fluctuations give wider slopes (in proportion to about sqrt(1 + 2 x 7) for long windows).
    rng = np.random.default_rng(8)
    corr, _ = fluctuations.analyse(noisy_run(rng, 0.05, 0.007, row_strain=0.001), windows=(0.2,))
    white, _ = fluctuations.analyse(noisy_run(rng, 0.05, 0.0, row_strain=0.001), windows=(0.2,))
    assert corr["q"]["r_half"] > 0.25 and abs(white["q"]["r_half"]) < 0.15
    assert corr["q"]["p95"][0.2] > 2 * white["q"]["p95"][0.2]


def test_cli_and_errors(data):
    out = run_tool("fluctuations.py", data("dense_drained_200kPa.txt"), "--windows", "0.2")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert "a row every 0.5% of strain" in lines[0]
    assert [line.split()[0] for line in lines[2:]] == ["q", "p", "e"]
    assert "0.2: " in lines[2]
    with pytest.raises(ThermoError, match="fewer than 10 rows"):
        fluctuations.analyse(shear_table(np.linspace(0, 0.16, 5), q=np.ones(5), p=np.ones(5),
                                         e=np.ones(5)))
