//! Unit checks of `railwear::service::thread_time` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::service::thread_time::*;
use std::time::Duration;

#[test]
fn parses_the_kernel_line_and_differences_saturate() {
    let a = ThreadTimes::parse("1500000000 250000 12\n").expect("three fields");
    assert_eq!(a.on_cpu, Duration::from_millis(1500));
    assert_eq!(a.waiting, Duration::from_micros(250));
    assert_eq!(ThreadTimes::parse("12"), None);
    assert_eq!(ThreadTimes::parse("x y z"), None);
    let b = ThreadTimes::parse("2000000000 250000 13").expect("line");
    assert_eq!(b.since(a).on_cpu, Duration::from_millis(500));
    assert_eq!(a.since(b).on_cpu, Duration::ZERO);
}

#[cfg(target_os = "linux")]
#[test]
fn a_busy_thread_accrues_cpu_time() {
    // Every distribution kernel has scheduler statistics (CONFIG_SCHED_INFO); the
    // hostile-load test relies on them too.
    let t0 = ThreadTimes::now().expect("/proc/thread-self/schedstat");
    let start = std::time::Instant::now();
    let mut x = 0u64;
    while start.elapsed() < Duration::from_millis(50) {
        x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
    }
    let d = ThreadTimes::now().expect("still readable").since(t0);
    // 50 ms of wall time busy: on a CPU for part of it at least (a loaded machine may
    // have kept the thread waiting for the rest), and never more than the wall time.
    assert!(d.on_cpu > Duration::ZERO);
    assert!(d.on_cpu <= start.elapsed() + Duration::from_millis(5));
}
