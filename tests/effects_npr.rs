//! Non-photorealistic rendering (lecture 15): object-space silhouettes and
//! creases on a cube and a teapot, toon shading through the lighting's
//! diffuse ramp.

mod common;
mod effects_scenes;

use common::{check_golden, to_rgba};
use effects_scenes::{lens, Frame, H, W};
use fixel::color::{Rgb888, RgbFx};
use fixel::effects::npr::*;
use fixel::geometry::primitives::{cube, teapot, teapot_size};
use fixel::geometry::{MeshVertex, MeshWriter};
use fixel::lighting::{Light, Lights, Material, Specular};
use fixel::math::{fx, Angle, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{LitObject, Shading};
use fixel::target::{DepthFunc, DepthState, PolygonOffset};

#[test]
fn cube_edges_creases_and_silhouettes() {
    let mesh = cube::mesh(); // 24 vertices: every face has its own
    let mut scratch = [HalfEdge::default(); 36];
    let mut out = [MeshEdge::default(); 36];
    let table = EdgeTable::build(&mesh, fx(0.5), &mut scratch, &mut out).unwrap();
    // 12 cube edges and 6 face diagonals, all between two faces (paired by
    // position across the duplicated vertices).
    assert_eq!(table.edges().len(), 18);
    assert!(table.edges().iter().all(|e| e.faces[1] != NO_FACE));
    assert_eq!(table.edges().iter().filter(|e| e.crease).count(), 12);
    // From a corner, the outline is a hexagon: 6 silhouette edges.
    let eye = Vec3::from_f32(5.0, 4.0, 3.0);
    let sil = table.edges().iter().filter(|e| EdgeTable::is_silhouette(&mesh, e, eye)).count();
    assert_eq!(sil, 6);
    // Face on: the 4 edges of the visible square.
    let sil =
        table.edges().iter().filter(|e| EdgeTable::is_silhouette(&mesh, e, Vec3::from_f32(0.0, 0.0, 5.0))).count();
    assert_eq!(sil, 4);
    let mut small = [HalfEdge::default(); 35];
    assert_eq!(
        EdgeTable::build(&mesh, fx(0.5), &mut small, &mut out).err(),
        Some(Error::ScratchTooSmall { needed: 36, available: 35 })
    );
    println!(
        "sizes: HalfEdge {} bytes, MeshEdge {} bytes",
        core::mem::size_of::<HalfEdge>(),
        core::mem::size_of::<MeshEdge>()
    );
}

#[test]
fn toon_ramp_quantises_the_diffuse_term() {
    let ramp = toon_ramp(3).unwrap();
    let q32 = |v: f64| (v * 4294967296.0) as i64;
    let level = |v: f64| ramp.apply(q32(v)) as f64 / 4294967296.0;
    let third = 1.0 / 3.0;
    assert!((level(0.1) - third).abs() < 1e-4 && (level(0.5) - 2.0 * third).abs() < 1e-4);
    assert!((level(0.9) - 1.0).abs() < 1e-4 && level(1.0) == 1.0);
    assert_eq!(toon_ramp(0).err(), Some(Error::OutOfRange));
    // Through the illumination model: a matte surface lit at n.l = 0.6
    // shows the middle band, k_d 2/3.
    let mut lights = Lights::<1>::new(Specular::Phong);
    lights.push(Light::directional(Vec3::from_f32(-0.8, -0.6, 0.0), RgbFx::WHITE)).unwrap();
    let m = Material::matte(RgbFx::WHITE).with_ambient(RgbFx::BLACK);
    let plain = lights.illuminate(&m, Vec3::ZERO, Vec3::Y, Vec3::from_f32(0.0, 5.0, 0.0));
    assert!((plain.r.to_num::<f64>() - 0.6).abs() < 1e-4);
    lights.ramp = Some(ramp);
    let toon = lights.illuminate(&m, Vec3::ZERO, Vec3::Y, Vec3::from_f32(0.0, 5.0, 0.0));
    assert!((toon.r.to_num::<f64>() - 2.0 * third).abs() < 1e-4, "{toon:?}");
}

/// The teapot at 6 x 6 quads per patch.
fn teapot_mesh() -> (Vec<MeshVertex>, Vec<[u16; 3]>) {
    let size = teapot_size(6);
    let (mut v, mut t) = (vec![MeshVertex::default(); size.vertices], vec![[0u16; 3]; size.triangles]);
    let mut writer = MeshWriter::new(&mut v, &mut t);
    teapot(6, &mut writer).unwrap();
    let n = writer.size();
    v.truncate(n.vertices);
    t.truncate(n.triangles);
    (v, t)
}

/// Model (z up to y up, turned), view, projection and eye of the teapot
/// goldens.
fn teapot_camera() -> (Mat4, Mat4, Mat4, Vec3) {
    let model = Mat4::from_rotation_y(Angle::from_degrees(fx(-30.0)))
        * Mat4::from_rotation_x(Angle::from_degrees(fx(-90.0)))
        * Mat4::from_scale(Vec3::from_f32(0.62, 0.62, 0.62))
        * Mat4::from_translation(Vec3::from_f32(-0.2, 0.0, -1.5));
    let eye = Vec3::from_f32(0.0, 1.3, 4.0);
    let view = Mat4::try_look_at_rh(eye, Vec3::from_f32(0.0, 0.0, 0.0), Vec3::Y).unwrap();
    (model, view, lens(W, H), eye)
}

#[test]
fn teapot_outlines_golden() {
    let (v, t) = teapot_mesh();
    let mesh = fixel::geometry::Mesh::new(&v, &t).unwrap();
    let (model, view, proj, eye) = teapot_camera();
    let mut lights = Lights::<2>::new(Specular::BlinnPhong);
    lights.push(Light::directional(Vec3::from_f32(-0.4, -0.8, -0.5), RgbFx::WHITE)).unwrap();
    lights.ramp = Some(toon_ramp(3).unwrap());
    let material = Material::matte(RgbFx::from_f32(0.95, 0.6, 0.25)).with_ambient(RgbFx::from_f32(0.18, 0.1, 0.05));
    let mut frame = Frame::new(W, H);
    let mut fb = frame.fb();
    fb.clear(Rgb888::new(235, 232, 220));
    let o = LitObject::try_new(model, view, proj, &lights, material).unwrap();
    let indices = mesh.index_list();
    o.draw(&mut fb, Shading::Phong, (mesh.vertices(), indices), RasterState::new().with_cull(CullMode::Back), None)
        .unwrap();
    // Edges: creases above 50 degrees; silhouettes from the eye in model
    // space.
    let mut scratch = vec![HalfEdge::default(); 3 * mesh.triangle_count()];
    let mut out = vec![MeshEdge::default(); 3 * mesh.triangle_count()];
    let table = EdgeTable::build(&mesh, fx(0.64), &mut scratch, &mut out).unwrap();
    let eye_model = model.try_inverse().unwrap().transform_point3(eye);
    let state = RasterState::new()
        .with_depth(DepthState::new(DepthFunc::LessEqual, false))
        .with_polygon_offset(PolygonOffset::new(fx(-1.0), fx(-4.0)));
    let stats = draw_feature_lines(
        &mut fb,
        &mesh,
        &table,
        FeatureKinds::ALL,
        &(proj * view * model),
        eye_model,
        SolidColor(Rgb888::new(30, 20, 15)),
        &state,
    )
    .unwrap();
    let creases = table.edges().iter().filter(|e| e.crease).count();
    let boundary = table.edges().iter().filter(|e| e.faces[1] == NO_FACE).count();
    println!(
        "teapot: {} triangles, {} edges, {creases} creases, {boundary} boundary, {} line pixels",
        mesh.triangle_count(),
        table.edges().len(),
        stats.fragments
    );
    assert!(stats.fragments > 300, "{stats:?}");
    check_golden("effects_npr_teapot", W, H, &to_rgba(&frame.color));
}

#[test]
fn sobel_and_laplace_of_a_step_edge_by_hand() {
    // A 5 x 3 depth image: columns 0, 1 at 100, columns 2..5 at 200.
    let mut d: Vec<u16> = (0..15).map(|i| if i % 5 < 2 { 100 } else { 200 }).collect();
    let s = DepthBuffer::new(&mut d, 5, 3).unwrap();
    let raw = |v: u16| [v as i32];
    // Next to the step: Gx = (200 - 100)(1 + 2 + 1) = 400 on both sides,
    // Gy = 0; at column 0 the clamped window sees only 100s.
    let gx: Vec<i32> = (0..5).map(|x| sobel(&s, raw, x, 1)[0].0).collect();
    assert_eq!(gx, [0, 400, 400, 0, 0]);
    assert_eq!(sobel(&s, raw, 1, 0)[0].1, 0);
    // Laplace: column 1: 3 * 100 + 2 * 100 + 3 * 200 - 8 * 100 = 300;
    // column 2: 3 * 100 + 2 * 200 + 3 * 200 - 8 * 200 = -300.
    let l: Vec<i32> = (0..5).map(|x| laplace(&s, raw, x, 1)[0]).collect();
    assert_eq!(l, [0, 300, -300, 0, 0]);
    assert_eq!(edge_strength(&s, raw, EdgeOperator::Sobel, 2, 2), 400);
    assert_eq!(edge_strength(&s, raw, EdgeOperator::Laplace, 2, 2), 300);
    // A diagonal ramp rising 30 per pixel both ways: Gx = Gy = 4 (30 + 30)
    // = 240 and |G| = floor(240 sqrt 2) = 339.
    let mut d: Vec<u16> = (0..9).map(|i| (30 * (i % 3 + i / 3)) as u16).collect();
    let s = DepthBuffer::new(&mut d, 3, 3).unwrap();
    assert_eq!(sobel(&s, raw, 1, 1)[0], (240, 240));
    assert_eq!(edge_strength(&s, raw, EdgeOperator::Sobel, 1, 1), 339);
    // A plane in depth has no Laplacian.
    assert_eq!(laplace(&s, raw, 1, 1)[0], 0);
}

#[test]
fn image_space_edges_golden() {
    let (mesh_v, mesh_t) = teapot_mesh();
    let mesh = fixel::geometry::Mesh::new(&mesh_v, &mesh_t).unwrap();
    let (model, view, proj, eye) = teapot_camera();
    let mut lights = Lights::<2>::new(Specular::BlinnPhong);
    lights.push(Light::directional(Vec3::from_f32(-0.4, -0.8, -0.5), RgbFx::WHITE)).unwrap();
    lights.ramp = Some(toon_ramp(4).unwrap());
    let material = Material::matte(RgbFx::from_f32(0.4, 0.75, 0.55)).with_ambient(RgbFx::from_f32(0.2, 0.35, 0.25));
    let o = LitObject::try_new(model, view, proj, &lights, material).unwrap();
    let state = RasterState::new().with_cull(CullMode::Back);
    let mut frame = Frame::new(W, H);
    frame.fb().clear(Rgb888::new(235, 232, 220));
    o.draw(&mut frame.fb(), Shading::Phong, (mesh.vertices(), mesh.index_list()), state, None).unwrap();
    // The normal buffer: the same geometry, normals as colours.
    let mut normals = Frame::new(W, H);
    let mut nfb = normals.fb();
    nfb.clear(Rgb888::new(128, 128, 128));
    let p = Pipeline::new(fixel::shaders::PhongVertex(o), NormalColor { first: 3 }).with_state(state);
    p.draw_indexed(&mut nfb, mesh.vertices(), mesh.index_list(), Topology::TriangleList).unwrap();
    let _ = eye;
    let depth = DepthBuffer::new(&mut frame.depth, W, H).unwrap();
    let nbuf = ColorBuffer::new(&mut normals.color, W, H).unwrap();
    let mut color = ColorBuffer::new(&mut frame.color, W, H).unwrap();
    let creases = ink_edges(&nbuf, normal_value, EdgeOperator::Sobel, 700, &mut color, Rgb888::new(40, 50, 170));
    let internal = ink_edges(&depth, depth_value, EdgeOperator::Laplace, 6000, &mut color, Rgb888::new(190, 40, 30));
    let profile = ink_edges(&depth, depth_value, EdgeOperator::Sobel, 6000, &mut color, Rgb888::new(10, 10, 10));
    println!("inked: profile {profile}, internal {internal}, normal creases {creases}");
    assert!(profile > 200 && internal > 20 && creases > 50, "{profile} {internal} {creases}");
    check_golden("effects_npr_image_edges", W, H, &to_rgba(&frame.color));
}
