//! [`Immediate`]: immediate mode (lecture 5, `glBegin` / `glColor` /
//! `glVertex` / `glEnd`) — a few primitives at a time with a current
//! colour, normal and texture coordinate, for quick scenes and 2D overlays.
//!
//! It is a thin front end to the same [`Pipeline`] as everything else: the
//! vertices between `begin` and `end` are collected in a bounded buffer
//! (`CAP` vertices, inline) and drawn by `end` with the matrices of
//! [`Matrices`], the [`RasterState`], and either vertex colours, a
//! fragment shader of your own, or simple lighting (colour material).
//! There is no second rasterizer.
//!
//! Calls chain and never panic. A call out of order (`begin` inside
//! `begin`, a vertex outside) or a vertex beyond `CAP` is remembered and
//! returned by the next `end`, which then draws nothing, like OpenGL's
//! error flag but impossible to miss.
//!
//! ```
//! use fixel::gl::{Immediate, Primitive};
//! use fixel::prelude::*;
//!
//! let mut pixels = [Rgb565::BLACK; 32 * 32];
//! let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut pixels, 32, 32)?);
//! let mut gl = Immediate::<16>::new();
//! gl.begin(Primitive::Triangles)
//!     .color3f(1.0, 0.0, 0.0).vertex3f(-1.0, -1.0, 0.0)
//!     .color3f(0.0, 1.0, 0.0).vertex3f(1.0, -1.0, 0.0)
//!     .color3f(0.0, 0.0, 1.0).vertex3f(0.0, 1.0, 0.0);
//! let stats = gl.end(&mut fb)?;
//! assert_eq!(stats.primitives, 1);
//! assert!(stats.fragments > 200);
//! # Ok::<(), fixel::Error>(())
//! ```

use super::Matrices;
use crate::color::{unorm8, Merge, RgbFx, Rgba8888};
use crate::fragment::{Fragment, FragmentShader};
use crate::lighting::{Lights, Material, NormalMatrix};
use crate::math::{fx, Fx, PreparedMat4, Vec2, Vec3, Vec4};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::{LineTopology, Topology};
use crate::raster::{ProvokingVertex, RasterState};
use crate::target::{DepthFormat, Framebuffer, PixelRect};
use crate::vertex::{ClipVertex, VertexShader};
use crate::Error;

/// The primitive types of `glBegin` (lecture 5).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Primitive {
    /// Each vertex a point of [`Immediate::point_size`] pixels.
    Points,
    /// Pairs of vertices.
    Lines,
    /// A connected polyline.
    LineStrip,
    /// A closed polyline.
    LineLoop,
    /// Every three vertices (the default).
    #[default]
    Triangles,
    /// A triangle strip, OpenGL's winding (see [`Topology::TriangleStrip`]).
    TriangleStrip,
    /// A triangle fan around the first vertex.
    TriangleFan,
    /// Every four vertices, a planar convex quadrilateral.
    Quads,
    /// Quadrilaterals `2j, 2j+1, 2j+3, 2j+2` sharing edges; a trailing
    /// odd vertex is ignored.
    QuadStrip,
    /// One convex polygon (drawn as a fan; flat shading takes the first
    /// vertex, as OpenGL does).
    Polygon,
}

/// An immediate-mode vertex: a homogeneous position and the current
/// colour, normal and texture coordinate when it was given.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ImmediateVertex {
    /// Model-space position `(x, y, z, w)`.
    pub position: Vec4,
    /// Red, green, blue, alpha in `[0, 1]`.
    pub color: [Fx; 4],
    /// Model-space normal (used only with lighting).
    pub normal: Vec3,
    /// Texture coordinate `(s, t)`.
    pub uv: Vec2,
}

/// Varyings of immediate-mode draws: red, green, blue, alpha, then the
/// texture coordinate `s`, `t` (after the texture matrix).
pub const IMMEDIATE_VARYINGS: usize = 6;

/// Fixed-function lighting for immediate mode (`GL_LIGHTING` with
/// `GL_COLOR_MATERIAL`): the current colour is the material's diffuse
/// colour and, scaled by `ambient`, its ambient term; lights and the
/// viewer are in eye space (the eye at the origin), normals go through the
/// model-view matrix's [`NormalMatrix`]. Lighting is per vertex (Gouraud).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ImmediateLighting {
    /// Up to four lights, in eye space.
    pub lights: Lights<4>,
    /// `k_a = ambient * colour` (OpenGL's light-model ambient is 0.2).
    pub ambient: Fx,
    /// `k_s`, the specular coefficient (black: none).
    pub specular: RgbFx,
    /// The specular exponent.
    pub shininess: u32,
}

impl ImmediateLighting {
    /// Matte lighting by `lights`: ambient 0.2, no specular term.
    #[must_use]
    pub fn new(lights: Lights<4>) -> Self {
        Self { lights, ambient: fx(0.2), specular: RgbFx::BLACK, shininess: 1 }
    }
}

/// The vertex shader of immediate mode.
#[derive(Clone, Copy, Debug)]
struct ImmediateShader<'a> {
    mvp: PreparedMat4,
    model_view: PreparedMat4,
    normals: NormalMatrix,
    texture: PreparedMat4,
    lighting: Option<&'a ImmediateLighting>,
}

impl VertexShader<IMMEDIATE_VARYINGS> for ImmediateShader<'_> {
    type Input = ImmediateVertex;

    fn shade(&self, v: &ImmediateVertex) -> ClipVertex<IMMEDIATE_VARYINGS> {
        let [mut r, mut g, mut b, a] = v.color;
        if let Some(l) = self.lighting {
            let c = RgbFx::new(r, g, b);
            let m = Material {
                ambient: c.scale(l.ambient),
                diffuse: c,
                specular: l.specular,
                shininess: l.shininess,
                alpha: a,
            };
            let p = self.model_view.mul_vec4(v.position).try_to_cartesian().unwrap_or(Vec3::ZERO);
            let n = self.normals.transform_normalized(v.normal);
            let lit = l.lights.illuminate(&m, p, n, Vec3::ZERO).clamp_unit();
            (r, g, b) = (lit.r, lit.g, lit.b);
        }
        let st = self.texture.mul_vec4(Vec4::new(v.uv.x, v.uv.y, Fx::ZERO, Fx::ONE));
        ClipVertex::new(
            self.mvp.mul_vec4(v.position),
            [r, g, b, a, crate::math::wide::narrow(st.x), crate::math::wide::narrow(st.y)],
        )
    }
}

/// The default fragment shader: the interpolated colour, with alpha.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct ColorOut;

impl FragmentShader<IMMEDIATE_VARYINGS> for ColorOut {
    type Color = Rgba8888;

    #[inline]
    fn shade(&self, f: &Fragment<'_, IMMEDIATE_VARYINGS>) -> Option<Rgba8888> {
        let [r, g, b, a, _, _] = f.varyings.map(unorm8);
        Some(Rgba8888::new(r, g, b, a))
    }
}

/// Immediate-mode drawing state: the matrix stacks, raster state, current
/// vertex attributes and the vertices of the primitive being built (at most
/// `CAP`, stored inline: `52 x CAP` bytes).
#[derive(Clone, Debug)]
pub struct Immediate<const CAP: usize = 64> {
    /// The model-view, projection and texture matrix stacks.
    pub matrices: Matrices,
    /// Culling, depth, blending, stencil... for the draws of `end`.
    pub state: RasterState,
    /// The viewport (`None`: the colour buffer's rectangle).
    pub viewport: Option<PixelRect>,
    /// Side of [`Primitive::Points`] in pixels (`glPointSize`; 1 to
    /// [`MAX_POINT_SIZE`](crate::raster::MAX_POINT_SIZE)).
    pub point_size: u32,
    /// Lighting, or `None` for vertex colours as given (the default).
    pub lighting: Option<ImmediateLighting>,
    color: [Fx; 4],
    normal: Vec3,
    uv: Vec2,
    primitive: Option<Primitive>,
    vertices: heapless::Vec<ImmediateVertex, CAP>,
    error: Option<Error>,
}

impl<const CAP: usize> Default for Immediate<CAP> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const CAP: usize> Immediate<CAP> {
    /// Identity matrices, default [`RasterState`], colour opaque white,
    /// normal `+z`, texture coordinate 0, point size 1, no lighting.
    #[must_use]
    pub fn new() -> Self {
        Self {
            matrices: Matrices::new(),
            state: RasterState::new(),
            viewport: None,
            point_size: 1,
            lighting: None,
            color: [Fx::ONE; 4],
            normal: Vec3::Z,
            uv: Vec2::ZERO,
            primitive: None,
            vertices: heapless::Vec::new(),
            error: None,
        }
    }

    fn fail(&mut self, e: Error) {
        self.error.get_or_insert(e);
    }

    /// `glBegin`: starts collecting a primitive. Inside another `begin`
    /// this is [`Error::InvalidOperation`] (reported by `end`).
    pub fn begin(&mut self, primitive: Primitive) -> &mut Self {
        if self.primitive.is_some() {
            self.fail(Error::InvalidOperation);
        }
        self.primitive = Some(primitive);
        self.vertices.clear();
        self
    }

    /// `glColor4`: the current colour (channels in `[0, 1]`).
    pub fn color(&mut self, rgba: [Fx; 4]) -> &mut Self {
        self.color = rgba;
        self
    }

    /// `glColor3f`: an opaque current colour from `f32` channels (see
    /// [`fx`] for the conversion).
    pub fn color3f(&mut self, r: f32, g: f32, b: f32) -> &mut Self {
        self.color([fx(r), fx(g), fx(b), Fx::ONE])
    }

    /// `glColor4f`.
    pub fn color4f(&mut self, r: f32, g: f32, b: f32, a: f32) -> &mut Self {
        self.color([fx(r), fx(g), fx(b), fx(a)])
    }

    /// `glNormal3`: the current normal (used with lighting).
    pub fn normal(&mut self, n: Vec3) -> &mut Self {
        self.normal = n;
        self
    }

    /// `glNormal3f`.
    pub fn normal3f(&mut self, x: f32, y: f32, z: f32) -> &mut Self {
        self.normal(Vec3::from_f32(x, y, z))
    }

    /// `glTexCoord2`: the current texture coordinate.
    pub fn tex_coord(&mut self, st: Vec2) -> &mut Self {
        self.uv = st;
        self
    }

    /// `glTexCoord2f`.
    pub fn tex_coord2f(&mut self, s: f32, t: f32) -> &mut Self {
        self.tex_coord(Vec2::from_f32(s, t))
    }

    /// `glVertex4`: adds a vertex with the current attributes. Outside
    /// `begin`/`end` this is [`Error::InvalidOperation`], past `CAP`
    /// vertices [`Error::CapacityExceeded`] (reported by `end`).
    pub fn vertex4(&mut self, position: Vec4) -> &mut Self {
        if self.primitive.is_none() {
            self.fail(Error::InvalidOperation);
            return self;
        }
        let v = ImmediateVertex { position, color: self.color, normal: self.normal, uv: self.uv };
        if self.vertices.push(v).is_err() {
            self.fail(Error::CapacityExceeded);
        }
        self
    }

    /// `glVertex3`.
    pub fn vertex(&mut self, p: Vec3) -> &mut Self {
        self.vertex4(p.to_point())
    }

    /// `glVertex3f`.
    pub fn vertex3f(&mut self, x: f32, y: f32, z: f32) -> &mut Self {
        self.vertex(Vec3::from_f32(x, y, z))
    }

    /// `glVertex2f`: `z = 0` (for 2D, with
    /// [`Matrices::load_pixel_ortho`] these are pixels).
    pub fn vertex2f(&mut self, x: f32, y: f32) -> &mut Self {
        self.vertex3f(x, y, 0.0)
    }

    /// The vertices collected since `begin`.
    #[must_use]
    pub fn vertices(&self) -> &[ImmediateVertex] {
        &self.vertices
    }

    /// `glEnd`: draws the primitive with the interpolated vertex colours
    /// (alpha included, for blending) and ends it. Returns the first
    /// error since the last `end` instead of drawing, if there was one.
    pub fn end<C, D>(&mut self, fb: &mut Framebuffer<'_, C, D>) -> Result<DrawStats, Error>
    where
        C: Copy + Merge<Rgba8888>,
        D: DepthFormat,
    {
        self.end_with(fb, &ColorOut)
    }

    /// Like [`end`](Self::end), with your own fragment shader over the
    /// [`IMMEDIATE_VARYINGS`] (red, green, blue, alpha, `s`, `t`), e.g. to
    /// sample a texture.
    pub fn end_with<C, D, FS>(&mut self, fb: &mut Framebuffer<'_, C, D>, shader: &FS) -> Result<DrawStats, Error>
    where
        FS: FragmentShader<IMMEDIATE_VARYINGS>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let primitive = self.primitive.take();
        let error = self.error.take();
        let result = match (primitive, error) {
            (_, Some(e)) => Err(e),
            (None, None) => Err(Error::InvalidOperation),
            (Some(p), None) => self.draw(fb, p, shader),
        };
        self.vertices.clear();
        result
    }

    fn draw<C, D, FS>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        primitive: Primitive,
        shader: &FS,
    ) -> Result<DrawStats, Error>
    where
        FS: FragmentShader<IMMEDIATE_VARYINGS>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let model_view = self.matrices.model_view.top();
        let vs = ImmediateShader {
            mvp: PreparedMat4::new(self.matrices.model_view_projection()),
            model_view: PreparedMat4::new(model_view),
            normals: NormalMatrix::from_model(&model_view).unwrap_or(NormalMatrix::IDENTITY),
            texture: PreparedMat4::new(self.matrices.texture.top()),
            lighting: self.lighting.as_ref(),
        };
        let mut pipeline = Pipeline::new(vs, shader).with_state(self.state);
        pipeline.viewport = self.viewport;
        let v = &self.vertices[..];
        let mut stats = DrawStats::default();
        match primitive {
            Primitive::Points => return pipeline.draw_points(fb, v, self.point_size),
            Primitive::Lines => return pipeline.draw_lines(fb, v, LineTopology::Lines),
            Primitive::LineStrip => return pipeline.draw_lines(fb, v, LineTopology::LineStrip),
            Primitive::LineLoop => return pipeline.draw_lines(fb, v, LineTopology::LineLoop),
            Primitive::Triangles => return pipeline.draw(fb, v, Topology::TriangleList),
            Primitive::TriangleStrip => return pipeline.draw(fb, v, Topology::TriangleStrip),
            Primitive::TriangleFan => return pipeline.draw(fb, v, Topology::TriangleFan),
            Primitive::Polygon => {
                pipeline.state.provoking = ProvokingVertex::First;
                return pipeline.draw(fb, v, Topology::TriangleFan);
            }
            // Both triangles of a quad end in its last vertex, OpenGL's
            // provoking vertex for quads.
            Primitive::Quads => {
                for q in v.chunks_exact(4) {
                    stats.accumulate(&pipeline.draw_indexed(fb, q, &QUAD, Topology::TriangleList)?);
                }
            }
            Primitive::QuadStrip => {
                for q in (0..v.len().saturating_sub(2) / 2).filter_map(|j| v.get(2 * j..2 * j + 4)) {
                    stats.accumulate(&pipeline.draw_indexed(fb, q, &QUAD_STRIP, Topology::TriangleList)?);
                }
            }
        }
        Ok(stats)
    }
}

/// A quad `a b c d` as triangles `a b d`, `b c d`.
const QUAD: [u8; 6] = [0, 1, 3, 1, 2, 3];
/// A quad-strip quad `a b c d` (boundary `a b d c`) as `a b d`, `a d c`.
const QUAD_STRIP: [u8; 6] = [0, 1, 3, 0, 3, 2];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Rgb888;
    use crate::target::ColorBuffer;

    /// Draws the corners of the whole 8 x 8 viewport in boundary order
    /// (counter-clockwise from bottom left) or in strip order.
    fn square(gl: &mut Immediate<8>, p: Primitive, strip_order: bool) -> Result<DrawStats, Error> {
        let mut px = [Rgb888::new(0, 0, 0); 8 * 8];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 8, 8).unwrap());
        gl.begin(p);
        let ring = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
        let strip = [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)];
        for (x, y) in if strip_order { strip } else { ring } {
            gl.vertex2f(x, y);
        }
        gl.end(&mut fb)
    }

    #[test]
    fn every_primitive_type_draws() {
        let mut gl = Immediate::<8>::new();
        let mut frags = |p, strip| square(&mut gl, p, strip).unwrap().fragments;
        // The whole square, each pixel once.
        assert_eq!(frags(Primitive::Quads, false), 64);
        assert_eq!(frags(Primitive::Polygon, false), 64);
        assert_eq!(frags(Primitive::TriangleFan, false), 64);
        assert_eq!(frags(Primitive::QuadStrip, true), 64);
        assert_eq!(frags(Primitive::TriangleStrip, true), 64);
        // One triangle of 4 vertices: the lower-right half, whose diagonal
        // is a left edge, so it owns the 8 centres on it: 28 + 8.
        assert_eq!(frags(Primitive::Triangles, false), 36);
        let prims = |gl: &mut Immediate<8>, p| square(gl, p, false).unwrap().primitives;
        assert_eq!(prims(&mut gl, Primitive::Points), 4);
        assert_eq!(prims(&mut gl, Primitive::LineLoop), 4);
        assert_eq!(prims(&mut gl, Primitive::LineStrip), 3);
        assert_eq!(prims(&mut gl, Primitive::Lines), 2);
    }

    #[test]
    fn errors_are_reported_by_end_and_cleared() {
        let mut px = [Rgb888::new(0, 0, 0); 4];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 2, 2).unwrap());
        let mut gl = Immediate::<2>::new();
        gl.vertex3f(0.0, 0.0, 0.0);
        assert_eq!(gl.begin(Primitive::Points).end(&mut fb), Err(Error::InvalidOperation));
        assert_eq!(gl.end(&mut fb), Err(Error::InvalidOperation)); // end without begin
        gl.begin(Primitive::Points).begin(Primitive::Lines);
        assert_eq!(gl.end(&mut fb), Err(Error::InvalidOperation));
        gl.begin(Primitive::Points).vertex2f(0.0, 0.0).vertex2f(0.0, 0.0).vertex2f(0.0, 0.0);
        assert_eq!(gl.end(&mut fb), Err(Error::CapacityExceeded));
        let ok = gl.begin(Primitive::Points).vertex2f(0.0, 0.0).end(&mut fb).unwrap();
        assert_eq!((ok.primitives, ok.fragments), (1, 1));
        assert!(gl.vertices().is_empty());
    }

    #[test]
    fn current_attributes_are_latched_per_vertex() {
        let mut gl = Immediate::<4>::new();
        gl.begin(Primitive::Points).color3f(1.0, 0.0, 0.0).tex_coord2f(0.5, 0.25).vertex2f(0.0, 0.0);
        gl.normal3f(0.0, 1.0, 0.0).vertex2f(1.0, 0.0);
        let v = gl.vertices();
        assert_eq!(
            (v[0].color, v[0].uv, v[0].normal),
            ([Fx::ONE, Fx::ZERO, Fx::ZERO, Fx::ONE], Vec2::from_f32(0.5, 0.25), Vec3::Z)
        );
        assert_eq!((v[1].color, v[1].normal), (v[0].color, Vec3::Y));
    }
}
