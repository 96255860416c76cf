//! Unit checks of `railwear::physics::wear` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::wear::*;

fn passage(
    force_n: &[f64],
    start_m: f64,
    step_m: f64,
    speed_m_s: f64,
    radius_m: f64,
) -> WheelPassage<'_> {
    WheelPassage {
        force_n,
        start_m,
        step_m,
        speed_m_s,
        radius_m,
    }
}

fn integral(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    // Composite Simpson, 20000 intervals (the integrand has √ end behaviour: error ~ h^1.5,
    // < 1e-5 relative here).
    let n = 20000;
    let h = (hi - lo) / n as f64;
    let mut s = f(lo) + f(hi);
    for i in 1..n {
        s += f(lo + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn contact_figures_of_model_md() {
    // docs/model.md §7 at 100 kN: a = 7.97 mm, slip zone 2(a−c) = 3.07 mm, Q/F = 0.104.
    let p = WearParams::default();
    let c = p.contact(100e3, 0.46);
    assert!(
        (c.semi_length_m * 1e3 - 7.97).abs() < 0.01,
        "{}",
        c.semi_length_m
    );
    let slip = 2.0 * (c.semi_length_m - c.stick_half_length_m);
    assert!((slip * 1e3 - 3.07).abs() < 0.01, "{slip}");
    let q_over_f = c.traction_per_width_n_m * p.contact_width_m / 100e3;
    assert!((q_over_f - 0.104).abs() < 0.001, "{q_over_f}");
}

#[test]
fn frictional_power_equals_creep_power() {
    // ∫ q s dξ = V Q′ ξ_c, partial and full slip (1e-4 relative: quadrature).
    let v = 30.0;
    for (force, creep) in [(100e3, 0.001), (60e3, 0.001), (20e3, 0.004), (100e3, 0.01)] {
        let p = WearParams {
            creepage: creep,
            ..WearParams::default()
        };
        let c = p.contact(force, 0.46);
        let a = c.semi_length_m;
        let power = integral(|xi| p.frictional_power_density(&c, xi, v, 0.46), -a, a);
        let creep_power = v * c.traction_per_width_n_m * creep;
        println!(
            "F {force} ξ {creep}: c/a {:.3}, {power:.4} vs {creep_power:.4}",
            c.stick_half_length_m / a
        );
        assert!(
            (power / creep_power - 1.0).abs() < 1e-4,
            "{power} vs {creep_power}"
        );
    }
}

#[test]
fn slip_zone_closed_form_matches_the_power_density() {
    // The cumulative integral over the whole zone equals the numerical integral of
    // |q s| and the creep power V Q′ ξ_c (1e-4: the reference quadrature).
    for (force, creep) in [(100e3, 0.001), (20e3, 0.004), (100e3, 0.01)] {
        let p = WearParams {
            creepage: creep,
            ..WearParams::default()
        };
        let c = p.contact(force, 0.46);
        let z = p.slip_zone(&c, 30.0, 0.46).expect("contact");
        let total = z.cumulative(z.half_width_m);
        let a = c.semi_length_m;
        let numeric = integral(|xi| p.frictional_power_density(&c, xi, 30.0, 0.46), -a, a);
        assert!((total / numeric - 1.0).abs() < 1e-4, "{total} vs {numeric}");
        assert!((total / (30.0 * c.traction_per_width_n_m * creep) - 1.0).abs() < 1e-9);
        // Partial integrals too: up to the zone centre.
        let half = z.cumulative(0.0);
        let lo = z.centre_m - z.half_width_m;
        let numeric_half = integral(
            |xi| p.frictional_power_density(&c, xi, 30.0, 0.46),
            lo,
            z.centre_m,
        );
        assert!(
            (half / numeric_half - 1.0).abs() < 1e-4,
            "{half} vs {numeric_half}"
        );
    }
}

#[test]
fn constant_force_gives_uniform_wear_of_the_closed_form() {
    // Steady rolling at constant force: every sample loses (K/ρ)·Q′·ξ_c per passage
    // (≈ 4.2e-10 m at 100 kN); the quadrature is exact here (1e-9: rounding).
    let p = WearParams::default();
    let f = vec![100e3; 401];
    let dz = quasi_steady_wheel_wear(
        &p,
        &passage(&f, 0.0, 0.5e-3, 29.44, 0.46),
        RailSamples {
            x0_m: 0.05,
            dx_m: 0.5e-3,
            count: 200,
        },
    );
    let c = p.contact(100e3, 0.46);
    let expect = p.coefficient / p.rail_density_kg_m3 * c.traction_per_width_n_m * p.creepage;
    assert!((expect - 4.2e-10).abs() < 0.05e-10, "{expect}");
    for d in &dz {
        assert!((d / expect - 1.0).abs() < 1e-9, "{d} vs {expect}");
    }
}

#[test]
fn zero_creepage_gives_zero_wear() {
    let p = WearParams {
        creepage: 0.0,
        ..WearParams::default()
    };
    let f = vec![100e3; 101];
    let dz = quasi_steady_wheel_wear(
        &p,
        &passage(&f, 0.0, 0.5e-3, 29.44, 0.46),
        RailSamples {
            x0_m: 0.01,
            dx_m: 0.5e-3,
            count: 40,
        },
    );
    assert!(dz.iter().all(|d| *d == 0.0));
}
