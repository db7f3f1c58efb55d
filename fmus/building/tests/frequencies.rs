//! Natural frequencies against the benchmark's evaluation model.

use building::modal::{self, ModeKind};
use building::{Frame, Params};

const BENCHMARK_HZ: [f64; 10] = [
    0.261, 0.753, 1.299, 1.827, 2.398, 2.442, 2.923, 3.006, 3.632, 3.683,
];

fn table(e: f64) -> Vec<(f64, ModeKind, f64)> {
    let frame = Frame::benchmark(Params {
        e,
        ..Params::default()
    });
    modal::modes(&frame)
        .iter()
        .take(10)
        .map(|m| (m.frequency_hz(), m.kind, m.lateral_share))
        .collect()
}

#[test]
fn frequencies_match_the_benchmark() {
    for e in [204e9, 199e9] {
        println!("E = {} GPa", e / 1e9);
        for (k, (f, kind, share)) in table(e).iter().enumerate() {
            println!(
                "mode {:2}: {:.4} Hz  benchmark {:.3}  diff {:+.2} %  {:?} ({:.2})",
                k + 1,
                f,
                BENCHMARK_HZ[k],
                100.0 * (f / BENCHMARK_HZ[k] - 1.0),
                kind,
                share
            );
        }
    }
    let t = table(Params::default().e);
    for (k, (f, _, _)) in t.iter().enumerate() {
        let tol = if k < 5 { 0.02 } else { 0.04 };
        let diff = (f / BENCHMARK_HZ[k] - 1.0).abs();
        assert!(
            diff <= tol,
            "mode {}: {f} Hz vs {} ({:.2} %)",
            k + 1,
            BENCHMARK_HZ[k],
            100.0 * diff
        );
    }
}
