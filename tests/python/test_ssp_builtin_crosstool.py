"""Every built-in system (`cosim export --help` lists them) exported by `cosim export NAME --out
NAME.ssp` runs in fmpy (`simulate_ssp` with the SSP's own bindings as `parameter_set`, the call
docs/ssp.md documents) and in libcosimpy (`from_ssp_file`), and both equal `cosim run` of the same
.ssp under the matching first-step semantics (fmpy = `--initial zero`, libcosim = `--initial
propagate`), Jacobi, h = 5 ms, the first 2 s of the seeded synthetic motion. Compared: every
declared output connector (fmpy records connectors), and in libcosim the floor responses and every
damper force and controller output. A lost parameter (e.g. the dampers' voltage, the controller's
law, n_devices) would change the forces and fail the comparison; `test_parameters_reach_fmpy`
checks that directly."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

import helpers
import ssp_tools

STOP, H = 2.0, 0.005
N = round(STOP / H)
BUILTIN = ["uncontrolled", "passive-off", "passive-on", "ctrl-passive-off", "ctrl-passive-on", "coc", "mcoc",
           "maxmin", "tskinv", "lyapunov", "bang-bang", "med", "mhf", "signum", "active"]
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
FMPY_TOL = 1e-9      # the same arithmetic: bit-identical in practice
LIBCOSIM_TOL = 1e-6  # libcosim's step from integer nanoseconds


def test_the_list_is_the_help_text(cosim):
    """The systems tested here are the ones `cosim export --help` names."""
    out = helpers.run_cosim(["export", "--help"]).stdout
    for name in BUILTIN:
        assert name in out, f"{name} is not in `cosim export --help`"


def outputs(ssp: Path) -> list[str]:
    """instance.connector of every declared output, in SSD order."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    names = [c.get("name") for c in root.iter(f"{SSD}Component")]
    assert all(not b.startswith(a) for a in names for b in names if a != b), f"prefix instance names: {names}"
    return [f"{c.get('name')}.{k.get('name')}" for c in root.iter(f"{SSD}Component")
            for k in c.iter(f"{SSD}Connector") if k.get("kind") == "output"]


@pytest.fixture(scope="module", params=BUILTIN)
def exported(request, tmp_path_factory, dist_dir, cosim) -> tuple[str, Path]:
    out = tmp_path_factory.mktemp(request.param) / f"{request.param}.ssp"
    ssp = ssp_tools.export(request.param, out)
    # the SSD names the iterated Gauss-Seidel exchange (what `cosim run` uses without
    # --algorithm) and the dampers' step-average input hold; fmpy and libcosim below read it
    # with these annotations
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    exchange = [e.get("algorithm") for e in root.iter("{https://github.com/cosim/annotations}Exchange")]
    assert exchange == ["iterated-gauss-seidel"], exchange
    return request.param, ssp


def test_fmpy_equals_cosim_initial_zero(exported, work_dir, record_metric):
    name, ssp = exported
    cols = outputs(ssp)
    ours, _, _ = ssp_tools.cosim_ssp(ssp, work_dir / "ours.csv", cols, "zero",
                                     ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    assert len(ours) == N + 1
    theirs, _ = ssp_tools.fmpy_ssp(ssp, STOP, H)
    assert len(theirs) >= N
    np.testing.assert_allclose(theirs["time"][:N], ours["time"][:N], rtol=0, atol=1e-9)
    worst = max(helpers.rel_peak_diff(ours[c][1:], theirs[c][:N]) for c in cols)
    record_metric(f"{name}: fmpy vs cosim --initial zero, max |diff|/peak over {len(cols)} outputs", worst)
    assert worst <= FMPY_TOL, f"{name}: fmpy differs by {worst:.3e} of the peak"


def test_libcosim_equals_cosim_initial_propagate(exported, work_dir, record_metric):
    name, ssp = exported
    cols = [c for c in outputs(ssp) if not c.startswith("gm.")]
    ours, _, _ = ssp_tools.cosim_ssp(ssp, work_dir / "ours.csv", cols, "propagate",
                                     ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    theirs = ssp_tools.libcosim_ssp_all(ssp, STOP, H, cols)
    worst = max(helpers.rel_peak_diff(ours[c][1:], theirs[c]) for c in cols)
    record_metric(f"{name}: libcosim vs cosim, max |diff|/peak over {len(cols)} outputs", worst)
    assert worst <= LIBCOSIM_TOL, f"{name}: libcosim differs by {worst:.3e} of the peak"


def test_parameters_reach_fmpy(tmp_path, dist_dir, cosim):
    """passive-on against passive-off in fmpy: the bound voltage (10 V vs 0 V) changes the damper
    forces, so fmpy does apply the exported parameters (without them both would be the 0 V run)."""
    peaks = {}
    for name in ("passive-off", "passive-on"):
        ssp = ssp_tools.export(name, tmp_path / f"{name}.ssp")
        res, _ = ssp_tools.fmpy_ssp(ssp, 1.0, H)
        peaks[name] = float(np.max(np.abs(res["damper_01.force"])))
    assert peaks["passive-on"] > 2.0 * peaks["passive-off"], peaks


def test_a_placed_system_runs_alike_in_fmpy_and_libcosim(tmp_path, work_dir, dist_dir, cosim, record_metric):
    """`cosim export mcoc --layout … --sensors …` (7 devices of a placement front, the controller
    reading the accelerometers of floors 4, 8, 12, 16, 20): fmpy and libcosim equal `cosim run`
    of the same file, as for the default systems above; and the sensor choice reaches them (the
    controller's voltages differ from those of the default export's ten accelerometers)."""
    layout = "0,0,1,2,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,0"
    placed = tmp_path / "mcoc-placed.ssp"
    helpers.run_cosim(["export", "mcoc", "--layout", layout, "--sensors", "4,8,12,16,20",
                       "--fmus", str(dist_dir), "--out", str(placed)])
    with zipfile.ZipFile(placed) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    dampers = sorted(c.get("name") for c in root.iter(f"{SSD}Component") if c.get("name").startswith("damper_"))
    assert dampers == ["damper_03", "damper_04", "damper_07", "damper_11", "damper_12", "damper_16"], dampers
    cols = outputs(placed)
    ours, _, _ = ssp_tools.cosim_ssp(placed, work_dir / "ours-zero.csv", cols, "zero",
                                     ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    theirs, _ = ssp_tools.fmpy_ssp(placed, STOP, H)
    worst = max(helpers.rel_peak_diff(ours[c][1:], theirs[c][:N]) for c in cols)
    record_metric("mcoc, placed 7 devices: fmpy vs cosim --initial zero", worst)
    assert worst <= FMPY_TOL, f"fmpy differs by {worst:.3e} of the peak"
    lc_cols = [c for c in cols if not c.startswith("gm.")]
    ours, _, _ = ssp_tools.cosim_ssp(placed, work_dir / "ours-prop.csv", lc_cols, "propagate",
                                     ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    lc = ssp_tools.libcosim_ssp_all(placed, STOP, H, lc_cols)
    worst = max(helpers.rel_peak_diff(ours[c][1:], lc[c]) for c in lc_cols)
    record_metric("mcoc, placed 7 devices: libcosim vs cosim", worst)
    assert worst <= LIBCOSIM_TOL, f"libcosim differs by {worst:.3e} of the peak"
    # the same layout with the benchmark's accelerometers: other commands
    even = tmp_path / "mcoc-even.ssp"
    helpers.run_cosim(["export", "mcoc", "--layout", layout, "--fmus", str(dist_dir), "--out", str(even)])
    volts = [c for c in cols if c.startswith("ctrl.voltage[")]
    assert len(volts) == 6, volts
    other, _ = ssp_tools.fmpy_ssp(even, STOP, H)
    assert any(np.max(np.abs(other[c][:N] - theirs[c][:N])) > 0 for c in volts), volts


def test_a_stronger_frame_runs_alike_in_fmpy_and_libcosim(tmp_path, work_dir, dist_dir, cosim, record_metric):
    """`cosim export uncontrolled --yield-scale 1.4` (the building's fy_column, fy_beam in its
    .ssv): fmpy and libcosim equal `cosim run` of the same file, and the yield stresses reach
    them — on the synthetic motion the benchmark frame yields from 2.78 s on and the stronger
    one not before 4 s, so their roof accelerations part in every tool."""
    stop = 4.0
    n = round(stop / H)
    files = {}
    for name, extra in [("benchmark", []), ("stronger", ["--yield-scale", "1.4"])]:
        files[name] = tmp_path / f"uncontrolled-{name}.ssp"
        helpers.run_cosim(["export", "uncontrolled", *extra, "--fmus", str(dist_dir), "--out", str(files[name])])
    cols = ["bldg.a[20]", "bldg.d[1]"]
    runs = {}
    for name, ssp in files.items():
        ours, _, _ = ssp_tools.cosim_ssp(ssp, work_dir / f"ours-{name}.csv", cols, "zero",
                                         ["--stop-time", repr(stop), "--algorithm", "jacobi"])
        theirs, _ = ssp_tools.fmpy_ssp(ssp, stop, H)
        worst = max(helpers.rel_peak_diff(ours[c][1:], theirs[c][:n]) for c in cols)
        record_metric(f"uncontrolled, {name} frame: fmpy vs cosim --initial zero", worst)
        assert worst <= FMPY_TOL, f"{name}: fmpy differs by {worst:.3e} of the peak"
        prop, _, _ = ssp_tools.cosim_ssp(ssp, work_dir / f"ours-prop-{name}.csv", cols, "propagate",
                                         ["--stop-time", repr(stop), "--algorithm", "jacobi"])
        lc = ssp_tools.libcosim_ssp_all(ssp, stop, H, cols)
        worst = max(helpers.rel_peak_diff(prop[c][1:], lc[c]) for c in cols)
        record_metric(f"uncontrolled, {name} frame: libcosim vs cosim", worst)
        assert worst <= LIBCOSIM_TOL, f"{name}: libcosim differs by {worst:.3e} of the peak"
        runs[name] = (theirs, lc)
    for k, tool in enumerate(["fmpy", "libcosim"]):
        a = np.asarray(runs["benchmark"][k]["bldg.a[20]"][:n])
        b = np.asarray(runs["stronger"][k]["bldg.a[20]"][:n])
        early = round(2.5 / H)
        assert np.max(np.abs(a[:early] - b[:early])) == 0.0, f"{tool}: the frames differ before any yield"
        assert np.max(np.abs(a - b)) > 1e-3 * np.max(np.abs(a)), f"{tool}: the yield scale did not reach the frame"
