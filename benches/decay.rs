//! Track decay-rate benchmark (issue 14). Run: `cargo bench --bench decay`.
//!
//! `decay/<design>`: the whole decay-rate report of one canonical track (soft pads), all 18
//! bands 100–5000 Hz, with the default options (100 bays, 16 elements per bay, 9 frequencies
//! per band: 162 sparse LU factorisations and solves), track assembly included; and
//! `decay_hysteretic/none` with the constant rail loss factor. Target: ≤ 0.5 s each.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::engine::decay::{DecayOptions, track_decay};
use railwear::physics::damper::DamperDesign;
use railwear::physics::receptance::RailDamping;
use railwear::physics::track::{Pads, TrackParams};

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("decay");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    for design in [
        DamperDesign::None,
        DamperDesign::LumpedMass,
        DamperDesign::ContinuousBeam,
        DamperDesign::TwoFrequency,
    ] {
        let params = TrackParams::canonical(Pads::Soft, design);
        g.bench_function(design.name(), |b| {
            b.iter(|| track_decay(black_box(&params), &DecayOptions::default()).expect("decay"))
        });
    }
    let params = TrackParams::canonical(Pads::Soft, DamperDesign::None);
    let hysteretic = DecayOptions {
        rail_damping: RailDamping::Hysteretic { loss_factor: 0.02 },
        ..DecayOptions::default()
    };
    g.bench_function("hysteretic/none", |b| {
        b.iter(|| track_decay(black_box(&params), &hysteretic).expect("decay"))
    });
    g.finish();
}

criterion_group!(decay, benches);
criterion_main!(decay);
