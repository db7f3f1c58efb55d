//! Reading SSD and SSV files (see the [module docs](super)).

use super::{ns, SspError};
use crate::algorithm::{Algorithm, Iteration};
use crate::archive::{unpack, TempDir};
use crate::model_description::xml::{self, Element};
use crate::system::{Connection, SystemSpec, Value, VarRef};
use std::path::{Path, PathBuf};

/// A read SSP: the system and the folder its sources are resolved against (kept alive for
/// a `.ssp` archive, which is unpacked into a temp folder).
pub struct Ssp {
    /// The system; component sources are absolute paths.
    pub spec: SystemSpec,
    /// The SSP root (the folder of `SystemStructure.ssd`).
    pub root: PathBuf,
    /// Where the components, connectors, connections and start values are written.
    pub map: SsdMap,
    _tmp: Option<TempDir>,
}

/// Where the parts of a system are written (the SSD, or an `.ssv` for start values), for
/// the checks of [`super::check`] and their messages.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SsdMap {
    /// The SSD file (shown as `archive.ssp/SystemStructure.ssd` for an archive).
    pub file: PathBuf,
    /// The line of each `spec.components[i]`.
    pub components: Vec<usize>,
    /// Every declared connector.
    pub connectors: Vec<Declared>,
    /// The line of each `spec.connections[i]`.
    pub connections: Vec<usize>,
    /// Where each start value comes from.
    pub params: Vec<ParamAt>,
}

/// A connector as the SSD declares it.
#[derive(Debug, Clone, PartialEq)]
pub struct Declared {
    /// The component.
    pub component: String,
    /// The connector (= variable) name.
    pub name: String,
    /// `kind` as written.
    pub kind: Option<String>,
    /// The type element (`Real`, `Integer`, …), if any.
    pub type_name: Option<String>,
    /// Its line in the SSD.
    pub line: usize,
}

/// The file and line of a start value `instance.variable`.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamAt {
    /// The instance.
    pub instance: String,
    /// The variable.
    pub variable: String,
    /// The SSD or `.ssv` file that holds it.
    pub file: PathBuf,
    /// The line of its `<ssv:Parameter>`.
    pub line: usize,
}

impl SsdMap {
    /// The connectors `component` declares.
    pub fn declared<'a>(&'a self, component: &'a str) -> impl Iterator<Item = &'a Declared> + 'a {
        self.connectors
            .iter()
            .filter(move |d| d.component == component)
    }
}

/// Read a `.ssp` archive, a folder with `SystemStructure.ssd`, or an `.ssd` file, and check
/// it against its FMUs ([`super::check`]); the error is the first problem found (with the
/// number of further ones: `cosim validate` lists them all).
pub fn read(path: &Path) -> Result<Ssp, SspError> {
    let ssp = read_unchecked(path)?;
    let mut problems = super::check::check(&ssp.spec, &ssp.map);
    if problems.is_empty() {
        return Ok(ssp);
    }
    let n = problems.len();
    let mut first = problems.swap_remove(0);
    if n > 1 {
        first.message += &format!(
            " (and {} more problem(s): `cosim validate {}` lists them all)",
            n - 1,
            path.display()
        );
    }
    Err(first)
}

/// [`read`] without the checks against the FMUs (the SSD and SSV files are parsed).
pub fn read_unchecked(path: &Path) -> Result<Ssp, SspError> {
    let gen = |m: String| SspError {
        file: path.to_path_buf(),
        line: None,
        element: None,
        message: m,
    };
    let (root, tmp, ssd) = if path.is_dir() {
        (path.to_path_buf(), None, path.join("SystemStructure.ssd"))
    } else if path.extension().is_some_and(|e| e == "ssd") {
        let root = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        (root, None, path.to_path_buf())
    } else {
        let t = unpack(path).map_err(|e| gen(format!("cannot unpack: {e}")))?;
        let root = t.path().to_path_buf();
        let ssd = root.join("SystemStructure.ssd");
        (root, Some(t), ssd)
    };
    let text = std::fs::read_to_string(&ssd)
        .map_err(|e| gen(format!("cannot read {}: {e}", ssd.display())))?;
    let shown = if tmp.is_some() {
        path.join("SystemStructure.ssd")
    } else {
        ssd.clone()
    };
    let (spec, map) = parse_ssd_mapped(&text, &shown, &root)?;
    Ok(Ssp {
        spec,
        root,
        map,
        _tmp: tmp,
    })
}

struct Ctx<'a> {
    file: &'a Path,
    root: &'a Path,
}

impl Ctx<'_> {
    fn err(&self, e: &Element, m: impl Into<String>) -> SspError {
        SspError {
            file: self.file.to_path_buf(),
            line: Some(e.line),
            element: Some(e.name.clone()),
            message: m.into(),
        }
    }
    fn req<'e>(&self, e: &'e Element, a: &str) -> Result<&'e str, SspError> {
        e.attr(a)
            .ok_or_else(|| self.err(e, format!("missing attribute {a}")))
    }
    fn num(&self, e: &Element, a: &str) -> Result<Option<f64>, SspError> {
        e.attr(a)
            .map(|s| {
                s.trim()
                    .parse::<f64>()
                    .map_err(|_| self.err(e, format!("{a}=\"{s}\" is not a number")))
            })
            .transpose()
    }
}

fn xml_err(file: &Path, e: xml::XmlError) -> SspError {
    SspError {
        file: file.to_path_buf(),
        line: Some(e.line),
        element: None,
        message: e.to_string(),
    }
}

/// Parse an SSD text; `file` is used in errors, sources resolve against `root`.
pub fn parse_ssd(text: &str, file: &Path, root: &Path) -> Result<SystemSpec, SspError> {
    parse_ssd_mapped(text, file, root).map(|(s, _)| s)
}

/// [`parse_ssd`], with where each part is written.
pub fn parse_ssd_mapped(
    text: &str,
    file: &Path,
    root: &Path,
) -> Result<(SystemSpec, SsdMap), SspError> {
    let mut map = SsdMap {
        file: file.to_path_buf(),
        ..SsdMap::default()
    };
    let doc = xml::parse(text).map_err(|e| xml_err(file, e))?;
    let cx = Ctx { file, root };
    if doc.name != "SystemStructureDescription" {
        return Err(cx.err(&doc, "the root element is not SystemStructureDescription"));
    }
    let sys = doc
        .child("System")
        .ok_or_else(|| cx.err(&doc, "no <System>"))?;
    let mut spec = SystemSpec::new(doc.attr("name").unwrap_or(cx.req(sys, "name")?));
    let elements = sys.child("Elements");
    for e in elements.iter().flat_map(|e| e.children.iter()) {
        match e.name.as_str() {
            "Component" => component(&cx, e, &mut spec, &mut map)?,
            "System" => return Err(cx.err(e, "nested systems are not supported")),
            _ => return Err(cx.err(e, "unsupported element")),
        }
    }
    for b in sys
        .children_named("ParameterBindings")
        .flat_map(|b| b.children.iter())
    {
        for (name, value, pfile, line) in binding(&cx, b)? {
            let here = |m: String| SspError {
                file: pfile.clone(),
                line: Some(line),
                element: Some("Parameter".into()),
                message: m,
            };
            let r = VarRef::parse(&name).map_err(|e| here(e.to_string()))?;
            let c = spec
                .find_mut(&r.instance)
                .ok_or_else(|| here(format!("{name}: no component {}", r.instance)))?;
            c.params.retain(|(n, _)| *n != r.variable);
            c.params.push((r.variable.clone(), value));
            set_origin(&mut map, &r.instance, &r.variable, pfile, line);
        }
    }
    for c in sys
        .child("Connections")
        .iter()
        .flat_map(|c| c.children.iter())
    {
        spec.connections.push(connection(&cx, c, &spec)?);
        map.connections.push(c.line);
    }
    if let Some(d) = doc.child("DefaultExperiment") {
        spec.experiment.start = cx.num(d, "startTime")?.unwrap_or(0.0);
        spec.experiment.stop = cx.num(d, "stopTime")?;
        for a in annotations(d, "com.opensimulationplatform") {
            if let Some(f) = a
                .child("Algorithm")
                .and_then(|x| x.child("FixedStepAlgorithm"))
            {
                spec.experiment.step = cx.num(f, "baseStepSize")?;
            }
        }
        for a in annotations(d, ns::COSIM_TYPE) {
            if let Some(x) = a.child("Exchange") {
                let v = cx.req(x, "algorithm")?;
                spec.experiment.algorithm = Some(match v.trim() {
                    "jacobi" => Algorithm::Jacobi,
                    "gauss-seidel" => Algorithm::GaussSeidel,
                    "iterated-gauss-seidel" => Algorithm::IteratedGaussSeidel(
                        Iteration::from_attributes(|a| x.attr(a)).map_err(|m| cx.err(x, m))?,
                    ),
                    _ => {
                        return Err(cx.err(
                            x,
                            format!(
                                "algorithm=\"{v}\" is not jacobi, gauss-seidel or \
                                 iterated-gauss-seidel"
                            ),
                        ))
                    }
                });
            }
        }
    }
    spec.check().map_err(|m| cx.err(sys, m))?;
    Ok((spec, map))
}

fn set_origin(map: &mut SsdMap, instance: &str, variable: &str, file: PathBuf, line: usize) {
    map.params
        .retain(|p| !(p.instance == instance && p.variable == variable));
    map.params.push(ParamAt {
        instance: instance.into(),
        variable: variable.into(),
        file,
        line,
    });
}

fn annotations<'a>(e: &'a Element, ty: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
    e.children_named("Annotations")
        .flat_map(|a| a.children_named("Annotation"))
        .filter(move |a| a.attr("type") == Some(ty))
}

fn component(
    cx: &Ctx,
    e: &Element,
    spec: &mut SystemSpec,
    map: &mut SsdMap,
) -> Result<(), SspError> {
    let name = cx.req(e, "name")?;
    let source = cx.req(e, "source")?;
    if let Some(t) = e.attr("type") {
        if t != "application/x-fmu-sharedlibrary" {
            return Err(cx.err(e, format!("component type {t} is not supported")));
        }
    }
    if spec.find(name).is_some() {
        return Err(cx.err(e, format!("a second component called {name}")));
    }
    let rel = source.strip_prefix("file:").unwrap_or(source);
    let path = if Path::new(rel).is_absolute() {
        PathBuf::from(rel)
    } else {
        cx.root.join(rel)
    };
    let mut exposed = Vec::new();
    for k in e
        .children_named("Connectors")
        .flat_map(|c| c.children.iter())
    {
        let n = cx.req(k, "name")?.to_string();
        map.connectors.push(Declared {
            component: name.to_string(),
            name: n.clone(),
            kind: k.attr("kind").map(str::to_string),
            type_name: k
                .children
                .iter()
                .find(|t| !matches!(t.name.as_str(), "Annotations" | "ConnectorGeometry"))
                .map(|t| t.name.clone()),
            line: k.line,
        });
        exposed.push(n);
    }
    let mut params = Vec::new();
    for b in e
        .children_named("ParameterBindings")
        .flat_map(|b| b.children.iter())
    {
        for (n, v, file, line) in binding(cx, b)? {
            params.retain(|(p, _): &(String, Value)| *p != n);
            params.push((n.clone(), v));
            set_origin(map, name, &n, file, line);
        }
    }
    map.components.push(e.line);
    let mut multiple = 1;
    for a in annotations(e, ns::COSIM_TYPE) {
        if let Some(m) = a.child("StepMultiple") {
            let v = cx.req(m, "value")?;
            multiple = v
                .trim()
                .parse()
                .ok()
                .filter(|&m: &u32| m >= 1)
                .ok_or_else(|| cx.err(m, format!("value=\"{v}\" is not a positive integer")))?;
        }
    }
    let mut hold = crate::system::InputHold::Latest;
    for a in annotations(e, ns::COSIM_TYPE) {
        if let Some(m) = a.child("InputHold") {
            let v = cx.req(m, "mode")?;
            hold = match v.trim() {
                "latest" => crate::system::InputHold::Latest,
                "average" => crate::system::InputHold::Average,
                _ => return Err(cx.err(m, format!("mode=\"{v}\" is not latest or average"))),
            };
        }
    }
    let c = spec.component(name, path);
    c.exposed = exposed;
    c.params = params;
    c.step_multiple = multiple;
    c.input_hold = hold;
    Ok(())
}

/// The (name, value, file, line) of one `ParameterBinding`.
fn binding(cx: &Ctx, b: &Element) -> Result<Vec<(String, Value, PathBuf, usize)>, SspError> {
    if b.name != "ParameterBinding" {
        return Err(cx.err(b, "expected <ParameterBinding>"));
    }
    if let Some(m) = b.child("ParameterMapping") {
        return Err(cx.err(m, "parameter mappings are not supported"));
    }
    let prefix = b.attr("prefix").unwrap_or("");
    let mut out: Vec<(String, Value, PathBuf, usize)> =
        match (b.attr("source"), b.child("ParameterValues")) {
            (Some(src), None) => {
                let path = cx.root.join(src);
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| cx.err(b, format!("cannot read {}: {e}", path.display())))?;
                let shown = cx.file.parent().unwrap_or(Path::new(".")).join(src);
                parse_ssv(&text, &shown)?
                    .into_iter()
                    .map(|(n, v, l)| (n, v, shown.clone(), l))
                    .collect()
            }
            (None, Some(v)) => {
                let set = v
                    .child("ParameterSet")
                    .ok_or_else(|| cx.err(v, "no <ParameterSet>"))?;
                parameter_set(cx, set)?
                    .into_iter()
                    .map(|(n, v, l)| (n, v, cx.file.to_path_buf(), l))
                    .collect()
            }
            (Some(_), Some(_)) => return Err(cx.err(b, "both source and inline ParameterValues")),
            (None, None) => return Err(cx.err(b, "neither source nor ParameterValues")),
        };
    for (n, _, _, _) in &mut out {
        if let Some(s) = n.strip_prefix(prefix) {
            *n = s.to_string();
        }
    }
    Ok(out)
}

fn parameter_set(cx: &Ctx, set: &Element) -> Result<Vec<(String, Value, usize)>, SspError> {
    let mut out = Vec::new();
    for p in set
        .children_named("Parameters")
        .flat_map(|p| p.children.iter())
    {
        let name = cx.req(p, "name")?.to_string();
        let t = p
            .children
            .iter()
            .find(|c| c.name != "Annotations")
            .ok_or_else(|| cx.err(p, format!("parameter {name} has no value")))?;
        let v = cx.req(t, "value")?;
        let bad = |ty: &str| cx.err(t, format!("{name}: value=\"{v}\" is not {ty}"));
        let value = match t.name.as_str() {
            "Real" => Value::Real(v.trim().parse().map_err(|_| bad("a real"))?),
            "Integer" => Value::Integer(v.trim().parse().map_err(|_| bad("an integer"))?),
            "Boolean" => Value::Boolean(match v.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("a boolean")),
            }),
            "String" => Value::String(v.to_string()),
            "Enumeration" => Value::Text(v.to_string()),
            o => return Err(cx.err(t, format!("unsupported parameter type {o}"))),
        };
        out.push((name, value, p.line));
    }
    Ok(out)
}

/// Parse an `.ssv` file's `ParameterSet`: (name, value, line) in document order.
pub fn parse_ssv(text: &str, file: &Path) -> Result<Vec<(String, Value, usize)>, SspError> {
    let doc = xml::parse(text).map_err(|e| xml_err(file, e))?;
    let root = file.parent().unwrap_or(Path::new("."));
    let cx = Ctx { file, root };
    if doc.name != "ParameterSet" {
        return Err(cx.err(&doc, "the root element is not ParameterSet"));
    }
    parameter_set(&cx, &doc)
}

fn connection(cx: &Ctx, c: &Element, spec: &SystemSpec) -> Result<Connection, SspError> {
    if c.name != "Connection" {
        return Err(cx.err(c, "expected <Connection>"));
    }
    let (Some(se), Some(ee)) = (c.attr("startElement"), c.attr("endElement")) else {
        return Err(cx.err(c, "connections to system connectors are not supported"));
    };
    let (sc, ec) = (cx.req(c, "startConnector")?, cx.req(c, "endConnector")?);
    for el in [se, ee] {
        if spec.find(el).is_none() {
            return Err(cx.err(c, format!("no component {el}")));
        }
    }
    let (mut factor, mut offset) = (1.0, 0.0);
    for t in &c.children {
        match t.name.as_str() {
            "LinearTransformation" => {
                factor = cx.num(t, "factor")?.unwrap_or(1.0);
                offset = cx.num(t, "offset")?.unwrap_or(0.0);
            }
            "Annotations" | "ConnectionGeometry" => {}
            o => return Err(cx.err(t, format!("{o} is not supported"))),
        }
    }
    let r = |i: &str, v: &str| VarRef {
        instance: i.into(),
        variable: v.into(),
    };
    Ok(Connection {
        from: r(se, sc),
        to: r(ee, ec),
        factor,
        offset,
    })
}
