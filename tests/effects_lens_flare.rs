//! Lens flare (lecture 15): textured, additively blended elements on the
//! line from the light through the image centre, drawn only when the light
//! is on screen and not hidden in the depth buffer.

mod common;
mod effects_scenes;

use common::{check_golden, to_rgba};
use effects_scenes::{checker, cube, lens, lights, lit_mesh, Frame, H, W};
use fixel::color::{Rgb888, Rgba8888};
use fixel::effects::lens_flare::{project_light, FlareElement, LensFlare};
use fixel::effects::sprites::{Hexagon, Ring, SoftDisc, Star};
use fixel::math::{fx, Angle, Fx, Mat4, Vec3};
use fixel::shaders::{LitColor, Shading, TextureShader};
use fixel::texture::procedural::{bake, Procedural};
use fixel::texture::{MipChain, Sampler, Texture, Typed};

const S: u32 = 32;

fn baked(p: &dyn Procedural) -> Vec<Rgba8888> {
    let mut t = vec![Rgba8888::TRANSPARENT; (S * S) as usize];
    bake(p, &mut t, S, S).unwrap();
    t
}

fn view() -> Mat4 {
    Mat4::try_look_at_rh(Vec3::from_f32(0.0, 0.8, 6.0), Vec3::from_f32(0.0, 0.4, 0.0), Vec3::Y).unwrap()
}

fn scene(frame: &mut Frame) {
    let (proj, view, lights, mesh) = (lens(W, H), view(), lights(), cube());
    let mut fb = frame.fb();
    fb.clear(Rgb888::new(10, 14, 36));
    checker(&mut fb, &(proj * view), 3.0, -1.0, 5.0, 10, 12, true);
    let model = Mat4::from_rotation_y(Angle::from_degrees(fx(30.0))) * Mat4::from_scale(Vec3::from_f32(0.7, 0.7, 0.7));
    lit_mesh(&mut fb, (&mesh.0, &mesh.1), model, view, proj, &lights, [0.3, 0.6, 0.9], Shading::Gouraud);
}

fn elements() -> [FlareElement; 7] {
    let e = |t: f32, size: f32, c: [u8; 4], sprite| FlareElement {
        t: fx(t),
        size: fx(size),
        color: Rgba8888::new(c[0], c[1], c[2], c[3]),
        sprite,
    };
    [
        e(0.0, 0.22, [255, 240, 200, 255], 0),
        e(0.0, 0.07, [255, 255, 255, 255], 3),
        e(0.45, 0.05, [120, 255, 160, 120], 2),
        e(0.8, 0.09, [120, 160, 255, 110], 2),
        e(1.25, 0.04, [255, 200, 120, 160], 3),
        e(1.6, 0.13, [255, 120, 200, 90], 1),
        e(2.0, 0.07, [160, 200, 255, 110], 2),
    ]
}

struct Sprites {
    texels: Vec<Vec<Rgba8888>>,
}

impl Sprites {
    fn new() -> Self {
        let texels = vec![
            baked(&Star { rays: 6 }),
            baked(&Ring { radius: fx(0.8), width: fx(0.15) }),
            baked(&Hexagon { opacity: fx(0.6), edge: fx(0.1) }),
            baked(&SoftDisc),
        ];
        Self { texels }
    }

    fn shaders(&self) -> Vec<TextureShader<'_, Typed<Rgba8888>>> {
        self.texels
            .iter()
            .map(|t| {
                TextureShader::new(MipChain::single(Texture::from_colors(t, S, S).unwrap()), Sampler::BILINEAR)
                    .with_lit(LitColor::Rgba(2))
            })
            .collect()
    }
}

#[test]
fn flare_golden_and_visibility() {
    let sprites = Sprites::new();
    let shaders = sprites.shaders();
    let elements = elements();
    let flare = LensFlare::new(&elements);
    let vp = lens(W, H) * view();
    let mut frame = Frame::new(W, H);
    scene(&mut frame);
    let light = Vec3::from_f32(-3.5, 3.2, -8.0);
    let (visibility, stats) = flare.draw(&mut frame.fb(), &vp, light, &shaders).unwrap();
    assert_eq!(visibility, Fx::ONE);
    assert!(stats.fragments > 2000, "{stats:?}");
    check_golden("effects_lens_flare", W, H, &to_rgba(&frame.color));

    // Behind the cube: hidden, nothing drawn, the frame unchanged.
    let mut hidden = Frame::new(W, H);
    scene(&mut hidden);
    let before = hidden.color.clone();
    let behind = Vec3::from_f32(0.0, 0.4, -5.0);
    let (v, stats) = flare.draw(&mut hidden.fb(), &vp, behind, &shaders).unwrap();
    assert_eq!((v, stats.fragments), (Fx::ZERO, 0));
    assert_eq!(hidden.color, before);

    // Off screen (or behind the camera): no flare.
    let rect = fixel::target::PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    assert!(project_light(&vp, Vec3::from_f32(30.0, 0.0, -5.0), rect).is_none());
    assert!(project_light(&vp, Vec3::from_f32(0.0, 0.0, 9.0), rect).is_none());
    let (v, stats) = flare.draw(&mut hidden.fb(), &vp, Vec3::from_f32(30.0, 0.0, -5.0), &shaders).unwrap();
    assert_eq!((v, stats.fragments), (Fx::ZERO, 0));
}

#[test]
fn partly_hidden_light_fades() {
    // A light just at the cube's silhouette: some of the 5 x 5 samples are
    // hidden, the visibility is a fraction.
    let sprites = Sprites::new();
    let shaders = sprites.shaders();
    let elements = elements();
    let flare = LensFlare::new(&elements);
    let vp = lens(W, H) * view();
    let rect = fixel::target::PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let mut frame = Frame::new(W, H);
    scene(&mut frame);
    // Walk a light along a row behind the cube until it is partly visible.
    let mut fractions = Vec::new();
    for i in 0..40 {
        let light = Vec3::from_f32(-0.05 * i as f32, 0.3, -5.0);
        if project_light(&vp, light, rect).is_some() {
            let (v, _) = flare.draw(&mut frame.fb(), &vp, light, &shaders).unwrap();
            fractions.push(v);
            scene(&mut frame);
        }
    }
    assert_eq!(fractions[0], Fx::ZERO);
    assert_eq!(*fractions.last().unwrap(), Fx::ONE);
    assert!(fractions.iter().any(|&v| v > Fx::ZERO && v < Fx::ONE), "{fractions:?}");
}
