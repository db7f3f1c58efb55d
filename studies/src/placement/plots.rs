//! The placement figures: fronts in the (J3, J1) and (J3, J2) planes, and the devices per
//! storey of the picks.

use super::chromosome::Layout;
use crate::plot::register_font;
use plotters::prelude::*;
use std::path::Path;

/// The points of one front (one count of devices).
pub struct FrontSet {
    /// Legend text.
    pub label: String,
    /// Layouts and J1–J3.
    pub points: Vec<(Layout, [f64; 3])>,
}

fn span(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let lo = v.clone().fold(f64::INFINITY, f64::min);
    let hi = v.fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.08 * (hi - lo) } else { 0.01 };
    (lo - pad, hi + pad)
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// A white figure of `size` pixels at `path` with `title` on top (when a font is available),
/// and whether text can be drawn.
fn titled_figure<'a>(
    path: &'a Path,
    size: (u32, u32),
    title: &str,
    title_px: u32,
) -> Result<(Area<'a>, bool), String> {
    let text = register_font();
    let e = |x: &dyn std::fmt::Display| format!("plotting {}: {x}", path.display());
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let root = if text {
        root.titled(title, ("sans-serif", title_px))
            .map_err(|x| e(&x))?
    } else {
        root
    };
    Ok((root, text))
}

type Panel<'a> = ChartContext<
    'a,
    BitMapBackend<'a>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// One scatter panel on `area` over `x` × `y`, its mesh drawn with the axis descriptions
/// `desc` (x, y) when text can be drawn (`text`), without labels otherwise.
fn scatter_panel<'a>(
    area: &Area<'a>,
    x: (f64, f64),
    y: (f64, f64),
    desc: (&str, &str),
    text: bool,
    path: &Path,
) -> Result<Panel<'a>, String> {
    let e = |x: &dyn std::fmt::Display| format!("plotting {}: {x}", path.display());
    let mut b = ChartBuilder::on(area);
    b.margin(15);
    if text {
        b.x_label_area_size(45).y_label_area_size(60);
    }
    let mut chart = b
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|x| e(&x))?;
    let mut mesh = chart.configure_mesh();
    if text {
        mesh.x_desc(desc.0)
            .y_desc(desc.1)
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17));
    } else {
        mesh.x_labels(0).y_labels(0);
    }
    mesh.draw().map_err(|x| e(&x))?;
    Ok(chart)
}

/// J1 vs J3 (left) and J2 vs J3 (right). With one front, one colour per layout (the same in
/// both panels); with several, one colour per front. Picks: squares; `reference`: a star.
pub fn fronts_png(
    path: &Path,
    title: &str,
    fronts: &[FrontSet],
    picks: &[(String, Layout, [f64; 3])],
    reference: Option<[f64; 3]>,
) -> Result<(), String> {
    let e = |x: &dyn std::fmt::Display| format!("plotting {}: {x}", path.display());
    let (root, text) = titled_figure(path, (1400, 650), title, 24)?;
    let panels = root.split_evenly((1, 2));
    let ok = |f: &[f64; 3]| f.iter().all(|v| *v < super::evaluate::PENALTY);
    let pts = || {
        fronts
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .chain(reference)
            .filter(ok)
    };
    let (x0, x1) = span(pts().map(|f| f[2]));
    for (panel, k) in panels.iter().zip([0usize, 1]) {
        let y_desc = if k == 0 {
            "J1 (peak drift ratio)"
        } else {
            "J2 (peak floor acceleration)"
        };
        let mut chart = scatter_panel(
            panel,
            (x0, x1),
            span(pts().map(|f| f[k])),
            ("J3 (peak base shear)", y_desc),
            text,
            path,
        )?;
        for (si, s) in fronts.iter().enumerate() {
            for (pi, (_, f)) in s.points.iter().enumerate().filter(|(_, p)| ok(&p.1)) {
                let c = if fronts.len() == 1 {
                    Palette99::pick(pi).to_rgba()
                } else {
                    Palette99::pick(si).to_rgba()
                };
                chart
                    .draw_series(std::iter::once(Circle::new((f[2], f[k]), 5, c.filled())))
                    .map_err(|x| e(&x))?;
            }
            if fronts.len() > 1 && text {
                let c = Palette99::pick(si).to_rgba();
                chart
                    .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
                    .map_err(|x| e(&x))?
                    .label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 8, y), 5, c.filled()));
            }
        }
        for (_, _, f) in picks.iter().filter(|p| ok(&p.2)) {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((f[2], f[k]))
                        + Rectangle::new([(-8, -8), (8, 8)], GREEN.stroke_width(3)),
                ))
                .map_err(|x| e(&x))?;
        }
        if let Some(r) = reference {
            let drawn = chart
                .draw_series(std::iter::once(
                    EmptyElement::at((r[2], r[k]))
                        + Cross::new((0, 0), 9, BLACK.stroke_width(3))
                        + TriangleMarker::new((0, 0), 7, BLACK.stroke_width(2)),
                ))
                .map_err(|x| e(&x))?;
            if text {
                drawn
                    .label("reference")
                    .legend(|(x, y)| Cross::new((x + 8, y), 7, BLACK.stroke_width(3)));
            }
        }
        if text && (reference.is_some() || fronts.len() > 1) {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font(("sans-serif", 15))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))
}

/// Devices per storey of each pick: one panel per pick, storeys 1…20 upwards.
pub fn layouts_png(
    path: &Path,
    title: &str,
    picks: &[(String, Layout, [f64; 3])],
) -> Result<(), String> {
    let e = |x: &dyn std::fmt::Display| format!("plotting {}: {x}", path.display());
    let size = (300 * picks.len().max(1) as u32 + 100, 700);
    let (root, text) = titled_figure(path, size, title, 22)?;
    let max = picks
        .iter()
        .flat_map(|p| p.1.iter().copied())
        .max()
        .unwrap_or(1)
        .max(1);
    for (panel, (name, l, f)) in root.split_evenly((1, picks.len().max(1))).iter().zip(picks) {
        let mut b = ChartBuilder::on(panel);
        b.margin(12);
        if text {
            b.caption(
                format!("{name}: J = {:.3}, {:.3}, {:.3}", f[0], f[1], f[2]),
                ("sans-serif", 14),
            )
            .x_label_area_size(40)
            .y_label_area_size(40);
        }
        let mut chart = b
            .build_cartesian_2d(0f64..(max as f64 + 0.5), 0.5f64..20.5)
            .map_err(|x| e(&x))?;
        let mut mesh = chart.configure_mesh();
        if text {
            mesh.x_desc("devices")
                .y_desc("storey")
                .y_labels(20)
                .x_labels(max as usize + 1)
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_label_formatter(&|v| format!("{v:.0}"))
                .label_style(("sans-serif", 13));
        } else {
            mesh.x_labels(0).y_labels(0);
        }
        mesh.draw().map_err(|x| e(&x))?;
        chart
            .draw_series(l.iter().enumerate().filter(|(_, &n)| n > 0).map(|(k, &n)| {
                let y = k as f64 + 1.0;
                Rectangle::new(
                    [(0.0, y - 0.35), (n as f64, y + 0.35)],
                    BLUE.mix(0.7).filled(),
                )
            }))
            .map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))
}

/// `assess.png` of `cosim place assess`: peak drift J1 against peak acceleration J2 (left)
/// and RMS drift J4 against RMS acceleration J5 (right), worst case over the cases, one
/// point per layout; green where the layout meets its condition (`meets`), red where not;
/// the lines J = 1 (the uncontrolled responses) drawn on both axes.
pub fn assess_png(path: &Path, title: &str, points: &[([f64; 17], bool)]) -> Result<(), String> {
    let e = |x: &dyn std::fmt::Display| format!("plotting {}: {x}", path.display());
    let (root, text) = titled_figure(path, (1300, 620), title, 22)?;
    let panels = root.split_evenly((1, 2));
    let axes = [
        (
            0usize,
            1usize,
            "J1 (peak drift ratio)",
            "J2 (peak floor acceleration)",
        ),
        (3, 4, "J4 (RMS drift ratio)", "J5 (RMS floor acceleration)"),
    ];
    for (panel, (kx, ky, xd, yd)) in panels.iter().zip(axes) {
        let with_one = |k: usize| points.iter().map(move |p| p.0[k]).chain([1.0]);
        let (x0, x1) = span(with_one(kx));
        let (y0, y1) = span(with_one(ky));
        let mut chart = scatter_panel(panel, (x0, x1), (y0, y1), (xd, yd), text, path)?;
        let grey = BLACK.mix(0.5).stroke_width(2);
        chart
            .draw_series(LineSeries::new([(1.0, y0), (1.0, y1)], grey))
            .map_err(|x| e(&x))?;
        chart
            .draw_series(LineSeries::new([(x0, 1.0), (x1, 1.0)], grey))
            .map_err(|x| e(&x))?;
        for (j, meets) in points {
            let c = if *meets { GREEN.mix(0.9) } else { RED.mix(0.7) };
            chart
                .draw_series(std::iter::once(Circle::new((j[kx], j[ky]), 5, c.filled())))
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))
}
