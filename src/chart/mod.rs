//! Line charts as SVG (plotters' SVG backend, rendered into a string): the paper report
//! writes them to files and the dashboard serves them over HTTP. Pure presentation: no I/O.
//!
//! This module holds the figure model ([`Figure`], [`Panel`], [`Series`]), its renderer
//! ([`render_svg`]) and the helpers every figure shares (colours, band positions, the
//! wavelength axis); [`job`] draws a job's figures (roughness, growth, force, receptance,
//! decay), [`study`] a study's results (metric figures and heat maps), [`optimise`] an
//! optimisation's (convergence and the objective against each variable), [`damper`] the
//! absorber against the elastomer temperature (`railwear damper --chart`); the paper report
//! builds its figures from these parts (`crate::report`).
//!
//! Why server-side SVG rather than a JavaScript chart library: one chart code path for the
//! report and the dashboard, nothing to vendor or keep up to date in the browser, the same
//! picture for every client (a `curl` or a report gets what the page shows), and the charts
//! are tested in Rust next to the data they draw. plotters escapes every text it writes, so a
//! user-chosen label cannot inject markup.

pub mod damper;
pub mod job;
pub mod labels;
pub mod optimise;
pub mod study;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use crate::physics::bands::BAND_COUNT;

/// How a panel's x values are drawn.
#[derive(Debug, Clone, Copy, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum XAxis {
    /// One-third-octave wavelength band position (0 = 0.25 m … 19 = 0.00315 m): log
    /// wavelength decreasing to the right; x values are band positions.
    Wavelength,
    /// log10 of frequency in Hz.
    LogFrequency,
    /// log10 of any positive quantity (a log-scaled optimisation variable): x values are
    /// log10 of the quantity, ticks are labelled with the quantity (3 significant digits).
    Log10,
    /// Plain linear axis.
    Linear,
    /// A linear axis of counts (evaluation numbers): ticks at whole numbers only.
    Count,
}

/// One curve.
#[derive(Debug, Clone, Serialize)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) points in the panel's units.
    pub points: Vec<(f64, f64)>,
    /// Colour index into the palette.
    #[serde(skip)]
    pub colour: usize,
}

/// A vertical marker line (e.g. a pinned–pinned wavelength).
#[derive(Debug, Clone, Serialize)]
pub struct Marker {
    /// Position in the panel's x units.
    pub x: f64,
    /// Text drawn beside it.
    pub label: String,
    /// Colour index into the palette.
    #[serde(skip)]
    pub colour: usize,
}

/// A point drawn as a circle over the curves, filled or hollow (e.g. a study value some of
/// whose seeds were extrapolated).
#[derive(Debug, Clone, Serialize)]
pub struct Dot {
    /// Position in the panel's x units.
    pub x: f64,
    /// Position in the panel's y units.
    pub y: f64,
    /// Drawn as a ring rather than a disc.
    pub hollow: bool,
    /// Colour index into the palette.
    #[serde(skip)]
    pub colour: usize,
}

/// What a panel draws over its curves besides the vertical markers (nothing by default).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Overlay {
    /// Marked points (5 px circles).
    pub dots: Vec<Dot>,
    /// Horizontal reference lines at these y values (e.g. the zero of a difference).
    pub y_lines: Vec<f64>,
}

impl Overlay {
    /// Whether it draws nothing.
    pub fn is_empty(&self) -> bool {
        self.dots.is_empty() && self.y_lines.is_empty()
    }
}

/// One panel of a figure.
#[derive(Debug, Clone, Serialize)]
pub struct Panel {
    /// Panel caption, e.g. "(a) soft pads".
    pub caption: String,
    /// X axis kind.
    pub x_axis: XAxis,
    /// X axis description with unit.
    pub x_desc: String,
    /// Y axis description with unit.
    pub y_desc: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Vertical markers.
    pub markers: Vec<Marker>,
    /// Dots and horizontal lines over the curves.
    #[serde(skip_serializing_if = "Overlay::is_empty")]
    pub overlay: Overlay,
    /// Lowest y drawn (values below are clipped), if any.
    #[serde(skip)]
    pub y_floor: Option<f64>,
    /// Corner of the legend.
    #[serde(skip)]
    pub legend: LegendCorner,
}

/// Where a panel's legend is drawn.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum LegendCorner {
    /// Top right (the default).
    #[default]
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom left.
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

/// A figure: a title and panels side by side.
#[derive(Debug, Clone, Serialize)]
pub struct Figure {
    /// File stem, e.g. `fig05_elastomer`.
    pub name: String,
    /// Title drawn on top.
    pub title: String,
    /// Panels, left to right.
    pub panels: Vec<Panel>,
}

/// First colour index of the gradient: `GRADIENT + k` for k in 0..=1000 is position k/1000
/// on a blue → red ramp (see [`gradient`]); smaller indices pick from an 8-colour palette.
pub const GRADIENT: usize = 1_000_000;

/// The colour index of position `t` ∈ [0, 1] on the blue → red ramp (clamped).
pub fn gradient(t: f64) -> usize {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    GRADIENT + (t * 1000.0).round() as usize
}

pub fn colour(index: usize) -> RGBColor {
    if index >= GRADIENT {
        let t = ((index - GRADIENT).min(1000)) as f64 / 1000.0;
        let lerp = |a: f64, b: f64| (a + (b - a) * t).round().clamp(0.0, 255.0) as u8;
        RGBColor(lerp(49.0, 215.0), lerp(130.0, 48.0), lerp(189.0, 39.0))
    } else {
        PALETTE[index % PALETTE.len()]
    }
}

pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

/// Growth rates are drawn in units of 10⁻⁶ per wheel passage.
pub const GROWTH_UNIT: f64 = 1e-6;

/// The factor and unit a metric is drawn in: growth rates in 10⁻⁶ per passage and passages in
/// 10⁶, so that labels carry the digits (value drawn = value × factor).
pub fn display_scale(unit: &str) -> (f64, String) {
    match unit {
        "1/wheel passage" => (1e6, "10⁻⁶ per wheel passage".to_string()),
        "wheel passages" => (1e-6, "10⁶ wheel passages".to_string()),
        other => (1.0, other.to_string()),
    }
}

/// The x-axis title of every wavelength axis.
pub const WAVELENGTH_DESC: &str = "Wavelength (m), one-third-octave bands";

/// The points (band position, value) of per-band values (at most [`BAND_COUNT`], longest
/// wavelength first) on the [`XAxis::Wavelength`] axis.
pub fn band_points(values: &[f64]) -> Vec<(f64, f64)> {
    values
        .iter()
        .take(BAND_COUNT)
        .enumerate()
        .map(|(i, v)| (i as f64, *v))
        .collect()
}

/// Band position of a wavelength `lambda_m` on the [`XAxis::Wavelength`] axis (centre of band n
/// is 10^(−n/10) m; position = n − 6).
pub fn wavelength_position(lambda_m: f64) -> f64 {
    -10.0 * lambda_m.log10() - 6.0
}

fn label_x(axis: XAxis, nominal: &[f64], v: f64) -> String {
    match axis {
        XAxis::Wavelength => {
            let i = v.round();
            if (v - i).abs() < 1e-6
                && i >= 0.0
                && (i as usize) < nominal.len()
                && (i as usize).is_multiple_of(2)
            {
                format!("{}", nominal[i as usize])
            } else {
                String::new()
            }
        }
        XAxis::LogFrequency => {
            let f = 10f64.powf(v);
            let mag = 10f64.powf(f.log10().floor());
            format!("{}", (f / mag).round() * mag)
        }
        XAxis::Log10 => significant_tick(10f64.powf(v)),
        XAxis::Linear => linear_tick(v),
        XAxis::Count => {
            if (v - v.round()).abs() < 1e-9 {
                linear_tick(v.round())
            } else {
                String::new()
            }
        }
    }
}

/// A tick of a log axis, the quantity to 3 significant digits without trailing zeros
/// (`6.31`, `12.6`, `1000`).
pub fn significant_tick(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return String::new();
    }
    let decimals = (2 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A tick of a linear axis: at most three decimals, without trailing zeros (`600`, `0.25`,
/// `12.5`, `-160`), never `-0`, thousands grouped (`4,680`, `140,000`), as the dashboard
/// writes its numbers (never `1.4e5`).
pub fn linear_tick(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        return "0".to_string();
    }
    let (sign, digits) = match s.strip_prefix('-') {
        Some(d) => ("-", d),
        None => ("", s),
    };
    let (int, frac) = match digits.split_once('.') {
        Some((i, f)) => (i, Some(f)),
        None => (digits, None),
    };
    let int = if int.len() > 3 {
        let mut out = String::new();
        for (k, c) in int.chars().enumerate() {
            if k > 0 && (int.len() - k).is_multiple_of(3) {
                out.push(',');
            }
            out.push(c);
        }
        out
    } else {
        int.to_string()
    };
    match frac {
        Some(f) => format!("{sign}{int}.{f}"),
        None => format!("{sign}{int}"),
    }
}

/// The y range drawn for values from `lo` to `hi`: 5 % of the span added each side, and a
/// span of at least 10 % of the largest magnitude, so that values within 1 % of each other
/// (a decay rate from 5.43 to 5.49 dB/m) are drawn nearly level rather than as a steep change.
fn y_range(lo: f64, hi: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (lo, hi);
    let least = 0.1 * lo.abs().max(hi.abs());
    if hi - lo < least {
        let mid = 0.5 * (lo + hi);
        lo = mid - 0.5 * least;
        hi = mid + 0.5 * least;
    }
    if hi - lo < 1e-12 {
        hi = lo + 1.0;
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn finite_range(values: impl Iterator<Item = f64>, floor: Option<f64>) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for v in values.filter(|v| v.is_finite()) {
        let v = floor.map_or(v, |f| v.max(f));
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo <= hi).then_some((lo, hi))
}

/// The x range of `panel`: the 20 bands of a wavelength axis, otherwise its data with room
/// for the end markers of short series and dots.
fn x_range(panel: &Panel) -> (f64, f64) {
    let xs = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .chain(panel.overlay.dots.iter().map(|d| d.x));
    match panel.x_axis {
        XAxis::Wavelength => (-0.5, BAND_COUNT as f64 - 0.5),
        _ => match finite_range(xs, None).unwrap_or((0.0, 1.0)) {
            // One x value (a single point): a unit-wide range around it.
            (lo, hi) if hi - lo < 1e-12 => (lo - 0.5, hi + 0.5),
            // Dots (5 px circles) and the point marks of short series at the ends are drawn
            // whole: 3 % of the range each side.
            (lo, hi)
                if !panel.overlay.dots.is_empty()
                    || panel.series.iter().any(|s| s.points.len() <= 40) =>
            {
                let pad = 0.03 * (hi - lo);
                (lo - pad, hi + pad)
            }
            range => range,
        },
    }
}

fn draw_panel(
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    panel: &Panel,
    nominal: &[f64],
) -> Result<(), String> {
    let e = |e: &dyn std::fmt::Display| e.to_string();
    let (x0, x1) = x_range(panel);
    let ys = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain(panel.overlay.dots.iter().map(|d| d.y))
        .chain(panel.overlay.y_lines.iter().copied());
    let (mut y0, y1) = finite_range(ys, None).unwrap_or((0.0, 1.0));
    if let Some(f) = panel.y_floor {
        y0 = y0.max(f);
    }
    let (y0, y1) = y_range(y0, y1.max(y0));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|x| e(&x))?;
    let axis = panel.x_axis;
    let fmt = move |v: &f64| label_x(axis, nominal, *v);
    let y_fmt = |v: &f64| linear_tick(*v);
    let mut mesh = chart.configure_mesh();
    mesh.x_desc(panel.x_desc.as_str())
        .y_desc(panel.y_desc.as_str())
        .x_label_formatter(&fmt)
        .y_label_formatter(&y_fmt);
    if matches!(axis, XAxis::Wavelength) {
        mesh.x_labels(BAND_COUNT + 1);
    }
    if matches!(axis, XAxis::Count) {
        // No more ticks than whole numbers in the range: plotters then steps by 1 or more.
        let whole = (x1.floor() - x0.ceil()).max(0.0) as usize + 1;
        mesh.x_labels(whole.clamp(2, 10));
    }
    mesh.draw().map_err(|x| e(&x))?;
    for m in &panel.markers {
        let c = colour(m.colour);
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(m.x, y0), (m.x, y1)],
                c.mix(0.6).stroke_width(1),
            )))
            .map_err(|x| e(&x))?;
        // A label right of the middle is written to the left of its line, so that it ends
        // inside the plot rather than running off its right edge.
        let (anchor, gap) = if m.x > 0.5 * (x0 + x1) {
            (HPos::Right, -0.01 * (x1 - x0))
        } else {
            (HPos::Left, 0.01 * (x1 - x0))
        };
        chart
            .draw_series(std::iter::once(Text::new(
                m.label.clone(),
                (m.x + gap, y1 - 0.04 * (y1 - y0)),
                ("sans-serif", 13)
                    .into_font()
                    .color(&c)
                    .pos(Pos::new(anchor, VPos::Top)),
            )))
            .map_err(|x| e(&x))?;
    }
    for y in &panel.overlay.y_lines {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x0, *y), (x1, *y)],
                BLACK.mix(0.5).stroke_width(1),
            )))
            .map_err(|x| e(&x))?;
    }
    for s in &panel.series {
        let c = colour(s.colour);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|p| (p.0, p.1.max(y0)))
            .collect();
        let style = c.stroke_width(2);
        let drawn = chart
            .draw_series(LineSeries::new(pts.clone(), style))
            .map_err(|x| e(&x))?;
        // A series without a label (a spread bar) has no legend entry.
        if !s.label.is_empty() {
            drawn.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
            });
        }
        if pts.len() <= 40 {
            chart
                .draw_series(pts.iter().map(|p| Circle::new(*p, 2, c.filled())))
                .map_err(|x| e(&x))?;
        }
    }
    for d in &panel.overlay.dots {
        if !(d.x.is_finite() && d.y.is_finite()) {
            continue;
        }
        let c = colour(d.colour);
        let style = if d.hollow {
            ShapeStyle {
                color: WHITE.to_rgba(),
                filled: true,
                stroke_width: 0,
            }
        } else {
            c.filled()
        };
        chart
            .draw_series(std::iter::once(Circle::new((d.x, d.y), 5, style)))
            .map_err(|x| e(&x))?;
        chart
            .draw_series(std::iter::once(Circle::new(
                (d.x, d.y),
                5,
                c.stroke_width(2),
            )))
            .map_err(|x| e(&x))?;
    }
    // No labelled series, no legend (not an empty box).
    if panel.series.iter().all(|s| s.label.is_empty()) {
        return Ok(());
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(match panel.legend {
            LegendCorner::UpperRight => SeriesLabelPosition::UpperRight,
            LegendCorner::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendCorner::LowerLeft => SeriesLabelPosition::LowerLeft,
            LegendCorner::LowerRight => SeriesLabelPosition::LowerRight,
        })
        .label_font(("sans-serif", 12))
        .draw()
        .map_err(|x| e(&x))?;
    Ok(())
}

/// Number of curve lines in an SVG drawn by [`render_svg`]: every series is drawn as one 2 px
/// polyline and its legend sample as another (axes, ticks and markers are 1 px), so a figure
/// with n non-empty series has 2n.
pub fn curve_lines(svg: &str) -> usize {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| {
            p.split('>')
                .next()
                .is_some_and(|tag| tag.contains("stroke-width=\"2\""))
        })
        .count()
}

/// Draws `fig` (panels side by side, each `panel_width` × `height` px) as an SVG document.
/// `nominal` holds the band centre wavelengths used as labels of a [`XAxis::Wavelength`] axis.
pub fn render_svg(
    fig: &Figure,
    nominal: &[f64],
    panel_width: u32,
    height: u32,
) -> Result<String, String> {
    let mut out = String::new();
    {
        let width = panel_width * fig.panels.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let root = if fig.title.is_empty() {
            root
        } else {
            root.titled(&fig.title, ("sans-serif", 18))
                .map_err(|e| e.to_string())?
        };
        let areas = root.split_evenly((1, fig.panels.len().max(1)));
        for (a, p) in areas.iter().zip(&fig.panels) {
            draw_panel(a, p, nominal)?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}
