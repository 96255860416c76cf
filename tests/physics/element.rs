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

/// Unit checks of `railwear::physics::element` (moved from the module itself).
mod unit {
    use nalgebra::{Matrix4, Vector4};
    use railwear::physics::element::*;

    fn rail() -> BeamSection {
        BeamSection::from_material(2.1e11, 0.3, 0.4, 7850.0, 7.687e-3, 3.055e-5)
    }

    /// Gauss–Legendre nodes and weights on [0, 1], 5 points (exact to degree 9).
    fn gauss5() -> [(f64, f64); 5] {
        let x = [
            0.0,
            -0.538_469_310_105_683,
            0.538_469_310_105_683,
            -0.906_179_845_938_664,
            0.906_179_845_938_664,
        ];
        let w = [
            0.568_888_888_888_889,
            0.478_628_670_499_366,
            0.478_628_670_499_366,
            0.236_926_885_056_189,
            0.236_926_885_056_189,
        ];
        let mut out = [(0.0, 0.0); 5];
        for i in 0..5 {
            out[i] = (0.5 * (x[i] + 1.0), 0.5 * w[i]);
        }
        out
    }

    #[test]
    fn translational_mass_is_the_shape_function_integral() {
        // ∫ρA N_wᵀ N_w dx over the element: the integrand is a degree-6 polynomial in s, so
        // 5-point Gauss is exact; only rounding remains (1e-12 relative).
        let sec = rail();
        for &l in &[0.15, 0.0375, 0.6] {
            let p = sec.shear_parameter(l);
            let mut m = Matrix4::zeros();
            for (s, w) in gauss5() {
                let n = displacement_shape(p, l, s);
                m += n * n.transpose() * (w * l * sec.mass_per_length_kg_m);
            }
            let diff = (m - sec.translational_mass(l)).abs().max();
            assert!(
                diff <= 1e-12 * sec.translational_mass(l).abs().max(),
                "L={l}: {diff}"
            );
        }
    }

    #[test]
    fn euler_bernoulli_limit() {
        // κGA → ∞ gives Φ → 0 and the classical Euler–Bernoulli matrices (Przemieniecki).
        let mut sec = rail();
        sec.shear_stiffness_n *= 1e9;
        let l = 0.15;
        let ei = sec.bending_stiffness_n_m2;
        let k_eb = Matrix4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            4.0 * l * l,
            -6.0 * l,
            2.0 * l * l,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            2.0 * l * l,
            -6.0 * l,
            4.0 * l * l,
        ) * (ei / (l * l * l));
        let m = sec.mass_per_length_kg_m * l / 420.0;
        let m_eb = Matrix4::new(
            156.0,
            22.0 * l,
            54.0,
            -13.0 * l,
            22.0 * l,
            4.0 * l * l,
            13.0 * l,
            -3.0 * l * l,
            54.0,
            13.0 * l,
            156.0,
            -22.0 * l,
            -13.0 * l,
            -3.0 * l * l,
            -22.0 * l,
            4.0 * l * l,
        ) * m;
        assert!((sec.stiffness(l) - k_eb).abs().max() < 1e-6 * k_eb.abs().max());
        assert!((sec.translational_mass(l) - m_eb).abs().max() < 1e-6 * m_eb.abs().max());
    }

    #[test]
    fn free_free_element_has_two_rigid_body_modes() {
        let sec = rail();
        let k = sec.stiffness(0.15);
        let eig = k.symmetric_eigen();
        let max = eig.eigenvalues.abs().max();
        let zeros = eig
            .eigenvalues
            .iter()
            .filter(|v| v.abs() < 1e-9 * max)
            .count();
        assert_eq!(zeros, 2, "eigenvalues {:?}", eig.eigenvalues);
        // Rigid translation and rotation produce no force.
        let trans = Vector4::new(1.0, 0.0, 1.0, 0.0);
        let rot = Vector4::new(0.0, 1.0, 0.15, 1.0);
        assert!((k * trans).abs().max() < 1e-6);
        assert!((k * rot).abs().max() < 1e-6);
    }

    #[test]
    fn local_flexibility_matches_clamped_euler_beam_and_vanishes_at_nodes() {
        // Euler limit: clamped–clamped span, load at a: w = P a³ b³ / (3 EI L³).
        let mut sec = rail();
        sec.shear_stiffness_n *= 1e9;
        let l: f64 = 0.15;
        for &s in &[0.25, 0.5, 0.8] {
            let (a, b) = (s * l, (1.0 - s) * l);
            let exact = a.powi(3) * b.powi(3) / (3.0 * sec.bending_stiffness_n_m2 * l.powi(3));
            let got = sec.local_static_flexibility(l, s);
            assert!((got / exact - 1.0).abs() < 1e-6, "s={s}: {got} vs {exact}");
        }
        assert_eq!(sec.local_static_flexibility(l, 0.0), 0.0);
        assert_eq!(sec.local_static_flexibility(l, 1.0), 0.0);
        // Pure shear adds P a b / (κGA L) at the load (checked at mid-span where the
        // bending–shear coupling of the redundant moments vanishes by symmetry).
        let rail = rail();
        let s = 0.5;
        let (a, b) = (s * l, (1.0 - s) * l);
        let expect = a.powi(3) * b.powi(3) / (3.0 * rail.bending_stiffness_n_m2 * l.powi(3))
            + a * b / (rail.shear_stiffness_n * l);
        let got = rail.local_static_flexibility(l, s);
        assert!((got / expect - 1.0).abs() < 1e-9, "{got} vs {expect}");
    }
}
