//! Particle systems (lecture 15): the integrators against exact solutions,
//! births and deaths in the bounded pool, collisions, and a golden image of
//! a fountain after a fixed number of steps.

mod common;

use common::{check_golden, to_rgba};
use fixel::color::{BlendMode, Rgb888, Rgba8888};
use fixel::effects::particles::*;
use fixel::effects::sprites::SoftDisc;
use fixel::math::{aspect_ratio, fx, Angle, Fx, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{LitColor, TextureShader};
use fixel::target::DepthState;
use fixel::texture::{procedural::bake, MipChain, Sampler, Texture};

fn f(v: Fx) -> f64 {
    v.to_num::<f64>()
}

/// One full turn of dx/dt = -y, dy/dt = x from (1, 0) in `n` steps: the
/// distance from the start (the exact solution returns to it).
fn circle_error(integrator: Integrator, n: u32) -> f64 {
    let field = |x: &[Fx; 2], _t: Fx| [-x[1], x[0]];
    let h = fx((2.0 * std::f64::consts::PI / n as f64) as f32);
    let (mut x, mut t) = ([Fx::ONE, Fx::ZERO], Fx::ZERO);
    for _ in 0..n {
        x = integrator.step(&field, &x, t, h);
        t += h;
    }
    // The step is rounded to 16.16: compare with the exact solution at
    // the time actually reached.
    let (s, c) = f(t).sin_cos();
    ((f(x[0]) - c).powi(2) + (f(x[1]) - s).powi(2)).sqrt()
}

#[test]
fn rk4_beats_euler_on_the_circle() {
    for n in [32, 64, 256] {
        let (e, r) = (circle_error(Integrator::Euler, n), circle_error(Integrator::Rk4, n));
        println!("full turn in {n} steps: Euler error {e:.3e}, RK4 error {r:.3e}");
        // Euler's radius grows by sqrt(1 + h^2) per step: (1 + h^2)^(n/2) - 1.
        let h = 2.0 * std::f64::consts::PI / n as f64;
        let growth = (1.0 + h * h).powf(n as f64 / 2.0) - 1.0;
        assert!(e > growth * 0.9, "Euler {e} vs radius growth {growth}");
        assert!(r < 2e-4, "RK4 {r}");
        assert!(r * 100.0 < e);
    }
}

#[test]
fn rk4_is_exact_for_gravity_and_euler_lags_by_half_g_h_t() {
    // Constant acceleration: x(t) = v0 t + g t^2 / 2 is a polynomial RK4
    // integrates exactly; Euler's position lags by g h t / 2.
    let g = Vec3::from_f32(0.0, -8.0, 0.0);
    let emitter = Emitter::new(Vec3::ZERO, Fx::ZERO);
    let mut systems = [Integrator::Euler, Integrator::Rk4].map(|i| {
        let mut s = ParticleSystem::<1>::new(emitter, i, 1);
        let p = Particle { velocity: Vec3::from_f32(1.0, 4.0, 0.0), lifetime: fx(10.0), ..Particle::default() };
        assert!(s.pool.spawn(p));
        s
    });
    let h = fx(1.0 / 16.0);
    for _ in 0..16 {
        for s in &mut systems {
            s.step(h, &Gravity(g), &[]);
        }
    }
    let [euler, rk4] = systems.map(|s| s.pool[0].position);
    // y(1) = 4 - 4 = 0; Euler: 4 - 8 * (1 - 1/16) / 2 = 0.25.
    assert_eq!(rk4, Vec3::from_f32(1.0, 0.0, 0.0));
    assert_eq!(euler, Vec3::from_f32(1.0, 0.25, 0.0));
}

#[test]
fn births_deaths_and_the_bounded_pool() {
    let emitter = Emitter::new(Vec3::ZERO, fx(10.0)).with_lifetime(fx(0.5), Fx::ZERO);
    let mut s = ParticleSystem::<4>::new(emitter, Integrator::Euler, 3);
    let h = fx(0.125); // 1.25 births per step: 1, 1, 1, 2, ...
    let born: Vec<u32> = (0..4).map(|_| s.step(h, &(), &[]).born).collect();
    assert_eq!(born, [1, 1, 1, 1]); // the fourth step owes 2 but the pool holds 4
    assert_eq!(s.pool.len(), 4);
    assert_eq!(s.pool.refused(), 1);
    // Lifetime 0.5 = 4 steps: the first-born die at the next step.
    let st = s.step(h, &(), &[]);
    assert_eq!(st.died, 1);
    assert!(s.pool.iter().all(Particle::is_alive));
}

#[test]
fn the_ground_bounces_particles() {
    let ground = PlaneCollider::ground(Fx::ZERO, fx(0.5), Fx::ZERO);
    let mut p = Particle {
        position: Vec3::from_f32(0.0, -0.25, 0.0),
        velocity: Vec3::from_f32(1.0, -2.0, 0.0),
        ..Particle::default()
    };
    assert!(ground.collide(&mut p));
    assert_eq!(p.position, Vec3::ZERO);
    assert_eq!(p.velocity, Vec3::from_f32(1.0, 1.0, 0.0));
    assert!(!ground.collide(&mut p));
}

#[test]
fn same_seed_same_particles() {
    let run = |seed| {
        let e = Emitter::new(Vec3::ZERO, fx(60.0)).with_velocity(Vec3::Y, Vec3::from_f32(1.0, 1.0, 1.0));
        let mut s = ParticleSystem::<64>::new(e, Integrator::Rk4, seed);
        for _ in 0..10 {
            s.step(fx(0.05), &(Gravity(Vec3::from_f32(0.0, -9.81, 0.0)), Drag(fx(0.5))), &[]);
        }
        s.pool.to_vec()
    };
    assert_eq!(run(5), run(5));
    assert_ne!(run(5), run(6));
}

const W: u32 = 160;
const H: u32 = 120;

/// The fountain after `steps` steps of 1/30 s, drawn as additive soft
/// sprites over a ground plane.
pub fn fountain(steps: u32) -> Vec<Rgb888> {
    let emitter = Emitter::new(Vec3::ZERO, fx(240.0))
        .with_position(Vec3::from_f32(0.0, 0.05, 0.0), Vec3::from_f32(0.05, 0.0, 0.05))
        .with_velocity(Vec3::from_f32(0.0, 5.0, 0.0), Vec3::from_f32(1.1, 0.5, 1.1))
        .with_lifetime(fx(1.9), fx(0.3))
        .with_size(fx(0.05), fx(0.015))
        .with_color(Rgba8888::new(90, 150, 255, 150), 30);
    let mut sys = ParticleSystem::<512>::new(emitter, Integrator::Euler, 2024);
    let ground = PlaneCollider::ground(Fx::ZERO, fx(0.35), fx(0.2));
    let forces = (Gravity(Vec3::from_f32(0.0, -9.81, 0.0)), Drag(fx(0.2)));
    for _ in 0..steps {
        sys.step(fx(1.0 / 30.0), &forces, &[ground]);
    }
    let mut color = vec![Rgb888::new(8, 10, 24); (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect_ratio(W, H), fx(0.1), fx(50.0)).unwrap();
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 1.3, 3.4), Vec3::from_f32(0.0, 0.75, 0.0), Vec3::Y).unwrap();
    // The ground: a grey square, Gouraud from front to back.
    let g = |x: f32, z: f32, c: f32| (Vec3::from_f32(x, 0.0, z), [fx(c), fx(c), fx(c * 1.2)]);
    let quad = [g(-3.0, 3.0, 0.35), g(3.0, 3.0, 0.35), g(3.0, -3.0, 0.1), g(-3.0, -3.0, 0.1)];
    struct Ground(Mat4);
    impl VertexShader<3> for Ground {
        type Input = (Vec3, [Fx; 3]);
        fn shade(&self, (p, c): &(Vec3, [Fx; 3])) -> ClipVertex<3> {
            ClipVertex::new(self.0.transform_point(*p), *c)
        }
    }
    Pipeline::new(Ground(proj * view), VertexColor::<Rgb888>::new())
        .draw_indexed(&mut fb, &quad, &[0u8, 1, 2, 0, 2, 3], Topology::TriangleList)
        .unwrap();
    let mut disc = [Rgba8888::TRANSPARENT; 16 * 16];
    bake(&SoftDisc, &mut disc, 16, 16).unwrap();
    let sprite = TextureShader::new(MipChain::single(Texture::from_colors(&disc, 16, 16).unwrap()), Sampler::BILINEAR)
        .with_lit(LitColor::Rgba(2));
    let state = RasterState::new().with_depth(DepthState::LESS_READ_ONLY).with_blend(BlendMode::Additive);
    let look = ParticleLook { end_rgb: Some(Rgb888::new(255, 255, 255)), end_alpha: 0, end_scale: fx(1.8) };
    let stats = draw_sprites(&mut fb, &sys.pool, &view, &proj, &look, &sprite, &state).unwrap();
    assert!(stats.fragments > 1000, "{stats:?}");
    println!("fountain after {steps} steps: {} particles, {} fragments", sys.pool.len(), stats.fragments);
    color
}

#[test]
fn fountain_golden() {
    let color = fountain(45);
    check_golden("effects_particles_fountain", W, H, &to_rgba(&color));
}

#[test]
fn points_and_streaks_through_the_pipeline() {
    // Orthographic-ish: clip = world for an identity MVP on a 16 x 16 target.
    let mvp = Mat4::IDENTITY;
    let look = ParticleLook { end_rgb: None, end_alpha: 255, end_scale: Fx::ONE };
    let p = |x: f32, y: f32, vx: f32| Particle {
        position: Vec3::from_f32(x, y, 0.0),
        velocity: Vec3::from_f32(vx, 0.0, 0.0),
        lifetime: Fx::ONE,
        color: Rgba8888::new(255, 255, 255, 255),
        ..Particle::default()
    };
    let particles = [p(-0.5, 0.5, 0.0), p(0.5, -0.5, 1.0)];
    let mut px = [Rgb888::new(0, 0, 0); 256];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 16, 16).unwrap());
    let st = draw_points(&mut fb, &particles, &mvp, &look, 2, &RasterState::new()).unwrap();
    assert_eq!(st.fragments, 8); // two 2 x 2 points
    assert_eq!(px.iter().filter(|c| c.r() == 255).count(), 8);
    // A streak of the second particle over half a time unit: from x = 0 to
    // 0.5 in NDC, 4 pixels long plus the end pixel, fading in.
    let mut px = [Rgb888::new(0, 0, 0); 256];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 16, 16).unwrap());
    let state = RasterState::new().with_blend(BlendMode::Over);
    let st = draw_streaks(&mut fb, &particles[1..], &mvp, &look, fx(0.5), &state).unwrap();
    assert_eq!(st.fragments, 5);
    let row: Vec<u8> = px[12 * 16..13 * 16].iter().map(|c| c.r()).collect();
    // Alpha 0, 1/4, 1/2, 3/4, 1 over black, from the tail to the head.
    assert_eq!(&row[8..13], &[0, 64, 128, 191, 255], "{row:?}");
    assert!(row[..8].iter().chain(&row[13..]).all(|&r| r == 0));
}
