//! How long the calling thread has run on a CPU, and how long it has waited for one, as the
//! Linux scheduler counts them (`/proc/thread-self/schedstat`: nanoseconds on a CPU,
//! nanoseconds runnable on a run queue, time slices).
//!
//! The worker reads it around each job iteration, so `/metrics` tells whether a job was
//! starved of CPU (waiting) or merely slowed by what shares the machine's caches and memory
//! (more CPU time for the same work). The two need different remedies: the first is the
//! service's scheduling policy (`--compute-nice`, `--compute-slots`), the second is hardware.

use std::time::Duration;

/// The scheduler's account of one thread since it started.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ThreadTimes {
    /// Time spent running on a CPU.
    pub on_cpu: Duration,
    /// Time spent runnable but waiting for a CPU (another thread had it).
    pub waiting: Duration,
}

impl ThreadTimes {
    /// The calling thread's times, or `None` where the kernel does not expose them (not
    /// Linux, or a kernel without scheduler statistics).
    pub fn now() -> Option<Self> {
        let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
        Self::parse(&text)
    }

    /// Parses the first two fields of a `schedstat` line (nanoseconds).
    pub fn parse(text: &str) -> Option<Self> {
        let mut fields = text.split_ascii_whitespace();
        let on_cpu = fields.next()?.parse::<u64>().ok()?;
        let waiting = fields.next()?.parse::<u64>().ok()?;
        Some(Self {
            on_cpu: Duration::from_nanos(on_cpu),
            waiting: Duration::from_nanos(waiting),
        })
    }

    /// What accrued between `earlier` and `self` (zero where a counter went backwards, which
    /// only a different thread's reading could cause).
    pub fn since(self, earlier: Self) -> Self {
        Self {
            on_cpu: self.on_cpu.saturating_sub(earlier.on_cpu),
            waiting: self.waiting.saturating_sub(earlier.waiting),
        }
    }
}
