//! The one work queue of the crate: `n` independent tasks on at most `threads` scoped threads,
//! results in task order. Used by the decay rate (its bands), the engine (trains of an
//! iteration, runs of a study) and the paper report (independent tracks), so results never
//! depend on the thread count or on scheduling. It lives with the numerics, the lowest layer,
//! so that every layer above can use it.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Runs `task(i)` for every `i < n` on at most `threads` threads (at least one, at most `n`)
/// and returns the results in index order. Each thread takes the next unstarted index, so
/// uneven tasks keep every thread busy. A task that panics propagates its panic here.
///
/// With one thread (or one task) the tasks run on the calling thread, in order: no thread is
/// spawned, so the caller's scheduling priority and accounting cover the work.
pub fn map_indexed<R: Send>(n: usize, threads: usize, task: impl Fn(usize) -> R + Sync) -> Vec<R> {
    if threads.clamp(1, n.max(1)) == 1 {
        return (0..n).map(task).collect();
    }
    let slots: Vec<Mutex<Option<R>>> = (0..n).map(|_| Mutex::new(None)).collect();
    let next = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..threads.clamp(1, n.max(1)) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n {
                        break;
                    }
                    let out = task(i);
                    if let Ok(mut slot) = slots[i].lock() {
                        *slot = Some(out);
                    }
                }
            });
        }
    });
    // Every index was taken by exactly one thread and the scope joined them all (a panic in a
    // task re-panics at the end of the scope), so every slot is filled.
    slots
        .into_iter()
        .filter_map(|m| m.into_inner().ok().flatten())
        .collect()
}
