//! FMU state: get/set replays a run bit for bit, serialization carries it to a fresh
//! instance, and a damaged buffer is refused instead of loaded.

use schuler_tests::{FmuState, Instance, decay, vr};

const H: f64 = 0.01;

type Outputs = Vec<(u64, u64, i32)>;

/// k = 0.7, x0 = 2, u = 0.5, initialized and stepped to t = 1.
fn at_t1(prefix: &str) -> Instance {
    let inst = Instance::new(&decay(), prefix);
    inst.set_real_ok(vr::K, 0.7);
    inst.set_real_ok(vr::X0, 2.0);
    inst.set_real_ok(vr::U, 0.5);
    inst.init();
    for i in 0..100 {
        inst.step(f64::from(i) * H, H);
    }
    inst
}

/// From t = 1 to t = 2 with a changing input and the tunable parameter toggled, so that a
/// restore must bring back inputs and parameters too, not only x.
fn continue_to_t2(inst: &Instance) -> Outputs {
    let mut out = Vec::new();
    for i in 100..200 {
        inst.set_real_ok(vr::U, 0.5 + 0.003 * f64::from(i - 100));
        if i == 150 {
            inst.set_boolean_ok(vr::FROZEN, true);
        }
        inst.step(f64::from(i) * H, H);
        out.push(inst.outputs());
    }
    out
}

#[test]
fn set_fmu_state_replays_the_run_bit_for_bit() {
    let inst = at_t1("state-replay");
    let t1 = inst.last_successful_time().unwrap();
    let mut s = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate");
    assert!(!s.is_null(), "fmi2GetFMUstate returned OK and NULL");
    let first = continue_to_t2(&inst);
    inst.ok(inst.set_fmu_state(&s), "fmi2SetFMUstate");
    assert_eq!(inst.last_successful_time().unwrap().to_bits(), t1.to_bits());
    assert_eq!(inst.real(vr::U), 0.5, "the input was not restored");
    assert!(
        !inst.boolean(vr::FROZEN),
        "the tunable parameter was not restored"
    );
    let second = continue_to_t2(&inst);
    assert_eq!(second, first);
    // And once more: setting a state does not consume it.
    inst.ok(inst.set_fmu_state(&s), "fmi2SetFMUstate again");
    assert_eq!(continue_to_t2(&inst), first);
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate");
}

#[test]
fn a_deserialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let fmu = decay();
    let inst = at_t1("state-serialize");
    let mut s = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate");
    let bytes = inst.serialize(&s);
    let original = continue_to_t2(&inst);

    let fresh = Instance::new(&fmu, "state-deserialize");
    let mut t = FmuState::null();
    fresh.ok(
        fresh.deserialize_fmu_state(&bytes, &mut t),
        "fmi2DeSerializeFMUstate",
    );
    assert!(!t.is_null());
    fresh.ok(fresh.set_fmu_state(&t), "fmi2SetFMUstate");
    assert_eq!(continue_to_t2(&fresh), original);
    // The deserialized state serializes to the same bytes.
    assert_eq!(fresh.serialize(&t), bytes);
    fresh.ok(fresh.free_fmu_state(&mut t), "fmi2FreeFMUstate");
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate");
}

#[test]
fn the_serialized_size_is_the_size_serialize_needs() {
    let inst = at_t1("state-size");
    let mut s = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate");
    let size = inst.serialized_fmu_state_size(&s).unwrap();
    assert!(size > 0);
    let mut exact = vec![0u8; size];
    inst.ok(
        inst.serialize_fmu_state(&s, &mut exact),
        "fmi2SerializeFMUstate(size)",
    );
    let mut larger = vec![0xAAu8; size + 16];
    inst.ok(
        inst.serialize_fmu_state(&s, &mut larger),
        "fmi2SerializeFMUstate(size + 16)",
    );
    assert_eq!(larger[..size], exact[..]);
    let mut short = vec![0u8; size - 1];
    inst.expect_error(
        inst.serialize_fmu_state(&s, &mut short),
        "fmi2SerializeFMUstate(size - 1)",
        &["fmi2SerializeFMUstate", &format!("{}", size - 1)],
    );
    // Deserializing exactly `size` bytes works, and the state is the same.
    let mut t = FmuState::null();
    inst.ok(
        inst.deserialize_fmu_state(&exact, &mut t),
        "fmi2DeSerializeFMUstate",
    );
    assert_eq!(inst.serialized_fmu_state_size(&t), Ok(size));
    inst.ok(inst.free_fmu_state(&mut t), "fmi2FreeFMUstate");
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate");
}

/// FNV-1a 64, the checksum of fmi-export's serialize.rs.
fn fnv64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// The same state as written by another model: fmi-export's format is "SCHULER1", a
/// 16-byte GUID hash, the payload length, the payload and an FNV-1a checksum of all that.
/// Changing the GUID hash and recomputing the checksum gives what a different Schuler FMU
/// with the same state layout would write, which only the GUID check can catch.
fn as_another_model(bytes: &[u8]) -> Vec<u8> {
    assert_eq!(
        &bytes[..8],
        b"SCHULER1",
        "fmi-export's state format changed; update this test"
    );
    let mut other = bytes.to_vec();
    let body = other.len() - 8;
    other[8] ^= 0x5A;
    let sum = fnv64(&other[..body]);
    other[body..].copy_from_slice(&sum.to_le_bytes());
    other
}

#[test]
fn a_corrupt_serialized_state_is_refused() {
    let inst = at_t1("state-corrupt");
    let mut s = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate");
    let bytes = inst.serialize(&s);
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate");
    let n = bytes.len();
    let mut flipped = bytes.clone();
    flipped[n / 2] ^= 0xFF;
    let mut other_magic = bytes.clone();
    other_magic[0] ^= 0x20;
    let cases: [(&str, Vec<u8>); 7] = [
        ("one byte flipped in the middle", flipped),
        ("truncated by one byte", bytes[..n - 1].to_vec()),
        ("truncated to half", bytes[..n / 2].to_vec()),
        ("empty", Vec::new()),
        ("another model's state", as_another_model(&bytes)),
        ("another magic", other_magic),
        ("one extra byte", [&bytes[..], &[0]].concat()),
    ];
    for (what, damaged) in &cases {
        let mut t = FmuState::null();
        inst.expect_error(
            inst.deserialize_fmu_state(damaged, &mut t),
            &format!("fmi2DeSerializeFMUstate({what})"),
            &["fmi2DeSerializeFMUstate"],
        );
        assert!(t.is_null(), "{what}: a state was returned");
    }
    // The refusal of another model's bytes says so.
    let mut t = FmuState::null();
    inst.expect_error(
        inst.deserialize_fmu_state(&cases[4].1, &mut t),
        "fmi2DeSerializeFMUstate(another model)",
        &["another model"],
    );
    // The undamaged bytes still load, and the instance is unharmed.
    inst.ok(
        inst.deserialize_fmu_state(&bytes, &mut t),
        "fmi2DeSerializeFMUstate(intact)",
    );
    inst.ok(inst.set_fmu_state(&t), "fmi2SetFMUstate");
    inst.step(1.0, H);
    inst.ok(inst.free_fmu_state(&mut t), "fmi2FreeFMUstate");
}

#[test]
fn free_fmu_state_sets_the_pointer_to_null() {
    let inst = at_t1("state-free");
    let mut s = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate");
    assert!(!s.is_null());
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate");
    assert!(s.is_null(), "fmi2FreeFMUstate left {s:?}");
    // Freeing a NULL state is a no-op.
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate(NULL)");
}

#[test]
fn get_fmu_state_overwrites_an_existing_state() {
    let inst = at_t1("state-overwrite");
    let mut s = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate at t = 1");
    let at_1 = s.as_ptr();
    continue_to_t2(&inst);
    let outputs_at_2 = inst.outputs();
    let t2 = inst.last_successful_time().unwrap();
    inst.ok(inst.get_fmu_state(&mut s), "fmi2GetFMUstate at t = 2");
    assert_eq!(
        s.as_ptr(),
        at_1,
        "a new state was allocated instead of overwriting the given one"
    );
    // Move on, then restore: the state is the one at t = 2.
    inst.step(t2, H);
    inst.ok(inst.set_fmu_state(&s), "fmi2SetFMUstate");
    assert_eq!(inst.last_successful_time().unwrap().to_bits(), t2.to_bits());
    assert_eq!(inst.outputs(), outputs_at_2);
    // fmi2DeSerializeFMUstate into an existing state overwrites it as well.
    let fresh = at_t1("state-overwrite-source");
    let mut f = FmuState::null();
    fresh.ok(fresh.get_fmu_state(&mut f), "fmi2GetFMUstate");
    let bytes_at_1 = fresh.serialize(&f);
    fresh.ok(fresh.free_fmu_state(&mut f), "fmi2FreeFMUstate");
    inst.ok(
        inst.deserialize_fmu_state(&bytes_at_1, &mut s),
        "fmi2DeSerializeFMUstate",
    );
    assert_eq!(s.as_ptr(), at_1);
    inst.ok(inst.set_fmu_state(&s), "fmi2SetFMUstate");
    assert_eq!(inst.integer(vr::STEPS), 100);
    inst.ok(inst.free_fmu_state(&mut s), "fmi2FreeFMUstate");
}
