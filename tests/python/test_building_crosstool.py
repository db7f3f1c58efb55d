"""The 20-storey benchmark frame (dist/building.fmu) in three masters: ours (`cosim run`), fmpy
and libcosimpy, plus the independent checkers on the packed FMU.

Scenario: the first 8 s of El Centro 1940 N-S (../shared/data/ground-motions/elcentro_1940_ns.txt,
sampled every 0.02 s), scaled by 1.5 so that hinges yield inside the window (the nonlinear path
is the sensitive one), as the `ag` input table at its own sample times (linear interpolation
onto the communication points is exercised: h = 0.01 s falls between samples on every other
point). The communication step 0.01 s is split by the FMU into two Newmark sub-steps of
0.005 s (the default `step_size`), so the sub-stepping is exercised too. 800 steps.

Alignment as in test_cross_tool.py (see helpers.py): the table evaluated at t_k is set before
the step from t_k to t_k + h. Every row of every pair must agree within 1e-9 of that output's
peak, for x[20], a[20], d[1], base_shear and the hysteretic energy (measured: cosim and fmpy
bit-identical; libcosim within ~1e-13, probably because it hands the FMU the step as a float from
integer nanoseconds).
"""

from __future__ import annotations

import itertools
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import helpers

H, STOP = 0.01, 8.0
N = round(STOP / H)
SCALE = 1.5
OUTPUTS = ["x[20]", "a[20]", "d[1]", "base_shear", "hysteretic_energy", "plastic_connections"]
REAL_OUTPUTS = OUTPUTS[:-1]  # plastic_connections is an Integer (libcosim reads reals only here)
TOL = 1e-9
VENV_BIN = Path(sys.executable).parent
RECORD = helpers.REPO_ROOT.parent / "shared" / "data" / "ground-motions" / "elcentro_1940_ns.txt"


@pytest.fixture(scope="session")
def building_fmu(dist_dir) -> Path:
    fmu = dist_dir / "building.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing; build it with cargo build --release --workspace && target/release/cosim pack --out dist", pytrace=False)
    return fmu


@pytest.fixture(scope="module")
def table():
    if not RECORD.is_file():
        pytest.fail(f"the ground-motion record {RECORD} is missing (it belongs to ../shared/data)", pytrace=False)
    data = np.loadtxt(RECORD, comments="#")
    assert data.ndim == 2 and data.shape[1] == 2, f"{RECORD}: expected two columns"
    keep = data[:, 0] <= STOP + 1e-9
    t, ag = data[keep, 0], SCALE * data[keep, 1]
    assert t[0] == 0.0 and t[-1] >= STOP - 1e-9, f"the record does not cover 0..{STOP} s"
    return helpers.make_table({"ag": ag}, t)


@pytest.fixture(scope="module")
def runs(table, cosim, building_fmu, tmp_path_factory):
    work = tmp_path_factory.mktemp("cross-building")
    ours = helpers.cosim_run(building_fmu, table, work, STOP, H, OUTPUTS)
    fmpy = helpers.fmpy_run(building_fmu, table, STOP, H, OUTPUTS)
    libcosim = helpers.libcosim_run(building_fmu, table, STOP, H, REAL_OUTPUTS)
    return {"cosim": ours, "fmpy": fmpy, "libcosim": libcosim}


def test_time_grids(runs):
    helpers.assert_time_grids(runs, N, H, OUTPUTS)


@pytest.mark.parametrize("pair", list(itertools.combinations(["cosim", "fmpy", "libcosim"], 2)), ids="-vs-".join)
def test_outputs_agree(runs, pair, record_metric):
    a, b = pair
    failures = []
    outputs = OUTPUTS if "libcosim" not in pair else REAL_OUTPUTS
    for output in outputs:
        ya, yb = helpers.common_rows(runs, a, b, output)
        d = helpers.rel_peak_diff(ya, yb)
        record_metric(f"building: {output} {a}/{b}", d)
        if not d <= TOL:
            k = int(np.argmax(np.abs(ya - yb)))
            failures.append(f"{output}: max rel. difference {d:.3e} > {TOL:.0e} (first worst row {k}: {ya[k]!r} vs {yb[k]!r})")
    assert not failures, f"{a} and {b} disagree on the building:\n" + "\n".join(failures)


def test_scenario_is_not_trivial(runs, table):
    """Guard against agreeing on nothing: the frame must move, hinges must yield, and the
    absolute roof acceleration must be of the order of the ground acceleration."""
    res = runs["fmpy"]
    assert float(np.max(np.abs(res["x[20]"]))) > 0.05, "the roof hardly moves"
    assert float(np.max(np.abs(res["d[1]"]))) > 5e-3, "the first storey hardly drifts"
    assert res["plastic_connections"][-1] > 0, "no hinge yielded: the nonlinear path is not exercised"
    assert float(res["hysteretic_energy"][-1]) > 0.0
    pga = float(np.max(np.abs(table["ag"])))
    assert float(np.max(np.abs(res["a[20]"]))) > 0.3 * pga
    assert float(np.max(np.abs(res["base_shear"]))) > 1e6


def test_fmpy_validate_finds_no_problem(building_fmu):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(str(building_fmu))
    assert problems == [], "fmpy.validation.validate_fmu reported:\n" + "\n".join(problems)
    p = subprocess.run([str(VENV_BIN / "fmpy"), "validate", str(building_fmu)], capture_output=True, text=True)
    assert p.returncode == 0, f"fmpy validate exited {p.returncode}:\n{p.stdout}\n{p.stderr}"


def test_fmutool_check_reports_nothing(building_fmu):
    p = subprocess.run([str(VENV_BIN / "fmutool"), "-input", str(building_fmu), "-check"], capture_output=True, text=True)
    out = p.stdout + p.stderr
    assert p.returncode == 0, f"fmutool -check exited {p.returncode}:\n{out}"
    bad = [line for line in out.splitlines() if line.startswith(("ERROR", "WARNING", "Traceback"))]
    assert bad == [], "fmutool -check reported:\n" + "\n".join(bad)
    assert "compliant with FMI-2.0" in out, f"fmutool did not confirm the XSD check:\n{out}"
    assert "No semantic error" in out, f"fmutool did not confirm the semantic checks:\n{out}"


def test_cosim_validate_finds_no_problem(cosim, building_fmu):
    p = helpers.run_cosim(["validate", building_fmu], check=False)
    assert p.returncode == 0, f"cosim validate exited {p.returncode}:\n{p.stdout}\n{p.stderr}"
    assert "no problems" in p.stdout + p.stderr, f"cosim validate did not say 'no problems':\n{p.stdout}{p.stderr}"
