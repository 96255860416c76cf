//! Unit checks of `railwear::engine::codec` (moved from the module itself: one test binary per
//! layer, no second compile of the library for its own tests).

use railwear::engine::codec::*;

#[test]
fn values_round_trip_bit_for_bit() {
    let v = [0.0, -0.0, 1.5e-300, f64::NAN, f64::INFINITY, -1.0 / 3.0];
    let bytes = f64s_to_bytes(&v);
    assert_eq!(bytes.len(), 48);
    assert_eq!(&bytes[40..], &(-1.0f64 / 3.0).to_le_bytes());
    let back = bytes_to_f64s(&bytes);
    assert!(v.iter().zip(&back).all(|(a, b)| a.to_bits() == b.to_bits()));
    assert_eq!(bytes_to_f64s(&bytes[..47]).len(), 5);
}
