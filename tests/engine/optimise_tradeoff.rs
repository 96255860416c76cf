//! The optimiser with a noise constraint and its trade-off (`engine::optimise::tradeoff`):
//! the Pareto front of a synthetic problem against a brute-force dominance check, the
//! ε-constraint optimum against a brute-force search, other constraints kept, noise bounds
//! validated, and `railwear tradeoff` through the real binary.

use railwear::engine::optimise::{
    OptimisationResult, TradeOffError, optimise, parse_optimisation, trade_off,
};
use railwear::engine::study::Better;

/// Tuning 400–1400 Hz, corrugation growth against the freight pass-by level at fitting with a
/// decay-rate floor; `noise_max` bounds the noise (the ε of one ε-constraint problem).
fn spec(noise_max: f64) -> String {
    format!(
        r#"{{"name": "noise trade-off",
            "base": {{"track": {{"damper": "lumped_mass"}},
                     "traffic": [{{"train": "freight", "share": 1}}]}},
            "variables": [{{"path": "track.tuning_hz", "min": 400, "max": 1400}}],
            "objective": {{"metric": "peak_corrugation_growth_per_pass"}},
            "constraints": [
                {{"metric": "noise_passby_at_fitting_dba.freight", "max": {noise_max}}},
                {{"metric": "decay_rate_500_2000_db_per_m", "min": 3.0}}],
            "seeds": [1, 2], "budget": 30, "swarm": 6}}"#
    )
}

/// A synthetic track: growth (x − 1000)² · 1e-12 + 1e-6 per passage (least at 1000 Hz), a
/// pass-by level 95 − x/100 dB(A) (quieter as the tuning rises), a decay rate x/300 dB/m
/// (at least 3 dB/m from 900 Hz).
fn synthetic(x: &[f64]) -> Vec<f64> {
    let t = x[0];
    vec![
        (t - 1000.0).powi(2) * 1e-12 + 1e-6,
        95.0 - t / 100.0,
        t / 300.0,
    ]
}

fn run(noise_max: f64) -> OptimisationResult {
    let problem = parse_optimisation(&spec(noise_max))
        .expect("parses")
        .check(10_000)
        .expect("valid");
    optimise(&problem, &synthetic, &|_| {}).expect("runs")
}

#[test]
fn tradeoff_front_is_the_non_dominated_feasible_points_and_the_epsilon_sweep() {
    let r = run(200.0);
    let t = trade_off(&r, "noise_passby_at_fitting_dba.freight").expect("a metric constraint");
    assert_eq!(t.metric_unit, "dB(A)");
    assert_eq!(t.metric_better, Better::Lower);
    assert_eq!(t.points.len(), r.evaluations.len());
    assert_eq!(t.unmeasured, 0);
    // Brute force: a feasible point (decay rate ≥ 3 dB/m) is on the front when no other
    // feasible point is at least as good in both and better in one.
    let feasible: Vec<usize> = (0..t.points.len())
        .filter(|&i| t.points[i].variables[0] / 300.0 >= 3.0)
        .collect();
    assert!(feasible.len() >= 3, "{} feasible", feasible.len());
    for (i, p) in t.points.iter().enumerate() {
        assert_eq!(p.feasible, feasible.contains(&i), "point {i}");
        let dominated = feasible.iter().any(|&j| {
            let q = &t.points[j];
            q.objective <= p.objective
                && q.metric <= p.metric
                && (q.objective < p.objective || q.metric < p.metric)
        });
        // Points with identical values (a cached tuning) count once.
        let duplicate_before = t.points[..i]
            .iter()
            .any(|q| q.feasible && q.objective == p.objective && q.metric == p.metric);
        assert_eq!(
            p.on_front,
            p.feasible && !dominated && !duplicate_before,
            "point {i}: tuning {} Hz",
            p.variables[0]
        );
    }
    // The analytic front: tunings from the growth minimum (1000 Hz) up; nothing below the
    // best evaluated tuning under 1000 Hz.
    let best_below = t
        .points
        .iter()
        .filter(|p| p.feasible && p.variables[0] <= 1000.0)
        .map(|p| p.variables[0])
        .fold(f64::NEG_INFINITY, f64::max);
    for s in &t.front {
        let tuning = t.points[s.point].variables[0];
        assert!(tuning >= best_below.min(1000.0), "{tuning}");
    }
    // In the metric's order from the quietest, each step louder and with less growth.
    for w in t.front.windows(2) {
        assert!(w[1].epsilon > w[0].epsilon && w[1].objective < w[0].objective);
    }
    // The ε-constraint optimum over the evaluated points, against a brute-force search.
    for eps in [80.0, 82.0, 84.5, 86.0, 90.0] {
        let brute = feasible
            .iter()
            .filter(|&&i| t.points[i].metric <= eps)
            .min_by(|&&a, &&b| t.points[a].objective.total_cmp(&t.points[b].objective))
            .map(|&i| t.points[i].objective);
        assert_eq!(
            t.best_within(eps).map(|i| t.points[i].objective),
            brute,
            "ε = {eps} dB(A)"
        );
    }
}

#[test]
fn a_noise_constraint_bounds_the_optimum_and_the_front_agrees() {
    // ε = 85 dB(A): the pass-by level 95 − x/100 ≤ 85 needs x ≥ 1000 Hz, so the optimum is
    // the least-growth evaluated tuning at or above 1000 Hz.
    let r = run(85.0);
    let best = r.best_evaluation().expect("a feasible point");
    assert!(best.variables[0] >= 1000.0, "{:?}", best.variables);
    assert!(best.constraints[0].expect("noise") <= 85.0);
    let t = trade_off(&r, "noise_passby_at_fitting_dba.freight").expect("trade-off");
    let i = t.best_within(85.0).expect("a point within 85 dB(A)");
    assert_eq!(Some(t.points[i].objective), best.objective);
}

#[test]
fn tradeoff_of_a_metric_that_is_not_a_constraint_names_the_allowed_ones() {
    let r = run(200.0);
    let TradeOffError::UnknownMetric(why) = trade_off(&r, "noise_day_at_fitting_dba")
        .expect_err("not a constraint of this optimisation");
    assert!(
        why.contains("noise_passby_at_fitting_dba.freight")
            && why.contains("decay_rate_500_2000_db_per_m"),
        "{why}"
    );
}

#[test]
fn noise_constraint_bounds_outside_0_to_200_dba_are_refused_naming_the_bound() {
    for (bound, field) in [(-5.0, "constraints[0].max"), (250.0, "constraints[0].max")] {
        let e = parse_optimisation(&spec(bound))
            .expect("parses")
            .check(10_000)
            .expect_err("out of range");
        assert_eq!(e.field, field);
        assert!(e.message.contains("0 to 200 dB(A)"), "{}", e.message);
    }
    // A day level needs trains per day: with shares alone it is not a metric of the traffic.
    let e = parse_optimisation(&spec(90.0).replace(
        "noise_passby_at_fitting_dba.freight",
        "noise_day_at_fitting_dba",
    ))
    .expect("parses")
    .check(10_000)
    .expect_err("no day level without trains per day");
    assert_eq!(e.field, "constraints[0].metric");
}

#[test]
fn tradeoff_command_writes_json_and_svg_and_bad_metric_exits_2() {
    let dir = tempfile::tempdir().expect("temp dir");
    let result = dir.path().join("optimisation.json");
    std::fs::write(&result, serde_json::to_vec(&run(200.0)).expect("json")).expect("written");
    let out_dir = dir.path().join("out");
    let out = crate::cli::railwear(&[
        "tradeoff",
        result.to_str().expect("utf-8"),
        "--metric",
        "noise_passby_at_fitting_dba.freight",
        "--out",
        out_dir.to_str().expect("utf-8"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out_dir.join("tradeoff.json")).expect("tradeoff.json"),
    )
    .expect("parses");
    let front = v["front"].as_array().expect("front");
    assert!(front.len() >= 2, "{v}");
    assert_eq!(v["metric_unit"], "dB(A)");
    let svg = std::fs::read_to_string(out_dir.join("tradeoff.svg")).expect("svg");
    assert!(svg.starts_with("<svg") && svg.contains("Pareto front"));
    // Its own provenance, beside an optimisation's provenance.json, which it leaves alone.
    let provenance: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out_dir.join("tradeoff-provenance.json")).expect("provenance"),
    )
    .expect("parses");
    assert_eq!(provenance["command"], "tradeoff");
    assert!(!out_dir.join("provenance.json").exists());
    // The same bytes again.
    let again = crate::cli::railwear(&[
        "tradeoff",
        result.to_str().expect("utf-8"),
        "--metric",
        "noise_passby_at_fitting_dba.freight",
    ]);
    let v2: serde_json::Value = serde_json::from_slice(&again.stdout).expect("stdout json");
    assert_eq!(v, v2);
    for (args, names) in [
        (vec!["--metric", "noise_day_at_fitting_dba"], "--metric"),
        (vec!["--metric", ""], "--metric"),
    ] {
        let mut all = vec!["tradeoff", result.to_str().expect("utf-8")];
        all.extend(args);
        let out = crate::cli::railwear(&all);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(names) && err.contains("one of:"), "{err}");
    }
    let bad = dir.path().join("bad.json");
    std::fs::write(&bad, "{}").expect("written");
    let out = crate::cli::railwear(&["tradeoff", bad.to_str().expect("utf-8"), "--metric", "x"]);
    assert_eq!(out.status.code(), Some(2));
}
