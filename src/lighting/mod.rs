//! Illumination (lecture 6): light sources, materials and the Phong /
//! Blinn-Phong reflection model, in fixed point.
//!
//! One idea per file: [`Light`] (directional and point sources, the
//! inverse-square and heuristic attenuation laws), [`Material`]
//! (`k_a`, `k_d`, `k_s`, `q`), [`pow`] (the specular exponent with its
//! measured error), [`model`] (the reflection vector, the half vector and
//! the sum over a bounded list of [`Lights`]) and [`NormalMatrix`] (normals
//! under non-uniform scale). The shaders that use them at the three
//! shading levels are in [`shaders`](crate::shaders).
//!
//! # Example
//! ```
//! use fixel::color::RgbFx;
//! use fixel::lighting::{Light, Lights, Material, Specular};
//! use fixel::math::Vec3;
//!
//! let mut lights = Lights::<4>::new(Specular::BlinnPhong);
//! lights.push(Light::directional(Vec3::from_f32(0.0, 0.0, -1.0), RgbFx::WHITE)).unwrap();
//! let red = Material::plastic(RgbFx::from_f32(1.0, 0.0, 0.0), 32);
//! // Facing the light and the viewer head-on: k_a + k_d + k_s.
//! let l = lights.illuminate(&red, Vec3::ZERO, Vec3::Z, Vec3::from_f32(0.0, 0.0, 5.0));
//! assert_eq!(l, RgbFx::from_f32(2.1, 1.0, 1.0));
//! ```

mod light;
mod material;
pub mod model;
mod normal_matrix;
pub mod pow;
mod ramp;

pub use light::{Attenuation, Incidence, Light, LightSource};
pub use material::Material;
pub use model::{half_vector, reflect, Lights, Specular};
pub use normal_matrix::NormalMatrix;
pub use ramp::{DiffuseRamp, MAX_RAMP_STEPS};
