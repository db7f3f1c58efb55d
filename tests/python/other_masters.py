"""J1-J6 of the exported benchmark systems run by other masters, next to ours.

Each built-in system is exported (`cosim export LAW --out DIR`, coupling and control step
5 ms), the ground motion of the case (record, scale) is bound to the `gm` instance by an
added resources/gm.ssv, and the system is run by

  * fmpy `simulate_ssp` (its own loop: Jacobi exchange, every connected input 0 in the first
    step, the SSD's bindings passed as parameter_set as docs/ssp.md shows);
  * libcosimpy `CosimExecution.from_ssp_file` (its fixed-step algorithm: Jacobi exchange,
    initial outputs propagated in initialisation mode);
  * a Gauss-Seidel loop written here over fmpy's `FMU2Slave` (set inputs, step, read outputs
    instance by instance in the order gm, bldg, damper_NN, ctrl: the order our master derives
    from the connection graph), the scheme `cosim benchmark` uses by default;
  * our master for comparison: `cosim run` of the same folder (`--algorithm gauss-seidel`
    and `jacobi`), evaluated by the same Python code, and `cosim benchmark` (our evaluation).

J1-J6 are computed here (`criteria`) with the definitions of the studies crate's evaluation
(docs/benchmark-accuracy.md): peaks over the samples at the communication points,
rms = sqrt(sum_{k>=1} q_k^2 h / t_f), drifts over the storey heights, base shear the building
FMU's output, normalised by the uncontrolled responses of results/uncontrolled/normalisers.csv.
A building with `force_jumps` (the active system) jumps its accelerations and base shear at the
communication points, where the samples hold only the left limits: J2 and J3 then also take the
building's running peaks (`peak_accel`, `peak_base_shear`) and J5, J6 its running RMS values
(`rms_accel`, `rms_base_shear`, which weigh the right limits), as `cosim benchmark` does.
`cosim run` of the same system evaluated here against `cosim benchmark` checks this evaluation.

Usage (from the repository root, FMUs packed in dist/):

    python tests/python/other_masters.py --records DIR \
        --systems passive-on,coc,maxmin --cases elcentro-1.0,northridge-1.0 \
        --out results/benchmark-accuracy
"""

from __future__ import annotations

import argparse
import csv
import math
import re
import shutil
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import helpers  # noqa: E402
import ssp_tools  # noqa: E402

NS_SSD = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
NS_SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
STOREY_HEIGHTS = [5.4864] + [3.9624] * 19
CASES = {"elcentro": "elcentro_1940_ns.txt", "hachinohe": "hachinohe_1968_ns.txt",
         "northridge": "northridge_1994_sylmar_360.txt", "kobe": "kobe_1995_jma_ns.txt"}
H = 0.005


def case_file(case: str) -> tuple[str, float]:
    name, scale = case.rsplit("-", 1)
    return CASES[name], float(scale)


def normalisers(path: Path, record: str, scale: float) -> dict[str, float]:
    rows = [l for l in path.read_text().splitlines() if l and not l.startswith("#")]
    for r in csv.DictReader(rows):
        if r["record"] == record and math.isclose(float(r["scale"]), scale):
            return {k: float(v) for k, v in r.items() if k not in ("case", "record")}
    raise SystemExit(f"{path}: no row for {record} x{scale}")


def criteria(cols: dict[str, np.ndarray], n: dict[str, float], h: float, tf: float,
             jumps: bool = False) -> list[float]:
    """J1-J6 from samples k = 0..N (row 0 = t0) of bldg.d[i], bldg.a[i], bldg.base_shear and,
    for a building with force jumps (`jumps`), the end values of its running peaks and RMS."""
    def rms(q):
        return math.sqrt(float(np.sum(q[1:] ** 2)) * h / tf)
    d = [cols[f"bldg.d[{i}]"] for i in range(1, 21)]
    a = [cols[f"bldg.a[{i}]"] for i in range(1, 21)]
    vb = cols["bldg.base_shear"]
    end = {c: float(cols[f"bldg.{c}"][-1]) for c in RUNNING} if jumps else {}
    peak_a = max(np.max(np.abs(x)) for x in a)
    peak_vb = np.max(np.abs(vb))
    return [
        max(np.max(np.abs(x)) / hi for x, hi in zip(d, STOREY_HEIGHTS)) / n["peak_drift_ratio"],
        max(peak_a, end.get("peak_accel", 0.0)) / n["peak_accel_m_s2"],
        max(peak_vb, end.get("peak_base_shear", 0.0)) / n["peak_base_shear_N"],
        max(rms(x) / hi for x, hi in zip(d, STOREY_HEIGHTS)) / n["rms_drift_ratio"],
        end.get("rms_accel", max(rms(x) for x in a)) / n["rms_accel_m_s2"],
        end.get("rms_base_shear", rms(vb)) / n["rms_base_shear_N"],
    ]


# the building's running values that J2, J3, J5, J6 of a jumping building take (`criteria`)
RUNNING = ["peak_accel", "peak_base_shear", "rms_accel", "rms_base_shear"]


def columns() -> list[str]:
    return ([f"bldg.d[{i}]" for i in range(1, 21)] + [f"bldg.a[{i}]" for i in range(1, 21)]
            + ["bldg.base_shear"] + [f"bldg.{c}" for c in RUNNING])


def force_jumps(folder: Path) -> bool:
    """Whether the exported system's building applies its device forces as jumps."""
    comps, _ = read_ssp(folder)
    return comps.get("bldg", (None, {}))[1].get("force_jumps", ("Boolean", False))[1] is True


def export_case(law: str, record: Path, scale: float, out: Path, stop: float) -> Path:
    """`cosim export LAW --out out` plus resources/gm.ssv (record, scale) bound to gm, all
    floor outputs and the base shear as connectors, and the stop time in the SSD."""
    if out.exists():
        shutil.rmtree(out)
    helpers.run_cosim(["export", law, "--out", out])
    (out / "resources" / "gm.ssv").write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssv:ParameterSet version="1.0" name="gm" '
        'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"><ssv:Parameters>'
        f'<ssv:Parameter name="record"><ssv:String value="{record}"/></ssv:Parameter>'
        f'<ssv:Parameter name="scale"><ssv:Real value="{scale!r}"/></ssv:Parameter>'
        "</ssv:Parameters></ssv:ParameterSet>\n")
    ssd = (out / "SystemStructure.ssd").read_text()
    gm_end = '<ssd:Connector name="ag" kind="output"><ssc:Real/></ssd:Connector>\n        </ssd:Connectors>'
    assert gm_end in ssd, "unexpected SSD layout of gm"
    ssd = ssd.replace(gm_end, gm_end + '\n        <ssd:ParameterBindings><ssd:ParameterBinding '
                      'source="resources/gm.ssv"/></ssd:ParameterBindings>', 1)
    # every floor output and the base shear as building connectors (the export has those
    # the system connects)
    m = re.search(r'(<ssd:Component name="bldg"[^>]*>\s*<ssd:Connectors>)(.*?)(</ssd:Connectors>)', ssd, re.S)
    have = set(re.findall(r'name="([^"]+)"', m.group(2)))
    extra = "".join(f'<ssd:Connector name="{c.split(".", 1)[1]}" kind="output"><ssc:Real/></ssd:Connector>'
                    for c in columns() if c.split(".", 1)[1] not in have)
    ssd = ssd[:m.end(2)] + extra + ssd[m.end(2):]
    ssd = re.sub(r'stopTime="[^"]*"', f'stopTime="{stop!r}"', ssd, count=1)
    (out / "SystemStructure.ssd").write_text(ssd)
    return out


def read_ssp(folder: Path):
    """(components {name: (fmu path, {param: value})} in SSD order, connections
    [(src inst, src var, dst inst, dst var)])."""
    root = ET.parse(folder / "SystemStructure.ssd").getroot()
    comps = {}
    for c in root.iterfind(".//ssd:Component", NS_SSD):
        params = {}
        for b in c.iterfind(".//ssd:ParameterBinding", NS_SSD):
            ssv = ET.parse(folder / b.get("source")).getroot()
            for p in ssv.iter(f"{NS_SSV}Parameter"):
                v = p[0]
                tag = v.tag.replace(NS_SSV, "")
                val = v.get("value")
                params[p.get("name")] = (tag, int(val) if tag == "Integer" else float(val) if tag == "Real"
                                         else val.strip() in ("true", "1") if tag == "Boolean" else val)
        comps[c.get("name")] = (folder / c.get("source"), params)
    conns = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in root.iterfind(".//ssd:Connection", NS_SSD)]
    return comps, conns


def fmpy_gauss_seidel(folder: Path, stop: float, h: float, record: list[str]) -> dict[str, np.ndarray]:
    """A fixed-step Gauss-Seidel loop over fmpy's FMU2Slave: initial outputs propagated (as
    libcosim and our default), then per step each instance in turn sets its inputs from the
    newest outputs, steps, and its outputs are read (order gm, bldg, damper_NN, ctrl)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    comps, conns = read_ssp(folder)
    # our master's Gauss-Seidel order for these systems: the dampers' force depends directly
    # on their stroke inputs (bldg -> damper), the controller's outputs on nothing
    dampers = [c for c in comps if c.startswith("damper_")]
    order = [c for c in ["gm", "bldg", *dampers, "ctrl"] if c in comps]
    assert sorted(order) == sorted(comps), f"unexpected instances {sorted(comps)}"
    slaves, vr, mds = {}, {}, {}
    for name in order:
        fmu, params = comps[name]
        md = read_model_description(str(fmu))
        d = extract(str(fmu))
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0, stopTime=stop)
        v = {x.name: x for x in md.modelVariables}
        for p, (tag, val) in params.items():
            ref = [v[p].valueReference]
            {"Integer": s.setInteger, "Real": s.setReal, "Boolean": s.setBoolean,
             "String": s.setString}[tag](ref, [val])
        s.enterInitializationMode()
        slaves[name], vr[name], mds[name] = s, {k: x.valueReference for k, x in v.items()}, md
    inputs = {n: [] for n in order}  # per destination: (dst vr, src inst, src vr)
    for si, sv, di, dv in conns:
        inputs[di].append((vr[di][dv], si, vr[si][sv]))
    outs = {n: sorted({sv for (_, si2, sv) in sum(inputs.values(), []) if si2 == n}) for n in order}
    cache = {n: {} for n in order}

    def read(n):
        if outs[n]:
            for r, x in zip(outs[n], slaves[n].getReal(outs[n])):
                cache[n][r] = x

    def write(n):
        if inputs[n]:
            slaves[n].setReal([d for d, _, _ in inputs[n]], [cache[si][sv] for _, si, sv in inputs[n]])

    for _ in range(len(order)):  # initial propagation in initialisation mode
        for n in order:
            read(n)
        for n in order:
            write(n)
    for n in order:
        slaves[n].exitInitializationMode()
        read(n)
    rec = [(c.split(".", 1)[0], vr[c.split(".", 1)[0]][c.split(".", 1)[1]]) for c in record]
    rows = [[slaves[i].getReal([r])[0] for i, r in rec]]
    steps = int(round(stop / h))
    for k in range(steps):
        t = k * h
        for n in order:
            write(n)
            slaves[n].doStep(currentCommunicationPoint=t, communicationStepSize=h)
            read(n)
        rows.append([slaves[i].getReal([r])[0] for i, r in rec])
    for s in slaves.values():
        s.terminate()
        s.freeInstance()
    a = np.array(rows)
    return {c: a[:, j] for j, c in enumerate(record)}


def fmpy_simulate_ssp(folder: Path, stop: float, h: float, record: list[str]) -> dict[str, np.ndarray]:
    # simulate_ssp reads a zipped .ssp
    ssp = Path(shutil.make_archive(str(folder), "zip", folder)).rename(folder.with_suffix(".ssp"))
    r, _ = ssp_tools.fmpy_ssp(ssp, stop, h)
    # row i is labelled t_i and holds the values after step i: prepend the rest state
    return {c: np.concatenate([[0.0], np.asarray(r[c], dtype=float)]) for c in record}


def libcosim(folder: Path, stop: float, h: float, record: list[str]) -> dict[str, np.ndarray]:
    r = ssp_tools.libcosim_ssp_all(folder, stop, h, record)
    return {c: np.concatenate([[0.0], v]) for c, v in r.items()}


def cosim_run(folder: Path, stop: float, algorithm: str, record: list[str], work: Path) -> dict[str, np.ndarray]:
    out = work / f"cosim-{algorithm}.csv"
    helpers.run_cosim(["run", folder, "--algorithm", algorithm, "--stop-time", repr(stop),
                       "--record", ",".join(record), "--output", out, "--quiet"])
    t = helpers.read_result_csv(out)
    return {c: np.asarray(t[c], dtype=float) for c in record}


def cosim_benchmark(law: str, cases: list[str], algorithm: str, records: Path, work: Path) -> dict[str, list[float]]:
    """`cosim benchmark LAW --cases ... --algorithm A` (our master and our evaluation):
    {case id: [J1..J6]} from its table.csv (rows J1.., columns like El_Centro_1.0)."""
    out = work / f"bench-{law}-{algorithm}"
    helpers.run_cosim(["benchmark", law, "--records", records, "--cases", ",".join(cases),
                       "--algorithm", algorithm, "--out", out, "--jobs", "1"])
    table = list(csv.DictReader((out / "table.csv").read_text().splitlines()))
    got = {}
    for case in cases:
        name, scale = case.rsplit("-", 1)
        col = {"elcentro": "El_Centro", "hachinohe": "Hachinohe", "northridge": "Northridge",
               "kobe": "Kobe"}[name] + f"_{scale}"
        got[case] = [float(next(r for r in table if r["criterion"] == f"J{j}" and r["system"] == law)[col])
                     for j in range(1, 7)]
    return got


MASTERS = ["cosim benchmark (Gauss-Seidel)", "cosim benchmark (Jacobi)", "cosim run (Gauss-Seidel)",
           "cosim run (Jacobi)", "fmpy FMU2Slave loop (Gauss-Seidel)",
           "fmpy simulate_ssp (Jacobi; zero first inputs)", "libcosim (Jacobi; propagated first inputs)",
           "cosim benchmark (iterated Gauss-Seidel, the default)",
           "cosim run (iterated Gauss-Seidel, the SSD's exchange)"]
# The order of the tables: our default exchange first, then the fixed-step loops.
DISPLAY = MASTERS[7:] + MASTERS[:7]
HEADER = ["system", "case", "master", "J1", "J2", "J3", "J4", "J5", "J6", "wall_s", "note"]


def markdown(rows: list[list[str]], command: str) -> str:
    """Worst case over the cases per system and master."""
    out = ["# J1-J6 of the exported systems in other masters", "",
           f"Made by `{command}` (per case: other-masters.csv). Coupling and control step 5 ms; "
           "worst case over the cases; J normalised by results/uncontrolled/normalisers.csv.", "",
           "| system | master | J1 | J2 | J3 | J4 | J5 | J6 |", "|---|---|---|---|---|---|---|---|"]
    seen = []
    for r in rows:
        if (r[0], r[2]) not in seen:
            seen.append((r[0], r[2]))
    for law, master in seen:
        js = [[float(x) for x in r[3:9]] for r in rows if r[0] == law and r[2] == master]
        worst = [max(j[k] for j in js) for k in range(6)]
        out.append(f"| {law} | {master} | " + " | ".join(f"{x:.4f}" for x in worst) + " |")
    return "\n".join(out) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--records", type=Path, required=True)
    ap.add_argument("--systems", default="passive-on,coc")
    ap.add_argument("--cases", default="elcentro-1.0,northridge-1.0")
    ap.add_argument("--normalisers", type=Path, default=helpers.REPO_ROOT / "results/uncontrolled/normalisers.csv")
    ap.add_argument("--work", type=Path, default=Path("out/other-masters"))
    ap.add_argument("--out", type=Path, default=None, help="folder for other-masters.csv")
    ap.add_argument("--stop", type=float, default=None, help="stop earlier (a quick check; J then use the shorter run)")
    ap.add_argument("--masters", default=",".join(str(i) for i in range(len(MASTERS))),
                    help="indices into MASTERS to run (default: all; none: only rewrite the tables)")
    ap.add_argument("--append", action="store_true", help="add the rows to an existing other-masters.csv")
    a = ap.parse_args()
    which = [] if a.masters == "none" else [MASTERS[int(i)] for i in a.masters.split(",")]
    rec = columns()
    rows = []
    if a.append and a.out and (a.out / "other-masters.csv").is_file():
        rows = [r for r in csv.reader((a.out / "other-masters.csv").read_text().splitlines())][1:]
    cases = a.cases.split(",")
    for law in a.systems.split(","):
        for alg, master in [("iterated-gauss-seidel", MASTERS[7]), ("gauss-seidel", MASTERS[0]),
                            ("jacobi", MASTERS[1])]:
            if master in which:
                t0 = time.perf_counter()
                got = cosim_benchmark(law, cases, alg, a.records, a.work)
                wall = (time.perf_counter() - t0) / len(cases)
                for case in cases:
                    rows.append([law, case, master] + [f"{x:.4f}" for x in got[case]] + [f"{wall:.1f}", ""])
                    print(" | ".join(rows[-1]), flush=True)
        for case in cases:
            file, scale = case_file(case)
            record = (a.records / file).resolve()
            t_rec, _ = helpers.load_two_column_record(record)
            stop = math.floor(t_rec[-1] / H + 1e-9) * H
            if a.stop:
                stop = min(stop, a.stop)
            work = a.work / f"{law}-{case}"
            work.mkdir(parents=True, exist_ok=True)
            folder = export_case(law, record, scale, work / "system", stop)
            n = normalisers(a.normalisers, file, scale)
            jumps = force_jumps(folder)
            runs = {
                MASTERS[8]: lambda: cosim_run(folder, stop, "iterated-gauss-seidel", rec, work),
                MASTERS[2]: lambda: cosim_run(folder, stop, "gauss-seidel", rec, work),
                MASTERS[3]: lambda: cosim_run(folder, stop, "jacobi", rec, work),
                MASTERS[4]: lambda: fmpy_gauss_seidel(folder, stop, H, rec),
                MASTERS[5]: lambda: fmpy_simulate_ssp(folder, stop, H, rec),
                MASTERS[6]: lambda: libcosim(folder, stop, H, rec),
            }
            for master, fn in runs.items():
                if master not in which:
                    continue
                t0 = time.perf_counter()
                try:
                    cols = fn()
                    j = criteria(cols, n, H, stop, jumps)
                    note = ""
                except Exception as e:  # a failed master is a row, not the end of the study
                    j, note = [float("nan")] * 6, f"failed: {type(e).__name__}: {str(e)[:120]}"
                wall = time.perf_counter() - t0
                rows.append([law, case, master] + [f"{x:.4f}" for x in j] + [f"{wall:.1f}", note])
                print(" | ".join(rows[-1]), flush=True)
    order = {m: k for k, m in enumerate(DISPLAY)}
    rows.sort(key=lambda r: (a.systems.split(",").index(r[0]) if r[0] in a.systems.split(",") else 99,
                             order.get(r[2], 99), r[1]))
    if a.out:
        a.out.mkdir(parents=True, exist_ok=True)
        with open(a.out / "other-masters.csv", "w", newline="") as f:
            csv.writer(f).writerows([HEADER] + rows)
        cmd = "python tests/python/other_masters.py --records DIR --systems " + a.systems + \
              " --cases " + a.cases + " --out " + str(a.out)
        (a.out / "other-masters.md").write_text(markdown(rows, cmd))
        print(f"wrote {a.out / 'other-masters.csv'} and other-masters.md")


if __name__ == "__main__":
    main()
