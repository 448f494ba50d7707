//! Parametrizations (lecture 8, "how to do the mapping?"): functions that
//! give every vertex of a mesh its texture coordinates `u, v` from its
//! position (and normal).
//!
//! - [`Planar`]: "dump one of the coordinates" — `u`, `v` are linear
//!   functions of the position (OpenGL's object-linear texgen).
//! - [`Cylindrical`]: `u` is the angle around the y axis, `v` the height.
//! - [`Spherical`]: `u` the angle around the y axis (longitude), `v` the
//!   angle from the +y pole (colatitude).
//! - [`BoxMap`]: the face of a box the normal points at, planar on that
//!   face, the six faces laid out in a 3 x 2 atlas.
//!
//! Angles use the benchmark sphere's convention: `u = atan2(z, x) / 2 pi`
//! in [0, 1), `v = theta / pi` with `theta = 0` at +y, so [`Spherical`]
//! reproduces that mesh's `u, v`. Like every mapping they have seams and
//! singularities (lecture 8, "parameterization problems"): `u` jumps from
//! 1 back to 0 across the half-plane `z = 0, x > 0`, so a mesh needs
//! duplicated seam vertices whose `u` is 1 (add 1 to `u` there), and the
//! poles of [`Spherical`] and the axis of [`Cylindrical`] have no defined
//! `u` (0 is returned).

use super::cube::CubeFace;
use crate::geometry::MeshVertex;
use crate::math::fixed_point::{checked_div, isqrt_u64};
use crate::math::trig::atan2_q30;
use crate::math::{Fx, Vec2, Vec3, Vec4};

/// A mapping from a vertex to texture coordinates.
pub trait Parametrization {
    /// The texture coordinates of a vertex at `position` with `normal`.
    fn uv(&self, position: Vec3, normal: Vec3) -> Vec2;

    /// Sets `uv` of every vertex from its position and normal.
    fn apply(&self, vertices: &mut [MeshVertex]) {
        for v in vertices {
            v.uv = self.uv(v.position, v.normal);
        }
    }
}

/// `2^32 / (2 pi)`, rounded.
const INV_TAU_Q32: i128 = 683_565_276;
/// `2^32 / pi`, rounded.
const INV_PI_Q32: i128 = 1_367_130_551;

/// An angle in 2.30 radians times `scale` (a 0.32 constant), as 16.16.
fn angle_to_fx(angle_q30: i64, scale_q32: i128) -> i32 {
    let v = angle_q30 as i128 * scale_q32;
    ((v + (1 << 45)) >> 46) as i32
}

/// `atan2(z, x) / 2 pi` in [0, 1); 0 on the axis.
fn longitude(x: Fx, z: Fx) -> Fx {
    let u = angle_to_fx(atan2_q30(z.to_bits() as i64, x.to_bits() as i64), INV_TAU_Q32);
    Fx::from_bits(if u < 0 { u + (1 << 16) } else { u }.min((1 << 16) - 1))
}

/// Planar mapping: `u = s . (x, y, z, 1)`, `v = t . (x, y, z, 1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Planar {
    /// The plane giving `u`.
    pub s: Vec4,
    /// The plane giving `v`.
    pub t: Vec4,
}

impl Planar {
    /// Projection along axis `drop` (0 = x, 1 = y, 2 = z) of the box
    /// `min..max` onto [0, 1]^2: the remaining axes in order give `u`
    /// (increasing with the coordinate) and `v` (decreasing, so the box's
    /// top is the texture's first row). `None` if the box is flat on a
    /// remaining axis.
    #[must_use]
    pub fn from_box(drop: usize, min: Vec3, max: Vec3) -> Option<Self> {
        let (lo, hi) = (min.to_array(), max.to_array());
        let (a, b) = match drop {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let plane = |axis: usize, flip: bool| -> Option<Vec4> {
            let size = hi[axis].saturating_sub(lo[axis]);
            let k = checked_div(Fx::ONE, size)?;
            let mut c = [Fx::ZERO; 4];
            if flip {
                c[axis] = k.saturating_neg();
                c[3] = crate::math::fixed_point::mul(hi[axis], k);
            } else {
                c[axis] = k;
                c[3] = crate::math::fixed_point::mul(lo[axis], k).saturating_neg();
            }
            Some(Vec4::new(c[0], c[1], c[2], c[3]))
        };
        Some(Self { s: plane(a, false)?, t: plane(b, true)? })
    }
}

impl Parametrization for Planar {
    fn uv(&self, p: Vec3, _: Vec3) -> Vec2 {
        let h = p.extend(Fx::ONE);
        Vec2::new(self.s.dot(h), self.t.dot(h))
    }
}

/// Cylindrical mapping about the vertical line through `centre`:
/// `u = atan2(z, x) / 2 pi` around it, `v = 1/2 - (y - centre.y) / height`
/// (the top of a cylinder of that height centred at `centre` is `v = 0`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Cylindrical {
    /// A point on the axis, at mid-height.
    pub centre: Vec3,
    /// The height mapped to `v` in [0, 1].
    pub height: Fx,
}

impl Parametrization for Cylindrical {
    fn uv(&self, p: Vec3, _: Vec3) -> Vec2 {
        let d = p - self.centre;
        let v = checked_div(d.y, self.height).unwrap_or(Fx::ZERO);
        Vec2::new(longitude(d.x, d.z), Fx::from_bits(1 << 15).saturating_sub(v))
    }
}

/// Spherical mapping about `centre`: longitude `u = atan2(z, x) / 2 pi`,
/// colatitude `v = theta / pi` (0 at the +y pole, 1 at the -y pole).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Spherical {
    /// The centre of the mapping sphere.
    pub centre: Vec3,
}

impl Parametrization for Spherical {
    fn uv(&self, p: Vec3, _: Vec3) -> Vec2 {
        let d = p - self.centre;
        let (x, z) = (d.x.to_bits() as i64, d.z.to_bits() as i64);
        let r = isqrt_u64(x.unsigned_abs().pow(2) + z.unsigned_abs().pow(2)) as i64; // |(x, z)|, raw; < 2^63 as |x|, |z| <= 2^31
        let theta = atan2_q30(r, d.y.to_bits() as i64); // in [0, pi]
        Vec2::new(longitude(d.x, d.z), Fx::from_bits(angle_to_fx(theta, INV_PI_Q32)))
    }
}

/// Box mapping: the face of the box `centre +- half_size` that the normal
/// points at ([`CubeFace::of`]), the position projected onto it with the
/// cube-map face axes ([`CubeFace`]) to `(s, t)` in [0, 1], and face `k`
/// placed in cell `(k mod 3, k / 3)` of a 3 x 2 atlas:
/// `u = (k mod 3 + s) / 3`, `v = (k / 3 + t) / 2`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BoxMap {
    /// The box's centre.
    pub centre: Vec3,
    /// Half the box's size on each axis (positive).
    pub half_size: Vec3,
}

impl Parametrization for BoxMap {
    fn uv(&self, p: Vec3, n: Vec3) -> Vec2 {
        let d = p - self.centre;
        let q = |a: Fx, b: Fx| checked_div(a, b).unwrap_or(Fx::ZERO);
        let unit = Vec3::new(q(d.x, self.half_size.x), q(d.y, self.half_size.y), q(d.z, self.half_size.z));
        let face = CubeFace::of(n);
        let (_, sc, tc) = face.components(unit);
        let half = |c: Fx| (c.to_bits() as i64 + (1 << 16)).clamp(0, 1 << 17); // (c + 1) in 16.16, [0, 2]
        let k = face.index() as i64;
        // (cell + (c + 1) / 2) / cells, rounded.
        let cell = |c: i64, cells: i64, coord: i64| Fx::from_bits((((c << 17) + coord + cells) / (2 * cells)) as i32);
        Vec2::new(cell(k % 3, 3, half(sc)), cell(k / 3, 2, half(tc)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenes::sphere;

    #[test]
    fn spherical_reproduces_the_benchmark_sphere() {
        let m = Spherical { centre: Vec3::ZERO };
        let mut worst = (0, 0);
        for i in 1..sphere::STACKS {
            for j in 0..sphere::SLICES {
                let v = sphere::vertex(i, j);
                let uv = m.uv(v.position, v.normal);
                let du = (uv.x - v.uv.x).to_bits().abs();
                let dv = (uv.y - v.uv.y).to_bits().abs();
                worst = (worst.0.max(du), worst.1.max(dv));
            }
        }
        assert!(worst.0 <= 2 && worst.1 <= 2, "worst error in 2^-16: {worst:?}");
    }

    #[test]
    fn cylindrical_and_planar() {
        let f = Fx::from_num;
        let c = Cylindrical { centre: Vec3::new(f(1.0), f(0.0), f(0.0)), height: f(4.0) };
        let uv = |x: f32, y: f32, z: f32| c.uv(Vec3::new(f(x), f(y), f(z)), Vec3::ZERO);
        assert_eq!(uv(2.0, 2.0, 0.0), Vec2::new(f(0.0), f(0.0))); // +x, top
        assert_eq!(uv(1.0, -2.0, 3.0), Vec2::new(f(0.25), f(1.0))); // +z, bottom
        assert_eq!(uv(0.0, 1.0, 0.0), Vec2::new(f(0.5), f(0.25))); // -x
        assert_eq!(uv(1.0, 0.0, -0.5), Vec2::new(f(0.75), f(0.5))); // -z
        let p = Planar::from_box(2, Vec3::new(f(-1.0), f(-2.0), f(0.0)), Vec3::new(f(3.0), f(2.0), f(1.0))).unwrap();
        let at = |x: f32, y: f32| p.uv(Vec3::new(f(x), f(y), f(5.0)), Vec3::ZERO);
        assert_eq!(
            (at(-1.0, 2.0), at(3.0, -2.0), at(0.0, 0.0)),
            (Vec2::new(f(0.0), f(0.0)), Vec2::new(f(1.0), f(1.0)), Vec2::new(f(0.25), f(0.5)))
        );
        assert_eq!(Planar::from_box(0, Vec3::ZERO, Vec3::new(f(1.0), f(0.0), f(1.0))), None);
    }

    #[test]
    fn box_faces_land_in_their_atlas_cells() {
        let f = Fx::from_num;
        let b = BoxMap { centre: Vec3::ZERO, half_size: Vec3::new(f(1.0), f(1.0), f(1.0)) };
        for face in CubeFace::ALL {
            let centre = face.direction(f(0.5), f(0.5)); // the face centre, on the box
            let uv = b.uv(centre, centre);
            let k = face.index() as f32;
            assert_eq!(
                uv,
                Vec2::new(f(((k % 3.0).floor() + 0.5) / 3.0), f(((k / 3.0).floor() + 0.5) / 2.0)),
                "{face:?}"
            );
        }
        // +X face: s along -z, t along -y; the corner (1, 1, 1) is s = 0, t = 0.
        assert_eq!(b.uv(Vec3::new(f(1.0), f(1.0), f(1.0)), Vec3::X), Vec2::new(f(0.0), f(0.0)));
        assert_eq!(b.uv(Vec3::new(f(1.0), f(-1.0), f(-1.0)), Vec3::X), Vec2::new(f(1.0 / 3.0), f(0.5)));
    }
}
