//! The figures: each a set of panels drawn as SVG with plotters, and the same series written as
//! JSON next to it (`figNN_*.svg` + `figNN_*.json`).

use std::path::Path;

use super::compute::{PaperData, TrackCase};
use super::files::{ReportError, write_file, write_json};
use crate::chart::{
    Figure, GROWTH_UNIT, LegendCorner, Marker, Panel, Series, WAVELENGTH_DESC, XAxis, band_points,
    render_svg, wavelength_position,
};
use crate::physics::damper::DamperDesign;
use crate::physics::track::Pads;
use crate::physics::vehicle::TrainKind;

/// Draws `fig` into `dir/NAME.svg` and writes its series to `dir/NAME.json`.
fn write_figure(dir: &Path, fig: &Figure, nominal: &[f64]) -> Result<Vec<String>, ReportError> {
    let svg = format!("{}.svg", fig.name);
    let path = dir.join(&svg);
    let text = render_svg(fig, nominal, 560, 480).map_err(|message| ReportError::Draw {
        path: path.clone(),
        message,
    })?;
    write_file(&path, text.as_bytes())?;
    let json = format!("{}.json", fig.name);
    write_json(dir, &json, fig)?;
    Ok(vec![svg, json])
}

/// "without rail dampers", or the design's name as words ("lumped mass dampers"): works for
/// any design of [`DamperDesign::ALL`].
fn design_label(d: DamperDesign) -> String {
    if d == DamperDesign::None {
        "without rail dampers".into()
    } else {
        format!("{} dampers", d.name().replace('_', " "))
    }
}

fn pads_caption(p: Pads) -> &'static str {
    match p {
        Pads::Soft => "soft pads (2e8 N/m)",
        Pads::Stiff => "stiff pads (8e8 N/m)",
    }
}

const PANEL_LETTERS: [&str; 3] = ["(a)", "(b)", "(c)"];

fn tracks_of(data: &PaperData, pads: Pads) -> Vec<(DamperDesign, &TrackCase)> {
    DamperDesign::ALL
        .iter()
        .filter_map(|d| data.track(pads, *d).map(|t| (*d, t)))
        .collect()
}

/// A growth-rate panel (Figs. 10, 11, 14): panel `i` of `pads`.
fn growth_panel(i: usize, pads: Pads, series: Vec<Series>) -> Panel {
    Panel {
        caption: format!("{} {}", PANEL_LETTERS[i], pads_caption(pads)),
        x_axis: XAxis::Wavelength,
        x_desc: WAVELENGTH_DESC.into(),
        y_desc: "Growth rate γ (1e-6 per wheel passage)".into(),
        series,
        markers: vec![],
        y_floor: None,
        legend: LegendCorner::UpperRight,
        overlay: Default::default(),
    }
}

/// Growth rates as band points in the charts' unit ([`GROWTH_UNIT`]).
fn scaled(g: &[f64]) -> Vec<(f64, f64)> {
    band_points(&g.iter().map(|v| v / GROWTH_UNIT).collect::<Vec<_>>())
}

/// A roughness spectrum panel (Figs. 12, 15) with the initial roughness and the ISO limit.
fn spectrum_panel(data: &PaperData, i: usize, pads: Pads, mut series: Vec<Series>) -> Panel {
    series.insert(
        0,
        Series {
            label: "initial roughness".into(),
            points: band_points(&data.initial_levels_db),
            colour: 0,
        },
    );
    series.push(Series {
        label: "ISO 3095 / TSI limit".into(),
        points: band_points(&data.iso3095_limit_db),
        colour: 7,
    });
    Panel {
        caption: format!("{} {}", PANEL_LETTERS[i], pads_caption(pads)),
        x_axis: XAxis::Wavelength,
        x_desc: WAVELENGTH_DESC.into(),
        y_desc: "Roughness level (dB re 1 µm)".into(),
        series,
        markers: vec![],
        y_floor: Some(-30.0),
        legend: LegendCorner::UpperRight,
        overlay: Default::default(),
    }
}

/// Fig. 5: the damper elastomer's loss factor and stiffness.
fn fig05_elastomer(data: &PaperData) -> Vec<Figure> {
    let mut figs = Vec::new();
    let fig5 = &data.fig5;
    let logf: Vec<f64> = fig5.frequency_hz.iter().map(|f| f.log10()).collect();
    figs.push(Figure {
        name: "fig05_elastomer".into(),
        title:
            "Fig. 5 — damper elastomer: k_d + two Maxwell elements (canonical; 18 kg on it resonates at 1027 Hz)"
                .into(),
        panels: vec![
            Panel {
                caption: "(a) equivalent loss factor Im k*/k_d".into(),
                x_axis: XAxis::LogFrequency,
                x_desc: "Frequency (Hz)".into(),
                y_desc: "Im k* / k_d (–)".into(),
                series: vec![
                    Series {
                        label: "as modelled".into(),
                        points: logf
                            .iter()
                            .copied()
                            .zip(fig5.loss_factor.iter().copied())
                            .collect(),
                        colour: 0,
                    },
                    Series {
                        label: "nominal 0.34".into(),
                        points: logf
                            .iter()
                            .map(|x| (*x, fig5.nominal_loss_factor))
                            .collect(),
                        colour: 1,
                    },
                ],
                markers: vec![],
                y_floor: None,
                legend: LegendCorner::UpperRight,
                overlay: Default::default(),
            },
            Panel {
                caption: "(b) stiffness Re k*/k_d".into(),
                x_axis: XAxis::LogFrequency,
                x_desc: "Frequency (Hz)".into(),
                y_desc: "Re k* / k_d (–)".into(),
                series: vec![Series {
                    label: "as modelled".into(),
                    points: logf
                        .iter()
                        .copied()
                        .zip(fig5.stiffness_ratio.iter().copied())
                        .collect(),
                    colour: 0,
                }],
                markers: vec![],
                y_floor: None,
                legend: LegendCorner::UpperRight,
                overlay: Default::default(),
            },
        ],
    });
    figs
}

/// Fig. 6: the point receptance above a sleeper, each design and pads.
fn fig06_receptance(data: &PaperData) -> Vec<Figure> {
    let mut figs = Vec::new();
    let mut panels = Vec::new();
    for (i, pads) in Pads::ALL.iter().enumerate() {
        let series = tracks_of(data, *pads)
            .iter()
            .enumerate()
            .map(|(c, (d, t))| Series {
                label: format!("{} (f_pp {:.0} Hz)", design_label(*d), t.pinned_pinned_hz),
                points: t
                    .frequency_hz
                    .iter()
                    .map(|f| f.log10())
                    .zip(t.receptance_db.iter().copied())
                    .collect(),
                colour: c,
            })
            .collect();
        panels.push(Panel {
            caption: format!("{} {}", PANEL_LETTERS[i], pads_caption(*pads)),
            x_axis: XAxis::LogFrequency,
            x_desc: "Frequency (Hz)".into(),
            y_desc: "Receptance |H| (dB re 1 m/N)".into(),
            series,
            markers: vec![],
            y_floor: None,
            legend: LegendCorner::UpperRight,
            overlay: Default::default(),
        });
    }
    figs.push(Figure {
        name: "fig06_receptance".into(),
        title: "Fig. 6 — vertical point receptance above a sleeper (x = 15.0 m), modal route"
            .into(),
        panels,
    });
    figs
}

/// Figs. 7 and 8: the dynamic force band spectra per train, soft and stiff pads.
fn fig07_08_forces(data: &PaperData, ens: &str) -> Vec<Figure> {
    let mut figs = Vec::new();
    for (num, pads) in [(7, Pads::Soft), (8, Pads::Stiff)] {
        let mut panels = Vec::new();
        for (i, kind) in TrainKind::ALL.iter().enumerate() {
            let mut series = Vec::new();
            let mut markers = Vec::new();
            for (c, (d, t)) in tracks_of(data, pads).iter().enumerate() {
                if let Some(tc) = t.train(*kind) {
                    series.push(Series {
                        label: design_label(*d),
                        points: band_points(&tc.force_leading_db),
                        colour: c,
                    });
                    if matches!(d, DamperDesign::None | DamperDesign::LumpedMass) {
                        let n = if *d == DamperDesign::None { 1 } else { 2 };
                        markers.push(Marker {
                            x: wavelength_position(tc.pinned_pinned_wavelength_m),
                            label: format!("{n}: {:.3} m", tc.pinned_pinned_wavelength_m),
                            colour: c,
                        });
                    }
                }
            }
            if series.is_empty() {
                continue;
            }
            panels.push(Panel {
                caption: format!(
                    "{} {} ({:.2} m/s)",
                    PANEL_LETTERS[i],
                    kind.name(),
                    kind.train().speed_m_s
                ),
                x_axis: XAxis::Wavelength,
                x_desc: WAVELENGTH_DESC.into(),
                y_desc: "Dynamic force, leading wheel (dB re 1 N)".into(),
                series,
                markers,
                y_floor: Some(10.0),
                legend: LegendCorner::UpperRight,
                overlay: Default::default(),
            });
        }
        figs.push(Figure {
            name: format!("fig{num:02}_forces_{}", pads.name()),
            title: format!(
                "Fig. {num} — wheel–rail dynamic force band spectra, {}; markers: pinned–pinned wavelength V/f_pp (1 without, 2 with lumped-mass dampers); {ens}",
                pads_caption(pads)
            ),
            panels,
        });
    }
    figs
}

/// A growth-rate figure of one panel per pad type, each drawing `series(pads)`.
fn growth_figure(name: &str, title: String, series: impl Fn(Pads) -> Vec<Series>) -> Vec<Figure> {
    let panels = Pads::ALL
        .iter()
        .enumerate()
        .map(|(i, pads)| growth_panel(i, *pads, series(*pads)))
        .collect();
    vec![Figure {
        name: name.into(),
        title,
        panels,
    }]
}

/// Fig. 10: the growth rate without dampers, per train.
fn fig10_growth_undamped(data: &PaperData, ens: &str) -> Vec<Figure> {
    growth_figure(
        "fig10_growth_undamped",
        format!(
            "Fig. 10 — roughness growth rate without rail dampers, per train (2e5 wheel passages, one step; {ens})"
        ),
        |pads| {
            let Some(t) = data.track(pads, DamperDesign::None) else {
                return Vec::new();
            };
            TrainKind::ALL
                .iter()
                .enumerate()
                .filter_map(|(c, kind)| {
                    t.train(*kind).map(|tc| Series {
                        label: kind.name().into(),
                        points: scaled(&tc.growth_rate_per_pass),
                        colour: c,
                    })
                })
                .collect()
        },
    )
}

/// Fig. 11: the freight growth rate, each damper option.
fn fig11_growth_freight_dampers(data: &PaperData) -> Vec<Figure> {
    growth_figure(
        "fig11_growth_freight_dampers",
        format!(
            "Fig. 11 — freight roughness growth rate, each damper option (2e5 wheel passages, mean of {} seeds)",
            data.seeds.len()
        ),
        |pads| {
            tracks_of(data, pads)
                .iter()
                .enumerate()
                .filter_map(|(c, (d, t))| {
                    t.train(TrainKind::Freight).map(|tc| Series {
                        label: design_label(*d),
                        points: scaled(&tc.growth_rate_per_pass),
                        colour: c,
                    })
                })
                .collect()
        },
    )
}

/// Fig. 12: the roughness spectrum after the freight step.
fn fig12_roughness_freight(data: &PaperData, ens: &str) -> Vec<Figure> {
    let mut figs = Vec::new();
    let mut panels = Vec::new();
    for (i, pads) in Pads::ALL.iter().enumerate() {
        let mut series = Vec::new();
        for (c, d) in [(1, DamperDesign::None), (3, DamperDesign::DiscreteBeam)] {
            if let Some(tc) = data
                .track(*pads, d)
                .and_then(|t| t.train(TrainKind::Freight))
            {
                series.push(Series {
                    label: format!("after 2e5 passages, {}", design_label(d)),
                    points: band_points(&tc.final_levels_db),
                    colour: c,
                });
            }
        }
        panels.push(spectrum_panel(data, i, *pads, series));
    }
    figs.push(Figure {
        name: "fig12_roughness_freight".into(),
        title: format!(
            "Fig. 12 — rail roughness spectrum after 2e5 freight wheel passages ({ens})"
        ),
        panels,
    });
    figs
}

/// Fig. 13: one sleeper bay's profile before and after the freight step.
fn fig13_bay_profile(data: &PaperData, first: u64) -> Vec<Figure> {
    let mut figs = Vec::new();
    let mut panels = Vec::new();
    for (i, d) in [DamperDesign::None, DamperDesign::DiscreteBeam]
        .iter()
        .enumerate()
    {
        if let Some(tc) = data
            .track(Pads::Soft, *d)
            .and_then(|t| t.train(TrainKind::Freight))
        {
            let x: Vec<f64> = data.bay_x_m.clone();
            panels.push(Panel {
                caption: format!("{} soft pads, {}", PANEL_LETTERS[i], design_label(*d)),
                x_axis: XAxis::Linear,
                x_desc: "Position along the rail x (m); sleepers at 15.0 and 15.6 m".into(),
                y_desc: "Rail surface height r(x) (µm)".into(),
                series: vec![
                    Series {
                        label: "initial profile".into(),
                        points: x
                            .iter()
                            .copied()
                            .zip(data.bay_initial_um.iter().copied())
                            .collect(),
                        colour: 0,
                    },
                    Series {
                        label: "after 2e5 freight passages".into(),
                        points: x
                            .iter()
                            .copied()
                            .zip(tc.bay_final_um.iter().copied())
                            .collect(),
                        colour: 1,
                    },
                ],
                markers: vec![],
                y_floor: None,
                legend: LegendCorner::UpperRight,
                overlay: Default::default(),
            });
        }
    }
    figs.push(Figure {
        name: "fig13_bay_profile".into(),
        title: format!("Fig. 13 — roughness profile of one sleeper bay before and after 2e5 freight wheel passages (seed {first})"),
        panels,
    });
    figs
}

/// Figs. 14 and 15: mixed traffic growth rate and roughness spectrum.
fn fig14_15_mixed(data: &PaperData, ens: &str) -> Vec<Figure> {
    let mut figs = Vec::new();
    let mut g14 = Vec::new();
    let mut g15 = Vec::new();
    for (i, pads) in Pads::ALL.iter().enumerate() {
        let mut gs = Vec::new();
        let mut ls = Vec::new();
        for (c, d) in [(0, DamperDesign::None), (1, DamperDesign::LumpedMass)] {
            if let Some(m) = data.mixed(*pads, d) {
                gs.push(Series {
                    label: design_label(d),
                    points: scaled(&m.growth_rate_per_pass),
                    colour: c,
                });
                ls.push(Series {
                    label: format!("after 2e5 passages, {}", design_label(d)),
                    points: band_points(&m.final_levels_db),
                    colour: c + 1,
                });
            }
        }
        if !gs.is_empty() {
            g14.push(growth_panel(i, *pads, gs));
            g15.push(spectrum_panel(data, i, *pads, ls));
        }
    }
    figs.push(Figure {
        name: "fig14_growth_mixed".into(),
        title: format!("Fig. 14 — mixed traffic (44 % freight, 22 % regional, 34 % ICE) growth rate, engine, one step of 2e5 ({ens})"),
        panels: g14,
    });
    figs.push(Figure {
        name: "fig15_roughness_mixed".into(),
        title: format!(
            "Fig. 15 — mixed traffic roughness spectrum after 2e5 wheel passages ({ens})"
        ),
        panels: g15,
    });
    figs
}

/// Beyond the paper (16, 17): the multi-iteration evolution against the single step.
fn evolution_16_17(data: &PaperData, nominal: &[f64], ens: &str) -> Vec<Figure> {
    let mut figs = Vec::new();
    let mut e16 = Vec::new();
    let mut e17 = Vec::new();
    let tracked = [0.04, 0.025];
    for (i, pads) in Pads::ALL.iter().enumerate() {
        let mut s16 = Vec::new();
        let mut s17 = Vec::new();
        for (di, d) in [DamperDesign::None, DamperDesign::LumpedMass]
            .iter()
            .enumerate()
        {
            let Some(m) = data.mixed(*pads, *d) else {
                continue;
            };
            // Both routes as ensemble means (the evolution runs on every seed).
            let one_step: &[f64] = &m.final_levels_db;
            for (bi, lambda) in tracked.iter().enumerate() {
                let Some(k) = nominal.iter().position(|n| (n - lambda).abs() < 1e-9) else {
                    continue;
                };
                let c = 1 + 2 * di + bi;
                s16.push(Series {
                    label: format!(
                        "{lambda} m, {}, {}×{:.0e}",
                        design_label(*d),
                        m.iterations,
                        m.passes_per_iteration
                    ),
                    points: m
                        .passes
                        .iter()
                        .zip(&m.levels_db)
                        .map(|(n, l)| (*n, l[k]))
                        .collect(),
                    colour: c,
                });
                s16.push(Series {
                    label: format!("{lambda} m, {}, one step", design_label(*d)),
                    points: vec![
                        (0.0, m.levels_db.first().map_or(f64::NAN, |l| l[k])),
                        (data.passes, one_step.get(k).copied().unwrap_or(f64::NAN)),
                    ],
                    colour: c,
                });
            }
            if let Some(last) = m.levels_db.last() {
                s17.push(Series {
                    label: format!(
                        "{}, {}×{:.0e}",
                        design_label(*d),
                        m.iterations,
                        m.passes_per_iteration
                    ),
                    points: band_points(last),
                    colour: 1 + 2 * di,
                });
            }
            s17.push(Series {
                label: format!("{}, one step 2e5", design_label(*d)),
                points: band_points(one_step),
                colour: 2 + 2 * di,
            });
        }
        if !s16.is_empty() {
            e16.push(Panel {
                caption: format!("{} {}", PANEL_LETTERS[i], pads_caption(*pads)),
                x_axis: XAxis::Linear,
                x_desc: "Wheel passages".into(),
                y_desc: "Band roughness level (dB re 1 µm)".into(),
                series: s16,
                markers: vec![],
                y_floor: None,
                legend: LegendCorner::UpperRight,
                overlay: Default::default(),
            });
            let mut with_initial = vec![Series {
                label: "initial roughness".into(),
                points: band_points(&data.initial_levels_db),
                colour: 0,
            }];
            with_initial.extend(s17);
            e17.push(Panel {
                caption: format!("{} {}", PANEL_LETTERS[i], pads_caption(*pads)),
                x_axis: XAxis::Wavelength,
                x_desc: WAVELENGTH_DESC.into(),
                y_desc: "Roughness level (dB re 1 µm)".into(),
                series: with_initial,
                markers: vec![],
                y_floor: Some(-30.0),
                legend: LegendCorner::UpperRight,
                overlay: Default::default(),
            });
        }
    }
    figs.push(Figure {
        name: "fig16_evolution_bands".into(),
        title: format!("Beyond the paper — mixed traffic: band level vs passages, multi-iteration evolution vs the single-step extrapolation ({ens})"),
        panels: e16,
    });
    figs.push(Figure {
        name: "fig17_evolution_spectra".into(),
        title: format!("Beyond the paper — mixed traffic roughness after 2e5 passages: evolution vs single step ({ens})"),
        panels: e17,
    });
    figs
}

/// Fig. 18: the track decay rates of every design.
fn fig18_decay(data: &PaperData) -> Vec<Figure> {
    let mut figs = Vec::new();
    let decay_panels: Vec<Panel> = Pads::ALL
        .iter()
        .enumerate()
        .filter_map(|(k, p)| {
            let cases: Vec<_> = data.decay.iter().filter(|c| c.pads == p.name()).collect();
            if cases.is_empty() {
                return None;
            }
            let mut series: Vec<Series> = cases
                .iter()
                .enumerate()
                .map(|(i, c)| Series {
                    label: c.damper.replace('_', " "),
                    points: c
                        .band_centre_hz
                        .iter()
                        .zip(&c.decay_rate_db_per_m)
                        .map(|(f, v)| (f.log10(), *v))
                        .collect(),
                    colour: i,
                })
                .collect();
            for c in &cases {
                if let Some(inf) = &c.infinite_track_db_per_m {
                    series.push(Series {
                        label: "none, infinite-track route".into(),
                        points: c
                            .band_centre_hz
                            .iter()
                            .zip(inf)
                            .map(|(f, v)| (f.log10(), *v))
                            .collect(),
                        colour: 7,
                    });
                }
            }
            Some(Panel {
                caption: format!("({}) {} pads", ["a", "b"][k.min(1)], p.name()),
                x_axis: XAxis::LogFrequency,
                x_desc: "Frequency (Hz), one-third-octave bands".into(),
                y_desc: "Decay rate (dB/m)".into(),
                series,
                markers: vec![],
                y_floor: None,
                legend: LegendCorner::UpperLeft,
                overlay: Default::default(),
            })
        })
        .collect();
    figs.push(Figure {
        name: "fig18_decay_rates".into(),
        title: "Beyond the paper — vertical track decay rate (EN 15461 summation) of every damper design".into(),
        panels: decay_panels,
    });
    figs
}

/// Builds every figure from `data`, draws it and writes its JSON; returns the file names.
pub fn write_all(dir: &Path, data: &PaperData) -> Result<Vec<String>, ReportError> {
    let nominal = data.band_nominal_m.clone();
    let ens = format!("mean of {} roughness seeds", data.seeds.len());
    let first = data.seeds.first().copied().unwrap_or(1);
    let figs = [
        fig05_elastomer(data),
        fig06_receptance(data),
        fig07_08_forces(data, &ens),
        fig10_growth_undamped(data, &ens),
        fig11_growth_freight_dampers(data),
        fig12_roughness_freight(data, &ens),
        fig13_bay_profile(data, first),
        fig14_15_mixed(data, &ens),
        evolution_16_17(data, &nominal, &ens),
        fig18_decay(data),
    ]
    .concat();

    let mut files = Vec::new();
    for f in &figs {
        if f.panels.is_empty() {
            continue;
        }
        files.extend(write_figure(dir, f, &nominal)?);
    }
    write_json(dir, "paper_data.json", data)?;
    files.push("paper_data.json".into());
    Ok(files)
}
