//! Sparse recording ([`Execution::record_sparsely`]): a column read only every N base steps
//! and at the last row holds its value in between; the other columns and the exchange are
//! unchanged.

mod mock;

use cosim_master::algorithm::{Algorithm, Execution, RunConfig};
use cosim_master::model_description::Causality::{Input, Output};
use cosim_master::observer::TimeSeries;
use cosim_master::slave::Slave;
use cosim_master::system::SystemSpec;
use mock::{Log, Mock, Var};

/// `y` = the end of its last step.
fn clock(name: &str, log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], t: f64, h: f64| {
        v[0] = t + h;
        Ok(())
    });
    Mock::new(name, &[Var("y", Output, 0.0)], &[&[]], step, log)
}

/// `z` = twice the input of its last step.
fn doubler(name: &str, log: &Log) -> Mock {
    let step = Box::new(|v: &mut [f64], _: f64, _: f64| {
        v[1] = 2.0 * v[0];
        Ok(())
    });
    let vars = [Var("u", Input, 0.0), Var("z", Output, 0.0)];
    Mock::new(name, &vars, &[&[]], step, log)
}

fn run(stop: f64, every: Option<u64>, alg: Algorithm) -> TimeSeries {
    let l = Log::default();
    let mut s = SystemSpec::new("sparse");
    s.component("a", "a.fmu");
    s.component("b", "b.fmu");
    s.connect("a.y", "b.u").unwrap();
    s.experiment.stop = Some(stop);
    s.experiment.step = Some(0.1);
    let slaves: Vec<Box<dyn Slave>> = vec![Box::new(clock("a", &l)), Box::new(doubler("b", &l))];
    let cfg = RunConfig::from_spec(&s).unwrap().algorithm(alg);
    let mut ex = Execution::with_slaves(&s, slaves, cfg).unwrap();
    if let Some(n) = every {
        ex.record_sparsely(&["b.z"], n);
    }
    let mut ts = TimeSeries::default();
    ex.run(&["a.y", "b.z"], &mut [&mut ts]).unwrap();
    ts
}

#[test]
fn a_sparse_column_is_read_every_n_steps_and_at_the_end() {
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        // 1.05 s: ten base steps and a final partial one
        let full = run(1.05, None, alg);
        let sparse = run(1.05, Some(4), alg);
        assert_eq!(full.time, sparse.time);
        assert_eq!(full.get("a.y"), sparse.get("a.y"), "{alg:?}");
        let (f, s) = (full.get("b.z").unwrap(), sparse.get("b.z").unwrap());
        assert_eq!(f.len(), 12);
        for k in 0..f.len() {
            let want = if k == f.len() - 1 { k } else { k - k % 4 };
            assert_eq!(s[k], f[want], "{alg:?} row {k}: {s:?} vs {f:?}");
        }
        // the held values are not the current ones (the test can fail)
        assert_ne!(s[5], f[5]);
    }
}
