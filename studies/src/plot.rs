//! PNG plots with plotters (bitmap backend, text through ab_glyph).
//!
//! Fonts: the first TTF found among [`FONT_CANDIDATES`] (DejaVu Sans on Debian/Ubuntu) is
//! registered at run time. If none is found the plot is drawn without any text (no axis
//! labels, ticks or legend) and [`loops_png`] says so in its return value.

use plotters::prelude::*;
use std::path::Path;

/// Where a TTF is looked for, in order (`COSIM_FONT` first, when set).
pub const FONT_CANDIDATES: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/dejavu/DejaVuSansCondensed.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
];

pub(crate) fn register_font() -> bool {
    use std::sync::OnceLock;
    static OK: OnceLock<bool> = OnceLock::new();
    *OK.get_or_init(|| {
        let env = std::env::var("COSIM_FONT").ok();
        let paths = env
            .iter()
            .map(String::as_str)
            .chain(FONT_CANDIDATES.iter().copied());
        for p in paths {
            if let Ok(bytes) = std::fs::read(p) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                    return true;
                }
            }
        }
        false
    })
}

/// One curve: legend label and (x, y) points.
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points in plot units.
    pub points: Vec<(f64, f64)>,
}

fn bounds(series: &[Series]) -> (f64, f64, f64, f64) {
    let pts = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let pad = |a: f64, b: f64| if b > a { 0.05 * (b - a) } else { 1.0 };
    let (px, py) = (pad(x0, x1), pad(y0, y1));
    (x0 - px, x1 + px, y0 - py, y1 + py)
}

/// Draw `series` as lines into a 1000×750 PNG, legend upper left; returns a note when drawn
/// without text. A point with a non-finite coordinate breaks its line (a gap).
pub fn loops_png(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<Option<String>, String> {
    lines_png(
        path,
        title,
        x_label,
        y_label,
        series,
        SeriesLabelPosition::UpperLeft,
    )
}

/// [`loops_png`] with the legend at `legend`.
pub fn lines_png(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    legend: SeriesLabelPosition,
) -> Result<Option<String>, String> {
    let text = register_font();
    let root = BitMapBackend::new(path, (1000, 750)).into_drawing_area();
    let e = |e: &dyn std::fmt::Display| format!("plotting {}: {e}", path.display());
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (x0, x1, y0, y1) = bounds(series);
    let mut b = ChartBuilder::on(&root);
    b.margin(20);
    if text {
        b.caption(title, ("sans-serif", 28))
            .x_label_area_size(55)
            .y_label_area_size(75);
    }
    let mut chart = b.build_cartesian_2d(x0..x1, y0..y1).map_err(|x| e(&x))?;
    if text {
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .label_style(("sans-serif", 18))
            .axis_desc_style(("sans-serif", 20))
            .draw()
            .map_err(|x| e(&x))?;
    } else {
        chart
            .configure_mesh()
            .x_labels(0)
            .y_labels(0)
            .draw()
            .map_err(|x| e(&x))?;
    }
    for (i, s) in series.iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        let pieces: Vec<&[(f64, f64)]> = s
            .points
            .split(|p| !(p.0.is_finite() && p.1.is_finite()))
            .filter(|p| !p.is_empty())
            .collect();
        for piece in pieces.iter().skip(1) {
            chart
                .draw_series(LineSeries::new(
                    piece.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(|x| e(&x))?;
        }
        let first = pieces.first().copied().unwrap_or(&[]);
        let drawn = chart
            .draw_series(LineSeries::new(
                first.iter().copied(),
                color.stroke_width(2),
            ))
            .map_err(|x| e(&x))?;
        if text {
            drawn.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
        }
    }
    if text {
        chart
            .configure_series_labels()
            .position(legend)
            .label_font(("sans-serif", 18))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))?;
    Ok((!text).then(|| {
        format!(
            "no TTF font found ({} or COSIM_FONT): the plot has no text",
            FONT_CANDIDATES[0]
        )
    }))
}
