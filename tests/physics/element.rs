//! Timoshenko element checks against closed-form beam frequencies (docs/model.md §1).

use nalgebra::DMatrix;
use railwear::physics::element::BeamSection;

fn rail() -> BeamSection {
    BeamSection::from_material(2.1e11, 0.3, 0.4, 7850.0, 7.687e-3, 3.055e-5)
}

/// Natural frequencies (Hz, ascending) of a beam of `elements` equal elements over `span_m`,
/// with w fixed at both ends and θ fixed too if `clamped`.
fn beam_frequencies(sec: &BeamSection, span_m: f64, elements: usize, clamped: bool) -> Vec<f64> {
    let n = 2 * (elements + 1);
    let le = span_m / elements as f64;
    let (ke, me) = (sec.stiffness(le), sec.mass(le));
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    for e in 0..elements {
        for r in 0..4 {
            for c in 0..4 {
                k[(2 * e + r, 2 * e + c)] += ke[(r, c)];
                m[(2 * e + r, 2 * e + c)] += me[(r, c)];
            }
        }
    }
    let mut fixed = vec![0, n - 2];
    if clamped {
        fixed.extend([1, n - 1]);
    }
    let free: Vec<usize> = (0..n).filter(|i| !fixed.contains(i)).collect();
    let kf = DMatrix::from_fn(free.len(), free.len(), |i, j| k[(free[i], free[j])]);
    let mf = DMatrix::from_fn(free.len(), free.len(), |i, j| m[(free[i], free[j])]);
    let l = mf.cholesky().expect("mass is SPD").l();
    let linv = l.clone().try_inverse().expect("invertible");
    let a = &linv * kf * linv.transpose();
    let mut w2: Vec<f64> = a.symmetric_eigen().eigenvalues.iter().copied().collect();
    w2.sort_by(f64::total_cmp);
    w2.iter()
        .map(|v| v.sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

/// Exact simply supported Timoshenko beam, mode n (k = nπ/L), lower branch:
/// (ρA ρI/κGA) ω⁴ − [ρA + k²(ρI + EI ρA/κGA)] ω² + EI k⁴ = 0.
fn simply_supported_timoshenko_hz(sec: &BeamSection, span_m: f64, mode: usize) -> f64 {
    let k = mode as f64 * std::f64::consts::PI / span_m;
    let (ei, kga, ra, ri) = (
        sec.bending_stiffness_n_m2,
        sec.shear_stiffness_n,
        sec.mass_per_length_kg_m,
        sec.rotary_inertia_kg_m,
    );
    let a = ra * ri / kga;
    let b = ra + k * k * (ri + ei * ra / kga);
    let c = ei * k.powi(4);
    let w2 = (b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    w2.sqrt() / (2.0 * std::f64::consts::PI)
}

#[test]
fn simply_supported_span_first_mode() {
    // docs/model.md §1: a 0.6 m span with 4 elements ≈ 1078 Hz; analytic Timoshenko 1067 Hz;
    // Euler 1420 Hz. Figures quoted to 3–4 digits: tolerance 0.5 %.
    let sec = rail();
    let exact = simply_supported_timoshenko_hz(&sec, 0.6, 1);
    let fe4 = beam_frequencies(&sec, 0.6, 4, false)[0];
    let euler = (std::f64::consts::PI / 0.6).powi(2)
        * (sec.bending_stiffness_n_m2 / sec.mass_per_length_kg_m).sqrt()
        / (2.0 * std::f64::consts::PI);
    println!("analytic {exact:.1} Hz, FE(4) {fe4:.1} Hz, Euler {euler:.1} Hz");
    assert!((exact / 1067.0 - 1.0).abs() < 0.005, "{exact}");
    assert!((fe4 / 1078.0 - 1.0).abs() < 0.005, "{fe4}");
    assert!((euler / 1420.0 - 1.0).abs() < 0.005, "{euler}");
}

#[test]
fn simply_supported_modes_converge_under_refinement() {
    // The error of the first three modes falls with every mesh halving, by ≥ 3.5× in the last
    // halving (asymptotic order 2: measured ratio 4.0), and is below 0.5 % with 32 elements
    // (measured 0.016 %, 0.11 %, 0.30 % for modes 1–3).
    let sec = rail();
    for mode in 1..=3 {
        let exact = simply_supported_timoshenko_hz(&sec, 0.6, mode);
        let errs: Vec<f64> = [4, 8, 16, 32]
            .iter()
            .map(|&n| (beam_frequencies(&sec, 0.6, n, false)[mode - 1] / exact - 1.0).abs())
            .collect();
        println!("mode {mode}: {exact:.1} Hz, errors {errs:?}");
        for w in errs.windows(2) {
            assert!(w[1] < w[0], "mode {mode}: {errs:?}");
        }
        assert!(
            errs[3] < errs[2] / 3.5,
            "asymptotic order 2, mode {mode}: {errs:?}"
        );
        assert!(errs[3] < 5e-3, "mode {mode}: {errs:?}");
    }
}

#[test]
fn clamped_beam_converges_to_euler_bernoulli_in_the_shear_rigid_limit() {
    // Clamped–clamped Euler–Bernoulli beam: ω_n = (β_n L)² √(EI/ρA)/L², β₁L = 4.730041,
    // β₂L = 7.853205 (roots of cos βL cosh βL = 1). With κGA → ∞ and ρI → 0 the Timoshenko
    // element must converge to these: 0.05 % with 32 elements, errors falling with refinement.
    let mut sec = rail();
    sec.shear_stiffness_n *= 1e8;
    sec.rotary_inertia_kg_m *= 1e-8;
    let span = 0.6;
    for (mode, bl) in [(1usize, 4.730_040_745), (2, 7.853_204_624)] {
        let exact = bl * bl / (span * span)
            * (sec.bending_stiffness_n_m2 / sec.mass_per_length_kg_m).sqrt()
            / (2.0 * std::f64::consts::PI);
        let errs: Vec<f64> = [4, 8, 16, 32]
            .iter()
            .map(|&n| (beam_frequencies(&sec, span, n, true)[mode - 1] / exact - 1.0).abs())
            .collect();
        println!("clamped mode {mode}: {exact:.1} Hz, errors {errs:?}");
        for w in errs.windows(2) {
            assert!(w[1] < w[0], "mode {mode}: {errs:?}");
        }
        assert!(errs[3] < 5e-4, "mode {mode}: {errs:?}");
    }
}
