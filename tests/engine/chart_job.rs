//! Unit checks of `railwear::chart::job` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::chart::job::*;
use railwear::chart::{curve_lines, render_svg};
use railwear::physics::bands::ISO3095_LIMIT_DB;
use railwear::physics::bands::{BAND_COUNT, nominal_centres_m};

/// An iteration with two trains' forces stored.
struct Row {
    iteration: i64,
    level: Vec<f64>,
    growth: Vec<f64>,
}

impl IterationSpectra for Row {
    fn iteration(&self) -> i64 {
        self.iteration
    }
    fn cumulative_passes(&self) -> f64 {
        1e5 * self.iteration as f64
    }
    fn roughness_db(&self) -> &[f64] {
        &self.level
    }
    fn growth_per_pass(&self) -> &[f64] {
        &self.growth
    }
    fn force_db(&self, train: usize, _leading: bool) -> Option<&[f64]> {
        (train < 2).then_some(self.level.as_slice())
    }
}

fn row(i: i64, level: f64) -> Row {
    Row {
        iteration: i,
        level: vec![level; BAND_COUNT],
        growth: vec![1e-6 * level; BAND_COUNT],
    }
}

#[test]
fn pick_spaces_evenly_and_keeps_the_ends() {
    assert_eq!(pick(0, 8), Vec::<usize>::new());
    assert_eq!(pick(3, 8), vec![0, 1, 2]);
    assert_eq!(pick(8, 8), (0..8).collect::<Vec<_>>());
    let p = pick(100, 8);
    assert_eq!(p.len(), 8);
    assert_eq!((p[0], p[7]), (0, 99));
    assert!(p.windows(2).all(|w| w[1] > w[0]));
    assert_eq!(pick(5, 1), vec![4], "one curve: the last");
}

#[test]
fn roughness_has_initial_limit_and_iterations() {
    let rows: Vec<_> = (1..=20).map(|i| row(i, i as f64)).collect();
    let fig = roughness_figure(&[0.0; BAND_COUNT], &rows);
    let s = &fig.panels[0].series;
    assert_eq!(s.len(), 2 + MAX_CURVES);
    assert_eq!(s[1].points[0].1, ISO3095_LIMIT_DB[0]);
    assert!(
        s.last()
            .is_some_and(|l| l.label.starts_with("iteration 20 "))
    );
    let svg = render_svg(&fig, &nominal_centres_m(), 640, 420).expect("svg");
    let curves = curve_lines(&svg);
    assert_eq!(
        curves,
        2 * (2 + MAX_CURVES),
        "curve + legend sample per series"
    );
}

#[test]
fn growth_is_scaled_and_force_has_two_wheels_per_train() {
    let rows = vec![row(1, 2.0), row(2, 3.0)];
    let g = growth_figure(&rows);
    assert!((g.panels[0].series[1].points[4].1 - 3.0).abs() < 1e-12);
    let f = force_figure(&["freight".into(), "ice".into()], &rows);
    let labels: Vec<&str> = f.panels[0]
        .series
        .iter()
        .map(|s| s.label.as_str())
        .collect();
    assert_eq!(
        labels,
        [
            "freight, leading wheel",
            "freight, trailing wheel",
            "ice, leading wheel",
            "ice, trailing wheel"
        ]
    );
    // A short force blob (fewer trains stored than labels) drops the missing curves.
    let f = force_figure(&["a".into(), "b".into(), "c".into()], &rows);
    assert_eq!(f.panels[0].series.len(), 4);
}

#[test]
fn empty_job_charts_render() {
    for fig in [
        roughness_figure::<Row>(&[0.0; BAND_COUNT], &[]),
        growth_figure::<Row>(&[]),
        force_figure::<Row>(&["x".into()], &[]),
    ] {
        let svg = render_svg(&fig, &nominal_centres_m(), 640, 420).expect("svg");
        assert!(svg.contains("no iteration stored yet") || svg.contains("initial"));
    }
}
