//! Invariants of the effects, for any input: no panic, flat images stay
//! flat, particles stay on the free side of their colliders.

mod common;

use fixel::color::Rgb888;
use fixel::effects::depth_of_field::{CircleOfConfusion, DepthOfField};
use fixel::effects::motion_blur::{blur_along_velocity, tile_max_len, Velocity, VelocityBlur};
use fixel::effects::npr::{depth_value, ink_edges, EdgeOperator};
use fixel::effects::particles::*;
use fixel::math::{Fx, Vec3};
use fixel::prelude::*;
use fixel::target::Surface;
use proptest::prelude::*;

const W: u32 = 16;
const H: u32 = 12;
const N: usize = (W * H) as usize;

fn fxs(range: core::ops::Range<i32>) -> impl Strategy<Value = Fx> {
    range.prop_map(Fx::from_bits)
}

proptest! {
    #![proptest_config(common::cases(48))]

    #[test]
    fn flat_images_stay_flat(
        depth in proptest::collection::vec(any::<u16>(), N),
        vel in proptest::collection::vec((any::<i16>(), any::<i16>()), N),
        focus in 1i32..29,
        blur in 0i32..40,
        c in any::<(u8, u8, u8)>(),
    ) {
        let flat = Rgb888::new(c.0, c.1, c.2);
        let (mut color, mut d) = (vec![flat; N], depth.clone());
        let mut out = vec![Rgb888::BLACK; N];
        let coc = CircleOfConfusion::new(Fx::from_num(0.5), Fx::from_num(30), Fx::from_num(focus), Fx::from_num(blur)).unwrap();
        let mut tiles = vec![0u16; DepthOfField::tile_len(W, H)];
        DepthOfField::new(coc).apply(
            &ColorBuffer::new(&mut color, W, H).unwrap(),
            &DepthBuffer::new(&mut d, W, H).unwrap(),
            &mut tiles,
            &mut ColorBuffer::new(&mut out, W, H).unwrap(),
        ).unwrap();
        prop_assert!(out.iter().all(|&p| p == flat));
        let mut v: Vec<Velocity> = vel.iter().map(|&(x, y)| Velocity { x, y }).collect();
        let mut vt = vec![Velocity::ZERO; tile_max_len(W, H)];
        blur_along_velocity(
            &ColorBuffer::new(&mut color, W, H).unwrap(),
            &DepthBuffer::new(&mut d, W, H).unwrap(),
            &Surface::new(&mut v, W, H).unwrap(),
            &mut vt,
            &mut ColorBuffer::new(&mut out, W, H).unwrap(),
            &VelocityBlur::default(),
        ).unwrap();
        prop_assert!(out.iter().all(|&p| p == flat));
        // Edges of any depth image never panic; a constant one has none.
        let mut constant = vec![depth[0]; N];
        let db = DepthBuffer::new(&mut d, W, H).unwrap();
        let mut cb = ColorBuffer::new(&mut out, W, H).unwrap();
        ink_edges(&db, depth_value, EdgeOperator::Sobel, 0, &mut cb, Rgb888::WHITE);
        let db = DepthBuffer::new(&mut constant, W, H).unwrap();
        prop_assert_eq!(ink_edges(&db, depth_value, EdgeOperator::Laplace, 0, &mut cb, Rgb888::WHITE), 0);
    }

    #[test]
    fn particles_never_panic_and_stay_above_the_ground(
        g in (fxs(-1 << 24..1 << 24), fxs(-1 << 24..1 << 24), fxs(-1 << 24..1 << 24)),
        v in (fxs(-1 << 28..1 << 28), fxs(-1 << 28..1 << 28)),
        h in fxs(0..1 << 18),
        rk4 in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let e = Emitter::new(Vec3::ZERO, Fx::from_num(200))
            .with_velocity(Vec3::new(v.0, v.1, Fx::ZERO), Vec3::new(v.1, v.0, v.0))
            .with_lifetime(Fx::from_num(3), Fx::ONE);
        let mut s = ParticleSystem::<32>::new(e, if rk4 { Integrator::Rk4 } else { Integrator::Euler }, seed);
        let ground = PlaneCollider::ground(Fx::ZERO, Fx::from_num(0.5), Fx::ZERO);
        for _ in 0..8 {
            s.step(h, &(Gravity(Vec3::new(g.0, g.1, g.2)), Drag(Fx::ONE)), &[ground]);
            prop_assert!(s.pool.iter().all(|p| p.position.y >= Fx::ZERO));
        }
    }
}
