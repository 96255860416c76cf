//! A freight pass with its wear, under the tangential contact models (the default linear 3D,
//! quasi-steady Carter and the paper's non-steady strip model), lumped-mass dampers, soft pads: the wear of each wheel over the
//! result window [12, 18) m on the 0.5 mm profile grid, as the engine's `train_wear` takes it.
//! `wear/<model>` is the wear step alone (forces computed once), `pass_with_wear/<model>` the
//! interaction run and the wear together. Run: `cargo bench --bench wear`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use railwear::physics::bands::default_initial_spectrum_db;
use railwear::physics::damper::DamperDesign;
use railwear::physics::interaction::{
    InteractionParams, InteractionResult, MovingLoadModel, felt_roughness, run,
};
use railwear::physics::modal::{ModalBasis, ModalParams};
use railwear::physics::passage::wheel_wear;
use railwear::physics::roughness::synthesize;
use railwear::physics::track::{Pads, TrackModel, TrackParams};
use railwear::physics::vehicle::{Train, TrainKind};
use railwear::physics::wear::{RailSamples, TangentialModel, WearParams, WheelPassage};

/// Profile spacing, m.
const DX_M: f64 = 0.5e-3;

/// The wear per passage of the wheels of `r` over the window, averaged over the wheels, m.
fn window_wear(r: &InteractionResult, train: &Train, wear: &WearParams) -> Vec<f64> {
    let (w0, w1) = r.window_m;
    let count = ((w1 - w0) / DX_M).round() as usize;
    let mut dz = vec![0.0; count];
    let wheels = r.force_n.len();
    for (forces, offset) in r.force_n.iter().zip(&r.offsets_m) {
        let d = wheel_wear(
            wear,
            &WheelPassage {
                force_n: forces,
                start_m: r.start_m + offset,
                step_m: r.step_m,
                speed_m_s: train.speed_m_s,
                radius_m: train.wheel_radius_m,
            },
            RailSamples {
                x0_m: w0,
                dx_m: DX_M,
                count,
            },
        );
        for (a, b) in dz.iter_mut().zip(d) {
            *a += b / wheels as f64;
        }
    }
    dz
}

fn benches(c: &mut Criterion) {
    let train = TrainKind::Freight.train();
    let rough = synthesize(&default_initial_spectrum_db(), 30.0, DX_M, 1).expect("roughness");
    let felt = felt_roughness(&rough, &train, 0.008, 2.1e11, 0.3);
    let params = InteractionParams::default();
    let model = TrackModel::new(&TrackParams::canonical(
        Pads::Soft,
        DamperDesign::LumpedMass,
    ))
    .expect("model");
    let basis = ModalBasis::new(&model, &ModalParams::default()).expect("basis");
    let moving = MovingLoadModel::new(&model, &basis);
    let forces = run(&moving, &train, &felt, &params).expect("run");
    let mut g = c.benchmark_group("wear");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(10))
        .warm_up_time(Duration::from_secs(1));
    for (name, tangential) in [
        ("linear_3d", TangentialModel::Linear3d),
        ("quasi_steady", TangentialModel::QuasiSteady),
        ("non_steady", TangentialModel::NonSteady),
    ] {
        let wp = WearParams {
            tangential,
            ..WearParams::default()
        };
        g.bench_function(format!("wear/{name}"), |b| {
            b.iter(|| window_wear(black_box(&forces), &train, &wp))
        });
        g.bench_function(format!("pass_with_wear/{name}"), |b| {
            b.iter(|| {
                let r = run(&moving, &train, black_box(&felt), &params).expect("run");
                window_wear(&r, &train, &wp)
            })
        });
    }
    g.finish();
}

criterion_group!(wear, benches);
criterion_main!(wear);
