//! Deriving independent seeds from a few numbers.

/// The SplitMix64 finaliser: a bijection of u64 that scatters nearby inputs (0, 1, 2, ...)
/// across the whole range, so that derived seeds are unrelated.
pub fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
