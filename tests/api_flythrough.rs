//! Three frames of the flying camera (`scenes::flythrough`): a spline
//! flight with the vertical kept up, looking at a teapot that turns about a
//! tilted axis while a cube circles it about a general line and a ball
//! shrinks in place (goldens `api_flythrough_0`, `_1`, `_2` at t = 0, 1/2, 1).

mod common;

use fixel::anim::frame_time;
use fixel::geometry::MeshVertex;
use fixel::prelude::*;
use fixel::scene::{DrawItem, Node};
use fixel::scenes::flythrough::{Flythrough, MESH_SIZE, NODES};

const W: u32 = 200;
const H: u32 = 150;

#[test]
fn three_frames_of_the_flight() {
    let mut vertices = vec![MeshVertex::default(); MESH_SIZE.vertices];
    let mut triangles = vec![[0u16; 3]; MESH_SIZE.triangles];
    let scene = Flythrough::new(&mut vertices, &mut triangles).unwrap();
    let (mut nodes, mut scratch) = ([Node::EMPTY; NODES], [DrawItem::EMPTY; NODES]);
    let mut frames = Vec::new();
    for k in 0..3 {
        let t = frame_time(k, 3);
        // The camera keeps the vertical up: world +y has no sideways part.
        let view = Flythrough::camera(W, H, t).unwrap().view;
        let up = view.transform_vector(Vec3::Y);
        assert!(up.x.abs() <= Fx::from_bits(2) && up.y > Fx::ZERO, "frame {k}: {up:?}");
        let mut color = vec![Rgb888::BLACK; (W * H) as usize];
        let mut depth = vec![u16::MAX; (W * H) as usize];
        let mut fb =
            Framebuffer::new(ColorBuffer::new(&mut color, W, H).unwrap(), DepthBuffer::new(&mut depth, W, H).unwrap())
                .unwrap();
        let stats = scene.render(&mut fb, t, &mut nodes, &mut scratch).unwrap();
        assert!(stats.drawn >= 8, "frame {k}: {stats:?}");
        common::check_golden(&format!("api_flythrough_{k}"), W, H, &common::to_rgba(&color));
        frames.push(color);
    }
    assert!(frames[0] != frames[1] && frames[1] != frames[2]);
}
