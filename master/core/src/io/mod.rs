//! CSV input tables and result files, with fmpy's semantics and format, and where a
//! command finds its input files ([`locate`]).

pub mod input;
pub mod locate;
pub mod output;
pub mod result_file;
pub mod stdout;

pub use input::{isclose, InputTable};
pub use output::{format_repr, CsvWriter};
pub use result_file::ResultFile;
pub use stdout::StdoutSink;
