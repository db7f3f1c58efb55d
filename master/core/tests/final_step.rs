//! A stop time off the step grid (stop − t0 not a multiple of h): one shorter final step to
//! the stop time and a row there, for one FMU (`cosim run`, checked against fmpy in
//! tests/python/test_final_partial_step.py) and for systems, where every instance steps from
//! its own last communication point (step multiples included) to the stop time.
//!
//! The reference of the system rows is the single-FMU run over the same communication
//! points: instances without connections must give bit-identical values. The dampers start
//! from non-zero internal states (y0, z0, u0), so their outputs change in every step.
//! Release FMUs packed into a temporary folder (`cargo build --release` first).

use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::archive::TempDir;
use cosim_master::import::Fmu;
use cosim_master::observer::TimeSeries;
use cosim_master::pack::{pack_one, PackOptions};
use cosim_master::run::{Grid, RunOptions, Simulation};
use cosim_master::system::{SystemSpec, Value};
use std::path::PathBuf;

// The workspace's FMU list, which the `cosim` binary owns.
#[path = "../../cli/src/fmus.rs"]
mod fmus;
use fmus::FMUS as REGISTRY;

const STATES: [(&str, &str); 3] = [("y0", "0.01"), ("z0", "0.001"), ("u0", "5")];
const OUT: [&str; 3] = ["force", "u", "z"];

fn damper(dir: &TempDir) -> PathBuf {
    let o = PackOptions::new(dir.path().to_path_buf(), "release", None);
    let p = REGISTRY.iter().find(|p| p.id == "mr_damper").unwrap();
    assert!(
        o.cdylib_path(p).is_file(),
        "run `cargo build --release` first"
    );
    pack_one(p, &o).expect("pack + validate")
}

/// The rows of a single-FMU run (time first).
fn single(fmu: &std::path::Path, stop: f64, h: f64) -> Vec<Vec<f64>> {
    let f = Fmu::load(fmu).unwrap();
    let opts = RunOptions {
        start_time: 0.0,
        stop_time: stop,
        step: h,
        params: STATES
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect(),
        outputs: Some(OUT.iter().map(|s| s.to_string()).collect()),
        verbose: false,
    };
    let mut rows = Vec::new();
    let n = Simulation::new(&f, None, opts)
        .unwrap()
        .run(|r| {
            rows.push(r.to_vec());
            Ok(())
        })
        .unwrap();
    assert_eq!(n as usize + 1, rows.len());
    rows
}

#[test]
fn the_grid_adds_one_partial_step_only_off_the_grid() {
    let g = Grid::new(0.0, 0.01, 0.003);
    assert_eq!(g.full, 3);
    assert!((g.partial.unwrap() - 0.001).abs() < 1e-12);
    assert_eq!(g.steps(), 4);
    // on the grid (within fmpy's isclose): no partial step
    assert_eq!(Grid::new(0.0, 1.0, 0.1).partial, None);
    assert_eq!(Grid::new(0.0, 53.72, 0.005).partial, None);
    assert_eq!(Grid::new(0.0, 0.0, 0.1).steps(), 0);
    // a stop time before the first full step: one partial step only
    let g = Grid::new(0.0, 0.002, 0.003);
    assert_eq!((g.full, g.steps()), (0, 1));
}

#[test]
fn single_fmu_ends_with_a_row_at_the_stop_time() {
    let dir = TempDir::new("final-step").unwrap();
    let fmu = damper(&dir);
    let rows = single(&fmu, 0.01, 0.003);
    let t: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(t.len(), 5, "{t:?}");
    assert_eq!(t[4], 0.01, "the last row is at the stop time exactly");
    assert_eq!(t[3], 3.0 * 0.003);
    // the partial step moved the state on: the last row differs from the one before
    assert_ne!(rows[4][1], rows[3][1]);
}

#[test]
fn system_instances_step_from_their_last_point_to_the_stop_time() {
    let dir = TempDir::new("final-step-system").unwrap();
    let fmu = damper(&dir);
    let (stop, h) = (0.01, 0.003);
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let mut s = SystemSpec::new("partial");
        s.component("a", &fmu);
        s.component("b", &fmu).step_multiple = 2;
        for inst in ["a", "b"] {
            for (n, v) in STATES {
                s.param(inst, n, Value::Real(v.parse().unwrap()));
            }
        }
        s.experiment.stop = Some(stop);
        s.experiment.step = Some(h);
        let cfg = RunConfig::from_spec(&s).unwrap().algorithm(algorithm);
        let names: Vec<String> = ["a", "b"]
            .iter()
            .flat_map(|i| OUT.iter().map(move |v| format!("{i}.{v}")))
            .collect();
        let mut ts = TimeSeries::default();
        let stats = Execution::new(&s, cfg)
            .unwrap()
            .run(&names, &mut [&mut ts])
            .unwrap();
        assert_eq!(stats.steps, 4, "3 full base steps and the partial one");
        assert_eq!(ts.time.len(), 5);
        assert_eq!(*ts.time.last().unwrap(), stop);
        // a (multiple 1) at every row = the single run with h; b (multiple 2) at the stop
        // time = the single run with 2h (0 → 0.006, then 0.006 → 0.01)
        let ra = single(&fmu, stop, h);
        let rb = single(&fmu, stop, 2.0 * h);
        assert_eq!(rb.len(), 3);
        for (j, v) in OUT.iter().enumerate() {
            let a = ts.get(&format!("a.{v}")).unwrap();
            let ref_a: Vec<f64> = ra.iter().map(|r| r[j + 1]).collect();
            assert_eq!(a, ref_a.as_slice(), "{algorithm:?} a.{v}");
            let b = ts.get(&format!("b.{v}")).unwrap();
            assert_eq!(b[4], rb[2][j + 1], "{algorithm:?} b.{v} at the stop time");
            assert_eq!(b[2], rb[1][j + 1], "{algorithm:?} b.{v} at 2h");
        }
    }
}
