//! Unit checks of `railwear::chart::study` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::chart::Series;
use railwear::chart::render_svg;
use railwear::chart::study::*;
use railwear::engine::study::{Better, Mode, StudyResults};
use railwear::engine::study::{Paired, Stat, TrackFacts, aggregate, parse_study};

/// The results of a real 2 × 3 study expansion (pads × damper; no runs), with the first
/// metric's mean set by hand: point p (in grid order) has mean p × 1e-6 per passage.
fn two_axis_results() -> StudyResults {
    let spec = r#"{"name":"h","base":{"traffic":[{"train":"regional","share":1.0}],
        "iterations":1,"passes_per_iteration":1e4},
        "axes":[{"path":"track.pads","values":["soft","stiff"]},
                {"path":"track.damper","values":["none","lumped_mass","discrete_beam"]}],
        "seeds":1}"#;
    let study = parse_study(spec)
        .and_then(|s| s.expand(100))
        .expect("expands");
    // The study tests' track facts, without a decay rate.
    let facts = TrackFacts {
        decay_rate_500_2000_db_per_m: None,
        ..crate::study::facts(0.0)
    };
    let mut r = aggregate(&study, &vec![facts; study.points.len()], &[]);
    for row in &mut r.rows {
        let mean = row.point as f64 * 1e-6;
        row.metrics[0].stat = Some(Stat {
            n: 1,
            mean,
            sd: 0.0,
            min: mean,
            max: mean,
        });
    }
    r
}

#[test]
fn a_heat_map_colours_each_point_from_best_to_worst_and_names_its_axes() {
    let r = two_axis_results();
    assert_eq!(r.columns[0].better, Better::Lower);
    let metric = r.columns[0].name.clone();
    let svg = heatmap_svg(&r, &metric, 1, 0, 720, 400).expect("draws");
    // Six cells: the lowest mean (best) blue, the highest red, none empty.
    assert_eq!(svg.matches("fill=\"#3182BD\"").count(), 1, "one best cell");
    assert_eq!(svg.matches("fill=\"#D73027\"").count(), 1, "one worst cell");
    assert_eq!(svg.matches("fill=\"#DCDCDC\"").count(), 0, "no empty cell");
    assert!(svg.contains("0.000 ± 0.000") && svg.contains("5.000 ± 0.000"));
    for name in [
        "soft",
        "stiff",
        "none",
        "lumped mass",
        "discrete beam",
        "Rail pads",
    ] {
        assert!(svg.contains(name), "{name} in the heat map");
    }
}

#[test]
fn a_heat_map_refuses_one_axis_the_same_axis_twice_and_unknown_metrics() {
    let r = two_axis_results();
    let metric = r.columns[0].name.clone();
    assert!(matches!(
        heatmap_svg(&r, &metric, 0, 0, 400, 300),
        Err(StudyChartError::NeedsTwoAxes(2))
    ));
    assert!(matches!(
        heatmap_svg(&r, &metric, 0, 5, 400, 300),
        Err(StudyChartError::UnknownAxis(5, 2))
    ));
    assert!(matches!(
        heatmap_svg(&r, "nope", 0, 1, 400, 300),
        Err(StudyChartError::UnknownMetric(..))
    ));
}

fn column(r: &StudyResults, name: &str) -> usize {
    r.columns
        .iter()
        .position(|c| c.name == name)
        .expect("column")
}

#[test]
fn the_difference_chart_draws_each_interval_and_fills_the_called_points() {
    let mut r = two_axis_results();
    let metric = r.columns[0].name.clone();
    // Soft pads: undamped with a called difference, lumped mass with one pair only.
    r.rows[0].metrics[0].paired = Some(Paired {
        pairs: 3,
        mean: 2e-6,
        sd: 1e-6,
        interval: Some([1e-6, 3e-6]),
        called: true,
    });
    r.rows[1].metrics[0].paired = Some(Paired {
        pairs: 1,
        mean: -1e-6,
        sd: 0.0,
        interval: None,
        called: false,
    });
    let fig = difference_figure(&r, &metric, 1, Some(0)).expect("figure");
    let panel = &fig.panels[0];
    assert_eq!(panel.overlay.y_lines, vec![0.0], "the zero line");
    let dots = &panel.overlay.dots;
    assert_eq!(dots.len(), 1, "only the called point is filled");
    assert!(!dots[0].hollow && dots[0].x == 0.0 && (dots[0].y - 2.0).abs() < 1e-9);
    // One interval bar (in 10⁻⁶ per passage): the point with one pair has none.
    let bars: Vec<&Series> = panel.series.iter().filter(|s| s.label.is_empty()).collect();
    assert_eq!(bars.len(), 1);
    assert!((bars[0].points[0].1 - 1.0).abs() < 1e-9 && (bars[0].points[1].1 - 3.0).abs() < 1e-9);
    let curve = panel
        .series
        .iter()
        .find(|s| s.label == "track.pads = soft")
        .expect("soft curve");
    assert_eq!(curve.points.len(), 2);
    assert!(panel.caption.contains("95 % interval"));
    let svg = render_svg(&fig, &[], 720, 440).expect("draws");
    assert!(svg.contains("<circle"));
    for (name, why) in [
        ("decay_rate_500_2000_db_per_m", "the same for every seed"),
        ("peak_growth_band_m", "a band, not a quantity"),
    ] {
        match difference_figure(&r, name, 1, Some(0)) {
            Err(StudyChartError::NotPaired(m, w)) => assert_eq!((m.as_str(), w), (name, why)),
            other => panic!("{name}: {other:?}"),
        }
    }
}

#[test]
fn extrapolated_points_are_hollow_and_a_band_is_drawn_as_its_mode() {
    let mut r = two_axis_results();
    let passes = column(&r, "passes_to_limit");
    for row in &mut r.rows {
        row.metrics[passes].stat = Some(Stat {
            n: 2,
            mean: 1e6,
            sd: 1e5,
            min: 0.9e6,
            max: 1.1e6,
        });
    }
    r.rows[2].metrics[passes].extrapolated = Some(1);
    let fig = metric_figure(&r, "passes_to_limit", 1, Some(0)).expect("figure");
    let panel = &fig.panels[0];
    assert_eq!(panel.overlay.dots.len(), 1);
    assert!(panel.overlay.dots[0].hollow && panel.overlay.dots[0].x == 2.0);
    assert!(panel.caption.contains("hollow: some seeds extrapolated"));
    let svg = heatmap_svg(&r, "passes_to_limit", 1, 0, 720, 400).expect("heat map");
    assert_eq!(svg.matches("0.100 †").count(), 1, "one extrapolated cell");
    r.rows[2].metrics[passes].paired = Some(Paired {
        pairs: 2,
        mean: 1e5,
        sd: 1e4,
        interval: Some([0.5e5, 1.5e5]),
        called: true,
    });
    let fig = difference_figure(&r, "passes_to_limit", 1, Some(0)).expect("figure");
    let labels: Vec<&str> = fig.panels[0]
        .series
        .iter()
        .map(|s| s.label.as_str())
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(
        labels,
        [
            "track.pads = soft (some seeds extrapolated)",
            "track.pads = stiff"
        ]
    );

    let band = column(&r, "peak_growth_band_m");
    r.rows[0].metrics[band].mode = Some(Mode {
        value: 0.04,
        seeds: 3,
        of: 5,
    });
    let fig = metric_figure(&r, "peak_growth_band_m", 1, Some(0)).expect("figure");
    let panel = &fig.panels[0];
    assert!(panel.series.iter().all(|s| !s.label.is_empty()), "no bars");
    let points: Vec<(f64, f64)> = panel.series.iter().flat_map(|s| s.points.clone()).collect();
    assert_eq!(points, vec![(0.0, 0.04)]);
    assert!(
        panel
            .caption
            .contains("the band most seeds peak in, ties the longest (1 seed)"),
        "{}",
        panel.caption
    );
    let svg = heatmap_svg(&r, "peak_growth_band_m", 1, 0, 720, 400).expect("heat map");
    assert!(svg.contains("0.040 (3/5)"));
}
