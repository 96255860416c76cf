//! Unit checks of `railwear::chart::optimise` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use crate::optimise::unit::FailingAbove;
use railwear::chart::optimise::*;
use railwear::chart::{Dot, XAxis};
use railwear::chart::{curve_lines, render_svg};
use railwear::engine::optimise::{Evaluate, Problem, optimise, parse_optimisation};
use railwear::engine::optimise::{Evaluation, OptimisationResult};
use railwear::engine::study::Scale;

fn problem(json: &str) -> Problem {
    parse_optimisation(json)
        .expect("parses")
        .check(100_000)
        .expect("checks")
}

fn run(p: &Problem, f: &dyn Evaluate) -> OptimisationResult {
    optimise(p, f, &|_| {}).expect("runs")
}

/// Circles of the 5 px dots in an SVG drawn by [`render_svg`]: two per dot (its fill
/// and its ring; the 2 px vertex circles of short curves are not counted).
fn dot_circles(svg: &str) -> usize {
    svg.split("<circle")
        .skip(1)
        .filter(|c| {
            c.split('>')
                .next()
                .is_some_and(|tag| tag.contains("r=\"5\""))
        })
        .count()
}

fn measured(evaluations: &[Evaluation]) -> usize {
    evaluations.iter().filter(|e| e.objective.is_some()).count()
}

/// A 1-D parabola in 10⁻⁶ per passage (minimum 1 at 777 Hz), with the reference grid.
fn one_d() -> OptimisationResult {
    let p = problem(
        r#"{"name": "parabola",
            "base": {"track": {"damper": "lumped_mass"}},
            "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400}],
            "objective": {"metric": "peak_corrugation_growth_per_pass"},
            "budget": 24, "swarm": 6, "reference_grid": true}"#,
    );
    run(&p, &|x: &[f64]| {
        vec![1e-6 * (1.0 + ((x[0] - 777.0) / 100.0).powi(2))]
    })
}

#[test]
fn a_1d_result_draws_one_dot_per_evaluation_the_best_so_far_and_the_grid() {
    let r = one_d();
    let n = r.evaluations.len();
    let best = r.best.expect("a best point");
    let fig = convergence_figure(&r);
    assert!(
        fig.title
            .starts_with("Minimise: Peak corrugation growth rate")
    );
    assert!(fig.title.contains("parabola"));
    let panel = &fig.panels[0];
    assert_eq!(
        panel.y_desc,
        "Peak corrugation growth rate (10⁻⁶ per wheel passage)"
    );
    assert_eq!(panel.overlay.dots.len(), n, "every evaluation was measured");
    // Evaluation numbers 1..=n; the optimum is red and marked, in the display unit.
    let mut xs: Vec<f64> = panel.overlay.dots.iter().map(|d| d.x).collect();
    xs.sort_by(f64::total_cmp);
    assert_eq!(xs, (1..=n).map(|i| i as f64).collect::<Vec<_>>());
    let red: Vec<&Dot> = panel
        .overlay
        .dots
        .iter()
        .filter(|d| d.colour == OPTIMUM)
        .collect();
    assert_eq!(red.len(), 1);
    assert_eq!(red[0].x, (best + 1) as f64);
    let best_objective = r.best_evaluation().and_then(|e| e.objective).expect("f");
    assert_eq!(red[0].y, best_objective * 1e6, "in 10⁻⁶ per wheel passage");
    assert!((1.0..1.05).contains(&red[0].y), "{}", red[0].y);
    assert_eq!(panel.markers.len(), 1);
    assert_eq!(panel.markers[0].x, (best + 1) as f64);
    // The step line never worsens and ends at the last evaluation, at the optimum.
    let steps = &panel.series[0].points;
    assert!(
        steps
            .windows(2)
            .all(|w| w[1].1 <= w[0].1 && w[1].0 >= w[0].0)
    );
    assert_eq!(steps.last().map(|p| p.0), Some(n as f64));
    assert_eq!(steps.last().map(|p| p.1), Some(red[0].y));
    let svg = render_svg(&fig, &[], 720, 440).expect("draws");
    assert!(svg.starts_with("<svg"));
    assert_eq!(curve_lines(&svg), 2, "the step line and its legend sample");
    assert_eq!(dot_circles(&svg), 2 * n);

    let fig = variable_figure(&r, 0).expect("variable 0");
    let panel = &fig.panels[0];
    assert!(matches!(panel.x_axis, XAxis::Linear));
    assert_eq!(panel.x_desc, "Absorber tuning (Hz)");
    let grid = &r
        .comparison
        .as_ref()
        .and_then(|c| c.grid.as_ref())
        .expect("a grid")
        .evaluations;
    assert_eq!(panel.overlay.dots.len(), n + grid.len());
    assert_eq!(panel.series.len(), 1, "the grid's curve");
    assert_eq!(panel.series[0].points.len(), grid.len());
    assert_eq!(
        panel.series[0].label,
        format!("equal-budget grid ({} points)", grid.len())
    );
    let optimum = r.best_evaluation().expect("best").variables[0];
    assert_eq!(panel.markers[0].x, optimum);
    let svg = render_svg(&fig, &[], 720, 440).expect("draws");
    assert!(svg.starts_with("<svg"));
    assert_eq!(curve_lines(&svg), 2, "the grid curve and its legend sample");
    assert_eq!(dot_circles(&svg), 2 * (n + grid.len()));
}

#[test]
fn a_2d_result_draws_a_log_variable_on_a_log_axis_and_projects_the_grid() {
    // The mass cap makes some points infeasible; tunings above 1300 Hz fail.
    let p = problem(
        r#"{"base": {"track": {"damper": "lumped_mass"}},
            "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400},
                          {"path": "track.lumped_mass_kg", "min": 6, "max": 30,
                           "scale": "log"}],
            "objective": {"metric": "peak_corrugation_growth_per_pass"},
            "constraints": [{"field": "track.lumped_mass_kg", "max": 15}],
            "budget": 30, "swarm": 6, "reference_grid": true}"#,
    );
    let r = run(
        &p,
        &FailingAbove {
            above: 1300.0,
            f: |x: &[f64]| vec![((x[0] - 777.0) / 100.0).powi(2) + ((x[1] - 17.0) / 5.0).powi(2)],
        },
    );
    assert_eq!(r.scales, vec![Scale::Linear, Scale::Log]);
    let g = r
        .comparison
        .as_ref()
        .and_then(|c| c.grid.as_ref())
        .expect("a grid");
    let grid = &g.evaluations;
    assert!(grid.iter().any(|e| e.objective.is_none()), "1400 Hz fails");
    assert!(
        r.evaluations
            .iter()
            .any(|e| e.objective.is_some() && !e.feasible)
    );
    let drawn = measured(&r.evaluations) + measured(grid);

    let fig = variable_figure(&r, 1).expect("variable 1");
    let panel = &fig.panels[0];
    assert!(matches!(panel.x_axis, XAxis::Log10));
    assert_eq!(panel.x_desc, "Absorber mass (kg), log scale");
    assert_eq!(panel.overlay.dots.len(), drawn);
    let hollow = r
        .evaluations
        .iter()
        .chain(grid)
        .filter(|e| e.objective.is_some() && !e.feasible)
        .count();
    assert_eq!(
        panel.overlay.dots.iter().filter(|d| d.hollow).count(),
        hollow
    );
    let best = r.best_evaluation().expect("a feasible best");
    assert_eq!(panel.markers[0].x, best.variables[1].log10());
    assert!(panel.series[0].label.contains("projected"));
    let not_drawn = r.evaluations.len() + grid.len() - drawn;
    assert!(
        panel
            .caption
            .ends_with(&format!("; {not_drawn} unmeasured")),
        "{}",
        panel.caption
    );
    // The grid's curve: one point per grid mass with a feasible point (≤ 15 kg).
    let masses = panel.series[0].points.len();
    assert!((1..=g.points_per_variable).contains(&masses), "{masses}");
    let svg = render_svg(&fig, &[], 720, 440).expect("draws");
    assert!(svg.starts_with("<svg"));
    assert_eq!(curve_lines(&svg), 2);
    assert_eq!(dot_circles(&svg), 2 * drawn);

    let fig = variable_figure(&r, 0).expect("variable 0");
    assert!(matches!(fig.panels[0].x_axis, XAxis::Linear));
    assert_eq!(fig.panels[0].overlay.dots.len(), drawn);
    let fig = convergence_figure(&r);
    assert_eq!(fig.panels[0].overlay.dots.len(), measured(&r.evaluations));
    let svg = render_svg(&fig, &[], 720, 440).expect("draws");
    assert_eq!(dot_circles(&svg), 2 * measured(&r.evaluations));
    assert_eq!(curve_lines(&svg), 2);
}

#[test]
fn an_unknown_variable_is_refused_naming_the_allowed_range() {
    let r = one_d();
    let e = variable_figure(&r, 1).expect_err("one variable only");
    assert_eq!(
        e,
        OptimiseChartError::UnknownVariable { index: 1, count: 1 }
    );
    assert_eq!(
        e.to_string(),
        "variable 1 does not exist: the optimisation has 1 variable (index 0)"
    );
    let two = OptimiseChartError::UnknownVariable { index: 7, count: 2 };
    assert!(two.to_string().contains("index 0 to 1"), "{two}");
}

#[test]
fn a_result_without_a_feasible_point_still_draws() {
    // The decay floor of 1000 dB/m is never met; tunings above 1000 Hz fail.
    let p = problem(
        r#"{"base": {"track": {"damper": "lumped_mass"}},
            "variables": [{"path": "track.tuning_hz", "min": 400, "max": 1400}],
            "objective": {"metric": "peak_corrugation_growth_per_pass"},
            "constraints": [{"metric": "decay_rate_500_2000_db_per_m", "min": 1000}],
            "budget": 12, "swarm": 4}"#,
    );
    let r = run(
        &p,
        &FailingAbove {
            above: 1000.0,
            f: |x: &[f64]| vec![x[0] * 1e-9, 1.0],
        },
    );
    assert_eq!(r.best, None);
    let drawn = measured(&r.evaluations);
    assert!(drawn > 0 && drawn < r.evaluations.len(), "{drawn}");
    for fig in [
        convergence_figure(&r),
        variable_figure(&r, 0).expect("variable 0"),
    ] {
        let panel = &fig.panels[0];
        assert!(panel.series.is_empty() && panel.markers.is_empty());
        assert!(panel.overlay.dots.iter().all(|d| d.hollow));
        assert!(
            panel.caption.contains("no feasible point"),
            "{}",
            panel.caption
        );
        let svg = render_svg(&fig, &[], 720, 440).expect("draws");
        assert!(svg.starts_with("<svg"));
        assert_eq!(curve_lines(&svg), 0);
        assert_eq!(dot_circles(&svg), 2 * drawn);
    }
}

#[test]
fn the_best_so_far_steps_hold_each_value_until_it_improves() {
    let c = [None, Some(3.0), Some(3.0), Some(2.0), Some(2.0)];
    assert_eq!(
        best_so_far_steps(&c, 1.0),
        vec![(2.0, 3.0), (4.0, 3.0), (4.0, 2.0), (5.0, 2.0)]
    );
    assert!(best_so_far_steps(&[None, None], 1.0).is_empty());
}
