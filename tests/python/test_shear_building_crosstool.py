"""The thesis chapter 5 shear buildings (dist/shear_building.fmu, `preset` 1, 6, 7) in three
masters: ours (`cosim run`), fmpy and libcosimpy, plus the independent checkers on the packed FMU.

Scenarios (docs/shear-building.md, preset table), each driven by a segment of El Centro 1940 N-S
(../shared/data/ground-motions/elcentro_1940_ns.txt, dt = 0.02 s) as the `ag` input table at
the record's own sample times, so that fmpy's linear interpolation onto the communication points
(h = 0.01 s) is exercised on every other point:
  * preset 1, §5.3.2.1 SDOF Bouc-Wen (law 1), El Centro scaled to PGA 0.15 g (x 0.43064), 10 s;
  * preset 6, §5.4.3.2 case 2 2DOF with a damage schedule (k2 step at 5 s, ramp to 10 s, steps
    of k1 and k2 at 10 s), El Centro x 0.5, 12 s;
  * preset 7, §5.4.3.3 3DOF with the built-in roof sinusoid 98.3*3*sin(6t) N and the k1/c1 step
    at 5 s, plus El Centro x 1.0 (so that both loads act), 8 s.

Alignment as in test_cross_tool.py (see helpers.py): the table evaluated at t_k is set before
the step from t_k to t_k + h. Every row of every pair must agree within 1e-9 of that output's
peak. Beyond the cross-tool agreement, the runs are checked against what the presets promise
(damage schedule in k_now/c_now, floor equilibrium base_shear = sum p - sum m a, the Bouc-Wen
path really nonlinear) and the linear 2DOF (preset 2) against an exact zero-order-hold
discretisation computed here, so that three tools do not agree on a wrong answer.
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest

import helpers

H = 0.01
TOL = 1e-9
RECORD = helpers.SHARED_GROUND_MOTIONS / "elcentro_1940_ns.txt"
TOOLS = ["cosim", "fmpy", "libcosim"]

CASES = {
    # name: preset, scale of El Centro, stop time, outputs compared, masses (docs preset table)
    "p1-sdof-bouc-wen-5321": dict(
        preset=1, scale=0.43064, stop=10.0, masses=[1.0],
        outputs=["x[1]", "a[1]", "r[1]", "d[1]", "base_shear", "energy_input", "energy_restoring"],
    ),
    "p6-2dof-damage-5432": dict(
        preset=6, scale=0.5, stop=12.0, masses=[1.0, 1.0],
        outputs=["x[1]", "x[2]", "a[1]", "a[2]", "r[1]", "r[2]", "base_shear", "k_now[1]", "k_now[2]"],
    ),
    "p7-3dof-roof-sine-5433": dict(
        preset=7, scale=1.0, stop=8.0, masses=[98.3, 98.3, 98.3],
        outputs=["x[1]", "x[3]", "a[1]", "a[2]", "a[3]", "r[1]", "base_shear", "k_now[1]", "c_now[1]"],
    ),
}


@pytest.fixture(scope="session")
def shear_building_fmu(dist_dir) -> Path:
    fmu = dist_dir / "shear_building.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing; build it with cargo build --release --workspace && target/release/cosim pack --out dist", pytrace=False)
    return fmu


@pytest.fixture(scope="module")
def elcentro():
    if not RECORD.is_file():
        pytest.fail(f"the ground-motion record {RECORD} is missing (it belongs to ../shared/data)", pytrace=False)
    t, a = helpers.load_two_column_record(RECORD)
    assert t[0] == 0.0 and abs(t[1] - 0.02) < 1e-12, f"{RECORD}: expected samples every 0.02 s from 0"
    return t, a


def ag_table(elcentro, scale: float, stop: float) -> np.ndarray:
    t, a = elcentro
    keep = t <= stop + 1e-9
    assert t[keep][-1] >= stop - 1e-9, f"the record does not cover 0..{stop} s"
    return helpers.make_table({"ag": scale * a[keep]}, t[keep])


@pytest.fixture(scope="module", params=list(CASES))
def runs(request, elcentro, cosim, shear_building_fmu, tmp_path_factory):
    case = CASES[request.param]
    table = ag_table(elcentro, case["scale"], case["stop"])
    params = {"preset": case["preset"]}
    work = tmp_path_factory.mktemp(f"cross-{request.param}")
    stop, outs = case["stop"], case["outputs"]
    r = {
        "cosim": helpers.cosim_run(shear_building_fmu, table, work, stop, H, outs, params=params),
        "fmpy": helpers.fmpy_run(shear_building_fmu, table, stop, H, outs, params=params),
        "libcosim": helpers.libcosim_run(shear_building_fmu, table, stop, H, outs, params=params, integer_params={"preset"}),
    }
    return request.param, case, r


def test_time_grids(runs):
    _, case, r = runs
    n = round(case["stop"] / H)
    grid = np.arange(n + 1) * H
    assert len(r["cosim"]) == n + 1, f"cosim: {len(r['cosim'])} rows, expected t0 plus {n} steps"
    assert len(r["fmpy"]) == n + 1, f"fmpy: {len(r['fmpy'])} rows"
    assert len(r["libcosim"]) == n, f"libcosim: {len(r['libcosim'])} rows"
    np.testing.assert_allclose(r["cosim"]["time"], grid, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["fmpy"]["time"], grid, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["libcosim"]["time"], grid[1:], rtol=0, atol=1e-9)
    for tool in TOOLS:
        missing = [o for o in case["outputs"] if o not in r[tool].dtype.names]
        assert not missing, f"{tool} result lacks {missing}"


@pytest.mark.parametrize("pair", list(itertools.combinations(TOOLS, 2)), ids="-vs-".join)
def test_outputs_agree(runs, pair, record_metric):
    name, case, r = runs
    a, b = pair
    failures = []
    for output in case["outputs"]:
        ya, yb = helpers.common_rows(r, a, b, output)
        d = helpers.rel_peak_diff(ya, yb)
        record_metric(f"{name}: {output} {a}/{b}", d)
        if not d <= TOL:
            k = int(np.argmax(np.abs(ya - yb)))
            failures.append(f"{output}: max rel. difference {d:.3e} > {TOL:.0e} (first worst row {k}: {ya[k]!r} vs {yb[k]!r})")
    assert not failures, f"{a} and {b} disagree on {name}:\n" + "\n".join(failures)


def test_scenario_is_not_trivial(runs):
    """Guard against agreeing on nothing: the structure moves, at the level the input implies."""
    name, case, r = runs
    res = r["fmpy"]
    for output in case["outputs"]:
        y = res[output]
        assert np.all(np.isfinite(y)), f"{name}: {output} is not finite"
        assert float(np.max(np.abs(y))) > 0.0, f"{name}: {output} is identically zero"
    peak_x1 = float(np.max(np.abs(res["x[1]"])))
    assert peak_x1 > 1e-3, f"{name}: the first floor hardly moves (peak {peak_x1:.3g} m)"


def row(res: np.ndarray, t: float) -> int:
    k = int(np.argmin(np.abs(res["time"] - t)))
    assert abs(res["time"][k] - t) < 1e-9, f"no row at t = {t}"
    return k


def test_preset_is_applied(runs):
    """The damage schedules of the presets (docs preset table) show in k_now/c_now, in every tool."""
    name, case, r = runs
    for tool in TOOLS:
        res = r[tool]
        at = lambda out, t: float(res[out][row(res, t)])  # noqa: E731
        if case["preset"] == 6:
            # k1: 12 -> 10 at 10 s; k2: 10 -> 9 at 5 s, ramp to 7 at 10 s, then 6 at 10 s
            assert at("k_now[1]", 9.99) == 12.0 and at("k_now[1]", 10.0) == 10.0, tool
            assert at("k_now[2]", 4.99) == 10.0, tool
            assert abs(at("k_now[2]", 5.0) - 9.0) < 1e-12, tool
            assert abs(at("k_now[2]", 7.5) - 8.0) < 1e-12, tool
            assert abs(at("k_now[2]", 9.99) - (9.0 - 2.0 * 4.99 / 5.0)) < 1e-12, tool
            assert abs(at("k_now[2]", 10.0) - 6.0) < 1e-12 and abs(at("k_now[2]", 12.0) - 6.0) < 1e-12, tool
        elif case["preset"] == 7:
            # k1 5.16e5 -> 2.16e5 and c1 125 -> 40 at 5 s
            assert at("k_now[1]", 4.99) == 5.16e5 and at("k_now[1]", 5.0) == 2.16e5, tool
            assert at("c_now[1]", 4.99) == 125.0 and at("c_now[1]", 5.0) == 40.0, tool


def test_floor_equilibrium(runs):
    """base_shear = sum_i p_i - sum_i m_i a_i (docs equations); preset 7 has the roof load
    p_3 = 98.3*3*sin(6 t) built in, evaluated at the row's time (the FMU's current time)."""
    name, case, r = runs
    n = len(case["masses"])
    if not all(f"a[{i}]" in case["outputs"] for i in range(1, n + 1)):
        pytest.fail(f"{name}: the case must record every a[i] for this check")
    for tool in TOOLS:
        res = r[tool]
        p = np.zeros(len(res))
        if case["preset"] == 7:
            p = 98.3 * 3.0 * np.sin(6.0 * res["time"])
        inertia = sum(m * res[f"a[{i + 1}]"] for i, m in enumerate(case["masses"]))
        resid = res["base_shear"] - (p - inertia)
        rel = float(np.max(np.abs(resid)) / np.max(np.abs(res["base_shear"])))
        assert rel < 1e-9, f"{name} ({tool}): base_shear - (sum p - sum m a) is {rel:.3e} of the peak"


def test_bouc_wen_path_is_nonlinear(runs):
    """Preset 1 is law 1 with alpha = 0: r = k z, not k x; the hysteresis must show."""
    name, case, r = runs
    if case["preset"] != 1:
        return
    res = r["fmpy"]
    dev = float(np.max(np.abs(res["r[1]"] - 9.0 * res["x[1]"])) / np.max(np.abs(res["r[1]"])))
    assert dev > 1e-3, f"r[1] = k x[1] within {dev:.2e} of the peak: the Bouc-Wen law is not exercised"
    # the restoring work W_rest = int r ddot is positive at the end (energy stored and dissipated)
    assert float(res["energy_restoring"][-1]) > 0.0


# ---------------------------------------------------------------------------------------------
# Independent reference: the linear 2DOF (preset 2, §5.3.2.2) under a zero-order-hold ag is a
# linear recurrence x_{k+1} = Phi x_k + Gamma ag_k, computed here with a matrix exponential.
# ---------------------------------------------------------------------------------------------
def expm(a: np.ndarray) -> np.ndarray:
    """Matrix exponential by scaling and squaring of a Taylor series (ample for a 5x5 here)."""
    norm = float(np.max(np.sum(np.abs(a), axis=1)))
    s = max(0, int(math.ceil(math.log2(norm))) + 4) if norm > 0 else 0
    b = a / 2.0**s
    term = np.eye(len(a))
    out = np.eye(len(a))
    for j in range(1, 30):
        term = term @ b / j
        out = out + term
    for _ in range(s):
        out = out @ out
    return out


def test_linear_2dof_matches_exact_zoh_discretisation(elcentro, shear_building_fmu, record_metric):
    m = np.diag([1.0, 1.0])
    c1, c2, k1, k2 = 0.6, 0.5, 12.0, 10.0  # docs preset table, preset 2
    kk = np.array([[k1 + k2, -k2], [-k2, k2]])
    cc = np.array([[c1 + c2, -c2], [-c2, c2]])
    minv = np.linalg.inv(m)
    # state [x1, x2, v1, v2, ag] with ag held: augmenting ag as a constant state gives Gamma
    a = np.zeros((5, 5))
    a[0:2, 2:4] = np.eye(2)
    a[2:4, 0:2] = -minv @ kk
    a[2:4, 2:4] = -minv @ cc
    a[2:4, 4] = -1.0
    phi = expm(a * H)
    stop = 12.0
    table = ag_table(elcentro, 0.5, stop)
    res = helpers.fmpy_run(shear_building_fmu, table, stop, H, ["x[1]", "x[2]", "a[2]"], params={"preset": 2})
    n = round(stop / H)
    y = np.zeros(5)
    xs = [y[:2].copy()]
    acc2 = []
    for k in range(n):
        ag = helpers.interpolate_like_fmpy(table, k * H)["ag"]  # what fmpy sets before step k
        y[4] = ag
        y = phi @ y
        xs.append(y[:2].copy())
        # absolute acceleration of floor 2 at the end of the step, with the step's (held) ag
        acc2.append((-(kk @ y[:2]) - cc @ y[2:4])[1] / m[1, 1])
    xs = np.array(xs)
    for i in (0, 1):
        d = helpers.rel_peak_diff(xs[:, i], res[f"x[{i + 1}]"])
        record_metric(f"preset 2 x[{i + 1}] FMU/exact ZOH", d)
        assert d < 1e-8, f"x[{i + 1}] differs from the exact ZOH solution by {d:.3e} of the peak"
    d = helpers.rel_peak_diff(np.array(acc2), res["a[2]"][1:])
    record_metric("preset 2 a[2] FMU/exact ZOH", d)
    assert d < 1e-8, f"a[2] differs from the exact ZOH solution by {d:.3e} of the peak"


# ---------------------------------------------------------------------------------------------
# Independent checkers on the packed FMU
# ---------------------------------------------------------------------------------------------
CHECKERS = {
    "fmpy-validate": helpers.fmpy_validate_problems,
    "fmutool-check": helpers.fmutool_check_problems,
    "cosim-validate": helpers.cosim_validate_problems,
}


@pytest.mark.parametrize("checker", list(CHECKERS))
def test_checkers_find_no_problem(checker, shear_building_fmu, cosim):
    problems = CHECKERS[checker](shear_building_fmu)
    assert problems == [], f"{checker} on {shear_building_fmu}:\n" + "\n".join(problems)
