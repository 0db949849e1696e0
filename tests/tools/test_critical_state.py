"""tools/critical_state.py: steady windows found, moving runs refused, values against the
analytic critical states of the synthetic members."""
import json

import numpy as np
import pytest

import critical_state
import make_synthetic
from run_tool import run_tool
from thermo_table import ThermoError, ThermoTable, read


def shear_table(ea, **columns):
    cols = {"ea": np.asarray(ea, float)}
    cols.update({k: np.asarray(v, float) for k, v in columns.items()})
    return ThermoTable(list(cols), cols, "memory")


def steady(ea, q=500e3, p=550e3, e=0.2):
    n = len(ea)
    return shear_table(ea, q=np.full(n, q), p=np.full(n, p), e=np.full(n, e))


MEMBERS = {record["name"]: (record, truth) for record, _, truth in make_synthetic.study_members()}


@pytest.mark.parametrize("name", sorted(MEMBERS))
def test_synthetic_members_against_their_analytic_critical_state(data, name):
    record, truth = MEMBERS[name]
    result = critical_state.detect_in_file(data(record["table"]))
    if truth is None:  # the member still softening and dilating at 40%
        assert not result["reached"]
        assert "mean" not in result
        return
    assert result["reached"], result["reason"]
    mean = result["mean"]
    # The window mean of 41 rows of AR(1) noise (5% on q, 2.5% on p', correlation over 0.7% of
    # strain, about 14 independent values) is within about 1.5% of the curve it fluctuates
    # about.
    assert mean["q"] == pytest.approx(truth["q"], rel=0.05)
    assert mean["p"] == pytest.approx(truth["p"], rel=0.05)
    assert mean["e"] == pytest.approx(truth["e"], abs=0.002)
    assert result["ea_end"] == pytest.approx(0.40) and result["rows"] == 41


def test_moving_member_reports_why_and_no_values(data):
    result = critical_state.detect_in_file(data("dense_drained_3200kPa.txt"))
    assert not result["reached"]
    assert result["reason"].startswith("still moving")
    assert "q (" in result["reason"] and "e (" in result["reason"]
    assert result["relative_slope"]["q"] < -critical_state.DEFAULT_TOLERANCES["q"]
    assert result["relative_slope"]["e"] > critical_state.DEFAULT_TOLERANCES["e"]
    assert "mean" not in result and "spread" not in result
    assert "NOT reached" in critical_state.format_result(result)


@pytest.mark.parametrize("quantity", ["q", "p", "e"])
def test_tolerance_is_on_the_fitted_relative_slope(quantity):
    # Noiseless drifts, relative slope s about the window's centre (ea = 0.30): the mean over
    # the window is the value at the centre, so the relative slope is exactly s.
    ea = np.linspace(0.0, 0.40, 161)
    tol = critical_state.DEFAULT_TOLERANCES[quantity]
    for factor, reached in ((0.9, True), (1.1, False)):
        table = steady(ea)
        base = table[quantity][0]
        table.columns[quantity] = base * (1.0 + factor * tol * (ea - 0.30))
        result = critical_state.detect(table)
        assert result["relative_slope"][quantity] == pytest.approx(factor * tol, rel=1e-9)
        assert result["reached"] is reached, result["reason"]
        if not reached:
            assert result["reason"] == (f"still moving: {quantity} (|slope| "
                                        f"{factor * tol:.3g} > {tol:g})")


def test_fluctuations_from_row_to_row_do_not_count():
    # A steady run with 3% white noise on q and p': slopes from one row to the next are a
    # hundred times the tolerance, the slope fitted over the window is within it.
    rng = np.random.default_rng(3)
    ea = np.linspace(0.0, 0.40, 401)
    q = 500e3 * (1 + rng.normal(0, 0.03, ea.size))
    p = 550e3 * (1 + rng.normal(0, 0.03, ea.size))
    table = shear_table(ea, q=q, p=p, e=0.2 + rng.normal(0, 2e-4, ea.size))
    point_to_point = np.abs(np.diff(q) / np.diff(ea)) / 500e3
    assert np.max(point_to_point[ea[1:] > 0.3]) > 100 * critical_state.DEFAULT_TOLERANCES["q"]
    result = critical_state.detect(table)
    assert result["reached"], result["reason"]
    assert result["spread"]["q"] == pytest.approx(0.03 * 500e3, rel=0.2)


def test_too_short_a_shear():
    result = critical_state.detect(steady(np.linspace(0, 0.15, 100)))
    assert not result["reached"]
    assert result["reason"] == "the shear ends at ea = 0.15, below min_strain = 0.3"
    assert critical_state.detect(steady(np.linspace(0, 0.15, 100)), min_strain=0.1)["reached"]


def test_too_few_rows_in_the_window():
    result = critical_state.detect(steady(np.linspace(0, 0.4, 21)))  # rows every 2%
    assert not result["reached"] and result["rows"] == 11
    assert result["reason"] == "11 rows in the window, fewer than 20"


def test_liquefied_and_non_finite():
    ea = np.linspace(0, 0.4, 201)
    result = critical_state.detect(steady(ea, q=0.0, p=0.0))
    assert not result["reached"] and "liquefied" in result["reason"]
    table = steady(ea)
    table.columns["q"][-3] = np.nan
    assert critical_state.detect(table)["reason"] == "non-finite q in the window"
    table = steady(ea)  # a reported column that is not finite is left out, not fatal
    table.columns["u"] = np.full(ea.size, np.nan)
    table.names.append("u")
    result = critical_state.detect(table)
    assert result["reached"] and "u" not in result["mean"]


def test_window_and_columns_options():
    ea = np.linspace(0, 0.4, 401)
    table = steady(ea)
    table.columns["pb"] = np.full(ea.size, 600e3)
    table.names.append("pb")
    result = critical_state.detect(table, window=0.3, columns={"p": "pb"})
    assert result["reached"] and result["rows"] == 301
    assert result["ea_start"] == pytest.approx(0.1) and result["mean"]["p"] == 600e3
    with pytest.raises(ThermoError, match="no column zz"):
        critical_state.detect(table, columns={"q": "zz"})


def test_reads_the_last_shear_of_a_log(data):
    # In the 400 kPa run of formats/, the consolidation and the plain run are not the shear.
    log = critical_state.detect_in_file(data("formats", "synthetic.log"))
    table = critical_state.detect_in_file(data("formats", "with_stage.txt"))
    assert log["reached"] and log["mean"] == table["mean"]


def test_cli_exit_status_and_json(data):
    out = run_tool("critical_state.py", data("dense_drained_200kPa.txt"))
    assert out.returncode == 0 and "critical state reached" in out.stdout
    assert "q  = " in out.stdout and "kPa" in out.stdout
    out = run_tool("critical_state.py", data("dense_drained_3200kPa.txt"), "--json")
    assert out.returncode == 3
    result = json.loads(out.stdout)
    assert result["reached"] is False and "still moving" in result["reason"]
    out = run_tool("critical_state.py", data("dense_drained_200kPa.txt"), "--window", "0.3",
                   "--tol-q", "0.01")
    assert out.returncode == 3 and "window ea 10.0-40.0%" in out.stdout
    out = run_tool("critical_state.py", data("nothing.txt"))  # a bad command line: exit 2
    assert out.returncode == 2 and "no such file" in out.stderr and "nothing.txt" in out.stderr


def test_real_short_shear_is_not_a_critical_state(data):
    # The 120-grain run sheared to 3%: far from a critical state, and said so.
    result = critical_state.detect(read(data("formats", "polydem_small.log")).last_shear())
    assert not result["reached"] and "below min_strain" in result["reason"]


def real_like_run(rng, drift):
    """A drained shear to 40%, a row every 0.11% of strain (the thermo of
    examples/biaxial/in.drained), with fluctuations the size of that 1000-grain run's beyond
    15%: q 10%, s3 1%, e 1.4%, AR(1) correlated over 0.7% of strain (p' = s3 + q/2 then
    fluctuates by about 5%, as measured); q drifts at the given relative slope."""
    ea = np.arange(0.0, 0.4001, 0.0011)
    phi = np.exp(-0.0011 / 0.007)

    def noise(sd):
        out = np.empty(ea.size)
        out[0] = rng.normal(0, sd)
        kicks = rng.normal(0, sd * np.sqrt(1 - phi * phi), ea.size)
        for i in range(1, ea.size):
            out[i] = phi * out[i - 1] + kicks[i]
        return out

    q = 330e3 * (1.0 + drift * (ea - 0.30)) * (1 + noise(0.10))
    s3 = 200e3 * (1 + noise(0.01))
    return shear_table(ea, q=q, p=s3 + q / 2, e=0.285 * (1 + noise(0.014)))


def test_operating_characteristics_at_real_fluctuations():
    # The defaults' promise: with fluctuations as large as a real 1000-grain run's, a steady
    # run passes about 93% of the time, and a drift of q of twice its tolerance (32% of q over
    # the 0.20 window) is refused about 96% of the time (over 1000 runs). 200 runs each here:
    # binomial spread about 0.018 and 0.013.
    rng = np.random.default_rng(2024)
    tol = critical_state.DEFAULT_TOLERANCES["q"]
    steady_pass = np.mean([critical_state.detect(real_like_run(rng, 0.0))["reached"]
                           for _ in range(200)])
    moving_pass = np.mean([critical_state.detect(real_like_run(rng, 2 * tol))["reached"]
                           for _ in range(200)])
    assert steady_pass >= 0.88
    assert moving_pass <= 0.06
