//! Cost of FMU states of the `building` FMU through its exported C functions (in-process),
//! against one `fmi2DoStep`: the rollback coupling saves every slave before a macro step and
//! restores it for each repetition, so get + set is its overhead per iteration.
//!
//! The frame is first driven for 2 s (400 steps of h = 0.005 s, ag = 3 sin(2π·1.3 t) m/s²,
//! hinges yielding). Then, 2000 times each: `fmi2DoStep` (with state restored before each,
//! so every step does the same work), `fmi2GetFMUstate` over an existing state,
//! `fmi2SetFMUstate`, `fmi2GetFMUstate` into a new state + `fmi2FreeFMUstate`, and
//! serialise (size + bytes, a fresh state each time) / deserialise over an existing state.
//! Median of 5 repeats, µs per call.
//!
//! `cargo bench -p building-fmu --bench fmu_state`

use fmi2_export::ffi::*;
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null_mut;
use std::time::Instant;

const H: f64 = 0.005;
const N: usize = 2000;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// µs per call of `op`, median of 5 repeats of N calls.
fn time(mut op: impl FnMut()) -> f64 {
    median(
        (0..5)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..N {
                    op();
                }
                t.elapsed().as_secs_f64() * 1e6 / N as f64
            })
            .collect(),
    )
}

fn main() {
    let f = fmi2_export::fmi2_functions!(building_fmu);
    let name = CString::new("bench").unwrap();
    let guid = CString::new(<building_fmu::BuildingFmu as fmi2_export::Fmi2Model>::GUID).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid strings, callbacks and out pointers; `c` stays live until freed.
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
        let vr_ag = [0u32];
        let k0 = 400;
        for k in 0..k0 {
            let t = k as f64 * H;
            let ag = [3.0 * (2.0 * std::f64::consts::PI * 1.3 * t).sin()];
            assert_eq!((f.set_real)(c, vr_ag.as_ptr(), 1, ag.as_ptr()), fmi2OK);
            assert_eq!((f.do_step)(c, t, H, fmi2False), fmi2OK);
        }
        let t0 = k0 as f64 * H;
        let mut s = null_mut();
        assert_eq!((f.get_fmu_state)(c, &mut s), fmi2OK);

        let step = time(|| {
            assert_eq!((f.set_fmu_state)(c, s), fmi2OK);
            assert_eq!((f.do_step)(black_box(c), t0, H, fmi2False), fmi2OK);
        });
        let set = time(|| assert_eq!((f.set_fmu_state)(black_box(c), s), fmi2OK));
        let get = time(|| assert_eq!((f.get_fmu_state)(black_box(c), &mut s), fmi2OK));
        let get_new = time(|| {
            let mut n = null_mut();
            assert_eq!((f.get_fmu_state)(black_box(c), &mut n), fmi2OK);
            assert_eq!((f.free_fmu_state)(c, &mut n), fmi2OK);
        });
        let mut size = 0;
        let mut bytes = Vec::new();
        let serialize = time(|| {
            let mut n = null_mut();
            assert_eq!((f.get_fmu_state)(c, &mut n), fmi2OK);
            assert_eq!((f.serialized_fmu_state_size)(c, n, &mut size), fmi2OK);
            bytes.resize(size, 0u8);
            assert_eq!(
                (f.serialize_fmu_state)(c, n, bytes.as_mut_ptr().cast(), size),
                fmi2OK
            );
            assert_eq!((f.free_fmu_state)(c, &mut n), fmi2OK);
        }) - get_new;
        let deserialize = time(|| {
            assert_eq!(
                (f.de_serialize_fmu_state)(c, bytes.as_ptr().cast(), size, &mut s),
                fmi2OK
            );
        });
        println!("building FMU, state after 2 s of strong ground motion (h = {H} s)");
        println!(
            "fmi2DoStep (after a set)           {:8.2} µs  (set + step {step:.2} − set)",
            step - set
        );
        println!("fmi2GetFMUstate over a state       {get:8.2} µs");
        println!("fmi2SetFMUstate                    {set:8.2} µs");
        println!(
            "get + set (one rollback)           {:8.2} µs  = {:.2} steps",
            get + set,
            (get + set) / (step - set)
        );
        println!("fmi2GetFMUstate new + free         {get_new:8.2} µs");
        println!("serialise (size + bytes)           {serialize:8.2} µs  ({size} bytes)");
        println!("fmi2DeSerializeFMUstate (in place) {deserialize:8.2} µs");
        assert_eq!((f.free_fmu_state)(c, &mut s), fmi2OK);
        (f.free_instance)(c);
    }
}
