//! Inputs at the ends of their types, each one a randomized hunt over the
//! public API found to overflow (a panic in debug builds, where CI runs the
//! tests) or to take seconds: each now gives a defined value, an error, or
//! a count computed without visiting what it counts.

use fixel::antialias::{AaBandRenderer, AntiAliasing, SupersampleGrid};
use fixel::band::{BandMode, DisplayList, ListedTriangle};
use fixel::color::RgbFx;
use fixel::effects::motion_blur::{blur_along_velocity, tile_max_len, trail_alpha, Velocity, VelocityBlur};
use fixel::prelude::*;
use fixel::radiosity::{corner_radiosity, mark_discontinuities, max_change, subdivide_marked, Patch, Surface};
use fixel::raytrace as rt;
use fixel::texture::procedural::Procedural;
use fixel::Error;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

#[test]
fn antialiasing_sizes_and_sample_indices() {
    // No such sample: the centre, as for the multisample patterns.
    assert_eq!(SupersampleGrid::X2.offset(1 << 30), (0, 0));
    assert_eq!(SupersampleGrid::X4.offset(usize::MAX), (0, 0));
    assert_eq!(AntiAliasing::SSAA_2X2.sample_offset(1 << 30), (0, 0));
    assert_eq!(SupersampleGrid::X2.offset(3), (64, 64));
    // Sizes saturate instead of overflowing (on 32-bit targets too).
    assert_eq!(AntiAliasing::SSAA_4X4.sample_bytes(u32::MAX, u32::MAX, usize::MAX, 1), usize::MAX);
    let r = AaBandRenderer::new(u32::MAX, BandMode::Redraw, AntiAliasing::SSAA_4X4);
    assert_eq!(r.sample_elements(u32::MAX), usize::MAX);

    // A post-filtered band as tall as the largest frame (its margin rows
    // lie outside the frame) renders.
    let frame = PixelRect::new(0, 0, 16, 4096).unwrap();
    let aa = AaBandRenderer::new(4096, BandMode::Redraw, AntiAliasing::POST_FILTER);
    let n = aa.sample_elements(16);
    let (mut s, mut d, mut out) = (vec![Rgb565::BLACK; n], vec![0u16; n], vec![Rgb565::WHITE; 16 * 4096]);
    let mut storage: [ListedTriangle<3>; 0] = [];
    let mut list = DisplayList::<VertexColor<Rgb565>, 3>::new(&mut storage, frame);
    let stats =
        aa.render(&mut list, &mut s, &mut d, &mut out, Rgb565::BLACK, |_| Ok(()), |_| -> Result<(), Error> { Ok(()) });
    assert!(stats.is_ok(), "{stats:?}");
    assert!(out.iter().all(|&c| c == Rgb565::BLACK));
}

#[test]
fn effects_at_the_ends_of_their_ranges() {
    let corner = Velocity { x: i16::MIN, y: i16::MIN };
    assert_eq!(corner.length_squared(), 1 << 31);
    let (mut c, mut z, mut o) = ([Rgb888::new(9, 9, 9); 4], [0u16; 4], [Rgb888::new(0, 0, 0); 4]);
    let mut vel = [corner; 4];
    let src = ColorBuffer::new(&mut c, 2, 2).unwrap();
    let depth = DepthBuffer::new(&mut z, 2, 2).unwrap();
    let vel = ColorBuffer::new(&mut vel, 2, 2).unwrap();
    let mut tiles = vec![Velocity::ZERO; tile_max_len(2, 2)];
    let mut dst = ColorBuffer::new(&mut o, 2, 2).unwrap();
    assert!(blur_along_velocity(&src, &depth, &vel, &mut tiles, &mut dst, &VelocityBlur::default()).is_ok());

    // Clip x saturated to Fx64::MIN is outside the view volume.
    let m =
        Mat4::from_rows_f32([[1e30, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    let vp = PixelRect::new(0, 0, 8, 8).unwrap();
    assert!(fixel::effects::lens_flare::project_light(&m, v(-2.0, 0.0, 0.0), vp).is_none());

    assert_eq!(trail_alpha(u32::MAX, 4), Fx::ONE);
    assert_eq!(trail_alpha(1, 4), fx(0.5));
    assert_eq!(tile_max_len(u32::MAX, u32::MAX), (1usize << 29).saturating_mul(1 << 29));
    let dof = fixel::effects::depth_of_field::DepthOfField::tile_len(1 << 20, 1 << 20);
    // 2^34 entries: saturated on 32-bit targets, like `tile_max_len`.
    assert_eq!(dof, (1usize << 17).saturating_mul(1 << 17));

    use fixel::effects::sprites::{Hexagon, Ring};
    let _ = Ring { radius: Fx::MIN, width: Fx::ONE }.color(Vec3::ZERO);
    assert_eq!(
        Ring { radius: fx(0.5), width: Fx::from_bits(-1) }.color(v(0.5, 0.5, 0.0)),
        Rgba8888::new(255, 255, 255, 0)
    );
    let _ = Hexagon { opacity: Fx::ONE, edge: Fx::ONE }.color(Vec3::new(Fx::MIN, Fx::ZERO, Fx::ZERO));

    let mut z = [0u16; 4];
    let d = DepthBuffer::new(&mut z, 2, 2).unwrap();
    use fixel::effects::npr::{depth_value, edge_strength, sobel, EdgeOperator};
    let _ = sobel(&d, depth_value, i32::MAX, 0);
    let _ = edge_strength(&d, depth_value, EdgeOperator::Laplace, 0, i32::MIN);
}

#[test]
fn radiosity_with_huge_patches_values_and_grids() {
    let huge = [v(0.0, -32768.0, 0.0), v(-32768.0, -32768.0, 0.0), v(-32768.0, 0.0, 0.0), v(32767.0, 0.0, 0.0)];
    let _ = Patch::new(huge, RgbFx::WHITE, RgbFx::BLACK);
    let (hot, cold) = (RgbFx::from_f32(30000.0, 0.0, 0.0), RgbFx::from_f32(-30000.0, 0.0, 0.0));
    assert_eq!(max_change(&[hot], &[cold]), Fx::MAX);
    let grid = |nu: u16, nv: u16| Surface {
        corners: [v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(1.0, 1.0, 0.0), v(0.0, 1.0, 0.0)],
        nu,
        nv,
        reflectance: RgbFx::WHITE,
        emission: RgbFx::BLACK,
    };
    assert_eq!(mark_discontinuities(&grid(2, 1), &[hot, cold], Fx::ONE, &mut [false; 2]), Ok(2));
    assert_eq!(corner_radiosity(&grid(65535, 65535), &[], 65535, 65535), RgbFx::BLACK);
    let mut far = grid(65535, 65535);
    far.corners = [v(30000.0, 0.0, 0.0); 4];
    assert_eq!(far.vertex(1, 1), v(30000.0, 0.0, 0.0));
    // The last patch of the widest grid: its far corners are the grid's edge.
    let last = grid(65535, 1).patch(65535, 0);
    assert_eq!(last.area, Fx::ZERO);
    let wide = grid(40000, 1);
    let mut marks = vec![false; 40000];
    marks[39999] = true;
    let mut out = vec![Patch::new([Vec3::ZERO; 4], RgbFx::BLACK, RgbFx::BLACK); 40003];
    assert_eq!(subdivide_marked(&wide, &marks, &mut out), Err(Error::InvalidDimensions));
}

#[test]
fn tracer_constructors_path_tracing_and_grid_sizes() {
    // A coordinate at Fx::MIN (a float beyond the 16.16 range) is out of range.
    assert_eq!(rt::Sphere::new(v(-32768.0, 0.0, 0.0), Fx::ONE).err(), Some(Error::OutOfRange));
    assert!(rt::Plane::new(v(-1e30, 0.0, 0.0), Vec3::Y).is_err());
    let p = [v(-40000.0, 0.0, 0.0)];
    assert!(rt::Mesh::new(&p, None, &[], 0).is_err());

    // Path tracing picks a branch among coefficients that sum past 2^31.
    use fixel::lighting::{Lights, Material, Specular};
    let big = RgbFx::from_f32(30000.0, 30000.0, 30000.0);
    let prims = [rt::Primitive::new(rt::Shape::Sphere(rt::Sphere::new(v(0.0, 0.0, -3.0), Fx::ONE).unwrap()), 0)];
    let mats = [rt::TraceMaterial::mirror(Material::matte(big), big)];
    let lights = Lights::<1>::new(Specular::Phong);
    let scene = rt::Scene { materials: &mats, lights: &lights, area_lights: &[], background: RgbFx::BLACK };
    let mut tracer = rt::Tracer::new(rt::BruteForce::new(&prims[..]), scene, rt::Settings::default().with_max_depth(2));
    let vp = PixelRect::new(0, 0, 4, 4).unwrap();
    let cam = rt::Camera::new(&Mat4::try_perspective_rh_gl(fx(1.0), Fx::ONE, fx(0.1), fx(100.0)).unwrap(), vp).unwrap();
    let mut sums = [[0u32; 3]; 16];
    let mut acc = rt::Accumulator::new(&mut sums, vp).unwrap();
    let _ = acc.add_pass(&mut tracer, &cam);

    // One triangle across a 1024^3 grid: every cell, counted at once.
    let tri = rt::Triangle::new(v(-1000.0, -1000.0, -1000.0), v(1000.0, 1000.0, -1000.0), v(0.0, 0.0, 1000.0)).unwrap();
    let prims = [rt::Primitive::new(rt::Shape::Triangle(tri), 0)];
    assert_eq!(rt::UniformGrid::required(&prims[..], [1024, 1024, 1024]), ((1 << 30) + 1, 1 << 30));
    let (mut a, mut b, mut c) = ([0u32; 4], [0u32; 4], [0u32; 4]);
    let mem = rt::GridMemory { starts: &mut a, refs: &mut b, marks: &mut c };
    assert!(matches!(
        rt::UniformGrid::build(&prims[..], [1024, 1024, 1024], mem).map(|_| ()),
        Err(Error::ScratchTooSmall { .. })
    ));
}

#[test]
fn buffers_topologies_edges_and_quotients_at_the_ends_of_their_types() {
    // A stride whose rows overflow `usize` is a buffer too small, not an
    // overflow (which wrapped in release and accepted a surface whose rows
    // alias or run past the slice).
    let mut d = [0u16; 8];
    assert!(matches!(
        ColorBuffer::with_stride(&mut d, 4, 3, 1usize << (usize::BITS - 1)),
        Err(Error::BufferSize { expected: usize::MAX, actual: 8 })
    ));
    let mut d = [0u16; 3];
    assert!(matches!(ColorBuffer::with_stride(&mut d, 4, 2, usize::MAX), Err(Error::BufferSize { .. })));
    let mut d = [0u16; 14];
    assert_eq!(ColorBuffer::with_stride(&mut d, 4, 3, 5).map(|s| s.stride()), Ok(5));
    let mut d = [0u16; 13];
    assert!(matches!(ColorBuffer::with_stride(&mut d, 4, 3, 5), Err(Error::BufferSize { expected: 14, actual: 13 })));

    // Topology positions for any `n` and `count` (the draws ask only for
    // the counted ones): wrapped, and a loop of nothing closes at 0.
    assert_eq!(LineTopology::LineLoop.segment(0, 0), ([0, 0], false));
    assert_eq!(LineTopology::LineLoop.segment(3, 4), ([3, 0], false));
    assert_eq!(LineTopology::Lines.segment(usize::MAX / 2 + 1, 2).0, [0, 1]);
    assert_eq!(LineTopology::LineStrip.segment(usize::MAX, 1), ([usize::MAX, 0], true));
    assert_eq!(Topology::TriangleList.triangle(usize::MAX / 3 + 1), [2, 3, 4]);
    assert_eq!(Topology::TriangleFan.triangle(usize::MAX - 1), [0, usize::MAX, 0]);
    assert_eq!(Topology::TriangleStrip.triangle(usize::MAX), [0, usize::MAX, 1]);
    assert_eq!(Topology::TriangleStrip.triangle(4), [4, 5, 6]);

    // An edge function evaluated far outside any frame wraps; inside it
    // is exact.
    let e = fixel::setup::EdgeFunction::new((i32::MIN, i32::MIN), (i32::MAX, i32::MAX));
    let _ = e.covers(i32::MIN as i64, i32::MAX as i64);
    let _ = e.eval(i64::MAX, i64::MIN);
    let e = fixel::setup::EdgeFunction::new((0, 0), (256, 0));
    assert_eq!(e.eval(128, 1 << 28), 256 << 28);

    // Reciprocal products for any extra scale: saturated, or 0 (-1 when
    // rounding a negative value down) once the shift passes every bit.
    let one = fixel::math::Reciprocal::ONE;
    assert_eq!(one.mul_floor(1, 1 << 31), i64::MAX);
    assert_eq!(one.mul_floor(-1, u32::MAX), i64::MIN);
    assert_eq!(one.mul_floor(0, u32::MAX), 0);
    assert_eq!(one.mul_round(1 << 40, u32::MAX - 100), i64::MAX);
    // In range, the product is still the quotient (within 1/x's relative
    // error of 2^-30).
    let third = fixel::math::Reciprocal::of(3).unwrap();
    assert!((third.mul_round(1 << 40, 0) - (1i64 << 40) / 3).abs() <= (1 << 40) / 3 / (1 << 30) + 1);

    // Outside its documented domain `div255` answers without a panic.
    let _ = fixel::color::div255(u32::MAX);
    assert_eq!(fixel::color::div255(65535), 257);
}

/// Sizes whose texel or pixel count, `width * height`, overflows a 32-bit
/// `usize` (65,536 x 65,537 is 2^32 + 2^16): on the i686 and Cortex-M
/// targets the count wrapped to 65,536, so a buffer of that length was
/// accepted for a frame 2^16 times larger (or, in a debug build, the
/// product panicked). Each is now refused; on 64-bit targets the same
/// calls were already refused.
#[test]
fn sizes_past_a_32_bit_usize() {
    let (w, h) = (1u32 << 16, (1u32 << 16) + 1);
    let wrapped = (1usize << 16).wrapping_add((1usize << 16).wrapping_mul(1 << 16));
    assert!(wrapped == 1 << 16 || usize::BITS > 32);
    let mut sums = vec![[0u16; 3]; 1 << 16];
    assert!(matches!(
        fixel::effects::motion_blur::Accumulator::new(&mut sums, w, h),
        Err(Error::BufferSize { actual: 65_536, .. })
    ));
    let mut texels = vec![Rgba8888::BLACK; 1 << 16];
    let checker = fixel::texture::procedural::Checker { scale: Fx::ONE, a: Rgba8888::WHITE, b: Rgba8888::BLACK };
    assert!(matches!(
        fixel::texture::procedural::bake(&checker, &mut texels, w, h),
        Err(Error::BufferSize { actual: 65_536, .. })
    ));
    let mut pixels = vec![0u16; 1 << 16];
    assert!(DepthBuffer::new(&mut pixels, w, h).is_err());
    // The mip chain's texel count (about 4/3 of 2^62 here) saturates
    // where `usize` is narrower.
    let levels = fixel::texture::mipmap::levels_len(u32::MAX, u32::MAX);
    let exact: u128 = (1..32).map(|k| ((u32::MAX >> k) as u128).pow(2)).sum();
    assert_eq!(levels as u128, exact.min(usize::MAX as u128));
}
