//! Clipping a line segment against a [`ClipVolume`] (lecture 3, "segment
//! clipping": pass through, clip p, clip q, or clipped out, per plane).

use super::plane::ClipVolume;
use super::polygon::intersect;
use crate::vertex::ClipVertex;

/// Clips the segment `p -> q`; returns the visible part, or `None` if it is
/// clipped out entirely. Each cut interpolates from the inside end towards
/// the outside one.
#[must_use]
pub fn clip_segment<const N: usize>(
    volume: &ClipVolume,
    mut p: ClipVertex<N>,
    mut q: ClipVertex<N>,
) -> Option<(ClipVertex<N>, ClipVertex<N>)> {
    for i in 0..volume.len() {
        let dp = volume.distance(i, p.position);
        let dq = volume.distance(i, q.position);
        match (dp >= 0, dq >= 0) {
            (true, true) => {}
            (false, false) => return None,
            (true, false) => q = intersect(&p, &q, dp, dq),
            (false, true) => p = intersect(&q, &p, dq, dp),
        }
    }
    Some((p, q))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec4;
    use crate::setup::ClipSpace;

    #[test]
    fn four_cases() {
        let vol = ClipVolume::new(ClipSpace::NegOneToOne);
        let v = |x: f32, z: f32| ClipVertex::<0>::from_vec4(Vec4::from_f32(x, 0.0, z, 1.0), []);
        // Pass through.
        assert_eq!(clip_segment(&vol, v(-0.5, 0.0), v(0.5, 0.0)), Some((v(-0.5, 0.0), v(0.5, 0.0))));
        // Clip q (beyond the far plane z > w).
        // The cut lands on the plane to within 2^-32 (t has 32 bits).
        let near = |a: crate::math::Fx64, b: f64| (a.to_num::<f64>() - b).abs() < 1e-9;
        let (a, b) = clip_segment(&vol, v(0.0, 0.0), v(0.0, 3.0)).unwrap();
        assert!(a == v(0.0, 0.0) && near(b.position.z, 1.0));
        // Clip p.
        let (a, _) = clip_segment(&vol, v(0.0, -5.0), v(0.0, 0.0)).unwrap();
        assert!(near(a.position.z, -1.0));
        // Clipped out.
        assert_eq!(clip_segment(&vol, v(0.0, 2.0), v(1.0, 3.0)), None);
    }
}
