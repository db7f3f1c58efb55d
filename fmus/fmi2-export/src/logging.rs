//! Messages to the importer's `fmi2CallbackLogger`.
//!
//! The logger is printf-style and variadic. This layer **always** passes `"%s"` as the
//! `message` (format) argument and the text as the one variadic argument, so a `%` in a
//! message (a path, a model error, an instance name) is never interpreted. Interior NUL
//! bytes are replaced by `?`, since C strings cannot carry them.
//!
//! Categories (declare them in `<LogCategories>` of modelDescription.xml, see
//! [`LOG_CATEGORIES`]):
//! - `logStatusError`, `logStatusFatal`: calls that return fmi2Error / fmi2Fatal. These are
//!   **always** emitted, whatever `loggingOn` and `fmi2SetDebugLogging` say: the standard
//!   expects the logger to have explained every fmi2Error/fmi2Fatal, and errors are rare.
//! - `logStatusWarning`: warnings (e.g. an unparsable resource location). Emitted when the
//!   category is enabled.
//! - `logAll`: a trace of every call. Emitted when the category is enabled.
//!
//! `loggingOn` of `fmi2Instantiate` enables or disables all categories; after that,
//! `fmi2SetDebugLogging(on, 0, _)` does the same, and with a list of categories it switches
//! only those. A null logger callback is allowed: nothing is then emitted.

use std::ffi::CString;
use std::os::raw::c_char;

use crate::ffi::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Error, fmi2Fatal, fmi2OK, fmi2Status,
    fmi2Warning,
};

/// A log category of this layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Warning = 0,
    Error = 1,
    Fatal = 2,
    All = 3,
}

/// Category names and descriptions, for `<LogCategories>`.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    ("logStatusWarning", "Warnings"),
    ("logStatusError", "Errors (always logged)"),
    ("logStatusFatal", "Fatal errors (always logged)"),
    ("logAll", "Trace of every fmi2 call"),
];

const CATEGORY_C_NAMES: [&std::ffi::CStr; 4] = [
    c"logStatusWarning",
    c"logStatusError",
    c"logStatusFatal",
    c"logAll",
];

impl Category {
    pub const ALL: [Category; 4] = [
        Category::Warning,
        Category::Error,
        Category::Fatal,
        Category::All,
    ];

    pub fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// Replace NUL bytes so that the text fits in a C string.
pub fn to_c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "?")).expect("NULs were replaced")
}

/// The importer's logger plus the instance name and the enabled categories.
#[derive(Clone)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: u8,
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        let mut l = Self {
            callback,
            env,
            instance_name,
            enabled: 0,
        };
        l.set_all(logging_on);
        l
    }

    pub fn set_all(&mut self, on: bool) {
        self.enabled = if on { 0b1111 } else { 0 };
    }

    pub fn set(&mut self, category: Category, on: bool) {
        if on {
            self.enabled |= category.bit();
        } else {
            self.enabled &= !category.bit();
        }
    }

    /// Whether a message of this category reaches the callback.
    pub fn emits(&self, category: Category) -> bool {
        self.callback.is_some()
            && (matches!(category, Category::Error | Category::Fatal)
                || self.enabled & category.bit() != 0)
    }

    /// Emit `text` with the given status and category (if the category is on).
    pub fn log(&self, status: fmi2Status, category: Category, text: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        if !self.emits(category) {
            return;
        }
        let text = to_c_string(text);
        let format: *const c_char = c"%s".as_ptr();
        // SAFETY: the importer promised a printf-style logger; the format consumes exactly
        // one `char*` argument, which we pass. All strings outlive the call.
        unsafe {
            callback(
                self.env,
                self.instance_name.as_ptr(),
                status,
                CATEGORY_C_NAMES[category as usize].as_ptr(),
                format,
                text.as_ptr(),
            );
        }
    }

    pub fn error(&self, text: &str) {
        self.log(fmi2Error, Category::Error, text);
    }

    pub fn fatal(&self, text: &str) {
        self.log(fmi2Fatal, Category::Fatal, text);
    }

    pub fn warning(&self, text: &str) {
        self.log(fmi2Warning, Category::Warning, text);
    }

    /// A trace line; `text` is only built when `logAll` is on.
    pub fn trace(&self, text: impl FnOnce() -> String) {
        if self.emits(Category::All) {
            self.log(fmi2OK, Category::All, &text());
        }
    }
}
