//! TSKInv through the monolithic reference on the ten benchmark cases with a given inverse
//! model: per case the force tracking ‖f − f_des‖/‖f_des‖ (f(t_{k+1}) against the demand
//! computed at t_k, every storey with devices) and J1–J6; then mean and worst.
//!
//!     cargo run --release -p cosim-studies --example tskinv_reference -- RECORDS MODEL.json
use cosim_studies::benchmark::systems::Variant;
use cosim_studies::benchmark::{ten_cases, Options};
use cosim_studies::reference::{run_observed, Settings};
use std::path::{Path, PathBuf};

fn main() -> Result<(), String> {
    let a: Vec<String> = std::env::args().collect();
    let [_, records, model] = &a[..] else {
        return Err("usage: tskinv_reference RECORDS_DIR MODEL.json".into());
    };
    let (records, model) = (PathBuf::from(records), PathBuf::from(model));
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let cases = ten_cases();
    let opts = Options {
        records: Some(records.clone()),
        cases: cases.clone(),
        jobs: 1,
        normalisers: Some(root.join("results/uncontrolled/normalisers.csv")),
        algorithm: Default::default(),
        progress: false,
    };
    let norms = cosim_studies::benchmark::normalisers(&opts, None)?;
    let mut s = Settings::new(0.005, 0.005, Some(records), root);
    s.tsk_inverse = model;
    let (mut tr, mut worst_j) = (Vec::new(), [0.0f64; 6]);
    for (c, n) in cases.iter().zip(&norms) {
        let (mut e2, mut d2) = (0.0, 0.0);
        let mut pending: Option<[f64; 20]> = None;
        let layout = s.layout;
        let (r, _) = run_observed(Variant::Controlled(5), c, &s, &mut |p, ctl| {
            if let Some(fd) = pending {
                for i in (0..20).filter(|&i| layout[i] > 0) {
                    e2 += (p.forces[i] - fd[i]).powi(2);
                    d2 += fd[i] * fd[i];
                }
            }
            pending = ctl.map(|c| c.outputs().f_des);
        })?;
        let j = r.criteria(n);
        for k in 0..6 {
            worst_j[k] = worst_j[k].max(j[k]);
        }
        let t = (e2 / d2).sqrt();
        println!(
            "{}: tracking {t:.3}, J1-J6 {:.3} {:.3} {:.3} {:.3} {:.3} {:.3}",
            c.id, j[0], j[1], j[2], j[3], j[4], j[5]
        );
        tr.push(t);
    }
    let mean = tr.iter().sum::<f64>() / tr.len() as f64;
    let max = tr.iter().copied().fold(0.0, f64::max);
    println!("tracking mean {mean:.3}, worst {max:.3}");
    println!(
        "J1-J6 worst {:.3} {:.3} {:.3} {:.3} {:.3} {:.3}",
        worst_j[0], worst_j[1], worst_j[2], worst_j[3], worst_j[4], worst_j[5]
    );
    Ok(())
}
