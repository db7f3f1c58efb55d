"""The exported COC system (20-storey frame, 25 MR dampers, the controller FMU) on El Centro
1.0 in other masters' fixed-step loops, against ours (other_masters.py has the full study):

  * a Gauss-Seidel loop over fmpy's FMU2Slave reproduces `cosim run --algorithm gauss-seidel`
    (the scheme `cosim benchmark` uses) on every floor drift and acceleration;
  * libcosim's own algorithm reproduces `cosim run --algorithm jacobi` (both Jacobi, initial
    outputs propagated);
  * J1-J6 computed in Python from `cosim run`'s record agree with `cosim benchmark`'s own
    evaluation of the same system and case, so other_masters.py evaluates every master as
    `cosim benchmark` does.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import helpers
import other_masters as om

RECORDS = helpers.REPO_ROOT.parent / "shared" / "data" / "ground-motions"
SHORT = 3.0  # s of the record for the step-by-step comparisons


@pytest.fixture(scope="module")
def coc(tmp_path_factory, dist_dir, cosim):
    record = RECORDS / "elcentro_1940_ns.txt"
    t, _ = helpers.load_two_column_record(record)
    stop = math.floor(t[-1] / om.H + 1e-9) * om.H
    work = tmp_path_factory.mktemp("coc")
    return om.export_case("coc", record.resolve(), 1.0, work / "system", stop), stop, work


def worst_rel(a: dict, b: dict, n: int) -> float:
    return max(helpers.rel_peak_diff(a[c][:n], b[c][:n]) for c in om.columns())


def test_fmpy_gauss_seidel_loop_equals_ours(coc):
    folder, _, work = coc
    rec = om.columns()
    ours = om.cosim_run(folder, SHORT, "gauss-seidel", rec, work)
    theirs = om.fmpy_gauss_seidel(folder, SHORT, om.H, rec)
    n = round(SHORT / om.H) + 1
    assert len(ours[rec[0]]) == n == len(theirs[rec[0]])
    worst = worst_rel(ours, theirs, n)
    assert worst <= 1e-9, f"fmpy Gauss-Seidel loop differs from cosim by {worst:.3e} of the peak"
    # and the exchange matters: Jacobi is far off on the same system
    jac = om.cosim_run(folder, SHORT, "jacobi", rec, work)
    assert worst_rel(ours, jac, n) > 1e-3


def test_libcosim_equals_our_jacobi(coc):
    folder, _, work = coc
    rec = om.columns()
    ours = om.cosim_run(folder, SHORT, "jacobi", rec, work)
    theirs = om.libcosim(folder, SHORT, om.H, rec)
    n = round(SHORT / om.H) + 1
    # row 0 of libcosim is the rest state written by other_masters (its observer starts
    # after the first step)
    worst = max(helpers.rel_peak_diff(ours[c][1:n], theirs[c][1:n]) for c in rec)
    assert worst <= 1e-9, f"libcosim differs from cosim --algorithm jacobi by {worst:.3e} of the peak"


def test_python_criteria_equal_cosim_benchmark(coc):
    folder, stop, work = coc
    ours = om.cosim_run(folder, stop, "gauss-seidel", om.columns(), work)
    n = om.normalisers(helpers.REPO_ROOT / "results/uncontrolled/normalisers.csv",
                       "elcentro_1940_ns.txt", 1.0)
    j = om.criteria(ours, n, om.H, stop)
    bench = om.cosim_benchmark("coc", ["elcentro-1.0"], "gauss-seidel", RECORDS, work)["elcentro-1.0"]
    np.testing.assert_allclose(j, bench, rtol=1e-9, err_msg="J1-J6: Python vs cosim benchmark")


@pytest.fixture(scope="module")
def active(tmp_path_factory, dist_dir, cosim):
    record = RECORDS / "northridge_1994_sylmar_360.txt"
    t, _ = helpers.load_two_column_record(record)
    stop = math.floor(t[-1] / om.H + 1e-9) * om.H
    work = tmp_path_factory.mktemp("active")
    return om.export_case("active", record.resolve(), 1.0, work / "system", stop), stop, work


def test_active_in_the_fmpy_loop_with_force_jumps(active):
    """The active system's Boolean `force_jumps` reaches the building through the fmpy loop's
    parameters: the loop equals ours; without it (the building ramping the forces) it would
    not."""
    folder, _, work = active
    assert om.force_jumps(folder)
    rec = om.columns()
    ours = om.cosim_run(folder, SHORT, "gauss-seidel", rec, work)
    theirs = om.fmpy_gauss_seidel(folder, SHORT, om.H, rec)
    n = round(SHORT / om.H) + 1
    worst = worst_rel(ours, theirs, n)
    assert worst <= 1e-9, f"fmpy Gauss-Seidel loop differs from cosim by {worst:.3e} of the peak"


def test_python_criteria_of_a_jumping_building_equal_cosim_benchmark(active):
    """J2, J3, J5, J6 of the active system from the building's running values agree with
    `cosim benchmark`; the samples alone (left limits at the jumps) read J5 lower or higher
    by more than that."""
    folder, stop, work = active
    ours = om.cosim_run(folder, stop, "gauss-seidel", om.columns(), work)
    n = om.normalisers(helpers.REPO_ROOT / "results/uncontrolled/normalisers.csv",
                       "northridge_1994_sylmar_360.txt", 1.0)
    j = om.criteria(ours, n, om.H, stop, jumps=True)
    bench = om.cosim_benchmark("active", ["northridge-1.0"], "gauss-seidel", RECORDS, work)["northridge-1.0"]
    np.testing.assert_allclose(j, bench, rtol=1e-9, err_msg="J1-J6: Python vs cosim benchmark")
    samples = om.criteria(ours, n, om.H, stop, jumps=False)
    assert abs(samples[4] - bench[4]) > 1e-3 * bench[4], (samples, bench)
