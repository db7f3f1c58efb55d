"""Loading an FMU again and again in one process does not grow the process's memory.

Each cycle is what a host that reloads an FMU per run does, here with fmpy: a new `FMU2Slave`
(which loads the shared library), instantiate, initialise, five steps, terminate and
`freeInstance` (which also unloads the library). A model that keeps memory in statics (a cache
shared by its instances) must free it when the library is unloaded, or each load leaks one
copy of it: the controller's default-gains cache did, about 31 kB per load.

Every packed FMU runs in a fresh interpreter (so that one FMU's allocations cannot hide
another's), WARM_UP cycles first (allocator and interpreter caches settle), then CYCLES cycles
between two readings of the resident set (/proc/self/statm) and of the heap in use (glibc's
mallinfo2: allocated and not freed). Two limits over CYCLES loads:
- the heap in use, MAX_HEAP_GROWTH_MB (2.5 kB per load): a leak of any kind shows here, free
  of allocator effects (measured: 0.007-0.15 MB per 200 loads for the seven FMUs; the
  controller's old cache leak would be 6 MB);
- the resident set, MAX_GROWTH_MB (7.5 kB per load): what a user sees. It also moves with
  freed memory that the allocator keeps: the controller's LQG design frees a few MB at each
  load, and before the export layer returned free heap memory to the system at unload
  (fmi2_export::heap) the resident set wandered by -0.4 ... +2.9 MB per 200 loads with
  0.03 MB in use; now 0.16-0.33 MB, alike for all seven FMUs.
The child also checks that the binary really left the process (/proc/self/maps) after the
warm-up cycles and after the last one, so that the test measures load/unload cycles and not a
library that stayed loaded (not inside the measured cycles, which reading the maps would
disturb).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

FMUS = ["mr_damper", "building", "shear_building", "ground_motion", "controller", "identifier", "modal_identifier"]
WARM_UP, CYCLES = 20, 200
MAX_GROWTH_MB = 1.5
MAX_HEAP_GROWTH_MB = 0.5
STEP, N_STEPS = 0.01, 5


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _heap_in_use_bytes() -> int:
    """glibc's bytes in use (mallinfo2: uordblks + hblkhd), i.e. allocated and not freed."""
    import ctypes

    class MallInfo2(ctypes.Structure):
        _fields_ = [
            (n, ctypes.c_size_t)
            for n in "arena ordblks smblks hblks hblkhd usmblks fsmblks uordblks fordblks keepcost".split()
        ]

    libc = ctypes.CDLL("libc.so.6")
    libc.mallinfo2.restype = MallInfo2
    m = libc.mallinfo2()
    return m.uordblks + m.hblkhd


def _measure(fmu: str) -> dict:
    """Run in a child interpreter: WARM_UP + CYCLES load/unload cycles of `fmu`."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu)
    unzip_dir = extract(fmu)
    binary = os.path.realpath(os.path.join(unzip_dir, "binaries", "linux64", md.coSimulation.modelIdentifier + ".so"))

    def unloaded() -> None:
        with open("/proc/self/maps") as f:
            if binary in f.read():
                raise SystemExit(f"{binary} is still mapped after freeInstance: the library was not unloaded")

    def cycle(k: int) -> None:
        slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzip_dir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=f"reload{k}",
        )
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        for i in range(N_STEPS):
            slave.doStep(currentCommunicationPoint=i * STEP, communicationStepSize=STEP)
        slave.terminate()
        slave.freeInstance()

    for k in range(WARM_UP):
        cycle(k)
        unloaded()
    before, heap_before = _rss_bytes(), _heap_in_use_bytes()
    for k in range(CYCLES):
        cycle(WARM_UP + k)
    after, heap_after = _rss_bytes(), _heap_in_use_bytes()
    unloaded()
    return {
        "before_mb": before / 1e6,
        "after_mb": after / 1e6,
        "growth_mb": (after - before) / 1e6,
        "heap_growth_mb": (heap_after - heap_before) / 1e6,
    }


@pytest.mark.parametrize("name", FMUS)
def test_reloading_keeps_the_resident_set_flat(name, dist_dir, record_metric):
    fmu = dist_dir / f"{name}.fmu"
    assert fmu.is_file(), f"{fmu} is missing; pack the FMUs first (target/release/cosim pack --out dist)"
    p = subprocess.run(
        [sys.executable, str(Path(__file__).resolve()), str(fmu)], capture_output=True, text=True, timeout=300
    )
    assert p.returncode == 0, f"the reload cycles of {fmu.name} failed:\n{p.stdout}\n{p.stderr}"
    r = json.loads(p.stdout.strip().splitlines()[-1])
    record_metric(f"RSS growth over {CYCLES} loads [MB]", r["growth_mb"], "{:.3f}")
    record_metric(f"heap in use, growth over {CYCLES} loads [MB]", r["heap_growth_mb"], "{:.3f}")
    assert r["heap_growth_mb"] < MAX_HEAP_GROWTH_MB, (
        f"{fmu.name}: the heap in use grew by {r['heap_growth_mb']:.3f} MB over {CYCLES} load/unload cycles "
        f"(limit {MAX_HEAP_GROWTH_MB} MB): about {r['heap_growth_mb'] * 1e3 / CYCLES:.1f} kB leak per load"
    )
    assert r["growth_mb"] < MAX_GROWTH_MB, (
        f"{fmu.name}: the resident set grew by {r['growth_mb']:.2f} MB over {CYCLES} load/unload cycles "
        f"({r['before_mb']:.1f} -> {r['after_mb']:.1f} MB; limit {MAX_GROWTH_MB} MB): "
        f"about {r['growth_mb'] * 1e3 / CYCLES:.1f} kB stay behind per load"
    )


if __name__ == "__main__":
    print(json.dumps(_measure(sys.argv[1])))
