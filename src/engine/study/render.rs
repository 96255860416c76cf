//! The results of a study as CSV and as a Markdown table (the JSON is their serde form).

use serde_json::Value;

use super::aggregate::StudyResults;
use crate::physics::bands::CORRUGATION_RANGE_M;

impl StudyResults {
    /// The table as CSV: one line per point; for each metric its mean, sd, min, max,
    /// difference from the baseline and whether that exceeds the seed spread.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("point,baseline,baseline_point");
        for a in &self.axes {
            out.push(',');
            out.push_str(a);
        }
        out.push_str(",succeeded,runs,pinned_pinned_hz,pinned_pinned_depth_db");
        for c in &self.columns {
            let name = &c.name;
            for s in ["mean", "sd", "min", "max", "difference", "beyond_spread"] {
                out.push_str(&format!(",{name}.{s}"));
            }
        }
        out.push('\n');
        let num = |v: Option<f64>| v.map(|x| format!("{x:e}")).unwrap_or_default();
        for r in &self.rows {
            out.push_str(&format!(
                "{},{},{}",
                r.point,
                r.baseline,
                r.baseline_point.map(|b| b.to_string()).unwrap_or_default()
            ));
            for i in 0..self.axes.len() {
                let v = r.values.get(i).map(csv_value).unwrap_or_default();
                out.push(',');
                out.push_str(&v);
            }
            out.push_str(&format!(
                ",{},{},{},{}",
                r.succeeded,
                r.runs,
                num(r.track.pinned_pinned_hz),
                num(r.track.pinned_pinned_depth_db)
            ));
            for m in &r.metrics {
                let s = m.stat;
                out.push_str(&format!(
                    ",{},{},{},{},{},{}",
                    num(s.map(|s| s.mean)),
                    num(s.map(|s| s.sd)),
                    num(s.map(|s| s.min)),
                    num(s.map(|s| s.max)),
                    num(m.difference),
                    m.beyond_spread.map(|b| b.to_string()).unwrap_or_default()
                ));
            }
            out.push('\n');
        }
        out
    }

    /// A Markdown table of the key metrics (mean ± standard deviation over the seeds; `*`
    /// marks a difference from the baseline larger than the seed spread).
    pub fn to_markdown(&self) -> String {
        let (long, short) = CORRUGATION_RANGE_M;
        let corrugation_heading = format!("peak {long}–{short} m (10⁻⁶/passage)");
        let col = |name: &str| self.columns.iter().position(|c| c.name == name);
        let picks: Vec<(&str, Option<usize>, f64)> = vec![
            (
                "peak growth (10⁻⁶/passage)",
                col("peak_growth_per_pass"),
                1e6,
            ),
            (
                &corrugation_heading,
                col("peak_corrugation_growth_per_pass"),
                1e6,
            ),
            ("ISO 3095 exceedance (dB)", col("final_exceedance_db"), 1.0),
            ("passages to limit (10⁶)", col("passes_to_limit"), 1e-6),
            ("days to limit", col("days_to_limit"), 1.0),
            (
                "decay 500–2000 Hz (dB/m)",
                col("decay_rate_500_2000_db_per_m"),
                1.0,
            ),
        ];
        let picks: Vec<_> = picks
            .into_iter()
            .filter(|(h, c, _)| c.is_some() || *h != "days to limit")
            .collect();
        let mut out = String::from("| point |");
        for a in &self.axes {
            out.push_str(&format!(" {a} |"));
        }
        out.push_str(" baseline | actual tuning (Hz) | pinned–pinned (Hz) |");
        for (h, _, _) in &picks {
            out.push_str(&format!(" {h} |"));
        }
        out.push('\n');
        out.push_str(&"|---".repeat(self.axes.len() + 4 + picks.len()));
        out.push_str("|\n");
        let f1 = |v: Option<f64>| v.map_or("–".to_string(), |x| format!("{x:.0}"));
        for r in &self.rows {
            out.push_str(&format!("| {} |", r.point));
            for i in 0..self.axes.len() {
                out.push_str(&format!(
                    " {} |",
                    r.values
                        .get(i)
                        .map(csv_value)
                        .unwrap_or_else(|| "(baseline)".into())
                ));
            }
            out.push_str(&format!(
                " {} | {} | {} |",
                r.baseline_point.map_or("–".to_string(), |b| b.to_string()),
                f1(r.track.absorber_natural_frequency_hz),
                f1(r.track.pinned_pinned_hz)
            ));
            for (_, c, scale) in &picks {
                let cell = c.and_then(|c| r.metrics.get(c));
                let text = match cell.and_then(|m| m.stat) {
                    Some(s) => {
                        let star = if cell.and_then(|m| m.beyond_spread) == Some(true) {
                            " *"
                        } else {
                            ""
                        };
                        format!("{:.3} ± {:.3}{star}", s.mean * scale, s.sd * scale)
                    }
                    None => "–".into(),
                };
                out.push_str(&format!(" {text} |"));
            }
            out.push('\n');
        }
        out
    }
}

fn csv_value(v: &Value) -> String {
    let s = match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}
