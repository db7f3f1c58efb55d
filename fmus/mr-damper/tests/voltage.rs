//! The force grows with the voltage at a fixed motion: the peak force is strictly monotone
//! over 0, 2.5, 5, 7.5, 10 V for every model, and commands above v_max act as v_max.

mod common;
use common::*;
use mr_damper::Params;

#[test]
fn peak_force_grows_with_voltage() {
    let p = Params::default();
    for kind in ALL_MODELS {
        for freq in [0.5, 1.0, 2.0] {
            let peaks: Vec<f64> = [0.0, 2.5, 5.0, 7.5, 10.0]
                .iter()
                .map(|&v| peak_force(&run_sinusoid(kind, p, 0.1, freq, v, 0.005, 800)))
                .collect();
            for w in peaks.windows(2) {
                assert!(w[1] > 1.05 * w[0], "{kind:?} {freq} Hz: {peaks:?}");
            }
            let over = peak_force(&run_sinusoid(kind, p, 0.1, freq, 25.0, 0.005, 800));
            assert_eq!(over, peaks[4]);
        }
    }
}

#[test]
fn modified_bouc_wen_reaches_the_device_rating() {
    // The Table 2-1 damper is a 1000 kN device: at 10 V and ~0.6 m/s its force is of that order.
    let peak = peak_force(&run_sinusoid(
        mr_damper::ModelKind::ModifiedBoucWen,
        Params::default(),
        0.1,
        1.0,
        10.0,
        0.005,
        800,
    ));
    assert!((5e5..3e6).contains(&peak), "{peak}");
}
