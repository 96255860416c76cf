//! Charts of a study's results ([`super`] figures): one metric against one axis, the
//! mean over the seeds with a bar of ± one standard deviation at every point, one curve per
//! value of a second axis; and for studies of two or more axes a heat map of one metric over
//! two axes ([`heatmap_svg`]). Shared by `railwear study` and the service.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde_json::Value;

use super::{Figure, GRADIENT, LegendCorner, Panel, Series, XAxis, colour};
use crate::engine::study::{Better, StudyResults};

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

/// The factor and unit a metric is drawn in: growth rates in 10⁻⁶ per passage and passages in
/// 10⁶, so that labels carry the digits.
fn display_scale(unit: &str) -> (f64, String) {
    match unit {
        "1/wheel passage" => (1e6, "10⁻⁶ per wheel passage".to_string()),
        "wheel passages" => (1e-6, "10⁶ wheel passages".to_string()),
        other => (1.0, other.to_string()),
    }
}

/// The distinct values of axis `a` over `rows`, in order of appearance.
fn distinct(rows: &[&crate::engine::study::ResultRow], a: usize) -> Vec<Value> {
    let mut out: Vec<Value> = Vec::new();
    for r in rows {
        if !out.contains(&r.values[a]) {
            out.push(r.values[a].clone());
        }
    }
    out
}

/// A heat map of `metric` over axes `x` (columns) and `y` (rows): one cell per point with
/// the mean over the seeds and its standard deviation written in it, coloured from blue (the
/// best mean, by the metric's own "better" direction) to red (the worst); a cell without a
/// value is grey. Baseline points are not drawn. With more than two axes, points that share
/// (x, y) but differ in a third axis are averaged as the mean of their means (the caption
/// says so).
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
    for a in [x, y] {
        if a >= axes {
            return Err(StudyChartError::UnknownAxis(a, axes));
        }
    }
    let rows: Vec<_> = results
        .rows
        .iter()
        .filter(|r| r.values.len() == axes)
        .collect();
    let (xs, ys) = (distinct(&rows, x), distinct(&rows, y));
    let c = &results.columns[column];
    let (name, better) = (&c.name, &c.better);
    let (scale, unit) = display_scale(c.unit);
    // (mean, sd) per cell: the mean of the means of the points in it (one point with two axes).
    let mut cells: Vec<Vec<Option<(f64, f64)>>> = vec![vec![None; xs.len()]; ys.len()];
    for (j, yv) in ys.iter().enumerate() {
        for (i, xv) in xs.iter().enumerate() {
            let stats: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.values[x] == *xv && r.values[y] == *yv)
                .filter_map(|r| r.metrics[column].stat)
                .map(|s| (s.mean * scale, s.sd * scale))
                .filter(|(m, _)| m.is_finite())
                .collect();
            if !stats.is_empty() {
                let n = stats.len() as f64;
                let mean = stats.iter().map(|s| s.0).sum::<f64>() / n;
                let sd = stats.iter().map(|s| s.1).sum::<f64>() / n;
                cells[j][i] = Some((mean, sd));
            }
        }
    }
    let means = cells.iter().flatten().flatten().map(|c| c.0);
    let (lo, hi) = means.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), m| {
        (lo.min(m), hi.max(m))
    });
    let badness = |m: f64| -> f64 {
        let t = if hi > lo { (m - lo) / (hi - lo) } else { 0.5 };
        match better {
            Better::Lower => t,
            Better::Higher => 1.0 - t,
        }
    };
    let caption = format!(
        "{name} ({unit}): mean ± sd over {} seeds{}; blue = better",
        results.seeds.len(),
        if axes > 2 {
            ", other axes averaged"
        } else {
            ""
        }
    );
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
            .x_desc(results.axes[x].as_str())
            .y_desc(results.axes[y].as_str())
            .draw()
            .map_err(|x| e(&x))?;
        for (j, row) in cells.iter().enumerate() {
            for (i, cell) in row.iter().enumerate() {
                let fill = match cell {
                    Some((m, _)) => colour(GRADIENT + (badness(*m) * 1000.0).round() as usize),
                    None => RGBColor(220, 220, 220),
                };
                let corner = |i, j| (SegmentValue::Exact(i), SegmentValue::Exact(j));
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [corner(i, j), corner(i + 1, j + 1)],
                        fill.filled(),
                    )))
                    .map_err(|x| e(&x))?;
                let text = match cell {
                    Some((m, sd)) => format!("{m:.3} ± {sd:.3}"),
                    None => "–".to_string(),
                };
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

fn label(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// `metric` (a column name) against axis `x` (index), one curve per value of axis `group`
/// (if given). Numeric axis values are drawn at their value, others at their position.
/// Baseline points are not drawn (they have no axis values).
pub fn metric_figure(
    results: &StudyResults,
    metric: &str,
    x: usize,
    group: Option<usize>,
) -> Result<Figure, StudyChartError> {
    let column = column_of(results, metric)?;
    let axes = results.axes.len();
    for a in std::iter::once(x).chain(group) {
        if a >= axes {
            return Err(StudyChartError::UnknownAxis(a, axes));
        }
    }
    let rows: Vec<_> = results
        .rows
        .iter()
        .filter(|r| r.values.len() == axes)
        .collect();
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
    let position = |v: &Value| -> f64 {
        if numeric {
            v.as_f64().unwrap_or(f64::NAN)
        } else {
            x_values.iter().position(|o| o == v).unwrap_or(0) as f64
        }
    };
    let name = &results.columns[column].name;
    let (scale, unit) = display_scale(results.columns[column].unit);
    let mut series = Vec::new();
    for (k, g) in groups.iter().enumerate() {
        let mut pts = Vec::new();
        let mut bars = Vec::new();
        for r in rows
            .iter()
            .filter(|r| group.is_none_or(|gi| r.values[gi] == *g))
        {
            if let Some(s) = r.metrics[column].stat {
                let px = position(&r.values[x]);
                pts.push((px, s.mean * scale));
                bars.push(vec![
                    (px, (s.mean - s.sd) * scale),
                    (px, (s.mean + s.sd) * scale),
                ]);
            }
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let colour = k + 1;
        series.push(Series {
            label: match group {
                Some(gi) => format!("{} = {}", results.axes[gi], label(g)),
                None => "mean over seeds".to_string(),
            },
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
    let x_desc = if numeric {
        results.axes[x].clone()
    } else {
        let names: Vec<String> = x_values
            .iter()
            .enumerate()
            .map(|(i, v)| format!("{i} = {}", label(v)))
            .collect();
        format!("{} ({})", results.axes[x], names.join(", "))
    };
    Ok(Figure {
        name: format!("{name}_vs_{}", results.axes[x]),
        title: String::new(),
        panels: vec![Panel {
            caption: format!(
                "{name}: mean over {} seeds, bars ± 1 standard deviation",
                results.seeds.len()
            ),
            x_axis: XAxis::Linear,
            x_desc,
            y_desc: format!("{name} ({unit})"),
            series,
            markers: vec![],
            y_floor: None,
            legend: LegendCorner::UpperRight,
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::study::{Stat, TrackFacts, aggregate, parse_study};

    /// The results of a real 2 × 3 study expansion (pads × damper; no runs), with the first
    /// metric's mean set by hand: point p (in grid order) has mean p × 1e-6 per passage.
    fn two_axis_results() -> StudyResults {
        let spec = r#"{"name":"h","base":{"traffic":[{"train":"regional","share":1.0}],
            "iterations":1,"passes_per_iteration":1e4},
            "axes":[{"path":"track.pads","values":["soft","stiff"]},
                    {"path":"track.damper","values":["none","lumped_mass","discrete_beam"]}],
            "seeds":1}"#;
        let study = parse_study(spec)
            .and_then(|s| s.expand(100))
            .expect("expands");
        let facts = TrackFacts {
            pinned_pinned_hz: None,
            pinned_pinned_level_db: None,
            pinned_pinned_depth_db: None,
            undamped_pinned_pinned_hz: None,
            trains: vec![("regional".to_string(), 37.78)],
            absorber_natural_frequency_hz: None,
            decay_rate_500_2000_db_per_m: None,
            decay_rate_db_per_m: vec![],
            wheel_passages_per_day: None,
        };
        let mut r = aggregate(&study, &vec![facts; study.points.len()], &[]);
        for row in &mut r.rows {
            let mean = row.point as f64 * 1e-6;
            row.metrics[0].stat = Some(Stat {
                n: 1,
                mean,
                sd: 0.0,
                min: mean,
                max: mean,
            });
        }
        r
    }

    #[test]
    fn a_heat_map_colours_each_point_from_best_to_worst_and_names_its_axes() {
        let r = two_axis_results();
        assert_eq!(r.columns[0].better, Better::Lower);
        let metric = r.columns[0].name.clone();
        let svg = heatmap_svg(&r, &metric, 1, 0, 720, 400).expect("draws");
        // Six cells: the lowest mean (best) blue, the highest red, none empty.
        assert_eq!(svg.matches("fill=\"#3182BD\"").count(), 1, "one best cell");
        assert_eq!(svg.matches("fill=\"#D73027\"").count(), 1, "one worst cell");
        assert_eq!(svg.matches("fill=\"#DCDCDC\"").count(), 0, "no empty cell");
        assert!(svg.contains("0.000 ± 0.000") && svg.contains("5.000 ± 0.000"));
        for name in [
            "soft",
            "stiff",
            "none",
            "lumped_mass",
            "discrete_beam",
            "track.pads",
        ] {
            assert!(svg.contains(name), "{name} in the heat map");
        }
    }

    #[test]
    fn a_heat_map_refuses_one_axis_the_same_axis_twice_and_unknown_metrics() {
        let r = two_axis_results();
        let metric = r.columns[0].name.clone();
        assert!(matches!(
            heatmap_svg(&r, &metric, 0, 0, 400, 300),
            Err(StudyChartError::NeedsTwoAxes(2))
        ));
        assert!(matches!(
            heatmap_svg(&r, &metric, 0, 5, 400, 300),
            Err(StudyChartError::UnknownAxis(5, 2))
        ));
        assert!(matches!(
            heatmap_svg(&r, "nope", 0, 1, 400, 300),
            Err(StudyChartError::UnknownMetric(..))
        ));
    }
}
