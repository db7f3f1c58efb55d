//! `cosim export NAME --ssd-only --out DIR`: a built-in benchmark system ([`super::systems`])
//! written as an SSP folder that references the packed FMUs in place:
//!
//! - `DIR/SystemStructure.ssd`: components with `source` relative to `DIR` (e.g.
//!   `../../../../dist/building.fmu` for `examples/benchmark/ssp/<name>`), connectors,
//!   connections, the default experiment (h = 0.005 s, stop = the ground motion FMU's
//!   `duration`, its seeded synthetic default record, the Gauss–Seidel exchange named by the
//!   annotation `<cosim:Exchange algorithm="gauss-seidel"/>`, as `cosim benchmark` runs
//!   it: Jacobi at this step is unstable); each component with start values
//!   has `<ssd:ParameterBinding source="resources/<instance>.ssv"/>`;
//! - `DIR/resources/<instance>.ssv`: that component's start values (dampers' `n_devices`
//!   and `voltage`, the controller's `law`, …), written nowhere else.
//!
//! `cosim run DIR` then runs exactly the built-in system (`tests/benchmark_ssp.rs` compares
//! the two bit for bit); `cosim export DIR --out x.ssp` makes it self-contained.

use super::monitored::{self, Builtin};
use super::systems;
use cosim_master::ssp::fmu_model_description as model_description;
use cosim_master::system::SystemSpec;
use std::path::{Component, Path, PathBuf};

/// The base step of the exported systems \[s\].
pub const STEP: f64 = 0.005;

/// The built-in system `name` ([`Builtin::parse`]: monitored ones too) with its default
/// experiment: FMUs from `fmu_dir`, the default
/// layout, h = [`STEP`], stop = the ground motion's `duration` start value, Gauss–Seidel
/// exchange; every floor's
/// `bldg.a[i]` and `bldg.d[i]` is exposed as a connector (what fmpy's `simulate_ssp` records).
pub fn builtin_spec(name: &str, fmu_dir: &Path) -> Result<SystemSpec, String> {
    builtin_spec_steps(name, fmu_dir, systems::Steps::same(STEP))
}

/// [`builtin_spec`] with the coupling step `steps.coupling` (the SSD's base step) and the
/// controller's `dt_control = steps.control` (checked: an integer multiple of the coupling
/// step).
pub fn builtin_spec_steps(
    name: &str,
    fmu_dir: &Path,
    steps: systems::Steps,
) -> Result<SystemSpec, String> {
    builtin_spec_placed(name, fmu_dir, steps, &systems::DEFAULT_LAYOUT, None)
}

/// [`builtin_spec_steps`] with the devices of `layout` and, if given, the controller's
/// accelerometers on the floors of `sensors` ([`systems::set_accelerometers`]): `cosim export
/// NAME --layout … --sensors …`.
pub fn builtin_spec_placed(
    name: &str,
    fmu_dir: &Path,
    steps: systems::Steps,
    layout: &systems::Layout,
    sensors: Option<&[bool; 20]>,
) -> Result<SystemSpec, String> {
    let steps = systems::Steps::new(steps.coupling, steps.control)?;
    let b = Builtin::parse(name).ok_or_else(|| {
        format!(
            "unknown built-in system {name}; known: {}",
            monitored::known_names()
        )
    })?;
    let mut spec = b.build(layout, fmu_dir, steps);
    if let Some(m) = sensors {
        systems::set_accelerometers(&mut spec, m)?;
    }
    if let Some(b) = spec.find_mut("bldg") {
        for i in 1..=20 {
            for q in ["a", "d"] {
                let n = format!("{q}[{i}]");
                if !b.exposed.contains(&n) {
                    b.exposed.push(n);
                }
            }
        }
    }
    if let Some(m) = spec.find_mut(monitored::IDENTIFIER) {
        m.exposed.extend(monitored::exposed_outputs());
    }
    let gm = spec.find("gm").ok_or("the system has no instance \"gm\"")?;
    let md = model_description(&gm.source)?;
    let duration = md
        .variable("duration")
        .and_then(|v| v.start.as_deref())
        .and_then(|s| s.trim().parse::<f64>().ok())
        .ok_or("gm: no start value of duration")?;
    spec.experiment.start = 0.0;
    spec.experiment.stop = Some(duration);
    spec.experiment.step = Some(steps.coupling);
    spec.experiment.algorithm = Some(super::systems::DEFAULT_EXCHANGE);
    Ok(spec)
}

/// `cosim export NAME --ssd-only --out DIR`: FMUs from the folder found by
/// [`cosim_master::io::locate::fmus`] (`--fmus`, `COSIM_FMUS`, `./dist`, the executable's layout);
/// prints the files written.
pub fn export_cli(name: &Path, fmus: Option<&Path>, out: &Path) -> Result<(), String> {
    let name = name
        .to_str()
        .filter(|n| Builtin::parse(n).is_some())
        .ok_or_else(|| {
            format!(
                "--ssd-only needs a built-in system name, not {}",
                name.display()
            )
        })?;
    let dist = cosim_master::io::locate::fmus(fmus)?;
    eprintln!("FMUs: {dist}");
    for f in export_builtin(name, &dist.path, out)? {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// Write the built-in system `name` into the folder `out` (see the module docs); returns the
/// files written. `.ssv` files in `out/resources/` that the system no longer binds are removed.
pub fn export_builtin(name: &str, fmu_dir: &Path, out: &Path) -> Result<Vec<PathBuf>, String> {
    let spec = builtin_spec(name, fmu_dir)?;
    let sources = spec
        .components
        .iter()
        .map(|c| relative(out, &c.source))
        .collect::<Result<Vec<_>, _>>()?;
    let ssd = cosim_master::ssp::write_ssd(&spec, &sources)?;
    let (decl, rest) = ssd.split_once('\n').ok_or("empty SSD")?;
    let text = format!(
        "{decl}\n<!-- The built-in `{name}` benchmark system (studies/src/benchmark/systems.rs,\n     \
         default layout), written by `cosim export {name} --ssd-only`. Sources point at the\n     \
         packed FMUs (cargo build --release --workspace && target/release/cosim pack --out dist);\n     \
         the start values are in resources/<instance>.ssv, bound from each component.\n     \
         `cosim export THIS_FOLDER --out x.ssp` makes a self-contained .ssp. -->\n{rest}"
    );
    let err = |p: &Path, e: std::io::Error| format!("writing {}: {e}", p.display());
    let res = out.join("resources");
    std::fs::create_dir_all(&res).map_err(|e| err(&res, e))?;
    let mut files = Vec::new();
    let ssd_path = out.join("SystemStructure.ssd");
    std::fs::write(&ssd_path, text).map_err(|e| err(&ssd_path, e))?;
    files.push(ssd_path);
    for (rel, text) in cosim_master::ssp::write_ssvs(&spec)? {
        let p = out.join(rel);
        std::fs::write(&p, text).map_err(|e| err(&p, e))?;
        files.push(p);
    }
    for e in std::fs::read_dir(&res).map_err(|e| err(&res, e))? {
        let p = e.map_err(|e| err(&res, e))?.path();
        if p.extension().is_some_and(|x| x == "ssv") && !files.contains(&p) {
            std::fs::remove_file(&p).map_err(|e| err(&p, e))?;
        }
    }
    if std::fs::read_dir(&res)
        .map_err(|e| err(&res, e))?
        .next()
        .is_none()
    {
        std::fs::remove_dir(&res).map_err(|e| err(&res, e))?;
    }
    Ok(files)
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
