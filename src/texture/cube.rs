//! Cube faces of a direction (lecture 8, "box mapping: used mainly for
//! environment mapping"): which face of an axis-aligned cube a direction
//! points at, and where on that face.
//!
//! The face is the direction's major axis (the largest absolute component;
//! ties go to x, then y). Face coordinates follow OpenGL's cube-map table:
//! with `sc`, `tc` the components along the face's `s` and `t` axes and
//! `ma` the major component, `s = (sc / |ma| + 1) / 2`, `t = (tc / |ma| +
//! 1) / 2`, both in [0, 1], `t` running down the face image.
//!
//! | face | `s` axis | `t` axis |
//! |---|---|---|
//! | +X | -z | -y |
//! | -X | +z | -y |
//! | +Y | +x | +z |
//! | -Y | +x | -z |
//! | +Z | +x | -y |
//! | -Z | -x | -y |

use crate::math::{Fx, Reciprocal, Vec3};

/// A face of the cube, in OpenGL's order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// Facing +x.
    PosX,
    /// Facing -x.
    NegX,
    /// Facing +y.
    PosY,
    /// Facing -y.
    NegY,
    /// Facing +z.
    PosZ,
    /// Facing -z.
    NegZ,
}

/// An axis with a sign: (component index, +1 or -1).
type SignedAxis = (usize, i32);

impl CubeFace {
    /// All faces, in order (`ALL[f.index()] == f`).
    pub const ALL: [CubeFace; 6] =
        [CubeFace::PosX, CubeFace::NegX, CubeFace::PosY, CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ];

    /// The face's position in [`ALL`](Self::ALL), 0..6.
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The (major, s, t) axes of the face.
    const fn axes(self) -> [SignedAxis; 3] {
        match self {
            Self::PosX => [(0, 1), (2, -1), (1, -1)],
            Self::NegX => [(0, -1), (2, 1), (1, -1)],
            Self::PosY => [(1, 1), (0, 1), (2, 1)],
            Self::NegY => [(1, -1), (0, 1), (2, -1)],
            Self::PosZ => [(2, 1), (0, 1), (1, -1)],
            Self::NegZ => [(2, -1), (0, -1), (1, -1)],
        }
    }

    /// The face `d` points at (its major axis).
    #[must_use]
    pub fn of(d: Vec3) -> Self {
        let (x, y, z) = (d.x.to_bits().unsigned_abs(), d.y.to_bits().unsigned_abs(), d.z.to_bits().unsigned_abs());
        if x >= y && x >= z {
            if d.x >= Fx::ZERO {
                Self::PosX
            } else {
                Self::NegX
            }
        } else if y >= z {
            if d.y >= Fx::ZERO {
                Self::PosY
            } else {
                Self::NegY
            }
        } else if d.z >= Fx::ZERO {
            Self::PosZ
        } else {
            Self::NegZ
        }
    }

    /// The components of `d` along the face's (major, s, t) axes.
    #[inline]
    #[must_use]
    pub fn components(self, d: Vec3) -> (Fx, Fx, Fx) {
        let c = d.to_array();
        let along = |(i, sign): SignedAxis| if sign > 0 { c[i] } else { c[i].saturating_neg() };
        let [m, s, t] = self.axes();
        (along(m), along(s), along(t))
    }

    /// The face `d` points at and the face coordinates `(s, t)` in [0, 1]
    /// (see the [module docs](self)); `(PosX, 1/2, 1/2)` for the zero
    /// vector.
    #[must_use]
    pub fn project(d: Vec3) -> (Self, Fx, Fx) {
        let face = Self::of(d);
        let (ma, sc, tc) = face.components(d);
        let Some(r) = Reciprocal::of(ma.to_bits().unsigned_abs() as u64) else {
            return (face, Fx::from_bits(1 << 15), Fx::from_bits(1 << 15));
        };
        // (c / |ma| + 1) / 2 in 16.16: c / |ma| scaled by 2^15, plus 1/2.
        let coord = |c: Fx| Fx::from_bits((r.mul_round(c.to_bits() as i64, 15) + (1 << 15)).clamp(0, 1 << 16) as i32);
        (face, coord(sc), coord(tc))
    }

    /// The (unnormalised) direction through face coordinates `(s, t)`:
    /// `major + (2s - 1) s_axis + (2t - 1) t_axis`, the inverse of
    /// [`project`](Self::project).
    #[must_use]
    pub fn direction(self, s: Fx, t: Fx) -> Vec3 {
        let mut c = [Fx::ZERO; 3];
        let [m, sa, ta] = self.axes();
        let put = |c: &mut [Fx; 3], (i, sign): SignedAxis, v: Fx| c[i] = if sign > 0 { v } else { v.saturating_neg() };
        put(&mut c, m, Fx::ONE);
        put(&mut c, sa, Fx::from_bits(s.to_bits().saturating_mul(2).saturating_sub(1 << 16)));
        put(&mut c, ta, Fx::from_bits(t.to_bits().saturating_mul(2).saturating_sub(1 << 16)));
        Vec3::new(c[0], c[1], c[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faces_follow_the_opengl_table() {
        let f = Fx::from_num;
        let v = |x: f32, y: f32, z: f32| Vec3::new(f(x), f(y), f(z));
        assert_eq!(CubeFace::project(v(2.0, 0.0, 0.0)), (CubeFace::PosX, f(0.5), f(0.5)));
        // +X: s along -z, t along -y: (1, 0.5, -0.5) -> s = 0.75, t = 0.25.
        assert_eq!(CubeFace::project(v(1.0, 0.5, -0.5)), (CubeFace::PosX, f(0.75), f(0.25)));
        assert_eq!(CubeFace::project(v(0.0, -3.0, 3.0 * 0.5)), (CubeFace::NegY, f(0.5), f(0.25)));
        assert_eq!(CubeFace::project(v(-0.25, 0.5, -1.0)), (CubeFace::NegZ, f(0.625), f(0.25)));
        assert_eq!(CubeFace::of(v(1.0, 1.0, 1.0)), CubeFace::PosX); // ties: x first
        assert_eq!(CubeFace::of(v(0.0, -1.0, 1.0)), CubeFace::NegY);
        assert_eq!(CubeFace::project(Vec3::ZERO), (CubeFace::PosX, f(0.5), f(0.5)));
        for (k, face) in CubeFace::ALL.iter().enumerate() {
            assert_eq!(face.index(), k);
        }
    }

    #[test]
    fn direction_inverts_project() {
        let f = Fx::from_num;
        for face in CubeFace::ALL {
            for (s, t) in [(0.5, 0.5), (0.1, 0.9), (0.75, 0.25), (0.999, 0.001)] {
                let d = face.direction(f(s), f(t));
                let (g, s2, t2) = CubeFace::project(d);
                assert_eq!(g, face);
                assert!((s2 - f(s)).abs() <= Fx::DELTA && (t2 - f(t)).abs() <= Fx::DELTA, "{face:?} {s} {t}");
            }
        }
    }
}
