//! `REPORT.md`: the paper's claims against this model's numbers, the parameter choices, the
//! run time and the machine.

use std::fmt::Write as _;
use std::path::Path;

use super::ReportError;
use super::compute::{MIX, PaperData, TrackCase, TrainCase};
use crate::chart::wavelength_position;
use crate::physics::damper::DamperDesign;
use crate::physics::track::Pads;
use crate::physics::vehicle::TrainKind;

/// Verdict of one claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The model agrees.
    Agree,
    /// The model agrees in part.
    Partly,
    /// The model disagrees.
    Disagree,
    /// Not computed in this run (quick mode).
    NotRun,
}

impl Verdict {
    fn text(self) -> &'static str {
        match self {
            Verdict::Agree => "agree",
            Verdict::Partly => "partly",
            Verdict::Disagree => "disagree",
            Verdict::NotRun => "not run",
        }
    }
}

/// One row of the claim table.
struct Claim {
    source: &'static str,
    paper: &'static str,
    model: String,
    verdict: Verdict,
    reason: String,
}

fn not_run(source: &'static str, paper: &'static str) -> Claim {
    Claim {
        source,
        paper,
        model: "—".into(),
        verdict: Verdict::NotRun,
        reason: "case not computed in --quick mode".into(),
    }
}

fn band_of(lambda_m: f64) -> usize {
    wavelength_position(lambda_m).round().clamp(0.0, 19.0) as usize
}

fn argmax(v: &[f64]) -> usize {
    v.iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |(bi, bv), (i, x)| {
            if *x > bv { (i, *x) } else { (bi, bv) }
        })
        .0
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

/// Power-weighted mean band position of a level spectrum (lower = longer wavelengths).
fn centroid(levels_db: &[f64]) -> f64 {
    let (mut s, mut w) = (0.0, 0.0);
    for (i, l) in levels_db.iter().enumerate() {
        let p = 10f64.powf(l / 10.0);
        s += p * i as f64;
        w += p;
    }
    if w > 0.0 { s / w } else { f64::NAN }
}

/// The most prominent local minimum of `db` between `lo` and `hi` Hz: (frequency, prominence),
/// prominence = highest level in the 100 Hz below minus the minimum.
fn antiresonance(f: &[f64], db: &[f64], lo: f64, hi: f64) -> Option<(f64, f64)> {
    let mut best: Option<(f64, f64)> = None;
    for i in 1..db.len().saturating_sub(1) {
        if f[i] < lo || f[i] > hi || !(db[i] < db[i - 1] && db[i] <= db[i + 1]) {
            continue;
        }
        let peak = (0..i)
            .filter(|&j| f[j] >= f[i] - 100.0)
            .map(|j| db[j])
            .fold(f64::NEG_INFINITY, f64::max);
        let p = peak - db[i];
        if best.is_none_or(|b| p > b.1) {
            best = Some((f[i], p));
        }
    }
    best
}

/// Bands (as a "from–to m" range) where the level grew by more than `db` dB.
fn grown_range(nominal: &[f64], initial: &[f64], fin: &[f64], db: f64) -> String {
    let idx: Vec<usize> = (0..fin.len())
        .filter(|&i| fin[i] - initial[i] > db)
        .collect();
    match (idx.first(), idx.last()) {
        (Some(a), Some(b)) => format!("{}–{} m", nominal[*b], nominal[*a]),
        _ => "none".into(),
    }
}

fn tc(d: &PaperData, p: Pads, dd: DamperDesign, k: TrainKind) -> Option<(&TrackCase, &TrainCase)> {
    d.track(p, dd).and_then(|t| t.train(k).map(|c| (t, c)))
}

/// (pads, train, peak force reduction dB, reduction in the undamped pinned–pinned band dB).
type PeakRow = (Pads, TrainKind, f64, f64);

fn claims(d: &PaperData) -> Vec<Claim> {
    let nominal = &d.band_nominal_m;
    let mut out = Vec::new();
    // §2.2 / Fig. 5
    let f5 = &d.fig5;
    let in_range: Vec<usize> = (0..f5.frequency_hz.len())
        .filter(|&i| (100.0..=3000.0).contains(&f5.frequency_hz[i]))
        .collect();
    let lf: Vec<f64> = in_range.iter().map(|&i| f5.loss_factor[i]).collect();
    let (lmin, lmax) = (lf.iter().copied().fold(f64::INFINITY, f64::min), max(&lf));
    out.push(Claim {
        source: "§2.2, Fig. 5",
        paper: "Two Maxwell elements give a loss factor roughly constant (nominal 0.34) from 100 to 3000 Hz",
        model: format!("Im k*/k_d = {lmin:.2}–{lmax:.2} over 100–3000 Hz"),
        verdict: if lmin > 0.25 && lmax < 0.42 { Verdict::Agree } else { Verdict::Partly },
        reason: "the canonical elastomer is a least-squares fit to this description (MODEL.md §2)".into(),
    });
    if let (Some(&a), Some(&b)) = (in_range.first(), in_range.last()) {
        let ratio = f5.stiffness_ratio[b] / f5.stiffness_ratio[a];
        out.push(Claim {
            source: "§2.2, Fig. 5",
            paper: "Stiffness rises with frequency by a factor of about two over 100–3000 Hz",
            model: format!(
                "Re k*/k_d {:.2} → {:.2} (×{ratio:.2})",
                f5.stiffness_ratio[a], f5.stiffness_ratio[b]
            ),
            verdict: if (1.5..2.5).contains(&ratio) {
                Verdict::Agree
            } else {
                Verdict::Partly
            },
            reason: "×1.8 relative to the 100 Hz value; ×2 relative to k_d".into(),
        });
    }
    // §2.3 receptance
    let pp = |p: Pads, dd: DamperDesign| {
        d.track(p, dd)
            .map(|t| (t.pinned_pinned_hz, t.pinned_pinned_db))
    };
    if let (Some(s), Some(h)) = (
        pp(Pads::Soft, DamperDesign::None),
        pp(Pads::Stiff, DamperDesign::None),
    ) {
        out.push(Claim {
            source: "§2.3, Fig. 6",
            paper: "Without dampers the pinned–pinned antiresonance above a sleeper is just over 1000 Hz",
            model: format!("{:.0} Hz soft, {:.0} Hz stiff", s.0, h.0),
            verdict: if s.0 > 1000.0 && h.0 > 1000.0 && s.0 < 1250.0 && h.0 < 1250.0 { Verdict::Agree } else { Verdict::Partly },
            reason: "same track parameters as the paper; 4 Timoshenko elements per bay".into(),
        });
        out.push(Claim {
            source: "§2.3, Fig. 6",
            paper: "The antiresonance is stronger with the stiffer pads",
            model: format!(
                "level at the dip {:.1} dB soft, {:.1} dB stiff re 1 m/N",
                s.1, h.1
            ),
            verdict: if h.1 < s.1 {
                Verdict::Agree
            } else {
                Verdict::Disagree
            },
            reason: "stiff pads hold the rail closer to a node at the sleeper".into(),
        });
    }
    let mut lower = (0, 0);
    let mut shallower = (0, 0);
    let mut detail = Vec::new();
    for p in Pads::ALL {
        let Some(base) = pp(p, DamperDesign::None) else {
            continue;
        };
        for dd in &DamperDesign::ALL[1..] {
            if let Some(x) = pp(p, *dd) {
                lower.1 += 1;
                shallower.1 += 1;
                if x.0 < base.0 {
                    lower.0 += 1;
                }
                if x.1 > base.1 {
                    shallower.0 += 1;
                }
                detail.push(format!(
                    "{} {}: {:.0} Hz, {:+.1} dB",
                    p.name(),
                    dd.name(),
                    x.0,
                    x.1 - base.1
                ));
            }
        }
    }
    let v = |c: (usize, usize)| {
        if c.1 == 0 {
            Verdict::NotRun
        } else if c.0 == c.1 {
            Verdict::Agree
        } else if c.0 > 0 {
            Verdict::Partly
        } else {
            Verdict::Disagree
        }
    };
    out.push(Claim {
        source: "§2.3, Fig. 6",
        paper: "Every damper shifts the pinned–pinned antiresonance to a lower frequency",
        model: format!(
            "{}/{} cases lower ({})",
            lower.0,
            lower.1,
            detail.join("; ")
        ),
        verdict: v(lower),
        reason: "added mass per bay lowers the rail's bending resonance between sleepers".into(),
    });
    out.push(Claim {
        source: "§2.3, Fig. 6",
        paper: "The depth of the antiresonance is reduced",
        model: format!(
            "{}/{} cases with a higher level at the dip (dB change above)",
            shallower.0, shallower.1
        ),
        verdict: v(shallower),
        reason: "the elastomer dissipates energy at the dip".into(),
    });
    match (
        d.track(Pads::Soft, DamperDesign::DiscreteBeam),
        d.track(Pads::Soft, DamperDesign::LumpedMass),
    ) {
        (Some(t), Some(l)) => {
            let a = antiresonance(&t.frequency_hz, &t.receptance_db, 1500.0, 2100.0);
            let b = antiresonance(&l.frequency_hz, &l.receptance_db, 1500.0, 2100.0);
            let text = |x: Option<(f64, f64)>| {
                x.map_or("none".to_string(), |(f, p)| {
                    format!("{f:.0} Hz ({p:.1} dB)")
                })
            };
            let ok = a.is_some_and(|(f, p)| f < 2000.0 && p > 0.5);
            out.push(Claim {
                source: "§2.3, Fig. 6",
                paper: "The discrete beam damper adds an antiresonance just below 2000 Hz",
                model: format!("soft pads, 1500–2100 Hz: discrete beam {}, lumped mass {}", text(a), text(b)),
                verdict: if ok { Verdict::Agree } else { Verdict::Partly },
                reason: "from the damper beam's first free bending mode (EI = 1.4e5 N m², a **choice** made for this)".into(),
            });
        }
        _ => out.push(not_run(
            "§2.3, Fig. 6",
            "The discrete beam damper adds an antiresonance just below 2000 Hz",
        )),
    }
    // §3 forces
    let mut reduced = (0, 0);
    let mut peaks = Vec::new();
    let mut shifted = (0, 0);
    for p in Pads::ALL {
        for k in TrainKind::ALL {
            let (Some((_, n)), Some((_, l))) = (
                tc(d, p, DamperDesign::None, k),
                tc(d, p, DamperDesign::LumpedMass, k),
            ) else {
                continue;
            };
            let b = band_of(n.pinned_pinned_wavelength_m);
            reduced.1 += 1;
            if l.force_leading_db[b] < n.force_leading_db[b] {
                reduced.0 += 1;
            }
            peaks.push((
                p,
                k,
                max(&n.force_leading_db) - max(&l.force_leading_db),
                n.force_leading_db[b] - l.force_leading_db[b],
            ));
            shifted.1 += 1;
            if centroid(&l.force_leading_db) < centroid(&n.force_leading_db) {
                shifted.0 += 1;
            }
        }
    }
    let list = |f: &dyn Fn(&PeakRow) -> f64| {
        peaks
            .iter()
            .map(|x| format!("{} {} {:.1}", x.0.name(), x.1.name(), f(x)))
            .collect::<Vec<_>>()
            .join("; ")
    };
    out.push(Claim {
        source: "§3, Figs. 7–8",
        paper: "Dampers reduce the force in the band of the undamped pinned–pinned wavelength",
        model: format!(
            "lumped mass: {}/{} cases lower; reduction dB: {}",
            reduced.0,
            reduced.1,
            list(&|x| x.3)
        ),
        verdict: v(reduced),
        reason: "follows the shallower, lower pinned–pinned dip".into(),
    });
    let in_2_3 = peaks.iter().filter(|x| (1.5..=3.5).contains(&x.2)).count();
    out.push(Claim {
        source: "§3, Figs. 7–8",
        paper: "The peak dynamic force falls by 2–3 dB for all train types",
        model: format!("peak reduction dB (lumped mass): {}", list(&|x| x.2)),
        verdict: if peaks.is_empty() { Verdict::NotRun } else if in_2_3 == peaks.len() { Verdict::Agree } else if in_2_3 > 0 || peaks.iter().all(|x| x.2 > 0.0) { Verdict::Partly } else { Verdict::Disagree },
        reason: "the absorber splits the dip: its lower branch (≈ 600–800 Hz here) raises the force at longer wavelengths, where the initial roughness (ISO 3095 − 5 dB, not the paper's unpublished measured spectrum) is largest, so the peak band barely falls".into(),
    });
    out.push(Claim {
        source: "§3, Figs. 7–8",
        paper: "Dampers shift the force spectrum to longer wavelengths",
        model: format!(
            "power-weighted centroid moves to longer wavelengths in {}/{} cases",
            shifted.0, shifted.1
        ),
        verdict: v(shifted),
        reason: "the pinned–pinned wavelength V/f_pp lengthens as f_pp drops".into(),
    });
    if let (Some(s0), Some(s1), Some(h0), Some(h1)) = (
        pp(Pads::Soft, DamperDesign::None),
        pp(Pads::Soft, DamperDesign::LumpedMass),
        pp(Pads::Stiff, DamperDesign::None),
        pp(Pads::Stiff, DamperDesign::LumpedMass),
    ) {
        let (ds, dh) = (s0.0 - s1.0, h0.0 - h1.0);
        out.push(Claim {
            source: "§3",
            paper: "The effect on the pinned–pinned frequency is bigger with stiff pads",
            model: format!("lumped mass lowers f_pp by {ds:.0} Hz soft, {dh:.0} Hz stiff"),
            verdict: if dh > ds {
                Verdict::Agree
            } else {
                Verdict::Disagree
            },
            reason: if dh > ds {
                "the stiff-pad dip is a sharper, more mode-like feature".into()
            } else {
                "with the canonical absorber the split of the dip is similar on both pads".into()
            },
        });
    }
    let designs: Vec<&TrainCase> = DamperDesign::ALL[1..]
        .iter()
        .filter_map(|dd| tc(d, Pads::Soft, *dd, TrainKind::Freight).map(|x| x.1))
        .collect();
    if designs.len() == 3 {
        let spread = (band_of(0.1)..=band_of(0.01))
            .map(|b| {
                let vals: Vec<f64> = designs.iter().map(|c| c.force_leading_db[b]).collect();
                max(&vals) - vals.iter().copied().fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        out.push(Claim {
            source: "§3, Fig. 7a",
            paper: "For freight the force spectra are similar for all three damper designs",
            model: format!("soft pads: largest spread between designs {spread:.1} dB (0.1–0.01 m bands)"),
            verdict: if spread < 3.0 { Verdict::Agree } else if spread < 6.0 { Verdict::Partly } else { Verdict::Disagree },
            reason: if spread < 3.0 {
                "all three add ≈ 18 kg per bay through the same elastomer".into()
            } else {
                "the three designs move f_pp to different frequencies here (see the table below), so their dips act in different bands; the paper gives no damper constants (ours are **choice**)".into()
            },
        });
    } else {
        out.push(not_run(
            "§3, Fig. 7a",
            "For freight the force spectra are similar for all three damper designs",
        ));
    }
    if let Some((_, n)) = tc(d, Pads::Soft, DamperDesign::None, TrainKind::Freight) {
        let drop = max(&n.force_leading_db) - n.force_leading_db[band_of(0.005)];
        out.push(Claim {
            source: "§3",
            paper: "Forces at short wavelengths are low (contact patch filter)",
            model: format!("freight, soft: 0.005 m band {drop:.0} dB below the peak band"),
            verdict: if drop > 15.0 {
                Verdict::Agree
            } else {
                Verdict::Partly
            },
            reason: "Hertz contact filter 2J₁(ka₀)/(ka₀) over the static contact length".into(),
        });
    }
    // §4 wavelengths
    let mut wl = Vec::new();
    for (k, paper) in [
        (TrainKind::Freight, 0.026),
        (TrainKind::Regional, 0.034),
        (TrainKind::Ice, 0.042),
    ] {
        let s = tc(d, Pads::Soft, DamperDesign::None, k).map(|x| x.1.pinned_pinned_wavelength_m);
        let h = tc(d, Pads::Stiff, DamperDesign::None, k).map(|x| x.1.pinned_pinned_wavelength_m);
        if let (Some(s), Some(h)) = (s, h) {
            wl.push((k, paper, s, h));
        }
    }
    if !wl.is_empty() {
        let worst = wl
            .iter()
            .map(|x| ((x.2 / x.1) - 1.0).abs().max((x.3 / x.1 - 1.0).abs()))
            .fold(0.0, f64::max);
        out.push(Claim {
            source: "§4",
            paper: "Pinned–pinned wavelengths 0.026 m (freight), 0.034 m (regional), 0.042 m (ICE)",
            model: wl.iter().map(|x| format!("{} {:.4}/{:.4} m (soft/stiff)", x.0.name(), x.2, x.3)).collect::<Vec<_>>().join("; "),
            verdict: if worst < 0.1 { Verdict::Agree } else if worst < 0.2 { Verdict::Partly } else { Verdict::Disagree },
            reason: format!("V/f_pp; largest deviation {:.0} % (the paper's values imply f_pp ≈ 1130 Hz freight, 1110 Hz regional, 1025 Hz ICE)", 100.0 * worst),
        });
    }
    // §5 growth
    let peak_growth = |p: Pads, dd: DamperDesign, k: TrainKind| {
        tc(d, p, dd, k).map(|x| {
            (
                max(&x.1.growth_rate_per_pass),
                argmax(&x.1.growth_rate_per_pass),
            )
        })
    };
    let mut higher = Vec::new();
    for k in TrainKind::ALL {
        if let (Some(s), Some(h)) = (
            peak_growth(Pads::Soft, DamperDesign::None, k),
            peak_growth(Pads::Stiff, DamperDesign::None, k),
        ) {
            higher.push((k, s, h));
        }
    }
    if higher.len() == 3 {
        let pattern_ok = higher.iter().all(|(k, s, h)| {
            if *k == TrainKind::Freight {
                h.0 <= s.0
            } else {
                h.0 > s.0
            }
        });
        let non_freight = higher
            .iter()
            .filter(|(k, s, h)| *k != TrainKind::Freight && h.0 > s.0)
            .count();
        out.push(Claim {
            source: "§5, Fig. 10",
            paper: "Peak growth rates are higher on stiff pads, except for freight",
            model: higher.iter().map(|(k, s, h)| format!("{} {:.2}/{:.2} e-6", k.name(), s.0 * 1e6, h.0 * 1e6)).collect::<Vec<_>>().join("; ") + " (soft/stiff)",
            verdict: if pattern_ok { Verdict::Agree } else if non_freight == 2 { Verdict::Partly } else { Verdict::Disagree },
            reason: "peak growth depends on where the force peak meets the initial spectrum and the wear filter".into(),
        });
        let peaks: Vec<String> = higher
            .iter()
            .map(|(k, s, h)| format!("{} {}/{} m", k.name(), nominal[s.1], nominal[h.1]))
            .collect();
        let progression = higher[0].1.1 >= higher[1].1.1
            && higher[1].1.1 >= higher[2].1.1
            && higher[0].1.1 > higher[2].1.1;
        out.push(Claim {
            source: "§5, Fig. 10",
            paper: "Growth peaks do not follow the pinned–pinned wavelength exactly (no clear progression to longer wavelengths with speed)",
            model: format!("peak growth bands (soft/stiff): {}", peaks.join("; ")),
            verdict: if progression { Verdict::Partly } else { Verdict::Agree },
            reason: if progression { "here the peaks do move to longer wavelengths with speed, as V/f_pp".into() } else { "wheel-spacing standing waves and the wear filter move the peaks".into() },
        });
    } else {
        out.push(not_run(
            "§5, Fig. 10",
            "Peak growth rates are higher on stiff pads, except for freight",
        ));
    }
    let mut red = (0, 0);
    let mut rd = Vec::new();
    let mut peaks_by_design = Vec::new();
    for p in Pads::ALL {
        let Some(base) = peak_growth(p, DamperDesign::None, TrainKind::Freight) else {
            continue;
        };
        for dd in &DamperDesign::ALL[1..] {
            if let Some(x) = peak_growth(p, *dd, TrainKind::Freight) {
                red.1 += 1;
                if x.0 < base.0 {
                    red.0 += 1;
                }
                rd.push(format!(
                    "{} {} {:.2} (at {} m)",
                    p.name(),
                    dd.name(),
                    x.0 * 1e6,
                    nominal[x.1]
                ));
                peaks_by_design.push((p, x.0));
            }
        }
        rd.push(format!(
            "{} none {:.2} (at {} m)",
            p.name(),
            base.0 * 1e6,
            nominal[base.1]
        ));
    }
    out.push(Claim {
        source: "§5, Fig. 11",
        paper: "Every damper design reduces the freight growth rate",
        model: format!(
            "{}/{} lower peak growth; peaks e-6/passage: {}",
            red.0,
            red.1,
            rd.join("; ")
        ),
        verdict: v(red),
        reason: "less dynamic force at the undamped pinned–pinned wavelength".into(),
    });
    for p in Pads::ALL {
        let v: Vec<f64> = peaks_by_design
            .iter()
            .filter(|x| x.0 == p)
            .map(|x| x.1)
            .collect();
        if v.len() == 3 {
            let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
            let spread = (max(&v) - lo) / max(&v).max(1e-30);
            out.push(Claim {
                source: "§5, Fig. 11",
                paper: "No damper design is significantly better than the others",
                model: format!(
                    "{}: peak growth of the three designs within {:.0} % of the largest",
                    p.name(),
                    100.0 * spread
                ),
                verdict: if spread < 0.3 {
                    Verdict::Agree
                } else {
                    Verdict::Partly
                },
                reason: "all three carry the same mass and elastomer per bay".into(),
            });
        }
    }
    for (p, paper_range, paper) in [
        (
            Pads::Soft,
            "0.063–0.016 m",
            "Freight without dampers: significant growth between 0.016 and 0.063 m (soft pads)",
        ),
        (
            Pads::Stiff,
            "0.04–0.0125 m",
            "Freight without dampers: significant growth between 0.0125 and 0.04 m (stiff pads)",
        ),
    ] {
        match tc(d, p, DamperDesign::None, TrainKind::Freight) {
            Some((_, n)) => {
                let r = grown_range(nominal, &d.initial_levels_db, &n.final_levels_db, 3.0);
                out.push(Claim {
                    source: "§5, Fig. 12",
                    paper,
                    model: format!("bands grown by > 3 dB after 2e5 passages: {r} (paper {paper_range})"),
                    verdict: if r == paper_range { Verdict::Agree } else if r != "none" { Verdict::Partly } else { Verdict::Disagree },
                    reason: "'significant' read as > 3 dB; the wear constant is 'somewhat arbitrary' (paper) so the extent scales with it".into(),
                });
            }
            None => out.push(not_run("§5, Fig. 12", paper)),
        }
    }
    let mut pk = Vec::new();
    for p in Pads::ALL {
        if let Some(x) = peak_growth(p, DamperDesign::None, TrainKind::Freight) {
            pk.push((p, nominal[x.1]));
        }
    }
    if !pk.is_empty() {
        let all = pk.iter().all(|x| (x.1 - 0.025).abs() < 1e-9);
        let near = pk.iter().all(|x| (0.02..=0.0315).contains(&x.1));
        out.push(Claim {
            source: "§5, Fig. 12",
            paper: "Peak growth for freight is in the 0.025 m band on both pads (the freight pinned–pinned wavelength)",
            model: pk.iter().map(|x| format!("{} {} m", x.0.name(), x.1)).collect::<Vec<_>>().join("; "),
            verdict: if all { Verdict::Agree } else if near { Verdict::Partly } else { Verdict::Disagree },
            reason: "V/f_pp for freight falls in the 0.025 m band here too".into(),
        });
    }
    if let (Some((_, n)), Some((_, db))) = (
        tc(d, Pads::Soft, DamperDesign::None, TrainKind::Freight),
        tc(
            d,
            Pads::Soft,
            DamperDesign::DiscreteBeam,
            TrainKind::Freight,
        ),
    ) {
        let b = band_of(n.pinned_pinned_wavelength_m);
        let g0 = n.final_levels_db[b] - d.initial_levels_db[b];
        let g1 = db.final_levels_db[b] - d.initial_levels_db[b];
        let (pn, pd) = (
            argmax(&n.growth_rate_per_pass),
            argmax(&db.growth_rate_per_pass),
        );
        let peak_lvl = |c: &TrainCase| {
            (0..c.final_levels_db.len())
                .map(|i| c.final_levels_db[i] - d.initial_levels_db[i])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        out.push(Claim {
            source: "§5, Figs. 12–13",
            paper: "With dampers the peak moves to longer wavelengths, the roughness does not grow significantly at the original pinned–pinned wavelength, and the peak level is lower",
            model: format!(
                "soft, freight: peak growth band {} m → {} m; growth at {} m {:.1} dB → {:.1} dB; largest growth {:.1} dB → {:.1} dB",
                nominal[pn], nominal[pd], nominal[b], g0, g1, peak_lvl(n), peak_lvl(db)
            ),
            verdict: if pd < pn && g1 < 3.0 && peak_lvl(db) < peak_lvl(n) { Verdict::Agree } else if g1 < g0 { Verdict::Partly } else { Verdict::Disagree },
            reason: "the shifted, damped dip leaves less force at the old wavelength".into(),
        });
    }
    // Mixed traffic
    let mut mixed_slower = Vec::new();
    let mut effect = Vec::new();
    for p in Pads::ALL {
        for dd in [DamperDesign::None, DamperDesign::LumpedMass] {
            let Some(m) = d.mixed(p, dd) else { continue };
            let single: Vec<f64> = TrainKind::ALL
                .iter()
                .filter_map(|k| peak_growth(p, dd, *k).map(|x| x.0))
                .collect();
            if single.len() == 3 {
                let lo = single.iter().copied().fold(f64::INFINITY, f64::min);
                mixed_slower.push((p, dd, max(&m.growth_rate_per_pass), lo));
            }
        }
        if let (Some(a), Some(b)) = (
            d.mixed(p, DamperDesign::None),
            d.mixed(p, DamperDesign::LumpedMass),
        ) {
            let mix_effect = max(&a.growth_rate_per_pass) - max(&b.growth_rate_per_pass);
            if let (Some(fa), Some(fb)) = (
                peak_growth(p, DamperDesign::None, TrainKind::Freight),
                peak_growth(p, DamperDesign::LumpedMass, TrainKind::Freight),
            ) {
                effect.push((p, mix_effect, fa.0 - fb.0));
            }
        }
    }
    if mixed_slower.is_empty() {
        out.push(not_run(
            "§5, Fig. 14",
            "Mixed traffic grows more slowly than any single train type",
        ));
    } else {
        let n_ok = mixed_slower.iter().filter(|x| x.2 < x.3).count();
        out.push(Claim {
            source: "§5, Fig. 14",
            paper: "The mixed-traffic growth rate is lower than the growth rates of the individual train types",
            model: mixed_slower.iter().map(|x| format!("{} {}: mixed peak {:.2}, lowest single-train peak {:.2} e-6", x.0.name(), x.1.name(), x.2 * 1e6, x.3 * 1e6)).collect::<Vec<_>>().join("; "),
            verdict: if n_ok == mixed_slower.len() { Verdict::Agree } else if n_ok > 0 { Verdict::Partly } else { Verdict::Disagree },
            reason: "each train's peak sits in a different band, so the share-weighted sum spreads the growth".into(),
        });
    }
    if !effect.is_empty() {
        let ok = effect.iter().filter(|x| x.1 < x.2).count();
        out.push(Claim {
            source: "§5, Fig. 14",
            paper: "The damper benefit is slightly smaller for mixed traffic than for a single train type",
            model: effect.iter().map(|x| format!("{}: peak growth reduction mixed {:.2}, freight {:.2} e-6", x.0.name(), x.1 * 1e6, x.2 * 1e6)).collect::<Vec<_>>().join("; "),
            verdict: if ok == effect.len() { Verdict::Agree } else if ok > 0 { Verdict::Partly } else { Verdict::Disagree },
            reason: "compared with freight, the paper's single-train reference".into(),
        });
    }
    out
}

/// The parameter choices that differ from or are absent in the paper.
const CHOICES: &[(&str, &str)] = &[
    (
        "Rail section",
        "UIC60 A = 7.687e-3 m², I = 3.055e-5 m⁴, κ = 0.4, E = 2.1e11 Pa, ν = 0.3, ρ = 7850 kg/m³ (paper: 'UIC60', no values)",
    ),
    (
        "Rail damping",
        "loss factor 0.02 as stiffness-proportional damping at 1 kHz (paper: none given)",
    ),
    (
        "Sleeper positions",
        "sleepers under rail nodes x = 0.6 j, j = 1…49; the clamped ends carry none",
    ),
    (
        "Elastomer",
        "k_d = 4.37e8 N/m, k₁ = 2.67e8 N/m, c₁ = 2.26e5 N s/m, k₂ = 2.60e8 N/m, c₂ = 2.08e4 N s/m per bay, a fit to the paper's description (its constants are not given; the paper's Fig. 5 is for 800 Hz tuning, ours 1050 Hz)",
    ),
    (
        "Maxwell formulation",
        "first order (internal displacement as a massless state) instead of the paper's 0.2 kg internal masses; MODEL.md shows both give the same receptance",
    ),
    (
        "Lumped damper",
        "18 kg per bay at mid-span (0.3 m from a sleeper), tuning ≈ 1030–1050 Hz",
    ),
    (
        "Discrete beam damper",
        "0.30 m beam, 18 kg, EI = 1.4e5 N m², κGA = 5.1e8 N, attached at 0.15 and 0.45 m through half the elastomer each",
    ),
    (
        "Continuous beam damper",
        "30 kg/m, EI = 2.7e4 N m², κGA = 2.6e8 N, attached at every rail node through a quarter of the per-bay elastomer",
    ),
    (
        "Modal basis",
        "first-order (state-space) basis with |λ| ≤ 2π·5 kHz (paper: modes up to 3 kHz), a 7 kHz real-mode reduction of the mass-carrying DOFs, plus a static residual correction of the discarded modes",
    ),
    (
        "Mesh artefact",
        "closed-form local static flexibility of a load inside an element added to the interpolated rail displacement (the paper does not mention the artefact)",
    ),
    (
        "Integrator",
        "fixed step of 0.5 mm of travel (1.2–1.7e-5 s at the paper's speeds; step halving changes every band < 0.1 dB); paper: variable-step routine",
    ),
    (
        "Run",
        "trailing wheel from 4.8 m to 18.0 m plus a 20 mm overrun; leading wheel one wheel spacing ahead; results over x ∈ [12, 18] m",
    ),
    (
        "Contact",
        "linear Hertz spring 1.4e9 N/m (paper); loss of contact allowed",
    ),
    (
        "Contact filter",
        "Ford & Thompson-type elliptical Hertz filter 2J₁(ka₀)/(ka₀) with the static semi-length, applied to the current profile, upsampled ×4 (to 0.125 mm) for the moving wheel (paper: 'Ref. [22]')",
    ),
    (
        "Initial roughness",
        "ISO 3095:2013 / TSI limit − 5 dB (the paper's measured site spectrum is not public), 30 leakage-free sines per band (wavenumbers whole multiples of 1/30 m), ChaCha seed 1",
    ),
    ("Profile sampling", "0.5 mm"),
    (
        "Band estimator",
        "middle 10 bays [12, 18] m, mean and linear trend removed, Hann-windowed FFT, power summed per one-third-octave band",
    ),
    (
        "Wear",
        "line contact of constant width 2b = 8 mm; Carter stick/slip with creepage 0.001 (paper) and μ = 0.3 (paper: not given); K = 2.5e-9 kg/(N m); quadrature sub-stepped to 0.125 mm",
    ),
    (
        "Wear application",
        "uniform (mean) wear over the window removed; the change faded in/out over 0.1 m at the window ends (raised cosine); one two-wheel passage scaled to 2e5 wheel passages (paper: same)",
    ),
    (
        "Mixed traffic",
        "wear per wheel passage combined by share 0.44/0.22/0.34 (paper: same)",
    ),
];

fn machine() -> String {
    let nproc = std::thread::available_parallelism().map_or(0, |n| n.get());
    let mut model = String::from("unknown CPU");
    if let Ok(text) = std::fs::read_to_string("/proc/cpuinfo")
        && let Some(line) = text.lines().find(|l| l.starts_with("model name"))
        && let Some((_, v)) = line.split_once(':')
    {
        model = v.trim().to_string();
    }
    let load = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|t| t.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "unknown".into());
    format!(
        "{nproc} logical CPUs available (nproc), {model}; 1-minute load average at the end of the run {load} (a shared machine: other builds ran at the same time)"
    )
}

/// Writes `dir/REPORT.md`; returns its file name.
pub fn write(
    dir: &Path,
    d: &PaperData,
    elapsed_s: f64,
    files: &[String],
) -> Result<String, ReportError> {
    let cl = claims(d);
    let count = |v: Verdict| cl.iter().filter(|c| c.verdict == v).count();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# railwear reproduction of Croft, Jones & Thompson (rail dampers and roughness growth)\n"
    );
    let _ = writeln!(
        s,
        "Generated by `railwear paper --out DIR{}` with the canonical parameters (MODEL.md). {}\n",
        if d.quick { " --quick" } else { "" },
        if d.quick {
            "**Quick mode**: soft pads carry the damper variants and three trains; stiff pads are freight-only for none/lumped mass; the evolution is 4 iterations on soft pads. Rows marked 'not run' need the full run."
        } else {
            "Full run: every case of the paper."
        }
    );
    let _ = writeln!(s, "## Summary\n");
    let _ = writeln!(
        s,
        "{} claims: **{} agree, {} partly, {} disagree**{}.\n",
        cl.len(),
        count(Verdict::Agree),
        count(Verdict::Partly),
        count(Verdict::Disagree),
        if count(Verdict::NotRun) > 0 {
            format!(", {} not run", count(Verdict::NotRun))
        } else {
            String::new()
        }
    );
    let _ = writeln!(
        s,
        "Run time: {elapsed_s:.1} s wall clock for computation and drawing (this run); machine: {}.\n",
        machine()
    );
    let _ = writeln!(s, "## Claim table\n");
    let _ = writeln!(
        s,
        "| # | where | paper | this model | verdict | reason |\n|---|---|---|---|---|---|"
    );
    for (i, c) in cl.iter().enumerate() {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | **{}** | {} |",
            i + 1,
            c.source,
            c.paper,
            c.model.replace('|', "/"),
            c.verdict.text(),
            c.reason
        );
    }
    let _ = writeln!(s, "\n## Pinned–pinned frequencies and wavelengths\n");
    let _ = writeln!(
        s,
        "| pads | damper | f_pp (Hz) | level at dip (dB re 1 m/N) | V/f_pp freight / regional / ICE (m) |\n|---|---|---|---|---|"
    );
    for t in &d.tracks {
        let wl = |k: TrainKind| format!("{:.4}", k.train().speed_m_s / t.pinned_pinned_hz);
        let _ = writeln!(
            s,
            "| {} | {} | {:.0} | {:.1} | {} / {} / {} |",
            t.pads,
            t.damper,
            t.pinned_pinned_hz,
            t.pinned_pinned_db,
            wl(TrainKind::Freight),
            wl(TrainKind::Regional),
            wl(TrainKind::Ice)
        );
    }
    let _ = writeln!(
        s,
        "\nf_pp follows the MODEL.md §3 definition (the most prominent minimum from 500 to 1400 Hz). With dampers the absorber splits the \
         dip, and the most prominent minimum is its lower branch; the paper's Fig. 6 shows a smaller shift (it does not give its damper \
         constants)."
    );
    let _ = writeln!(
        s,
        "\n## Mixed traffic: the engine against the paper's single step, and against feedback\n"
    );
    let _ = writeln!(
        s,
        "Mix by wheel passages: {}. The paper's route is one engine iteration of 2e5 passages (forces on the initial profile). \
         The evolution route repeats the step with the forces recomputed on the worn profile. \
         'check' is the largest band difference between the engine's one-step result and the share-weighted combination of the \
         single-train steps computed by the report (a consistency check of the two code paths).\n",
        MIX.iter()
            .map(|(k, s)| format!("{} {:.0} %", k.name(), 100.0 * s))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        s,
        "| pads | damper | iterations × passages | peak band | level after 2e5: one step / evolution (dB re 1 µm) | largest band difference (dB) | check (dB) |\n|---|---|---|---|---|---|---|"
    );
    for m in &d.mixed {
        let k = argmax(&m.growth_rate_per_pass);
        let last = m.levels_db.last().cloned().unwrap_or_default();
        let diff = last
            .iter()
            .zip(&m.final_levels_db)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let _ = writeln!(
            s,
            "| {} | {} | {} × {:.0} | {} m | {:.2} / {:.2} | {:.2} | {:.1e} |",
            m.pads,
            m.damper,
            m.iterations,
            m.passes_per_iteration,
            d.band_nominal_m[k],
            m.final_levels_db[k],
            last.get(k).copied().unwrap_or(f64::NAN),
            diff,
            m.engine_vs_combination_db
        );
    }
    let _ = writeln!(
        s,
        "\nThe single step is linear in the wear: A_n = |A₀ − n·ΔA| per sine component, so it cannot capture growth that feeds back \
         through the force. A difference of a few tenths of a dB says the paper's extrapolation is adequate at these wear levels; \
         larger differences mark where the feedback matters (fig16, fig17).\n"
    );
    let _ = writeln!(s, "## Where the model disagrees, and why\n");
    let mut any = false;
    for c in cl
        .iter()
        .filter(|c| matches!(c.verdict, Verdict::Disagree | Verdict::Partly))
    {
        any = true;
        let _ = writeln!(
            s,
            "- **{}** ({}): {} — {}",
            c.paper,
            c.verdict.text(),
            c.model.replace('|', "/"),
            c.reason
        );
    }
    if !any {
        let _ = writeln!(s, "- none");
    }
    let _ = writeln!(
        s,
        "\nGeneral causes: the paper's measured initial roughness (Gersthofen) is replaced by ISO 3095 − 5 dB, which changes which band \
         dominates the force and so the peak growth; the damper elastomer and beam constants are not given in the paper and were fitted \
         to its description; μ = 0.3 and the 8 mm contact width are not given; the paper's 3 kHz modal truncation misses the depth of the \
         stiff-pad dip by ≈ 11 dB (MODEL.md §3), which this model corrects. No parameter was tuned to agree.\n"
    );
    let _ = writeln!(
        s,
        "## Parameter choices that differ from or are absent in the paper\n"
    );
    let _ = writeln!(s, "| item | choice |\n|---|---|");
    for (a, b) in CHOICES {
        let _ = writeln!(s, "| {a} | {b} |");
    }
    let _ = writeln!(s, "\n## Cost\n");
    let _ = writeln!(
        s,
        "| pads | damper | modal states | build (s) | train runs (s) | trains |\n|---|---|---|---|---|---|"
    );
    for t in &d.tracks {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.1} | {:.1} | {} |",
            t.pads,
            t.damper,
            t.modal_states,
            t.build_s,
            t.runs_s,
            t.trains.len()
        );
    }
    for m in &d.mixed {
        let _ = writeln!(
            s,
            "\nMixed traffic {} / {} (engine, one step + {} iterations): {:.1} s.",
            m.pads, m.damper, m.iterations, m.elapsed_s
        );
    }
    let _ = writeln!(
        s,
        "\nComputation {:.1} s; whole run {elapsed_s:.1} s (2 worker threads).\n",
        d.compute_s
    );
    let _ = writeln!(s, "## Files\n");
    for f in files {
        if f.ends_with(".svg") {
            let _ = writeln!(s, "- [{f}]({f})\n\n  ![{f}]({f})\n");
        } else {
            let _ = writeln!(s, "- [{f}]({f})");
        }
    }
    let path = dir.join("REPORT.md");
    super::write_file(&path, s.as_bytes())?;
    Ok("REPORT.md".into())
}
