//! Energy: the absorbed energy per cycle is positive for every model and voltage; the
//! `energy` output agrees with an independent trapezoidal ∮F dx of the sampled force
//! history; `power` = force·v.

mod common;
use common::*;
use mr_damper::Params;

#[test]
fn energy_per_cycle_is_positive_and_matches_the_loop_area() {
    let p = Params::default();
    let (amp, freq, h): (f64, f64, f64) = (0.1, 1.0, 0.0005);
    let per_cycle = (1.0 / freq / h).round() as usize;
    for kind in ALL_MODELS {
        for voltage in [0.0, 2.5, 5.0, 7.5, 10.0] {
            // Three cycles; the third (steady) one is checked.
            let s = run_sinusoid(kind, p, amp, freq, voltage, h, 3 * per_cycle);
            let cyc = &s[2 * per_cycle - 1..3 * per_cycle];
            let e_out = cyc.last().unwrap().out.energy - cyc[0].out.energy;
            // Loop area from the samples at the step ends, x at the step ends.
            let mut area = 0.0;
            for w in cyc.windows(2) {
                let xa = sinusoid(amp, freq, w[0].t, 0.0).x;
                let xb = sinusoid(amp, freq, w[1].t, 0.0).x;
                area += 0.5 * (w[0].out.force + w[1].out.force) * (xb - xa);
            }
            assert!(e_out > 0.0, "{kind:?} {voltage} V: {e_out}");
            assert!(
                (e_out - area).abs() < 0.01 * e_out,
                "{kind:?} {voltage} V: energy {e_out} vs loop area {area}"
            );
            for x in cyc {
                let pw = x.out.force * x.inputs.v;
                assert!((x.out.power - pw).abs() <= 1e-12 * pw.abs().max(1.0));
            }
        }
    }
}
