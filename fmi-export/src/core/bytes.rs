//! The little-endian byte writer and reader of FMU states (the `serialize` module frames them):
//! numbers, flags, and strings and vectors prefixed with their length (u32).

/// Little-endian bytes of an FMU state; strings and vectors length-prefixed (u32).
pub struct Writer(pub(crate) Vec<u8>);

impl Writer {
    /// `b`, prefixed with its length (u32).
    pub fn bytes(&mut self, b: &[u8]) {
        self.u32(u32::try_from(b.len()).expect("length fits u32"));
        self.0.extend_from_slice(b);
    }
    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    /// Four bytes, little-endian.
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// Eight bytes, little-endian.
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// Four bytes, little-endian, two's complement.
    pub fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// The IEEE 754 bits, little-endian (bit-exact round trip).
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// The length (u32), then each value as [`Writer::f64`].
    pub fn f64s(&mut self, v: &[f64]) {
        self.u32(u32::try_from(v.len()).expect("length fits u32"));
        v.iter().for_each(|x| self.f64(*x));
    }

    /// The bytes written so far.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True before anything is written.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// Reads what [`Writer`] wrote; every error names what it was reading.
pub struct Reader<'a> {
    pub(crate) b: &'a [u8],
    pub(crate) at: usize,
}

impl<'a> Reader<'a> {
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len());
        let end = end.ok_or_else(|| format!("truncated while reading {what}"))?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    /// The next `N` bytes as an array.
    pub fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        Ok(self.take(N, what)?.try_into().expect("N bytes"))
    }
    /// One byte.
    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.array::<1>(what)?[0])
    }
    /// One byte, 0 or 1 (anything else is an error).
    pub fn bool(&mut self, what: &str) -> Result<bool, String> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("{what}: {b} is not a boolean")),
        }
    }
    /// Four bytes, little-endian.
    pub fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    /// Eight bytes, little-endian.
    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    /// Four bytes, little-endian, two's complement.
    pub fn i32(&mut self, what: &str) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }
    /// An f64 written by [`Writer::f64`]; a non-finite value is an error (no NaN enters a state).
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        let v = f64::from_le_bytes(self.array(what)?);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("{what} is not finite ({v})"))
        }
    }
    /// The bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.b.len() - self.at
    }
    /// Length-prefixed bytes written by [`Writer::bytes`].
    pub fn bytes(&mut self, what: &str) -> Result<&'a [u8], String> {
        let n = self.u32(what)? as usize;
        self.take(n, what)
    }
    /// A length-prefixed UTF-8 string.
    pub fn string(&mut self, what: &str) -> Result<String, String> {
        String::from_utf8(self.bytes(what)?.to_vec()).map_err(|_| format!("{what} is not UTF-8"))
    }
}
