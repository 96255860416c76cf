//! Unit checks of `railwear::physics::bands` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::physics::bands::*;

#[test]
fn centres_are_exact_powers_of_ten_and_labels_match() {
    let b = bands();
    for (i, band) in b.iter().enumerate() {
        assert_eq!(band.n as usize, i + 6);
        assert_eq!(band.array_index(), i);
        // independent truth: 10^(-n/10) from std powf; libm::pow and powf are both correctly
        // rounded to < 1 ulp, so they agree to 1e-15 relative.
        let truth = 10f64.powf(-(band.n as f64) / 10.0);
        assert!((band.centre_m / truth - 1.0).abs() < 1e-15);
        // the nominal label is the exact centre rounded to the preferred number: within 1.5 %
        // (largest case 0.0315 vs 0.031623 and 0.063 vs 0.063096, both < 0.4 %).
        assert!((band.nominal_m / band.centre_m - 1.0).abs() < 0.015);
        // edges: centre·2^(∓1/6), ratio upper/lower = 2^(1/3) to rounding (1e-14).
        assert!((band.upper_m / band.lower_m - 2f64.powf(1.0 / 3.0)).abs() < 1e-14);
        assert!((band.upper_m / band.centre_m - 2f64.powf(1.0 / 6.0)).abs() < 1e-14);
    }
    assert_eq!(b[0].nominal_m, 0.25);
    assert_eq!(b[19].nominal_m, 0.00315);
    assert_eq!(nominal_centres_m()[9], 0.0315);
}

#[test]
fn default_spectrum_is_limit_minus_5() {
    let d = default_initial_spectrum_db();
    assert_eq!(d[0], 8.0);
    assert_eq!(d[19], -16.0);
    for i in 0..BAND_COUNT {
        // exact up to one rounding of the subtraction
        assert!((d[i] - (ISO3095_LIMIT_DB[i] - 5.0)).abs() < 1e-12);
    }
}

#[test]
fn wavelength_lookup() {
    let b = bands();
    for (i, band) in b.iter().enumerate() {
        assert_eq!(band_index_of_wavelength(band.centre_m), Some(i));
        assert_eq!(band_index_of_wavelength(band.nominal_m), Some(i));
        // 0.1 % inside the nominal edges is beyond the 0.04 % half-overlap: unambiguous.
        assert_eq!(band_index_of_wavelength(band.lower_m * 1.001), Some(i));
        assert_eq!(band_index_of_wavelength(band.upper_m / 1.001), Some(i));
    }
    assert_eq!(band_index_of_wavelength(b[0].upper_m), Some(0));
    assert_eq!(band_index_of_wavelength(b[0].upper_m * 1.0001), None);
    assert_eq!(band_index_of_wavelength(b[19].lower_m), Some(19));
    assert_eq!(band_index_of_wavelength(b[19].lower_m * 0.9999), None);
    assert_eq!(band_index_of_wavelength(0.0), None);
    assert_eq!(band_index_of_wavelength(-0.1), None);
    assert_eq!(band_index_of_wavelength(f64::NAN), None);
    assert_eq!(band_index_of_wavelength(f64::INFINITY), None);
}

#[test]
fn assignment_edges_split_overlaps_at_midpoint_and_tile() {
    let b = bands();
    let e = band_assignment_edges_m();
    for i in 0..BAND_COUNT - 1 {
        // the nominal edges overlap: upper edge of the shorter band > lower edge of the longer
        assert!(b[i + 1].upper_m > b[i].lower_m);
        // the assignment boundary is the geometric midpoint of the overlap (1e-14 relative)
        let mid = (b[i + 1].upper_m * b[i].lower_m).sqrt();
        assert!((e[i + 1] / mid - 1.0).abs() < 1e-14);
        // both sides of the boundary resolve to neighbouring bands
        // (a wavelength exactly on the boundary belongs to the longer band)
        assert_eq!(band_index_with_edges(&e, e[i + 1]), Some(i));
        assert_eq!(
            band_index_with_edges(&e, e[i + 1] * (1.0 - 1e-12)),
            Some(i + 1)
        );
    }
    for w in e.windows(2) {
        assert!(w[0] > w[1]);
    }
}
