"""dist/modal_identifier.fmu in fmpy and in our master (`cosim run`), on a synthetic structure
whose modes are known, plus the independent checkers on the packed FMU.

The structure: two modal oscillators (0.26 Hz, zeta 0.02; 0.75 Hz, zeta 0.03) under white
ground acceleration (0.3 m/s2 RMS per 5 ms sample, seeded), discretised exactly for a
zero-order-hold ag (state transition by eigen-decomposition), seen as absolute accelerations
by two sensors (floors 10 and 20, shapes sin(pi i/41) and sin(3 pi i/41)), 120 s. The input
table is given at the communication points (h = sample_period = 5 ms), so fmpy's
interpolation sets exactly the tabulated values.

Checks: fmpy and cosim agree to the last bit on every output (and fmpy and libcosimpy, on
the Real outputs of a 30 s run with the default sensors, floors 2, 4, ..., 20); the identified frequencies and
damping are those of the structure (f within 3 %, zeta within 0.02), the third mode is not
identified (two sensors, order 2: four poles, two modes); `updates` counts one update per 20
samples; and `input_timing` = 1 with the inputs one step later gives the outputs of
`input_timing` = 0 (the series starts at rest, so the first sample, which input_timing 1 takes
from initialisation, is the same); a rollback by fmpy's FMU-state bindings is bit-identical,
and a serialised state restored into a fresh instance continues bit for bit.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import helpers

H = 0.005
STOP = 120.0
MODES = [(0.26, 0.02), (0.75, 0.03)]
SENSORS = [10, 20]
OUTPUTS = [f"{n}[{k}]" for n in ("f_est", "zeta_est", "identified") for k in (1, 2, 3)] + ["updates", "rms_a"]


@pytest.fixture(scope="session")
def modal_identifier_fmu(dist_dir) -> Path:
    fmu = dist_dir / "modal_identifier.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing; build it with cargo build --release --workspace && target/release/cosim pack --out dist", pytrace=False)
    return fmu


def two_mode_series(n: int, seed: int = 17, sensors=SENSORS) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """ag and the absolute accelerations at the sensor floors, samples 0..n-1 (the first two
    at rest)."""
    rng = np.random.default_rng(seed)
    ag = 0.3 * rng.standard_normal(n)
    ag[:2] = 0.0
    acc = np.zeros((2, n))
    for m, (f, z) in enumerate(MODES):
        w = 2 * math.pi * f
        a = np.array([[0.0, 1.0], [-w * w, -2 * z * w]])
        b = np.array([0.0, -1.0])
        lam, v = np.linalg.eig(a)
        phi = (v @ np.diag(np.exp(lam * H)) @ np.linalg.inv(v)).real
        gam = np.linalg.solve(a, (phi - np.eye(2)) @ b)
        x = np.zeros(2)
        for k in range(n):
            # absolute acceleration = relative + ground = -2 zeta w v - w^2 x
            acc[m, k] = -2 * z * w * x[1] - w * w * x[0]
            x = phi @ x + gam * ag[k]
    floors = {}
    for i in sensors:
        s = math.pi * i / 41
        floors[f"a_meas[{i}]"] = math.sin(s) * acc[0] + math.sin(3 * s) * acc[1]
    return ag, floors


def params(timing: int) -> dict:
    p = {f"sensor[{i}]": i in SENSORS for i in range(1, 21)}
    p.update({"noise_rms": 0.002, "seed": 3, "input_timing": timing})
    return p


def cli(p: dict) -> dict:
    """The parameters as `cosim run --param` spells them (Booleans true/false)."""
    return {k: (str(v).lower() if isinstance(v, bool) else v) for k, v in p.items()}


@pytest.fixture(scope="module")
def runs(cosim, modal_identifier_fmu, tmp_path_factory):
    n = round(STOP / H) + 1
    ag, floors = two_mode_series(n + 1)
    time = np.arange(n) * H
    table = helpers.make_table({"ag": ag[:n], **{k: v[:n] for k, v in floors.items()}}, time)
    later = helpers.make_table({"ag": ag[1:], **{k: v[1:] for k, v in floors.items()}}, time)
    work = tmp_path_factory.mktemp("modal-identifier")
    fmu = modal_identifier_fmu
    return {
        "fmpy": helpers.fmpy_run(fmu, table, STOP, H, OUTPUTS, params=params(0)),
        "cosim": helpers.cosim_run(fmu, table, work, STOP, H, OUTPUTS, params=cli(params(0))),
        "fmpy-timing1": helpers.fmpy_run(fmu, later, STOP, H, OUTPUTS, params=params(1)),
    }


@pytest.fixture(scope="module")
def default_sensor_runs(modal_identifier_fmu):
    """The FMU with its default sensors (floors 2, 4, ..., 20) and Real outputs only, 30 s, in
    fmpy and libcosimpy (which sets Real, Integer and String parameters only)."""
    stop = 30.0
    n = round(stop / H) + 1
    ag, floors = two_mode_series(n, seed=23, sensors=range(2, 21, 2))
    table = helpers.make_table({"ag": ag, **floors}, np.arange(n) * H)
    outs = [o for o in OUTPUTS if not o.startswith(("identified", "updates"))]
    p = {"noise_rms": 0.002}
    return outs, {
        "fmpy": helpers.fmpy_run(modal_identifier_fmu, table, stop, H, outs, params=p),
        "libcosim": helpers.libcosim_run(modal_identifier_fmu, table, stop, H, outs, params=p),
    }


def test_fmpy_and_libcosim_agree_bit_for_bit(default_sensor_runs):
    outs, r = default_sensor_runs
    a, b = r["fmpy"], r["libcosim"]
    # libcosim's rows start at t_1, fmpy's at t_0
    assert len(a) == len(b) + 1
    for out in outs:
        ya, yb = np.asarray(a[out][1:], dtype=np.float64), np.asarray(b[out], dtype=np.float64)
        k = np.flatnonzero(ya != yb)
        assert k.size == 0, f"{out}: fmpy and libcosim differ first at row {k[0]}: {ya[k[0]]!r} vs {yb[k[0]]!r}"
    assert float(np.max(a["f_est[1]"])) > 0.0, "nothing identified: the comparison is empty"


def test_the_checkers_find_no_problem(cosim, modal_identifier_fmu):
    problems = (
        helpers.fmpy_validate_problems(modal_identifier_fmu)
        + helpers.fmutool_check_problems(modal_identifier_fmu)
        + helpers.cosim_validate_problems(modal_identifier_fmu)
    )
    assert problems == [], "\n".join(problems)


def test_fmpy_and_cosim_agree_bit_for_bit(runs):
    a, b = runs["fmpy"], runs["cosim"]
    assert len(a) == len(b) == round(STOP / H) + 1
    for out in OUTPUTS:
        ya, yb = np.asarray(a[out], dtype=np.float64), np.asarray(b[out], dtype=np.float64)
        k = np.flatnonzero(ya != yb)
        assert k.size == 0, f"{out}: fmpy and cosim differ first at row {k[0]}: {ya[k[0]]!r} vs {yb[k[0]]!r}"


def test_input_timing_one_with_the_inputs_one_step_later_gives_the_same_outputs(runs):
    a, b = runs["fmpy"], runs["fmpy-timing1"]
    for out in OUTPUTS:
        ya, yb = np.asarray(a[out], dtype=np.float64), np.asarray(b[out], dtype=np.float64)
        k = np.flatnonzero(ya != yb)
        assert k.size == 0, f"{out}: input_timing 0 and 1 differ first at row {k[0]}: {ya[k[0]]!r} vs {yb[k[0]]!r}"


def test_the_structures_modes_are_identified(runs):
    r = runs["fmpy"]
    for k, (f, z) in enumerate(MODES, start=1):
        assert bool(r[f"identified[{k}]"][-1]), f"mode {k} not identified at the end"
        fe, ze = float(r[f"f_est[{k}]"][-1]), float(r[f"zeta_est[{k}]"][-1])
        assert abs(fe - f) < 0.03 * f, f"f_est[{k}] = {fe}, the structure's {f} Hz"
        assert abs(ze - z) < 0.02, f"zeta_est[{k}] = {ze}, the structure's {z}"
        # held between updates, and 0 while not identified
        fk = np.asarray(r[f"f_est[{k}]"])
        ident = np.asarray(r[f"identified[{k}]"]).astype(bool)
        assert np.all(fk[~ident] == 0.0) and np.all(fk[ident] > 0.0)
    assert not bool(r["identified[3]"][-1]) and float(r["f_est[3]"][-1]) == 0.0
    # one update per decimation (20) samples; rms_a moves with the response
    assert int(r["updates"][-1]) == round(STOP / H) // 20
    assert float(np.max(r["rms_a"])) > 0.0


def test_rollback_and_serialisation_through_fmpy_are_bit_identical(modal_identifier_fmu, tmp_path):
    """fmpy's own bindings of fmi2GetFMUstate/fmi2SetFMUstate: a state taken after 1000 steps,
    then 1000 steps recorded, the state set and the same steps again give the same bits; the
    state serialised, deserialised into a second instance, continues with the same bits too,
    and a corrupted byte string is refused with fmi2Error."""
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(modal_identifier_fmu))
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ag, floors = two_mode_series(2001, seed=29, sensors=range(2, 21, 2))
    unzipped = extract(str(modal_identifier_fmu), unzipdir=str(tmp_path / "fmu"))

    def new_slave(name):
        s = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        return s

    slave = new_slave("rollback")
    in_vrs = [vr["ag"]] + [vr[n] for n in floors]
    reals = [vr[f"f_est[{k}]"] for k in (1, 2, 3)] + [vr[f"zeta_est[{k}]"] for k in (1, 2, 3)] + [vr["rms_a"]]

    def steps(k0, n, slave=slave):
        rows = []
        for k in range(k0, k0 + n):
            slave.setReal(in_vrs, [float(ag[k])] + [float(v[k]) for v in floors.values()])
            slave.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            rows.append(slave.getReal(reals) + [float(slave.getInteger([vr["updates"]])[0])])
        return np.array(rows, dtype=np.float64)

    steps(0, 1000)
    state = slave.getFMUstate()
    first = steps(1000, 1000)
    assert np.ptp(first, axis=0).max() > 0, "the run after the state does not move"
    slave.setFMUstate(state)
    again = steps(1000, 1000)
    diff = np.flatnonzero(first.view(np.uint64) != again.view(np.uint64))
    assert diff.size == 0, f"rollback: {diff.size} values differ"
    blob = slave.serializeFMUstate(state)
    assert len(blob) > 0
    other = new_slave("restored")
    restored = other.deSerializeFMUstate(blob)
    other.setFMUstate(restored)
    third = steps(1000, 1000, slave=other)
    diff = np.flatnonzero(first.view(np.uint64) != third.view(np.uint64))
    assert diff.size == 0, f"serialised state: {diff.size} values differ"
    with pytest.raises(FMICallException) as refused:
        other.deSerializeFMUstate(bytes(blob[: len(blob) // 2]))
    assert refused.value.status == 3, refused.value
    for s, st in ((slave, state), (other, restored)):
        s.freeFMUstate(st)
        s.terminate()
        s.freeInstance()
