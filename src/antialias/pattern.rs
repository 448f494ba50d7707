//! Sample positions inside a pixel: the ordered grids of supersampling and
//! the standard multisample patterns.
//!
//! Positions are offsets from the pixel centre in sub-pixels (1/256 pixel,
//! the grid vertices are snapped to), `(dx, dy)` with y down, each inside
//! the pixel: `-128 < dx, dy < 128`.

/// The ordered grid of supersampling: `k x k` samples at the centres of
/// the cells of a `k x k` subdivision of the pixel, i.e. exactly the pixel
/// centres of the image at `k` times the resolution.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SupersampleGrid {
    /// 2 x 2 samples (4 per pixel), offsets `+-64`.
    #[default]
    X2,
    /// 4 x 4 samples (16 per pixel), offsets `+-32`, `+-96`.
    X4,
}

impl SupersampleGrid {
    /// Samples along each axis, `k`.
    #[must_use]
    pub const fn factor(self) -> u32 {
        match self {
            Self::X2 => 2,
            Self::X4 => 4,
        }
    }

    /// Offset of sample `s`: column `a = s mod k`, row `b = s / k` of the
    /// grid, at `((2a + 1) 128 / k - 128, (2b + 1) 128 / k - 128)`; the
    /// centre for `s >= k^2` (no such sample).
    #[must_use]
    pub const fn offset(self, s: usize) -> (i32, i32) {
        let k = self.factor() as i32;
        if s >= (k * k) as usize {
            return (0, 0);
        }
        let (a, b) = ((s as i32) % k, (s as i32) / k);
        ((2 * a + 1) * 128 / k - 128, (2 * b + 1) * 128 / k - 128)
    }
}

/// The standard multisample patterns of Direct3D 10.1 and later (also what
/// Vulkan's standard sample locations and most OpenGL drivers use).
///
/// In 1/16 pixel from the centre (y down):
///
/// | pattern | positions |
/// |---|---|
/// | 4 samples | (-2, -6), (6, -2), (-6, 2), (2, 6) |
/// | 8 samples | (1, -3), (-1, 3), (5, 1), (-3, -5), (-5, 5), (-7, -1), (3, 7), (7, -7) |
///
/// The 4-sample pattern is a rotated grid: every sample has its own row
/// and its own column, so a nearly horizontal or nearly vertical edge
/// crosses 5 coverage levels (0 to 4 samples), where a 2 x 2 ordered grid
/// has 3. The 8-sample pattern likewise has 8 distinct rows and columns.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum MultisamplePattern {
    /// 4 samples, rotated grid.
    #[default]
    Standard4,
    /// 8 samples.
    Standard8,
}

/// The standard 4-sample positions in 1/16 pixel.
const STANDARD_4: [(i32, i32); 4] = [(-2, -6), (6, -2), (-6, 2), (2, 6)];
/// The standard 8-sample positions in 1/16 pixel.
const STANDARD_8: [(i32, i32); 8] = [(1, -3), (-1, 3), (5, 1), (-3, -5), (-5, 5), (-7, -1), (3, 7), (7, -7)];

impl MultisamplePattern {
    /// Samples per pixel.
    #[must_use]
    pub const fn count(self) -> usize {
        match self {
            Self::Standard4 => 4,
            Self::Standard8 => 8,
        }
    }

    /// Offset of sample `s` in sub-pixels (the table above times 16); the
    /// centre for `s >= count`.
    #[must_use]
    pub const fn offset(self, s: usize) -> (i32, i32) {
        let table: &[(i32, i32)] = match self {
            Self::Standard4 => &STANDARD_4,
            Self::Standard8 => &STANDARD_8,
        };
        if s >= table.len() {
            return (0, 0);
        }
        (table[s].0 * 16, table[s].1 * 16)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_lie_inside_the_pixel_on_distinct_rows_and_columns() {
        assert_eq!(SupersampleGrid::X2.offset(0), (-64, -64));
        assert_eq!(SupersampleGrid::X2.offset(3), (64, 64));
        assert_eq!(SupersampleGrid::X4.offset(6), (32, -32));
        assert_eq!(MultisamplePattern::Standard4.offset(1), (96, -32));
        for p in [MultisamplePattern::Standard4, MultisamplePattern::Standard8] {
            let o: std::vec::Vec<_> = (0..p.count()).map(|s| p.offset(s)).collect();
            for (i, a) in o.iter().enumerate() {
                assert!(a.0.abs() < 128 && a.1.abs() < 128);
                for b in &o[i + 1..] {
                    assert!(a.0 != b.0 && a.1 != b.1, "{p:?}: {a:?} and {b:?} share a row or column");
                }
            }
            // Centred: the positions average to the pixel centre.
            assert_eq!(o.iter().fold((0, 0), |s, a| (s.0 + a.0, s.1 + a.1)), (0, 0));
        }
    }
}
