//! The IMU error model of seed eqs. (9)–(10), done fully:
//! `f_meas = (I + S_a)(I + M_a) f_true + b_a + b_a,GM + n_a`, and likewise for the gyro,
//! applied to the increments of each interval Δt:
//! `Δv_meas = (I + S)(I + M) Δv + (b + b_GM) Δt + N(0, VRW² Δt)`.
//!
//! Turn-on errors (bias, scale factor, misalignment) are drawn once from the grade's 1σ values;
//! the Gauss–Markov bias instability and the white noise at every interval. All draws come from
//! one xoshiro256++ generator (Blackman & Vigna) seeded by the `seed` parameter, in a fixed
//! order, so a seed gives the same flight bit for bit on every machine.

use nalgebra::{Matrix3, Vector3};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

const G0: f64 = 9.806_65;
const DEG: f64 = std::f64::consts::PI / 180.0;
const HOUR: f64 = 3600.0;
/// 1 µg in m/s².
const UG: f64 = 1e-6 * G0;

/// 1σ statistics of one sensor triad (SI: m/s², rad/s, m/s/√s, rad/√s, s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TriadSpec {
    pub bias: f64,
    pub scale: f64,
    pub misalignment: f64,
    /// Gauss–Markov bias instability: σ and correlation time.
    pub instability: f64,
    pub tau: f64,
    /// White-noise density: velocity random walk (accelerometer) or angle random walk (gyro).
    pub random_walk: f64,
}

/// The statistical spec of an IMU grade, plus the alignment it allows (1σ, NED m, m/s,
/// and roll/pitch/yaw rad).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Spec {
    pub accel: TriadSpec,
    pub gyro: TriadSpec,
    pub init_pos: [f64; 3],
    pub init_vel: [f64; 3],
    pub init_att: [f64; 3],
}

pub const GRADES: &[&str] = &[
    "ideal",
    "seed",
    "navigation",
    "tactical",
    "consumer",
    "custom",
];

/// The built-in grades. Typical values after Groves (2nd ed., §4.4 and Table 4.1),
/// Titterton & Weston (Table 4.1) and manufacturers' data for each class; the seed grade is the
/// seed's Table 3. Alignment: levelling to accelerometer-bias/g, heading to what the class
/// achieves (gyrocompassing for navigation grade, transfer or magnetic alignment below).
pub fn preset(name: &str) -> Option<Spec> {
    let spec = match name {
        "ideal" => Spec::default(),
        // Seed Table 3: attitude ±0.0504 rad, velocity ±1 m/s, position ±1 m, accelerometer
        // bias ±0.01 g, gyro drift "0.0523599 – 0.00349066" read as 3°/h (the upper end),
        // scaling and alignment 0, no noise level given.
        "seed" => Spec {
            accel: TriadSpec {
                bias: 0.01 * G0,
                ..TriadSpec::default()
            },
            gyro: TriadSpec {
                bias: 0.052_359_9 / HOUR,
                ..TriadSpec::default()
            },
            init_pos: [1.0; 3],
            init_vel: [1.0; 3],
            init_att: [0.050_383_292_182; 3],
        },
        // About 1 NM/h: 0.01°/h gyro bias, 25 µg accelerometer bias.
        "navigation" => Spec {
            accel: TriadSpec {
                bias: 25.0 * UG,
                scale: 100e-6,
                misalignment: 20e-6,
                instability: 5.0 * UG,
                tau: 3600.0,
                random_walk: 5.0 * UG, // 5 µg/√Hz
            },
            gyro: TriadSpec {
                bias: 0.01 * DEG / HOUR,
                scale: 5e-6,
                misalignment: 20e-6,
                instability: 0.003 * DEG / HOUR,
                tau: 3600.0,
                random_walk: 0.002 * DEG / HOUR.sqrt(), // 0.002°/√h
            },
            init_pos: [0.0; 3],
            init_vel: [0.01; 3],
            init_att: [25e-6, 25e-6, 1e-3],
        },
        "tactical" => Spec {
            accel: TriadSpec {
                bias: 1e3 * UG,
                scale: 300e-6,
                misalignment: 0.5e-3,
                instability: 50.0 * UG,
                tau: 600.0,
                random_walk: 0.05 / HOUR.sqrt(), // 0.05 m/s/√h
            },
            gyro: TriadSpec {
                bias: 1.0 * DEG / HOUR,
                scale: 100e-6,
                misalignment: 0.5e-3,
                instability: 0.1 * DEG / HOUR,
                tau: 600.0,
                random_walk: 0.05 * DEG / HOUR.sqrt(),
            },
            init_pos: [1.0; 3],
            init_vel: [0.05; 3],
            init_att: [1e-3, 1e-3, 5e-3],
        },
        "consumer" => Spec {
            accel: TriadSpec {
                bias: 10e3 * UG,
                scale: 5e-3,
                misalignment: 5e-3,
                instability: 200.0 * UG,
                tau: 300.0,
                random_walk: 0.2 / HOUR.sqrt(),
            },
            gyro: TriadSpec {
                bias: 36.0 * DEG / HOUR,
                scale: 5e-3,
                misalignment: 5e-3,
                instability: 10.0 * DEG / HOUR,
                tau: 300.0,
                random_walk: 0.5 * DEG / HOUR.sqrt(),
            },
            init_pos: [5.0; 3],
            init_vel: [0.2; 3],
            init_att: [1e-2, 1e-2, 5e-2],
        },
        _ => return None,
    };
    Some(spec)
}

/// Errors that always add, for deterministic studies: `misalignment[i][j]` couples true axis j
/// into measured axis i.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TriadErrors {
    pub bias: Vector3<f64>,
    pub scale: Vector3<f64>,
    pub misalignment: Matrix3<f64>,
}

/// The noise gains of one interval `dt`, kept while the interval stays the same.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
struct StepGains {
    dt: f64,
    /// `N √dt`, the white noise of an increment.
    white: f64,
    /// `e^(−dt/τ)` and `σ √(1 − e^(−2dt/τ))`: the exact Gauss–Markov transition.
    phi: f64,
    markov: f64,
}

impl StepGains {
    fn new(spec: &TriadSpec, dt: f64) -> StepGains {
        let phi = if spec.tau > 0.0 {
            (-dt / spec.tau).exp()
        } else {
            0.0
        };
        StepGains {
            dt,
            white: spec.random_walk * dt.sqrt(),
            phi,
            markov: spec.instability * (1.0 - phi * phi).sqrt(),
        }
    }

    /// A master stepping at `t_k = k h` gives intervals that differ from `h` by rounding; the
    /// gains of such an interval differ from those of `h` by 1e-16 relative, far below anything
    /// the noise model means, so they are recomputed only when the interval really changes.
    fn fits(&self, dt: f64) -> bool {
        (dt - self.dt).abs() <= 1e-9 * dt
    }
}

/// One realized sensor triad.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Triad {
    /// `(I + S)(I + M)`.
    pub gain: Matrix3<f64>,
    pub bias: Vector3<f64>,
    pub markov: Vector3<f64>,
    spec: TriadSpec,
    gains: StepGains,
    /// No error at all: the measurement is the truth.
    perfect: bool,
}

impl Triad {
    fn realize(spec: &TriadSpec, fixed: &TriadErrors, rng: &mut Xoshiro256PlusPlus) -> Triad {
        let mut n = || -> f64 { StandardNormal.sample(rng) };
        let bias = fixed.bias + Vector3::from_fn(|_, _| spec.bias * n());
        let scale = fixed.scale + Vector3::from_fn(|_, _| spec.scale * n());
        let mut m = fixed.misalignment;
        for i in 0..3 {
            for j in 0..3 {
                if i != j {
                    m[(i, j)] += spec.misalignment * n();
                }
            }
        }
        let markov = Vector3::from_fn(|_, _| spec.instability * n());
        let gain =
            (Matrix3::identity() + Matrix3::from_diagonal(&scale)) * (Matrix3::identity() + m);
        Triad {
            perfect: gain == Matrix3::identity()
                && bias == Vector3::zeros()
                && spec.instability == 0.0
                && spec.random_walk == 0.0,
            gain,
            bias,
            markov,
            spec: *spec,
            gains: StepGains::default(),
        }
    }

    /// The measured increment over `dt`; advances the Gauss–Markov state.
    fn measure(
        &mut self,
        truth: &Vector3<f64>,
        dt: f64,
        rng: &mut Xoshiro256PlusPlus,
    ) -> Vector3<f64> {
        if self.perfect {
            return *truth;
        }
        let mut out = self.gain * truth + (self.bias + self.markov) * dt;
        if !self.gains.fits(dt) {
            self.gains = StepGains::new(&self.spec, dt);
        }
        let g = self.gains;
        if self.spec.random_walk > 0.0 {
            for k in 0..3 {
                let x: f64 = StandardNormal.sample(rng);
                out[k] += g.white * x;
            }
        }
        if self.spec.instability > 0.0 && self.spec.tau > 0.0 {
            for k in 0..3 {
                let x: f64 = StandardNormal.sample(rng);
                self.markov[k] = g.phi * self.markov[k] + g.markov * x;
            }
        }
        out
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Imu {
    pub accel: Triad,
    pub gyro: Triad,
    rng: Xoshiro256PlusPlus,
}

/// Initialization errors drawn with the IMU: NED position (m), velocity (m/s), attitude (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InitErrors {
    pub pos: Vector3<f64>,
    pub vel: Vector3<f64>,
    pub att: Vector3<f64>,
}

impl Imu {
    /// Draws the turn-on errors and the initialization errors, in a fixed order.
    pub fn realize(
        spec: &Spec,
        accel: &TriadErrors,
        gyro: &TriadErrors,
        seed: u64,
    ) -> (Imu, InitErrors) {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let a = Triad::realize(&spec.accel, accel, &mut rng);
        let g = Triad::realize(&spec.gyro, gyro, &mut rng);
        let mut draw = |s: &[f64; 3]| {
            Vector3::from_fn(|k, _| {
                let x: f64 = StandardNormal.sample(&mut rng);
                s[k] * x
            })
        };
        let init = InitErrors {
            pos: draw(&spec.init_pos),
            vel: draw(&spec.init_vel),
            att: draw(&spec.init_att),
        };
        (
            Imu {
                accel: a,
                gyro: g,
                rng,
            },
            init,
        )
    }

    /// Measured (angle, velocity) increments of one interval.
    pub fn measure(
        &mut self,
        dtheta: &Vector3<f64>,
        dvel: &Vector3<f64>,
        dt: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let dv = self.accel.measure(dvel, dt, &mut self.rng);
        let dth = self.gyro.measure(dtheta, dt, &mut self.rng);
        (dth, dv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_grade_but_custom_has_a_preset() {
        for g in GRADES {
            assert_eq!(preset(g).is_some(), *g != "custom", "{g}");
        }
        let n = preset("navigation").unwrap();
        assert!((n.gyro.bias - 0.01 * DEG / HOUR).abs() < 1e-20);
        assert!((n.accel.bias - 25e-6 * G0).abs() < 1e-15);
    }

    #[test]
    fn the_same_seed_gives_the_same_imu_and_another_seed_another() {
        let spec = preset("tactical").unwrap();
        let z = TriadErrors::default();
        let (mut a, ia) = Imu::realize(&spec, &z, &z, 7);
        let (mut b, ib) = Imu::realize(&spec, &z, &z, 7);
        let (c, _) = Imu::realize(&spec, &z, &z, 8);
        assert_eq!(ia, ib);
        assert_eq!(a, b);
        assert_ne!(a.accel.bias, c.accel.bias);
        let (th, v) = (Vector3::new(1e-4, 0.0, 0.0), Vector3::new(0.0, 0.0, -0.098));
        assert_eq!(a.measure(&th, &v, 0.01), b.measure(&th, &v, 0.01));
    }

    #[test]
    fn deterministic_errors_enter_as_the_equations_say() {
        let mut fixed = TriadErrors {
            bias: Vector3::new(1e-3, 0.0, 0.0),
            scale: Vector3::new(0.0, 0.0, 1e-3),
            ..TriadErrors::default()
        };
        fixed.misalignment[(0, 2)] = 1e-4;
        let (mut imu, _) = Imu::realize(&Spec::default(), &fixed, &TriadErrors::default(), 1);
        let dv = Vector3::new(0.0, 0.0, -0.1);
        let (_, m) = imu.measure(&Vector3::zeros(), &dv, 0.01);
        // x: bias·dt + misalignment·Δv_z; z: (1 + scale)·Δv_z
        assert!((m.x - (1e-3 * 0.01 + 1e-4 * -0.1)).abs() < 1e-18);
        assert!((m.z - (1.0 + 1e-3) * -0.1).abs() < 1e-17);
    }
}
