//! The ray tracer's formulas against the notes' numbers (lectures 10 and
//! 11): the sphere quadratic on a hand-worked ray, plane, Möller–Trumbore
//! and cylinder end-point tests, the refracted direction and the limiting
//! angle of total internal reflection, Schlick at 0 and 90 degrees, and no
//! self-shadowing acne from the epsilon offset.

use fixel::math::{fx, Fx, Vec3};
use fixel::raytrace::optics::{mirror, refract, schlick};
use fixel::raytrace::*;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

fn f(x: Fx) -> f64 {
    x.to_num()
}

const STEP: f64 = 1.0 / 65536.0;

#[test]
fn sphere_quadratic_by_hand() {
    // p0 = 0, d = (0.6, 0, 0.8), p_s = (6, 1, 8), r = 2:
    // dp = (-6, -1, -8), d . dp = -3.6 - 6.4 = -10, |dp|^2 = 101,
    // mu = 10 -+ sqrt(100 - 101 + 4) = 10 -+ sqrt 3 = 8.26795, 11.73205.
    let s = Sphere::new(v(6.0, 1.0, 8.0), fx(2.0)).unwrap();
    let ray = Ray::from_unit(Vec3::ZERO, v(0.6, 0.0, 0.8));
    let (m1, m2) = s.roots(&ray).unwrap();
    let w = |m: i64| m as f64 / 2f64.powi(32);
    // The same quadratic in f64 on the rounded 16.16 inputs: the roots are
    // exact to the truncation of the square root (2^-32) plus rounding.
    let (dx, dz) = (f(ray.dir.x), f(ray.dir.z));
    let b = -6.0 * dx - 8.0 * dz;
    let root = (b * b - 101.0 + 4.0).sqrt();
    assert!((w(m1) - (-b - root)).abs() < 1e-8 && (w(m2) - (-b + root)).abs() < 1e-8, "{} {}", w(m1), w(m2));
    // The notes' exact values 10 -+ sqrt 3: d = (0.6, 0, 0.8) is not exact in
    // 16.16 (0.6 is off by 6e-6), and the discriminant is ill-conditioned
    // here (3 = 100 - 101 + 4), so the roots move by 3e-4.
    assert!((w(m1) - (10.0 - 3f64.sqrt())).abs() < 5e-4, "{}", w(m1));
    assert!((w(m2) - (10.0 + 3f64.sqrt())).abs() < 5e-4, "{}", w(m2));
    let hit = s.intersect(&ray, Fx::ZERO, fx(100.0)).unwrap();
    assert!(hit.front);
    assert_eq!(hit.t.to_bits() as i64, (m1 + (1 << 15)) >> 16);
    // From inside the sphere the exit root is the hit, and it is a back face.
    let inside = Ray::from_unit(v(6.0, 1.0, 8.0), Vec3::X);
    let h = s.intersect(&inside, Fx::ZERO, fx(100.0)).unwrap();
    assert_eq!((h.t, h.front, h.normal), (fx(2.0), false, Vec3::X));
    // An exactly representable case: mu = 4 and 6.
    let unit = Sphere::new(Vec3::ZERO, fx(1.0)).unwrap();
    let r = Ray::from_unit(v(0.0, 0.0, -5.0), Vec3::Z);
    assert_eq!(unit.roots(&r), Some((4i64 << 32, 6i64 << 32)));
    // A miss: the discriminant is negative.
    assert_eq!(unit.roots(&Ray::from_unit(v(0.0, 1.5, -5.0), Vec3::Z)), None);
    // Out of range is an error, not garbage.
    assert!(Sphere::new(v(2000.0, 0.0, 0.0), fx(1.0)).is_err());
    assert!(Sphere::new(Vec3::ZERO, Fx::ZERO).is_err());
}

#[test]
fn plane_and_triangle() {
    let p = Plane::new(v(0.0, -1.0, 0.0), Vec3::Y).unwrap();
    let down = Ray::from_unit(v(3.0, 4.0, 0.0), -Vec3::Y);
    let c = p.intersect(&down, Fx::ZERO, fx(100.0)).unwrap();
    assert_eq!((c.t, c.front), (fx(5.0), true));
    assert_eq!(p.intersect(&Ray::from_unit(Vec3::ZERO, Vec3::X), Fx::ZERO, fx(100.0)), None);
    assert_eq!(p.intersect(&Ray::from_unit(Vec3::ZERO, Vec3::Y), Fx::ZERO, fx(100.0)), None);

    // Möller–Trumbore: t, u, v by hand for the triangle (0,0,0) (2,0,0) (0,2,0).
    let t = Triangle::new(Vec3::ZERO, v(2.0, 0.0, 0.0), v(0.0, 2.0, 0.0)).unwrap();
    let r = Ray::from_unit(v(0.5, 0.25, 3.0), -Vec3::Z);
    let (c, u, w) = t.intersect_uv(&r, Fx::ZERO, fx(100.0)).unwrap();
    assert_eq!((c.t, u, w, c.front, c.normal), (fx(3.0), fx(0.25), fx(0.125), true, Vec3::Z));
    // Behind, outside u + v <= 1, parallel: no hit.
    assert_eq!(t.intersect(&Ray::from_unit(v(0.5, 0.25, 3.0), Vec3::Z), Fx::ZERO, fx(100.0)), None);
    assert_eq!(t.intersect(&Ray::from_unit(v(1.5, 1.5, 3.0), -Vec3::Z), Fx::ZERO, fx(100.0)), None);
    assert_eq!(t.intersect(&Ray::from_unit(v(0.5, 0.25, 3.0), Vec3::X), Fx::ZERO, fx(100.0)), None);
    // On the shared edge of two triangles both report it (exact tests).
    let t2 = Triangle::new(v(2.0, 0.0, 0.0), v(2.0, 2.0, 0.0), v(0.0, 2.0, 0.0)).unwrap();
    let edge = Ray::from_unit(v(1.0, 1.0, 3.0), -Vec3::Z);
    assert!(t.intersect(&edge, Fx::ZERO, fx(9.0)).is_some() && t2.intersect(&edge, Fx::ZERO, fx(9.0)).is_some());
    // From behind: a back-face hit.
    let back = t.intersect(&Ray::from_unit(v(0.5, 0.25, -3.0), Vec3::Z), Fx::ZERO, fx(100.0)).unwrap();
    assert!(!back.front);
}

#[test]
fn cylinder_end_point_test() {
    // Axis from (0,0,0) to (0,2,0), radius 1.
    let c = Cylinder::new(Vec3::ZERO, v(0.0, 2.0, 0.0), fx(1.0)).unwrap();
    // Through the side at height 1: outside surface at mu = 4 (alpha = 0.5).
    let side = Ray::from_unit(v(-5.0, 1.0, 0.0), Vec3::X);
    let h = c.intersect(&side, Fx::ZERO, fx(100.0)).unwrap();
    assert_eq!((h.t, h.front, h.normal), (fx(4.0), true, -Vec3::X));
    // Above the end point (alpha_1 = alpha_2 > 1): a miss.
    assert_eq!(c.intersect(&Ray::from_unit(v(-5.0, 2.5, 0.0), Vec3::X), Fx::ZERO, fx(100.0)), None);
    // Entering through the open top end: alpha_1 > 1 but alpha_2 in range,
    // so the hit is on the inside surface.
    let d = fixel::math::inv_sqrt::normalize(v(1.0, -1.0, 0.0)).unwrap();
    let into = Ray::from_unit(v(-0.5, 2.5, 0.0), d);
    let h = c.intersect(&into, Fx::ZERO, fx(100.0)).unwrap();
    assert!(!h.front);
    assert!((f(h.t) - 1.5 * 2f64.sqrt()).abs() < 1e-4, "{}", f(h.t));
    assert!((f(h.normal.x) - 1.0).abs() < 1e-4);
    // Along the axis: never crosses the side.
    assert_eq!(c.intersect(&Ray::from_unit(v(0.0, -3.0, 0.0), Vec3::Y), Fx::ZERO, fx(100.0)), None);
    assert!(Cylinder::new(Vec3::ZERO, Vec3::ZERO, fx(1.0)).is_err());
}

#[test]
fn refraction_by_snell() {
    // 45 degrees from air into glass (1.5): sin(phi2) = sin(45) / 1.5 = 0.471405.
    let d = fixel::math::inv_sqrt::normalize(v(1.0, -1.0, 0.0)).unwrap();
    let t = refract(d, Vec3::Y, fx(1.0), fx(1.5)).unwrap();
    let s2 = 0.5f64.sqrt() / 1.5;
    assert!((f(t.x) - s2).abs() < 3.0 * STEP, "{t:?}");
    assert!((f(t.y) + (1.0 - s2 * s2).sqrt()).abs() < 3.0 * STEP, "{t:?}");
    // Either orientation of the normal gives the same direction.
    assert_eq!(refract(d, -Vec3::Y, fx(1.0), fx(1.5)), Some(t));
    // Head-on: straight through.
    assert_eq!(refract(-Vec3::Y, Vec3::Y, fx(1.0), fx(1.5)), Some(-Vec3::Y));
    // Equal media: unchanged.
    let same = refract(d, Vec3::Y, fx(1.33), fx(1.33)).unwrap();
    assert!((same - d).length() <= Fx::from_bits(2));
    // Glass to air: the limiting angle is asin(1 / 1.5) = 41.81 degrees.
    let at = |deg: f64| {
        let r = deg.to_radians();
        Vec3::from_f32(r.sin() as f32, -(r.cos() as f32), 0.0)
    };
    assert!(refract(at(41.0), Vec3::Y, fx(1.5), fx(1.0)).is_some());
    assert!(refract(at(41.7), Vec3::Y, fx(1.5), fx(1.0)).is_some());
    assert_eq!(refract(at(41.9), Vec3::Y, fx(1.5), fx(1.0)), None);
    assert_eq!(refract(at(60.0), Vec3::Y, fx(1.5), fx(1.0)), None);
    // Just below the limit the refracted ray grazes the surface.
    let g = refract(at(41.7), Vec3::Y, fx(1.5), fx(1.0)).unwrap();
    assert!(f(g.x) > 0.99, "{g:?}");
    // Mirror: v' = v - 2 (v . n) n.
    assert_eq!(mirror(d, Vec3::Y), Vec3::new(d.x, -d.y, Fx::ZERO));
}

#[test]
fn schlick_at_0_and_90_degrees() {
    for k0 in [0.04f32, 0.05, 0.8] {
        assert_eq!(schlick(fx(k0), Fx::ONE), fx(k0), "0 degrees: k(0)");
        assert_eq!(schlick(fx(k0), Fx::ZERO), Fx::ONE, "90 degrees: 1");
    }
    // 60 degrees: 0.05 + 0.95 * 0.5^5 = 0.0796875.
    assert!((f(schlick(fx(0.05), fx(0.5))) - 0.0796875).abs() < 2.0 * STEP);
}

#[test]
fn no_self_shadowing_acne() {
    // A lit sphere's own surface points, offset as the tracer offsets them,
    // never see the sphere in the direction of a light in front of them.
    let s = [Primitive::new(Shape::Sphere(Sphere::new(v(10.0, -20.0, 30.0), fx(7.0)).unwrap()), 0)];
    let settings = Settings::default();
    let light = v(40.0, 20.0, 60.0);
    let mut index = BruteForce::new(&s[..]);
    let mut stats = RayStats::default();
    let mut acne = 0;
    let mut rng = Rng::new(9);
    for _ in 0..2000 {
        let Some(dir) =
            fixel::math::inv_sqrt::normalize(Vec3::new(rng.signed_unit(), rng.signed_unit(), rng.signed_unit()))
        else {
            continue;
        };
        let Some(ray) = Ray::new(v(10.0, -20.0, 30.0) + dir * fx(50.0), -dir) else { continue };
        let Some(hit) = index.nearest(&ray, fx(1000.0), &mut stats) else { continue };
        let n = hit.facing();
        let p = hit.point + n * settings.offset(hit.t);
        let (l, len) = fixel::math::inv_sqrt::normalize_and_length(light - p).unwrap();
        if l.dot_wide(n) > 1 << 28 && index.occluded(&Ray::from_unit(p, l), len, &mut stats) {
            acne += 1;
        }
    }
    assert_eq!(acne, 0);
    // Without the offset the same test does find acne (the test can fail).
    let mut raw = 0;
    let mut rng = Rng::new(9);
    for _ in 0..2000 {
        let Some(dir) =
            fixel::math::inv_sqrt::normalize(Vec3::new(rng.signed_unit(), rng.signed_unit(), rng.signed_unit()))
        else {
            continue;
        };
        let Some(ray) = Ray::new(v(10.0, -20.0, 30.0) + dir * fx(50.0), -dir) else { continue };
        let Some(hit) = index.nearest(&ray, fx(1000.0), &mut stats) else { continue };
        let (l, len) = fixel::math::inv_sqrt::normalize_and_length(light - hit.point).unwrap();
        if l.dot_wide(hit.facing()) > 1 << 28 && index.occluded(&Ray::from_unit(hit.point, l), len, &mut stats) {
            raw += 1;
        }
    }
    assert!(raw > 0, "the unoffset points should shadow themselves sometimes");
}

/// Inputs far outside the scene extent (or out of a function's range)
/// give an error or an answer, never an overflow: a huge normal is not a
/// unit vector, a ray from the corner of the 16.16 range misses a unit
/// sphere and cylinder at the origin, large jitter grids and an `Fx::MIN`
/// direction still sample.
#[test]
fn out_of_range_inputs_do_not_overflow() {
    let huge = Vec3::new(Fx::MIN, Fx::MIN, Fx::ZERO);
    assert_eq!(range::check_unit(huge), Err(fixel::Error::OutOfRange));
    assert!(Plane::new(Vec3::ZERO, huge).is_err());
    assert_eq!(range::check_unit(Vec3::new(Fx::MAX, Fx::MAX, Fx::MAX)), Err(fixel::Error::OutOfRange));
    assert_eq!(range::check_unit(Vec3::X), Ok(()));

    let sphere = Sphere::new(Vec3::ZERO, fx(1.0)).unwrap();
    let far = Ray::new(huge, Vec3::X).unwrap();
    assert_eq!(sphere.roots(&far), None);
    assert_eq!(sphere.intersect(&far, Fx::ZERO, Fx::MAX), None);
    let cylinder = Cylinder::new(Vec3::ZERO, Vec3::Y, fx(1.0)).unwrap();
    let far = Ray::new(Vec3::new(Fx::MIN, Fx::ZERO, Fx::MIN), Vec3::X).unwrap();
    assert_eq!(cylinder.intersect(&far, Fx::ZERO, Fx::MAX), None);
    // Towards the shapes from far away (saturated differences): some
    // answer, no panic.
    for origin in [Vec3::new(Fx::MIN, Fx::ZERO, Fx::ZERO), Vec3::new(Fx::MAX, Fx::MAX, Fx::MIN)] {
        for dir in [Vec3::X, -Vec3::X, Vec3::Y, Vec3::Z] {
            let ray = Ray::from_unit(origin, dir);
            let _ = (sphere.roots(&ray), sphere.intersect(&ray, Fx::ZERO, Fx::MAX));
            let _ = cylinder.intersect(&ray, Fx::ZERO, Fx::MAX);
        }
    }

    let mut rng = Rng::new(1);
    for (k, n) in [(39_999, 40_000), (0x8000_0000, u32::MAX), (u32::MAX, 3), (5, 0)] {
        let (s, t) = sampling::jittered(k, k, n, &mut rng);
        assert!((Fx::ZERO..Fx::ONE).contains(&s) && (Fx::ZERO..Fx::ONE).contains(&t), "{k} {n}: {s} {t}");
    }
    let edge = Vec3::new(Fx::MIN, Fx::ZERO, Fx::ZERO);
    let p = sampling::perpendicular(edge);
    assert_eq!(p.dot_wide(Vec3::X), 0, "{p:?}");
    let _ = (sampling::perturb(edge, fx(0.1), &mut rng), sampling::cosine_hemisphere(edge, &mut rng));
}
