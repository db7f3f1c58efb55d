//! ns per `fmi2DoStep` of the `mr_damper` FMU through its exported C functions (in-process):
//! h = 0.005 s, stroke 0.1 m sin(2π f t) at f = 1 Hz (and 2 Hz), voltage 10 V, modified
//! Bouc–Wen. Each step sets x, v, voltage with one fmi2SetReal, calls fmi2DoStep and reads
//! force with one fmi2GetReal; only the fmi2DoStep calls are timed. Median of 9 repeats of
//! 20 s (4000 steps).
//!
//! `cargo bench -p mr-damper-fmu --bench do_step`

use fmi2_export::ffi::*;
use std::ffi::CString;
use std::hint::black_box;
use std::time::{Duration, Instant};

fn run(f: &Fmi2Functions, freq: f64) -> f64 {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(<mr_damper_fmu::MrDamperFmu as fmi2_export::Fmi2Model>::GUID).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let h = 0.005;
    let steps = 4000;
    let w = 2.0 * std::f64::consts::PI * freq;
    let mut samples = Vec::new();
    for _ in 0..9 {
        unsafe {
            let c = (f.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                fmi2False,
                fmi2False,
            );
            assert!(!c.is_null());
            assert_eq!(
                (f.setup_experiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!((f.enter_initialization_mode)(c), fmi2OK);
            assert_eq!((f.exit_initialization_mode)(c), fmi2OK);
            let vrs_in = [0u32, 1, 2];
            let vr_force = [10u32];
            let mut force = [0.0];
            let mut total = Duration::ZERO;
            for k in 0..steps {
                let t = k as f64 * h;
                let inp = [0.1 * (w * t).sin(), 0.1 * w * (w * t).cos(), 10.0];
                assert_eq!((f.set_real)(c, vrs_in.as_ptr(), 3, inp.as_ptr()), fmi2OK);
                let start = Instant::now();
                let status = (f.do_step)(black_box(c), t, h, fmi2True);
                total += start.elapsed();
                assert_eq!(status, fmi2OK);
                (f.get_real)(c, vr_force.as_ptr(), 1, force.as_mut_ptr());
                black_box(force[0]);
            }
            (f.terminate)(c);
            (f.free_instance)(c);
            samples.push(total.as_nanos() as f64 / steps as f64);
        }
    }
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

fn main() {
    let f = fmi2_export::fmi2_functions!(mr_damper_fmu);
    for freq in [1.0, 2.0] {
        let ns = run(&f, freq);
        println!(
            "| mr_damper fmi2DoStep (modified Bouc-Wen, h = 0.005 s, 0.1 m @ {freq} Hz, 10 V) | {ns:.0} ns/step | median of 9 × 4000 steps, `cargo bench -p mr-damper-fmu --bench do_step` |"
        );
    }
}
