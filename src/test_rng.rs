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

/// The sub-pixel vertices of a random triangle: each within `r` pixels of
/// one random point of a `w` x `h` pixel area, `r` drawn from `radii`; with
/// `sliver = Some(j)` the third lies within `j` sub-pixels of the first edge.
pub(crate) fn triangle(
    rnd: &mut impl FnMut(u32) -> u32,
    (w, h): (u32, u32),
    radii: &[u32],
    sliver: Option<u32>,
) -> [(i32, i32); 3] {
    let r = radii[rnd(radii.len() as u32) as usize] * 256;
    let (cx, cy) = (rnd(w * 256) as i32, rnd(h * 256) as i32);
    let mut p: [(i32, i32); 3] =
        core::array::from_fn(|_| (cx + rnd(2 * r) as i32 - r as i32, cy + rnd(2 * r) as i32 - r as i32));
    if let Some(j) = sliver {
        let f = rnd(257) as i64;
        let along = |a: i32, b: i32| a + ((b as i64 - a as i64) * f / 256) as i32;
        let dx = rnd(2 * j + 1) as i32 - j as i32;
        p[2] = (along(p[0].0, p[1].0) + dx, along(p[0].1, p[1].1));
    }
    p
}
