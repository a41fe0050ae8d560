//! The byte format of `fmi2SerializeFMUstate` and `fmi3SerializeFMUState`: a header that ties
//! the state to this model, a postcard payload, and a checksum so that a corrupt buffer is
//! refused rather than loaded. It must not know C buffers: the callers copy the bytes.

use crate::describe::guid_hash;
use crate::instance::Snapshot;
use crate::model::Model;

const MAGIC: &[u8; 8] = b"SCHULER1";
const HEADER: usize = 8 + 16 + 8;
const TRAILER: usize = 8;

/// FNV-1a, 64 bit: enough to catch corruption, not meant against forgery.
pub(crate) const fn fnv64(bytes: &[u8]) -> u64 {
    fnv64_salted(0, bytes)
}

/// [`fnv64`] from its offset basis XOR `salt`. A `const fn` (hence the `while` loop) because it
/// also tags components, see `component::magic`.
pub(crate) const fn fnv64_salted(salt: u64, bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ salt;
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
        i += 1;
    }
    h
}

pub fn serialize<M: Model>(snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let payload = postcard::to_stdvec(snapshot).map_err(|e| format!("cannot encode state: {e}"))?;
    let mut out = Vec::with_capacity(HEADER + payload.len() + TRAILER);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&guid_hash::<M>().to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = fnv64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    Ok(out)
}

pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    if bytes.len() < HEADER + TRAILER || &bytes[..8] != MAGIC {
        return Err("not a serialized state of a Schuler FMU".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - TRAILER);
    if fnv64(body).to_le_bytes() != sum {
        return Err("serialized state is corrupt (checksum mismatch)".into());
    }
    if body[8..24] != guid_hash::<M>().to_le_bytes() {
        return Err(format!(
            "serialized state belongs to another model, not {}",
            M::MODEL_IDENTIFIER
        ));
    }
    let len = u64::from_le_bytes(body[24..32].try_into().expect("8 bytes")) as usize;
    if len != body.len() - HEADER {
        return Err("serialized state has a wrong length".into());
    }
    let snapshot: Snapshot<M> =
        postcard::from_bytes(&body[HEADER..]).map_err(|e| format!("serialized state: {e}"))?;
    if !snapshot.values.fits(M::VARIABLES) {
        return Err("serialized state does not match the variable table".into());
    }
    Ok(snapshot)
}
