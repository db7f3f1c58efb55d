"""The passive-on system (synthetic seeded ground motion, the 20-storey building, MR dampers at
10 V in storeys 1-4, examples/ssp/passive_on) exported by `cosim export` as a self-contained
.ssp, run in our master (`--algorithm jacobi`: the SSD names Gauss-Seidel), in fmpy's simulate_ssp (parameter_set=) and in libcosimpy
(from_ssp_file with a step size): floor accelerations and drifts agree within 1e-6 of the peak
when the first-step semantics match (libcosim: initial outputs propagated = our default; fmpy:
connected inputs 0 in the first step = `--initial zero`). See ssp_tools.py.

Also: a system with an FMU built by pythonfmu runs in our master.
"""

from __future__ import annotations

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import helpers
import ssp_tools

STOP, H = 10.0, 0.005
N = round(STOP / H)
TOL = 1e-6


@pytest.fixture(scope="module")
def passive_ssp(tmp_path_factory, dist_dir, cosim) -> Path:
    for f in ("ground_motion", "building", "mr_damper"):
        assert (dist_dir / f"{f}.fmu").is_file(), f"dist/{f}.fmu is missing"
    out = tmp_path_factory.mktemp("ssp") / "passive_on.ssp"
    ssp = ssp_tools.export(helpers.REPO_ROOT / "examples" / "ssp" / "passive_on", out)
    # the export keeps the example's Gauss-Seidel annotation; fmpy and libcosim read it as is
    with zipfile.ZipFile(ssp) as z:
        assert b'<cosim:Exchange algorithm="gauss-seidel"/>' in z.read("SystemStructure.ssd")
    return ssp


def test_libcosim_equals_ours(passive_ssp, work_dir, record_metric):
    cols = ssp_tools.floor_columns()
    ours, _, _ = ssp_tools.cosim_ssp(passive_ssp, work_dir / "ours.csv", cols, "propagate",
                                  ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    assert len(ours) == N + 1
    theirs, _ = ssp_tools.libcosim_ssp(passive_ssp, STOP, H, "bldg", [c.split(".", 1)[1] for c in cols])
    worst = max(helpers.rel_peak_diff(ours[c][1:], theirs[:, j]) for j, c in enumerate(cols))
    record_metric("libcosim vs cosim, max |diff|/peak (a, d)", worst)
    assert worst <= TOL, f"libcosim differs by {worst:.3e} of the peak"


def test_fmpy_equals_ours(passive_ssp, work_dir, record_metric):
    cols = ssp_tools.floor_columns()
    ours, _, _ = ssp_tools.cosim_ssp(passive_ssp, work_dir / "ours.csv", cols, "zero",
                                  ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    theirs, _ = ssp_tools.fmpy_ssp(passive_ssp, STOP, H)
    n = min(len(theirs), N)
    np.testing.assert_allclose(theirs["time"][:n], ours["time"][:n], rtol=0, atol=1e-9)
    worst = max(helpers.rel_peak_diff(ours[c][1:n + 1], theirs[c][:n]) for c in cols)
    record_metric("fmpy vs cosim --initial zero, max |diff|/peak", worst)
    assert worst <= TOL, f"fmpy differs by {worst:.3e} of the peak"
    # and the first-step choice is what separates the two tools
    prop, _, _ = ssp_tools.cosim_ssp(passive_ssp, work_dir / "prop.csv", ["bldg.f[1]", "damper_01.force"], "propagate",
                                     ["--stop-time", "0.01", "--algorithm", "jacobi"])
    assert prop["bldg.f[1]"][1] == prop["damper_01.force"][0] != 0.0


def test_pythonfmu_component_in_a_system(tmp_path, dist_dir, cosim, libpython):
    """ground_motion -> a pythonfmu first-order lag (T y' + y = K u, exact for a held input):
    y_{k+1} = K u_k + (y_k - K u_k) e^{-h/T} with u_k = ag after step k-1 (u_0 = ag(t0))."""
    pythonfmu = Path(sys.executable).parent / "pythonfmu"
    src = Path(__file__).resolve().parent / "pyfmu" / "first_order_lag.py"
    p = subprocess.run([str(pythonfmu), "build", "-f", str(src), "--no-external-tool", "-d", str(tmp_path)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    lag = tmp_path / "FirstOrderLag.fmu"
    K, T, h, stop = 2.0, 0.25, 0.01, 2.0
    sys_dir = tmp_path / "lagsys"
    sys_dir.mkdir()
    (sys_dir / "SystemStructure.ssd").write_text(f'''<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="lag" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
 <ssd:System name="lag"><ssd:Elements>
  <ssd:Component name="gm" source="{dist_dir / 'ground_motion.fmu'}"><ssd:Connectors>
   <ssd:Connector name="ag" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>
  <ssd:Component name="lag" source="{lag}"><ssd:Connectors>
   <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
   <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
   <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
    <ssv:Parameter name="K"><ssv:Real value="{K}"/></ssv:Parameter><ssv:Parameter name="T"><ssv:Real value="{T}"/></ssv:Parameter>
   </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings></ssd:Component>
 </ssd:Elements><ssd:Connections>
  <ssd:Connection startElement="gm" startConnector="ag" endElement="lag" endConnector="u"/></ssd:Connections></ssd:System>
 <ssd:DefaultExperiment startTime="0" stopTime="{stop}"/>
</ssd:SystemStructureDescription>''')
    rows, _, _ = ssp_tools.cosim_ssp(sys_dir, tmp_path / "lag.csv", ["gm.ag", "lag.u", "lag.y"], "propagate",
                                     ["--step", repr(h), "--algorithm", "jacobi"], env=helpers.pythonfmu_env(libpython))
    n = round(stop / h)
    assert len(rows) == n + 1
    ag, u, y = rows["gm.ag"], rows["lag.u"], rows["lag.y"]
    assert np.max(np.abs(ag)) > 0.1
    np.testing.assert_array_equal(u[1:], ag[:-1])
    a = math.exp(-h / T)
    ref = np.zeros(n + 1)
    for k in range(n):
        ref[k + 1] = K * ag[k] + (ref[k] - K * ag[k]) * a
    assert helpers.rel_peak_diff(ref, y) < 1e-9
