//! The snapshot's bytes: little-endian numbers written in order, read back
//! with the name of what is read for the errors, and the checksum.

use crate::sim::SimError;

pub(super) fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

pub(super) struct Writer(pub(super) Vec<u8>);

impl Writer {
    pub(super) fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    pub(super) fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub(super) fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub(super) fn f32(&mut self, v: f32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub(super) fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
}

pub(super) struct Reader<'a> {
    pub(super) b: &'a [u8],
    pub(super) at: usize,
}

pub(super) fn bad(why: impl Into<String>) -> SimError {
    SimError::BadSnapshot(why.into())
}

impl<'a> Reader<'a> {
    pub(super) fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], SimError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len());
        let end = end.ok_or_else(|| bad(format!("cut short while reading {what}")))?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    pub(super) fn u8(&mut self, what: &str) -> Result<u8, SimError> {
        Ok(self.take(1, what)?[0])
    }
    pub(super) fn u32(&mut self, what: &str) -> Result<u32, SimError> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }
    pub(super) fn u64(&mut self, what: &str) -> Result<u64, SimError> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }
    pub(super) fn f32(&mut self, what: &str) -> Result<f32, SimError> {
        Ok(f32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }
    pub(super) fn f64(&mut self, what: &str) -> Result<f64, SimError> {
        Ok(f64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }
    /// A count of items of `size` bytes each that the rest can hold.
    pub(super) fn count(&mut self, what: &str, size: usize, most: usize) -> Result<usize, SimError> {
        let n = self.u32(what)? as usize;
        if n > most || n.saturating_mul(size) > self.b.len() - self.at {
            return Err(bad(format!("{n} {what} cannot be right")));
        }
        Ok(n)
    }
    pub(super) fn bool(&mut self, what: &str) -> Result<bool, SimError> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(bad(format!("{what} = {v}, expected 0 or 1"))),
        }
    }
}

pub(super) fn finite_nonneg(what: &str, v: f64) -> Result<f64, SimError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(bad(format!("{what} = {v}, expected a finite value >= 0")))
    }
}
