"""The packed mr_damper FMU under fmpy against an independent reference written here.

The reference integrates the damper equations of thesis §2.2.2 with scipy's Radau
(rtol 1e-10, tiny atol) step by step with the same zero-order-hold inputs as fmpy gives
the FMU: the stroke x = X sin(wt), its velocity v = X w cos(wt) and the command voltage,
sampled at the start of each communication step and held over it.

- model 1, modified Bouc-Wen (Spencer et al. 1997, eq. 2-4):
    F = c1 y' + k1 (x - x0),  y' = (alpha z + c0 x' + k0 (x - y)) / (c0 + c1),
    z' = -gamma |x' - y'| z |z|^(n-1) - beta (x' - y') |z|^n + A (x' - y'),
    alpha = alpha_a + alpha_b u,  c1 = c1a + c1b u,  c0 = c0a + c0b u,  u' = -eta (u - v)
- model 2, Bouc-Wen (eq. 2-3):
    F = c0 x' + k0 (x - x0) + alpha z,  z' = -gamma |x'| z |z|^(n-1) - beta x' |z|^n + A x'

Parameters: the 1000 kN damper of Table 2-1 (SI). The FMU's force after each step is
compared with the reference at the same time (state after the step, inputs of the step):
peak force within 0.5 %, every sample within 0.5 % of the peak, at 0, 2.5, 5, 7.5, 10 V.

The FMU is `dist/mr_damper.fmu` under the repository root (override: MR_DAMPER_FMU).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

REPO_ROOT = Path(__file__).resolve().parents[2]

# Table 2-1 in SI units (kN -> N).
P = dict(
    c0a=110e3, c0b=114.3e3, k0=2.0, c1a=8359.2e3, c1b=7481.9e3, k1=9.7, x0=0.18,
    alpha_a=46.2e3, alpha_b=41.2e3, gamma=164.0, beta=164.0, A=1107.2, n=2.0, eta=100.0,
    v_max=10.0,
)
H = 0.005          # communication step [s]
T_END = 2.0        # two cycles [s]
AMP, FREQ = 0.1, 1.0
VOLTAGES = [0.0, 2.5, 5.0, 7.5, 10.0]


@pytest.fixture(scope="module")
def fmu_path() -> Path:
    path = Path(os.environ.get("MR_DAMPER_FMU", REPO_ROOT / "dist" / "mr_damper.fmu"))
    if not path.is_file():
        pytest.fail(f"{path} is missing: build and pack the FMUs first (cosim pack --out dist)")
    return path


def _bouc_wen(z: float, w: float) -> float:
    n, az = P["n"], abs(z)
    return -P["gamma"] * abs(w) * z * az ** (n - 1) - P["beta"] * w * az**n + P["A"] * w


def _coefficients(u: float):
    return (P["c0a"] + P["c0b"] * u, P["c1a"] + P["c1b"] * u, P["alpha_a"] + P["alpha_b"] * u)


def _rhs(model: int, x: float, xd: float, v: float):
    def f(_t, s):
        y, z, u = s
        c0, c1, alpha = _coefficients(u)
        ud = -P["eta"] * (u - v)
        if model == 1:
            yd = (alpha * z + c0 * xd + P["k0"] * (x - y)) / (c0 + c1)
            return [yd, _bouc_wen(z, xd - yd), ud]
        return [0.0, _bouc_wen(z, xd), ud]

    return f


def _force(model: int, s, x: float, xd: float) -> float:
    y, z, u = s
    c0, c1, alpha = _coefficients(u)
    if model == 1:
        yd = (alpha * z + c0 * xd + P["k0"] * (x - y)) / (c0 + c1)
        return c1 * yd + P["k1"] * (x - P["x0"])
    return c0 * xd + P["k0"] * (x - P["x0"]) + alpha * z


def _inputs(t: np.ndarray):
    w = 2 * np.pi * FREQ
    return AMP * np.sin(w * t), AMP * w * np.cos(w * t)


def reference(model: int, voltage: float, n_steps: int) -> np.ndarray:
    """Force at t_1 ... t_n (after each step, with that step's held inputs)."""
    v = min(max(voltage, 0.0), P["v_max"])
    x, xd = _inputs(np.arange(n_steps) * H)
    s = np.zeros(3)
    out = np.empty(n_steps)
    for k in range(n_steps):
        sol = solve_ivp(_rhs(model, x[k], xd[k], v), (0.0, H), s, method="Radau",
                        rtol=1e-10, atol=[1e-14, 1e-13, 1e-13])
        assert sol.success, sol.message
        s = sol.y[:, -1]
        out[k] = _force(model, s, x[k], xd[k])
    return out


def simulate(fmu: Path, model: int, voltage: float, n_steps: int) -> tuple[np.ndarray, np.ndarray]:
    from fmpy import simulate_fmu

    t = np.arange(n_steps + 1) * H
    x, xd = _inputs(t)
    table = np.zeros(len(t), dtype=[("time", float), ("x", float), ("v", float), ("voltage", float)])
    table["time"], table["x"], table["v"], table["voltage"] = t, x, xd, voltage
    res = simulate_fmu(str(fmu), start_time=0.0, stop_time=n_steps * H, output_interval=H,
                       input=table, start_values={"model": model}, output=["force"])
    return res["time"], res["force"]


@pytest.mark.parametrize("model", [1, 2], ids=["modified_bouc_wen", "bouc_wen"])
@pytest.mark.parametrize("voltage", VOLTAGES)
def test_fmu_force_matches_radau_reference(fmu_path, model, voltage, record_metric):
    n_steps = int(round(T_END / H))
    f_ref = reference(model, voltage, n_steps)
    time, force = simulate(fmu_path, model, voltage, n_steps)
    # fmpy records the initial point and then the outputs after each step.
    assert len(time) == n_steps + 1, len(time)
    np.testing.assert_allclose(time[1:], np.arange(1, n_steps + 1) * H, atol=1e-9)
    f_fmu = force[1:]
    peak_ref = np.max(np.abs(f_ref))
    peak_err = abs(np.max(np.abs(f_fmu)) - peak_ref) / peak_ref
    hist_err = np.max(np.abs(f_fmu - f_ref)) / peak_ref
    record_metric(f"peak rel. error (model {model}, {voltage} V)", float(peak_err))
    record_metric(f"history err/peak (model {model}, {voltage} V)", float(hist_err))
    assert peak_err < 5e-3, f"peak {np.max(np.abs(f_fmu))} vs {peak_ref}"
    assert hist_err < 5e-3, f"max |F_fmu - F_ref| / peak = {hist_err}"
