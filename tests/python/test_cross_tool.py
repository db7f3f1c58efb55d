"""One MR-damper scenario in three masters: ours (`cosim run`), fmpy and libcosimpy.

Scenario: a sinusoidal stroke x = X sin(2 pi f t), v = dx/dt (X = 0.05 m, f = 1 Hz) and a
voltage schedule stepping 0 -> 2.5 -> 5 -> 7.5 -> 10 V every 0.8 s; h = 0.005 s, 4 s (800 steps).
The input table is sampled every 0.002 s (not the step grid, so linear interpolation is
exercised); the voltage steps are repeated times in the table (fmpy's convention: the
right-hand value applies from that time on) and fall on communication points.

All three masters get the same input sequence (see helpers.py for the alignment): the table
evaluated at t_k is set before the step from t_k to t_k + h. For libcosimpy the values are
computed with fmpy's own interpolation routine and set through an override manipulator before
each `execution.step()`. Every output row of every pair must agree within 1e-9 of that output's
peak; the time grids must be the same.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

import helpers

X_AMP, FREQ = 0.05, 1.0
H, STOP = 0.005, 4.0
N = round(STOP / H)
TABLE_DT = 0.002
SCHEDULE = [(0.0, 0.0), (0.8, 2.5), (1.6, 5.0), (2.4, 7.5), (3.2, 10.0)]  # (from time, voltage)
OUTPUTS = ["force", "u", "z", "power"]
TOL = 1e-9
INTEGER_PARAMS = {"model", "n_devices"}

CASES = {
    # name: start values (parameters)
    "modified-bouc-wen-defaults": {},
    "bouc-wen-2-devices": {"model": 2, "n_devices": 2},
    "bingham": {"model": 3},
}


def voltage_at(t: float) -> float:
    v = SCHEDULE[0][1]
    for t_from, volts in SCHEDULE:
        if t >= t_from - 1e-12:
            v = volts
    return v


def damper_table() -> np.ndarray:
    grid = [round(i * TABLE_DT, 12) for i in range(round(STOP / TABLE_DT) + 1)]
    steps = {t for t, _ in SCHEDULE[1:]}
    times, volts = [], []
    for t in grid:
        if t in steps:  # a step: the value before, then the value after, at the same time
            times.append(t)
            volts.append(voltage_at(t - 1e-9))
        times.append(t)
        volts.append(voltage_at(t))
    t = np.array(times)
    w = 2.0 * math.pi * FREQ
    return helpers.make_table(
        {"x": X_AMP * np.sin(w * t), "v": X_AMP * w * np.cos(w * t), "voltage": np.array(volts)}, t
    )


@pytest.fixture(scope="module")
def table():
    t = damper_table()
    # the schedule is really encoded as steps on communication points of the run
    for t_step, _ in SCHEDULE[1:]:
        assert np.count_nonzero(t["time"] == t_step) == 2
        assert abs(t_step / H - round(t_step / H)) < 1e-9
    return t


@pytest.fixture(scope="module", params=list(CASES))
def runs(request, table, cosim, mr_damper_fmu, tmp_path_factory):
    params = CASES[request.param]
    work = tmp_path_factory.mktemp(f"cross-{request.param}")
    ours = helpers.cosim_run(mr_damper_fmu, table, work, STOP, H, OUTPUTS, params=params)
    fmpy = helpers.fmpy_run(mr_damper_fmu, table, STOP, H, OUTPUTS, params=params)
    libcosim = helpers.libcosim_run(mr_damper_fmu, table, STOP, H, OUTPUTS, params=params, integer_params=INTEGER_PARAMS)
    return request.param, {"cosim": ours, "fmpy": fmpy, "libcosim": libcosim}


def test_time_grids(runs):
    _, r = runs
    helpers.assert_time_grids(r, N, H, OUTPUTS)


@pytest.mark.parametrize("pair", list(itertools.combinations(["cosim", "fmpy", "libcosim"], 2)), ids="-vs-".join)
def test_outputs_agree(runs, pair, record_metric):
    case, r = runs
    a, b = pair
    failures = []
    for output in OUTPUTS:
        ya, yb = helpers.common_rows(r, a, b, output)
        d = helpers.rel_peak_diff(ya, yb)
        record_metric(f"{case}: {output} {a}/{b}", d)
        if not d <= TOL:
            k = int(np.argmax(np.abs(ya - yb)))
            failures.append(f"{output}: max rel. difference {d:.3e} > {TOL:.0e} (first worst row {k}: {ya[k]!r} vs {yb[k]!r})")
    assert not failures, f"{a} and {b} disagree on {case}:\n" + "\n".join(failures)


def test_scenario_is_not_trivial(runs):
    """Guard against agreeing on nothing: the force must be large, grow with voltage and
    dissipate energy, and u must follow the schedule."""
    case, r = runs
    res = r["fmpy"]
    t, force, power = res["time"], res["force"], res["power"]
    assert np.all(np.isfinite(force))
    peak_by_segment = []
    bounds = [s for s, _ in SCHEDULE] + [STOP]
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        sel = (t > lo + 0.4) & (t <= hi)  # the second half of each segment (after the u filter)
        peak_by_segment.append(float(np.max(np.abs(force[sel]))))
    assert peak_by_segment[0] > 1e3, f"peak force at 0 V is only {peak_by_segment[0]:.3g} N"
    assert peak_by_segment[-1] > 2.0 * peak_by_segment[0], f"force barely grows with voltage: {peak_by_segment}"
    # a damper absorbs energy over a cycle: the mean mechanical power is positive
    assert float(np.mean(power[1:])) > 0.0, "mean absorbed power is not positive"
    # the filtered voltage ends near the last command of the schedule
    assert abs(res["u"][-1] - SCHEDULE[-1][1]) < 0.5, f"u ends at {res['u'][-1]}"
