//! The uncontrolled benchmark: the ten cases, their J1–J17 normalisers (CSV), drift and
//! acceleration envelopes (PNG), the time-step convergence study and the speed figures.
//!
//! ```text
//! cargo run --release -p building --example uncontrolled -- \
//!     --records DIR --out results/uncontrolled [--convergence]
//! ```
//!
//! `--records DIR` (required) is the folder of the four record files (elcentro_1940_ns.txt,
//! hachinohe_1968_ns.txt, northridge_1994_sylmar_360.txt, kobe_1995_jma_ns.txt).
//!
//! Records are linearly interpolated to the analysis step h = 0.005 s and scaled by the
//! intensity; each case runs for the length of its record, from rest.

mod plot;

use building::{response, FloorResponse, Frame, Params, Settings, Simulator, Tracker};
use ground_motion::{Record, Units};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[path = "../common/mod.rs"]
mod common;
use common::arg;

struct Run {
    tracker: Tracker,
    sim: Simulator,
    wall: f64,
}

fn run(rec: &Record, scale: f64, h: f64) -> Result<Run, String> {
    let frame = Frame::benchmark(Params::default());
    let mut sim = Simulator::new(
        frame,
        Settings {
            dt: h,
            ..Settings::default()
        },
    )
    .map_err(|e| e.to_string())?;
    let ag = rec.resample(h, scale);
    let mut tracker = Tracker::new(sim.frame.elements.len());
    let t0 = Instant::now();
    sim.initialize_mut(ag[0], &[0.0; 20]);
    for (k, &g) in ag.iter().enumerate().skip(1) {
        sim.step_mut(g, &[0.0; 20])
            .map_err(|e| format!("step {k}: {e}"))?;
        let r = FloorResponse::of(&sim);
        tracker.update(&sim, &r, h);
    }
    Ok(Run {
        tracker,
        sim,
        wall: t0.elapsed().as_secs_f64(),
    })
}

fn commit() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let Some(records) = arg(&args, "--records").map(PathBuf::from) else {
        return Err(
            "--records DIR is required: the folder of the ten benchmark records \
             (elcentro_1940_ns.txt, hachinohe_1968_ns.txt, northridge_1994_sylmar_360.txt, \
             kobe_1995_jma_ns.txt); the normalisers are per record, so there is no synthetic \
             default"
                .into(),
        );
    };
    if !records.is_dir() {
        return Err(format!("--records {}: not a folder", records.display()));
    }
    let out = PathBuf::from(arg(&args, "--out").unwrap_or("results/uncontrolled".into()));
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let h = 0.005;
    let p = Params::default();
    let mut csv = String::new();
    writeln!(
        csv,
        "# Uncontrolled responses of the 20-storey benchmark frame: the normalisers of J1-J17."
    )
    .unwrap();
    writeln!(csv, "# made by: cargo run --release -p building --example uncontrolled -- --records DIR --out {} (DIR: the folder of the four record files named below)", out.display()).unwrap();
    writeln!(csv, "# commit {} ; Newmark average acceleration h = {h} s, Newton iterations rtol 1e-10 ; records linearly interpolated to h, run for the record length from rest", commit()).unwrap();
    writeln!(csv, "# parameters: E = {:.0} GPa, Fy columns {:.0} MPa, beams {:.0} MPa, post-yield ratio {}, hinge length {} x depth, Rayleigh {} % at modes {} and {}, P-Delta {}", p.e / 1e9, p.fy_column / 1e6, p.fy_beam / 1e6, p.post_yield_ratio, p.hinge_length_factor, p.damping_ratio * 100.0, p.damping_modes.0, p.damping_modes.1, p.p_delta).unwrap();
    writeln!(csv, "# one N-S frame (half the seismic mass); units SI; rms = sqrt(mean over the record of q^2); definitions in docs/building.md").unwrap();
    writeln!(csv, "case,record,scale,pga_m_s2,peak_drift_ratio,peak_accel_m_s2,peak_base_shear_N,peak_disp_m,peak_vel_m_s,rms_drift_ratio,rms_accel_m_s2,rms_base_shear_N,peak_ductility,rms_ductility,hysteretic_energy_J,energy_norm_m,plastic_connections,input_energy_J,energy_balance_error,wall_s").unwrap();
    let mut drift_series = Vec::new();
    let mut accel_series = Vec::new();
    for (k, (name, file, scale)) in building::cases::ten_cases().iter().enumerate() {
        let rec = Record::read(records.join(file), Units::Auto).map_err(|e| e.to_string())?;
        let r = run(&rec, *scale, h)?;
        let t = &r.tracker;
        let s = &r.sim;
        eprintln!(
            "[{:2}/10] {name} x{scale}: drift {:.4} %, accel {:.2} m/s2, base shear {:.0} kN, ductility {:.2}, plastic ends {}, {:.2} s wall ({:.0}x real time)",
            k + 1, 100.0 * t.peak_drift_ratio, t.peak_accel, t.peak_base_shear / 1e3, t.peak_ductility(),
            response::plastic_connections(s), r.wall, rec.end_time() / r.wall
        );
        writeln!(
            csv,
            "{},{file},{scale},{:.4},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{},{:.6e},{:.2e},{:.3}",
            name.replace(' ', "_"), scale * rec.pga(), t.peak_drift_ratio, t.peak_accel, t.peak_base_shear, t.peak_disp, t.peak_vel,
            t.rms_drift_ratio(), t.rms_accel(), t.rms_base_shear(), t.peak_ductility(), t.rms_ductility(),
            response::hysteretic_energy(s), response::energy_norm(s), response::plastic_connections(s),
            s.energies.input_ground, s.energies.relative_error(), r.wall
        ).unwrap();
        let label = format!("{name} x{scale}");
        drift_series.push(plot::Series {
            label: label.clone(),
            values: t.drift_envelope.iter().map(|d| 100.0 * d).collect(),
        });
        accel_series.push(plot::Series {
            label,
            values: t.accel_envelope.to_vec(),
        });
    }
    std::fs::write(out.join("normalisers.csv"), csv).map_err(|e| e.to_string())?;
    plot::envelopes(
        &out.join("drift_envelope.png"),
        "Uncontrolled peak interstorey drift ratio",
        "peak drift ratio [%]",
        &drift_series,
    )?;
    plot::envelopes(
        &out.join("accel_envelope.png"),
        "Uncontrolled peak absolute floor acceleration",
        "peak acceleration [m/s2]",
        &accel_series,
    )?;
    eprintln!("wrote {}", out.join("normalisers.csv").display());
    if args.iter().any(|a| a == "--convergence") {
        convergence(&records, &out)?;
    }
    speed(&records)?;
    Ok(())
}

/// Peak drift ratios of El Centro 1.0 and Kobe 1.0 at h = 0.005, 0.0025, 0.001 s.
fn convergence(records: &Path, out: &Path) -> Result<(), String> {
    let mut csv = String::from("# Time-step convergence of the uncontrolled peak storey drift ratios (made by the uncontrolled example with --convergence)\n");
    writeln!(
        csv,
        "# commit {}; relative differences are to the h = 0.001 s run",
        commit()
    )
    .unwrap();
    csv.push_str(
        "record,scale,h_s,peak_drift_ratio,rel_diff_peak,max_rel_diff_envelope,peak_ductility\n",
    );
    for file in ["elcentro_1940_ns.txt", "kobe_1995_jma_ns.txt"] {
        let rec = Record::read(records.join(file), Units::Auto).map_err(|e| e.to_string())?;
        let runs: Vec<(f64, Run)> = [0.005, 0.0025, 0.001]
            .into_iter()
            .map(|h| run(&rec, 1.0, h).map(|r| (h, r)))
            .collect::<Result<_, _>>()?;
        let reference = &runs[2].1.tracker;
        for (h, r) in &runs {
            let t = &r.tracker;
            let env = t
                .drift_envelope
                .iter()
                .zip(&reference.drift_envelope)
                .map(|(a, b)| (a / b - 1.0).abs())
                .fold(0.0, f64::max);
            let d = t.peak_drift_ratio / reference.peak_drift_ratio - 1.0;
            eprintln!("convergence {file} h = {h}: peak drift {:.5} % ({:+.3} %), envelope max diff {:.3} %", 100.0 * t.peak_drift_ratio, 100.0 * d, 100.0 * env);
            writeln!(
                csv,
                "{file},1.0,{h},{:.6e},{:.3e},{:.3e},{:.4}",
                t.peak_drift_ratio,
                d,
                env,
                t.peak_ductility()
            )
            .unwrap();
        }
    }
    std::fs::write(out.join("dt_convergence.csv"), csv).map_err(|e| e.to_string())
}

/// Wall time, real-time factor and cost split of El Centro 1.0 (best of 3 runs).
fn speed(records: &Path) -> Result<(), String> {
    let rec = Record::read(records.join("elcentro_1940_ns.txt"), Units::Auto)
        .map_err(|e| e.to_string())?;
    let best = (0..3)
        .map(|_| run(&rec, 1.0, 0.005))
        .collect::<Result<Vec<_>, _>>()?
        .into_iter()
        .min_by(|a, b| a.wall.total_cmp(&b.wall))
        .unwrap();
    let s = best.sim.stats;
    let per = |d: std::time::Duration| d.as_secs_f64() * 1e6 / s.steps as f64;
    eprintln!(
        "speed: El Centro 1.0 ({:.2} s record, h = 0.005 s, {} steps): wall {:.3} s, {:.0}x real time, {:.1} us/step; \
         iterations/step {:.3}, factorisations {}; per step: assembly {:.1} us, factorisation {:.1} us, solves {:.1} us, rest (outputs, trackers, energies) {:.1} us",
        rec.end_time(), s.steps, best.wall, rec.end_time() / best.wall, best.wall * 1e6 / s.steps as f64,
        s.iterations as f64 / s.steps as f64, s.factorisations, per(s.assembly), per(s.factorisation), per(s.solve),
        best.wall * 1e6 / s.steps as f64 - per(s.assembly) - per(s.factorisation) - per(s.solve)
    );
    Ok(())
}
