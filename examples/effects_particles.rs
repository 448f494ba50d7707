//! Particle systems in the simulator (lecture 15): a fountain (additive
//! sprites, bouncing on the ground), a fire with smoke (additive flames,
//! smoke sorted back to front and blended "over") and snow (points in a
//! swirling wind field with drag), all fixed point with seeded random
//! numbers. Headless, it writes a PNG sequence of the simulator display to
//! `target/example-frames/effects_particles-NNN.png` (or the folder given)
//! and prints the time per frame spent simulating and drawing.
//!
//! `cargo run --release --example effects_particles`

use embedded_graphics::pixelcolor::Rgb565;
use embedded_graphics::prelude::*;
use embedded_graphics_simulator::{OutputSettingsBuilder, SimulatorDisplay};
use fixel::color::{BlendMode, Rgb888, Rgba8888};
use fixel::effects::particles::*;
use fixel::effects::sprites::SoftDisc;
use fixel::math::{aspect_ratio, fx, Angle, Fx, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{LitColor, TextureShader};
use fixel::target::DepthState;
use fixel::texture::{procedural::bake, MipChain, Sampler, Texture};
use std::time::{Duration, Instant};

const W: u32 = 320;
const H: u32 = 240;
const FRAMES: u32 = 90;
const EVERY: u32 = 6;

struct Ground(Mat4);

impl VertexShader<3> for Ground {
    type Input = (Vec3, [Fx; 3]);
    fn shade(&self, (p, c): &(Vec3, [Fx; 3])) -> ClipVertex<3> {
        ClipVertex::new(self.0.transform_point(*p), *c)
    }
}

fn main() {
    let dir = std::env::args()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/example-frames"));
    std::fs::create_dir_all(&dir).expect("output folder");
    let h = fx(1.0 / 30.0);
    let gravity = Gravity(Vec3::from_f32(0.0, -9.81, 0.0));
    let ground = PlaneCollider::ground(Fx::ZERO, fx(0.35), fx(0.2));

    let mut fountain = ParticleSystem::<600>::new(
        Emitter::new(Vec3::from_f32(0.6, 0.05, 0.0), fx(260.0))
            .with_velocity(Vec3::from_f32(0.0, 5.0, 0.0), Vec3::from_f32(0.9, 0.5, 0.9))
            .with_lifetime(fx(1.9), fx(0.3))
            .with_size(fx(0.05), fx(0.015))
            .with_color(Rgba8888::new(90, 150, 255, 150), 30),
        Integrator::Euler,
        1,
    );
    let mut fire = ParticleSystem::<400>::new(
        Emitter::new(Vec3::from_f32(-1.4, 0.05, 0.3), fx(300.0))
            .with_position(Vec3::from_f32(-1.4, 0.05, 0.3), Vec3::from_f32(0.2, 0.02, 0.2))
            .with_velocity(Vec3::from_f32(0.0, 1.4, 0.0), Vec3::from_f32(0.25, 0.5, 0.25))
            .with_lifetime(fx(0.8), fx(0.3))
            .with_size(fx(0.09), fx(0.03))
            .with_color(Rgba8888::new(255, 190, 60, 200), 25),
        Integrator::Rk4,
        2,
    );
    let mut smoke = ParticleSystem::<300>::new(
        Emitter::new(Vec3::from_f32(-1.4, 0.9, 0.3), fx(40.0))
            .with_position(Vec3::from_f32(-1.4, 0.9, 0.3), Vec3::from_f32(0.15, 0.1, 0.15))
            .with_velocity(Vec3::from_f32(0.15, 0.6, 0.0), Vec3::from_f32(0.15, 0.15, 0.15))
            .with_lifetime(fx(3.0), fx(0.5))
            .with_size(fx(0.12), fx(0.03))
            .with_color(Rgba8888::new(70, 70, 75, 110), 10),
        Integrator::Euler,
        3,
    );
    let mut snow = ParticleSystem::<800>::new(
        Emitter::new(Vec3::from_f32(0.0, 3.2, -1.0), fx(120.0))
            .with_position(Vec3::from_f32(0.0, 3.2, -1.0), Vec3::from_f32(4.0, 0.1, 2.5))
            .with_velocity(Vec3::from_f32(0.0, -0.6, 0.0), Vec3::from_f32(0.1, 0.1, 0.1))
            .with_lifetime(fx(6.0), Fx::ZERO)
            .with_color(Rgba8888::new(235, 240, 255, 230), 10),
        Integrator::Rk4,
        4,
    );
    // Snow: a slow swirl about the vertical axis plus drag towards still air.
    let swirl = Field(|p: Vec3, _t: Fx| Vec3::new(-p.z * fx(0.6), Fx::ZERO, p.x * fx(0.6)));
    let snow_forces = (Gravity(Vec3::from_f32(0.0, -0.5, 0.0)), Drag(fx(0.8)), swirl);
    let smoke_forces = (Gravity(Vec3::from_f32(0.0, 0.3, 0.0)), Drag(fx(0.4)));

    let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(55.0)), aspect_ratio(W, H), fx(0.1), fx(50.0))
        .expect("projection");
    let view =
        Mat4::try_look_at_rh(Vec3::from_f32(0.0, 1.6, 4.6), Vec3::from_f32(-0.2, 1.0, 0.0), Vec3::Y).expect("view");
    let mut disc = [Rgba8888::TRANSPARENT; 16 * 16];
    bake(&SoftDisc, &mut disc, 16, 16).expect("sprite");
    let sprite =
        TextureShader::new(MipChain::single(Texture::from_colors(&disc, 16, 16).expect("texture")), Sampler::BILINEAR)
            .with_lit(LitColor::Rgba(2));
    let additive = RasterState::new().with_depth(DepthState::LESS_READ_ONLY).with_blend(BlendMode::Additive);
    let over = RasterState::new().with_depth(DepthState::LESS_READ_ONLY).with_blend(BlendMode::Over);
    let fountain_look = ParticleLook { end_rgb: Some(Rgb888::new(255, 255, 255)), end_alpha: 0, end_scale: fx(1.8) };
    let fire_look = ParticleLook { end_rgb: Some(Rgb888::new(200, 30, 0)), end_alpha: 0, end_scale: fx(0.4) };
    let smoke_look = ParticleLook { end_rgb: None, end_alpha: 0, end_scale: fx(3.0) };

    let mut color = vec![Rgb565::BLACK; (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut display = SimulatorDisplay::<Rgb565>::new(Size::new(W, H));
    let settings = OutputSettingsBuilder::new().scale(1).build();
    let g = |x: f32, z: f32, c: f32| (Vec3::from_f32(x, 0.0, z), [fx(c * 0.8), fx(c), fx(c * 0.7)]);
    let quad = [g(-4.0, 3.0, 0.3), g(4.0, 3.0, 0.3), g(4.0, -4.0, 0.08), g(-4.0, -4.0, 0.08)];
    let (mut sim, mut draw) = (Duration::ZERO, Duration::ZERO);
    let mut particles = 0usize;
    for frame in 0..FRAMES {
        let t = Instant::now();
        fountain.step(h, &gravity, &[ground]);
        fire.step(h, &(Gravity(Vec3::from_f32(0.0, 1.5, 0.0)), Drag(fx(1.0))), &[]);
        smoke.step(h, &smoke_forces, &[]);
        snow.step(h, &snow_forces, &[ground]);
        sort_back_to_front(&mut smoke.pool, &view);
        sim += t.elapsed();
        particles += fountain.pool.len() + fire.pool.len() + smoke.pool.len() + snow.pool.len();

        let t = Instant::now();
        let mut fb = Framebuffer::new(
            ColorBuffer::new(&mut color, W, H).expect("colour"),
            DepthBuffer::new(&mut depth, W, H).expect("depth"),
        )
        .expect("framebuffer");
        fb.clear(Rgb565::new(2, 4, 8));
        Pipeline::new(Ground(proj * view), VertexColor::<Rgb565>::new())
            .draw_indexed(&mut fb, &quad, &[0u8, 1, 2, 0, 2, 3], Topology::TriangleList)
            .expect("ground");
        draw_sprites(&mut fb, &smoke.pool, &view, &proj, &smoke_look, &sprite, &over).expect("smoke");
        draw_sprites(&mut fb, &fire.pool, &view, &proj, &fire_look, &sprite, &additive).expect("fire");
        draw_sprites(&mut fb, &fountain.pool, &view, &proj, &fountain_look, &sprite, &additive).expect("fountain");
        draw_points(&mut fb, &snow.pool, &(proj * view), &ParticleLook::FADE_OUT, 2, &additive).expect("snow");
        draw += t.elapsed();

        if frame % EVERY == EVERY - 1 {
            let Ok(()) = fb.color.present(&mut display);
            let path = dir.join(format!("effects_particles-{:03}.png", frame + 1));
            display.to_rgb_output_image(&settings).save_png(&path).expect("write the PNG");
            println!("{}", path.display());
        }
    }
    let per = |d: Duration| d.as_secs_f64() * 1e3 / FRAMES as f64;
    println!(
        "{FRAMES} frames, {:.0} live particles on average: simulate {:.3} ms, draw {:.3} ms per frame ({W} x {H})",
        particles as f64 / FRAMES as f64,
        per(sim),
        per(draw)
    );
}
