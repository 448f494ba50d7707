//! A spinning, lit cube (Gouraud shading, back faces culled, depth test).
//!
//! ```text
//! cargo run --example spinning_cube                 # writes PNGs to target/example-frames/
//! cargo run --example spinning_cube --features sdl  # a window (apt-get install libsdl2-dev)
//! ```

mod common;

use common::cube::{self, LitMesh};
use fixel::prelude::*;

fn main() {
    let (w, h) = (common::SIZE.width, common::SIZE.height);
    let (vertices, indices) = (cube::vertices(), cube::indices());
    let mut color = vec![Rgb565::BLACK; (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    common::show("spinning_cube", |frame, display| {
        let mut fb = Framebuffer::new(
            ColorBuffer::new(&mut color, w, h).expect("colour buffer"),
            DepthBuffer::new(&mut depth, w, h).expect("depth buffer"),
        )
        .expect("framebuffer");
        fb.clear(Rgb565::new(3, 6, 8));
        let state = RasterState::new().with_cull(CullMode::Back);
        let pipeline =
            Pipeline::new(LitMesh::spinning(frame as f32 * 0.05, w, h), VertexColor::<Rgb565>::new()).with_state(state);
        pipeline.draw_indexed(&mut fb, &vertices, &indices, Topology::TriangleList).expect("draw");
        let Ok(()) = fb.color.present(display);
    });
}
