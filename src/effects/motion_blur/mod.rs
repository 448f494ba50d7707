//! Motion blur (lecture 15): fast-moving objects appear blurred because
//! the camera integrates over the exposure.
//!
//! - **Discrete** ([`discrete`]): the object at several past positions,
//!   either drawn over each other with a transparency that grows towards
//!   the present ([`trail_alpha`], the notes' "simplest method") or
//!   rendered as whole sub-frames summed with weights in an
//!   [`Accumulator`] (the exact box or weighted average over the exposure).
//! - **Continuous** ([`velocity`], [`continuous`]): one frame plus a
//!   *velocity buffer* of how far each pixel moved since the previous frame,
//!   from the current and the previous model-view-projection matrices
//!   ([`VelocityVertex`], [`VelocityFragment`]); then every pixel averages
//!   samples along its velocity, centred on it ([`blur_along_velocity`]).
//!
//! Memory on a 320 x 240 frame: the accumulator holds 3 `u16` per pixel
//! (450 KiB; it also works on a band of rows); the velocity buffer 4 bytes
//! per pixel (300 KiB, or 2 bytes per pixel of a band), the blurred output
//! one more colour buffer (150 KiB in Rgb565) and the tile maxima
//! `4 ceil(w / 8) ceil(h / 8)` bytes (4.7 KiB).

pub mod continuous;
pub mod discrete;
pub mod velocity;

pub use continuous::{blur_along_velocity, tile_max_len, VelocityBlur};
pub use discrete::{trail_alpha, Accumulator};
pub use velocity::{Velocity, VelocityFragment, VelocityVertex};
