//! Coupled steps per second, truth → INS through their C ABIs: one hour at 100 Hz of
//! London→Amsterdam, with each step the truth's doStep, one GetReal of its 7 outputs the INS
//! needs, one SetReal into the INS, and the INS's doStep. Target: ≥ 3 M coupled steps/s.
//!
//! `cargo bench -p schuler-tests --bench coupled_steps`

use std::time::Instant;

use schuler_tests::coupled::{Coupled, P};

fn main() {
    println!("truth -> ins, London-Amsterdam, 360000 coupled steps of 0.01 s, best of 3");
    // `COUPLED_ONLY=navigation` (or `ideal`) runs one grade with error prediction, for profiling.
    let only = std::env::var("COUPLED_ONLY").ok();
    let configs: Vec<(&str, bool)> = match only.as_deref() {
        Some(g) => vec![(g, true)],
        None => ["ideal", "navigation"]
            .into_iter()
            .flat_map(|g| [(g, true), (g, false)])
            .collect(),
    };
    {
        for (grade, predict) in configs {
            let best = (0..3)
                .map(|_| {
                    let mut c = Coupled::new(
                        &[P::S("mission", "london-amsterdam")],
                        &[P::S("imu_grade", grade), P::B("predict_errors", predict)],
                    );
                    let start = Instant::now();
                    c.run(3600.0, 0.01);
                    360_000.0 / start.elapsed().as_secs_f64()
                })
                .fold(0.0f64, f64::max);
            println!(
                "  {grade:<10} predict_errors={predict:<5}  {:>5.2} M coupled steps/s (target >= 3)",
                best / 1e6
            );
        }
    }
}
