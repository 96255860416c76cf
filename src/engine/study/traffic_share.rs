//! The freight share of the traffic as one study axis (`traffic.freight_share`): a path that
//! is no field of the job spec but a change of its whole traffic mix. Setting the freight
//! share f gives the freight entries f between them and scales every other entry so that they
//! keep their ratios and sum to 1 − f (docs/studies.md).

use serde_json::Value;

use super::spec::err;
use crate::engine::spec::{SpecError, TrafficEntry, TrainRef};
use crate::physics::vehicle::TrainKind;

/// The path of the freight share, as an axis, a baseline's `set` or an optimiser variable
/// names it.
pub const FREIGHT_SHARE_PATH: &str = "traffic.freight_share";

/// Whether `path` is the freight share (set by [`set_freight_share`], not by a JSON path).
pub fn is_freight_share(path: &str) -> bool {
    path == FREIGHT_SHARE_PATH
}

/// The freight share of a traffic mix: the summed share of its freight entries, 0 to 1
/// (`None` if some entry gives no share, i.e. the mix is given by trains per day).
pub fn freight_share(traffic: &[TrafficEntry]) -> Option<f64> {
    let mut total = 0.0;
    for e in traffic {
        let s = e.share?;
        if is_freight(e) {
            total += s;
        }
    }
    Some(total)
}

/// A freight entry: one of the paper's freight train by name (a custom train is never
/// freight, whatever its label: its mass and load are its own).
fn is_freight(e: &TrafficEntry) -> bool {
    matches!(e.train, TrainRef::Named(TrainKind::Freight))
}

/// Sets the freight share of `traffic` to the number `value` (0 to 1): the freight entries
/// share f in their own ratios (equally if they all had 0), every other entry is scaled by
/// (1 − f) / (their sum) so that they keep their ratios and the shares sum to 1.
///
/// Deterministic: the same traffic and f give the same shares bit for bit. Errors name
/// [`FREIGHT_SHARE_PATH`]: a value that is not a number from 0 to 1; a traffic without a
/// freight entry; a traffic given by trains per day (its shares are derived, so there is no
/// share to set: give the shares instead); other trains whose shares are all 0 when f < 1
/// (no ratio to keep), or a freight share below 1 with no other train at all.
pub fn set_freight_share(traffic: &mut [TrafficEntry], value: &Value) -> Result<(), SpecError> {
    let field = FREIGHT_SHARE_PATH;
    let f = value
        .as_f64()
        .filter(|f| f.is_finite() && (0.0..=1.0).contains(f))
        .ok_or_else(|| err(field, format!("must be a number from 0 to 1 (got {value})")))?;
    if !traffic.iter().any(is_freight) {
        return Err(err(
            field,
            "the traffic has no freight entry (a train named \"freight\") to give the share to",
        ));
    }
    if let Some(i) = traffic.iter().position(|e| e.trains_per_day.is_some()) {
        return Err(err(
            field,
            format!(
                "the traffic is given by trains per day (traffic[{i}].trains_per_day), which \
                 derive its shares; give each entry's share instead to vary the freight share"
            ),
        ));
    }
    let given = |e: &TrafficEntry| e.share.filter(|s| s.is_finite() && *s >= 0.0);
    let mut freight_sum = 0.0;
    let mut other_sum = 0.0;
    let (mut freight_n, mut other_n) = (0usize, 0usize);
    for (i, e) in traffic.iter().enumerate() {
        let s = given(e).ok_or_else(|| {
            err(
                field,
                format!("traffic[{i}].share must be a number ≥ 0 to scale it"),
            )
        })?;
        if is_freight(e) {
            freight_sum += s;
            freight_n += 1;
        } else {
            other_sum += s;
            other_n += 1;
        }
    }
    let rest = 1.0 - f;
    if rest > 0.0 && other_sum <= 0.0 {
        return Err(err(
            field,
            if other_n == 0 {
                format!(
                    "the traffic has only freight entries, so the freight share must be 1 (got {f})"
                )
            } else {
                format!(
                    "the other trains' shares are all 0, so they have no ratio to keep: the \
                     freight share must be 1 (got {f}), or give them shares"
                )
            },
        ));
    }
    for e in traffic.iter_mut() {
        let s = e.share.unwrap_or(0.0);
        let scaled = if is_freight(e) {
            if freight_n == 1 {
                f
            } else if freight_sum > 0.0 {
                f * (s / freight_sum)
            } else {
                f / freight_n as f64
            }
        } else if rest > 0.0 {
            rest * (s / other_sum)
        } else {
            0.0
        };
        e.share = Some(scaled);
    }
    Ok(())
}
