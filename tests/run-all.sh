#!/usr/bin/env bash
# The project's test command (see README.md):   bash tests/run-all.sh
#
# Stages, in order:
#   1. libclang      install the Debian package libclang-dev where it is missing (apt-get, as
#                    root; a no-op when present): bindgen needs it to build `fmi-sys`, a
#                    dependency of the rust-fmi host test (tests/rust-fmi-host)
#   2. python venv   create .venv if missing, install tests/python/requirements.txt
#   3. cargo fetch   cargo fetch --locked   (every crate of Cargo.lock, for every platform:
#                    the dependency-rule test reads `cargo metadata --offline`, which needs
#                    them all, while a build downloads only the host's)
#   3b. cargo build  cargo build --release --workspace
#   4. pack          target/release/cosim pack --out dist   (packs and validates every FMU;
#                    dist/ is emptied first, and the stage checks that mr_damper.fmu was written)
#   5. fmt           cargo fmt --all --check   (rustfmt.toml)
#   6. clippy        cargo clippy --release --workspace --all-targets -- -D warnings
#                    (the workspace lints of Cargo.toml, every warning an error)
#   7. doc           cargo doc --workspace --no-deps with RUSTDOCFLAGS=-D warnings
#   8. cargo test    cargo test --release --workspace --no-fail-fast
#   9. pytest        cross-tool tests in tests/python (fmpy, libcosimpy, fmutool, pythonfmu)
#
# Stages 1-4 (with 3b) are prerequisites: if one fails the run stops. Stages 5-9 all run, and the
# script exits non-zero if any failed. pytest's "no tests collected" (exit 5) is a failure,
# and so is a skipped test (tests/python/conftest.py turns skips into failures).
#
# Environment: PYTHON (default python3, must be 3.11+ built with a shared libpython, as pyenv
# and Debian builds are) picks the interpreter for .venv; extra arguments are passed to pytest.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
PYTHON=${PYTHON:-python3}
VENV=$ROOT/.venv
REQ=$ROOT/tests/python/requirements.txt
export PIP_DISABLE_PIP_VERSION_CHECK=1
export PYTHONDONTWRITEBYTECODE=1

RUN_START=$(date +%s)
STAGE_NAMES=()
STAGE_RESULTS=()
STAGE_TIMES=()
STAGE_NOTES=()
FAILED=0
LOGDIR=$(mktemp -d "${TMPDIR:-/tmp}/run-all.XXXXXX")
trap 'rm -rf "$LOGDIR"' EXIT

# A one-line count of the tests a stage ran, read from its log (empty if it ran no tests).
stage_note() {
    local log=$1
    if grep -q '^test result: ' "$log"; then
        # cargo test: add up the "test result: ok. N passed; M failed; K ignored" lines
        grep '^test result: ' "$log" | awk '{
            for (i = 1; i <= NF; i++) {
                if ($(i) ~ /^passed;/) p += $(i-1)
                if ($(i) ~ /^failed;/) f += $(i-1)
                if ($(i) ~ /^ignored;/) g += $(i-1)
            }
        } END { printf "Rust tests: %d ok, %d failing, %d ignored", p, f, g }'
    elif grep -qE '^=+ .* in [0-9.]+s' "$log"; then
        # pytest: its closing line
        grep -E '^=+ .* in [0-9.]+s' "$log" | tail -1 | sed -E 's/^=+ //; s/ =+$//'
    fi
}

print_summary() {
    local total=$(( $(date +%s) - RUN_START ))
    echo
    echo "================================ run-all summary ================================"
    local i
    for i in "${!STAGE_NAMES[@]}"; do
        printf '  %-5s %-14s %5d s   %s\n' "${STAGE_RESULTS[$i]}" "${STAGE_NAMES[$i]}" "${STAGE_TIMES[$i]}" "${STAGE_NOTES[$i]}"
    done
    printf '  total %d min %02d s\n' $(( total / 60 )) $(( total % 60 ))
    if [ "$FAILED" -eq 0 ]; then
        echo "  RESULT: every stage passed"
    else
        echo "  RESULT: FAILURE (see the stages marked FAIL above)"
    fi
    echo "================================================================================="
}

# stage NAME COMMAND... : run one stage, record its result and time; never exits by itself.
# Note: a command run here is in a `||` context, where `set -e` does not apply, so the
# multi-command stage functions below check every step themselves (`|| return 1`).
stage() {
    local name=$1; shift
    echo
    echo "---------------------------------------------------------------------------------"
    echo ">>> [$name] $*"
    echo "---------------------------------------------------------------------------------"
    local t0 rc=0 log
    log=$LOGDIR/stage-${#STAGE_NAMES[@]}.log
    t0=$(date +%s)
    # the output goes to the terminal and to a log that the summary reads counts from
    "$@" 2>&1 | tee "$log"
    rc=${PIPESTATUS[0]}
    STAGE_NAMES+=("$name")
    STAGE_TIMES+=($(( $(date +%s) - t0 )))
    STAGE_NOTES+=("$(stage_note "$log")")
    if [ "$rc" -eq 0 ]; then
        STAGE_RESULTS+=("PASS")
    else
        STAGE_RESULTS+=("FAIL")
        FAILED=1
        echo ">>> [$name] failed with exit code $rc"
    fi
    return "$rc"
}

# A prerequisite stage: on failure print the summary and stop.
required() {
    if ! stage "$@"; then
        print_summary
        exit 1
    fi
}

# libclang for bindgen. Present: the Debian package libclang-dev is installed, or (no dpkg) the
# dynamic linker knows a libclang.so. Missing: apt-get install it as root, else fail with the
# command to run.
have_libclang() {
    if command -v dpkg-query >/dev/null; then
        dpkg-query -W -f='${Status}' libclang-dev 2>/dev/null | grep -q '^install ok installed$'
    else
        ldconfig -p 2>/dev/null | grep -qE 'libclang(-[0-9.]+)?\.so'
    fi
}

setup_libclang() {
    if have_libclang; then
        echo "libclang: present"
        return 0
    fi
    if ! command -v apt-get >/dev/null; then
        echo "error: libclang (for bindgen) is missing and there is no apt-get: install libclang with your package manager" >&2
        return 1
    fi
    if [ "$(id -u)" -ne 0 ]; then
        echo "error: libclang-dev is missing; install it as root: apt-get install -y libclang-dev" >&2
        return 1
    fi
    echo "installing libclang-dev"
    DEBIAN_FRONTEND=noninteractive apt-get update -qq || return 1
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev || return 1
    if ! have_libclang; then
        echo "error: apt-get install libclang-dev ran but libclang-dev is still not installed" >&2
        return 1
    fi
    echo "libclang: installed"
}

setup_venv() {
    if ! "$PYTHON" -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else 1)'; then
        echo "error: $PYTHON is not Python 3.11 or newer" >&2
        return 1
    fi
    if [ ! -x "$VENV/bin/python" ]; then
        echo "creating $VENV"
        "$PYTHON" -m venv "$VENV" || return 1
    fi
    # Reinstall only when requirements.txt changed since the last successful install.
    local stamp=$VENV/.requirements.sha256 want have=""
    want=$(sha256sum "$REQ" | cut -d' ' -f1)
    [ -f "$stamp" ] && have=$(cat "$stamp")
    if [ "$want" != "$have" ]; then
        "$VENV/bin/python" -m pip install --quiet -r "$REQ" || return 1
        echo "$want" > "$stamp" || return 1
    fi
    "$VENV/bin/python" -m pip freeze | grep -i -E '^(fmpy|libcosimpy|fmu.manipulation.toolbox|pythonfmu|numpy|scipy|pytest)=' || true
}

pack_fmus() {
    # Start from an empty dist/ so that no stale FMU from an earlier build is ever tested.
    rm -rf "$ROOT/dist" || return 1
    "$ROOT/target/release/cosim" pack --out "$ROOT/dist" || return 1
    if [ ! -f "$ROOT/dist/mr_damper.fmu" ]; then
        echo "error: cosim pack exited 0 but wrote no dist/mr_damper.fmu" >&2
        return 1
    fi
    ls -l "$ROOT"/dist/*.fmu
}

run_pytest() {
    # -p no:cacheprovider: no .pytest_cache, no "last failed" reordering between runs.
    "$VENV/bin/python" -m pytest "$ROOT/tests/python" -v -p no:cacheprovider "$@"
}

echo "run-all: repository $ROOT (CI=${CI:-false})"
command -v cargo >/dev/null || { echo "error: cargo not found (install Rust)" >&2; exit 1; }

required "libclang"     setup_libclang
required "python venv" setup_venv
required "cargo fetch"  cargo fetch --locked
required "cargo build"  cargo build --release --workspace
required "pack"         pack_fmus
stage    "fmt"          cargo fmt --all --check || true
stage    "clippy"       cargo clippy --release --workspace --all-targets -- -D warnings || true
stage    "doc"          env RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps || true
stage    "cargo test"   cargo test --release --workspace --no-fail-fast || true
stage    "pytest"       run_pytest "$@" || true

print_summary
exit "$FAILED"
