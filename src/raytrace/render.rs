//! Rendering into fixel's colour buffers: one call per frame (or band),
//! and the progressive accumulation of path-traced samples.

use super::sampling::jittered;
use super::{Camera, Intersector, RayStats, Rng, Tracer};
use crate::color::{FromColor, RgbFx};
use crate::math::Fx;
use crate::target::{ColorBuffer, PixelRect};
use crate::Error;

/// Traces every pixel of `target` (a whole frame, or a band placed with
/// [`Surface::with_origin`](crate::target::Surface::with_origin)) through
/// `camera` and writes the rounded colour: the same buffers the rasterizer
/// draws into. With [`Settings::pixel_samples`](super::Settings) `n > 1`,
/// each pixel averages `n x n` jittered rays. Returns the work done.
pub fn render<C, I, const L: usize>(
    tracer: &mut Tracer<'_, I, L>,
    camera: &Camera,
    target: &mut ColorBuffer<'_, C>,
) -> RayStats
where
    C: Copy + FromColor<RgbFx>,
    I: Intersector,
{
    let before = tracer.stats;
    let rect = target.rect();
    let n = tracer.settings.pixel_samples.max(1) as u32;
    for y in rect.y0()..rect.y1() {
        for x in rect.x0()..rect.x1() {
            let mut rng = Rng::for_pixel(tracer.settings.seed, x, y, 0);
            let color = if n == 1 {
                camera.primary(x, y).map_or(tracer.scene.background, |r| tracer.trace(&r, &mut rng))
            } else {
                let mut sum = [0i64; 3];
                for i in 0..n {
                    for j in 0..n {
                        let (s, t) = jittered(i, j, n, &mut rng);
                        let c = pixel_ray(camera, x, y, s, t)
                            .map_or(tracer.scene.background, |r| tracer.trace(&r, &mut rng));
                        for (a, v) in sum.iter_mut().zip(c.to_array()) {
                            *a += v.to_bits() as i64;
                        }
                    }
                }
                RgbFx::from_array(sum.map(|v| Fx::from_bits((v / (n * n) as i64) as i32)))
            };
            target.set(x, y, C::from_color(color));
        }
    }
    tracer.stats.since(&before)
}

fn pixel_ray(camera: &Camera, x: i32, y: i32, s: Fx, t: Fx) -> Option<super::Ray> {
    let at = |p: i32, f: Fx| Fx::from_bits(p.saturating_mul(1 << 16).saturating_add(f.to_bits()));
    camera.ray_through(at(x, s), at(y, t))
}

/// Sums of path-traced samples per pixel in caller memory, for the
/// progressive Monte Carlo mode: each [`add_pass`](Self::add_pass) adds one
/// sample (a jittered primary ray and one path) to every pixel, and
/// [`resolve`](Self::resolve) writes the averages to a colour buffer at any
/// time, so the image sharpens as passes accumulate.
///
/// Each sample is clamped to `[0, 1]` per channel before it is added (16.16,
/// at most 2^16), so a `u32` sum holds 65535 samples exactly.
#[derive(Debug)]
pub struct Accumulator<'a> {
    sums: &'a mut [[u32; 3]],
    rect: PixelRect,
    samples: u32,
}

impl<'a> Accumulator<'a> {
    /// The largest number of passes.
    pub const MAX_SAMPLES: u32 = 65535;

    /// Zeroed sums for the pixels of `rect`; [`Error::BufferSize`] unless
    /// `sums` has one entry per pixel.
    pub fn new(sums: &'a mut [[u32; 3]], rect: PixelRect) -> Result<Self, Error> {
        let expected = rect.width() as usize * rect.height() as usize;
        if sums.len() != expected {
            return Err(Error::BufferSize { expected, actual: sums.len() });
        }
        sums.fill([0; 3]);
        Ok(Self { sums, rect, samples: 0 })
    }

    /// Samples per pixel so far.
    #[must_use]
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// Adds one path sample to every pixel; [`Error::CapacityExceeded`]
    /// after [`MAX_SAMPLES`](Self::MAX_SAMPLES) passes.
    pub fn add_pass<I: Intersector, const L: usize>(
        &mut self,
        tracer: &mut Tracer<'_, I, L>,
        camera: &Camera,
    ) -> Result<(), Error> {
        if self.samples >= Self::MAX_SAMPLES {
            return Err(Error::CapacityExceeded);
        }
        let w = self.rect.width() as usize;
        for (k, sum) in self.sums.iter_mut().enumerate() {
            let x = self.rect.x0() + (k % w) as i32;
            let y = self.rect.y0() + (k / w) as i32;
            let mut rng = Rng::for_pixel(tracer.settings.seed, x, y, self.samples.wrapping_add(1));
            let (s, t) = (rng.unit(), rng.unit());
            let c = pixel_ray(camera, x, y, s, t)
                .map_or(tracer.scene.background, |r| tracer.trace_path(&r, &mut rng))
                .clamp_unit();
            for (a, v) in sum.iter_mut().zip(c.to_array()) {
                *a += v.to_bits() as u32;
            }
        }
        self.samples += 1;
        Ok(())
    }

    /// Writes the average of the samples so far into `target` (pixels of
    /// `target` outside the accumulator's rectangle are left alone).
    pub fn resolve<C: Copy + FromColor<RgbFx>>(&self, target: &mut ColorBuffer<'_, C>) {
        let n = self.samples.max(1) as u64;
        let w = self.rect.width() as usize;
        for (k, sum) in self.sums.iter().enumerate() {
            let x = self.rect.x0() + (k % w) as i32;
            let y = self.rect.y0() + (k / w) as i32;
            let avg = sum.map(|v| Fx::from_bits(((v as u64 + n / 2) / n) as i32));
            target.set(x, y, C::from_color(RgbFx::from_array(avg)));
        }
    }
}
