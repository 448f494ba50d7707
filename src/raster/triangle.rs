//! Filling a set-up triangle: spans, early depth test, fragment shader,
//! colour and depth writes.

use super::interpolate::{Cursor, Interpolants};
use super::span::Spans;
use super::RasterState;
use crate::color::Merge;
use crate::fragment::{Fragment, FragmentShader};
use crate::setup::TriangleSetup;
use crate::target::{DepthFormat, Framebuffer};

/// Rasterizes `t` into `fb`; returns the number of fragments written.
///
/// The triangle's bounding box must lie inside `fb`'s colour buffer (the
/// callers clip it there); rows or columns outside are skipped, never
/// written out of bounds.
pub(crate) fn fill<const N: usize, C, D, FS>(
    t: &TriangleSetup<N>,
    fb: &mut Framebuffer<'_, C, D>,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let interp = Interpolants::new(t, state.interpolation);
    let ox = fb.color.rect().x0();
    let mut written = 0u32;
    let front_facing = t.front_facing();
    let bary = t.barycentrics();
    let ds = state.depth;
    let clip = super::clip_rect(fb, state);
    let (color, depth) = fb.split();
    let mut depth = depth;
    for span in Spans::within(t, &clip) {
        let (a, b) = ((span.x0 - ox) as usize, (span.x1 - ox) as usize);
        let Some(crow) = color.row_mut(span.y).and_then(|r| r.get_mut(a..b)) else { continue };
        let mut cur = interp.start(bary.at(span.x0, span.y), (span.x1 - span.x0) as u32);
        let mut x = span.x0;
        let blend = state.blend;
        let shade = |cur: &Cursor<N>, x: i32, depth| -> Option<FS::Color> {
            let frag = Fragment::with_source(x, span.y, depth, front_facing, interp.varyings(cur), &interp, cur);
            shader.shade(&frag)
        };
        match depth.as_mut().and_then(|d| d.row_mut(span.y)).and_then(|r| r.get_mut(a..b)) {
            Some(drow) => {
                for (c, d) in crow.iter_mut().zip(drow.iter_mut()) {
                    let z = interp.depth(&cur);
                    let zs = D::from_depth(z);
                    if ds.func.passes(zs, *d) {
                        if let Some(col) = shade(&cur, x, z) {
                            C::merge(c, col, blend);
                            if ds.write {
                                *d = zs;
                            }
                            written += 1;
                        }
                    }
                    interp.step(&mut cur);
                    x += 1;
                }
            }
            None => {
                for c in crow.iter_mut() {
                    if let Some(col) = shade(&cur, x, interp.depth(&cur)) {
                        C::merge(c, col, blend);
                        written += 1;
                    }
                    interp.step(&mut cur);
                    x += 1;
                }
            }
        }
    }
    written
}
