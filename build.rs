//! Two cfgs for what a 32-bit core can multiply.
//!
//! ARMv6-M (Cortex-M0, M0+, M1) has no `SMULL`: there `a as i64 * b as i64`
//! is a call of the library's 64 x 64-bit multiply, and
//! `fixel_no_long_multiply` makes `math::wide_mul::widening_mul` form the
//! same product from four 16 x 16-bit ones inline (and `mul_small` a
//! product by a small factor from three). Without the high word of a
//! product LLVM also divides by a constant through the library, so there
//! `math::small_rem::rem` takes small remainders with one 32-bit multiply.
//!
//! `fixel_narrow_long_multiply` marks the other 32-bit cores, which have
//! that multiply: there `raster::interpolate`'s perspective-correct
//! varyings take their 32-bit-operand form where it gives the same value.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(fixel_no_long_multiply)");
    println!("cargo::rustc-check-cfg=cfg(fixel_narrow_long_multiply)");
    println!("cargo::rerun-if-changed=build.rs");
    let target = std::env::var("TARGET").unwrap_or_default();
    let no_long_multiply = target.starts_with("thumbv6m");
    if no_long_multiply {
        println!("cargo::rustc-cfg=fixel_no_long_multiply");
    }
    if !no_long_multiply && std::env::var("CARGO_CFG_TARGET_POINTER_WIDTH").as_deref() == Ok("32") {
        println!("cargo::rustc-cfg=fixel_narrow_long_multiply");
    }
}
