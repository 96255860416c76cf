//! The wear of one wheel passage with the tangential contact model a job chose
//! (`WearParams::tangential`): the one entry point the engine and the diagnostic call.

use super::transient::non_steady_wheel_wear;
use super::wear::{TangentialModel, WearParams, quasi_steady_wheel_wear};

/// Wear depth Δz (m, positive = material removed) on rail samples x = x0 + i·dx, i < count,
/// caused by one wheel moving from `start_m` with the contact force `force_n[n]` at
/// start_m + n·step_m (linear in between), at `speed_m_s`, with the tangential model
/// `params.tangential`: [`quasi_steady_wheel_wear`] or
/// [`non_steady_wheel_wear`].
#[allow(clippy::too_many_arguments)]
pub fn wheel_wear(
    params: &WearParams,
    force_n: &[f64],
    start_m: f64,
    step_m: f64,
    speed_m_s: f64,
    radius_m: f64,
    x0_m: f64,
    dx_m: f64,
    count: usize,
) -> Vec<f64> {
    let route = match params.tangential {
        TangentialModel::QuasiSteady => quasi_steady_wheel_wear,
        TangentialModel::NonSteady => non_steady_wheel_wear,
    };
    route(
        params, force_n, start_m, step_m, speed_m_s, radius_m, x0_m, dx_m, count,
    )
}
