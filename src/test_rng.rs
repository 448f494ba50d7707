//! The unit tests' random numbers: xorshift32, the generator of the bench
//! notes, deterministic on every target.

/// xorshift32 (`x ^= x << 13; x ^= x >> 17; x ^= x << 5`) from `seed`
/// (non-zero), each value taken modulo the `n` it is called with.
pub(crate) fn xorshift(mut seed: u32) -> impl FnMut(u32) -> u32 {
    move |n| {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        seed % n
    }
}
