//! [`MatrixStack`] and [`Matrices`]: old OpenGL's matrix stacks (lecture 5,
//! "Matrix stack (old OpenGL)") — one bounded stack per matrix mode, the
//! current matrix on top, `push` to save the transformation state before
//! drawing a part and `pop` to restore it.

use crate::math::{Angle, Mat4, Vec3};
use crate::Error;

/// A bounded stack of at most `DEPTH` matrices (`DEPTH >= 1`, checked at
/// compile time) that always holds at least one: the current matrix, on
/// top. It starts as one identity matrix, as in OpenGL.
///
/// Operations act on the top matrix; the transforms post-multiply, as
/// `glMultMatrix` does: after `translate(t)` then `rotate_z(a)` a vertex is
/// rotated first, then translated (`top = top * T * R`). Pushing a full
/// stack is [`Error::CapacityExceeded`], popping the last matrix
/// [`Error::StackUnderflow`]; neither changes the stack.
///
/// ```
/// use fixel::gl::MatrixStack;
/// use fixel::math::{Mat4, Vec3};
///
/// let mut s = MatrixStack::<2>::new();
/// s.translate(Vec3::X);
/// s.push().unwrap();
/// s.scale(Vec3::from_f32(2.0, 2.0, 2.0));
/// assert_eq!(s.top().transform_point3(Vec3::Y), Vec3::from_f32(1.0, 2.0, 0.0));
/// assert_eq!(s.push(), Err(fixel::Error::CapacityExceeded));
/// s.pop().unwrap();
/// assert_eq!(s.top(), Mat4::from_translation(Vec3::X));
/// assert_eq!(s.pop(), Err(fixel::Error::StackUnderflow));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MatrixStack<const DEPTH: usize> {
    /// Never empty: `new` pushes one matrix and `pop` keeps the last.
    stack: heapless::Vec<Mat4, DEPTH>,
}

impl<const DEPTH: usize> Default for MatrixStack<DEPTH> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const DEPTH: usize> MatrixStack<DEPTH> {
    /// A stack holding one identity matrix.
    #[must_use]
    pub fn new() -> Self {
        const { assert!(DEPTH > 0, "a MatrixStack holds at least one matrix") };
        let mut stack = heapless::Vec::new();
        let _ = stack.push(Mat4::IDENTITY); // DEPTH >= 1
        Self { stack }
    }

    /// The current (top) matrix.
    #[must_use]
    pub fn top(&self) -> Mat4 {
        self.stack.last().copied().unwrap_or(Mat4::IDENTITY)
    }

    fn top_mut(&mut self) -> &mut Mat4 {
        if self.stack.is_empty() {
            let _ = self.stack.push(Mat4::IDENTITY); // unreachable: never empty
        }
        let n = self.stack.len() - 1;
        &mut self.stack[n]
    }

    /// Matrices on the stack (1 ..= `DEPTH`).
    #[must_use]
    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    /// `glPushMatrix`: pushes a copy of the top matrix.
    /// [`Error::CapacityExceeded`] when `DEPTH` matrices are there already.
    pub fn push(&mut self) -> Result<(), Error> {
        let top = self.top();
        self.stack.push(top).map_err(|_| Error::CapacityExceeded)
    }

    /// `glPopMatrix`: removes the top matrix and returns it; the one below
    /// becomes current. [`Error::StackUnderflow`] when only one is left.
    pub fn pop(&mut self) -> Result<Mat4, Error> {
        if self.stack.len() <= 1 {
            return Err(Error::StackUnderflow);
        }
        self.stack.pop().ok_or(Error::StackUnderflow)
    }

    /// `glLoadMatrix`: replaces the top matrix.
    pub fn load(&mut self, m: Mat4) {
        *self.top_mut() = m;
    }

    /// `glLoadIdentity`.
    pub fn load_identity(&mut self) {
        self.load(Mat4::IDENTITY);
    }

    /// `glMultMatrix`: `top = top * m` (`m` applies to vertices first).
    pub fn multiply(&mut self, m: Mat4) {
        let t = self.top_mut();
        *t = *t * m;
    }

    /// `glTranslate`: multiplies by the translation by `t`.
    pub fn translate(&mut self, t: Vec3) {
        self.multiply(Mat4::from_translation(t));
    }

    /// `glScale`: multiplies by the scaling by `s`.
    pub fn scale(&mut self, s: Vec3) {
        self.multiply(Mat4::from_scale(s));
    }

    /// Multiplies by the rotation about the x axis.
    pub fn rotate_x(&mut self, angle: impl Into<Angle>) {
        self.multiply(Mat4::from_rotation_x(angle));
    }

    /// Multiplies by the rotation about the y axis.
    pub fn rotate_y(&mut self, angle: impl Into<Angle>) {
        self.multiply(Mat4::from_rotation_y(angle));
    }

    /// Multiplies by the rotation about the z axis.
    pub fn rotate_z(&mut self, angle: impl Into<Angle>) {
        self.multiply(Mat4::from_rotation_z(angle));
    }

    /// `glRotate`: multiplies by the rotation by `angle` about the axis
    /// `axis` through the origin (lecture 2's rotation about a general
    /// line). [`Error::OutOfRange`] for a zero axis (nothing changes).
    pub fn rotate(&mut self, angle: impl Into<Angle>, axis: Vec3) -> Result<(), Error> {
        let r = Mat4::try_from_rotation_about_line(Vec3::ZERO, axis, angle).ok_or(Error::OutOfRange)?;
        self.multiply(r);
        Ok(())
    }

    /// Runs `f` between a push and a pop, so whatever it does to the top
    /// matrix is undone afterwards: the stack returns to its depth and top
    /// from before (whatever `f` returns). `f` must balance its own pushes
    /// and pops, as OpenGL code must; if it popped more than it pushed,
    /// the matrices below are gone and this is [`Error::StackUnderflow`]
    /// (the top is still restored).
    pub fn scoped<R>(&mut self, f: impl FnOnce(&mut Self) -> R) -> Result<R, Error> {
        let (depth, top) = (self.depth(), self.top());
        self.push()?;
        let r = f(self);
        let balanced = self.depth() > depth;
        self.stack.truncate(depth);
        self.load(top);
        if balanced {
            Ok(r)
        } else {
            Err(Error::StackUnderflow)
        }
    }
}

/// The matrix modes of old OpenGL (`glMatrixMode`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum MatrixMode {
    /// Model to eye space (`GL_MODELVIEW`, the initial mode).
    #[default]
    ModelView,
    /// Eye to clip space (`GL_PROJECTION`).
    Projection,
    /// Applied to texture coordinates (`GL_TEXTURE`).
    Texture,
}

/// One [`MatrixStack`] per [`MatrixMode`] and the current mode, with the
/// stack operations of the current mode, as old OpenGL has them. The
/// stacks are also public fields, for direct use.
///
/// Depths: `MV` model-view matrices (OpenGL requires at least 32; the
/// default 16 takes 2 KiB), `P` projection and `T` texture matrices
/// (OpenGL's minimum, 2). Each matrix takes 128 bytes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Matrices<const MV: usize = 16, const P: usize = 2, const T: usize = 2> {
    /// The model-view stack.
    pub model_view: MatrixStack<MV>,
    /// The projection stack.
    pub projection: MatrixStack<P>,
    /// The texture stack.
    pub texture: MatrixStack<T>,
    mode: MatrixMode,
}

/// Runs one operation on the stack of the current mode.
macro_rules! on_current {
    ($self:ident, $s:ident => $e:expr) => {
        match $self.mode {
            MatrixMode::ModelView => {
                let $s = &mut $self.model_view;
                $e
            }
            MatrixMode::Projection => {
                let $s = &mut $self.projection;
                $e
            }
            MatrixMode::Texture => {
                let $s = &mut $self.texture;
                $e
            }
        }
    };
}

impl<const MV: usize, const P: usize, const T: usize> Matrices<MV, P, T> {
    /// Identity matrices everywhere, mode [`MatrixMode::ModelView`].
    #[must_use]
    pub fn new() -> Self {
        Self {
            model_view: MatrixStack::new(),
            projection: MatrixStack::new(),
            texture: MatrixStack::new(),
            mode: MatrixMode::ModelView,
        }
    }

    /// `glMatrixMode`: the stack the operations below act on.
    pub fn set_mode(&mut self, mode: MatrixMode) {
        self.mode = mode;
    }

    /// The current mode.
    #[must_use]
    pub fn mode(&self) -> MatrixMode {
        self.mode
    }

    /// The top of the current mode's stack.
    #[must_use]
    pub fn current(&self) -> Mat4 {
        match self.mode {
            MatrixMode::ModelView => self.model_view.top(),
            MatrixMode::Projection => self.projection.top(),
            MatrixMode::Texture => self.texture.top(),
        }
    }

    /// [`MatrixStack::push`] on the current mode's stack.
    pub fn push(&mut self) -> Result<(), Error> {
        on_current!(self, s => s.push())
    }

    /// [`MatrixStack::pop`] on the current mode's stack.
    pub fn pop(&mut self) -> Result<Mat4, Error> {
        on_current!(self, s => s.pop())
    }

    /// [`MatrixStack::load`] on the current mode's stack.
    pub fn load(&mut self, m: Mat4) {
        on_current!(self, s => s.load(m))
    }

    /// [`MatrixStack::load_identity`] on the current mode's stack.
    pub fn load_identity(&mut self) {
        self.load(Mat4::IDENTITY);
    }

    /// [`MatrixStack::multiply`] on the current mode's stack.
    pub fn multiply(&mut self, m: Mat4) {
        on_current!(self, s => s.multiply(m))
    }

    /// `projection * model_view`: model space to clip space.
    #[must_use]
    pub fn model_view_projection(&self) -> Mat4 {
        self.projection.top() * self.model_view.top()
    }

    /// Sets up 2D drawing in pixel coordinates of a `width x height`
    /// viewport (origin top-left, y down, z in `[-1, 1]`): the projection
    /// becomes `glOrtho(0, width, height, 0, -1, 1)` and the model-view
    /// matrix the identity (the tops of both stacks are replaced).
    /// [`Error::InvalidDimensions`] for a zero size.
    pub fn load_pixel_ortho(&mut self, width: u32, height: u32) -> Result<(), Error> {
        if width == 0 || height == 0 || width > crate::MAX_TARGET_SIZE || height > crate::MAX_TARGET_SIZE {
            return Err(Error::InvalidDimensions);
        }
        let (w, h) = (crate::math::fx_int(width as i32), crate::math::fx_int(height as i32));
        let one = crate::math::Fx::ONE;
        self.projection.load(Mat4::try_orthographic_rh_gl(
            crate::math::Fx::ZERO,
            w,
            h,
            crate::math::Fx::ZERO,
            -one,
            one,
        )?);
        self.model_view.load_identity();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    fn v3(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn push_pop_sequences() {
        let mut s = MatrixStack::<4>::new();
        assert_eq!((s.depth(), s.top()), (1, Mat4::IDENTITY));
        let t = Mat4::from_translation(v3(1.0, 2.0, 3.0));
        s.load(t);
        s.push().unwrap(); // [t, t]
        s.scale(v3(2.0, 2.0, 2.0)); // [t, t S]
        s.push().unwrap(); // [t, tS, tS]
        s.rotate_z(fx(0.5));
        let r = s.top();
        assert_eq!(s.depth(), 3);
        assert_eq!(s.pop(), Ok(r));
        assert_eq!(s.top(), t * Mat4::from_scale(v3(2.0, 2.0, 2.0)));
        s.push().unwrap();
        s.push().unwrap();
        assert_eq!(s.depth(), 4);
        assert_eq!(s.push(), Err(Error::CapacityExceeded)); // full: unchanged
        assert_eq!(s.depth(), 4);
        for _ in 0..3 {
            s.pop().unwrap();
        }
        assert_eq!(s.top(), t);
        assert_eq!(s.pop(), Err(Error::StackUnderflow));
        assert_eq!((s.depth(), s.top()), (1, t));
        s.load_identity();
        assert_eq!(s.top(), Mat4::IDENTITY);
    }

    #[test]
    fn transforms_post_multiply_like_opengl() {
        let mut s = MatrixStack::<1>::new();
        s.translate(v3(10.0, 0.0, 0.0));
        s.scale(v3(2.0, 3.0, 4.0));
        // Scaled first, then translated.
        assert_eq!(s.top().transform_point3(v3(1.0, 1.0, 1.0)), v3(12.0, 3.0, 4.0));
        assert_eq!(s.rotate(fx(1.0), Vec3::ZERO), Err(Error::OutOfRange));
        let before = s.top();
        s.rotate(fx(0.0), Vec3::Y).unwrap();
        assert!(crate::math::mat4::tests::max_diff(&s.top(), &before) <= 16);
        // A scoped block restores the top, and a full stack refuses it.
        assert_eq!(s.scoped(|s| s.translate(Vec3::X)), Err(Error::CapacityExceeded));
        let mut d = MatrixStack::<2>::new();
        let inside = d.scoped(|s| {
            s.translate(Vec3::X);
            s.top()
        });
        assert_eq!(inside, Ok(Mat4::from_translation(Vec3::X)));
        assert_eq!((d.depth(), d.top()), (1, Mat4::IDENTITY));
        let unbalanced = d.scoped(|s| {
            s.pop().unwrap();
            s.pop()
        });
        assert_eq!(unbalanced, Err(Error::StackUnderflow));
        assert_eq!((d.depth(), d.top()), (1, Mat4::IDENTITY));
    }

    #[test]
    fn one_stack_per_mode() {
        let mut m = Matrices::<3, 2, 1>::new();
        m.translate_model_view_for_test();
        m.set_mode(MatrixMode::Projection);
        m.push().unwrap();
        assert_eq!(m.push(), Err(Error::CapacityExceeded));
        m.load(Mat4::from_scale(v3(2.0, 2.0, 2.0)));
        assert_eq!(m.model_view_projection().transform_point3(Vec3::ZERO), v3(2.0, 0.0, 0.0));
        m.pop().unwrap();
        assert_eq!(m.pop(), Err(Error::StackUnderflow));
        m.set_mode(MatrixMode::Texture);
        assert_eq!(m.push(), Err(Error::CapacityExceeded));
        assert_eq!((m.model_view.depth(), m.projection.depth(), m.texture.depth()), (1, 1, 1));
        m.load_pixel_ortho(320, 240).unwrap();
        let corner = m.model_view_projection().transform_point3(v3(320.0, 240.0, 0.0));
        assert_eq!(corner, v3(1.0, -1.0, 0.0));
        assert_eq!(m.load_pixel_ortho(0, 1), Err(Error::InvalidDimensions));
    }

    impl<const MV: usize, const P: usize, const T: usize> Matrices<MV, P, T> {
        fn translate_model_view_for_test(&mut self) {
            self.set_mode(MatrixMode::ModelView);
            self.multiply(Mat4::from_translation(Vec3::X));
            assert_eq!(self.current(), Mat4::from_translation(Vec3::X));
        }
    }
}
