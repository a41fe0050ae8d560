//! Instances on different threads do not interfere: 8 threads, each with its own instance
//! and k, give the bits of the same runs done one after the other.

use std::sync::{Arc, Barrier};

use schuler_tests::{Fmu, Instance, decay, vr};

const THREADS: usize = 8;
const STEPS: u32 = 500;

/// A run with k depending on `id`; x and der_x bits after every step.
fn run(fmu: &Arc<Fmu>, id: usize, start: Option<&Barrier>) -> Vec<(u64, u64, i32)> {
    let inst = Instance::quiet(fmu, &format!("thread-{id}"));
    inst.set_real_ok(vr::K, 0.1 + 0.37 * id as f64);
    inst.set_real_ok(vr::X0, 1.0 + id as f64);
    if id % 2 == 1 {
        inst.set_string_ok(vr::METHOD, "euler");
        inst.set_integer_ok(vr::SUBSTEPS, 3 + id as i32);
    }
    inst.init();
    if let Some(b) = start {
        // All threads step at the same time.
        b.wait();
    }
    let h = 0.01;
    (0..STEPS)
        .map(|i| {
            inst.set_real_ok(vr::U, (f64::from(i) * 0.05 + id as f64).sin());
            inst.step(f64::from(i) * h, h);
            inst.outputs()
        })
        .collect()
}

#[test]
fn eight_instances_on_eight_threads_match_the_serial_runs() {
    let fmu = decay();
    let serial: Vec<_> = (0..THREADS).map(|id| run(&fmu, id, None)).collect();
    let barrier = Arc::new(Barrier::new(THREADS));
    let handles: Vec<_> = (0..THREADS)
        .map(|id| {
            let fmu = Arc::clone(&fmu);
            let barrier = Arc::clone(&barrier);
            std::thread::spawn(move || run(&fmu, id, Some(&barrier)))
        })
        .collect();
    for (id, h) in handles.into_iter().enumerate() {
        let parallel = h.join().unwrap_or_else(|_| panic!("thread {id} panicked"));
        assert_eq!(parallel.len(), STEPS as usize);
        assert!(
            parallel == serial[id],
            "thread {id}: results differ from the serial run"
        );
    }
    // Different k: the runs really differ from each other.
    assert!(serial.windows(2).all(|w| w[0] != w[1]));
}
