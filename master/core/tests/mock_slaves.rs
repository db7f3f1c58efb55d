//! The co-simulation algorithms on in-process mock slaves ([`mock::Mock`]): no FMU and no
//! `dist/`. What each slave sees and when is checked against the rules of
//! `cosim_master::algorithm` (Jacobi: inputs of step k are the outputs at t_k; Gauss–Seidel:
//! an instance after its source sees t_{k+1}), the step multiples and the final partial step,
//! the refusal of algebraic loops, the failure path (the error names instance, function,
//! status, message and time; the slaves are terminated as FMI 2.0 allows), and a closed form:
//! a linear ODE split over two slaves converges at first order in h to its exact solution.

mod mock;

use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::model_description::Causality::{Input, Output, Parameter};
use cosim_master::observer::TimeSeries;
use cosim_master::slave::{Capabilities, Slave};
use cosim_master::system::{SystemSpec, Value};
use cosim_master::Error;
use fmi2_export::ffi::{fmi2Discard, fmi2Error, fmi2Status};
use mock::{Call, Log, Mock, Var};

fn log() -> Log {
    Log::default()
}

/// A clock: output `y` = the end of its last step (t0 = 0 at the start).
fn clock(name: &str, log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], t: f64, h: f64| {
        v[0] = t + h;
        Ok(())
    });
    Mock::new(name, &[Var("y", Output, 0.0)], &[&[]], step, log)
}

/// A reader: input `u`, output `z = u` (direct feedthrough).
fn reader(name: &str, log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, _: f64| {
        v[1] = v[0];
        Ok(())
    });
    let vars = [Var("u", Input, f64::NAN), Var("z", Output, 0.0)];
    Mock::new(name, &vars, &[&["u"]], step, log)
}

fn calls(log: &Log, instance: &str, function: &str) -> Vec<Call> {
    log.borrow()
        .iter()
        .filter(|c| c.instance == instance && c.function == function)
        .cloned()
        .collect::<Vec<_>>()
}

fn system(names: &[&str], stop: f64, step: f64) -> SystemSpec {
    let mut s = SystemSpec::new("mock");
    for n in names {
        s.component(n, format!("{n}.fmu")); // never read: the slaves are given
    }
    s.experiment.stop = Some(stop);
    s.experiment.step = Some(step);
    s
}

fn run(
    s: &SystemSpec,
    slaves: Vec<Box<dyn Slave>>,
    algorithm: Algorithm,
    record: &[&str],
) -> Result<TimeSeries, Error> {
    let cfg = RunConfig::from_spec(s)?.algorithm(algorithm);
    let mut ts = TimeSeries::default();
    Execution::with_slaves(s, slaves, cfg)?.run(record, &mut [&mut ts])?;
    Ok(ts)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn jacobi_inputs_lag_one_step_gauss_seidel_sees_the_fresh_value() {
    // the reader is declared first: Gauss–Seidel must step the clock before it
    let h = 0.1;
    for (alg, lag) in [(Algorithm::Jacobi, 0.0), (Algorithm::GaussSeidel, h)] {
        let l = log();
        let mut s = system(&["b", "a"], 1.0, h);
        s.connect_linear("a.y", "b.u", 2.0, 1.0).unwrap();
        let slaves: Vec<Box<dyn Slave>> = vec![Box::new(reader("b", &l)), Box::new(clock("a", &l))];
        let cfg = RunConfig::from_spec(&s).unwrap().algorithm(alg);
        let ex = Execution::with_slaves(&s, slaves, cfg).unwrap();
        let order = if alg == Algorithm::Jacobi {
            ["b", "a"]
        } else {
            ["a", "b"]
        };
        assert_eq!(ex.order(), order, "{alg:?}");
        let mut ts = TimeSeries::default();
        ex.run(&["b.z", "a.y"], &mut [&mut ts]).unwrap();
        let steps = calls(&l, "b", "fmi2DoStep");
        assert_eq!(steps.len(), 10);
        for (k, c) in steps.iter().enumerate() {
            let tk = k as f64 * h;
            assert!(close(c.t, tk) && close(c.h, h), "{alg:?} step {k}: {c:?}");
            // u = 2·y + 1, y = the clock at t_k (Jacobi) or t_{k+1} (Gauss–Seidel)
            let seen = (c.values[0] - 1.0) / 2.0;
            assert!(close(seen, tk + lag), "{alg:?} step {k}: saw {seen}");
        }
        // the recorded rows: the clock is at t, the reader holds what it saw
        assert_eq!(ts.time.len(), 11);
        for (i, &t) in ts.time.iter().enumerate() {
            assert!(close(ts.get("a.y").unwrap()[i], t));
        }
        let z = ts.get("b.z").unwrap();
        assert!(close(z[10], 2.0 * (0.9 + lag) + 1.0), "{alg:?}: {z:?}");
    }
}

#[test]
fn step_multiples_and_the_final_partial_step() {
    let h = 0.1;
    for (stop, extra) in [(1.0, None), (1.05, Some(0.05))] {
        let l = log();
        let mut s = system(&["a", "b"], stop, h);
        s.find_mut("b").unwrap().step_multiple = 3;
        s.connect("a.y", "b.u").unwrap();
        let slaves: Vec<Box<dyn Slave>> = vec![Box::new(clock("a", &l)), Box::new(reader("b", &l))];
        let ts = run(&s, slaves, Algorithm::Jacobi, &["a.y", "b.z"]).unwrap();
        // a: every base step, then the partial step 1.0 → stop
        let mut want_a: Vec<(f64, f64)> = (0..10).map(|k| (k as f64 * h, h)).collect();
        // b: k = 0, 3, 6 (k + 3 ≤ N = 10) with 3h, then from its last point 0.9 to stop
        let mut want_b = vec![(0.0, 3.0 * h), (0.3, 3.0 * h), (0.6, 3.0 * h)];
        if let Some(p) = extra {
            want_a.push((1.0, p));
            want_b.push((0.9, stop - 0.9));
        }
        for (name, want) in [("a", &want_a), ("b", &want_b)] {
            let got: Vec<(f64, f64)> = calls(&l, name, "fmi2DoStep")
                .iter()
                .map(|c| (c.t, c.h))
                .collect();
            assert_eq!(got.len(), want.len(), "{name}, stop {stop}: {got:?}");
            for (g, w) in got.iter().zip(want.iter()) {
                assert!(close(g.0, w.0) && close(g.1, w.1), "{name}: {got:?}");
            }
        }
        // one row per base step and one at the stop time
        assert_eq!(ts.time.len(), 11 + usize::from(extra.is_some()));
        assert!(close(*ts.time.last().unwrap(), stop));
        // b holds its output between its steps: at t = 0.4 it has stepped to 0.3 (Jacobi: it
        // saw a at t = 0.3)
        assert!(close(ts.get("b.z").unwrap()[4], 0.3));
    }
}

#[test]
fn capabilities_are_respected_before_anything_runs() {
    let l = log();
    let fixed = Capabilities {
        can_handle_variable_step_size: false,
        max_step: None,
    };
    let s = system(&["a"], 1.05, 0.1);
    let slaves: Vec<Box<dyn Slave>> = vec![Box::new(clock("a", &l).capabilities(fixed))];
    let e = run(&s, slaves, Algorithm::Jacobi, &[]).unwrap_err();
    assert!(matches!(e, Error::Config(_)), "{e:?}");
    let m = e.to_string();
    assert!(
        m.contains("instance a") && m.contains("canHandleVariableCommunicationStepSize"),
        "{m}"
    );
    assert!(
        l.borrow().is_empty(),
        "a refused run calls nothing: {:?}",
        l.borrow()
    );
    // on the grid the same slave runs
    let s = system(&["a"], 1.0, 0.1);
    let slaves: Vec<Box<dyn Slave>> = vec![Box::new(clock("a", &l).capabilities(fixed))];
    run(&s, slaves, Algorithm::Jacobi, &[]).unwrap();
    // a step multiple above the slave's largest step
    let small = Capabilities {
        can_handle_variable_step_size: true,
        max_step: Some(0.25),
    };
    let mut s = system(&["a"], 1.2, 0.1);
    s.find_mut("a").unwrap().step_multiple = 3;
    let slaves: Vec<Box<dyn Slave>> = vec![Box::new(clock("a", &l).capabilities(small))];
    let m = run(&s, slaves, Algorithm::Jacobi, &[])
        .unwrap_err()
        .to_string();
    assert!(m.contains("instance a") && m.contains("0.25 s"), "{m}");
}

/// `y = u` (direct feedthrough) or, with `through = false`, `y` = the input of the last step.
fn echo(name: &str, through: bool, log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, _: f64| {
        v[1] = v[0];
        Ok(())
    });
    let vars = [Var("u", Input, 0.0), Var("y", Output, 0.0)];
    let deps: &[&str] = if through { &["u"] } else { &[] };
    Mock::new(name, &vars, &[deps], step, log)
}

#[test]
fn a_direct_feedthrough_cycle_is_refused_by_gauss_seidel_only() {
    let loop_of = |q_through: bool, l: &Log| {
        let mut s = system(&["p", "q"], 0.3, 0.1);
        s.connect("p.y", "q.u").unwrap();
        s.connect("q.y", "p.u").unwrap();
        let slaves: Vec<Box<dyn Slave>> = vec![
            Box::new(echo("p", true, l)),
            Box::new(echo("q", q_through, l)),
        ];
        (s, slaves)
    };
    let l = log();
    let (s, slaves) = loop_of(true, &l);
    let cfg = RunConfig::from_spec(&s).unwrap();
    let e = Execution::with_slaves(&s, slaves, cfg.clone().algorithm(Algorithm::GaussSeidel))
        .err()
        .expect("an algebraic loop");
    let Error::AlgebraicLoop { cycle } = &e else {
        panic!("not an algebraic loop: {e:?}")
    };
    assert_eq!(cycle.first(), cycle.last(), "{cycle:?}");
    for n in ["p.y", "q.u", "q.y", "p.u"] {
        assert!(cycle.iter().any(|c| c == n), "{n} not in {cycle:?}");
    }
    let m = e.to_string();
    assert!(
        m.starts_with("algebraic loop") && m.contains("--algorithm jacobi"),
        "{m}"
    );
    // Jacobi breaks the loop by its one-step delay
    let (s, slaves) = loop_of(true, &l);
    Execution::with_slaves(&s, slaves, cfg.clone())
        .unwrap()
        .run::<&str>(&[], &mut [])
        .unwrap();
    // without feedthrough in q there is no loop; q (whose output is a state) goes first
    let (s, slaves) = loop_of(false, &l);
    let ex = Execution::with_slaves(&s, slaves, cfg.algorithm(Algorithm::GaussSeidel)).unwrap();
    assert_eq!(ex.order(), ["q", "p"]);
}

/// A slave that returns `status` from its fourth step (t = 0.3).
fn failing(name: &str, status: fmi2Status, log: &Log) -> Mock {
    let step = Box::new(move |_: &mut [f64], t: f64, _: f64| {
        if t > 0.25 {
            Err((status, "fmi2DoStep: the step does not converge".to_string()))
        } else {
            Ok(())
        }
    });
    Mock::new(name, &[Var("u", Input, 0.0)], &[], step, log)
}

#[test]
fn a_failed_step_names_instance_function_status_message_and_time() {
    for (status, name) in [(fmi2Discard, "Discard"), (fmi2Error, "Error")] {
        for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
            let l = log();
            let mut s = system(&["a", "b", "c"], 1.0, 0.1);
            s.connect("a.y", "b.u").unwrap();
            let slaves: Vec<Box<dyn Slave>> = vec![
                Box::new(clock("a", &l)),
                Box::new(failing("b", status, &l)),
                Box::new(clock("c", &l)),
            ];
            let e = run(&s, slaves, alg, &["a.y"]).unwrap_err();
            let f = e.fmu().expect("an FMU error");
            assert_eq!((f.instance.as_str(), f.function), ("b", "fmi2DoStep"));
            assert_eq!(f.status, status);
            assert_eq!(
                f.last_message.as_deref(),
                Some("fmi2DoStep: the step does not converge")
            );
            assert!(f.time.is_some_and(|t| close(t, 0.3)), "{f:?}");
            assert_eq!(
                e.to_string(),
                format!(
                    "b: the step does not converge (fmi2DoStep at t = {} s returned fmi2{name})",
                    f.time.unwrap()
                )
            );
            // nothing steps after the failure: c never reaches t = 0.3
            assert!(calls(&l, "c", "fmi2DoStep").iter().all(|c| c.t < 0.25));
            // terminated: the healthy slaves, and b after Discard (not after Error: FMI 2.0
            // allows only fmi2FreeInstance / fmi2Reset then)
            let terminated = |n: &str| calls(&l, n, "fmi2Terminate").len();
            assert_eq!((terminated("a"), terminated("c")), (1, 1), "{alg:?}");
            assert_eq!(terminated("b"), usize::from(status == fmi2Discard));
        }
    }
}

#[test]
fn a_successful_run_calls_each_slave_in_the_fmi_order() {
    let l = log();
    let mut s = system(&["a", "b"], 0.2, 0.1);
    s.connect("a.y", "b.u").unwrap();
    let slaves: Vec<Box<dyn Slave>> = vec![Box::new(clock("a", &l)), Box::new(reader("b", &l))];
    run(&s, slaves, Algorithm::GaussSeidel, &[]).unwrap();
    for n in ["a", "b"] {
        let seq: Vec<&str> = l
            .borrow()
            .iter()
            .filter(|c| c.instance == n)
            .map(|c| c.function)
            .collect();
        assert_eq!(
            seq,
            [
                "fmi2SetupExperiment",
                "fmi2EnterInitializationMode",
                "fmi2ExitInitializationMode",
                "fmi2DoStep",
                "fmi2DoStep",
                "fmi2Terminate"
            ],
            "{n}"
        );
    }
}

/// x' = −a·x + y as slave `x` (input y held over a step, integrated exactly).
fn x_part(log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, h: f64| {
        let (x, y, a) = (v[0], v[1], v[2]);
        let e = (-a * h).exp();
        v[0] = x * e + y / a * (1.0 - e);
        Ok(())
    });
    let vars = [
        Var("x", Output, 1.0),
        Var("y", Input, 0.0),
        Var("a", Parameter, 0.0),
    ];
    Mock::new("x", &vars, &[&[]], step, log)
}

/// y' = −x − b·y as slave `y` (input x held over a step, integrated exactly).
fn y_part(log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, h: f64| {
        let (y, x, b) = (v[0], v[1], v[2]);
        let e = (-b * h).exp();
        v[0] = y * e - x / b * (1.0 - e);
        Ok(())
    });
    let vars = [
        Var("y", Output, 0.0),
        Var("x", Input, 0.0),
        Var("b", Parameter, 0.0),
    ];
    Mock::new("y", &vars, &[&[]], step, log)
}

#[test]
fn a_split_linear_ode_converges_at_first_order_to_the_exact_solution() {
    // [x, y]' = A [x, y], A = [[−a, 1], [−1, −b]], x(0) = 1, y(0) = 0. A has the eigenvalues
    // α ± iω (α = −(a + b)/2, ω² = ab + 1 − α²), so by Cayley–Hamilton
    // e^{At} = e^{αt} (cos ωt · I + sin ωt / ω · (A − αI)) and x(t) = e^{αt}(cos ωt + (−a − α)
    // sin ωt / ω).
    let (a, b, stop) = (1.0, 2.0, 2.0);
    let alpha: f64 = -(a + b) / 2.0;
    let omega = (a * b + 1.0 - alpha * alpha).sqrt();
    let exact =
        (alpha * stop).exp() * ((omega * stop).cos() + (-a - alpha) * (omega * stop).sin() / omega);
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let mut errors = Vec::new();
        for h in [0.04, 0.02, 0.01, 0.005] {
            let l = log();
            let mut s = system(&["x", "y"], stop, h);
            s.param("x", "a", Value::Real(a));
            s.param("y", "b", Value::Real(b));
            s.connect("x.x", "y.x").unwrap();
            s.connect("y.y", "x.y").unwrap();
            let slaves: Vec<Box<dyn Slave>> = vec![Box::new(x_part(&l)), Box::new(y_part(&l))];
            let ts = run(&s, slaves, alg, &["x.x"]).unwrap();
            assert!(close(*ts.time.last().unwrap(), stop));
            errors.push((ts.get("x.x").unwrap().last().unwrap() - exact).abs());
        }
        for w in errors.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                (0.9..1.1).contains(&order),
                "{alg:?}: order {order}, {errors:?}"
            );
        }
        assert!(errors[3] < 1e-3 && errors[3] > 0.0, "{alg:?}: {errors:?}");
    }
}
