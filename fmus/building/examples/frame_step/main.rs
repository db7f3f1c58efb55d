//! Cost of one frame step (`Simulator::step_mut`) and a hash of the whole state after every
//! step, to compare two builds bit for bit.
//!
//! ```text
//! cargo run --release -p building --example frame_step -- --records DIR [--cases all|quick|elcentro]
//!     [--repeat 5] [--c 2e7] [--fmax 1e6] [--dump FILE]
//! cargo run --release -p building --example frame_step -- --solve
//! ```
//!
//! For each case (record × scale, the ten benchmark cases; `quick`: the four records at scale
//! 1.0; `elcentro`: El Centro 1.0 alone, for `valgrind --tool=callgrind`) and for c = 0 and c = `--c`: the storey forces are the velocity feedback
//! `f_i = clamp(c · dv_i, ±f_max)` on the previous step's response (as in the `controlled`
//! example). Prints the best-of-`--repeat` wall time per `step_mut` call (the loop does
//! nothing else while timed: the hash is taken in a separate, untimed run), Newton
//! iterations and refactorisations, and an FNV-1a hash over the bits of u, v, a, every
//! element's deformations, axial force, hinge moments, plastic rotations and active set, and
//! the six energies, after every step. `--dump FILE` writes the floor displacement and
//! absolute acceleration histories and the final state (text, `{:e}` round trip) for a
//! tolerance comparison when hashes differ. `--solve` times the banded Cholesky solve of the
//! step's matrix `K_0 + (4/h²) M` alone (best of 5 × 20,000 solves), the part of a step whose
//! time is set by the chains of dependent subtractions in its row sums rather than by its
//! instruction count.

use building::{FloorResponse, Frame, Params, Settings, Simulator};
use ground_motion::{Record, Units};
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

#[path = "../common/mod.rs"]
mod common;
use common::{arg, num};

/// FNV-1a over the bits of each value.
fn fnv(h: &mut u64, xs: &[f64]) {
    for x in xs {
        for b in x.to_bits().to_le_bytes() {
            *h ^= b as u64;
            *h = h.wrapping_mul(0x100_0000_01b3);
        }
    }
}

fn state_hash(h: &mut u64, sim: &Simulator) {
    fnv(h, &sim.u);
    fnv(h, &sim.v);
    fnv(h, &sim.a);
    for e in &sim.elements {
        fnv(h, &e.deformation);
        fnv(h, &[e.axial]);
        fnv(h, &e.hinge.moment);
        fnv(h, &e.hinge.theta_p);
        fnv(h, &[f64::from(e.hinge.active)]);
    }
    let e = &sim.energies;
    fnv(
        h,
        &[
            e.input_ground,
            e.input_devices,
            e.kinetic,
            e.damping,
            e.elastic,
            e.hysteretic,
        ],
    );
}

fn new_sim(h: f64) -> Result<Simulator, String> {
    Simulator::new(
        Frame::benchmark(Params::default()),
        Settings {
            dt: h,
            ..Settings::default()
        },
    )
    .map_err(|e| e.to_string())
}

/// One run; `hash` also hashes the state after every step (and the time is then not
/// representative), `dump` collects the floor histories.
fn run(
    sim: &mut Simulator,
    ag: &[f64],
    c: f64,
    fmax: f64,
    hash: Option<&mut u64>,
    mut dump: Option<&mut Vec<f64>>,
) -> Result<f64, String> {
    let mut f = [0.0; 20];
    sim.initialize_mut(ag[0], &f);
    let mut dv = [0.0; 20];
    let mut timed = 0.0;
    let mut hash = hash;
    for (k, &g) in ag.iter().enumerate().skip(1) {
        for (fi, d) in f.iter_mut().zip(&dv) {
            *fi = (c * d).clamp(-fmax, fmax);
        }
        let t0 = Instant::now();
        sim.step_mut(g, &f).map_err(|e| format!("step {k}: {e}"))?;
        timed += t0.elapsed().as_secs_f64();
        let r = FloorResponse::of(sim);
        dv = r.dv;
        if let Some(h) = hash.as_deref_mut() {
            state_hash(h, sim);
        }
        if let Some(d) = dump.as_deref_mut() {
            d.extend_from_slice(&r.x);
            d.extend_from_slice(&r.a);
        }
    }
    Ok(timed)
}

/// Best time of one solve of K_0 + (4/h²) M (a factor with the step's profile) [s].
fn time_solve(h: f64) -> Result<f64, String> {
    use building::banded::BandCholesky;
    let frame = Frame::benchmark(Params::default());
    let mut k = frame.k_initial();
    k.axpy_mut(4.0 / (h * h), &frame.mass_band());
    let f = BandCholesky::new(k).map_err(|e| e.to_string())?;
    let n = frame.n_dofs();
    let rhs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
    let mut x = rhs.clone();
    let reps = 20_000;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t0 = Instant::now();
        for _ in 0..reps {
            x.copy_from_slice(&rhs);
            f.solve_mut(std::hint::black_box(&mut x));
        }
        best = best.min(t0.elapsed().as_secs_f64() / reps as f64);
    }
    std::hint::black_box(&x);
    Ok(best)
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--solve") {
        println!("banded solve: {:.2} us", time_solve(0.005)? * 1e6);
        return Ok(());
    }
    let records = arg(&args, "--records")
        .map(PathBuf::from)
        .ok_or("--records DIR is required: the folder holding elcentro_1940_ns.txt")?;
    let gain = num(&args, "--c", 2e7)?;
    let fmax = num(&args, "--fmax", 1e6)?;
    let repeat = num(&args, "--repeat", 5.0)?.max(1.0) as usize;
    let which = arg(&args, "--cases").unwrap_or_else(|| "all".into());
    if !["all", "quick", "elcentro"].contains(&which.as_str()) {
        return Err(format!(
            "--cases {which:?}: expected all, quick or elcentro"
        ));
    }
    let mut dump_out = match arg(&args, "--dump") {
        Some(p) => Some(std::fs::File::create(&p).map_err(|e| format!("{p}: {e}"))?),
        None => None,
    };
    let h = 0.005;
    let cases = building::cases::ten_cases();
    let base = new_sim(h)?;
    let (mut total_steps, mut total_time) = (0u64, 0.0);
    for (name, file, scale) in cases {
        if (which == "quick" && scale != 1.0)
            || (which == "elcentro" && !(file == "elcentro_1940_ns.txt" && scale == 1.0))
        {
            continue;
        }
        let rec = Record::read(records.join(file), Units::Auto).map_err(|e| e.to_string())?;
        let ag = rec.resample(h, scale);
        for c in [0.0, gain] {
            let mut hash = 0xcbf2_9ce4_8422_2325u64;
            let mut sim = base.clone();
            let mut hist = Vec::new();
            run(
                &mut sim,
                &ag,
                c,
                fmax,
                Some(&mut hash),
                dump_out.is_some().then_some(&mut hist),
            )?;
            let stats = sim.stats;
            if let Some(out) = dump_out.as_mut() {
                let line = |out: &mut std::fs::File, tag: &str, xs: &[f64]| {
                    let mut s = String::from(tag);
                    for x in xs {
                        s.push_str(&format!(" {x:e}"));
                    }
                    writeln!(out, "{s}").map_err(|e| e.to_string())
                };
                let tag = format!("{file} {scale} {c}");
                line(out, &format!("{tag} history"), &hist)?;
                line(out, &format!("{tag} u"), &sim.u)?;
                line(out, &format!("{tag} a"), &sim.a)?;
            }
            let mut best = f64::INFINITY;
            for _ in 0..repeat {
                let mut sim = base.clone();
                best = best.min(run(&mut sim, &ag, c, fmax, None, None)?);
            }
            let steps = stats.steps as f64;
            total_steps += stats.steps;
            total_time += best;
            println!(
                "{name} x{scale}, c = {c:.1e}: {:.2} us/step (best of {repeat}), iterations/step {:.3}, \
                 factorisations {}, state hash {hash:016x}",
                best * 1e6 / steps,
                stats.iterations as f64 / steps,
                stats.factorisations,
            );
        }
    }
    println!(
        "all: {:.2} us/step over {total_steps} steps",
        total_time * 1e6 / total_steps as f64
    );
    Ok(())
}
