//! The ray tracer's primary rays against the rasterizer: the same mesh
//! through the same `projection * view` covers the same pixels, except
//! where a silhouette edge passes within a sub-pixel tolerance of a pixel
//! centre (the rasterizer snaps vertices to 1/256 pixel, the tracer
//! intersects the unsnapped triangles).

mod raytrace_scenes;

use fixel::color::{Rgb888, RgbColor, RgbFx};
use fixel::lighting::{Lights, Material, Specular};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec3};
use fixel::pipeline::Pipeline;
use fixel::primitive::Topology;
use fixel::raytrace::*;
use fixel::shaders::SolidColor;
use fixel::target::{ColorBuffer, Framebuffer, PixelRect};
use fixel::vertex::{ClipVertex, VertexShader};

struct Transform(Mat4);

impl VertexShader<0> for Transform {
    type Input = Vec3;
    fn shade(&self, p: &Vec3) -> ClipVertex<0> {
        ClipVertex::new(self.0.transform_point(*p), [])
    }
}

fn coverage_both_ways(
    w: u32,
    h: u32,
    view: Mat4,
    mesh: &(Vec<Vec3>, Vec<Vec3>, Vec<[u16; 3]>),
) -> (Vec<bool>, Vec<bool>) {
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(60.0)), aspect_ratio(w, h), fx(0.1), fx(100.0)).unwrap();
    let vp = proj * view;
    // Rasterized: white where covered.
    let mut px = vec![Rgb888::BLACK; (w * h) as usize];
    {
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, w, h).unwrap());
        let pipe = Pipeline::new(Transform(vp), SolidColor(Rgb888::WHITE));
        pipe.draw_indexed(&mut fb, &mesh.0, mesh.2.as_flattened(), Topology::TriangleList).unwrap();
    }
    let raster: Vec<bool> = px.iter().map(|c| c.r() > 0).collect();
    // Traced: any hit through the pixel centre.
    let m = Mesh::new(&mesh.0, None, &mesh.2, 0).unwrap();
    let lights = Lights::<1>::new(Specular::Phong);
    let mats = [TraceMaterial::opaque(Material::matte(RgbFx::WHITE).with_ambient(RgbFx::WHITE))];
    let scene = Scene { materials: &mats, lights: &lights, area_lights: &[], background: RgbFx::BLACK };
    let dims = UniformGrid::dims_for(&m, 2);
    let (ns, nr) = UniformGrid::required(&m, dims);
    let (mut starts, mut refs, mut marks) = (vec![0; ns], vec![0; nr], vec![0; m.len()]);
    let grid =
        UniformGrid::build(&m, dims, GridMemory { starts: &mut starts, refs: &mut refs, marks: &mut marks }).unwrap();
    let mut tracer = Tracer::new(grid, scene, Settings::default().with_max_depth(0));
    let camera = Camera::new(&vp, PixelRect::new(0, 0, w as i32, h as i32).unwrap()).unwrap();
    let mut out = vec![Rgb888::BLACK; (w * h) as usize];
    render(&mut tracer, &camera, &mut ColorBuffer::new(&mut out, w, h).unwrap());
    (raster, out.iter().map(|c| c.r() > 0).collect())
}

fn check(w: u32, h: u32, raster: &[bool], traced: &[bool]) -> usize {
    let at = |m: &[bool], x: i32, y: i32| {
        x >= 0 && y >= 0 && x < w as i32 && y < h as i32 && m[(y as u32 * w + x as u32) as usize]
    };
    let mut mismatches = 0;
    let mut boundary = 0;
    for y in 0..h as i32 {
        for x in 0..w as i32 {
            let r = at(raster, x, y);
            let on_edge = [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|&(dx, dy)| at(raster, x + dx, y + dy) != r);
            boundary += on_edge as usize;
            if r != at(traced, x, y) {
                assert!(on_edge, "pixel ({x}, {y}) differs away from any silhouette edge");
                mismatches += 1;
            }
        }
    }
    assert!(boundary > 50);
    // Only pixel centres within a small fraction of a pixel of an edge can
    // differ: a small share of the boundary pixels.
    assert!(mismatches * 20 <= boundary, "{mismatches} of {boundary} boundary pixels differ");
    mismatches
}

#[test]
fn silhouettes_match_the_rasterizer() {
    let (w, h) = (160, 120);
    let sphere = raytrace_scenes::uv_sphere([0.0, 0.0, 0.0], 1.0, 16, 24);
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.5, 0.8, 3.2), Vec3::ZERO, Vec3::Y).unwrap();
    let (r, t) = coverage_both_ways(w, h, view, &sphere);
    let covered = r.iter().filter(|&&c| c).count();
    assert!(covered > 2000, "{covered}");
    let m = check(w, h, &r, &t);
    eprintln!("sphere mesh: {covered} pixels covered, {m} differ");
    let torus = raytrace_scenes::torus([0.3, -0.2, 0.0], 1.2, 0.45, 24, 12);
    let view = Mat4::try_look_at_rh(Vec3::from_f32(-1.0, 2.5, 3.0), Vec3::ZERO, Vec3::Y).unwrap();
    let (r, t) = coverage_both_ways(w, h, view, &torus);
    let m = check(w, h, &r, &t);
    eprintln!("torus mesh: {m} differ");
}
