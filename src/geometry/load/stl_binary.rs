//! Binary STL as a stream of [`Facet`]s.
//!
//! Layout (little-endian): an 80-byte header, a `u32` facet count, then per
//! facet 50 bytes: normal, three vertices (12 IEEE 754 `f32`s) and a `u16`
//! attribute word (ignored). The file length must be exactly
//! `84 + 50 * count`; floats are converted bit-exactly by
//! [`fx_from_f32_bits`].

use super::error::ParseError;
use super::facet::Facet;
use super::number::{fx_from_f32_bits, NumberError};
use crate::geometry::MeshVertex;
use crate::math::{Fx, Vec3};

/// Bytes before the first facet: header and count.
pub const HEADER_LEN: usize = 84;

/// Bytes per facet record.
pub const FACET_LEN: usize = 50;

/// Reads binary STL from a byte slice, one [`Facet`] per `next`.
///
/// [`StlBinary::new`] checks the header and the exact length up front, so
/// a truncated file is rejected before any facet is produced; a NaN,
/// infinite or out-of-range coordinate stops the stream with an error at
/// its byte offset.
#[derive(Clone, Debug)]
pub struct StlBinary<'a> {
    records: &'a [u8],
    index: usize,
    count: usize,
    failed: bool,
}

impl<'a> StlBinary<'a> {
    /// A reader over a whole file; fails if the file is shorter than the
    /// header or its length does not match the facet count.
    pub fn new(bytes: &'a [u8]) -> Result<Self, ParseError> {
        let Some((header, records)) = bytes.split_at_checked(HEADER_LEN) else {
            return Err(ParseError::byte(bytes.len() as u64, "an 80-byte header and a 4-byte facet count"));
        };
        let count = u32::from_le_bytes([header[80], header[81], header[82], header[83]]) as usize;
        let needed = (count as u64).saturating_mul(FACET_LEN as u64);
        if records.len() as u64 != needed {
            let at = HEADER_LEN as u64 + (records.len() as u64).min(needed);
            return Err(ParseError::byte(
                at,
                if (records.len() as u64) < needed {
                    "50 bytes per facet of the header's count (file truncated)"
                } else {
                    "the end of the file after the header's facet count"
                },
            ));
        }
        Ok(Self { records, index: 0, count, failed: false })
    }

    /// The facet count of the header.
    #[must_use]
    pub fn facet_count(&self) -> usize {
        self.count
    }

    fn record(&self, k: usize) -> Result<Facet, ParseError> {
        let base = k * FACET_LEN;
        let mut v = [Fx::ZERO; 12];
        for (i, out) in v.iter_mut().enumerate() {
            let at = base + 4 * i;
            let b = self.records.get(at..at + 4).ok_or(ParseError::byte((HEADER_LEN + at) as u64, "a float"))?;
            *out = fx_from_f32_bits(u32::from_le_bytes([b[0], b[1], b[2], b[3]])).map_err(|e| {
                ParseError::byte(
                    (HEADER_LEN + at) as u64,
                    match e {
                        NumberError::NotFinite => "a finite float (found NaN or infinity)",
                        _ => "a coordinate in [-32768, 32768)",
                    },
                )
            })?;
        }
        let p = |i: usize| Vec3::new(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
        let corner = |i: usize| MeshVertex { position: p(i), ..MeshVertex::default() };
        Ok(Facet { corners: [corner(1), corner(2), corner(3)], normal: p(0) })
    }
}

impl Iterator for StlBinary<'_> {
    type Item = Result<Facet, ParseError>;

    fn next(&mut self) -> Option<Result<Facet, ParseError>> {
        if self.failed || self.index >= self.count {
            return None;
        }
        let r = self.record(self.index);
        self.index += 1;
        self.failed = r.is_err();
        Some(r)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = if self.failed { 0 } else { self.count - self.index };
        (0, Some(left))
    }
}

impl core::iter::FusedIterator for StlBinary<'_> {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::load::Location;

    fn file(facets: &[[f32; 12]]) -> std::vec::Vec<u8> {
        let mut out = std::vec![0u8; 80];
        out.extend_from_slice(&(facets.len() as u32).to_le_bytes());
        for f in facets {
            for v in f {
                out.extend_from_slice(&v.to_le_bytes());
            }
            out.extend_from_slice(&[0, 0]);
        }
        out
    }

    #[test]
    fn reads_records_and_checks_lengths() {
        let bytes = file(&[[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 16.75]]);
        let r = StlBinary::new(&bytes).unwrap();
        assert_eq!(r.facet_count(), 1);
        let f: std::vec::Vec<_> = r.collect();
        assert_eq!(f[0].as_ref().unwrap().corners[2].position.z, Fx::from_num(16.75));
        assert_eq!(StlBinary::new(&bytes[..60]).unwrap_err().at, Location::Byte(60));
        assert_eq!(StlBinary::new(&bytes[..100]).unwrap_err().at, Location::Byte(100));
        let mut long = bytes.clone();
        long.push(0);
        assert_eq!(StlBinary::new(&long).unwrap_err().expected, "the end of the file after the header's facet count");
    }

    #[test]
    fn bad_floats_name_their_offset() {
        let bytes = file(&[[0.0, 0.0, 1.0, 0.0, f32::NAN, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]]);
        let e = StlBinary::new(&bytes).unwrap().next().unwrap().unwrap_err();
        assert_eq!(e, ParseError::byte(84 + 16, "a finite float (found NaN or infinity)"));
        let bytes = file(&[[0.0, 0.0, 1.0, 0.0, 1e6, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]]);
        assert_eq!(
            StlBinary::new(&bytes).unwrap().next().unwrap().unwrap_err().expected,
            "a coordinate in [-32768, 32768)"
        );
    }
}
