//! Maths (lectures 1–2): fixed-point scalars, vectors, matrices, transforms,
//! viewing, projections and window normalisation.
//!
//! Conventions, stated once for the crate: column vectors, `M * v`,
//! column-major storage; angles in radians; matrices compose right to left
//! (`T * S` scales first).

pub mod angle;
pub mod camera;
pub mod exp;
pub mod fixed_point;
pub mod inv_sqrt;
pub mod mat4;
pub mod prepared_mat4;
pub mod projection;
pub mod reciprocal;
pub(crate) mod small_rem;
pub mod transform;
pub mod trig;
pub mod vec;
pub mod wide;
pub(crate) mod wide_mul;
pub mod window;

pub use angle::Angle;
pub use fixed_point::{fx, fx_bits, fx_int, try_fx, Fx, SubPixel};
pub use mat4::Mat4;
pub use prepared_mat4::PreparedMat4;
pub use projection::aspect_ratio;
pub use reciprocal::Reciprocal;
pub use vec::{Vec2, Vec3, Vec4};
pub use wide::{DVec3, DVec4, Fx64};
pub use window::{Normalisation, Window};
