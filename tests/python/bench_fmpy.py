#!/usr/bin/env python3
"""Timing of one mr_damper run in fmpy and in our master `cosim run` (for BENCHMARKS.md).

Not a test (pytest does not collect it). Run from the repository root after
`bash tests/run-all.sh` (or a build + `cosim pack --out dist`):

    .venv/bin/python tests/python/bench_fmpy.py            # 10 s and 100 s at h = 5 ms
    .venv/bin/python tests/python/bench_fmpy.py --repeat 5 --params model=2

Scenario: the FMU dist/mr_damper.fmu with a sinusoidal stroke x = 0.05 sin(2 pi t) m, v = dx/dt,
a constant 5 V command, h = 0.005 s; the input table is sampled at 0.002 s and linearly
interpolated by both masters; only `force` is recorded.

Both timings are wall-clock times of a whole run, each including the fixed costs of that master
(fmpy: unzip, XML parse and validation, ctypes set-up; cosim: process start, unzip, dlopen,
input CSV parse, result CSV write). The input CSV of cosim is written before its timing starts,
as fmpy gets its input array ready-made. The short run (2000 steps) gives "µs/step, whole run"; the difference between
the long and the short run divided by the difference in steps removes the fixed costs and gives
the marginal "µs/step, stepping only". Best of --repeat runs is reported.
"""

from __future__ import annotations

import argparse
import math
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import helpers  # noqa: E402

H = 0.005


def table(stop: float, dt: float = 0.002, volts: float = 5.0) -> np.ndarray:
    t = np.append(np.round(np.arange(0.0, stop, dt), 12), stop)
    w = 2.0 * math.pi
    return helpers.make_table({"x": 0.05 * np.sin(w * t), "v": 0.05 * w * np.cos(w * t), "voltage": np.full(len(t), volts)}, t)


def best_of(n: int, fn) -> tuple[float, object]:
    best, result = math.inf, None
    for _ in range(n):
        t0 = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t0)
    return best, result


def parse_params(items: list[str]) -> dict:
    out = {}
    for item in items:
        name, _, value = item.partition("=")
        out[name] = int(value) if name in ("model", "n_devices") else float(value)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=helpers.REPO_ROOT / "dist" / "mr_damper.fmu")
    ap.add_argument("--short", type=float, default=10.0, help="stop time of the short run [s]")
    ap.add_argument("--long", type=float, default=100.0, help="stop time of the long run [s]")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--params", nargs="*", default=[], help="name=value start values")
    args = ap.parse_args()
    if not args.fmu.is_file():
        sys.exit(f"{args.fmu} missing: run `target/release/cosim pack --out dist` first")
    if not helpers.cosim_exe().is_file():
        sys.exit(f"{helpers.cosim_exe()} missing: run `cargo build --release --workspace` first")
    params = parse_params(args.params)
    import fmpy

    times: dict[tuple[str, float], float] = {}
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for stop in (args.short, args.long):
            tab = table(stop)
            times["fmpy", stop], results["fmpy", stop] = best_of(
                args.repeat, lambda: helpers.fmpy_run(args.fmu, tab, stop, H, ["force"], params=params)
            )
            # the input CSV is written once, outside the timing (fmpy gets the array in memory)
            inp = helpers.write_input_csv(work / f"in-{stop:g}.csv", tab)
            out = work / f"out-{stop:g}.csv"
            times["cosim", stop], _ = best_of(
                args.repeat, lambda: helpers.cosim_run_files(args.fmu, inp, out, stop, H, ["force"], params=params)
            )
            results["cosim", stop] = helpers.read_result_csv(out)
    # the two masters must have computed the same thing, or the timing means nothing
    # (the 1e-9 agreement itself is tested in test_cross_tool.py; this only guards the bench)
    diffs = {}
    for stop in (args.short, args.long):
        diffs[stop] = helpers.rel_peak_diff(results["fmpy", stop]["force"], results["cosim", stop]["force"])
        if diffs[stop] > 1e-4:
            sys.exit(f"fmpy and cosim disagree on the {stop} s run (max rel. diff {diffs[stop]:.3e}); not timing that")

    n_short, n_long = round(args.short / H), round(args.long / H)
    print(f"mr_damper {args.fmu.name}, h = {H} s, params {params or 'defaults'}, best of {args.repeat}")
    print(f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}, fmpy {fmpy.__version__}")
    print()
    print(f"| master | {args.short:g} s run ({n_short} steps) | µs/step, whole run | {args.long:g} s run ({n_long} steps) | µs/step, stepping only |")
    print("|---|---|---|---|---|")
    per_step = {}
    for m in ("fmpy", "cosim"):
        ts, tl = times[m, args.short], times[m, args.long]
        whole = ts / n_short * 1e6
        marginal = (tl - ts) / (n_long - n_short) * 1e6
        per_step[m] = (whole, marginal)
        print(f"| {m} | {ts:.3f} s | {whole:.1f} | {tl:.3f} s | {marginal:.1f} |")
    print()
    print("max rel. difference of the force, fmpy vs cosim: " + ", ".join(f"{s:g} s run {d:.1e}" for s, d in diffs.items()))
    print(f"ratio fmpy/cosim: whole run {per_step['fmpy'][0] / per_step['cosim'][0]:.2f}x, "
          f"stepping only {per_step['fmpy'][1] / per_step['cosim'][1]:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
