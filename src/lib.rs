#![no_std]
#![deny(missing_docs, missing_debug_implementations, unsafe_op_in_unsafe_fn, unsafe_code)]
#![doc = "fixel: integer and fixed-point 3D rendering (work in progress)."]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(any(test, feature = "std"))]
extern crate std;

mod error;
pub mod math;

pub use error::Error;

/// Largest width or height of a framebuffer, viewport or scissor (4096).
pub const MAX_TARGET_SIZE: u32 = 4096;
