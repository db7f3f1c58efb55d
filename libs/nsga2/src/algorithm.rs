//! The NSGA-II loop (Deb et al. 2002; thesis §2.3.1.5) with MI-LXPM operators (§3.3).
//!
//! 1. P₀: N random individuals within the bounds, evaluated.
//! 2. Each generation: N offspring from parents chosen by binary tournament on the crowded
//!    comparison (lower rank wins; same rank: larger crowding distance wins); pairs are
//!    crossed with probability p_c (Laplace crossover, else copied), then every gene is
//!    mutated with probability p_m (power mutation); integer genes are truncated.
//! 3. Offspring evaluated in parallel (`threads` scoped threads, dynamic index sharing; the
//!    result does not depend on the number of threads).
//! 4. Elitist reduction: parents ∪ offspring (2N) sorted into fronts; fronts are taken whole
//!    while they fit, the last one by decreasing crowding distance, down to N.

use crate::operators::{laplace_crossover, power_mutation, OperatorParams, Var};
use crate::rng::Rng;
use crate::sort::{crowding_distance, fast_non_dominated_sort};
use std::sync::atomic::{AtomicUsize, Ordering};

/// A multi-objective minimisation problem.
pub trait Problem: Sync {
    /// The genes (bounds and integer flags).
    fn vars(&self) -> &[Var];
    /// The objective values of `x` (all minimised; same length for every x).
    fn evaluate(&self, x: &[f64]) -> Vec<f64>;
}

/// Run settings (defaults: Table 2-2, N = 40, 60 generations, p_c 0.8, p_m 0.1, 2 threads).
#[derive(Debug, Clone)]
pub struct Config {
    /// Population size N (even numbers work best).
    pub pop_size: usize,
    /// Number of generations after the initial population.
    pub generations: usize,
    /// Crossover probability per pair.
    pub crossover_prob: f64,
    /// Mutation probability per gene.
    pub mutation_prob: f64,
    /// Operator constants.
    pub op: OperatorParams,
    /// Seed of the whole run.
    pub seed: u64,
    /// Worker threads for the fitness evaluation (≥ 1).
    pub threads: usize,
    /// Individuals placed in the initial population before the random ones.
    pub initial: Vec<Vec<f64>>,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            pop_size: 40,
            generations: 60,
            crossover_prob: 0.8,
            mutation_prob: 0.1,
            op: OperatorParams::default(),
            seed: 1,
            threads: 2,
            initial: Vec::new(),
        }
    }
}

/// One member of a population.
#[derive(Debug, Clone, PartialEq)]
pub struct Individual {
    /// Genes.
    pub x: Vec<f64>,
    /// Objective values.
    pub f: Vec<f64>,
    /// Front number (0 = non-dominated).
    pub rank: usize,
    /// Crowding distance within its front.
    pub crowding: f64,
}

/// The final population and run statistics.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Final population (N), sorted by rank then decreasing crowding distance.
    pub population: Vec<Individual>,
    /// Number of objective evaluations.
    pub evaluations: usize,
}

impl Outcome {
    /// The first front (rank 0) of the final population.
    pub fn front(&self) -> Vec<&Individual> {
        self.population.iter().filter(|i| i.rank == 0).collect()
    }
}

/// Evaluate every x in `xs` on `threads` threads; results in the order of `xs`.
pub fn evaluate_all<P: Problem + ?Sized>(
    problem: &P,
    xs: &[Vec<f64>],
    threads: usize,
) -> Vec<Vec<f64>> {
    let threads = threads.max(1).min(xs.len().max(1));
    if threads == 1 {
        return xs.iter().map(|x| problem.evaluate(x)).collect();
    }
    let next = AtomicUsize::new(0);
    let mut out: Vec<(usize, Vec<f64>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut local = Vec::new();
                    loop {
                        let i = next.fetch_add(1, Ordering::Relaxed);
                        if i >= xs.len() {
                            break local;
                        }
                        local.push((i, problem.evaluate(&xs[i])));
                    }
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("fitness evaluation panicked"))
            .collect()
    });
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, f)| f).collect()
}

/// Assign ranks and crowding distances to `pop` in place.
pub fn rank_population(pop: &mut [Individual]) {
    let objs: Vec<Vec<f64>> = pop.iter().map(|i| i.f.clone()).collect();
    for (r, front) in fast_non_dominated_sort(&objs).iter().enumerate() {
        let cd = crowding_distance(&objs, front);
        for (k, &i) in front.iter().enumerate() {
            pop[i].rank = r;
            pop[i].crowding = cd[k];
        }
    }
}

/// Crowded comparison: true when `a` is preferred to `b`.
fn better(a: &Individual, b: &Individual) -> bool {
    a.rank < b.rank || (a.rank == b.rank && a.crowding > b.crowding)
}

fn tournament<'a>(pop: &'a [Individual], rng: &mut Rng) -> &'a Individual {
    let a = &pop[rng.below(pop.len())];
    let b = &pop[rng.below(pop.len())];
    if better(b, a) {
        b
    } else {
        a
    }
}

/// Elitist 2N → N reduction: whole fronts, the last by decreasing crowding distance.
pub fn reduce(mut all: Vec<Individual>, n: usize) -> Vec<Individual> {
    rank_population(&mut all);
    all.sort_by(|a, b| a.rank.cmp(&b.rank).then(b.crowding.total_cmp(&a.crowding)));
    all.truncate(n);
    all
}

/// The "ask" step of one generation: `pop.len()` offspring of `pop` (ranked and crowded, as
/// [`reduce`] leaves it) by binary tournament, Laplace crossover with probability
/// `cfg.crossover_prob` per pair and power mutation with probability `cfg.mutation_prob` per
/// gene, integer genes truncated. The draws come from `rng` only, so a caller that derives
/// `rng` from the seed and the generation can stop and resume anywhere between generations.
pub fn offspring(pop: &[Individual], vars: &[Var], cfg: &Config, rng: &mut Rng) -> Vec<Vec<f64>> {
    let n = pop.len();
    let mut kids: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
    while kids.len() < n {
        let p1 = tournament(pop, rng).x.clone();
        let p2 = tournament(pop, rng).x.clone();
        let (mut c1, mut c2) = if rng.uniform() < cfg.crossover_prob {
            laplace_crossover(vars, &p1, &p2, &cfg.op, rng)
        } else {
            (p1, p2)
        };
        for c in [&mut c1, &mut c2] {
            for (i, v) in vars.iter().enumerate() {
                if rng.uniform() < cfg.mutation_prob {
                    c[i] = power_mutation(v, c[i], &cfg.op, rng);
                }
            }
        }
        kids.push(c1);
        kids.push(c2);
    }
    kids.truncate(n);
    kids
}

/// Run NSGA-II on `problem`. `on_generation(g, population)` is called after each generation
/// (g = 0 for the initial population).
pub fn run<P: Problem + ?Sized>(
    problem: &P,
    cfg: &Config,
    mut on_generation: impl FnMut(usize, &[Individual]),
) -> Outcome {
    let vars = problem.vars();
    let n = cfg.pop_size.max(2);
    let mut rng = Rng::new(cfg.seed);
    let mut xs: Vec<Vec<f64>> = cfg
        .initial
        .iter()
        .take(n)
        .map(|x| {
            vars.iter()
                .zip(x)
                .map(|(v, &g)| g.clamp(v.lo, v.hi))
                .collect()
        })
        .collect();
    while xs.len() < n {
        xs.push(vars.iter().map(|v| v.sample(&mut rng)).collect());
    }
    let fs = evaluate_all(problem, &xs, cfg.threads);
    let mut evaluations = xs.len();
    let mut pop: Vec<Individual> = xs
        .into_iter()
        .zip(fs)
        .map(|(x, f)| Individual {
            x,
            f,
            rank: 0,
            crowding: 0.0,
        })
        .collect();
    pop = reduce(pop, n);
    on_generation(0, &pop);
    for g in 1..=cfg.generations {
        let kids = offspring(&pop, vars, cfg, &mut rng);
        let fs = evaluate_all(problem, &kids, cfg.threads);
        evaluations += kids.len();
        let mut all = pop;
        all.extend(kids.into_iter().zip(fs).map(|(x, f)| Individual {
            x,
            f,
            rank: 0,
            crowding: 0.0,
        }));
        pop = reduce(all, n);
        on_generation(g, &pop);
    }
    Outcome {
        population: pop,
        evaluations,
    }
}
