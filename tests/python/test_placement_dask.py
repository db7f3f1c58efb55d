"""`cosim place`: a small placement campaign (4 actuators, population 6, 3 generations, two
record cases cut to their first 3 s) run

  * on one local thread (the reference),
  * on two local threads,
  * on a Dask LocalCluster of two workers (`--dask-local 2`: the workers run `cosim place
    eval` shards),
  * killed with SIGKILL after its first generation and resumed,
  * on a Dask LocalCluster of two workers, one of which is killed with SIGKILL while a shard
    is running on it (the shard is rerun elsewhere),

must end with the same state file (population, objectives as f64 bits, memo) and the same
fronts, byte for byte. Also: the final front is non-dominated and its objectives are the
memo's, an eval shard reproduces the campaign's numbers, a failing layout is reported
with its error instead of being dropped, and the exchange is a campaign setting that a
resume cannot change.
"""

import os
import signal
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

import helpers

CASES = "elcentro-1.0,kobe-1.0"
SECONDS = 3.0
RECORD_FILES = [
    "elcentro_1940_ns.txt",
    "hachinohe_1968_ns.txt",
    "northridge_1994_sylmar_360.txt",
    "kobe_1995_jma_ns.txt",
]
CAMPAIGN = ["--devices", "4", "--population", "6", "--generations", "3", "--seed", "5", "--no-criteria"]


@pytest.fixture(scope="module")
def records(tmp_path_factory) -> Path:
    """The benchmark records cut to their first SECONDS (same file names)."""
    d = tmp_path_factory.mktemp("records")
    for name in RECORD_FILES:
        src = helpers.SHARED_GROUND_MOTIONS / name
        if not src.is_file():
            pytest.fail(f"the ground-motion record {src} is missing (it belongs to ../shared/data)", pytrace=False)
        keep = [
            l
            for l in src.read_text().splitlines()
            if l.startswith("#") or (l.strip() and float(l.split()[0]) <= SECONDS)
        ]
        (d / name).write_text("\n".join(keep) + "\n")
    return d


def common(records, dist_dir):
    return ["--records", str(records), "--cases", CASES, "--fmus", str(dist_dir)]


def place(cosim, args, timeout=300):
    p = subprocess.run(
        [str(cosim), "place", *args], cwd=helpers.REPO_ROOT, capture_output=True, text=True, timeout=timeout
    )
    assert p.returncode == 0, f"cosim place {' '.join(args)}\n{p.stdout}\n{p.stderr}"
    return p


@pytest.fixture(scope="module")
def reference(cosim, dist_dir, records, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("threads1")
    place(cosim, ["run", "--out", str(out), "--overwrite", "--jobs", "1", *CAMPAIGN, *common(records, dist_dir)])
    return out


def files(d: Path) -> dict:
    return {n: (d / n).read_bytes() for n in ["state.txt", "fronts.csv", "front.csv", "picks.csv", "hypervolume.csv"]}


def parse_state(d: Path):
    members, memo, gen = [], {}, None
    for line in (d / "state.txt").read_text().splitlines():
        tag, _, rest = line.partition(" ")
        if tag == "generation":
            gen = int(rest)
        elif tag == "member":
            genes, a, b, c, _rank, _cd = rest.split()
            members.append((genes, tuple(bytes.fromhex(h) for h in (a, b, c))))
        elif tag == "memo":
            layout, outcome = rest.split(" ", 1)
            memo[layout] = outcome
    return gen, members, memo


def test_two_threads_and_dask_give_the_same_campaign(cosim, dist_dir, records, reference, tmp_path):
    two = tmp_path / "threads2"
    place(cosim, ["run", "--out", str(two), "--jobs", "2", *CAMPAIGN, *common(records, dist_dir)])
    dask = tmp_path / "dask2"
    p = place(
        cosim,
        [
            "run", "--out", str(dask), "--dask-local", "2", "--python", os.environ.get("COSIM_PYTHON", sys.executable),
            *CAMPAIGN, *common(records, dist_dir),
        ],
    )
    assert "dask: shard" in p.stderr, p.stderr
    ref = files(reference)
    assert files(two) == ref
    assert files(dask) == ref


def test_front_is_non_dominated_and_matches_the_memo(reference):
    gen, _, memo = parse_state(reference)
    assert gen == 3
    rows = (reference / "front.csv").read_text().splitlines()[1:]
    assert rows
    pts = []
    for r in rows:
        v = r.split(",")
        j = [float(x) for x in v[:3]]
        layout = ",".join(v[4:])
        assert sum(int(x) for x in v[4:]) == 4
        ok, *hexes = memo[layout].split()
        assert ok == "ok"
        assert [struct.unpack(">d", bytes.fromhex(x))[0] for x in hexes] == j
        pts.append(j)
    for a in pts:
        for b in pts:
            assert not (all(x <= y for x, y in zip(a, b)) and any(x < y for x, y in zip(a, b))), (a, b)
    # every generation's front is in fronts.csv, generation 0 to 3
    gens = {int(l.split(",")[0]) for l in (reference / "fronts.csv").read_text().splitlines()[1:]}
    assert gens == {0, 1, 2, 3}
    counters = [l for l in (reference / "state.txt").read_text().splitlines() if l.startswith("counters ")][0]
    requested, hits, evaluated, failed = map(int, counters.split()[1:])
    assert requested == 6 * 4 and hits + evaluated == requested and evaluated == len(memo)


def test_resume_after_kill_is_bit_identical(cosim, dist_dir, records, reference, tmp_path):
    out = tmp_path / "killed"
    args = ["run", "--out", str(out), "--jobs", "1", *CAMPAIGN, *common(records, dist_dir)]
    p = subprocess.Popen([str(cosim), "place", *args], cwd=helpers.REPO_ROOT,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    state = out / "state.txt"
    t0 = time.time()
    killed_at = None
    while time.time() - t0 < 120 and p.poll() is None:
        if state.is_file():
            gen = parse_state(out)[0]
            if gen is not None and gen >= 1:
                p.send_signal(signal.SIGKILL)
                killed_at = gen
                break
        time.sleep(0.02)
    p.wait()
    assert killed_at is not None and killed_at < 3, "the run ended before it could be killed"
    assert parse_state(out)[0] < 3
    # resumed on two threads: the worker count does not change the result either
    place(cosim, ["resume", "--out", str(out), "--jobs", "2", "--no-criteria", *common(records, dist_dir)])
    assert files(out) == files(reference)


def test_eval_shard_reproduces_the_memo_and_reports_failures(cosim, dist_dir, records, reference):
    _, _, memo = parse_state(reference)
    layout = next(iter(memo))
    empty = ",".join(["0"] * 20)
    p = place(cosim, ["eval", "--layouts", f"{layout};{empty}", *common(records, dist_dir)])
    lines = p.stdout.splitlines()
    assert lines[0] == f"{layout} {memo[layout]}"
    assert lines[1].startswith(f"{empty} failed ") and "no device" in lines[1]


# The cosim of the Dask workers in the worker-death test. Every shard leaves a line with its
# layouts; the first shard to start claims the victim role (mkdir is atomic), runs its
# evaluation and then never returns, so that it is certainly in flight when the test kills
# its worker, and the campaign can only finish if Dask runs that shard again.
WORKER_WRAPPER = """#!/bin/sh
log='{log}'
printf '%s\\n' "$*" > "$log/started-$$"
if mkdir "$log/victim" 2>/dev/null; then
    '{cosim}' "$@" > /dev/null &
    echo "$$ $PPID $!" > "$log/victim/pids.tmp"
    mv "$log/victim/pids.tmp" "$log/victim/pids"
    wait
    exec sleep 600
fi
exec '{cosim}' "$@"
"""


def parent_of(pid: int) -> int:
    """The parent process id of `pid` (from /proc/PID/stat; the name may hold spaces)."""
    stat = Path(f"/proc/{pid}/stat").read_text()
    return int(stat[stat.rindex(")") + 2 :].split()[1])


def test_dask_worker_killed_mid_shard_is_rerun(cosim, dist_dir, records, reference, tmp_path):
    log = tmp_path / "shards"
    log.mkdir()
    wrapper = tmp_path / "cosim-worker"
    wrapper.write_text(WORKER_WRAPPER.format(log=log, cosim=cosim))
    wrapper.chmod(0o755)
    out = tmp_path / "dask-killed"
    args = [
        "run", "--out", str(out), "--dask-local", "2", "--python", os.environ.get("COSIM_PYTHON", sys.executable),
        "--worker-cosim", str(wrapper), *CAMPAIGN, *common(records, dist_dir),
    ]
    with open(tmp_path / "stderr.txt", "w") as err:
        p = subprocess.Popen([str(cosim), "place", *args], cwd=helpers.REPO_ROOT, stdout=subprocess.DEVNULL, stderr=err)
    victim = log / "victim" / "pids"
    stray: list[int] = []
    try:
        deadline = time.monotonic() + 300
        while not victim.is_file():
            if p.poll() is not None:
                pytest.fail(f"the campaign ended (exit {p.returncode}) before any shard started:\n"
                            + (tmp_path / "stderr.txt").read_text())
            if time.monotonic() > deadline:
                pytest.fail("no Dask shard started within 300 s:\n" + (tmp_path / "stderr.txt").read_text())
            time.sleep(0.05)
        shell, worker, evaluation = map(int, victim.read_text().split())
        stray = [shell, evaluation]
        # the victim's parent is a worker process of this campaign's LocalCluster, started by
        # the driver (whose nannies live in it), itself started by cosim
        assert parent_of(parent_of(worker)) == p.pid, "the shard's parent is not a Dask worker of this campaign"
        os.kill(worker, signal.SIGKILL)
        rc = p.wait(timeout=600)
    finally:
        for pid in stray:  # the victim's shell and its evaluation, orphaned by the kill
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if p.poll() is None:
            p.kill()
            p.wait()
    stderr = (tmp_path / "stderr.txt").read_text()
    assert rc == 0, stderr
    # the killed shard ran twice (its layouts were evaluated again), every other shard once
    started = [f.read_text().strip() for f in log.glob("started-*")]
    layouts = [a.split(" --layouts ")[-1] for a in started]
    killed = (log / f"started-{shell}").read_text().strip().split(" --layouts ")[-1]
    assert layouts.count(killed) == 2, (killed, layouts)
    assert all(layouts.count(l) == 1 for l in layouts if l != killed)
    counters = [l for l in (out / "state.txt").read_text().splitlines() if l.startswith("counters ")][0]
    assert counters.split()[-1] == "0", f"failed evaluations after the worker's death: {counters}"
    assert files(out) == files(reference)


def refused_resume(cosim, out: Path, extra, records, dist_dir) -> str:
    """`cosim place resume` of `out` with the options `extra`, which must be refused and
    leave every file as it was; its stderr."""
    before = files(out)
    p = subprocess.run(
        [str(cosim), "place", "resume", "--out", str(out), *extra, "--no-criteria", *common(records, dist_dir)],
        cwd=helpers.REPO_ROOT, capture_output=True, text=True, timeout=300,
    )
    assert p.returncode != 0, p.stderr
    assert files(out) == before
    return p.stderr


def test_the_exchange_is_a_campaign_setting(cosim, dist_dir, records, reference, tmp_path):
    settings = [l for l in (reference / "state.txt").read_text().splitlines() if l.startswith("setting exchange ")]
    assert settings and settings[0].startswith("setting exchange iterated-gauss-seidel ("), settings
    # a resume with another exchange is refused (and changes nothing)
    err = refused_resume(cosim, reference, ["--algorithm", "gauss-seidel"], records, dist_dir)
    assert "exchange" in err and "gauss-seidel" in err, err


def test_a_resume_evaluates_in_the_campaigns_own_system(cosim, dist_dir, records, reference, tmp_path):
    """The kind (actuators or MR dampers) is the campaign's: a resume with another `--kind`
    is refused, and one without `--kind` evaluates in the system the state names. The
    second is checked on the reference campaign's state relabelled as an MR-damper campaign
    and continued by one generation: every layout evaluated in that generation has the
    objectives of a semi-active eval shard, not an active one."""
    err = refused_resume(cosim, reference, ["--kind", "semi-active"], records, dist_dir)
    assert "kind = active" in err and "kind = semi-active" in err, err
    semi = tmp_path / "semi"
    semi.mkdir()
    text = (reference / "state.txt").read_text()
    assert "setting kind active\n" in text
    (semi / "state.txt").write_text(text.replace("setting kind active\n", "setting kind semi-active\n"))
    (semi / "fronts").mkdir()
    for f in (reference / "fronts").iterdir():
        (semi / "fronts" / f.name).write_bytes(f.read_bytes())
    _, _, old_memo = parse_state(semi)
    place(cosim, ["resume", "--out", str(semi), "--generations", "4", "--jobs", "2", "--no-criteria",
                  *common(records, dist_dir)])
    gen, _, memo = parse_state(semi)
    new = [l for l in memo if l not in old_memo]
    assert gen == 4 and new, "the extra generation evaluated nothing new"
    for kind in ["semi-active", "active"]:
        shard = place(cosim, ["eval", "--kind", kind, "--layouts", ";".join(new), *common(records, dist_dir)])
        got = dict(l.split(" ", 1) for l in shard.stdout.splitlines())
        same = [got[l] == memo[l] for l in new]
        assert all(same) if kind == "semi-active" else not any(same), (kind, new)


def test_hypervolume_file_matches_an_independent_computation(reference):
    """hypervolume.csv: one row per generation, each the volume dominated by that
    generation's first front (fronts.csv) up to the reference point named in its header,
    recomputed here by inclusion-exclusion over the front's points."""
    from itertools import combinations

    lines = (reference / "hypervolume.csv").read_text().splitlines()
    assert lines[0].startswith("# reference point (J1, J2, J3) = (")
    r = [float(x) for x in lines[0].split("= (")[1].split(")")[0].split(",")]
    rows = [l.split(",") for l in lines[2:]]
    assert [int(x[0]) for x in rows] == [0, 1, 2, 3]
    fronts = {}
    for l in (reference / "fronts.csv").read_text().splitlines()[1:]:
        v = l.split(",")
        if v[4] == "ok":
            fronts.setdefault(int(v[0]), []).append([float(x) for x in v[1:4]])
    # the reference point bounds every front point
    assert all(p[k] < r[k] for f in fronts.values() for p in f for k in range(3))
    for g, n, hv, _change in rows:
        pts = fronts[int(g)]
        assert int(n) == len(pts)
        want = 0.0
        for m in range(1, len(pts) + 1):
            for sub in combinations(pts, m):
                vol = 1.0
                for k in range(3):
                    vol *= max(0.0, r[k] - max(p[k] for p in sub))
                want += vol if m % 2 else -vol
        assert abs(float(hv) - want) <= 1e-12 * max(1.0, want), (g, hv, want)


def test_the_normalisers_are_a_campaign_setting(cosim, dist_dir, records, reference, tmp_path):
    """The state records a fingerprint of the normalisers: a resume that would normalise by
    other values (here a normalisers file with El Centro 1.0's peak drift 1 % larger; in
    practice a file found from another working directory, or none) is refused, naming them.
    A state written before the setting existed is resumed, with a message."""
    lines = [l for l in (reference / "state.txt").read_text().splitlines() if l.startswith("setting normalisers ")]
    assert len(lines) == 1 and lines[0].startswith("setting normalisers fnv64:"), lines
    src = (helpers.REPO_ROOT / "results/uncontrolled/normalisers.csv").read_text().splitlines()
    row = next(k for k, l in enumerate(src) if l.startswith("El_Centro,elcentro_1940_ns.txt,1,"))
    cells = src[row].split(",")
    cells[4] = repr(float(cells[4]) * 1.01)
    src[row] = ",".join(cells)
    other = tmp_path / "normalisers.csv"
    other.write_text("\n".join(src) + "\n")
    err = refused_resume(cosim, reference, ["--normalisers", str(other)], records, dist_dir)
    assert "normalisers = fnv64:" in err, err
    # an eval shard (what a Dask worker runs, given the driver's fingerprint) refuses to
    # evaluate with other normalisers than the campaign's, and runs with its own
    key = lines[0].split()[-1]
    _, _, memo = parse_state(reference)
    layout = next(iter(memo))
    shard = place(cosim, ["eval", "--layouts", layout, "--expect-normalisers", key, *common(records, dist_dir)])
    assert shard.stdout.splitlines() == [f"{layout} {memo[layout]}"]
    p = subprocess.run([str(cosim), "place", "eval", "--layouts", layout, "--expect-normalisers", key,
                        "--normalisers", str(other), *common(records, dist_dir)],
                       cwd=helpers.REPO_ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode != 0 and "--expect-normalisers" in p.stderr and not p.stdout, p.stderr
    # an older state without the setting: resumed (one more generation), and from then on
    # the state records it
    old = tmp_path / "old"
    old.mkdir()
    text = (reference / "state.txt").read_text()
    (old / "state.txt").write_text(text.replace(lines[0] + "\n", ""))
    (old / "fronts").mkdir()
    for f in (reference / "fronts").iterdir():
        (old / "fronts" / f.name).write_bytes(f.read_bytes())
    p = place(cosim, ["resume", "--out", str(old), "--generations", "4", "--jobs", "2", "--no-criteria",
                      *common(records, dist_dir)])
    assert "does not record its normalisers" in p.stderr, p.stderr
    assert lines[0] in (old / "state.txt").read_text().splitlines()


def test_the_yield_scale_is_a_campaign_setting(cosim, dist_dir, records, reference, tmp_path):
    """`--yield-scale 1.4` (the frame of the thesis's uncontrolled table): the state records
    it, a resume without it or with another scale is refused naming it, a resume with it
    continues, and an eval shard with it (what a Dask worker runs) gives the campaign's own
    outcome of a layout. (That the scale reaches the frame: studies/tests/placement_assess.rs.)"""
    out = tmp_path / "yield"
    args = ["--devices", "4", "--population", "6", "--generations", "1", "--seed", "5", "--no-criteria"]
    place(cosim, ["run", "--out", str(out), "--jobs", "2", "--yield-scale", "1.4", *args, *common(records, dist_dir)])
    settings = [l for l in (out / "state.txt").read_text().splitlines() if l.startswith("setting ")]
    assert "setting yield_scale 1.4" in settings, settings
    assert not any(l.startswith("setting yield_scale") for l in (reference / "state.txt").read_text().splitlines())
    err = refused_resume(cosim, out, ["--generations", "2"], records, dist_dir)
    assert "yield_scale = 1.4" in err and "--yield-scale 1.4" in err, err
    err = refused_resume(cosim, out, ["--generations", "2", "--yield-scale", "1.5"], records, dist_dir)
    assert "yield_scale" in err, err
    # and a campaign of the benchmark frame refuses a resume on another
    err = refused_resume(cosim, reference, ["--yield-scale", "1.4"], records, dist_dir)
    assert "yield_scale = 1, this run has yield_scale = 1.4" in err, err
    place(cosim, ["resume", "--out", str(out), "--generations", "2", "--jobs", "2", "--yield-scale", "1.4",
                  "--no-criteria", *common(records, dist_dir)])
    _, _, memo = parse_state(out)
    layout = next(iter(memo))
    shard = place(cosim, ["eval", "--layouts", layout, "--yield-scale", "1.4", *common(records, dist_dir)])
    assert shard.stdout.splitlines() == [f"{layout} {memo[layout]}"]
