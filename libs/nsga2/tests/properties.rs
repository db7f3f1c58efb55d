//! Property tests: non-dominated sorting against a brute-force definition, operators keep
//! the bounds, truncation yields integers.

use nsga2::{
    dominates, fast_non_dominated_sort, laplace_crossover, power_mutation, truncate,
    OperatorParams, Rng, Var,
};
use proptest::prelude::*;

/// Brute force: front k = members not dominated by any member outside fronts < k.
fn brute_fronts(objs: &[Vec<f64>]) -> Vec<usize> {
    let n = objs.len();
    let mut rank = vec![usize::MAX; n];
    let mut k = 0;
    while rank.contains(&usize::MAX) {
        let left: Vec<usize> = (0..n).filter(|&i| rank[i] == usize::MAX).collect();
        for &i in &left {
            if !left.iter().any(|&j| dominates(&objs[j], &objs[i])) {
                rank[i] = k;
            }
        }
        k += 1;
    }
    rank
}

proptest! {
    #[test]
    fn sort_matches_brute_force(
        pts in prop::collection::vec(prop::collection::vec(0u8..6, 3), 1..40)
    ) {
        // Small integer grids produce many ties and equal points.
        let objs: Vec<Vec<f64>> = pts.iter().map(|p| p.iter().map(|&v| v as f64).collect()).collect();
        let fronts = fast_non_dominated_sort(&objs);
        let mut rank = vec![usize::MAX; objs.len()];
        for (k, f) in fronts.iter().enumerate() {
            for &i in f {
                prop_assert_eq!(rank[i], usize::MAX);
                rank[i] = k;
            }
        }
        prop_assert_eq!(rank, brute_fronts(&objs));
    }

    #[test]
    fn operators_keep_bounds(seed in any::<u64>(), lo in -5.0f64..5.0, w in 0.0f64..10.0,
                             ilo in -5i64..5, iw in 0i64..6) {
        let mut rng = Rng::new(seed);
        let vars = [Var::real(lo, lo + w), Var::int(ilo, ilo + iw)];
        let op = OperatorParams::default();
        for _ in 0..50 {
            let p1: Vec<f64> = vars.iter().map(|v| v.sample(&mut rng)).collect();
            let p2: Vec<f64> = vars.iter().map(|v| v.sample(&mut rng)).collect();
            let (c1, c2) = laplace_crossover(&vars, &p1, &p2, &op, &mut rng);
            for c in [&c1, &c2] {
                for (v, &g) in vars.iter().zip(c.iter()) {
                    prop_assert!(g >= v.lo && g <= v.hi);
                    if v.integer { prop_assert_eq!(g.fract(), 0.0); }
                    let m = power_mutation(v, g, &op, &mut rng);
                    prop_assert!(m >= v.lo && m <= v.hi);
                    if v.integer { prop_assert_eq!(m.fract(), 0.0); }
                }
            }
        }
    }

    #[test]
    fn truncation_gives_nearby_integers(seed in any::<u64>(), y in -100.0f64..100.0) {
        let mut rng = Rng::new(seed);
        let t = truncate(y, &mut rng);
        prop_assert_eq!(t.fract(), 0.0);
        prop_assert!((t - y.round()).abs() <= 1.0);
        prop_assert_eq!(truncate(y.round(), &mut rng), y.round());
    }
}

#[test]
fn truncation_spreads_over_three_values() {
    let mut rng = Rng::new(5);
    let mut counts = [0usize; 3];
    for _ in 0..3000 {
        let t = truncate(2.3, &mut rng);
        counts[(t - 1.0) as usize] += 1;
    }
    for c in counts {
        assert!((800..1200).contains(&c), "{counts:?}");
    }
}

/// The ask step of the placement problem's chromosome (20 integer genes in 1..=20): every
/// offspring gene is an integer inside the bounds, and the same generator state gives the
/// same offspring.
#[test]
fn offspring_of_integer_genes_stay_integers_in_bounds() {
    use nsga2::{offspring, rank_population, Config, Individual, Rng, Var};
    let vars = vec![Var::int(1, 20); 7];
    let mut rng = Rng::new(3);
    let mut pop: Vec<Individual> = (0..12)
        .map(|k| {
            let x: Vec<f64> = vars.iter().map(|v| v.sample(&mut rng)).collect();
            let f = vec![x.iter().sum::<f64>(), (k as f64 - 6.0).abs()];
            Individual {
                x,
                f,
                rank: 0,
                crowding: 0.0,
            }
        })
        .collect();
    rank_population(&mut pop);
    let cfg = Config::default();
    let a = offspring(&pop, &vars, &cfg, &mut Rng::new(9));
    let b = offspring(&pop, &vars, &cfg, &mut Rng::new(9));
    assert_eq!(a, b);
    assert_eq!(a.len(), pop.len());
    for x in &a {
        for &g in x {
            assert!(g.fract() == 0.0 && (1.0..=20.0).contains(&g), "{g}");
        }
    }
}
