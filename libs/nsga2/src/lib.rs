//! A general multi-objective genetic algorithm: NSGA-II (Deb et al. 2002) with the
//! operators of MI-LXPM (Deep et al. 2009) for mixed real/integer genes — thesis §2.3.1.5
//! and §3.3 (the "MI-NSGA-II"). Used for the TSK fuzzy model structure (`tsk-fuzzy`) and later for
//! device placement.
//!
//! - [`sort`]: dominance, fast non-dominated sorting, crowding distance, 2-D hypervolume;
//! - [`operators`]: genes ([`Var`]), Laplace crossover (eq. 3-1, 3-2), power mutation
//!   (eq. 3-3), truncation of integer genes (§3.3.3);
//! - [`algorithm`]: the loop ([`run`]) with binary tournament, elitist 2N → N reduction and
//!   parallel fitness evaluation over scoped threads;
//! - [`rng`]: the seeded generator (the whole run is fixed by `Config::seed`, whatever the
//!   thread count).
//!
//! ```
//! use nsga2::{run, Config, Problem, Var};
//! struct Schaffer(Vec<Var>);
//! impl Problem for Schaffer {
//!     fn vars(&self) -> &[Var] { &self.0 }
//!     fn evaluate(&self, x: &[f64]) -> Vec<f64> { vec![x[0] * x[0], (x[0] - 2.0).powi(2)] }
//! }
//! let p = Schaffer(vec![Var::real(-10.0, 10.0)]);
//! let out = run(&p, &Config { pop_size: 20, generations: 20, ..Config::default() }, |_, _| {});
//! assert!(out.front().iter().all(|i| (-0.2..=2.2).contains(&i.x[0])));
//! ```

pub mod algorithm;
pub mod operators;
pub mod rng;
pub mod sort;

pub use algorithm::{
    evaluate_all, offspring, rank_population, reduce, run, Config, Individual, Outcome, Problem,
};
pub use operators::{laplace_crossover, power_mutation, truncate, OperatorParams, Var};
pub use rng::Rng;
pub use sort::{crowding_distance, dominates, fast_non_dominated_sort, hypervolume_2d};
