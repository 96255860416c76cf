//! One freight pass (4.8 → 18.02 m, two wheels, 0.5 mm steps) per damper design, soft pads.
//! Run: `cargo bench --bench interaction`. The modal states and steps are printed once.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::physics::bands::default_initial_spectrum_db;
use railwear::physics::damper::{ClipModel, DamperDesign};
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
    // Every design with its defaults, then the clipped designs' alternatives: the point
    // absorber (no clip) and each clip model (docs/model.md §2.2).
    let mut cases: Vec<(String, TrackParams)> = DamperDesign::ALL
        .into_iter()
        .map(|d| (d.name().to_string(), TrackParams::canonical(Pads::Soft, d)))
        .collect();
    for design in [DamperDesign::LumpedMass, DamperDesign::TwoFrequency] {
        let mut point = TrackParams::canonical(Pads::Soft, design);
        point.damper.clip_length_m = 0.0;
        cases.push((format!("{}_point", design.name()), point));
        for clip_model in [ClipModel::Shares, ClipModel::RigidBlock] {
            let mut p = TrackParams::canonical(Pads::Soft, design);
            p.damper.clip_model = clip_model;
            cases.push((format!("{}_clip_{}", design.name(), clip_model.name()), p));
        }
    }
    for (name, track) in cases {
        let model = TrackModel::new(&track).expect("model");
        let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
        let moving = MovingLoadModel::new(&model, &basis);
        let steps = run(&moving, &train, &felt, &params).expect("run").steps();
        eprintln!("{name}: {} modal states, {} steps", moving.states(), steps);
        let mut g = c.benchmark_group("interaction");
        g.sample_size(10)
            .measurement_time(Duration::from_secs(10))
            .warm_up_time(Duration::from_secs(1));
        g.bench_function(format!("freight_pass/{name}"), |b| {
            b.iter(|| run(&moving, &train, black_box(&felt), &params).expect("run"))
        });
        g.finish();
    }
}

criterion_group!(interaction, benches);
criterion_main!(interaction);
