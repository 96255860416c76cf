//! The constraint rule: feasibility first (Deb, 2000), folded into the one number the swarm
//! compares.
//!
//! - a feasible point beats every infeasible one;
//! - two feasible points compare by their objective;
//! - two infeasible points compare by their total normalised violation
//!   Σ max(0, bound − value)/|bound| over the violated bounds (|bound| = 0 counts as 1), so the
//!   swarm is drawn towards the feasible region and never trades feasibility for objective.
//!
//! Why not a penalty: a penalty weight needs the scale of the objective (growth rates are
//! ~10⁻⁶ per passage, passages to the limit ~10⁸), and a weight too small makes the optimum
//! infeasible, too large flattens the objective; feasibility first has no weight to tune, and
//! an optimum on a constraint boundary (a mass cap, a minimum decay rate) is approached from
//! the feasible side.
//!
//! As one number: the signed objective f (negated when maximising) is squashed by the strictly
//! increasing f ↦ f / (1 + |f|) into (−1, 1); an infeasible point costs 2 + violation; a point
//! that could not be measured costs [`UNMEASURED`]. The squash keeps the order of any two
//! objectives that differ by more than about 10⁻¹⁶·(1 + |f|)² (relative 10⁻⁷ at |f| = 10⁹).
//! The reported best point compares the unsquashed means.

use super::spec::Direction;

/// The cost of a point that could not be measured (a failed run, a missing metric).
pub const UNMEASURED: f64 = 1e300;

/// Total normalised violation of `value` against optional bounds `min`/`max` (0 when met;
/// infinite when there is no value).
pub fn violation(value: Option<f64>, min: Option<f64>, max: Option<f64>) -> f64 {
    let Some(v) = value else {
        return f64::INFINITY;
    };
    let scale = |b: f64| if b == 0.0 { 1.0 } else { b.abs() };
    let below = min.map_or(0.0, |m| ((m - v) / scale(m)).max(0.0));
    let above = max.map_or(0.0, |m| ((v - m) / scale(m)).max(0.0));
    below + above
}

/// The swarm's cost of a point with objective mean `objective` (`None`: not measured) and
/// total violation `violation`.
pub fn cost(direction: Direction, objective: Option<f64>, violation: f64) -> f64 {
    let Some(f) = objective.filter(|f| f.is_finite()) else {
        return UNMEASURED;
    };
    if !violation.is_finite() {
        return UNMEASURED;
    }
    if violation > 0.0 {
        return 2.0 + violation;
    }
    let f = match direction {
        Direction::Minimise => f,
        Direction::Maximise => -f,
    };
    f / (1.0 + f.abs())
}
