//! A logger callback that records messages, for tests.
//!
//! **Test-only ABI trick.** `fmi2CallbackLogger` is C-variadic, and stable Rust cannot
//! define a variadic function. The layer always calls the logger as
//! `logger(env, name, status, category, "%s", text)`, so the callback here is an ordinary
//! `extern "C"` function with six parameters, the last one the `char*` text, transmuted to
//! the variadic pointer type. On x86_64 (System V and Windows) and on non-Apple aarch64 a
//! variadic call passes its first variadic pointer argument exactly where a non-variadic
//! callee expects its sixth parameter, so the callee reads it correctly. On other targets
//! (e.g. Apple aarch64, where variadic arguments go on the stack) [`capture_logger`]
//! returns `None` and [`LogSink::supported`] is false: nothing is recorded and the suites
//! skip their log checks. Never use this trick in production code.

use std::ffi::CStr;
use std::os::raw::{c_char, c_void};
use std::sync::Mutex;

use crate::ffi::{fmi2CallbackLogger, fmi2Status, fmi2String};

/// One recorded logger call.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogRecord {
    pub instance_name: String,
    pub status: fmi2Status,
    pub category: String,
    /// The formatted text (the argument of `"%s"`).
    pub message: String,
    /// The format string the FMU passed; must be `"%s"`.
    pub format: String,
}

/// Where the capturing logger stores records; pass its address as
/// `componentEnvironment` (see [`LogSink::env`]).
#[derive(Debug, Default)]
pub struct LogSink {
    records: Mutex<Vec<LogRecord>>,
}

impl LogSink {
    pub fn new() -> Self {
        Self::default()
    }

    /// Whether [`capture_logger`] works on this target.
    pub const fn supported() -> bool {
        cfg!(any(
            target_arch = "x86_64",
            all(target_arch = "aarch64", not(target_vendor = "apple"))
        ))
    }

    /// The `componentEnvironment` pointer for this sink. The sink must outlive every
    /// instance created with it (keep it boxed or otherwise pinned).
    pub fn env(&self) -> *mut c_void {
        self as *const Self as *mut c_void
    }

    pub fn records(&self) -> Vec<LogRecord> {
        self.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    pub fn len(&self) -> usize {
        self.records.lock().map(|r| r.len()).unwrap_or(0)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn clear(&self) {
        if let Ok(mut r) = self.records.lock() {
            r.clear();
        }
    }

    /// Records from index `from` on.
    pub fn since(&self, from: usize) -> Vec<LogRecord> {
        self.records
            .lock()
            .map(|r| r.get(from..).map(<[_]>::to_vec).unwrap_or_default())
            .unwrap_or_default()
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        // SAFETY: the FMU passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

type SixArgLogger = unsafe extern "C" fn(
    *mut c_void,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

unsafe extern "C" fn record(
    env: *mut c_void,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is the address of a live LogSink (contract of `LogSink::env`).
    let sink = unsafe { &*(env as *const LogSink) };
    let format = text(format);
    // Only "%s" is supported; with any other format the variadic argument may not exist.
    let message = if format == "%s" {
        text(arg)
    } else {
        format.clone()
    };
    let rec = LogRecord {
        instance_name: text(instance_name),
        status,
        category: text(category),
        message,
        format,
    };
    if let Ok(mut r) = sink.records.lock() {
        r.push(rec);
    }
}

/// The capturing logger (see the module docs for why and where it works).
pub fn capture_logger() -> fmi2CallbackLogger {
    if !LogSink::supported() {
        return None;
    }
    let f: SixArgLogger = record;
    // SAFETY: test-only ABI trick, valid on the targets of `LogSink::supported`.
    Some(unsafe { std::mem::transmute::<SixArgLogger, VariadicLogger>(f) })
}

type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
