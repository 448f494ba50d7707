//! Animation (lecture 2, "flying sequences" and transformations for
//! animation; lecture 12, splines): a camera flying along a cubic spline or
//! Bezier curve with the vertical kept up ([`FlightPath`]), objects moved by
//! composed transforms ([`Motion`]: rotation about a general line,
//! shrinking in place, sliding), and the time of each frame of a sequence
//! ([`frame_time`]).
//!
//! Everything is a pure function of the time `t` in `[0, 1]`, so frame `k`
//! of a sequence is the same on every target and can be rendered alone.
//!
//! ```
//! use fixel::anim::{frame_time, FlightPath, Motion, SplineCurve};
//! use fixel::geometry::curves::CubicSpline;
//! use fixel::math::{fx, Angle, Vec3};
//!
//! let waypoints = [Vec3::from_f32(0.0, 1.0, -8.0), Vec3::from_f32(4.0, 2.0, 0.0), Vec3::from_f32(0.0, 1.0, 8.0)];
//! let flight = FlightPath::new(SplineCurve(CubicSpline::new(&waypoints).unwrap()));
//! let half_turn = Motion::RotateAboutLine { point: Vec3::ZERO, direction: Vec3::Y, angle: Angle::from_degrees(fx(180.0)) };
//! for k in 0..3 {
//!     let t = frame_time(k, 3); // 0, 0.5, 1
//!     // The notes' u, v, w view: the eye at the origin, looking along +z.
//!     let view = flight.view(t).unwrap();
//!     assert!(view.transform_point3(flight.eye(t)).length() <= fx(0.001));
//!     let model = half_turn.at(t).unwrap();
//!     let x = model.transform_point3(Vec3::X).x;
//!     assert!((x - [fx(1.0), fx(0.0), fx(-1.0)][k]).abs() <= fx(0.001));
//! }
//! ```

mod flight;
mod motion;

pub use flight::{Aim, FlightPath, SplineCurve};
pub use motion::{frame_time, Motion};
