//! Speed of the frame under time-varying device forces (the situation of active control):
//! the same per-step split as the `uncontrolled` example, with storey forces from a
//! velocity feedback `f_i = clamp(c · dv_i, ±f_max)` on the previous step's response (as
//! a controller FMU sees it in a co-simulation), `dv_i = v_i − v_{i−1}`.
//!
//! ```text
//! cargo run --release -p building --example controlled -- --records DIR [--c 2e7] [--fmax 1e6]
//! ```
//!
//! `--records DIR`: the folder of the four record files (the ten cases of the `uncontrolled`
//! example; `--el-centro`: El Centro 1.0 only, best of `--repeat` runs, default 3;
//! `--only`: the given c alone, without the c = 0 run).
//! Prints, for c = 0 and the given c, the wall time per step, Newton iterations per step,
//! tangent refactorisations, the split into assembly / factorisation / solves / rest and a
//! hash of every step's floor response and running criteria (to compare runs bit for bit).

use building::{FloorResponse, Frame, Params, Settings, Simulator, Tracker};
use ground_motion::{Record, Units};
use std::path::PathBuf;
use std::time::Instant;

#[path = "../common/mod.rs"]
mod common;
use common::{arg, num};

struct Run {
    sim: Simulator,
    wall: f64,
    hash: u64,
    peak_drift: f64,
}

/// FNV-1a over the bits of each value.
fn fnv(h: &mut u64, xs: &[f64]) {
    for x in xs {
        for b in x.to_bits().to_le_bytes() {
            *h ^= b as u64;
            *h = h.wrapping_mul(0x100_0000_01b3);
        }
    }
}

fn run(ag: &[f64], c: f64, fmax: f64, h: f64) -> Result<Run, String> {
    let frame = Frame::benchmark(Params::default());
    let mut sim = Simulator::new(
        frame,
        Settings {
            dt: h,
            ..Settings::default()
        },
    )
    .map_err(|e| e.to_string())?;
    let mut tracker = Tracker::new(sim.frame.elements.len());
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let t0 = Instant::now();
    let mut f = [0.0; 20];
    sim.initialize_mut(ag[0], &f);
    let mut r = FloorResponse::of(&sim);
    for (k, &g) in ag.iter().enumerate().skip(1) {
        for (fi, dv) in f.iter_mut().zip(&r.dv) {
            *fi = (c * dv).clamp(-fmax, fmax);
        }
        sim.step_mut(g, &f).map_err(|e| format!("step {k}: {e}"))?;
        r = FloorResponse::of(&sim);
        tracker.update(&sim, &r, h);
        fnv(&mut hash, &r.a);
        fnv(&mut hash, &r.x);
        fnv(&mut hash, &r.v);
        let t = &tracker;
        fnv(
            &mut hash,
            &[
                t.peak_drift_ratio,
                t.peak_accel,
                t.rms_drift_ratio(),
                t.rms_accel(),
                t.rms_base_shear(),
                t.peak_ductility(),
                t.rms_ductility(),
            ],
        );
    }
    let wall = t0.elapsed().as_secs_f64();
    fnv(
        &mut hash,
        &[sim.energies.hysteretic, sim.energies.input_devices],
    );
    Ok(Run {
        sim,
        wall,
        hash,
        peak_drift: tracker.peak_drift_ratio,
    })
}

fn report(case: &str, c: f64, fmax: f64, best: &Run) {
    let s = best.sim.stats;
    let steps = s.steps as f64;
    let per = |d: std::time::Duration| d.as_secs_f64() * 1e6 / steps;
    let total = best.wall * 1e6 / steps;
    eprintln!(
        "{case}, c = {c:.1e} N s/m, |f| <= {fmax:.0} N: {total:.1} us/step; iterations/step {:.3}, \
         factorisations {}; per step: assembly {:.1} us, factorisation {:.1} us, solves {:.1} us, rest {:.1} us; \
         peak drift {:.4} %, device energy {:.3e} J, hash {:016x}",
        s.iterations as f64 / steps,
        s.factorisations,
        per(s.assembly),
        per(s.factorisation),
        per(s.solve),
        total - per(s.assembly) - per(s.factorisation) - per(s.solve),
        100.0 * best.peak_drift,
        best.sim.energies.input_devices,
        best.hash
    );
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let records = arg(&args, "--records")
        .map(PathBuf::from)
        .ok_or("--records DIR is required: the folder holding elcentro_1940_ns.txt")?;
    let c = num(&args, "--c", 2e7)?;
    let fmax = num(&args, "--fmax", 1e6)?;
    let h = 0.005;
    let cases = building::cases::ten_cases();
    let only_el_centro = args.iter().any(|a| a == "--el-centro");
    let repeat = num(&args, "--repeat", if only_el_centro { 3.0 } else { 1.0 })?.max(1.0) as usize;
    for (name, file, scale) in cases {
        if only_el_centro && !(file == "elcentro_1940_ns.txt" && scale == 1.0) {
            continue;
        }
        let rec = Record::read(records.join(file), Units::Auto).map_err(|e| e.to_string())?;
        let ag = rec.resample(h, scale);
        let gains: &[f64] = if c == 0.0 || args.iter().any(|a| a == "--only") {
            &[c]
        } else {
            &[0.0, c]
        };
        for &c in gains {
            let best = (0..repeat)
                .map(|_| run(&ag, c, fmax, h))
                .collect::<Result<Vec<_>, _>>()?
                .into_iter()
                .min_by(|a, b| a.wall.total_cmp(&b.wall))
                .ok_or("no run")?;
            report(&format!("{name} x{scale}"), c, fmax, &best);
        }
    }
    Ok(())
}
