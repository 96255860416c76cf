//! The figures of a job's page, built from its stored iterations ([`IterationSpectra`]) and
//! its track's reports (served by the service as `GET /v1/jobs/{id}/charts/{chart}.svg`):
//!
//! - `roughness.svg`: roughness band levels (dB re 1 µm) of the initial profile and of up to
//!   [`MAX_CURVES`] stored iterations (evenly spaced, always the last), with the ISO 3095 limit;
//! - `growth.svg`: growth rates per band (Eq. 4, 10⁻⁶ per wheel passage) of the same iterations;
//! - `force.svg`: contact-force band levels (dB re 1 N) of each train's leading and trailing
//!   wheel in the last stored iteration;
//! - `receptance.svg`: point receptance (dB re 1 m/N) of the job's track above a sleeper and at
//!   mid-span, 50 Hz to 5 kHz, with the pinned–pinned frequency marked;
//! - `decay.svg`: the track decay rate per band, the model's rail damping and a constant loss
//!   factor;
//! - `noise.svg`: the track component of rolling noise (rail + sleepers, sound power per
//!   wheel–rail contact per band, dB re 1 pW) of each train at iteration 0 and at the last
//!   stored iteration, with the pass-by levels in the caption (docs/noise.md).
//!
//! Wavelength axes are logarithmic (one-third-octave band positions, longest wavelength on
//! the left), the frequency axis is log10 f.

use super::{
    Figure, GROWTH_UNIT, LegendCorner, Marker, Panel, Series, WAVELENGTH_DESC, XAxis, band_points,
    gradient,
};
use crate::engine::decay::DecayReport;
use crate::engine::receptance::TrackReceptance;
use crate::physics::bands::ISO3095_LIMIT_DB;

/// Most iteration curves drawn in one panel (more would be unreadable).
pub const MAX_CURVES: usize = 8;

/// One stored iteration of a job, as its figures read it (the store's spectra rows implement
/// it; the figures know nothing of the store).
pub trait IterationSpectra {
    /// Iteration number (1-based).
    fn iteration(&self) -> i64;
    /// Wheel passages after it.
    fn cumulative_passes(&self) -> f64;
    /// Roughness band levels, dB re 1 µm (longest wavelength first).
    fn roughness_db(&self) -> &[f64];
    /// Growth rates per band, per wheel passage.
    fn growth_per_pass(&self) -> &[f64];
    /// Force band levels of train `train`'s leading (`true`) or trailing wheel, dB re 1 N,
    /// if stored.
    fn force_db(&self, train: usize, leading: bool) -> Option<&[f64]>;
}

/// Indices of at most `max` of `n` items, evenly spaced, first and last included.
pub fn pick(n: usize, max: usize) -> Vec<usize> {
    if n <= max || max < 2 {
        return (0..n).rev().take(max.max(1).min(n)).rev().collect();
    }
    let mut out: Vec<usize> = (0..max)
        .map(|k| ((k * (n - 1)) as f64 / (max - 1) as f64).round() as usize)
        .collect();
    out.dedup();
    out
}

/// [`band_points`] of `values` × `scale`.
fn scaled_band_points(values: &[f64], scale: f64) -> Vec<(f64, f64)> {
    band_points(values)
        .into_iter()
        .map(|(x, v)| (x, v * scale))
        .collect()
}

/// A count of wheel passages at three significant digits, grouped as the dashboard writes it
/// (`20,000`, `1,230,000`, `500`).
fn passes_label(p: f64) -> String {
    let rounded = if p.is_finite() && p > 0.0 {
        let mag = 10f64.powi(p.log10().floor() as i32 - 2);
        (p / mag).round() * mag
    } else {
        p
    };
    super::linear_tick(rounded.round())
}

fn iteration_series<R: IterationSpectra>(
    rows: &[R],
    scale: f64,
    pick_values: impl Fn(&R) -> &[f64],
) -> Vec<Series> {
    let chosen = pick(rows.len(), MAX_CURVES);
    let last = chosen.len().saturating_sub(1).max(1) as f64;
    chosen
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            let r = &rows[i];
            Series {
                label: format!(
                    "iteration {} ({} passages)",
                    r.iteration(),
                    passes_label(r.cumulative_passes())
                ),
                points: scaled_band_points(pick_values(r), scale),
                colour: gradient(if chosen.len() == 1 {
                    1.0
                } else {
                    k as f64 / last
                }),
            }
        })
        .collect()
}

fn wavelength_panel(caption: String, y_desc: &str, series: Vec<Series>) -> Panel {
    Panel {
        caption,
        x_axis: XAxis::Wavelength,
        x_desc: WAVELENGTH_DESC.into(),
        y_desc: y_desc.into(),
        series,
        markers: vec![],
        y_floor: None,
        legend: LegendCorner::UpperRight,
        overlay: Default::default(),
    }
}

fn figure(name: &str, panel: Panel) -> Figure {
    Figure {
        name: name.into(),
        title: String::new(),
        panels: vec![panel],
    }
}

/// Roughness levels: initial, ISO 3095 limit, and the chosen iterations.
pub fn roughness_figure<R: IterationSpectra>(initial_db: &[f64], rows: &[R]) -> Figure {
    let mut series = vec![
        Series {
            label: "initial".into(),
            points: band_points(initial_db),
            colour: 0,
        },
        Series {
            label: "ISO 3095 limit".into(),
            points: band_points(&ISO3095_LIMIT_DB),
            colour: 7,
        },
    ];
    series.extend(iteration_series(rows, 1.0, |r| r.roughness_db()));
    let caption = match rows.last() {
        Some(r) if r.iteration() == 1 => "Rail roughness after 1 iteration".to_string(),
        Some(r) => format!("Rail roughness after {} iterations", r.iteration()),
        None => "Rail roughness (initial; no iteration stored yet)".into(),
    };
    figure(
        "roughness",
        wavelength_panel(caption, "Roughness level (dB re 1 µm)", series),
    )
}

/// Growth rates of the chosen iterations.
pub fn growth_figure<R: IterationSpectra>(rows: &[R]) -> Figure {
    let series = iteration_series(rows, 1.0 / GROWTH_UNIT, |r| r.growth_per_pass());
    let caption = if rows.is_empty() {
        "Growth rate (no iteration stored yet)".into()
    } else {
        "Growth rate since the start, Eq. (4)".into()
    };
    figure(
        "growth",
        wavelength_panel(caption, "Growth rate (10⁻⁶ per wheel passage)", series),
    )
}

/// Force levels of each train's two wheels in the last iteration.
pub fn force_figure<R: IterationSpectra>(labels: &[String], rows: &[R]) -> Figure {
    let mut series = Vec::new();
    let caption = match rows.last() {
        Some(r) => {
            for (t, label) in labels.iter().enumerate() {
                for (w, (leading, name)) in [(true, "leading"), (false, "trailing")]
                    .into_iter()
                    .enumerate()
                {
                    if let Some(v) = r.force_db(t, leading) {
                        series.push(Series {
                            label: format!("{label}, {name} wheel"),
                            points: band_points(v),
                            colour: 2 * t + w + 1,
                        });
                    }
                }
            }
            format!("Contact force per train, iteration {}", r.iteration())
        }
        None => "Contact force (no iteration stored yet)".into(),
    };
    figure(
        "force",
        wavelength_panel(caption, "Force level (dB re 1 N)", series),
    )
}

fn db(magnitude: &[f64]) -> impl Iterator<Item = f64> + '_ {
    magnitude.iter().map(|m| 20.0 * m.log10())
}

/// Receptance magnitudes of the job's track with the pinned–pinned frequency marked.
pub fn receptance_figure(r: &TrackReceptance) -> Figure {
    let logf: Vec<f64> = r.frequency_hz.iter().map(|f| f.log10()).collect();
    let curve = |label: String, mags: &[f64], colour| Series {
        label,
        points: logf.iter().copied().zip(db(mags)).collect(),
        colour,
    };
    let markers = r
        .pinned_pinned_hz
        .map(|f| Marker {
            x: f.log10(),
            label: format!("pinned–pinned {f:.0} Hz"),
            colour: 1,
        })
        .into_iter()
        .collect();
    figure(
        "receptance",
        Panel {
            caption: "Track receptance (direct)".into(),
            x_axis: XAxis::LogFrequency,
            x_desc: "Frequency (Hz)".into(),
            y_desc: "Receptance (dB re 1 m/N)".into(),
            series: vec![
                curve(
                    format!("above sleeper, x = {:.2} m", r.above_sleeper.x_m),
                    &r.above_sleeper.magnitude_m_per_n,
                    3,
                ),
                curve(
                    format!("mid-span, x = {:.2} m", r.mid_span.x_m),
                    &r.mid_span.magnitude_m_per_n,
                    2,
                ),
            ],
            markers,
            y_floor: None,
            legend: LegendCorner::LowerLeft,
            overlay: Default::default(),
        },
    )
}

/// Decay rate per band of the job's track: the stiffness-proportional rail damping (a loss
/// factor 0.02·f/1 kHz) and the default constant loss factor of 0.02 (what measurements
/// assume; they part above ≈ 2 kHz). The caption's means are the constant one's.
pub fn decay_figure(viscous: &DecayReport, constant: &DecayReport) -> Figure {
    let curve = |label: &str, r: &DecayReport, colour| Series {
        label: label.into(),
        points: r
            .band_centre_hz
            .iter()
            .zip(&r.decay_rate_db_per_m)
            .map(|(f, d)| (f.log10(), *d))
            .collect(),
        colour,
    };
    figure(
        "decay",
        Panel {
            // Short enough for the chart's width (the page's caption names the chart).
            caption: format!(
                "500–2000 Hz: mean {:.2} dB/m, harmonic mean {} (EN 15461)",
                constant.mean_500_2000_db_per_m,
                constant
                    .harmonic_mean_500_2000_db_per_m
                    .map_or("–".into(), |h| format!("{h:.2} dB/m"))
            ),
            x_axis: XAxis::LogFrequency,
            x_desc: "Frequency (Hz), one-third-octave bands".into(),
            y_desc: "Decay rate (dB/m)".into(),
            series: vec![
                curve("rail loss 0.02·f/1 kHz", viscous, 2),
                curve("rail loss 0.02 (default)", constant, 1),
            ],
            // Bands reaching above this are outside the beam model (second branch, foot
            // flapping): the line says where.
            markers: vec![Marker {
                x: constant.validity_limit_hz.log10(),
                label: format!(
                    "beam model valid below {:.0} Hz",
                    constant.validity_limit_hz
                ),
                colour: 0,
            }],
            y_floor: None,
            // Low in the left corner: the decay peak (pads and sleepers, 250–315 Hz) is high
            // on the left and the curves fall below the box only above it.
            legend: LegendCorner::LowerLeft,
            overlay: Default::default(),
        },
    )
}

/// The track component of rolling noise per band for each train: iteration 0 (the initial
/// roughness) and the last entry of `history`; bands the roughness spectrum does not reach
/// are left out of the curve.
pub fn noise_figure(history: &[crate::engine::noise::NoiseIteration]) -> Figure {
    let ends: Vec<&crate::engine::noise::NoiseIteration> = match (history.first(), history.last()) {
        (Some(a), Some(b)) if history.len() > 1 => vec![a, b],
        (Some(a), _) => vec![a],
        _ => vec![],
    };
    let mut series = Vec::new();
    for (k, it) in ends.iter().enumerate() {
        for (t, train) in it.noise.trains.iter().enumerate() {
            series.push(Series {
                label: format!("{}, iteration {}", train.label, it.iteration),
                points: it
                    .noise
                    .band_centre_hz
                    .iter()
                    .zip(&train.bands)
                    .filter_map(|(f, b)| b.total_power_db.map(|l| (f.log10(), l)))
                    .collect(),
                colour: 2 * t + k,
            });
        }
    }
    let caption = match (ends.first(), ends.last()) {
        (Some(a), Some(b)) => a
            .noise
            .trains
            .iter()
            .zip(&b.noise.trains)
            .map(|(x, y)| {
                format!(
                    "{} {:.1} → {:.1} dB(A)",
                    x.label, x.passby_dba, y.passby_dba
                )
            })
            .collect::<Vec<_>>()
            .join(", "),
        _ => "no iterations".into(),
    };
    figure(
        "noise",
        Panel {
            caption: format!("pass-by at 7.5 m: {caption}"),
            x_axis: XAxis::LogFrequency,
            x_desc: "Frequency (Hz), one-third-octave bands".into(),
            y_desc: "Sound power per contact, rail + sleepers (dB re 1 pW)".into(),
            series,
            markers: vec![],
            y_floor: None,
            // The low-frequency bands sit mid-height and the high ones fall to the bottom
            // right: the lower left is free.
            legend: LegendCorner::LowerLeft,
            overlay: Default::default(),
        },
    )
}
