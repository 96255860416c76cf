//! The SQL-backed queue, on either store: claim the oldest queued job in one statement
//! (PostgreSQL: `FOR UPDATE SKIP LOCKED`, so concurrent claimers on many machines never wait
//! for each other or take the same job; SQLite: on its single writer connection), a per-job
//! lease renewed by a heartbeat, every worker write fenced on the lease owner (a fresh token
//! per claim), and a reaper that re-queues only jobs whose lease expired, failing those out
//! of attempts. No transaction is held open across compute.
//!
//! Results are stored exactly once although execution is at least once: each iteration row
//! is keyed on (job, iteration) and written in the same transaction as the progress update
//! and the resume profile; the progress update is also fenced on the expected previous
//! iteration, so a worker can never store an iteration twice or out of order.
//!
//! The operations are methods of [`super::store::Store`]; this module names their types.

pub use super::store::{AfterStore, Claimed, IterationRecord, Reaped};
