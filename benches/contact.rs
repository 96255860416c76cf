//! A freight pass with wear — the interaction over the lumped-damper track and the wear of
//! both wheels over the 6 m window (`Engine::train_wear`) — with the quasi-steady and the
//! non-steady tangential contact and the linear 3D filter, in the same run. Run: `cargo bench --bench contact`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::engine::evolution::Engine;
use railwear::engine::spec::parse_spec;

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("contact");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(20))
        .warm_up_time(Duration::from_secs(2));
    for model in ["quasi_steady", "linear_3d", "non_steady"] {
        let spec = format!(
            r#"{{"track": {{"damper": "lumped_mass"}}, "wear": {{"tangential": "{model}"}}}}"#
        );
        let scenario = parse_spec(&spec).and_then(|s| s.validate()).expect("spec");
        let engine = Engine::new(scenario).expect("engine");
        let profile = engine.profile_of(&engine.initial_state()).expect("profile");
        // The first call builds linear_3d's response table (once per contact and process);
        // the iterations measure the pass itself.
        let train = engine.train_wear(&profile, 0).expect("wear").result.train;
        eprintln!("train 0 of the default mix: {train}");
        g.bench_function(format!("freight_pass_with_wear/{model}"), |b| {
            b.iter(|| engine.train_wear(black_box(&profile), 0).expect("wear"))
        });
    }
    g.finish();
}

criterion_group!(contact, benches);
criterion_main!(contact);
