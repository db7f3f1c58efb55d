//! `cosim run … | head`: a reader that closes the pipe after a few rows is no error. The run
//! ends with status 0 and no "Broken pipe" message, for one FMU and for a system. Needs the
//! packed FMUs in dist/.

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

mod common;
use common::{dist, root};

/// Spawn `cosim ARGS` with stdout piped, read two lines, close the pipe: (status ok, stderr).
fn close_after_two_rows(args: &[&std::ffi::OsStr]) -> (bool, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let out = child.stdout.take().unwrap();
    let mut lines = BufReader::new(out).lines();
    let head: Vec<String> = lines.by_ref().take(2).map(Result::unwrap).collect();
    assert_eq!(head.len(), 2, "two CSV rows before the pipe closes");
    assert!(
        head[0].starts_with("\"time\"") || head[0].starts_with("time"),
        "{head:?}"
    );
    drop(lines);
    let o = child.wait_with_output().unwrap();
    (
        o.status.success(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn one_fmu_to_a_closed_pipe_ends_quietly() {
    let fmu = dist().join("shear_building.fmu");
    let (ok, err) = close_after_two_rows(&[
        "run".as_ref(),
        fmu.as_os_str(),
        "--stop-time".as_ref(),
        "200".as_ref(),
        "--step".as_ref(),
        "0.01".as_ref(),
    ]);
    assert!(ok, "{err}");
    assert!(!err.to_lowercase().contains("broken pipe"), "{err}");
}

#[test]
fn a_system_to_a_closed_pipe_ends_quietly() {
    dist();
    let system = root().join("examples/ssp/gm_shear");
    let (ok, err) = close_after_two_rows(&[
        "run".as_ref(),
        system.as_os_str(),
        "--quiet".as_ref(),
        "--stop-time".as_ref(),
        "20".as_ref(),
    ]);
    assert!(ok, "{err}");
    assert!(!err.to_lowercase().contains("broken pipe"), "{err}");
}
