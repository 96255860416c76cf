//! Track-model benchmarks (issue: track model). Run: `cargo bench --bench track`.
//!
//! * `modal_basis/<design>`: assembly + first-order modal basis, soft pads;
//! * `direct_receptance_400/<design>`: 400 log-spaced frequencies, 50–5000 Hz, two points;
//! * `modal_receptance_400/<design>`: the same from the modal basis.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::physics::damper::DamperDesign;
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::receptance::{DirectSolver, Route, log_frequencies, point_receptances};
use railwear::physics::track::{Pads, TrackModel, TrackParams};

fn benches(c: &mut Criterion) {
    let freqs = log_frequencies(50.0, 5000.0, 400);
    for design in DamperDesign::ALL {
        let params = TrackParams::canonical(Pads::Soft, design);
        let model = TrackModel::new(&params).expect("model");
        let nodes = [model.nearest_node(15.0), model.nearest_node(15.3)];
        let mut g = c.benchmark_group("track");
        g.sample_size(10)
            .measurement_time(Duration::from_secs(20))
            .warm_up_time(Duration::from_secs(1));
        g.bench_function(format!("modal_basis/{}", design.name()), |b| {
            b.iter(|| {
                let m = TrackModel::new(black_box(&params)).expect("model");
                ModalBasis::new(&m, &ModalParams::default()).expect("basis")
            })
        });
        let solver = DirectSolver::new(&model).expect("solver");
        g.bench_function(format!("direct_receptance_400/{}", design.name()), |b| {
            b.iter(|| point_receptances(&model, Route::Direct(&solver), &nodes, black_box(&freqs)))
        });
        let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
        g.bench_function(format!("modal_receptance_400/{}", design.name()), |b| {
            b.iter(|| point_receptances(&model, Route::Modal(&basis), &nodes, black_box(&freqs)))
        });
        g.finish();
    }
}

criterion_group!(track, benches);
criterion_main!(track);
