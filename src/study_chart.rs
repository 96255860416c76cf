//! Charts of a study's results ([`crate::chart`] figures): one metric against one axis, the
//! mean over the seeds with a bar of ± one standard deviation at every point, one curve per
//! value of a second axis. Shared by `railwear study` and the service.

use serde_json::Value;

use crate::chart::{Figure, LegendCorner, Panel, Series, XAxis};
use crate::engine::study::StudyResults;

/// Why a chart cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StudyChartError {
    /// The metric is not a column of the results.
    #[error("metric {0:?} is not a column of this study (columns: {1})")]
    UnknownMetric(String, String),
    /// The axis index is out of range.
    #[error("axis {0} does not exist (the study has {1} axes)")]
    UnknownAxis(usize, usize),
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
    let column = results
        .columns
        .iter()
        .position(|(name, _, _)| name == metric)
        .ok_or_else(|| {
            let names: Vec<&str> = results.columns.iter().map(|c| c.0.as_str()).collect();
            StudyChartError::UnknownMetric(metric.to_string(), names.join(", "))
        })?;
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
    let (name, unit, _) = &results.columns[column];
    // Growth rates are drawn in 10⁻⁶ per passage and passages in 10⁶, so the axis labels
    // carry the digits.
    let (scale, unit) = match unit.as_str() {
        "1/wheel passage" => (1e6, "10⁻⁶ per wheel passage".to_string()),
        "wheel passages" => (1e-6, "10⁶ wheel passages".to_string()),
        other => (1.0, other.to_string()),
    };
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
