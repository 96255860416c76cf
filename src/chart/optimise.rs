//! Charts of an optimisation's result ([`super`] figures), drawn from the result alone (a
//! stored result JSON reads back as an [`OptimisationResult`]); shared by `railwear optimise`
//! and the service:
//!
//! - [`convergence_figure`]: the objective of every evaluation against its number (1-based),
//!   and the best feasible objective so far (`convergence`) as a step line;
//! - [`variable_figure`]: the objective of every evaluation against one variable (on a log
//!   axis when the variable is log-scaled), with the equal-budget reference grid's points when
//!   the result has them.
//!
//! In both, one dot is one evaluation: filled when feasible, hollow when measured but
//! infeasible (a constraint not met), red for the optimum (`best`, also marked by a vertical
//! line); an evaluation that could not be measured (no objective) is not drawn, and the
//! caption counts it. The objective is drawn in its display unit
//! ([`display_scale`](super::display_scale)): growth rates (`1/wheel passage`) in 10⁻⁶ per
//! wheel passage, passages to the limit in 10⁶ wheel passages, any other unit as it is.

use super::labels::{field_desc, metric, metric_desc};
use super::{Dot, Figure, LegendCorner, Marker, Overlay, Panel, Series, XAxis, display_scale};
use crate::engine::optimise::tradeoff::TradeOff;
use crate::engine::optimise::{Direction, Evaluation, OptimisationResult};
use crate::engine::study::Scale;

/// Colour (palette index) of the search's evaluations: blue.
const SEARCH: usize = 2;
/// Colour of the optimum's dot and marker: red.
pub const OPTIMUM: usize = 1;
/// Colour of the reference grid's dots and curve: green.
const GRID: usize = 3;
/// Colour of the best-so-far curve: black.
const BEST_SO_FAR: usize = 0;

/// Longest title drawn, in characters (about what fits 720 px at 18 px): a longer
/// optimisation name is cut with `…` (names may have 200 characters).
const TITLE_CHARS: usize = 72;

/// Why a chart of an optimisation cannot be drawn.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum OptimiseChartError {
    /// The variable index is out of range.
    #[error("variable {index} does not exist: {}", allowed(*.count))]
    UnknownVariable {
        /// The index asked for.
        index: usize,
        /// The result's number of variables.
        count: usize,
    },
}

fn allowed(count: usize) -> String {
    match count {
        0 => "the optimisation has no variables".to_string(),
        1 => "the optimisation has 1 variable (index 0)".to_string(),
        n => format!("the optimisation has {n} variables (index 0 to {})", n - 1),
    }
}

/// The title of both figures: the direction, the objective and the optimisation's name.
fn title(result: &OptimisationResult) -> String {
    let verb = match result.direction {
        Direction::Minimise => "Minimise",
        Direction::Maximise => "Maximise",
    };
    let head = format!("{verb}: {}", metric(&result.objective));
    let name = result.name.trim();
    // Room for the name after the head and " — ".
    let room = TITLE_CHARS.saturating_sub(head.chars().count() + 3);
    if name.is_empty() || room < 8 {
        return head;
    }
    let short: String = if name.chars().count() > room {
        let cut: String = name.chars().take(room - 1).collect();
        format!("{}…", cut.trim_end())
    } else {
        name.to_string()
    };
    format!("{head} — {short}")
}

/// The dot of evaluation `e` at `x`, its objective × `scale` (`None`: not measured, or not
/// drawable).
fn dot(x: f64, e: &Evaluation, scale: f64, colour: usize) -> Option<Dot> {
    let y = e.objective.filter(|f| f.is_finite())? * scale;
    x.is_finite().then_some(Dot {
        x,
        y,
        hollow: !e.feasible,
        colour,
    })
}

/// How many of `evaluations` could not be measured (no objective: not drawn).
fn unmeasured(evaluations: &[Evaluation]) -> usize {
    evaluations.iter().filter(|e| e.objective.is_none()).count()
}

/// The caption of both figures: the number of evaluations, what a dot is, whether there is
/// an optimum, and `unmeasured`, how many of the evaluations the figure would draw could not
/// be measured (and are not drawn).
fn caption(result: &OptimisationResult, unmeasured: usize) -> String {
    let optimum = if result.best.is_some() {
        "red the optimum"
    } else {
        "no feasible point"
    };
    let note = match unmeasured {
        0 => String::new(),
        n => format!("; {n} unmeasured"),
    };
    format!(
        "{} evaluations: filled feasible, hollow infeasible, {optimum}{note}",
        result.evaluations.len()
    )
}

/// Whether objective `a` is better than `b` in `direction`.
fn better(direction: Direction, a: f64, b: f64) -> bool {
    match direction {
        Direction::Minimise => a < b,
        Direction::Maximise => a > b,
    }
}

/// The best-so-far series as a step line: (evaluation number, best feasible objective ×
/// `scale`), holding each value until the evaluation that improves on it and running to the
/// last evaluation. Empty while no evaluation is feasible.
pub fn best_so_far_steps(convergence: &[Option<f64>], scale: f64) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut last: Option<f64> = None;
    for (i, c) in convergence.iter().enumerate() {
        let Some(c) = c.filter(|c| c.is_finite()) else {
            continue;
        };
        let (x, y) = ((i + 1) as f64, c * scale);
        match last {
            Some(l) if l == y => {}
            Some(l) => {
                points.push((x, l));
                points.push((x, y));
            }
            None => points.push((x, y)),
        }
        last = Some(y);
    }
    let end = convergence.len() as f64;
    if let (Some(l), Some(&(x, _))) = (last, points.last())
        && x < end
    {
        points.push((end, l));
    }
    points
}

/// The objective of every evaluation against its number (1-based, in the order run): dots
/// (filled feasible, hollow infeasible, red the optimum; unmeasured ones left out), the best
/// feasible objective so far as a black step line (`convergence`; absent while none is
/// feasible) and a vertical line at the optimum's evaluation. The objective in its display
/// unit (growth rates in 10⁻⁶ per wheel passage); the title names the direction and the
/// objective.
pub fn convergence_figure(result: &OptimisationResult) -> Figure {
    let (scale, _) = display_scale(&result.objective_unit);
    let number = |i: usize| (i + 1) as f64;
    let mut dots: Vec<Dot> = result
        .evaluations
        .iter()
        .enumerate()
        .filter(|(i, _)| Some(*i) != result.best)
        .filter_map(|(i, e)| dot(number(i), e, scale, SEARCH))
        .collect();
    let mut markers = Vec::new();
    if let (Some(b), Some(e)) = (result.best, result.best_evaluation()) {
        dots.extend(dot(number(b), e, scale, OPTIMUM));
        // Unlabelled: a label by a line at the right edge would be cut off.
        markers.push(Marker {
            x: number(b),
            label: String::new(),
            colour: OPTIMUM,
        });
    }
    let steps = best_so_far_steps(&result.convergence, scale);
    let series = if steps.is_empty() {
        Vec::new()
    } else {
        vec![Series {
            label: "best feasible so far".to_string(),
            points: steps,
            colour: BEST_SO_FAR,
        }]
    };
    let caption = caption(result, unmeasured(&result.evaluations));
    Figure {
        name: "convergence".to_string(),
        title: title(result),
        panels: vec![Panel {
            caption,
            x_axis: XAxis::Count,
            x_desc: "Evaluation number".to_string(),
            y_desc: metric_desc(&result.objective, &result.objective_unit),
            series,
            markers,
            y_floor: None,
            legend: match result.direction {
                Direction::Minimise => LegendCorner::UpperRight,
                Direction::Maximise => LegendCorner::LowerRight,
            },
            overlay: Overlay {
                dots,
                y_lines: vec![],
            },
        }],
    }
}

/// The best feasible objective of the grid's evaluations at each of their values of
/// variable `variable` (over the other variables' grid values), in increasing order of the
/// value: (value, objective).
fn grid_profile(
    evaluations: &[Evaluation],
    variable: usize,
    direction: Direction,
) -> Vec<(f64, f64)> {
    let mut best: Vec<(f64, f64)> = Vec::new();
    for e in evaluations.iter().filter(|e| e.feasible) {
        let (Some(&x), Some(f)) = (
            e.variables.get(variable),
            e.objective.filter(|f| f.is_finite()),
        ) else {
            continue;
        };
        match best.iter_mut().find(|(b, _)| b.to_bits() == x.to_bits()) {
            Some(b) => {
                if better(direction, f, b.1) {
                    b.1 = f;
                }
            }
            None => best.push((x, f)),
        }
    }
    best.sort_by(|a, b| a.0.total_cmp(&b.0));
    best
}

/// The objective of every evaluation against variable `variable` (its path on the x axis, in
/// its own unit; a log axis when the variable is log-scaled): dots as in
/// [`convergence_figure`] (filled feasible, hollow infeasible, red the optimum, with a
/// vertical line at its value), and, when the result has the equal-budget reference grid,
/// its points as green dots with a green curve through the best feasible grid objective at
/// each grid value of the variable (with one variable: the grid's feasible points; with more,
/// the grid's points project onto the axis and the curve is the best over the other
/// variables). The objective in its display unit (growth rates in 10⁻⁶ per wheel passage).
/// [`OptimiseChartError::UnknownVariable`] for an index beyond the result's variables.
pub fn variable_figure(
    result: &OptimisationResult,
    variable: usize,
) -> Result<Figure, OptimiseChartError> {
    let count = result.variables.len();
    let path = result
        .variables
        .get(variable)
        .ok_or(OptimiseChartError::UnknownVariable {
            index: variable,
            count,
        })?;
    let log = result.scale(variable) == Scale::Log;
    // The x position of a value: log10 of it on a log axis (≤ 0 is not drawable there).
    let position = |v: f64| if log { v.log10() } else { v };
    let at = |e: &Evaluation| e.variables.get(variable).map_or(f64::NAN, |&v| position(v));
    let (scale, _) = display_scale(&result.objective_unit);
    let mut series = Vec::new();
    let mut dots = Vec::new();
    let mut grid_note = "";
    let mut not_drawn = unmeasured(&result.evaluations);
    if let Some(g) = result.comparison.as_ref().and_then(|c| c.grid.as_ref()) {
        dots.extend(
            g.evaluations
                .iter()
                .filter_map(|e| dot(at(e), e, scale, GRID)),
        );
        let profile: Vec<(f64, f64)> = grid_profile(&g.evaluations, variable, result.direction)
            .into_iter()
            .map(|(x, f)| (position(x), f * scale))
            .collect();
        let n = g.evaluations.len();
        not_drawn += unmeasured(&g.evaluations);
        if profile.is_empty() {
            grid_note = "; green: the grid (none feasible)";
        } else {
            series.push(Series {
                label: if count == 1 {
                    format!("equal-budget grid ({n} points)")
                } else {
                    format!("equal-budget grid ({n} points, projected): best feasible")
                },
                points: profile,
                colour: GRID,
            });
        }
    }
    dots.extend(
        result
            .evaluations
            .iter()
            .enumerate()
            .filter(|(i, _)| Some(*i) != result.best)
            .filter_map(|(_, e)| dot(at(e), e, scale, SEARCH)),
    );
    let mut markers = Vec::new();
    if let Some(e) = result.best_evaluation() {
        let x = at(e);
        dots.extend(dot(x, e, scale, OPTIMUM));
        if x.is_finite() {
            markers.push(Marker {
                x,
                label: String::new(),
                colour: OPTIMUM,
            });
        }
    }
    let caption = format!("{}{grid_note}", caption(result, not_drawn));
    Ok(Figure {
        name: format!("variable-{variable}"),
        title: title(result),
        panels: vec![Panel {
            caption,
            x_axis: if log { XAxis::Log10 } else { XAxis::Linear },
            x_desc: if log {
                format!("{}, log scale", field_desc(path))
            } else {
                field_desc(path)
            },
            y_desc: metric_desc(&result.objective, &result.objective_unit),
            series,
            markers,
            y_floor: None,
            legend: LegendCorner::UpperRight,
            overlay: Overlay {
                dots,
                y_lines: vec![],
            },
        }],
    })
}

/// The trade-off of an optimisation ([`TradeOff`]): every evaluated point's objective against
/// the traded metric (blue the search's, green the grid's; hollow where another constraint is
/// not met), the Pareto front as a red step line through its points (the ε-constraint sweep:
/// for a bound ε on the metric, the best objective within it holds until the next point), both
/// in their display units.
pub fn tradeoff_figure(t: &TradeOff) -> Figure {
    let (scale, _) = display_scale(&t.objective_unit);
    let (x_scale, _) = display_scale(&t.metric_unit);
    let mut dots: Vec<Dot> = t
        .points
        .iter()
        .filter(|p| !p.on_front)
        .map(|p| Dot {
            x: p.metric * x_scale,
            y: p.objective * scale,
            hollow: !p.feasible,
            colour: if p.source == "grid" { GRID } else { SEARCH },
        })
        .collect();
    dots.extend(t.front.iter().map(|s| Dot {
        x: s.epsilon * x_scale,
        y: s.objective * scale,
        hollow: false,
        colour: OPTIMUM,
    }));
    // The sweep as a step: each front objective holds from its ε to the next point's.
    let mut steps: Vec<(f64, f64)> = Vec::new();
    for (i, s) in t.front.iter().enumerate() {
        steps.push((s.epsilon * x_scale, s.objective * scale));
        if let Some(next) = t.front.get(i + 1) {
            steps.push((next.epsilon * x_scale, s.objective * scale));
        }
    }
    let series = if steps.is_empty() {
        Vec::new()
    } else {
        vec![Series {
            label: format!(
                "Pareto front, ε-constraint sweep ({} points)",
                t.front.len()
            ),
            points: steps,
            colour: OPTIMUM,
        }]
    };
    let note = match t.unmeasured {
        0 => String::new(),
        n => format!("; {n} unmeasured"),
    };
    let verb = match t.direction {
        Direction::Minimise => "Minimise",
        Direction::Maximise => "Maximise",
    };
    Figure {
        name: "tradeoff".to_string(),
        title: format!(
            "{verb} {} against {}",
            lower_first(&metric(&t.objective)),
            lower_first(&metric(&t.metric))
        ),
        panels: vec![Panel {
            caption: format!(
                "{} evaluated points: blue search, green grid, hollow another constraint \
                 unmet, red the front{note}",
                t.points.len()
            ),
            x_axis: XAxis::Linear,
            x_desc: metric_desc(&t.metric, &t.metric_unit),
            y_desc: metric_desc(&t.objective, &t.objective_unit),
            series,
            markers: vec![],
            y_floor: None,
            legend: LegendCorner::UpperRight,
            overlay: Overlay {
                dots,
                y_lines: vec![],
            },
        }],
    }
}

/// `text` with its first letter in lower case (a label inside a sentence).
fn lower_first(text: &str) -> String {
    let mut c = text.chars();
    match c.next() {
        Some(f) => f.to_lowercase().chain(c).collect(),
        None => String::new(),
    }
}
