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
