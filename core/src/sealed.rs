//! Snapshot bytes that say what they are and notice any change to them.
//!
//! A sealed snapshot is a 4-byte tag naming its kind, a format version (u32, little-endian),
//! the body, and a CRC-32 of everything before it. CRC-32 catches every error burst of up to
//! 32 bits, so any flipped byte, and any truncation, is refused before the body is decoded.
//!
//! ```
//! use isoswarm_core::sealed::{open, seal};
//! let bytes = seal(*b"DEMO", 3, b"body".to_vec());
//! assert_eq!(open(*b"DEMO", 3, "demo", &bytes).unwrap(), b"body");
//! let mut flipped = bytes.clone();
//! flipped[5] ^= 1;
//! assert!(open(*b"DEMO", 3, "demo", &flipped).unwrap_err().contains("checksum"));
//! ```

const HEADER: usize = 8;
const TRAILER: usize = 4;

/// A buffer holding the header of a sealed snapshot, for the body to be written after it
/// (e.g. by `postcard::to_extend`); pass it to [`finish`].
pub fn begin(tag: [u8; 4], version: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity(256);
    out.extend_from_slice(&tag);
    out.extend_from_slice(&version.to_le_bytes());
    out
}

/// Appends the checksum to a buffer started with [`begin`].
pub fn finish(mut out: Vec<u8>) -> Vec<u8> {
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// `body` sealed with `tag` and `version`.
pub fn seal(tag: [u8; 4], version: u32, body: Vec<u8>) -> Vec<u8> {
    let mut out = begin(tag, version);
    out.extend_from_slice(&body);
    finish(out)
}

/// The body of sealed bytes, once their tag, version and checksum are checked; the error names
/// `what` the bytes should have been and what is wrong with them.
pub fn open<'a>(
    tag: [u8; 4],
    version: u32,
    what: &str,
    bytes: &'a [u8],
) -> Result<&'a [u8], String> {
    let tag_text = String::from_utf8_lossy(&tag);
    if bytes.len() < HEADER + TRAILER || bytes[..4] != tag {
        return Err(format!(
            "{} bytes are not a {what} snapshot (it starts with the tag {tag_text:?})",
            bytes.len()
        ));
    }
    let (sealed, crc) = bytes.split_at(bytes.len() - TRAILER);
    let crc = u32::from_le_bytes(crc.try_into().expect("4 bytes"));
    if crc32fast::hash(sealed) != crc {
        return Err(format!(
            "the {what} snapshot's checksum does not match its {} bytes: they were changed or cut",
            bytes.len()
        ));
    }
    let found = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
    if found != version {
        return Err(format!(
            "{what} snapshot format {found}; this build reads format {version}"
        ));
    }
    Ok(&sealed[HEADER..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_flipped_byte_and_every_cut_is_refused() {
        let body: Vec<u8> = (0..300u32).map(|i| (i * 7 % 251) as u8).collect();
        let bytes = seal(*b"TEST", 1, body.clone());
        assert_eq!(open(*b"TEST", 1, "test", &bytes).unwrap(), body.as_slice());
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(open(*b"TEST", 1, "test", &b).is_err(), "byte {i} bit {bit}");
            }
        }
        for len in 0..bytes.len() {
            assert!(
                open(*b"TEST", 1, "test", &bytes[..len]).is_err(),
                "cut at {len}"
            );
        }
    }

    #[test]
    fn another_kind_or_version_is_named() {
        let bytes = seal(*b"TEST", 2, vec![1, 2, 3]);
        let e = open(*b"OTHR", 2, "world", &bytes).unwrap_err();
        assert!(e.contains("not a world snapshot"), "{e}");
        let e = open(*b"TEST", 3, "world", &bytes).unwrap_err();
        assert!(e.contains("format 2") && e.contains("format 3"), "{e}");
        assert!(open(*b"TEST", 2, "world", &[]).is_err());
    }
}
