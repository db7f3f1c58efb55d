//! FMU-state calls of [`super::random`] (models with `canGetAndSetFMUstate`): get into a
//! new state or over a saved one, set a saved state, free one, serialise one and
//! deserialise the bytes into a new state, and bad calls (NULL pointers, garbage bytes).
//!
//! Each sequence keeps its states in a [`Pool`] with the oracle of the moment each was
//! taken; setting a state makes that oracle the current one (phase, experiment, time,
//! stop time), so every later call is checked against the restored instance.

use std::cell::RefCell;
use std::ptr::null_mut;
use std::rc::Rc;

use super::harness::Harness;
use super::oracle::{Op, Oracle};
use super::random::{Planned, Run};
use super::rng::Rng;
use crate::ffi::*;
use crate::fmu_state::can_serialize;
use crate::model::Fmi2Model;

/// A saved state and the oracle of the instance when it was saved.
struct Slot {
    s: fmi2FMUstate,
    oracle: Oracle,
}

/// The live states of one random sequence.
#[derive(Default, Clone)]
pub(super) struct Pool(Rc<RefCell<Vec<Slot>>>);

impl Pool {
    fn len(&self) -> usize {
        self.0.borrow().len()
    }

    fn oracle(&self, i: usize) -> Oracle {
        self.0.borrow()[i].oracle.clone()
    }

    fn state(&self, i: usize) -> fmi2FMUstate {
        self.0.borrow()[i].s
    }

    /// Free every state left (at the end of a sequence, before the instance).
    pub(super) fn free_all<M: Fmi2Model>(&self, h: &Harness<M>, c: fmi2Component) {
        for slot in self.0.borrow_mut().drain(..) {
            let mut s = slot.s;
            // SAFETY: a live state of the live instance `c`.
            let st = unsafe { (h.f.free_fmu_state)(c, &mut s) };
            assert_eq!(
                st, fmi2OK,
                "conformance (random): fmi2FreeFMUstate of a saved state at the end of a sequence"
            );
        }
    }
}

fn planned<M: Fmi2Model>(
    desc: String,
    op: Op,
    bad: Option<String>,
    restore: Option<Oracle>,
    run: Run<M>,
) -> Planned<M> {
    Planned {
        desc,
        op,
        bad,
        success: fmi2OK,
        h: 0.0,
        setup: None,
        restore,
        invoked: false,
        run,
    }
}

/// One random FMU-state call for an instance whose oracle is `o`.
pub(super) fn plan<M: Fmi2Model>(rng: &mut Rng, o: &Oracle, pool: &Pool) -> Planned<M> {
    let n = pool.len();
    let i = if n > 0 { rng.below(n) } else { 0 };
    let p = pool.clone();
    let now = o.clone();
    // SAFETY (every closure): `c` is live; the states are live states of `c` from the
    // pool, or NULL / garbage on purpose.
    match rng.below(8) {
        0 | 1 => planned(
            "fmi2GetFMUstate(new)".into(),
            Op::GetFMUstate,
            None,
            None,
            Box::new(move |h, c| unsafe {
                let mut s = null_mut();
                let st = (h.f.get_fmu_state)(c, &mut s);
                if st == fmi2OK {
                    p.0.borrow_mut().push(Slot { s, oracle: now });
                }
                st
            }),
        ),
        2 if n > 0 => planned(
            format!("fmi2GetFMUstate(over saved state {i})"),
            Op::GetFMUstate,
            None,
            None,
            Box::new(move |h, c| unsafe {
                let mut s = p.state(i);
                let st = (h.f.get_fmu_state)(c, &mut s);
                if st == fmi2OK {
                    p.0.borrow_mut()[i].oracle = now;
                }
                st
            }),
        ),
        3 | 4 if n > 0 => planned(
            format!(
                "fmi2SetFMUstate(saved state {i}, phase {:?})",
                pool.oracle(i).phase
            ),
            Op::SetFMUstate,
            None,
            Some(pool.oracle(i)),
            Box::new(move |h, c| unsafe { (h.f.set_fmu_state)(c, p.state(i)) }),
        ),
        5 if n > 0 => planned(
            format!("fmi2FreeFMUstate(saved state {i})"),
            Op::FreeFMUstate,
            None,
            None,
            Box::new(move |h, c| unsafe {
                let mut s = p.state(i);
                let st = (h.f.free_fmu_state)(c, &mut s);
                if st == fmi2OK {
                    assert!(
                        s.is_null(),
                        "fmi2FreeFMUstate returned OK, *FMUstate not NULL"
                    );
                    p.0.borrow_mut().remove(i);
                }
                st
            }),
        ),
        6 if n > 0 => planned(
            format!("serialise saved state {i}, deserialise into a new state"),
            Op::SerializeFMUstate,
            (!can_serialize::<M>()).then(|| "no canSerializeFMUstate".to_string()),
            None,
            Box::new(move |h, c| unsafe {
                let s = p.state(i);
                let mut size = 0;
                let st = (h.f.serialized_fmu_state_size)(c, s, &mut size);
                if st != fmi2OK {
                    return st;
                }
                let mut buf = vec![0u8; size];
                let st = (h.f.serialize_fmu_state)(c, s, buf.as_mut_ptr().cast(), size);
                if st != fmi2OK {
                    return st;
                }
                let mut d = null_mut();
                let st = (h.f.de_serialize_fmu_state)(c, buf.as_ptr().cast(), size, &mut d);
                if st == fmi2OK {
                    let oracle = p.oracle(i);
                    p.0.borrow_mut().push(Slot { s: d, oracle });
                }
                st
            }),
        ),
        _ => {
            let (what, op, run): (&str, Op, Run<M>) = match rng.below(5) {
                0 => (
                    "fmi2SetFMUstate(NULL)",
                    Op::SetFMUstate,
                    Box::new(|h, c| unsafe { (h.f.set_fmu_state)(c, null_mut()) }),
                ),
                1 => (
                    "fmi2GetFMUstate(FMUstate pointer NULL)",
                    Op::GetFMUstate,
                    Box::new(|h, c| unsafe { (h.f.get_fmu_state)(c, null_mut()) }),
                ),
                2 => (
                    "fmi2FreeFMUstate(FMUstate pointer NULL)",
                    Op::FreeFMUstate,
                    Box::new(|h, c| unsafe { (h.f.free_fmu_state)(c, null_mut()) }),
                ),
                3 => (
                    "fmi2SerializedFMUstateSize(NULL state)",
                    Op::SerializedFMUstateSize,
                    Box::new(|h, c| unsafe {
                        (h.f.serialized_fmu_state_size)(c, null_mut(), &mut 0)
                    }),
                ),
                _ => (
                    "fmi2DeSerializeFMUstate(16 garbage bytes)",
                    Op::DeSerializeFMUstate,
                    Box::new(|h, c| unsafe {
                        let mut d = null_mut();
                        let st = (h.f.de_serialize_fmu_state)(
                            c,
                            [0x42u8; 16].as_ptr().cast(),
                            16,
                            &mut d,
                        );
                        assert!(
                            d.is_null(),
                            "a refused fmi2DeSerializeFMUstate wrote a state"
                        );
                        st
                    }),
                ),
            };
            planned(
                what.into(),
                op,
                Some("bad FMU-state call".into()),
                None,
                run,
            )
        }
    }
}
