//! Interpolation modes: the existing ones are unchanged by the texture work
//! (fingerprints of whole frames taken before it), and the span-subdivided
//! perspective mode keeps its documented error bound.

mod texture_scenes;

use fixel::prelude::*;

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
    let (frame, stats) = texture_scenes::bench_sphere(w, h, mode, shader);
    let bytes = frame.rgba().into_iter().chain(frame.depth.iter().flat_map(|d| d.to_le_bytes()));
    (fnv1a(bytes), stats.fragments)
}

/// Fingerprints taken from the pipeline before the span-subdivided mode
/// was added (commit dae6bb4): the varyings of the three existing modes
/// must stay bit-identical, and so must the derivatives of Linear and Flat.
///
/// The perspective derivatives were fingerprinted again after they changed
/// from an exact long division (about 1000 instructions per call, 80% of a
/// trilinear frame) to the per-pixel reciprocal the varyings use; they stay
/// within the bound `raster::interpolate`'s tests check against the exact
/// quotient rule (at most 1 step apart over half a million samples).
///
/// The linear varyings were fingerprinted again when their accumulators
/// became `i32` block floating point (one exponent per triangle, rounded
/// to nearest at the span start); their derivatives did not change.
///
/// All four were fingerprinted again when the barycentrics became exact at
/// one origin pixel per triangle and integer-linear from there (the depth
/// buffer, part of every fingerprint, changed with them).
///
/// The varyings were fingerprinted again when the benchmark sphere's
/// shader turned the light into model space once per draw instead of
/// every normal into world space (its intensity varying moves by a step
/// here and there); the texture coordinates' derivatives did not change.
#[test]
fn existing_modes_are_unchanged() {
    let cases = [
        (Interpolation::Perspective, 320, 240, 0xa721_0a0b_e948_9fde, 0x8cfe_5e03_96e0_789a),
        (Interpolation::Linear, 320, 240, 0x8f53_3abb_d0bc_c547, 0x18fc_0330_08cb_04ba),
        (Interpolation::Flat, 320, 240, 0x5414_2106_203b_d76f, 0xf9d0_6284_e559_263c),
        (Interpolation::Perspective, 640, 480, 0xd1ad_dbe3_5c51_8a46, 0x8fcb_f5a3_f2d5_1386),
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

#[test]
fn subdivided_every_pixel_is_perspective() {
    for every in [0, 1] {
        let mode = Interpolation::Subdivided { every };
        assert_eq!(
            sphere_fingerprint(320, 240, mode, AllVaryings),
            sphere_fingerprint(320, 240, Interpolation::Perspective, AllVaryings)
        );
        assert_eq!(
            sphere_fingerprint(320, 240, mode, UvDerivatives),
            sphere_fingerprint(320, 240, Interpolation::Perspective, UvDerivatives)
        );
    }
}

/// Records every shaded fragment: (x, y, varyings).
struct Capture(std::cell::RefCell<Vec<(i32, i32, [Fx; 2])>>);

impl FragmentShader<2> for Capture {
    type Color = u8;
    fn shade(&self, f: &Fragment<'_, 2>) -> Option<u8> {
        self.0.borrow_mut().push((f.x, f.y, f.varyings));
        Some(1)
    }
}

struct Tri {
    p: [(f64, f64); 3],
    w: [f64; 3],
    v: [[f64; 2]; 3],
}

impl Tri {
    fn vertices(&self) -> [WindowVertex<2>; 3] {
        std::array::from_fn(|k| {
            let (x, y) = self.p[k];
            WindowVertex::new(
                (x * 256.0) as i32,
                (y * 256.0) as i32,
                fixel::target::Depth(0),
                [Fx::from_num(self.v[k][0]), Fx::from_num(self.v[k][1])],
            )
            .with_w(Fx::from_num(self.w[k]))
        })
    }

    /// `(Q, Q_x, v_j, v_j,x)` at pixel centre (x, y) in f64 (raw Fx units for v).
    fn exact(&self, x: f64, y: f64, j: usize) -> (f64, f64, f64, f64) {
        let snap = |v: f64| (v * 256.0).trunc() / 256.0;
        let [(x0, y0), (x1, y1), (x2, y2)] = self.p.map(|(a, b)| (snap(a), snap(b)));
        let area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
        let l1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / area;
        let l2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / area;
        let (l1x, l2x) = ((y2 - y0) / area, -(y1 - y0) / area);
        let l = [1.0 - l1 - l2, l1, l2];
        let lx = [-l1x - l2x, l1x, l2x];
        let q: f64 = (0..3).map(|k| l[k] / self.w[k]).sum();
        let qx: f64 = (0..3).map(|k| lx[k] / self.w[k]).sum();
        let raw = |k: usize| Fx::from_num(self.v[k][j]).to_bits() as f64;
        let b: f64 = (0..3).map(|k| l[k] * raw(k) / self.w[k]).sum();
        let bx: f64 = (0..3).map(|k| lx[k] * raw(k) / self.w[k]).sum();
        (q, qx, b / q, (bx * q - b * qx) / (q * q))
    }
}

fn rasterize(t: &Tri, mode: Interpolation) -> Vec<(i32, i32, [Fx; 2])> {
    let mut px = vec![0u8; 256 * 256];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 256, 256).unwrap());
    let shader = Capture(Default::default());
    fixel::raster::draw_triangle(&mut fb, t.vertices(), &shader, &RasterState::new().with_interpolation(mode));
    shader.0.into_inner()
}

/// The documented bound: within a run of at most `every` pixels,
/// `|v_sub - v_persp| <= every^2 / 4 * max|w_x / w| * max|v_x| + 2 steps`
/// (both maxima are attained at the run's ends: `Q` is affine and the
/// numerator of `v_x` is constant along a row). Run starts are exact.
#[test]
fn subdivided_error_stays_within_the_documented_bound() {
    let mut s = 0x2545_f491u32;
    let mut rnd = move |lo: f64, hi: f64| {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        lo + (hi - lo) * (s as f64 / u32::MAX as f64)
    };
    let (mut checked, mut worst_ratio, mut nonzero) = (0u64, 0.0f64, 0u64);
    for _ in 0..100 {
        let t = Tri {
            p: [
                (rnd(0.0, 255.0), rnd(0.0, 255.0)),
                (rnd(0.0, 255.0), rnd(0.0, 255.0)),
                (rnd(0.0, 255.0), rnd(0.0, 255.0)),
            ],
            w: [rnd(0.2, 8.0), rnd(0.2, 8.0), rnd(0.2, 8.0)],
            v: [
                [rnd(-64.0, 64.0), rnd(-2.0, 2.0)],
                [rnd(-64.0, 64.0), rnd(-2.0, 2.0)],
                [rnd(-64.0, 64.0), rnd(-2.0, 2.0)],
            ],
        };
        for every in [4u16, 16, 32] {
            let exact = rasterize(&t, Interpolation::Perspective);
            let sub = rasterize(&t, Interpolation::Subdivided { every });
            assert_eq!(exact.len(), sub.len());
            let mut k = 0;
            while k < sub.len() {
                // One span: consecutive fragments on one row.
                let mut end = k + 1;
                while end < sub.len() && sub[end].1 == sub[k].1 && sub[end].0 == sub[end - 1].0 + 1 {
                    end += 1;
                }
                let mut run = k;
                while run < end {
                    let run_end = (run + every as usize).min(end - 1);
                    for j in 0..2 {
                        let at = |i: usize| t.exact(sub[i].0 as f64 + 0.5, sub[i].1 as f64 + 0.5, j);
                        let (a, b) = (at(run), at(run_end));
                        let rel_w = (a.1 / a.0).abs().max((b.1 / b.0).abs());
                        let slope = a.3.abs().max(b.3.abs());
                        let bound = (every as f64).powi(2) / 4.0 * rel_w * slope + 2.0;
                        for i in run..=run_end {
                            let d = (sub[i].2[j].to_bits() as f64 - exact[i].2[j].to_bits() as f64).abs();
                            if i == run || i == end - 1 {
                                assert_eq!(sub[i], exact[i], "run start / span end must be exact");
                            }
                            assert!(d <= bound, "pixel {:?}: error {d} above bound {bound}", sub[i]);
                            worst_ratio = worst_ratio.max((d - 2.0).max(0.0) / (bound - 2.0).max(1e-9));
                            nonzero += (d > 0.0) as u64;
                            checked += 1;
                        }
                    }
                    run = run_end.max(run + 1);
                    if run == end - 1 && run_end == end - 1 {
                        break;
                    }
                }
                k = end;
            }
        }
    }
    assert!(checked > 30_000 && nonzero > 1000, "{checked} values checked, {nonzero} differ");
    eprintln!("worst error / bound: {worst_ratio:.3} over {checked} values");
}
