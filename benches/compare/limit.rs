//! The "limit" row: an ideal span loop over the same pixels fixel visits —
//! depth compare and write, Gouraud colour stepped in 8.16 and packed, no
//! triangle setup, no edge tests, no per-span interpolation setup beyond
//! reading the run's start values and steps. Its time is a floor for any
//! rasterizer that writes these fragments one by one on this machine; fixel's
//! time divided into it is the fraction of that floor fixel reaches.

use fixel::prelude::*;
use fixel::target::DepthFormat;

use crate::fixel_side::Pixel;
use crate::harness::{Counts, Renderer};

/// A run of consecutive pixels on one row, with the depth and colour at its
/// first and last pixel (as fixel computed them).
#[derive(Clone, Copy, Debug)]
pub struct Run {
    pub y: i32,
    pub x0: i32,
    pub len: u32,
    z0: u32,
    z1: u32,
    c0: [i32; 3],
    c1: [i32; 3],
}

impl Run {
    /// A one-pixel run.
    pub fn start(x: i32, y: i32, z: u32, c: [i32; 3]) -> Self {
        Self { y, x0: x, len: 1, z0: z, z1: z, c0: c, c1: c }
    }

    /// The next pixel of the run.
    pub fn extend(&mut self, z: u32, c: [i32; 3]) {
        self.len += 1;
        self.z1 = z;
        self.c1 = c;
    }
}

/// A run as the loop reads it: start offset, length, start values, steps.
#[derive(Clone, Copy, Debug)]
struct Span {
    offset: usize,
    len: usize,
    z: u32,
    dz: u32,
    c: [i32; 3],
    dc: [i32; 3],
}

/// Packing 8.16 channels into a colour format, by shifts (truncating).
pub trait Pack: Copy + 'static {
    fn pack(r: i32, g: i32, b: i32) -> Self;
}

impl Pack for Rgba8888 {
    #[inline(always)]
    fn pack(r: i32, g: i32, b: i32) -> Self {
        Rgba8888::new((r >> 16) as u8, (g >> 16) as u8, (b >> 16) as u8, 255)
    }
}

impl Pack for Rgb565 {
    #[inline(always)]
    fn pack(r: i32, g: i32, b: i32) -> Self {
        Rgb565::new((r >> 19) as u8, (g >> 18) as u8, (b >> 19) as u8)
    }
}

/// The ideal span loop over `C` colour and `D` depth buffers.
pub struct Limit<C, D> {
    spans: Vec<Span>,
    color: Vec<C>,
    depth: Vec<D>,
    clear: C,
    fragments: u64,
}

impl<C: Pack + FromColor<Rgb888>, D: DepthFormat> Limit<C, D> {
    /// The loop over `runs` in a `w x h` frame.
    pub fn new(runs: &[Run], w: u32, h: u32) -> Self {
        let spans = runs
            .iter()
            .map(|r| {
                let n = (r.len.max(2) - 1) as i64;
                let step = |a: i64, b: i64| ((b - a) / n) as i32;
                Span {
                    offset: r.y as usize * w as usize + r.x0 as usize,
                    len: r.len as usize,
                    z: r.z0,
                    dz: step(r.z0 as i64, r.z1 as i64) as u32,
                    c: r.c0,
                    dc: core::array::from_fn(|k| step(r.c0[k] as i64, r.c1[k] as i64)),
                }
            })
            .collect();
        let clear = C::from_color(Rgb888::new(0x20, 0x20, 0x20));
        let n = (w * h) as usize;
        Self { spans, color: vec![clear; n], depth: vec![D::FAR; n], clear, fragments: 0 }
    }

    fn run(&mut self) -> u64 {
        let mut written = 0;
        for s in &self.spans {
            let (Some(cs), Some(ds)) =
                (self.color.get_mut(s.offset..s.offset + s.len), self.depth.get_mut(s.offset..s.offset + s.len))
            else {
                continue;
            };
            let (mut z, mut c) = (s.z, s.c);
            for (p, d) in cs.iter_mut().zip(ds.iter_mut()) {
                let zs = D::from_depth(Depth(z));
                if zs <= *d {
                    *d = zs;
                    *p = C::pack(c[0], c[1], c[2]);
                    written += 1;
                }
                z = z.wrapping_add(s.dz);
                c = [c[0].wrapping_add(s.dc[0]), c[1].wrapping_add(s.dc[1]), c[2].wrapping_add(s.dc[2])];
            }
        }
        written
    }
}

impl<C: Pack + Pixel, D: DepthFormat> Renderer for Limit<C, D> {
    fn clear(&mut self) {
        self.color.fill(self.clear);
        self.depth.fill(D::FAR);
    }

    fn draw(&mut self) {
        self.fragments = self.run();
    }

    fn count(&mut self) -> Counts {
        self.clear();
        self.draw();
        Counts { fragments: self.fragments, covered: self.depth.iter().filter(|d| **d != D::FAR).count() as u64 }
    }

    fn rgb(&self) -> Vec<[u8; 3]> {
        self.color.iter().map(|c| c.to_rgb8()).collect()
    }
}
