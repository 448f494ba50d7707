//! The standard scenes of the benchmarks and demos, built from fixel's own
//! integer code (`no_std`, tables evaluated at compile time), so the host,
//! a Cortex-M0 and a Cortex-M4 render the same bytes.
//!
//! The definitions follow the project's bench-scene notes: OpenGL
//! conventions, a UV sphere of 32 x 32 quads seen through
//! `gluPerspective(60 deg, W/H, 0.1, 100)`, and so on; see each item.
//! [`mod@bench`] draws them into a framebuffer, a display list or a band.

pub mod bench;
pub mod checker;
pub mod fill;
pub mod flythrough;
pub mod lambert;
pub mod many_small;
pub mod shapes;
pub mod showcase;
pub mod sphere;
