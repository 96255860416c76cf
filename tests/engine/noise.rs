//! The engine's noise route (`railwear::engine::noise`): the rise by a margin interpolated as
//! the roughness limit is, a uniform roughness rise carried through exactly, and the history
//! of a job numbered from its initial roughness.

use railwear::engine::decay::DecayOptions;
use railwear::engine::limit::IterationLevels;
use railwear::engine::noise::*;
use railwear::engine::spec::parse_spec;
use railwear::physics::bands::BAND_COUNT;
use railwear::physics::interrupt::Interrupt;
use railwear::physics::noise::NoiseParams;

/// A history entry whose followed level is `day` (or, with `None`, a first train passing at
/// `passby`).
fn entry(iteration: u32, passes: f64, day: Option<f64>, passby: f64) -> NoiseIteration {
    NoiseIteration {
        iteration,
        cumulative_passes: passes,
        noise: NoiseReport {
            band_centre_hz: vec![],
            decay_rate_db_per_m: vec![],
            rail_roughness_db: vec![],
            wheel_roughness_db: vec![],
            wheel_component: String::new(),
            receiver_distance_m: 7.5,
            period_s: 86_400.0,
            trains: vec![TrainNoiseReport {
                label: "t".into(),
                speed_m_s: 30.0,
                bands: vec![],
                rail_power_dba: 0.0,
                sleeper_power_dba: 0.0,
                rail_passby_dba: passby,
                sleeper_passby_dba: passby,
                passby_dba: passby,
                trains_per_day: None,
                axles_per_train: 4.0,
                day_level_dba: day,
            }],
            day_level_dba: day,
            rail_day_level_dba: day,
            sleeper_day_level_dba: day,
        },
    }
}

#[test]
fn noise_rise_is_interpolated_in_db_between_iterations() {
    let h = [
        entry(0, 0.0, Some(60.0), 0.0),
        entry(1, 1e5, Some(61.0), 0.0),
        entry(2, 2e5, Some(64.0), 0.0),
    ];
    // +3 dB = 63 dB: two thirds of the way from 61 to 64.
    let r = noise_rise(&h, 3.0, Some(1000.0));
    assert_eq!(r.level, "day_level_dba");
    let p = r.passes.expect("reached");
    assert!((p - (1e5 + 2e5 / 3.0)).abs() < 1e-6, "{p}");
    assert!((r.days.expect("days") - p / 1000.0).abs() < 1e-12);
    // Not reached: no extrapolation.
    assert_eq!(noise_rise(&h, 5.0, Some(1000.0)).passes, None);
    // Without a traffic per day: passes but no days.
    assert_eq!(noise_rise(&h, 1.0, None).days, None);
    assert_eq!(noise_rise(&h, 1.0, None).passes, Some(1e5));
    // Without trains per day the first train's pass-by level is followed.
    let p = [entry(0, 0.0, None, 80.0), entry(1, 4e4, None, 84.0)];
    let r = noise_rise(&p, 3.0, None);
    assert_eq!(r.level, "passby_dba");
    assert_eq!(r.passes, Some(3e4));
}

#[test]
fn noise_history_carries_a_uniform_roughness_rise_exactly() {
    let spec = r#"{"traffic": [{"train": "freight", "trains_per_day": 30},
                               {"train": "ice", "trains_per_day": 40}]}"#;
    let scenario = parse_spec(spec).expect("spec").validate().expect("valid");
    let track = noise_track(
        &scenario.track,
        &DecayOptions::default(),
        &Interrupt::new(),
        2,
    )
    .expect("track");
    // A smooth wheel: the rail's roughness alone, so +10 dB of roughness is +10 dB of noise.
    let params = NoiseParams {
        wheel_roughness_db: vec![-400.0; BAND_COUNT],
        ..NoiseParams::default()
    };
    let initial = scenario.initial_levels_db.to_vec();
    let level = |shift: f64| IterationLevels {
        cumulative_passes: 1e5 * shift,
        roughness_db: initial.iter().map(|l| l + shift).collect(),
        growth_per_pass: vec![0.0; BAND_COUNT],
    };
    let h = noise_history(
        &track,
        &scenario,
        &initial,
        &[level(1.0), level(10.0)],
        &params,
    )
    .expect("history");
    assert_eq!(
        h.iter().map(|e| e.iteration).collect::<Vec<_>>(),
        vec![0, 1, 2]
    );
    let day: Vec<f64> = h
        .iter()
        .map(|e| e.noise.day_level_dba.expect("day"))
        .collect();
    assert!((day[2] - day[0] - 10.0).abs() < 1e-9, "{day:?}");
    assert!((day[1] - day[0] - 1.0).abs() < 1e-9);
    // The day level of the mix is the energy sum of the trains'.
    let sum: f64 = h[0]
        .noise
        .trains
        .iter()
        .map(|t| 10f64.powf(t.day_level_dba.expect("day") / 10.0))
        .sum();
    assert!((10.0 * sum.log10() - day[0]).abs() < 1e-9);
    // +3 dB is reached between the first iteration (+1 dB) and the second (+10 dB).
    let r = noise_rise(&h, 3.0, scenario.wheel_passages_per_day);
    let expected = 1e5 + (2.0 / 9.0) * 9e5;
    assert!((r.passes.expect("reached") - expected).abs() < 1e-3);
    // 30 × 100 + 40 × 32 = 4280 wheel passages a day.
    assert_eq!(r.wheel_passages_per_day, Some(4280.0));
}

#[test]
fn no_sound_is_the_silent_level_not_null() {
    // No freight today (the traffic needs some trains a day: ICE gives them).
    let spec = r#"{"traffic": [{"train": "freight", "trains_per_day": 0},
                               {"train": "ice", "trains_per_day": 10}]}"#;
    let scenario = parse_spec(spec).expect("spec").validate().expect("valid");
    let track = noise_track(
        &scenario.track,
        &DecayOptions::default(),
        &Interrupt::new(),
        2,
    )
    .expect("track");
    let params = NoiseParams {
        sleeper_area_m2: 0.0,
        ..NoiseParams::default()
    };
    let r = noise_report(
        &track,
        &scenario_traffic(&scenario),
        &ContactSpec::of_scenario(&scenario),
        &scenario.initial_levels_db,
        &params,
    )
    .expect("report");
    assert_eq!(r.trains[0].day_level_dba, Some(SILENT_DB));
    assert_eq!(r.trains[0].sleeper_passby_dba, SILENT_DB);
    assert_eq!(r.sleeper_day_level_dba, Some(SILENT_DB));
    assert!(r.trains[0].rail_passby_dba > 60.0);
    // The mix's level is the ICE's alone.
    assert_eq!(r.day_level_dba, r.trains[1].day_level_dba);
    // And it stays a number in JSON.
    let v = serde_json::to_value(&r).expect("json");
    assert_eq!(v["trains"][0]["day_level_dba"], -300.0);
}

/// The noise metrics of a study (each run's roughness combined with its point's noise
/// transfer, computed once in the track facts) against the noise route itself
/// ([`noise_history`] on [`noise_track`], as `railwear noise` and the API use it) for the same
/// track, traffic and roughness: the levels to 1e-9 dB, the days to +3 dB to 1e-9 relative.
#[test]
fn noise_study_metrics_equal_the_noise_route_for_the_same_roughness_and_track() {
    use railwear::engine::context::ContextCache;
    use railwear::engine::study::{RunOutcome, columns, facts_of, parse_study};
    let study = parse_study(
        r#"{"name": "noise metrics", "base": {
              "traffic": [{"train": "freight", "trains_per_day": 30},
                          {"train": "ice", "trains_per_day": 40}],
              "iterations": 2, "passes_per_iteration": 1e5},
            "axes": [{"path": "track.damper", "values": ["none", "lumped_mass"]}],
            "seeds": 1}"#,
    )
    .and_then(|s| s.expand(100))
    .expect("expands");
    let facts = facts_of(&study, &ContextCache::new(4), &Interrupt::new(), 2)
        .expect("facts")
        .expect("not interrupted");
    let mut checked = 0;
    for (point, f) in study.points.iter().zip(&facts) {
        assert!(
            f.noise.is_some(),
            "point {} has a noise transfer",
            point.index
        );
        let scenario = point.spec.validate().expect("valid");
        let track = noise_track(
            &scenario.track,
            &DecayOptions::default(),
            &Interrupt::new(),
            2,
        )
        .expect("track");
        let initial = scenario.initial_levels_db.to_vec();
        // +1 dB everywhere, then +12 dB from 0.1 m down and +2 dB above: a change of shape,
        // and the day's level rises by more than 3 dB in between.
        let shifted = |passes: f64, short: f64, long: f64| IterationLevels {
            cumulative_passes: passes,
            roughness_db: initial
                .iter()
                .enumerate()
                .map(|(b, l)| l + if b >= 4 { short } else { long })
                .collect(),
            growth_per_pass: vec![0.0; BAND_COUNT],
        };
        let iterations = [shifted(1e5, 1.0, 1.0), shifted(2e5, 12.0, 2.0)];
        let outcome = RunOutcome {
            point: point.index,
            seed: 1,
            problem: None,
            initial_db: initial.clone(),
            iterations: iterations.to_vec(),
            force_leading_db: vec![],
        };
        let m = outcome.metrics(f).expect("metrics");
        let h = noise_history(
            &track,
            &scenario,
            &initial,
            &iterations,
            &NoiseParams::default(),
        )
        .expect("history");
        let value = |name: &str| {
            columns(&f.trains, true)
                .iter()
                .find(|c| c.name == name)
                .and_then(|c| c.value(&m, f))
                .unwrap_or_else(|| panic!("{name} has a value"))
        };
        let close = |name: &str, route: f64| {
            let got = value(name);
            assert!(
                (got - route).abs() < 1e-9,
                "point {}: {name} {got} vs the noise route's {route}",
                point.index
            );
        };
        for (t, label) in ["freight", "ice"].iter().enumerate() {
            close(
                &format!("noise_passby_at_fitting_dba.{label}"),
                h[0].noise.trains[t].passby_dba,
            );
            close(
                &format!("noise_passby_after_dba.{label}"),
                h[2].noise.trains[t].passby_dba,
            );
        }
        close(
            "noise_day_at_fitting_dba",
            h[0].noise.day_level_dba.expect("day"),
        );
        close(
            "noise_day_after_dba",
            h[2].noise.day_level_dba.expect("day"),
        );
        let rise = noise_rise(&h, 3.0, scenario.wheel_passages_per_day);
        let route_days = rise.days.expect("the day level rises 3 dB within the run");
        let days = value("days_to_noise_plus_3_db");
        assert!(
            (days - route_days).abs() < 1e-9 * route_days,
            "days to +3 dB {days} vs noise_rise's {route_days}"
        );
        // Between the two iterations, as the route interpolates it.
        assert!(route_days > 1e5 / 4280.0 && route_days < 2e5 / 4280.0);
        checked += 1;
    }
    // The two designs and the base spec's baseline.
    assert_eq!(checked, study.points.len());
    assert!(checked >= 2);
    // The damper changes the track's part of the noise.
    assert!(facts.iter().any(|f| f.noise != facts[0].noise));
}
