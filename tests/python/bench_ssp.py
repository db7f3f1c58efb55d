"""Speed of the passive-on system (the 25-damper / 16-storey default layout of
studies/src/benchmark/systems.rs, 10 V) through El Centro x1.0 (53.76 s, h = 0.005 s) in our
master, fmpy (simulate_ssp) and libcosimpy (from_ssp_file), the same exported .ssp.

    .venv/bin/python tests/python/bench_ssp.py [--repeat N]   # prints lines for BENCHMARKS.md

Every figure is the best of N runs (default 3; the machine is shared, the load average is
printed). Wall times are whole runs as the caller sees them (process start, unzip, dlopen,
initialisation, stepping, CSV) for cosim; for fmpy and libcosimpy the call itself.

Our master's own overhead = wall time of the run (after loading) minus the time inside FMU
calls, as `cosim run` reports it (one timer around the FMU calls of each base step). The FMU
time is what every master has to spend; the "FMU floor" line gives the ratio to fmpy that
a master with zero overhead and zero start-up would reach.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import helpers  # noqa: E402
import ssp_tools  # noqa: E402

LAYOUT = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1]
STOP, H = 53.76, 0.005
LINE = re.compile(r"(\d+) steps in ([0-9.]+) s \(master overhead ([0-9.]+) %\)")


def cosim_best(ssp, out, cols, repeat, extra=()):
    """Best of `repeat` by process wall: (wall, run, overhead %)."""
    runs = []
    for _ in range(repeat):
        _, wall, err = ssp_tools.cosim_ssp(ssp, out, cols, extra=["--algorithm", "jacobi", *extra])
        m = LINE.search(err)
        runs.append((wall, float(m.group(2)), float(m.group(3))))
    return min(runs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    rec = helpers.REPO_ROOT.parent / "shared" / "data" / "ground-motions" / "elcentro_1940_ns.txt"
    if not rec.is_file():
        sys.exit(f"missing {rec}")
    dist = helpers.REPO_ROOT / "dist"
    work = Path(tempfile.mkdtemp(prefix="bench-ssp-"))
    layout = {i + 1: n for i, n in enumerate(LAYOUT) if n}
    folder = ssp_tools.passive_on_ssd(work / "src", dist, layout, STOP, H, {"record": str(rec), "scale": 1.0})
    ssp = ssp_tools.export(folder, work / "passive_on.ssp")
    cols = ssp_tools.floor_columns()
    load0 = os.getloadavg()[0]
    wall, run, overhead = cosim_best(ssp, work / "ours.csv", cols, args.repeat)
    qwall, qrun, qover = cosim_best(ssp, work / "quiet.csv", cols, args.repeat, ["--decimate", "1000000"])
    fmpy_wall = min(ssp_tools.fmpy_ssp(ssp, STOP, H)[1] for _ in range(args.repeat))
    lc_wall = min(ssp_tools.libcosim_ssp(ssp, STOP, H, "bldg", [c.split(".", 1)[1] for c in cols])[1]
                  for _ in range(args.repeat))
    load1 = os.getloadavg()[0]
    n = round(STOP / H)
    fmu = qrun * (1 - qover / 100)
    print(f"passive-on (25 MR dampers in 16 storeys, 10 V), El Centro x1.0, {STOP} s, h = {H} s, {n} steps, "
          f"18 instances; best of {args.repeat}; load average {load0:.2f} -> {load1:.2f}")
    print("| master | wall | vs cosim | notes |")
    print("|---|---:|---:|---|")
    print(f"| cosim run (Jacobi, 40 columns CSV every step) | {wall:.3f} s | 1.0 | "
          f"run {run:.3f} s, master overhead {overhead:.2f} % |")
    print(f"| cosim run (Jacobi, first and last row only) | {qwall:.3f} s | | "
          f"run {qrun:.3f} s, master overhead {qover:.2f} % |")
    print(f"| fmpy 0.3.32 simulate_ssp | {fmpy_wall:.2f} s | {fmpy_wall / wall:.1f}x slower | "
          f"{fmpy_wall / n * 1e6:.0f} us/step |")
    print(f"| libcosimpy 0.0.6 from_ssp_file | {lc_wall:.2f} s | {lc_wall / wall:.1f}x slower | "
          f"{lc_wall / n * 1e6:.0f} us/step |")
    print(f"FMU time (inside fmi2 calls, quiet run) {fmu:.3f} s = {fmu / n * 1e6:.1f} us/step; "
          f"start-up (process, unzip, load, instantiate) {qwall - qrun:.3f} s; "
          f"FMU floor: fmpy / FMU time = {fmpy_wall / fmu:.1f}x, whole-run ratio now "
          f"{fmpy_wall / wall:.1f}x (CSV), {fmpy_wall / qwall:.1f}x (quiet)")


if __name__ == "__main__":
    main()
