//! Convergence of the 2D non-steady march under refinement at small load fluctuations:
//! gain and phase at the corrugation band centres for elements h, h/2, h/4 and several
//! grid offsets. `cargo run --release --example contact_convergence -- 2d|3d|l3d|qs EPS GRIDS H_MM...`
use railwear::physics::wear::{TangentialModel, WearParams};
use railwear::physics::wear_response::{HarmonicLoad, harmonic_wear_response_at};

fn main() {
    let model = match std::env::args().nth(1).as_deref() {
        Some("3d") => TangentialModel::Kalker3d,
        Some("l3d") => TangentialModel::Linear3d,
        Some("qs") => TangentialModel::QuasiSteady,
        _ => TangentialModel::NonSteady,
    };
    let lateral: usize = std::env::var("LATERAL")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(8);
    let args: Vec<f64> = std::env::args()
        .skip(2)
        .filter_map(|a| a.parse().ok())
        .collect();
    let eps = args.first().copied().unwrap_or(0.01);
    let grids = args.get(1).copied().unwrap_or(1.0) as usize;
    let hs: Vec<f64> = if args.len() > 2 {
        args[2..].iter().map(|h| h * 1e-3).collect()
    } else {
        vec![0.125e-3, 0.0625e-3]
    };
    let waves: Vec<f64> = std::env::var("WAVES_MM")
        .ok()
        .map(|v| {
            v.split(',')
                .filter_map(|w| w.parse::<f64>().ok())
                .map(|w| w * 1e-3)
                .collect()
        })
        .unwrap_or_else(|| vec![0.063, 0.04, 0.025, 0.016]);
    for &l in &waves {
        let mut line = format!("{:5.1} mm", l * 1e3);
        for &h in &hs {
            let w = WearParams {
                non_steady_element_m: h,
                non_steady_offsets: grids,
                lateral_elements: lateral,
                ..WearParams::default()
            };
            let r = harmonic_wear_response_at(&w, model, &HarmonicLoad::documented_case(l, eps));
            line += &format!("  h={:.4}: {:.3} {:6.1}°", h * 1e3, r.gain, r.phase_deg);
        }
        println!("{line}");
    }
}
