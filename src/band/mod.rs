//! Band (tile) rendering for small RAM: a frame drawn as horizontal bands
//! into one small colour + depth buffer, each band streamed to the display
//! before the buffer is reused.
//!
//! A 320 x 240 Rgb565 frame with a `u16` depth buffer needs 300 KiB; a
//! band of 16 rows needs 20 KiB. The frame's geometry — vertex shading,
//! clipping, projection, culling, triangle setup — runs once and its
//! triangles are kept in a [`DisplayList`] in caller memory; every band then
//! rasterizes only the triangles whose bounding box touches its rows.
//!
//! # Why the bands are bit-identical to the full frame
//! 1. Setup runs in frame coordinates with the frame's viewport, so a
//!    triangle has the same snapped vertices, edge functions and
//!    barycentric planes whichever band draws it.
//! 2. A band only narrows the pixel rectangle: [`Spans::within`](crate::raster::Spans::within)
//!    starts the exact edge walk at the band's first row, and interpolation
//!    starts every span from the barycentrics of its first pixel, so no
//!    value depends on where the walk began.
//! 3. Within a band, triangles are rasterized in submission order with
//!    their own draw's shader and state, so depth ties and overdraw resolve
//!    as in one pass.
//!
//! The tests check this for random scenes and band heights 1, 7, 16 and 240.
//!
//! # Memory
//! | what | bytes |
//! |---|---|
//! | band buffer | `width x rows x (size_of::<C>() + size_of::<D>())`: 320 wide, Rgb565 + `u16`: 1,280 per row (1 row 1.25 KiB, 8 rows 10 KiB, 16 rows 20 KiB, 240 rows 300 KiB); 160 wide: 640 per row |
//! | display list | `60 + 12 N` per triangle ([`ListedTriangle`]): 60 for flat colour, 96 with 3 varyings |
//! | draw table | `DRAWS x (size_of::<FS>() + size_of::<RasterState>())`, inside the list |
//!
//! A [`TriangleSetup`](crate::setup::TriangleSetup) with 3 varyings takes
//! 368 bytes, so the list keeps the three window vertices instead and sets
//! each triangle up again for each band it touches (two reciprocals' worth
//! of work, against tens of pixels of rasterization).
//!
//! # When the list is full
//! [`DisplayList`] never drops a triangle silently: recording returns
//! [`Error::ScratchTooSmall`](crate::Error::ScratchTooSmall) and the list
//! refuses to rasterize a partial frame. [`BandRenderer`] in
//! [`BandMode::ListedOrRedraw`] then falls back to running the scene's
//! geometry once per band ([`BandMode::Redraw`], which needs no list at
//! all); [`BandMode::Listed`] reports the error instead.
//!
//! # Shaders and state
//! A list holds one fragment shader type `FS` (use an enum for several
//! kinds); each draw's shader value and [`RasterState`](crate::raster::RasterState)
//! are stored once per draw, in a small table inside the list, and each
//! triangle refers to its draw. Consecutive draws with equal shader and
//! state share one entry, so thousands of small draws of one material cost
//! one entry.
//!
//! # Example
//! ```
//! use fixel::band::{BandMode, BandRenderer, DisplayList, DrawSink, ListedTriangle};
//! use fixel::prelude::*;
//!
//! let frame = PixelRect::new(0, 0, 32, 24).unwrap();
//! let tri = [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)]
//!     .map(|(x, y)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []));
//! let pipeline = Pipeline::new(PassThrough, SolidColor(Rgb565::GREEN));
//!
//! let mut storage = [ListedTriangle::<0>::EMPTY; 8];
//! let mut list = DisplayList::<_, 0>::new(&mut storage, frame);
//! let (mut color, mut depth) = ([Rgb565::BLACK; 32 * 8], [0u16; 32 * 8]);
//! let mut rows_seen = 0;
//! let stats = BandRenderer::new(8, BandMode::ListedOrRedraw)
//!     .render(
//!         &mut list,
//!         &mut color,
//!         &mut depth,
//!         Rgb565::BLACK,
//!         |frame| frame.draw(&pipeline, &tri, Topology::TriangleList).map(|_| ()),
//!         |band| {
//!             rows_seen += band.color.height(); // send band.color to the display here
//!             Ok::<(), Error>(())
//!         },
//!     )
//!     .unwrap();
//! assert_eq!((stats.bands, stats.listed, rows_seen), (3, true, 24));
//! ```

mod bands;
mod display_list;
mod listed;
mod renderer;
mod sink;

pub use bands::{band_framebuffer, Bands};
pub use display_list::DisplayList;
pub use listed::ListedTriangle;
pub use renderer::{BandMode, BandRenderer, BandStats, FrameDraws};
pub use sink::DrawSink;
pub(crate) use sink::{setup_indexed, setup_stream};
