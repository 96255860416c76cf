//! Shared FFT plans for the whole process. rustfft's planner keeps every plan it made (its
//! twiddle factors and its choice of algorithm for a length); a planner made per call, as the
//! wear filter, the contact filter and the band estimator did, recomputes the twiddles each
//! time: a profile of the committed damper-tuning study found 8 % of its time in `sincos`,
//! nearly all of it there. One planner behind a lock plans each length once; the plan is then
//! used without the lock. The planner's choice depends only on the length and the CPU, so the
//! shared plan is the one a fresh planner makes: the same bits.

use std::sync::{Arc, Mutex, OnceLock};

use rustfft::{Fft, FftDirection, FftPlanner};

fn planner() -> &'static Mutex<FftPlanner<f64>> {
    static PLANNER: OnceLock<Mutex<FftPlanner<f64>>> = OnceLock::new();
    PLANNER.get_or_init(|| Mutex::new(FftPlanner::new()))
}

fn plan(len: usize, direction: FftDirection) -> Arc<dyn Fft<f64>> {
    // A panic elsewhere while the lock was held leaves the planner's cache whole (it only
    // inserts finished plans), so a poisoned lock is used as it is.
    let mut p = planner().lock().unwrap_or_else(|e| e.into_inner());
    p.plan_fft(len, direction)
}

/// The forward transform X_k = Σ_n x_n e^{−2πi kn/len} (unnormalised) of length `len`.
pub fn forward(len: usize) -> Arc<dyn Fft<f64>> {
    plan(len, FftDirection::Forward)
}

/// The inverse transform x_n = Σ_k X_k e^{+2πi kn/len} (unnormalised: len × the inverse) of
/// length `len`.
pub fn inverse(len: usize) -> Arc<dyn Fft<f64>> {
    plan(len, FftDirection::Inverse)
}
