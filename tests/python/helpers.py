"""Helpers shared by the cross-tool tests and bench_fmpy.py: run one FMU with an input table in
our master (`cosim run`), in fmpy and in libcosimpy, on one and the same time grid.

Input alignment (the same in all three masters, checked in test_cross_tool.py):
  * the communication points are t_k = t0 + k*h, k = 0..N;
  * the input table is a structured array (fmpy's `input=` format: a `time` column plus one
    column per input); real inputs are linearly interpolated, and a repeated time is a step
    (the right-hand value applies from that time on);
  * the inputs of step k are the table evaluated at t_k and set *before* fmi2DoStep(t_k, h)
    (fmpy: Input.apply(time) at the top of its loop; cosim: "applied at the start of each step";
    libcosimpy: an override set before `execution.step()` is written to the slave at the start
    of that step);
  * a result row labelled t_k holds the outputs read after the step that ends at t_k, plus a
    row at t0 read after initialisation (fmpy and cosim; libcosim's last-value observer has
    no row before the first step, so its rows start at t_1).
"""

from __future__ import annotations

import csv
import os
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np

REPO_ROOT = Path(__file__).resolve().parents[2]
NS = 1_000_000_000  # libcosim counts time in integer nanoseconds


# ---------------------------------------------------------------------------------------------
# Input tables
# ---------------------------------------------------------------------------------------------
def make_table(columns: dict[str, np.ndarray], time: np.ndarray) -> np.ndarray:
    """Structured array with a `time` column first, as fmpy's simulate_fmu(input=...) wants."""
    dtype = [("time", np.float64)] + [(name, np.float64) for name in columns]
    table = np.zeros(len(time), dtype=dtype)
    table["time"] = time
    for name, values in columns.items():
        table[name] = values
    return table


def write_input_csv(path: Path, table: np.ndarray) -> Path:
    """The input CSV of `cosim run`: header `time,<input names>`, values in round-trip precision."""
    names = table.dtype.names
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row in table:
            w.writerow([repr(float(row[n])) for n in names])
    return path


def interpolate_like_fmpy(table: np.ndarray, t: float) -> dict[str, float]:
    """The value fmpy's Input.apply(t) would set: fmpy's own interpolation routine, called on
    the same table, so that the inputs given to libcosimpy are bit-identical to fmpy's."""
    from fmpy.simulation import Input

    names = [n for n in table.dtype.names if n != "time"]
    values = np.stack([table[n] for n in names])
    v, _ = Input.interpolate(time=t, t=table["time"], table=values, discrete=False, after_event=True)
    return {n: float(x) for n, x in zip(names, np.ravel(v))}


# ---------------------------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------------------------
def read_result_csv(path: Path) -> np.ndarray:
    """Read a result CSV in fmpy's write_csv format (quoted or plain header) as a structured array."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise AssertionError(f"{path} is empty")
    header = [h.strip().strip('"') for h in rows[0]]
    data = [[float(x) for x in r] for r in rows[1:] if r]
    if not data:
        raise AssertionError(f"{path} has a header but no rows")
    arr = np.array(data, dtype=np.float64)
    if arr.shape[1] != len(header):
        raise AssertionError(f"{path}: {len(header)} columns in the header, {arr.shape[1]} in the rows")
    out = np.zeros(len(arr), dtype=[(h, np.float64) for h in header])
    for j, h in enumerate(header):
        out[h] = arr[:, j]
    return out


def rel_peak_diff(a: np.ndarray, b: np.ndarray) -> float:
    """max_k |a_k - b_k| / max_k |a_k|: the row-by-row difference relative to the peak of a.
    Two identically zero signals agree (0.0); a non-zero signal against a zero one does not (inf)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    assert a.shape == b.shape, f"different lengths: {a.shape} vs {b.shape}"
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b)), "non-finite values"
    diff = float(np.max(np.abs(a - b)))
    peak = float(np.max(np.abs(a)))
    if peak == 0.0:
        return 0.0 if diff == 0.0 else float("inf")
    return diff / peak


# ---------------------------------------------------------------------------------------------
# The three masters
# ---------------------------------------------------------------------------------------------
def find_libpython() -> Path | None:
    """The shared libpython of the running interpreter (a venv's base interpreter)."""
    libdir = sysconfig.get_config_var("LIBDIR")
    ldlib = sysconfig.get_config_var("LDLIBRARY")
    candidates = []
    if libdir and ldlib and ldlib.endswith(".so"):
        candidates.append(Path(libdir) / ldlib)
    ver = f"{sys.version_info.major}.{sys.version_info.minor}"
    if libdir:
        candidates += [Path(libdir) / f"libpython{ver}.so.1.0", Path(libdir) / f"libpython{ver}.so"]
    for c in candidates:
        if c.is_file():
            return c.resolve()
    return None


def cosim_exe() -> Path:
    """target/release/cosim, or the binary named by COSIM_BIN (to test another build)."""
    override = os.environ.get("COSIM_BIN")
    return Path(override) if override else REPO_ROOT / "target" / "release" / "cosim"


def run_cosim(args: list[str], env: dict | None = None, timeout: float = 600, check: bool = True):
    """Run target/release/cosim with args; on a non-zero exit raise with its stdout/stderr."""
    cmd = [str(cosim_exe())] + [str(a) for a in args]
    full_env = dict(os.environ)
    if env:
        full_env.update(env)
    p = subprocess.run(cmd, capture_output=True, text=True, env=full_env, timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(
            f"`{' '.join(cmd)}` exited {p.returncode}\n--- stdout\n{p.stdout}\n--- stderr\n{p.stderr}"
        )
    return p


def cosim_run(
    fmu: Path,
    table: np.ndarray | None,
    work: Path,
    stop_time: float,
    step: float,
    outputs: list[str],
    params: dict | None = None,
    start_time: float = 0.0,
    env: dict | None = None,
    tag: str = "cosim",
) -> np.ndarray:
    """`cosim run FMU --input in.csv ...` and its output CSV as a structured array.
    table=None: an FMU without inputs, run without --input."""
    inp = None if table is None else write_input_csv(work / f"{tag}-input.csv", table)
    out = work / f"{tag}-output.csv"
    cosim_run_files(fmu, inp, out, stop_time, step, outputs, params, start_time, env)
    return read_result_csv(out)


def cosim_run_files(fmu, input_csv, output_csv, stop_time, step, outputs, params=None, start_time=0.0, env=None):
    """`cosim run` on an input CSV already written (None: no --input); the result is left in
    output_csv."""
    args = ["run", fmu] + ([] if input_csv is None else ["--input", input_csv]) + [
        "--start-time", repr(start_time), "--stop-time", repr(stop_time), "--step", repr(step),
        "--output", output_csv, "--outputs", ",".join(outputs),
    ]
    for name, value in (params or {}).items():
        args += ["--param", f"{name}={value}"]
    run_cosim(args, env=env)


def fmpy_run(
    fmu: Path,
    table: np.ndarray | None,
    stop_time: float,
    step: float,
    outputs: list[str],
    params: dict | None = None,
    start_time: float = 0.0,
) -> np.ndarray:
    from fmpy import simulate_fmu

    return simulate_fmu(
        str(fmu),
        start_time=start_time,
        stop_time=stop_time,
        output_interval=step,  # the co-simulation communication step of fmpy
        start_values=dict(params or {}),
        input=table,
        output=list(outputs),
        fmi_type="CoSimulation",
    )


def libcosim_run(
    fmu: Path,
    table: np.ndarray | None,
    stop_time: float,
    step: float,
    outputs: list[str],
    params: dict | None = None,
    integer_params: set[str] = frozenset(),
    string_params: set[str] = frozenset(),
) -> np.ndarray:
    """Step libcosim one communication step at a time; before step k the inputs are overridden
    with the table evaluated at t_k exactly as fmpy does, then the outputs are read from a
    last-value observer. Returns rows t_1..t_N (see the module docstring).
    table=None: an FMU without inputs. Parameters named in integer_params / string_params are
    set with integer_initial_value / string_initial_value, the others as reals."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    h_ns = round(step * NS)
    assert abs(h_ns / NS - step) < 1e-15, "the step must be a whole number of nanoseconds"
    n_steps = round(stop_time / step)
    ex = CosimExecution.from_step_size(step_size=h_ns)
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="dut"))
    assert idx >= 0, f"libcosim could not load {fmu}"
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    for name, value in (params or {}).items():
        if name in integer_params:
            assert ex.integer_initial_value(idx, vr[name], int(value)), name
        elif name in string_params:
            assert ex.string_initial_value(idx, vr[name], str(value)), name
        else:
            assert ex.real_initial_value(idx, vr[name], float(value)), name
    input_names = [] if table is None else [n for n in table.dtype.names if n != "time"]
    # initial values of the inputs = the table at t0, as fmpy sets them during initialisation
    for name, value in ({} if table is None else interpolate_like_fmpy(table, 0.0)).items():
        assert ex.real_initial_value(idx, vr[name], value), name
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(obs)
    man = CosimManipulator.create_override()
    assert ex.add_manipulator(man)

    in_vrs = [vr[n] for n in input_names]
    out_vrs = [vr[n] for n in outputs]
    rows = []
    for k in range(n_steps):
        t_k = k * step  # the same float as fmpy's time = start_time + n_steps * output_interval
        if input_names:
            values = interpolate_like_fmpy(table, t_k)
            assert man.slave_real_values(idx, in_vrs, [values[n] for n in input_names])
        assert ex.step(), f"libcosim step {k} failed"
        t_ns = ex.status().current_time
        assert t_ns == (k + 1) * h_ns, f"libcosim time {t_ns} ns after step {k}"
        rows.append((t_ns / NS, *obs.last_real_values(idx, out_vrs)))
    result = np.array(rows, dtype=[("time", np.float64)] + [(n, np.float64) for n in outputs])
    return result


def pythonfmu_env(libpython: Path) -> dict:
    """Environment for running a pythonfmu FMU in `cosim`: the master loads COSIM_PRELOAD with
    RTLD_GLOBAL before it opens the FMU binary, so the binary's libpython symbols resolve."""
    return {"COSIM_PRELOAD": str(libpython)}


# ---------------------------------------------------------------------------------------------
# Common rows, shared data, and the independent checkers (used by the shear_building and
# ground_motion cross-tool tests)
# ---------------------------------------------------------------------------------------------
def common_rows(runs: dict[str, np.ndarray], a: str, b: str, output: str) -> tuple[np.ndarray, np.ndarray]:
    """Output `output` of runs[a] and runs[b] on their common rows: the run named "libcosim"
    has no t0 row (see the module docstring), so the other run's first row is dropped."""
    ya, yb = runs[a][output], runs[b][output]
    if a == "libcosim" and b != "libcosim":
        yb = yb[1:]
    elif b == "libcosim" and a != "libcosim":
        ya = ya[1:]
    return ya, yb


def assert_time_grids(runs: dict[str, np.ndarray], n: int, h: float, outputs) -> None:
    """cosim and fmpy have a row at t0 and one after each of the n steps of size h; the run
    named "libcosim" has the n rows after the steps only; cosim and fmpy hold every output."""
    grid = np.arange(n + 1) * h
    assert len(runs["cosim"]) == n + 1, f"cosim: {len(runs['cosim'])} rows, expected t0 plus {n} steps"
    assert len(runs["fmpy"]) == n + 1, f"fmpy: {len(runs['fmpy'])} rows"
    assert len(runs["libcosim"]) == n, f"libcosim: {len(runs['libcosim'])} rows"
    np.testing.assert_allclose(runs["cosim"]["time"], grid, rtol=0, atol=1e-9)
    np.testing.assert_allclose(runs["fmpy"]["time"], grid, rtol=0, atol=1e-9)
    np.testing.assert_allclose(runs["libcosim"]["time"], grid[1:], rtol=0, atol=1e-9)
    for name in ("cosim", "fmpy"):
        missing = [o for o in outputs if o not in runs[name].dtype.names]
        assert not missing, f"{name} result lacks {missing}"


SHARED_GROUND_MOTIONS = REPO_ROOT.parent / "shared" / "data" / "ground-motions"


def load_two_column_record(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, a) of a `time accel` text record such as ../shared/data/ground-motions/*.txt
    (`#` comment lines). Raises AssertionError if the file is missing or malformed."""
    path = Path(path)
    assert path.is_file(), f"the ground-motion record {path} is missing (it belongs to ../shared/data)"
    data = np.loadtxt(path, comments="#", ndmin=2)
    assert data.shape[1] == 2 and len(data) > 1, f"{path}: expected two columns, got shape {data.shape}"
    t, a = data[:, 0].copy(), data[:, 1].copy()
    assert np.all(np.diff(t) > 0), f"{path}: times do not increase strictly"
    return t, a


def fmpy_validate_problems(fmu: Path) -> list[str]:
    """Problems that fmpy finds: fmpy.validation.validate_fmu plus the `fmpy validate` CLI's exit."""
    from fmpy.validation import validate_fmu

    problems = list(validate_fmu(str(fmu)))
    fmpy_cli = Path(sys.executable).parent / "fmpy"
    p = subprocess.run([str(fmpy_cli), "validate", str(fmu)], capture_output=True, text=True)
    if p.returncode != 0:
        problems.append(f"`fmpy validate` exited {p.returncode}:\n{p.stdout}\n{p.stderr}")
    return problems


def fmutool_check_problems(fmu: Path) -> list[str]:
    """Problems that `fmutool -input FMU -check` reports (FMI 2.0 XSD and semantic checks);
    also a problem if it does not confirm both checks."""
    fmutool = Path(sys.executable).parent / "fmutool"
    p = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
    out = p.stdout + p.stderr
    problems = [line for line in out.splitlines() if line.startswith(("ERROR", "WARNING", "Traceback"))]
    if p.returncode != 0:
        problems.append(f"fmutool -check exited {p.returncode}:\n{out}")
    if "compliant with FMI-2.0" not in out:
        problems.append(f"fmutool did not confirm the XSD check:\n{out}")
    if "No semantic error" not in out:
        problems.append(f"fmutool did not confirm the semantic checks:\n{out}")
    return problems


def cosim_validate_problems(fmu: Path) -> list[str]:
    """Problems that `cosim validate FMU` reports (a non-zero exit, or anything but "no problems")."""
    p = run_cosim(["validate", fmu], check=False)
    out = (p.stdout + p.stderr).strip()
    if p.returncode != 0:
        return [f"cosim validate exited {p.returncode}:\n{out}"]
    if "no problems found" not in out:
        return [f"cosim validate exited 0 but said:\n{out}"]
    return []
