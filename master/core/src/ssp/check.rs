//! Checks of a read system against its SSD declarations and its FMUs' model descriptions:
//! every problem, each with the file and line it is written at.
//!
//! - a connection joins two connectors the SSD declares on those components, from a
//!   connector of kind `output` to one of kind `input`;
//! - a declared connector is a variable of the component's FMU, its `kind` is the
//!   variable's causality and its type element the variable's type;
//! - a start value names a variable of the FMU that can be set (causality `parameter` or
//!   `input`), with a value of its type;
//! - ([`check_portable`] only, for `cosim validate`) no instance name is a prefix of
//!   another (fmpy's `simulate_ssp` applies a parameter `damper_1.x` to every instance whose
//!   name starts with `damper_1`; `cosim` itself is not affected).

use super::read::SsdMap;
use super::SspError;
use crate::model_description::{Causality, ModelDescription, VarType};
use crate::system::{SystemSpec, Value};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// [`check`] plus the portability problem of instance names that are prefixes of one
/// another (which `cosim` runs correctly, but fmpy does not): what `cosim validate` lists.
pub fn check_portable(spec: &SystemSpec, map: &SsdMap) -> Vec<SspError> {
    let comp_line = |name: &str| {
        spec.components
            .iter()
            .position(|c| c.name == name)
            .and_then(|i| map.components.get(i).copied())
    };
    let mut out: Vec<SspError> = prefix_problems(spec)
        .into_iter()
        .map(|(name, m)| SspError {
            file: map.file.clone(),
            line: comp_line(&name),
            element: Some("Component".into()),
            message: m,
        })
        .collect();
    out.extend(check(spec, map));
    out
}

/// Every problem of `spec` as `map` places it that would make `cosim run` wrong or fail
/// (empty: none).
pub fn check(spec: &SystemSpec, map: &SsdMap) -> Vec<SspError> {
    let mut out = Vec::new();
    let at = |file: &Path, line: Option<usize>, element: &str, m: String| SspError {
        file: file.to_path_buf(),
        line,
        element: Some(element.into()),
        message: m,
    };
    for (i, k) in spec.connections.iter().enumerate() {
        let line = map.connections.get(i).copied();
        let text = format!("connection {} → {}", k.from, k.to);
        for (r, want) in [(&k.from, "output"), (&k.to, "input")] {
            let declared: Vec<_> = map.declared(&r.instance).collect();
            match declared.iter().find(|d| d.name == r.variable) {
                None => {
                    let list = if declared.is_empty() {
                        "it declares no connectors".to_string()
                    } else {
                        let names: Vec<&str> =
                            declared.iter().take(8).map(|d| d.name.as_str()).collect();
                        let more = declared.len().saturating_sub(8);
                        let more = if more > 0 { format!(" and {more} more") } else { String::new() };
                        format!("declared: {}{more}", names.join(", "))
                    };
                    out.push(at(
                        &map.file,
                        line,
                        "Connection",
                        format!(
                            "{text}: {} declares no connector \"{}\" ({list}); add <ssd:Connector name=\"{}\" kind=\"{want}\"> to it",
                            r.instance, r.variable, r.variable
                        ),
                    ));
                }
                Some(d) if d.kind.as_deref().is_some_and(|k| k != want) => out.push(at(
                    &map.file,
                    line,
                    "Connection",
                    format!(
                        "{text}: {r} is declared kind=\"{}\" (line {}), but a connection {} at an {want}",
                        d.kind.as_deref().unwrap_or(""),
                        d.line,
                        if want == "output" { "starts" } else { "ends" }
                    ),
                )),
                Some(_) => {}
            }
        }
    }
    let mut mds: HashMap<PathBuf, crate::Result<ModelDescription>> = HashMap::new();
    for (i, c) in spec.components.iter().enumerate() {
        let line = map.components.get(i).copied();
        let md = mds
            .entry(c.source.clone())
            .or_insert_with(|| super::fmu_model_description(&c.source));
        let md = match md {
            Ok(md) => md,
            Err(e) => {
                out.push(at(
                    &map.file,
                    line,
                    "Component",
                    format!("{}: cannot read its FMU: {e}", c.name),
                ));
                continue;
            }
        };
        let fmu = c.source.file_name().map_or_else(
            || c.source.display().to_string(),
            |f| f.to_string_lossy().into_owned(),
        );
        for d in map.declared(&c.name) {
            let Some(v) = md.variable(&d.name) else {
                out.push(at(
                    &map.file,
                    Some(d.line),
                    "Connector",
                    format!(
                        "{}.{}: {fmu} has no variable \"{}\"",
                        c.name, d.name, d.name
                    ),
                ));
                continue;
            };
            if let Some(k) = &d.kind {
                if k != v.causality.as_str() {
                    out.push(at(
                        &map.file,
                        Some(d.line),
                        "Connector",
                        format!(
                            "{}.{}: declared kind=\"{k}\", but {fmu} declares {} with \
                             causality=\"{}\" (use kind=\"{}\")",
                            c.name, d.name, d.name, v.causality, v.causality
                        ),
                    ));
                }
            }
            if let Some(t) = &d.type_name {
                let want = match v.var_type {
                    VarType::Enumeration => "Integer",
                    t => t.as_str(),
                };
                let ok = t == want || (t == "Enumeration" && v.var_type == VarType::Enumeration);
                if !ok {
                    out.push(at(
                        &map.file,
                        Some(d.line),
                        "Connector",
                        format!(
                            "{}.{}: declared <ssc:{t}>, but {} is {} in {fmu}",
                            c.name,
                            d.name,
                            d.name,
                            v.var_type.as_str()
                        ),
                    ));
                }
            }
        }
        for (n, val) in &c.params {
            let origin = map
                .params
                .iter()
                .find(|p| p.instance == c.name && p.variable == *n);
            let (file, pline) = origin.map_or((map.file.as_path(), line), |p| {
                (p.file.as_path(), Some(p.line))
            });
            let Some(v) = md.variable(n) else {
                out.push(at(
                    file,
                    pline,
                    "Parameter",
                    format!("{}.{n}: {fmu} has no variable \"{n}\"", c.name),
                ));
                continue;
            };
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                out.push(at(
                    file,
                    pline,
                    "Parameter",
                    format!(
                        "{}.{n}: {fmu} declares it with causality=\"{}\"; only parameters \
                         and inputs take start values",
                        c.name, v.causality
                    ),
                ));
            }
            if let Some(m) = type_mismatch(v.var_type, val) {
                out.push(at(file, pline, "Parameter", format!("{}.{n}: {m}", c.name)));
            }
        }
    }
    out
}

/// The value's type against the variable's, as an error message.
fn type_mismatch(t: VarType, v: &Value) -> Option<String> {
    let given = match v {
        Value::Real(_) => "Real",
        Value::Integer(_) => "Integer",
        Value::Boolean(_) => "Boolean",
        Value::String(_) => "String",
        Value::Text(_) => return None,
    };
    let ok = match t {
        VarType::Real => matches!(v, Value::Real(_) | Value::Integer(_)),
        VarType::Integer | VarType::Enumeration => matches!(v, Value::Integer(_)),
        VarType::Boolean => matches!(v, Value::Boolean(_)),
        VarType::String => matches!(v, Value::String(_)),
    };
    (!ok).then(|| {
        format!(
            "an <ssv:{given}> value for a variable of type {}",
            t.as_str()
        )
    })
}

/// (instance, message) for every instance whose name is a prefix of another's.
pub fn prefix_problems(spec: &SystemSpec) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for a in &spec.components {
        let longer: Vec<&str> = spec
            .components
            .iter()
            .filter(|b| b.name != a.name && b.name.starts_with(&a.name))
            .map(|b| b.name.as_str())
            .collect();
        if !longer.is_empty() {
            out.push((
                a.name.clone(),
                format!(
                    "the instance name \"{}\" is a prefix of {}: fmpy's simulate_ssp would apply \
                     the parameters of {} to those too; rename (e.g. zero-pad numbers: damper_01)",
                    a.name,
                    longer.join(", "),
                    a.name
                ),
            ));
        }
    }
    out
}
