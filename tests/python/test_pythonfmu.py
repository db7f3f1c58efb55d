"""Our master runs an FMU built by another tool: a pythonfmu first-order lag (pyfmu/first_order_lag.py).

The lag T y' + y = K u is integrated exactly inside the FMU for an input held over a step, so a
master that applies the input at the start of each step must reproduce the closed form to
rounding. Two inputs: a step from 1 to -0.5 at t = 1 s (a repeated time in the table, fmpy's way
to write a step), and a sine sampled on a grid that is not the step grid (linear interpolation).

A pythonfmu binary calls into libpython without linking it, so the host process must have
libpython loaded globally: we give it to `cosim` through COSIM_PRELOAD (see
helpers.pythonfmu_env); fmpy runs inside a Python process, where it is already there.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import helpers

HERE = Path(__file__).resolve().parent
K, T = 2.0, 0.25
H, STOP = 0.01, 2.0


@pytest.fixture(scope="module")
def lag_fmu(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("pythonfmu")
    pythonfmu = Path(sys.executable).parent / "pythonfmu"
    cmd = [str(pythonfmu), "build", "-f", str(HERE / "pyfmu" / "first_order_lag.py"), "--no-external-tool", "-d", str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    assert p.returncode == 0, f"pythonfmu build failed:\n{p.stdout}\n{p.stderr}"
    fmu = out / "FirstOrderLag.fmu"
    assert fmu.is_file(), f"pythonfmu did not write {fmu}: {sorted(out.iterdir())}"
    return fmu


def step_table() -> np.ndarray:
    t = np.array([0.0, 1.0, 1.0, STOP])
    return helpers.make_table({"u": np.array([1.0, 1.0, -0.5, -0.5])}, t)


def step_closed_form(t: np.ndarray) -> np.ndarray:
    y1 = K * 1.0 * (1.0 - math.exp(-1.0 / T))
    return np.where(
        t <= 1.0 + 1e-12,
        K * 1.0 * (1.0 - np.exp(-t / T)),
        K * -0.5 + (y1 - K * -0.5) * np.exp(-(t - 1.0) / T),
    )


def sine_table() -> np.ndarray:
    t = np.append(np.round(np.arange(0.0, STOP, 0.003), 12), STOP)
    return helpers.make_table({"u": np.sin(3.0 * t)}, t)


def sine_recursion(table: np.ndarray, n: int) -> np.ndarray:
    """y_{k+1} = K u(t_k) + (y_k - K u(t_k)) e^{-h/T}, u linearly interpolated, y_0 = 0."""
    a = math.exp(-H / T)
    y = np.zeros(n + 1)
    for k in range(n):
        u = float(np.interp(k * H, table["time"], table["u"]))
        y[k + 1] = K * u + (y[k] - K * u) * a
    return y


def run_both(lag_fmu, table, work_dir, libpython, tag):
    env = helpers.pythonfmu_env(libpython)
    ours = helpers.cosim_run(lag_fmu, table, work_dir, STOP, H, ["y"], params={"K": K, "T": T}, env=env, tag=tag)
    theirs = helpers.fmpy_run(lag_fmu, table, STOP, H, ["y"], params={"K": K, "T": T})
    n = round(STOP / H)
    assert len(ours) == n + 1, f"cosim wrote {len(ours)} rows, expected {n + 1} (t0 and one per step)"
    assert len(theirs) == n + 1
    np.testing.assert_allclose(ours["time"], np.arange(n + 1) * H, rtol=0, atol=1e-9)
    np.testing.assert_allclose(theirs["time"], ours["time"], rtol=0, atol=1e-9)
    return ours, theirs


def test_lag_step_input_matches_closed_form_and_fmpy(lag_fmu, work_dir, libpython, record_metric):
    ours, theirs = run_both(lag_fmu, step_table(), work_dir, libpython, "step")
    exact = step_closed_form(ours["time"])
    err_ours = float(np.max(np.abs(ours["y"] - exact)))
    err_fmpy = float(np.max(np.abs(theirs["y"] - exact)))
    diff = helpers.rel_peak_diff(theirs["y"], ours["y"])
    record_metric("cosim vs closed form, max |dy|", err_ours)
    record_metric("fmpy vs closed form, max |dy|", err_fmpy)
    record_metric("cosim vs fmpy, rel. to peak", diff)
    assert err_fmpy < 1e-10, "fmpy itself disagrees with the closed form: the test is wrong"
    assert err_ours < 1e-10, f"cosim departs from the closed form by {err_ours:.3e}"
    assert diff < 1e-12
    # the step really happened: the output ends near K * -0.5
    assert abs(ours["y"][-1] - K * -0.5) < 0.1


def test_lag_sine_input_matches_recursion_and_fmpy(lag_fmu, work_dir, libpython, record_metric):
    table = sine_table()
    ours, theirs = run_both(lag_fmu, table, work_dir, libpython, "sine")
    ref = sine_recursion(table, round(STOP / H))
    err_ours = helpers.rel_peak_diff(ref, ours["y"])
    err_fmpy = helpers.rel_peak_diff(ref, theirs["y"])
    diff = helpers.rel_peak_diff(theirs["y"], ours["y"])
    record_metric("cosim vs recursion, rel. to peak", err_ours)
    record_metric("fmpy vs recursion, rel. to peak", err_fmpy)
    record_metric("cosim vs fmpy, rel. to peak", diff)
    assert err_fmpy < 1e-12, "fmpy itself disagrees with the recursion: the test is wrong"
    assert err_ours < 1e-12
    assert diff < 1e-12
