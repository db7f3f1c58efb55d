//! The iterated Gauss–Seidel exchange with rollback on in-process mock slaves (no FMU): a
//! linear ODE split over two slaves with a stiff coupling, where plain Gauss–Seidel at the
//! step is unstable and the iterated scheme converges to the monolithic implicit solution
//! (closed form); the rollback restores every repeated step exactly; a source that depends
//! on no coupling variable steps once and needs no state support; non-convergence is
//! reported in the run statistics, not silently; a slave that cannot save its state is a
//! configuration error naming it; the SSD annotation carries the scheme and its settings;
//! the step-average input hold integrates a ramp exactly (iterated exchange only); an
//! instance no coupling variable depends on steps once with the converged inputs; a
//! discrete output read before its source steps keeps its value at the step's start.

mod mock;

use cosim_master::algorithm::{Algorithm, Execution, Iteration, Predictor, Relaxation, RunConfig};
use cosim_master::model_description::Causality::{Input, Output, Parameter};
use cosim_master::observer::TimeSeries;
use cosim_master::slave::Slave;
use cosim_master::system::{SystemSpec, Value};
use mock::{Log, Mock, Var};

/// x' = −λ·x + c·u as a slave named `name` (state `x`, input `u`, parameters `lambda`, `c`),
/// one backward-Euler step with u held: x ← (x + h·c·u) / (1 + h·λ).
fn part(name: &str, x0: f64, log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, h: f64| {
        let (x, u, lambda, c) = (v[0], v[1], v[2], v[3]);
        v[0] = (x + h * c * u) / (1.0 + h * lambda);
        Ok(())
    });
    let vars = [
        Var("x", Output, x0),
        Var("u", Input, 0.0),
        Var("lambda", Parameter, 0.0),
        Var("c", Parameter, 0.0),
    ];
    Mock::new(name, &vars, &[&[]], step, log)
}

/// A source without inputs: `y` = the end time of its last step.
fn clock(log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], t: f64, h: f64| {
        v[0] = t + h;
        Ok(())
    });
    Mock::new("clock", &[Var("y", Output, 0.0)], &[&[]], step, log)
}

// [x, y]' = A [x, y], A = [[−λ, c], [d, −μ]]: eigenvalues −1 ± 50i, stiff coupling.
const LAMBDA: f64 = 1.0;
const MU: f64 = 1.0;
const C: f64 = 50.0;
const D: f64 = -50.0;

fn system(stop: f64, h: f64, with_clock: bool) -> SystemSpec {
    let mut s = SystemSpec::new("split");
    s.component("a", "a.fmu"); // never read: the slaves are given
    s.component("b", "b.fmu");
    if with_clock {
        s.component("clock", "clock.fmu");
    }
    s.param("a", "lambda", Value::Real(LAMBDA));
    s.param("a", "c", Value::Real(C));
    s.param("b", "lambda", Value::Real(MU));
    s.param("b", "c", Value::Real(D));
    s.connect("b.x", "a.u").unwrap();
    s.connect("a.x", "b.u").unwrap();
    s.experiment.stop = Some(stop);
    s.experiment.step = Some(h);
    s
}

fn slaves(log: &Log, state: bool, with_clock: bool) -> Vec<Box<dyn Slave>> {
    let (a, b) = (part("a", 1.0, log), part("b", 0.0, log));
    let mut v: Vec<Box<dyn Slave>> = if state {
        vec![Box::new(a.with_state()), Box::new(b.with_state())]
    } else {
        vec![Box::new(a), Box::new(b)]
    };
    if with_clock {
        v.push(Box::new(clock(log)));
    }
    v
}

fn run(
    s: &SystemSpec,
    slaves: Vec<Box<dyn Slave>>,
    alg: Algorithm,
) -> Result<(TimeSeries, cosim_master::algorithm::RunStats), cosim_master::Error> {
    let cfg = RunConfig::from_spec(s)?.algorithm(alg);
    let mut ts = TimeSeries::default();
    let st = Execution::with_slaves(s, slaves, cfg)?.run(&["a.x", "b.x"], &mut [&mut ts])?;
    Ok((ts, st))
}

/// One monolithic backward-Euler step of the whole system: (I − hA)⁻¹ z, by Cramer's rule.
fn implicit_step(z: [f64; 2], h: f64) -> [f64; 2] {
    let (m11, m12, m21, m22) = (1.0 + h * LAMBDA, -h * C, -h * D, 1.0 + h * MU);
    let det = m11 * m22 - m12 * m21;
    [
        (m22 * z[0] - m12 * z[1]) / det,
        (m11 * z[1] - m21 * z[0]) / det,
    ]
}

fn tight() -> Iteration {
    Iteration {
        rel_tol: 1e-12,
        abs_tol: 1e-14,
        max_iterations: 20,
        ..Iteration::default()
    }
}

#[test]
fn iterated_gauss_seidel_is_the_monolithic_implicit_solution_where_plain_gauss_seidel_blows_up() {
    // h = 0.1: h²·c·d = −25, plain Gauss–Seidel's step matrix has an eigenvalue ≈ −18.8
    let (h, stop) = (0.1, 1.05); // ten full steps and a final one of 0.05 s
    let mut z = [1.0, 0.0];
    for _ in 0..10 {
        z = implicit_step(z, h);
    }
    z = implicit_step(z, 0.05);
    for predictor in [Predictor::Linear, Predictor::Hold] {
        let it = Iteration {
            predictor,
            ..tight()
        };
        let l = Log::default();
        let (ts, st) = run(
            &system(stop, h, false),
            slaves(&l, true, false),
            Algorithm::IteratedGaussSeidel(it),
        )
        .unwrap();
        let (x, y) = (
            *ts.get("a.x").unwrap().last().unwrap(),
            *ts.get("b.x").unwrap().last().unwrap(),
        );
        let scale = z[0].abs().max(z[1].abs());
        assert!(
            (x - z[0]).abs() <= 1e-9 * scale && (y - z[1]).abs() <= 1e-9 * scale,
            "{predictor:?}: ({x}, {y}) vs the implicit solution ({}, {})",
            z[0],
            z[1]
        );
        let i = st.iteration;
        assert_eq!((i.steps, i.non_converged), (11, 0), "{i:?}");
        // the map of the coupling variable is affine: Aitken's secant is exact at sweep 3
        assert!(i.max_sweeps <= 4, "{i:?}");
        assert!(i.mean_sweeps() >= 2.0, "{i:?}");
    }
    // plain Gauss–Seidel at the same step
    let l = Log::default();
    let (ts, st) = run(
        &system(stop, h, false),
        slaves(&l, false, false),
        Algorithm::GaussSeidel,
    )
    .unwrap();
    let x = *ts.get("a.x").unwrap().last().unwrap();
    assert!(x.abs() > 1e9, "plain Gauss–Seidel stays bounded: {x}");
    assert_eq!(st.iteration, Default::default());
}

#[test]
fn the_rollback_repeats_each_step_from_the_same_state_and_a_free_source_steps_once() {
    let l = Log::default();
    let (h, stop) = (0.1, 0.5);
    let (_, st) = run(
        &system(stop, h, true),
        slaves(&l, true, true),
        Algorithm::IteratedGaussSeidel(tight()),
    )
    .unwrap();
    let calls = l.borrow();
    let of = |n: &str, f: &str| {
        calls
            .iter()
            .filter(|c| c.instance == n && c.function == f)
            .cloned()
            .collect::<Vec<_>>()
    };
    for n in ["a", "b"] {
        let steps = of(n, "fmi2DoStep");
        assert_eq!(steps.len() as u64, st.iteration.sweeps, "{n}");
        assert_eq!(of(n, "fmi2GetFMUstate").len(), 5, "{n}: one save per step");
        assert_eq!(
            of(n, "fmi2SetFMUstate").len() as u64,
            st.iteration.sweeps - 5,
            "{n}: a restore before every repeated sweep"
        );
        assert_eq!(
            of(n, "fmi2FreeFMUstate").len(),
            1,
            "{n}: freed once at the end"
        );
        // every repetition of a step starts from the state of its first attempt, bit for bit
        for k in 0..5 {
            let t = k as f64 * h;
            let at: Vec<_> = steps.iter().filter(|c| (c.t - t).abs() < 1e-12).collect();
            assert!(at.len() >= 2, "{n} at {t}: {} sweeps", at.len());
            for c in &at[1..] {
                assert_eq!(
                    c.values[0].to_bits(),
                    at[0].values[0].to_bits(),
                    "{n} at {t}"
                );
            }
            // and the input differs from sweep to sweep until it settles
            assert_ne!(at[0].values[1], at[1].values[1], "{n} at {t}");
        }
    }
    // the clock reads nothing: one step per base step, never saved or rolled back
    assert_eq!(of("clock", "fmi2DoStep").len(), 5);
    assert!(of("clock", "fmi2GetFMUstate").is_empty());
    assert!(of("clock", "fmi2SetFMUstate").is_empty());
}

#[test]
fn a_diverging_iteration_is_reported_not_silent() {
    // without relaxation the fixed-point map of this coupling has the factor −20.7
    let it = Iteration {
        relaxation: Relaxation::None,
        max_iterations: 4,
        ..tight()
    };
    let l = Log::default();
    let (h, stop) = (0.1, 0.3);
    let (_, st) = run(
        &system(stop, h, false),
        slaves(&l, true, false),
        Algorithm::IteratedGaussSeidel(it),
    )
    .unwrap();
    let i = st.iteration;
    assert_eq!((i.steps, i.non_converged, i.max_sweeps), (3, 3, 4), "{i:?}");
    assert_eq!(i.first_non_converged, Some(0.0));
    assert!(i.worst_residual > 1.0, "{i:?}");
    let s = i.summary();
    assert!(s.contains("warning: 3 of 3 steps did not converge"), "{s}");
    // with Aitken the same settings converge
    let l = Log::default();
    let it = Iteration {
        relaxation: Relaxation::Aitken,
        ..it
    };
    let (_, st) = run(
        &system(stop, h, false),
        slaves(&l, true, false),
        Algorithm::IteratedGaussSeidel(it),
    )
    .unwrap();
    assert_eq!(st.iteration.non_converged, 0, "{:?}", st.iteration);
}

#[test]
fn a_slave_without_state_support_is_a_configuration_error_naming_it() {
    let l = Log::default();
    let sl: Vec<Box<dyn Slave>> = vec![
        Box::new(part("a", 1.0, &l).with_state()),
        Box::new(part("b", 0.0, &l)),
        Box::new(clock(&l)), // no state either, but it is never rolled back
    ];
    let s = system(0.3, 0.1, true);
    let cfg = RunConfig::from_spec(&s)
        .unwrap()
        .algorithm(Algorithm::IteratedGaussSeidel(Iteration::default()));
    let e = Execution::with_slaves(&s, sl, cfg).err().expect("refused");
    let m = e.to_string();
    assert!(
        m.contains("instance b") && m.contains("canGetAndSetFMUstate"),
        "{m}"
    );
    assert!(
        l.borrow().is_empty(),
        "refused before any call: {:?}",
        l.borrow()
    );
    // the clock alone without state support is accepted
    let l = Log::default();
    assert!(run(
        &system(0.3, 0.1, true),
        slaves(&l, true, true),
        Algorithm::IteratedGaussSeidel(Iteration::default())
    )
    .is_ok());
}

#[test]
fn bad_iteration_settings_are_refused() {
    let s = system(0.3, 0.1, false);
    for (it, what) in [
        (
            Iteration {
                max_iterations: 0,
                ..Iteration::default()
            },
            "most iterations",
        ),
        (
            Iteration {
                rel_tol: 0.0,
                abs_tol: 0.0,
                ..Iteration::default()
            },
            "both 0",
        ),
        (
            Iteration {
                rel_tol: f64::NAN,
                ..Iteration::default()
            },
            "finite",
        ),
    ] {
        let l = Log::default();
        let cfg = RunConfig::from_spec(&s)
            .unwrap()
            .algorithm(Algorithm::IteratedGaussSeidel(it));
        let m = Execution::with_slaves(&s, slaves(&l, true, false), cfg)
            .err()
            .expect("refused")
            .to_string();
        assert!(m.contains(what), "{m}");
    }
}

#[test]
fn the_ssd_annotation_carries_the_scheme_and_its_settings() {
    let it = Iteration {
        rel_tol: 2.5e-5,
        abs_tol: 1e-3,
        max_iterations: 6,
        relaxation: Relaxation::None,
        predictor: Predictor::Hold,
    };
    let got = Iteration::from_attributes(|a| {
        it.attributes()
            .iter()
            .find(|(k, _)| *k == a)
            .map(|(_, v)| Box::leak(v.clone().into_boxed_str()) as &str)
    })
    .unwrap();
    assert_eq!(got, it);
    let dflt = Iteration::from_attributes(|_| None).unwrap();
    assert_eq!(dflt, Iteration::default());
    let e = Iteration::from_attributes(|a| (a == "relaxation").then_some("sor")).unwrap_err();
    assert!(e.contains("relaxation=\"sor\""), "{e}");
    assert_eq!(
        "iterated-gauss-seidel".parse::<Algorithm>().unwrap(),
        Algorithm::IteratedGaussSeidel(Iteration::default())
    );
}

/// x' = u with u held over the step (x ← x + h·u), input `u`, output `x`.
fn integrator(log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, h: f64| {
        v[0] += h * v[1];
        Ok(())
    });
    let vars = [Var("x", Output, 0.0), Var("u", Input, 0.0)];
    Mock::new("int", &vars, &[&[]], step, log)
}

#[test]
fn the_step_average_hold_integrates_a_ramp_exactly_where_the_latest_value_errs_at_first_order() {
    // u = t from the clock (stepped first, so the integrator sees u(t_k + h)); x(T) = T²/2
    use cosim_master::system::InputHold;
    let (h, stop) = (0.1, 1.0);
    // (the hold, the exchange, what takes effect: Average with the iterated exchange only)
    for (hold, alg, eff) in [
        (InputHold::Latest, Algorithm::GaussSeidel, InputHold::Latest),
        (
            InputHold::Average,
            Algorithm::GaussSeidel,
            InputHold::Latest,
        ),
        (
            InputHold::Latest,
            Algorithm::IteratedGaussSeidel(tight()),
            InputHold::Latest,
        ),
        (
            InputHold::Average,
            Algorithm::IteratedGaussSeidel(tight()),
            InputHold::Average,
        ),
    ] {
        let l = Log::default();
        let mut s = SystemSpec::new("ramp");
        s.component("int", "int.fmu").input_hold = hold;
        s.component("clock", "clock.fmu");
        s.connect("clock.y", "int.u").unwrap();
        s.experiment.stop = Some(stop);
        s.experiment.step = Some(h);
        let sl: Vec<Box<dyn Slave>> = vec![Box::new(integrator(&l)), Box::new(clock(&l))];
        let cfg = RunConfig::from_spec(&s).unwrap().algorithm(alg);
        let mut ts = TimeSeries::default();
        Execution::with_slaves(&s, sl, cfg)
            .unwrap()
            .run(&["int.x"], &mut [&mut ts])
            .unwrap();
        let x = *ts.get("int.x").unwrap().last().unwrap();
        let want = match eff {
            InputHold::Average => stop * stop / 2.0,
            InputHold::Latest => stop * stop / 2.0 + stop * h / 2.0,
        };
        assert!((x - want).abs() < 1e-12, "{hold:?} {alg:?}: {x} vs {want}");
        // what the integrator held over each step
        for c in l
            .borrow()
            .iter()
            .filter(|c| c.instance == "int" && c.function == "fmi2DoStep")
        {
            let u = match eff {
                InputHold::Average => c.t + h / 2.0,
                InputHold::Latest => c.t + h,
            };
            assert!(
                (c.values[1] - u).abs() < 1e-12,
                "{hold:?} at {}: {}",
                c.t,
                c.values[1]
            );
        }
    }
}

#[test]
fn an_instance_no_coupling_variable_depends_on_steps_once_with_the_converged_inputs() {
    // `mon` reads a.x and feeds nothing: it needs no state and steps once per step, after
    // the sweeps, seeing the value a.x converged to
    let step = Box::new(|v: &mut [f64], _: f64, _: f64| {
        v[1] = v[0];
        Ok(())
    });
    let l = Log::default();
    let vars = [Var("u", Input, 0.0), Var("m", Output, 0.0)];
    let mon = Mock::new("mon", &vars, &[&["u"]], step, &l);
    let mut s = system(0.5, 0.1, false);
    s.component("mon", "mon.fmu");
    s.connect("a.x", "mon.u").unwrap();
    let mut sl = slaves(&l, true, false);
    sl.push(Box::new(mon));
    let cfg = RunConfig::from_spec(&s)
        .unwrap()
        .algorithm(Algorithm::IteratedGaussSeidel(tight()));
    let mut ts = TimeSeries::default();
    let st = Execution::with_slaves(&s, sl, cfg)
        .unwrap()
        .run(&["a.x", "mon.m"], &mut [&mut ts])
        .unwrap();
    assert!(st.iteration.sweeps >= 2 * st.iteration.steps);
    // (at t0 the monitor has not stepped yet)
    assert_eq!(ts.get("a.x").unwrap()[1..], ts.get("mon.m").unwrap()[1..]);
    let steps = l
        .borrow()
        .iter()
        .filter(|c| c.instance == "mon" && c.function == "fmi2DoStep")
        .count();
    assert_eq!(steps, 5);
}

#[test]
fn a_discrete_output_read_before_its_source_steps_keeps_its_value_at_the_step_start() {
    // p reads q.z and s.w (continuous, coupling variables) and s.y (discrete, a sampled
    // command); s is iterated (its w is a coupling variable), so in the later sweeps its
    // y already holds the end-of-step sample: p must still see y(t_k) in every sweep
    let l = Log::default();
    let plant = Box::new(|v: &mut [f64], _: f64, h: f64| {
        v[0] = (v[0] + h * (v[1] + v[2] + v[3])) / (1.0 + h);
        Ok(())
    });
    let vars = [
        Var("x", Output, 1.0),
        Var("f", Input, 0.0),
        Var("c", Input, 0.0),
        Var("g", Input, 0.0),
    ];
    let p = Mock::new("p", &vars, &[&[]], plant, &l).with_state();
    let spring = Box::new(|v: &mut [f64], _: f64, _: f64| {
        v[0] = -2.0 * v[1];
        Ok(())
    });
    let vars = [Var("z", Output, 0.0), Var("x", Input, 0.0)];
    // (z and w depend directly on their inputs: p steps first)
    let q = Mock::new("q", &vars, &[&["x"]], spring, &l).with_state();
    let sampler = Box::new(|v: &mut [f64], _: f64, _: f64| {
        v[0] = v[2];
        v[1] = 0.5 * v[2];
        Ok(())
    });
    let vars = [
        Var("y", Output, 0.0),
        Var("w", Output, 0.0),
        Var("u", Input, 0.0),
    ];
    let smp = Mock::new("s", &vars, &[&[], &["u"]], sampler, &l)
        .discrete("y")
        .with_state();
    let mut s = SystemSpec::new("sampled");
    for n in ["p", "q", "s"] {
        s.component(n, format!("{n}.fmu"));
    }
    s.connect("q.z", "p.f").unwrap();
    s.connect("s.y", "p.c").unwrap();
    s.connect("s.w", "p.g").unwrap();
    s.connect("p.x", "q.x").unwrap();
    s.connect("p.x", "s.u").unwrap();
    s.experiment.stop = Some(0.5);
    s.experiment.step = Some(0.1);
    let sl: Vec<Box<dyn Slave>> = vec![Box::new(p), Box::new(q), Box::new(smp)];
    let cfg = RunConfig::from_spec(&s)
        .unwrap()
        .algorithm(Algorithm::IteratedGaussSeidel(tight()));
    let ex = Execution::with_slaves(&s, sl, cfg).unwrap();
    assert_eq!(ex.order(), ["p", "q", "s"]);
    let mut ts = TimeSeries::default();
    let st = ex.run(&["s.y", "p.x"], &mut [&mut ts]).unwrap();
    assert!(
        st.iteration.sweeps >= 2 * st.iteration.steps,
        "{:?}",
        st.iteration
    );
    let y = ts.get("s.y").unwrap();
    let seen: Vec<_> = l
        .borrow()
        .iter()
        .filter(|c| c.instance == "p" && c.function == "fmi2DoStep")
        .map(|c| (c.t, c.values[2]))
        .collect();
    assert_eq!(seen.len() as u64, st.iteration.sweeps);
    for (t, c) in seen {
        let k = (t / 0.1).round() as usize;
        assert_eq!(c, y[k], "p at t = {t} saw {c}, s.y(t_k) = {}", y[k]);
    }
    // y changes from step to step, so seeing y(t_{k+1}) would differ
    assert!(y.windows(2).all(|w| w[0] != w[1]), "{y:?}");
}
