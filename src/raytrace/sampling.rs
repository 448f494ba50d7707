//! Jittered sample positions for soft shadows, glossy reflection and
//! pixel antialiasing (lecture 10: "multiple shadow rays to sample an area
//! light source", "random reflection rays around the mirror direction").

use super::Rng;
use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};

/// Sample `(i, j)` of an `n x n` jittered grid on the unit square: the
/// centre of cell `(i, j)` moved by a random offset within the cell, as
/// `(s, t)` in `[0, 1)`. Stratified, so `n^2` samples cover the square
/// evenly while every position is random.
/// `i` and `j` are taken modulo `n`; any `n` (0 reads as 1).
pub fn jittered(i: u32, j: u32, n: u32, rng: &mut Rng) -> (Fx, Fx) {
    let n = n.max(1) as i64;
    // (k mod n + r) / n < 1 for r in [0, 1): the quotient fits 16.16.
    let cell = |k: u32, r: Fx| Fx::from_bits(((k as i64 % n * 65536 + r.to_bits() as i64) / n) as i32);
    (cell(i, rng.unit()), cell(j, rng.unit()))
}

/// A unit vector perpendicular to the unit vector `n`.
#[must_use]
pub fn perpendicular(n: Vec3) -> Vec3 {
    let helper = if n.x.to_bits().unsigned_abs() < 0xc000 { Vec3::X } else { Vec3::Y };
    normalize(n.cross(helper)).unwrap_or(Vec3::Z)
}

/// `dir` tilted by a random offset of at most `spread` (the radius of a
/// disc perpendicular to `dir` at unit distance, by rejection sampling),
/// normalised: glossy reflection around the mirror direction.
pub fn perturb(dir: Vec3, spread: Fx, rng: &mut Rng) -> Vec3 {
    let u = perpendicular(dir);
    let v = dir.cross(u);
    let (mut a, mut b);
    loop {
        a = rng.signed_unit();
        b = rng.signed_unit();
        if (a.to_bits() as i64).pow(2) + (b.to_bits() as i64).pow(2) <= 1 << 32 {
            break;
        }
    }
    normalize(dir + u * (a * spread) + v * (b * spread)).unwrap_or(dir)
}

/// A direction on the hemisphere around the unit normal `n` with density
/// proportional to `cos theta` (Malley's method: a uniform point in the
/// unit disc lifted onto the hemisphere), for Monte Carlo diffuse bounces:
/// with this density the diffuse estimator is just `k_d L`.
pub fn cosine_hemisphere(n: Vec3, rng: &mut Rng) -> Vec3 {
    let u = perpendicular(n);
    let v = n.cross(u);
    let (mut a, mut b);
    loop {
        a = rng.signed_unit();
        b = rng.signed_unit();
        if (a.to_bits() as i64).pow(2) + (b.to_bits() as i64).pow(2) < 1 << 32 {
            break;
        }
    }
    let r2 = (a.to_bits() as i64).pow(2) + (b.to_bits() as i64).pow(2); // 32.32
    let h = crate::math::fixed_point::isqrt_u64((1u64 << 32) - r2 as u64); // 16.16
    let h = Fx::from_bits(h as i32);
    normalize(u * a + v * b + n * h).unwrap_or(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jitter_stays_in_its_cell() {
        let mut r = Rng::new(3);
        for i in 0..4 {
            for j in 0..4 {
                let (s, t) = jittered(i, j, 4, &mut r);
                assert!(s >= Fx::from_num(i as f32 / 4.0) && s < Fx::from_num((i + 1) as f32 / 4.0));
                assert!(t >= Fx::from_num(j as f32 / 4.0) && t < Fx::from_num((j + 1) as f32 / 4.0));
            }
        }
    }

    #[test]
    fn hemisphere_and_perturbation() {
        let mut r = Rng::new(5);
        let n = normalize(Vec3::from_f32(0.3, 1.0, -0.2)).unwrap();
        for _ in 0..200 {
            assert!(cosine_hemisphere(n, &mut r).dot_wide(n) >= 0);
            let g = perturb(n, Fx::from_num(0.1), &mut r);
            assert!(g.dot(n) > Fx::from_num(0.99));
        }
        assert_eq!(perpendicular(Vec3::X).dot(Vec3::X), Fx::ZERO);
    }
}
