//! [`Framebuffer`]: a colour buffer with optional depth and stencil buffers.

use super::{ColorBuffer, DepthBuffer, DepthFormat, StencilBuffer};
use crate::Error;

/// The render target of a draw: a colour buffer and, optionally, a depth
/// buffer and a stencil buffer covering the same frame pixels.
#[derive(Debug)]
pub struct Framebuffer<'a, C, D = u16> {
    /// The colour attachment.
    pub color: ColorBuffer<'a, C>,
    depth: Option<DepthBuffer<'a, D>>,
    stencil: Option<StencilBuffer<'a>>,
}

impl<'a, C: Copy, D: DepthFormat> Framebuffer<'a, C, D> {
    /// A framebuffer with a depth buffer; [`Error::AttachmentMismatch`] unless
    /// both cover the same frame rectangle.
    pub fn new(color: ColorBuffer<'a, C>, depth: DepthBuffer<'a, D>) -> Result<Self, Error> {
        if color.rect() != depth.rect() {
            return Err(Error::AttachmentMismatch);
        }
        Ok(Self { color, depth: Some(depth), stencil: None })
    }

    /// With an 8-bit stencil buffer (see [`stencil`](super::stencil));
    /// [`Error::AttachmentMismatch`] unless it covers the colour buffer's
    /// frame rectangle.
    pub fn with_stencil(mut self, stencil: StencilBuffer<'a>) -> Result<Self, Error> {
        if stencil.rect() != self.color.rect() {
            return Err(Error::AttachmentMismatch);
        }
        self.stencil = Some(stencil);
        Ok(self)
    }

    /// Clears colour to `color`, depth (if any) to the far plane and the
    /// stencil (if any) to 0.
    pub fn clear(&mut self, color: C) {
        self.color.clear(color);
        if let Some(d) = &mut self.depth {
            d.fill_runs(|run| D::fill(run, D::FAR));
        }
        self.clear_stencil(0);
    }

    /// Sets every stencil value to `value` (nothing without a stencil
    /// buffer).
    pub fn clear_stencil(&mut self, value: u8) {
        if let Some(s) = &mut self.stencil {
            s.clear(value);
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

    /// The stencil attachment, if any.
    #[must_use]
    pub fn stencil(&self) -> Option<&StencilBuffer<'a>> {
        self.stencil.as_ref()
    }

    /// The stencil attachment for writing, if any.
    pub fn stencil_mut(&mut self) -> Option<&mut StencilBuffer<'a>> {
        self.stencil.as_mut()
    }

    /// Colour and depth at once, for the rasterizer.
    pub(crate) fn split(&mut self) -> (&mut ColorBuffer<'a, C>, Option<&mut DepthBuffer<'a, D>>) {
        (&mut self.color, self.depth.as_mut())
    }

    /// All three attachments at once, for the fragment operations.
    #[allow(clippy::type_complexity)]
    pub(crate) fn attachments(
        &mut self,
    ) -> (&mut ColorBuffer<'a, C>, Option<&mut DepthBuffer<'a, D>>, Option<&mut StencilBuffer<'a>>) {
        (&mut self.color, self.depth.as_mut(), self.stencil.as_mut())
    }
}

impl<'a, C: Copy> Framebuffer<'a, C, u16> {
    /// A framebuffer with no depth buffer: every fragment passes the depth
    /// test and draw order decides visibility.
    #[must_use]
    pub fn color_only(color: ColorBuffer<'a, C>) -> Self {
        Self { color, depth: None, stencil: None }
    }
}
