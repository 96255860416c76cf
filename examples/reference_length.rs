//! The 2D non-steady model's reference length L against Kalker's exact 3D theory: the wear's
//! response to a harmonic load (gain and phase) at the corrugation band centres under the 3D
//! march, the 2D march for L over 3–40 mm, quasi-steady Carter and the default (`linear_3d`),
//! and, for each L, the 2D model's residual against 3D; the best L over the bands and per
//! band. Writes `docs/contact-model/reference-length.json` and `.svg` (docs/model.md §7.6).
//!
//! `cargo run --release --example reference_length [OUT_DIR]` (default `docs/contact-model`).
//! The case is the one of §7.5–7.6: 75 kN, 22.2 m/s, R = 0.46 m, ε = 5 % (the linear response:
//! at 0.25 mm the 3D march is linear in ε only from about 1 %, §7.6), every other contact
//! parameter its default (2D: 0.25 mm × 8 shifted grids; 3D: 0.25 mm × 8 staggered rows,
//! elliptic pressure across the width, 8 shifted grids).
//!
//! The residual of one L is the root mean square over the bands of the complex error
//! |H_2D − H_3D| (H = gain·e^{iφ}), relative to the root mean square of |H_3D| over the same
//! bands: it counts a gain and a phase error alike (10 % of gain ≈ 5.7° of phase), needs no
//! phase unwrapping, and does not blow up in the 3D response's 31.5–40 mm dip (a per-band
//! relative error would be decided there).
//!
//! The 3D marches take most of the time (≈ 20 CPU-min): with `REUSE_3D=FILE` the 3D rows are
//! read from an earlier output of this example instead (its `kalker_3d`, same case), so
//! changing the residual or the sweep costs seconds.

use std::io::Write;

use num_complex::Complex64;
use rayon::prelude::*;
use serde_json::json;

use railwear::chart::{Figure, LegendCorner, Marker, Panel, Series, XAxis, render_svg};
use railwear::physics::bands::{corrugation_bands, nominal_centres_m};
use railwear::physics::transient::strip_reference_length_m;
use railwear::physics::wear::{TangentialModel, WearParams};
use railwear::physics::wear_response::{HarmonicLoad, harmonic_wear_response_at};

/// Reference lengths tried, m: 24 values, logarithmic from 3 mm to 40 mm.
fn lengths_m() -> Vec<f64> {
    let n = 24;
    (0..n)
        .map(|k| 3e-3 * (40.0f64 / 3.0).powf(k as f64 / (n - 1) as f64))
        .collect()
}

fn response(
    model: TangentialModel,
    reference_length_m: Option<f64>,
    wavelength_m: f64,
) -> Complex64 {
    let w = WearParams {
        reference_length_m,
        ..WearParams::default()
    };
    let r = harmonic_wear_response_at(
        &w,
        model,
        &HarmonicLoad::documented_case(wavelength_m, 0.05),
    );
    Complex64::from_polar(r.gain, r.phase_deg.to_radians())
}

fn residual(h: &[Complex64], reference: &[Complex64]) -> f64 {
    let error: f64 = h
        .iter()
        .zip(reference)
        .map(|(a, b)| (a - b).norm_sqr())
        .sum();
    let scale: f64 = reference.iter().map(|b| b.norm_sqr()).sum();
    (error / scale).sqrt()
}

/// The 3D rows of an earlier output (`REUSE_3D`), if they are at these wavelengths.
fn reused_3d(file: &str, waves: &[f64]) -> Option<Vec<Complex64>> {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(file).ok()?).ok()?;
    let rows = v["kalker_3d"].as_array()?;
    if rows.len() != waves.len() {
        return None;
    }
    rows.iter()
        .zip(waves)
        .map(|(r, l)| -> Option<Complex64> {
            let wavelength = r["wavelength_m"].as_f64()?;
            if (wavelength - l).abs() > 1e-12 {
                return None;
            }
            let (gain, phase) = (r["gain"].as_f64()?, r["phase_deg"].as_f64()?);
            Some(Complex64::from_polar(gain, phase.to_radians()))
        })
        .collect()
}

fn phase_deg(h: Complex64) -> f64 {
    h.arg().to_degrees()
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/contact-model".into());
    let centres = nominal_centres_m();
    let waves: Vec<f64> = corrugation_bands().map(|b| centres[b]).collect();
    let reuse = std::env::var("REUSE_3D").ok();
    let h3: Vec<Complex64> = match reuse.as_deref().map(|f| (f, reused_3d(f, &waves))) {
        Some((_, Some(h))) => h,
        Some((f, None)) => {
            eprintln!("reference_length: {f} has no 3D rows at these wavelengths");
            std::process::exit(1)
        }
        None => {
            eprintln!("3D march at {} band centres …", waves.len());
            waves
                .par_iter()
                .map(|&l| response(TangentialModel::Kalker3d, None, l))
                .collect()
        }
    };
    let qs: Vec<Complex64> = waves
        .iter()
        .map(|&l| response(TangentialModel::QuasiSteady, None, l))
        .collect();
    let def: Vec<Complex64> = waves
        .iter()
        .map(|&l| response(TangentialModel::Linear3d, None, l))
        .collect();
    let h2_default: Vec<Complex64> = waves
        .par_iter()
        .map(|&l| response(TangentialModel::NonSteady, None, l))
        .collect();
    let w = WearParams::default();
    let default_l = strip_reference_length_m(w.contact_width_m, w.poisson);
    eprintln!("2D march for {} reference lengths …", lengths_m().len());
    let h2: Vec<Vec<Complex64>> = lengths_m()
        .par_iter()
        .map(|&len| {
            waves
                .iter()
                .map(|&l| response(TangentialModel::NonSteady, Some(len), l))
                .collect()
        })
        .collect();
    let residuals: Vec<f64> = h2.iter().map(|h| residual(h, &h3)).collect();
    let best = residuals
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |(i, _)| i);
    let lengths = lengths_m();
    // Per band: the L whose 2D response is nearest the 3D one, and how near.
    let per_band: Vec<_> = waves
        .iter()
        .enumerate()
        .map(|(b, &l)| {
            let (i, e) = h2
                .iter()
                .map(|h| (h[b] - h3[b]).norm() / h3[b].norm())
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap_or((0, f64::NAN));
            json!({"wavelength_m": l, "best_reference_length_m": lengths[i], "relative_error": e})
        })
        .collect();
    let row = |h: &[Complex64]| -> Vec<serde_json::Value> {
        h.iter()
            .zip(&waves)
            .map(|(h, l)| json!({"wavelength_m": l, "gain": h.norm(), "phase_deg": phase_deg(*h)}))
            .collect()
    };
    let worst_phase = |h: &[Complex64]| -> f64 {
        h.iter()
            .zip(&h3)
            .map(|(a, b)| phase_deg(a / b).abs())
            .fold(0.0, f64::max)
    };
    let worst_gain = |h: &[Complex64]| -> f64 {
        h.iter()
            .zip(&h3)
            .map(|(a, b)| (a.norm() / b.norm() - 1.0).abs())
            .fold(0.0, f64::max)
    };
    let report = json!({
        "generated_by": "cargo run --release --example reference_length",
        "case": {"mean_load_n": 75e3, "speed_m_s": 22.2, "radius_m": 0.46, "load_fluctuation": 0.05,
                 "wear": "WearParams::default() (2D 0.25 mm x 8 grids; 3D 0.25 mm x 8 staggered rows, elliptic, 8 grids)"},
        "residual": "rms over the bands of |H_2D - H_3D| over rms over the bands of |H_3D|",
        "kalker_3d": row(&h3),
        "quasi_steady": row(&qs),
        "linear_3d_default": row(&def),
        "non_steady_2d_default_l": {"reference_length_m": default_l, "rows": row(&h2_default),
            "residual": residual(&h2_default, &h3), "worst_phase_deg": worst_phase(&h2_default),
            "worst_gain_error": worst_gain(&h2_default)},
        "best": {"reference_length_m": lengths[best], "residual": residuals[best], "rows": row(&h2[best]),
            "worst_phase_deg": worst_phase(&h2[best]), "worst_gain_error": worst_gain(&h2[best])},
        "residual_carter": residual(&qs, &h3),
        "residual_linear_3d": residual(&def, &h3),
        "sweep": lengths.iter().zip(&residuals).zip(&h2).map(|((l, r), h)| json!({"reference_length_m": l, "residual": r,
            "worst_phase_deg": worst_phase(h), "worst_gain_error": worst_gain(h), "rows": row(h)})).collect::<Vec<_>>(),
        "per_band": per_band,
    });
    let dir = std::path::Path::new(&out);
    if let Err(e) = std::fs::create_dir_all(dir) {
        eprintln!("reference_length: cannot create {out}: {e}");
        std::process::exit(1);
    }
    let text = serde_json::to_string_pretty(&report).unwrap_or_default() + "\n";
    write(&dir.join("reference-length.json"), &text);
    let svg = render_svg(
        &figure(
            &waves,
            &h3,
            &qs,
            &def,
            &h2_default,
            &h2[best],
            default_l,
            lengths[best],
            &lengths,
            &residuals,
        ),
        &nominal_centres_m(),
        420,
        360,
    )
    .unwrap_or_else(|e| {
        eprintln!("reference_length: chart: {e}");
        std::process::exit(1)
    });
    write(&dir.join("reference-length.svg"), &svg);
    println!(
        "best L {:.2} mm: residual {:.3} (default L {:.2} mm: {:.3}; Carter {:.3}; linear_3d {:.3})",
        lengths[best] * 1e3,
        residuals[best],
        default_l * 1e3,
        residual(&h2_default, &h3),
        residual(&qs, &h3),
        residual(&def, &h3)
    );
}

fn write(path: &std::path::Path, text: &str) {
    let ok = std::fs::File::create(path).and_then(|mut f| f.write_all(text.as_bytes()));
    if let Err(e) = ok {
        eprintln!("reference_length: cannot write {}: {e}", path.display());
        std::process::exit(1);
    }
}

#[allow(clippy::too_many_arguments)]
fn figure(
    waves: &[f64],
    h3: &[Complex64],
    qs: &[Complex64],
    def: &[Complex64],
    h2_default: &[Complex64],
    h2_best: &[Complex64],
    default_l: f64,
    best_l: f64,
    lengths: &[f64],
    residuals: &[f64],
) -> Figure {
    let pos = |l: f64| railwear::chart::wavelength_position(l);
    // Phases drawn continuous along the wavelengths (each point within 180° of the last).
    let unwrapped = |h: &[Complex64]| -> Vec<f64> {
        let mut out: Vec<f64> = Vec::with_capacity(h.len());
        for z in h {
            let mut p = phase_deg(*z);
            if let Some(last) = out.last() {
                p += 360.0 * ((last - p) / 360.0).round();
            }
            out.push(p);
        }
        out
    };
    let curves = |f: &dyn Fn(&[Complex64]) -> Vec<f64>| -> Vec<Series> {
        [
            ("3D (Kalker, exact)", h3, 0),
            ("2D, default L", h2_default, 1),
            ("2D, best L", h2_best, 2),
            ("quasi-steady Carter", qs, 3),
            ("default (linear_3d)", def, 4),
        ]
        .iter()
        .map(|(label, h, c)| Series {
            label: (*label).into(),
            points: waves.iter().zip(f(h)).map(|(l, y)| (pos(*l), y)).collect(),
            colour: *c,
        })
        .collect()
    };
    let panel =
        |caption: &str, x_axis, x_desc: &str, y_desc: &str, series, markers, legend| Panel {
            caption: caption.into(),
            x_axis,
            x_desc: x_desc.into(),
            y_desc: y_desc.into(),
            series,
            markers,
            overlay: Default::default(),
            y_floor: None,
            legend,
        };
    Figure {
        name: "reference-length".into(),
        title: "2D reference length L against the 3D contact (75 kN, 22.2 m/s, ε = 5 %)".into(),
        panels: vec![
            panel(
                "(a) gain",
                XAxis::Wavelength,
                "Wavelength (m)",
                "Wear gain (relative wear / relative load)",
                curves(&|h| h.iter().map(|z| z.norm()).collect()),
                vec![],
                LegendCorner::UpperLeft,
            ),
            panel(
                "(b) phase",
                XAxis::Wavelength,
                "Wavelength (m)",
                "Phase (°), drawn continuous",
                curves(&unwrapped),
                vec![],
                LegendCorner::UpperLeft,
            ),
            panel(
                "(c) 2D residual against 3D",
                XAxis::Log10,
                "Reference length L (m)",
                "rms |H_2D − H_3D| / |H_3D|",
                vec![Series {
                    label: "2D march".into(),
                    points: lengths
                        .iter()
                        .zip(residuals)
                        .map(|(l, r)| (l.log10(), *r))
                        .collect(),
                    colour: 1,
                }],
                vec![
                    Marker {
                        x: default_l.log10(),
                        label: format!("default {:.1} mm", default_l * 1e3),
                        colour: 1,
                    },
                    Marker {
                        x: best_l.log10(),
                        label: format!("best {:.1} mm", best_l * 1e3),
                        colour: 2,
                    },
                ],
                LegendCorner::LowerLeft,
            ),
        ],
    }
}
