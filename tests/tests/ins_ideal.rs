//! An ideal IMU on the true flight, truth FMU → INS FMU through the C ABI: the INS must
//! reproduce the trajectory (issue: IMU/INS FMU, first "must show").

use schuler_tests::coupled::{Coupled, P};

fn fly(mission: &str, h: f64, input: &str) -> ([f64; 3], [f64; 3]) {
    let mut c = Coupled::new(
        &[P::S("mission", mission)],
        &[P::S("imu_grade", "ideal"), P::S("imu_input", input)],
    );
    c.run(3600.0, h);
    (c.error_ned(), c.attitude_error())
}

#[test]
fn ideal_imu_reproduces_both_seed_missions_at_100_hz() {
    for mission in ["london-amsterdam", "london-glasgow"] {
        let (e, a) = fly(mission, 0.01, "increments");
        eprintln!("{mission} 100 Hz increments: error N/E/D {e:?} m, attitude {a:?} rad");
        assert!(
            e[0].hypot(e[1]) <= 0.01 && e[2].abs() <= 0.01,
            "{mission}: {e:?}"
        );
        assert!(a.iter().all(|x| x.abs() <= 1e-8), "{mission}: {a:?}");
    }
}

/// The same flights at 10 Hz increments and at 100 Hz from rates. The counters are exact at
/// any step, so 10 Hz loses only what the mechanization's mid-interval extrapolations lose
/// (O(h²) per step on smooth flight); rates are averaged over each step (trapezoid, O(h³)
/// per step on the slowly turning earth-and-transport rate): both stay far below a metre in
/// an hour of these constant-velocity flights. The bounds (0.1 m at 10 Hz, 1 m for rates) are
/// loose on purpose; the figures are printed.
#[test]
fn ideal_imu_at_10_hz_and_from_rates_at_100_hz() {
    for mission in ["london-amsterdam", "london-glasgow"] {
        for (h, input, bound) in [(0.1, "increments", 0.1), (0.01, "rates", 1.0)] {
            let (e, a) = fly(mission, h, input);
            eprintln!(
                "{mission} {} Hz {input}: error N/E/D {e:?} m, attitude {a:?} rad",
                (1.0 / h).round()
            );
            assert!(
                e[0].hypot(e[1]) <= bound && e[2].abs() <= bound,
                "{mission} {input} at {h} s: {e:?}"
            );
            assert!(a.iter().all(|x| x.abs() <= 1e-6), "{mission}: {a:?}");
        }
    }
}
