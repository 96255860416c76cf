//! Charts of a study's results ([`super`] figures): one metric against one axis, the
//! mean over the seeds with a bar of ± one standard deviation at every point, one curve per
//! value of a second axis ([`metric_figure`]; hollow where some seeds are extrapolated); the
//! paired difference from the baseline with its 95 % interval ([`difference_figure`]; filled
//! where the difference is called); and for studies of two or more axes a heat map of one
//! metric over two axes ([`heatmap_svg`]). Shared by `railwear study` and the service.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde_json::Value;

use super::labels::{field, field_desc, metric as metric_label, metric_desc};
use super::{
    Dot, Figure, GRADIENT, LegendCorner, Overlay, Panel, Series, XAxis, colour, display_scale,
};
use crate::engine::stat::Stat;
use crate::engine::study::{Better, Kind, MetricCell, Mode, ResultRow, StudyResults};

/// Why a chart cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StudyChartError {
    /// The metric is not a column of the results.
    #[error("metric {0:?} is not a column of this study (columns: {1})")]
    UnknownMetric(String, String),
    /// The axis index is out of range.
    #[error("axis {0} does not exist (the study has {1} axes)")]
    UnknownAxis(usize, usize),
    /// A heat map needs two different axes.
    #[error("a heat map needs two different axes (the study has {0})")]
    NeedsTwoAxes(usize),
    /// The metric has no paired difference (it does not vary with the seed, or is a band).
    #[error("metric {0:?} has no paired difference: it is {1}")]
    NotPaired(String, &'static str),
    /// Drawing failed.
    #[error("drawing: {0}")]
    Render(String),
}

/// The index of column `metric`.
fn column_of(results: &StudyResults, metric: &str) -> Result<usize, StudyChartError> {
    results
        .columns
        .iter()
        .position(|c| c.name == metric)
        .ok_or_else(|| {
            let names: Vec<&str> = results.columns.iter().map(|c| c.name.as_str()).collect();
            StudyChartError::UnknownMetric(metric.to_string(), names.join(", "))
        })
}

/// The distinct values of axis `a` over `rows`, in order of appearance.
fn distinct(rows: &[&ResultRow], a: usize) -> Vec<Value> {
    let mut out: Vec<Value> = Vec::new();
    for r in rows {
        if !out.contains(&r.values[a]) {
            out.push(r.values[a].clone());
        }
    }
    out
}

/// What a heat-map cell shows: the value its colour is taken from and its text.
struct HeatCell {
    value: f64,
    text: String,
}

/// The heat-map cell of the points `cell` (one per point in it) of column `column`, values
/// multiplied by `scale`: a band metric shows its mode with the seeds that peak there, a
/// deterministic one its value, a seeded one its mean ± sd with `*` where the paired
/// difference from the baseline is called and `†` where some seeds are extrapolated (marks
/// only when the cell holds one point; several show the mean ± sd of their means).
fn heat_cell(cell: &[&MetricCell], kind: Kind, scale: f64) -> Option<HeatCell> {
    if kind == Kind::Band {
        let modes: Vec<Mode> = cell.iter().filter_map(|m| m.mode).collect();
        return match modes.as_slice() {
            [m] => Some(HeatCell {
                value: m.value * scale,
                text: format!("{:.3} ({}/{})", m.value * scale, m.seeds, m.of),
            }),
            _ => {
                let values: Vec<f64> = modes.iter().map(|m| m.value).collect();
                Mode::of(&values).map(|m| HeatCell {
                    value: m.value * scale,
                    text: format!("{:.3}", m.value * scale),
                })
            }
        };
    }
    let stats: Vec<Stat> = cell
        .iter()
        .filter_map(|m| m.stat)
        .filter(|s| s.mean.is_finite())
        .collect();
    // One point: its mean ± sd over the seeds; several: the mean and sd of their means
    // (engine::stat, the one home of the statistics), not an average of spreads.
    let (mean, sd) = match stats.as_slice() {
        [] => return None,
        [one] => (one.mean * scale, one.sd * scale),
        many => {
            let means: Vec<f64> = many.iter().map(|s| s.mean * scale).collect();
            let of_means = Stat::of_any(&means);
            (of_means.mean, of_means.sd)
        }
    };
    let mut text = match kind {
        Kind::Deterministic => format!("{mean:.3}"),
        _ => format!("{mean:.3} ± {sd:.3}"),
    };
    if let [one] = cell {
        if one.paired.is_some_and(|p| p.called) {
            text.push_str(" *");
        }
        if one.extrapolated.is_some_and(|k| k > 0) {
            text.push_str(" †");
        }
    }
    Some(HeatCell { value: mean, text })
}

/// The rows of `results` that are points of the grid (all axis values set; baselines of a
/// `set` have none), after checking that every axis of `used` exists.
fn points_on(
    results: &StudyResults,
    used: impl IntoIterator<Item = usize>,
) -> Result<Vec<&ResultRow>, StudyChartError> {
    let axes = results.axes.len();
    if let Some(a) = used.into_iter().find(|a| *a >= axes) {
        return Err(StudyChartError::UnknownAxis(a, axes));
    }
    Ok(results
        .rows
        .iter()
        .filter(|r| r.values.len() == axes)
        .collect())
}

/// A heat map of `metric` over axes `x` (columns) and `y` (rows): one cell per point with
/// the mean over the seeds and its standard deviation written in it — `*` where the paired
/// difference from the baseline is called, `†` where some seeds' values are extrapolated —
/// coloured from blue (the best mean, by the metric's own "better" direction) to red (the
/// worst); a cell without a value is grey. A band metric shows the band most seeds peak in
/// with their count, coloured by wavelength (not a ranking). Baseline points are not drawn.
/// With more than two axes, points that share (x, y) but differ in a third axis are averaged
/// as the mean of their means, without marks (the caption says so).
pub fn heatmap_svg(
    results: &StudyResults,
    metric: &str,
    x: usize,
    y: usize,
    width: u32,
    height: u32,
) -> Result<String, StudyChartError> {
    let column = column_of(results, metric)?;
    let axes = results.axes.len();
    if axes < 2 || x == y {
        return Err(StudyChartError::NeedsTwoAxes(axes));
    }
    let rows = points_on(results, [x, y])?;
    let (xs, ys) = (distinct(&rows, x), distinct(&rows, y));
    let c = &results.columns[column];
    let (name, better, kind) = (&c.name, &c.better, c.kind());
    let (scale, unit) = display_scale(c.unit);
    let shown = metric_label(name);
    let mut cells: Vec<Vec<Option<HeatCell>>> = (0..ys.len())
        .map(|_| (0..xs.len()).map(|_| None).collect())
        .collect();
    for (j, yv) in ys.iter().enumerate() {
        for (i, xv) in xs.iter().enumerate() {
            let here: Vec<&MetricCell> = rows
                .iter()
                .filter(|r| r.values[x] == *xv && r.values[y] == *yv)
                .filter_map(|r| r.metrics.get(column))
                .collect();
            cells[j][i] = heat_cell(&here, kind, scale);
        }
    }
    let values = cells.iter().flatten().flatten().map(|c| c.value);
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), m| {
        (lo.min(m), hi.max(m))
    });
    let badness = |m: f64| -> f64 {
        let t = if hi > lo { (m - lo) / (hi - lo) } else { 0.5 };
        match (kind, better) {
            (Kind::Band, _) | (_, Better::Lower) => t,
            (_, Better::Higher) => 1.0 - t,
        }
    };
    let others = if axes > 2 {
        ", other axes averaged"
    } else {
        ""
    };
    let seeds = seeds_text(results.seeds.len());
    let caption = match kind {
        Kind::Band => format!(
            "{shown} ({unit}): the band most seeds peak in ({seeds}){others}; blue = shorter"
        ),
        Kind::Deterministic => {
            format!("{shown} ({unit}): the same for every seed{others}; blue = better")
        }
        Kind::Seeded => format!(
            "{shown} ({unit}): mean ± sd over {seeds}{others}; * Δ baseline called{}; blue = better",
            if c.extrapolates() {
                ", † extrapolated"
            } else {
                ""
            }
        ),
    };
    let e = |e: &dyn std::fmt::Display| StudyChartError::Render(e.to_string());
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let (nx, ny) = (xs.len().max(1), ys.len().max(1));
        let mut chart = ChartBuilder::on(&root)
            .caption(&caption, ("sans-serif", 15))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(90)
            // An integer range is inclusive when segmented: 0..n−1 is n segments.
            .build_cartesian_2d((0..nx - 1).into_segmented(), (0..ny - 1).into_segmented())
            .map_err(|x| e(&x))?;
        // Each axis value is written at the centre of its column or row.
        let name_of = |values: &[Value], v: &SegmentValue<usize>| match v {
            SegmentValue::CenterOf(i) => values.get(*i).map(label).unwrap_or_default(),
            _ => String::new(),
        };
        let xl = |v: &SegmentValue<usize>| name_of(&xs, v);
        let yl = |v: &SegmentValue<usize>| name_of(&ys, v);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(nx)
            .y_labels(ny)
            .x_label_formatter(&xl)
            .y_label_formatter(&yl)
            .x_desc(field_desc(&results.axes[x]))
            .y_desc(field_desc(&results.axes[y]))
            .draw()
            .map_err(|x| e(&x))?;
        for (j, row) in cells.iter().enumerate() {
            for (i, cell) in row.iter().enumerate() {
                let fill = match cell {
                    Some(c) => colour(GRADIENT + (badness(c.value) * 1000.0).round() as usize),
                    None => RGBColor(220, 220, 220),
                };
                let corner = |i, j| (SegmentValue::Exact(i), SegmentValue::Exact(j));
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [corner(i, j), corner(i + 1, j + 1)],
                        fill.filled(),
                    )))
                    .map_err(|x| e(&x))?;
                let text = cell.as_ref().map_or("–".to_string(), |c| c.text.clone());
                let centred = ("sans-serif", 13)
                    .into_font()
                    .color(&WHITE)
                    .pos(Pos::new(HPos::Center, VPos::Center));
                chart
                    .draw_series(std::iter::once(Text::new(
                        text,
                        (SegmentValue::CenterOf(i), SegmentValue::CenterOf(j)),
                        centred,
                    )))
                    .map_err(|x| e(&x))?;
            }
        }
        root.present().map_err(|x| e(&x))?;
    }
    Ok(out)
}

/// "1 seed", "3 seeds".
fn seeds_text(n: usize) -> String {
    if n == 1 {
        "1 seed".to_string()
    } else {
        format!("{n} seeds")
    }
}

/// An axis value as a reader reads it: a name with spaces (`lumped mass`), a number as
/// written, null as "default".
fn label(v: &Value) -> String {
    match v {
        Value::String(s) => s.replace('_', " "),
        Value::Null => "default".to_string(),
        other => other.to_string(),
    }
}

/// The x positions and curves of a study chart: the non-baseline rows (those with every axis
/// value), drawn against axis `x`, one curve per value of axis `group`.
struct Layout<'a> {
    rows: Vec<&'a ResultRow>,
    numeric: bool,
    x_values: Vec<Value>,
    groups: Vec<Value>,
    x: usize,
    group: Option<usize>,
}

impl<'a> Layout<'a> {
    fn new(
        results: &'a StudyResults,
        x: usize,
        group: Option<usize>,
    ) -> Result<Self, StudyChartError> {
        let rows = points_on(results, std::iter::once(x).chain(group))?;
        let numeric = rows.iter().all(|r| r.values[x].is_number());
        let mut x_values: Vec<Value> = Vec::new();
        let mut groups: Vec<Value> = Vec::new();
        for r in &rows {
            if !x_values.contains(&r.values[x]) {
                x_values.push(r.values[x].clone());
            }
            let g = group.map_or(Value::Null, |g| r.values[g].clone());
            if !groups.contains(&g) {
                groups.push(g);
            }
        }
        Ok(Self {
            rows,
            numeric,
            x_values,
            groups,
            x,
            group,
        })
    }

    /// Numeric axis values at their value, others at their position.
    fn position(&self, v: &Value) -> f64 {
        if self.numeric {
            v.as_f64().unwrap_or(f64::NAN)
        } else {
            self.x_values.iter().position(|o| o == v).unwrap_or(0) as f64
        }
    }

    /// The rows of group `g`.
    fn rows_of(&self, g: &Value) -> impl Iterator<Item = &&'a ResultRow> {
        self.rows
            .iter()
            .filter(move |r| self.group.is_none_or(|gi| r.values[gi] == *g))
    }

    fn label(&self, results: &StudyResults, g: &Value, single: &str) -> String {
        match self.group {
            Some(gi) => format!("{} = {}", results.axes[gi], label(g)),
            None => single.to_string(),
        }
    }

    /// A numeric axis at its values; another at the positions of its values (whole
    /// numbers: ticks only there).
    fn x_axis(&self) -> XAxis {
        if self.numeric {
            XAxis::Linear
        } else {
            XAxis::Count
        }
    }

    fn x_desc(&self, results: &StudyResults) -> String {
        if self.numeric {
            field_desc(&results.axes[self.x])
        } else {
            let names: Vec<String> = self
                .x_values
                .iter()
                .enumerate()
                .map(|(i, v)| format!("{i} = {}", label(v)))
                .collect();
            format!("{} ({})", field(&results.axes[self.x]).0, names.join(", "))
        }
    }
}

/// `metric` (a column name) against axis `x` (index), one curve per value of axis `group`
/// (if given): the mean over the seeds with a bar of ± one standard deviation, hollow where
/// some of the point's seeds are extrapolated; a deterministic metric without bars; a band
/// metric as the band most seeds peak in (no bars, never a mean). Numeric axis values are
/// drawn at their value, others at their position. Baseline points are not drawn (they have
/// no axis values).
pub fn metric_figure(
    results: &StudyResults,
    metric: &str,
    x: usize,
    group: Option<usize>,
) -> Result<Figure, StudyChartError> {
    let column = column_of(results, metric)?;
    let layout = Layout::new(results, x, group)?;
    let c = &results.columns[column];
    let (name, kind) = (&c.name, c.kind());
    let (scale, _) = display_scale(c.unit);
    let mut series = Vec::new();
    let mut dots = Vec::new();
    for (k, g) in layout.groups.iter().enumerate() {
        let colour = k + 1;
        let mut pts = Vec::new();
        let mut bars = Vec::new();
        for r in layout.rows_of(g) {
            let cell = &r.metrics[column];
            let px = layout.position(&r.values[x]);
            let centre = match kind {
                Kind::Band => cell.mode.map(|m| m.value),
                Kind::Seeded | Kind::Deterministic => cell.stat.map(|s| s.mean),
            };
            let Some(centre) = centre else { continue };
            pts.push((px, centre * scale));
            if let (Kind::Seeded, Some(s)) = (kind, cell.stat) {
                bars.push(vec![
                    (px, (s.mean - s.sd) * scale),
                    (px, (s.mean + s.sd) * scale),
                ]);
            }
            if cell.extrapolated.is_some_and(|n| n > 0) {
                dots.push(Dot {
                    x: px,
                    y: centre * scale,
                    hollow: true,
                    colour,
                });
            }
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let single = match kind {
            Kind::Band => "band most seeds peak in",
            Kind::Deterministic => "value (the same for every seed)",
            Kind::Seeded => "mean over seeds",
        };
        series.push(Series {
            label: layout.label(results, g, single),
            points: pts,
            colour,
        });
        for b in bars {
            series.push(Series {
                label: String::new(),
                points: b,
                colour,
            });
        }
    }
    // The page's caption names the metric; the chart's says how it is drawn, short enough
    // for its width.
    let seeds = seeds_text(results.seeds.len());
    let mut caption = match kind {
        Kind::Band => format!("the band most seeds peak in, ties the longest ({seeds})"),
        Kind::Deterministic => "the same for every seed (no spread)".to_string(),
        Kind::Seeded => format!("mean over {seeds}, bars ± 1 standard deviation"),
    };
    if !dots.is_empty() {
        caption.push_str("; hollow: some seeds extrapolated");
    }
    Ok(Figure {
        name: format!("{name}_vs_{}", results.axes[x]),
        title: String::new(),
        panels: vec![Panel {
            caption,
            x_axis: layout.x_axis(),
            x_desc: layout.x_desc(results),
            y_desc: metric_desc(name, c.unit),
            series,
            markers: vec![],
            y_floor: None,
            legend: LegendCorner::UpperRight,
            overlay: Overlay {
                dots,
                y_lines: vec![],
            },
        }],
    })
}

/// The paired difference of `metric` from each point's baseline against axis `x`, one curve
/// per value of axis `group` (if given): the mean of the per-seed differences with a bar of
/// its 95 % interval (Student t), a filled dot where the difference is called (the interval
/// excludes zero), and the zero line; a curve some of whose points have extrapolated seeds
/// says so in the legend. Points without a paired comparison (the baselines, no
/// common seed) are not drawn; a point with one pair has no bar. Refused for a
/// deterministic or band metric ([`StudyChartError::NotPaired`]).
pub fn difference_figure(
    results: &StudyResults,
    metric: &str,
    x: usize,
    group: Option<usize>,
) -> Result<Figure, StudyChartError> {
    let column = column_of(results, metric)?;
    let c = &results.columns[column];
    match c.kind() {
        Kind::Seeded => {}
        Kind::Deterministic => {
            return Err(StudyChartError::NotPaired(
                metric.to_string(),
                "the same for every seed",
            ));
        }
        Kind::Band => {
            return Err(StudyChartError::NotPaired(
                metric.to_string(),
                "a band, not a quantity",
            ));
        }
    }
    let layout = Layout::new(results, x, group)?;
    let name = &c.name;
    let (scale, _) = display_scale(c.unit);
    let mut series = Vec::new();
    let mut dots = Vec::new();
    for (k, g) in layout.groups.iter().enumerate() {
        let colour = k + 1;
        let mut pts = Vec::new();
        let mut bars = Vec::new();
        for r in layout.rows_of(g) {
            let Some(p) = r.metrics[column].paired else {
                continue;
            };
            let px = layout.position(&r.values[x]);
            pts.push((px, p.mean * scale));
            if let Some([lo, hi]) = p.interval {
                bars.push(vec![(px, lo * scale), (px, hi * scale)]);
            }
            if p.called {
                dots.push(Dot {
                    x: px,
                    y: p.mean * scale,
                    hollow: false,
                    colour,
                });
            }
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        // The markers of this chart say the call; extrapolation is said in the legend.
        let extrapolated = layout
            .rows_of(g)
            .any(|r| r.metrics[column].extrapolated.is_some_and(|n| n > 0));
        let mut label = layout.label(results, g, "paired difference");
        if extrapolated {
            label.push_str(" (some seeds extrapolated)");
        }
        series.push(Series {
            label,
            points: pts,
            colour,
        });
        for b in bars {
            series.push(Series {
                label: String::new(),
                points: b,
                colour,
            });
        }
    }
    Ok(Figure {
        name: format!("{name}.difference_vs_{}", results.axes[x]),
        title: String::new(),
        panels: vec![Panel {
            caption: format!(
                "paired over {}: bars 95 % interval, filled = called",
                seeds_text(results.seeds.len())
            ),
            x_axis: layout.x_axis(),
            x_desc: layout.x_desc(results),
            y_desc: format!("Δ {}", metric_desc(name, c.unit)),
            series,
            markers: vec![],
            y_floor: None,
            legend: LegendCorner::UpperRight,
            overlay: Overlay {
                dots,
                y_lines: vec![0.0],
            },
        }],
    })
}
