"""Speed of the passive-on system (the 25-damper / 16-storey default layout of
orchestrator/src/benchmark/systems.rs, 10 V) through El Centro x1.0 (53.76 s, h = 0.005 s) in our
master, fmpy (simulate_ssp) and libcosimpy (from_ssp_file), the same exported .ssp.

    .venv/bin/python tests/python/bench_ssp.py        # prints lines for BENCHMARKS.md

Our master's own overhead = wall time of the run (after loading) minus the time inside FMU
calls, as `cosim run` reports it (timers around every fmi2SetReal/DoStep/GetReal).
"""

from __future__ import annotations

import re
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import helpers  # noqa: E402
import ssp_tools  # noqa: E402

LAYOUT = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1]
STOP, H = 53.76, 0.005


def main():
    rec = helpers.REPO_ROOT.parent / "shared" / "data" / "ground-motions" / "elcentro_1940_ns.txt"
    if not rec.is_file():
        sys.exit(f"missing {rec}")
    dist = helpers.REPO_ROOT / "dist"
    work = Path(tempfile.mkdtemp(prefix="bench-ssp-"))
    layout = {i + 1: n for i, n in enumerate(LAYOUT) if n}
    folder = ssp_tools.passive_on_ssd(work / "src", dist, layout, STOP, H, {"record": str(rec), "scale": 1.0})
    ssp = ssp_tools.export(folder, work / "passive_on.ssp")
    cols = ssp_tools.floor_columns()
    ours = []
    for _ in range(3):
        _, wall, err = ssp_tools.cosim_ssp(ssp, work / "ours.csv", cols)
        m = re.search(r"(\d+) steps in ([0-9.]+) s \(master overhead ([0-9.]+) %\)", err)
        ours.append((wall, float(m.group(2)), float(m.group(3))))
    wall, run, overhead = min(ours)
    quiet = []
    for _ in range(3):
        _, w, err = ssp_tools.cosim_ssp(ssp, work / "ours.csv", cols, extra=["--decimate", "1000000"])
        m = re.search(r"(\d+) steps in ([0-9.]+) s \(master overhead ([0-9.]+) %\)", err)
        quiet.append((w, float(m.group(2)), float(m.group(3))))
    qwall, qrun, qover = min(quiet)
    _, fmpy_wall = ssp_tools.fmpy_ssp(ssp, STOP, H)
    _, lc_wall = ssp_tools.libcosim_ssp(ssp, STOP, H, "bldg", [c.split(".", 1)[1] for c in cols])
    n = round(STOP / H)
    print(f"passive-on (25 MR dampers in 16 storeys, 10 V), El Centro x1.0, {STOP} s, h = {H} s, {n} steps, 18 instances")
    print(f"| cosim run (Jacobi, 40 columns CSV) | {wall:.2f} s | 1.0 | overhead {overhead:.2f} % of the {run:.2f} s run |")
    print(f"| cosim run (Jacobi, first and last row only) | {qwall:.2f} s | | overhead {qover:.2f} % of the {qrun:.2f} s run |")
    print(f"| fmpy 0.3.32 simulate_ssp | {fmpy_wall:.2f} s | {fmpy_wall / wall:.1f}x slower | |")
    print(f"| libcosimpy 0.0.6 from_ssp_file | {lc_wall:.2f} s | {lc_wall / wall:.2f}x | |")


if __name__ == "__main__":
    main()
