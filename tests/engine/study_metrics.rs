//! Unit checks of `railwear::engine::study::metrics` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::noise::NoiseLevels;
use railwear::engine::study::metrics::*;

#[test]
fn the_columns_keep_their_order_units_and_directions() {
    let trains = vec![("freight".to_string(), 22.2), ("ice".to_string(), 55.6)];
    let got: Vec<(String, &str, Better)> = columns(&trains, true)
        .into_iter()
        .map(|c| (c.name, c.unit, c.better))
        .collect();
    let (l, h) = (Better::Lower, Better::Higher);
    let want = [
        ("peak_growth_per_pass", "1/wheel passage", l),
        ("peak_growth_band_m", "m", l),
        ("peak_corrugation_growth_per_pass", "1/wheel passage", l),
        ("pp_band_growth_per_pass.freight", "1/wheel passage", l),
        ("pp_band_growth_per_pass.ice", "1/wheel passage", l),
        ("final_exceedance_db", "dB", l),
        ("passes_to_limit", "wheel passages", h),
        ("days_to_limit", "days", h),
        ("pp_band_force_db.freight", "dB re 1 N", l),
        ("pp_band_force_db.ice", "dB re 1 N", l),
        ("decay_rate_500_2000_db_per_m", "dB/m", h),
        ("noise_passby_at_fitting_dba.freight", "dB(A)", l),
        ("noise_passby_at_fitting_dba.ice", "dB(A)", l),
        ("noise_passby_after_dba.freight", "dB(A)", l),
        ("noise_passby_after_dba.ice", "dB(A)", l),
        ("noise_day_at_fitting_dba", "dB(A)", l),
        ("noise_day_after_dba", "dB(A)", l),
        ("days_to_noise_plus_3_db", "days", h),
    ];
    let want: Vec<(String, &str, Better)> = want
        .iter()
        .map(|(n, u, b)| (n.to_string(), *u, *b))
        .collect();
    assert_eq!(got, want);
    let without_days = columns(&trains, false);
    // Without trains per day: no days to the limit, no day levels, no days to +3 dB.
    assert_eq!(without_days.len(), want.len() - 4);
    for gone in [
        "days_to_limit",
        "noise_day_at_fitting_dba",
        "noise_day_after_dba",
        "days_to_noise_plus_3_db",
    ] {
        assert!(without_days.iter().all(|c| c.name != gone), "{gone}");
    }
    let json = serde_json::to_string(&columns(&trains, false)[0]).expect("json");
    assert_eq!(
        json,
        r#"["peak_growth_per_pass","1/wheel passage","lower","seeded"]"#
    );
    let kinds: Vec<(String, Kind, bool)> = columns(&trains, true)
        .into_iter()
        .filter(|c| c.kind() != Kind::Seeded || c.extrapolates())
        .map(|c| (c.name.clone(), c.kind(), c.extrapolates()))
        .collect();
    let named = |n: &str, k, e| (n.to_string(), k, e);
    assert_eq!(
        kinds,
        [
            named("peak_growth_band_m", Kind::Band, false),
            named("passes_to_limit", Kind::Seeded, true),
            named("days_to_limit", Kind::Seeded, true),
            named("decay_rate_500_2000_db_per_m", Kind::Deterministic, false),
        ]
    );
}

#[test]
fn each_column_reads_its_own_value() {
    let m = RunMetrics {
        peak_growth_per_pass: 1.0,
        peak_growth_band_m: 0.04,
        peak_corrugation_growth_per_pass: 0.5,
        pp_band_growth_per_pass: vec![Some(0.1), None],
        final_exceedance_db: -2.0,
        passes_to_limit: Some(1e6),
        passes_to_limit_extrapolated: false,
        pp_band_force_db: vec![Some(80.0), Some(81.0)],
        noise_at_fitting: Some(NoiseLevels {
            passby_dba: vec![85.0, 90.0],
            day_level_dba: Some(70.0),
        }),
        noise_after: Some(NoiseLevels {
            passby_dba: vec![86.0, 91.5],
            day_level_dba: Some(71.0),
        }),
        passes_to_noise_plus_3_db: Some(3e6),
    };
    let facts = TrackFacts {
        pinned_pinned_hz: None,
        pinned_pinned_level_db: None,
        pinned_pinned_depth_db: None,
        undamped_pinned_pinned_hz: None,
        trains: vec![("a".into(), 20.0), ("b".into(), 40.0)],
        absorber_natural_frequency_hz: None,
        decay_rate_500_2000_db_per_m: Some(3.5),
        decay_rate_db_per_m: vec![],
        wheel_passages_per_day: Some(1e4),
        noise: None,
    };
    let values: Vec<Option<f64>> = columns(&facts.trains, true)
        .iter()
        .map(|c| c.value(&m, &facts))
        .collect();
    assert_eq!(
        values,
        [
            Some(1.0),
            Some(0.04),
            Some(0.5),
            Some(0.1),
            None,
            Some(-2.0),
            Some(1e6),
            Some(100.0),
            Some(80.0),
            Some(81.0),
            Some(3.5),
            Some(85.0),
            Some(90.0),
            Some(86.0),
            Some(91.5),
            Some(70.0),
            Some(71.0),
            Some(300.0)
        ]
    );
}
