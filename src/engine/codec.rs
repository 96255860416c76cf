//! The exact byte form of f64 sequences: little-endian IEEE 754, 8 bytes a value, non-finite
//! values included. One home for the resume state's profile and the store's BLOBs.

/// Little-endian f64 bytes of `values` (exact, non-finite values included).
pub fn f64s_to_bytes(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// The values of little-endian f64 `bytes` (a trailing partial value is ignored; check
/// `bytes.len() % 8` first where that is an error).
pub fn bytes_to_f64s(bytes: &[u8]) -> Vec<f64> {
    bytes
        .chunks_exact(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect()
}
