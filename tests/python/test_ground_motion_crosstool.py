"""dist/ground_motion.fmu in three masters: ours (`cosim run`), fmpy and libcosimpy, plus the
independent checkers on the packed FMU.

Cases:
  * playback: `record` = ../shared/data/ground-motions/elcentro_1940_ns.txt (as an absolute
    path; a relative one is checked separately), `scale` = 1.5, h = 0.01 s (half the record's
    0.02 s, so every other row is a linear midpoint), 54 s (the record ends at 53.74 s);
  * synthetic: the default Kanai-Tajimi record (`record` empty) with a fixed seed, h = `synth_dt`
    = 0.005 s, 20.5 s (the default duration is 20 s).

String parameters: fmpy start_values, libcosimpy string_initial_value, `cosim run --param
record=PATH`. The FMU has no inputs: all three masters just step (helpers.py, table=None).

Output-time convention (docs/ground-motion.md): the output at a communication point t is
scale*a(t) at the FMU's current time, so the row labelled t_k (read after the step that ends at
t_k, or after initialisation for t0) is scale*a(t_k); a(t) is linear between samples and 0
after the last one.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

import helpers

TOL = 1e-9
TOOLS = ["cosim", "fmpy", "libcosim"]
RECORD = helpers.SHARED_GROUND_MOTIONS / "elcentro_1940_ns.txt"
RECORD_RELATIVE = "../shared/data/ground-motions/elcentro_1940_ns.txt"  # from the repo root
ELCENTRO_PGA = 3.417  # m/s2, the shared record's peak (docs/ground-motion.md)
SCALE = 1.5
SEED = 7
TARGET_PGA = 2.943  # the synthetic default
OUTPUTS = ["ag", "pga", "record_end"]

CASES = {
    "elcentro-x1.5": dict(params={"record": str(RECORD), "scale": SCALE}, step=0.01, stop=54.0),
    "synthetic-seed7": dict(params={"seed": SEED}, step=0.005, stop=20.5),
}


@pytest.fixture(scope="session")
def ground_motion_fmu(dist_dir) -> Path:
    fmu = dist_dir / "ground_motion.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing; build it with cargo build --release --workspace && target/release/cosim pack --out dist", pytrace=False)
    return fmu


@pytest.fixture(scope="module")
def elcentro():
    if not RECORD.is_file():
        pytest.fail(f"the ground-motion record {RECORD} is missing (it belongs to ../shared/data)", pytrace=False)
    return helpers.load_two_column_record(RECORD)


def run_all(fmu: Path, case: dict, work: Path) -> dict[str, np.ndarray]:
    params, h, stop = case["params"], case["step"], case["stop"]
    return {
        "cosim": helpers.cosim_run(fmu, None, work, stop, h, OUTPUTS, params=params),
        "fmpy": helpers.fmpy_run(fmu, None, stop, h, OUTPUTS, params=params),
        "libcosim": helpers.libcosim_run(
            fmu, None, stop, h, OUTPUTS, params=params, integer_params={"seed"}, string_params={"record", "units"}
        ),
    }


@pytest.fixture(scope="module", params=list(CASES))
def runs(request, elcentro, cosim, ground_motion_fmu, tmp_path_factory):
    case = CASES[request.param]
    work = tmp_path_factory.mktemp(f"cross-{request.param}")
    return request.param, case, run_all(ground_motion_fmu, case, work)


def test_time_grids(runs):
    _, case, r = runs
    h, n = case["step"], round(case["stop"] / case["step"])
    grid = np.arange(n + 1) * h
    assert len(r["cosim"]) == n + 1, f"cosim: {len(r['cosim'])} rows, expected t0 plus {n} steps"
    assert len(r["fmpy"]) == n + 1, f"fmpy: {len(r['fmpy'])} rows"
    assert len(r["libcosim"]) == n, f"libcosim: {len(r['libcosim'])} rows"
    np.testing.assert_allclose(r["cosim"]["time"], grid, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["fmpy"]["time"], grid, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r["libcosim"]["time"], grid[1:], rtol=0, atol=1e-9)


@pytest.mark.parametrize("pair", list(itertools.combinations(TOOLS, 2)), ids="-vs-".join)
def test_ag_agrees(runs, pair, record_metric):
    name, _, r = runs
    a, b = pair
    failures = []
    for output in OUTPUTS:
        ya, yb = helpers.common_rows(r, a, b, output)
        d = helpers.rel_peak_diff(ya, yb)
        record_metric(f"{name}: {output} {a}/{b}", d)
        if not d <= TOL:
            k = int(np.argmax(np.abs(ya - yb)))
            failures.append(f"{output}: max rel. difference {d:.3e} > {TOL:.0e} (first worst row {k}: {ya[k]!r} vs {yb[k]!r})")
    assert not failures, f"{a} and {b} disagree on {name}:\n" + "\n".join(failures)


def test_playback_is_the_scaled_record(runs, elcentro, record_metric):
    """Rows at sample times are scale*sample, rows between are the linear midpoints, rows after
    the last sample are 0, to 1e-12 of the peak, in every tool; t0 (cosim, fmpy) is sample 0."""
    name, _, r = runs
    if not name.startswith("elcentro"):
        return
    t_rec, a_rec = elcentro
    peak = SCALE * float(np.max(np.abs(a_rec)))
    for tool in TOOLS:
        res = r[tool]
        t, ag = res["time"], res["ag"]
        on_sample = np.abs(t / 0.02 - np.round(t / 0.02)) < 1e-6
        inside = t <= t_rec[-1] + 1e-9
        j = np.round(t[on_sample & inside] / 0.02).astype(int)
        np.testing.assert_array_equal(t_rec[j], np.round(t[on_sample & inside], 2))  # the same instants
        d = float(np.max(np.abs(ag[on_sample & inside] - SCALE * a_rec[j]))) / peak
        record_metric(f"{tool}: ag vs scale*samples (on sample times)", d)
        assert d <= 1e-12, f"{tool}: ag at sample times differs from scale*samples by {d:.3e} of the peak"
        expected = SCALE * np.interp(t, t_rec, a_rec, left=0.0, right=0.0)
        d_all = float(np.max(np.abs(ag[inside] - expected[inside]))) / peak
        record_metric(f"{tool}: ag vs scale*linear interpolation (all rows)", d_all)
        assert d_all <= 1e-12, f"{tool}: ag between samples is not the linear interpolation ({d_all:.3e} of the peak)"
        assert np.count_nonzero(~on_sample & inside) > 2000, "the run has no midpoints: the step is wrong"
        after = ag[t > t_rec[-1] + 1e-9]
        assert len(after) > 10 and np.all(after == 0.0), f"{tool}: ag is not 0 after the record's end"
        np.testing.assert_allclose(res["record_end"], t_rec[-1], rtol=1e-15, atol=0)
        if tool != "libcosim":
            assert t[0] == 0.0 and ag[0] == SCALE * a_rec[0], f"{tool}: the t0 row is {ag[0]!r}, not scale*a(0)"


def test_pga_of_scaled_elcentro(runs, record_metric):
    name, _, r = runs
    if not name.startswith("elcentro"):
        return
    want = SCALE * ELCENTRO_PGA
    for tool in TOOLS:
        res = r[tool]
        pga_param = float(res["pga"][-1])
        pga_seen = float(np.max(np.abs(res["ag"])))
        record_metric(f"{tool}: pga parameter / (1.5 x 3.417) - 1", pga_param / want - 1.0)
        assert abs(pga_param / want - 1.0) <= 1e-4, f"{tool}: pga = {pga_param!r}, expected {want} within 1e-4"
        assert abs(pga_seen / want - 1.0) <= 1e-4, f"{tool}: max|ag| = {pga_seen!r}, expected {want} within 1e-4"
        assert np.all(res["pga"] == pga_param), f"{tool}: the calculated parameter pga changes during the run"


def test_synthetic_record(runs):
    """The seeded default: peak |ag| = target_pga exactly at a sample (h = synth_dt hits every
    sample), the calculated pga says so, the envelope starts at 0 and ag is 0 after the duration."""
    name, _, r = runs
    if not name.startswith("synthetic"):
        return
    for tool in TOOLS:
        res = r[tool]
        t, ag = res["time"], res["ag"]
        assert abs(float(np.max(np.abs(ag))) / TARGET_PGA - 1.0) <= 1e-12, f"{tool}: max|ag| = {np.max(np.abs(ag))!r}"
        assert np.all(np.abs(res["pga"] / TARGET_PGA - 1.0) <= 1e-12), f"{tool}: pga = {res['pga'][-1]!r}"
        assert abs(float(res["record_end"][-1]) - 20.0) < 1e-9, f"{tool}: record_end = {res['record_end'][-1]!r}"
        assert np.all(ag[t > 20.0 + 1e-9] == 0.0), f"{tool}: ag is not 0 after the duration"
        # the Jennings envelope rises as (t/t1)^2: weak start, strong middle
        early = float(np.max(np.abs(ag[t <= 0.5])))
        middle = float(np.max(np.abs(ag[(t >= 2.0) & (t <= 10.0)])))
        assert middle > 5.0 * early, f"{tool}: no envelope rise (early {early:.3g}, middle {middle:.3g})"
        if tool != "libcosim":
            assert ag[0] == 0.0, f"{tool}: the envelope is 0 at t = 0 but ag(0) = {ag[0]!r}"


def test_synthetic_seed_reproducible_and_distinct(ground_motion_fmu):
    """Same seed, same record (bit for bit); another seed, another record with the same PGA."""
    case = CASES["synthetic-seed7"]
    h, stop = case["step"], 10.0
    first = helpers.fmpy_run(ground_motion_fmu, None, stop, h, ["ag"], params={"seed": SEED})
    again = helpers.fmpy_run(ground_motion_fmu, None, stop, h, ["ag"], params={"seed": SEED})
    other = helpers.fmpy_run(ground_motion_fmu, None, stop, h, ["ag", "pga"], params={"seed": SEED + 1})
    np.testing.assert_array_equal(first["ag"], again["ag"])
    assert helpers.rel_peak_diff(first["ag"], other["ag"]) > 0.1, "seed 8 gives (almost) the record of seed 7"
    assert abs(float(other["pga"][-1]) - TARGET_PGA) <= 1e-12 * TARGET_PGA


def test_relative_record_path(ground_motion_fmu, cosim, tmp_path, monkeypatch, record_metric):
    """`record` relative to the importer's working directory (docs): the brief's
    ../shared/data/... from the repository root gives the same run as the absolute path."""
    if not RECORD.is_file():
        pytest.fail(f"the ground-motion record {RECORD} is missing", pytrace=False)
    h, stop = 0.01, 5.0
    absolute = {"record": str(RECORD), "scale": SCALE}
    relative = {"record": RECORD_RELATIVE, "scale": SCALE}
    monkeypatch.chdir(helpers.REPO_ROOT)  # fmpy loads the FMU in-process; cosim inherits the cwd
    ref = helpers.fmpy_run(ground_motion_fmu, None, stop, h, ["ag"], params=absolute)
    rel_fmpy = helpers.fmpy_run(ground_motion_fmu, None, stop, h, ["ag"], params=relative)
    rel_cosim = helpers.cosim_run(ground_motion_fmu, None, tmp_path, stop, h, ["ag"], params=relative)
    rel_libcosim = helpers.libcosim_run(ground_motion_fmu, None, stop, h, ["ag"], params=relative, string_params={"record"})
    np.testing.assert_array_equal(rel_fmpy["ag"], ref["ag"])
    np.testing.assert_array_equal(rel_cosim["ag"], ref["ag"])
    d = helpers.rel_peak_diff(ref["ag"][1:], rel_libcosim["ag"])
    record_metric("relative record path: libcosim vs fmpy (absolute)", d)
    assert d <= TOL
    assert float(np.max(np.abs(ref["ag"]))) > 1.0, "the relative path did not load the record"


def test_missing_record_is_an_error(ground_motion_fmu, cosim, tmp_path):
    """A record that does not exist must not silently become the synthetic motion or zeros."""
    p = helpers.run_cosim(
        ["run", ground_motion_fmu, "--stop-time", "0.1", "--step", "0.01",
         "--param", f"record={tmp_path / 'no-such-record.txt'}", "--output", tmp_path / "out.csv"],
        check=False,
    )
    assert p.returncode != 0, f"cosim run accepted a missing record:\n{p.stdout}\n{p.stderr}"
    with pytest.raises(Exception):
        helpers.fmpy_run(ground_motion_fmu, None, 0.1, 0.01, ["ag"], params={"record": str(tmp_path / "no-such-record.txt")})


CHECKERS = {
    "fmpy-validate": helpers.fmpy_validate_problems,
    "fmutool-check": helpers.fmutool_check_problems,
    "cosim-validate": helpers.cosim_validate_problems,
}


@pytest.mark.parametrize("checker", list(CHECKERS))
def test_checkers_find_no_problem(checker, ground_motion_fmu, cosim):
    problems = CHECKERS[checker](ground_motion_fmu)
    assert problems == [], f"{checker} on {ground_motion_fmu}:\n" + "\n".join(problems)


def test_prelude_then_the_record(ground_motion_fmu, cosim, tmp_path, record_metric):
    """`prelude` = 3 s of white noise (RMS 0.2 m/s2 at 5 ms), then the seeded synthetic record:
    in every tool the rows from t = 3 s on equal the record without prelude 3 s earlier (to
    1e-12 of its peak), the prelude's sample RMS is 0.2 within 10 % (600 samples: ±6 % at 2 sd),
    record_end moves by 3 s, and the pga (of the record alone) stays."""
    h, stop, prelude = 0.005, 8.0, 3.0
    plain = {"seed": SEED}
    params = {"seed": SEED, "prelude": prelude, "prelude_rms": 0.2, "prelude_seed": 4}
    ref = helpers.fmpy_run(ground_motion_fmu, None, stop, h, OUTPUTS, params=plain)
    runs = {
        "cosim": helpers.cosim_run(ground_motion_fmu, None, tmp_path, stop + prelude, h, OUTPUTS, params=params),
        "fmpy": helpers.fmpy_run(ground_motion_fmu, None, stop + prelude, h, OUTPUTS, params=params),
        "libcosim": helpers.libcosim_run(
            ground_motion_fmu, None, stop + prelude, h, OUTPUTS, params=params, integer_params={"seed", "prelude_seed"}
        ),
    }
    peak = float(np.max(np.abs(ref["ag"])))
    for tool, res in runs.items():
        t, ag = res["time"], res["ag"]
        after = t >= prelude - 1e-9
        want = np.interp(t[after] - prelude, ref["time"], ref["ag"])
        d = float(np.max(np.abs(ag[after] - want))) / peak
        record_metric(f"prelude: {tool} record part vs the plain record", d)
        assert d <= 1e-12, f"{tool}: after the prelude ag is not the record shifted by {prelude} s ({d:.3e} of the peak)"
        noise = ag[t < prelude - 1e-9]
        rms = float(np.sqrt(np.mean(noise**2)))
        record_metric(f"prelude: {tool} noise RMS / 0.2", rms / 0.2)
        assert len(noise) >= 590 and abs(rms / 0.2 - 1.0) < 0.10, f"{tool}: prelude RMS {rms:.4f} m/s2, expected 0.2"
        assert abs(float(res["record_end"][-1]) - (20.0 + prelude)) < 1e-9, f"{tool}: record_end = {res['record_end'][-1]!r}"
        assert abs(float(res["pga"][-1]) - TARGET_PGA) <= 1e-12 * TARGET_PGA, f"{tool}: pga = {res['pga'][-1]!r}"
    np.testing.assert_array_equal(runs["cosim"]["ag"], runs["fmpy"]["ag"])
