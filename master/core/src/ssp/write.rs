//! Writing SSD, SSV and self-contained `.ssp` archives (see the [module docs](super)).

use super::ns;
use crate::archive::ArchiveError;
use crate::error::{Error, Result};
use crate::model_description::{Causality, ScalarVariable, VarType};
use crate::system::{Component, SystemSpec, Value};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

use super::fmu_model_description as model_description;

/// `<ssv:Real value=".."/>` etc. for `val` as a value of `v`.
fn typed(v: &ScalarVariable, val: &Value) -> Result<String> {
    let t = val.to_text();
    let bad = |ty: &str| Error::config(format!("{}={t}: not {ty}", v.name));
    Ok(match v.var_type {
        VarType::Real => {
            let x: f64 = t.trim().parse().map_err(|_| bad("a real"))?;
            format!("<ssv:Real value=\"{}\"/>", crate::io::format_repr(x))
        }
        VarType::Integer | VarType::Enumeration => {
            let x: f64 = t.trim().parse().map_err(|_| bad("an integer"))?;
            if x.fract() != 0.0 {
                return Err(bad("an integer"));
            }
            format!("<ssv:Integer value=\"{}\"/>", x as i64)
        }
        VarType::Boolean => {
            let b = matches!(t.trim(), "true" | "1");
            format!("<ssv:Boolean value=\"{b}\"/>")
        }
        VarType::String => format!("<ssv:String value=\"{}\"/>", esc(&t)),
    })
}

fn kind(c: Causality) -> &'static str {
    match c {
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        _ => "unspecified",
    }
}

/// The SSD text of `spec`, with component sources replaced by `sources` (same order); a
/// component with start values binds them from its own `.ssv` ([`ssv_file`], written by
/// [`write_ssv`]), the only place they are written. Refuses instance names that are
/// prefixes of one another (fmpy matches parameter names by prefix).
pub fn write_ssd(spec: &SystemSpec, sources: &[String]) -> Result<String> {
    spec.check()?;
    if let Some((_, m)) = super::check::prefix_problems(spec).into_iter().next() {
        return Err(Error::config(format!("{}: {m}", spec.name)));
    }
    let mut s = String::new();
    let name = esc(&spec.name);
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        s,
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"{name}\"\n    xmlns:ssd=\"{}\"\n    xmlns:ssc=\"{}\"\n    xmlns:ssv=\"{}\"\n    xmlns:osp=\"{}\"\n    xmlns:cosim=\"{}\">",
        ns::SSD, ns::SSC, ns::SSV, ns::OSP, ns::COSIM
    );
    let _ = writeln!(s, "  <ssd:System name=\"{name}\">\n    <ssd:Elements>");
    for (c, src) in spec.components.iter().zip(sources) {
        let md = model_description(&c.source)?;
        let mut names: Vec<&str> = Vec::new();
        let connected = spec.connections.iter().flat_map(|k| {
            [(&k.from, true), (&k.to, false)]
                .into_iter()
                .filter(|(r, _)| r.instance == c.name)
                .map(|(r, _)| r.variable.as_str())
        });
        for n in connected.chain(c.exposed.iter().map(String::as_str)) {
            if !names.contains(&n) {
                names.push(n);
            }
        }
        let _ = writeln!(
            s,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">",
            esc(&c.name),
            esc(src)
        );
        if !names.is_empty() {
            let _ = writeln!(s, "        <ssd:Connectors>");
            for n in names {
                let v = md.variable(n).ok_or_else(|| {
                    Error::config(format!(
                        "{}: {} has no variable {n}",
                        c.name,
                        c.source.display()
                    ))
                })?;
                let ty = match v.var_type {
                    VarType::Enumeration => "Integer",
                    t => t.as_str(),
                };
                let _ = writeln!(
                    s,
                    "          <ssd:Connector name=\"{}\" kind=\"{}\"><ssc:{ty}/></ssd:Connector>",
                    esc(n),
                    kind(v.causality)
                );
            }
            let _ = writeln!(s, "        </ssd:Connectors>");
        }
        if !c.params.is_empty() {
            let _ = writeln!(
                s,
                "        <ssd:ParameterBindings><ssd:ParameterBinding source=\"{}\"/></ssd:ParameterBindings>",
                esc(&ssv_file(spec, &c.name))
            );
        }
        let mut notes = String::new();
        if c.step_multiple != 1 {
            let _ = write!(notes, "<cosim:StepMultiple value=\"{}\"/>", c.step_multiple);
        }
        if c.input_hold != crate::system::InputHold::Latest {
            let _ = write!(notes, "<cosim:InputHold mode=\"{}\"/>", c.input_hold.name());
        }
        if !notes.is_empty() {
            let _ = writeln!(s, "        <ssd:Annotations><ssc:Annotation type=\"{}\">{notes}</ssc:Annotation></ssd:Annotations>", ns::COSIM_TYPE);
        }
        let _ = writeln!(s, "      </ssd:Component>");
    }
    let _ = writeln!(s, "    </ssd:Elements>");
    if !spec.connections.is_empty() {
        let _ = writeln!(s, "    <ssd:Connections>");
        for k in &spec.connections {
            let head = format!(
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"",
                esc(&k.from.instance),
                esc(&k.from.variable),
                esc(&k.to.instance),
                esc(&k.to.variable)
            );
            if k.factor == 1.0 && k.offset == 0.0 {
                let _ = writeln!(s, "{head}/>");
            } else {
                let _ = writeln!(
                    s,
                    "{head}><ssc:LinearTransformation factor=\"{}\" offset=\"{}\"/></ssd:Connection>",
                    crate::io::format_repr(k.factor),
                    crate::io::format_repr(k.offset)
                );
            }
        }
        let _ = writeln!(s, "    </ssd:Connections>");
    }
    let _ = writeln!(s, "  </ssd:System>");
    let e = &spec.experiment;
    let stop = e
        .stop
        .map(|t| format!(" stopTime=\"{}\"", crate::io::format_repr(t)))
        .unwrap_or_default();
    let _ = write!(
        s,
        "  <ssd:DefaultExperiment startTime=\"{}\"{stop}",
        crate::io::format_repr(e.start)
    );
    let mut notes = String::new();
    if let Some(h) = e.step {
        let _ = write!(notes, "<ssc:Annotation type=\"com.opensimulationplatform\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm></ssc:Annotation>", crate::io::format_repr(h));
    }
    if let Some(a) = e.algorithm {
        let _ = write!(
            notes,
            "<ssc:Annotation type=\"{}\"><cosim:Exchange algorithm=\"{}\"{}/></ssc:Annotation>",
            ns::COSIM_TYPE,
            a.name(),
            a.iteration()
                .map(|it| it
                    .attributes()
                    .iter()
                    .map(|(k, v)| format!(" {k}=\"{v}\""))
                    .collect::<String>())
                .unwrap_or_default()
        );
    }
    if notes.is_empty() {
        let _ = writeln!(s, "/>");
    } else {
        let _ = writeln!(
            s,
            ">\n    <ssd:Annotations>{notes}</ssd:Annotations>\n  </ssd:DefaultExperiment>"
        );
    }
    let _ = writeln!(s, "</ssd:SystemStructureDescription>");
    Ok(s)
}

/// The `.ssv` of instance `name` in an SSP: `resources/<name>.ssv` (characters other than
/// letters, digits, `_` and `-` become `_`; `_2`, `_3`, … keep the files distinct).
pub fn ssv_file(spec: &SystemSpec, name: &str) -> String {
    let clean = |n: &str| -> String {
        n.chars()
            .map(|ch| {
                if ch.is_ascii_alphanumeric() || ch == '_' || ch == '-' {
                    ch
                } else {
                    '_'
                }
            })
            .collect()
    };
    let mut taken: Vec<String> = Vec::new();
    for c in spec.components.iter().filter(|c| !c.params.is_empty()) {
        let stem = clean(&c.name);
        let mut f = format!("resources/{stem}.ssv");
        let mut i = 2;
        while taken.contains(&f) {
            f = format!("resources/{stem}_{i}.ssv");
            i += 1;
        }
        if c.name == name {
            return f;
        }
        taken.push(f);
    }
    format!("resources/{}.ssv", clean(name))
}

/// The `ssv:ParameterSet` of one component: its start values by variable name, typed by its
/// FMU's model description (what `ParameterBinding source=` reads in `cosim`, libcosim and
/// fmpy's `read_ssd`).
pub fn write_ssv(c: &Component) -> Result<String> {
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet version=\"1.0\" name=\"{}\" xmlns:ssv=\"{}\">\n  <ssv:Parameters>\n",
        esc(&c.name),
        ns::SSV
    );
    let md = model_description(&c.source)?;
    for (n, val) in &c.params {
        let v = md.variable(n).ok_or_else(|| {
            Error::config(format!(
                "{}: {} has no variable {n}",
                c.name,
                c.source.display()
            ))
        })?;
        let _ = writeln!(
            s,
            "    <ssv:Parameter name=\"{}\">{}</ssv:Parameter>",
            esc(n),
            typed(v, val)?
        );
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    Ok(s)
}

/// `(path in the SSP, text)` of every component's `.ssv`.
pub fn write_ssvs(spec: &SystemSpec) -> Result<Vec<(String, String)>> {
    spec.components
        .iter()
        .filter(|c| !c.params.is_empty())
        .map(|c| Ok((ssv_file(spec, &c.name), write_ssv(c)?)))
        .collect()
}

/// `resources/<file name>` per component, distinct files getting distinct names.
fn resource_names(spec: &SystemSpec) -> (Vec<String>, Vec<(PathBuf, String)>) {
    let mut by_path: HashMap<PathBuf, String> = HashMap::new();
    let mut files = Vec::new();
    let mut names = Vec::new();
    for c in &spec.components {
        let key = std::path::absolute(&c.source).unwrap_or(c.source.clone());
        let name = match by_path.get(&key) {
            Some(n) => n.clone(),
            None => {
                let stem = c
                    .source
                    .file_stem()
                    .map_or("fmu".into(), |s| s.to_string_lossy().into_owned());
                let mut n = format!("resources/{stem}.fmu");
                let mut i = 2;
                while files.iter().any(|(_, f): &(PathBuf, String)| *f == n) {
                    n = format!("resources/{stem}_{i}.fmu");
                    i += 1;
                }
                by_path.insert(key, n.clone());
                files.push((c.source.clone(), n.clone()));
                n
            }
        };
        names.push(name);
    }
    (names, files)
}

/// Write `spec` as a self-contained SSP: a `.ssp` zip when `out` ends in `.ssp`, otherwise a
/// folder; `SystemStructure.ssd`, `resources/*.fmu` and one `resources/<instance>.ssv` per
/// component with start values (bound from the SSD). Returns `out`.
pub fn write_ssp(spec: &SystemSpec, out: &Path) -> Result<PathBuf> {
    let (names, files) = resource_names(spec);
    let ssd = write_ssd(spec, &names)?;
    let ssvs = write_ssvs(spec)?;
    let err = |e: std::io::Error| Error::io("writing", out, e);
    let zerr = |e: zip::result::ZipError| Error::Archive {
        archive: out.to_path_buf(),
        source: ArchiveError::Zip(format!("writing {}: {e}", out.display())),
    };
    if out.extension().is_some_and(|e| e == "ssp") {
        let f = std::fs::File::create(out).map_err(err)?;
        let mut z = zip::ZipWriter::new(f);
        let deflate = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        z.start_file("SystemStructure.ssd", deflate).map_err(zerr)?;
        z.write_all(ssd.as_bytes()).map_err(err)?;
        for (name, text) in &ssvs {
            z.start_file(name.as_str(), deflate).map_err(zerr)?;
            z.write_all(text.as_bytes()).map_err(err)?;
        }
        for (src, name) in &files {
            let bytes = std::fs::read(src).map_err(|e| Error::io("", src, e))?;
            z.start_file(name.as_str(), stored).map_err(zerr)?;
            z.write_all(&bytes).map_err(err)?;
        }
        z.finish().map_err(zerr)?;
    } else {
        std::fs::create_dir_all(out.join("resources")).map_err(err)?;
        std::fs::write(out.join("SystemStructure.ssd"), ssd).map_err(err)?;
        for (name, text) in &ssvs {
            std::fs::write(out.join(name), text).map_err(err)?;
        }
        for (src, name) in &files {
            std::fs::copy(src, out.join(name)).map_err(|e| Error::io("", src, e))?;
        }
    }
    Ok(out.to_path_buf())
}
