//! Resolution of what a submitted spec names in the store — a measured roughness record and a
//! wear calibration — into the spec itself, at submission (jobs and every run of a study), so
//! that a job never depends on a stored row after it is queued.

use std::collections::HashMap;

use crate::engine::record::{analyse, job_data};
use crate::engine::spec::{JobSpec, MeasuredData, MeasuredMode, Scenario};
use crate::physics::measured::ProcessingParams;
use crate::service::error::ApiError;
use crate::service::state::AppState;
use crate::service::store::{CalibrationId, RecordId, StoreError};

/// What a submission has resolved so far, so a study resolves each stored record and
/// calibration once: record data by (record id, mode, window samples).
#[derive(Default)]
pub struct Resolved {
    records: HashMap<(String, MeasuredMode, usize), MeasuredData>,
}

/// Resolves everything stored that `scenario` names — its measured record
/// ([`resolve_measured`]) and its wear calibration
/// ([`resolve_calibration`]) — and validates the result.
pub async fn resolve_stored(
    state: &AppState,
    scenario: Scenario,
    cache: &mut Resolved,
) -> Result<Scenario, ApiError> {
    let mut spec = scenario.spec;
    resolve_calibration(state, &mut spec).await?;
    resolve_measured(state, spec, cache).await
}

fn unresolvable(message: String) -> ApiError {
    ApiError::Validation {
        field: "initial_roughness.measured.record".into(),
        message,
    }
}

/// Fills in `initial_roughness.measured.data` of `spec` from the stored record it names (if
/// any) and validates the result: the record's raw file is processed again with its stored
/// parameters (the chain is deterministic, so this is the stored spectrum), its 20 band
/// levels are taken, and in mode `profile` its processed profile is resampled (linear
/// interpolation) every 0.5 mm from its start over as many samples as the result window
/// holds. A record that is not stored, does not estimate every band, or (mode `profile`) is
/// shorter than the window is a 422 naming `initial_roughness.measured.record`.
async fn resolve_measured(
    state: &AppState,
    mut spec: JobSpec,
    cache: &mut Resolved,
) -> Result<Scenario, ApiError> {
    let Some(m) = spec.initial_roughness.measured.as_mut() else {
        return scenario_again(spec);
    };
    let need = spec_window_samples(&spec.window);
    let key = (m.record.clone(), m.mode, need);
    if let Some(d) = cache.records.get(&key) {
        m.data = Some(d.clone());
        return scenario_again(spec);
    }
    let id: RecordId = m
        .record
        .parse()
        .map_err(|_| unresolvable(format!("{:?} is not the id of a stored record", m.record)))?;
    let row = match state.store.roughness(&id).await {
        Ok(r) => r,
        Err(StoreError::NotFound(_)) => {
            return Err(unresolvable(format!("no stored roughness record {id}")));
        }
        Err(e) => return Err(e.into()),
    };
    let raw = state.store.roughness_raw(&id).await?;
    let params: ProcessingParams = serde_json::from_str(&row.params_json)
        .map_err(|e| ApiError::Internal(format!("stored parameters of record {id}: {e}")))?;
    let mode = m.mode;
    let record = m.record.clone();
    let data = state
        .admission
        .run(move |_| {
            let (_, processed, _) = analyse(&raw, &params).map_err(|e| {
                ApiError::Internal(format!("stored record {id} no longer processes: {e}"))
            })?;
            job_data(&record, &processed, &params, mode, need)
                .map_err(|e| unresolvable(format!("record {id}: {e}")))
        })
        .await??;
    cache.records.insert(key, data.clone());
    m.data = Some(data);
    scenario_again(spec)
}

/// Samples of the result window every 0.5 mm.
fn spec_window_samples(w: &crate::engine::spec::WindowSpec) -> usize {
    crate::engine::spec::JobSpec {
        window: *w,
        ..Default::default()
    }
    .window_samples()
}

fn scenario_again(spec: JobSpec) -> Result<Scenario, ApiError> {
    spec.validate().map_err(|e| ApiError::Validation {
        field: e.field,
        message: e.message,
    })
}

/// Fills in `wear_calibration.coefficient_kg_per_n_m` and `wear.coefficient` of `spec` from
/// the stored calibration it names (if any). A calibration that is not stored is a 422
/// naming `wear_calibration.id`.
pub async fn resolve_calibration(state: &AppState, spec: &mut JobSpec) -> Result<(), ApiError> {
    let Some(c) = spec.wear_calibration.as_mut() else {
        return Ok(());
    };
    let raw = c.id.clone();
    let missing = || ApiError::Validation {
        field: "wear_calibration.id".to_string(),
        message: format!("no stored calibration {raw:?}"),
    };
    let id: CalibrationId = raw.parse().map_err(|_| missing())?;
    let row = match state.store.calibration(&id).await {
        Ok(r) => r,
        Err(StoreError::NotFound(_)) => return Err(missing()),
        Err(e) => return Err(e.into()),
    };
    c.coefficient_kg_per_n_m = Some(row.coefficient);
    spec.wear.coefficient = row.coefficient;
    Ok(())
}
