//! Depth of field (lecture 15): "approximate DoF by blurring image based on
//! depth buffer values" — compute the circle of confusion (CoC) per pixel
//! from the depth buffer and a thin-lens model, and blur with a window
//! whose size follows the CoC.
//!
//! # The circle of confusion
//! A thin lens of focal length `F` and aperture diameter `A` focused at
//! eye distance `z_f` images a point at distance `z` as a disc of diameter
//! `c(z) = A F |z - z_f| / (z (z_f - F)) = K |1 - z_f / z|` on the sensor,
//! where `K = A F / (z_f - F)` is the blur of a point at infinity. For a
//! perspective projection with near and far planes `n`, `f`, the window
//! depth `d` gives `1/z = 1/n - d (1/n - 1/f)` (both clip-space
//! conventions), so `c` is *linear* in `d` about the focal plane's window
//! depth `d_f`:
//!
//! `c(d) = |B (d - d_f)|`, `B = K z_f (1/n - 1/f)`, `d_f = (1/n - 1/z_f) / (1/n - 1/f)`
//!
//! — one multiply per pixel, and exactly zero at the focus distance.
//! [`CircleOfConfusion`] holds `B` (in pixels) and `d_f`.
//!
//! # The blur and the artefacts
//! Each output pixel `p` averages the pixels `q` within the largest CoC
//! radius of the 8 x 8 tiles around it (at most [`MAX_RADIUS`] pixels),
//! each weighted by how much of it reaches `p`: `w = clamp(r - |p - q| +
//! 1/2, 0, 1)` with
//!
//! - `r = r_q` when `q` is in front of `p` (by more than `depth_epsilon`):
//!   a blurred foreground spreads over what is behind it, by its own CoC;
//! - `r = min(r_p, r_q)` otherwise: a pixel gathers from its own blur
//!   circle, but only from neighbours at least as blurred.
//!
//! This is the "scatter as gather" remedy for the notes' colour bleeding: a
//! sharp (in-focus) foreground object has `r_q = 0` and so never leaks onto
//! the blurred background behind it, and a blurred background never leaks
//! into the sharp object (`min(r_p, r_q) = 0`), so silhouettes of in-focus
//! objects stay crisp. The weights are integers (1/16 steps), the sums
//! exact, each channel divided once, rounded.
//!
//! Memory on a 320 x 240 frame: the output colour buffer (150 KiB in
//! Rgb565, the input must stay intact while it is read) and the tile
//! maxima, [`DepthOfField::tile_len`] `u16`s (2.4 KiB); the CoC is
//! recomputed from depth, not stored. The anti-aliasing module's
//! convolution filters use a fixed kernel; this gather's window changes
//! per pixel, so it is its own loop. It averages in 8-bit channels
//! (`FromColor<Rgba8888>`); reading through
//! [`PixelChannels`](crate::antialias::PixelChannels) would round at the
//! format's own depth instead (not done yet).

use super::tile_max::{tile_count, TileMax};
use crate::color::{FromColor, Rgba8888};
use crate::math::Fx;
use crate::target::{ColorBuffer, Depth, DepthBuffer, DepthFormat};
use crate::Error;

/// The largest blur radius, in pixels (a 17 x 17 window).
pub const MAX_RADIUS: u32 = 8;

/// The thin-lens circle of confusion as a function of window depth (see
/// the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CircleOfConfusion {
    /// `B`: CoC diameter in 1/65536 pixel per unit of window depth.
    slope: i64,
    /// `d_f`: the focal plane's window depth.
    focus: Depth,
}

impl CircleOfConfusion {
    /// The CoC of a lens focused at eye distance `focus` whose blur of a
    /// point at infinity is `blur_at_infinity` pixels (the diameter `K`),
    /// for a perspective projection with planes `near`, `far`.
    ///
    /// [`Error::InvalidProjection`] unless `0 < near < focus < far`;
    /// [`Error::OutOfRange`] for a negative blur or a slope beyond 32767
    /// pixels per unit depth.
    pub fn new(near: Fx, far: Fx, focus: Fx, blur_at_infinity: Fx) -> Result<Self, Error> {
        if !(Fx::ZERO < near && near < focus && focus < far) {
            return Err(Error::InvalidProjection);
        }
        if blur_at_infinity < Fx::ZERO {
            return Err(Error::OutOfRange);
        }
        let (n, f, z, k) = (
            near.to_bits() as i128,
            far.to_bits() as i128,
            focus.to_bits() as i128,
            blur_at_infinity.to_bits() as i128,
        );
        // B = K z (f - n) / (n f), in 16.16 pixels.
        let slope = k * z * (f - n) / (n * f);
        if slope > i32::MAX as i128 {
            return Err(Error::OutOfRange);
        }
        // d_f = f (z - n) / (z (f - n)) as 0.32, rounded.
        let num = (f * (z - n)) << 32;
        let den = z * (f - n);
        let d = ((num + den / 2) / den).clamp(0, u32::MAX as i128) as u32;
        Ok(Self { slope: slope as i64, focus: Depth(d) })
    }

    /// The thin lens by its physical parameters, at the API edge: focal
    /// length and sensor height in millimetres, the f-number `N`
    /// (aperture `A = F / N`), the image height in pixels, the focus
    /// distance and the projection's planes in eye units of `unit_mm`
    /// millimetres. Errors as [`new`](Self::new), and
    /// [`Error::NotFinite`] for non-finite inputs.
    #[allow(clippy::too_many_arguments)]
    pub fn from_lens(
        focal_mm: f32,
        f_number: f32,
        sensor_height_mm: f32,
        image_height_px: u32,
        focus: f32,
        near: f32,
        far: f32,
        unit_mm: f32,
    ) -> Result<Self, Error> {
        let z_mm = focus * unit_mm;
        let k_mm = (focal_mm / f_number) * focal_mm / (z_mm - focal_mm);
        let k_px = k_mm / sensor_height_mm * image_height_px as f32;
        let t = crate::math::try_fx;
        Self::new(t(near)?, t(far)?, t(focus)?, t(k_px)?)
    }

    /// The focal plane's window depth `d_f`.
    #[must_use]
    pub const fn focus_depth(&self) -> Depth {
        self.focus
    }

    /// The CoC diameter in pixels at window depth `d`, `|B (d - d_f)|`
    /// (saturating).
    #[must_use]
    pub fn diameter(&self, d: Depth) -> Fx {
        let dd = d.0 as i64 - self.focus.0 as i64; // 0.32, |dd| < 2^32
        let c = ((self.slope as i128 * dd as i128).abs() >> 32) as i64;
        Fx::from_bits(c.min(i32::MAX as i64) as i32)
    }

    /// The CoC radius in 1/16 pixel of a 16-bit window depth `d16` (the
    /// top bits of [`Depth`]), capped at `max` pixels: `|B| |d - d_f| / 2`
    /// in `i64` (`|B| < 2^31`, `|d - d_f| < 2^17`).
    #[inline]
    fn radius16(&self, d16: u32, max: u32) -> u32 {
        let dd = d16 as i64 - (self.focus.0 >> 16) as i64;
        // diameter (16.16) * 16 / 2 = slope * dd / 2^16 >> 13.
        let r = (self.slope * dd).unsigned_abs() >> 29;
        r.min(max as u64 * 16) as u32
    }
}

/// A depth-of-field pass: the CoC model and the blur limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DepthOfField {
    /// The lens.
    pub coc: CircleOfConfusion,
    /// The largest blur radius in pixels, 1..=[`MAX_RADIUS`].
    pub max_radius: u8,
    /// How much nearer (window depth, 0.32) a pixel must be to count as in
    /// front of another.
    pub depth_epsilon: u32,
}

impl DepthOfField {
    /// A pass with the largest radius and a depth epsilon of 2^-12.
    #[must_use]
    pub const fn new(coc: CircleOfConfusion) -> Self {
        Self { coc, max_radius: MAX_RADIUS as u8, depth_epsilon: 1 << 20 }
    }

    /// Tile maxima entries [`apply`](Self::apply) needs for a
    /// `width x height` frame: `ceil(width / 8) ceil(height / 8)`.
    #[must_use]
    pub const fn tile_len(width: u32, height: u32) -> usize {
        tile_count(width, height)
    }

    /// Blurs `src` by the CoC of `depth` into `dst` (see the [module
    /// docs](self)); `tiles` (at least [`tile_len`](Self::tile_len)
    /// entries) is scratch.
    ///
    /// The three surfaces must cover the same frame rectangle
    /// ([`Error::AttachmentMismatch`]); [`Error::ScratchTooSmall`] for
    /// short `tiles`, [`Error::OutOfRange`] for a radius outside
    /// 1..=[`MAX_RADIUS`].
    pub fn apply<C, D>(
        &self,
        src: &ColorBuffer<'_, C>,
        depth: &DepthBuffer<'_, D>,
        tiles: &mut [u16],
        dst: &mut ColorBuffer<'_, C>,
    ) -> Result<(), Error>
    where
        C: Copy + FromColor<Rgba8888>,
        Rgba8888: FromColor<C>,
        D: DepthFormat,
    {
        let r = src.rect();
        if depth.rect() != r || dst.rect() != r {
            return Err(Error::AttachmentMismatch);
        }
        let max = self.max_radius as u32;
        if !(1..=MAX_RADIUS).contains(&max) {
            return Err(Error::OutOfRange);
        }
        let d16 = |d: D| d.to_depth().0 >> 16;
        let radius = |x: i32, y: i32| depth.get(x, y).map_or(0, |d| self.coc.radius16(d16(d), max) as u16);
        let tiles = TileMax::build(r, tiles, 0, radius, |a, b| a > b)?;
        // Distances of the window offsets in 1/16 pixel, once.
        const SIDE: usize = 2 * MAX_RADIUS as usize + 1;
        let mut dist = [[0u16; SIDE]; SIDE];
        for (j, row) in dist.iter_mut().enumerate() {
            for (i, d) in row.iter_mut().enumerate() {
                let (dx, dy) = (i as i64 - MAX_RADIUS as i64, j as i64 - MAX_RADIUS as i64);
                *d = crate::math::fixed_point::isqrt_u64(((dx * dx + dy * dy) as u64) << 8) as u16;
            }
        }
        let eps = self.depth_epsilon >> 16;
        let (x0, w) = (r.x0(), r.width() as i32);
        for y in r.y0()..r.y1() {
            let (Some(src_row), Some(depth_row)) = (src.row(y), depth.row(y)) else { continue };
            for x in r.x0()..r.x1() {
                let window = tiles.around(x, y, 0, |a, b| a > b) as u32;
                let k = (x - x0) as usize;
                let (Some(&centre), Some(&zp)) = (src_row.get(k), depth_row.get(k)) else { continue };
                // Under half a pixel of radius everything is sharp.
                let reach = ((window + 8) / 16).min(max) as i32;
                if reach == 0 {
                    dst.set(x, y, centre);
                    continue;
                }
                let zp = d16(zp);
                let rp = self.coc.radius16(zp, max);
                let c = Rgba8888::from_color(centre);
                let mut sum = [16 * c.r as u32, 16 * c.g as u32, 16 * c.b as u32];
                let mut total = 16u32;
                for dy in -reach..=reach {
                    let qy = (y + dy).clamp(r.y0(), r.y1() - 1);
                    let (Some(srow), Some(zrow)) = (src.row(qy), depth.row(qy)) else { continue };
                    let drow = &dist[(dy + MAX_RADIUS as i32) as usize];
                    for dx in -reach..=reach {
                        if dx == 0 && dy == 0 {
                            continue;
                        }
                        // clamp(r - d + 1/2, 0, 1) in 1/16 steps; d first,
                        // so pixels beyond any radius cost no depth reads.
                        let d = drow[(dx + MAX_RADIUS as i32) as usize] as i32;
                        if d > window as i32 + 8 {
                            continue;
                        }
                        let q = ((x + dx - x0).clamp(0, w - 1)) as usize;
                        let (Some(&cq), Some(&zq)) = (srow.get(q), zrow.get(q)) else { continue };
                        let zq = d16(zq);
                        let rq = self.coc.radius16(zq, max);
                        let rr = if zq + eps < zp { rq } else { rp.min(rq) };
                        let wgt = (rr as i32 - d + 8).clamp(0, 16) as u32;
                        if wgt > 0 {
                            let c = Rgba8888::from_color(cq);
                            total += wgt;
                            sum = [sum[0] + wgt * c.r as u32, sum[1] + wgt * c.g as u32, sum[2] + wgt * c.b as u32];
                        }
                    }
                }
                let avg = |s: u32| ((2 * s + total) / (2 * total)) as u8;
                dst.set(x, y, C::from_color(Rgba8888::opaque(avg(sum[0]), avg(sum[1]), avg(sum[2]))));
            }
        }
        Ok(())
    }
}
