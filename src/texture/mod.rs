//! Texture mapping (lecture 8; anti-aliasing of textures, lecture 9).
//!
//! Everything lives in caller memory: a [`Texture`] is a view over a slice
//! of texels (in RAM, or a `static` in flash, read in place), a
//! [`MipChain`] a texture plus its smaller levels in another caller slice.
//! Sampling is integer arithmetic from [`Fx`](crate::math::Fx) texture
//! coordinates to an [`Rgba8888`](crate::color::Rgba8888) colour.
//!
//! One idea per file:
//!
//! | file | what |
//! |---|---|
//! | [`format`] | texel storage: typed colour slices, byte formats, palettes |
//! | [`view`] | [`Texture`]: the view over caller memory |
//! | [`address`] | repeat, clamp-to-edge, mirrored repeat, clamp-to-border, per axis |
//! | [`filter`] | nearest and bilinear reconstruction, the blend between levels |
//! | [`mipmap`] | the box-filtered mip chain, built into caller memory |
//! | [`lod`] | level of detail from screen-space derivatives |
//! | [`sampler`] | [`Sampler`]: the above as one sampling state |
//! | [`combine`] | texture and illumination: replace, modulate, decal |
//! | [`procedural`], [`noise`] | `F(p) -> colour` textures: checker, stripes, value noise |
//! | [`parametrize`] | planar, cylindrical, spherical and box mappings that give a mesh `u, v` |
//! | [`cube`] | cube faces of a direction (box mapping, cube maps) |
//! | [`environment`] | sphere and cube environment maps, indexed by the reflected view |
//! | [`bump`] | height maps: bump mapping of normals, displacement of vertices, tangents |
//!
//! Texture coordinates: `u` across, `v` down the texel rows (`v = 0` is
//! the first row of the slice), texel `(x, y)` covers
//! `[x, x + 1) / width x [y, y + 1) / height`, its centre at `+0.5`.
//!
//! # Example
//! ```
//! use fixel::prelude::*;
//! use fixel::texture::{AddressMode, Sampler, Texture};
//!
//! // A 2 x 2 texture: black, white / white, black.
//! let texels = [Rgba8888::BLACK, Rgba8888::WHITE, Rgba8888::WHITE, Rgba8888::BLACK];
//! let t = Texture::from_colors(&texels, 2, 2).unwrap();
//! let s = Sampler::NEAREST.with_address(AddressMode::Repeat, AddressMode::ClampToEdge);
//! assert_eq!(s.sample_level(&t, s.mag, fx(0.75), fx(0.25)), Rgba8888::WHITE);
//! assert_eq!(s.sample_level(&t, s.mag, fx(1.25), fx(-3.0)), Rgba8888::BLACK); // u wraps, v clamps
//! // Bilinear at the centre averages all four.
//! let b = Sampler::BILINEAR;
//! assert_eq!(b.sample_level(&t, b.mag, fx(0.5), fx(0.5)), Rgba8888::new(128, 128, 128, 255));
//! ```

pub mod address;
pub mod bump;
pub mod combine;
pub mod cube;
pub mod environment;
pub mod filter;
pub mod format;
pub mod lod;
pub mod mipmap;
pub mod noise;
pub mod parametrize;
pub mod procedural;
pub mod sampler;
pub mod view;

pub use address::AddressMode;
pub use combine::Combine;
pub use filter::{Filter, MipFilter};
pub use format::{EncodeTexel, Gray8Bytes, Indexed8, Rgb565Le, Rgb888Bytes, Rgba8888Bytes, TexelFormat, Typed};
pub use lod::LodMode;
pub use mipmap::MipChain;
pub use sampler::Sampler;
pub use view::Texture;

/// Largest width or height of a texture (4096 texels): texel coordinates
/// `u * size` of any [`Fx`](crate::math::Fx) `u` then stay within +-2^27.
pub const MAX_TEXTURE_SIZE: u32 = 4096;
