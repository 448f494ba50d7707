//! Curves (lecture 12): parametric polynomials, interpolating cubic
//! splines, Bezier curves of any degree, continuity of joins, and sampling
//! into line strips for the pipeline.
//!
//! All evaluation is fixed point: control points are 16.16 ([`Vec3`]),
//! evaluation runs in 32.32 ([`affine`]) and results are rounded once.
//!
//! [`Vec3`]: crate::math::Vec3

pub mod affine;
mod bezier;
mod continuity;
mod curve;
mod polynomial;
mod sample;
mod spline;

pub use bezier::{Bezier, MAX_BEZIER_POINTS};
pub use continuity::{c1_continuation, join_continuity, Continuity};
pub use curve::Curve;
pub use polynomial::{Cubic, PolynomialCurve, Quadratic, CUBIC_PATCH_MATRIX};
pub use sample::{sample, step_param};
pub use spline::{central_difference, CubicSpline};
