//! The scene graph: a solar system of instances of one sphere and one cube
//! (golden `api_scene_solar`) — planets on orbit nodes, moons on planets, a
//! transparent ring, an asteroid belt partly outside the view — with
//! frustum culling checked against drawing everything.

mod api_support;
mod common;

use api_support::sphere_mesh;
use fixel::color::{BlendMode, RgbFx};
use fixel::geometry::primitives::cube;
use fixel::lighting::{Attenuation, Light, Lights, Material, Specular};
use fixel::prelude::*;
use fixel::scene::{
    Camera, DrawItem, DrawOrder, MeshId, Node, NodeId, RenderOptions, SceneGraph, SceneMesh, Transform,
};
use fixel::shaders::{LitObject, Shading};

const W: u32 = 240;
const H: u32 = 160;
const SPHERE: MeshId = MeshId(0);
const CUBE: MeshId = MeshId(1);

fn rgb(r: f32, g: f32, b: f32) -> RgbFx {
    RgbFx::from_f32(r, g, b)
}

/// Builds the system at time `t` (radians of the first planet's orbit).
fn solar_system(g: &mut SceneGraph<'_>, t: f32) -> Vec<NodeId> {
    let s = |k: f32| fx(k);
    let mut instances = Vec::new();
    let sun_material = Material::matte(rgb(1.0, 0.75, 0.2)).with_ambient(rgb(1.0, 0.7, 0.25));
    instances.push(g.add_mesh(None, Transform::IDENTITY.with_uniform_scale(s(0.9)), SPHERE, sun_material).unwrap());
    // (orbit radius, size, speed, phase, colour, moons, ring)
    let planets = [
        (1.7, 0.3, 1.6, 2.65, rgb(0.7, 0.7, 0.75), 0, false),
        (2.6, 0.4, 1.0, 2.34, rgb(0.2, 0.45, 0.95), 1, false),
        (3.7, 0.36, 0.7, 4.94, rgb(0.9, 0.35, 0.2), 2, false),
        (5.0, 0.5, 0.45, 0.42, rgb(0.85, 0.75, 0.5), 0, true),
    ];
    for (radius, size, speed, phase, color, moons, ring) in planets {
        // The orbit: a group node turning about the sun's axis.
        let orbit = g.add(None, Transform::IDENTITY.with_rotation_y(fx(t * speed + phase))).unwrap();
        let at = g.add(Some(orbit), Transform::from_translation(Vec3::from_f32(radius, 0.0, 0.0))).unwrap();
        let planet = Transform::IDENTITY.with_uniform_scale(s(size)).with_rotation(Mat4::from_rotation_z(fx(0.3)));
        instances.push(g.add_mesh(Some(at), planet, SPHERE, Material::plastic(color, 24)).unwrap());
        for m in 0..moons {
            let spin = g.add(Some(at), Transform::IDENTITY.with_rotation_y(fx(t * 3.0 + m as f32 * 2.5))).unwrap();
            let moon = Transform::from_translation(Vec3::from_f32(size + 0.22 + 0.16 * m as f32, 0.05, 0.0))
                .with_uniform_scale(s(0.08));
            instances.push(g.add_mesh(Some(spin), moon, SPHERE, Material::matte(rgb(0.8, 0.8, 0.8))).unwrap());
        }
        if ring {
            let tilt = Mat4::from_rotation_x(fx(0.45)) * Mat4::from_rotation_z(fx(0.2));
            let disc = Transform::IDENTITY.with_rotation(tilt).with_scale(Vec3::from_f32(0.95, 0.02, 0.95));
            let glass = Material::matte(rgb(0.9, 0.8, 0.6)).with_alpha(fx(0.45));
            instances.push(g.add_mesh(Some(at), disc, SPHERE, glass).unwrap());
        }
    }
    // The asteroid belt: one cube, 28 instances of different sizes and
    // orientations, many outside the view.
    let belt = g.add(None, Transform::IDENTITY.with_rotation_y(fx(t * 0.2))).unwrap();
    for k in 0..28 {
        let a = k as f32 * core::f32::consts::TAU / 28.0;
        let r = 6.3 + 0.35 * ((k * 7 % 5) as f32 - 2.0) / 2.0;
        let size = 0.07 + 0.03 * (k % 3) as f32;
        let rot = Mat4::from_rotation_x(fx(k as f32 * 0.7)) * Mat4::from_rotation_y(fx(k as f32 * 1.1));
        let rock = Transform::from_translation(Vec3::from_f32(r * a.cos(), 0.12 * ((k % 4) as f32 - 1.5), r * a.sin()))
            .with_rotation(rot)
            .with_uniform_scale(s(size));
        instances.push(g.add_mesh(Some(belt), rock, CUBE, Material::matte(rgb(0.55, 0.5, 0.45))).unwrap());
    }
    g.update();
    instances
}

fn camera() -> Camera {
    Camera {
        view: Mat4::try_look_at_rh(Vec3::from_f32(0.0, 6.0, 10.5), Vec3::from_f32(0.0, -0.3, 0.0), Vec3::Y).unwrap(),
        projection: Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(42.0)), aspect_ratio(W, H), fx(0.5), fx(40.0))
            .unwrap(),
    }
}

fn lights() -> Lights<2> {
    Lights::from_slice(
        Specular::BlinnPhong,
        &[
            Light::point(Vec3::ZERO, rgb(1.0, 0.95, 0.85), Attenuation::None),
            Light::directional(Vec3::from_f32(0.0, -1.0, -0.3), rgb(0.12, 0.12, 0.18)),
        ],
    )
    .unwrap()
}

fn frame() -> (Vec<Rgb888>, Vec<u16>) {
    (vec![Rgb888::new(6, 8, 16); (W * H) as usize], vec![u16::MAX; (W * H) as usize])
}

#[test]
fn a_solar_system_of_instances() {
    let sphere = sphere_mesh(20, 14);
    let meshes = [SceneMesh::new(sphere.mesh()).unwrap(), SceneMesh::new(cube::mesh()).unwrap()];
    let mut storage = [Node::EMPTY; 64];
    let mut g = SceneGraph::new(&mut storage);
    let instances = solar_system(&mut g, 0.8);
    let (cam, lights) = (camera(), lights());
    let options = RenderOptions {
        shading: Shading::Gouraud,
        state: RasterState::new().with_cull(CullMode::Back),
        order: DrawOrder::OpaqueThenTransparent,
        viewport: None,
    };
    let (mut color, mut depth) = frame();
    let mut scratch = [DrawItem::EMPTY; 64];
    let stats = {
        let mut fb =
            Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
                .unwrap();
        g.render(&mut fb, &cam, &lights, &meshes, &options, &mut scratch).unwrap()
    };
    assert_eq!(stats.drawn as usize + stats.culled as usize, instances.len());
    assert!(stats.culled >= 5 && stats.drawn >= 20, "{stats:?}");

    // Culling is only an optimisation: drawing the visible instances in
    // the same order and then every culled one gives the same pixels, and
    // the culled ones write nothing.
    let visible: Vec<NodeId> =
        g.visible(&cam, &meshes, options.order, &mut scratch).unwrap().items.iter().map(|i| i.node).collect();
    let culled: Vec<NodeId> = instances.iter().copied().filter(|n| !visible.contains(n)).collect();
    let (mut color2, mut depth2) = frame();
    {
        let mut fb = Framebuffer::new(
            ColorBuffer::new(&mut color2, W, H).unwrap(),
            DepthBuffer::new(&mut depth2, W, H).unwrap(),
        )
        .unwrap();
        for (k, id) in visible.iter().chain(&culled).enumerate() {
            let n = g.node(*id).unwrap();
            let object = LitObject::try_new(n.world(), cam.view, cam.projection, &lights, n.material).unwrap();
            let mut state = options.state;
            if n.material.alpha < Fx::ONE {
                state = state.with_blend(BlendMode::Over).with_depth(DepthState::new(DepthFunc::Less, false));
            }
            let d = if n.mesh == Some(SPHERE) {
                object.draw(&mut fb, Shading::Gouraud, (&sphere.vertices, sphere.indices()), state, None).unwrap()
            } else {
                object
                    .draw(&mut fb, Shading::Gouraud, (&cube::VERTICES[..], cube::mesh().index_list()), state, None)
                    .unwrap()
            };
            if k >= visible.len() {
                assert_eq!(d.fragments, 0, "culled node {id:?} had pixels");
            }
        }
    }
    assert!(color == color2);
    common::check_golden("api_scene_solar", W, H, &common::to_rgba(&color));
}
