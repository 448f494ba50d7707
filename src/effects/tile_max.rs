//! [`TileMax`]: the largest value of each 8 x 8 tile of a frame, and of the
//! 3 x 3 tiles around a pixel — the neighbourhood maximum that lets an
//! image-space blur (depth of field's CoC, motion blur's velocity) reach
//! beyond the pixels that carry it, as in McGuire et al. 2012.
//!
//! Memory: one `T` per tile, `ceil(w / 8) ceil(h / 8)` (1200 tiles for
//! 320 x 240), in caller scratch.

use crate::target::PixelRect;
use crate::Error;

/// Tile side in pixels.
pub const TILE: u32 = 8;

/// Tiles of a `width x height` frame: `ceil(width / 8) ceil(height / 8)`.
#[must_use]
pub const fn tile_count(width: u32, height: u32) -> usize {
    (width.div_ceil(TILE) as usize).saturating_mul(height.div_ceil(TILE) as usize)
}

/// Per-tile maxima of a frame rectangle, in caller memory.
#[derive(Debug)]
pub(crate) struct TileMax<'a, T> {
    tiles: &'a mut [T],
    rect: PixelRect,
    across: i32,
    down: i32,
}

impl<'a, T: Copy> TileMax<'a, T> {
    /// The maxima of `value(x, y)` over the tiles of `rect` under the
    /// order `greater`, starting from `zero`; [`Error::ScratchTooSmall`]
    /// when `tiles` is shorter than [`tile_count`].
    pub fn build(
        rect: PixelRect,
        tiles: &'a mut [T],
        zero: T,
        mut value: impl FnMut(i32, i32) -> T,
        greater: impl Fn(&T, &T) -> bool,
    ) -> Result<Self, Error> {
        let needed = tile_count(rect.width(), rect.height());
        if tiles.len() < needed {
            return Err(Error::ScratchTooSmall { needed, available: tiles.len() });
        }
        let tiles = &mut tiles[..needed];
        tiles.fill(zero);
        let across = rect.width().div_ceil(TILE) as i32;
        for y in rect.y0()..rect.y1() {
            let row = (y - rect.y0()) / TILE as i32 * across;
            for x in rect.x0()..rect.x1() {
                let v = value(x, y);
                if let Some(t) = tiles.get_mut((row + (x - rect.x0()) / TILE as i32) as usize) {
                    if greater(&v, t) {
                        *t = v;
                    }
                }
            }
        }
        Ok(Self { tiles, rect, across, down: rect.height().div_ceil(TILE) as i32 })
    }

    /// The largest value of the 3 x 3 tiles around pixel `(x, y)`.
    pub fn around(&self, x: i32, y: i32, zero: T, greater: impl Fn(&T, &T) -> bool) -> T {
        let (tx, ty) = ((x - self.rect.x0()) / TILE as i32, (y - self.rect.y0()) / TILE as i32);
        let mut best = zero;
        for j in (ty - 1).max(0)..=(ty + 1).min(self.down - 1) {
            for i in (tx - 1).max(0)..=(tx + 1).min(self.across - 1) {
                if let Some(t) = self.tiles.get((j * self.across + i) as usize) {
                    if greater(t, &best) {
                        best = *t;
                    }
                }
            }
        }
        best
    }
}
