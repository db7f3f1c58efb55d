//! `cosim export NAME --ssd-only --out DIR`: a built-in benchmark system ([`super::systems`])
//! written as an SSP folder that references the packed FMUs in place:
//!
//! - `DIR/SystemStructure.ssd`: components with `source` relative to `DIR` (e.g.
//!   `../../../../dist/building.fmu` for `examples/benchmark/ssp/<name>`), connectors,
//!   connections, the default experiment (h = 0.005 s, stop = the ground motion FMU's
//!   `duration`, its seeded synthetic default record) and one system-level
//!   `ParameterBinding source="parameters.ssv"`;
//! - `DIR/parameters.ssv`: the start values as `instance.variable` (dampers' `n_devices` and
//!   `voltage`), the same file fmpy's `simulate_ssp(parameter_set=…)` takes.
//!
//! `cosim run DIR` then runs exactly the built-in system (`tests/benchmark_ssp.rs` compares
//! the two bit for bit); `cosim export DIR --out x.ssp` makes it self-contained.

use super::systems::{self, Variant};
use crate::model_description::ModelDescription;
use crate::system::SystemSpec;
use std::io::Read;
use std::path::{Component, Path, PathBuf};

/// The base step of the exported systems [s].
pub const STEP: f64 = 0.005;

/// The file the SSD binds its parameters from.
pub const SSV: &str = "parameters.ssv";

/// The built-in system `name` with its default experiment: FMUs from `fmu_dir`, the default
/// layout, h = [`STEP`], stop = the ground motion's `duration` start value.
pub fn builtin_spec(name: &str, fmu_dir: &Path) -> Result<SystemSpec, String> {
    let v = Variant::parse(name).ok_or_else(|| format!("unknown built-in system {name}"))?;
    let mut spec = systems::build(v, &systems::DEFAULT_LAYOUT, fmu_dir, STEP);
    let gm = spec.find("gm").ok_or("the system has no instance \"gm\"")?;
    let md = model_description(&gm.source)?;
    let duration = md
        .variable("duration")
        .and_then(|v| v.start.as_deref())
        .and_then(|s| s.trim().parse::<f64>().ok())
        .ok_or("gm: no start value of duration")?;
    spec.experiment.start = 0.0;
    spec.experiment.stop = Some(duration);
    spec.experiment.step = Some(STEP);
    Ok(spec)
}

/// `cosim export NAME --ssd-only --out DIR`: FMUs from `dist/` (of the working directory,
/// else of the repository), prints the files written.
pub fn export_cli(name: &Path, out: &Path) -> Result<std::process::ExitCode, String> {
    let name = name
        .to_str()
        .filter(|n| Variant::parse(n).is_some())
        .ok_or_else(|| {
            format!(
                "--ssd-only needs a built-in system name, not {}",
                name.display()
            )
        })?;
    let dist = Path::new("dist");
    let dist = if dist.is_dir() {
        dist.to_path_buf()
    } else {
        super::repo_root().join("dist")
    };
    for f in export_builtin(name, &dist, out)? {
        println!("wrote {}", f.display());
    }
    Ok(std::process::ExitCode::SUCCESS)
}

/// Write the built-in system `name` into the folder `out` (see the module docs); returns the
/// files written.
pub fn export_builtin(name: &str, fmu_dir: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let spec = builtin_spec(name, fmu_dir)?;
    let sources = spec
        .components
        .iter()
        .map(|c| relative(out, &c.source))
        .collect::<Result<Vec<_>, _>>()?;
    let has_params = spec.components.iter().any(|c| !c.params.is_empty());
    let mut bare = spec.clone();
    for c in &mut bare.components {
        c.params.clear();
    }
    let ssd = crate::ssp::write_ssd(&bare, &sources)?;
    let (decl, rest) = ssd.split_once('\n').ok_or("empty SSD")?;
    let mut text = format!(
        "{decl}\n<!-- The built-in `{name}` benchmark system (orchestrator/src/benchmark/systems.rs,\n     \
         default layout), written by `cosim export {name} --ssd-only`. Sources point at the\n     \
         packed FMUs (cargo build --release --workspace && target/release/cosim pack --out dist);\n     \
         `cosim export THIS_FOLDER --out x.ssp` makes a self-contained .ssp. -->\n{rest}"
    );
    if has_params {
        let open = format!("<ssd:System name=\"{}\">\n", esc(&spec.name));
        let at = text.find(&open).ok_or("no <ssd:System> in the SSD")? + open.len();
        text.insert_str(
            at,
            &format!(
                "    <ssd:ParameterBindings>\n      <ssd:ParameterBinding source=\"{SSV}\"/>\n    </ssd:ParameterBindings>\n"
            ),
        );
    }
    let err = |p: &Path, e: std::io::Error| format!("writing {}: {e}", p.display());
    std::fs::create_dir_all(out).map_err(|e| err(out, e))?;
    let mut files = Vec::new();
    let ssd_path = out.join("SystemStructure.ssd");
    std::fs::write(&ssd_path, text).map_err(|e| err(&ssd_path, e))?;
    files.push(ssd_path);
    let ssv_path = out.join(SSV);
    if has_params {
        let ssv = crate::ssp::write_ssv(&spec)?;
        std::fs::write(&ssv_path, ssv).map_err(|e| err(&ssv_path, e))?;
        files.push(ssv_path);
    } else if ssv_path.is_file() {
        std::fs::remove_file(&ssv_path).map_err(|e| err(&ssv_path, e))?;
    }
    Ok(files)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `modelDescription.xml` of an `.fmu`, read without unpacking.
fn model_description(fmu: &Path) -> Result<ModelDescription, String> {
    let e = |m: &dyn std::fmt::Display| format!("{}: {m}", fmu.display());
    let f = std::fs::File::open(fmu).map_err(|x| e(&x))?;
    let mut z = zip::ZipArchive::new(f).map_err(|x| e(&x))?;
    let mut text = String::new();
    z.by_name("modelDescription.xml")
        .map_err(|x| e(&x))?
        .read_to_string(&mut text)
        .map_err(|x| e(&x))?;
    ModelDescription::parse(&text).map_err(|x| e(&x))
}

/// Absolute and lexically normalised (`.` and `..` resolved without touching the disk).
fn normalised(p: &Path) -> Result<PathBuf, String> {
    let abs = std::path::absolute(p).map_err(|e| format!("{}: {e}", p.display()))?;
    let mut out = PathBuf::new();
    for c in abs.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    Ok(out)
}

/// `target` relative to the folder `from`, with `/` separators.
fn relative(from: &Path, target: &Path) -> Result<String, String> {
    let (a, b) = (normalised(from)?, normalised(target)?);
    let (ca, cb): (Vec<_>, Vec<_>) = (a.components().collect(), b.components().collect());
    let common = ca.iter().zip(&cb).take_while(|(x, y)| x == y).count();
    let mut parts: Vec<String> = vec!["..".into(); ca.len() - common];
    parts.extend(
        cb[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    Ok(parts.join("/"))
}

#[cfg(test)]
mod tests {
    use super::relative;
    use std::path::Path;

    #[test]
    fn relative_paths() {
        let r = relative(
            Path::new("/r/examples/benchmark/ssp/passive-on"),
            Path::new("/r/dist/building.fmu"),
        );
        assert_eq!(r.unwrap(), "../../../../dist/building.fmu");
        let r = relative(Path::new("/r/a/./b/.."), Path::new("/r/a/x.fmu"));
        assert_eq!(r.unwrap(), "x.fmu");
    }
}
