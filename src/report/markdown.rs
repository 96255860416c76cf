//! `REPORT.md`: formatting only. The claims are evaluated in [`super::claims`]; the
//! parameter-choices table is generated from the model's defaults.

use std::fmt::Write as _;
use std::path::Path;

use super::claims::{Basis, Claim, Verdict, evaluate};
use super::compute::{PaperData, TrackCase};
use super::files::{ReportError, write_file};
use crate::engine::spec::JobSpec;
use crate::engine::spec::PAPER_TRAFFIC_MIX;
use crate::engine::stat::{GROWTH_DISPLAY_SCALE, Stat};
use crate::physics::bands::peak_band;
use crate::physics::damper::DamperParams;
use crate::physics::modal::ModalParams;
use crate::physics::rail_loss::RailLossModel;
use crate::physics::track::{Pads, TrackParams};
use crate::physics::vehicle::TrainKind;
use crate::physics::wear::{TangentialModel, WearParams};

/// REPORT.md's parameter choices: The track and the rail.
fn track_choices() -> Vec<(&'static str, String)> {
    let t = TrackParams::default();
    let r = t.rail;
    let dp = DamperParams::default();
    let e = dp.elastomer;
    vec![
        (
            "Rail section",
            format!(
                "UIC60 A = {:e} m², I = {:e} m⁴, κ = {}, E = {:e} Pa, ν = {}, ρ = {} kg/m³ (paper: 'UIC60', no values)",
                r.area_m2,
                r.second_moment_m4,
                r.shear_coefficient,
                r.youngs_modulus_pa,
                r.poisson,
                r.density_kg_m3
            ),
        ),
        (
            "Rail damping",
            match r.loss_model {
                RailLossModel::Constant => format!(
                    "constant loss factor {} (hysteretic in the frequency domain, per mode in the time domain; paper: none given)",
                    r.loss_factor
                ),
                RailLossModel::StiffnessProportional => format!(
                    "loss factor {} as stiffness-proportional damping at {} Hz (paper: none given)",
                    r.loss_factor, r.loss_reference_hz
                ),
            },
        ),
        (
            "Track",
            format!(
                "{} bays of {} m, {} Timoshenko elements per bay, half-sleeper {} kg, ballast {:e} N/m and {:e} N s/m, pads {:e} N/m soft / {:e} N/m stiff with {:e} N s/m; clamped rail ends carry no sleeper",
                t.bays,
                t.sleeper_spacing_m,
                t.elements_per_bay,
                t.sleeper_mass_kg,
                t.ballast.stiffness_n_per_m,
                t.ballast.damping_n_s_per_m,
                Pads::Soft.spring().stiffness_n_per_m,
                Pads::Stiff.spring().stiffness_n_per_m,
                Pads::Soft.spring().damping_n_s_per_m
            ),
        ),
        (
            "Elastomer",
            format!(
                "k_d = {:e} N/m, k₁ = {:e} N/m, c₁ = {:e} N s/m, k₂ = {:e} N/m, c₂ = {:e} N s/m per bay, a fit to the paper's description (its constants are not given; the paper's Fig. 5 is for 800 Hz tuning; ours tunes the 18 kg absorber to 1027 Hz)",
                e.static_stiffness_n_per_m,
                e.maxwell[0].stiffness_n_per_m,
                e.maxwell[0].damping_n_s_per_m,
                e.maxwell[1].stiffness_n_per_m,
                e.maxwell[1].damping_n_s_per_m
            ),
        ),
        (
            "Maxwell formulation",
            format!(
                "{:?} (internal displacement as a massless state) instead of the paper's 0.2 kg internal masses; docs/model.md §2 shows both give the same receptance",
                dp.formulation
            ),
        ),
    ]
}

/// REPORT.md's parameter choices: The dampers and the modal basis.
fn damper_choices() -> Vec<(&'static str, String)> {
    let dp = DamperParams::default();
    let m = ModalParams::default();
    let (db, cb) = (dp.discrete_beam, dp.continuous_beam);
    vec![
        (
            "Lumped damper",
            if dp.clip_length_m > 0.0 {
                format!(
                    "{} kg per bay centred {} m from a sleeper, clipped over {} m of rail (mass and elastomer shared by the rail nodes the clip covers; paper: a clip-on product, no length given)",
                    dp.lumped_mass_kg, dp.lumped_position_m, dp.clip_length_m
                )
            } else {
                format!(
                    "{} kg per bay on the rail node {} m from a sleeper (a point absorber)",
                    dp.lumped_mass_kg, dp.lumped_position_m
                )
            },
        ),
        (
            "Two-frequency damper (beyond the paper)",
            format!(
                "{} + {} kg per bay tuned to {} and {} Hz, both centred {} m from a sleeper on the same {} m clip; the paper names its test site's product but gives no masses or tunings, so these are railwear's own (the best pair of its decay-rate grid) and the design stays out of the paper's claims",
                dp.two_frequency.masses_kg[0],
                dp.two_frequency.masses_kg[1],
                dp.two_frequency.tunings_hz[0],
                dp.two_frequency.tunings_hz[1],
                dp.two_frequency.position_m,
                dp.clip_length_m
            ),
        ),
        (
            "Discrete beam damper",
            format!(
                "{} m beam, {} kg, EI = {:e} N m², κGA = {:e} N, attached at {:.2} and {:.2} m through half the elastomer each",
                dp.discrete_beam_length_m,
                db.mass_per_length_kg_m * dp.discrete_beam_length_m,
                db.bending_stiffness_n_m2,
                db.shear_stiffness_n,
                dp.discrete_beam_start_m,
                dp.discrete_beam_start_m + dp.discrete_beam_length_m
            ),
        ),
        (
            "Continuous beam damper",
            format!(
                "{} kg/m, EI = {:e} N m², κGA = {:e} N, attached at every rail node through a share of the per-bay elastomer",
                cb.mass_per_length_kg_m, cb.bending_stiffness_n_m2, cb.shear_stiffness_n
            ),
        ),
        (
            "Modal basis",
            format!(
                "first-order (state-space) basis with |λ| ≤ 2π·{} Hz (paper: modes up to 3 kHz), a {} Hz real-mode reduction of the mass-carrying DOFs, static residual correction of the discarded modes: {}",
                m.cutoff_hz, m.reduction_cutoff_hz, m.residual_correction
            ),
        ),
    ]
}

/// The roughness seeds of the run, comma-separated.
fn seed_list(d: &PaperData) -> String {
    d.seeds
        .iter()
        .map(u64::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// REPORT.md's parameter choices: The contact, the wear, the roughness and the traffic.
fn run_choices(d: &PaperData) -> Vec<(&'static str, String)> {
    let w = WearParams::default();
    let j = JobSpec::default();
    let seeds = seed_list(d);
    vec![
        (
            "Mesh artefact",
            "closed-form local static flexibility of a load inside an element added to the interpolated rail displacement (the paper does not mention the artefact)".into(),
        ),
        (
            "Integrator",
            format!(
                "fixed step of {} mm of travel; paper: variable-step routine",
                j.step_m * 1e3
            ),
        ),
        (
            "Contact",
            format!(
                "{:?} contact spring {:e} N/m (paper); loss of contact allowed",
                j.contact, j.contact_stiffness_n_per_m
            ),
        ),
        (
            "Contact filter",
            "Ford & Thompson-type elliptical Hertz filter 2J₁(ka₀)/(ka₀) with the static semi-length, applied to the current profile (paper: 'Ref. [22]')".into(),
        ),
        (
            "Initial roughness",
            format!(
                "{:?} (ISO 3095:2013 / TSI limit − 5 dB; the paper's measured site spectrum is not public), 30 leakage-free sines per band; an ensemble of ChaCha seeds {seeds} (the paper shows one sample)",
                j.initial_roughness.spectrum
            ),
        ),
        (
            "Band estimator",
            format!(
                "window [{}, {}] m, mean and linear trend removed, Hann-windowed FFT, power summed per one-third-octave band",
                j.window.start_m, j.window.end_m
            ),
        ),
        (
            "Wear model",
            format!(
                "**{}** tangential contact (`wear.tangential = {}`; docs/model.md §7.7: the 3D non-steady contact of Kalker's theory on the model's patch, its steady wear and its linear response to load fluctuations applied to Carter's quasi-steady wear, where the paper uses a 2D non-steady model, compared in the section on the tangential contact); contact of width 2b = {} mm; creepage {} (paper); μ = {} (paper: not given); K = {:e} kg/(N m); quadrature sub-step {} mm",
                contact_label(w.tangential),
                serde_json::to_value(w.tangential)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default(),
                w.contact_width_m * 1e3,
                w.creepage,
                w.friction,
                w.coefficient,
                w.quadrature_step_m * 1e3
            ),
        ),
        (
            "Wear application",
            format!(
                "uniform (mean) wear over the window removed; the change faded in/out over {} m at the window ends (raised cosine, docs/model.md §8); one two-wheel passage scaled to {:e} wheel passages (paper: same)",
                j.window.taper_m, d.passes
            ),
        ),
        (
            "Mixed traffic",
            format!(
                "wear per wheel passage combined by share {} (paper: same)",
                PAPER_TRAFFIC_MIX.iter()
                    .map(|(k, s)| format!("{} {s}", k.name()))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ),
    ]
}

/// The parameter choices that differ from or are absent in the paper, from the defaults the
/// engine runs with.
fn choices(d: &PaperData) -> Vec<(&'static str, String)> {
    [track_choices(), damper_choices(), run_choices(d)].concat()
}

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

/// Text safe inside a markdown table cell (a literal `|` escaped).
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// Peak growth rate statistics of one train case over its seeds: (stat, peak bands).
fn peak_stats(d: &PaperData, t: &TrackCase, k: TrainKind) -> Option<(Stat, String)> {
    let c = t.train(k)?;
    let peaks: Vec<f64> = c
        .seeds
        .iter()
        .map(|s| {
            s.growth_rate_per_pass
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .collect();
    let mut bands: Vec<f64> = c
        .seeds
        .iter()
        .map(|s| d.band_nominal_m[peak_band(&s.growth_rate_per_pass)])
        .collect();
    bands.sort_by(|a, b| b.total_cmp(a));
    bands.dedup();
    let bands = bands
        .iter()
        .map(f64::to_string)
        .collect::<Vec<_>>()
        .join(", ");
    Some((Stat::of_any(&peaks), bands))
}

/// Writes `dir/REPORT.md`; returns its file name.
/// REPORT.md: The title, what the run is, the seeds and the summary tally.
fn summary(s: &mut String, d: &PaperData, cl: &[Claim], elapsed_s: f64) {
    let count = |v: Verdict| {
        cl.iter()
            .filter(|c| c.basis() == Basis::Tested && c.verdict == v)
            .count()
    };
    let ids = |b: Basis| {
        cl.iter()
            .filter(|c| c.basis() == b)
            .map(|c| c.id.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let seeds = seed_list(d);
    let _ = writeln!(
        s,
        "# railwear reproduction of Croft, Jones & Thompson (rail dampers and roughness growth)\n"
    );
    let _ = writeln!(
        s,
        "Generated by `railwear paper --out DIR{}` with the canonical parameters (docs/model.md), {}. {}\n",
        if d.quick { " --quick" } else { "" },
        d.made_with.describe(),
        if d.quick {
            "**Quick mode**: soft pads carry the damper variants and three trains; stiff pads are freight-only for none/lumped mass; the evolution is 4 iterations on soft pads; **only 2 roughness seeds**, too few to judge the scatter well. Rows marked 'not run' need the full run."
        } else {
            "Full run: every case of the paper."
        }
    );
    let _ = writeln!(
        s,
        "Every quantity that depends on the initial roughness is computed for {} roughness seeds ({seeds}): one seed is one sample of the random phases, and band levels over the 6 m window scatter by 1–3 dB between seeds. Tables give the ensemble mean ± standard deviation (min…max). **Verdict rule** (the one the studies use, `Stat::called` in `src/engine/stat.rs`): a difference is taken per seed (paired, the same seeds at both cases) and is **called** when the 95 % Student-t interval of its mean over the seeds excludes zero; otherwise it is **within scatter**, not agreement. Figures show ensemble means, except Fig. 13 (first seed). All numbers come from the engine (`Engine::step` on one shared track context per track): a single-train case is one engine step of a one-train scenario, the mixed cases are engine steps of the 44/22/34 mix.\n",
        d.seeds.len()
    );
    let _ = writeln!(s, "## Summary\n");
    let _ = writeln!(
        s,
        "{} tested claims of the paper: **{} agree, {} partly, {} disagree, {} within scatter**{}. Held by construction and not counted as evidence: claims {} (the elastomer is fitted to the paper's own description of it; the contact filter is imposed). Beyond the paper, outside the tally: claims {} (section \"Beyond the paper\").\n",
        cl.iter().filter(|c| c.basis() == Basis::Tested).count(),
        count(Verdict::Agree),
        count(Verdict::Partly),
        count(Verdict::Disagree),
        count(Verdict::WithinScatter),
        if count(Verdict::NotRun) > 0 {
            format!(", {} not run", count(Verdict::NotRun))
        } else {
            String::new()
        },
        ids(Basis::ByConstruction),
        ids(Basis::BeyondPaper)
    );
    let _ = writeln!(
        s,
        "A claim the paper makes for several cases is **agree** only if every case agrees (resolved over the seeds), **partly** if at least one case agrees and not all do — one agreeing case shows the model has the mechanism, the others that it does not hold generally; the reason gives the tally — **disagree** if none agrees and one disagrees, **within scatter** if no case is resolved.\n"
    );
    let _ = writeln!(
        s,
        "Run time: {elapsed_s:.1} s wall clock for computation and drawing (this run); machine: {}.\n",
        machine()
    );
}

/// REPORT.md: The claim table and the claims beyond the paper.
fn claim_tables(s: &mut String, cl: &[Claim]) {
    let _ = writeln!(s, "## Claim table\n");
    let table = |s: &mut String, claims: &mut dyn Iterator<Item = &Claim>| {
        let _ = writeln!(
            s,
            "| # | where | paper | this model | verdict | basis | reason |\n|---|---|---|---|---|---|---|"
        );
        for c in claims {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | **{}** | {} | {} |",
                c.id,
                c.topic,
                c.paper,
                cell(&c.measured),
                c.verdict.text(),
                match c.basis() {
                    Basis::Tested => "tested",
                    Basis::ByConstruction => "by construction",
                    Basis::BeyondPaper => "beyond the paper",
                },
                cell(&c.reason)
            );
        }
    };
    table(
        s,
        &mut cl.iter().filter(|c| c.basis() != Basis::BeyondPaper),
    );
    let _ = writeln!(s, "\n## Beyond the paper\n");
    let _ = writeln!(
        s,
        "Claims the paper does not make, judged the same way and kept out of the tally: the track decay rates (the paper tuned its model against measured ones but shows none), and the two-frequency damper, whose masses and tunings the paper does not give — railwear's pair (600 + 1200 Hz) is its own choice, so its results are properties of this model, not a reproduction.\n"
    );
    table(
        s,
        &mut cl.iter().filter(|c| c.basis() == Basis::BeyondPaper),
    );
}

/// REPORT.md: The pinned–pinned frequencies and wavelengths per track.
fn pinned_pinned_section(s: &mut String, d: &PaperData) {
    let _ = writeln!(s, "\n## Pinned–pinned frequencies and wavelengths\n");
    let _ = writeln!(
        s,
        "| pads | damper | f_pp (Hz) | shift | level at dip (dB re 1 m/N) | V/f_pp freight / regional / ICE (m) |\n|---|---|---|---|---|---|"
    );
    for t in &d.tracks {
        let wl = |k: TrainKind| format!("{:.4}", k.train().speed_m_s / t.pinned_pinned_hz);
        let base = d
            .tracks
            .iter()
            .find(|b| b.pads == t.pads && b.damper == "none")
            .map(|b| b.pinned_pinned_hz);
        let shift = base.map_or("—".to_string(), |b| {
            format!("{:+.0} %", 100.0 * (t.pinned_pinned_hz / b - 1.0))
        });
        let _ = writeln!(
            s,
            "| {} | {} | {:.0} | {shift} | {:.1} | {} / {} / {} |",
            t.pads,
            t.damper,
            t.pinned_pinned_hz,
            t.pinned_pinned_db,
            wl(TrainKind::Freight),
            wl(TrainKind::Regional),
            wl(TrainKind::Ice)
        );
    }
}

/// REPORT.md: The peak growth rates over the seed ensemble.
fn peak_growth_section(s: &mut String, d: &PaperData) {
    let _ = writeln!(
        s,
        "\nf_pp follows the docs/model.md §3 definition (the deepest minimum from 500 to 1400 Hz). With dampers the absorber splits the \
         dip, and the deepest minimum is its lower branch: the model's shift (about −40 %) is far larger than the paper's Fig. 6 shows \
         (the paper does not give its damper constants)."
    );
    let _ = writeln!(
        s,
        "\n## Peak growth rates over the seed ensemble\n\nPeak of the growth rate over the bands, 1e-6 per wheel passage, one step of 2e5 passages; mean ± sd (min…max) over the seeds, and the bands where the peak falls.\n"
    );
    let _ = writeln!(
        s,
        "| pads | damper | train | peak growth (1e-6 per passage) | peak band(s) (m) |\n|---|---|---|---|---|"
    );
    for t in &d.tracks {
        for k in TrainKind::ALL {
            if let Some((st, bands)) = peak_stats(d, t, k) {
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {bands} |",
                    t.pads,
                    t.damper,
                    k.name(),
                    st.show(GROWTH_DISPLAY_SCALE, 2)
                );
            }
        }
    }
    for m in &d.mixed {
        let peaks: Vec<f64> = m
            .seed_growth_rate_per_pass
            .iter()
            .map(|g| g.iter().copied().fold(f64::NEG_INFINITY, f64::max))
            .collect();
        let _ = writeln!(
            s,
            "| {} | {} | mixed | {} | {} |",
            m.pads,
            m.damper,
            Stat::of_any(&peaks).show(GROWTH_DISPLAY_SCALE, 2),
            d.band_nominal_m[peak_band(&m.growth_rate_per_pass)]
        );
    }
}

/// REPORT.md: The multi-iteration evolution against the single step, paired by seed.
fn evolution_section(s: &mut String, d: &PaperData) {
    let _ = writeln!(
        s,
        "\n## Mixed traffic: the paper's single step against the evolution with feedback\n"
    );
    let _ = writeln!(
        s,
        "Mix by wheel passages: {}. The paper's route is one engine iteration of 2e5 passages (forces on the initial profile). \
         The evolution route repeats the step with the forces recomputed on the worn profile. Both run on every seed ({}), so \
         their difference is taken per seed (paired) and judged by the report's verdict rule: the mean over the seeds with its \
         95 % interval, **resolved** when the interval excludes zero. Levels are ensemble means; the peak band is that of the \
         single step's mean growth rate.\n",
        PAPER_TRAFFIC_MIX
            .iter()
            .map(|(k, s)| format!("{} {:.0} %", k.name(), 100.0 * s))
            .collect::<Vec<_>>()
            .join(", "),
        seed_list(d)
    );
    let _ = writeln!(
        s,
        "| pads | damper | iterations × passages | peak band | level after 2e5 at the peak band: one step / evolution (dB re 1 µm) | evolution − one step at the peak band (dB) | largest band difference (dB) |\n|---|---|---|---|---|---|---|"
    );
    for m in &d.mixed {
        let k = peak_band(&m.growth_rate_per_pass);
        // Per band, the per-seed difference evolution − one step after 2e5 passages.
        let diff = |b: usize| {
            let v: Vec<f64> = m
                .seed_levels_db
                .iter()
                .zip(&m.seed_final_levels_db)
                .map(|(evo, one)| {
                    evo.last()
                        .and_then(|l| l.get(b))
                        .copied()
                        .unwrap_or(f64::NAN)
                        - one.get(b).copied().unwrap_or(f64::NAN)
                })
                .collect();
            Stat::of_any(&v)
        };
        let bands = m.final_levels_db.len();
        let largest = (0..bands)
            .map(|b| (b, diff(b)))
            .filter(|(_, st)| st.mean.is_finite())
            .max_by(|a, b| a.1.mean.abs().total_cmp(&b.1.mean.abs()));
        let last = m.levels_db.last().cloned().unwrap_or_default();
        let _ = writeln!(
            s,
            "| {} | {} | {} × {:.0} | {} m | {:.2} / {:.2} | {} | {} |",
            m.pads,
            m.damper,
            m.iterations,
            m.passes_per_iteration,
            d.band_nominal_m[k],
            m.final_levels_db.get(k).copied().unwrap_or(f64::NAN),
            last.get(k).copied().unwrap_or(f64::NAN),
            paired_db(&diff(k)),
            largest.map_or("–".into(), |(b, st)| format!(
                "{} m: {}",
                d.band_nominal_m[b],
                paired_db(&st)
            )),
        );
    }
    let _ = writeln!(
        s,
        "\nThe single step is linear in the wear: per sine component the complex (phasor) amplitude after n passages is \
         A_n = A₀ − n·ΔA, with ΔA the complex amplitude of the wear of one passage at that wavenumber, all computed with the \
         forces of the initial profile. The level is |A_n|: wear in phase with the roughness changes it at first order, wear in \
         quadrature rotates the phasor and also raises |A_n| (at second order). Growth that feeds back through the force is \
         missing. A resolved difference of a few tenths of a dB says the paper's extrapolation is adequate at these wear levels; \
         larger differences mark where the feedback matters (fig16, fig17: ensemble means).\n"
    );
}

/// A paired difference in dB: "mean [low, high], resolved" (or "within scatter"), signed.
fn paired_db(st: &Stat) -> String {
    let verdict = if st.called() {
        "resolved"
    } else {
        "within scatter"
    };
    match st.interval() {
        Some([lo, hi]) => format!("{:+.2} [{lo:+.2}, {hi:+.2}], {verdict}", st.mean),
        None => format!("{:+.2} ({verdict})", st.mean),
    }
}

/// REPORT.md: Where the model disagrees or cannot decide, and why.
fn disagreements_section(s: &mut String, cl: &[Claim]) {
    let _ = writeln!(
        s,
        "## Where the model disagrees or cannot decide, and why\n"
    );
    let mut any = false;
    for c in cl.iter().filter(|c| {
        matches!(
            c.verdict,
            Verdict::Disagree | Verdict::Partly | Verdict::WithinScatter
        )
    }) {
        any = true;
        let _ = writeln!(
            s,
            "- **{}. {}** ({}): {} — {}",
            c.id,
            c.paper,
            c.verdict.text(),
            cell(&c.measured),
            cell(&c.reason)
        );
    }
    if !any {
        let _ = writeln!(s, "- none");
    }
    let _ = writeln!(
        s,
        "\nGeneral causes: the paper's measured initial roughness (Gersthofen) is replaced by ISO 3095 − 5 dB, which changes which band \
         dominates the force and so the peak growth; the damper elastomer and beam constants are not given in the paper and were fitted \
         to its description; μ = 0.3 and the 8 mm contact width are not given; the wear uses quasi-steady Carter theory where the paper \
         uses a non-steady contact model; the paper's 3 kHz modal truncation misses the depth of the stiff-pad dip by ≈ 11 dB \
         (docs/model.md §3), which this model corrects. No parameter was tuned to agree.\n"
    );
}

/// REPORT.md: The parameter choices that differ from or are absent in the paper.
fn choices_section(s: &mut String, d: &PaperData) {
    let _ = writeln!(
        s,
        "## Parameter choices that differ from or are absent in the paper\n\nGenerated from the defaults the engine runs with.\n"
    );
    let _ = writeln!(s, "| item | choice |\n|---|---|");
    for (a, b) in choices(d) {
        let _ = writeln!(s, "| {a} | {} |", cell(&b));
    }
}

/// REPORT.md: The cost of the run.
fn cost_section(s: &mut String, d: &PaperData, elapsed_s: f64) {
    let _ = writeln!(s, "\n## Cost\n");
    let _ = writeln!(
        s,
        "| pads | damper | modal states | context build (s) | single-train steps, all seeds (s) | trains |\n|---|---|---|---|---|---|"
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
            "\nMixed traffic {} / {} (engine, one step per seed + {} iterations on one seed): {:.1} s.",
            m.pads, m.damper, m.iterations, m.elapsed_s
        );
    }
    let _ = writeln!(
        s,
        "\nComputation {:.1} s; whole run {elapsed_s:.1} s (2 worker threads, one track per thread).\n",
        d.compute_s
    );
}

/// REPORT.md: The files written.
fn files_section(s: &mut String, files: &[String]) {
    let _ = writeln!(s, "## Files\n");
    for f in files {
        if f.ends_with(".svg") {
            let _ = writeln!(s, "- [{f}]({f})\n\n  ![{f}]({f})\n");
        } else {
            let _ = writeln!(s, "- [{f}]({f})");
        }
    }
}

pub fn write(
    dir: &Path,
    d: &PaperData,
    elapsed_s: f64,
    files: &[String],
) -> Result<String, ReportError> {
    let cl: Vec<Claim> = evaluate(d);
    let mut s = String::new();
    summary(&mut s, d, &cl, elapsed_s);
    claim_tables(&mut s, &cl);
    contact_section(&mut s, d);
    pinned_pinned_section(&mut s, d);
    peak_growth_section(&mut s, d);
    decay_section(&mut s, d);
    evolution_section(&mut s, d);
    disagreements_section(&mut s, &cl);
    choices_section(&mut s, d);
    cost_section(&mut s, d, elapsed_s);
    files_section(&mut s, files);
    let path = dir.join("REPORT.md");
    write_file(&path, s.as_bytes())?;
    Ok("REPORT.md".into())
}

/// The decay-rate table: every design's 500–2000 Hz mean with both rail damping models, and
/// the undamped tracks against the infinite-track route.
fn decay_section(s: &mut String, d: &PaperData) {
    if d.decay.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        "\n## Track decay rates\n\nVertical decay rate per one-third-octave band (EN 15461 summation, mid-span excitation, 60 m decay track with 16 elements per bay; `docs/decay.md`), Fig. 18. Mean over the 500–2000 Hz bands, dB/m, with the stiffness-proportional rail damping (loss factor 0.02·f/1 kHz) and with the default constant rail loss factor 0.02 (what measurements assume; the two part above ≈ 2 kHz); the arithmetic mean is the one single-figure decay rate every verdict uses, the harmonic mean 1/mean(1/DR) beside it a warning that one slowly decaying band limits the noise benefit (`docs/decay.md`, \"Two means\").\n"
    );
    let _ = writeln!(
        s,
        "| pads | damper | tuning (Hz) | mean 500–2000 Hz | constant loss factor | harmonic mean, constant loss factor | 5 kHz band (model / constant) |\n|---|---|---|---|---|---|---|"
    );
    for c in &d.decay {
        let tuning = if c.tuning_hz.is_empty() {
            "–".to_string()
        } else {
            c.tuning_hz
                .iter()
                .map(|t| format!("{t:.0}"))
                .collect::<Vec<_>>()
                .join(" + ")
        };
        let last = |v: &[f64]| v.last().map_or("–".into(), |x| format!("{x:.2}"));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.2} | {} | {} / {} |",
            c.pads,
            c.damper,
            tuning,
            c.mean_500_2000_db_per_m,
            c.constant_mean_500_2000_db_per_m,
            c.constant_harmonic_mean_500_2000_db_per_m
                .map_or("–".into(), |h| format!("{h:.2}")),
            last(&c.decay_rate_db_per_m),
            last(&c.hysteretic_db_per_m)
        );
    }
    for c in d
        .decay
        .iter()
        .filter(|c| c.infinite_track_db_per_m.is_some())
    {
        if let Some(inf) = &c.infinite_track_db_per_m {
            let (mut worst, mut at) = (0.0f64, 0.0);
            for ((a, b), f) in c.decay_rate_db_per_m.iter().zip(inf).zip(&c.band_centre_hz) {
                let r = (a / b - 1.0).abs();
                if r > worst {
                    worst = r;
                    at = *f;
                }
            }
            let _ = writeln!(
                s,
                "\nCheck, {} pads without dampers: the FE route against the independent infinite-track route (Green's functions on the same discrete supports) differs by at most {:.1} % (at {at:.0} Hz; tolerance 5 % in `tests/physics/decay.rs`: the FE mesh is slightly stiff at the shortest wavelengths).",
                c.pads,
                100.0 * worst
            );
        }
    }
}

/// A short name of a tangential contact model for the report's tables.
fn contact_label(m: TangentialModel) -> &'static str {
    match m {
        TangentialModel::QuasiSteady => "quasi-steady",
        TangentialModel::NonSteady => "non-steady 2D",
        TangentialModel::Kalker3d => "3D march",
        TangentialModel::Linear3d => "linear 3D",
    }
}

/// The section comparing the default tangential contact (linear 3D) with Carter's
/// quasi-steady model and the paper's non-steady 2D one: freight growth over the corrugation
/// bands per track and the lumped-mass damper's reduction of the freight corrugation peak
/// under each, paired by seed. Outside the tally: the claims are judged with the default
/// model; this shows which freight verdicts would move with another.
fn contact_section(s: &mut String, d: &PaperData) {
    use super::claims::{corrugation_peak, sign_verdict};
    use crate::physics::bands::corrugation_bands;
    use crate::physics::damper::DamperDesign;
    let cases: Vec<&TrackCase> = d
        .tracks
        .iter()
        .filter(|t| !t.other_contacts.is_empty())
        .collect();
    if cases.is_empty() {
        return;
    }
    let default = TangentialModel::default();
    let _ = writeln!(
        s,
        "\n## Tangential contact: the default beside Carter's and the paper's model\n"
    );
    let _ = writeln!(
        s,
        "The claims above use the default **{}** contact (the 3D non-steady contact as a linear filter of the load history, docs/model.md §7.7). Beside it, the paper's single freight step is run with Carter's **quasi-steady** model (the default before 2026-12-24, `\"wear\": {{\"tangential\": \"quasi_steady\"}}`) and the paper's own **non-steady 2D** model (`\"non_steady\"`, docs/model.md §7.5) on the undamped and lumped-mass tracks, the same seeds and the same track: growth rate per band, ensemble mean, 10⁻⁶ per wheel passage; corrugation peak mean ± sd (min…max) over the seeds.\n",
        contact_label(default)
    );
    let bands: Vec<usize> = corrugation_bands().collect();
    let head: Vec<String> = bands
        .iter()
        .filter_map(|&i| d.band_nominal_m.get(i).map(|m| format!("{m}")))
        .collect();
    let _ = writeln!(
        s,
        "| pads | damper | model | {} | corrugation peak |\n|---|---|---|{}---|",
        head.join(" | "),
        "---|".repeat(head.len())
    );
    // Every model's per-seed freight growth on track `t`, the default first.
    let models = |t: &TrackCase| -> Vec<(TangentialModel, Vec<Vec<f64>>, Vec<f64>)> {
        let mut out = Vec::new();
        if let Some(c) = t.train(TrainKind::Freight) {
            out.push((
                default,
                c.seeds
                    .iter()
                    .map(|x| x.growth_rate_per_pass.clone())
                    .collect(),
                c.growth_rate_per_pass.clone(),
            ));
        }
        for o in &t.other_contacts {
            out.push((
                o.model,
                o.seed_growth_rate_per_pass.clone(),
                o.growth_rate_per_pass.clone(),
            ));
        }
        out
    };
    for t in &cases {
        for (model, seeds, mean) in models(t) {
            let cells: Vec<String> = bands
                .iter()
                .filter_map(|&i| {
                    mean.get(i)
                        .map(|g| format!("{:.2}", g * GROWTH_DISPLAY_SCALE))
                })
                .collect();
            let peak = Stat::of_any(
                &seeds
                    .iter()
                    .map(|v| corrugation_peak(v))
                    .collect::<Vec<_>>(),
            );
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                t.pads,
                t.damper,
                contact_label(model),
                cells.join(" | "),
                peak.show(GROWTH_DISPLAY_SCALE, 2)
            );
        }
    }
    let _ = writeln!(s);
    for pads in Pads::ALL {
        let find = |dd: DamperDesign| {
            cases
                .iter()
                .find(|t| t.pads == pads.name() && t.damper == dd.name())
        };
        let (Some(base), Some(lumped)) = (find(DamperDesign::None), find(DamperDesign::LumpedMass))
        else {
            continue;
        };
        let word = |r: &Stat| match sign_verdict(r, true) {
            Verdict::Agree => "resolved, lower",
            Verdict::Disagree => "resolved, higher",
            _ => "within scatter",
        };
        let parts: Vec<String> = models(base)
            .into_iter()
            .zip(models(lumped))
            .map(|((m, b, _), (_, l, _))| {
                let r = Stat::of_any(
                    &b.iter()
                        .zip(&l)
                        .map(|(b, l)| 1.0 - corrugation_peak(l) / corrugation_peak(b))
                        .collect::<Vec<_>>(),
                );
                format!("{} % {} ({})", r.show(100.0, 0), contact_label(m), word(&r))
            })
            .collect();
        let _ = writeln!(
            s,
            "- {} pads: the lumped-mass damper lowers the freight corrugation peak by {}.",
            pads.name(),
            parts.join(", ")
        );
    }
    let runs: f64 = d
        .tracks
        .iter()
        .flat_map(|t| t.other_contacts.iter().map(|n| n.elapsed_s))
        .sum();
    let _ = writeln!(
        s,
        "\nThese runs under the other models took {runs:.1} s of the report's compute time. docs/model.md §7.5 compares the models for all three trains.\n"
    );
}
