//! The real mr_damper FMU packed, validated, loaded and run through the importer and the
//! `cosim` binary. Requires `target/release/libmr_damper_fmu.so` (`cargo build --release`
//! first, as the README's test command does); fails, never skips, when it is missing.

use cosim_master::archive::TempDir;
use cosim_master::import::Fmu;
use cosim_master::io::InputTable;
use cosim_master::pack::{pack_one, PackOptions};
use cosim_master::run::{RunOptions, Simulation};
use std::path::PathBuf;
use std::process::Command;

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

fn packed(dir: &TempDir) -> PathBuf {
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    let p = &REGISTRY[0];
    assert!(
        o.cdylib_path(p).is_file(),
        "{} is missing: run `cargo build --release` first",
        o.cdylib_path(p).display()
    );
    pack_one(p, &o).expect("pack + validate")
}

#[test]
fn pack_validate_and_run_through_the_importer() {
    let dir = TempDir::new("e2e").unwrap();
    let fmu_path = packed(&dir);
    let fmu = Fmu::load(&fmu_path).unwrap();
    let table = InputTable::parse_csv(
        "time,x,v,voltage\n0,0,0,0\n1,0.01,0.02,0\n1,0.01,0.02,5\n2,0.02,0.02,5\n",
    )
    .unwrap();
    let opts = RunOptions {
        start_time: 0.0,
        stop_time: 2.0,
        step: 0.01,
        params: vec![("n_devices".into(), "2".into())],
        outputs: Some(vec!["force".into(), "power".into()]),
        verbose: false,
    };
    let sim = Simulation::new(&fmu, Some(&table), opts).unwrap();
    assert_eq!(sim.columns(), ["time", "force", "power"]);
    let mut rows = Vec::new();
    let steps = sim
        .run(|r| {
            rows.push(r.to_vec());
            Ok(())
        })
        .unwrap();
    assert_eq!(steps, 200);
    assert_eq!(rows.len(), 201, "a row at t0 and one per step");
    for (k, r) in rows.iter().enumerate() {
        assert!((r[0] - k as f64 * 0.01).abs() < 1e-12, "time of row {k}");
        assert!(r[1].is_finite() && r[2].is_finite());
    }
    // 5 V from t = 1 s on gives a much larger force than 0 V at the same speed.
    assert!(
        rows[200][1].abs() > 2.0 * rows[99][1].abs(),
        "{:?} vs {:?}",
        rows[200],
        rows[99]
    );
    // Two instances of one FMU at once, and an unknown parameter is refused by name.
    let bad = RunOptions {
        start_time: 0.0,
        stop_time: 0.1,
        step: 0.01,
        params: vec![("nope".into(), "1".into())],
        outputs: None,
        verbose: false,
    };
    let e = Simulation::new(&fmu, None, bad).err().unwrap().to_string();
    assert!(e.contains("nope"), "{e}");
}

#[test]
fn cosim_run_writes_fmpy_csv_and_validate_exit_codes() {
    let dir = TempDir::new("e2e-cli").unwrap();
    let fmu = packed(&dir);
    let input = dir.path().join("in.csv");
    std::fs::write(
        &input,
        "\"time\",\"x\",\"v\",\"voltage\"\n0,0,0.1,2\n1,0.1,0.1,2\n",
    )
    .unwrap();
    let out = dir.path().join("out.csv");
    let cosim = env!("CARGO_BIN_EXE_cosim");
    let st = Command::new(cosim)
        .args([
            "run",
            fmu.to_str().unwrap(),
            "--input",
            input.to_str().unwrap(),
            "--stop-time",
            "0.5",
            "--step",
            "0.1",
        ])
        .args([
            "--param",
            "model=1",
            "--output",
            out.to_str().unwrap(),
            "--outputs",
            "force,u",
        ])
        .status()
        .unwrap();
    assert!(st.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "\"time\",\"force\",\"u\"");
    assert_eq!(lines.len(), 7);
    let times: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    // t_k = t0 + k·h, written with round-trip precision (3 × 0.1 is 0.30000000000000004).
    assert_eq!(
        times,
        ["0.0", "0.1", "0.2", "0.30000000000000004", "0.4", "0.5"]
    );
    let ok = Command::new(cosim)
        .args(["validate", fmu.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stdout)
    );
    // A broken FMU: no binary → non-zero exit and the problem named.
    let broken = dir.path().join("broken.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&broken).unwrap());
    z.start_file(
        "modelDescription.xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    std::io::Write::write_all(&mut z, include_bytes!("../../core/tests/fixtures/good.xml"))
        .unwrap();
    z.finish().unwrap();
    let bad = Command::new(cosim)
        .args(["validate", broken.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(
        String::from_utf8_lossy(&bad.stdout).contains("binaries/linux64/mr_damper.so is missing")
    );
}
