//! CRC-32 as used by IEEE 802.3 (Ethernet), zlib and PNG: reflected
//! polynomial `0xEDB8_8320`, initial value and final XOR `0xFFFF_FFFF`.
//!
//! It protects the binary coefficient tables (see [`crate::table`]). A
//! 16-entry table of the CRCs of every 4-bit value, generated at compile
//! time, handles a byte in two steps: 64 bytes of flash instead of the
//! 1 KiB of a byte-wise table, which on a 64 KiB microcontroller matters
//! more than the speed of a check that runs once per table load.

/// The reflected IEEE 802.3 generator polynomial.
pub const POLYNOMIAL: u32 = 0xEDB8_8320;

/// CRC of every 4-bit value.
const TABLE: [u32; 16] = build_table();

// Indexing is bounded by the `while` conditions and evaluated at compile
// time, where an out-of-bounds access would be a build error, not a panic.
#[allow(clippy::indexing_slicing)]
const fn build_table() -> [u32; 16] {
    let mut table = [0u32; 16];
    let mut nibble = 0usize;
    while nibble < 16 {
        let mut crc = nibble as u32;
        let mut bit = 0;
        while bit < 4 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ POLYNOMIAL
            } else {
                crc >> 1
            };
            bit += 1;
        }
        table[nibble] = crc;
        nibble += 1;
    }
    table
}

/// One 4-bit step: the low nibble of `state ^ bits` selects the entry.
fn step(state: u32, bits: u8) -> u32 {
    let index = usize::from((state as u8 ^ bits) & 0x0F);
    // `index` is below 16, so the lookup always hits; the fallback only
    // exists to keep the code free of panicking paths.
    (state >> 4) ^ TABLE.get(index).copied().unwrap_or(0)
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
            // Reflected CRC: the low nibble enters first.
            self.state = step(step(self.state, byte), byte >> 4);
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
        // Entry 8 of the reflected nibble table is fixed by the polynomial:
        // it needs one reduction, at the 4th step; entry 1 shifts through
        // four steps with a reduction at the first (0x1DB7_1064 is entry 1
        // of the published 16-entry table of this polynomial).
        assert_eq!(TABLE[8], POLYNOMIAL);
        assert_eq!(TABLE[1], 0x1DB7_1064);
    }

    /// The byte-at-a-time definition (8 shift/reduce steps per byte) on
    /// every byte value and a few states: the nibble steps agree exactly.
    #[test]
    fn nibble_steps_equal_the_bitwise_definition() {
        let bitwise = |mut state: u32, byte: u8| {
            state ^= u32::from(byte);
            for _ in 0..8 {
                state = if state & 1 == 1 {
                    (state >> 1) ^ POLYNOMIAL
                } else {
                    state >> 1
                };
            }
            state
        };
        for state in [0xFFFF_FFFFu32, 0, 0x1234_5678, 0x8000_0001] {
            for byte in 0..=255u8 {
                let mut hasher = Crc32 { state };
                hasher.update(&[byte]);
                assert_eq!(hasher.state, bitwise(state, byte), "{state:#x} {byte}");
            }
        }
    }
}
