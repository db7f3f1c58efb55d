"""FMU states through fmpy, an independent importer: rollback is bit-identical.

For dist/building.fmu and dist/mr_damper.fmu, driven through fmpy's FMU2Slave (its own ctypes
bindings of fmi2GetFMUstate & co.): the model description declares both state capabilities;
a state taken after 50 steps of a strong input, then 100 steps recorded, the state set and the
same 100 steps again give the same bits for every Real variable and the same last successful
time; the state serialised by fmpy, deserialised in a *second, fresh* instance and set there
gives the same bits again. Corrupted or truncated bytes are refused: fmpy raises on the
fmi2Error the FMU returns (and the FMU logs why).

Inputs: building, ground acceleration ag = 3 sin(2π·1.3 t) m/s² plus a roof force of 200 kN ·
sin(2π·0.7 t) (hinges yield, so the hysteretic path is in the state); damper, a stroke
x = 0.01 sin(2π·2 t) m with its velocity and a voltage stepping between 0 and 10 V every 0.1 s.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

H = 0.01
K0, N = 50, 100


def building_inputs(t: float) -> dict[str, float]:
    return {"ag": 3.0 * math.sin(2 * math.pi * 1.3 * t), "f[20]": 2e5 * math.sin(2 * math.pi * 0.7 * t)}


def damper_inputs(t: float) -> dict[str, float]:
    w = 2 * math.pi * 2.0
    return {
        "x": 0.01 * math.sin(w * t),
        "v": 0.01 * w * math.cos(w * t),
        "voltage": 10.0 if int(t / 0.1) % 2 else 0.0,
    }


CASES = {"building": building_inputs, "mr_damper": damper_inputs}


class Run:
    """One fmpy instance of an FMU with name → value-reference maps."""

    def __init__(self, fmu: Path, unzipdir: str, name: str):
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.reals = [v.valueReference for v in self.md.modelVariables if v.type == "Real"]
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.slave.instantiate()

    def initialize(self):
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def steps(self, inputs, k0: int, n: int) -> tuple[np.ndarray, float]:
        rows = []
        for k in range(k0, k0 + n):
            t = k * H
            u = inputs(t)
            self.slave.setReal([self.vr[name] for name in u], list(u.values()))
            self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            rows.append(self.slave.getReal(self.reals))
        last = self.slave.getRealStatus(2)  # fmi2LastSuccessfulTime
        return np.array(rows, dtype=np.float64), last

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


def same_bits(a: tuple[np.ndarray, float], b: tuple[np.ndarray, float], what: str):
    assert a[0].shape == b[0].shape, what
    diff = np.flatnonzero(a[0].view(np.uint64) != b[0].view(np.uint64))
    assert diff.size == 0, f"{what}: {diff.size} values differ, first at flat index {diff[:1]}"
    assert a[1] == b[1], f"{what}: last successful time {a[1]} vs {b[1]}"


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, dist_dir, tmp_path_factory):
    fmu = dist_dir / f"{request.param}.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} is missing; build it and run target/release/cosim pack --out dist", pytrace=False)
    unzipdir = extract(str(fmu), unzipdir=str(tmp_path_factory.mktemp(request.param)))
    return request.param, fmu, unzipdir


def test_the_capabilities_are_declared(case):
    _, fmu, _ = case
    cs = read_model_description(str(fmu)).coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate


def test_rollback_and_a_serialised_state_in_a_fresh_instance_are_bit_identical(case):
    name, fmu, unzipdir = case
    inputs = CASES[name]
    a = Run(fmu, unzipdir, "a")
    a.initialize()
    a.steps(inputs, 0, K0)
    state = a.slave.getFMUstate()
    first = a.steps(inputs, K0, N)
    assert np.ptp(first[0], axis=0).max() > 0, "the run after the state does not move"
    a.slave.setFMUstate(state)
    same_bits(first, a.steps(inputs, K0, N), f"{name}: rollback")
    a.slave.setFMUstate(state)
    same_bits(first, a.steps(inputs, K0, N), f"{name}: second rollback to the same state")

    data = a.slave.serializeFMUstate(state)
    assert data[:8] == b"FMI2FMUS"
    b = Run(fmu, unzipdir, "b")  # fresh: instantiated, never initialised
    restored = b.slave.deSerializeFMUstate(data)
    b.slave.setFMUstate(restored)
    same_bits(first, b.steps(inputs, K0, N), f"{name}: serialised state in a fresh instance")

    for what, bad in [
        ("truncated", data[:-1]),
        ("corrupted", data[: len(data) // 2] + bytes([data[len(data) // 2] ^ 0x20]) + data[len(data) // 2 + 1 :]),
        ("empty", b""),
    ]:
        with pytest.raises(FMICallException) as refused:
            b.slave.deSerializeFMUstate(bad)
        assert refused.value.status == 3, f"{name}: {what} bytes: {refused.value}"
    # the instance is unharmed by the refusals
    b.slave.setFMUstate(restored)
    same_bits(first, b.steps(inputs, K0, N), f"{name}: after refused bytes")
    b.slave.freeFMUstate(restored)
    a.slave.freeFMUstate(state)
    b.close()
    a.close()
