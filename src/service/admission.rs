//! Admission control for computation on request: everything the API computes while a client
//! waits (receptance curves, decay rates, study track facts and results) rather than in a job.
//!
//! The promise: no read can take the job workers hostage. Four mechanisms keep it.
//!
//! 1. **Cost bounds**: [`MAX_RECEPTANCE_POINTS`] frequencies per receptance; a direct-route
//!    receptance must fit [`DIRECT_BUDGET_S`] by the cost model [`direct_solve_s`] (422 naming
//!    `points`, with the most that fit); a request builds a job track's modal basis only up
//!    to [`MAX_ON_DEMAND_BASIS_DOFS`]; the decay track is fixed by the service. Measured on
//!    this 2-core machine: a 2000-point direct receptance of the canonical track 1.0–1.4 s,
//!    the most expensive decay rate (continuous beam, 6500 DOFs) 1.5 s on two threads,
//!    about 2.5 s on the pool's one.
//! 2. **Its own pool, jobs first.** On-demand work runs on a thread pool of its own with
//!    `--compute-slots` threads (default: the cores the job workers leave free, at least one),
//!    never on the job workers' permits, and each slot computes on one thread (a decay rate
//!    does not fan out there). Its threads run at the lowest OS priority
//!    (`--compute-nice`, default 19): when both kinds of work want the same core, the Linux
//!    scheduler gives a nice-0 job thread 1024/15 ≈ 68× the share of a nice-19 one. A job's
//!    iteration therefore never waits for a request.
//! 3. **Fast refusal when full.** A request waits at most `--compute-wait-ms` for a slot, and
//!    at most `--compute-queue` requests wait at once; past either it is answered 503 with
//!    `Retry-After` at once — never a 408 after burning CPU.
//! 4. **Abandoned work stops.** When the client goes (it disconnects, or the request timeout
//!    fires), its handler future is dropped; the guard in [`Admission::run`] sets the
//!    computation's [`Interrupt`], which it checks between frequencies (a few ms apart). The
//!    time from the client leaving to the thread stopping is observed in
//!    `railwear_compute_overrun_seconds`.
//!
//! Identical concurrent requests share one computation through the report caches
//! (`quick_cache`'s `get_or_insert_async`: the first caller computes, the others wait for its
//! value; if the first caller leaves, the next waiting one takes over). Per-client request
//! rates on these routes are limited in front of all this by [`super::ratelimit`].

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use tokio::sync::{Semaphore, oneshot};

use super::error::ApiError;
use super::metrics::Metrics;
use crate::physics::interrupt::Interrupt;

/// Most frequencies of one receptance request on the API (`points`): the dashboard draws 400;
/// 2000 direct solves of the canonical track take about 0.6 s on one core.
pub const MAX_RECEPTANCE_POINTS: usize = 2000;

/// Largest track whose modal basis a request may build (a dense eigenproblem, measured
/// here: the 447-DOF canonical undamped track about 1 s, 747 DOFs 4.8 s, 849 DOFs 10.5 s).
/// Larger tracks (big job tracks, the canonical beam-damper tracks) get their basis from a
/// job's worker on that track; until then their modal receptance is a 422 naming `method`.
pub const MAX_ON_DEMAND_BASIS_DOFS: usize = 500;

/// CPU budget of one request computed on the direct route, s ("about a second"): the
/// canonical undamped track's 2000-point receptance (2901 solves) is 1.45 s.
pub const DIRECT_BUDGET_S: f64 = 1.5;

/// Measured time of one direct-route frequency solve of the canonical undamped track
/// (447 degrees of freedom), s, on this project's 2-core reference machine.
const REFERENCE_SOLVE_S: f64 = 0.5e-3;

/// Degrees of freedom of that reference track.
const REFERENCE_DOFS: f64 = 447.0;

/// Estimated CPU time of one direct-route solve of a track of `ndof` degrees of freedom, s:
/// the reference solve scaled by (ndof/447)^2.5, the growth measured between the canonical
/// undamped track (0.5 ms) and a 100-bay continuous-beam track of 1699 DOFs (13.7 ms; the
/// exponent 2.5 reproduces the ratio 27 within 2 %). The sparse factors fill in with the
/// damper's coupling, so the growth is faster than linear.
pub fn direct_solve_s(ndof: usize) -> f64 {
    REFERENCE_SOLVE_S * (ndof as f64 / REFERENCE_DOFS).powf(2.5)
}

/// The most frequencies a direct-route receptance of an `ndof`-DOF track may have within
/// [`DIRECT_BUDGET_S`] (its 901-point pinned–pinned search included; 0: none fits), at most
/// [`MAX_RECEPTANCE_POINTS`].
pub fn max_direct_points(ndof: usize) -> usize {
    let solves = (DIRECT_BUDGET_S / direct_solve_s(ndof)).floor() as usize;
    solves
        .saturating_sub(crate::engine::receptance::solves(0))
        .min(MAX_RECEPTANCE_POINTS)
}

/// The suggested wait of a refused request, s (the `Retry-After` header): one on-demand
/// computation takes about a second at most.
pub const BUSY_RETRY_AFTER_SECS: u64 = 1;

/// Settings of the on-demand pool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AdmissionParams {
    /// Computations running at once (threads of the pool), ≥ 1.
    pub slots: usize,
    /// Requests allowed to wait for a slot at once.
    pub queue: usize,
    /// Longest wait for a slot.
    pub wait: Duration,
    /// Niceness of the pool's threads (0 to 19; higher yields more to the job workers).
    pub nice: i32,
}

impl AdmissionParams {
    /// The pool settings of `args` for a process running `workers` job workers.
    pub fn of(args: &crate::service::config::AdmissionArgs, workers: u32) -> Self {
        Self {
            slots: match args.compute_slots {
                0 => Self::auto_slots(workers as usize),
                n => n as usize,
            },
            queue: args.compute_queue as usize,
            wait: std::time::Duration::from_millis(args.compute_wait_ms),
            nice: args.compute_nice as i32,
        }
    }
}

impl AdmissionParams {
    /// The default slot count: the cores left to on-demand work by `workers` job workers,
    /// at least one.
    pub fn auto_slots(workers: usize) -> usize {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        cores.saturating_sub(workers).max(1)
    }
}

/// The on-demand compute pool and its admission rule (cheap to share behind an `Arc`).
pub struct Admission {
    pool: rayon::ThreadPool,
    permits: Arc<Semaphore>,
    waiting: AtomicUsize,
    params: AdmissionParams,
    metrics: Arc<Metrics>,
}

impl std::fmt::Debug for Admission {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Admission")
            .field("params", &self.params)
            .finish_non_exhaustive()
    }
}

/// Why an on-demand computation gave no value.
#[derive(Debug, thiserror::Error)]
pub enum AdmissionError {
    /// Every slot is busy and the wait (or the queue) is full.
    #[error(
        "the service is busy computing other requests ({slots} at once, {queue} waiting); retry \
         in {BUSY_RETRY_AFTER_SECS} s"
    )]
    Busy {
        /// Slots of the pool.
        slots: usize,
        /// Queue length.
        queue: usize,
    },
    /// The computation panicked (a bug; logged).
    #[error("the computation failed unexpectedly")]
    Panicked,
    /// The pool could not be built.
    #[error("cannot start the on-demand compute pool: {0}")]
    Pool(String),
}

impl From<AdmissionError> for ApiError {
    fn from(e: AdmissionError) -> Self {
        match e {
            busy @ AdmissionError::Busy { .. } => ApiError::Busy {
                message: busy.to_string(),
                retry_after_secs: BUSY_RETRY_AFTER_SECS,
            },
            other => ApiError::Internal(other.to_string()),
        }
    }
}

/// Lowers the calling thread's scheduling priority to `nice` (Linux: niceness is per thread).
/// Failure (a sandbox that forbids it) leaves the priority as it was, with a warning.
fn lower_priority(nice: i32) {
    #[cfg(target_os = "linux")]
    {
        // SAFETY: gettid and setpriority take plain integers and touch no memory of ours.
        let rc = unsafe {
            let tid = libc::syscall(libc::SYS_gettid) as libc::id_t;
            libc::setpriority(libc::PRIO_PROCESS, tid, nice)
        };
        if rc != 0 {
            tracing::warn!(
                nice,
                error = %std::io::Error::last_os_error(),
                "cannot lower the priority of an on-demand compute thread"
            );
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = nice;
}

/// Marks the computation abandoned if the waiting future is dropped before its answer.
struct AbandonGuard {
    interrupt: Interrupt,
    left_at: Arc<std::sync::Mutex<Option<Instant>>>,
    armed: bool,
}

impl Drop for AbandonGuard {
    fn drop(&mut self) {
        if self.armed {
            if let Ok(mut t) = self.left_at.lock() {
                *t = Some(Instant::now());
            }
            self.interrupt.set();
        }
    }
}

impl Admission {
    /// A pool of `params.slots` threads at niceness `params.nice`.
    pub fn new(params: AdmissionParams, metrics: Arc<Metrics>) -> Result<Self, AdmissionError> {
        let slots = params.slots.max(1);
        let nice = params.nice;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(slots)
            .thread_name(|i| format!("railwear-compute-{i}"))
            .start_handler(move |_| lower_priority(nice))
            .build()
            .map_err(|e| AdmissionError::Pool(e.to_string()))?;
        Ok(Self {
            pool,
            permits: Arc::new(Semaphore::new(slots)),
            waiting: AtomicUsize::new(0),
            params: AdmissionParams { slots, ..params },
            metrics,
        })
    }

    /// The settings in force.
    pub fn params(&self) -> AdmissionParams {
        self.params
    }

    /// The refusal of a request that found the pool full (counted by the HTTP middleware
    /// from the response).
    fn refuse(&self) -> AdmissionError {
        AdmissionError::Busy {
            slots: self.params.slots,
            queue: self.params.queue,
        }
    }

    /// Runs `f` on the pool once a slot is free (waiting at most the configured time), with
    /// the current tracing span. `f` gets the computation's [`Interrupt`]: it is set when the
    /// future returned here is dropped before the answer (the client left), and `f` should
    /// return early at its next checkpoint. The slot stays taken until `f` has returned, so
    /// an abandoned computation still counts against the pool until it stops.
    pub async fn run<T, F>(&self, f: F) -> Result<T, AdmissionError>
    where
        T: Send + 'static,
        F: FnOnce(&Interrupt) -> T + Send + 'static,
    {
        let permit = match self.permits.clone().try_acquire_owned() {
            Ok(p) => p,
            Err(_) => {
                let (_place, queued) = Waiting::enter(&self.waiting);
                if queued >= self.params.queue {
                    return Err(self.refuse());
                }
                match tokio::time::timeout(self.params.wait, self.permits.clone().acquire_owned())
                    .await
                {
                    Ok(Ok(p)) => p,
                    Ok(Err(_)) | Err(_) => return Err(self.refuse()),
                }
            }
        };
        let interrupt = Interrupt::new();
        let left_at = Arc::new(std::sync::Mutex::new(None));
        let mut guard = AbandonGuard {
            interrupt: interrupt.clone(),
            left_at: left_at.clone(),
            armed: true,
        };
        let (tx, rx) = oneshot::channel();
        let metrics = self.metrics.clone();
        let span = tracing::Span::current();
        metrics.compute_started();
        self.pool.spawn(move || {
            let started = Instant::now();
            let out = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                span.in_scope(|| f(&interrupt))
            }));
            let left = left_at.lock().ok().and_then(|t| *t);
            metrics.compute_finished(started.elapsed(), left.map(|t| t.elapsed()));
            // The slot is free before the answer leaves, so the client's next request finds
            // it free.
            drop(permit);
            // The receiver is gone if the client left; nothing to tell then.
            let _ = tx.send(out);
        });
        let out = rx.await;
        guard.armed = false;
        match out {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(_)) | Err(_) => {
                tracing::error!("an on-demand computation panicked");
                Err(AdmissionError::Panicked)
            }
        }
    }
}

/// A place in the wait for a slot, given up when dropped (also when the client leaves while
/// waiting).
struct Waiting<'a>(&'a AtomicUsize);

impl<'a> Waiting<'a> {
    /// Takes a place; returns it with the number of requests that were waiting before.
    fn enter(count: &'a AtomicUsize) -> (Self, usize) {
        let before = count.fetch_add(1, Ordering::AcqRel);
        (Self(count), before)
    }
}

impl Drop for Waiting<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}
