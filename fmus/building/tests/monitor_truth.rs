//! The monitoring truth (tangent frequencies, tangent storey stiffness, hinge state per
//! storey) against independent references: the modal analysis, a dense static condensation
//! by nalgebra, the closed form of a shear building, and a strong-motion run.

#![allow(clippy::needless_range_loop)] // index loops over modes and storeys read as the equations

mod common;

use building::element::Member;
use building::geometry::N_FLOORS;
use building::modal::{self, ModeKind};
use building::monitor_truth::{self as mt, HingeSummary, Monitor, N_MODES};
use building::{response, FloorResponse, Frame, Params, Settings, Simulator, Tracker};
use nalgebra::{DMatrix, DVector};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Masks with both ends of the members selected by `pick` yielding.
fn masks(frame: &Frame, pick: impl Fn(Member) -> bool) -> Vec<u8> {
    frame
        .elements
        .iter()
        .map(|e| if pick(e.member) { 3 } else { 0 })
        .collect()
}

#[test]
fn elastic_frequencies_equal_the_modal_analysis() {
    for p_delta in [false, true] {
        let frame = Frame::benchmark(Params {
            p_delta,
            ..Params::default()
        });
        let want: Vec<f64> = modal::modes(&frame)
            .iter()
            .filter(|m| m.kind == ModeKind::Lateral)
            .take(N_MODES)
            .map(|m| m.frequency_hz())
            .collect();
        let mon = Monitor::new(&frame);
        let got = mon.evaluate(&frame, &vec![0; frame.elements.len()]);
        assert_eq!(got.status, 0);
        for k in 0..N_MODES {
            for f in [got.frequencies[k], mon.elastic.frequencies[k]] {
                assert!(
                    rel(f, want[k]) < 1e-9,
                    "P-Δ {p_delta} mode {k}: {f} vs {}",
                    want[k]
                );
            }
        }
        // the tangent of no active hinge is the initial stiffness
        let k0 = frame.k_initial().to_dense();
        let kt = mt::tangent_stiffness(&frame, &vec![0; frame.elements.len()]).to_dense();
        assert!((&kt - &k0).amax() < 1e-12 * k0.amax());
    }
}

/// The subspace iteration against the dense eigensolution (condensation, all modes) for
/// damaged states: softened columns, beams, and both in several storeys.
#[test]
fn subspace_frequencies_equal_the_dense_ones() {
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let cases: Vec<Vec<u8>> = vec![
        masks(&frame, |m| matches!(m, Member::Column { storey: 3, .. })),
        masks(
            &frame,
            |m| matches!(m, Member::Beam { level, .. } if level % 3 == 0),
        ),
        masks(&frame, |m| match m {
            Member::Column { storey, line } => storey > 14 && line % 2 == 0,
            Member::Beam { level, bay } => (6..12).contains(&level) && bay != 2,
        }),
        // every end of every member yielding: the lowest tangent the model has
        vec![3; frame.elements.len()],
    ];
    for active in cases {
        let t = mon.evaluate(&frame, &active);
        let k = mt::tangent_stiffness(&frame, &active);
        // the subspace iteration converged (the values are not the fallback's)
        let chol = building::banded::BandCholesky::new(k.clone()).unwrap();
        let sub = mon.frequencies_subspace(&frame, &chol).expect("converged");
        assert_eq!(sub, t.frequencies);
        let (dense, status) = mon.frequencies_dense(&frame, &k);
        assert_eq!((t.status, status), (0, 0));
        for k in 0..N_MODES {
            assert!(
                rel(t.frequencies[k], dense[k]) < 1e-9,
                "mode {k}: {} vs {}",
                t.frequencies[k],
                dense[k]
            );
        }
    }
}

#[test]
fn storey_stiffness_recovers_a_shear_building() {
    // K_L of a shear building with storey springs k_i (closed form: tridiagonal)
    let k: Vec<f64> = (0..N_FLOORS)
        .map(|i| 2e8 * (1.0 - 0.03 * i as f64) * (1.0 + 0.2 * ((i * 7) % 5) as f64))
        .collect();
    let kl = DMatrix::from_fn(N_FLOORS, N_FLOORS, |i, j| {
        let up = if i + 1 < N_FLOORS { k[i + 1] } else { 0.0 };
        match (i, j) {
            _ if i == j => k[i] + up,
            _ if j == i + 1 => -k[i + 1],
            _ if i == j + 1 => -k[i],
            _ => 0.0,
        }
    });
    for p in [
        Monitor::new(&Frame::benchmark(Params::default())).pattern,
        std::array::from_fn(|i| 1.0 + i as f64),
    ] {
        let u = kl
            .clone()
            .lu()
            .solve(&DVector::from_column_slice(&p))
            .unwrap();
        let (got, status) = mt::storey_stiffness(&p, &std::array::from_fn(|i| u[i]));
        assert_eq!(status, 0);
        for i in 0..N_FLOORS {
            assert!(
                rel(got[i], k[i]) < 1e-10,
                "storey {}: {} vs {}",
                i + 1,
                got[i],
                k[i]
            );
        }
    }
    // a storey that drifts backwards is reported as 0 with its status bit
    let mut u = [0.0; N_FLOORS];
    for (i, ui) in u.iter_mut().enumerate() {
        *ui = 1e-3 * (i + 1) as f64;
    }
    u[7] = u[6] - 1e-4;
    let (got, status) = mt::storey_stiffness(&[0.05; N_FLOORS], &u);
    assert_eq!(status, mt::STATUS_DRIFT_NOT_POSITIVE);
    assert_eq!(got[7], 0.0);
    assert!(got.iter().enumerate().all(|(i, &k)| i == 7 || k > 0.0));
}

/// `K_L = K_ll − K_lr K_rr⁻¹ K_rl` on the dense matrix, `K_L u = p`, `k_i = V_i/δ_i`.
fn dense_storey_stiffness(frame: &Frame, active: &[u8], p: &[f64; N_FLOORS]) -> Vec<f64> {
    let k = mt::tangent_stiffness(frame, active).to_dense();
    let l: Vec<usize> = frame.floor_dofs.to_vec();
    let r: Vec<usize> = (0..frame.n_dofs()).filter(|d| !l.contains(d)).collect();
    let pick =
        |a: &[usize], b: &[usize]| DMatrix::from_fn(a.len(), b.len(), |i, j| k[(a[i], b[j])]);
    let krl = pick(&r, &l);
    let kl = pick(&l, &l) - krl.transpose() * pick(&r, &r).cholesky().unwrap().solve(&krl);
    let u = kl.lu().solve(&DVector::from_column_slice(p)).unwrap();
    (0..N_FLOORS)
        .map(|i| {
            let v: f64 = p[i..].iter().sum();
            v / (u[i] - if i == 0 { 0.0 } else { u[i - 1] })
        })
        .collect()
}

#[test]
fn storey_stiffness_equals_a_dense_condensation() {
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let damaged = masks(&frame, |m| {
        matches!(
            m,
            Member::Column { storey: 6, .. } | Member::Beam { level: 14, .. }
        )
    });
    for active in [vec![0; frame.elements.len()], damaged] {
        let want = dense_storey_stiffness(&frame, &active, &mon.pattern);
        let got = mon.evaluate(&frame, &active);
        assert_eq!(got.status, 0);
        for i in 0..N_FLOORS {
            assert!(
                rel(got.storey_stiffness[i], want[i]) < 1e-8,
                "storey {}: {} vs {}",
                i + 1,
                got.storey_stiffness[i],
                want[i]
            );
        }
    }
    // the elastic values: stiffer low storeys, the softest at the top (sections taper)
    let k = mon.elastic.storey_stiffness;
    assert!(k[19] < k[10] && k[10] < k[2], "{k:?}");
}

/// Yielding members soften their own storeys; the effect on the others decays with the
/// distance (the frame is not a shear building: a drift depends on the rotations of the
/// joints above and below, restrained by the neighbouring beams and columns).
#[test]
fn hinges_soften_their_own_storeys() {
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let k0 = mon.elastic.storey_stiffness;
    let f0 = mon.elastic.frequencies;
    for s in [1usize, 4, 10, 17, 20] {
        // every column end of storey s yielding (column storey index s + 1, see geometry)
        let t = mon.evaluate(
            &frame,
            &masks(
                &frame,
                |m| matches!(m, Member::Column { storey, .. } if storey == s + 1),
            ),
        );
        assert_eq!(t.status, 0);
        for i in 1..=N_FLOORS {
            let r = t.storey_stiffness[i - 1] / k0[i - 1];
            if i == s {
                assert!(r < 0.2, "columns {s}: own storey ratio {r}");
            } else if i.abs_diff(s) >= 3 {
                assert!((r - 1.0).abs() < 0.005, "columns {s}: storey {i} ratio {r}");
            } else if i.abs_diff(s) == 2 {
                assert!((r - 1.0).abs() < 0.02, "columns {s}: storey {i} ratio {r}");
            }
        }
        for k in 0..N_MODES {
            assert!(t.frequencies[k] <= f0[k] * (1.0 + 1e-12));
        }
        // some of the first modes notice it (the roof storey hardly moves mode 1)
        assert!(
            (0..N_MODES).any(|k| t.frequencies[k] < 0.97 * f0[k]),
            "columns {s}: {:?}",
            t.frequencies
        );
        // every beam end of floor s yielding: storeys s and s + 1 soften
        let t = mon.evaluate(
            &frame,
            &masks(
                &frame,
                |m| matches!(m, Member::Beam { level, .. } if level == s + 2),
            ),
        );
        for i in 1..=N_FLOORS {
            let r = t.storey_stiffness[i - 1] / k0[i - 1];
            if i == s || i == s + 1 {
                assert!(r < 0.7, "beams {s}: storey {i} ratio {r}");
            } else if i + 3 <= s || i >= s + 4 {
                assert!((r - 1.0).abs() < 0.01, "beams {s}: storey {i} ratio {r}");
            }
        }
        for k in 0..N_MODES {
            assert!(t.frequencies[k] <= f0[k] * (1.0 + 1e-12));
        }
    }
}

#[test]
fn a_strong_record_drops_the_tangent_truth_while_hinges_yield() {
    let frame = Frame::benchmark(Params::default());
    let mon = Monitor::new(&frame);
    let mut sim = Simulator::new(frame, Settings::default()).unwrap();
    let ag = common::record("kobe_1995_jma_ns.txt").resample(sim.settings.dt, 1.0);
    let mut tracker = Tracker::new(sim.frame.elements.len());
    sim.initialize_mut(ag[0], &[0.0; 20]);
    let (mut most, mut at) = (0, None);
    for &g in &ag[1..] {
        sim.step_mut(g, &[0.0; 20]).unwrap();
        tracker.update(&sim, &FloorResponse::of(&sim), sim.settings.dt);
        let h = HingeSummary::of(&sim.frame, &sim.elements, None);
        if h.active_total > most {
            (most, at) = (h.active_total, Some(sim.elements.clone()));
        }
    }
    let states = at.expect("Kobe 1.0 yields");
    let t = mon.evaluate_states(&sim.frame, &states);
    let h = HingeSummary::of(&sim.frame, &states, None);
    println!("most active ends {most}: {:?}\n{t:?}", h.active);
    let f0 = mon.elastic.frequencies;
    assert!(
        t.frequencies[0] < 0.95 * f0[0],
        "{} vs {}",
        t.frequencies[0],
        f0[0]
    );
    for k in 0..N_MODES {
        assert!(t.frequencies[k] <= f0[k] * (1.0 + 1e-12));
    }
    // the storey with the most active ends softened; storeys with no active end within
    // three storeys keep their stiffness within 2 % (one softened storey moves those by
    // < 0.5 %, see the test above; here up to eight storeys yield at once and add up)
    let worst = (0..N_FLOORS).max_by_key(|&i| h.active[i]).unwrap();
    let k0 = mon.elastic.storey_stiffness;
    assert!(t.storey_stiffness[worst] < 0.9 * k0[worst]);
    for i in 0..N_FLOORS {
        let quiet = (i.saturating_sub(3)..(i + 4).min(N_FLOORS)).all(|j| h.active[j] == 0);
        if quiet {
            let r = t.storey_stiffness[i] / k0[i];
            assert!((r - 1.0).abs() < 0.02, "storey {}: ratio {r}", i + 1);
        }
    }

    // the hinge summary at the end against the totals of the response module
    let h = HingeSummary::of(&sim.frame, &sim.elements, Some(tracker.hinge_peaks()));
    let outside: i32 = sim
        .frame
        .elements
        .iter()
        .zip(&sim.elements)
        .filter(|(e, _)| mt::storey_of(e.member).is_none())
        .map(|(_, s)| s.hinge.theta_p.iter().filter(|&&x| x != 0.0).count() as i32)
        .sum();
    assert_eq!(
        h.yielded.iter().sum::<i32>() + outside,
        response::plastic_connections(&sim) as i32
    );
    assert!(h.yielded.iter().sum::<i32>() > 0);
    let peak = h.peak_ductility.iter().fold(0.0, |m: f64, &x| m.max(x));
    assert!(peak > 1.0 && peak <= tracker.peak_ductility());
    // bilinear hinges with kinematic hardening unload elastically: once no hinge is
    // yielding, the tangent truth is the elastic one again
    if h.active_total == 0 {
        assert_eq!(mon.evaluate_states(&sim.frame, &sim.elements), mon.elastic);
    }
}

/// A mechanism: with no hardening (post-yield ratio 0) and every member end yielding the
/// tangent is singular; the truth stays finite and says so.
#[test]
fn a_singular_tangent_gives_finite_values_and_a_status() {
    let frame = Frame::benchmark(Params {
        post_yield_ratio: 0.0,
        ..Params::default()
    });
    let mon = Monitor::new(&frame);
    let t = mon.evaluate(&frame, &vec![3; frame.elements.len()]);
    println!("{t:?}");
    assert_ne!(t.status & mt::STATUS_NOT_POSITIVE_DEFINITE, 0);
    assert!(t.storey_stiffness.iter().all(|&k| k == 0.0));
    assert!(t.frequencies.iter().all(|f| f.is_finite() && *f >= 0.0));
    assert!(t.frequencies[0] < 0.01 * mon.elastic.frequencies[0]);
}
