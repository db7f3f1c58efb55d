//! Packing FMUs from a cargo workspace's build output: one `.fmu` archive per [`Packable`]
//! (the list of a workspace's FMUs is the caller's: `cosim pack` holds its own).
//!
//! An FMU is `modelDescription.xml` (the hand-written `model-descriptions/<id>.xml`, copied
//! verbatim), `binaries/linux64/<id>.so` (cargo's `lib<crate>.so`, renamed), and the optional
//! `resources/` and `documentation/` folders of the FMU crate. Every packed archive is
//! validated ([`crate::validate::validate_fmu`]); a problem fails the pack.

use crate::archive::ArchiveError;
use crate::error::{Error, Result};
use crate::model_description::Problem;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// One packable FMU of a workspace.
#[derive(Debug, Clone, Copy)]
pub struct Packable {
    /// modelIdentifier (archive `<id>.fmu`, binary `<id>.so`, XML `model-descriptions/<id>.xml`).
    pub id: &'static str,
    /// The cdylib file cargo writes (`lib<crate_name>.so`).
    pub cdylib: &'static str,
    /// The FMU crate folder (may hold `resources/` and `documentation/`).
    pub crate_dir: &'static str,
}

/// Where to find the workspace and its build output.
#[derive(Debug, Clone)]
pub struct PackOptions {
    /// Workspace root (holds model-descriptions/ and fmus/).
    pub workspace: PathBuf,
    /// Cargo target dir (`$CARGO_TARGET_DIR` or `<workspace>/target`).
    pub target_dir: PathBuf,
    /// Cargo profile folder ("release", "debug").
    pub profile: String,
    /// Output folder.
    pub out: PathBuf,
}

impl PackOptions {
    /// Defaults: the workspace this binary was built in (found at run time from the
    /// executable's path, else the working directory), `$CARGO_TARGET_DIR` or its `target/`.
    pub fn new(out: PathBuf, profile: &str, workspace: Option<PathBuf>) -> PackOptions {
        let workspace = workspace.unwrap_or_else(|| {
            crate::io::locate::build_repository().unwrap_or_else(|| PathBuf::from("."))
        });
        let target_dir = std::env::var_os("CARGO_TARGET_DIR")
            .map_or_else(|| workspace.join("target"), PathBuf::from);
        PackOptions {
            workspace,
            target_dir,
            profile: profile.to_string(),
            out,
        }
    }

    /// The cdylib of `p` in the chosen profile.
    pub fn cdylib_path(&self, p: &Packable) -> PathBuf {
        self.target_dir.join(&self.profile).join(p.cdylib)
    }
}

fn add_tree(
    z: &mut zip::ZipWriter<fs::File>,
    dir: &Path,
    prefix: &str,
    opts: SimpleFileOptions,
) -> Result<()> {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .map_err(|e| Error::io("", dir, e))?
        .filter_map(Result::ok)
        .collect();
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let name = format!("{prefix}/{}", e.file_name().to_string_lossy());
        let path = e.path();
        if path.is_dir() {
            add_tree(z, &path, &name, opts)?;
        } else {
            let bytes = fs::read(&path).map_err(|e| Error::io("", &path, e))?;
            z.start_file(name.as_str(), opts)
                .map_err(|e| Error::Archive {
                    archive: path.clone(),
                    source: ArchiveError::Zip(e.to_string()),
                })?;
            z.write_all(&bytes)?;
        }
    }
    Ok(())
}

/// Pack `p` into `<out>/<id>.fmu` and validate it; returns the archive path.
pub fn pack_one(p: &Packable, o: &PackOptions) -> Result<PathBuf> {
    let xml_path = o
        .workspace
        .join("model-descriptions")
        .join(format!("{}.xml", p.id));
    let xml = fs::read(&xml_path).map_err(|e| Error::io("cannot read", &xml_path, e))?;
    let so = o.cdylib_path(p);
    let binary = fs::read(&so).map_err(|_| {
        let flag = if o.profile == "release" {
            " --release".to_string()
        } else {
            String::new()
        };
        Error::config(format!(
            "{} is missing: run `cargo build{flag}` first",
            so.display()
        ))
    })?;
    fs::create_dir_all(&o.out).map_err(|e| Error::io("cannot create", &o.out, e))?;
    let fmu = o.out.join(format!("{}.fmu", p.id));
    let file = fs::File::create(&fmu).map_err(|e| Error::io("cannot create", &fmu, e))?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let err = |e: zip::result::ZipError| Error::Archive {
        archive: fmu.clone(),
        source: ArchiveError::Zip(format!("writing {}: {e}", fmu.display())),
    };
    z.start_file("modelDescription.xml", opts).map_err(err)?;
    z.write_all(&xml)?;
    z.start_file(
        format!("binaries/linux64/{}.so", p.id),
        opts.unix_permissions(0o755),
    )
    .map_err(err)?;
    z.write_all(&binary)?;
    for folder in ["resources", "documentation"] {
        let dir = o.workspace.join(p.crate_dir).join(folder);
        if dir.is_dir() {
            add_tree(&mut z, &dir, folder, opts)?;
        }
    }
    z.finish().map_err(err)?;
    let problems: Vec<Problem> = crate::validate::validate_fmu(&fmu);
    if !problems.is_empty() {
        let list: Vec<String> = problems.iter().map(|p| format!("  {p}")).collect();
        return Err(Error::config(format!(
            "{} was packed but fails validation:\n{}",
            fmu.display(),
            list.join("\n")
        )));
    }
    Ok(fmu)
}

/// Pack every FMU of `fmus` (or only the one whose id is `only`).
pub fn pack_all(fmus: &[Packable], o: &PackOptions, only: Option<&str>) -> Result<Vec<PathBuf>> {
    let selected: Vec<&Packable> = fmus
        .iter()
        .filter(|p| only.is_none_or(|id| id == p.id))
        .collect();
    if selected.is_empty() {
        let ids: Vec<&str> = fmus.iter().map(|p| p.id).collect();
        return Err(Error::config(format!(
            "no packable FMU called {}; known: {}",
            only.unwrap_or(""),
            ids.join(", ")
        )));
    }
    selected.into_iter().map(|p| pack_one(p, o)).collect()
}
