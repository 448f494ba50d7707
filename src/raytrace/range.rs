//! The scene extent and precision the tracer supports, and the checks that
//! turn an out-of-range scene into an [`Error`] instead of garbage.
//!
//! Coordinates are 16.16 ([`Fx`], step 2^-16). The intersection tests form
//! exact products of coordinate differences (see [`exact`](super::exact)),
//! which fit their integer types as long as every point of the scene lies
//! in the cube `[-SCENE_EXTENT, SCENE_EXTENT]^3` and every radius is at most
//! `SCENE_EXTENT`: differences stay below 2^12, squares below 2^24, so 32.32
//! sums of three squares stay below 2^58 and 16.48 triple products below
//! 2^100.
//!
//! **Precision.** A ray direction is a unit vector rounded to 16.16, so its
//! angle is off by up to about 2^-16 rad and a hit at distance `t` lies
//! within roughly `t 2^-15 + 2^-15` of the exact surface point (the test
//! `raytrace_range::hit_points_lie_on_the_surface` measures it). Secondary
//! rays start at the hit point moved along the normal by
//! `epsilon + t / 2^12` (see [`Settings::offset`](super::Settings::offset)),
//! which exceeds that error for every `t` in range: no self-shadowing
//! acne at any scale, at the price of contact shadows thinner than the
//! offset being lost. Scenes of extent 1 to 1000 units therefore render
//! alike; below about 1/256 units features fall under the offset.

use crate::math::{fx_int, Fx, Vec3};
use crate::Error;

/// Largest coordinate magnitude of anything in a traced scene, in scene units (1024).
pub const SCENE_EXTENT: i32 = 1024;

/// The largest distance a ray travels: past the diagonal of the extent cube (4096).
pub const MAX_DISTANCE: Fx = fx_int(4 * SCENE_EXTENT);

/// `Ok` when `v` is within `[-SCENE_EXTENT, SCENE_EXTENT]` per component,
/// [`Error::OutOfRange`] otherwise.
pub fn check_point(v: Vec3) -> Result<(), Error> {
    let lim = fx_int(SCENE_EXTENT);
    if v.to_array().iter().all(|c| c.to_bits().unsigned_abs() <= lim.to_bits() as u32) {
        Ok(())
    } else {
        Err(Error::OutOfRange)
    }
}

/// `Ok` when `r` is in `(0, SCENE_EXTENT]`, [`Error::OutOfRange`] otherwise.
pub fn check_radius(r: Fx) -> Result<(), Error> {
    if r > Fx::ZERO && r <= fx_int(SCENE_EXTENT) {
        Ok(())
    } else {
        Err(Error::OutOfRange)
    }
}

/// `Ok` when `v` has unit length within 2^-8, [`Error::OutOfRange`] otherwise
/// (directions and normals must be normalised by the caller).
pub fn check_unit(v: Vec3) -> Result<(), Error> {
    // 32.32, exact (saturated only far beyond unit length).
    let len2 = v.length_squared_wide();
    if len2.abs_diff(1 << 32) <= 1 << 25 {
        Ok(())
    } else {
        Err(Error::OutOfRange)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    #[test]
    fn limits() {
        assert!(check_point(Vec3::from_f32(1024.0, -1024.0, 1024.0)).is_ok());
        assert_eq!(check_point(Vec3::from_f32(0.0, 1024.5, 0.0)), Err(Error::OutOfRange));
        assert_eq!(check_radius(Fx::ZERO), Err(Error::OutOfRange));
        assert!(check_radius(fx(0.001)).is_ok());
        assert!(check_unit(Vec3::Y).is_ok());
        assert_eq!(check_unit(Vec3::from_f32(0.0, 1.1, 0.0)), Err(Error::OutOfRange));
    }
}
