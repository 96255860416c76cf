//! The paper's claims evaluated against the computed data, apart from any rendering: each
//! claim is a [`Claim`] built by a small function from [`PaperData`]; the thresholds are named
//! constants. Roughness-dependent quantities are judged over the seed ensemble: a difference
//! whose sign is not the same in every seed, or whose mean is not larger than the seed spread,
//! is "within scatter", never agreement.

use serde::Serialize;

use super::compute::{PaperData, TrainCase};
use crate::engine::stat::{GROWTH_DISPLAY_SCALE, Stat};
use crate::physics::bands::{BAND_COUNT, CORRUGATION_RANGE_M, band_index_of_wavelength, peak_band};
use crate::physics::damper::DamperDesign;
use crate::physics::receptance::most_prominent_minimum;
use crate::physics::track::Pads;
use crate::physics::vehicle::TrainKind;

/// 'Significant' roughness growth in the paper's Fig. 12 read as more than 3 dB (a doubling
/// of power) over the 2e5 passages.
pub const SIGNIFICANT_GROWTH_DB: f64 = 3.0;
/// "Falls by 2–3 dB" read from the paper's Figs. 7–8 with ±0.5 dB reading accuracy.
pub const PEAK_FALL_DB: (f64, f64) = (1.5, 3.5);
/// "Just below 2000 Hz": within 10 % below (1800–2000 Hz).
pub const JUST_BELOW_2000_HZ: (f64, f64) = (1800.0, 2000.0);
/// A receptance minimum counts as an antiresonance if it is at least this deep (dB below the
/// highest level in the 100 Hz below it).
pub const ANTIRESONANCE_PROMINENCE_DB: f64 = 0.5;
/// Two relative pinned–pinned shifts closer than this (fraction of f_pp) count as equal: the
/// search grid is 1 Hz and the dip of a damped track is broad.
pub const EQUAL_RELATIVE_SHIFT: f64 = 0.02;
/// Damper designs differ "significantly" when the freight peak growth rates of two designs
/// differ by more than 10 % of the larger (about 0.7 dB of roughness after 2e5 passages at
/// the undamped growth rate of ≈ 4e-6 per passage).
pub const SIGNIFICANT_DESIGN_DIFFERENCE: f64 = 0.10;
/// Force spectra "similar": the largest spread between designs over 0.1–0.01 m below 3 dB;
/// above 6 dB they are not similar.
pub const SIMILAR_FORCE_DB: (f64, f64) = (3.0, 6.0);
/// Contact filter "low forces": the 0.005 m band more than 15 dB below the peak band.
pub const SHORT_WAVELENGTH_DROP_DB: f64 = 15.0;

impl Claim {
    /// Tested, by construction or beyond the paper ([`Basis::of`] its id).
    pub fn basis(&self) -> Basis {
        Basis::of(self.id)
    }
}

/// Verdict of one claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The model agrees.
    Agree,
    /// The model agrees in part.
    Partly,
    /// The model disagrees.
    Disagree,
    /// The difference the claim is about is not resolved by the seed ensemble.
    WithinScatter,
    /// Not computed in this run (quick mode).
    NotRun,
}

impl Verdict {
    /// The word shown in the report.
    pub fn text(self) -> &'static str {
        match self {
            Verdict::Agree => "agree",
            Verdict::Partly => "partly",
            Verdict::Disagree => "disagree",
            Verdict::WithinScatter => "within scatter",
            Verdict::NotRun => "not run",
        }
    }
}

/// What a claim's verdict can show.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Basis {
    /// A test of the model: the verdict could have come out either way.
    Tested,
    /// Holds by construction: a parameter was fitted to the paper's own description (the
    /// elastomer) or the mechanism is imposed (the contact filter); reported, not counted as
    /// evidence.
    ByConstruction,
    /// Not a claim of the paper (the decay rates, the two-frequency damper whose parameters
    /// are the model's own): reported in its own section, outside the tally.
    BeyondPaper,
}

impl Basis {
    /// The basis of claim `id` (the one table of it).
    pub fn of(id: u32) -> Self {
        match id {
            1 | 2 | 13 => Basis::ByConstruction,
            26 | 27 => Basis::BeyondPaper,
            _ => Basis::Tested,
        }
    }
}

/// One claim of the paper, judged.
#[derive(Debug, Clone, Serialize)]
pub struct Claim {
    /// Number (stable across runs).
    pub id: u32,
    /// Where in the paper.
    pub topic: &'static str,
    /// What the paper says.
    pub paper: &'static str,
    /// What this model gives.
    pub measured: String,
    /// Verdict.
    pub verdict: Verdict,
    /// Why.
    pub reason: String,
}

/// The verdict on a difference expected to be positive (`expect_positive`) or negative:
/// within scatter unless called ([`Stat::called`]: its 95 % interval over the seeds excludes
/// zero), then agree or disagree by its sign.
pub fn sign_verdict(diff: &Stat, expect_positive: bool) -> Verdict {
    if diff.n == 0 {
        Verdict::NotRun
    } else if !diff.called() {
        Verdict::WithinScatter
    } else if (diff.mean > 0.0) == expect_positive {
        Verdict::Agree
    } else {
        Verdict::Disagree
    }
}

/// "k of n cases agree, w within scatter, x disagree" for the reason of a many-case claim.
pub fn tally(v: &[Verdict]) -> String {
    let n = |w: Verdict| v.iter().filter(|x| **x == w).count();
    format!(
        "of {} cases {} agree, {} within scatter, {} disagree",
        v.len(),
        n(Verdict::Agree),
        n(Verdict::WithinScatter),
        n(Verdict::Disagree)
    )
}

/// The verdict of a claim made for several cases: all agree → agree; some (partly) agree →
/// partly; none agrees and one disagrees → disagree; all within scatter → within scatter.
/// Why one agreeing case out of many already makes "partly": the paper states each of these
/// claims for every case, so a single resolved agreement shows that the model has the
/// mechanism, while the cases that do not agree show that it does not hold generally — the
/// tally in the reason gives the proportion, and only "agree" means every case.
pub fn combine(v: &[Verdict]) -> Verdict {
    let v: Vec<Verdict> = v
        .iter()
        .copied()
        .filter(|x| *x != Verdict::NotRun)
        .collect();
    let any = |w: Verdict| v.contains(&w);
    if v.is_empty() {
        Verdict::NotRun
    } else if v.iter().all(|x| *x == Verdict::Agree) {
        Verdict::Agree
    } else if any(Verdict::Agree) || any(Verdict::Partly) {
        Verdict::Partly
    } else if any(Verdict::Disagree) {
        Verdict::Disagree
    } else {
        Verdict::WithinScatter
    }
}

/// The verdict of a claim made of sub-claims, by how many hold: all → agree, more than half
/// → partly, otherwise disagree.
pub fn by_subclaims(holding: usize, total: usize) -> Verdict {
    if total == 0 {
        Verdict::NotRun
    } else if holding == total {
        Verdict::Agree
    } else if 2 * holding > total {
        Verdict::Partly
    } else {
        Verdict::Disagree
    }
}

/// The verdict on "no clear progression of the growth peaks to longer wavelengths with
/// speed": `progressions` of `samples` (pads × seeds) show a clear progression. None →
/// agree, every one → disagree, otherwise partly.
pub fn progression_verdict(progressions: usize, samples: usize) -> Verdict {
    if samples == 0 {
        Verdict::NotRun
    } else if progressions == 0 {
        Verdict::Agree
    } else if progressions == samples {
        Verdict::Disagree
    } else {
        Verdict::Partly
    }
}

/// Whether peak band indices (longest wavelength = lowest index), ordered by increasing
/// speed, progress to longer wavelengths: never shorter, and the fastest strictly longer than
/// the slowest.
pub fn is_progression(peak_bands_by_speed: &[usize]) -> bool {
    peak_bands_by_speed.windows(2).all(|w| w[1] <= w[0])
        && match (peak_bands_by_speed.first(), peak_bands_by_speed.last()) {
            (Some(a), Some(b)) => b < a,
            _ => false,
        }
}

/// The verdict on "no design significantly better than the others": `rel` is, per seed, the
/// largest relative difference of peak growth between two designs (paired by seed).
pub fn designs_verdict(rel: &Stat) -> Verdict {
    if rel.n == 0 {
        Verdict::NotRun
    } else if !rel.called() {
        Verdict::WithinScatter
    } else if rel.mean > SIGNIFICANT_DESIGN_DIFFERENCE {
        Verdict::Disagree
    } else {
        Verdict::Agree
    }
}

/// The band holding wavelength `lambda_m` by the physics' band assignment; outside the 20
/// bands the nearer end band.
fn band_of(lambda_m: f64) -> usize {
    band_index_of_wavelength(lambda_m).unwrap_or(if lambda_m < 0.01 { BAND_COUNT - 1 } else { 0 })
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

fn min(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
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

/// The most prominent local minimum of `db` between `lo` and `hi` Hz: (frequency, prominence)
/// by the physics' own search ([`most_prominent_minimum`]).
pub fn antiresonance(f: &[f64], db: &[f64], lo: f64, hi: f64) -> Option<(f64, f64)> {
    most_prominent_minimum(f, db, lo, hi).map(|(i, prominence)| (f[i], prominence))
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

/// The designs with dampers, in [`DamperDesign::ALL`] order.
/// The damper designs of the paper's claims: the two-frequency damper is not among them (the
/// paper gives no masses or tunings for the test site's product; railwear's pair is its own
/// choice), so it is judged apart, beyond the paper ([`two_frequency_claim`]).
fn damped() -> impl Iterator<Item = DamperDesign> {
    DamperDesign::ALL
        .into_iter()
        .filter(|d| !matches!(d, DamperDesign::None | DamperDesign::TwoFrequency))
}

fn tc(d: &PaperData, p: Pads, dd: DamperDesign, k: TrainKind) -> Option<&TrainCase> {
    d.track(p, dd).and_then(|t| t.train(k))
}

/// Per-seed values of `f` applied to each seed of a train case.
fn per_seed(c: &TrainCase, f: impl Fn(usize) -> f64) -> Vec<f64> {
    (0..c.seeds.len()).map(f).collect()
}

fn peak_growth(c: &TrainCase, s: usize) -> f64 {
    max(&c.seeds[s].growth_rate_per_pass)
}

fn list<T>(v: &[T], f: impl Fn(&T) -> String) -> String {
    v.iter().map(f).collect::<Vec<_>>().join("; ")
}

fn not_run(id: u32, topic: &'static str, paper: &'static str) -> Claim {
    Claim {
        id,
        topic,
        paper,
        measured: "—".into(),
        verdict: Verdict::NotRun,
        reason: "case not computed in --quick mode".into(),
    }
}

/// Every claim, in the paper's order.
pub fn evaluate(d: &PaperData) -> Vec<Claim> {
    let mut out = elastomer(d);
    out.extend(receptance(d));
    out.extend(forces(d));
    out.push(wavelengths(d));
    out.extend(growth(d));
    out.extend(mixed(d));
    out.push(decay_claim(d));
    out.push(two_frequency_claim(d));
    out
}

/// Beyond the paper: the two-frequency damper as railwear models it (two lumped absorbers on
/// one clip, 0.3 m by default, 600 + 1200 Hz, the model's own optimum, not the test site's product). Judged like
/// the paper's designs: it lowers f_pp and reduces the freight peak growth rate (paired by
/// seed).
fn two_frequency_claim(d: &PaperData) -> Claim {
    let paper = "(not the paper's) The two-frequency damper, with the model's own masses and tunings, lowers the pinned–pinned frequency and reduces the freight growth rate";
    let topic = "beyond the paper";
    let mut verdicts = Vec::new();
    let mut notes = Vec::new();
    for p in Pads::ALL {
        if let (Some(base), Some(x)) = (
            pp(d, p, DamperDesign::None),
            pp(d, p, DamperDesign::TwoFrequency),
        ) {
            verdicts.push(if x.0 < base.0 {
                Verdict::Agree
            } else {
                Verdict::Disagree
            });
            notes.push(format!("{}: f_pp {:.0} → {:.0} Hz", p.name(), base.0, x.0));
        }
        if let (Some(base), Some(x)) = (
            tc(d, p, DamperDesign::None, TrainKind::Freight),
            tc(d, p, DamperDesign::TwoFrequency, TrainKind::Freight),
        ) {
            let rel = Stat::of_any(&per_seed(base, |s| {
                1.0 - peak_growth(x, s) / peak_growth(base, s)
            }));
            verdicts.push(sign_verdict(&rel, true));
            notes.push(format!(
                "{}: freight peak growth reduction {} %",
                p.name(),
                rel.show(100.0, 0)
            ));
        }
    }
    if verdicts.is_empty() {
        return not_run(27, topic, paper);
    }
    Claim {
        id: 27,
        topic,
        paper,
        measured: notes.join("; "),
        verdict: combine(&verdicts),
        reason: format!(
            "railwear's two-frequency parameters are its own (docs/model.md §2.2), so this is a property of the model, not a reproduction; {}",
            tally(&verdicts)
        ),
    }
}

/// A rise of the decay rate counts as "around the tuning" when the band of the largest rise
/// over the undamped track lies within one octave of a tuning frequency (an absorber acts over
/// roughly its half-power bandwidth, ±0.34 of its frequency for the elastomer's loss factor
/// ≈ 0.34; one octave each way also covers the split of the track's response around it).
pub const DECAY_TUNING_OCTAVES: f64 = 1.0;

/// The decay-rate claim the paper's track tuning builds on: every damper raises the decay rate
/// (500–2000 Hz mean), and most in the bands around its tuning frequency.
fn decay_claim(d: &PaperData) -> Claim {
    let paper = "Rail dampers raise the track decay rate, most around their tuning frequency (the paper tuned its model by comparing calculated and measured decay rates)";
    let topic = "§2, §6 (decay rates)";
    let mut verdicts = Vec::new();
    let mut notes = Vec::new();
    for p in Pads::ALL {
        let Some(none) = d
            .decay
            .iter()
            .find(|c| c.pads == p.name() && c.damper == DamperDesign::None.name())
        else {
            continue;
        };
        for c in d
            .decay
            .iter()
            .filter(|c| c.pads == p.name() && c.damper != DamperDesign::None.name())
        {
            // The default rail loss (constant η), as the decay route reports it.
            let rise: Vec<f64> = c
                .hysteretic_db_per_m
                .iter()
                .zip(&none.hysteretic_db_per_m)
                .map(|(a, b)| a - b)
                .collect();
            let (band, best) = crate::physics::bands::peak(&rise);
            let f_max = c.band_centre_hz.get(band).copied().unwrap_or(f64::NAN);
            let near = c
                .tuning_hz
                .iter()
                .any(|t| (f_max / t).log2().abs() <= DECAY_TUNING_OCTAVES);
            let raised = c.constant_mean_500_2000_db_per_m > none.constant_mean_500_2000_db_per_m;
            verdicts.push(match (raised, near) {
                (true, true) => Verdict::Agree,
                (true, false) => Verdict::Partly,
                _ => Verdict::Disagree,
            });
            notes.push(format!(
                "{} {}: {:.2} → {:.2} dB/m, largest rise +{:.1} dB/m at {:.0} Hz (tuning {})",
                p.name(),
                c.damper,
                none.constant_mean_500_2000_db_per_m,
                c.constant_mean_500_2000_db_per_m,
                best,
                f_max,
                c.tuning_hz
                    .iter()
                    .map(|t| format!("{t:.0} Hz"))
                    .collect::<Vec<_>>()
                    .join(" + ")
            ));
        }
    }
    if verdicts.is_empty() {
        return not_run(26, topic, paper);
    }
    Claim {
        id: 26,
        topic,
        paper,
        measured: format!(
            "mean decay rate 500–2000 Hz (default constant rail loss), undamped → damped: {}",
            notes.join("; ")
        ),
        verdict: combine(&verdicts),
        reason: format!(
            "decay rates are deterministic (no roughness, no seed scatter); a design agrees when it raises the 500–2000 Hz mean and its largest rise is within {DECAY_TUNING_OCTAVES} octave of a tuning; {}",
            tally(&verdicts)
        ),
    }
}

fn elastomer(d: &PaperData) -> Vec<Claim> {
    let f5 = &d.fig5;
    let idx: Vec<usize> = (0..f5.frequency_hz.len())
        .filter(|&i| (100.0..=3000.0).contains(&f5.frequency_hz[i]))
        .collect();
    let lf: Vec<f64> = idx.iter().map(|&i| f5.loss_factor[i]).collect();
    let (lmin, lmax) = (min(&lf), max(&lf));
    let mut out = vec![Claim {
        id: 1,
        topic: "§2.2, Fig. 5",
        paper: "Two Maxwell elements give a loss factor roughly constant (nominal 0.34) from 100 to 3000 Hz",
        measured: format!("Im k*/k_d = {lmin:.2}–{lmax:.2} over 100–3000 Hz"),
        // Within ±25 % of the nominal 0.34 counts as "roughly constant".
        verdict: if lmin > 0.25 && lmax < 0.42 {
            Verdict::Agree
        } else {
            Verdict::Partly
        },
        reason:
            "the canonical elastomer is a least-squares fit to this description (docs/model.md §2)"
                .into(),
    }];
    if let (Some(&a), Some(&b)) = (idx.first(), idx.last()) {
        let ratio = f5.stiffness_ratio[b] / f5.stiffness_ratio[a];
        out.push(Claim {
            id: 2,
            topic: "§2.2, Fig. 5",
            paper: "Stiffness rises with frequency by a factor of about two over 100–3000 Hz",
            measured: format!(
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
    out
}

fn pp(d: &PaperData, p: Pads, dd: DamperDesign) -> Option<(f64, f64)> {
    d.track(p, dd)
        .map(|t| (t.pinned_pinned_hz, t.pinned_pinned_db))
}

fn receptance(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    if let (Some(s), Some(h)) = (
        pp(d, Pads::Soft, DamperDesign::None),
        pp(d, Pads::Stiff, DamperDesign::None),
    ) {
        let just_over = |f: f64| (1000.0..1250.0).contains(&f);
        out.push(Claim {
            id: 3,
            topic: "§2.3, Fig. 6",
            paper: "Without dampers the pinned–pinned antiresonance above a sleeper is just over 1000 Hz",
            measured: format!("{:.0} Hz soft, {:.0} Hz stiff", s.0, h.0),
            verdict: if just_over(s.0) && just_over(h.0) { Verdict::Agree } else { Verdict::Partly },
            reason: "same track parameters as the paper; 4 Timoshenko elements per bay".into(),
        });
        out.push(Claim {
            id: 4,
            topic: "§2.3, Fig. 6",
            paper: "The antiresonance is stronger with the stiffer pads",
            measured: format!(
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
    let mut lower = Vec::new();
    let mut shallower = Vec::new();
    let mut detail = Vec::new();
    let mut rel = Vec::new();
    for p in Pads::ALL {
        let Some(base) = pp(d, p, DamperDesign::None) else {
            continue;
        };
        for dd in damped() {
            if let Some(x) = pp(d, p, dd) {
                lower.push(if x.0 < base.0 {
                    Verdict::Agree
                } else {
                    Verdict::Disagree
                });
                shallower.push(if x.1 > base.1 {
                    Verdict::Agree
                } else {
                    Verdict::Disagree
                });
                let r = x.0 / base.0 - 1.0;
                rel.push(r);
                detail.push(format!(
                    "{} {}: {:.0} Hz ({:+.0} %), {:+.1} dB",
                    p.name(),
                    dd.name(),
                    x.0,
                    100.0 * r,
                    x.1 - base.1
                ));
            }
        }
    }
    let hits = |v: &[Verdict]| v.iter().filter(|x| **x == Verdict::Agree).count();
    out.push(Claim {
        id: 5,
        topic: "§2.3, Fig. 6",
        paper: "Every damper shifts the pinned–pinned antiresonance to a lower frequency",
        measured: format!("{}/{} cases lower ({})", hits(&lower), lower.len(), detail.join("; ")),
        verdict: combine(&lower),
        reason: format!(
            "added mass per bay lowers the rail's bending resonance between sleepers; the model's relative shift ({:.0} % to {:.0} %) is far larger than the shift drawn in the paper's Fig. 6 (which gives no number): the canonical absorber, resonating at 1027 Hz, splits the dip and its lower branch becomes the deepest minimum",
            100.0 * max(&rel),
            100.0 * min(&rel)
        ),
    });
    out.push(Claim {
        id: 6,
        topic: "§2.3, Fig. 6",
        paper: "The depth of the antiresonance is reduced",
        measured: format!(
            "{}/{} cases with a higher level at the dip (dB change above)",
            hits(&shallower),
            shallower.len()
        ),
        verdict: combine(&shallower),
        reason: "the elastomer dissipates energy at the dip".into(),
    });
    let paper7 = "The discrete beam damper adds an antiresonance just below 2000 Hz";
    match (
        d.track(Pads::Soft, DamperDesign::DiscreteBeam),
        d.track(Pads::Soft, DamperDesign::LumpedMass),
    ) {
        (Some(t), Some(l)) => {
            let a = antiresonance(&t.frequency_hz, &t.receptance_db, 1400.0, 2100.0)
                .filter(|x| x.1 > ANTIRESONANCE_PROMINENCE_DB);
            let b = antiresonance(&l.frequency_hz, &l.receptance_db, 1400.0, 2100.0)
                .filter(|x| x.1 > ANTIRESONANCE_PROMINENCE_DB);
            let text = |x: Option<(f64, f64)>| {
                x.map_or("none".to_string(), |(f, p)| {
                    format!("{f:.0} Hz ({p:.1} dB deep)")
                })
            };
            let (lo, hi) = JUST_BELOW_2000_HZ;
            let (verdict, reason) = match a {
                Some((f, _)) if (lo..hi).contains(&f) => (
                    Verdict::Agree,
                    "from the damper beam's first free bending mode (EI = 1.4e5 N m², a **choice** made for this)".to_string(),
                ),
                Some((f, _)) => (
                    Verdict::Partly,
                    format!(
                        "the discrete beam adds an antiresonance the lumped mass does not have, but at {f:.0} Hz, {:.0} % below 2000 Hz, not just below it (read as {lo:.0}–{hi:.0} Hz); the beam's EI is a **choice**",
                        100.0 * (1.0 - f / 2000.0)
                    ),
                ),
                None => (
                    Verdict::Disagree,
                    "no antiresonance from 1400 to 2100 Hz with the canonical beam (EI a **choice**)".to_string(),
                ),
            };
            out.push(Claim {
                id: 7,
                topic: "§2.3, Fig. 6",
                paper: paper7,
                measured: format!(
                    "soft pads, 1400–2100 Hz: discrete beam {}, lumped mass {}",
                    text(a),
                    text(b)
                ),
                verdict,
                reason,
            });
        }
        _ => out.push(not_run(7, "§2.3, Fig. 6", paper7)),
    }
    out
}

pub use crate::physics::bands::corrugation_peak;

/// The per-seed force effects of the lumped-mass damper, per pads and train, that claims 8–10
/// judge: in the undamped pinned–pinned band, at the peak, at the corrugation peak, and the
/// spectrum's centroid shift (each undamped − damped, dB or band positions).
struct ForceEffects {
    band_red: Vec<(Pads, TrainKind, Stat)>,
    peak_all: Vec<(Pads, TrainKind, Stat)>,
    peak_corr: Vec<(Pads, TrainKind, Stat)>,
    shifted: Vec<(Pads, TrainKind, Stat)>,
}

/// The topic of the force claims.
const FORCES_TOPIC: &str = "§3, Figs. 7–8";

/// "pads train mean ± sd (min…max)" of one force effect.
fn case(x: &(Pads, TrainKind, Stat), scale: f64, prec: usize) -> String {
    format!("{} {} {}", x.0.name(), x.1.name(), x.2.show(scale, prec))
}

fn force_effects(d: &PaperData) -> ForceEffects {
    let mut band_red = Vec::new();
    let mut peak_all = Vec::new();
    let mut peak_corr = Vec::new();
    let mut shifted = Vec::new();
    for p in Pads::ALL {
        for k in TrainKind::ALL {
            let (Some(n), Some(l)) = (
                tc(d, p, DamperDesign::None, k),
                tc(d, p, DamperDesign::LumpedMass, k),
            ) else {
                continue;
            };
            let b = band_of(n.pinned_pinned_wavelength_m);
            let f = |c: &TrainCase, s: usize| c.seeds[s].force_leading_db.clone();
            band_red.push((
                p,
                k,
                Stat::of_any(&per_seed(n, |s| f(n, s)[b] - f(l, s)[b])),
            ));
            peak_all.push((
                p,
                k,
                Stat::of_any(&per_seed(n, |s| max(&f(n, s)) - max(&f(l, s)))),
            ));
            peak_corr.push((
                p,
                k,
                Stat::of_any(&per_seed(n, |s| {
                    corrugation_peak(&f(n, s)) - corrugation_peak(&f(l, s))
                })),
            ));
            shifted.push((
                p,
                k,
                Stat::of_any(&per_seed(n, |s| centroid(&f(n, s)) - centroid(&f(l, s)))),
            ));
        }
    }
    ForceEffects {
        band_red,
        peak_all,
        peak_corr,
        shifted,
    }
}

/// Claim 8: dampers reduce the force in the band of the undamped pinned–pinned wavelength.
fn claim_08_band_force_reduced(e: &ForceEffects) -> Vec<Claim> {
    let band_red = &e.band_red;
    let mut out = Vec::new();
    let p8 = "Dampers reduce the force in the band of the undamped pinned–pinned wavelength";
    if band_red.is_empty() {
        out.push(not_run(8, FORCES_TOPIC, p8));
    } else {
        let v: Vec<Verdict> = band_red.iter().map(|x| sign_verdict(&x.2, true)).collect();
        out.push(Claim {
            id: 8,
            topic: FORCES_TOPIC,
            paper: p8,
            measured: format!(
                "lumped mass, reduction dB: {}",
                list(band_red, |x| case(x, 1.0, 1))
            ),
            verdict: combine(&v),
            reason: format!(
                "{}; {}",
                "follows the shallower, lower pinned–pinned dip",
                tally(&v)
            ),
        });
    }
    out
}

/// Claim 9: the peak dynamic force falls by 2–3 dB for every train.
fn claim_09_peak_force_falls(d: &PaperData, e: &ForceEffects) -> Vec<Claim> {
    let nominal = &d.band_nominal_m;
    let peak_all = &e.peak_all;
    let peak_corr = &e.peak_corr;
    let mut out = Vec::new();
    let p9 = "The peak dynamic force falls by 2–3 dB for all train types";
    if peak_all.is_empty() {
        out.push(not_run(9, FORCES_TOPIC, p9));
    } else {
        let (lo, hi) = PEAK_FALL_DB;
        // A case agrees when its mean fall is in the paper's range and resolved.
        let agrees = |s: &Stat| (lo..=hi).contains(&s.mean) && s.called();
        let agreeing = peak_all
            .iter()
            .chain(peak_corr)
            .filter(|x| agrees(&x.2))
            .count();
        let rises = peak_all.iter().filter(|x| x.2.mean < 0.0).count();
        let worst_rise = peak_all
            .iter()
            .map(|x| -x.2.mean)
            .fold(f64::NEG_INFINITY, f64::max);
        let corr_falls = peak_corr
            .iter()
            .filter(|x| x.2.called() && x.2.mean > 0.0)
            .count();
        let (cl, cs) = CORRUGATION_RANGE_M;
        // Where the all-band peak of the undamped stiff-pad freight force sits (first seed).
        let stiff_peak = tc(d, Pads::Stiff, DamperDesign::None, TrainKind::Freight)
            .and_then(|c| c.seeds.first())
            .map(|s| nominal[peak_band(&s.force_leading_db)]);
        let all_text = format!(
            "the all-band peak force does not fall by 2–3 dB: on average it rises in {rises}/{} cases (by up to {worst_rise:.1} dB), because the absorber's lower branch (≈ 600–800 Hz here) adds force at longer wavelengths where the initial roughness (ISO 3095 − 5 dB, not the paper's measured spectrum) is largest{}",
            peak_all.len(),
            stiff_peak.map_or(String::new(), |b| format!(
                "; on stiff pads the all-band peak sits at {b} m, where a 1 kHz absorber cannot act"
            ))
        );
        out.push(Claim {
            id: 9,
            topic: FORCES_TOPIC,
            paper: p9,
            measured: format!(
                "lumped mass, peak reduction dB over all bands: {}; over {cl}–{cs} m: {}",
                list(peak_all, |x| case(x, 1.0, 1)),
                list(peak_corr, |x| case(x, 1.0, 1))
            ),
            // Judged on both peaks (the paper's claim is about "the peak"; its own spectra peak
            // in the corrugation range): agree if every case of both agrees, partly if more
            // than half do, otherwise disagree.
            verdict: by_subclaims(agreeing, peak_all.len() + peak_corr.len()),
            reason: format!(
                "{all_text}; over {cl}–{cs} m the peak falls (resolved) in {corr_falls}/{} cases; a resolved fall of 2–3 dB in {agreeing} of {} (case × peak)",
                peak_corr.len(),
                peak_all.len() + peak_corr.len()
            ),
        });
    }
    out
}

/// Claim 10: dampers shift the force spectrum to longer wavelengths.
fn claim_10_spectrum_shifts(e: &ForceEffects) -> Vec<Claim> {
    let shifted = &e.shifted;
    let mut out = Vec::new();
    let p10 = "Dampers shift the force spectrum to longer wavelengths";
    if shifted.is_empty() {
        out.push(not_run(10, FORCES_TOPIC, p10));
    } else {
        let v: Vec<Verdict> = shifted.iter().map(|x| sign_verdict(&x.2, true)).collect();
        out.push(Claim {
            id: 10,
            topic: FORCES_TOPIC,
            paper: p10,
            measured: format!(
                "power-weighted centroid shift towards longer wavelengths (bands): {}",
                list(shifted, |x| case(x, 1.0, 2))
            ),
            verdict: combine(&v),
            reason: format!(
                "{}; {}",
                "the pinned–pinned wavelength V/f_pp lengthens as f_pp drops",
                tally(&v)
            ),
        });
    }
    out
}

/// Claim 11: the pinned–pinned receptance dip with and without dampers.
fn claim_11_pinned_pinned_depth(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    if let (Some(s0), Some(s1), Some(h0), Some(h1)) = (
        pp(d, Pads::Soft, DamperDesign::None),
        pp(d, Pads::Soft, DamperDesign::LumpedMass),
        pp(d, Pads::Stiff, DamperDesign::None),
        pp(d, Pads::Stiff, DamperDesign::LumpedMass),
    ) {
        let (rs, rh) = (1.0 - s1.0 / s0.0, 1.0 - h1.0 / h0.0);
        let verdict = if rh > rs + EQUAL_RELATIVE_SHIFT {
            Verdict::Agree
        } else if rh < rs - EQUAL_RELATIVE_SHIFT {
            Verdict::Disagree
        } else {
            Verdict::Partly
        };
        out.push(Claim {
            id: 11,
            topic: "§3",
            paper: "The effect on the pinned–pinned frequency is bigger with stiff pads",
            measured: format!(
                "lumped mass lowers f_pp by {:.0} Hz ({:.1} %) soft, {:.0} Hz ({:.1} %) stiff",
                s0.0 - s1.0,
                100.0 * rs,
                h0.0 - h1.0,
                100.0 * rh
            ),
            verdict,
            reason: format!(
                "compared as relative shifts (the undamped f_pp differ); {}; both shifts are far larger than the paper's Fig. 6 shows, because the absorber splits the dip",
                if verdict == Verdict::Partly {
                    format!("they differ by less than {:.0} % of f_pp, so the effect is about equal on both pads", 100.0 * EQUAL_RELATIVE_SHIFT)
                } else if verdict == Verdict::Agree {
                    "the stiff-pad dip is a sharper, more mode-like feature".to_string()
                } else {
                    "the soft-pad shift is the larger".to_string()
                }
            ),
        });
    }
    out
}

/// Claim 12: for freight the force spectra of the three designs are similar.
fn claim_12_freight_designs_alike(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    let p12 = "For freight the force spectra are similar for all three damper designs";
    let designs: Vec<&TrainCase> = damped()
        .filter_map(|dd| tc(d, Pads::Soft, dd, TrainKind::Freight))
        .collect();
    if designs.len() >= 2 {
        let seeds = designs[0].seeds.len();
        let spread = Stat::of_any(
            &(0..seeds)
                .map(|s| {
                    (band_of(0.1)..=band_of(0.01))
                        .map(|b| {
                            let v: Vec<f64> = designs
                                .iter()
                                .map(|c| c.seeds[s].force_leading_db[b])
                                .collect();
                            max(&v) - min(&v)
                        })
                        .fold(0.0, f64::max)
                })
                .collect::<Vec<_>>(),
        );
        let (similar, different) = SIMILAR_FORCE_DB;
        out.push(Claim {
            id: 12,
            topic: "§3, Fig. 7a",
            paper: p12,
            measured: format!(
                "soft pads, {} designs: largest spread between designs {} dB (0.1–0.01 m bands)",
                designs.len(),
                spread.show(1.0, 1)
            ),
            verdict: if spread.max < similar { Verdict::Agree } else if spread.min > different { Verdict::Disagree } else { Verdict::Partly },
            reason: if spread.max < similar {
                "all designs add ≈ 18 kg per bay through the same elastomer".into()
            } else {
                "the designs move f_pp to different frequencies here (see the table below), so their dips act in different bands; the paper gives no damper constants (ours are **choice**)".into()
            },
        });
    } else {
        out.push(not_run(12, "§3, Fig. 7a", p12));
    }
    out
}

/// Claim 13: forces at short wavelengths are low (the contact filter).
fn claim_13_short_wavelengths_low(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    if let Some(n) = tc(d, Pads::Soft, DamperDesign::None, TrainKind::Freight) {
        let drop = Stat::of_any(&per_seed(n, |s| {
            let f = &n.seeds[s].force_leading_db;
            max(f) - f[band_of(0.005)]
        }));
        out.push(Claim {
            id: 13,
            topic: "§3",
            paper: "Forces at short wavelengths are low (contact patch filter)",
            measured: format!(
                "freight, soft: 0.005 m band {} dB below the peak band",
                drop.show(1.0, 0)
            ),
            verdict: if drop.min > SHORT_WAVELENGTH_DROP_DB {
                Verdict::Agree
            } else {
                Verdict::Partly
            },
            reason: "Hertz contact filter 2J₁(ka₀)/(ka₀) over the static contact length".into(),
        });
    }
    out
}

fn forces(d: &PaperData) -> Vec<Claim> {
    let e = force_effects(d);
    [
        claim_08_band_force_reduced(&e),
        claim_09_peak_force_falls(d, &e),
        claim_10_spectrum_shifts(&e),
        claim_11_pinned_pinned_depth(d),
        claim_12_freight_designs_alike(d),
        claim_13_short_wavelengths_low(d),
    ]
    .concat()
}

fn wavelengths(d: &PaperData) -> Claim {
    let paper = "Pinned–pinned wavelengths 0.026 m (freight), 0.034 m (regional), 0.042 m (ICE)";
    let mut wl = Vec::new();
    for (k, value) in [
        (TrainKind::Freight, 0.026),
        (TrainKind::Regional, 0.034),
        (TrainKind::Ice, 0.042),
    ] {
        let s = tc(d, Pads::Soft, DamperDesign::None, k).map(|x| x.pinned_pinned_wavelength_m);
        let h = tc(d, Pads::Stiff, DamperDesign::None, k).map(|x| x.pinned_pinned_wavelength_m);
        if let (Some(s), Some(h)) = (s, h) {
            wl.push((k, value, s, h));
        }
    }
    if wl.is_empty() {
        return not_run(14, "§4", paper);
    }
    let worst = wl
        .iter()
        .map(|x| ((x.2 / x.1) - 1.0).abs().max((x.3 / x.1 - 1.0).abs()))
        .fold(0.0, f64::max);
    Claim {
        id: 14,
        topic: "§4",
        paper,
        measured: list(&wl, |x| {
            format!("{} {:.4}/{:.4} m (soft/stiff)", x.0.name(), x.2, x.3)
        }),
        // 10 %: about a third of a one-third-octave band (26 %).
        verdict: if worst < 0.1 {
            Verdict::Agree
        } else if worst < 0.2 {
            Verdict::Partly
        } else {
            Verdict::Disagree
        },
        reason: format!(
            "V/f_pp; largest deviation {:.0} % (the paper's values imply f_pp ≈ 1130 Hz freight, 1110 Hz regional, 1025 Hz ICE)",
            100.0 * worst
        ),
    }
}

/// Claim 15: peak growth is higher on stiff pads, except for freight.
fn claim_15_stiff_pads_grow_faster(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    // 15: stiff higher than soft, except freight.
    let p15 = "Peak growth rates are higher on stiff pads, except for freight";
    let mut diffs = Vec::new();
    for k in TrainKind::ALL {
        if let (Some(s), Some(h)) = (
            tc(d, Pads::Soft, DamperDesign::None, k),
            tc(d, Pads::Stiff, DamperDesign::None, k),
        ) {
            diffs.push((
                k,
                Stat::of_any(&per_seed(s, |i| peak_growth(h, i) - peak_growth(s, i))),
            ));
        }
    }
    if diffs.len() == TrainKind::ALL.len() {
        let v: Vec<Verdict> = diffs
            .iter()
            .map(|(k, st)| {
                if *k == TrainKind::Freight {
                    // "Except freight": a freight rate that is not higher on stiff pads.
                    if st.called() && st.mean > 0.0 {
                        Verdict::Disagree
                    } else {
                        Verdict::Agree
                    }
                } else {
                    sign_verdict(st, true)
                }
            })
            .collect();
        out.push(Claim {
            id: 15,
            topic: "§5, Fig. 10",
            paper: p15,
            measured: format!(
                "stiff − soft peak growth, e-6 per passage: {}",
                list(&diffs, |(k, st)| format!("{} {}", k.name(), st.show(GROWTH_DISPLAY_SCALE, 2)))
            ),
            verdict: combine(&v),
            reason: format!("{}; {}", "peak growth depends on where the force peak meets the initial spectrum and the wear filter; freight counts as agreeing unless it is resolved higher on stiff pads", tally(&v)),
        });
    } else {
        out.push(not_run(15, "§5, Fig. 10", p15));
    }
    out
}

/// Claim 16: the growth peaks against speed and the pinned–pinned wavelength.
fn claim_16_peaks_with_speed(d: &PaperData) -> Vec<Claim> {
    let nominal = &d.band_nominal_m;
    let mut out = Vec::new();
    // 16: progression of the growth peaks with speed.
    let p16 = "Growth peaks do not follow the pinned–pinned wavelength exactly (no clear progression to longer wavelengths with speed)";
    let mut by_speed = TrainKind::ALL.to_vec();
    by_speed.sort_by(|a, b| a.train().speed_m_s.total_cmp(&b.train().speed_m_s));
    let mut samples = 0;
    let mut progressions = 0;
    let mut at_pp = (0, 0);
    let mut detail = Vec::new();
    for p in Pads::ALL {
        let cases: Vec<&TrainCase> = by_speed
            .iter()
            .filter_map(|k| tc(d, p, DamperDesign::None, *k))
            .collect();
        if cases.len() != by_speed.len() {
            continue;
        }
        let mut seeds_text = Vec::new();
        for s in 0..cases[0].seeds.len() {
            let peaks: Vec<usize> = cases
                .iter()
                .map(|c| peak_band(&c.seeds[s].growth_rate_per_pass))
                .collect();
            samples += 1;
            if is_progression(&peaks) {
                progressions += 1;
            }
            for (c, b) in cases.iter().zip(&peaks) {
                at_pp.1 += 1;
                if *b == band_of(c.pinned_pinned_wavelength_m) {
                    at_pp.0 += 1;
                }
            }
            seeds_text.push(
                peaks
                    .iter()
                    .map(|b| nominal[*b].to_string())
                    .collect::<Vec<_>>()
                    .join("/"),
            );
        }
        detail.push(format!("{}: {}", p.name(), seeds_text.join(", ")));
    }
    if samples == 0 {
        out.push(not_run(16, "§5, Fig. 10", p16));
    } else {
        out.push(Claim {
            id: 16,
            topic: "§5, Fig. 10",
            paper: p16,
            measured: format!(
                "peak growth band (m) freight/regional/ICE per seed — {}; clear progression with speed in {progressions}/{samples} (pads × seeds); peak in the V/f_pp band in {}/{} cases",
                detail.join("; "),
                at_pp.0,
                at_pp.1
            ),
            verdict: progression_verdict(progressions, samples),
            reason: if progressions == samples {
                "here the peaks move to longer wavelengths with speed in every seed, as V/f_pp would: the model's growth is fixed by the pinned–pinned wavelength more clearly than the paper's".into()
            } else if progressions == 0 {
                "no seed shows the progression: wheel-spacing standing waves and the wear filter move the peaks".into()
            } else {
                format!("the progression appears in {progressions} of {samples} samples (pads × seeds): the peaks mostly move to longer wavelengths with speed, as V/f_pp would, but not in every roughness sample")
            },
        });
    }
    out
}

/// Claim 17: every damper design reduces the freight growth rate.
fn claim_17_every_design_reduces_freight(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    // 17: every design reduces freight growth.
    let p17 = "Every damper design reduces the freight growth rate";
    let mut red = Vec::new();
    for p in Pads::ALL {
        let Some(base) = tc(d, p, DamperDesign::None, TrainKind::Freight) else {
            continue;
        };
        for dd in damped() {
            if let Some(x) = tc(d, p, dd, TrainKind::Freight) {
                let rel = Stat::of_any(&per_seed(base, |s| {
                    1.0 - peak_growth(x, s) / peak_growth(base, s)
                }));
                red.push((p, dd, rel));
            }
        }
    }
    if red.is_empty() {
        out.push(not_run(17, "§5, Fig. 11", p17));
    } else {
        let v: Vec<Verdict> = red.iter().map(|x| sign_verdict(&x.2, true)).collect();
        out.push(Claim {
            id: 17,
            topic: "§5, Fig. 11",
            paper: p17,
            measured: format!(
                "reduction of the freight peak growth rate against no dampers after one step of 2e5 passages (docs/studies/freight-benefit.md: the same benefit read after other passages), %: {}",
                list(&red, |x| format!("{} {} {}", x.0.name(), x.1.name(), x.2.show(100.0, 0)))
            ),
            verdict: combine(&v),
            reason: format!("{}; {}", "less dynamic force at the undamped pinned–pinned wavelength, but where the absorber's lower branch meets large initial roughness the growth moves to longer wavelengths instead of falling", tally(&v)),
        });
    }
    out
}

/// Claims 18 and 19: no design significantly better than the others, per pads.
fn claims_18_19_no_design_better(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    // 18, 19: no design significantly better (per pads).
    for (id, p) in [(18, Pads::Soft), (19, Pads::Stiff)] {
        let paper = "No damper design is significantly better than the others";
        let cases: Vec<(DamperDesign, &TrainCase)> = damped()
            .filter_map(|dd| tc(d, p, dd, TrainKind::Freight).map(|c| (dd, c)))
            .collect();
        if cases.len() < 2 {
            out.push(not_run(id, "§5, Fig. 11", paper));
            continue;
        }
        let seeds = cases[0].1.seeds.len();
        // The pair of designs with the largest mean relative difference, paired by seed.
        let mut best: Option<(DamperDesign, DamperDesign, Stat)> = None;
        for (i, a) in cases.iter().enumerate() {
            for b in &cases[i + 1..] {
                let rel = Stat::of_any(
                    &(0..seeds)
                        .map(|s| {
                            let (ga, gb) = (peak_growth(a.1, s), peak_growth(b.1, s));
                            (ga - gb) / ga.max(gb).max(1e-30)
                        })
                        .collect::<Vec<_>>(),
                );
                let signed = if rel.mean < 0.0 {
                    (
                        b.0,
                        a.0,
                        Stat {
                            mean: -rel.mean,
                            min: -rel.max,
                            max: -rel.min,
                            ..rel
                        },
                    )
                } else {
                    (a.0, b.0, rel)
                };
                if best.as_ref().is_none_or(|x| signed.2.mean > x.2.mean) {
                    best = Some(signed);
                }
            }
        }
        let Some((hi, lo, rel)) = best else { continue };
        let base = tc(d, p, DamperDesign::None, TrainKind::Freight);
        let changes = base.map_or(String::new(), |b| {
            format!(
                "; change of the peak growth against no dampers, %: {}",
                list(&cases, |(dd, c)| format!(
                    "{} {}",
                    dd.name(),
                    Stat::of_any(&per_seed(b, |s| peak_growth(c, s) / peak_growth(b, s) - 1.0))
                        .show(100.0, 0)
                ))
            )
        });
        let verdict = designs_verdict(&rel);
        out.push(Claim {
            id,
            topic: "§5, Fig. 11",
            paper,
            measured: format!(
                "{}: largest difference between designs {} grows faster than {} by {} % of its peak growth{changes}",
                p.name(),
                hi.name(),
                lo.name(),
                rel.show(100.0, 0)
            ),
            verdict,
            reason: match verdict {
                Verdict::Disagree => format!(
                    "the designs differ by {:.0} % on average, more than {:.0} %, with the same ordering in every seed (claim 12: their force spectra differ too): they move f_pp to different frequencies, so one cuts the growth where another shifts it to a band of larger initial roughness; the damper constants are **choice**",
                    100.0 * rel.mean,
                    100.0 * SIGNIFICANT_DESIGN_DIFFERENCE
                ),
                Verdict::WithinScatter => "the difference between designs is not resolved by the seed ensemble".into(),
                _ => format!("the designs differ by less than {:.0} %", 100.0 * SIGNIFICANT_DESIGN_DIFFERENCE),
            },
        });
    }
    out
}

/// Claims 20 and 21: the wavelength extent of significant growth.
fn claims_20_21_extent_of_growth(d: &PaperData) -> Vec<Claim> {
    let nominal = &d.band_nominal_m;
    let mut out = Vec::new();
    // 20, 21: extent of significant growth.
    for (id, p, paper_range, paper) in [
        (
            20,
            Pads::Soft,
            "0.063–0.016 m",
            "Freight without dampers: significant growth between 0.016 and 0.063 m (soft pads)",
        ),
        (
            21,
            Pads::Stiff,
            "0.04–0.0125 m",
            "Freight without dampers: significant growth between 0.0125 and 0.04 m (stiff pads)",
        ),
    ] {
        let Some(n) = tc(d, p, DamperDesign::None, TrainKind::Freight) else {
            out.push(not_run(id, "§5, Fig. 12", paper));
            continue;
        };
        let ranges: Vec<String> = (0..n.seeds.len())
            .map(|s| {
                grown_range(
                    nominal,
                    &d.seed_initial_levels_db[s],
                    &n.seeds[s].final_levels_db,
                    SIGNIFICANT_GROWTH_DB,
                )
            })
            .collect();
        let matching = ranges.iter().filter(|r| *r == paper_range).count();
        let none = ranges.iter().filter(|r| *r == "none").count();
        let mut distinct = ranges.clone();
        distinct.dedup();
        out.push(Claim {
            id,
            topic: "§5, Fig. 12",
            paper,
            measured: format!(
                "bands grown by > {SIGNIFICANT_GROWTH_DB} dB after 2e5 passages, per seed: {} (paper {paper_range})",
                ranges.join(", ")
            ),
            verdict: if matching == ranges.len() { Verdict::Agree } else if none == ranges.len() { Verdict::Disagree } else { Verdict::Partly },
            reason: "'significant' read as > 3 dB; the wear constant is 'somewhat arbitrary' (paper) so the extent scales with it; the model's range is narrower than the paper's".into(),
        });
    }
    out
}

/// Claim 22: the freight peak growth in the 0.025 m band.
fn claim_22_freight_peak_band(d: &PaperData) -> Vec<Claim> {
    let nominal = &d.band_nominal_m;
    let mut out = Vec::new();
    // 22: freight peak growth in the 0.025 m band.
    let p22 = "Peak growth for freight is in the 0.025 m band on both pads (the freight pinned–pinned wavelength)";
    let mut pk = Vec::new();
    for p in Pads::ALL {
        if let Some(n) = tc(d, p, DamperDesign::None, TrainKind::Freight) {
            let bands: Vec<f64> = (0..n.seeds.len())
                .map(|s| nominal[peak_band(&n.seeds[s].growth_rate_per_pass)])
                .collect();
            pk.push((p, bands));
        }
    }
    if pk.is_empty() {
        out.push(not_run(22, "§5, Fig. 12", p22));
    } else {
        let all = pk
            .iter()
            .all(|x| x.1.iter().all(|b| (b - 0.025).abs() < 1e-9));
        let near = pk
            .iter()
            .all(|x| x.1.iter().all(|b| (0.02..=0.0315).contains(b)));
        out.push(Claim {
            id: 22,
            topic: "§5, Fig. 12",
            paper: p22,
            measured: list(&pk, |x| {
                format!(
                    "{} {} m",
                    x.0.name(),
                    x.1.iter()
                        .map(|b| b.to_string())
                        .collect::<Vec<_>>()
                        .join("/")
                )
            }) + " (per seed)",
            verdict: if all {
                Verdict::Agree
            } else if near {
                Verdict::Partly
            } else {
                Verdict::Disagree
            },
            reason: "V/f_pp for freight falls in the 0.025 m band here too".into(),
        });
    }
    out
}

/// Claim 23: with dampers the peak moves to longer wavelengths (three sub-claims).
fn claim_23_dampers_move_the_peak(d: &PaperData) -> Vec<Claim> {
    let nominal = &d.band_nominal_m;
    let mut out = Vec::new();
    // 23: with dampers (discrete beam, soft, freight) three sub-claims.
    let p23 = "With dampers the peak moves to longer wavelengths, the roughness does not grow significantly at the original pinned–pinned wavelength, and the peak level is lower";
    match (
        tc(d, Pads::Soft, DamperDesign::None, TrainKind::Freight),
        tc(
            d,
            Pads::Soft,
            DamperDesign::DiscreteBeam,
            TrainKind::Freight,
        ),
    ) {
        (Some(n), Some(db)) => {
            let b = band_of(n.pinned_pinned_wavelength_m);
            let seeds = n.seeds.len();
            let growth_db = |c: &TrainCase, s: usize, k: usize| {
                c.seeds[s].final_levels_db[k] - d.seed_initial_levels_db[s][k]
            };
            let largest = |c: &TrainCase, s: usize| {
                (0..nominal.len())
                    .map(|k| growth_db(c, s, k))
                    .fold(f64::NEG_INFINITY, f64::max)
            };
            let moved = (0..seeds)
                .filter(|&s| {
                    peak_band(&db.seeds[s].growth_rate_per_pass)
                        < peak_band(&n.seeds[s].growth_rate_per_pass)
                })
                .count();
            let at_pp = Stat::of_any(&per_seed(db, |s| growth_db(db, s, b)));
            let lower = Stat::of_any(&per_seed(n, |s| largest(n, s) - largest(db, s)));
            let subs = [
                (
                    "peak moves to longer wavelengths",
                    moved == seeds,
                    format!("in {moved}/{seeds} seeds"),
                ),
                (
                    "no significant growth at the original V/f_pp band",
                    at_pp.max < SIGNIFICANT_GROWTH_DB,
                    format!(
                        "growth at {} m {} dB (without dampers {})",
                        nominal[b],
                        at_pp.show(1.0, 1),
                        Stat::of_any(&per_seed(n, |s| growth_db(n, s, b))).show(1.0, 1)
                    ),
                ),
                (
                    "peak level lower",
                    sign_verdict(&lower, true) == Verdict::Agree,
                    format!(
                        "largest growth lower by {} dB ({})",
                        lower.show(1.0, 1),
                        sign_verdict(&lower, true).text()
                    ),
                ),
            ];
            let holding = subs.iter().filter(|x| x.1).count();
            out.push(Claim {
                id: 23,
                topic: "§5, Figs. 12–13",
                paper: p23,
                measured: format!(
                    "soft, freight, discrete beam: {}",
                    subs.iter().map(|x| format!("{} {}: {}", if x.1 { "✓" } else { "✗" }, x.0, x.2)).collect::<Vec<_>>().join("; ")
                ),
                verdict: by_subclaims(holding, subs.len()),
                reason: format!(
                    "{holding} of {} sub-claims hold in every seed{}",
                    subs.len(),
                    if holding < subs.len() { ": the damped dip still leaves enough force at the old wavelength for growth there" } else { "" }
                ),
            });
        }
        _ => out.push(not_run(23, "§5, Figs. 12–13", p23)),
    }
    out
}

fn growth(d: &PaperData) -> Vec<Claim> {
    [
        claim_15_stiff_pads_grow_faster(d),
        claim_16_peaks_with_speed(d),
        claim_17_every_design_reduces_freight(d),
        claims_18_19_no_design_better(d),
        claims_20_21_extent_of_growth(d),
        claim_22_freight_peak_band(d),
        claim_23_dampers_move_the_peak(d),
    ]
    .concat()
}

fn mixed(d: &PaperData) -> Vec<Claim> {
    let mut out = Vec::new();
    let mut slower = Vec::new();
    let mut effect = Vec::new();
    for p in Pads::ALL {
        for dd in [DamperDesign::None, DamperDesign::LumpedMass] {
            let Some(m) = d.mixed(p, dd) else { continue };
            let single: Vec<&TrainCase> = TrainKind::ALL
                .iter()
                .filter_map(|k| tc(d, p, dd, *k))
                .collect();
            if single.len() == TrainKind::ALL.len() {
                let margin = Stat::of_any(
                    &(0..m.seed_growth_rate_per_pass.len())
                        .map(|s| {
                            let lo = single
                                .iter()
                                .map(|c| peak_growth(c, s))
                                .fold(f64::INFINITY, f64::min);
                            lo - max(&m.seed_growth_rate_per_pass[s])
                        })
                        .collect::<Vec<_>>(),
                );
                slower.push((p, dd, margin));
            }
        }
        if let (Some(a), Some(b), Some(fa), Some(fb)) = (
            d.mixed(p, DamperDesign::None),
            d.mixed(p, DamperDesign::LumpedMass),
            tc(d, p, DamperDesign::None, TrainKind::Freight),
            tc(d, p, DamperDesign::LumpedMass, TrainKind::Freight),
        ) {
            let n = a.seed_growth_rate_per_pass.len();
            let mix_b: Vec<f64> = (0..n)
                .map(|s| {
                    max(&a.seed_growth_rate_per_pass[s]) - max(&b.seed_growth_rate_per_pass[s])
                })
                .collect();
            let fr_b: Vec<f64> = (0..n)
                .map(|s| peak_growth(fa, s) - peak_growth(fb, s))
                .collect();
            let diff: Vec<f64> = fr_b.iter().zip(&mix_b).map(|(f, m)| f - m).collect();
            effect.push((
                p,
                Stat::of_any(&mix_b),
                Stat::of_any(&fr_b),
                Stat::of_any(&diff),
            ));
        }
    }
    let p24 = "The mixed-traffic growth rate is lower than the growth rates of the individual train types";
    if slower.is_empty() {
        out.push(not_run(24, "§5, Fig. 14", p24));
    } else {
        let v: Vec<Verdict> = slower.iter().map(|x| sign_verdict(&x.2, true)).collect();
        out.push(Claim {
            id: 24,
            topic: "§5, Fig. 14",
            paper: p24,
            measured: format!(
                "lowest single-train peak growth − mixed peak growth, e-6 per passage: {}",
                list(&slower, |x| format!("{} {} {}", x.0.name(), x.1.name(), x.2.show(GROWTH_DISPLAY_SCALE, 2)))
            ),
            verdict: combine(&v),
            reason: format!("{}; {}", "each train's peak sits in a different band, so the share-weighted sum spreads the growth", tally(&v)),
        });
    }
    let p25 =
        "The damper benefit is slightly smaller for mixed traffic than for a single train type";
    if !effect.is_empty() {
        let v: Vec<Verdict> = effect.iter().map(|x| sign_verdict(&x.3, true)).collect();
        out.push(Claim {
            id: 25,
            topic: "§5, Fig. 14",
            paper: p25,
            measured: format!(
                "peak growth reduction by the lumped mass, e-6 per passage: {}",
                list(&effect, |x| format!("{}: mixed {}, freight {}", x.0.name(), x.1.show(GROWTH_DISPLAY_SCALE, 2), x.2.show(GROWTH_DISPLAY_SCALE, 2)))
            ),
            verdict: combine(&v),
            reason: format!(
                "compared with freight, the paper's single-train reference; the mixed-traffic benefit is resolved smaller than the freight benefit in {}/{} pads, larger in {}/{}",
                effect.iter().filter(|x| x.3.called() && x.3.mean > 0.0).count(),
                effect.len(),
                effect.iter().filter(|x| x.3.called() && x.3.mean < 0.0).count(),
                effect.len()
            ),
        });
    }
    out
}
