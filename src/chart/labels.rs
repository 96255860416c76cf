//! The names users read: one table of the study metrics and the job-spec fields with their
//! units. The study and optimisation charts title their axes from it, and the dashboard reads
//! the same table (`GET /ui/labels.json`, [`labels_json`]) for its column heads, form labels
//! and summaries, so a metric is called the same on the page, on its chart and in the CSV
//! legend. Identifiers stay in the API, the CSV headers and the JSON; this is what is shown.

use serde_json::{Map, Value, json};

use super::display_scale;
use crate::engine::study::{Extract, METRICS, numeric_paths};

/// Study metrics and optimisation objectives: (name, label).
const METRIC_LABELS: &[(&str, &str)] = &[
    ("peak_growth_per_pass", "Peak growth rate"),
    ("peak_growth_band_m", "Band of the peak growth"),
    (
        "peak_corrugation_growth_per_pass",
        "Peak corrugation growth rate",
    ),
    (
        "pp_band_growth_per_pass",
        "Growth rate in the pinned–pinned band",
    ),
    ("final_exceedance_db", "ISO 3095 exceedance at the end"),
    ("passes_to_limit", "Wheel passages to the ISO 3095 limit"),
    ("days_to_limit", "Days to the ISO 3095 limit"),
    (
        "pp_band_force_db",
        "Contact force in the pinned–pinned band",
    ),
    (
        "decay_rate_500_2000_db_per_m",
        "Track decay rate, 500–2000 Hz",
    ),
    (
        "noise_passby_at_fitting_dba",
        "Pass-by noise at 7.5 m at fitting",
    ),
    (
        "noise_passby_after_dba",
        "Pass-by noise at 7.5 m after the run",
    ),
    ("noise_day_at_fitting_dba", "Day noise level at fitting"),
    ("noise_day_after_dba", "Day noise level after the run"),
    ("days_to_noise_plus_3_db", "Days until the noise rises 3 dB"),
];

/// Job-spec fields (study axes, optimisation variables, form fields): (path, label, unit).
/// A field not listed here is named from its path ([`field`]).
const FIELD_LABELS: &[(&str, &str, &str)] = &[
    ("name", "Name", ""),
    ("track", "Track", ""),
    ("track.pads", "Rail pads", ""),
    ("track.damper", "Rail damper", ""),
    ("track.tuning_hz", "Absorber tuning", "Hz"),
    ("track.lumped_mass_kg", "Absorber mass", "kg"),
    ("track.sleeper_spacing_m", "Sleeper spacing", "m"),
    ("track.sleeper_mass_kg", "Sleeper mass", "kg"),
    ("track.bays", "Track length", "bays"),
    ("track.elements_per_bay", "Rail elements per bay", ""),
    ("track.clip_length_m", "Rail clip length", "m"),
    ("traffic.freight_share", "Freight share of the traffic", ""),
    (
        "track.elastomer_temperature_c",
        "Absorber elastomer temperature",
        "°C",
    ),
    (
        "track.ballast.stiffness_n_per_m",
        "Ballast stiffness",
        "N/m",
    ),
    (
        "track.ballast.damping_n_s_per_m",
        "Ballast damping",
        "N·s/m",
    ),
    ("track.rail.loss_factor", "Rail loss factor", ""),
    (
        "track.rail.loss_reference_hz",
        "Rail loss reference frequency",
        "Hz",
    ),
    (
        "track.elastomer.static_stiffness_n_per_m",
        "Pad static stiffness",
        "N/m",
    ),
    ("contact_stiffness_n_per_m", "Contact stiffness", "N/m"),
    ("contact", "Contact model", ""),
    ("traffic", "Traffic", ""),
    ("iterations", "Iterations", ""),
    ("passes_per_iteration", "Wheel passages per iteration", ""),
    ("initial_roughness.seed", "Roughness seed", ""),
    ("step_m", "Wear step", "m"),
    ("modal.cutoff_hz", "Modal cut-off", "Hz"),
    ("modal.reduction_cutoff_hz", "Modal reduction cut-off", "Hz"),
];

/// Units by the suffix of a field name (SI: the field names carry their unit).
const SUFFIX_UNITS: &[(&str, &str)] = &[
    ("_n_s_per_m", "N·s/m"),
    ("_n_per_m", "N/m"),
    ("_m_per_n", "m/N"),
    ("_kg_m3", "kg/m³"),
    ("_kg_m", "kg/m"),
    ("_n_m2", "N·m²"),
    ("_m2", "m²"),
    ("_m4", "m⁴"),
    ("_pa", "Pa"),
    ("_hz", "Hz"),
    ("_kg", "kg"),
    ("_db", "dB"),
    ("_m", "m"),
    ("_n", "N"),
];

/// The label and unit of a spec field by its path (`track.tuning_hz` → ("Absorber tuning",
/// "Hz")); a field not in the table is named from its last part without the unit suffix
/// (`track.rail.youngs_modulus_pa` → ("Rail youngs modulus", "Pa")), list indices counted from
/// 1 (`traffic[0].share` → "Traffic 1 share").
pub fn field(path: &str) -> (String, String) {
    if let Some((_, l, u)) = FIELD_LABELS.iter().find(|(p, _, _)| *p == path) {
        return (l.to_string(), u.to_string());
    }
    let mut parts: Vec<String> = path
        .split('.')
        .map(|part| match part.split_once('[') {
            Some((name, index)) => {
                let i: usize = index.trim_end_matches(']').parse().unwrap_or(0);
                format!("{name} {}", i + 1)
            }
            None => part.to_string(),
        })
        .collect();
    let mut unit = String::new();
    if let Some(last) = parts.last_mut()
        && let Some((suffix, u)) = SUFFIX_UNITS.iter().find(|(s, _)| last.ends_with(s))
    {
        last.truncate(last.len() - suffix.len());
        unit = u.to_string();
    }
    // "track" says nothing a reader needs in front of a track field.
    if parts.len() > 1 && parts[0] == "track" {
        parts.remove(0);
    }
    let text = parts.join(" ").replace('_', " ");
    let mut chars = text.chars();
    let label = match chars.next() {
        Some(c) => c.to_uppercase().chain(chars).collect(),
        None => path.to_string(),
    };
    (label, unit)
}

/// "Absorber tuning (Hz)", or the label alone for a field without a unit.
pub fn field_desc(path: &str) -> String {
    let (label, unit) = field(path);
    if unit.is_empty() {
        label
    } else {
        format!("{label} ({unit})")
    }
}

/// The label of a metric or objective by its name; a per-train column
/// (`pp_band_growth_per_pass.regional`) is its metric's label and the train. An unknown name
/// is returned as it is.
pub fn metric(name: &str) -> String {
    let (base, train) = match name.split_once('.') {
        Some((b, t)) => (b, Some(t)),
        None => (name, None),
    };
    match METRIC_LABELS.iter().find(|(n, _)| *n == base) {
        Some((_, l)) => match train {
            Some(t) => format!("{l}, {t}"),
            None => l.to_string(),
        },
        None => name.to_string(),
    }
}

/// "Peak growth rate (10⁻⁶ per wheel passage)": the metric's label and its unit as drawn
/// (after [`display_scale`]).
pub fn metric_desc(name: &str, unit: &str) -> String {
    let (_, shown) = display_scale(unit);
    if shown.is_empty() {
        metric(name)
    } else {
        format!("{} ({shown})", metric(name))
    }
}

/// The table as the dashboard reads it: `metrics` by name (label, unit, the unit shown, the
/// factor it is shown with, whether it is per train or needs trains per day) and `fields` by path (label, unit) for every listed field and
/// every numeric field a study axis or an optimisation variable may name (`numeric`: true).
pub fn labels_json() -> Value {
    let mut metrics = Map::new();
    for m in &METRICS {
        let (scale, shown) = display_scale(m.unit);
        metrics.insert(
            m.name.to_string(),
            json!({
                "label": metric(m.name),
                "unit": m.unit,
                "display_unit": shown,
                "scale": scale,
                // What a form may offer as an objective or constraint without more: a
                // per-train metric needs a train's label, days to the limit trains per day.
                "per_train": matches!(m.value, Extract::PerTrain(_)),
                "needs_days": m.needs_days,
            }),
        );
    }
    let numeric = numeric_paths();
    let mut fields = Map::new();
    let paths = FIELD_LABELS
        .iter()
        .map(|(p, _, _)| p.to_string())
        .chain(numeric.iter().cloned());
    for p in paths {
        let (label, unit) = field(&p);
        fields.insert(
            p.clone(),
            json!({ "label": label, "unit": unit, "numeric": numeric.contains(&p) }),
        );
    }
    json!({ "metrics": metrics, "fields": fields })
}
