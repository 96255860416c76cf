//! The paired statistics of a study's results against truth computed by hand: run outcomes
//! made up with exactly representable values (no engine runs), aggregated by the same
//! function the service and `railwear study` use.
//!
//! The study: pads soft / stiff × seeds 1, 2, 3, the base spec as the baseline (points 0 soft,
//! 1 stiff, 2 baseline). Peak growth per seed (the seed offsets 0, 10, 20 shared by every
//! point, as common random numbers make them):
//!
//! | seed | baseline | soft (0)    | stiff (1)      |
//! |------|----------|-------------|----------------|
//! | 1    | 5        | 6  (Δ 1)    | 6     (Δ 1)    |
//! | 2    | 15       | 17 (Δ 2)    | 16.25 (Δ 1.25) |
//! | 3    | 25       | 28 (Δ 3)    | 25.75 (Δ 0.75) |

use railwear::engine::study::{
    IterationLevels, Kind, Paired, RunOutcome, StudyResults, TrackFacts, aggregate, parse_study,
};
use railwear::physics::bands::{BAND_COUNT, ISO3095_LIMIT_DB, nominal_centres_m};
use serde_json::{Value, json};

/// t₀.₉₇₅ with 2 and 1 degrees of freedom, from a printed table.
const T2: f64 = 4.302_652_729_911_275;
const T1: f64 = 12.706_204_736_174_705;

const BASELINE: [f64; 3] = [5.0, 15.0, 25.0];
const SOFT: [f64; 3] = [6.0, 17.0, 28.0];
const STIFF: [f64; 3] = [6.0, 16.25, 25.75];

fn study() -> railwear::engine::study::Expanded {
    parse_study(
        r#"{"name": "paired", "base": {"traffic": [{"train": "regional", "share": 1.0}],
            "iterations": 1, "passes_per_iteration": 1e4},
            "axes": [{"path": "track.pads", "values": ["soft", "stiff"]}], "seeds": 3}"#,
    )
    .and_then(|s| s.expand(100))
    .expect("expands")
}

/// Track facts of a regional-train study with the given mean decay rate (dB/m).
pub(crate) fn facts(decay: f64) -> TrackFacts {
    TrackFacts {
        pinned_pinned_hz: None,
        pinned_pinned_level_db: None,
        pinned_pinned_depth_db: None,
        undamped_pinned_pinned_hz: None,
        trains: vec![("regional".to_string(), 37.78)],
        absorber_natural_frequency_hz: None,
        decay_rate_500_2000_db_per_m: Some(decay),
        decay_rate_db_per_m: vec![],
        wheel_passages_per_day: None,
        noise: None,
    }
}

/// A run whose last growth rates peak at `peak` in band `band` (0.5 elsewhere), and whose
/// roughness reaches the limit in the stored iteration (`reached`) or not (then its passages
/// to the limit are extrapolated).
fn outcome(point: usize, seed: u64, peak: f64, band: usize, reached: bool) -> RunOutcome {
    let initial: Vec<f64> = ISO3095_LIMIT_DB.iter().map(|l| l - 5.0).collect();
    let mut levels: Vec<f64> = ISO3095_LIMIT_DB.iter().map(|l| l - 1.0).collect();
    if reached {
        levels[band] = ISO3095_LIMIT_DB[band] + 1.0;
    }
    let mut growth = vec![0.5; BAND_COUNT];
    growth[band] = peak;
    RunOutcome {
        point,
        seed,
        problem: None,
        initial_db: initial,
        iterations: vec![IterationLevels {
            cumulative_passes: 1e4,
            roughness_db: levels,
            growth_per_pass: growth,
        }],
        force_leading_db: vec![],
    }
}

fn failed(point: usize, seed: u64) -> RunOutcome {
    RunOutcome {
        problem: Some("failed: made up".to_string()),
        iterations: vec![],
        ..outcome(point, seed, 1.0, 0, false)
    }
}

/// Every run: peak bands soft 8, 8, 10; stiff 10, 8, 10; baseline 8, 10, 12 (a three-way
/// tie). Soft never reaches the limit (3 extrapolated), stiff only with seed 2
/// extrapolated, the baseline always reaches it.
fn outcomes() -> Vec<RunOutcome> {
    let mut out = Vec::new();
    for s in 0..3 {
        let seed = s as u64 + 1;
        out.push(outcome(0, seed, SOFT[s], [8, 8, 10][s], false));
        out.push(outcome(1, seed, STIFF[s], [10, 8, 10][s], s != 1));
        out.push(outcome(2, seed, BASELINE[s], [8, 10, 12][s], true));
    }
    out
}

fn results(outcomes: &[RunOutcome]) -> StudyResults {
    aggregate(&study(), &[facts(3.0), facts(4.0), facts(3.0)], outcomes)
}

fn col(r: &StudyResults, name: &str) -> usize {
    r.columns
        .iter()
        .position(|c| c.name == name)
        .expect("column")
}

/// Equal to 1e-9 relative: statrs's t quantile agrees with the printed table to ~4e-11.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

#[test]
fn a_paired_interval_matches_the_hand_computed_student_t_interval() {
    let r = results(&outcomes());
    let c = col(&r, "peak_growth_per_pass");
    let soft = &r.rows[0].metrics[c];
    assert_eq!(soft.by_seed, SOFT.map(Some).to_vec());
    let p = soft.paired.expect("paired with the baseline");
    // Differences 1, 2, 3: mean 2, sd 1, half-width t₀.₉₇₅,₂ · 1/√3 = 2.484.
    assert_eq!((p.pairs, p.mean, p.sd), (3, 2.0, 1.0));
    let half = T2 / 3f64.sqrt();
    let [lo, hi] = p.interval.expect("interval");
    assert!(close(lo, 2.0 - half) && close(hi, 2.0 + half), "{lo} {hi}");
    assert!(!p.called, "[−0.48, 4.48] includes zero");
    // The baseline row has no comparison of its own.
    assert_eq!(r.rows[2].metrics[c].paired, None);
    assert_eq!(r.rows[2].metrics[c].difference, None);
}

#[test]
fn shared_seed_offsets_hide_a_difference_from_the_unpaired_screen_but_not_from_the_paired_one() {
    let r = results(&outcomes());
    let c = col(&r, "peak_growth_per_pass");
    let (stiff, base) = (&r.rows[1].metrics[c], &r.rows[2].metrics[c]);
    let (s, b) = (stiff.stat.expect("stat"), base.stat.expect("stat"));
    // The old screen: |Δ| = 1 against a spread of √(9.88² + 10²) ≈ 14: not beyond it.
    let d = s.mean - b.mean;
    assert_eq!(d, 1.0);
    assert!(d.abs() < (s.sd * s.sd + b.sd * b.sd).sqrt());
    // Paired: differences 1, 1.25, 0.75 — mean 1, sd 0.25, 1 ± 4.303 · 0.25/√3.
    let p = stiff.paired.expect("paired");
    assert_eq!((p.pairs, p.mean, p.sd), (3, 1.0, 0.25));
    let half = T2 * 0.25 / 3f64.sqrt();
    let [lo, hi] = p.interval.expect("interval");
    assert!(close(lo, 1.0 - half) && close(hi, 1.0 + half), "{lo} {hi}");
    assert!(lo > 0.0 && p.called, "[0.38, 1.62] excludes zero");
    // The best (lower) is stiff; soft − stiff = 0, 0.75, 2.25 (mean 1, sd 1.146): its
    // interval 1 ± 2.85 includes zero, so soft cannot be told apart from it.
    let best = r.best_of("peak_growth_per_pass").expect("ranked");
    assert_eq!(
        (best.point, best.mean, best.tied.clone()),
        (Some(1), Some(16.0), vec![0])
    );
    let vs = Paired::of(&r.rows[0].metrics[c].by_seed, &stiff.by_seed).expect("paired");
    assert!(!vs.called && vs.pairs == 3);
    // The marks in the Markdown (growth in 10⁻⁶ per passage) and the CSV.
    let md = r.to_markdown();
    let shown = |p: &Paired| {
        let [lo, hi] = p.interval.expect("interval");
        format!("Δ {:.3} [{:.3}, {:.3}]", p.mean * 1e6, lo * 1e6, hi * 1e6)
    };
    let row = md.lines().find(|l| l.starts_with("| 1 |")).expect("row 1");
    assert!(row.contains(&format!("{} * **best**", shown(&p))), "{row}");
    let soft = r.rows[0].metrics[c].paired.expect("paired");
    let soft_row = md.lines().find(|l| l.starts_with("| 0 |")).expect("row 0");
    assert!(
        soft_row.contains(&format!("{} ≈best", shown(&soft))),
        "{soft_row}"
    );
    let csv = r.to_csv();
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    let line: Vec<&str> = csv.lines().nth(2).expect("row 1").split(',').collect();
    let field = |name: &str| line[header.iter().position(|h| *h == name).expect(name)];
    assert_eq!(field("peak_growth_per_pass.pairs"), "3");
    assert_eq!(field("peak_growth_per_pass.paired_mean"), "1e0");
    assert_eq!(field("peak_growth_per_pass.called"), "true");
    assert_eq!(field("peak_growth_per_pass.best"), "best");
}

#[test]
fn only_seeds_that_succeeded_at_both_points_pair_and_one_pair_calls_nothing() {
    let mut runs = outcomes();
    // Stiff's seed 2 fails: seeds 1 and 3 pair (differences 1, 0.75).
    let i = runs
        .iter()
        .position(|o| o.point == 1 && o.seed == 2)
        .expect("run");
    runs[i] = failed(1, 2);
    let r = results(&runs);
    let c = col(&r, "peak_growth_per_pass");
    let p = r.rows[1].metrics[c].paired.expect("paired");
    let sd = 0.125f64 * 2f64.sqrt();
    assert_eq!(p.pairs, 2);
    assert!(close(p.mean, 0.875) && close(p.sd, sd), "{p:?}");
    let [lo, hi] = p.interval.expect("interval");
    let half = T1 * sd / 2f64.sqrt();
    assert!(
        close(lo, 0.875 - half) && close(hi, 0.875 + half),
        "{lo} {hi}"
    );
    assert!(!p.called);
    assert_eq!(r.rows[1].succeeded, 2);
    assert!(r.to_markdown().contains("(2 pairs)"));
    // Seed 3 fails too: one pair, no interval, not called.
    let j = runs
        .iter()
        .position(|o| o.point == 1 && o.seed == 3)
        .expect("run");
    runs[j] = failed(1, 3);
    let r = results(&runs);
    let p = r.rows[1].metrics[c].paired.expect("paired");
    assert_eq!(
        (p.pairs, p.mean, p.interval, p.called),
        (1, 1.0, None, false)
    );
    assert!(r.to_markdown().contains("(no interval)"));
}

#[test]
fn the_peak_band_is_the_band_most_seeds_peak_in_with_its_count() {
    let r = results(&outcomes());
    let c = col(&r, "peak_growth_band_m");
    assert_eq!(r.columns[c].kind(), Kind::Band);
    let bands = nominal_centres_m();
    let mode = |p: usize| {
        let m = r.rows[p].metrics[c].mode.expect("mode");
        (m.value, m.seeds, m.of)
    };
    assert!((bands[8] - 0.04).abs() < 1e-3, "band 8 is the 0.04 m band");
    assert_eq!(mode(0), (bands[8], 2, 3));
    assert_eq!(mode(1), (bands[10], 2, 3));
    // Three bands once each: the longest wavelength.
    assert_eq!(mode(2), (bands[8], 1, 3));
    for row in &r.rows {
        let cell = &row.metrics[c];
        assert_eq!(
            (cell.stat, cell.paired, cell.difference),
            (None, None, None)
        );
    }
    assert!(
        r.best_of("peak_growth_band_m").is_none(),
        "a band is not ranked"
    );
    let md = r.to_markdown();
    assert!(md.contains(&format!("{:.3} (2/3)", bands[8])), "{md}");
}

#[test]
fn a_deterministic_metric_has_its_exact_difference_and_no_interval() {
    let r = results(&outcomes());
    let c = col(&r, "decay_rate_500_2000_db_per_m");
    assert_eq!(r.columns[c].kind(), Kind::Deterministic);
    let stiff = &r.rows[1].metrics[c];
    assert_eq!((stiff.difference, stiff.paired), (Some(1.0), None));
    assert_eq!(stiff.stat.map(|s| (s.mean, s.sd)), Some((4.0, 0.0)));
    let best = r.best_of("decay_rate_500_2000_db_per_m").expect("ranked");
    assert_eq!((best.point, best.tied.clone()), (Some(1), vec![]));
    let csv = r.to_csv();
    let header = csv.lines().next().expect("header");
    assert!(header.contains("decay_rate_500_2000_db_per_m.value"));
    assert!(!header.contains("decay_rate_500_2000_db_per_m.called"));
    let md = r.to_markdown();
    let row = md.lines().find(|l| l.starts_with("| 1 |")).expect("row 1");
    let decay = row.split('|').rev().nth(1).expect("last cell");
    assert_eq!(decay.trim(), "4.000 (Δ 1.000) **best**");
}

#[test]
fn extrapolated_seeds_are_counted_per_row_and_per_cell_and_marked() {
    let r = results(&outcomes());
    let c = col(&r, "passes_to_limit");
    let counts: Vec<(usize, Option<usize>, bool)> = r
        .rows
        .iter()
        .map(|row| {
            (
                row.extrapolated_seeds,
                row.metrics[c].extrapolated,
                row.passes_to_limit_extrapolated,
            )
        })
        .collect();
    assert_eq!(
        counts,
        [(3, Some(3), true), (1, Some(1), true), (0, Some(0), false)]
    );
    // Interpolated runs reach the limit 5/6 of the way through the iteration.
    let base = &r.rows[2].metrics[c].by_seed;
    assert!(
        base.iter()
            .all(|v| v.is_some_and(|p| close(p, 1e4 * 5.0 / 6.0)))
    );
    // Other metrics do not count extrapolation.
    let g = col(&r, "peak_growth_per_pass");
    assert_eq!(r.rows[0].metrics[g].extrapolated, None);
    let md = r.to_markdown();
    assert!(
        md.lines()
            .any(|l| l.starts_with("| 0 |") && l.contains("†3/3"))
    );
    assert!(
        md.lines()
            .any(|l| l.starts_with("| 1 |") && l.contains("†1/3"))
    );
    assert!(md.contains("†k/n"), "the legend explains the mark");
    let csv = r.to_csv();
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let got: Vec<(&str, &str)> = rows
        .iter()
        .map(|l| {
            (
                l[at("extrapolated_seeds")],
                l[at("passes_to_limit.extrapolated")],
            )
        })
        .collect();
    assert_eq!(got, [("3", "3"), ("1", "1"), ("0", "0")]);
}

#[test]
fn the_results_are_bit_identical_whatever_the_order_of_the_outcomes() {
    let a = results(&outcomes());
    let mut shuffled = outcomes();
    shuffled.reverse();
    shuffled.swap(1, 4);
    let b = results(&shuffled);
    let json = |r: &StudyResults| serde_json::to_vec(r).expect("json");
    assert_eq!(json(&a), json(&b));
    assert_eq!(a.to_csv(), b.to_csv());
    assert_eq!(a.to_markdown(), b.to_markdown());
}

/// Seeds are read as JSON Schema reads an integer (`5.0` is the count five, `[3.0, 7]` the
/// seeds 3 and 7); a fraction, a negative number or a string is refused naming `seeds`.
#[test]
fn seeds_written_as_whole_floats_are_whole_numbers_and_fractions_are_refused() {
    let seeds = |s: &str| {
        parse_study(&format!(
            r#"{{"axes": [{{"path": "track.tuning_hz", "values": [800]}}], "seeds": {s}}}"#
        ))
        .map(|spec| spec.seeds)
    };
    use railwear::engine::study::Seeds;
    assert_eq!(seeds("5.0").expect("5.0"), Some(Seeds::Count(5)));
    assert_eq!(seeds("5").expect("5"), Some(Seeds::Count(5)));
    assert_eq!(
        seeds("[3.0, 7]").expect("[3.0, 7]"),
        Some(Seeds::List(vec![3, 7]))
    );
    for bad in ["5.5", "-1", "\"five\"", "[1, 2.5]", "1e300"] {
        let e = seeds(bad).expect_err(bad);
        assert_eq!(e.field, "seeds", "{bad}: {e}");
        assert!(e.message.contains("whole number"), "{bad}: {e}");
    }
}

/// A range of one step is its start alone, but its stop must still be a value of the field
/// (named as `axes[0].range.stop`); `steps` written `3.0` is three.
#[test]
fn a_one_step_range_checks_its_stop_and_steps_may_be_a_whole_float() {
    let expand = |range: &str| {
        parse_study(&format!(
            r#"{{"axes": [{{"path": "track.tuning_hz", "range": {range}}}]}}"#
        ))
        .and_then(|s| s.expand(400))
    };
    let e = expand(r#"{"start": 800, "stop": 50, "steps": 1}"#).expect_err("stop below 100 Hz");
    assert_eq!(e.field, "axes[0].range.stop", "{e}");
    let varied = |e: &railwear::engine::study::Expanded| -> Vec<Value> {
        e.points
            .iter()
            .filter(|p| !p.baseline)
            .map(|p| p.values[0].clone())
            .collect()
    };
    let one = expand(r#"{"start": 800, "stop": 900, "steps": 1}"#).expect("one step");
    assert_eq!(varied(&one), [json!(800.0)]);
    let three = expand(r#"{"start": 800, "stop": 1000, "steps": 3.0}"#).expect("3.0 steps");
    assert_eq!(varied(&three), [json!(800.0), json!(900.0), json!(1000.0)]);
    let e = expand(r#"{"start": 800, "stop": 1000, "steps": 2.5}"#).expect_err("2.5 steps");
    assert!(e.field.ends_with("steps"), "{e}");
}
