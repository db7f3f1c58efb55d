//! Quick scan (development): scores of old vs new for a few seeds.
use identifier::studies::robust::{amff, score, Case};
mod common;
fn main() {
    let rec = common::el_centro();
    let seeds: Vec<u64> = std::env::var("SEEDS")
        .ok()
        .map(|s| s.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![1, 2]);
    for case in Case::ALL {
        let s = case.plant(Some(&rec)).unwrap();
        for noise in [0.01, 0.03, 0.05] {
            for robust in [false, true] {
                for &seed in &seeds {
                    let h = amff(&s, case, robust, noise, seed).unwrap();
                    let sc = score(&h, case.masses().len());
                    println!(
                        "{} n={noise} robust={robust} seed={seed}: {:?}",
                        case.name(),
                        sc
                    );
                }
            }
        }
    }
}
