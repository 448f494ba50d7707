//! Sampling a [`Curve`] into a polyline for
//! [`Pipeline::draw_lines`](crate::pipeline::Pipeline::draw_lines) with
//! [`LineTopology::LineStrip`](crate::primitive::LineTopology::LineStrip),
//! in 2D (z = 0 with an orthographic camera) or 3D.

use super::curve::Curve;
use crate::math::Fx;
use crate::math::Vec3;
use crate::Error;

/// The parameter `k / n` in 16.16, rounded (exactly 0 and 1 at the ends).
#[must_use]
pub fn step_param(k: usize, n: usize) -> Fx {
    if n == 0 || k >= n {
        return Fx::ONE;
    }
    // k < n, so the quotient is below 2^17; u128 only where k << 17 could
    // leave u64 (64-bit targets).
    let q = match u64::try_from(k) {
        Ok(k) if k < 1 << 47 => (k << 17) / n as u64,
        _ => (((k as u128) << 17) / n as u128) as u64,
    };
    Fx::from_bits(q.div_ceil(2) as i32)
}

/// Writes `P(k / segments)` for `k = 0 ..= segments` into `out` and returns
/// the number of points (`segments + 1`); [`Error::ScratchTooSmall`] if
/// `out` is shorter, [`Error::InvalidDimensions`] for zero segments.
pub fn sample(curve: &impl Curve, segments: usize, out: &mut [Vec3]) -> Result<usize, Error> {
    if segments == 0 {
        return Err(Error::InvalidDimensions);
    }
    // `segments + 1` points; for `usize::MAX` segments no slice holds them,
    // and the saturated count is still more than `out` holds.
    let n = segments.saturating_add(1);
    let Some(out) = out.get_mut(..n) else {
        return Err(Error::ScratchTooSmall { needed: n, available: out.len() });
    };
    for (k, p) in out.iter_mut().enumerate() {
        *p = curve.point(step_param(k, segments));
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_rounded_and_exact_at_the_ends() {
        assert_eq!(step_param(0, 3), Fx::ZERO);
        assert_eq!(step_param(3, 3), Fx::ONE);
        assert_eq!(step_param(1, 3), Fx::from_bits(21845)); // 65536 / 3 = 21845.33
        assert_eq!(step_param(2, 3), Fx::from_bits(43691)); // 43690.67
        assert_eq!(step_param(1, 2), Fx::from_num(0.5));
    }
}
