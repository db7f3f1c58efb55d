//! Minimal PNG line plots for the studies (plotters, bitmap backend). Text is drawn with a
//! TTF registered at run time (`IDENT_FONT`, else DejaVu Sans); without one the plot has
//! no text and a note is printed.

use plotters::prelude::*;
use std::path::Path;

const FONTS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

fn font() -> bool {
    use std::sync::OnceLock;
    static F: OnceLock<bool> = OnceLock::new();
    *F.get_or_init(|| {
        let env = std::env::var("IDENT_FONT").ok();
        for p in env.iter().map(String::as_str).chain(FONTS.iter().copied()) {
            if let Ok(b) = std::fs::read(p) {
                let b: &'static [u8] = Box::leak(b.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, b).is_ok() {
                    return true;
                }
            }
        }
        eprintln!("note: no TTF font found; plots are drawn without text");
        false
    })
}

/// A curve: label, points, dashed (truth) or solid (estimate).
pub struct Curve {
    pub label: String,
    pub pts: Vec<(f64, f64)>,
    pub dashed: bool,
}

impl Curve {
    pub fn new(label: &str, t: &[f64], y: &[f64], every: usize) -> Self {
        let pts = t
            .iter()
            .zip(y)
            .step_by(every.max(1))
            .map(|(a, b)| (*a, *b))
            .collect();
        Self {
            label: label.into(),
            pts,
            dashed: false,
        }
    }
    pub fn truth(mut self) -> Self {
        self.dashed = true;
        self
    }
}

/// Panels stacked vertically, each `(title, y label, curves)`, sharing the x axis.
pub fn panels(path: &Path, x_label: &str, rows: &[(&str, &str, Vec<Curve>)]) -> Result<(), String> {
    let text = font();
    let h = 330 * rows.len() as u32;
    let root = BitMapBackend::new(path, (1100, h)).into_drawing_area();
    let e = |x: &dyn std::fmt::Display| format!("{}: {x}", path.display());
    root.fill(&WHITE).map_err(|x| e(&x))?;
    for (area, (title, ylab, curves)) in root.split_evenly((rows.len(), 1)).iter().zip(rows) {
        // y range: 1st–99th percentile of all points (initial transients would flatten the
        // rest), padded; points outside are clamped to the frame.
        let mut ys: Vec<f64> = curves
            .iter()
            .flat_map(|c| c.pts.iter().map(|p| p.1))
            .filter(|v| v.is_finite())
            .collect();
        let xs = curves.iter().flat_map(|c| c.pts.iter().map(|p| p.0));
        let (x0, x1) = xs.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
        if ys.is_empty() || x0 >= x1 {
            continue;
        }
        ys.sort_by(f64::total_cmp);
        let q = |f: f64| ys[((ys.len() - 1) as f64 * f) as usize];
        let (y0, y1) = (q(0.01), q(0.99));
        let pad = if y1 > y0 {
            0.15 * (y1 - y0)
        } else {
            0.1 * y0.abs().max(1e-9)
        };
        let (y0, y1) = (y0 - pad, y1 + pad);
        let clamp = |p: &(f64, f64)| (p.0, p.1.clamp(y0, y1));
        let mut b = ChartBuilder::on(area);
        b.margin(12);
        if text {
            b.caption(*title, ("sans-serif", 22))
                .x_label_area_size(40)
                .y_label_area_size(80);
        }
        let mut ch = b.build_cartesian_2d(x0..x1, y0..y1).map_err(|x| e(&x))?;
        let mut mesh = ch.configure_mesh();
        if text {
            mesh.x_desc(x_label)
                .y_desc(*ylab)
                .label_style(("sans-serif", 15));
        } else {
            mesh.x_labels(0).y_labels(0);
        }
        mesh.draw().map_err(|x| e(&x))?;
        for (i, c) in curves.iter().enumerate() {
            let col = Palette99::pick(i).to_rgba();
            // width 1: plotters draws thick near-vertical segments with long spikes
            let style = col.stroke_width(1);
            let s = if c.dashed {
                let pts: Vec<_> = c.pts.iter().map(clamp).collect();
                ch.draw_series(DashedLineSeries::new(pts, 6, 4, style))
                    .map_err(|x| e(&x))?
            } else {
                ch.draw_series(LineSeries::new(c.pts.iter().map(clamp), style))
                    .map_err(|x| e(&x))?
            };
            if text {
                s.label(c.label.clone())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
            }
        }
        if text {
            ch.configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font(("sans-serif", 14))
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(|x| e(&x))?;
        }
    }
    root.present().map_err(|x| e(&x))
}
