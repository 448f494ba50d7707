//! Toon (cel) shading, the shading that goes with non-photorealistic
//! outlines (lecture 15): the diffuse term quantised into a few flat bands.
//!
//! It plugs into the ordinary illumination model through
//! [`Lights::ramp`](crate::lighting::Lights): every shader that lights with
//! [`Lights`](crate::lighting::Lights) — flat, Gouraud, Phong, textured,
//! bump-mapped, the ray tracer — turns toon when the ramp is set. Per-pixel
//! (Phong) shading gives crisp band borders; Gouraud interpolates the
//! banded vertex colours and blurs them. No memory is needed.

use crate::lighting::DiffuseRamp;
use crate::math::Fx;
use crate::Error;

/// `bands` equal bands of the cosine: `n . l` in `[k/bands, (k+1)/bands)`
/// is shown at level `(k + 1) / bands`, so the lit side keeps `bands`
/// distinct tones and the terminator stays sharp (`n . l <= 0` is unlit as
/// always). [`Error::OutOfRange`] for 0 bands or more than
/// [`MAX_RAMP_STEPS`](crate::lighting::MAX_RAMP_STEPS).
pub fn toon_ramp(bands: u8) -> Result<DiffuseRamp, Error> {
    if bands == 0 || bands as usize > crate::lighting::MAX_RAMP_STEPS {
        return Err(Error::OutOfRange);
    }
    let mut ramp = DiffuseRamp::new();
    let n = bands as i32;
    for k in 0..n {
        let threshold = Fx::from_bits(((k << 16) + n / 2) / n);
        let level = Fx::from_bits((((k + 1) << 16) + n / 2) / n);
        ramp.push(threshold, level)?;
    }
    Ok(ramp)
}
