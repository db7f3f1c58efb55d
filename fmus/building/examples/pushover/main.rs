//! Static pushover of the benchmark frame (inverted-triangular and first-mode patterns),
//! displacement-controlled on the roof up to 3 % roof drift: the capacity curves (CSV, PNG),
//! first yield and the plastic hinge pattern (printed and in the CSV header). Floor 0 is the
//! ground level; column storey 1 runs from the ground to floor 1.
//!
//! ```text
//! cargo run --release -p building --example pushover -- --out results/uncontrolled
//! ```

#[path = "../uncontrolled/plot.rs"]
#[allow(dead_code)]
mod plot;

use building::element::Member;
use building::geometry::GROUND;
use building::pushover::{self, Pattern, Pushover};
use building::{Frame, Params};
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[path = "../common/mod.rs"]
mod common;
use common::arg;

const ROOF_DRIFT: f64 = 0.03;
const STEPS: usize = 300;

fn describe(m: Member, end: usize) -> String {
    match m {
        Member::Column { storey, line } => {
            let s = storey as isize - GROUND as isize + 1; // storey i above ground, <= 0 below
            format!(
                "column storey {s} line {} {}",
                line + 1,
                ["bottom", "top"][end]
            )
        }
        Member::Beam { level, bay } => {
            format!(
                "beam floor {} bay {} {}",
                level - GROUND,
                bay + 1,
                ["left", "right"][end]
            )
        }
    }
}

/// Plastic hinge pattern: beam ends per floor and column ends per storey.
fn pattern_summary(po: &Pushover) -> String {
    let mut beams = [0usize; 21];
    let mut cols: Vec<(isize, usize)> = Vec::new();
    for y in &po.yielded {
        match y.member {
            Member::Beam { level, .. } => beams[level - GROUND] += 1,
            Member::Column { storey, .. } => {
                cols.push((storey as isize - GROUND as isize + 1, y.end))
            }
        }
    }
    let beam_floors: Vec<String> = beams
        .iter()
        .enumerate()
        .filter(|(_, &c)| c > 0)
        .map(|(f, c)| format!("{f}:{c}"))
        .collect();
    let mut col_text: Vec<String> = Vec::new();
    let mut seen: Vec<(isize, usize)> = Vec::new();
    for c in &cols {
        if !seen.contains(c) {
            seen.push(*c);
            let k = cols.iter().filter(|x| *x == c).count();
            col_text.push(format!("storey {} {} x{k}", c.0, ["bottom", "top"][c.1]));
        }
    }
    format!(
        "beam ends yielded per floor (floor:count) {}; column ends {}",
        beam_floors.join(" "),
        if col_text.is_empty() {
            "none".into()
        } else {
            col_text.join(", ")
        }
    )
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let out = PathBuf::from(arg(&args, "--out").unwrap_or("results/uncontrolled".into()));
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let h = pushover::roof_height();
    let mut csv = String::new();
    writeln!(csv, "# Static pushover of the 20-storey benchmark frame (one N-S frame), displacement-controlled on the roof to {} % roof drift in {STEPS} steps", ROOF_DRIFT * 100.0).unwrap();
    writeln!(
        csv,
        "# made by: cargo run --release -p building --example pushover -- --out {}",
        out.display()
    )
    .unwrap();
    writeln!(csv, "# default parameters (E 199 GPa, post-yield ratio 0.02, no gravity moments), P-Delta off except in the *_p_delta curve; roof height above ground {h:.3} m").unwrap();
    let mut curves = Vec::new();
    for (name, pat, p_delta) in [
        ("inverted_triangular", Pattern::InvertedTriangular, false),
        ("first_mode", Pattern::FirstMode, false),
        (
            "inverted_triangular_p_delta",
            Pattern::InvertedTriangular,
            true,
        ),
    ] {
        let frame = Frame::benchmark(Params {
            p_delta,
            ..Params::default()
        });
        let po = pushover::run(&frame, pat, ROOF_DRIFT * h, STEPS)?;
        let fy = po.first_yield;
        let k0 = po.initial_stiffness();
        let last = *po.points.last().unwrap();
        let kt = po.final_tangent(20);
        let at = |d: f64| {
            po.points
                .iter()
                .find(|p| p.roof_drift >= d - 1e-12)
                .copied()
                .unwrap()
        };
        let (p1, p2) = (at(0.01), at(0.02));
        let peak = *po
            .points
            .iter()
            .max_by(|a, b| a.base_shear.total_cmp(&b.base_shear))
            .unwrap();
        let lines = [
            format!("{name}: initial stiffness {:.4e} N/m; first yield {} at roof drift {:.3} % (roof {:.3} m), base shear {:.1} kN ({:.3} of the frame weight)",
                k0, describe(fy.member, fy.end), 100.0 * fy.roof_drift, fy.roof, fy.base_shear / 1e3, fy.base_shear / frame.seismic_weight(9.80665)),
            format!("{name}: at 1 % roof drift V {:.1} kN, {} plastic ends, max storey drift {:.2} %; at 2 %: V {:.1} kN, {} ends, {:.2} %; at 3 %: V {:.1} kN, {} ends, {:.2} %; tangent over the last 0.2 % / initial {:.4}; peak V {:.1} kN at {:.2} %",
                p1.base_shear / 1e3, p1.plastic_ends, 100.0 * p1.max_storey_drift, p2.base_shear / 1e3, p2.plastic_ends, 100.0 * p2.max_storey_drift,
                last.base_shear / 1e3, last.plastic_ends, 100.0 * last.max_storey_drift, kt / k0, peak.base_shear / 1e3, 100.0 * peak.roof_drift),
            format!("{name}: hinge sequence (first 8): {}", po.yielded.iter().take(8).map(|y| format!("{} @ {:.3} %", describe(y.member, y.end), 100.0 * y.roof_drift)).collect::<Vec<_>>().join("; ")),
            format!("{name}: hinge pattern at 3 %: {}", pattern_summary(&po)),
        ];
        for l in &lines {
            eprintln!("{l}");
            writeln!(csv, "# {l}").unwrap();
        }
        curves.push((name, po));
    }
    writeln!(
        csv,
        "pattern,step,roof_m,roof_drift,base_shear_N,max_storey_drift,plastic_ends,iterations"
    )
    .unwrap();
    for (name, po) in &curves {
        for (k, p) in po.points.iter().enumerate() {
            writeln!(
                csv,
                "{name},{k},{:.6e},{:.6e},{:.6e},{:.6e},{},{}",
                p.roof,
                p.roof_drift,
                p.base_shear,
                p.max_storey_drift,
                p.plastic_ends,
                p.iterations
            )
            .unwrap();
        }
    }
    std::fs::write(out.join("pushover.csv"), csv).map_err(|e| e.to_string())?;
    capacity_plot(&out.join("pushover.png"), &curves)?;
    eprintln!(
        "wrote {} and {}",
        out.join("pushover.csv").display(),
        out.join("pushover.png").display()
    );
    Ok(())
}

fn capacity_plot(path: &Path, curves: &[(&str, Pushover)]) -> Result<(), String> {
    let text = plot::register_font();
    let vmax = curves
        .iter()
        .flat_map(|(_, p)| p.points.iter().map(|q| q.base_shear))
        .fold(0.0, f64::max)
        / 1e3
        * 1.1;
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let mut b = ChartBuilder::on(&root);
    b.margin(20);
    if text {
        b.caption(
            "Pushover capacity curves (one N-S frame)",
            ("sans-serif", 26),
        )
        .x_label_area_size(50)
        .y_label_area_size(70);
    }
    let mut chart = b
        .build_cartesian_2d(0.0..ROOF_DRIFT * 100.0 * 1.02, 0.0..vmax)
        .map_err(|e| e.to_string())?;
    if text {
        chart
            .configure_mesh()
            .x_desc("roof drift [%]")
            .y_desc("base shear [kN]")
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(|e| e.to_string())?;
    } else {
        chart.configure_mesh().draw().map_err(|e| e.to_string())?;
    }
    for (k, (name, po)) in curves.iter().enumerate() {
        let color = [
            RGBColor(200, 30, 60),
            RGBColor(40, 150, 60),
            RGBColor(30, 80, 200),
        ][k % 3]
            .to_rgba();
        let pts: Vec<(f64, f64)> = po
            .points
            .iter()
            .map(|p| (100.0 * p.roof_drift, p.base_shear / 1e3))
            .collect();
        let s = chart
            .draw_series(LineSeries::new(
                pts,
                ShapeStyle::from(&color).stroke_width(2),
            ))
            .map_err(|e| e.to_string())?;
        if text {
            s.label(name.replace('_', " ")).legend(move |(x, y)| {
                PathElement::new(
                    vec![(x, y), (x + 20, y)],
                    ShapeStyle::from(&color).stroke_width(2),
                )
            });
        }
        let fy = po.first_yield;
        chart
            .draw_series(std::iter::once(Circle::new(
                (100.0 * fy.roof_drift, fy.base_shear / 1e3),
                6,
                color.filled(),
            )))
            .map_err(|e| e.to_string())?;
    }
    if text {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}
