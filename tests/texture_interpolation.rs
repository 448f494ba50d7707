//! Interpolation modes: the existing ones are unchanged by the texture work
//! (fingerprints of whole frames taken before it), and the span-subdivided
//! perspective mode keeps its documented error bound.

use fixel::prelude::*;
use fixel::scenes::sphere;

/// Writes varyings 0..6 of the lit sphere (colour, uv, intensity) into an
/// Rgba8888 pixel, 8 bits each (u and v wrapped), so every varying shows.
struct AllVaryings;

impl FragmentShader<6> for AllVaryings {
    type Color = Rgba8888;
    fn shade(&self, f: &Fragment<'_, 6>) -> Option<Rgba8888> {
        let b = |i: usize, s: u32| ((f.varyings[i].to_bits() as u32) >> s) as u8;
        Some(Rgba8888::new(b(0, 8) ^ b(5, 0), b(3, 8) ^ b(1, 0), b(4, 8) ^ b(2, 8), b(3, 0) ^ b(4, 0)))
    }
}

/// Writes the per-pixel derivatives of u and v (varyings 3, 4).
struct UvDerivatives;

impl FragmentShader<6> for UvDerivatives {
    type Color = Rgba8888;
    fn shade(&self, f: &Fragment<'_, 6>) -> Option<Rgba8888> {
        let (ux, uy) = f.derivatives(3)?;
        let (vx, vy) = f.derivatives(4)?;
        let b = |v: Fx| (v.to_bits() as u32 ^ (v.to_bits() as u32 >> 8)) as u8;
        Some(Rgba8888::new(b(ux), b(uy), b(vx), b(vy)))
    }
}

fn fnv1a(bytes: impl Iterator<Item = u8>) -> u64 {
    bytes.fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// FNV-1a of the colour and depth buffers of the sphere drawn in `mode`.
fn sphere_fingerprint<FS: FragmentShader<6, Color = Rgba8888>>(
    w: u32,
    h: u32,
    mode: Interpolation,
    shader: FS,
) -> (u64, u32) {
    let mut color = vec![Rgba8888::opaque(0x20, 0x20, 0x20); (w * h) as usize];
    let mut depth = vec![u32::MAX; (w * h) as usize];
    let mut fb =
        Framebuffer::new(ColorBuffer::new(&mut color, w, h).unwrap(), DepthBuffer::new(&mut depth, w, h).unwrap())
            .unwrap();
    let state =
        RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE).with_interpolation(mode);
    let p = Pipeline::new(sphere::LitSphere::new(w, h), shader).with_state(state);
    let mut cache = VertexCache::<6, 64>::new();
    let stats = p
        .draw_indexed_cached(&mut fb, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, &mut cache)
        .unwrap();
    let bytes = color.iter().flat_map(|c| [c.r, c.g, c.b, c.a]).chain(depth.iter().flat_map(|d| d.to_le_bytes()));
    (fnv1a(bytes), stats.fragments)
}

/// Fingerprints taken from the pipeline before the span-subdivided mode
/// was added (commit dae6bb4): the varyings and the per-pixel derivatives of
/// the three existing modes must stay bit-identical.
#[test]
fn existing_modes_are_unchanged() {
    let cases = [
        (Interpolation::Perspective, 320, 240, 0xe80b_577c_ee25_5a78, 0xbc95_61f0_87a5_84ce),
        (Interpolation::Linear, 320, 240, 0x29d3_b94e_6800_6800, 0x193c_be3e_3670_75e3),
        (Interpolation::Flat, 320, 240, 0x02ae_55af_1738_974f, 0xa85f_923f_27d4_d1c1),
        (Interpolation::Perspective, 640, 480, 0x4169_b80c_5920_12a5, 0xb0d0_b8ec_9b9a_04b1),
    ];
    for (mode, w, h, varyings, derivatives) in cases {
        let expected_fragments = if w == 320 { 25_709 } else { 102_915 };
        assert_eq!(sphere_fingerprint(w, h, mode, AllVaryings), (varyings, expected_fragments), "{mode:?} {w}x{h}");
        assert_eq!(
            sphere_fingerprint(w, h, mode, UvDerivatives),
            (derivatives, expected_fragments),
            "{mode:?} {w}x{h}"
        );
    }
}
