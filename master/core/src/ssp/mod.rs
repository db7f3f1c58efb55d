//! SSP 1.0 (System Structure and Parameterization): read a `.ssp` archive or a folder with
//! `SystemStructure.ssd` into a [`SystemSpec`](crate::system::SystemSpec), and write a [`SystemSpec`](crate::system::SystemSpec) as a
//! self-contained `.ssp` (SSD + `resources/*.fmu`) that fmpy and libcosim read.
//!
//! Supported when reading (namespace prefixes are ignored):
//! - `ssd:System/ssd:Elements/ssd:Component` with `source` (relative to the SSP root, or
//!   absolute), its `Connectors` (kept as exposed variables), `ParameterBindings` inline
//!   (`ssd:ParameterValues/ssv:ParameterSet`) or from an `.ssv` file (`source`), with an
//!   optional `prefix` stripped from the parameter names;
//! - system-level `ParameterBindings` whose names are `instance.variable`;
//! - `ssd:Connection` between two components, with `ssc:LinearTransformation factor offset`;
//! - `ssd:DefaultExperiment startTime stopTime` and the OSP annotation
//!   `osp:FixedStepAlgorithm baseStepSize`;
//! - a component's step multiple from the annotation
//!   `<ssc:Annotation type="com.github.cosim"><cosim:StepMultiple value="2"/>`, and what its
//!   inputs hold over a step from `<cosim:InputHold mode="average"/>` (`latest` or `average`,
//!   [`crate::system::InputHold`]) in the same annotation;
//! - the exchange the system is meant for from the annotation of `DefaultExperiment`
//!   `<ssc:Annotation type="com.github.cosim"><cosim:Exchange algorithm="gauss-seidel"/>`
//!   (`jacobi`, `gauss-seidel` or `iterated-gauss-seidel`, the last with the optional
//!   attributes `relativeTolerance`, `absoluteTolerance`, `maxIterations`,
//!   `relaxation="aitken|none"`, `predictor="linear|hold"`
//!   ([`crate::algorithm::Iteration::from_attributes`]), into `spec.experiment.algorithm`;
//!   written back by [`write_ssd`], ignored by other tools).
//!
//! Anything else that changes the meaning (nested systems, system connectors in
//! connections, parameter mappings, other transformations) is an error. Every error names
//! the file, the line and the element ([`SspError`]). [`read`] then checks the system
//! against its declarations and its FMUs ([`check`]: connections between declared
//! connectors, `kind` = causality, start values of settable variables); [`validate`] lists
//! every such problem, and instance names that are prefixes of one another (a problem for
//! fmpy only), for `cosim validate SYSTEM`.
//!
//! Writing ([`write_ssp`]) emits what libcosim requires (literal `ssd:`/`ssc:`/`ssv:`
//! prefixes, a type child in every connector, the OSP FixedStepAlgorithm annotation) and
//! writes each component's start values once, in `resources/<instance>.ssv`
//! ([`write_ssv`]), bound from the component with `ParameterBinding source=`: the form that
//! `cosim`, libcosim and fmpy's `read_ssd` all read (fmpy's `simulate_ssp` then needs them
//! as `parameter_set=`, see docs/ssp.md).

pub mod check;
mod read;
mod write;

pub use read::{
    parse_ssd, parse_ssd_mapped, parse_ssv, read, read_unchecked, Declared, ParamAt, SsdMap, Ssp,
};
pub use write::{ssv_file, write_ssd, write_ssp, write_ssv, write_ssvs};

use crate::archive::ArchiveError;
use crate::error::{Error, Result};
use crate::model_description::ModelDescription;
use std::fmt;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Every problem of a system (`.ssp`, SSP folder or `.ssd`): the SSD/SSV files' syntax, then
/// [`check::check_portable`] against the FMUs. Empty: none.
pub fn validate(path: &Path) -> Vec<SspError> {
    match read_unchecked(path) {
        Err(e) => vec![e],
        Ok(s) => check::check_portable(&s.spec, &s.map),
    }
}

/// `modelDescription.xml` of an `.fmu`, read without unpacking it; every error starts with
/// the archive's path.
pub fn fmu_model_description(fmu: &Path) -> Result<ModelDescription> {
    let shown = |m: &dyn fmt::Display| format!("{}: {m}", fmu.display());
    let f = std::fs::File::open(fmu).map_err(|e| Error::io("", fmu, e))?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| Error::Archive {
        archive: fmu.to_path_buf(),
        source: ArchiveError::Zip(shown(&e)),
    })?;
    let mut text = String::new();
    z.by_name("modelDescription.xml")
        .map_err(|e| Error::Archive {
            archive: fmu.to_path_buf(),
            source: ArchiveError::Missing {
                entry: "modelDescription.xml".into(),
                message: shown(&e),
            },
        })?
        .read_to_string(&mut text)
        .map_err(|e| Error::io("", fmu, e))?;
    ModelDescription::parse(&text).map_err(|source| {
        Error::ModelDescription {
            file: fmu.join("modelDescription.xml"),
            source,
        }
        .context(format!("{}: ", fmu.display()))
    })
}

/// A problem in an SSD or SSV file, with where it is.
#[derive(Debug, Clone, PartialEq)]
pub struct SspError {
    /// The file (SSD, SSV or .ssp).
    pub file: PathBuf,
    /// 1-based line, when tied to an element.
    pub line: Option<usize>,
    /// The element's local name (e.g. `Connection`), when tied to one.
    pub element: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SspError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(l) = self.line {
            write!(f, ":{l}")?;
        }
        if let Some(e) = &self.element {
            write!(f, ": <{e}>")?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for SspError {}

impl From<SspError> for String {
    fn from(e: SspError) -> String {
        e.to_string()
    }
}

/// Namespaces of SSP 1.0 and the annotations we read and write.
pub mod ns {
    /// SystemStructureDescription.
    pub const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
    /// SystemStructureCommon.
    pub const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
    /// SystemStructureParameterValues.
    pub const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
    /// OSP annotations (libcosim).
    pub const OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
    /// Our annotations (step multiples).
    pub const COSIM: &str = "https://github.com/cosim/annotations";
    /// The `type` of our annotation.
    pub const COSIM_TYPE: &str = "com.github.cosim";
}
