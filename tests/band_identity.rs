//! Banded rendering equals full-frame rendering, byte for byte: random
//! scenes (several draws with their own shader and state, triangles
//! crossing the clip planes, culling, depth functions, flat and perspective
//! varyings, scissors) at band heights 1, 7, 16 and 240, from the display
//! list and by redrawing per band.

use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
use fixel::fragment::{Fragment, FragmentShader};
use fixel::prelude::*;
use proptest::prelude::*;

const W: u32 = 320;
const H: u32 = 240;
const BG: Rgb565 = Rgb565::new(4, 8, 4);

/// Two kinds of shader in one list, as an enum.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shader {
    Solid(Rgb565),
    Gouraud,
    /// Colours by facing (checks that bands keep it).
    Facing,
}

impl FragmentShader<3> for Shader {
    type Color = Rgb565;
    fn shade(&self, f: &Fragment<'_, 3>) -> Option<Rgb565> {
        match self {
            Shader::Solid(c) => Some(*c),
            Shader::Gouraud => VertexColor::<Rgb565>::new().shade(f),
            Shader::Facing => Some(if f.front_facing { Rgb565::CYAN } else { Rgb565::MAGENTA }),
        }
    }
}

#[derive(Clone, Debug)]
struct Draw {
    shader: Shader,
    state: RasterState,
    /// A viewport other than the frame, if any.
    viewport: Option<PixelRect>,
    vertices: Vec<ClipVertex<3>>,
}

fn vertex() -> impl Strategy<Value = ClipVertex<3>> {
    // w mostly in front of the eye, sometimes behind it (near-plane clipping).
    (
        -1.6f32..1.6,
        -1.6f32..1.6,
        -1.3f32..1.3,
        prop_oneof![8 => 0.3f32..3.0, 1 => -1.0f32..0.3],
        [0f32..1.0, 0f32..1.0, 0f32..1.0],
    )
        .prop_map(|(x, y, z, w, c)| {
            ClipVertex::from_vec4(Vec4::from_f32(x * w.abs(), y * w.abs(), z * w.abs(), w), c.map(fx))
        })
}

fn state() -> impl Strategy<Value = RasterState> {
    let cull = prop_oneof![Just(CullMode::None), Just(CullMode::Back), Just(CullMode::Front)];
    let func = prop_oneof![
        Just(DepthFunc::Less),
        Just(DepthFunc::LessEqual),
        Just(DepthFunc::Greater),
        Just(DepthFunc::Always)
    ];
    let interp = prop_oneof![Just(Interpolation::Perspective), Just(Interpolation::Linear), Just(Interpolation::Flat)];
    let scissor = prop_oneof![3 => Just(None), 1 => (0i32..300, 0i32..220, 1u32..200, 1u32..200)
        .prop_map(|(x, y, w, h)| Some(PixelRect::from_origin_size(x, y, w, h).unwrap()))];
    (cull, func, any::<bool>(), interp, any::<bool>(), scissor).prop_map(
        |(cull, func, write, interp, first, scissor)| {
            let provoking = if first { ProvokingVertex::First } else { ProvokingVertex::Last };
            RasterState::new()
                .with_cull(cull)
                .with_depth(DepthState::new(func, write))
                .with_interpolation(interp)
                .with_provoking(provoking)
                .with_scissor(scissor)
        },
    )
}

fn draw() -> impl Strategy<Value = Draw> {
    let shader = prop_oneof![
        any::<(u8, u8, u8)>().prop_map(|(r, g, b)| Shader::Solid(Rgb565::new(r >> 3, g >> 2, b >> 3))),
        Just(Shader::Gouraud),
        Just(Shader::Facing)
    ];
    let viewport = prop_oneof![3 => Just(None), 1 => (-40i32..300, -40i32..220, 1u32..300, 1u32..260)
        .prop_map(|(x, y, w, h)| Some(PixelRect::from_origin_size(x, y, w, h).unwrap()))];
    (shader, state(), viewport, prop::collection::vec(vertex(), 3..=18)).prop_map(
        |(shader, state, viewport, mut vertices)| {
            vertices.truncate(vertices.len() / 3 * 3);
            Draw { shader, state, viewport, vertices }
        },
    )
}

fn scene<S: DrawSink<Shader, 3>>(sink: &mut S, draws: &[Draw]) -> Result<(), Error> {
    for d in draws {
        let mut p = Pipeline::new(PassThrough, d.shader).with_state(d.state);
        if let Some(v) = d.viewport {
            p = p.with_viewport(v);
        }
        sink.draw(&p, &d.vertices, Topology::TriangleList)?;
    }
    Ok(())
}

fn full_frame(draws: &[Draw]) -> Vec<Rgb565> {
    let mut color = vec![BG; (W * H) as usize];
    let mut depth = vec![u16::MAX; (W * H) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
            .unwrap();
    scene(&mut fb, draws).unwrap();
    color
}

fn banded(draws: &[Draw], band_height: u32, mode: BandMode) -> (Vec<Rgb565>, bool) {
    let frame = PixelRect::new(0, 0, W as i32, H as i32).unwrap();
    let mut storage = vec![ListedTriangle::<3>::EMPTY; 64];
    let mut list = DisplayList::<Shader, 3>::new(&mut storage, frame);
    let n = (W * band_height) as usize;
    let (mut color, mut depth) = (vec![Rgb565::BLACK; n], vec![0u16; n]);
    let mut out = Vec::with_capacity((W * H) as usize);
    let stats = BandRenderer::new(band_height, mode)
        .render(
            &mut list,
            &mut color,
            &mut depth,
            BG,
            |f| scene(f, draws),
            |band| {
                out.extend_from_slice(band.color.as_slice());
                Ok::<(), Error>(())
            },
        )
        .unwrap();
    assert_eq!(stats.bands, H.div_ceil(band_height));
    (out, stats.listed)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn banded_equals_full_frame(draws in prop::collection::vec(draw(), 1..=4)) {
        let reference = full_frame(&draws);
        for h in [1, 7, 16, 240] {
            let (listed, was_listed) = banded(&draws, h, BandMode::Listed);
            prop_assert!(was_listed);
            prop_assert!(listed == reference, "listed bands of {h} rows differ");
            let (redrawn, was_listed) = banded(&draws, h, BandMode::Redraw);
            prop_assert!(!was_listed);
            prop_assert!(redrawn == reference, "redrawn bands of {h} rows differ");
        }
    }
}

/// A fixed scene whose triangles overlap with equal depths, so the order of
/// rasterization inside each band decides the pixels.
#[test]
fn depth_ties_resolve_in_submission_order() {
    let quad = |c: f32| {
        [(-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)]
            .map(|(x, y)| ClipVertex::from_vec4(Vec4::from_f32(x * c, y, 0.25, 1.0), [fx(c), fx(0.5), fx(1.0 - c)]))
            .to_vec()
    };
    let state = RasterState::new().with_depth(DepthState::LESS_EQUAL_WRITE);
    let draws: Vec<Draw> = [1.0, 0.6, 0.3]
        .iter()
        .map(|&c| Draw { shader: Shader::Gouraud, state, viewport: None, vertices: quad(c) })
        .chain([Draw {
            shader: Shader::Solid(Rgb565::RED),
            state: state.with_depth(DepthState::LESS_WRITE),
            viewport: None,
            vertices: quad(0.8),
        }])
        .collect();
    let reference = full_frame(&draws);
    for h in [1, 7, 16, 240] {
        assert!(banded(&draws, h, BandMode::Listed).0 == reference, "{h}");
        assert!(banded(&draws, h, BandMode::Redraw).0 == reference, "{h}");
    }
    // The solid quad failed the LESS test against the equal depths.
    assert!(!reference.contains(&Rgb565::RED));
}

/// A pipeline with a viewport smaller than the frame draws only inside it,
/// in bands as in one piece, even where its triangles reach into the guard
/// band beyond the view volume (a quad from -1.9 to 1.9 in x and y).
#[test]
fn bands_keep_to_the_viewport() {
    let viewport = PixelRect::new(40, 30, 200, 150).unwrap();
    let tri = [(-1.9, -1.9), (1.9, -1.9), (1.9, 1.9), (-1.9, -1.9), (1.9, 1.9), (-1.9, 1.9)]
        .map(|(x, y)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), [fx(1.0), fx(0.5), fx(0.25)]));
    let draws =
        [Draw { shader: Shader::Gouraud, state: RasterState::new(), viewport: Some(viewport), vertices: tri.to_vec() }];
    let reference = full_frame(&draws);
    for y in 0..H as i32 {
        for x in 0..W as i32 {
            let drawn = reference[(y * W as i32 + x) as usize] != BG;
            assert_eq!(drawn, viewport.contains(x, y), "full frame at ({x}, {y})");
        }
    }
    for mode in [BandMode::Listed, BandMode::Redraw] {
        for h in [1, 7, 16, 240] {
            assert!(banded(&draws, h, mode).0 == reference, "{mode:?} bands of {h} rows differ from the full frame");
        }
    }
}
