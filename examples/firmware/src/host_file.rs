//! A file on the debugging host, written through semihosting
//! (`SYS_OPEN` / `SYS_WRITE` / `SYS_CLOSE`). QEMU creates it in its current
//! directory.

use cortex_m_semihosting::{nr, syscall};

/// Semihosting refused to open or write the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HostFileError;

/// An open host file, closed on drop.
pub struct HostFile(usize);

impl HostFile {
    /// Creates (or truncates) `name` for binary writing; `name` must end with a NUL.
    pub fn create(name: &[u8]) -> Result<Self, HostFileError> {
        if name.last() != Some(&0) {
            return Err(HostFileError);
        }
        // SYS_OPEN takes the string and its length without the NUL.
        let fd = unsafe { syscall!(OPEN, name.as_ptr(), nr::open::W_TRUNC_BINARY, name.len() - 1) };
        if fd as isize == -1 {
            return Err(HostFileError);
        }
        Ok(Self(fd))
    }

    /// Writes all of `bytes`.
    pub fn write_all(&mut self, mut bytes: &[u8]) -> Result<(), HostFileError> {
        while !bytes.is_empty() {
            // SYS_WRITE returns the number of bytes NOT written.
            let left = unsafe { syscall!(WRITE, self.0, bytes.as_ptr(), bytes.len()) };
            if left >= bytes.len() {
                return Err(HostFileError);
            }
            bytes = &bytes[bytes.len() - left..];
        }
        Ok(())
    }
}

impl Drop for HostFile {
    fn drop(&mut self) {
        unsafe { syscall!(CLOSE, self.0) };
    }
}
