//! Systems of the packed FMUs in dist/ (build them first: `cargo build --release --workspace
//! && target/release/cosim pack --out dist`): the Jacobi and Gauss–Seidel exchanges, step
//! multiples, linear transformations, algebraic loops, SSD errors and the SSP round trip.

use cosim_master::algorithm::{Algorithm, Execution, InitialExchange, RunConfig};
use cosim_master::observer::{LastValue, TimeSeries};
use cosim_master::ssp;
use cosim_master::system::{SystemSpec, Value};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    // the package is master/<part>/: the repository root is two levels up
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .unwrap()
        .to_path_buf()
}

fn fmu(name: &str) -> PathBuf {
    let p = root().join("dist").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run target/release/cosim pack --out dist",
        p.display()
    );
    p
}

fn gm_shear() -> SystemSpec {
    let mut s = SystemSpec::new("gm_shear");
    s.component("gm", fmu("ground_motion"));
    s.component("sb", fmu("shear_building"));
    s.param("gm", "seed", Value::Integer(3));
    s.param("sb", "preset", Value::Integer(1));
    s.connect("gm.ag", "sb.ag").unwrap();
    s.experiment.stop = Some(2.0);
    s.experiment.step = Some(0.005);
    s
}

fn run(s: &SystemSpec, a: Algorithm, rec: &[&str]) -> TimeSeries {
    let cfg = RunConfig::from_spec(s).unwrap().algorithm(a);
    let mut ts = TimeSeries::default();
    Execution::new(s, cfg)
        .unwrap()
        .run(rec, &mut [&mut ts])
        .unwrap();
    ts
}

#[test]
fn jacobi_passes_outputs_one_step_late_gauss_seidel_at_once() {
    let s = gm_shear();
    let j = run(&s, Algorithm::Jacobi, &["gm.ag", "sb.ag"]);
    assert_eq!(j.time.len(), 401);
    let (ag, inp) = (j.get("gm.ag").unwrap(), j.get("sb.ag").unwrap());
    assert!(ag.iter().any(|&x| x.abs() > 1e-3), "the ground moves");
    for k in 0..400 {
        assert_eq!(
            inp[k + 1],
            ag[k],
            "Jacobi: input of step k = output after step k-1"
        );
    }
    let g = run(&s, Algorithm::GaussSeidel, &["gm.ag", "sb.ag"]);
    let (ag, inp) = (g.get("gm.ag").unwrap(), g.get("sb.ag").unwrap());
    for k in 1..=400 {
        assert_eq!(inp[k], ag[k], "Gauss-Seidel: gm steps first");
    }
}

#[test]
fn linear_transformation_and_step_multiple() {
    let mut s = gm_shear();
    s.connections.clear();
    s.connect_linear("gm.ag", "sb.ag", 2.0, 0.5).unwrap();
    s.find_mut("gm").unwrap().step_multiple = 2;
    let j = run(&s, Algorithm::Jacobi, &["gm.ag", "sb.ag"]);
    let (ag, inp) = (j.get("gm.ag").unwrap(), j.get("sb.ag").unwrap());
    for k in 0..400 {
        if k % 2 == 1 {
            assert_eq!(ag[k + 1], ag[k], "gm steps every second base step only");
        }
        assert_eq!(inp[k + 1], 2.0 * ag[k] + 0.5);
    }
    assert!(ag[3] != ag[2], "and changes at the next macro step");
}

/// The 20-storey building with an MR damper group (3 devices, 0 V) in storey 1.
fn storey(h: f64) -> SystemSpec {
    let mut s = SystemSpec::new("storey");
    s.component("gm", fmu("ground_motion"));
    s.component("sb", fmu("building"));
    s.component("mr", fmu("mr_damper"));
    s.param("mr", "n_devices", Value::Integer(3));
    s.param("mr", "voltage", Value::Real(0.0));
    s.connect("gm.ag", "sb.ag").unwrap();
    s.connect("sb.d[1]", "mr.x").unwrap();
    s.connect("sb.dv[1]", "mr.v").unwrap();
    s.connect("mr.force", "sb.f[1]").unwrap();
    s.experiment.stop = Some(2.0);
    s.experiment.step = Some(h);
    s
}

#[test]
fn jacobi_and_gauss_seidel_differ_by_o_h_and_converge() {
    let cfg = RunConfig::from_spec(&storey(0.004))
        .unwrap()
        .algorithm(Algorithm::GaussSeidel);
    let order = Execution::new(&storey(0.004), cfg).unwrap();
    assert_eq!(
        order.order(),
        ["gm", "sb", "mr"],
        "building before its damper"
    );
    let mut diffs = Vec::new();
    for h in [0.004, 0.002, 0.001] {
        let rec = ["sb.x[1]"];
        let mut a = LastValue::default();
        let mut b = LastValue::default();
        let s = storey(h);
        let c = RunConfig::from_spec(&s).unwrap();
        Execution::new(&s, c.clone())
            .unwrap()
            .run(&rec, &mut [&mut a])
            .unwrap();
        Execution::new(&s, c.algorithm(Algorithm::GaussSeidel))
            .unwrap()
            .run(&rec, &mut [&mut b])
            .unwrap();
        let (x, y) = (a.get("sb.x[1]").unwrap(), b.get("sb.x[1]").unwrap());
        assert!(x.is_finite() && y.is_finite() && x.abs() > 1e-6, "{x} {y}");
        diffs.push((x - y).abs() / x.abs());
    }
    eprintln!("relative Jacobi - Gauss-Seidel differences at t = 2 s: {diffs:?}");
    assert!(diffs[0] > 0.0);
    assert!(
        diffs[1] < 0.75 * diffs[0] && diffs[2] < 0.75 * diffs[1],
        "{diffs:?}"
    );
}

#[test]
fn algebraic_loop_is_named_for_gauss_seidel_only() {
    let mut s = SystemSpec::new("loop");
    s.component("d1", fmu("mr_damper"));
    s.component("d2", fmu("mr_damper"));
    s.connect("d1.force", "d2.x").unwrap();
    s.connect("d2.force", "d1.x").unwrap();
    s.experiment.stop = Some(0.01);
    s.experiment.step = Some(0.005);
    let cfg = RunConfig::from_spec(&s).unwrap();
    let e = Execution::new(&s, cfg.clone().algorithm(Algorithm::GaussSeidel))
        .err()
        .expect("a loop")
        .to_string();
    assert!(e.contains("algebraic loop"), "{e}");
    for n in ["d1.force", "d2.x", "d2.force", "d1.x"] {
        assert!(e.contains(n), "{e}");
    }
    let mut lv = LastValue::default();
    Execution::new(&s, cfg)
        .unwrap()
        .run(&["d1.force"], &mut [&mut lv])
        .unwrap();
}

#[test]
fn initial_exchange_zero_is_fmpy_propagate_is_libcosim() {
    let s = storey(0.005);
    let mut cfg = RunConfig::from_spec(&s).unwrap();
    let mut p = TimeSeries::default();
    Execution::new(&s, cfg.clone())
        .unwrap()
        .run(&["sb.f[1]", "mr.force"], &mut [&mut p])
        .unwrap();
    cfg.initial = InitialExchange::Zero;
    let mut z = TimeSeries::default();
    Execution::new(&s, cfg)
        .unwrap()
        .run(&["sb.f[1]", "mr.force"], &mut [&mut z])
        .unwrap();
    let f0 = p.get("mr.force").unwrap()[0];
    assert!(f0 != 0.0, "the damper has a force at rest (k1 (x - x0))");
    assert_eq!(
        p.get("sb.f[1]").unwrap()[1],
        f0,
        "propagated into the first step"
    );
    assert_eq!(z.get("sb.f[1]").unwrap()[1], 0.0, "zero in the first step");
}

#[test]
fn ssd_errors_name_file_line_and_element() {
    let text = "<ssd:SystemStructureDescription xmlns:ssd=\"x\" version=\"1.0\" name=\"s\">\n<ssd:System name=\"s\">\n<ssd:Elements>\n<ssd:Component name=\"a\" source=\"a.fmu\"/>\n</ssd:Elements>\n<ssd:Connections>\n<ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\" endConnector=\"u\"/>\n</ssd:Connections>\n</ssd:System>\n</ssd:SystemStructureDescription>";
    let f = Path::new("bad.ssd");
    let e = ssp::parse_ssd(text, f, Path::new(".")).unwrap_err();
    assert_eq!(e.line, Some(7), "{e}");
    let s = e.to_string();
    assert!(
        s.starts_with("bad.ssd:7: <Connection>") && s.contains("no component b"),
        "{s}"
    );
    let bad_num = text
        .replace("endElement=\"b\"", "endElement=\"a\"")
        .replace(
            "name=\"s\">\n<ssd:System",
            "name=\"s\">\n<ssd:DefaultExperiment stopTime=\"ten\"/><ssd:System",
        );
    let e = ssp::parse_ssd(&bad_num, f, Path::new(".")).unwrap_err();
    assert!(
        e.to_string()
            .contains("bad.ssd:2: <DefaultExperiment>: stopTime=\"ten\""),
        "{e}"
    );
    let e = ssp::parse_ssd("<a>\n<b>\n</c>", f, Path::new(".")).unwrap_err();
    assert_eq!(e.line, Some(3), "{e}");
    let no_src = text.replace(" source=\"a.fmu\"", "");
    let e = ssp::parse_ssd(&no_src, f, Path::new(".")).unwrap_err();
    assert!(
        e.to_string()
            .contains(":4: <Component>: missing attribute source"),
        "{e}"
    );
}

#[test]
fn example_with_ssv_binding_reads_and_runs() {
    let s = ssp::read(&root().join("examples/ssp/gm_shear")).unwrap();
    let gm = s.spec.find("gm").unwrap();
    assert!(gm.params.contains(&("seed".into(), Value::Integer(7))));
    assert_eq!(s.spec.experiment.step, Some(0.005));
    let mut spec = s.spec.clone();
    spec.experiment.stop = Some(0.1);
    let ts = run(&spec, Algorithm::Jacobi, &["sb.x[1]"]);
    assert_eq!(ts.time.len(), 21);
}

#[test]
fn write_read_round_trip_and_self_contained_ssp() {
    let src = ssp::read(&root().join("examples/ssp/passive_on")).unwrap();
    let mut spec = src.spec.clone();
    spec.find_mut("gm").unwrap().step_multiple = 2;
    spec.connections[0].factor = 1.5;
    let dir = cosim_master::archive::TempDir::new("ssp-test").unwrap();
    let out = ssp::write_ssp(&spec, &dir.path().join("p.ssp")).unwrap();
    let back = ssp::read(&out).unwrap();
    let mut a = spec.clone();
    let mut b = back.spec.clone();
    for c in a.components.iter_mut().chain(b.components.iter_mut()) {
        c.source = PathBuf::new();
        c.exposed.sort();
    }
    assert_eq!(a, b);
    assert_eq!(back.spec.experiment.algorithm, Some(Algorithm::GaussSeidel));
    assert!(back.root.join("resources/building.fmu").is_file());
    let folder = ssp::write_ssp(&spec, &dir.path().join("folder")).unwrap();
    let f = ssp::read(&folder).unwrap();
    let mut x = f.spec.clone();
    x.experiment.stop = Some(0.05);
    let mut y = back.spec.clone();
    y.experiment.stop = Some(0.05);
    let (p, q) = (
        run(&x, Algorithm::Jacobi, &["bldg.a[1]"]),
        run(&y, Algorithm::Jacobi, &["bldg.a[1]"]),
    );
    assert_eq!(p.values, q.values);
}
