//! Attribute interpolation across a span: depth always screen-linear,
//! varyings perspective-correct, screen-linear or flat.
//!
//! Every interpolated quantity is a [`LinearPlane`] of the triangle: its
//! accumulator is evaluated exactly from the barycentrics at the start of
//! each span and then stepped by one addition per pixel (no per-pixel
//! multiply or division for linear attributes). Accumulators carry 30
//! fractional bits below the attribute's own step, so the stepping error
//! over a 4096-pixel span stays below 2^-17 of a step.
//!
//! Perspective-correct interpolation (the default, rasterization rules:
//! "interpolate a/w and 1/w linearly, divide per pixel") is done in
//! barycentric form: `b_k = lambda_k q_k` and `q = sum lambda_k q_k` (with
//! `q_k = 1/w_k`) are linear in screen space; per pixel one reciprocal gives
//! the perspective-correct barycentrics `lambda'_k = b_k / q`, and each
//! varying is `a_0 + lambda'_1 (a_1 - a_0) + lambda'_2 (a_2 - a_0)`. This
//! is the same quotient as `(a/w) / (1/w)`, with every intermediate bounded
//! by the vertex values.
//!
//! The span-subdivided mode ([`Interpolation::Subdivided`]) does that
//! divide only at the first pixel of every run of `every` pixels and at
//! the span's last pixel, and steps the barycentrics `lambda'_k` linearly in
//! between (the classic software-renderer trade-off; the divide itself is
//! lecture 8's perspective-correct interpolation). Both ends of a run
//! are exact, so the error is that of linear interpolation of the
//! hyperbola `f = B / Q` between two exact samples `n <= every` pixels
//! apart: `|err| <= n^2 / 8 max |f''|`, and with `f'' = -2 (Q'/Q) f'`
//! (`B`, `Q` affine in x, `Q = 1/w`),
//!
//! ```text
//! |v_subdivided - v_perspective| <= every^2 / 4 * max |w_x / w| * max |v_x|  (+ 2 steps)
//! ```
//!
//! over the run, where `w_x / w` is the relative change of clip `w` from one
//! pixel to the next and `v_x` the perspective-correct varying's change per
//! pixel; the 2 steps are the rounding of either result. Pixels at the
//! start of a run (and at the end of a span) are bit-identical to
//! [`Interpolation::Perspective`], so `every = 1` is exactly that mode.

use crate::math::fixed_point::saturate_i32;
use crate::math::{Fx, Reciprocal};
use crate::setup::triangle::{LinearPlane, BARY_BITS};
use crate::setup::TriangleSetup;
use crate::target::Depth;

/// How varyings vary across a primitive.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// Perspective-correct: linear in eye space (the default).
    #[default]
    Perspective,
    /// Perspective-correct at the first pixel of every run of `every`
    /// pixels of a span and at the span's last pixel, linear in screen space
    /// in between: one division per `every` pixels instead of one per pixel.
    ///
    /// Error bound (linear interpolation of the hyperbola `B/Q` between
    /// two exact samples at most `every` pixels apart, lecture 8):
    ///
    /// ```text
    /// |v - v_perspective| <= every^2 / 4 * max |w_x / w| * max |v_x|  (+ 2 steps)
    /// ```
    ///
    /// with the maxima over the run, `w_x / w` the relative change of clip
    /// `w` per pixel and `v_x` the varying's change per pixel. Run starts
    /// and span ends are bit-identical to [`Interpolation::Perspective`];
    /// `every` of 0 or 1 is that mode; 8 or 16 are the usual choices.
    /// Derivatives are those of the exact perspective-correct varyings.
    Subdivided {
        /// Pixels between exact divides (1..=65535).
        every: u16,
    },
    /// Linear in screen space (`noperspective`); cheaper, and the notes'
    /// affine texture distortion.
    Linear,
    /// Constant: the varyings of the provoking vertex.
    Flat,
}

const HALF: i64 = 1 << (BARY_BITS - 1);

/// Extra fractional bits of the stepped barycentrics of the subdivided mode
/// (on top of [`BARY_BITS`]), so `every` steps of a rounded increment stay
/// far below one step of the result.
const STEP_BITS: u32 = 16;

/// Accumulator to raw value, rounded to nearest.
#[inline(always)]
fn value(acc: i64) -> i64 {
    acc.wrapping_add(HALF) >> BARY_BITS
}

/// [`Interpolation`] without its payload, for the per-pixel `match`es.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Perspective,
    Subdivided,
    Linear,
    Flat,
}

/// The per-triangle part: the planes the mode needs.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Interpolants<const N: usize> {
    kind: Kind,
    /// Subdivided mode: pixels between exact divides.
    every: u16,
    depth: LinearPlane,
    /// Linear mode: one plane per varying. Perspective: `b1`, `b2`, `q` in
    /// the first three (other entries unused).
    planes: [LinearPlane; N],
    persp: [LinearPlane; 3],
    a0: [i64; N],
    d1: [i64; N],
    d2: [i64; N],
    flat: [Fx; N],
    /// Barycentric steps per pixel in x and y (0.30), for the affine
    /// derivatives.
    bary_dx: (i64, i64),
    bary_dy: (i64, i64),
}

/// The per-span part: accumulators at the current pixel.
/// (Public to the crate so fragments can carry it for derivatives.)
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cursor<const N: usize> {
    z: i64,
    acc: [i64; N],
    persp: [i64; 3],
    /// Subdivided mode: the run's linearly stepped `(lambda'_1, lambda'_2)`
    /// in `BARY_BITS + STEP_BITS` fractional bits, their step, the pixels
    /// left in the run and in the span after the current one.
    run: [i64; 2],
    run_dx: [i64; 2],
    run_left: u32,
    span_left: u32,
}

impl<const N: usize> Interpolants<N> {
    pub fn new(t: &TriangleSetup<N>, mode: Interpolation) -> Self {
        let v = t.vertices();
        let depth = t.plane(v.map(|p| p.depth.0 as i64));
        let zero = t.plane([0; 3]);
        let raw = |k: usize, i: usize| v[k].varyings[i].to_bits() as i64;
        let mut planes = [zero; N];
        let mut persp = [zero; 3];
        let (mut a0, mut d1, mut d2) = ([0; N], [0; N], [0; N]);
        for i in 0..N {
            a0[i] = raw(0, i);
            d1[i] = raw(1, i) - a0[i];
            d2[i] = raw(2, i) - a0[i];
        }
        match mode {
            Interpolation::Linear => {
                for (i, p) in planes.iter_mut().enumerate() {
                    *p = t.plane([raw(0, i), raw(1, i), raw(2, i)]);
                }
            }
            Interpolation::Perspective | Interpolation::Subdivided { .. } if N > 0 => {
                let q = t.inv_w_normalised();
                persp = [t.plane([0, q[1], 0]), t.plane([0, 0, q[2]]), t.plane(q)];
            }
            _ => {}
        }
        let b = t.barycentrics();
        let (kind, every) = match mode {
            Interpolation::Perspective => (Kind::Perspective, 1),
            Interpolation::Subdivided { every } => (Kind::Subdivided, every),
            Interpolation::Linear => (Kind::Linear, 1),
            Interpolation::Flat => (Kind::Flat, 1),
        };
        Self {
            kind,
            every,
            depth,
            planes,
            persp,
            a0,
            d1,
            d2,
            flat: *t.flat_varyings(),
            bary_dx: b.step_x(),
            bary_dy: b.step_y(),
        }
    }

    /// `(d/dx, d/dy)` of varying `i` interpolated linearly in screen space
    /// through the three vertex values: constant over the triangle, the
    /// per-triangle approximation of [`derivatives`](Self::derivatives)
    /// (equal to it in [`Interpolation::Linear`] mode). Four products.
    pub fn affine_derivatives(&self, i: usize) -> (Fx, Fx) {
        let (d1, d2) = (self.d1[i], self.d2[i]);
        let slope = |(s1, s2): (i64, i64)| {
            let v = s1.saturating_mul(d1).saturating_add(s2.saturating_mul(d2));
            Fx::from_bits(saturate_i32(value(v)))
        };
        (slope(self.bary_dx), slope(self.bary_dy))
    }

    /// The accumulators at barycentrics `l`, the start of a span of `len`
    /// pixels.
    #[inline(always)]
    pub fn start(&self, l: (i64, i64), len: u32) -> Cursor<N> {
        let mut c = Cursor {
            z: self.depth.at(l),
            acc: [0; N],
            persp: [0; 3],
            run: [0; 2],
            run_dx: [0; 2],
            run_left: 0,
            span_left: len.saturating_sub(1),
        };
        match self.kind {
            Kind::Linear => {
                for (a, p) in c.acc.iter_mut().zip(self.planes.iter()) {
                    *a = p.at(l);
                }
            }
            Kind::Perspective if N > 0 => {
                for (a, p) in c.persp.iter_mut().zip(self.persp.iter()) {
                    *a = p.at(l);
                }
            }
            Kind::Subdivided if N > 0 => {
                for (a, p) in c.persp.iter_mut().zip(self.persp.iter()) {
                    *a = p.at(l);
                }
                self.begin_run(&mut c);
            }
            _ => {}
        }
        c
    }

    /// The exact perspective-correct `(lambda'_1, lambda'_2)` (0.30) for
    /// the accumulators `b1, b2, q`: one reciprocal, two products.
    #[inline(always)]
    fn perspective_barycentrics(p: &[i64; 3]) -> (i64, i64) {
        let q = (p[2] >> BARY_BITS).max(1);
        let r = Reciprocal::of(q as u64).unwrap_or(Reciprocal::ONE);
        let one = 1i64 << BARY_BITS;
        let l1 = r.mul_floor(p[0] >> BARY_BITS, BARY_BITS).clamp(0, one);
        let l2 = r.mul_floor(p[1] >> BARY_BITS, BARY_BITS).clamp(0, one);
        (l1, l2)
    }

    /// Subdivided mode: starts a run at the cursor's pixel, exact there and
    /// at its end `min(every, span_left)` pixels on (never past the span, so
    /// both samples are inside the triangle).
    #[inline(never)]
    fn begin_run(&self, c: &mut Cursor<N>) {
        let (l1, l2) = Self::perspective_barycentrics(&c.persp);
        c.run = [l1 << STEP_BITS, l2 << STEP_BITS];
        let n = c.span_left.min(self.every.max(1) as u32);
        c.run_left = n;
        if n == 0 {
            c.run_dx = [0; 2];
            return;
        }
        let mut end = c.persp;
        for (e, p) in end.iter_mut().zip(self.persp.iter()) {
            *e = e.wrapping_add(p.dx.wrapping_mul(n as i64));
        }
        let (e1, e2) = Self::perspective_barycentrics(&end);
        // |e - l| <= 2^30, so the shifted difference fits easily.
        c.run_dx = [((e1 - l1) << STEP_BITS) / n as i64, ((e2 - l2) << STEP_BITS) / n as i64];
    }

    /// Advances the cursor by one pixel in x.
    #[inline(always)]
    pub fn step(&self, c: &mut Cursor<N>) {
        c.z = c.z.wrapping_add(self.depth.dx);
        match self.kind {
            Kind::Linear => {
                for (a, p) in c.acc.iter_mut().zip(self.planes.iter()) {
                    *a = a.wrapping_add(p.dx);
                }
            }
            Kind::Perspective if N > 0 => {
                for (a, p) in c.persp.iter_mut().zip(self.persp.iter()) {
                    *a = a.wrapping_add(p.dx);
                }
            }
            Kind::Subdivided if N > 0 => {
                // The exact accumulators are stepped too: they give the next
                // run's start and the derivatives.
                for (a, p) in c.persp.iter_mut().zip(self.persp.iter()) {
                    *a = a.wrapping_add(p.dx);
                }
                c.span_left = c.span_left.saturating_sub(1);
                c.run_left = c.run_left.saturating_sub(1);
                if c.run_left == 0 {
                    self.begin_run(c);
                } else {
                    c.run[0] = c.run[0].wrapping_add(c.run_dx[0]);
                    c.run[1] = c.run[1].wrapping_add(c.run_dx[1]);
                }
            }
            _ => {}
        }
    }

    /// The window depth at the cursor.
    #[inline(always)]
    pub fn depth(&self, c: &Cursor<N>) -> Depth {
        Depth(value(c.z).clamp(0, u32::MAX as i64) as u32)
    }

    /// `(d/dx, d/dy)` of varyings `idx` at the cursor, per pixel (indices
    /// must be below `N`). The perspective modes share one reciprocal and
    /// the barycentric derivatives between all the varyings asked for.
    pub fn derivatives<const K: usize>(&self, c: &Cursor<N>, idx: [usize; K]) -> [(Fx, Fx); K] {
        let to_fx = |v: i64| Fx::from_bits(saturate_i32(value(v)));
        match self.kind {
            Kind::Flat => [(Fx::ZERO, Fx::ZERO); K],
            Kind::Linear => idx.map(|i| (to_fx(self.planes[i].dx), to_fx(self.planes[i].dy))),
            Kind::Perspective | Kind::Subdivided => {
                // lambda'_k = B_k / Q with B_k, Q linear:
                // d lambda'_k = (dB_k Q - B_k dQ) / Q^2 = (dB_k - lambda'_k dQ) / Q,
                // with 1/Q the reciprocal the varyings use (relative error
                // below 2^-30), then dv = d1 d lambda'_1 + d2 d lambda'_2.
                let q = (c.persp[2] >> BARY_BITS).max(1);
                let r = Reciprocal::of(q as u64).unwrap_or(Reciprocal::ONE);
                // y / q = y m / 2^s with s in [32, 95]: |y| <= 2^63 and m <= 2^32
                // keep the product inside i128.
                let (m, sh) = (r.mantissa() as i128, r.shift());
                let one = 1i128 << BARY_BITS;
                let sat = crate::math::wide::saturate_i64;
                // lambda'_k (0.30, floored as for the varyings).
                let l0 = (((c.persp[0] >> BARY_BITS) as i128 * m) >> (sh - BARY_BITS)).clamp(0, one);
                let l1 = (((c.persp[1] >> BARY_BITS) as i128 * m) >> (sh - BARY_BITS)).clamp(0, one);
                let d = |db: i64, dq: i64, l: i128| -> i128 {
                    let num = sat(db as i128 - ((l * dq as i128) >> BARY_BITS)) as i128;
                    sat((num * m + (1 << (sh - 1))) >> sh) as i128
                };
                let (p0, p1, pq) = (&self.persp[0], &self.persp[1], &self.persp[2]);
                let dx = [d(p0.dx, pq.dx, l0), d(p1.dx, pq.dx, l1)];
                let dy = [d(p0.dy, pq.dy, l0), d(p1.dy, pq.dy, l1)];
                let dv = |i: usize, d: [i128; 2]| {
                    let v = (d[0] * self.d1[i] as i128 + d[1] * self.d2[i] as i128) >> BARY_BITS;
                    Fx::from_bits(saturate_i32(sat(v)))
                };
                let mut out = [(Fx::ZERO, Fx::ZERO); K];
                for (o, &i) in out.iter_mut().zip(idx.iter()) {
                    *o = (dv(i, dx), dv(i, dy));
                }
                out
            }
        }
    }

    /// The varyings at the cursor.
    #[inline(always)]
    pub fn varyings(&self, c: &Cursor<N>) -> [Fx; N] {
        match self.kind {
            Kind::Flat => self.flat,
            Kind::Linear => c.acc.map(|a| Fx::from_bits(saturate_i32(value(a)))),
            Kind::Perspective => {
                let (l1, l2) = Self::perspective_barycentrics(&c.persp);
                self.varyings_at(l1, l2)
            }
            Kind::Subdivided => {
                let one = 1i64 << BARY_BITS;
                let l1 = (c.run[0] >> STEP_BITS).clamp(0, one);
                let l2 = (c.run[1] >> STEP_BITS).clamp(0, one);
                self.varyings_at(l1, l2)
            }
        }
    }

    /// The varyings `a_0 + l1 (a_1 - a_0) + l2 (a_2 - a_0)` for
    /// barycentrics in 0.30.
    #[inline(always)]
    fn varyings_at(&self, l1: i64, l2: i64) -> [Fx; N] {
        let mut out = [Fx::ZERO; N];
        for (i, o) in out.iter_mut().enumerate() {
            let off = l1.wrapping_mul(self.d1[i]).wrapping_add(l2.wrapping_mul(self.d2[i]));
            *o = Fx::from_bits(saturate_i32(self.a0[i] + value(off)));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::Spans;
    use crate::setup::{CullMode, FrontFace, WindowVertex};
    use crate::target::PixelRect;

    /// The quotient rule evaluated exactly (`i128` long division), the
    /// reference for the reciprocal form used per pixel.
    fn exact(it: &Interpolants<2>, c: &Cursor<2>, i: usize) -> (i64, i64) {
        let q = c.persp[2].max(1) as i128;
        let d = |k: usize, dx: bool| -> i64 {
            let (db, dq) = if dx { (it.persp[k].dx, it.persp[2].dx) } else { (it.persp[k].dy, it.persp[2].dy) };
            let num = db as i128 * q - c.persp[k] as i128 * dq as i128;
            crate::math::wide::div_shift_round(num, q * q, BARY_BITS).map_or(0, crate::math::wide::saturate_i64)
        };
        let dv = |dx: bool| {
            ((d(0, dx) as i128 * it.d1[i] as i128 + d(1, dx) as i128 * it.d2[i] as i128) >> BARY_BITS) as i64
        };
        (dv(true), dv(false))
    }

    #[test]
    fn perspective_derivatives_match_the_exact_quotient_rule() {
        let clip = PixelRect::new(0, 0, 256, 256).unwrap();
        let mut s = 0x0bad_5eedu32;
        let mut rnd = move |n: u32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s % n
        };
        let (mut worst, mut checked) = (0i64, 0u32);
        for _ in 0..60 {
            let w: [i32; 3] = core::array::from_fn(|_| rnd(40 << 16) as i32 + (1 << 13)); // 0.125 .. 40
            let ratio = (w[0].max(w[1]).max(w[2]) / w[0].min(w[1]).min(w[2])) as i64 + 1;
            let v: [WindowVertex<2>; 3] = core::array::from_fn(|k| {
                let uv = [Fx::from_bits(rnd(1 << 23) as i32 - (1 << 22)), Fx::from_bits(rnd(1 << 17) as i32)];
                let p = WindowVertex::new(rnd(256 * 256) as i32, rnd(256 * 256) as i32, crate::target::Depth(0), uv);
                p.with_w(Fx::from_bits(w[k]))
            });
            let Some(t) = TriangleSetup::new(v, [Fx::ZERO; 2], CullMode::None, FrontFace::Ccw, &clip) else {
                continue;
            };
            let it = Interpolants::new(&t, Interpolation::Perspective);
            for span in Spans::new(&t) {
                let mut c = it.start(t.barycentrics().at(span.x0, span.y), (span.x1 - span.x0) as u32);
                for _ in span.x0..span.x1 {
                    for i in 0..2 {
                        let [(fx_, fy_)] = it.derivatives(&c, [i]);
                        let (ex, ey) = exact(&it, &c, i);
                        let err =
                            |f: Fx, e: i64| (f.to_bits() as i64 - e.clamp(i32::MIN as i64, i32::MAX as i64)).abs();
                        // One step of rounding plus the relative error of 1/Q: Q
                        // loses its bits below 2^-30 (as for the varyings), and
                        // Q >= 2^29 / (w_max / w_min) inside the triangle.
                        let tol = |e: i64| 1 + e.abs() * ratio / (1 << 28);
                        assert!(err(fx_, ex) <= tol(ex) && err(fy_, ey) <= tol(ey), "{fx_} {fy_} vs {ex} {ey}");
                        worst = worst.max(err(fx_, ex)).max(err(fy_, ey));
                        checked += 1;
                    }
                    it.step(&mut c);
                }
            }
        }
        assert!(checked > 50_000, "{checked}");
        std::eprintln!("worst derivative difference: {worst} steps over {checked}");
    }
}
