//! The figure of `railwear damper --chart`: the absorber natural frequency and the elastomer
//! loss factor against the elastomer temperature (two panels, one curve per absorber mass),
//! the reference temperature marked.

use super::{Figure, LegendCorner, Marker, Panel, Series, XAxis};
use crate::engine::absorber::AbsorberTemperatureReport;

/// The curves of one per-absorber quantity of `r` (`pick` takes a row's values).
fn curves(
    r: &AbsorberTemperatureReport,
    pick: fn(&crate::engine::absorber::TemperatureRow) -> &[Option<f64>],
) -> Vec<Series> {
    r.absorbers
        .iter()
        .enumerate()
        .map(|(i, a)| Series {
            label: match a.reference_natural_frequency_hz {
                Some(f) => format!("{:.0} kg, {:.0} Hz at reference", a.mass_kg, f),
                None => format!("{:.0} kg", a.mass_kg),
            },
            points: r
                .rows
                .iter()
                .filter_map(|row| {
                    pick(row)
                        .get(i)
                        .copied()
                        .flatten()
                        .map(|v| (row.temperature_c, v))
                })
                .collect(),
            colour: i + 1,
        })
        .collect()
}

/// Natural frequency (Hz) and loss factor Im k*/k_d of each absorber against temperature (°C).
pub fn absorber_temperature_figure(r: &AbsorberTemperatureReport) -> Figure {
    let t_ref = r.shift.reference_temperature_c;
    let marker = || Marker {
        x: t_ref,
        label: format!("reference {t_ref} °C"),
        colour: 0,
    };
    let panel = |caption: &str, y_desc: &str, series, legend| Panel {
        caption: caption.into(),
        x_axis: XAxis::Linear,
        x_desc: "Elastomer temperature (°C)".into(),
        y_desc: y_desc.into(),
        series,
        markers: vec![marker()],
        overlay: Default::default(),
        y_floor: None,
        legend,
    };
    Figure {
        name: "damper_temperature".into(),
        title: format!("Rail damper ({}) against temperature", r.damper.name()),
        panels: vec![
            panel(
                "(a) absorber natural frequency, rigid rail",
                "Natural frequency (Hz)",
                curves(r, |row| &row.natural_frequency_hz),
                LegendCorner::UpperRight,
            ),
            panel(
                "(b) elastomer loss factor at it",
                "Loss factor Im k*/k_d",
                curves(r, |row| &row.loss_factor),
                LegendCorner::UpperLeft,
            ),
        ],
    }
}
