//! Misuse checks of `fmi2Instantiate` arguments (null pointers, wrong GUID, wrong
//! fmuType, odd resource locations, no logger) and of null or garbage components.

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

use super::capture::LogSink;
use super::misuse::Checker;
use super::oracle::Op;
use crate::ffi::*;
use crate::model::Fmi2Model;

pub(super) fn instantiate_args<M: Fmi2Model>(ck: &mut Checker<M>) {
    let h = ck.h;
    let cb = h.callbacks();
    let (name, guid, loc) = (
        Some(h.name.as_c_str()),
        Some(h.guid.as_c_str()),
        Some(h.location.as_c_str()),
    );
    let expect_null = |ck: &mut Checker<M>, what: &str, c: fmi2Component| {
        ck.report.checks += 1;
        assert!(
            c.is_null(),
            "conformance: fmi2Instantiate with {what} must return NULL"
        );
    };
    expect_null(
        ck,
        "functions = NULL",
        h.instantiate_with(name, fmi2CoSimulation, guid, loc, null()),
    );
    let mut bad_guids: Vec<CString> = vec![
        CString::default(),
        CString::new(format!("{} ", M::GUID)).unwrap_or_default(),
        CString::new(&M::GUID[1.min(M::GUID.len())..]).unwrap_or_default(),
        CString::new("{00000000-0000-0000-0000-000000000000}").unwrap_or_default(),
    ];
    let flipped: String = M::GUID
        .chars()
        .map(|c| {
            if c.is_ascii_lowercase() {
                c.to_ascii_uppercase()
            } else {
                c.to_ascii_lowercase()
            }
        })
        .collect();
    if flipped != M::GUID {
        bad_guids.push(CString::new(flipped).unwrap_or_default());
    }
    let empty = CString::default();
    let mut cases: Vec<(String, Option<&CStr>, fmi2Type, Option<&CStr>)> = vec![
        ("instanceName = NULL".into(), None, fmi2CoSimulation, guid),
        (
            "instanceName = \"\"".into(),
            Some(empty.as_c_str()),
            fmi2CoSimulation,
            guid,
        ),
        ("fmuGUID = NULL".into(), name, fmi2CoSimulation, None),
        (
            "fmuType = fmi2ModelExchange".into(),
            name,
            fmi2ModelExchange,
            guid,
        ),
        ("fmuType = 2".into(), name, 2, guid),
        ("fmuType = -1".into(), name, -1, guid),
    ];
    for g in &bad_guids {
        if g.as_bytes() != M::GUID.as_bytes() {
            cases.push((
                format!("fmuGUID = {g:?}"),
                name,
                fmi2CoSimulation,
                Some(g.as_c_str()),
            ));
        }
    }
    for (what, n, ty, g) in cases {
        let from = h.sink.len();
        let c = h.instantiate_with(n, ty, g, loc, cb);
        expect_null(ck, &what, c);
        if LogSink::supported() {
            ck.report.checks += 1;
            assert!(
                !h.errors_since(from).is_empty(),
                "conformance: fmi2Instantiate with {what}: no error log line"
            );
        }
    }
    // Resource locations that must not prevent instantiation.
    let locs = [
        "",
        "not a uri",
        "file:///nonexistent%20folder/",
        "http://example.com/r",
    ];
    let mut all: Vec<Option<CString>> = vec![None];
    all.extend(
        locs.iter()
            .map(|l| Some(CString::new(*l).unwrap_or_default())),
    );
    for l in &all {
        let c = h.instantiate_with(name, fmi2CoSimulation, guid, l.as_deref(), cb);
        ck.report.checks += 1;
        assert!(
            !c.is_null(),
            "conformance: fmi2Instantiate with fmuResourceLocation = {l:?} returned NULL"
        );
        h.free(c);
    }
    // A null logger is allowed; bad calls on such an instance must still be safe.
    let quiet = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let c = h.instantiate_with(name, fmi2CoSimulation, guid, loc, &quiet);
    ck.report.checks += 1;
    assert!(
        !c.is_null(),
        "conformance: fmi2Instantiate with logger = NULL returned NULL"
    );
    // SAFETY: `c` is live.
    ck.status(
        "fmi2DoStep in Instantiated without logger",
        unsafe { (h.f.do_step)(c, 0.0, 0.1, fmi2True) },
        fmi2Error,
    );
    h.free(c);
}

pub(super) fn null_component<M: Fmi2Model>(ck: &mut Checker<M>) {
    for op in Op::ALL {
        let s = ck.h.invoke(null_mut(), op, 0.0);
        ck.status(&format!("{op:?} with c = NULL"), s, fmi2Error);
    }
    // SAFETY: freeing NULL is a no-op.
    unsafe { (ck.h.f.free_instance)(null_mut()) };
    // Obvious garbage (not an instance of this layer) is refused, not used.
    let mut garbage = [0u64; 64];
    let s = ck.h.invoke(garbage.as_mut_ptr().cast(), Op::Terminate, 0.0);
    ck.status("fmi2Terminate with a garbage component", s, fmi2Error);
}
