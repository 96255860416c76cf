//! Kalker's exact 3D non-steady contact (docs/model.md §7.6) against independent truth: the
//! Cerruti influence coefficient against direct quadrature of its integrand, the full-slip
//! limit μF, Kalker's linear creepage coefficient C₁₁ of a circular contact, the steady load
//! sensitivity of the creep force at the small load changes a passage has (the staggered rows
//! converge where an unstaggered grid does not), and the 2D strip's shifted-grid average at
//! a passage's load fluctuation. Release mode.

use railwear::physics::kalker3d::{Contact3d, WidthPressure, cerruti_rectangle_m_per_pa};
use railwear::physics::wear::{TangentialModel, WearParams};
use railwear::physics::wear_response::{HarmonicLoad, harmonic_wear_response_at};

const R: f64 = 0.46;

/// The closed-form rectangle integral against a 400 × 400 midpoint quadrature of
/// (1/(πG))[(1 − ν)/ρ + ν x²/ρ³] away from the source (where the integrand is smooth; the
/// quadrature error there is < 1e-5), and its own symmetry in x and y. The self coefficient
/// (singular integrand) is checked by C₁₁ below.
#[test]
fn cerruti_coefficient_matches_quadrature() {
    let (e, nu) = (2.1e11, 0.3);
    let g = e / (2.0 * (1.0 + nu));
    let (hx, hy) = (0.25e-3, 1e-3);
    for (x, y) in [
        (3.0 * hx, 0.0),
        (0.0, 2.0 * hy),
        (5.0 * hx, 3.0 * hy),
        (-2.0 * hx, 1.5e-3),
    ] {
        let exact = cerruti_rectangle_m_per_pa(x, y, hx, hy, e, nu);
        let n = 400;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let xi = -0.5 * hx + (i as f64 + 0.5) * hx / n as f64;
                let eta = -0.5 * hy + (j as f64 + 0.5) * hy / n as f64;
                let (dx, dy) = (x - xi, y - eta);
                let r = (dx * dx + dy * dy).sqrt();
                sum += ((1.0 - nu) / r + nu * dx * dx / (r * r * r)) * (hx * hy) / (n * n) as f64;
            }
        }
        let quad = sum / (std::f64::consts::PI * g);
        assert!(
            ((exact - quad) / quad).abs() < 1e-4,
            "at ({x}, {y}): closed form {exact:e}, quadrature {quad:e}"
        );
        let mirrored = cerruti_rectangle_m_per_pa(-x, -y, hx, hy, e, nu);
        assert!(((mirrored - exact) / exact).abs() < 1e-12);
    }
}

fn steady(w: &WearParams, force: f64, h: f64, ny: usize, staggered: bool) -> Contact3d {
    let a = w.contact(1.25 * force, R).semi_length_m;
    let mut p = Contact3d::new(w, R, h, a, ny, WidthPressure::Elliptic, staggered);
    for _ in 0..(8.0 * a / h) as usize {
        p.step(force);
    }
    p
}

/// At a creepage far beyond saturation every element slips and the creep force is μ times
/// the normal force Σ p h dy (to rounding), which is the wheel force within 1e-3 (elements
/// inside the edges take the point pressure: h²p″/24 per element at 0.5 mm; 4e-4 measured).
#[test]
fn full_slip_gives_mu_times_the_load() {
    let w = WearParams {
        creepage: 0.05,
        ..WearParams::default()
    };
    let p = steady(&w, 75e3, 0.5e-3, 8, true);
    let fz = p.normal_force_n();
    assert!((fz - 75e3).abs() < 1e-3 * 75e3, "{fz}");
    let fx = p.tangential_force_n();
    assert!(
        (fx - w.friction * fz).abs() < 1e-9 * fz,
        "Fx = {fx} N against μF = {}",
        w.friction * fz
    );
}

/// Kalker's linear theory: F_x = G a b C₁₁ ξ for a Hertz ellipse at vanishing creepage; for a
/// circle and ν = 0.25, C₁₁ = 4.12 (Kalker 1967, as tabulated in Johnson, *Contact Mechanics*,
/// Table 8.1). The discrete value falls towards it as the grid is refined, its error about
/// proportional to the element (the leading-edge traction singularity): 4.65, 4.32 and 4.27
/// at 16, 32 and 40 elements across; tolerance 5 % at 40 and the error halved from 16 to 32.
#[test]
fn circular_contact_reproduces_kalkers_c11() {
    let nu = 0.25;
    let w = WearParams {
        poisson: nu,
        creepage: 1e-6,
        ..WearParams::default()
    };
    let (a, b) = (4e-3, 0.5 * w.contact_width_m);
    let g = w.youngs_modulus_pa / (2.0 * (1.0 + nu));
    let c11 = |h: f64, ny: usize| {
        let mut p = Contact3d::ellipse(&w, h, a, ny, true);
        for _ in 0..(6.0 * a / h) as usize {
            p.step(50e3);
        }
        p.tangential_force_n() / (g * a * b * w.creepage)
    };
    let kalker = 4.12;
    let (coarse, medium, fine) = (c11(0.5e-3, 16), c11(0.25e-3, 32), c11(0.2e-3, 40));
    assert!(
        (fine - kalker).abs() < 0.05 * kalker,
        "C11 {coarse:.3}, {medium:.3}, {fine:.3} against {kalker}"
    );
    assert!((medium - kalker).abs() < 0.6 * (coarse - kalker).abs());
}

/// The creep force's load sensitivity d ln F_x / d ln F at the load changes a passage has
/// (0.2 %, 1 %, 5 %) against a 20 % change (where the stick/slip boundary moves by many
/// elements): with staggered rows within 4 % (0.730–0.758 against 0.743 measured at 0.25 mm ×
/// 8 rows); on an unstaggered grid the boundary is frozen at small changes and the same
/// sensitivity is off by more than 20 % (the pitfall the stagger removes). 75 kN, defaults.
#[test]
fn staggered_rows_follow_small_load_changes() {
    let w = WearParams::default();
    let (h, ny) = (0.25e-3, 8);
    for staggered in [true, false] {
        let base = steady(&w, 75e3, h, ny, staggered).tangential_force_n();
        let gain = |e: f64| {
            (steady(&w, 75e3 * (1.0 + e), h, ny, staggered).tangential_force_n() / base).ln()
                / (1.0 + e).ln()
        };
        let large = gain(0.2);
        let small: Vec<f64> = [0.002, 0.01, 0.05].iter().map(|&e| gain(e)).collect();
        let worst = small
            .iter()
            .map(|g| (g - large).abs() / large)
            .fold(0.0, f64::max);
        if staggered {
            assert!(worst < 0.04, "staggered: {small:?} against {large}");
            // The 3D patch is stiffer to load than Carter's strip (0.56): Fx ∝ a·C11(a/b).
            assert!((0.65..0.8).contains(&large), "{large}");
        } else {
            assert!(worst > 0.2, "unstaggered: {small:?} against {large}");
        }
    }
}

/// The 2D strip at a passage's load fluctuation (ε = 0.2 %, 25 mm, 22.2 m/s, 75 kN): one grid
/// of 0.125 mm (the old default) is off by more than 10 % from the converged gain, because
/// the boundary is frozen; the average of 64 grids of 0.25 mm shifted by h/64 agrees with 32
/// grids of 0.125 mm within 3 % in gain and 2° in phase (and both with the 0.031 mm × 8
/// grids solution, 0.490 and 86.9°, within 3.5 %: docs/model.md §7a).
#[test]
fn shifted_grids_converge_at_a_passage_load_fluctuation() {
    let load = HarmonicLoad {
        speed_m_s: 22.2,
        radius_m: R,
        mean_load_n: 75e3,
        wavelength_m: 0.025,
        load_fluctuation: 0.002,
    };
    let at = |h: f64, grids: usize| {
        let w = WearParams {
            non_steady_element_m: h,
            non_steady_offsets: grids,
            ..WearParams::default()
        };
        harmonic_wear_response_at(&w, TangentialModel::NonSteady, &load)
    };
    let coarse = at(0.25e-3, 64);
    let fine = at(0.125e-3, 32);
    let single = at(0.125e-3, 1);
    assert!(
        (coarse.gain - fine.gain).abs() < 0.03 * fine.gain,
        "{coarse:?} against {fine:?}"
    );
    assert!((coarse.phase_deg - fine.phase_deg).abs() < 2.0);
    assert!(
        (single.gain - fine.gain).abs() > 0.1 * fine.gain
            || (single.phase_deg - fine.phase_deg).abs() > 10.0,
        "{single:?} against {fine:?}"
    );
}

/// Two routes to the 3D response at the corrugation band centres 63, 40, 25 and 16 mm
/// (75 kN, ε = 5 %, 0.25 mm × 8 staggered rows): the linear filter (its table identified by
/// one multi-sine march, applied by FFT to a single-sine load) against the 3D march under that
/// single sine. Tolerance: the gain within 0.03 + 5 % and the phase within 5° where the gain
/// exceeds 0.1 (the 40 mm dip makes the phase ill-defined below).
#[test]
fn the_linear_filter_reproduces_the_3d_march() {
    // One grid, as the identification marches (the job default averages 8; docs/model.md
    // §7.7's table is of one grid).
    let w = WearParams {
        non_steady_element_m: 0.25e-3,
        non_steady_offsets: 1,
        ..WearParams::default()
    };
    for l in [0.063, 0.04, 0.025, 0.016] {
        let load = HarmonicLoad {
            speed_m_s: 22.2,
            radius_m: R,
            mean_load_n: 75e3,
            wavelength_m: l,
            load_fluctuation: 0.05,
        };
        let march = harmonic_wear_response_at(&w, TangentialModel::Kalker3d, &load);
        let filter = harmonic_wear_response_at(&w, TangentialModel::Linear3d, &load);
        let carter = harmonic_wear_response_at(&w, TangentialModel::QuasiSteady, &load);
        eprintln!("{l} m: filter {filter:?}\n  march {march:?}");
        assert!(
            (filter.gain - march.gain).abs() < 0.03 + 0.05 * march.gain,
            "{l} m: filter {filter:?}, march {march:?}"
        );
        if march.gain > 0.1 {
            let dphi = (filter.phase_deg - march.phase_deg + 540.0).rem_euclid(360.0) - 180.0;
            assert!(
                dphi.abs() < 5.0,
                "{l} m: filter {filter:?}, march {march:?}"
            );
        }
        // The mean wear is the 3D march's (Carter's times the identified steady ratio, at the
        // load's 1 % bin: the ratio's load dependence over half a bin, and the second-order
        // effect of the load fluctuation on the mean, stay below 0.5 %), ≈ 1.4 × Carter's.
        let ratio = filter.mean_wear_m / march.mean_wear_m;
        assert!((ratio - 1.0).abs() < 5e-3, "{l} m: mean ratio {ratio}");
        let over = march.mean_wear_m / carter.mean_wear_m;
        assert!(over > 1.2 && over < 1.6, "{l} m: 3D over Carter {over}");
        eprintln!("{l} m: filter/march mean {ratio:.5}, 3D/Carter {over:.4}");
    }
}

/// The committed linear-3D tables of the default wear parameters
/// (`src/physics/wear_transfer_default.json`, written by the example `wear_transfer_table`)
/// are what the identification gives today, bit for bit, at the freight wheel's static-load
/// bin; and every train's bin and its neighbours are there (a default job never identifies).
/// One table is identified again, not all six: every table comes from the same code with a
/// different radius and load, so a change that makes one stale makes this one stale (and
/// each identification costs ≈ 4 s of CI).
#[test]
fn the_committed_transfer_tables_are_current() {
    use railwear::physics::vehicle::TrainKind;
    use railwear::physics::wear_filter::{committed_transfers, identify_transfer, load_bin};
    let committed = committed_transfers();
    let wear = WearParams::default();
    let mut checked = Vec::new();
    for kind in TrainKind::ALL {
        let train = kind.train();
        let bin = load_bin(train.static_load_n);
        for b in [bin - 1, bin, bin + 1] {
            assert!(
                committed
                    .iter()
                    .any(|c| c.radius_m == train.wheel_radius_m && c.load_bin == b),
                "{}: bin {b} missing; run the example wear_transfer_table",
                kind.name()
            );
        }
        if kind != TrainKind::Freight || checked.contains(&(train.wheel_radius_m.to_bits(), bin)) {
            continue;
        }
        checked.push((train.wheel_radius_m.to_bits(), bin));
        let fresh = identify_transfer(&wear, train.wheel_radius_m, bin);
        let stored = committed
            .iter()
            .find(|c| c.radius_m == train.wheel_radius_m && c.load_bin == bin)
            .map(|c| &c.table);
        assert_eq!(
            stored,
            Some(&fresh),
            "{}: the committed table is stale; run the example wear_transfer_table",
            kind.name()
        );
    }
}
