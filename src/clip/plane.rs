//! Homogeneous clip planes and the clip volume.

use crate::math::{DVec4, Fx, Vec4};
use crate::setup::ClipSpace;
use crate::Error;
use core::ops::{Mul, Neg, Shl};

/// Guard-band factor: x and y are clipped against `|x|, |y| <= 2 w`, twice
/// the viewport's half-size around its centre.
///
/// With viewports of at most 4096 pixels this keeps window coordinates
/// within +-[`MAX_WINDOW_COORD`](crate::math::fixed_point::MAX_WINDOW_COORD).
pub const GUARD_BAND: i32 = 2;

/// Smallest `w` that reaches the divide: 1/4096 (16 steps of [`Fx`]).
pub const W_MIN: Fx = Fx::from_bits(16);

/// Maximum number of user clip planes.
pub const MAX_USER_PLANES: usize = 6;

/// Number of built-in planes (w, near, far, left, right, bottom, top).
const BUILTIN_PLANES: usize = 7;

/// A plane `H = (a, b, c, d)` in homogeneous clip space; the point
/// `p = (x, y, z, w)` is inside when `H . p = a x + b y + c z + d w >= 0`
/// (lecture 3: the sign tells the side, no normalisation needed).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ClipPlane {
    /// The plane's coefficients.
    pub h: Vec4,
}

impl ClipPlane {
    /// A plane from its coefficients.
    #[must_use]
    pub const fn new(h: Vec4) -> Self {
        Self { h }
    }

    /// The signed distance `H . p`, exact (48 fractional bits; not
    /// normalised: only its sign and ratios are used).
    #[inline]
    #[must_use]
    pub fn distance(&self, p: DVec4) -> i128 {
        let h = self.h;
        h.x.to_bits() as i128 * p.x.to_bits() as i128
            + h.y.to_bits() as i128 * p.y.to_bits() as i128
            + h.z.to_bits() as i128 * p.z.to_bits() as i128
            + h.w.to_bits() as i128 * p.w.to_bits() as i128
    }
}

/// A set of bits, one per plane of a [`ClipVolume`], set where a point is
/// outside that plane.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Outcode(pub u16);

impl Outcode {
    /// Inside every plane.
    pub const INSIDE: Self = Self(0);
}

/// The planes a primitive is clipped against: seven built-in ones, then the
/// user's.
///
/// Built-in planes, in bit order: `w >= W_MIN`, near (`z >= -w` or
/// `z >= 0`), far (`z <= w`), and the guard band `-G w <= x <= G w`,
/// `-G w <= y <= G w` with `G =` [`GUARD_BAND`]. Their distances are simple
/// sums in 32.32 units; user planes use [`ClipPlane::distance`]. Only ratios
/// of distances to the same plane are ever formed, so the units may differ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClipVolume {
    space: ClipSpace,
    user: heapless::Vec<ClipPlane, MAX_USER_PLANES>,
}

impl ClipVolume {
    /// The view volume of `space` with the guard band, and no user planes.
    #[must_use]
    pub fn new(space: ClipSpace) -> Self {
        Self { space, user: heapless::Vec::new() }
    }

    /// Adds a user clip plane (in clip space); [`Error::CapacityExceeded`]
    /// beyond [`MAX_USER_PLANES`].
    pub fn add_plane(&mut self, p: ClipPlane) -> Result<(), Error> {
        self.user.push(p).map_err(|_| Error::CapacityExceeded)
    }

    /// The user planes.
    #[must_use]
    pub fn user_planes(&self) -> &[ClipPlane] {
        &self.user
    }

    /// Number of planes (built-in and user).
    #[must_use]
    pub fn len(&self) -> usize {
        BUILTIN_PLANES + self.user.len()
    }

    /// Always false: the built-in planes are always there.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Signed distance of `p` to plane `i` (negative outside).
    #[inline]
    #[must_use]
    pub fn distance(&self, i: usize, p: DVec4) -> i128 {
        let (x, y, z, w) = (p.x.to_bits() as i128, p.y.to_bits() as i128, p.z.to_bits() as i128, p.w.to_bits() as i128);
        let g = GUARD_BAND as i128 * w;
        match i {
            0 => w - ((W_MIN.to_bits() as i128) << 16),
            1 => match self.space {
                ClipSpace::NegOneToOne => z + w,
                ClipSpace::ZeroToOne => z,
            },
            2 => w - z,
            3 => x + g,
            4 => g - x,
            5 => y + g,
            6 => g - y,
            _ => self.user.get(i - BUILTIN_PLANES).map_or(0, |u| u.distance(p)),
        }
    }

    /// Which planes `p` is outside of.
    ///
    /// The built-in planes are plain comparisons (the same signs as
    /// [`distance`](Self::distance), which the tests check); user planes take
    /// a dot product each.
    #[inline(always)]
    #[must_use]
    pub fn outcode(&self, p: DVec4) -> Outcode {
        // The usual vertex, inside every plane of a volume without user
        // planes, answered in line where `INSIDE_IN_LINE`; every other one
        // out of line.
        let (x, y, z, w) = (p.x.to_bits(), p.y.to_bits(), p.z.to_bits(), p.w.to_bits());
        if INSIDE_IN_LINE && self.user.is_empty() && compares_in_i64(w) && builtin_inside_fast(self.space, x, y, z, w) {
            return Outcode::INSIDE;
        }
        self.outcode_general(p)
    }

    /// [`outcode`](Self::outcode) of any point.
    #[inline(never)]
    fn outcode_general(&self, p: DVec4) -> Outcode {
        let (x, y, z, w) = (p.x.to_bits(), p.y.to_bits(), p.z.to_bits(), p.w.to_bits());
        // Otherwise the same comparisons in i128.
        let mut code = if compares_in_i64(w) {
            // Most vertices are inside every plane: one range check per
            // axis, and the bits only for the others (measured: 79 -> 70
            // instructions a vertex on the M4, most of the rest saving
            // registers for the bits).
            if builtin_inside_fast(self.space, x, y, z, w) {
                0
            } else {
                builtin_outcode(self.space, x, y, z, w)
            }
        } else {
            builtin_outcode(self.space, x as i128, y as i128, z as i128, w as i128)
        };
        for (k, u) in self.user.iter().enumerate() {
            if u.distance(p) < 0 {
                code |= 1 << (BUILTIN_PLANES + k);
            }
        }
        Outcode(code)
    }
}

/// Whether [`ClipVolume::outcode`] answers a vertex inside every plane in
/// line. Out of line, the whole test stored the position's words for its
/// rarer branches before answering. Measured, instructions:
/// - Cortex-M4, one piece: many-small -1.9 %, gouraud-mesh and the textured
///   scenes -0.6 %; in bands -0.7 % to +0.1 %; host (callgrind,
///   320x240) many-small -2.9 %, textured-nearest -1.1 %, the sphere
///   -0.2 %.
/// - Cortex-M0 (ARMv6-M, `fixel_no_long_multiply`): gouraud-mesh +7 %,
///   its vertex loop out of registers, so it keeps the call.
const INSIDE_IN_LINE: bool = !cfg!(fixel_no_long_multiply);

/// Whether the built-in planes' comparisons fit an `i64` for this `w`:
/// with `-2^61 <= w < 2^61`, `G w` and `-w` do (`G <= 4`).
#[inline(always)]
fn compares_in_i64(w: i64) -> bool {
    const { assert!(GUARD_BAND > 0 && GUARD_BAND <= 4) };
    (w >> 61).wrapping_add(1) as u64 <= 1
}

/// [`builtin_inside`] where [`compares_in_i64`], trying [`builtin_inside_high_words`]
/// first where [`HIGH_WORDS_FIRST`].
#[inline(always)]
fn builtin_inside_fast(space: ClipSpace, x: i64, y: i64, z: i64, w: i64) -> bool {
    (HIGH_WORDS_FIRST && builtin_inside_high_words(space, x, y, z, w)) || builtin_inside(space, x, y, z, w)
}

/// Whether [`ClipVolume::outcode`] tries [`builtin_inside_high_words`]
/// first: on 32-bit targets, where each 64-bit comparison of
/// [`builtin_inside`] is a pair of word operations with a carry and the
/// values compete for registers, and not on 64-bit ones, where it is one
/// comparison.
const HIGH_WORDS_FIRST: bool = cfg!(not(target_pointer_width = "64"));

/// A sufficient condition for [`builtin_inside`] with the guard-band
/// planes tested on the high words `h(v) = floor(v / 2^32)` of `x, y, w`
/// alone (32-bit operations) and the depth planes exactly: `true` only
/// when every built-in bit is clear (`false` decides nothing).
///
/// With `h(w) >= 1` (so `w >= 2^32`, above `W_MIN`) and `g = G h(w)`, `-g
/// <= h(c) <= g - 1` gives `c >= h(c) 2^32 >= -g 2^32 >= -G w` and `c <
/// (h(c) + 1) 2^32 <= g 2^32 <= G w`: `|c| <= G w`. For `|w| < 2^61` (the
/// caller's range) `h(w) < 2^29`, so `2g < 2^32` and each range is one
/// unsigned comparison. The guard band (`G = 2`) leaves every on-screen
/// vertex with `w >= 1` a margin of at least `w` there, so it passes; the
/// depth planes have no such margin (a vertex near the far plane has
/// `h(z) = h(w)`), so they stay exact. Tested against [`builtin_outcode`].
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn builtin_inside_high_words(space: ClipSpace, x: i64, y: i64, z: i64, w: i64) -> bool {
    let high = |v: i64| (v >> 32) as i32;
    let hw = high(w);
    // -a <= h(c) <= a - 1 exactly when h(c) + a lies in [0, 2a), for 1 <= a < 2^31.
    let within = |c: i64, a: i32| (high(c).wrapping_add(a) as u32) < (a as u32).wrapping_mul(2);
    let g = GUARD_BAND.wrapping_mul(hw);
    let depth = match space {
        ClipSpace::NegOneToOne => crate::math::fixed_point::within_magnitude(z, w),
        ClipSpace::ZeroToOne => z as u64 <= w as u64,
    };
    // `&`, not `&&`: one branch for all of them.
    (hw >= 1) & within(x, g) & within(y, g) & depth
}

/// Whether every built-in bit of [`ClipVolume::outcode`] is clear, for
/// `|w| <= 2^61`: `w >= W_MIN`, then each range `-a <= v <= a` (`a <= 2^62`
/// for `w >= 0`; a negative `w` fails the first test) as one unsigned
/// comparison.
#[inline(always)]
fn builtin_inside(space: ClipSpace, x: i64, y: i64, z: i64, w: i64) -> bool {
    let g = GUARD_BAND as i64 * w;
    let within = crate::math::fixed_point::within_magnitude;
    let depth = match space {
        ClipSpace::NegOneToOne => within(z, w),
        ClipSpace::ZeroToOne => z as u64 <= w as u64,
    };
    // `&`, not `&&`: one branch for all of them.
    (w >= (W_MIN.to_bits() as i64) << 16) & within(x, g) & within(y, g) & depth
}

/// The built-in planes' bits of [`ClipVolume::outcode`] for coordinates in
/// an integer type wide enough that `G w` and `-w` do not overflow.
#[inline(always)]
fn builtin_outcode<T>(space: ClipSpace, x: T, y: T, z: T, w: T) -> u16
where
    T: Copy + Ord + Default + From<i32> + Neg<Output = T> + Mul<Output = T> + Shl<u32, Output = T>,
{
    let g = T::from(GUARD_BAND) * w;
    let near = match space {
        ClipSpace::NegOneToOne => z < -w,
        ClipSpace::ZeroToOne => z < T::default(),
    };
    (w < T::from(W_MIN.to_bits()) << 16) as u16
        | (near as u16) << 1
        | ((z > w) as u16) << 2
        | ((x < -g) as u16) << 3
        | ((x > g) as u16) << 4
        | ((y < -g) as u16) << 5
        | ((y > g) as u16) << 6
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Fx64;

    fn p(x: f32, y: f32, z: f32, w: f32) -> DVec4 {
        DVec4::from_vec4(Vec4::from_f32(x, y, z, w))
    }

    #[test]
    fn inside_is_an_outcode_of_zero() {
        let mut st = 0x2545_f491_4f6c_dd1du64;
        let mut rnd = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            st
        };
        let w_min = (W_MIN.to_bits() as i64) << 16;
        let (mut inside, mut high_words) = (0, 0);
        for k in 0..400_000u32 {
            // w of every size up to 2^61 (and the W_MIN edge), coordinates
            // near +-w and +-2w, anywhere, and at the extremes.
            let w = match k % 4 {
                0 => (rnd() >> (3 + rnd() % 61)) as i64,
                1 => w_min + (rnd() % 3) as i64 - 1,
                2 => (1 << 61) - (rnd() % 2) as i64,
                _ => -((rnd() >> (3 + rnd() % 61)) as i64),
            };
            let mut c = || match rnd() % 5 {
                0 => rnd() as i64,
                1 => w.wrapping_add((rnd() % 5) as i64 - 2),
                2 => (-w).wrapping_add((rnd() % 5) as i64 - 2),
                3 => (2 * w).wrapping_add((rnd() % 5) as i64 - 2) * if rnd() % 2 == 0 { 1 } else { -1 },
                _ => [i64::MIN, i64::MAX, 0, -1][(rnd() % 4) as usize],
            };
            let (x, y, z) = (c(), c(), c());
            for space in [ClipSpace::NegOneToOne, ClipSpace::ZeroToOne] {
                let fast = builtin_inside(space, x, y, z, w);
                assert_eq!(fast, builtin_outcode(space, x, y, z, w) == 0, "{space:?} {x} {y} {z} {w}");
                inside += usize::from(fast);
                // The high-word test is sufficient, never wrong.
                if builtin_inside_high_words(space, x, y, z, w) {
                    assert!(fast, "high words: {space:?} {x} {y} {z} {w}");
                    high_words += 1;
                }
            }
        }
        assert!(inside > 10_000, "{inside}");
        assert!(high_words > 1_000, "{high_words}");
    }

    /// The high-word test is decisive for on-screen vertices with `w >= 1`
    /// (where it runs first on 32-bit targets): every one passes, up to
    /// the depth planes themselves.
    #[test]
    fn high_words_pass_every_on_screen_vertex() {
        let mut s = 0x0DDB_1A5E_5BAD_5EEDu64;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for _ in 0..200_000 {
            let w = (1i64 << 32) + (rnd() >> (4 + rnd() % 60)) as i64;
            // |c| <= w in x and y, z anywhere in the depth range, its ends included.
            let mut on_screen = |lo: i64| lo + (rnd() % ((w - lo) as u64 + 1)) as i64;
            let (x, y) = (on_screen(-w), on_screen(-w));
            for (space, z) in [(ClipSpace::NegOneToOne, on_screen(-w)), (ClipSpace::ZeroToOne, on_screen(0))] {
                assert!(builtin_inside_high_words(space, x, y, z, w), "{space:?} {x} {y} {z} {w}");
            }
        }
        // And exactly at the guard band's edges it leaves the decision to the exact test.
        let w = 3i64 << 32;
        assert!(!builtin_inside_high_words(ClipSpace::NegOneToOne, 2 * w, 0, 0, w));
        assert!(builtin_inside(ClipSpace::NegOneToOne, 2 * w, 0, 0, w));
        assert!(!builtin_inside_high_words(ClipSpace::NegOneToOne, 0, 0, 0, (1 << 32) - 1));
    }

    #[test]
    fn outcode_bits_equal_distance_signs() {
        let mut s = 0x1357_9BDFu64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s as i64 >> 28) as f32 / 1024.0
        };
        let mut vol = ClipVolume::new(ClipSpace::NegOneToOne);
        vol.add_plane(ClipPlane::new(Vec4::from_f32(0.5, -1.0, 0.25, 0.1))).unwrap();
        for space in [ClipSpace::NegOneToOne, ClipSpace::ZeroToOne] {
            let mut v = vol.clone();
            v.space = space;
            for _ in 0..20_000 {
                let q = p(rnd(), rnd(), rnd(), rnd());
                let slow = (0..v.len()).fold(0u16, |c, i| c | ((v.distance(i, q) < 0) as u16) << i);
                assert_eq!(v.outcode(q).0, slow, "{q:?}");
            }
            // On-plane points are inside.
            assert_eq!(v.outcode(p(2.0, -2.0, 1.0, 1.0)).0 & 0x7F, 0);
        }
    }

    #[test]
    fn outcode_i64_path_equals_i128_at_extremes() {
        let edge =
            [0, 1, -1, i64::MAX, i64::MIN, 1 << 61, (1 << 61) - 1, -(1 << 61), -(1 << 61) - 1, 1 << 62, -(1 << 62)];
        let mut s = 0x2468_ACE0u64;
        let mut pick = |k: usize| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            match s % 3 {
                0 => edge[(s >> 8) as usize % edge.len()],
                1 => s as i64 >> (s >> 58),
                _ => edge[k % edge.len()].wrapping_add((s >> 40) as i64 - (1 << 23)),
            }
        };
        for space in [ClipSpace::NegOneToOne, ClipSpace::ZeroToOne] {
            let v = ClipVolume::new(space);
            for n in 0..50_000 {
                let [x, y, z, w] = [pick(n), pick(n / 3), pick(n / 7), pick(n / 11)];
                let q = DVec4::new(Fx64::from_bits(x), Fx64::from_bits(y), Fx64::from_bits(z), Fx64::from_bits(w));
                let wide = builtin_outcode(space, x as i128, y as i128, z as i128, w as i128);
                assert_eq!(v.outcode(q).0, wide, "{q:?}");
                // x against 2w and y against -2w with x, y one step either side.
                for d in [-1, 0, 1] {
                    let e = DVec4::new(Fx64::from_bits(w.wrapping_mul(2).wrapping_add(d)), q.y, q.z, q.w);
                    let (ex, ey, ez, ew) = (e.x.to_bits(), e.y.to_bits(), e.z.to_bits(), e.w.to_bits());
                    let wide = builtin_outcode(space, ex as i128, ey as i128, ez as i128, ew as i128);
                    assert_eq!(v.outcode(e).0, wide, "{e:?}");
                }
            }
        }
    }

    #[test]
    fn outcodes() {
        let v = ClipVolume::new(ClipSpace::NegOneToOne);
        assert_eq!(v.outcode(p(0.0, 0.0, 0.0, 1.0)), Outcode::INSIDE);
        assert_eq!(v.outcode(p(1.9, -1.9, 1.0, 1.0)), Outcode::INSIDE);
        assert_eq!(v.outcode(p(2.5, 0.0, 0.0, 1.0)).0, 1 << 4);
        assert_eq!(v.outcode(p(0.0, 0.0, -1.5, 1.0)).0, 1 << 1);
        assert_eq!(v.outcode(p(0.0, 0.0, 0.0, -1.0)).0 & 1, 1);
        let zo = ClipVolume::new(ClipSpace::ZeroToOne);
        assert_eq!(zo.outcode(p(0.0, 0.0, -0.5, 1.0)).0, 1 << 1);
        let mut u = v.clone();
        for _ in 0..MAX_USER_PLANES {
            u.add_plane(ClipPlane::new(Vec4::from_f32(1.0, 0.0, 0.0, 0.0))).unwrap();
        }
        assert_eq!(u.add_plane(ClipPlane::new(Vec4::ZERO)), Err(Error::CapacityExceeded));
        assert_eq!(u.outcode(p(-0.5, 0.0, 0.0, 1.0)).0, 0b111111 << 7);
    }
}
