//! Radiosity (lecture 14): diffuse global illumination by patches, form
//! factors from hemicubes rasterized with fixel's own z-buffer pipeline,
//! Gauss-Seidel gathering and progressive shooting, and display by
//! Gouraud shading of the radiosity averaged to patch corners.
//!
//! The steps of the notes' "summary of the radiosity method", one file
//! each: 1. [`Surface`]s meshed into [`Patch`]es ([`mesh_surfaces`]), each
//! with area, normal, reflectance `R_i` and emission `E_i` per RGB channel;
//! 2. form factors by the [`Hemicube`] with its [`DeltaFormFactors`] tables
//! ([`FormFactors`], reciprocity by [`reciprocal`]); 3. solving
//! `B_i = E_i + R_i sum_j B_j F_ij` by [`gauss_seidel`] (or the notes'
//! [`jacobi_step`]) or by [`Shooting`] the largest unshot radiosity, both
//! with a callback after each step; 4. [`corner_radiosity`] and
//! [`draw_radiosity`]; and the a-posteriori [`mark_discontinuities`] /
//! [`subdivide_marked`].
//!
//! `no_std`, no heap (every table, matrix, buffer and solution lives in
//! caller memory) and integer only: form factors are 0.32 fractions,
//! radiosities 16.16 [`RgbFx`](crate::color::RgbFx). Patch geometry obeys
//! the ray tracer's scene range (coordinates within +-1024).

mod adaptive;
mod delta;
mod display;
mod form_factors;
mod gather;
mod hemicube;
mod mesher;
mod patch;
mod shoot;

pub use adaptive::{mark_discontinuities, subdivide_marked};
pub use delta::DeltaFormFactors;
pub use display::{corner_radiosity, draw_radiosity};
pub use form_factors::{reciprocal, FormFactor, FormFactorRows, FormFactors};
pub use gather::{gauss_seidel, gauss_seidel_step, jacobi_step, max_change};
pub use hemicube::{Hemicube, PatchTransform};
pub use mesher::{mesh_surfaces, Surface};
pub use patch::Patch;
pub use shoot::Shooting;
