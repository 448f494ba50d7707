//! Level of detail: how many texels one pixel covers, as a mip level
//! (lecture 9: "scaling needs to be applied so that the less the samples
//! taken the bigger the local area where averaging is done").
//!
//! With the screen-space derivatives of the texture coordinates scaled to
//! texels (`s = u W`, `t = v H`), the footprint of a pixel is (as in
//! OpenGL)
//!
//! ```text
//! rho = max( sqrt(s_x^2 + t_x^2), sqrt(s_y^2 + t_y^2) ),   lambda = log2(rho)
//! ```
//!
//! computed as `lambda = log2(rho^2) / 2` from exact 32.32 squares (no
//! square root), the binary logarithm by repeated squaring of the mantissa
//! with [`LOD_FRAC_BITS`] correct fractional bits (floor), so a uniform
//! scale by `2^k` gives exactly `k`.
//!
//! The derivatives come from the fragment ([`LodMode`]):
//! [`LodMode::PerPixel`] (the default) uses
//! [`Fragment::derivatives_of`], evaluated at every pixel for the interpolation
//! mode; [`LodMode::PerTriangle`] uses [`Fragment::affine_derivatives`],
//! one constant footprint per triangle (cheaper, and wrong where a
//! triangle spans a large change of depth, such as a floor to the
//! horizon).
//!
//! Measured on the trilinear floor of `tests/texture_floor.rs` (320 x 240,
//! 38,956 fragments, x86-64 release): per pixel 50.7 M instructions per
//! frame (about 4 ms), per triangle 32.3 M (about 2.3 ms), without mipmaps
//! 19.8 M; the per-triangle image differs from the per-pixel one in 9,605
//! pixels (12.5% of the frame), by 30 levels of 255 on average there.

use crate::fragment::Fragment;
use crate::math::Fx;

/// Fractional bits of the level of detail that are exact (the rest of the
/// [`Fx`] is zero).
pub const LOD_FRAC_BITS: u32 = 9;

/// The level of detail reported for a zero footprint (a constant texture
/// coordinate), and the smallest one computed.
pub const MIN_LOD: Fx = Fx::from_bits(-16 << 16);

/// Where the derivatives behind the level of detail come from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LodMode {
    /// Per pixel, from the derivatives of the interpolated texture
    /// coordinates ([`Fragment::derivatives_of`]).
    #[default]
    PerPixel,
    /// Per triangle, from the derivatives of the screen-linear
    /// interpolation through the vertices ([`Fragment::affine_derivatives`]):
    /// four products per coordinate instead of a division per derivative.
    PerTriangle,
}

/// `lambda = log2(rho)` for texture coordinate derivatives
/// `du = (du/dx, du/dy)`, `dv = (dv/dx, dv/dy)` (per pixel) on a
/// `width x height` texture. Derivatives beyond 2^15 texels per pixel
/// saturate; a zero footprint gives [`MIN_LOD`].
#[must_use]
pub fn lod_from_derivatives(du: (Fx, Fx), dv: (Fx, Fx), width: u32, height: u32) -> Fx {
    // Texels per pixel in 16.16, clamped to 2^15 so squares fit 2^62.
    let texels = |d: Fx, size: u32| -> u64 {
        let v = (d.to_bits() as i64).unsigned_abs() * size as u64;
        v.min(1 << 31)
    };
    let len2 = |a: u64, b: u64| a * a + b * b; // 32.32, < 2^63
    let rx = len2(texels(du.0, width), texels(dv.0, height));
    let ry = len2(texels(du.1, width), texels(dv.1, height));
    half_log2_q32(rx.max(ry))
}

/// The level of detail at a fragment for texture coordinates in varyings
/// `uv, uv + 1` on a `width x height` texture, with derivatives as `mode`
/// says; `None` when the fragment has no derivatives (lines, points, or
/// `uv + 1 >= N`).
#[inline]
#[must_use]
pub fn fragment_lod<const N: usize>(
    f: &Fragment<'_, N>,
    uv: usize,
    width: u32,
    height: u32,
    mode: LodMode,
) -> Option<Fx> {
    let (du, dv) = match mode {
        LodMode::PerPixel => {
            let [du, dv] = f.derivatives_of([uv, uv.saturating_add(1)])?;
            (du, dv)
        }
        LodMode::PerTriangle => (f.affine_derivatives(uv)?, f.affine_derivatives(uv.saturating_add(1))?),
    };
    Some(lod_from_derivatives(du, dv, width, height))
}

/// `log2(x / 2^32) / 2` for `x > 0`, with [`LOD_FRAC_BITS`] fractional bits
/// (floor); [`MIN_LOD`] for zero.
fn half_log2_q32(x: u64) -> Fx {
    if x == 0 {
        return MIN_LOD;
    }
    // x = 2^e * m / 2^31 with m in [2^31, 2^32): the integer part is e.
    let lz = x.leading_zeros();
    let e = 63 - lz as i32 - 32;
    let mut m = (x << lz) >> 32; // top 32 bits, leading one at bit 31
                                 // Bits of log2(m / 2^31) in [0, 1): square; a result >= 2 is a one.
    let bits = LOD_FRAC_BITS + 1; // log2(x) needs one more bit than its half
    let mut frac = 0i32;
    for _ in 0..bits {
        m = (m * m) >> 31; // m < 2^32, so m^2 < 2^64
        frac <<= 1;
        if m >= 1 << 32 {
            m >>= 1;
            frac |= 1;
        }
    }
    // log2(x) = e + frac / 2^bits; half of it, in 16.16, exact to
    // LOD_FRAC_BITS bits (floor).
    let log2 = (e << bits) | frac;
    Fx::from_bits(log2 << (16 - bits - 1)).max(MIN_LOD)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logarithm_is_exact_for_powers_of_two_and_floors_otherwise() {
        for k in -32..31 {
            let x = 1u64 << (32 + k);
            assert_eq!(half_log2_q32(x), Fx::from_num(k as f64 / 2.0), "2^{k}");
        }
        for x in [3u64 << 32, 5 << 32, 9 << 32, 12345, u64::MAX, 1 << 63] {
            let exact = (x as f64 / 2f64.powi(32)).log2() / 2.0;
            let got = half_log2_q32(x).to_num::<f64>();
            let step = 2f64.powi(-(LOD_FRAC_BITS as i32));
            assert!(got <= exact + 1e-12 && exact - got < step, "x={x}: {got} vs {exact}");
        }
        assert_eq!(half_log2_q32(0), MIN_LOD);
    }

    #[test]
    fn footprint_is_the_longer_axis() {
        let f = Fx::from_num;
        // 256-texel texture, u changes 1/64 per pixel in x: 4 texels per pixel.
        assert_eq!(lod_from_derivatives((f(1.0 / 64.0), f(0.0)), (f(0.0), f(1.0 / 256.0)), 256, 256), f(2.0));
        // The same footprint in y wins when it is longer.
        assert_eq!(lod_from_derivatives((f(0.0), f(0.0)), (f(0.0), f(-8.0 / 256.0)), 256, 256), f(3.0));
        // A diagonal of (3, 4) texels: rho = 5.
        let l = lod_from_derivatives((f(3.0 / 256.0), f(0.0)), (f(4.0 / 256.0), f(0.0)), 256, 256);
        assert!((l.to_num::<f64>() - 5f64.log2()).abs() < 1.0 / 512.0, "{l}");
        assert_eq!(lod_from_derivatives((Fx::MAX, Fx::MIN), (Fx::MAX, Fx::MAX), 4096, 4096), f(15.5));
        assert_eq!(lod_from_derivatives((f(0.0), f(0.0)), (f(0.0), f(0.0)), 64, 64), MIN_LOD);
    }
}
