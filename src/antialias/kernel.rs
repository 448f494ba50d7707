//! [`Kernel`]: small integer convolution kernels over finished images
//! (lecture 9, "convolution filtering").

use super::convolve::{self, Taps, MAX_TAPS, MAX_WEIGHT};
use super::divisor::RoundingDivisor;
use super::PixelChannels;
use crate::target::Surface;
use crate::Error;

/// The largest kernel side (5 x 5).
pub const MAX_KERNEL_SIDE: usize = 5;

const M: usize = MAX_KERNEL_SIDE;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Weights {
    /// `w[t][u]`, row `t`, column `u`.
    Full([[i16; M]; M]),
    /// `w[t][u] = vertical[t] * horizontal[u]`.
    Separable { horizontal: [i16; M], vertical: [i16; M] },
}

/// A convolution kernel of side 1, 3 or 5 with integer weights and a
/// divisor: output pixel `(x, y)` is, per channel,
///
/// `round(sum_{t,u} w[t][u] * p(x + u - r, y + t - r) / divisor)`, clamped
/// to the channel's range (`r` the radius, `side / 2`),
///
/// rounded to nearest with ties upwards, exactly (one division per channel
/// after the exact integer sum). Lecture 9 replaces each pixel by a local
/// average to blur jagged boundaries: [`BOX_3X3`](Self::BOX_3X3) is its
/// straight average, [`WEIGHTED_3X3`](Self::WEIGHTED_3X3) the weighted one
/// it recommends, `1/36 (1 4 1; 4 16 4; 1 4 1)`. Weights may be negative
/// (sharpening, edge detection); results below zero clamp to zero.
///
/// A kernel built with [`separable`](Self::separable) (every 3 x 3 and
/// 5 x 5 average here) is applied as a vertical then a horizontal pass,
/// with the same result as the full sum.
///
/// # Edges
/// Pixels beyond the source's edge repeat the nearest edge pixel (clamp to
/// edge): a flat image stays flat, borders do not darken, and filtering a
/// band whose source holds `r` more rows on each side (or reaches the frame
/// edge) gives exactly the rows of the whole-frame result.
///
/// # Ranges
/// Weights are `i16`; the sum of absolute weights (for a separable kernel
/// the product of the two axes' sums) is at most 16384, and the divisor
/// is in `1..=2^30`, so every sum is exact in `i32` for channels up to 16
/// bits. [`Error::InvalidKernel`] otherwise.
///
/// ```
/// use fixel::antialias::Kernel;
/// use fixel::color::{Gray8, GrayColor};
/// use fixel::target::ColorBuffer;
///
/// // A one-pixel line of intensity 216 across a 3 x 3 image.
/// let mut src = [0, 0, 0, 216, 216, 216, 0, 0, 0].map(Gray8::new);
/// let mut dst = [Gray8::new(0); 9];
/// let src = ColorBuffer::new(&mut src, 3, 3)?;
/// let mut out = ColorBuffer::new(&mut dst, 3, 3)?;
/// Kernel::WEIGHTED_3X3.apply(&src, &mut out)?;
/// // Each row becomes (1, 4, 1) / 6 of the line: 36, 144, 36.
/// assert_eq!(dst.map(|g| g.luma()), [36, 36, 36, 144, 144, 144, 36, 36, 36]);
/// # Ok::<(), fixel::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Kernel {
    side: u8,
    weights: Weights,
    divisor: u32,
}

const fn pad<const S: usize>(w: [i16; S]) -> [i16; M] {
    // Centred: a side-3 kernel occupies entries 1..4 of 5.
    let mut out = [0; M];
    let off = (M - S) / 2;
    let mut i = 0;
    while i < S {
        out[off + i] = w[i];
        i += 1;
    }
    out
}

const fn magnitude(w: &[i16; M]) -> u32 {
    let mut s = 0;
    let mut i = 0;
    while i < M {
        s += w[i].unsigned_abs() as u32;
        i += 1;
    }
    s
}

const fn valid_side(s: usize) -> bool {
    s % 2 == 1 && s <= M
}

const fn valid_divisor(d: u32) -> bool {
    d >= 1 && d <= RoundingDivisor::MAX_DIVISOR
}

impl Kernel {
    /// The lecture's weighted average, `(1 4 1; 4 16 4; 1 4 1) / 36`.
    pub const WEIGHTED_3X3: Self = Self::separable_const([1, 4, 1], [1, 4, 1], 36);
    /// The straight local average of a 3 x 3 neighbourhood, `/ 9`.
    pub const BOX_3X3: Self = Self::separable_const([1, 1, 1], [1, 1, 1], 9);
    /// The binomial (Gaussian-like) 5 x 5 average, `(1 4 6 4 1)^2 / 256`.
    pub const BINOMIAL_5X5: Self = Self::separable_const([1, 4, 6, 4, 1], [1, 4, 6, 4, 1], 256);
    /// The straight 5 x 5 average, `/ 25`.
    pub const BOX_5X5: Self = Self::separable_const([1; 5], [1; 5], 25);
    /// The identity (the 1 x 1 kernel 1 / 1).
    pub const IDENTITY: Self = Self::separable_const([1], [1], 1);

    const fn separable_const<const S: usize>(horizontal: [i16; S], vertical: [i16; S], divisor: u32) -> Self {
        Self {
            side: S as u8,
            weights: Weights::Separable { horizontal: pad(horizontal), vertical: pad(vertical) },
            divisor,
        }
    }

    /// The separable kernel `w[t][u] = vertical[t] horizontal[u]` of side
    /// `S` (1, 3 or 5) with `divisor`; errors as in [Ranges](Self#ranges).
    pub const fn separable<const S: usize>(
        horizontal: [i16; S],
        vertical: [i16; S],
        divisor: u32,
    ) -> Result<Self, Error> {
        if !valid_side(S) || !valid_divisor(divisor) {
            return Err(Error::InvalidKernel);
        }
        let (h, v) = (pad(horizontal), pad(vertical));
        if magnitude(&h) as u64 * magnitude(&v) as u64 > MAX_WEIGHT as u64 {
            return Err(Error::InvalidKernel);
        }
        Ok(Self { side: S as u8, weights: Weights::Separable { horizontal: h, vertical: v }, divisor })
    }

    /// The kernel with rows `weights` (side `S`: 1, 3 or 5) and `divisor`;
    /// errors as in [Ranges](Self#ranges).
    pub const fn new<const S: usize>(weights: [[i16; S]; S], divisor: u32) -> Result<Self, Error> {
        if !valid_side(S) || !valid_divisor(divisor) {
            return Err(Error::InvalidKernel);
        }
        let mut w = [[0i16; M]; M];
        let off = (M - S) / 2;
        let mut total = 0u32;
        let mut t = 0;
        while t < S {
            w[off + t] = pad(weights[t]);
            total += magnitude(&w[off + t]);
            t += 1;
        }
        if total > MAX_WEIGHT {
            return Err(Error::InvalidKernel);
        }
        Ok(Self { side: S as u8, weights: Weights::Full(w), divisor })
    }

    /// The side length (1, 3 or 5).
    #[must_use]
    pub const fn side(&self) -> usize {
        self.side as usize
    }

    /// Pixels read beyond the output pixel on each side, `side / 2`.
    #[must_use]
    pub const fn radius(&self) -> u32 {
        self.side as u32 / 2
    }

    /// The divisor.
    #[must_use]
    pub const fn divisor(&self) -> u32 {
        self.divisor
    }

    /// Whether the kernel is applied as two one-dimensional passes.
    #[must_use]
    pub const fn is_separable(&self) -> bool {
        matches!(self.weights, Weights::Separable { .. })
    }

    /// The weight at row `t`, column `u` (`0..side`); 0 outside.
    #[must_use]
    pub fn weight(&self, t: usize, u: usize) -> i32 {
        let off = (M - self.side()) / 2;
        if t >= self.side() || u >= self.side() {
            return 0;
        }
        match &self.weights {
            Weights::Full(w) => w[off + t][off + u] as i32,
            Weights::Separable { horizontal, vertical } => vertical[off + t] as i32 * horizontal[off + u] as i32,
        }
    }

    /// Filters `src` into `dst`: every pixel of `dst` (frame coordinates)
    /// from the pixels of `src` around it, edges clamped to `src` (see
    /// [Edges](Self#edges)).
    ///
    /// `src` and `dst` are different buffers (a filter reads pixels it has
    /// not written yet). Errors: [`Error::InvalidRect`] unless `dst` lies
    /// inside `src`.
    pub fn apply<C: PixelChannels>(&self, src: &Surface<'_, C>, dst: &mut Surface<'_, C>) -> Result<(), Error> {
        if dst.rect().intersect(&src.rect()) != dst.rect() {
            return Err(Error::InvalidRect);
        }
        self.apply_from(src, dst);
        Ok(())
    }

    /// [`apply`](Self::apply) from any filter source.
    pub(crate) fn apply_from<S: convolve::FilterSource>(&self, src: &S, dst: &mut Surface<'_, S::Pixel>) {
        let Some(div) = RoundingDivisor::new(self.divisor) else { return };
        let off = (M - self.side()) / 2;
        match &self.weights {
            Weights::Separable { horizontal, vertical } => {
                let taps = |w: &[i16; M]| {
                    let mut t =
                        Taps { weights: [0; MAX_TAPS], len: self.side(), first: -(self.radius() as i32), step: 1 };
                    for (d, s) in t.weights.iter_mut().zip(&w[off..]) {
                        *d = *s as i32;
                    }
                    t
                };
                convolve::separable(src, dst, &taps(horizontal), &taps(vertical), &div);
            }
            Weights::Full(w) => {
                let mut wide = [[0i32; M]; M];
                for (d, s) in wide.iter_mut().zip(&w[off..]) {
                    for (a, b) in d.iter_mut().zip(&s[off..]) {
                        *a = *b as i32;
                    }
                }
                convolve::full(src, dst, &wide, self.side(), &div);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::{Gray8, Rgb565};
    use std::vec::Vec;

    fn filter(k: &Kernel, img: &[u8], w: u32, h: u32) -> Vec<u8> {
        let mut src: Vec<Gray8> = img.iter().map(|&v| Gray8::new(v)).collect();
        let mut dst = std::vec![Gray8::new(0); img.len()];
        let s = Surface::new(&mut src, w, h).unwrap();
        let mut d = Surface::new(&mut dst, w, h).unwrap();
        k.apply(&s, &mut d).unwrap();
        dst.iter().map(crate::color::GrayColor::luma).collect()
    }

    /// The lecture's weighted 3 x 3 average on a diagonal line of
    /// intensity I = 216 across a 5 x 5 image, worked by hand.
    ///
    /// Output = I/36 * S with S = sum of w_t w_u over the window's line
    /// pixels, w = (1, 4, 1). On the line: 1 + 16 + 1 = 18 (108). One pixel
    /// off it: 4 + 4 = 8 (48). Two off: 1 (6). At the corners the window
    /// reaches past the edge, and clamping repeats row 0 and column 0: the
    /// window's rows are (0, 0, 1) and columns (0, 0, 1), so line pixels
    /// are the pairs (t, u) in {0, 1}^2, weight (1 + 4)^2 = 25, and (2, 2),
    /// weight 1: S = 26 (156). Beside a corner, e.g. (1, 0): rows (0, 0, 1),
    /// columns (0, 1, 2): row 0 (weight 1 + 4) meets column 0 (weight 1),
    /// row 1 (1) meets column 1 (4): S = 5 + 4 = 9 (54).
    #[test]
    fn weighted_3x3_on_a_hand_worked_5x5_image() {
        let mut img = [0u8; 25];
        for i in 0..5 {
            img[i * 5 + i] = 216;
        }
        #[rustfmt::skip]
        let expect = [
            156,  54,   6,   0,   0,
             54, 108,  48,   6,   0,
              6,  48, 108,  48,   6,
              0,   6,  48, 108,  54,
              0,   0,   6,  54, 156,
        ];
        assert_eq!(filter(&Kernel::WEIGHTED_3X3, &img, 5, 5), expect);
        // The same weights as a full (non-separable) kernel: same result.
        let full = Kernel::new([[1, 4, 1], [4, 16, 4], [1, 4, 1]], 36).unwrap();
        assert!(!full.is_separable() && Kernel::WEIGHTED_3X3.is_separable());
        assert_eq!(filter(&full, &img, 5, 5), expect);
        // I = 200: 200 S / 36 rounded: 26 -> 144.4 -> 144, 9 -> 50,
        // 18 -> 100, 8 -> 44.4 -> 44, 1 -> 5.6 -> 6.
        for v in img.iter_mut().filter(|v| **v > 0) {
            *v = 200;
        }
        let out = filter(&Kernel::WEIGHTED_3X3, &img, 5, 5);
        assert_eq!(&out[..5], &[144, 50, 6, 0, 0]);
        assert_eq!(&out[5..10], &[50, 100, 44, 6, 0]);
    }

    /// An impulse reproduces the kernel: a single pixel of 255 at the
    /// centre of a 5 x 5 image gives 255 w / 256 per pixel for the binomial
    /// kernel, and the notes' 3 x 3 weights (scaled to 255 / 36) around it.
    #[test]
    fn an_impulse_draws_the_kernel() {
        let mut img = [0u8; 25];
        img[12] = 255;
        let out = filter(&Kernel::BINOMIAL_5X5, &img, 5, 5);
        let w = [1u32, 4, 6, 4, 1];
        for (k, &v) in out.iter().enumerate() {
            let exact = (255 * w[k / 5] * w[k % 5] * 2 + 256) / 512; // round(255 w / 256)
            assert_eq!(v as u32, exact, "pixel {k}");
        }
        let out = filter(&Kernel::WEIGHTED_3X3, &img, 5, 5);
        // 255 / 36 x (1, 4, 16): 7.08 -> 7, 28.3 -> 28, 113.3 -> 113.
        assert_eq!(&out[6..9], &[7, 28, 7]);
        assert_eq!(&out[11..14], &[28, 113, 28]);
        assert_eq!((out[0], out[2], out[10]), (0, 0, 0));
    }

    #[test]
    fn separable_equals_full_and_flat_stays_flat() {
        let mut s = 0x9e37_79b9u32;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let img: Vec<u8> = (0..7 * 6).map(|_| rnd() as u8).collect();
        let h = [1i16, -3, 7, -3, 1];
        let v = [2i16, 5, 9, 5, 2];
        let sep = Kernel::separable(h, v, 23).unwrap();
        let mut w = [[0i16; 5]; 5];
        for t in 0..5 {
            for u in 0..5 {
                w[t][u] = v[t] * h[u];
            }
        }
        let full = Kernel::new(w, 23).unwrap();
        assert_eq!((sep.weight(1, 2), full.weight(1, 2)), (35, 35));
        assert_eq!(filter(&sep, &img, 7, 6), filter(&full, &img, 7, 6));
        for k in [Kernel::WEIGHTED_3X3, Kernel::BOX_3X3, Kernel::BINOMIAL_5X5, Kernel::BOX_5X5, Kernel::IDENTITY] {
            assert_eq!(filter(&k, &[77; 30], 6, 5), [77; 30]);
        }
        assert_eq!(filter(&Kernel::IDENTITY, &img, 7, 6), img);
    }

    #[test]
    fn ranges_are_checked_and_channels_round_at_native_depth() {
        assert_eq!(Kernel::new([[1, 1], [1, 1]], 4), Err(Error::InvalidKernel));
        assert_eq!(Kernel::separable([1, 2, 1], [1, 2, 1], 0), Err(Error::InvalidKernel));
        assert_eq!(Kernel::new([[i16::MAX; 3]; 3], 1), Err(Error::InvalidKernel));
        assert!(Kernel::separable([128; 1], [128; 1], 1 << 14).is_ok());
        assert_eq!(Kernel::separable([129; 1], [128; 1], 1), Err(Error::InvalidKernel));
        assert_eq!((Kernel::BINOMIAL_5X5.radius(), Kernel::WEIGHTED_3X3.side()), (2, 3));
        // An edge detector: negative results clamp to 0, large ones to 255.
        let lap = Kernel::new([[0, -1, 0], [-1, 4, -1], [0, -1, 0]], 1).unwrap();
        assert_eq!(filter(&lap, &[0, 0, 0, 0, 100, 0, 0, 0, 0], 3, 3), [0, 0, 0, 0, 255, 0, 0, 0, 0]);
        // Rgb565: a half-and-half 1 x 2 box average rounds at 5/6/5 bits.
        let mut px = [Rgb565::new(31, 63, 0), Rgb565::new(0, 0, 0)];
        let mut out = [Rgb565::new(0, 0, 0); 2];
        let src = Surface::new(&mut px, 2, 1).unwrap();
        let mut dst = Surface::new(&mut out, 2, 1).unwrap();
        let avg = Kernel::separable([0, 1, 1], [0, 1, 0], 2).unwrap();
        avg.apply(&src, &mut dst).unwrap();
        assert_eq!(out[0], Rgb565::new(16, 32, 0)); // 15.5 -> 16, 31.5 -> 32
        let mut small = [Rgb565::new(0, 0, 0); 4];
        let mut big = Surface::new(&mut small, 2, 2).unwrap();
        assert_eq!(Kernel::BOX_3X3.apply(&src, &mut big), Err(Error::InvalidRect));
    }
}
