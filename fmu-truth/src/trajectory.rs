//! The whole true flight as Chebyshev series on short segments of time, so that every output
//! is a function of time alone: a master stepping at 0.01 s and one stepping at 10 s read the
//! same numbers. This module owns what each step reads: the segments' coefficients, their
//! evaluation (Clenshaw) and the outputs at a time ([`Trajectory::sample_groups`]).
//!
//! It must not know how the series are made: missions, phases and fitting are
//! [`crate::build`]'s, which fills a [`Trajectory`] once at initialization.

use nalgebra::{Quaternion, UnitQuaternion};
use schuler_nav::attitude::euler_from_q_nb;
use schuler_nav::ecef::wrap_pi;
use serde::{Deserialize, Serialize};

/// Indices of the fitted outputs.
pub mod out {
    /// n-vector x, y, z; or, on a [`super::Segment`] away from the poles, latitude and
    /// unwrapped longitude in the first two.
    pub const N_E: usize = 0;
    pub const H: usize = 3;
    pub const V_N: usize = 4; // north, east, down
    pub const EULER: usize = 7; // roll, pitch, yaw (unwrapped)
    pub const F_B: usize = 10;
    pub const W_B: usize = 13;
    pub const DTHETA: usize = 16;
    pub const DVEL: usize = 19;
    pub const LAT_RATE: usize = 22;
    pub const LON_RATE: usize = 23;
    pub const W_IN_N: usize = 24;
    pub const GRAVITY: usize = 27;
    /// Attitude quaternion q_nb, scalar first.
    pub const Q: usize = 28;
    pub const COUNT: usize = 32;
}

/// Outputs evaluated together, as bits: a master that reads some of them pays for those only.
pub mod group {
    /// Latitude and longitude.
    pub const POSITION: u8 = 1;
    /// Altitude alone, what a baro-aided INS reads.
    pub const ALTITUDE: u8 = 2;
    pub const VELOCITY: u8 = 4;
    pub const ATTITUDE: u8 = 8;
    /// Specific force and angular rate.
    pub const RATES: u8 = 16;
    /// Angle and velocity increments.
    pub const INCREMENTS: u8 = 32;
    /// Latitude and longitude rates, `ω_in^n`, |g|.
    pub const NAVIGATION: u8 = 64;
    /// The attitude quaternion.
    pub const QUATERNION: u8 = 128;
    pub const ALL: u8 = 255;
    pub const COUNT: usize = 8;
    /// The first series of each group, and the end of the last.
    pub(crate) const START: [usize; COUNT + 1] = [
        super::out::N_E,
        super::out::H,
        super::out::V_N,
        super::out::EULER,
        super::out::F_B,
        super::out::DTHETA,
        super::out::LAT_RATE,
        super::out::Q,
        super::out::COUNT,
    ];
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub(crate) t0: f64,
    pub(crate) t1: f64,
    /// `2 / (t1 − t0)`, from time to the series' variable.
    pub(crate) d_tau: f64,
    /// Latitude and longitude are series of their own here (cheaper than from the n-vector).
    pub(crate) geographic: bool,
    /// Near the vertical (|pitch| > 60° somewhere in the segment) roll and yaw change too fast
    /// for a series: the Euler angles are computed from the quaternion there.
    pub(crate) euler_from_q: bool,
    /// `coeffs[k][i]`: coefficient k of output i, degree-major so that the outputs of a group
    /// are summed in one vectorized Clenshaw pass; as many degrees as the longest significant
    /// series.
    pub(crate) coeffs: Vec<[f64; out::COUNT]>,
    /// The number of significant degrees of each group's longest series.
    pub(crate) degrees: [usize; group::COUNT],
}

impl Segment {
    /// Outputs `S..S + L` at `tau` ∈ [−1, 1] (Clenshaw's recurrence, for all of them at once),
    /// summing `degrees` coefficients.
    #[inline]
    fn eval<const S: usize, const L: usize>(&self, tau: f64, degrees: usize) -> [f64; L] {
        let mut b1 = [0.0; L];
        let mut b2 = [0.0; L];
        let two_tau = 2.0 * tau;
        for c in self.coeffs[1..degrees.max(1)].iter().rev() {
            for i in 0..L {
                let b0 = c[S + i] + two_tau * b1[i] - b2[i];
                b2[i] = b1[i];
                b1[i] = b0;
            }
        }
        let c0 = &self.coeffs[0];
        std::array::from_fn(|i| c0[S + i] + tau * b1[i] - b2[i])
    }

    /// The attitude quaternion at `tau`, normalized.
    fn quaternion(&self, tau: f64) -> UnitQuaternion<f64> {
        let [w, x, y, z] = self.eval::<{ out::Q }, 4>(tau, self.degrees[7]);
        UnitQuaternion::new_normalize(Quaternion::new(w, x, y, z))
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trajectory {
    pub(crate) segments: Vec<Segment>,
    /// Index of the segment last evaluated: steps move forward, so lookups are O(1).
    pub(crate) cursor: usize,
    /// The time each leg of the mission ends.
    pub(crate) leg_ends: Vec<f64>,
}

/// All outputs at one time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    pub lat: f64,
    pub lon: f64,
    pub alt: f64,
    pub v_n: [f64; 3],
    pub euler: [f64; 3],
    pub f_b: [f64; 3],
    pub w_b: [f64; 3],
    pub dtheta: [f64; 3],
    pub dvel: [f64; 3],
    pub lat_rate: f64,
    pub lon_rate: f64,
    pub w_in_n: [f64; 3],
    pub gravity: f64,
    /// q_nb, scalar first, unit to rounding.
    pub q: [f64; 4],
}

impl Trajectory {
    pub fn end_time(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.t1)
    }

    /// The time each leg of the mission ends, s.
    pub fn leg_ends(&self) -> &[f64] {
        &self.leg_ends
    }

    pub fn segment_count(&self) -> usize {
        self.segments.len()
    }

    /// The outputs at `t` in [0, end].
    pub fn sample(&mut self, t: f64) -> Sample {
        let mut s = Sample::default();
        self.sample_groups(t, group::ALL, &mut s);
        s
    }

    /// The outputs of the [`group`]s in `groups` at `t` in [0, end], written into `s`; the
    /// other fields are left as they were.
    pub fn sample_groups(&mut self, t: f64, groups: u8, s: &mut Sample) {
        let segs = &self.segments;
        let mut i = self.cursor.min(segs.len() - 1);
        while i + 1 < segs.len() && t >= segs[i].t1 {
            i += 1;
        }
        while i > 0 && t < segs[i].t0 {
            i -= 1;
        }
        self.cursor = i;
        let seg = &segs[i];
        let tau = ((t - seg.t0) * seg.d_tau - 1.0).clamp(-1.0, 1.0);
        let d = &seg.degrees;
        if groups & group::POSITION != 0 {
            let [a, b, c] = seg.eval::<{ out::N_E }, 3>(tau, d[0]);
            (s.lat, s.lon) = if seg.geographic {
                (a, wrap_pi(b))
            } else {
                (c.atan2(a.hypot(b)), b.atan2(a))
            };
        }
        if groups & group::ALTITUDE != 0 {
            [s.alt] = seg.eval::<{ out::H }, 1>(tau, d[1]);
        }
        if groups & group::VELOCITY != 0 {
            s.v_n = seg.eval::<{ out::V_N }, 3>(tau, d[2]);
        }
        if groups & group::ATTITUDE != 0 {
            s.euler = if seg.euler_from_q {
                let e = euler_from_q_nb(&seg.quaternion(tau));
                [e.roll, e.pitch, e.yaw]
            } else {
                let [r, p, y] = seg.eval::<{ out::EULER }, 3>(tau, d[3]);
                [wrap_pi(r), p, wrap_pi(y)]
            };
        }
        if groups & group::RATES != 0 {
            let v = seg.eval::<{ out::F_B }, 6>(tau, d[4]);
            s.f_b = [v[0], v[1], v[2]];
            s.w_b = [v[3], v[4], v[5]];
        }
        if groups & group::INCREMENTS != 0 {
            let v = seg.eval::<{ out::DTHETA }, 6>(tau, d[5]);
            s.dtheta = [v[0], v[1], v[2]];
            s.dvel = [v[3], v[4], v[5]];
        }
        if groups & group::NAVIGATION != 0 {
            let v = seg.eval::<{ out::LAT_RATE }, 6>(tau, d[6]);
            (s.lat_rate, s.lon_rate) = (v[0], v[1]);
            s.w_in_n = [v[2], v[3], v[4]];
            s.gravity = v[5];
        }
        if groups & group::QUATERNION != 0 {
            let q = seg.quaternion(tau).into_inner();
            s.q = [q.w, q.i, q.j, q.k];
        }
    }
}
