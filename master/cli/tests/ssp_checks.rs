//! SSP systems checked against their declarations and FMUs, and the single source of start
//! values: a connection to an undeclared connector, a connector with the wrong `kind`, a start
//! value of an unknown variable are errors naming the file, the line and the connection or
//! connector; `cosim validate SYSTEM` lists every problem; `cosim export` writes each start
//! value once, in a bound `.ssv`, and editing that file changes what `cosim run` computes.
//! Needs the packed FMUs in dist/ (`target/release/cosim pack --out dist`).

use cosim_master::archive::TempDir;
use cosim_master::ssp;
use cosim_master::system::{SystemSpec, Value};
use cosim_studies::benchmark::export::{builtin_spec, export_builtin};
use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::{dist, root};

/// A folder with `SystemStructure.ssd`: gm → sb (3-storey shear building), `connectors` for
/// sb (name, kind) and `conns` (start, end) as `instance.variable`; line 1 is the first line.
fn system(dir: &Path, sb_connectors: &[(&str, &str)], conns: &[(&str, &str)]) -> PathBuf {
    let d = dist();
    let k = |n: &str, kind: &str| {
        format!("<ssd:Connector name=\"{n}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>")
    };
    let sb: String = sb_connectors.iter().map(|(n, kd)| k(n, kd)).collect();
    let mut lines = vec![
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>".to_string(),
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"t\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\">".into(),
        "<ssd:System name=\"t\"><ssd:Elements>".into(),
        format!(
            "<ssd:Component name=\"gm\" source=\"{}\"><ssd:Connectors>",
            d.join("ground_motion.fmu").display()
        ),
        k("ag", "output"),
        "</ssd:Connectors></ssd:Component>".into(),
        format!(
            "<ssd:Component name=\"sb\" source=\"{}\"><ssd:Connectors>",
            d.join("shear_building.fmu").display()
        ),
        sb,
        "</ssd:Connectors></ssd:Component>".into(),
        "</ssd:Elements><ssd:Connections>".into(),
    ];
    for (a, b) in conns {
        let (ai, av) = a.split_once('.').unwrap();
        let (bi, bv) = b.split_once('.').unwrap();
        lines.push(format!("<ssd:Connection startElement=\"{ai}\" startConnector=\"{av}\" endElement=\"{bi}\" endConnector=\"{bv}\"/>"));
    }
    lines.push("</ssd:Connections></ssd:System>".into());
    lines.push("<ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.1\"/>".into());
    lines.push("</ssd:SystemStructureDescription>".into());
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join("SystemStructure.ssd"), lines.join("\n")).unwrap();
    dir.to_path_buf()
}

#[test]
fn connection_to_an_undeclared_connector_names_file_line_and_connection() {
    let t = TempDir::new("ssp-undeclared").unwrap();
    let s = system(
        &t.path().join("s"),
        &[("x[1]", "output")],
        &[("gm.ag", "sb.ag")],
    );
    let e = ssp::read(&s).err().expect("an undeclared connector");
    let m = e.to_string();
    assert_eq!(e.line, Some(11), "{m}");
    assert!(
        m.starts_with(&format!(
            "{}:11: <Connection>",
            s.join("SystemStructure.ssd").display()
        )),
        "{m}"
    );
    assert!(m.contains("connection gm.ag → sb.ag"), "{m}");
    assert!(
        m.contains("sb declares no connector \"ag\" (declared: x[1])"),
        "{m}"
    );
    // the same through `cosim run`
    let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("run")
        .arg(&s)
        .args(["--quiet", "--output"])
        .arg(t.path().join("o.csv"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("SystemStructure.ssd:11: <Connection>: connection gm.ag → sb.ag"),
        "{err}"
    );
}

#[test]
fn connector_with_the_wrong_kind_is_an_error() {
    let t = TempDir::new("ssp-kind").unwrap();
    // x[1] is an output of the shear building, declared as an input
    let s = system(
        &t.path().join("s"),
        &[("ag", "input"), ("x[1]", "input")],
        &[("gm.ag", "sb.ag")],
    );
    let e = ssp::read(&s).err().expect("a wrong kind");
    let m = e.to_string();
    assert_eq!(e.line, Some(8), "{m}");
    assert!(
        m.contains("<Connector>: sb.x[1]: declared kind=\"input\""),
        "{m}"
    );
    assert!(m.contains("causality=\"output\""), "{m}");
    // a connection that ends at an output
    let s = system(
        &t.path().join("s2"),
        &[("ag", "output")],
        &[("gm.ag", "sb.ag")],
    );
    let all = ssp::validate(&s);
    let text: Vec<String> = all.iter().map(ToString::to_string).collect();
    assert!(
        text.iter().any(|m| m.contains(":11: <Connection>")
            && m.contains(
                "sb.ag is declared kind=\"output\" (line 8), but a connection ends at an input"
            )),
        "{text:?}"
    );
    assert!(
        text.iter()
            .any(|m| m.contains(":8: <Connector>: sb.ag: declared kind=\"output\"")),
        "{text:?}"
    );
}

#[test]
fn validate_lists_every_problem_with_file_and_line() {
    let t = TempDir::new("ssp-validate").unwrap();
    let s = system(
        &t.path().join("s"),
        &[("ag", "output"), ("nope", "output")],
        &[("gm.ag", "sb.ag"), ("gm.ag", "sb.x[2]")],
    );
    let ssd = std::fs::read_to_string(s.join("SystemStructure.ssd")).unwrap();
    let ssd = ssd.replace(
        "</ssd:Connectors></ssd:Component>\n</ssd:Elements>",
        "</ssd:Connectors><ssd:ParameterBindings><ssd:ParameterBinding source=\"sb.ssv\"/></ssd:ParameterBindings></ssd:Component>\n</ssd:Elements>",
    );
    std::fs::write(s.join("SystemStructure.ssd"), ssd).unwrap();
    std::fs::write(
        s.join("sb.ssv"),
        "<?xml version=\"1.0\"?>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"sb\"><ssv:Parameters>\n<ssv:Parameter name=\"preset\"><ssv:Integer value=\"1\"/></ssv:Parameter>\n<ssv:Parameter name=\"presett\"><ssv:Integer value=\"1\"/></ssv:Parameter>\n</ssv:Parameters></ssv:ParameterSet>\n",
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("validate")
        .arg(&s)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8_lossy(&out.stdout);
    let ssd = s.join("SystemStructure.ssd").display().to_string();
    for want in [
        format!(
            "{ssd}:11: <Connection>: connection gm.ag → sb.ag: sb.ag is declared kind=\"output\""
        ),
        format!(
            "{ssd}:12: <Connection>: connection gm.ag → sb.x[2]: sb declares no connector \"x[2]\""
        ),
        format!("{ssd}:8: <Connector>: sb.ag: declared kind=\"output\""),
        format!("{ssd}:8: <Connector>: sb.nope: shear_building.fmu has no variable \"nope\""),
        format!(
            "{}:4: <Parameter>: sb.presett: shear_building.fmu has no variable",
            s.join("sb.ssv").display()
        ),
    ] {
        assert!(text.contains(&want), "missing\n  {want}\nin\n{text}");
    }
    assert!(text.contains("5 problem(s)"), "{text}");
    // a good system, and the committed examples
    for good in [
        root().join("examples/ssp/gm_shear"),
        root().join("examples/ssp/passive_on"),
        root().join("examples/benchmark/ssp/passive-on"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
            .arg("validate")
            .arg(&good)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{text}");
        assert!(text.contains("no problems found"), "{text}");
    }
}

fn run_csv(system: &Path, out: &Path, extra: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("run")
        .arg(system)
        .args(["--stop-time", "0.5", "--quiet", "--record"])
        .arg("bldg.d[20],damper_01.force,damper_20.force")
        .args(extra)
        .arg("--output")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn the_bound_ssv_is_the_one_source_of_start_values() {
    let t = TempDir::new("ssp-ssv").unwrap();
    for (dir, how) in [("folder", "ssd-only"), ("copy", "self-contained")] {
        let out = t.path().join(dir);
        if how == "ssd-only" {
            export_builtin("passive-on", &dist(), &out).unwrap();
        } else {
            let spec = builtin_spec("passive-on", &dist()).unwrap();
            ssp::write_ssp(&spec, &out).unwrap();
        }
        let ssd = std::fs::read_to_string(out.join("SystemStructure.ssd")).unwrap();
        assert!(!ssd.contains("<ssv:Parameter"), "{how}: no inline values");
        assert!(ssd.contains("<ssd:ParameterBinding source=\"resources/damper_01.ssv\"/>"));
        let on = run_csv(&out, &t.path().join(format!("{dir}-on.csv")), &[]);
        // 10 V → 0 V in every damper's .ssv: the run is then the passive-off system's
        for e in std::fs::read_dir(out.join("resources")).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "ssv") {
                let s = std::fs::read_to_string(&p).unwrap();
                let n = s.matches("<ssv:Real value=\"10.0\"/>").count();
                assert_eq!(n, 1, "{}: one voltage", p.display());
                std::fs::write(
                    &p,
                    s.replace("<ssv:Real value=\"10.0\"/>", "<ssv:Real value=\"0.0\"/>"),
                )
                .unwrap();
            }
        }
        let edited = run_csv(&out, &t.path().join(format!("{dir}-edited.csv")), &[]);
        assert_ne!(on, edited, "{how}: editing the .ssv changes the result");
        let off_dir = t.path().join(format!("{dir}-off"));
        export_builtin("passive-off", &dist(), &off_dir).unwrap();
        let off = run_csv(&off_dir, &t.path().join(format!("{dir}-off.csv")), &[]);
        assert_eq!(edited, off, "{how}: 0 V in the .ssv files = passive-off");
        // --param overrides the files
        let back = run_csv(
            &out,
            &t.path().join(format!("{dir}-param.csv")),
            &["--param", "damper_01.voltage=10"],
        );
        assert_ne!(back, edited);
    }
}

#[test]
fn instance_names_that_are_prefixes_are_refused_and_builtins_have_none() {
    let d = dist();
    let mut s = SystemSpec::new("p");
    s.component("damper_1", d.join("mr_damper.fmu"));
    s.component("damper_10", d.join("mr_damper.fmu"));
    s.param("damper_1", "n_devices", Value::Integer(2));
    let t = TempDir::new("ssp-prefix").unwrap();
    let e = ssp::write_ssp(&s, &t.path().join("p.ssp"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("\"damper_1\" is a prefix of damper_10") && e.contains("fmpy"),
        "{e}"
    );
    let names = [
        "uncontrolled",
        "passive-off",
        "passive-on",
        "ctrl-passive-off",
        "ctrl-passive-on",
        "coc",
        "mcoc",
        "maxmin",
        "tskinv",
        "lyapunov",
        "bang-bang",
        "med",
        "mhf",
        "signum",
        "active",
    ];
    for n in names {
        let spec = builtin_spec(n, &d).unwrap();
        assert!(ssp::check::prefix_problems(&spec).is_empty(), "{n}");
        assert!(
            spec.find("damper_01").is_some() || spec.find("damper_20").is_none(),
            "{n}"
        );
    }
    // reading such a system is fine (`cosim` is not affected); `cosim validate` names it
    let dir = t.path().join("prefix");
    std::fs::create_dir_all(&dir).unwrap();
    let comp = |n: &str| {
        format!(
            "<ssd:Component name=\"{n}\" source=\"{}\"><ssd:Connectors><ssd:Connector name=\"force\" kind=\"output\"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>",
            d.join("mr_damper.fmu").display()
        )
    };
    std::fs::write(
        dir.join("SystemStructure.ssd"),
        format!(
            "<ssd:SystemStructureDescription version=\"1.0\" name=\"p\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\">\n<ssd:System name=\"p\"><ssd:Elements>\n{}\n{}\n</ssd:Elements></ssd:System></ssd:SystemStructureDescription>",
            comp("damper_1"),
            comp("damper_10")
        ),
    )
    .unwrap();
    assert!(ssp::read(&dir).is_ok());
    let v = ssp::validate(&dir);
    assert_eq!(v.len(), 1, "{v:?}");
    assert_eq!(v[0].line, Some(3));
    assert!(
        v[0].message.contains("is a prefix of damper_10"),
        "{}",
        v[0]
    );
    let help = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["export", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    for (n, _) in cosim_studies::benchmark::systems::LAWS {
        assert!(help.contains(n), "`cosim export --help` does not list {n}");
    }
    assert!(!help.contains("for fmpy)"), "{help}");
    let e = builtin_spec("cocc", &d).unwrap_err();
    assert!(
        e.contains("known: uncontrolled") && e.contains("active"),
        "{e}"
    );
}
