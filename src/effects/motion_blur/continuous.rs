//! Continuous (image-space) motion blur (lecture 15: "for each pixel:
//! compute how pixel moves over time ... sample line along that direction,
//! accumulate color values"), centred on the pixel ("blur centred").
//!
//! # Method
//! A pixel's own velocity only blurs the pixels of the moving object, so
//! its smear would stop at its silhouette. As in McGuire et al. 2012
//! ("A reconstruction filter for plausible motion blur"), the frame is cut
//! into 8 x 8 tiles, each tile keeps its largest velocity (clamped to 16
//! pixels, so a smear reaches at most one tile away), and every pixel
//! samples along the largest velocity `v_n` of the 3 x 3 tiles around it:
//! `n` samples at `p + ((k + 1/2) / n - 1/2) v_n`, plus the pixel itself.
//! A sample `q` at distance `d` contributes its colour when
//!
//! - `q` is in front of `p` and its own motion covers `p`
//!   (`|v_q| / 2 >= d`): a moving object smears over what is behind it;
//! - `q` is level with or behind `p` and `p`'s motion covers `q`
//!   (`|v_p| / 2 >= d`): the surroundings show through a moving object's
//!   blurred edge;
//!
//! and otherwise the sample takes `p`'s own colour, so a static pixel
//! keeps its colour except for the share of the exposure a moving object
//! in front spends over it. The result is the average of the `n + 1`
//! colours, rounded once per 8-bit channel.
//!
//! This avoids the notes' colour bleeding: a static (sharp) foreground
//! never enters a moving background's average (first rule: its motion
//! covers nothing), and a moving background never enters a static
//! foreground pixel (second rule: it does not move). "In front" means
//! nearer by more than `depth_epsilon` (so a sloped surface is level with
//! itself).

use super::Velocity;
use crate::color::{FromColor, Rgba8888};
use crate::math::fixed_point::isqrt_u64;
use crate::target::{ColorBuffer, DepthBuffer, DepthFormat, Surface};
use crate::Error;

use crate::effects::tile_max::{tile_count, TileMax, TILE};

/// The largest velocity length used, in pixels (two tiles' reach: a smear
/// is centred, so it extends at most one tile each way).
pub const MAX_BLUR: u32 = 2 * TILE;

const MAX_LEN: u32 = MAX_BLUR << Velocity::FRAC_BITS;

/// Settings of [`blur_along_velocity`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VelocityBlur {
    /// Samples along the velocity besides the pixel itself, 1..=32.
    pub samples: u8,
    /// How much nearer (window depth, 0.32) a sample must be to count as
    /// in front.
    pub depth_epsilon: u32,
}

impl Default for VelocityBlur {
    fn default() -> Self {
        Self { samples: 8, depth_epsilon: 1 << 22 }
    }
}

/// Tile maxima entries [`blur_along_velocity`] needs for a
/// `width x height` frame: `ceil(width / 8) ceil(height / 8)`.
#[must_use]
pub const fn tile_max_len(width: u32, height: u32) -> usize {
    tile_count(width, height)
}

fn clamped(v: Velocity) -> Velocity {
    let l2 = v.length_squared();
    if l2 <= MAX_LEN * MAX_LEN {
        return v;
    }
    let len = isqrt_u64(l2 as u64) as i32;
    let s = |c: i16| (c as i32 * MAX_LEN as i32 / len) as i16;
    Velocity { x: s(v.x), y: s(v.y) }
}

/// Blurs `src` along the motion in `velocity` into `dst` (see the
/// [module docs](self)); `depth` separates foreground from background and
/// `tiles` (at least [`tile_max_len`] entries) is scratch memory.
///
/// All four surfaces must cover the same frame rectangle
/// ([`Error::AttachmentMismatch`]); [`Error::ScratchTooSmall`] for short
/// `tiles`, [`Error::OutOfRange`] for a sample count outside 1..=32.
pub fn blur_along_velocity<C, D>(
    src: &ColorBuffer<'_, C>,
    depth: &DepthBuffer<'_, D>,
    velocity: &Surface<'_, Velocity>,
    tiles: &mut [Velocity],
    dst: &mut ColorBuffer<'_, C>,
    settings: &VelocityBlur,
) -> Result<(), Error>
where
    C: Copy + FromColor<Rgba8888>,
    Rgba8888: FromColor<C>,
    D: DepthFormat,
{
    let r = src.rect();
    if depth.rect() != r || velocity.rect() != r || dst.rect() != r {
        return Err(Error::AttachmentMismatch);
    }
    let n = settings.samples as i64;
    if !(1..=32).contains(&n) {
        return Err(Error::OutOfRange);
    }
    let longer = |a: &Velocity, b: &Velocity| a.length_squared() > b.length_squared();
    let moving = |x: i32, y: i32| clamped(velocity.get(x, y).unwrap_or_default());
    let tiles = TileMax::build(r, tiles, Velocity::ZERO, moving, longer)?;
    let at = |x: i32, y: i32| (x.clamp(r.x0(), r.x1() - 1), y.clamp(r.y0(), r.y1() - 1));
    let eps = settings.depth_epsilon;
    for y in r.y0()..r.y1() {
        for x in r.x0()..r.x1() {
            let vn = tiles.around(x, y, Velocity::ZERO, longer);
            let centre = src.get(x, y).unwrap_or_else(|| C::from_color(Rgba8888::BLACK));
            // Below half a pixel nothing moves visibly.
            if vn.length_squared() < 64 {
                dst.set(x, y, centre);
                continue;
            }
            let vp = clamped(velocity.get(x, y).unwrap_or_default());
            let zp = depth.get(x, y).map_or(u32::MAX, |d| d.to_depth().0);
            let c = Rgba8888::from_color(centre);
            let mut sum = [c.r as u32, c.g as u32, c.b as u32];
            let count = n as u32 + 1;
            for k in 0..n {
                // Offset (2k + 1 - n) / 2n of v_n, in 1/16 pixel, then to
                // the nearest pixel.
                let off = |c: i16| (c as i64 * (2 * k + 1 - n)).div_euclid(2 * n);
                let (ox, oy) = (off(vn.x), off(vn.y));
                let d2 = (ox * ox + oy * oy) as u64; // (1/16 px)^2
                let (qx, qy) = at(x + ((ox + 8) >> 4) as i32, y + ((oy + 8) >> 4) as i32);
                let vq = clamped(velocity.get(qx, qy).unwrap_or_default());
                let zq = depth.get(qx, qy).map_or(u32::MAX, |d| d.to_depth().0);
                let covers = |v: Velocity| v.length_squared() as u64 >= 4 * d2;
                let front = zq.saturating_add(eps) < zp;
                let q = if (front && covers(vq)) || (!front && covers(vp)) {
                    Rgba8888::from_color(src.get(qx, qy).unwrap_or(centre))
                } else {
                    c
                };
                sum = [sum[0] + q.r as u32, sum[1] + q.g as u32, sum[2] + q.b as u32];
            }
            let avg = |s: u32| ((2 * s + count) / (2 * count)) as u8;
            dst.set(x, y, C::from_color(Rgba8888::opaque(avg(sum[0]), avg(sum[1]), avg(sum[2]))));
        }
    }
    Ok(())
}
