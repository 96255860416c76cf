//! Prometheus metrics: `GET /metrics` in the Prometheus text exposition format (version 0.0.4).
//!
//! Built on [`prometheus_client`] (the Prometheus project's own Rust client) rather than
//! `metrics` + `metrics-exporter-prometheus`: its registry is an ordinary value owned by the
//! service instead of a process-wide recorder, so several services in one process (the test
//! suite starts many) never mix their counts, and the metric types (counter, gauge, histogram,
//! label sets as structs) are checked at compile time. It also encodes the classic 0.0.4 text
//! format every Prometheus version scrapes.
//!
//! Series (all prefixed `railwear_`):
//!
//! | series | type | labels | source |
//! |---|---|---|---|
//! | `jobs` | gauge | `status` | the store, at scrape time |
//! | `queue_depth` | gauge | | queued jobs, the store, at scrape time |
//! | `iterations_stored` | gauge | | stored iteration rows, the store, at scrape time |
//! | `iteration_duration_seconds` | histogram | | the worker, per computed iteration |
//! | `iteration_cpu_seconds_total` | counter | | the worker: time its iteration threads ran on a CPU (Linux scheduler statistics) |
//! | `iteration_cpu_wait_seconds_total` | counter | | the worker: time its iteration threads were runnable but waited for a CPU — starvation of jobs by other work on the machine |
//! | `lease_losses_total` | counter | | the worker, per job run that lost its lease |
//! | `track_contexts_total` | counter | `provenance` (`built`, `cached`) | the worker, per job run: whether its track's modal basis was built or reused |
//! | `change_listener_connects_total` | counter | | PostgreSQL only: each (re)connection of the `LISTEN` connection (more than one: it was lost and came back) |
//! | `http_requests_total` | counter | `method`, `route`, `status` | the HTTP middleware |
//! | `http_request_duration_seconds` | histogram | `method`, `route`, `status` | the HTTP middleware |
//! | `refusals_total` | counter | `reason` (`rate_limit`, `compute_busy`, `job_queue_full`) | requests refused for load: the per-client rate limit (429), the on-demand pool (503), the job queue limit (429) |
//! | `compute_running` | gauge | | on-demand computations running on the compute pool now |
//! | `compute_duration_seconds` | histogram | | run time of each on-demand computation |
//! | `compute_abandoned_total` | counter | | on-demand computations whose client left before the answer |
//! | `compute_overrun_seconds` | histogram | | for those: time from the client leaving to the computation stopping |
//!
//! Label cardinality is bounded: `route` is the router's matched path template
//! (`/v1/jobs/{id}`, never the raw URI; `unmatched` for the fallback), `method` is one of the
//! standard methods or `other`, and `status` is a three-digit code.

use std::sync::atomic::AtomicU64;

use prometheus_client::encoding::EncodeLabelSet;
use prometheus_client::metrics::counter::Counter;
use prometheus_client::metrics::family::Family;
use prometheus_client::metrics::gauge::Gauge;
use prometheus_client::metrics::histogram::{Histogram, exponential_buckets};
use prometheus_client::registry::{Registry, Unit};

use super::store::{JobCounts, JobStatus};
use crate::engine::context::Provenance;

/// Labels of the HTTP series.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
pub struct HttpLabels {
    /// Request method (`GET`, `POST`, … or `other`).
    pub method: &'static str,
    /// Matched route template, or `unmatched`.
    pub route: String,
    /// Response status code.
    pub status: u16,
}

/// Labels of the track-context counter.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct ProvenanceLabels {
    provenance: &'static str,
}

/// Why a request was refused for load (the `reason` label of `refusals_total`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Refusal {
    /// The client's request rate on the costly routes is over its limit (429).
    RateLimit,
    /// The on-demand compute pool is full (503).
    ComputeBusy,
    /// The job queue is at `--max-queued-jobs` (429).
    JobQueueFull,
}

impl Refusal {
    /// Every reason, in label order.
    pub const ALL: [Refusal; 3] = [
        Refusal::RateLimit,
        Refusal::ComputeBusy,
        Refusal::JobQueueFull,
    ];

    /// The label value.
    pub fn name(self) -> &'static str {
        match self {
            Refusal::RateLimit => "rate_limit",
            Refusal::ComputeBusy => "compute_busy",
            Refusal::JobQueueFull => "job_queue_full",
        }
    }
}

/// Labels of the refusal counter.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct ReasonLabels {
    reason: &'static str,
}

/// Labels of the job gauge.
#[derive(Clone, Debug, Hash, PartialEq, Eq, EncodeLabelSet)]
struct StatusLabels {
    status: &'static str,
}

/// A histogram constructor nameable in a [`Family`] type.
type HistogramFn = fn() -> Histogram;

/// HTTP latency buckets, s: 0.5 ms to about 32 s (doubling).
fn http_histogram() -> Histogram {
    Histogram::new(exponential_buckets(0.0005, 2.0, 17))
}

/// The service's metrics (cheap to share behind an `Arc`).
pub struct Metrics {
    registry: Registry,
    jobs: Family<StatusLabels, Gauge>,
    queue_depth: Gauge,
    iterations_stored: Gauge,
    iteration_duration: Histogram,
    iteration_cpu: Counter<f64, AtomicU64>,
    iteration_cpu_wait: Counter<f64, AtomicU64>,
    lease_losses: Counter,
    track_contexts: Family<ProvenanceLabels, Counter>,
    listener_connects: Counter,
    http_requests: Family<HttpLabels, Counter>,
    http_duration: Family<HttpLabels, Histogram, HistogramFn>,
    refusals: Family<ReasonLabels, Counter>,
    compute_running: Gauge,
    compute_duration: Histogram,
    compute_abandoned: Counter,
    compute_overrun: Histogram,
}

impl std::fmt::Debug for Metrics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Metrics").finish_non_exhaustive()
    }
}

impl Default for Metrics {
    fn default() -> Self {
        Self::new()
    }
}

/// Every job status, in the order the gauge lists them.
const STATUSES: [JobStatus; 5] = [
    JobStatus::Queued,
    JobStatus::Running,
    JobStatus::Succeeded,
    JobStatus::Failed,
    JobStatus::Cancelled,
];

impl Metrics {
    /// A registry with every series registered (all zero).
    pub fn new() -> Self {
        let mut registry = Registry::with_prefix("railwear");
        let jobs = Family::<StatusLabels, Gauge>::default();
        registry.register(
            "jobs",
            "Jobs in the store by status (read at scrape time)",
            jobs.clone(),
        );
        let queue_depth = Gauge::default();
        registry.register(
            "queue_depth",
            "Jobs waiting for a worker (status queued, read at scrape time)",
            queue_depth.clone(),
        );
        let iterations_stored = Gauge::default();
        registry.register(
            "iterations_stored",
            "Iterations stored for all jobs in the store (read at scrape time)",
            iterations_stored.clone(),
        );
        // 50 ms to about 14 min (doubling): a small job's iteration takes tenths of a second,
        // a continuous-beam mixed-traffic one seconds.
        let iteration_duration = Histogram::new(exponential_buckets(0.05, 2.0, 15));
        registry.register_with_unit(
            "iteration_duration",
            "Compute time of one job iteration (engine step, excluding the wait for a CPU permit and the store)",
            Unit::Seconds,
            iteration_duration.clone(),
        );
        let iteration_cpu = Counter::<f64, AtomicU64>::default();
        registry.register_with_unit(
            "iteration_cpu",
            "Time job iterations ran on a CPU, as the Linux scheduler counts it (absent elsewhere)",
            Unit::Seconds,
            iteration_cpu.clone(),
        );
        let iteration_cpu_wait = Counter::<f64, AtomicU64>::default();
        registry.register_with_unit(
            "iteration_cpu_wait",
            "Time job iterations were runnable but waited for a CPU held by other work \
             (starvation); compare with iteration_cpu_seconds_total",
            Unit::Seconds,
            iteration_cpu_wait.clone(),
        );
        let lease_losses = Counter::default();
        registry.register(
            "lease_losses",
            "Job runs stopped because their lease was lost (heartbeat or fenced write found another owner)",
            lease_losses.clone(),
        );
        let listener_connects = Counter::default();
        registry.register(
            "change_listener_connects",
            "Connections of the PostgreSQL change listener (LISTEN); each one after the first \
             followed a lost connection",
            listener_connects.clone(),
        );
        let track_contexts = Family::<ProvenanceLabels, Counter>::default();
        registry.register(
            "track_contexts",
            "Job runs by whether their track context (FE model and modal basis) was built or taken from the cache",
            track_contexts.clone(),
        );
        for provenance in ["built", "cached"] {
            let _ = track_contexts.get_or_create(&ProvenanceLabels { provenance });
        }
        let http_requests = Family::<HttpLabels, Counter>::default();
        registry.register(
            "http_requests",
            "HTTP requests answered, by method, matched route and status",
            http_requests.clone(),
        );
        let http_duration =
            Family::<HttpLabels, Histogram, HistogramFn>::new_with_constructor(http_histogram);
        registry.register_with_unit(
            "http_request_duration",
            "Time from receiving an HTTP request to its response head, by method, matched route and status",
            Unit::Seconds,
            http_duration.clone(),
        );
        for s in STATUSES {
            jobs.get_or_create(&StatusLabels { status: s.as_str() })
                .set(0);
        }
        let refusals = Family::<ReasonLabels, Counter>::default();
        registry.register(
            "refusals",
            "Requests refused for load, by reason: rate_limit (429, per-client limit of the \
             costly routes), compute_busy (503, the on-demand compute pool is full), \
             job_queue_full (429, --max-queued-jobs)",
            refusals.clone(),
        );
        for r in Refusal::ALL {
            let _ = refusals.get_or_create(&ReasonLabels { reason: r.name() });
        }
        let compute_running = Gauge::default();
        registry.register(
            "compute_running",
            "On-demand computations (receptance, decay, study results) running now",
            compute_running.clone(),
        );
        // 1 ms to about 16 s (doubling).
        let compute_duration = Histogram::new(exponential_buckets(0.001, 2.0, 15));
        registry.register_with_unit(
            "compute_duration",
            "Run time of one on-demand computation on the compute pool",
            Unit::Seconds,
            compute_duration.clone(),
        );
        let compute_abandoned = Counter::default();
        registry.register(
            "compute_abandoned",
            "On-demand computations whose client left (disconnected or timed out) before the answer",
            compute_abandoned.clone(),
        );
        let compute_overrun = Histogram::new([0.01, 0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 5.0]);
        registry.register_with_unit(
            "compute_overrun",
            "Of the abandoned computations: time from the client leaving to the computation stopping",
            Unit::Seconds,
            compute_overrun.clone(),
        );
        Self {
            registry,
            jobs,
            queue_depth,
            iterations_stored,
            iteration_duration,
            iteration_cpu,
            iteration_cpu_wait,
            lease_losses,
            track_contexts,
            listener_connects,
            http_requests,
            http_duration,
            refusals,
            compute_running,
            compute_duration,
            compute_abandoned,
            compute_overrun,
        }
    }

    /// Counts a request refused for load.
    pub fn refused(&self, reason: Refusal) {
        self.refusals
            .get_or_create(&ReasonLabels {
                reason: reason.name(),
            })
            .inc();
    }

    /// Requests refused for `reason` so far.
    pub fn refusals(&self, reason: Refusal) -> u64 {
        self.refusals
            .get_or_create(&ReasonLabels {
                reason: reason.name(),
            })
            .get()
    }

    /// An on-demand computation started on the pool.
    pub fn compute_started(&self) {
        self.compute_running.inc();
    }

    /// An on-demand computation ended after `ran`; `since_left` is the time since its client
    /// left, if it did.
    pub fn compute_finished(
        &self,
        ran: std::time::Duration,
        since_left: Option<std::time::Duration>,
    ) {
        self.compute_running.dec();
        self.compute_duration.observe(ran.as_secs_f64());
        if let Some(overrun) = since_left {
            self.compute_abandoned.inc();
            self.compute_overrun.observe(overrun.as_secs_f64());
        }
    }

    /// On-demand computations running now.
    pub fn compute_running(&self) -> i64 {
        self.compute_running.get()
    }

    /// Counts a job run's track context as built or reused.
    pub fn track_context(&self, provenance: Provenance) {
        self.track_contexts
            .get_or_create(&ProvenanceLabels {
                provenance: provenance.name(),
            })
            .inc();
    }

    /// Job runs whose track context was (built, cached) so far.
    pub fn track_contexts(&self) -> (u64, u64) {
        let get = |provenance| {
            self.track_contexts
                .get_or_create(&ProvenanceLabels { provenance })
                .get()
        };
        (get("built"), get("cached"))
    }

    /// Records the compute time of one iteration, s.
    pub fn observe_iteration(&self, seconds: f64) {
        self.iteration_duration.observe(seconds);
    }

    /// Adds one iteration's scheduler account: time on a CPU and time waiting for one.
    pub fn observe_iteration_cpu(&self, on_cpu: std::time::Duration, waiting: std::time::Duration) {
        self.iteration_cpu.inc_by(on_cpu.as_secs_f64());
        self.iteration_cpu_wait.inc_by(waiting.as_secs_f64());
    }

    /// Counts a job run that lost its lease.
    pub fn lease_lost(&self) {
        self.lease_losses.inc();
    }

    /// Job runs that lost their lease so far.
    pub fn lease_losses(&self) -> u64 {
        self.lease_losses.get()
    }

    /// Counts a (re)connection of the change listener.
    pub fn listener_connected(&self) {
        self.listener_connects.inc();
    }

    /// Records one answered HTTP request and its latency, s.
    pub fn observe_http(&self, labels: HttpLabels, seconds: f64) {
        self.http_duration.get_or_create(&labels).observe(seconds);
        self.http_requests.get_or_create(&labels).inc();
    }

    /// Sets the store-backed gauges from `counts`, then encodes every series (Prometheus
    /// text format).
    pub fn encode_with(&self, counts: &JobCounts) -> Result<String, std::fmt::Error> {
        for s in STATUSES {
            let n = counts.by_status(s);
            self.jobs
                .get_or_create(&StatusLabels { status: s.as_str() })
                .set(n);
        }
        self.queue_depth.set(counts.by_status(JobStatus::Queued));
        self.iterations_stored.set(counts.iterations);
        let mut out = String::new();
        prometheus_client::encoding::prometheus_text::encode(&mut out, &self.registry)?;
        Ok(out)
    }
}
