//! Instantiate/free cycles do not leak: resident memory stays flat over 1000 of them.
//! Alone in its test binary so that no other test allocates meanwhile.

use schuler_tests::{FmuState, Instance, decay, vr};

/// VmRSS of this process in KiB.
fn rss_kib() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("a VmRSS line")
}

/// One instance's life, with everything that allocates inside the FMU: parameters, a String,
/// steps, GetString's cache, an FMU state got, serialized, deserialized and freed (unless
/// `leak_state`), then fmi2Terminate and fmi2FreeInstance.
fn cycle(i: u32, leak_state: bool) {
    let fmu = decay();
    let inst = Instance::quiet(&fmu, "memory");
    let method = if i % 2 == 1 { "euler" } else { "exact" };
    inst.set_real_ok(vr::K, 0.5 + f64::from(i % 7));
    inst.set_string_ok(vr::METHOD, method);
    inst.init();
    for s in 0..5 {
        inst.step(f64::from(s) * 0.1, 0.1);
    }
    assert_eq!(inst.string(vr::METHOD), method);
    let mut state = FmuState::null();
    inst.ok(inst.get_fmu_state(&mut state), "fmi2GetFMUstate");
    let bytes = inst.serialize(&state);
    inst.ok(
        inst.deserialize_fmu_state(&bytes, &mut state),
        "fmi2DeSerializeFMUstate",
    );
    if !leak_state {
        inst.ok(inst.free_fmu_state(&mut state), "fmi2FreeFMUstate");
    }
    inst.ok(inst.terminate(), "fmi2Terminate");
    // Drop: fmi2FreeInstance.
}

fn growth_kib(cycles: u32, leak_state: bool) -> i64 {
    let before = rss_kib();
    for i in 0..cycles {
        cycle(i, leak_state);
    }
    rss_kib() - before
}

/// Why 256 KiB over 1000 cycles: measured on glibc, a leaked FMU state costs ≈ 570 bytes and
/// a leaked instance ≈ 900 bytes, so a leak of either per cycle adds ≥ 550 KiB and the
/// 1 MiB one might first think of would miss both. Leak-free cycles measure 0 KiB after the
/// warm-up; the margin covers RSS's 4 KiB pages and the 128 KiB steps (M_TOP_PAD) in which
/// glibc grows its heap. Anything leaking more than ~260 bytes per cycle fails.
const LIMIT_KIB: i64 = 256;

#[test]
fn a_thousand_instantiate_free_cycles_do_not_grow_resident_memory() {
    // Warm-up: one-time allocations of the library, the harness and the allocator's arenas.
    growth_kib(100, false);
    let growth = growth_kib(1000, false);
    assert!(
        growth <= LIMIT_KIB,
        "resident memory grew by {growth} KiB over 1000 instantiate/free cycles (limit {LIMIT_KIB})"
    );
    // The measurement can fail: the same cycles, each leaking one FMU state, exceed the limit.
    let leaking = growth_kib(1000, true);
    assert!(
        leaking > LIMIT_KIB,
        "the leak detector is blind: 1000 leaked FMU states grew RSS by only {leaking} KiB"
    );
}
