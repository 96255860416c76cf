//! The shared state every handler and worker sees: the store, the settings, the pools, the
//! caches, the metrics and the change hub (cheap to clone). Built once by the composition
//! root ([`super::app`]).

use std::sync::Arc;
use std::sync::atomic::AtomicUsize;

use tokio::sync::Semaphore;
use tokio_util::sync::CancellationToken;

use super::admission::{Admission, AdmissionError, AdmissionParams};
use super::auth::Auth;
use super::caches::Reports;
use super::config::ServeArgs;
use super::events::EventHub;
use super::metrics::Metrics;
use super::ratelimit::ClientLimits;
use super::store::Store;
use crate::engine::context::ContextCache;

/// Everything a handler or worker needs (cheap to clone).
#[derive(Clone)]
pub struct AppState {
    /// The job store.
    pub store: Store,
    /// Change notifications.
    pub hub: EventHub,
    /// Settings.
    pub config: Arc<ServeArgs>,
    /// CPU permits of the job workers (`--workers`, at least one): job iterations and engine
    /// builds only; computation on request runs on [`Self::admission`].
    pub cpu: Arc<Semaphore>,
    /// The on-demand compute pool and its admission rule (receptance, decay, study results).
    pub admission: Arc<Admission>,
    /// Per-client rate limits of the costly routes.
    pub limits: Arc<ClientLimits>,
    /// Cancelled when the service shuts down.
    pub shutdown: CancellationToken,
    /// Worker loops running now.
    pub workers_alive: Arc<AtomicUsize>,
    /// Track contexts (FE model + modal basis) shared by jobs and receptance reports.
    pub contexts: Arc<ContextCache>,
    /// Computed reports (receptances, initial spectra), typed.
    pub reports: Arc<Reports>,
    /// Prometheus metrics.
    pub metrics: Arc<Metrics>,
    /// The bearer-token check.
    pub auth: Arc<Auth>,
}

impl AppState {
    /// The state of a service with settings `config` on `store`.
    pub fn new(
        store: Store,
        config: ServeArgs,
        shutdown: CancellationToken,
    ) -> Result<Self, AdmissionError> {
        let metrics = Arc::new(Metrics::new());
        let admission = Admission::new(
            AdmissionParams::of(&config.admission, config.workers),
            metrics.clone(),
        )?;
        Ok(Self {
            store,
            hub: EventHub::new(),
            cpu: Arc::new(Semaphore::new(config.workers.max(1) as usize)),
            admission: Arc::new(admission),
            limits: Arc::new(ClientLimits::new(
                config.admission.rate_limit_burst,
                config.admission.rate_limit_per_minute,
            )),
            auth: Arc::new(Auth::from_config(&config)),
            contexts: Arc::new(ContextCache::new(
                config.caches.track_cache_entries as usize,
            )),
            reports: Arc::new(Reports::new(config.caches.report_cache_entries as usize)),
            config: Arc::new(config),
            shutdown,
            workers_alive: Arc::new(AtomicUsize::new(0)),
            metrics,
        })
    }
}
