//! Per-client request rates on the costly routes (those that compute on request: receptance,
//! decay, charts, study results): a GCRA limiter per client address from the `governor`
//! crate (the one `tower_governor` wraps; used directly so that a request bearing the
//! service's API token — the operator's own dashboard or scripts — can pass unlimited, which
//! that layer cannot express). Over the limit: 429 problem+json with `Retry-After`, counted
//! in `railwear_refusals_total{reason="rate_limit"}`.
//!
//! Each client address (IPv4, or the /64 of an IPv6 address, since one host usually holds a
//! whole /64) may send `--rate-limit-burst` costly requests at once, refilled at
//! `--rate-limit-per-minute`. Behind a reverse proxy every client shares the proxy's address:
//! raise the limits there, or let the proxy limit per client.

use std::net::{IpAddr, Ipv6Addr};
use std::num::NonZeroU32;
use std::sync::atomic::{AtomicU64, Ordering};

use governor::clock::{Clock, DefaultClock};
use governor::state::keyed::DefaultKeyedStateStore;
use governor::{Quota, RateLimiter};

/// The limiter of one service: one bucket per client key.
pub struct ClientLimits {
    limiter: Option<RateLimiter<IpAddr, DefaultKeyedStateStore<IpAddr>, DefaultClock>>,
    clock: DefaultClock,
    checks: AtomicU64,
}

impl std::fmt::Debug for ClientLimits {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClientLimits")
            .field("enabled", &self.limiter.is_some())
            .finish_non_exhaustive()
    }
}

/// Buckets idle long enough to be full again are dropped every this many checks, so the
/// memory stays bounded by the clients of the last minutes.
const RETAIN_EVERY: u64 = 4096;

/// The key of a client: its IPv4 address, or the /64 network of its IPv6 address.
pub fn client_key(addr: IpAddr) -> IpAddr {
    match addr {
        IpAddr::V4(_) => addr,
        IpAddr::V6(v6) => match v6.to_ipv4_mapped() {
            Some(v4) => IpAddr::V4(v4),
            None => {
                let s = v6.segments();
                IpAddr::V6(Ipv6Addr::new(s[0], s[1], s[2], s[3], 0, 0, 0, 0))
            }
        },
    }
}

impl ClientLimits {
    /// `burst` requests at once per client, refilled at `per_minute`; `burst = 0` turns the
    /// limit off.
    pub fn new(burst: u32, per_minute: u32) -> Self {
        let limiter = match (NonZeroU32::new(burst), NonZeroU32::new(per_minute)) {
            (Some(burst), Some(rate)) => Some(RateLimiter::keyed(
                Quota::per_minute(rate).allow_burst(burst),
            )),
            _ => None,
        };
        Self {
            limiter,
            clock: DefaultClock::default(),
            checks: AtomicU64::new(0),
        }
    }

    /// `Ok` if the client at `addr` may send a costly request now; otherwise the wait until
    /// it may, whole seconds (at least 1).
    pub fn check(&self, addr: IpAddr) -> Result<(), u64> {
        let Some(limiter) = &self.limiter else {
            return Ok(());
        };
        if self.checks.fetch_add(1, Ordering::Relaxed) % RETAIN_EVERY == RETAIN_EVERY - 1 {
            limiter.retain_recent();
        }
        limiter.check_key(&client_key(addr)).map_err(|not_until| {
            let wait = not_until.wait_time_from(self.clock.now());
            wait.as_secs_f64().ceil().max(1.0) as u64
        })
    }
}
