//! The wear of one wheel passage with the tangential contact model a job chose
//! (`WearParams::tangential`): the one entry point the engine and the diagnostic call.

use super::transient::non_steady_wheel_wear;
use super::wear::{
    RailSamples, TangentialModel, WearParams, WheelPassage, quasi_steady_wheel_wear,
};

/// Wear depth Δz (m, positive = material removed) at `samples` caused by one wheel's
/// `passage`, with the tangential model `params.tangential`: [`quasi_steady_wheel_wear`] or
/// [`non_steady_wheel_wear`].
pub fn wheel_wear(
    params: &WearParams,
    passage: &WheelPassage<'_>,
    samples: RailSamples,
) -> Vec<f64> {
    match params.tangential {
        TangentialModel::QuasiSteady => quasi_steady_wheel_wear(params, passage, samples),
        TangentialModel::NonSteady => non_steady_wheel_wear(params, passage, samples),
        TangentialModel::Kalker3d => super::kalker3d::kalker3d_wheel_wear(params, passage, samples),
        TangentialModel::Linear3d => {
            super::wear_filter::linear_3d_wheel_wear(params, passage, samples)
        }
    }
}
