//! [`DeltaFormFactors`]: the look-up tables of the hemicube method
//! (lecture 14, "Computing the delta form factors").
//!
//! A hemicube of half-width 1 over a patch has a top face `z = 1`,
//! `-1 <= x, y <= 1`, of `R x R` pixels (`R = 2 HALF`) and four side faces
//! of `R x HALF` pixels above the base plane. A pixel of area `|A|` centred
//! at distance `r` from the patch has the delta form factor
//!
//! ```text
//! top face:  cos phi_i = cos phi_j = 1 / r          ->  |A| / (pi r^4)
//! side face: cos phi_i = z_p / r, cos phi_j = 1 / r ->  z_p |A| / (pi r^4)
//! ```
//!
//! With `|A| = 1 / HALF^2` and pixel centres at odd multiples of `1 / R`,
//! `r^2 = S / R^2` with the integer `S = a^2 + b^2 + R^2` (`a`, `b` the odd
//! numerators), so each entry is `16 HALF^2 / (pi S^2)` (top) or
//! `8 HALF b / (pi S^2)` (side, `z_p = b / R`): computed exactly in
//! integers and rounded once to a 0.32 fraction. By symmetry one quadrant
//! of the top face and one half of a side face are stored.

/// `2^62 / pi`, rounded.
const INV_PI_Q62: u128 = 1_467_945_251_641_000_704;

/// The delta form factors of a hemicube with `2 HALF` pixels across, as
/// 0.32 fractions (`value / 2^32`).
///
/// `top[i][j]` is the top-face pixel `i` columns and `j` rows from the
/// centre (0 the nearest); `side[i][k]` is the side-face pixel `i` columns
/// from the face's centre line and `k` rows above the base plane.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DeltaFormFactors<const HALF: usize> {
    /// One quadrant of the top face.
    pub top: [[u32; HALF]; HALF],
    /// One half of a side face.
    pub side: [[u32; HALF]; HALF],
}

impl<const HALF: usize> Default for DeltaFormFactors<HALF> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const HALF: usize> DeltaFormFactors<HALF> {
    /// Pixels across a face, `2 HALF`.
    pub const RESOLUTION: usize = 2 * HALF;

    /// The tables (exact integer arithmetic; `HALF` from 1 to 1024).
    #[must_use]
    pub fn new() -> Self {
        let r = (2 * HALF) as u128;
        let h = HALF as u128;
        let s = |i: usize, j: usize| {
            let (a, b) = ((2 * i + 1) as u128, (2 * j + 1) as u128);
            a * a + b * b + r * r
        };
        let q = |num: u128, s: u128| (((num * INV_PI_Q62) >> 14) / (s * s) + (1 << 15)) >> 16;
        let mut top = [[0u32; HALF]; HALF];
        let mut side = [[0u32; HALF]; HALF];
        for i in 0..HALF {
            for j in 0..HALF {
                // q: num 2^48 / (pi S^2) (16 bits more than 0.32), rounded by 16 bits.
                top[i][j] = q(16 * h * h, s(i, j)).min(u32::MAX as u128) as u32;
                side[i][j] = q(8 * h * (2 * j as u128 + 1), s(i, j)).min(u32::MAX as u128) as u32;
            }
        }
        Self { top, side }
    }

    /// The sum over the whole hemicube (4 top quadrants, 4 sides of two
    /// halves) as a 32.32 value; exactly 1 (`2^32`) for the exact
    /// integrand, less the discretisation error of the tables.
    #[must_use]
    pub fn total(&self) -> u64 {
        let t: u64 = self.top.iter().flatten().map(|&v| v as u64).sum();
        let s: u64 = self.side.iter().flatten().map(|&v| v as u64).sum();
        4 * t + 8 * s
    }
}
