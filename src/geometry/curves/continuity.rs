//! Continuity of a join between two curves (lecture 12): C0, C1 and G1.

use super::curve::Curve;
use crate::math::{Fx, Vec3};

/// How smoothly curve `b` continues curve `a` where `a` ends (`mu = 1`) and
/// `b` starts (`mu = 0`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Continuity {
    /// The curves do not meet.
    None,
    /// C0 (= G0): the points agree.
    C0,
    /// G1: the points agree and the tangents are parallel, same direction.
    G1,
    /// C1: the points and the first derivatives agree.
    C1,
}

/// Whether two vectors agree within `tolerance` in every component
/// (differences taken in `i64`, so extreme values cannot overflow).
fn close(a: Vec3, b: Vec3, tolerance: Fx) -> bool {
    let t = tolerance.to_bits() as i64;
    let near = |p: Fx, q: Fx| (p.to_bits() as i64 - q.to_bits() as i64).abs() <= t;
    near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z)
}

/// Largest angle between the tangents that still counts as G1:
/// `sin(angle) <= 2^-G1_SINE_BITS` (about 0.06 degrees for 10).
pub const G1_SINE_BITS: u32 = 10;

/// The continuity of the join from `a` into `b`, comparing points and
/// derivatives component-wise within `tolerance` (use a few steps of
/// [`Fx`] to absorb the rounding of evaluation; zero asks for exact bits).
/// G1 needs tangents in the same direction with
/// `|ta x tb| <= 2^-G1_SINE_BITS |ta| |tb|`, tested exactly in integers.
#[must_use]
pub fn join_continuity(a: &impl Curve, b: &impl Curve, tolerance: Fx) -> Continuity {
    if !close(a.point(Fx::ONE), b.point(Fx::ZERO), tolerance) {
        return Continuity::None;
    }
    let (ta, tb) = (a.tangent(Fx::ONE), b.tangent(Fx::ZERO));
    if close(ta, tb, tolerance) {
        return Continuity::C1;
    }
    let cross = crate::geometry::normals::cross_exact(Vec3::ZERO, ta, tb);
    let cross2 = cross.iter().fold(0u128, |s, c| s.saturating_add(c.unsigned_abs().saturating_pow(2)));
    let (la2, lb2) = (ta.length_squared_wide() as u128, tb.length_squared_wide() as u128);
    let bound = la2.saturating_mul(lb2) >> (2 * G1_SINE_BITS);
    if ta.dot_wide(tb) > 0 && cross2 <= bound {
        Continuity::G1
    } else {
        Continuity::C0
    }
}

/// The first two control points of a cubic Bezier that continues the cubic
/// Bezier `(p0, p1, p2, p3)` with a C1 join: `P'_0 = P_3` and
/// `P'_1 = 2 P_3 - P_2` (the end slope `3 (P_3 - P_2)` carried over).
#[must_use]
pub fn c1_continuation(p2: Vec3, p3: Vec3) -> [Vec3; 2] {
    [p3, p3 + (p3 - p2)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curves::Bezier;

    #[test]
    fn classifies_joins() {
        let v = Vec3::from_f32;
        let a = [v(0.0, 0.0, 0.0), v(1.0, 1.0, 0.0), v(2.0, 1.0, 0.0), v(3.0, 0.0, 0.0)];
        let [q0, q1] = c1_continuation(a[2], a[3]);
        let c1 = [q0, q1, v(5.0, 1.0, 0.0), v(6.0, 0.0, 0.0)];
        let g1 = [q0, v(3.5, -0.5, 0.0), v(5.0, 1.0, 0.0), v(6.0, 0.0, 0.0)];
        let c0 = [q0, v(3.0, 1.0, 0.0), v(5.0, 1.0, 0.0), v(6.0, 0.0, 0.0)];
        let gap = [v(3.5, 0.0, 0.0), v(4.0, 1.0, 0.0), v(5.0, 1.0, 0.0), v(6.0, 0.0, 0.0)];
        let ba = Bezier::new(&a).unwrap();
        let t = Fx::from_bits(2);
        for (pts, want) in [(c1, Continuity::C1), (g1, Continuity::G1), (c0, Continuity::C0), (gap, Continuity::None)] {
            assert_eq!(join_continuity(&ba, &Bezier::new(&pts).unwrap(), t), want);
        }
    }
}
