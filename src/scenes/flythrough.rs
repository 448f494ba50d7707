//! The flying sequence of the API layer (lecture 2, "flying sequences"):
//! a small town of instanced blocks around a teapot on a pedestal, seen by
//! a camera flying along a cubic spline ([`FlightPath`]) and looking at the
//! teapot, while the teapot turns about a tilted axis, a cube circles it
//! about a general line and a ball shrinks in place on the ground
//! ([`Motion`]). Used by the `flythrough` example and the golden frames of
//! `tests/api_flythrough.rs`.
//!
//! The camera uses the notes' left-handed `u, v, w` view
//! ([`Mat4::try_view_from_direction`]) with a left-handed projection, so
//! the world is drawn as the notes' left-handed world — mirrored against
//! OpenGL's right-handed picture — and the outward faces of the meshes
//! (counter-clockwise in the right-handed sense) appear clockwise: back
//! faces are culled with [`FrontFace::Cw`].

use crate::anim::{FlightPath, Motion, SplineCurve};
use crate::color::{Merge, RgbFx, Rgba8888};
use crate::geometry::curves::CubicSpline;
use crate::geometry::primitives::{cube, plane_grid, plane_grid_size, teapot, teapot_size, uv_sphere, uv_sphere_size};
use crate::geometry::{Mesh, MeshSize, MeshVertex, MeshWriter};
use crate::lighting::{Attenuation, Light, Lights, Material, Specular};
use crate::math::{aspect_ratio, fx, fx_int, Angle, Fx, Mat4, Vec3};
use crate::raster::RasterState;
use crate::scene::{
    Camera, DrawItem, DrawOrder, MeshId, Node, RenderOptions, SceneGraph, SceneMesh, SceneStats, Transform,
};
use crate::setup::{CullMode, FrontFace};
use crate::shaders::Shading;
use crate::target::{DepthFormat, Framebuffer};
use crate::Error;

const TEAPOT_QUADS: usize = 4;
const SPHERE: (usize, usize) = (16, 12);
const GROUND: usize = 8;

/// Room for the scene's generated meshes (teapot, ball, ground).
pub const MESH_SIZE: MeshSize =
    teapot_size(TEAPOT_QUADS).plus(uv_sphere_size(SPHERE.0, SPHERE.1)).plus(plane_grid_size(GROUND, GROUND));

/// Scene-graph nodes the scene needs.
pub const NODES: usize = 24;

/// The clear colour (an evening sky).
pub const SKY: Rgba8888 = Rgba8888::new(34, 40, 62, 255);

/// `v / 10` rounded to 16.16 (for the constant tables).
const fn tenths(v: i32) -> Fx {
    let r = v as i64 * 65536;
    Fx::from_bits(((r + if r < 0 { -5 } else { 5 }) / 10) as i32)
}

/// A point given in tenths of a unit.
const fn p(x: i32, y: i32, z: i32) -> Vec3 {
    Vec3::new(tenths(x), tenths(y), tenths(z))
}

/// The camera's waypoints, a loop around the town at varying heights.
pub static WAYPOINTS: [Vec3; 6] =
    [p(0, 45, 140), p(100, 60, 95), p(135, 40, -20), p(45, 35, -125), p(-90, 55, -95), p(-130, 70, 30)];

/// What the camera looks at: the teapot.
pub const TARGET: Vec3 = p(0, 11, 0);

const TEAPOT: MeshId = MeshId(0);
const BALL: MeshId = MeshId(1);
const GROUND_MESH: MeshId = MeshId(2);
const BLOCK: MeshId = MeshId(3);

/// The generated meshes, in caller memory.
#[derive(Debug)]
pub struct Flythrough<'a> {
    meshes: [SceneMesh<'a>; 4],
}

impl<'a> Flythrough<'a> {
    /// Generates the meshes into `vertices` and `triangles` (at least
    /// [`MESH_SIZE`] each; [`Error::CapacityExceeded`] otherwise).
    pub fn new(vertices: &'a mut [MeshVertex], triangles: &'a mut [[u16; 3]]) -> Result<Self, Error> {
        let t = teapot_size(TEAPOT_QUADS);
        let s = uv_sphere_size(SPHERE.0, SPHERE.1);
        let (tv, rest_v) = split(vertices, t.vertices)?;
        let (tt, rest_t) = split(triangles, t.triangles)?;
        let (sv, gv) = split(rest_v, s.vertices)?;
        let (st, gt) = split(rest_t, s.triangles)?;
        let teapot = generate(tv, tt, |out| teapot(TEAPOT_QUADS, out))?;
        let ball = generate(sv, st, |out| uv_sphere(Fx::ONE, SPHERE.0, SPHERE.1, out))?;
        let ground = generate(gv, gt, |out| plane_grid(fx_int(40), fx_int(40), GROUND, GROUND, out))?;
        Ok(Self {
            meshes: [
                SceneMesh::new(teapot)?,
                SceneMesh::new(ball)?,
                SceneMesh::new(ground)?,
                SceneMesh::new(cube::mesh())?,
            ],
        })
    }

    /// The camera at time `t` in `[0, 1]` for a `width x height` frame.
    pub fn camera(width: u32, height: u32, t: Fx) -> Result<Camera, Error> {
        let path = CubicSpline::new(&WAYPOINTS).ok_or(Error::InvalidDimensions)?;
        let flight = FlightPath::new(SplineCurve(path)).looking_at(TARGET);
        let view = flight.view(t).ok_or(Error::InvalidProjection)?;
        let projection = Mat4::try_perspective_lh_gl(
            Angle::from_degrees(fx_int(38)),
            aspect_ratio(width, height),
            fx(0.5),
            fx(80.0),
        )?;
        Ok(Camera { view, projection })
    }

    /// Builds the scene at time `t` into `nodes` (at least [`NODES`]).
    pub fn build<'g>(&self, nodes: &'g mut [Node], t: Fx) -> Result<SceneGraph<'g>, Error> {
        let mut g = SceneGraph::new(nodes);
        let v = |x: f32, y: f32, z: f32| Vec3::from_f32(x, y, z);
        let matte = |r: f32, gr: f32, b: f32| Material::matte(RgbFx::from_f32(r, gr, b));
        g.add_mesh(None, Transform::IDENTITY, GROUND_MESH, matte(0.35, 0.45, 0.3))?;
        // The town: one cube, instanced at many places and sizes.
        for k in 0..12 {
            let (i, j) = ((k % 4) as f32, (k / 4) as f32);
            let (x, z) = (-6.0 + 4.0 * i, -5.0 + 5.0 * j);
            if x.abs() < 3.0 && z.abs() < 3.0 {
                continue;
            }
            let height = 0.3 + 0.2 * ((k * 5 % 7) as f32); // half the block's height
            let block = Transform::from_translation(v(x, height, z))
                .with_rotation_y(fx(0.3 * (k % 3) as f32))
                .with_scale(v(0.8, height, 0.8));
            let shade = 0.45 + 0.07 * (k % 5) as f32;
            g.add_mesh(None, block, BLOCK, matte(shade + 0.2, shade, shade - 0.1))?;
        }
        // The teapot hovering over its pedestal, turning about a tilted axis
        // through its middle.
        g.add_mesh(
            None,
            Transform::from_translation(v(0.0, 0.4, 0.0)).with_scale(v(1.0, 0.4, 1.0)),
            BLOCK,
            matte(0.8, 0.8, 0.75),
        )?;
        // (Scaled by 0.32 first, the teapot is 1 high: its middle is at 0.5.)
        let turn = Motion::RotateAboutLine {
            point: v(0.0, 0.5, 0.0),
            direction: v(0.3, 1.0, 0.2),
            angle: Angle::from_degrees(fx(300.0)),
        };
        let stand_up = Mat4::from_rotation_x(fx(-core::f32::consts::FRAC_PI_2));
        let pot = Transform::from_translation(v(0.0, 0.95, 0.0))
            .with_rotation(turn.at(t).ok_or(Error::InvalidProjection)? * stand_up)
            .with_uniform_scale(fx(0.32));
        g.add_mesh(None, pot, TEAPOT, Material::plastic(RgbFx::from_f32(0.9, 0.25, 0.15), 40))?;
        // A cube circling the teapot about a line that misses the origin:
        // lecture 2's A^-1 B^-1 C^-1 R_z C B A.
        let orbit = Motion::RotateAboutLine {
            point: v(0.0, 1.2, 0.0),
            direction: v(0.4, 1.0, -0.3),
            angle: Angle::from_degrees(fx(-540.0)),
        };
        let circling = g.add(None, Transform::IDENTITY.with_rotation(orbit.at(t).ok_or(Error::InvalidProjection)?))?;
        let moon = Transform::from_translation(v(1.9, 1.2, 0.0)).with_uniform_scale(fx(0.22));
        g.add_mesh(Some(circling), moon, BLOCK, Material::plastic(RgbFx::from_f32(0.3, 0.6, 0.95), 24))?;
        // A ball shrinking in place on the ground: scaled about the point it
        // rests on (move to the origin, scale, move back).
        let shrink = Motion::ScaleAbout { centre: v(3.6, 0.0, 2.4), from: Fx::ONE, to: fx(0.3) };
        let shrinking =
            g.add(None, Transform::IDENTITY.with_rotation(shrink.at(t).ok_or(Error::InvalidProjection)?))?;
        let ball = Transform::from_translation(v(3.6, 0.7, 2.4)).with_uniform_scale(fx(0.7));
        g.add_mesh(Some(shrinking), ball, BALL, Material::plastic(RgbFx::from_f32(0.95, 0.8, 0.2), 32))?;
        g.update();
        Ok(g)
    }

    /// Renders frame time `t` into `fb` (cleared here to [`SKY`]), using
    /// `nodes` and `scratch` (at least [`NODES`] each).
    pub fn render<C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        t: Fx,
        nodes: &mut [Node],
        scratch: &mut [DrawItem],
    ) -> Result<SceneStats, Error>
    where
        C: Copy + Merge<Rgba8888> + crate::color::FromColor<Rgba8888>,
        D: DepthFormat,
    {
        let r = fb.color.rect();
        let camera = Self::camera(r.width(), r.height(), t)?;
        let graph = self.build(nodes, t)?;
        let lights = Lights::<2>::from_slice(
            Specular::BlinnPhong,
            &[
                Light::directional(Vec3::from_f32(-0.5, -1.0, -0.35), RgbFx::from_f32(0.85, 0.8, 0.7)),
                Light::point(Vec3::from_f32(0.0, 4.0, 0.0), RgbFx::from_f32(0.35, 0.35, 0.45), Attenuation::None),
            ],
        )?;
        fb.clear(C::from_color(SKY));
        let options = RenderOptions {
            shading: Shading::Gouraud,
            state: RasterState::new().with_cull(CullMode::Back).with_front_face(FrontFace::Cw),
            order: DrawOrder::FrontToBack,
            viewport: None,
        };
        graph.render(fb, &camera, &lights, &self.meshes, &options, scratch)
    }
}

/// A mesh written by `f` into `v` and `t`.
fn generate<'a>(
    v: &'a mut [MeshVertex],
    t: &'a mut [[u16; 3]],
    f: impl FnOnce(&mut MeshWriter<'a, u16>) -> Result<MeshSize, Error>,
) -> Result<Mesh<'a, u16>, Error> {
    let mut out = MeshWriter::new(v, t);
    f(&mut out)?;
    Ok(out.finish())
}

/// The first `n` elements and the rest.
fn split<T>(s: &mut [T], n: usize) -> Result<(&mut [T], &mut [T]), Error> {
    if s.len() < n {
        return Err(Error::CapacityExceeded);
    }
    Ok(s.split_at_mut(n))
}
