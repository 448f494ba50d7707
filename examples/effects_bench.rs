//! Time per frame of each effect on a 320 x 240 frame (release build on
//! the host), and the memory each needs, as the effects module documents.
//!
//! `cargo run --release --example effects_bench`

#[path = "../tests/effects_scenes/mod.rs"]
mod effects_scenes;

use effects_scenes::{checker, cube, lens, lights, lit_mesh, Frame};
use fixel::color::{Rgb888, Rgba8888};
use fixel::effects::billboard::{draw_quad, quad_corners, quad_vertices, spherical};
use fixel::effects::depth_of_field::{CircleOfConfusion, DepthOfField};
use fixel::effects::lens_flare::{FlareElement, LensFlare};
use fixel::effects::motion_blur::*;
use fixel::effects::npr::*;
use fixel::effects::particles::*;
use fixel::effects::sprites::SoftDisc;
use fixel::math::{fx, Angle, Fx, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{LitColor, Shading, TextureShader};
use fixel::target::{DepthFunc, DepthState, PolygonOffset, Surface};
use fixel::texture::{procedural::bake, MipChain, Sampler, Texture};
use std::time::Instant;

const W: u32 = 320;
const H: u32 = 240;

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(|a, b| a.total_cmp(b));
    t[runs / 2]
}

fn main() {
    let (proj, lights, mesh) = (lens(W, H), lights(), cube());
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 0.5, 6.0), Vec3::ZERO, Vec3::Y).unwrap();
    let model = |t: f32| {
        Mat4::from_translation(Vec3::from_f32(-0.8 + 1.6 * t, 0.0, 0.0))
            * Mat4::from_rotation_y(Angle::from_degrees(fx(20.0 + 40.0 * t)))
            * Mat4::from_scale(Vec3::from_f32(0.6, 0.6, 0.6))
    };
    let render = |frame: &mut Frame, t: f32| {
        let mut fb = frame.fb();
        fb.clear(Rgb888::new(20, 24, 32));
        checker(&mut fb, &(proj * view), -2.0, -2.0, 4.0, 8, 5, false);
        lit_mesh(&mut fb, (&mesh.0, &mesh.1), model(t), view, proj, &lights, [0.9, 0.35, 0.2], Shading::Gouraud);
    };
    let mut frame = Frame::new(W, H);
    let base = median_ms(21, || render(&mut frame, 0.5));
    println!("scene (checker wall + lit cube) {base:.3} ms per frame at {W} x {H}");
    let px = (W * H) as usize;

    // Depth of field on the same frame, focused on the cube (distance 6).
    let dof = DepthOfField::new(CircleOfConfusion::new(fx(0.5), fx(30.0), fx(6.0), fx(12.0)).unwrap());
    let mut tiles = vec![0u16; DepthOfField::tile_len(W, H)];
    let mut out = vec![Rgb888::BLACK; px];
    let t = median_ms(11, || {
        dof.apply(
            &ColorBuffer::new(&mut frame.color, W, H).unwrap(),
            &DepthBuffer::new(&mut frame.depth, W, H).unwrap(),
            &mut tiles,
            &mut ColorBuffer::new(&mut out, W, H).unwrap(),
        )
        .unwrap()
    });
    println!(
        "depth of field (K = 12 px, radius <= 8): {t:.3} ms; memory: output {} KiB + tiles {} B",
        px * 3 / 1024,
        tiles.len() * 2
    );
    let small = DepthOfField { max_radius: 4, ..dof };
    let t4 = median_ms(11, || {
        small
            .apply(
                &ColorBuffer::new(&mut frame.color, W, H).unwrap(),
                &DepthBuffer::new(&mut frame.depth, W, H).unwrap(),
                &mut tiles,
                &mut ColorBuffer::new(&mut out, W, H).unwrap(),
            )
            .unwrap()
    });
    println!("depth of field (K = 12 px, radius <= 4): {t4:.3} ms");

    // Motion blur, continuous: the velocity pass and the blur.
    let mut vel = vec![Velocity::ZERO; px];
    let mut vtiles = vec![Velocity::ZERO; tile_max_len(W, H)];
    let tv = median_ms(21, || {
        vel.fill(Velocity::ZERO);
        let vb = Surface::new(&mut vel, W, H).unwrap();
        let mut fb = Framebuffer::new(vb, DepthBuffer::new(&mut frame.depth, W, H).unwrap()).unwrap();
        let rect = fb.color.rect();
        Pipeline::new(
            VelocityVertex::new(proj * view * model(0.5), proj * view * model(-0.5)),
            VelocityFragment { viewport: rect },
        )
        .with_state(
            RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::new(DepthFunc::LessEqual, false)),
        )
        .draw_indexed(&mut fb, &mesh.0, &mesh.1, Topology::TriangleList)
        .unwrap();
    });
    let tb = median_ms(11, || {
        blur_along_velocity(
            &ColorBuffer::new(&mut frame.color, W, H).unwrap(),
            &DepthBuffer::new(&mut frame.depth, W, H).unwrap(),
            &Surface::new(&mut vel, W, H).unwrap(),
            &mut vtiles,
            &mut ColorBuffer::new(&mut out, W, H).unwrap(),
            &VelocityBlur::default(),
        )
        .unwrap()
    });
    println!(
        "motion blur, continuous: velocity pass {tv:.3} ms + blur (8 samples) {tb:.3} ms; memory: velocity {} KiB + output {} KiB + tiles {} B",
        px * 4 / 1024,
        px * 3 / 1024,
        vtiles.len() * 4
    );

    // Motion blur, discrete: 8 sub-frames accumulated.
    let mut sums = vec![[0u16; 3]; px];
    let ta = median_ms(5, || {
        let mut acc = Accumulator::new(&mut sums, W, H).unwrap();
        for k in 0..8 {
            render(&mut frame, (k as f32 + 0.5) / 8.0);
            acc.add(&ColorBuffer::new(&mut frame.color, W, H).unwrap(), 32).unwrap();
        }
        acc.resolve(&mut ColorBuffer::new(&mut out, W, H).unwrap()).unwrap();
    });
    println!(
        "motion blur, discrete (8 sub-frames incl. their rendering): {ta:.3} ms, of which accumulate + resolve {:.3} ms; memory: accumulator {} KiB",
        ta - 8.0 * base,
        px * 6 / 1024
    );

    // Image-space edges (Sobel and Laplace on depth) and object-space lines.
    render(&mut frame, 0.5);
    let te = median_ms(11, || {
        let depth = DepthBuffer::new(&mut frame.depth, W, H).unwrap();
        let mut color = ColorBuffer::new(&mut out, W, H).unwrap();
        ink_edges(&depth, depth_value, EdgeOperator::Sobel, 6000, &mut color, Rgb888::BLACK);
    });
    let tl = median_ms(11, || {
        let depth = DepthBuffer::new(&mut frame.depth, W, H).unwrap();
        let mut color = ColorBuffer::new(&mut out, W, H).unwrap();
        ink_edges(&depth, depth_value, EdgeOperator::Laplace, 6000, &mut color, Rgb888::BLACK);
    });
    println!("NPR image edges: Sobel on depth {te:.3} ms, Laplace on depth {tl:.3} ms; memory: none");
    let m = fixel::geometry::primitives::cube::mesh();
    let (mut scratch, mut edges) = (vec![HalfEdge::default(); 36], vec![MeshEdge::default(); 36]);
    let tb = median_ms(101, || {
        EdgeTable::build(&m, fx(0.5), &mut scratch, &mut edges).unwrap();
    });
    let table = EdgeTable::build(&m, fx(0.5), &mut scratch, &mut edges).unwrap();
    let eye = model(0.5).try_inverse().unwrap().transform_point3(Vec3::from_f32(0.0, 0.5, 6.0));
    let tf = median_ms(101, || {
        let mut fb = frame.fb();
        draw_feature_lines(
            &mut fb,
            &m,
            &table,
            FeatureKinds::ALL,
            &(proj * view * model(0.5)),
            eye,
            SolidColor(Rgb888::BLACK),
            &RasterState::new()
                .with_depth(DepthState::new(DepthFunc::LessEqual, false))
                .with_polygon_offset(PolygonOffset::new(fx(-1.0), fx(-4.0))),
        )
        .unwrap();
    });
    println!(
        "NPR feature lines (cube): build {:.4} ms, draw {tf:.4} ms; memory: {} + {} B per triangle",
        tb,
        3 * 32,
        3 * 20
    );

    // Lens flare: 4 elements of a 32 x 32 soft disc.
    let mut disc = vec![Rgba8888::TRANSPARENT; 32 * 32];
    bake(&SoftDisc, &mut disc, 32, 32).unwrap();
    let sprite = TextureShader::new(MipChain::single(Texture::from_colors(&disc, 32, 32).unwrap()), Sampler::BILINEAR)
        .with_lit(LitColor::Rgba(2));
    let e =
        |t: f32, s: f32| FlareElement { t: fx(t), size: fx(s), color: Rgba8888::new(255, 230, 200, 120), sprite: 0 };
    let elements = [e(0.0, 0.2), e(0.5, 0.05), e(1.2, 0.08), e(1.8, 0.12)];
    let flare = LensFlare::new(&elements);
    let light = Vec3::from_f32(-2.0, 1.2, -1.0);
    let tfl = median_ms(21, || {
        let (v, s) = flare.draw(&mut frame.fb(), &(proj * view), light, core::slice::from_ref(&sprite)).unwrap();
        assert!(v > Fx::ZERO && s.fragments > 0);
    });
    println!("lens flare (4 elements): {tfl:.3} ms; memory: 4 KiB per 32 x 32 sprite");

    // Billboards: 1000 view-facing quads.
    let tq = median_ms(11, || {
        let mut fb = frame.fb();
        let state =
            RasterState::new().with_depth(DepthState::LESS_READ_ONLY).with_blend(fixel::color::BlendMode::Additive);
        for k in 0..1000 {
            let p = Vec3::new(fx((k % 40) as f32 * 0.2 - 4.0), fx((k / 40) as f32 * 0.12 - 1.5), fx(-1.0));
            let mv = view * Mat4::from_translation(p) * Mat4::from_scale(Vec3::from_f32(0.05, 0.05, 0.05));
            let v = quad_vertices(quad_corners(&proj, &spherical(&mv)), [Fx::ONE; 4]);
            draw_quad(&mut fb, &state, &sprite, &v).unwrap();
        }
    });
    println!("billboards: 1000 textured quads {tq:.3} ms; memory: none");

    // Particles: 1000 particles, RK4 vs Euler step, sprites.
    let em = Emitter::new(Vec3::ZERO, fx(30000.0))
        .with_velocity(Vec3::from_f32(0.0, 4.0, 0.0), Vec3::from_f32(1.0, 1.0, 1.0))
        .with_lifetime(fx(100.0), Fx::ZERO);
    for integrator in [Integrator::Euler, Integrator::Rk4] {
        let mut sys = ParticleSystem::<1000>::new(em, integrator, 1);
        sys.step(fx(0.04), &(), &[]);
        sys.emitter.rate = Fx::ZERO;
        let g = (Gravity(Vec3::from_f32(0.0, -9.81, 0.0)), Drag(fx(0.3)));
        let ground = [PlaneCollider::ground(fx(-1.0), fx(0.5), fx(0.1))];
        let ts = median_ms(101, || {
            sys.step(fx(1.0 / 60.0), &g, &ground);
        });
        println!(
            "particles: step of {} particles ({integrator:?}, gravity + drag + ground) {ts:.4} ms",
            sys.pool.len()
        );
        if integrator == Integrator::Rk4 {
            let look = ParticleLook::FADE_OUT;
            let state =
                RasterState::new().with_depth(DepthState::LESS_READ_ONLY).with_blend(fixel::color::BlendMode::Additive);
            let td = median_ms(11, || {
                draw_sprites(&mut frame.fb(), &sys.pool, &view, &proj, &look, &sprite, &state).unwrap();
            });
            let tp = median_ms(11, || {
                draw_points(&mut frame.fb(), &sys.pool, &(proj * view), &look, 1, &state).unwrap();
            });
            let tsort = median_ms(11, || sort_back_to_front(&mut sys.pool, &view));
            println!("particles: draw 1000 as sprites {td:.3} ms, as points {tp:.3} ms, sort {tsort:.3} ms; memory {} B per particle", core::mem::size_of::<Particle>());
        }
    }
}
