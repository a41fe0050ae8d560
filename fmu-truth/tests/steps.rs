//! Communication-step independence: the outputs are functions of time alone, so a master
//! stepping at 0.01 s and one stepping at 10 s read the same numbers at common times.

mod common;

use common::*;

/// Runs `params` to `end` with `per_10s` steps per 10 s, returning the outputs every 10 s.
/// The times are k/n·10 computed by one division each, so that both runs ask for bit-identical
/// communication points (t + h = t_{k+1} exactly: h = t_{k+1} − t_k is exact by Sterbenz).
fn every_10s(sim: &mut Sim, end: f64, per_10s: usize) -> Vec<Out> {
    let n = (end / 10.0).round() as usize * per_10s;
    let mut outs = vec![sim.read()];
    for k in 1..=n {
        let t = 10.0 * k as f64 / per_10s as f64;
        let out = sim.step_to(t);
        assert_eq!(sim.t, t);
        if k % per_10s == 0 {
            outs.push(out);
        }
    }
    outs
}

/// Largest relative difference of all outputs. The brief asks for 1e-9 relative; since both
/// runs evaluate the same series at the same times, the outputs should be bit-identical, and
/// 1e-13 relative (about 500 ulp) is asserted — a master that re-integrated anything per step
/// would differ at 1e-6 or worse.
fn compare(what: &str, fine: &[Out], coarse: &[Out]) {
    assert_eq!(fine.len(), coarse.len());
    let mut worst = 0.0f64;
    for (a, b) in fine.iter().zip(coarse) {
        assert_eq!(a.t, b.t);
        for (i, (x, y)) in a.all.iter().zip(&b.all).enumerate() {
            let d = (x - y).abs();
            let scale = x.abs().max(y.abs());
            assert!(
                d <= 1e-13 * scale,
                "{what} t={}: {} = {x} (h = 0.01) vs {y} (h = 10)",
                a.t,
                OUTPUTS[i]
            );
            if scale > 0.0 {
                worst = worst.max(d / scale);
            }
        }
    }
    println!(
        "{what}: {} common times, max relative difference {worst:e}",
        fine.len()
    );
}

#[test]
fn a_seed_mission_gives_the_same_outputs_at_0_01_s_and_10_s_steps() {
    let p = [P::S("mission", "london-amsterdam")];
    let fine = every_10s(&mut Sim::new(&p), 3600.0, 1000);
    let coarse = every_10s(&mut Sim::new(&p), 3600.0, 1);
    compare("london-amsterdam", &fine, &coarse);
}

#[test]
fn a_manoeuvring_flight_gives_the_same_outputs_at_0_01_s_and_10_s_steps() {
    let dir = tempfile::tempdir().unwrap();
    let mission = r#"
        [start]
        lat_deg = 51.5
        lon_deg = -0.12
        alt = 10000
        v_north = 200.0
        [[leg]]
        type = "turn"
        bank_deg = -30
        heading_change_deg = -135
        [[leg]]
        type = "climb"
        rate = 15
        to_alt = 11000
        [[leg]]
        type = "speed"
        to_speed = 230
        acceleration = 0.7
        [[leg]]
        type = "cruise"
        duration = 300
        "#;
    let mut probe = Sim::with_file(&dir, mission, &[]);
    // Whole 10 s only: run to the last multiple of 10 s before the end.
    let end = {
        let mut t = 0.0;
        while probe.try_step_to(t + 10.0).is_ok() {
            t += 10.0;
        }
        t
    };
    assert!(end > 400.0, "mission end {end}");
    let fine = every_10s(&mut Sim::with_file(&dir, mission, &[]), end, 1000);
    let coarse = every_10s(&mut Sim::with_file(&dir, mission, &[]), end, 1);
    compare("manoeuvres", &fine, &coarse);
}

/// The outputs are evaluated only for the groups read since the last step: a master that reads
/// a few of them, or that takes an FMU state in between, must still read the same numbers as
/// one that reads all of them every time.
#[test]
fn reading_some_outputs_gives_the_same_numbers_as_reading_all() {
    let p = [P::S("mission", "london-glasgow")];
    let mut all = Sim::new(&p);
    let mut some = Sim::new(&p);
    let few: Vec<u32> = ["alt", "dtheta_x", "dvel_z"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let mut x = [0.0; 3];
    for k in 1..=1000 {
        let t = 0.5 * k as f64;
        let expected = all.step_to(t);
        some.inst.do_step(some.t, t - some.t).unwrap();
        some.t = t;
        some.inst.get_real(&few, &mut x).unwrap();
        for (i, &v) in few.iter().enumerate() {
            let name = OUTPUTS[(v - vr("lat")) as usize];
            assert_eq!(x[i], expected.get(name), "{name} at {t}");
        }
        if k % 100 == 0 {
            // A state taken with only some outputs current, restored elsewhere and read whole.
            let state = some.inst.snapshot().unwrap();
            let mut other = Sim::new(&p);
            other.inst.restore(&state).unwrap();
            other.t = t;
            assert_eq!(other.read(), expected, "restored at {t}");
            assert_eq!(some.read(), expected, "all outputs at {t}");
        }
    }
}
