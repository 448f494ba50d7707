//! A flying sequence (lecture 2): the camera flies along a cubic spline
//! through a small town, the vertical kept up, while a teapot turns about a
//! tilted axis, a cube circles it about a general line and a ball shrinks
//! in place (`fixel::scenes::flythrough`).
//!
//! ```text
//! cargo run --release --example flythrough            # 24 frames to target/example-frames/
//! cargo run --release --example flythrough -- DIR 48  # 48 frames to DIR
//! ```
//!
//! Each frame is a pure function of its time `t = k / (frames - 1)`, so the
//! sequence is the same on every machine.

use fixel::anim::frame_time;
use fixel::geometry::MeshVertex;
use fixel::prelude::*;
use fixel::scene::{DrawItem, Node};
use fixel::scenes::flythrough::{Flythrough, MESH_SIZE, NODES};

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = args
        .next()
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/example-frames"));
    let frames: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(24).max(1);
    std::fs::create_dir_all(&dir).expect("create the output folder");

    let (w, h) = (320u32, 240u32);
    let mut vertices = vec![MeshVertex::default(); MESH_SIZE.vertices];
    let mut triangles = vec![[0u16; 3]; MESH_SIZE.triangles];
    let scene = Flythrough::new(&mut vertices, &mut triangles).expect("mesh memory");
    let (mut nodes, mut scratch) = ([Node::EMPTY; NODES], [DrawItem::EMPTY; NODES]);
    let mut color = vec![Rgb888::BLACK; (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    for k in 0..frames {
        let t = frame_time(k, frames);
        let mut fb = Framebuffer::new(
            ColorBuffer::new(&mut color, w, h).expect("colour buffer"),
            DepthBuffer::new(&mut depth, w, h).expect("depth buffer"),
        )
        .expect("framebuffer");
        let stats = scene.render(&mut fb, t, &mut nodes, &mut scratch).expect("render");
        let bytes: Vec<u8> = color.iter().flat_map(|c| [c.r(), c.g(), c.b()]).collect();
        let path = dir.join(format!("flythrough-{k:02}.png"));
        image::save_buffer(&path, &bytes, w, h, image::ExtendedColorType::Rgb8).expect("write the PNG");
        println!(
            "{} t = {:.3}: {} instances drawn, {} culled, {} fragments",
            path.display(),
            t.to_num::<f32>(),
            stats.drawn,
            stats.culled,
            stats.draws.fragments
        );
    }
}
