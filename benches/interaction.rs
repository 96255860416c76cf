//! One freight pass (4.8 → 18.02 m, two wheels, 0.5 mm steps) per damper design, soft pads.
//! Run: `cargo bench --bench interaction`. The modal states and steps are printed once.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::physics::bands::default_initial_spectrum_db;
use railwear::physics::damper::DamperDesign;
use railwear::physics::interaction::{InteractionParams, MovingLoadModel, felt_roughness, run};
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::roughness::synthesize;
use railwear::physics::track::{Pads, TrackModel, TrackParams};
use railwear::physics::vehicle::TrainKind;

fn benches(c: &mut Criterion) {
    let train = TrainKind::Freight.train();
    let rough = synthesize(&default_initial_spectrum_db(), 30.0, 0.5e-3, 1).expect("roughness");
    let felt = felt_roughness(&rough, &train, 0.008, 2.1e11, 0.3);
    let params = InteractionParams::default();
    for design in DamperDesign::ALL {
        let model = TrackModel::new(&TrackParams::canonical(Pads::Soft, design)).expect("model");
        let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
        let moving = MovingLoadModel::new(&model, &basis);
        let steps = run(&moving, &train, &felt, &params).expect("run").steps();
        eprintln!(
            "{}: {} modal states, {} steps",
            design.name(),
            moving.states(),
            steps
        );
        let mut g = c.benchmark_group("interaction");
        g.sample_size(10)
            .measurement_time(Duration::from_secs(10))
            .warm_up_time(Duration::from_secs(1));
        g.bench_function(format!("freight_pass/{}", design.name()), |b| {
            b.iter(|| run(&moving, &train, black_box(&felt), &params).expect("run"))
        });
        g.finish();
    }
}

criterion_group!(interaction, benches);
criterion_main!(interaction);
