//! CRC-32 as used by IEEE 802.3 (Ethernet), zlib and PNG: reflected
//! polynomial `0xEDB8_8320`, initial value and final XOR `0xFFFF_FFFF`.
//!
//! It protects the binary coefficient tables (see [`crate::table`]). The
//! 256-entry lookup table is generated at compile time, so the runtime cost
//! is one table read and two XORs per byte, and nothing lives in RAM.

/// The reflected IEEE 802.3 generator polynomial.
pub const POLYNOMIAL: u32 = 0xEDB8_8320;

/// CRC of every byte value, so the update loop handles a byte per step.
const TABLE: [u32; 256] = build_table();

// Indexing is bounded by the `while` conditions and evaluated at compile
// time, where an out-of-bounds access would be a build error, not a panic.
#[allow(clippy::indexing_slicing)]
const fn build_table() -> [u32; 256] {
    let mut table = [0u32; 256];
    let mut byte = 0usize;
    while byte < 256 {
        let mut crc = byte as u32;
        let mut bit = 0;
        while bit < 8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ POLYNOMIAL
            } else {
                crc >> 1
            };
            bit += 1;
        }
        table[byte] = crc;
        byte += 1;
    }
    table
}

/// Incremental CRC-32 for data that arrives in pieces.
#[derive(Debug, Clone, Copy)]
pub struct Crc32 {
    state: u32,
}

impl Default for Crc32 {
    fn default() -> Self {
        Self::new()
    }
}

impl Crc32 {
    /// A hasher that has seen no data yet.
    pub const fn new() -> Self {
        Self { state: 0xFFFF_FFFF }
    }

    /// Feeds `data` into the checksum.
    pub fn update(&mut self, data: &[u8]) {
        for &byte in data {
            let index = usize::from((self.state as u8) ^ byte);
            // `index` is a u8, so the lookup always hits; the fallback only
            // exists to keep the code free of panicking paths.
            let entry = TABLE.get(index).copied().unwrap_or(0);
            self.state = (self.state >> 8) ^ entry;
        }
    }

    /// The checksum of everything fed so far.
    pub const fn finish(&self) -> u32 {
        self.state ^ 0xFFFF_FFFF
    }
}

/// CRC-32 (IEEE 802.3) of `data` in one call.
pub fn crc32(data: &[u8]) -> u32 {
    let mut hasher = Crc32::new();
    hasher.update(data);
    hasher.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_check_value() {
        // The catalogued CRC-32/ISO-HDLC check value (crc32 of the ASCII
        // digits "123456789"), exact.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    }

    #[test]
    fn empty_input_is_zero() {
        // Init and final XOR cancel on empty input: CRC-32 definition, exact.
        assert_eq!(crc32(&[]), 0);
    }

    #[test]
    fn known_vector_text() {
        // Widely published CRC-32 of "The quick brown fox jumps over the lazy
        // dog" (e.g. zlib's crc32), exact.
        assert_eq!(
            crc32(b"The quick brown fox jumps over the lazy dog"),
            0x414F_A339
        );
    }

    #[test]
    fn incremental_equals_one_shot() {
        let data = b"123456789";
        let mut hasher = Crc32::new();
        let (head, tail) = data.split_at(4);
        hasher.update(head);
        hasher.update(tail);
        assert_eq!(hasher.finish(), crc32(data));
    }

    #[test]
    fn table_matches_bitwise_definition() {
        // Entry 1 and 128 of the reflected table are fixed by the polynomial:
        // 1 shifts through 8 steps, 128 needs one reduction at the 8th step.
        assert_eq!(TABLE[128], POLYNOMIAL);
        assert_eq!(TABLE[1], 0x7707_3096);
    }
}
