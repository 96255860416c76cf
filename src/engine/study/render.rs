//! The results of a study as CSV and as a Markdown table (the JSON is their serde form), with
//! the paired comparisons, the best points and the extrapolated values marked
//! (docs/studies.md).

use crate::engine::stat::GROWTH_DISPLAY_SCALE;
use serde_json::Value;

use super::aggregate::{MetricCell, ResultRow, StudyResults};
use super::metrics::{Column, Kind};
use super::robust::Statistic;
use crate::physics::bands::CORRUGATION_RANGE_M;

/// The CSV fields of each non-band column of a robust study, after every nominal field: the
/// robust value's mean and sd over the seeds, its difference from the baseline's and the
/// paired comparison, the spread of the conditions' means, and the standing by the robust
/// mean.
pub const ROBUST_CSV_FIELDS: [&str; 12] = [
    "robust_mean",
    "robust_sd",
    "robust_difference",
    "robust_paired_mean",
    "robust_paired_low",
    "robust_paired_high",
    "robust_called",
    "robust_spread_min",
    "robust_spread_max",
    "robust_spread_low",
    "robust_spread_high",
    "robust_best",
];

/// Where a point stands in a ranked column.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standing {
    /// The best point of the column.
    Best,
    /// Cannot be told apart from the best ([`Best::tied`](super::aggregate::Best::tied)).
    Tied,
    /// Neither (or the column is not ranked).
    Other,
}

impl Standing {
    /// The CSV word: `best`, `tied` or empty.
    pub fn word(self) -> &'static str {
        match self {
            Standing::Best => "best",
            Standing::Tied => "tied",
            Standing::Other => "",
        }
    }
}

impl StudyResults {
    /// Where `point` stands in column `name`.
    pub fn standing(&self, name: &str, point: usize) -> Standing {
        match self.best_of(name) {
            Some(b) if b.point == Some(point) => Standing::Best,
            Some(b) if b.tied.contains(&point) => Standing::Tied,
            _ => Standing::Other,
        }
    }

    /// The table as CSV: one line per point; per metric, by its kind:
    /// - seeded: `n`, `mean`, `sd`, `min`, `max` over the seeds, the paired comparison with the
    ///   baseline (`pairs`, `paired_mean`, `paired_low`, `paired_high` — the 95 % interval —
    ///   and `called`), `best` (`best`, `tied` or empty) and, for passages and days to the
    ///   limit, `extrapolated` (how many seeds' values are extrapolated);
    /// - deterministic: `value`, `difference` (exact) and `best`;
    /// - band: `mode` (the band most seeds have, m), `mode_seeds` (how many) and `seeds` (with
    ///   a value).
    ///
    /// A robust study adds [`ROBUST_CSV_FIELDS`] for each non-band column after them.
    ///
    /// Numbers are written in full precision (`{:e}`); empty where there is none.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("point,baseline,baseline_point");
        for a in &self.axes {
            out.push(',');
            out.push_str(a);
        }
        out.push_str(",succeeded,runs,extrapolated_seeds,pinned_pinned_hz,pinned_pinned_depth_db");
        for c in &self.columns {
            for s in csv_fields(c) {
                out.push_str(&format!(",{}.{s}", c.name));
            }
        }
        if self.robust.is_some() {
            for c in self.columns.iter().filter(|c| c.kind() != Kind::Band) {
                for s in ROBUST_CSV_FIELDS {
                    out.push_str(&format!(",{}.{s}", c.name));
                }
            }
        }
        out.push('\n');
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
                ",{},{},{},{},{}",
                r.succeeded,
                r.runs,
                r.extrapolated_seeds,
                num(r.track.pinned_pinned_hz),
                num(r.track.pinned_pinned_depth_db)
            ));
            for (c, m) in self.columns.iter().zip(&r.metrics) {
                for v in self.csv_cells(c, m, r) {
                    out.push(',');
                    out.push_str(&v);
                }
            }
            for v in self.robust_csv_cells(r) {
                out.push(',');
                out.push_str(&v);
            }
            out.push('\n');
        }
        out
    }

    /// The robust cells of row `r` for a robust study ([`ROBUST_CSV_FIELDS`] per column that
    /// is not a band, in column order); none otherwise.
    fn robust_csv_cells(&self, r: &ResultRow) -> Vec<String> {
        let Some(robust) = &self.robust else {
            return vec![];
        };
        let mut out = Vec::new();
        for (i, c) in self.columns.iter().enumerate() {
            if c.kind() == Kind::Band {
                continue;
            }
            let cell = r
                .robust
                .as_ref()
                .and_then(|x| x.get(i))
                .and_then(Option::as_ref);
            let s = cell.and_then(|x| x.stat);
            let p = cell.and_then(|x| x.paired);
            let interval = p.and_then(|p| p.interval);
            let spread = cell.and_then(|x| x.spread);
            let standing = match robust.best.iter().find(|b| b.metric == c.name) {
                Some(b) if b.point == Some(r.point) => Standing::Best,
                Some(b) if b.tied.contains(&r.point) => Standing::Tied,
                _ => Standing::Other,
            };
            out.extend([
                num(s.map(|s| s.mean)),
                num(s.map(|s| s.sd)),
                num(cell.and_then(|x| x.difference)),
                num(p.map(|p| p.mean)),
                num(interval.map(|i| i[0])),
                num(interval.map(|i| i[1])),
                p.map(|p| p.called.to_string()).unwrap_or_default(),
                num(spread.map(|x| x.min)),
                num(spread.map(|x| x.max)),
                num(spread.map(|x| x.low)),
                num(spread.map(|x| x.high)),
                standing.word().to_string(),
            ]);
        }
        out
    }

    fn csv_cells(&self, c: &Column, m: &MetricCell, r: &ResultRow) -> Vec<String> {
        let s = m.stat;
        let standing = self.standing(&c.name, r.point).word().to_string();
        match c.kind() {
            Kind::Band => vec![
                num(m.mode.map(|m| m.value)),
                m.mode.map(|m| m.seeds.to_string()).unwrap_or_default(),
                m.mode.map(|m| m.of.to_string()).unwrap_or_default(),
            ],
            Kind::Deterministic => vec![num(s.map(|s| s.mean)), num(m.difference), standing],
            Kind::Seeded => {
                let p = m.paired;
                let interval = p.and_then(|p| p.interval);
                let mut v = vec![
                    s.map(|s| s.n.to_string()).unwrap_or_default(),
                    num(s.map(|s| s.mean)),
                    num(s.map(|s| s.sd)),
                    num(s.map(|s| s.min)),
                    num(s.map(|s| s.max)),
                    p.map(|p| p.pairs.to_string()).unwrap_or_default(),
                    num(p.map(|p| p.mean)),
                    num(interval.map(|i| i[0])),
                    num(interval.map(|i| i[1])),
                    p.map(|p| p.called.to_string()).unwrap_or_default(),
                    standing,
                ];
                if c.extrapolates() {
                    v.push(m.extrapolated.map(|e| e.to_string()).unwrap_or_default());
                }
                v
            }
        }
    }

    /// A Markdown table of the key metrics — per cell the mean ± standard deviation over the
    /// seeds, the paired difference from the baseline with its 95 % interval (`*` where it
    /// excludes zero), the best point and those tied with it, and the extrapolated seeds —
    /// followed by a legend of the marks.
    pub fn to_markdown(&self) -> String {
        let (long, short) = CORRUGATION_RANGE_M;
        let corrugation_heading = format!("peak {long}–{short} m (10⁻⁶/passage)");
        let col = |name: &str| self.columns.iter().position(|c| c.name == name);
        let picks: Vec<(&str, Option<usize>, f64)> = vec![
            (
                "peak growth (10⁻⁶/passage)",
                col("peak_growth_per_pass"),
                GROWTH_DISPLAY_SCALE,
            ),
            ("peak band (m)", col("peak_growth_band_m"), 1.0),
            (
                &corrugation_heading,
                col("peak_corrugation_growth_per_pass"),
                GROWTH_DISPLAY_SCALE,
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
                let text = match c.and_then(|c| Some((self.columns.get(c)?, r.metrics.get(c)?))) {
                    Some((column, cell)) => self.markdown_cell(column, cell, r, *scale),
                    None => "–".into(),
                };
                out.push_str(&format!(" {text} |"));
            }
            out.push('\n');
        }
        out.push('\n');
        out.push_str(&legend(self.seeds.len()));
        out.push_str(&self.robust_markdown(&picks));
        out
    }

    /// For a robust study, a second table of the key metrics' robust values: per cell the
    /// statistic over the conditions (mean ± sd over the seeds), the paired difference from
    /// the baseline's robust value with its 95 % interval (`*` where called), the spread of
    /// the conditions' means as `[min…max]`, and the best by the robust mean. Empty otherwise.
    fn robust_markdown(&self, picks: &[(&str, Option<usize>, f64)]) -> String {
        let Some(robust) = &self.robust else {
            return String::new();
        };
        let statistic = match robust.statistic {
            Statistic::Expected => "expected value".to_string(),
            Statistic::Quantile(p) => format!("weighted {p} quantile"),
            Statistic::Worst => "worst condition".to_string(),
        };
        let mut out = format!(
            "\n**Robust values** ({statistic} over {} conditions: site temperatures × tolerance \
             samples; each cell the mean ± sd over the seeds, Δ the paired difference from the \
             baseline's robust value with its 95 % interval, `*` where called, [min…max] the \
             conditions' means):\n\n| point |",
            robust.conditions.len()
        );
        let shown: Vec<&(&str, Option<usize>, f64)> = picks
            .iter()
            .filter(|(_, c, _)| {
                c.and_then(|c| self.columns.get(c))
                    .is_some_and(|c| c.kind() != Kind::Band)
            })
            .collect();
        for (h, _, _) in &shown {
            out.push_str(&format!(" {h} |"));
        }
        out.push('\n');
        out.push_str(&"|---".repeat(1 + shown.len()));
        out.push_str("|\n");
        for r in &self.rows {
            out.push_str(&format!("| {} |", r.point));
            for (_, c, scale) in &shown {
                let cell = c.and_then(|c| r.robust.as_ref()?.get(c)?.as_ref());
                let text = match (cell, cell.and_then(|x| x.stat)) {
                    (Some(x), Some(st)) => {
                        let mut t = format!("{:.3} ± {:.3}", st.mean * scale, st.sd * scale);
                        if let Some(p) = x.paired {
                            t.push_str(&format!(" Δ {:.3}", p.mean * scale));
                            if let Some([lo, hi]) = p.interval {
                                t.push_str(&format!(" [{:.3}, {:.3}]", lo * scale, hi * scale));
                            }
                            if p.called {
                                t.push_str(" *");
                            }
                        } else if let Some(d) = x.difference {
                            t.push_str(&format!(" (Δ {:.3})", d * scale));
                        }
                        if let Some(sp) = x.spread {
                            t.push_str(&format!(" [{:.3}…{:.3}]", sp.min * scale, sp.max * scale));
                        }
                        let name = c.and_then(|c| self.columns.get(c)).map(|c| c.name.as_str());
                        if let Some(b) =
                            robust.best.iter().find(|b| Some(b.metric.as_str()) == name)
                        {
                            if b.point == Some(r.point) {
                                t.push_str(" **best**");
                            } else if b.tied.contains(&r.point) {
                                t.push_str(" ≈best");
                            }
                        }
                        t
                    }
                    _ => "–".into(),
                };
                out.push_str(&format!(" {text} |"));
            }
            out.push('\n');
        }
        out
    }

    fn markdown_cell(&self, c: &Column, m: &MetricCell, r: &ResultRow, scale: f64) -> String {
        let mut text = match (c.kind(), m.stat, m.mode) {
            (Kind::Band, _, Some(mode)) => {
                format!("{:.3} ({}/{})", mode.value * scale, mode.seeds, mode.of)
            }
            (Kind::Deterministic, Some(s), _) => {
                let mut t = format!("{:.3}", s.mean * scale);
                if let Some(d) = m.difference {
                    t.push_str(&format!(" (Δ {:.3})", d * scale));
                }
                t
            }
            (Kind::Seeded, Some(s), _) => {
                let mut t = format!("{:.3} ± {:.3}", s.mean * scale, s.sd * scale);
                if let Some(p) = m.paired {
                    t.push_str(&format!(" Δ {:.3}", p.mean * scale));
                    match p.interval {
                        Some([lo, hi]) => {
                            t.push_str(&format!(" [{:.3}, {:.3}]", lo * scale, hi * scale));
                        }
                        None => t.push_str(" (no interval)"),
                    }
                    if p.called {
                        t.push_str(" *");
                    }
                    if p.pairs < r.runs {
                        t.push_str(&format!(" ({} pairs)", p.pairs));
                    }
                }
                t
            }
            _ => return "–".into(),
        };
        if let (Some(k), Some(s)) = (m.extrapolated, m.stat)
            && k > 0
        {
            text.push_str(&format!(" †{k}/{}", s.n));
        }
        match self.standing(&c.name, r.point) {
            Standing::Best => text.push_str(" **best**"),
            Standing::Tied => text.push_str(" ≈best"),
            Standing::Other => {}
        }
        text
    }
}

/// The CSV fields of one column, by its kind ([`StudyResults::to_csv`]).
fn csv_fields(c: &Column) -> Vec<&'static str> {
    match c.kind() {
        Kind::Band => vec!["mode", "mode_seeds", "seeds"],
        Kind::Deterministic => vec!["value", "difference", "best"],
        Kind::Seeded => {
            let mut f = vec![
                "n",
                "mean",
                "sd",
                "min",
                "max",
                "pairs",
                "paired_mean",
                "paired_low",
                "paired_high",
                "called",
                "best",
            ];
            if c.extrapolates() {
                f.push("extrapolated");
            }
            f
        }
    }
}

/// The legend under the Markdown table.
fn legend(seeds: usize) -> String {
    format!(
        "Mean ± standard deviation over the {seeds} seeds. Δ: the paired difference from the \
         row's baseline — the mean of the per-seed differences over the seeds that ran at both \
         points — with its 95 % interval [low, high] (Student t, pairs − 1 degrees of freedom); \
         `*`: the interval excludes zero (the difference is called); no interval with fewer \
         than two pairs; (k pairs) where fewer seeds paired than the point has. **best**: the \
         best point of the column by mean; ≈best: its paired interval against the best includes \
         zero (the two cannot be told apart). †k/n: k of the n seeds' values are extrapolated \
         at the last growth rates (no band reached the limit in the stored iterations). Peak \
         band: the band most seeds peak in (ties: the longest wavelength), with the count of \
         seeds that peak there. The decay rate does not depend on the seed: its value and \
         exact difference (Δ), no interval.\n"
    )
}

fn num(v: Option<f64>) -> String {
    v.map(|x| format!("{x:e}")).unwrap_or_default()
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
