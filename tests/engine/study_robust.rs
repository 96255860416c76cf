//! Robust studies (docs/studies.md, "Robust designs"): the tolerance draws (common random
//! numbers), the conditions and their validation, the condition specs, the weighted
//! statistics, and the robust cells of the results against values computed by hand from
//! made-up run outcomes (no engine runs), aggregated by the function the service and
//! `railwear study` use.
//!
//! The synthetic study: a lumped absorber tuned to 800 or 1000 Hz (points 0, 1), the base
//! spec as baseline (point 2), seeds 1 and 2, site temperatures 0 °C (weight 1) and 20 °C
//! (weight 3), no tolerances: conditions 0 °C (weight 0.25) and 20 °C (0.75). Peak growth
//! by condition and seed:
//!
//! | design   | 0 °C   | 20 °C | expected     | worst  |
//! |----------|--------|-------|--------------|--------|
//! | 800 Hz   | 4, 8   | 2, 6  | 2.5, 6.5     | 4, 8   |
//! | 1000 Hz  | 3, 7   | 3, 5  | 3, 5.5       | 3, 7   |
//! | baseline | 6, 10  | 4, 8  | 4.5, 8.5     | 6, 10  |

use railwear::engine::spec::JobSpec;
use railwear::engine::study::robust_stat::{Spread, weighted_mean, weighted_quantile};
use railwear::engine::study::tolerance::{Distribution, PlusMinus, Sd, Tolerances};
use railwear::engine::study::{
    Better, Expanded, IterationLevels, RobustSpec, RunOutcome, Statistic, StudyResults, aggregate,
    parse_study,
};
use railwear::physics::bands::{BAND_COUNT, ISO3095_LIMIT_DB};
use railwear::physics::damper::DamperDesign;
use serde_json::json;

const T1: f64 = 12.706_204_736_174_705;

fn robust(json: serde_json::Value) -> RobustSpec {
    serde_json::from_value(json).expect("a robust input")
}

#[test]
fn sample_j_draws_the_same_factors_for_every_design_and_only_from_the_seed_and_j() {
    let t = Tolerances {
        elastomer_stiffness: Some(Distribution::Uniform(PlusMinus { plus_minus: 0.1 })),
        absorber_mass: Some(Distribution::Normal(Sd { sd: 0.05 })),
    };
    let a: Vec<_> = (0..64).map(|j| t.sample(7, j)).collect();
    let b: Vec<_> = (0..64).map(|j| t.sample(7, j)).collect();
    assert_eq!(a, b, "deterministic");
    assert_ne!(t.sample(7, 0), t.sample(8, 0), "the seed matters");
    for f in &a {
        assert!((0.9..=1.1).contains(&f.elastomer_stiffness), "{f:?}");
        assert!((0.85..=1.15).contains(&f.absorber_mass), "{f:?}");
    }
    let distinct = a.windows(2).all(|w| w[0] != w[1]);
    assert!(distinct, "each sample its own draw");
    // The stiffness draws do not depend on whether a mass tolerance is given.
    let stiffness_only = Tolerances {
        absorber_mass: None,
        ..t
    };
    for (j, both) in a.iter().enumerate().take(8) {
        let s = stiffness_only.sample(7, j);
        assert_eq!(s.elastomer_stiffness, both.elastomer_stiffness);
        assert_eq!(s.absorber_mass, 1.0);
    }
    // 64 uniform draws on ±10 % spread over most of it, mean near 1.
    let (lo, hi) = a.iter().fold((2.0f64, 0.0f64), |(lo, hi), f| {
        (lo.min(f.elastomer_stiffness), hi.max(f.elastomer_stiffness))
    });
    assert!(lo < 0.93 && hi > 1.07, "{lo} {hi}");
    let mean = a.iter().map(|f| f.elastomer_stiffness).sum::<f64>() / 64.0;
    assert!((mean - 1.0).abs() < 0.02, "{mean}");
    // The normal is truncated at ±3 sd.
    let n = Distribution::Normal(Sd { sd: 0.1 });
    assert_eq!(n.factor(1e-300), 0.7);
    assert!((n.factor(0.5) - 1.0).abs() < 1e-15);
}

#[test]
fn conditions_are_temperatures_times_samples_with_normalised_weights() {
    let c = robust(json!({
        "temperatures": [{"temperature_c": -5, "weight": 1}, {"temperature_c": 25, "weight": 3}],
        "tolerances": {"elastomer_stiffness": {"uniform": {"plus_minus": 0.1}}},
        "samples": 3, "seed": 4
    }))
    .conditions("robust")
    .expect("checks");
    assert_eq!(c.conditions.len(), 6);
    assert_eq!(c.statistic, Statistic::Expected);
    assert_eq!(c.spread, [0.05, 0.95]);
    let weights: Vec<f64> = c.conditions.iter().map(|k| k.weight).collect();
    assert_eq!(
        weights,
        vec![0.25 / 3.0, 0.25 / 3.0, 0.25 / 3.0, 0.25, 0.25, 0.25]
    );
    // Sample j is the same draw at both temperatures.
    assert_eq!(c.conditions[1].factors, c.conditions[4].factors);
    assert_eq!(c.conditions[4].sample, Some(1));
    assert_eq!(c.conditions[4].temperature_c, 25.0);
    // Without anything: the reference 20 °C alone, nominal.
    let plain = robust(json!({})).conditions("robust").expect("checks");
    assert_eq!(plain.conditions.len(), 1);
    assert_eq!(plain.conditions[0].temperature_c, 20.0);
    assert_eq!(plain.conditions[0].sample, None);
    // Tolerances without samples: the default 8.
    let eight = robust(json!({"tolerances": {"absorber_mass": {"normal": {"sd": 0.02}}}}))
        .conditions("robust")
        .expect("checks");
    assert_eq!(eight.conditions.len(), 8);
}

#[test]
fn bad_robust_inputs_name_the_field_and_the_allowed_range() {
    let refused = |j: serde_json::Value| robust(j).conditions("robust").expect_err("refused");
    let e = refused(json!({"temperatures": [{"temperature_c": 61, "weight": 1}]}));
    assert_eq!(e.field, "robust.temperatures[0].temperature_c");
    assert!(e.message.contains("-40 to 60"), "{}", e.message);
    let e = refused(
        json!({"temperatures": [{"temperature_c": 0, "weight": 1}, {"temperature_c": 5, "weight": -1}]}),
    );
    assert_eq!(e.field, "robust.temperatures[1].weight");
    let e = refused(json!({"temperatures": [{"temperature_c": 0, "weight": 0}]}));
    assert_eq!(e.field, "robust.temperatures");
    let e = refused(json!({"temperatures": []}));
    assert_eq!(e.field, "robust.temperatures");
    let e = refused(json!({"samples": 4}));
    assert_eq!(e.field, "robust.samples");
    let e = refused(json!({"tolerances": {"absorber_mass": {"uniform": {"plus_minus": 0.95}}}}));
    assert_eq!(
        e.field,
        "robust.tolerances.absorber_mass.uniform.plus_minus"
    );
    let e = refused(json!({"tolerances": {"elastomer_stiffness": {"normal": {"sd": 0.3}}}}));
    assert_eq!(e.field, "robust.tolerances.elastomer_stiffness.normal.sd");
    let e =
        refused(json!({"tolerances": {"absorber_mass": {"normal": {"sd": 0.1}}}, "samples": 65}));
    assert_eq!(e.field, "robust.samples");
    let e = refused(json!({"statistic": {"quantile": 1.5}}));
    assert_eq!(e.field, "robust.statistic.quantile");
    let e = refused(json!({"spread": [0.9, 0.1]}));
    assert_eq!(e.field, "robust.spread");
    // Through a study: an axis on the temperature beside the site temperatures is refused.
    let e = parse_study(
        r#"{"axes": [{"path": "track.elastomer_temperature_c", "values": [0, 20]}], "robust": {}}"#,
    )
    .expect("parses")
    .expand(100)
    .expect_err("refused");
    assert_eq!(e.field, "axes[0].path");
    let e = parse_study(
        r#"{"base": {"track": {"damper": "two_frequency"}}, "axes": [{"path": "track.pads", "values": ["soft"]}],
            "robust": {"tolerances": {"elastomer_stiffness": {"uniform": {"plus_minus": 0.1}}}, "samples": 2}}"#,
    )
    .expect("parses")
    .expand(100)
    .expect_err("refused");
    assert_eq!(e.field, "robust.tolerances");
}

#[test]
fn a_stiffness_tolerance_scales_the_tuned_elastomer_and_a_mass_tolerance_detunes() {
    let study = parse_study(
        r#"{"base": {"track": {"damper": "lumped_mass", "tuning_hz": 900}, "iterations": 1},
            "axes": [{"path": "track.lumped_mass_kg", "values": [12, 24]}],
            "robust": {"tolerances": {"elastomer_stiffness": {"uniform": {"plus_minus": 0.2}},
                                      "absorber_mass": {"uniform": {"plus_minus": 0.2}}},
                       "samples": 2, "temperatures": [{"temperature_c": 30, "weight": 1}]}}"#,
    )
    .expect("parses")
    .expand(100)
    .expect("expands");
    let conditions = study.robust.clone().expect("robust");
    // Two designs and the baseline, then two conditions of each.
    assert_eq!(study.points.len(), 3 + 3 * 2);
    assert_eq!(study.designs().count(), 3);
    for design in 0..2 {
        let nominal = study.points[design].spec.track.params();
        let tuned = nominal
            .damper
            .reference_tuned_elastomer(nominal.sleeper_spacing_m);
        for k in 0..2 {
            let p = &study.points[study.condition_point(design, k).expect("a condition point")];
            let f = conditions.conditions[k].factors;
            let t = p.spec.track.params();
            assert_eq!(t.damper.tuning_hz, None, "frozen");
            assert_eq!(t.damper.elastomer, tuned.scaled(f.elastomer_stiffness));
            assert_eq!(t.damper.elastomer_temperature_c, 30.0);
            assert_eq!(
                t.damper.lumped_mass_kg,
                nominal.damper.lumped_mass_kg * f.absorber_mass
            );
            // At 20 °C the absorber's frequency moves as √(stiffness / mass) (the elastomer
            // stiffens a little with frequency, hence the loose bound).
            let mut at_ref = t;
            at_ref.damper.elastomer_temperature_c = 20.0;
            let f0 = nominal.damper.natural_frequency_hz(0.6).expect("tuned");
            let f1 = at_ref.damper.natural_frequency_hz(0.6).expect("tuned");
            let want = (f.elastomer_stiffness / f.absorber_mass).sqrt();
            assert!((f1 / f0 / want - 1.0).abs() < 0.05, "{f0} {f1} {want}");
            assert!((f0 - 900.0).abs() < 1.0, "{f0}");
        }
        // The same sample for both designs.
        let a = study.condition_point(0, 1).expect("point");
        let b = study.condition_point(1, 1).expect("point");
        assert_eq!(
            study.points[a].spec.track.lumped_mass_kg / 12.0,
            study.points[b].spec.track.lumped_mass_kg / 24.0
        );
    }
    // The undamped track has nothing to shift or tolerate: its conditions are itself.
    let undamped = parse_study(
        r#"{"axes": [{"path": "track.pads", "values": ["soft"]}],
            "robust": {"tolerances": {"elastomer_stiffness": {"uniform": {"plus_minus": 0.2}}}, "samples": 2,
                       "temperatures": [{"temperature_c": 0, "weight": 1}]}}"#,
    )
    .expect("parses")
    .expand(100)
    .expect("expands");
    let keys: Vec<&String> = undamped.runs.iter().map(|r| &r.key).collect();
    assert!(keys.iter().all(|k| *k == keys[0]), "one distinct run");
    assert_eq!(undamped.points[2].spec.track.damper, DamperDesign::None);
    assert_eq!(
        undamped.points[2].spec,
        JobSpec {
            name: undamped.points[2].spec.name.clone(),
            ..undamped.points[0].spec.clone()
        }
    );
}

#[test]
fn weighted_statistics_match_hand_computed_values() {
    let v = [(4.0, 0.25), (2.0, 0.75)];
    assert_eq!(weighted_mean(&v), Some(2.5));
    assert_eq!(weighted_quantile(&v, 0.5), Some(2.0));
    assert_eq!(weighted_quantile(&v, 0.75), Some(2.0));
    assert_eq!(weighted_quantile(&v, 0.76), Some(4.0));
    assert_eq!(weighted_quantile(&v, 0.0), Some(2.0));
    assert_eq!(Statistic::Worst.of(&v, Better::Lower), Some(4.0));
    assert_eq!(Statistic::Worst.of(&v, Better::Higher), Some(2.0));
    assert_eq!(Statistic::Quantile(0.9).of(&v, Better::Lower), Some(4.0));
    // A condition of weight 0 is not part of the site, even for the worst.
    assert_eq!(
        Statistic::Worst.of(&[(9.0, 0.0), (1.0, 1.0)], Better::Lower),
        Some(1.0)
    );
    assert_eq!(weighted_mean(&[(1.0, 0.0)]), None);
    assert_eq!(weighted_quantile(&[(f64::NAN, 1.0)], 0.5), None);
    let s = Spread::of(&[(6.0, 0.25), (4.0, 0.75)], [0.05, 0.95]).expect("spread");
    assert_eq!((s.min, s.max, s.low, s.high), (4.0, 6.0, 4.0, 6.0));
}

fn synthetic(statistic: &str) -> Expanded {
    parse_study(&format!(
        r#"{{"name": "robust", "base": {{"traffic": [{{"train": "regional", "share": 1.0}}],
            "track": {{"damper": "lumped_mass"}}, "iterations": 1, "passes_per_iteration": 1e4}},
            "axes": [{{"path": "track.tuning_hz", "values": [800, 1000]}}], "seeds": 2,
            "robust": {{"temperatures": [{{"temperature_c": 0, "weight": 1}}, {{"temperature_c": 20, "weight": 3}}],
                        "statistic": {statistic}}}}}"#
    ))
    .and_then(|s| s.expand(100))
    .expect("expands")
}

/// A run whose last growth rates peak at `peak` (0.5 elsewhere).
fn outcome(point: usize, seed: u64, peak: f64) -> RunOutcome {
    let mut growth = vec![0.5; BAND_COUNT];
    growth[8] = peak;
    RunOutcome {
        point,
        seed,
        problem: None,
        initial_db: ISO3095_LIMIT_DB.iter().map(|l| l - 5.0).collect(),
        iterations: vec![IterationLevels {
            cumulative_passes: 1e4,
            roughness_db: ISO3095_LIMIT_DB.iter().map(|l| l - 1.0).collect(),
            growth_per_pass: growth,
        }],
        force_leading_db: vec![],
    }
}

/// Nominal (points 0–2: 2, 6 / 3, 5 / 4, 8) and the conditions of the table above.
fn outcomes(study: &Expanded) -> Vec<RunOutcome> {
    let nominal = [[2.0, 6.0], [3.0, 5.0], [4.0, 8.0]];
    let by_condition = [
        [[4.0, 8.0], [2.0, 6.0]],
        [[3.0, 7.0], [3.0, 5.0]],
        [[6.0, 10.0], [4.0, 8.0]],
    ];
    let mut out = Vec::new();
    for d in 0..3 {
        for s in 0..2 {
            out.push(outcome(d, s as u64 + 1, nominal[d][s]));
            for (k, values) in by_condition[d].iter().enumerate() {
                let p = study.condition_point(d, k).expect("condition point");
                out.push(outcome(p, s as u64 + 1, values[s]));
            }
        }
    }
    out
}

fn results(study: &Expanded) -> StudyResults {
    let facts = vec![crate::study::facts(3.0); study.points.len()];
    aggregate(study, &facts, &outcomes(study))
}

fn column(r: &StudyResults) -> usize {
    r.columns
        .iter()
        .position(|c| c.name == "peak_growth_per_pass")
        .expect("column")
}

#[test]
fn robust_cells_are_the_weighted_statistic_per_seed_paired_with_the_baseline() {
    let study = synthetic("\"expected\"");
    let r = results(&study);
    let c = column(&r);
    assert_eq!(r.rows.len(), 3, "one row per design");
    let cell = |row: usize| {
        r.rows[row].robust.as_ref().expect("robust cells")[c]
            .clone()
            .expect("a cell")
    };
    assert_eq!(cell(0).by_seed, vec![Some(2.5), Some(6.5)]);
    assert_eq!(cell(1).by_seed, vec![Some(3.0), Some(5.5)]);
    assert_eq!(cell(2).by_seed, vec![Some(4.5), Some(8.5)]);
    assert_eq!(cell(0).stat.expect("stat").mean, 4.5);
    assert_eq!(cell(0).by_condition, vec![Some(6.0), Some(4.0)]);
    let s = cell(0).spread.expect("spread");
    assert_eq!((s.min, s.max, s.low, s.high), (4.0, 6.0, 4.0, 6.0));
    // 800 Hz − baseline: −2 on both seeds (called); 1000 Hz: −1.5 and −3.
    let p = cell(0).paired.expect("paired");
    assert_eq!((p.pairs, p.mean, p.sd), (2, -2.0, 0.0));
    assert!(p.called);
    let p = cell(1).paired.expect("paired");
    assert_eq!(p.mean, -2.25);
    let sd = 1.5 / 2f64.sqrt();
    assert!((p.sd - sd).abs() < 1e-15);
    let [lo, hi] = p.interval.expect("interval");
    let half = T1 * sd / 2f64.sqrt();
    assert!((lo - (-2.25 - half)).abs() < 1e-9 && (hi - (-2.25 + half)).abs() < 1e-9);
    assert!(!p.called);
    assert_eq!(cell(1).difference, Some(4.25 - 6.5));
    assert_eq!(cell(2).paired, None, "the baseline's own row");
    // The nominal cells are the nominal runs.
    assert_eq!(r.rows[0].metrics[c].by_seed, vec![Some(2.0), Some(6.0)]);
    // Best by the robust mean: 1000 Hz (4.25), 800 Hz (4.5) not told apart from it.
    let rb = r.robust.as_ref().expect("robust results");
    let best = rb
        .best
        .iter()
        .find(|b| b.metric == "peak_growth_per_pass")
        .expect("best");
    assert_eq!((best.point, best.mean), (Some(1), Some(4.25)));
    assert_eq!(best.tied, vec![0]);
    assert_eq!(rb.conditions.len(), 2);
    // By the nominal means 800 Hz (4) is best.
    let nominal = r.best_of("peak_growth_per_pass").expect("best");
    assert_eq!(nominal.point, Some(0));
    // The Markdown's robust table (growth in 10⁻⁶ per passage) and the CSV's robust columns.
    let md = r.to_markdown();
    assert!(
        md.contains("**Robust values** (expected value over 2 conditions"),
        "{md}"
    );
    assert!(md.contains("| 1 | 4250000.000 ± "), "{md}");
    assert!(
        md.contains("Δ -2000000.000 [-2000000.000, -2000000.000] * [4000000.000…6000000.000]"),
        "{md}"
    );
    let csv = r.to_csv();
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    let at = header
        .iter()
        .position(|h| *h == "peak_growth_per_pass.robust_mean")
        .expect("a robust column");
    let row1: Vec<&str> = csv.lines().nth(2).expect("row 1").split(',').collect();
    assert_eq!(row1[at].parse::<f64>().ok(), Some(4.25));
    let best_at = header
        .iter()
        .position(|h| *h == "peak_growth_per_pass.robust_best")
        .expect("a robust best column");
    assert_eq!(row1[best_at], "best");
}

#[test]
fn the_worst_and_a_quantile_read_the_bad_tail() {
    let c_of = |statistic: &str, row: usize| {
        let study = synthetic(statistic);
        let r = results(&study);
        let c = column(&r);
        r.rows[row].robust.as_ref().expect("robust")[c]
            .clone()
            .expect("cell")
            .by_seed
    };
    assert_eq!(c_of("\"worst\"", 0), vec![Some(4.0), Some(8.0)]);
    assert_eq!(c_of("\"worst\"", 2), vec![Some(6.0), Some(10.0)]);
    // The weighted median is the 20 °C value (weight 0.75); the 0.9 quantile the 0 °C one.
    assert_eq!(c_of("{\"quantile\": 0.5}", 0), vec![Some(2.0), Some(6.0)]);
    assert_eq!(c_of("{\"quantile\": 0.9}", 1), vec![Some(3.0), Some(7.0)]);
}

#[test]
fn a_missing_condition_run_leaves_that_seed_without_a_robust_value() {
    let study = synthetic("\"expected\"");
    let p = study.condition_point(0, 0).expect("point");
    let outcomes: Vec<RunOutcome> = outcomes(&study)
        .into_iter()
        .filter(|o| !(o.point == p && o.seed == 2))
        .collect();
    let facts = vec![crate::study::facts(3.0); study.points.len()];
    let r = aggregate(&study, &facts, &outcomes);
    let c = column(&r);
    let cell = r.rows[0].robust.as_ref().expect("robust")[c]
        .clone()
        .expect("cell");
    assert_eq!(cell.by_seed, vec![Some(2.5), None]);
    assert_eq!(cell.paired.expect("paired").pairs, 1);
}

/// Without a robust input nothing changes: the same rows as a robust study's nominal rows,
/// and no `robust` in the JSON.
#[test]
fn without_a_robust_input_the_results_are_as_before() {
    let plain = parse_study(
        r#"{"name": "robust", "base": {"traffic": [{"train": "regional", "share": 1.0}],
            "track": {"damper": "lumped_mass"}, "iterations": 1, "passes_per_iteration": 1e4},
            "axes": [{"path": "track.tuning_hz", "values": [800, 1000]}], "seeds": 2}"#,
    )
    .and_then(|s| s.expand(100))
    .expect("expands");
    assert_eq!(plain.points.len(), 3);
    assert!(plain.robust.is_none());
    let robust = synthetic("\"expected\"");
    let all = outcomes(&robust);
    let facts = vec![crate::study::facts(3.0); 3];
    let mine: Vec<RunOutcome> = all.iter().filter(|o| o.point < 3).cloned().collect();
    let r = aggregate(&plain, &facts, &mine);
    let with = results(&robust);
    for (a, b) in r.rows.iter().zip(&with.rows) {
        assert_eq!(a.metrics, b.metrics);
        assert!(a.robust.is_none());
    }
    assert_eq!(r.best, with.best);
    let text = serde_json::to_string(&r).expect("json");
    assert!(!text.contains("robust\""), "{text}");
    assert!(!r.to_csv().contains("robust") && !r.to_markdown().contains("Robust"));
    // Nor does the study as stored gain a field.
    let spec = serde_json::to_string(&plain.spec).expect("json");
    assert!(!spec.contains("\"robust\":"), "{spec}");
    let points = serde_json::to_string(&plain.points).expect("json");
    assert!(!points.contains("condition"), "{points}");
    // The runs of the designs are the runs they were (same keys).
    for (a, b) in plain.runs.iter().zip(&robust.runs) {
        assert_eq!(a.key, b.key);
    }
}

/// Runs `railwear study` on `spec` and parses its results.json.
fn run_study(spec: &str) -> serde_json::Value {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("study.json");
    std::fs::write(&path, spec).expect("spec written");
    let out = dir.path().join("out");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(["study", path.to_str().expect("utf-8"), "--quiet", "--out"])
        .arg(&out)
        .output()
        .expect("binary runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).expect("results"))
            .expect("parses");
    // The CSV's header line, for the tests of its columns.
    let csv = std::fs::read_to_string(out.join("results.csv")).expect("csv");
    v["csv_header"] = json!(csv.lines().next().unwrap_or(""));
    v
}

const BASE: &str = r#"{"track": {"damper": "lumped_mass", "clip_length_m": 0}, "iterations": 1,
    "passes_per_iteration": 1000, "traffic": [{"train": "freight", "share": 1}]}"#;

/// Through the engine: a robust input at the reference 20 °C alone leaves the nominal rows
/// as the plain study's, bit for bit, and its robust value is the nominal value (the same
/// run).
#[test]
fn a_robust_study_at_the_reference_alone_is_the_plain_study_bit_for_bit() {
    let axes = r#"[{"path": "track.tuning_hz", "values": [900]}]"#;
    let baseline = r#"{"set": {"track.damper": "none", "track.tuning_hz": null}}"#;
    let plain = run_study(&format!(
        r#"{{"base": {BASE}, "axes": {axes}, "seeds": [1], "baseline": {baseline}}}"#
    ));
    let reference = run_study(&format!(
        r#"{{"base": {BASE}, "axes": {axes}, "seeds": [1], "baseline": {baseline},
            "robust": {{"temperatures": [{{"temperature_c": 20, "weight": 1}}]}}}}"#
    ));
    assert!(plain.get("robust").is_none());
    let header = |v: &serde_json::Value| v["csv_header"].as_str().unwrap_or("").to_string();
    assert!(!header(&plain).contains("robust"), "{}", header(&plain));
    assert!(
        header(&reference).starts_with(&header(&plain))
            && header(&reference).contains(",peak_corrugation_growth_per_pass.robust_mean,"),
        "{}",
        header(&reference)
    );
    let rows = |v: &serde_json::Value| v["rows"].as_array().expect("rows").clone();
    assert_eq!(rows(&plain).len(), 2);
    assert_eq!(rows(&reference).len(), 2);
    for (a, b) in rows(&plain).iter().zip(&rows(&reference)) {
        assert_eq!(a["metrics"], b["metrics"], "nominal rows bit for bit");
        assert!(a.get("robust").is_none());
        let cells = b["robust"].as_array().expect("robust cells");
        for (m, r) in a["metrics"].as_array().expect("metrics").iter().zip(cells) {
            if !r.is_null() {
                assert_eq!(m["by_seed"], r["by_seed"], "{m} {r}");
            }
        }
    }
}

/// Site temperatures and a stiffness tolerance give every design its conditions, paired with
/// the undamped baseline, judged by the worst.
#[test]
fn a_small_robust_study_over_site_temperatures_and_a_tolerance_runs() {
    let axes = r#"[{"path": "track.tuning_hz", "values": [900]}]"#;
    let baseline = r#"{"set": {"track.damper": "none", "track.tuning_hz": null}}"#;
    let rows = |v: &serde_json::Value| v["rows"].as_array().expect("rows").clone();
    let started = std::time::Instant::now();
    let site = run_study(&format!(
        r#"{{"base": {BASE}, "axes": {axes}, "seeds": [1, 2], "baseline": {baseline},
            "robust": {{"temperatures": [{{"temperature_c": 0, "weight": 1}}, {{"temperature_c": 40, "weight": 1}}],
                        "tolerances": {{"elastomer_stiffness": {{"uniform": {{"plus_minus": 0.1}}}}}},
                        "samples": 1, "statistic": "worst"}}}}"#
    ));
    eprintln!("robust study: {:.1} s", started.elapsed().as_secs_f64());
    let r = &site["robust"];
    assert_eq!(r["conditions"].as_array().map(Vec::len), Some(2));
    let stiffness = r["conditions"][0]["factors"]["elastomer_stiffness"]
        .as_f64()
        .expect("factor");
    assert!(
        stiffness != 1.0 && (0.9..=1.1).contains(&stiffness),
        "{stiffness}"
    );
    assert_eq!(
        r["conditions"][1]["factors"]["elastomer_stiffness"].as_f64(),
        Some(stiffness)
    );
    assert_eq!(r["statistic"], "worst");
    let c = site["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c[0] == "peak_corrugation_growth_per_pass")
        .expect("column");
    let design = &rows(&site)[0]["robust"][c];
    let by_condition: Vec<f64> = design["by_condition"]
        .as_array()
        .expect("by condition")
        .iter()
        .map(|v| v.as_f64().expect("a value"))
        .collect();
    assert_eq!(by_condition.len(), 2);
    // Cold and warm elastomers differ.
    assert!(
        by_condition.windows(2).any(|w| w[0] != w[1]),
        "{by_condition:?}"
    );
    let worst: Vec<f64> = design["by_seed"]
        .as_array()
        .expect("by seed")
        .iter()
        .map(|v| v.as_f64().expect("a value"))
        .collect();
    let nominal: Vec<f64> = rows(&site)[0]["metrics"][c]["by_seed"]
        .as_array()
        .expect("by seed")
        .iter()
        .map(|v| v.as_f64().expect("a value"))
        .collect();
    assert_eq!(worst.len(), 2);
    assert!(worst.iter().chain(&nominal).all(|v| v.is_finite()));
    // The mean of the per-seed worst is at least the worst condition's mean; the spread's
    // ends are the extreme condition means.
    let largest = by_condition
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let smallest = by_condition.iter().copied().fold(f64::INFINITY, f64::min);
    let mean_worst = (worst[0] + worst[1]) / 2.0;
    assert!(
        mean_worst >= largest * (1.0 - 1e-12),
        "{mean_worst} {largest}"
    );
    assert_eq!(design["spread"]["max"].as_f64(), Some(largest));
    assert_eq!(design["spread"]["min"].as_f64(), Some(smallest));
    assert_eq!(design["paired"]["pairs"], 2, "{design}");
    assert!(design["paired"]["interval"].is_array(), "{design}");
    // The undamped baseline is the same at every condition.
    let base = &rows(&site)[1]["robust"][c];
    let b: Vec<&serde_json::Value> = base["by_condition"]
        .as_array()
        .expect("by condition")
        .iter()
        .collect();
    assert!(b.iter().all(|v| *v == b[0]), "{base}");
}
