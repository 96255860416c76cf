//! Evolution engine: one mixed-traffic iteration (3 trains, lumped-mass dampers) on 1 and 2
//! threads, and the default 10-iteration job end to end (engine build included).
//! Run: `cargo bench --bench engine`.

use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::engine::evolution::Engine;
use railwear::engine::spec::parse_spec;

fn benches(c: &mut Criterion) {
    let scenario = parse_spec(r#"{"track": {"damper": "lumped_mass"}}"#)
        .and_then(|s| s.validate())
        .expect("spec");
    let engine = Engine::new(scenario).expect("engine");
    let state = engine.initial_state();
    let mut g = c.benchmark_group("engine");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(15))
        .warm_up_time(Duration::from_secs(1));
    for threads in [1, 2] {
        g.bench_function(
            format!("mixed_iteration_lumped_mass/{threads}_threads"),
            |b| b.iter(|| engine.step(black_box(&state), threads).expect("step")),
        );
    }
    g.bench_function("default_job_10_iterations/2_threads", |b| {
        b.iter(|| {
            let s = parse_spec("{}").and_then(|s| s.validate()).expect("spec");
            let e = Engine::new(s).expect("engine");
            let cancel = AtomicBool::new(false);
            e.run(e.initial_state(), 10, 2, &cancel, |_, _| {})
                .expect("run")
        })
    });
    g.finish();
}

criterion_group!(engine, benches);
criterion_main!(engine);
