//! The packed modal identifier on the packed 20-storey frame: ground motion (El Centro 1940
//! N-S × 0.5, where the frame stays elastic, docs/monitoring.md) → building → modal
//! identifier (accelerometers on floors 2, 4, …, 20, its defaults, 0.03 m/s² RMS noise on
//! every channel), Jacobi exchange, h = 5 ms.
//! Without the studies' ambient prelude the RLS starts from zero at the record's start; once
//! the record has excited the frame for a memory or two, the identified f1 and f2 must be
//! the frame's elastic frequencies (the default `baseline_f`, equal to the building crate's
//! modal analysis) within the tolerances of the studies' test (±5 %, ±3 %) at most rows of
//! the record's strong part. Needs the packed FMUs in dist/ and the El Centro record in
//! `../shared/data/ground-motions`.

use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::observer::TimeSeries;
use cosim_master::system::{SystemSpec, Value};

mod common;
use common::{dist, root};

const F_ELASTIC: [f64; 2] = [0.26173, 0.75543];

#[test]
fn the_frames_first_two_frequencies_are_identified_through_the_fmus() {
    let rec = root().join("../shared/data/ground-motions/elcentro_1940_ns.txt");
    assert!(
        rec.is_file(),
        "El Centro record required at {}",
        rec.display()
    );
    let d = dist();
    let mut s = SystemSpec::new("frame_modal_identifier");
    s.component("gm", d.join("ground_motion.fmu"));
    s.component("bldg", d.join("building.fmu"));
    s.component("mi", d.join("modal_identifier.fmu"));
    s.param("gm", "record", Value::String(rec.display().to_string()));
    s.param("gm", "scale", Value::Real(0.5));
    // accelerometer noise on every channel, ground included
    s.param("mi", "noise_rms", Value::Real(0.03));
    s.param("mi", "ag_noise_rms", Value::Real(0.03));
    s.connect("gm.ag", "bldg.ag").unwrap();
    s.connect("gm.ag", "mi.ag").unwrap();
    for f in (2..=20).step_by(2) {
        s.connect(&format!("bldg.a[{f}]"), &format!("mi.a_meas[{f}]"))
            .unwrap();
    }
    s.experiment.stop = Some(40.0);
    s.experiment.step = Some(0.005);
    let names = [
        "mi.f_est[1]",
        "mi.f_est[2]",
        "mi.zeta_est[1]",
        "mi.identified[1]",
        "mi.identified[2]",
        "mi.updates",
    ];
    let cfg = RunConfig::from_spec(&s)
        .unwrap()
        .algorithm(Algorithm::Jacobi);
    let mut ts = TimeSeries::default();
    Execution::new(&s, cfg)
        .unwrap()
        .run(&names, &mut [&mut ts])
        .unwrap();
    assert_eq!(*ts.get("mi.updates").unwrap().last().unwrap(), 400.0);
    // rows of 20-40 s (the identifier has seen the record's strong part for > 10 s)
    let rows: Vec<usize> = (0..ts.time.len()).filter(|&k| ts.time[k] >= 20.0).collect();
    for (m, (tol, f0)) in [(0.05, F_ELASTIC[0]), (0.03, F_ELASTIC[1])]
        .into_iter()
        .enumerate()
    {
        let f = ts.get(&format!("mi.f_est[{}]", m + 1)).unwrap();
        let id = ts.get(&format!("mi.identified[{}]", m + 1)).unwrap();
        let found = rows.iter().filter(|&&k| id[k] != 0.0).count();
        let within = rows
            .iter()
            .filter(|&&k| id[k] != 0.0 && (f[k] / f0 - 1.0).abs() <= tol)
            .count();
        let worst = rows
            .iter()
            .filter(|&&k| id[k] != 0.0)
            .fold(0.0_f64, |w, &k| w.max((f[k] / f0 - 1.0).abs()));
        eprintln!(
            "f{}: identified at {found} of {} rows, {within} within ±{}% of {f0} Hz, worst {:.2}%",
            m + 1,
            rows.len(),
            100.0 * tol,
            100.0 * worst
        );
        assert!(
            found * 10 >= rows.len() * 9,
            "f{} identified too rarely",
            m + 1
        );
        assert!(within * 10 >= found * 9, "f{} off the elastic value", m + 1);
    }
}
