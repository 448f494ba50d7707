//! [`Framebuffer`]: a colour buffer with an optional depth buffer.

use super::{ColorBuffer, DepthBuffer, DepthFormat};
use crate::Error;

/// The render target of a draw: a colour buffer and, optionally, a depth
/// buffer covering the same frame pixels.
#[derive(Debug)]
pub struct Framebuffer<'a, C, D = u16> {
    /// The colour attachment.
    pub color: ColorBuffer<'a, C>,
    depth: Option<DepthBuffer<'a, D>>,
}

impl<'a, C: Copy, D: DepthFormat> Framebuffer<'a, C, D> {
    /// A framebuffer with a depth buffer; [`Error::AttachmentMismatch`] unless
    /// both cover the same frame rectangle.
    pub fn new(color: ColorBuffer<'a, C>, depth: DepthBuffer<'a, D>) -> Result<Self, Error> {
        if color.rect() != depth.rect() {
            return Err(Error::AttachmentMismatch);
        }
        Ok(Self { color, depth: Some(depth) })
    }

    /// Clears colour to `color` and depth (if any) to the far plane.
    pub fn clear(&mut self, color: C) {
        self.color.clear(color);
        if let Some(d) = &mut self.depth {
            d.clear(D::FAR);
        }
    }

    /// The depth attachment, if any.
    #[must_use]
    pub fn depth(&self) -> Option<&DepthBuffer<'a, D>> {
        self.depth.as_ref()
    }

    /// The depth attachment for writing, if any.
    pub fn depth_mut(&mut self) -> Option<&mut DepthBuffer<'a, D>> {
        self.depth.as_mut()
    }

    /// Both attachments at once, for the rasterizer.
    pub(crate) fn split(&mut self) -> (&mut ColorBuffer<'a, C>, Option<&mut DepthBuffer<'a, D>>) {
        (&mut self.color, self.depth.as_mut())
    }
}

impl<'a, C: Copy> Framebuffer<'a, C, u16> {
    /// A framebuffer with no depth buffer: every fragment passes the depth
    /// test and draw order decides visibility.
    #[must_use]
    pub fn color_only(color: ColorBuffer<'a, C>) -> Self {
        Self { color, depth: None }
    }
}
