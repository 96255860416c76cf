//! The optimiser through the real engine and binary: one small run (tiny iterations, one seed,
//! a budget of 4) writes its JSON, CSV and charts, and bad input exits 2 naming the field.

use std::process::Command;

fn railwear(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(args)
        .output()
        .expect("binary runs")
}

#[test]
fn optimise_runs_a_small_damper_tuning_through_the_engine() {
    let dir = tempfile::tempdir().expect("temp dir");
    let spec = dir.path().join("spec.json");
    std::fs::write(
        &spec,
        r#"{"name": "tiny",
            "base": {"track": {"damper": "lumped_mass"}, "iterations": 1,
                     "passes_per_iteration": 100000,
                     "traffic": [{"train": "freight", "share": 1}]},
            "variables": [{"path": "track.tuning_hz", "min": 500, "max": 1300}],
            "objective": {"metric": "peak_corrugation_growth_per_pass"},
            "constraints": [{"metric": "decay_rate_500_2000_db_per_m", "min": 0.1}],
            "seeds": [3], "budget": 4, "swarm": 2}"#,
    )
    .expect("spec written");
    let out_dir = dir.path().join("out");
    let started = std::time::Instant::now();
    let out = railwear(&[
        "optimise",
        spec.to_str().expect("utf-8"),
        "--out",
        out_dir.to_str().expect("utf-8"),
        "--quiet",
        "--threads",
        "2",
    ]);
    let seconds = started.elapsed().as_secs_f64();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "stderr: {stderr}");
    eprintln!("{stderr}({seconds:.1} s in all)");
    let text = std::fs::read_to_string(out_dir.join("optimisation.json")).expect("json");
    let v: serde_json::Value = serde_json::from_str(&text).expect("parses");
    let evals = v["evaluations"].as_array().expect("evaluations");
    assert!((1..=4).contains(&evals.len()), "{}", evals.len());
    assert_eq!(v["seeds"], serde_json::json!([3]));
    assert_eq!(v["direction"], "minimise");
    for e in evals {
        let t = e["variables"][0].as_f64().expect("tuning");
        assert!((500.0..=1300.0).contains(&t), "{t}");
        let g = e["objective"].as_f64().expect("measured");
        assert!(g > 0.0 && g < 1.0, "{g}");
        assert!(e["constraints"][0].as_f64().expect("decay rate") > 0.0);
    }
    let best = v["best"].as_u64().expect("a feasible best") as usize;
    let best_g = evals[best]["objective"].as_f64().expect("best");
    assert!(
        evals
            .iter()
            .all(|e| e["objective"].as_f64() >= Some(best_g))
    );
    assert_eq!(v["convergence"].as_array().map(Vec::len), Some(evals.len()));
    let csv = std::fs::read_to_string(out_dir.join("evaluations.csv")).expect("csv");
    assert_eq!(csv.lines().count(), evals.len() + 1);
    assert!(csv.starts_with("evaluation,generation,track.tuning_hz,"));
    // The charts: convergence and one per variable (one here), each an SVG document.
    for file in ["convergence.svg", "variable-0.svg"] {
        let svg = std::fs::read_to_string(out_dir.join(file)).expect(file);
        assert!(
            svg.starts_with("<svg"),
            "{file}: {}",
            &svg[..40.min(svg.len())]
        );
    }
    assert!(!out_dir.join("variable-1.svg").exists());
}

#[test]
fn optimise_bad_input_exits_2_with_one_line_naming_the_field() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (body, field) in [
        (
            r#"{"variables": [{"path": "track.tunning_hz", "min": 500, "max": 900}],
                "objective": {"metric": "peak_growth_per_pass"}, "budget": 4}"#,
            "variables[0].path",
        ),
        (
            r#"{"variables": [{"path": "track.tuning_hz", "min": 900, "max": 500}],
                "objective": {"metric": "peak_growth_per_pass"}, "budget": 4}"#,
            "variables[0].max",
        ),
        (
            r#"{"variables": [{"path": "track.tuning_hz", "min": 500, "max": 900}],
                "objective": {"metric": "peak_growth_per_pass"}, "budget": 4000}"#,
            "budget",
        ),
    ] {
        let spec = dir.path().join("bad.json");
        std::fs::write(&spec, body).expect("written");
        let out = railwear(&["optimise", spec.to_str().expect("utf-8"), "--quiet"]);
        assert_eq!(out.status.code(), Some(2), "{field}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(field), "{field}: {err}");
    }
}

/// Every committed example spec is one a user can run: it parses and passes the same checks
/// the CLI applies (a renamed field or a tightened limit would otherwise break them silently).
#[test]
fn every_example_study_and_optimisation_parses_and_checks() {
    use railwear::engine::optimise::parse_optimisation;
    use railwear::engine::study::parse_study;
    let read = |dir: &str| -> Vec<(String, String)> {
        let mut files: Vec<_> = std::fs::read_dir(dir)
            .expect("examples folder")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "json"))
            .map(|p| {
                let text = std::fs::read_to_string(&p).expect("readable");
                (p.display().to_string(), text)
            })
            .collect();
        files.sort();
        files
    };
    let studies = read(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/studies"));
    assert!(studies.len() >= 3);
    for (path, text) in studies {
        let study = parse_study(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        study
            .expand(100_000)
            .unwrap_or_else(|e| panic!("{path}: {e}"));
    }
    let optimisations = read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/optimisations"
    ));
    assert!(optimisations.len() >= 3);
    for (path, text) in optimisations {
        parse_optimisation(&text)
            .unwrap_or_else(|e| panic!("{path}: {e}"))
            .check(100_000)
            .unwrap_or_else(|e| panic!("{path}: {e}"));
    }
}

/// The optimum's comparisons through the binary, checked against a second route: a study of
/// the grid's points with the same baseline and seeds must report, seed by seed and bit for
/// bit, the values the optimisation's grid and baseline carry.
#[test]
fn optimise_baseline_and_reference_grid_agree_with_a_study_of_the_same_points() {
    let dir = tempfile::tempdir().expect("temp dir");
    // The absorber on one rail node (clip 0): a third of the clip's bodies, half the time
    // of each of its jobs; the two routes agree whatever the attachment.
    let base = r#"{"track": {"damper": "lumped_mass", "clip_length_m": 0}, "iterations": 1,
                   "passes_per_iteration": 100000,
                   "traffic": [{"train": "freight", "share": 1}]}"#;
    let baseline = r#"{"set": {"track.damper": "none", "track.tuning_hz": null}}"#;
    let spec = dir.path().join("optimise.json");
    std::fs::write(
        &spec,
        format!(
            r#"{{"base": {base},
                "variables": [{{"path": "track.tuning_hz", "min": 500, "max": 1300}}],
                "objective": {{"metric": "peak_corrugation_growth_per_pass"}},
                "seeds": [3, 4], "budget": 3, "algorithm": "nelder_mead",
                "baseline": {baseline}, "reference_grid": true}}"#
        ),
    )
    .expect("spec written");
    let v = run_to_json(
        "optimise",
        &spec,
        &dir.path().join("opt"),
        "optimisation.json",
    );
    let c = &v["comparison"];
    let grid = c["grid"]["evaluations"].as_array().expect("grid");
    let tunings: Vec<f64> = grid
        .iter()
        .map(|e| e["variables"][0].as_f64().expect("tuning"))
        .collect();
    assert_eq!(tunings, vec![500.0, 900.0, 1300.0]);
    let paired = &c["baseline"]["optimum_minus_baseline"];
    assert_eq!(paired["pairs"], 2);
    assert!(paired["interval"].is_array(), "{paired}");
    assert_eq!(c["grid"]["optimum_minus_best"]["pairs"], 2);

    let study = dir.path().join("study.json");
    std::fs::write(
        &study,
        format!(
            r#"{{"base": {base},
                "axes": [{{"path": "track.tuning_hz", "values": [500, 900, 1300]}}],
                "seeds": [3, 4], "baseline": {baseline}}}"#
        ),
    )
    .expect("study written");
    let s = run_to_json("study", &study, &dir.path().join("study"), "results.json");
    let col = s["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .position(|c| c[0] == "peak_corrugation_growth_per_pass")
        .expect("column");
    let rows = s["rows"].as_array().expect("rows");
    for (i, e) in grid.iter().enumerate() {
        assert_eq!(
            e["objective_per_seed"], rows[i]["metrics"][col]["by_seed"],
            "grid point {i}"
        );
    }
    let base_row = rows
        .iter()
        .find(|r| r["baseline"] == true)
        .expect("baseline row");
    assert_eq!(
        c["baseline"]["objective_per_seed"],
        base_row["metrics"][col]["by_seed"]
    );
}

/// Runs `railwear COMMAND SPEC --out DIR --quiet`, which must succeed, and parses `DIR/FILE`.
fn run_to_json(
    command: &str,
    spec: &std::path::Path,
    dir: &std::path::Path,
    file: &str,
) -> serde_json::Value {
    let run = railwear(&[
        command,
        spec.to_str().expect("utf-8"),
        "--out",
        dir.to_str().expect("utf-8"),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "railwear {command}: {stderr}");
    let text = std::fs::read_to_string(dir.join(file)).expect("output written");
    serde_json::from_str(&text).expect("output parses")
}

pub(crate) mod unit {
    //! The optimiser on cheap synthetic objectives (no physics): known optima found within a
    //! stated tolerance within the budget, bit-identical reruns, the cache, bad input, and the
    //! result read back from its JSON.

    use railwear::engine::optimise::*;
    use railwear::engine::study::Scale;

    fn problem(json: &str) -> Problem {
        parse_optimisation(json)
            .expect("parses")
            .check(100_000)
            .expect("checks")
    }

    fn run(p: &Problem, f: impl Fn(&[f64]) -> Vec<f64> + Sync) -> OptimisationResult {
        optimise(p, &f, &|_| {}).expect("runs")
    }

    #[test]
    fn optimiser_finds_the_minimum_of_a_parabola_within_5_hz() {
        let p = problem(
            r#"{"base": {"track": {"damper": "lumped_mass"}},
                "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400}],
                "objective": {"metric": "peak_corrugation_growth_per_pass"},
                "budget": 120, "swarm": 6}"#,
        );
        let r = run(&p, |x| {
            vec![1e-6 * (1.0 + ((x[0] - 777.0) / 100.0).powi(2))]
        });
        assert!(r.evaluations.len() <= 120);
        let best = r.best_evaluation().expect("a best point");
        assert!((best.variables[0] - 777.0).abs() < 5.0, "{best:?}");
        assert_eq!(r.convergence.len(), r.evaluations.len());
        // Best-so-far never worsens.
        let c: Vec<f64> = r.convergence.iter().flatten().copied().collect();
        assert!(c.windows(2).all(|w| w[1] <= w[0]));
        assert_eq!(r.direction, Direction::Minimise);
    }

    #[test]
    fn nelder_mead_finds_the_minimum_of_a_bowl_and_stops_in_the_first_basin_of_two() {
        // A smooth 2-D bowl with its minimum at (777 Hz, 17 kg): Nelder–Mead from the box centre
        // finds it within 2 Hz and 0.2 kg (the rounding to 6 digits is far finer) in 80 points.
        let bowl = problem(
            r#"{"base": {"track": {"damper": "lumped_mass"}},
                "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                              {"path": "track.lumped_mass_kg", "min": 6, "max": 30}],
                "objective": {"metric": "peak_corrugation_growth_per_pass"},
                "budget": 80, "algorithm": "nelder_mead"}"#,
        );
        let r = run(&bowl, |x| {
            vec![((x[0] - 777.0) / 100.0).powi(2) + ((x[1] - 17.0) / 5.0).powi(2)]
        });
        assert_eq!(r.algorithm, Algorithm::NelderMead.label());
        let best = r.best_evaluation().expect("a best point");
        assert!((best.variables[0] - 777.0).abs() < 2.0, "{best:?}");
        assert!((best.variables[1] - 17.0).abs() < 0.2, "{best:?}");
        assert_eq!(
            r,
            run(&bowl, |x| {
                vec![((x[0] - 777.0) / 100.0).powi(2) + ((x[1] - 17.0) / 5.0).powi(2)]
            })
        );
        // Two basins, the deeper one (f = 0 at 450 Hz) far from the start, the shallower one
        // (f = 0.75 at 950 Hz) around it: the local method settles in the near one; the swarm
        // reaches the deep one (f < 0.5 only within about 80 Hz of 450 Hz).
        let two = |x: &[f64]| {
            let a = ((x[0] - 450.0) / 100.0).powi(2);
            let b = ((x[0] - 950.0) / 100.0).powi(2);
            vec![(1.0 - (-a).exp()) * (1.5 - 0.75 * (-b).exp())]
        };
        let spec = r#"{"base": {"track": {"damper": "lumped_mass"}},
            "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400}],
            "objective": {"metric": "peak_corrugation_growth_per_pass"},
            "budget": 40, "swarm": 6, "algorithm": "ALG"}"#;
        let local = run(&problem(&spec.replace("ALG", "nelder_mead")), two);
        let global = run(&problem(&spec.replace("ALG", "particle_swarm")), two);
        let best = |r: &OptimisationResult| r.best_evaluation().expect("best").clone();
        let (l, g) = (best(&local), best(&global));
        assert!((l.variables[0] - 950.0).abs() < 20.0, "Nelder–Mead: {l:?}");
        assert!(g.objective.is_some_and(|f| f < 0.5), "swarm: {g:?}");
    }

    #[test]
    fn optimiser_finds_an_optimum_on_two_constraint_boundaries() {
        // Unconstrained minimum at (1000 Hz, 25 kg); the mass cap (field) and the synthetic decay
        // floor (metric g = t / 100 ≥ 10.5, so t ≥ 1050 Hz) move it to the corner (1050, 15).
        let p = problem(
            r#"{"base": {"track": {"damper": "lumped_mass"}},
                "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                              {"path": "track.lumped_mass_kg", "min": 6, "max": 30, "scale": "log"}],
                "objective": {"metric": "peak_corrugation_growth_per_pass"},
                "constraints": [{"field": "track.lumped_mass_kg", "max": 15},
                                {"metric": "decay_rate_500_2000_db_per_m", "min": 10.5}],
                "seeds": 3, "budget": 300, "swarm": 12}"#,
        );
        let r = run(&p, |x| {
            let f = ((x[0] - 1000.0) / 100.0).powi(2) + ((x[1] - 25.0) / 5.0).powi(2);
            vec![f, x[0] / 100.0]
        });
        assert!(r.evaluations.len() <= 300);
        let best = r.best_evaluation().expect("a feasible point");
        assert!(best.feasible);
        let (t, m) = (best.variables[0], best.variables[1]);
        assert!((1050.0..1060.0).contains(&t), "tuning {t}");
        assert!((14.7..=15.0).contains(&m), "mass {m}");
        assert_eq!(best.constraints[0], Some(m));
        assert_eq!(best.objective_per_seed.len(), 3);
        // Infeasible points were evaluated and marked, with their violation.
        assert!(
            r.evaluations
                .iter()
                .any(|e| !e.feasible && e.violation > 0.0)
        );
    }

    #[test]
    fn optimiser_gives_bit_identical_results_for_the_same_spec() {
        let json = r#"{"variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                                     {"path": "track.lumped_mass_kg", "min": 6, "max": 30}],
                       "base": {"track": {"damper": "lumped_mass"}},
                       "objective": {"metric": "passes_to_limit"},
                       "budget": 40, "search_seed": 7}"#;
        let f = |x: &[f64]| vec![1e8 * (x[0] / 1000.0).sin() * x[1].ln()];
        let a = run(&problem(json), f);
        let b = run(&problem(json), f);
        assert_eq!(a, b);
        assert_eq!(
            serde_json::to_string(&a).expect("json"),
            serde_json::to_string(&b).expect("json")
        );
        assert_eq!(a.to_csv(), b.to_csv());
        assert_eq!(a.direction, Direction::Maximise);
        // Another search seed searches other points.
        let c = run(
            &problem(&json.replace("\"search_seed\": 7", "\"search_seed\": 8")),
            f,
        );
        assert_ne!(a.evaluations[0].variables, c.evaluations[0].variables);
    }

    #[test]
    fn optimiser_caches_repeated_integer_points() {
        let p = problem(
            r#"{"variables": [{"path": "track.bays", "min": 40, "max": 44, "integer": true}],
                "objective": {"metric": "peak_growth_per_pass"}, "budget": 50, "swarm": 4}"#,
        );
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let r = run(&p, |x| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            vec![(x[0] - 42.0).abs()]
        });
        // Five whole numbers: at most five evaluations however long the swarm flies.
        assert!(r.evaluations.len() <= 5, "{}", r.evaluations.len());
        assert_eq!(calls.into_inner(), r.evaluations.len());
        assert!(r.cache_hits > 0);
        assert!(r.evaluations.iter().all(|e| e.variables[0].fract() == 0.0));
        assert_eq!(r.best_evaluation().map(|b| b.variables[0]), Some(42.0));
        let json: serde_json::Value =
            serde_json::from_str(&p.point_document(&[42.0]).expect("doc").to_string()).expect("j");
        assert_eq!(json["track"]["bays"], 42);
    }

    #[test]
    fn optimiser_result_is_csv_with_one_line_per_evaluation() {
        let p = problem(
            r#"{"variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400}],
                "base": {"track": {"damper": "lumped_mass"}},
                "objective": {"metric": "final_exceedance_db"},
                "constraints": [{"metric": "decay_rate_500_2000_db_per_m", "min": 5}],
                "seeds": [4, 9], "budget": 8, "swarm": 4}"#,
        );
        let r = run(&p, |x| vec![x[0] / 100.0, x[0] / 100.0]);
        let csv = r.to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), r.evaluations.len() + 1);
        assert_eq!(
            lines[0],
            "evaluation,generation,track.tuning_hz,final_exceedance_db,final_exceedance_db.seed_4,\
             final_exceedance_db.seed_9,constraint_0.decay_rate_500_2000_db_per_m,violation,\
             feasible,best_so_far,problem"
        );
        assert!(lines.iter().all(|l| l.split(',').count() == 11));
        assert!(r.evaluations.len() <= 8);
    }

    #[test]
    fn bad_optimisations_name_the_field_and_the_allowed_range() {
        let base = r#""base": {"track": {"damper": "lumped_mass"}}, "budget": 10"#;
        let field = |body: &str| -> (String, String) {
            let json = format!("{{{base}, {body}}}");
            match parse_optimisation(&json).and_then(|s| s.check(500)) {
                Err(e) => (e.field, e.message),
                Ok(_) => ("ok".into(), String::new()),
            }
        };
        let obj = r#""objective": {"metric": "peak_growth_per_pass"}"#;
        let var = |v: &str| format!(r#""variables": [{v}], {obj}"#);
        let (f, m) = field(&var(
            r#"{"path": "track.tunning_hz", "min": 400, "max": 900}"#,
        ));
        assert_eq!(f, "variables[0].path");
        assert!(m.contains("track.tuning_hz"), "{m}");
        let (f, m) = field(&var(
            r#"{"path": "track.tuning_hz", "min": 900, "max": 400}"#,
        ));
        assert_eq!(f, "variables[0].max");
        assert!(m.contains("> min"), "{m}");
        assert_eq!(
            field(&var(
                r#"{"path": "track.tuning_hz", "min": 900, "max": 900}"#
            ))
            .0,
            "variables[0].max"
        );
        let (f, m) = field(&var(
            r#"{"path": "track.lumped_mass_kg", "min": 0, "max": 30, "scale": "log"}"#,
        ));
        assert_eq!(f, "variables[0].min");
        assert!(m.contains("> 0"), "{m}");
        // The job spec's own range for the field, blamed on the bound that leaves it.
        let (f, m) = field(&var(
            r#"{"path": "track.tuning_hz", "min": 400, "max": 1e6}"#,
        ));
        assert_eq!(f, "variables[0].max");
        assert!(m.contains("5000"), "{m}");
        assert_eq!(
            field(r#""variables": [], "objective": {"metric": "x"}"#).0,
            "variables"
        );
        let ok_var = r#""variables": [{"path": "track.tuning_hz", "min": 400, "max": 900}]"#;
        let (f, m) = field(&format!(r#"{ok_var}, "objective": {{"metric": "growth"}}"#));
        assert_eq!(f, "objective.metric");
        assert!(m.contains("peak_growth_per_pass"), "{m}");
        let (f, m) = field(&format!(r#"{ok_var}, {obj}, "seeds": 100"#));
        assert_eq!(f, "budget");
        assert!(m.contains("1 to 5 evaluations"), "{m}");
        let with = |c: &str| field(&format!(r#"{ok_var}, {obj}, "constraints": [{c}]"#));
        assert_eq!(
            with(r#"{"metric": "decay", "min": 1}"#).0,
            "constraints[0].metric"
        );
        assert_eq!(
            with(r#"{"metric": "decay_rate_500_2000_db_per_m"}"#).0,
            "constraints[0]"
        );
        assert_eq!(
            with(r#"{"field": "track.lumped_mass_kg", "metric": "final_exceedance_db", "max": 1}"#)
                .0,
            "constraints[0]"
        );
        let (f, m) = with(r#"{"field": "track.lumped_mass_kg", "max": 1}"#);
        assert_eq!(f, "constraints[0].field");
        assert!(m.contains("infeasible"), "{m}");
        assert_eq!(
            with(r#"{"field": "track.lumped_mass_kg", "min": 5, "max": 1}"#).0,
            "constraints[0].max"
        );
        assert_eq!(
            with(r#"{"field": "track.pads", "max": 1}"#).0,
            "constraints[0].field"
        );
        assert_eq!(field(&format!(r#"{ok_var}, {obj}, "swarm": 1"#)).0, "swarm");
        assert_eq!(
            field(&format!(r#"{ok_var}, {obj}, "budgett": 1"#)).0,
            "budgett"
        );
        // Budget over the cap of 1000 evaluations.
        let json = format!(r#"{{{ok_var}, {obj}, "budget": 5000}}"#);
        let e = parse_optimisation(&json)
            .and_then(|s| s.check(1_000_000))
            .expect_err("over the cap");
        assert_eq!(e.field, "budget");
    }

    #[test]
    fn reference_grid_has_the_equal_budget_size_reuses_searched_points_and_is_compared() {
        let p = problem(
            r#"{"base": {"track": {"damper": "lumped_mass"}},
                "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                              {"path": "track.lumped_mass_kg", "min": 6, "max": 30}],
                "objective": {"metric": "peak_corrugation_growth_per_pass"},
                "budget": 40, "swarm": 8, "reference_grid": true}"#,
        );
        // 6 × 6 = 36 ≤ 40 < 49: six values per variable, both bounds included.
        assert_eq!(p.grid_size(), 6);
        let grid = p.grid_points();
        assert_eq!(grid.len(), 36);
        assert_eq!(grid[0], vec![400.0, 6.0]);
        assert_eq!(grid[1], vec![400.0, 10.8]);
        assert_eq!(grid[35], vec![1400.0, 30.0]);
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let f = |x: &[f64]| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            vec![((x[0] - 777.0) / 100.0).powi(2) + ((x[1] - 17.0) / 5.0).powi(2)]
        };
        let r = run(&p, f);
        let c = r.comparison.as_ref().expect("a comparison");
        assert!(c.baseline.is_none(), "no baseline was asked for");
        let g = c.grid.as_ref().expect("the grid");
        assert_eq!(g.evaluations.len(), 36);
        // The grid's best is its point nearest the bowl's bottom: (800 Hz, 15.6 kg).
        let best = &g.evaluations[g.best.expect("a best grid point")];
        assert_eq!(best.variables, vec![800.0, 15.6]);
        // Every point was computed once: the search's and the grid's together (a grid point the
        // search had run is taken from it).
        let searched = r.evaluations.len();
        let reused = g
            .evaluations
            .iter()
            .filter(|e| r.evaluations.iter().any(|s| s.variables == e.variables))
            .count();
        assert_eq!(calls.into_inner(), searched + 36 - reused);
        // One seed (the base spec's), so one pair: the difference is the optimum's objective
        // minus the grid's best, exactly, with no interval.
        let o = r.best_evaluation().expect("an optimum");
        let d = g.optimum_minus_best.expect("paired");
        assert_eq!(d.pairs, 1);
        assert_eq!(d.mean, o.objective.expect("o") - best.objective.expect("b"));
        assert!(
            !d.called && d.interval.is_none(),
            "one pair has no interval"
        );
    }

    #[test]
    fn comparison_options_are_checked() {
        let base = r#"{"variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                                     {"path": "track.lumped_mass_kg", "min": 6, "max": 30}],
                       "base": {"track": {"damper": "lumped_mass"}},
                       "objective": {"metric": "peak_growth_per_pass"}, "budget": 3, EXTRA}"#;
        let field = |extra: &str| {
            parse_optimisation(&base.replace("EXTRA", extra))
                .expect("parses")
                .check(100_000)
                .expect_err("rejected")
                .field
        };
        assert_eq!(field(r#""reference_grid": true"#), "reference_grid");
        assert_eq!(field(r#""baseline": {"point": 0}"#), "baseline");
        assert!(
            field(r#""baseline": {"set": {"track.no_such_field": 1}}"#).starts_with("baseline"),
            "an unknown baseline path is blamed on the baseline"
        );
        // A budget of 4 allows the 2 × 2 grid; the undamped track is a valid baseline.
        parse_optimisation(&base.replace("\"budget\": 3", "\"budget\": 4").replace(
            "EXTRA",
            r#""reference_grid": true,
               "baseline": {"set": {"track.damper": "none", "track.tuning_hz": null}}"#,
        ))
        .expect("parses")
        .check(100_000)
        .expect("checks");
    }

    /// A synthetic evaluator whose runs fail at tunings above `above` Hz (a failed point has no
    /// objective and an infinite violation) and otherwise give `f`'s values on every seed.
    pub(crate) struct FailingAbove<F> {
        pub(crate) above: f64,
        pub(crate) f: F,
    }

    impl<F: Fn(&[f64]) -> Vec<f64> + Sync> Evaluate for FailingAbove<F> {
        fn evaluate(&self, p: &Problem, points: &[Vec<f64>]) -> Vec<Measured> {
            points
                .iter()
                .map(|x| {
                    if x[0] > self.above {
                        Measured::failed(p, "synthetic failure")
                    } else {
                        Measured {
                            values: (self.f)(x)
                                .into_iter()
                                .map(|v| vec![Some(v); p.seeds.len()])
                                .collect(),
                            problem: None,
                        }
                    }
                })
                .collect()
        }
    }

    #[test]
    fn a_result_reads_back_from_its_json_equal_and_writes_the_same_bytes() {
        // Everything a result can hold: two variables (one log-scaled), a field and a metric
        // constraint, infeasible and failed points (infinite violation, a problem), the grid and
        // a baseline that this evaluator cannot run (no objective, a problem).
        let p = problem(
            r#"{"name": "round trip",
                "base": {"track": {"damper": "lumped_mass"}},
                "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                              {"path": "track.lumped_mass_kg", "min": 6, "max": 30, "scale": "log"}],
                "objective": {"metric": "peak_corrugation_growth_per_pass"},
                "constraints": [{"field": "track.lumped_mass_kg", "max": 15},
                                {"metric": "decay_rate_500_2000_db_per_m", "min": 10.5}],
                "seeds": [2, 5], "budget": 30, "swarm": 6, "reference_grid": true,
                "baseline": {"set": {"track.damper": "none", "track.tuning_hz": null}}}"#,
        );
        let r = optimise(
            &p,
            &FailingAbove {
                above: 1300.0,
                f: |x: &[f64]| {
                    let f = ((x[0] - 1000.0) / 100.0).powi(2) + ((x[1] - 25.0) / 5.0).powi(2);
                    vec![1e-6 * f, x[0] / 100.0]
                },
            },
            &|_| {},
        )
        .expect("runs");
        let c = r.comparison.as_ref().expect("comparisons");
        let grid = c.grid.as_ref().expect("grid");
        let failed = |e: &&Evaluation| e.problem.is_some() && e.violation == f64::INFINITY;
        assert!(grid.evaluations.iter().any(|e| failed(&e)), "1400 Hz fails");
        assert!(
            r.evaluations
                .iter()
                .any(|e| !e.feasible && e.violation.is_finite())
        );
        assert!(c.baseline.as_ref().is_some_and(|b| b.problem.is_some()));
        assert!(r.best.is_some() && grid.best.is_some());
        assert_eq!(r.scales, vec![Scale::Linear, Scale::Log]);
        for json in [
            serde_json::to_string(&r).expect("json"),
            serde_json::to_string_pretty(&r).expect("json"),
        ] {
            let back: OptimisationResult = serde_json::from_str(&json).expect("reads back");
            assert_eq!(back, r);
            let again = if json.contains('\n') {
                serde_json::to_string_pretty(&back)
            } else {
                serde_json::to_string(&back)
            };
            assert_eq!(again.expect("json"), json);
        }
        // Without comparisons (the optional fields absent from the JSON).
        let plain = run(
            &problem(
                r#"{"variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400}],
                    "base": {"track": {"damper": "lumped_mass"}},
                    "objective": {"metric": "passes_to_limit"}, "budget": 8}"#,
            ),
            |x| vec![x[0] * 1e5],
        );
        let json = serde_json::to_string(&plain).expect("json");
        assert!(!json.contains("comparison") && !json.contains("problem"));
        let back: OptimisationResult = serde_json::from_str(&json).expect("reads back");
        assert_eq!(back, plain);
        assert_eq!(serde_json::to_string(&back).expect("json"), json);
    }

    #[test]
    fn a_result_stored_before_scales_existed_reads_back_as_linear_and_loses_nothing() {
        let text = include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/fixtures/optimisation-before-scales.json"
        ));
        let r: OptimisationResult = serde_json::from_str(text).expect("reads");
        assert!(r.scales.is_empty());
        assert_eq!(r.scale(1), Scale::Linear);
        assert_eq!(r.variables.len(), 2);
        // Re-serialised, it is the stored document with the new (empty) field and nothing else.
        let mut stored: serde_json::Value = serde_json::from_str(text).expect("json");
        stored["scales"] = serde_json::json!([]);
        assert_eq!(serde_json::to_value(&r).expect("json"), stored);
    }
}
