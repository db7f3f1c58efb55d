//! Envelope plots (peak value per floor, floors on the vertical axis), one series per case.

use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;

const FONTS: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

/// Register a system TTF as "sans-serif"; false if none was found (plots then have no text).
pub fn register_font() -> bool {
    for p in FONTS {
        if let Ok(bytes) = std::fs::read(p) {
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                return true;
            }
        }
    }
    false
}

/// One curve: label and the value at floors 1…20.
pub struct Series {
    pub label: String,
    pub values: Vec<f64>,
}

pub fn envelopes(path: &Path, title: &str, x_label: &str, series: &[Series]) -> Result<(), String> {
    let text = register_font();
    let xmax = series
        .iter()
        .flat_map(|s| s.values.iter().copied())
        .fold(0.0, f64::max)
        * 1.08;
    let root = BitMapBackend::new(path, (1000, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let mut b = ChartBuilder::on(&root);
    b.margin(20);
    if text {
        b.caption(title, ("sans-serif", 26))
            .x_label_area_size(50)
            .y_label_area_size(60);
    }
    let mut chart = b
        .build_cartesian_2d(0.0..xmax, 0.0..20.5)
        .map_err(|e| e.to_string())?;
    if text {
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc("floor")
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(|e| e.to_string())?;
    } else {
        chart
            .configure_mesh()
            .disable_x_mesh()
            .draw()
            .map_err(|e| e.to_string())?;
    }
    for (k, s) in series.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let style = ShapeStyle::from(&color).stroke_width(2);
        let pts: Vec<(f64, f64)> = std::iter::once((s.values[0], 0.0))
            .chain(
                s.values
                    .iter()
                    .enumerate()
                    .map(|(i, &v)| (v, (i + 1) as f64)),
            )
            .collect();
        let pts = if pts[0].0 > 0.0 {
            pts[1..].to_vec()
        } else {
            pts
        };
        let series = chart
            .draw_series(LineSeries::new(pts.clone(), style))
            .map_err(|e| e.to_string())?;
        if text {
            series.label(&s.label).legend(move |(x, y)| {
                PathElement::new(
                    vec![(x, y), (x + 20, y)],
                    ShapeStyle::from(&color).stroke_width(2),
                )
            });
        }
        chart
            .draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))
            .map_err(|e| e.to_string())?;
    }
    if text {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}
